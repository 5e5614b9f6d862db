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


def test_a_frontier_that_vanishes_twice_at_the_same_place_is_blacklisted(make_ctx) -> None:
    ctx = make_ctx()
    bb = py_trees.blackboard.Blackboard
    leaf = IsGoalStillValid(ctx, radius_m=1.0)
    flicker = Goal((3.0, 3.0), GoalSource.FRONTIER)
    bb.set(ctx.keys.goal, flicker)
    for _round_trip in range(2):
        bb.set(ctx.keys.frontier_targets, _targets([(3.2, 3.0)]))  # seen from afar: a frontier
        leaf.tick_once()
        assert leaf.status == Status.SUCCESS
        assert not ctx.blacklist.blocked([(3.0, 3.0)]).any()
        bb.set(ctx.keys.frontier_targets, _targets([(9.0, 9.0)]))  # close by: gone
        leaf.tick_once()
        assert leaf.status == Status.FAILURE
    assert ctx.blacklist.blocked([(3.0, 3.0)]).all()
    assert not ctx.blacklist.blocked([(9.0, 9.0)]).any()


def test_a_resolved_frontier_is_not_blacklisted_by_one_vanishing(make_ctx) -> None:
    ctx = make_ctx()
    bb = py_trees.blackboard.Blackboard
    leaf = IsGoalStillValid(ctx, radius_m=1.0)
    bb.set(ctx.keys.goal, Goal((3.0, 3.0), GoalSource.FRONTIER))
    bb.set(ctx.keys.frontier_targets, _targets([]))
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    assert not ctx.blacklist.blocked([(3.0, 3.0)]).any()
