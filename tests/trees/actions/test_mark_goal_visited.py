import numpy as np
import py_trees
from py_trees.common import Status

from skills.frontiers import FrontierTargets
from trees.actions.mark_goal_visited import MarkGoalVisited
from trees.context import Goal, GoalSource


def _targets(points):
    n = len(points)
    return FrontierTargets(
        np.array(points, dtype=np.float64).reshape(-1, 2), np.zeros(n, np.int64), np.ones(n, np.int64)
    )


def test_a_frontier_still_there_after_the_visit_is_blacklisted(make_ctx) -> None:
    ctx = make_ctx()
    bb = py_trees.blackboard.Blackboard
    bb.set(ctx.keys.goal, Goal((3.0, 3.0), GoalSource.FRONTIER))
    bb.set(ctx.keys.frontier_targets, _targets([(3.4, 3.0), (8.0, 8.0)]))
    leaf = MarkGoalVisited(ctx, radius_m=1.0)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    assert ctx.blacklist.blocked(np.array([[3.0, 3.0], [8.0, 8.0]]), 0.0).tolist() == [True, False]


def test_a_resolved_frontier_and_other_goals_are_left_alone(make_ctx) -> None:
    ctx = make_ctx()
    bb = py_trees.blackboard.Blackboard
    bb.set(ctx.keys.frontier_targets, _targets([(8.0, 8.0)]))
    leaf = MarkGoalVisited(ctx, radius_m=1.0)
    for goal in (Goal((3.0, 3.0), GoalSource.FRONTIER), Goal((8.0, 8.0), GoalSource.OBJECT)):
        bb.set(ctx.keys.goal, goal)
        leaf.tick_once()
        assert leaf.status == Status.SUCCESS
    assert ctx.blacklist.entries == []
