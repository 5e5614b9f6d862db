"""Grid A*: hand-computed 8-connected costs, no corner cutting, unknown costs, and the planner API."""

from __future__ import annotations

import math

import numpy as np
import pytest

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from skills.planning.grid_astar import GridAStarPlanner, grid_astar
from skills.planning.params import PlannerParams
from skills.planning.results import PlanErrorCode, PlannerNotReadyError

SQRT2 = math.sqrt(2.0)


def open_grid(h: int = 10, w: int = 10) -> tuple[np.ndarray, np.ndarray]:
    return np.ones((h, w), dtype=bool), np.zeros((h, w), dtype=bool)


@pytest.mark.parametrize(
    ("goal", "cost"),
    [((0, 5), 5.0), ((3, 3), 3 * SQRT2), ((1, 3), 2.0 + SQRT2), ((0, 0), 0.0)],
)
def test_open_grid_costs_are_octile_distances(goal: tuple[int, int], cost: float) -> None:
    trav, unknown = open_grid()
    path = grid_astar(trav, unknown, (0, 0), goal)
    assert path.found and math.isclose(path.cost, cost)
    assert path.cells[0] == (0, 0) and path.cells[-1] == goal
    steps = np.diff(np.array(path.cells), axis=0)
    assert (np.abs(steps).max(axis=1) == 1).all()


def test_no_corner_cutting_between_diagonal_obstacles() -> None:
    trav, unknown = open_grid(3, 3)
    trav[0, 1] = trav[1, 0] = False
    assert not grid_astar(trav, unknown, (0, 0), (1, 1)).found
    trav[1, 0] = True
    path = grid_astar(trav, unknown, (0, 0), (1, 1))
    assert path.cells == [(0, 0), (1, 0), (1, 1)] and path.cost == 2.0


def test_unknown_cells_cost_the_factor_and_are_avoided_when_dearer() -> None:
    trav, unknown = open_grid(3, 7)
    unknown[1, 1:6] = True  # a band of unknown straight between start and goal
    cheap = grid_astar(trav, unknown, (1, 0), (1, 6), unknown_cost_factor=1.0)
    assert math.isclose(cheap.cost, 6.0)
    dear = grid_astar(trav, unknown, (1, 0), (1, 6), unknown_cost_factor=10.0)
    assert all(not unknown[c] for c in dear.cells)
    assert math.isclose(dear.cost, 4.0 + 2 * SQRT2)


def test_blocked_endpoints_are_not_found() -> None:
    trav, unknown = open_grid(3, 3)
    trav[2, 2] = False
    assert not grid_astar(trav, unknown, (0, 0), (2, 2)).found


def grid_with_wall() -> OccupancyGrid:
    grid = OccupancyGrid((20, 30), 0.1, origin=(1.0, -1.0))
    grid.state[:] = FREE
    grid.state[0:15, 15] = OCCUPIED  # a wall from the bottom with a gap at the top
    return grid


def test_planner_paths_start_and_end_where_asked() -> None:
    planner = GridAStarPlanner(PlannerParams(robot_radius_m=0.1))
    planner.update(grid_with_wall())
    start, goal = np.array([1.53, -0.52]), np.array([3.61, -0.47])
    result = planner.plan(start, goal)
    assert result.ok and result.error is None
    assert np.array_equal(result.path[0], start) and np.array_equal(result.path[-1], goal)
    ys = result.path[:, 1]
    assert ys.max() >= -1.0 + 1.6  # it goes over the wall's top (row 16 or higher)
    assert math.isclose(result.length_m, float(np.linalg.norm(np.diff(result.path, axis=0), axis=1).sum()))


def test_planner_error_codes() -> None:
    planner = GridAStarPlanner(PlannerParams(robot_radius_m=0.1, start_snap_radius_m=0.0))
    with pytest.raises(PlannerNotReadyError):
        planner.plan((1.5, -0.5), (2.0, -0.5))
    grid = grid_with_wall()
    grid.state[:, 25] = OCCUPIED  # seals the right part off
    grid.state[5, 28] = UNKNOWN
    grid.state[4:7, 27:30] = UNKNOWN
    planner.update(grid)
    cases = {
        PlanErrorCode.GOAL_OUTSIDE_MAP: ((1.5, -0.5), (9.0, 0.0)),
        PlanErrorCode.START_OCCUPIED: ((2.55, -0.45), (1.5, -0.5)),
        PlanErrorCode.GOAL_OCCUPIED: ((1.5, -0.5), (2.55, -0.45)),
        PlanErrorCode.NO_PATH: ((1.5, -0.5), (3.75, 0.75)),
    }
    for code, (start, goal) in cases.items():
        result = planner.plan(start, goal)
        assert result.error is code, result.message
        assert result.path.shape == (0, 2)
