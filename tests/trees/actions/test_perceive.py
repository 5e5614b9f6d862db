"""Perceive, tick by tick: new frames only, detections into the memory, S_VL once, value map."""

import math

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.scene_graph import SceneGraph
from memory.types import CameraFrame, CameraIntrinsics, Observation, Pose2D
from skills.frontiers import FrontierTargets
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.value_map import ValueMap
from trees.actions.perceive import Perceive
from trees.base import LeafError
from trees.fakes import empty_scan
from trees.semantic import SemanticMemory

# 16 x 16 pixels, fx = 8: a 90 degree horizontal field of view.
INTRINSICS = CameraIntrinsics(width=16, height=16, fx=8.0, fy=8.0, cx=8.0, cy=8.0)


class ScriptedDetector:
    """Answers each frame ``(name, t)`` from a table; records every call."""

    def __init__(self, answers=None):
        self.answers = answers or {}
        self.calls = []

    def detect(self, frame, prompts):
        self.calls.append((frame.name, frame.t, list(prompts)))
        return list(self.answers.get((frame.name, frame.t), []))


def _frame(name="front", t=0.0, position=(1.0, 1.0, 0.5), yaw=0.0, segmentation=None):
    seg = np.full((16, 16), -1, dtype=np.int32) if segmentation is None else segmentation
    return CameraFrame(
        name=name,
        t=t,
        rgb=np.zeros((16, 16, 3), dtype=np.uint8),
        depth=np.ones((16, 16), dtype=np.float32),
        segmentation=seg,
        intrinsics=INTRINSICS,
        position=position,
        yaw=yaw,
    )


def _det(prompt, confidence, xyz, frame, bbox=(4, 4, 8, 8), bearing=0.0, alpha=None):
    return Detection(
        prompt=prompt,
        confidence=confidence,
        bbox=bbox,
        pixel_count=16,
        centre_xyz=xyz,
        distance_m=3.0,
        region=DetectionRegion(bearing, 0.1, confidence if alpha is None else alpha),
        camera=frame.name,
        t=frame.t,
    )


def _with_semantic(ctx, detector, value_map=False):
    grid = ctx.grid
    ctx.semantic = SemanticMemory(
        detector=detector,
        graph=SceneGraph(),
        instances=InstancePool(),
        vl_book=VLScoreBook(grid.shape, grid.resolution, grid.origin),
        images=ImageMemory(None),
        value_map=ValueMap(grid.shape, grid.resolution, grid.origin) if value_map else None,
    )
    return ctx.semantic


def _observe(ctx, *frames, pose=None):
    pose = pose or Pose2D(1.0, 1.0, 0.0)
    ctx.observation = Observation(
        t=frames[0].t if frames else 0.0, pose=pose, scan=empty_scan(), cameras=frames
    )


def _set(key, value):
    py_trees.blackboard.Blackboard.set(key, value)


def _targets(points):
    n = len(points)
    return FrontierTargets(np.array(points, dtype=np.float64), np.zeros(n, np.int64), np.ones(n, np.int64))


def test_no_camera_frame_is_success_without_touching_the_memory(make_ctx) -> None:
    ctx = make_ctx()  # no semantic memory at all: a frame-less tick must not need it
    leaf = Perceive(ctx)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS


def test_frames_without_prompts_only_note_the_objects_seen(make_ctx) -> None:
    ctx = make_ctx()
    detector = ScriptedDetector()
    semantic = _with_semantic(ctx, detector)
    seg = np.full((16, 16), -1, dtype=np.int32)
    seg[0:5, 0:6] = 2  # 30 pixels: seen
    seg[10:12, 10:15] = 5  # 10 pixels: under min_seen_pixels (20)
    _observe(ctx, _frame(segmentation=seg))
    leaf = Perceive(ctx)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    assert leaf.feedback_message == "no prompts yet"
    assert semantic.seen_objects == {2}
    assert detector.calls == []


def test_each_frame_is_detected_once_and_every_camera_is_used(make_ctx) -> None:
    ctx = make_ctx()
    detector = ScriptedDetector()
    _with_semantic(ctx, detector)
    _set(ctx.keys.prompts, ["umbrella", "brolly"])
    leaf = Perceive(ctx)
    front, left = _frame("front", 0.0), _frame("left", 0.0, yaw=math.pi / 2)
    _observe(ctx, front, left)
    leaf.tick_once()
    leaf.tick_once()  # the same frames again: nothing new
    _observe(ctx, _frame("front", 0.5), left)  # only the front camera has a new frame
    leaf.tick_once()
    assert detector.calls == [
        ("front", 0.0, ["umbrella", "brolly"]),
        ("left", 0.0, ["umbrella", "brolly"]),
        ("front", 0.5, ["umbrella", "brolly"]),
    ]


