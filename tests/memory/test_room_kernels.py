"""The compiled doorway kernel against the whole-array numpy formulation it replaced (the peer of
``benchmarks/hotpaths.py``)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from benchmarks.hotpaths import doorway_cells_numpy
from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from memory.room_kernels import doorway_mask

BoolArray = npt.NDArray[np.bool_]


def _room_pair() -> npt.NDArray[np.int8]:
    """Two rooms split by a one-cell wall with a 3-cell door, walls 10 cells long."""
    state = np.full((12, 21), FREE, dtype=np.int8)
    state[0, :] = state[-1, :] = OCCUPIED
    state[:, 0] = state[:, -1] = OCCUPIED
    state[:, 10] = OCCUPIED
    state[5:8, 10] = FREE
    return state


def test_the_door_of_a_wall_is_marked_and_nothing_else() -> None:
    state = _room_pair()
    doors = doorway_mask(state, min_len=3.0, max_thick=1.0, max_gap=4)
    assert set(zip(*np.nonzero(doors), strict=True)) == {(5, 10), (6, 10), (7, 10)}
    np.testing.assert_array_equal(doors, doorway_cells_numpy(state, 3.0, 1.0, 4))
    # Wider than a door: not cut.
    assert not doorway_mask(state, min_len=3.0, max_thick=1.0, max_gap=2).any()


@settings(max_examples=150, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    shape=st.tuples(st.integers(1, 40), st.integers(1, 40)),
    occupied_share=st.floats(0.05, 0.7),
    min_len=st.floats(0.5, 8.0),
    max_thick=st.floats(0.5, 4.0),
    max_gap=st.integers(0, 12),
)
def test_the_kernel_equals_the_numpy_formulation(
    seed: int, shape: tuple[int, int], occupied_share: float, min_len: float, max_thick: float, max_gap: int
) -> None:
    rng = np.random.default_rng(seed)
    roll = rng.random(shape)
    state = np.where(roll < occupied_share, OCCUPIED, np.where(roll < occupied_share + 0.1, UNKNOWN, FREE))
    state = state.astype(np.int8)
    # Straight walls with gaps, so that doors exist.
    for row in rng.integers(0, shape[0], size=2):
        state[row, :] = OCCUPIED
        state[row, rng.integers(0, shape[1]) : rng.integers(0, shape[1] + 1)] = FREE
    np.testing.assert_array_equal(
        doorway_mask(state, min_len, max_thick, max_gap),
        doorway_cells_numpy(state, min_len, max_thick, max_gap),
    )


@pytest.mark.parametrize("value", [UNKNOWN, FREE, OCCUPIED])
def test_a_uniform_map_has_no_door(value: int) -> None:
    assert not doorway_mask(np.full((6, 6), value, dtype=np.int8), 2.0, 1.0, 3).any()
