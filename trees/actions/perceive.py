"""Perceive: run the detector on every new camera frame and fold the results into memory."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from py_trees.common import Status

from memory.types import CameraFrame, Pose2D
from skills.frontiers import FrontierTargets
from skills.instances import Detection as InstanceDetection
from skills.perception import Detection
from skills.scoring import wrap_angle
from trees.base import MissionBehaviour
from trees.context import MissionContext


@dataclass(frozen=True)
class PerceiveParams:
    """Parameters of the Perceive leaf.

    Attributes:
        vl_range_m: frontier points farther than this from the camera get no S_VL from a frame,
            metres (beyond it a frame says nothing reliable about them).
        min_seen_pixels: an object counts as seen (for failure analysis) with at least this many
            pixels in a segmentation buffer.
    """

    vl_range_m: float = 8.0
    min_seen_pixels: int = 20


class Perceive(MissionBehaviour):
    """For each camera frame not seen before: detect the current prompts, merge the detections into
    the scene graph (best views into the image memory), add instance points (IBTP), give newly
    seen frontier points their S_VL (eq. 3, assigned once), and fuse the frame into the value map.

    Always SUCCESS; with no prompts yet it only keeps track of frames.
    """

    def __init__(
        self, ctx: MissionContext, params: PerceiveParams | None = None, name: str = "Perceive"
    ) -> None:
        keys = ctx.keys
        super().__init__(name, ctx, reads=(keys.prompts, keys.frontier_targets))
        self.params = params or PerceiveParams()
        self._last_t: dict[str, float] = {}

    def update(self) -> Status:
        """Process the new frames of the latest observation."""
        obs = self.ctx.observation
        if obs is None:
            return Status.SUCCESS
        frames = [f for f in obs.cameras if self._last_t.get(f.name) != f.t]
        for frame in frames:
            self._last_t[frame.name] = frame.t
        prompts: list[str] = list(self.read(self.ctx.keys.prompts, default=[]) or [])
        if not frames:
            return Status.SUCCESS
        semantic = self.ctx.need_semantic()
        for frame in frames:
            self._note_seen(frame)
        if not prompts:
            self.feedback_message = "no prompts yet"
            return Status.SUCCESS
        pose = obs.pose
        found = 0
        for frame in frames:
            detections = semantic.detector.detect(frame, prompts)
            found += len(detections)
            semantic.graph.integrate(detections, pose, semantic.images.id_fn({frame.name: frame}, pose))
            semantic.instances.add(
                [
                    InstanceDetection(d.centre_xyz[0], d.centre_xyz[1], d.confidence, d.prompt)
                    for d in detections
                ],
                frame.t,
            )
            self._score_frontiers(frame, detections)
            if semantic.value_map is not None:
                value = max((d.confidence for d in detections), default=0.0)
                camera_pose = Pose2D(frame.position[0], frame.position[1], frame.yaw)
                semantic.value_map.update(camera_pose, value)
        self.feedback_message = (
            f"{len(frames)} frames, {found} detections, {len(semantic.graph.objects())} nodes"
        )
        return Status.SUCCESS

    def _score_frontiers(self, frame: CameraFrame, detections: list[Detection]) -> None:
        """Assign S_VL to the frontier points this camera covers, relative to its own axis."""
        targets: FrontierTargets | None = self.read(self.ctx.keys.frontier_targets)
        if targets is None or len(targets.points_xy) == 0:
            return
        regions = np.array(
            [
                [wrap_angle(d.region.bearing_rad - frame.yaw), d.region.sigma_rad, d.region.alpha]
                for d in detections
            ],
            dtype=np.float64,
        ).reshape(-1, 3)
        camera_pose = Pose2D(frame.position[0], frame.position[1], frame.yaw)
        self.ctx.need_semantic().vl_book.assign(
            targets.points_xy, camera_pose, regions, frame.intrinsics.hfov, max_range_m=self.params.vl_range_m
        )

    def _note_seen(self, frame: CameraFrame) -> None:
        ids, counts = np.unique(frame.segmentation, return_counts=True)
        seen = ids[(ids >= 0) & (counts >= self.params.min_seen_pixels)]
        self.ctx.need_semantic().seen_objects.update(int(i) for i in seen)
