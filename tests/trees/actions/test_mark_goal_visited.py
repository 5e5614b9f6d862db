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


def test_a_reached_instance_point_and_its_neighbours_are_retired(make_ctx) -> None:
    from memory.images import ImageMemory
    from memory.scene_graph import SceneGraph
    from skills.instances import Detection, InstancePool, RetireReason
    from skills.scoring import VLScoreBook
    from trees.semantic import SemanticMemory

    ctx = make_ctx()
    events = []
    ctx.emit = lambda event, /, **data: events.append((event, data))
    pool = InstancePool()
    pool.add([Detection(3.0, 3.0, 0.9, "first aid kit"), Detection(3.6, 3.0, 0.8, "medical kit")], 0.0)
    pool.add([Detection(8.0, 8.0, 0.9, "first aid kit")], 0.0)
    grid = ctx.grid
    ctx.semantic = SemanticMemory(
        None, SceneGraph(), pool, VLScoreBook(grid.shape, grid.resolution, grid.origin), ImageMemory(None)
    )
    far = [p.id for p in pool.active() if p.xy[0] > 5.0]
    py_trees.blackboard.Blackboard.set(ctx.keys.goal, Goal((3.0, 3.0), GoalSource.INSTANCE))
    leaf = MarkGoalVisited(ctx, radius_m=1.0)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    # Both points by the goal are used up; the far one stays a goal for later.
    assert [p.id for p in pool.active()] == far
    assert {r.reason for r in pool.retired()} == {RetireReason.REACHED} and len(pool.retired()) == 2
    [(event, data)] = events
    assert event == "instances_retired" and data["reason"] == "reached" and len(data["points"]) == 2
    assert ctx.blacklist.entries == []