def test_detections_become_nodes_best_views_and_instance_points(make_ctx) -> None:
    ctx = make_ctx()
    frame = _frame()
    strong = _det("umbrella", 0.9, (4.0, 1.0, 0.5), frame)
    weak = _det("umbrella", 0.3, (2.0, 3.0, 0.2), frame, bbox=(10, 10, 14, 14))
    semantic = _with_semantic(ctx, ScriptedDetector({("front", 0.0): [strong, weak]}))
    _set(ctx.keys.prompts, ["umbrella"])
    _observe(ctx, frame, pose=Pose2D(1.0, 1.0, 0.1))
    leaf = Perceive(ctx)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    assert leaf.feedback_message == "1 frames, 2 detections, 2 nodes"
    nodes = {n.node_id: n for n in semantic.graph.objects()}
    assert set(nodes) == {"obj_1", "obj_2"}
    best = nodes["obj_1"]  # the stronger observation is associated first
    assert best.label == "umbrella" and best.centroid == (4.0, 1.0, 0.5)
    assert best.best_pose == Pose2D(1.0, 1.0, 0.1)
    assert best.best_image_id == "obj_1_best" and "obj_1" in semantic.images
    # Only the detection above tau_det (0.4) becomes an instance point.
    points = semantic.instances.active()
    assert [(p.xy, p.confidence, p.label) for p in points] == [((4.0, 1.0), 0.9, "umbrella")]


def test_frontier_points_in_view_get_s_vl_once(make_ctx) -> None:
    ctx = make_ctx()
    first, second = _frame(t=0.0), _frame(t=0.5)
    detector = ScriptedDetector(
        {
            ("front", 0.0): [_det("umbrella", 0.8, (4.0, 1.0, 0.5), first)],
            ("front", 0.5): [_det("umbrella", 0.1, (4.0, 1.0, 0.5), second)],
        }
    )
    semantic = _with_semantic(ctx, detector)
    on_axis = (4.0, 1.0)
    off_axis = (1.0 + 3.0 * math.cos(0.2), 1.0 + 3.0 * math.sin(0.2))  # 0.2 rad left of the axis
    beside = (1.0, 4.0)  # 90 degrees off: outside the 90 degree field of view
    too_far = (9.5, 1.0)  # 8.5 m: beyond vl_range_m (8 m)
    points = [on_axis, off_axis, beside, too_far]
    _set(ctx.keys.prompts, ["umbrella"])
    _set(ctx.keys.frontier_targets, _targets(points))
    leaf = Perceive(ctx)
    _observe(ctx, first)
    leaf.tick_once()
    # Eq. 3 with mu = 0, sigma = 0.1, alpha = 0.8, times eq. 4's cos^2(dtheta / (fov/2) * pi/2).
    expected_off = 0.8 * math.exp(-0.5 * (0.2 / 0.1) ** 2) * math.cos(0.2 / (math.pi / 4) * math.pi / 2) ** 2
    assert semantic.vl_book.assigned(points).tolist() == [True, True, False, False]
    np.testing.assert_allclose(semantic.vl_book.lookup(points), [0.8, expected_off, 0.0, 0.0], rtol=1e-6)
    _observe(ctx, second)  # a later, weaker view does not overwrite the first scores
    leaf.tick_once()
    np.testing.assert_allclose(semantic.vl_book.lookup(points)[:2], [0.8, expected_off], rtol=1e-6)


def test_vl_scores_are_relative_to_the_camera_not_the_robot(make_ctx) -> None:
    ctx = make_ctx()
    # A left-looking camera on a robot heading +x: its detection straight ahead (bearing pi/2).
    frame = _frame(yaw=math.pi / 2)
    semantic = _with_semantic(
        ctx,
        ScriptedDetector(
            {("front", 0.0): [_det("umbrella", 0.6, (1.0, 4.0, 0.5), frame, bearing=math.pi / 2)]}
        ),
    )
    points = [(1.0, 4.0), (4.0, 1.0)]
    _set(ctx.keys.prompts, ["umbrella"])
    _set(ctx.keys.frontier_targets, _targets(points))
    _observe(ctx, frame, pose=Pose2D(1.0, 1.0, 0.0))
    Perceive(ctx).tick_once()
    assert semantic.vl_book.assigned(points).tolist() == [True, False]
    assert semantic.vl_book.lookup(points)[0] == pytest.approx(0.6, rel=1e-6)


def test_value_map_fuses_the_frames_best_confidence(make_ctx) -> None:
    ctx = make_ctx()
    camera = (1.05, 1.05, 0.5)
    first, second = _frame(t=0.0, position=camera), _frame(t=0.5, position=camera)
    detector = ScriptedDetector(
        {
            ("front", 0.0): [
                _det("umbrella", 0.3, (3.0, 1.0, 0.5), first),
                _det("brolly", 0.7, (3.0, 1.2, 0.5), first, bbox=(0, 0, 3, 3)),
            ]
        }
    )
    semantic = _with_semantic(ctx, detector, value_map=True)
    _set(ctx.keys.prompts, ["umbrella", "brolly"])
    leaf = Perceive(ctx)
    ahead, behind = (3.05, 1.05), (0.05, 1.05)
    _observe(ctx, first)
    leaf.tick_once()
    np.testing.assert_allclose(semantic.value_map.value_at([ahead, behind]), [0.7, 0.0])
    _observe(ctx, second)  # nothing detected: the same view fuses a 0 with equal confidence
    leaf.tick_once()
    np.testing.assert_allclose(semantic.value_map.value_at([ahead, behind]), [0.35, 0.0])


def test_a_frame_without_semantic_memory_fails_loudly(make_ctx) -> None:
    ctx = make_ctx()
    _observe(ctx, _frame())
    leaf = Perceive(ctx, name="Perceive")
    with pytest.raises(LeafError, match="semantic memory"):
        leaf.tick_once()
