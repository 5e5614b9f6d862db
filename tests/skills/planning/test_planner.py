"""The visibility-graph planner on random maps: valid, short paths, typed errors, local updates.

Paths are checked independently of the planner's own line-of-sight code: every segment is sampled
densely and each sample's cell must be traversable in the inflated grid.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, GridUpdate, OccupancyGrid
from skills.planning import (
    GridAStarPlanner,
    PlanErrorCode,
    PlannerNotReadyError,
    PlannerParams,
    VisibilityGraphPlanner,
)

RES = 0.1
# Tiles of 16 cells on 64-cell maps, so that obstacles straddle tile borders.
PARAMS = PlannerParams(robot_radius_m=0.15, tile_size_m=1.6, start_snap_radius_m=0.3)
# Node-to-node edges shorter than the map, so that local updates must find the crossing edges.
SHORT_EDGES = PlannerParams(robot_radius_m=0.15, tile_size_m=1.6, max_edge_length_m=3.0)


def random_map(seed: int, n: int = 64, boxes: int = 9) -> OccupancyGrid:
    rng = np.random.default_rng(seed)
    grid = OccupancyGrid((n, n), RES, origin=(-2.0, 1.0))
    grid.state[:] = FREE
    for _ in range(boxes):
        r, c = rng.integers(0, n, size=2)
        h, w = rng.integers(2, 18, size=2)
        grid.state[r : r + h, c : c + w] = OCCUPIED
    return grid


def free_points(planner: VisibilityGraphPlanner, rng: np.random.Generator, k: int) -> np.ndarray:
    """``k`` random map-frame points inside traversable cells (not only at cell centres)."""
    cells = np.argwhere(planner.costmap.traversable(False))
    picks = cells[rng.integers(0, len(cells), size=k)] + rng.uniform(0.05, 0.95, size=(k, 2))
    return planner.costmap.to_world(picks)


def assert_collision_free(
    planner: VisibilityGraphPlanner, path: np.ndarray, skip_first: bool = False
) -> None:
    traversable = planner.costmap.traversable(False)
    pts = planner.costmap.to_grid(path)
    segments = list(itertools.pairwise(pts))[1 if skip_first else 0 :]
    for a, b in segments:
        t = np.linspace(0.0, 1.0, max(int(np.linalg.norm(b - a) * 20), 2))
        samples = a + t[:, None] * (b - a)
        cells = np.floor(samples).astype(int)
        assert traversable[cells[:, 0], cells[:, 1]].all(), f"segment {a} -> {b} crosses a blocked cell"


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**31),
    radius=st.sampled_from([0.0, 0.1, 0.15, 0.3]),
    tile=st.sampled_from([0.8, 1.6, 6.4]),
    boxes=st.integers(3, 20),
)
def test_paths_are_valid_and_no_longer_than_grid_astar(
    seed: int, radius: float, tile: float, boxes: int
) -> None:
    grid = random_map(seed, boxes=boxes)
    params = PlannerParams(robot_radius_m=radius, tile_size_m=tile, start_snap_radius_m=0.3)
    planner, reference = VisibilityGraphPlanner(params), GridAStarPlanner(params)
    planner.update(grid)
    reference.update(grid)
    if not planner.costmap.traversable(False).any():
        return
    rng = np.random.default_rng(seed)
    points = free_points(planner, rng, 12)
    for start, goal in zip(points[:6], points[6:], strict=True):
        ours, ref = planner.plan(start, goal), reference.plan(start, goal)
        assert ours.ok == ref.ok, (ours.message, ref.message)
        if not ours.ok:
            assert ours.error is PlanErrorCode.NO_PATH and ours.path.shape == (0, 2)
            continue
        assert np.array_equal(ours.path[0], start) and np.array_equal(ours.path[-1], goal)
        assert_collision_free(planner, ours.path)
        assert ours.length_m <= 1.01 * ref.length_m + 1e-9, (ours.length_m, ref.length_m, ours.message)
        assert math.isclose(ours.length_m, float(np.linalg.norm(np.diff(ours.path, axis=0), axis=1).sum()))


@pytest.mark.parametrize(
    ("seed", "radius", "tile", "boxes", "size", "start", "goal"),
    [
        # Found by the property test (a stress run of it): a node cell shared by two corners,
        (1534286746, 0.1, 6.4, 15, 48, (2.02898, 2.41316), (-1.56294, 2.01847)),
        # a goal in the notch of a diagonal staircase,
        (199410799, 0.1, 1.6, 16, 96, (6.67083, 7.88049), (7.20868, 5.45811)),
        # a goal in the notch of a one-cell step,
        (1891819481, 0.1, 6.4, 23, 48, (1.63875, 3.99302), (2.52515, 5.08068)),
        # and a start in such a notch, leaving past the corner beside it.
        (464336196, 0.1, 0.8, 14, 48, (-0.42802, 4.08172), (0.08629, 3.12031)),
    ],
)
def test_corners_and_notches_that_once_cost_path_length(
    seed: int,
    radius: float,
    tile: float,
    boxes: int,
    size: int,
    start: tuple[float, float],
    goal: tuple[float, float],
) -> None:
    params = PlannerParams(robot_radius_m=radius, tile_size_m=tile, start_snap_radius_m=0.3)
    grid = random_map(seed, n=size, boxes=boxes)
    planner, reference = VisibilityGraphPlanner(params), GridAStarPlanner(params)
    planner.update(grid)
    reference.update(grid)
    ours, ref = planner.plan(start, goal), reference.plan(start, goal)
    assert ours.ok and ref.ok
    assert ours.length_m <= 1.01 * ref.length_m
    assert_collision_free(planner, ours.path)


def test_each_error_code_for_its_case() -> None:
    grid = OccupancyGrid((40, 40), RES)
    grid.state[:] = FREE
    grid.state[:, 18:23] = OCCUPIED  # splits the map in two; inflated, cols 17..23 are blocked
    grid.state[5:10, 30:35] = UNKNOWN
    planner = VisibilityGraphPlanner(PARAMS)
    with pytest.raises(PlannerNotReadyError):
        planner.plan((0.5, 0.5), (1.0, 1.0))
    planner.update(grid)
    cases = {
        PlanErrorCode.GOAL_OUTSIDE_MAP: ((0.5, 0.5), (0.5, 4.5)),
        PlanErrorCode.START_OCCUPIED: ((2.05, 0.5), (0.5, 1.0)),
        PlanErrorCode.GOAL_OCCUPIED: ((0.5, 0.5), (2.05, 0.5)),
        PlanErrorCode.NO_PATH: ((0.5, 0.5), (3.5, 3.5)),
    }
    for code, (start, goal) in cases.items():
        result = planner.plan(start, goal)
        assert not result.ok and result.error is code, result.message
        assert result.path.shape == (0, 2) and result.message
    unknown_goal = planner.plan((3.5, 3.5), (3.25, 0.75))
    assert unknown_goal.error is PlanErrorCode.NO_PATH and "unknown" in unknown_goal.message


def test_a_start_pressed_against_a_wall_is_snapped() -> None:
    grid = OccupancyGrid((40, 40), RES)
    grid.state[:] = FREE
    grid.state[:, 20] = OCCUPIED
    planner = VisibilityGraphPlanner(PARAMS)
    planner.update(grid)
    start = np.array([1.92, 2.03])  # col 19.2: inside the inflation margin (cols 19..21)
    result = planner.plan(start, (0.5, 0.5))
    assert result.ok and "snapped" in result.message
    assert np.array_equal(result.path[0], start)
    assert planner.costmap.to_grid(result.path[1]).tolist() == pytest.approx([20.5, 18.5])
    assert_collision_free(planner, result.path, skip_first=True)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_a_locally_updated_planner_plans_what_a_rebuilt_one_plans(seed: int) -> None:
    grid = random_map(seed)
    planner = VisibilityGraphPlanner(SHORT_EDGES)
    planner.update(grid)
    rng = np.random.default_rng(seed)
    for _ in range(4):
        before = grid.state.copy()
        r, c = (int(v) for v in rng.integers(0, 60, size=2))
        h, w = (int(v) for v in rng.integers(1, 12, size=2))
        grid.state[r : r + h, c : c + w] = rng.choice(np.array([FREE, OCCUPIED, UNKNOWN], dtype=np.int8))
        changed = np.argwhere(before != grid.state).astype(np.int64)
        planner.update(grid, GridUpdate(slice(r, r + h), slice(c, c + w), changed))
    rebuilt = VisibilityGraphPlanner(SHORT_EDGES)
    rebuilt.update(grid)
    points = free_points(rebuilt, rng, 16)
    for attempt in (False, True):
        for start, goal in zip(points[:8], points[8:], strict=True):
            a, b = planner.plan(start, goal, attempt), rebuilt.plan(start, goal, attempt)
            assert a.ok == b.ok and a.error == b.error
            assert math.isclose(a.length_m, b.length_m, rel_tol=1e-9, abs_tol=1e-9)


def corridor_map() -> OccupancyGrid:
    """Known free on the left and along the bottom; unknown on the right above a wall."""
    grid = OccupancyGrid((40, 60), RES)
    grid.state[:] = FREE
    grid.state[10:40, 30:60] = UNKNOWN
    grid.state[8, 10:60] = OCCUPIED  # a wall with a gap at the left end
    return grid


def test_attempting_unknown_space_reaches_goals_there_and_pays_for_it() -> None:
    grid = corridor_map()
    cheap = VisibilityGraphPlanner(PlannerParams(robot_radius_m=0.1, unknown_cost_factor=1.0))
    cheap.update(grid)
    goal = (5.0, 3.0)
    assert cheap.plan((0.5, 3.0), goal).error is PlanErrorCode.NO_PATH
    through = cheap.plan((0.5, 3.0), goal, attempt_unknown=True)
    assert through.ok
    assert math.isclose(through.length_m, 4.5)  # straight across the unknown part
    dear = VisibilityGraphPlanner(
        PlannerParams(robot_radius_m=0.1, unknown_cost_factor=5.0, attempt_unknown=True)
    )
    dear.update(grid)
    known_first = dear.plan((0.5, 3.0), (5.0, 0.3))  # the goal is below the wall, in known space
    assert known_first.ok and dear.costmap.unknown.sum() > 0
    cells = np.floor(dear.costmap.to_grid(known_first.path)).astype(int)
    assert not dear.costmap.unknown[cells[:, 0], cells[:, 1]].any()


def test_a_blocked_attempt_is_detected_and_replanned() -> None:
    grid = corridor_map()
    planner = VisibilityGraphPlanner(PlannerParams(robot_radius_m=0.1, attempt_unknown=True))
    planner.update(grid)
    start, goal = (2.0, 3.0), (5.0, 3.0)
    first = planner.plan(start, goal)
    assert first.ok and not planner.path_blocked(first.path)
    before = grid.state.copy()
    grid.state[10:40, 30:60] = FREE  # the robot looks: free, but with a wall across the way
    grid.state[10:36, 40] = OCCUPIED
    planner.update(grid, GridUpdate(slice(10, 40), slice(30, 60), np.argwhere(before != grid.state)))
    assert planner.path_blocked(first.path)
    second = planner.plan(start, goal)
    assert second.ok and not planner.path_blocked(second.path)
    assert second.length_m > first.length_m
    assert_collision_free(planner, second.path)


def test_the_grid_fallback_covers_what_the_graph_misses() -> None:
    grid = random_map(3)
    short = PlannerParams(robot_radius_m=0.15, max_edge_length_m=0.2)  # almost no node-to-node edges
    planner, reference = VisibilityGraphPlanner(short), GridAStarPlanner(short)
    planner.update(grid)
    reference.update(grid)
    rng = np.random.default_rng(0)
    points = free_points(planner, rng, 20)
    fallbacks = 0
    for start, goal in zip(points[:10], points[10:], strict=True):
        ours, ref = planner.plan(start, goal), reference.plan(start, goal)
        assert ours.ok == ref.ok
        if "fallback" in ours.message:
            fallbacks += 1
            assert ours.length_m <= ref.length_m + 1e-9  # the fallback is grid A* itself
        if ours.ok:  # without chains of edges, graph paths are valid but may be long
            assert_collision_free(planner, ours.path)
    assert fallbacks > 0
    off = VisibilityGraphPlanner(
        PlannerParams(robot_radius_m=0.15, max_edge_length_m=0.2, fallback_to_grid=False)
    )
    off.update(grid)
    results = [off.plan(s, g) for s, g in zip(points[:10], points[10:], strict=True)]
    assert any(r.error is PlanErrorCode.NO_PATH and "fallback disabled" in r.message for r in results)


def test_updates_without_changes_and_with_a_new_geometry() -> None:
    grid = random_map(5)
    planner = VisibilityGraphPlanner(PARAMS)
    planner.update(grid)
    nodes = planner.graph.node_count
    planner.update(grid, GridUpdate(slice(0, 0), slice(0, 0), np.zeros((0, 2), dtype=np.int64)))
    assert planner.graph.node_count == nodes
    bigger = OccupancyGrid((80, 80), RES)
    bigger.state[:] = FREE
    planner.update(bigger, GridUpdate(slice(0, 1), slice(0, 1), np.array([[0, 0]])))  # new shape: rebuilt
    assert planner.costmap.shape == (80, 80) and planner.graph.node_count == 0
    assert planner.plan((0.5, 0.5), (7.5, 7.5)).message == "direct"


def test_a_goal_in_a_wall_snaps_to_the_side_the_robot_can_reach() -> None:
    grid = OccupancyGrid((40, 40), RES)
    grid.state[:] = FREE
    grid.state[:, 20] = OCCUPIED  # splits the map; inflated, cols 19..21 are blocked
    planner = VisibilityGraphPlanner(PlannerParams(robot_radius_m=0.15, goal_snap_radius_m=0.5))
    planner.update(grid)
    goal = (2.07, 2.05)  # col 20.7: the nearest free cell is col 22, across the wall
    from_west = planner.plan((0.5, 2.0), goal)
    assert from_west.ok, from_west.message
    assert planner.costmap.to_grid(from_west.path[-1])[1] < 19.0  # ends on the west side
    assert_collision_free(planner, from_west.path)
    from_east = planner.plan((3.5, 2.0), goal)
    assert from_east.ok and planner.costmap.to_grid(from_east.path[-1])[1] > 21.0


def test_a_start_in_a_pocket_no_4_connected_path_leaves_escapes_to_the_goals_side() -> None:
    # The robot stands in a free cell whose four neighbours are blocked; only its diagonal
    # neighbour (up-left) touches the open map (apartment_1: it squeezed into a diagonal chain of
    # free cells between two inflated obstacles and every goal came back "not connected").
    grid = OccupancyGrid((40, 40), RES)
    grid.state[:] = FREE
    grid.state[10:30, 10:30] = OCCUPIED
    grid.state[10, 10] = FREE  # the pocket: its 4-neighbours (9,10) (11,10) (10,9) (10,11)...
    grid.state[9, 10] = OCCUPIED
    grid.state[10, 9] = OCCUPIED  # ... are occupied; (9, 9) is the open map, diagonally
    planner = VisibilityGraphPlanner(PlannerParams(robot_radius_m=0.0, start_snap_radius_m=0.3))
    planner.update(grid)
    start = planner.costmap.to_world(np.array([10.5, 10.5]))
    goal = (3.5, 0.5)
    result = planner.plan(start, goal)
    assert result.ok, result.message
    assert np.array_equal(result.path[0], start) and "snapped" in result.message
    assert planner.costmap.to_grid(result.path[1]).tolist() == pytest.approx([9.5, 9.5])
    assert_collision_free(planner, result.path, skip_first=True)
    assert not planner.path_blocked(result.path)  # the escape is not a blockage to re-plan for
    # Beyond the snap radius there is no escape: still "not connected".
    tight = VisibilityGraphPlanner(PlannerParams(robot_radius_m=0.0, start_snap_radius_m=0.1))
    tight.update(grid)
    stuck = tight.plan(start, goal)
    assert stuck.error is PlanErrorCode.NO_PATH and "not connected" in stuck.message
