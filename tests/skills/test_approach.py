import numpy as np
import pytest

from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from skills.approach import ApproachParams, approach_point, line_of_sight


def _room() -> np.ndarray:
    state = np.full((40, 40), FREE, dtype=np.int8)  # 4 m x 4 m at 0.1 m
    state[0, :] = state[-1, :] = state[:, 0] = state[:, -1] = OCCUPIED
    return state


def test_line_of_sight_is_blocked_by_an_occupied_cell_between() -> None:
    state = _room()
    assert line_of_sight(state, (10, 5), (10, 30))
    state[10, 20] = OCCUPIED
    assert not line_of_sight(state, (10, 5), (10, 30))
    assert line_of_sight(state, (10, 5), (10, 6))


def test_spot_is_within_the_ring_free_clear_and_nearest_the_robot() -> None:
    state = _room()
    params = ApproachParams(min_distance_m=0.5, max_distance_m=1.0, clearance_m=0.2)
    spot = approach_point(state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 2.0), params)
    assert spot is not None
    d = np.hypot(spot[0] - 2.0, spot[1] - 2.0)
    assert 0.5 <= d <= 1.0
    assert spot[0] < 2.0  # on the robot's side
    assert spot == pytest.approx((1.05, 1.95), abs=0.11)


def test_a_wall_between_forces_the_far_side_and_unknown_space_is_never_chosen() -> None:
    state = _room()
    state[:, 15] = OCCUPIED  # a wall at x = 1.5 m with the robot behind it
    spot = approach_point(state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 2.0))
    assert spot is not None and spot[0] > 1.5
    state[:, 16:] = UNKNOWN
    assert approach_point(state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 2.0)) is None


def test_bad_params_are_rejected() -> None:
    with pytest.raises(ValueError):
        ApproachParams(min_distance_m=1.0, max_distance_m=0.5)


def test_a_line_that_grazes_an_occupied_cell_is_blocked_with_a_margin() -> None:
    state = np.zeros((20, 40), dtype=np.int8)
    state[11, 15] = OCCUPIED  # one cell beside the line along row 10
    assert line_of_sight(state, (10, 5), (10, 30))
    assert not line_of_sight(state, (10, 5), (10, 30), margin_cells=1)
    # The object's own footprint stays exempt, margin or not.
    assert line_of_sight(state, (10, 5), (10, 16), ignore_near_b_cells=2.0, margin_cells=1)
