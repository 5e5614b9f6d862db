"""The VL-Nav mission factory of the ROS node: detector choice, reasoner choice, displays, and a whole
mission in-process over loopback DDS with an external detector node on ``/vlnav/detections``."""

from __future__ import annotations

import json
import logging
import math
import sys
import threading
import time
from collections.abc import Iterator
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from executive.plan import ExploreTask, GoToTask
from executive.reasoners.backends import BackendConfigError
from executive.reasoners.literal import LiteralReasoner
from executive.ros import conversions as conv
from executive.ros import qos
from executive.ros.detections import TopicDetector
from executive.ros.node import CANDIDATES_TOPIC, REPORT_TOPIC, VlnavNode, exploration_mission
from executive.ros.params import (
    CameraParams,
    MissionParams,
    NodeParams,
    PerceptionParams,
    ReasonerParams,
    RosRobotParams,
)
from executive.ros.sim_topics import SCENE_OBJECTS_TOPIC, scene_objects_to_json
from executive.ros.vlnav_mission import (
    PerceptionUnavailableError,
    VlnavMissionFactory,
    build_reasoner,
    describe_subtask,
    scene_graph_candidates,
    target_reports,
)
from memory.scene_graph import SceneGraph
from memory.types import CameraIntrinsics, Pose2D
from sim.detector import SimulatedDetector
from sim.scenes import SceneObject
from skills.embeddings import HashingEmbedder
from skills.perception import Detection, DetectionRegion
from tests.executive.ros.conftest import wait_until
from tests.executive.ros.test_node import FakeBase, Operator
from trees.fakes import GridLidar
from trees.semantic import TargetReport

UMBRELLA_XYZ = (6.8, 1.5, 0.45)  # at the far end of the corridor: found by exploring
SEEN_WITHIN_M = 2.5
CAMERA = CameraParams("front", "/cam/color", "/cam/depth", "/cam/info", forward_m=0.2, height_m=0.5)
INTRINSICS = CameraIntrinsics(width=8, height=6, fx=4.0, fy=4.0, cx=4.0, cy=3.0)


def _params(**perception: Any) -> NodeParams:
    return NodeParams(
        robot=RosRobotParams(
            stale_pose_s=0.5, stale_scan_s=0.5, startup_timeout_s=3.0, republish_hz=10.0, cameras=(CAMERA,)
        ),
        mission=MissionParams(
            kind="vlnav",
            method="frontier",  # literal nouns: no language model to load
            bounds=(0.0, 0.0, 8.0, 3.0),
            margin_m=0.5,
            robot_radius_m=0.2,
            time_limit_s=60.0,
        ),
        perception=PerceptionParams(**{"detector": "topic", "scene_wait_s": 0.0, **perception}),
    )


def _corridor() -> np.ndarray:
    """An 8 m x 3 m walled corridor, 5 cm cells."""
    truth = np.zeros((60, 160), dtype=bool)
    truth[:2, :] = truth[-2:, :] = truth[:, :2] = truth[:, -2:] = True
    return truth


class CameraBase(FakeBase):
    """The fake base of ``test_node`` in a corridor, with a tiny forward RGB-D camera at 5 Hz (wall time)."""

    def __init__(self, node: Node) -> None:
        super().__init__(node)
        self.lidar = GridLidar(_corridor(), 0.05, beams=180, max_range=2.5)
        self.color_pub = node.create_publisher(Image, CAMERA.color_topic, qos.bridge_sensor_qos())
        self.depth_pub = node.create_publisher(Image, CAMERA.depth_topic, qos.bridge_sensor_qos())
        self.info_pub = node.create_publisher(CameraInfo, CAMERA.info_topic, qos.bridge_sensor_qos())
        node.create_timer(0.2, self._camera)

    def _camera(self) -> None:
        if not self.publishing:
            return
        t = self.node.get_clock().now().nanoseconds * 1e-9
        self.odom_pub.publish(conv.pose_to_odometry(self.pose, t))  # the pose at the image's stamp
        self.info_pub.publish(conv.camera_info_to_msg(INTRINSICS, t, "front_optical"))
        self.color_pub.publish(conv.rgb_to_msg(np.full((6, 8, 3), 40, dtype=np.uint8), t, "front_optical"))
        self.depth_pub.publish(conv.depth_to_msg(np.full((6, 8), 2.0, dtype=np.float32), t, "front_optical"))


