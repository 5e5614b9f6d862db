import numpy as np
import py_trees
from py_trees.common import Status

from memory.images import ImageMemory
from memory.occupancy import FREE, OCCUPIED, UNKNOWN, GridUpdate, OccupancyGrid
from memory.scene_graph import SceneGraph
from memory.types import Pose2D
from skills.approach import view_band_for
from skills.instances import Detection as InstanceDetection
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from trees.actions.compute_path_to_goal import VIEW_BAND_M, ComputePathToGoal
from trees.context import Goal, GoalSource
from trees.fakes import StraightLinePlanner
from trees.semantic import SemanticMemory


def _update(changed: list[tuple[int, int]]) -> GridUpdate:
    return GridUpdate(slice(0, 10), slice(0, 10), np.array(changed, dtype=np.int64).reshape(-1, 2))


def test_full_build_first_then_merged_incremental_updates(make_ctx) -> None:
    planner = StraightLinePlanner()
    ctx = make_ctx(planner=planner, pose=Pose2D(1.0, 1.0, 0.0))
    leaf = ComputePathToGoal(ctx)
    ctx.map_updates.push(_update([(1, 1)]), ctx.pose)
    py_trees.blackboard.Blackboard.set(ctx.keys.goal, Goal((4.0, 5.0), GoalSource.FRONTIER))
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    assert planner.updates == [None]
    np.testing.assert_allclose(py_trees.blackboard.Blackboard.get(ctx.keys.path), [[1.0, 1.0], [4.0, 5.0]])
    ctx.map_updates.push(_update([(2, 2)]), ctx.pose)
    ctx.map_updates.push(_update([(3, 3), (2, 2)]), ctx.pose)
    leaf.tick_once()
    merged = planner.updates[-1]
    assert merged is not None and sorted(map(tuple, merged.changed.tolist())) == [(2, 2), (3, 3)]


def test_a_failed_plan_records_the_error_and_blacklists_the_goal(make_ctx) -> None:
    planner = StraightLinePlanner(unreachable=[(4.0, 5.0)])
    ctx = make_ctx(planner=planner)
    bb = py_trees.blackboard.Blackboard
    bb.set(ctx.keys.goal, Goal((4.0, 5.0), GoalSource.FRONTIER))
    bb.set(ctx.keys.path, np.zeros((2, 2)))
    leaf = ComputePathToGoal(ctx)
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    assert bb.get(ctx.keys.plan_error).error == "NO_PATH"
    assert not bb.exists(ctx.keys.path)
    assert ctx.blacklist.blocked(np.array([[4.0, 5.0]]), 0.0).tolist() == [True]


def test_no_goal_is_a_failure_without_planning(make_ctx) -> None:
    planner = StraightLinePlanner()
    ctx = make_ctx(planner=planner)
    leaf = ComputePathToGoal(ctx)
    leaf.tick_once()
    assert leaf.status == Status.FAILURE and planner.plans == []


def test_an_instance_goal_beyond_the_known_map_is_planned_through_unknown_space(make_ctx) -> None:
    bb = py_trees.blackboard.Blackboard
    planner = StraightLinePlanner(unknown=[(4.0, 5.0)])
    ctx = make_ctx(planner=planner)
    bb.set(ctx.keys.goal, Goal((4.0, 5.0), GoalSource.INSTANCE))
    leaf = ComputePathToGoal(ctx)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS and planner.attempts == [None, True]
    assert ctx.blacklist.blocked(np.array([[4.0, 5.0]]), 0.0).tolist() == [False]
    # A frontier there is not: it is only worth visiting in known space, and is blacklisted.
    planner.attempts.clear()
    bb.set(ctx.keys.goal, Goal((4.0, 5.0), GoalSource.FRONTIER))
    leaf.tick_once()
    assert leaf.status == Status.FAILURE and planner.attempts == [None]
    assert ctx.blacklist.blocked(np.array([[4.0, 5.0]]), 0.0).tolist() == [True]


def test_an_instance_point_on_a_table_is_planned_to_a_spot_that_looks_at_it(make_ctx) -> None:
    grid = OccupancyGrid((100, 100), 0.1)
    grid.state[:] = FREE
    grid.state[50:56, 40:71] = OCCUPIED  # a table, y 5.0-5.6 m, x 4.0-7.1 m (its edge, as mapped)
    grid.state[51:55, 41:70] = UNKNOWN  # its top, never seen by the LiDAR
    planner = StraightLinePlanner()
    ctx = make_ctx(planner=planner, grid=grid, pose=Pose2D(1.0, 1.0, 0.0))
    bb = py_trees.blackboard.Blackboard
    bottle = Goal((5.5, 5.3), GoalSource.INSTANCE)
    bb.set(ctx.keys.goal, bottle)
    leaf = ComputePathToGoal(ctx)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    spot = np.array(planner.plans[-1][1])
    assert 0.5 <= np.hypot(*(spot - bottle.xy)) <= 1.1 and spot[1] < 5.0  # beside the table
    row, col = grid.world_to_cell(spot.reshape(1, 2))[0]
    assert grid.state[row, col] == FREE
    assert bb.get(ctx.keys.goal) == bottle  # the goal stays the point: it is retired there
    # On the free floor the point itself is the destination; so is any other kind of goal.
    for goal in (Goal((2.0, 2.0), GoalSource.INSTANCE), Goal((5.5, 5.3), GoalSource.OBJECT)):
        bb.set(ctx.keys.goal, goal)
        leaf.tick_once()
        assert planner.plans[-1][1] == goal.xy


