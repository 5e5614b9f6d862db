"""The VL-Nav mission for the ROS 2 node: semantic memory, task planner and plan controller.

:class:`VlnavMissionFactory` is the node's :data:`~executive.ros.node.MissionFactory` for
``mission.kind: vlnav``. Per instruction it builds what ``executive.runner`` builds in simulation
(``build_plan_mission``: the robot explores while the first plan is computed, then the plan's
subtasks are swapped in by the ``PlanController`` until every target is reported), with:

- **the detector** (``perception.detector``): the in-process ``SimulatedDetector`` over the
  bridge's segmentation images when ``vlnav sim-ros`` provides the scene's object table on
  ``/sim/scene_objects``, or a :class:`~executive.ros.detections.TopicDetector` fed by an external
  detector node on ``/vlnav/detections``; either way the prompts of the moment are latched on
  ``/vlnav/prompts``;
- **the reasoner** (``reasoner.kind``): ``executive.reasoners.backends.make_reasoner`` with the
  endpoint/model options of the parameters, built once when the node starts so a bad option fails
  at once (the ``vlfm`` and ``frontier`` methods take the literal nouns instead);
- **the displays**: the subtask, the targets found, the scene-graph nodes (``/vlnav/candidates``)
  and one ``/vlnav/report`` message per reported target.

Subscriptions are made when the factory is built (the node's constructor), so a latched object
table or early detections are not missed.
"""

from __future__ import annotations

import json
import logging
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import py_trees
from rclpy.node import Node
from std_msgs.msg import String

from executive.controller import PlanController
from executive.methods import MethodSpec, get_method
from executive.plan import ExploreTask, GoToTask
from executive.planner import TaskPlanner
from executive.reasoners.protocol import Reasoner
from executive.ros import qos
from executive.ros.detections import DetectionMessageError, TopicDetector
from executive.ros.node import MissionTree
from executive.ros.params import NodeParams
from executive.ros.sim_topics import SceneObjectsError, scene_objects_from_json
from executive.runner import build_plan_mission
from memory.images import ImageMemory
from memory.scene_graph import SceneGraph
from sim.scenes import SceneObject
from skills.embeddings import Embedder
from skills.instances import InstancePool
from skills.perception import Detector
from skills.scoring import VLScoreBook
from skills.value_map import ValueMap
from trees.context import MissionContext
from trees.keys import peek
from trees.semantic import SemanticMemory

log = logging.getLogger(__name__)


class PerceptionUnavailableError(RuntimeError):
    """``perception.detector: simulated`` and the simulator's object table never arrived."""


