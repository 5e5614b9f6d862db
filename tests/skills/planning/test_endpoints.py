"""Query validation: each error code for its case, start snapping out of the inflation margin."""

from __future__ import annotations

import math

import numpy as np

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from skills.planning.costmap import Costmap
from skills.planning.endpoints import Endpoints, resolve_endpoints
from skills.planning.results import PlanErrorCode, PlanResult

RES = 0.1


def costmap() -> Costmap:
    grid = OccupancyGrid((20, 20), RES)
    grid.state[:] = FREE
    grid.state[:, 10] = OCCUPIED  # a wall at x in [1.0, 1.1), inflated to cols 8..12
    grid.state[15:20, 15:20] = UNKNOWN
    return Costmap(grid, robot_radius_m=0.2)


def resolve(start: tuple[float, float], goal: tuple[float, float], attempt: bool = False, snap: float = 0.3):
    return resolve_endpoints(costmap(), start, goal, attempt, start_snap_m=snap, goal_snap_m=0.0)


def code_of(result: Endpoints | PlanResult) -> PlanErrorCode | None:
    assert isinstance(result, PlanResult)
    return result.error


def test_valid_endpoints_are_kept_exactly() -> None:
    ep = resolve((0.25, 0.35), (1.55, 0.55))
    assert isinstance(ep, Endpoints)
    assert np.allclose(ep.start, [3.5, 2.5]) and ep.start_cell == (3, 2)
    assert ep.goal_cell == (5, 15) and not ep.start_snapped and not ep.goal_snapped and ep.note == ""


def test_goal_outside_the_map_or_not_finite() -> None:
    assert code_of(resolve((0.25, 0.35), (2.5, 0.5))) is PlanErrorCode.GOAL_OUTSIDE_MAP
    assert code_of(resolve((0.25, 0.35), (-0.01, 0.5))) is PlanErrorCode.GOAL_OUTSIDE_MAP
    assert code_of(resolve((0.25, 0.35), (math.nan, 0.5))) is PlanErrorCode.GOAL_OUTSIDE_MAP


def test_start_outside_the_map_is_start_occupied() -> None:
    result = resolve((-1.0, 0.35), (0.25, 0.35))
    assert code_of(result) is PlanErrorCode.START_OCCUPIED
    assert isinstance(result, PlanResult) and "outside" in result.message


def test_a_start_in_the_margin_snaps_to_the_nearest_free_cell() -> None:
    ep = resolve((0.79, 0.55), (0.25, 0.35))  # col 7.9: the margin begins at col 8
    assert isinstance(ep, Endpoints) and not ep.start_snapped
    ep = resolve((0.81, 0.55), (0.25, 0.35))
    assert isinstance(ep, Endpoints) and ep.start_snapped
    assert ep.start_cell == (5, 7) and ep.start.tolist() == [5.5, 7.5]
    assert "snapped" in ep.note


def test_a_start_deep_in_an_obstacle_is_start_occupied() -> None:
    assert code_of(resolve((1.05, 0.55), (0.25, 0.35))) is PlanErrorCode.START_OCCUPIED
    assert code_of(resolve((0.81, 0.55), (0.25, 0.35), snap=0.0)) is PlanErrorCode.START_OCCUPIED


def test_goal_in_an_obstacle_is_goal_occupied() -> None:
    assert code_of(resolve((0.25, 0.35), (1.05, 0.55))) is PlanErrorCode.GOAL_OCCUPIED


def test_a_goal_in_unknown_space_needs_attempting() -> None:
    result = resolve((1.55, 0.55), (1.75, 1.75))
    assert code_of(result) is PlanErrorCode.NO_PATH
    assert isinstance(result, PlanResult) and "unknown" in result.message
    assert isinstance(resolve((1.55, 0.55), (1.75, 1.75), attempt=True), Endpoints)


def test_goal_snapping_when_enabled() -> None:
    ep = resolve_endpoints(costmap(), (0.25, 0.35), (0.81, 0.55), False, start_snap_m=0.0, goal_snap_m=0.2)
    assert isinstance(ep, Endpoints) and ep.goal_snapped and ep.goal_cell == (5, 7)
    assert np.array_equal(ep.goal, [5.5, 7.5])


def test_a_goal_in_unknown_space_snaps_to_known_space_when_snapping_is_enabled() -> None:
    # An object on a table: the LiDAR saw the table's edge, never its top, so the object's own
    # position is unknown space; the robot is to go next to it, not into unknown space.
    ep = resolve_endpoints(costmap(), (1.55, 0.55), (1.75, 1.75), False, start_snap_m=0.0, goal_snap_m=0.35)
    assert isinstance(ep, Endpoints) and ep.goal_snapped
    assert ep.goal_cell in {(14, 17), (17, 14)}  # 0.3 m away: the nearest known free cells
    too_far = resolve_endpoints(costmap(), (1.55, 0.55), (1.75, 1.75), False, start_snap_m=0.0, goal_snap_m=0.2)
    assert code_of(too_far) is PlanErrorCode.NO_PATH
    assert isinstance(too_far, PlanResult) and "unknown space" in too_far.message