class ExternalDetector:
    """A detector node: sees the umbrella in every image taken near it, once asked for it."""

    def __init__(self, node: Node, base: FakeBase) -> None:
        self.base = base
        self.prompts: list[list[str]] = []
        self.sent = 0
        self.pub = node.create_publisher(String, "/vlnav/detections", qos.operator_qos())
        node.create_subscription(
            String,
            "/vlnav/prompts",
            lambda m: self.prompts.append(json.loads(m.data)),
            qos.latched_state_qos(),
        )
        node.create_subscription(Image, CAMERA.color_topic, self._on_image, qos.sensor_qos())

    def _on_image(self, msg: Image) -> None:
        near = math.dist((self.base.pose.x, self.base.pose.y), UMBRELLA_XYZ[:2]) < SEEN_WITHIN_M
        if not (self.prompts and "umbrella" in self.prompts[-1] and near):
            return
        detection = {
            "prompt": "umbrella",
            "label": "umbrella",
            "confidence": 0.9,
            "centre_xyz": list(UMBRELLA_XYZ),
            "caption": "black umbrella (folding), about 0.90 m tall",
        }
        t = conv.time_from_msg(msg.header.stamp)
        self.pub.publish(String(data=json.dumps({"camera": "front", "t": t, "detections": [detection]})))
        self.sent += 1


@pytest.fixture
def side_nodes(ros_context: Context) -> Iterator[Any]:
    nodes: list[Node] = []
    executor = SingleThreadedExecutor(context=ros_context)
    thread = threading.Thread(target=executor.spin, daemon=True)

    def make(name: str) -> Node:
        node = rclpy.create_node(name, context=ros_context)
        nodes.append(node)
        executor.add_node(node)
        if not thread.is_alive():
            thread.start()
        return node

    yield make
    executor.shutdown(timeout_sec=1.0)
    thread.join(timeout=2.0)
    for node in nodes:
        node.destroy_node()


def test_an_instruction_runs_the_vlnav_mission_with_an_external_detector(ros_context, side_nodes) -> None:
    vlnav = VlnavNode(_params(), context=ros_context)
    try:
        assert isinstance(vlnav.factory, VlnavMissionFactory)
        vlnav.start()
        base = CameraBase(side_nodes("fake_base"))
        detector = ExternalDetector(side_nodes("fake_detector"), base)
        operator_node = side_nodes("operator")
        operator = Operator(operator_node)
        candidates: list[MarkerArray] = []
        operator_node.create_subscription(MarkerArray, CANDIDATES_TOPIC, candidates.append, qos.display_qos())
        reports: list[dict[str, Any]] = []  # keep last 20: the target report and the mission's, both
        operator_node.create_subscription(
            String, REPORT_TOPIC, lambda m: reports.append(json.loads(m.data)), qos.report_qos()
        )
        operator.instruct("Find the umbrella.")
        assert wait_until(lambda: operator.state in ("succeeded", "failed", "timed_out"), 40.0), (
            operator.statuses
        )
        final = operator.statuses[-1]
        assert final["state"] == "succeeded", (final, detector.sent)
        assert final["targets_found"] == ["umbrella"]
        assert detector.prompts[0] == [] or "umbrella" in detector.prompts[0]
        assert ["umbrella"] in detector.prompts and detector.sent >= 1
        assert wait_until(lambda: any(r["type"] == "mission" for r in reports))
        targets = [r for r in reports if r["type"] == "target"]
        assert [(r["target"], r["label"]) for r in targets] == [("umbrella", "umbrella")]
        assert targets[0]["object_xy"] == pytest.approx(list(UMBRELLA_XYZ[:2]), abs=0.05)
        assert targets[0]["caption"].startswith("black umbrella")
        mission = reports[-1]
        assert mission["type"] == "mission" and mission["targets"] == ["umbrella"]
        assert mission["reasoner_calls"] >= 2 and mission["scene_graph_nodes"] == 1
        assert any((s.get("subtask") or "").startswith("go_to umbrella") for s in operator.statuses)
        labelled = [m.text for array in candidates for m in array.markers if m.text]
        assert any(text.startswith("umbrella 0.90") for text in labelled)
        # The mission over, the prompts are withdrawn for the detector.
        assert wait_until(lambda: detector.prompts[-1] == [])
    finally:
        vlnav.close(timeout_s=5.0)


def test_the_mission_kind_picks_the_factory(ros_context) -> None:
    explore = NodeParams(mission=MissionParams(kind="exploration"))
    node = VlnavNode(explore, context=ros_context)
    try:
        assert node.factory is exploration_mission
    finally:
        node.close()


# ---------------------------------------------------------------------------- the factory's parts


@pytest.fixture
def plain_node(ros_context: Context) -> Iterator[Node]:
    node = rclpy.create_node("factory_host", context=ros_context)
    yield node
    node.destroy_node()