def _raised_instance_goal(make_ctx, label, centre_z_m, seen_from):
    """An instance goal at (5.05, 5.05) on a 0.5 m support block, its node's centre ``centre_z_m``
    high, seen from ``seen_from``; the robot at (5, 8) on an otherwise free 10 m map."""
    grid = OccupancyGrid((100, 100), 0.1)
    grid.state[:] = FREE
    grid.state[48:53, 48:53] = OCCUPIED  # the support around (5.05, 5.05)
    planner = StraightLinePlanner()
    ctx = make_ctx(planner=planner, grid=grid, pose=Pose2D(5.0, 8.0, 0.0))
    graph = SceneGraph()
    region = DetectionRegion(0.0, 0.1, 0.8)
    distance = float(np.hypot(5.05 - seen_from.x, 5.05 - seen_from.y))
    det = Detection(label, 0.8, (0, 0, 4, 4), 40, (5.05, 5.05, centre_z_m), distance, region, "front", 0.0)
    graph.integrate([det], seen_from)
    pool = InstancePool()
    pool.add([InstanceDetection(5.05, 5.05, 0.8, label)], 0.0)  # as Perceive adds them
    ctx.semantic = SemanticMemory(
        None, graph, pool, VLScoreBook(grid.shape, grid.resolution, grid.origin), ImageMemory(None)
    )
    py_trees.blackboard.Blackboard.set(ctx.keys.goal, Goal((5.05, 5.05), GoalSource.INSTANCE))
    return ctx, grid, planner


def test_an_instance_point_above_the_cameras_is_viewed_from_the_view_band(make_ctx) -> None:
    # A helmet on a 1.0 m welder (centre 1.15 m): the 0.6 m cameras saw it from the west; from
    # 1.1 m or closer the welder's edge hides it, so the destination lies in VIEW_BAND_M on the
    # side it was seen from. With the cameras above it, the usual 0.9 m ring.
    ctx, grid, planner = _raised_instance_goal(make_ctx, "welding helmet", 1.15, Pose2D(2.5, 5.0, 0.0))
    leaf = ComputePathToGoal(ctx)
    ctx.eye_height_m = 0.6
    leaf.tick_once()
    spot = np.array(planner.plans[-1][1])
    near, far = VIEW_BAND_M
    assert near <= np.hypot(*(spot - (5.05, 5.05))) <= far and spot[0] < 5.05  # the seen-from side
    ctx.eye_height_m = 1.5
    leaf.tick_once()
    assert np.hypot(*(np.array(planner.plans[-1][1]) - (5.05, 5.05))) <= 0.9
    # A table above the LiDAR's band leaves its top free on the map: the point above the cameras
    # is still viewed from the band; with the cameras above it, the free point is the destination.
    grid.state[48:53, 48:53] = FREE
    leaf.tick_once()
    assert planner.plans[-1][1] == (5.05, 5.05)
    ctx.eye_height_m = 0.6
    leaf.tick_once()
    assert near <= np.hypot(*(np.array(planner.plans[-1][1]) - (5.05, 5.05))) <= far


def test_the_higher_an_instance_point_above_the_cameras_the_farther_it_is_viewed_from(make_ctx) -> None:
    # A drill on a 1.2 m shelf (centre 1.31 m, 0.71 m above the 0.6 m cameras): VIEW_BAND_M's
    # 1.2 m is too near (sim.view_calibration), so its band is 2.1-2.6 times the rise out.
    # Glimpsed from 1.3 m, where the shelf's edge hid most of it.
    ctx, _, planner = _raised_instance_goal(make_ctx, "power drill", 1.31, Pose2D(3.75, 5.05, 0.0))
    ctx.eye_height_m = 0.6
    ComputePathToGoal(ctx).tick_once()
    distance = float(np.hypot(*(np.array(planner.plans[-1][1]) - (5.05, 5.05))))
    near, far = view_band_for(1.31, 0.6, VIEW_BAND_M)
    assert near > VIEW_BAND_M[0] and near <= distance <= far
