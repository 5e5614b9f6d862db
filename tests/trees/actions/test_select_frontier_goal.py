import numpy as np
import py_trees
from py_trees.common import Status

from memory.types import Pose2D
from skills.frontiers import FrontierTargets
from trees.actions.select_frontier_goal import SelectFrontierGoal
from trees.context import Goal, GoalSource
from trees.policies import ClosestFrontierPolicy


def _targets(points: list[tuple[float, float]]) -> FrontierTargets:
    n = len(points)
    return FrontierTargets(
        np.array(points, dtype=np.float64).reshape(-1, 2), np.zeros(n, np.int64), np.ones(n, np.int64)
    )


def test_picks_the_closest_selectable_frontier_and_skips_blacklisted(make_ctx) -> None:
    ctx = make_ctx(pose=Pose2D(0.0, 0.0, 0.0))
    bb = py_trees.blackboard.Blackboard
    bb.set(ctx.keys.frontier_targets, _targets([(5.0, 0.0), (2.0, 0.0), (0.5, 0.0)]))
    leaf = SelectFrontierGoal(ctx, ClosestFrontierPolicy(delta_reached_m=1.0))
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    goal = bb.get(ctx.keys.goal)
    assert goal.xy == (2.0, 0.0) and goal.kind == GoalSource.FRONTIER
    ctx.blacklist.add((2.0, 0.0), t=0.0, reason="test")
    leaf.tick_once()
    assert bb.get(ctx.keys.goal).xy == (5.0, 0.0)


def test_fails_and_clears_the_goal_when_nothing_is_selectable(make_ctx) -> None:
    ctx = make_ctx(pose=Pose2D(0.0, 0.0, 0.0))
    bb = py_trees.blackboard.Blackboard
    leaf = SelectFrontierGoal(ctx, ClosestFrontierPolicy())
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    bb.set(ctx.keys.frontier_targets, _targets([(0.2, 0.0)]))
    bb.set(ctx.keys.goal, "stale")
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    assert not bb.exists(ctx.keys.goal)


class _InstanceOnlyPolicy:
    """A fake policy of the same protocol that always has an instance point to offer."""

    selects_instances = True

    def __call__(self, pose, targets, blacklist, t):
        return Goal(xy=(4.0, 4.0), kind=GoalSource.INSTANCE, score=0.6, terms={}, selected_t=t)


def test_with_no_frontier_left_the_policy_still_chooses_an_instance_point(make_ctx) -> None:
    ctx = make_ctx(pose=Pose2D(0.0, 0.0, 0.0))
    bb = py_trees.blackboard.Blackboard
    bb.set(ctx.keys.frontier_targets, _targets([]))
    leaf = SelectFrontierGoal(ctx, _InstanceOnlyPolicy())
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    assert bb.get(ctx.keys.goal).kind == GoalSource.INSTANCE
    closest = SelectFrontierGoal(ctx, ClosestFrontierPolicy())
    closest.tick_once()
    assert closest.status == Status.FAILURE and closest.feedback_message == "no selectable frontier"