def test_detector_choice_auto_topic_and_simulated(plain_node, ros_context) -> None:
    auto = VlnavMissionFactory(_params(detector="auto"), plain_node)
    assert isinstance(auto.detector(), TopicDetector)  # no object table: external detections
    with pytest.raises(PerceptionUnavailableError, match="no object table arrived on /sim/scene_objects"):
        VlnavMissionFactory(_params(detector="simulated"), plain_node).detector()

    objects = (SceneObject("u1", "umbrella", (3.0, 2.0), (0.1, 0.1, 0.9), (0.0, 0.0, 0.5)),)
    pub_node = rclpy.create_node("fake_bridge", context=ros_context)
    try:
        factory = VlnavMissionFactory(
            _params(detector="auto", scene_wait_s=5.0), plain_node, embedder=HashingEmbedder()
        )
        pub = pub_node.create_publisher(String, SCENE_OBJECTS_TOPIC, qos.latched_state_qos())
        pub.publish(String(data=scene_objects_to_json("tiny", objects)))
        executor = SingleThreadedExecutor(context=ros_context)
        executor.add_node(plain_node)
        executor.add_node(pub_node)
        deadline = time.monotonic() + 5.0
        while factory.scene_objects is None and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        detector = factory.detector()
        assert isinstance(detector, SimulatedDetector) and detector.objects == objects
        executor.shutdown(timeout_sec=1.0)
    finally:
        pub_node.destroy_node()


def test_literal_methods_need_no_reasoner_and_others_build_the_configured_one(
    plain_node, monkeypatch
) -> None:
    factory = VlnavMissionFactory(_params(), plain_node)
    assert factory.reasoner is None and isinstance(factory.task_planner().reasoner, LiteralReasoner)
    monkeypatch.delenv("VLNAV_OPENAI_BASE_URL", raising=False)
    monkeypatch.delenv("VLNAV_OPENAI_MODEL", raising=False)
    openai = NodeParams(reasoner=ReasonerParams(kind="openai", model="qwen"))
    with pytest.raises(BackendConfigError, match="base_url"):
        build_reasoner(openai)
    injected = LiteralReasoner()
    vlnav = NodeParams(mission=MissionParams(method="vlnav"))
    assert VlnavMissionFactory(vlnav, plain_node, reasoner=injected).reasoner is injected


def test_a_missing_backends_module_falls_back_to_the_embedded_reasoner_with_a_warning(
    monkeypatch, caplog
) -> None:
    import executive.reasoners.embedded as embedded

    class StubEmbedded:
        pass

    monkeypatch.setitem(sys.modules, "executive.reasoners.backends", None)  # import fails
    monkeypatch.setattr(embedded, "EmbeddedReasoner", StubEmbedded)
    with caplog.at_level(logging.WARNING, logger="executive.ros.vlnav_mission"):
        reasoner = build_reasoner(NodeParams(reasoner=ReasonerParams(kind="openai")))
    assert isinstance(reasoner, StubEmbedded)
    assert "using the embedded reasoner instead of 'openai'" in caplog.text


def test_subtask_descriptions() -> None:
    assert describe_subtask(SimpleNamespace(subtask=None)) == "planning"  # type: ignore[arg-type]
    explore = ExploreTask(prompts=["umbrella"], for_targets=["umbrella", "jacket"])
    assert describe_subtask(SimpleNamespace(subtask=explore)) == "explore umbrella, jacket"  # type: ignore[arg-type]
    go_to = GoToTask(target="umbrella", node_id="obj_3")
    assert describe_subtask(SimpleNamespace(subtask=go_to)) == "go_to umbrella (obj_3)"  # type: ignore[arg-type]


def test_candidates_and_target_reports_come_from_the_scene_graph() -> None:
    graph = SceneGraph()
    detection = Detection(
        prompt="umbrella",
        confidence=0.8,
        bbox=(0, 0, 2, 2),
        pixel_count=4,
        centre_xyz=(3.0, 2.0, 0.4),
        distance_m=1.0,
        region=DetectionRegion(0.0, 0.1, 0.8),
        camera="front",
        t=1.0,
        caption="navy umbrella",
    )
    graph.integrate([detection], Pose2D(2.0, 2.0, 0.0))
    [node] = graph.objects()
    semantic = SimpleNamespace(
        graph=graph,
        reports=[TargetReport("umbrella", node.node_id, "umbrella", (3.0, 2.0), (2.0, 2.0, 0.0), 5.0)],
    )
    [(x, y, text)] = scene_graph_candidates(semantic)  # type: ignore[arg-type]
    assert (x, y) == pytest.approx((3.0, 2.0)) and text == "umbrella 0.80 candidate"
    [report] = target_reports(semantic)  # type: ignore[arg-type]
    assert report == {
        "type": "target",
        "target": "umbrella",
        "node_id": node.node_id,
        "label": "umbrella",
        "object_xy": [3.0, 2.0],
        "robot_pose": [2.0, 2.0, 0.0],
        "t": 5.0,
        "confidence": 0.8,
        "caption": "navy umbrella",
    }
