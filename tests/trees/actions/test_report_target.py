"""ReportTarget: report the verified node, only from beside it."""

import dataclasses

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from memory.scene_graph import ObjectStatus, SceneGraph
from memory.types import Pose2D
from skills.approach import ApproachParams
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import VerificationOutcome, VerificationResult
from trees.actions.report_target import ReportTarget
from trees.semantic import SemanticMemory, TargetReport

OBJECT_XY = (2.0, 1.0)


def _setup(make_ctx, pose, seen_from=None, fresh=False):
    ctx = make_ctx(pose=pose)
    events = []
    ctx.emit = lambda event, /, **data: events.append((event, data))
    grid = ctx.grid
    graph = SceneGraph()
    det = Detection(
        "umbrella",
        0.8,
        (0, 0, 4, 4),
        16,
        (*OBJECT_XY, 0.5),
        1.0,
        DetectionRegion(0.0, 0.1, 0.8),
        "front",
        0.0,
    )
    graph.integrate([det], seen_from or pose)
    graph.set_status("obj_1", ObjectStatus.VERIFIED)
    if not fresh:
        ctx.clock.sleep(5.0)  # the detection is old: only the map can tell what is in sight
    images = ImageMemory(None)
    images.offer("obj_1", np.zeros((8, 8, 3), dtype=np.uint8), (0, 0, 4, 4), pose, 0.8)
    ctx.semantic = SemanticMemory(
        None, graph, InstancePool(), VLScoreBook(grid.shape, grid.resolution, grid.origin), images
    )
    return ctx, events


def _verify(ctx, node_id="obj_1"):
    py_trees.blackboard.Blackboard.set(
        ctx.keys.verified, VerificationResult(VerificationOutcome.VERIFIED, node_id=node_id)
    )


def test_reports_the_verified_node_from_within_the_radius(make_ctx) -> None:
    ctx, events = _setup(make_ctx, Pose2D(1.0, 1.0, 0.25), fresh=True)
    ctx.clock.sleep(7.5)
    _verify(ctx)
    leaf = ReportTarget(ctx, "umbrella", report_radius_m=1.0)  # exactly 1.0 m away: allowed
    assert leaf.name == "ReportTarget:umbrella"
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    semantic = ctx.semantic
    assert semantic.reports == [
        TargetReport("umbrella", "obj_1", "umbrella", OBJECT_XY, (1.0, 1.0, 0.25), 7.5)
    ]
    assert semantic.reported_targets() == {"umbrella"}
    node = semantic.graph.object("obj_1")
    assert node.status == ObjectStatus.REPORTED
    assert semantic.images.status("obj_1") == "reported"
    assert events == [
        (
            "target_reported",
            {
                "target": "umbrella",
                "node": "obj_1",
                "label": "umbrella",
                "object_xy": [2.0, 1.0],
                "robot_pose": [1.0, 1.0, 0.25],
            },
        )
    ]


def test_too_far_fails_and_reports_nothing(make_ctx) -> None:
    ctx, events = _setup(make_ctx, Pose2D(0.5, 1.0, 0.0))  # 1.5 m from the object
    _verify(ctx)
    leaf = ReportTarget(ctx, "umbrella")  # 1.3 m by default
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    assert leaf.feedback_message == "1.5 m from umbrella: too far to report"
    assert ctx.semantic.reports == [] and events == []
    assert ctx.semantic.graph.object("obj_1").status == ObjectStatus.VERIFIED


@pytest.mark.parametrize("verified", [None, VerificationResult(VerificationOutcome.NONE_MATCHED)])
def test_nothing_verified_fails(make_ctx, verified) -> None:
    ctx, events = _setup(make_ctx, Pose2D(1.5, 1.0, 0.0))
    if verified is not None:
        py_trees.blackboard.Blackboard.set(ctx.keys.verified, verified)
    leaf = ReportTarget(ctx, "umbrella")
    leaf.tick_once()
    assert leaf.status == Status.FAILURE and leaf.feedback_message == "nothing verified to report"
    assert ctx.semantic.reports == [] and events == []


