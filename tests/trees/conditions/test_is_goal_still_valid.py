import numpy as np
import py_trees
from py_trees.common import Status

from skills.frontiers import FrontierTargets
from trees.conditions.is_goal_still_valid import IsGoalStillValid
from trees.context import Goal, GoalSource


def _targets(points):
    n = len(points)
    return FrontierTargets(
        np.array(points, dtype=np.float64).reshape(-1, 2), np.zeros(n, np.int64), np.ones(n, np.int64)
    )


def test_table_of_cases(make_ctx) -> None:
    ctx = make_ctx()
    bb = py_trees.blackboard.Blackboard
    leaf = IsGoalStillValid(ctx, radius_m=1.0)
    cases = [
        (None, [(3.0, 3.0)], Status.FAILURE),
        (Goal((3.0, 3.0), GoalSource.FRONTIER), [(3.5, 3.5)], Status.SUCCESS),
        (Goal((3.0, 3.0), GoalSource.FRONTIER), [(5.0, 5.0)], Status.FAILURE),
        (Goal((3.0, 3.0), GoalSource.FRONTIER), [], Status.FAILURE),
        (Goal((3.0, 3.0), GoalSource.OBJECT), [], Status.SUCCESS),
    ]
    for goal, points, expected in cases:
        if goal is None:
            bb.unset(ctx.keys.goal)
        else:
            bb.set(ctx.keys.goal, goal)
        bb.set(ctx.keys.frontier_targets, _targets(points))
        leaf.tick_once()
        assert leaf.status == expected, (goal, points)
