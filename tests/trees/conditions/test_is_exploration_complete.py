import numpy as np
import py_trees
from py_trees.common import Status

from skills.frontiers import FrontierTargets
from trees.conditions.is_exploration_complete import IsExplorationComplete


def _targets(points):
    n = len(points)
    return FrontierTargets(
        np.array(points, dtype=np.float64).reshape(-1, 2), np.zeros(n, np.int64), np.ones(n, np.int64)
    )


def test_not_complete_before_any_frontier_map(make_ctx) -> None:
    ctx = make_ctx()
    leaf = IsExplorationComplete(ctx)
    leaf.tick_once()
    assert leaf.status == Status.FAILURE


def test_complete_when_every_target_is_gone_or_blacklisted(make_ctx) -> None:
    ctx = make_ctx()
    bb = py_trees.blackboard.Blackboard
    leaf = IsExplorationComplete(ctx)
    bb.set(ctx.keys.frontier_targets, _targets([(2.0, 2.0), (8.0, 8.0)]))
    leaf.tick_once()
    assert leaf.status == Status.FAILURE and leaf.feedback_message == "2 open targets"
    ctx.blacklist.add((2.0, 2.0), 0.0, "no path")
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    ctx.blacklist.add((8.0, 8.0), 0.0, "no path")
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    bb.set(ctx.keys.frontier_targets, _targets([]))
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
