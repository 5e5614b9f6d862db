import numpy as np
import py_trees
from py_trees.common import Status

from memory.occupancy import GridUpdate
from memory.types import Pose2D
from trees.actions.compute_path_to_goal import ComputePathToGoal
from trees.context import Goal, GoalSource
from trees.fakes import StraightLinePlanner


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
