"""The semantic side of a mission's memory: detector, scene graph, instance points, VL scores,
best-view images, the VLFM value map, and the reports made so far.

The executive builds one :class:`SemanticMemory` per mission; the perception leaf fills it and
the goal policies, conditions and go-to leaves read it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from memory.images import ImageMemory
from memory.scene_graph import SceneGraph
from skills.instances import InstancePool
from skills.perception import Detector
from skills.scoring import VLScoreBook
from skills.value_map import ValueMap


@dataclass(frozen=True)
class TargetReport:
    """One report of a target: what the robot said it found, where it stood, when.

    Attributes:
        target: the target's name in the plan.
        node_id: the scene-graph node reported.
        label: that node's label.
        object_xy: the node's estimated position, metres, map frame.
        robot_pose: ``(x, y, yaw)`` of the robot at the report, metres / radians, map frame.
        t: mission time of the report, seconds.
    """

    target: str
    node_id: str
    label: str
    object_xy: tuple[float, float]
    robot_pose: tuple[float, float, float]
    t: float


@dataclass
class SemanticMemory:
    """The mission's semantic memory (see module docstring).

    Attributes:
        detector: open-vocabulary detection on camera frames.
        graph: the 3-D scene graph of objects and rooms.
        instances: instance-based target points (IBTP).
        vl_book: S_VL of frontier points, assigned when first seen.
        images: best-view image memory.
        value_map: the VLFM value map (only the ``vlfm`` method uses it).
        reports: every report made, in order.
        seen_objects: ground-truth object indices that appeared in any segmentation buffer — kept
            for the benchmark's failure analysis only; no leaf reads it.
    """

    detector: Detector
    graph: SceneGraph
    instances: InstancePool
    vl_book: VLScoreBook
    images: ImageMemory
    value_map: ValueMap | None = None
    reports: list[TargetReport] = field(default_factory=list)
    seen_objects: set[int] = field(default_factory=set)

    def reported_targets(self) -> set[str]:
        """Names of the targets reported so far."""
        return {r.target for r in self.reports}