@pytest.mark.parametrize(
    "wall_rows",
    [slice(0, 30), slice(9, 12)],  # a wall across the line; a jamb ending on it
)
def test_an_object_behind_a_wall_on_the_map_is_not_reported(make_ctx, wall_rows) -> None:
    ctx, events = _setup(make_ctx, Pose2D(1.0, 1.0, 0.0))  # 1 m west of the object, both on row 10
    ctx.grid.state[wall_rows, 15] = OCCUPIED  # column 15: x = 1.5 m
    _verify(ctx)
    leaf = ReportTarget(ctx, "umbrella")
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    assert leaf.feedback_message == "umbrella is not in line of sight on the map: not reported"
    assert ctx.semantic.reports == [] and events == []
    # With the wall gone the same stand reports it.
    ctx.grid.state[:, 15] = FREE
    leaf = ReportTarget(ctx, "umbrella")
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS and len(ctx.semantic.reports) == 1


@pytest.mark.parametrize("support_radius_m, reported", [(0.7, True), (0.0, False)])
def test_an_object_on_a_table_is_reported_over_the_table_edge(make_ctx, support_radius_m, reported) -> None:
    ctx, _ = _setup(make_ctx, Pose2D(1.0, 1.0, 0.0))  # 1 m west of the object, both on row 10
    # A table at x 1.5..2.6 m, y 0.5..1.6 m: the LiDAR saw its edge, never its top; the object is
    # 0.5 m in from the west edge, which hides it on the map unless the support is looked over.
    state = ctx.grid.state
    state[5:17, 15:27] = OCCUPIED
    state[6:16, 16:26] = UNKNOWN
    _verify(ctx)
    leaf = ReportTarget(
        ctx, "umbrella", sight=ApproachParams(sight_margin_m=0.0, support_radius_m=support_radius_m)
    )
    leaf.tick_once()
    assert (leaf.status == Status.SUCCESS) is reported
    assert len(ctx.semantic.reports) == int(reported)


def test_the_support_is_looked_over_only_from_the_side_the_object_was_seen_from(make_ctx) -> None:
    # Seen from (1.0, 1.0) (west); the robot now stands east of the table, 1 m from the object,
    # on the far side of it: the table edge there is a wall as far as the map can tell.
    ctx, _ = _setup(make_ctx, Pose2D(3.0, 1.0, 3.14), seen_from=Pose2D(1.0, 1.0, 0.0))
    state = ctx.grid.state
    state[5:17, 15:27] = OCCUPIED
    state[6:16, 16:26] = UNKNOWN
    _verify(ctx)
    leaf = ReportTarget(ctx, "umbrella")
    leaf.tick_once()
    assert leaf.status == Status.FAILURE and ctx.semantic.reports == []


def _seen_again_from(ctx, pose):
    """A weaker detection of the object now from ``pose`` (the best view stays where it was)."""
    det = Detection(
        "umbrella", 0.5, (0, 0, 4, 4), 16, (*OBJECT_XY, 0.5), 1.0, DetectionRegion(0.0, 0.1, 0.5),
        "rear", ctx.clock.now(),
    )
    ctx.semantic.graph.integrate([det], pose)
    node = ctx.semantic.graph.object("obj_1")
    assert node.best_pose.x == 1.0 and node.last_seen_pose == pose


def _table(ctx):
    state = ctx.grid.state
    state[5:17, 15:27] = OCCUPIED
    state[6:16, 16:26] = UNKNOWN


def test_a_fresh_detection_from_where_the_robot_stands_settles_the_sight_test(make_ctx) -> None:
    # As in the test above the robot stands on the far side of the table from where the object
    # was seen best, but a camera detected it from right here just now: the cameras see what the
    # 2D map cannot tell.
    here = Pose2D(3.0, 1.0, 3.14)
    ctx, _ = _setup(make_ctx, here, seen_from=Pose2D(1.0, 1.0, 0.0))
    _table(ctx)
    _seen_again_from(ctx, here)
    _verify(ctx)
    ctx.clock.sleep(0.8)
    leaf = ReportTarget(ctx, "umbrella")
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS and len(ctx.semantic.reports) == 1


@pytest.mark.parametrize("wait_s, moved_m", [(1.5, 0.0), (0.5, 0.4)])
def test_a_stale_or_distant_detection_does_not(make_ctx, wait_s, moved_m) -> None:
    here = Pose2D(3.0, 1.0, 3.14)
    ctx, _ = _setup(make_ctx, here, seen_from=Pose2D(1.0, 1.0, 0.0))
    _table(ctx)
    _seen_again_from(ctx, here)
    _verify(ctx)
    ctx.clock.sleep(wait_s)
    ctx.observation = dataclasses.replace(ctx.observation, pose=Pose2D(3.0, 1.0 + moved_m, 3.14))
    leaf = ReportTarget(ctx, "umbrella")
    leaf.tick_once()
    assert leaf.status == Status.FAILURE and ctx.semantic.reports == []