class PromptsPublisher:
    """A ``TickObserver`` that latches the mission's prompts on ``/vlnav/prompts`` when they change."""

    def __init__(self, publisher: Any) -> None:
        self.publisher = publisher
        self._last: list[str] | None = None

    def on_tick(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> None:
        """Publish the prompts if they differ from the last ones published."""
        prompts = [str(p) for p in (peek(ctx.keys.prompts) or [])]
        if prompts != self._last:
            self._last = prompts
            self.publisher.publish(String(data=json.dumps(prompts)))

    def close(self) -> None:
        """Withdraw the prompts: the mission is over, nothing is wanted any more."""
        if self._last:
            self.publisher.publish(String(data="[]"))
        self._last = None


def describe_subtask(controller: PlanController) -> str:
    """The status's ``subtask``: ``planning``, ``explore <targets>`` or ``go_to <target> (<node>)``."""
    subtask = controller.subtask
    if isinstance(subtask, GoToTask):
        return f"go_to {subtask.target} ({subtask.node_id})"
    if isinstance(subtask, ExploreTask):
        return f"explore {', '.join(subtask.for_targets)}"
    return "planning"


def build_reasoner(params: NodeParams) -> Reasoner:
    """The reasoner ``params.reasoner`` names, from ``executive.reasoners.backends``.

    Falls back to the embedded reasoner (with a logged warning) only when the backends module
    itself is missing from this installation.

    Raises:
        executive.reasoners.backends.BackendConfigError: an unknown kind, a missing required option
            (base URL, model, model file), or a model file that does not exist.
    """
    r = params.reasoner
    try:
        from executive.reasoners.backends import make_reasoner
    except ImportError:
        log.warning(
            "executive.reasoners.backends is not available: using the embedded reasoner instead of %r",
            r.kind,
        )
        from executive.reasoners.embedded import EmbeddedReasoner

        return EmbeddedReasoner()
    log.info("building the %s reasoner", r.kind)
    return make_reasoner(r.kind, **r.backend_options())


class VlnavMissionFactory:
    """Builds a VL-Nav mission per instruction (see the module docstring).

    Args:
        params: the node's parameters (``mission``, ``perception``, ``reasoner``).
        node: the rclpy node to subscribe and publish on (the ``VlnavNode``'s).
        reasoner: the reasoner to plan with; ``None`` builds the one ``params.reasoner`` names
            (ignored by the literal-noun methods).
        embedder: text embeddings for the simulated detector; ``None``: the shared MiniLM,
            loaded on first use.

    Attributes:
        method: the mission method.
        reasoner: the reasoner every mission's task planner asks (``None`` for literal methods).
        scene_objects: the simulated scene's object table once received, else ``None``.
        topic_detector: the external detections' detector (its queue is cleared per mission).
    """

    def __init__(
        self,
        params: NodeParams,
        node: Node,
        reasoner: Reasoner | None = None,
        embedder: Embedder | None = None,
    ) -> None:
        self.params = params
        self.node = node
        self.method: MethodSpec = get_method(params.mission.method)
        if self.method.literal_targets:
            self.reasoner: Reasoner | None = None
            log.info(
                "method %s takes the instruction's literal nouns; reasoner.kind unused", self.method.name
            )
        else:
            self.reasoner = reasoner if reasoner is not None else build_reasoner(params)
        self._embedder = embedder
        self._lock = threading.Lock()
        self._scene_objects: tuple[SceneObject, ...] | None = None
        self._scene_event = threading.Event()
        p = params.perception
        self.topic_detector = TopicDetector(p.max_detection_age_s, p.match_tolerance_s)
        self.prompts_pub = node.create_publisher(String, p.prompts_topic, qos.latched_state_qos())
        node.create_subscription(String, p.detections_topic, self._on_detections, qos.operator_qos())
        if p.detector != "topic":
            node.create_subscription(String, p.scene_topic, self._on_scene_objects, qos.latched_state_qos())

    # ------------------------------------------------------------------ inputs
    @property
    def scene_objects(self) -> tuple[SceneObject, ...] | None:
        """The simulated scene's object table, ``None`` until received."""
        with self._lock:
            return self._scene_objects

    def _on_scene_objects(self, msg: String) -> None:
        try:
            name, objects = scene_objects_from_json(msg.data)
        except SceneObjectsError as exc:
            log.warning("dropping the scene object table: %s", exc)
            return
        with self._lock:
            self._scene_objects = objects
        self._scene_event.set()
        log.info("simulated scene %r: %d objects for the simulated detector", name, len(objects))

    def _on_detections(self, msg: String) -> None:
        try:
            self.topic_detector.receive(msg.data)
        except DetectionMessageError as exc:
            log.warning("dropping a /vlnav/detections message: %s", exc)

    # ------------------------------------------------------------------ the mission
    def detector(self) -> Detector:
        """The detector for a mission starting now (waits ``scene_wait_s`` for the object table).

        Raises:
            PerceptionUnavailableError: ``perception.detector: simulated`` and no object table arrived.
        """
        p = self.params.perception
        if p.detector == "topic":
            return self._topic()
        if self.scene_objects is None:
            self._scene_event.wait(p.scene_wait_s)
        objects = self.scene_objects
        if objects is None:
            if p.detector == "simulated":
                raise PerceptionUnavailableError(
                    f"perception.detector is 'simulated' but no object table arrived on {p.scene_topic} "
                    f"within {p.scene_wait_s:.1f} s: run `vlnav sim-ros` with its ground-truth perception"
                )
            log.info("no simulated scene on %s: detections come from %s", p.scene_topic, p.detections_topic)
            return self._topic()
        from sim.detector import SimulatedDetector

        embedder = self._embedder
        if embedder is None:
            from skills.embeddings import shared_embedder

            embedder = shared_embedder()
        log.info("simulated detector over %d scene objects", len(objects))
        return SimulatedDetector(objects, embedder, seed=p.seed)

    def _topic(self) -> TopicDetector:
        self.topic_detector.clear()
        return self.topic_detector

    def task_planner(self) -> TaskPlanner:
        """A fresh task planner for one mission."""
        if self.reasoner is None:
            from executive.reasoners.literal import LiteralReasoner

            literal = LiteralReasoner()
            return TaskPlanner(literal, fallback=literal)
        return TaskPlanner(self.reasoner)

    def __call__(self, ctx: MissionContext, instruction: str) -> MissionTree:
        """The mission for ``instruction``: semantic memory, planner, controller, displays."""
        p = self.params.perception
        detector = self.detector()
        # One folder per mission, named by its id (the blackboard namespace).
        mission_id = ctx.keys.namespace.strip("/") or "mission"
        images_dir = None if p.images_dir is None else Path(p.images_dir) / mission_id
        grid = ctx.grid
        ctx.semantic = SemanticMemory(
            detector=detector,
            graph=SceneGraph(),
            instances=InstancePool(),
            vl_book=VLScoreBook(grid.shape, grid.resolution, grid.origin),
            images=ImageMemory(images_dir, max_images=p.max_images),
            value_map=ValueMap(grid.shape, grid.resolution, grid.origin) if self.method.value_map else None,
        )
        worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="vlnav-reasoner")
        ctx.worker = worker
        planner = self.task_planner()
        root, controller = build_plan_mission(
            ctx, instruction, self.method, planner, worker, self.params.reasoner.latency_s
        )
        semantic = ctx.semantic

        def close() -> None:
            # A reasoner call still running is abandoned: its answer is no longer wanted.
            worker.shutdown(wait=False, cancel_futures=True)

        return MissionTree(
            root=root,
            subtask=lambda: describe_subtask(controller),
            targets_found=lambda: list(dict.fromkeys(r.target for r in semantic.reports)),
            candidates=lambda: scene_graph_candidates(semantic),
            controller=controller,
            provided_keys=(ctx.keys.prompts,),
            observers=(PromptsPublisher(self.prompts_pub),),
            target_reports=lambda: target_reports(semantic),
            details=lambda: mission_details(planner, controller, semantic),
            close=close,
        )


