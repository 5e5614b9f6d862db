"""Costmap: disc inflation, unknown handling and speck filling, and local refreshes equal rebuilds."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from skills.planning.costmap import CellBox, Costmap, disc_kernel


def grid_of(
    state: np.ndarray, resolution: float = 0.1, origin: tuple[float, float] = (0.0, 0.0)
) -> OccupancyGrid:
    grid = OccupancyGrid(state.shape, resolution, origin)
    grid.state[...] = state
    return grid


def test_disc_kernels() -> None:
    assert disc_kernel(0.5).tolist() == [[1]]
    assert disc_kernel(1.0).tolist() == [[0, 1, 0], [1, 1, 1], [0, 1, 0]]
    assert disc_kernel(1.5).tolist() == [[1, 1, 1]] * 3
    assert int(disc_kernel(2.0).sum()) == 13  # offsets with dr^2 + dc^2 <= 4


def test_an_occupied_cell_blocks_the_disc_of_the_robot_radius() -> None:
    state = np.full((9, 9), FREE, dtype=np.int8)
    state[4, 4] = OCCUPIED
    costmap = Costmap(grid_of(state), robot_radius_m=0.2)
    rows, cols = np.mgrid[0:9, 0:9]
    expected = (rows - 4) ** 2 + (cols - 4) ** 2 <= 4
    assert np.array_equal(costmap.blocked, expected)
    assert not costmap.unknown.any()


def test_unknown_is_not_inflated_and_specks_count_as_free() -> None:
    state = np.full((12, 12), FREE, dtype=np.int8)
    state[1, 1] = UNKNOWN  # a speck
    state[5:9, 5:9] = UNKNOWN  # a real unexplored patch
    state[0, 11] = OCCUPIED
    costmap = Costmap(grid_of(state), robot_radius_m=0.1)
    assert not costmap.unknown[1, 1] and not costmap.blocked[1, 1]
    assert costmap.unknown[5:9, 5:9].all()
    assert costmap.unknown.sum() == 16  # never grown
    assert costmap.blocked.sum() == 3  # the occupied cell and its two in-grid 4-neighbours
    kept = Costmap(grid_of(state), robot_radius_m=0.1, fill_unknown_specks=False)
    assert kept.unknown[1, 1]


def test_traversable_masks() -> None:
    state = np.full((5, 5), FREE, dtype=np.int8)
    state[0:3, 0:3] = UNKNOWN
    state[4, 4] = OCCUPIED
    costmap = Costmap(grid_of(state), robot_radius_m=0.0)
    assert costmap.traversable(True).sum() == 24
    assert costmap.traversable(False).sum() == 15


def test_grid_and_world_coordinates_round_trip() -> None:
    costmap = Costmap(grid_of(np.zeros((4, 6), dtype=np.int8), 0.5, (-1.0, 2.0)), robot_radius_m=0.0)
    rc = costmap.to_grid([0.25, 3.0])
    assert rc.tolist() == [2.0, 2.5]  # row along +y, col along +x
    assert costmap.to_world(rc).tolist() == [0.25, 3.0]


def test_cell_boxes() -> None:
    box = CellBox.around([[3, 4], [5, 2]])
    assert box == CellBox(3, 6, 2, 5)
    assert box.grown(2, (7, 100)) == CellBox(1, 7, 0, 7)
    assert box.intersects(CellBox(5, 9, 4, 9)) and not box.intersects(CellBox(6, 9, 0, 9))
    assert CellBox(2, 2, 0, 5).is_empty and (box.rows, box.cols) == (slice(3, 6), slice(2, 5))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31), radius=st.sampled_from([0.0, 0.1, 0.25]))
def test_refresh_equals_a_rebuild_and_reports_the_changed_cells(seed: int, radius: float) -> None:
    rng = np.random.default_rng(seed)
    state = rng.choice(np.array([FREE, OCCUPIED, UNKNOWN], dtype=np.int8), size=(30, 30), p=[0.7, 0.1, 0.2])
    grid = grid_of(state)
    costmap = Costmap(grid, radius)
    before = (costmap.blocked.copy(), costmap.unknown.copy())
    r0, c0 = (int(v) for v in rng.integers(0, 30, size=2))
    r1, c1 = r0 + int(rng.integers(1, 8)), c0 + int(rng.integers(1, 8))
    grid.state[r0:r1, c0:c1] = rng.choice(np.array([FREE, OCCUPIED, UNKNOWN], dtype=np.int8))
    changed = costmap.refresh(grid, CellBox(r0, min(r1, 30), c0, min(c1, 30)))
    fresh = Costmap(grid, radius)
    assert np.array_equal(costmap.blocked, fresh.blocked)
    assert np.array_equal(costmap.unknown, fresh.unknown)
    expected = np.argwhere((before[0] != fresh.blocked) | (before[1] != fresh.unknown))
    assert sorted(map(tuple, changed.tolist())) == sorted(map(tuple, expected.tolist()))