def scene_graph_candidates(semantic: SemanticMemory) -> list[tuple[float, float, str]]:
    """Every scene-graph object node as ``(x, y, "label confidence status")``, metres, map frame."""
    return [
        (node.xy[0], node.xy[1], f"{node.label} {node.confidence:.2f} {node.status.value}")
        for node in semantic.graph.objects()
    ]


def target_reports(semantic: SemanticMemory) -> list[dict[str, Any]]:
    """The reports made so far, as ``/vlnav/report`` target messages (without the mission fields)."""
    nodes = {n.node_id: n for n in semantic.graph.objects()}
    out = []
    for r in semantic.reports:
        node = nodes.get(r.node_id)
        out.append(
            {
                "type": "target",
                "target": r.target,
                "node_id": r.node_id,
                "label": r.label,
                "object_xy": [round(r.object_xy[0], 3), round(r.object_xy[1], 3)],
                "robot_pose": [round(v, 3) for v in r.robot_pose],
                "t": round(r.t, 3),
                "confidence": None if node is None else round(node.confidence, 3),
                "caption": "" if node is None else node.caption,
            }
        )
    return out


def mission_details(
    planner: TaskPlanner, controller: PlanController, semantic: SemanticMemory
) -> dict[str, Any]:
    """Fields the final ``/vlnav/report`` adds for a VL-Nav mission."""
    plan = controller.plan
    return {
        "targets": [t.name for t in plan.targets] if plan is not None else [],
        "reports": target_reports(semantic),
        "reasoner_calls": len(planner.calls),
        "reasoner_fallbacks": planner.fallback_count,
        "replans": controller.replans,
        "subtree_swaps": controller.swaps,
        "scene_graph_nodes": len(semantic.graph.objects()),
    }


__all__ = [
    "PerceptionUnavailableError",
    "PromptsPublisher",
    "VlnavMissionFactory",
    "build_reasoner",
    "describe_subtask",
    "mission_details",
    "scene_graph_candidates",
    "target_reports",
]
