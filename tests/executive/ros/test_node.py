"""The vlnav node over loopback DDS, driven by a fake robot base in the same process.

The base is a point robot in a 4 m x 3 m walled room: it drives toward the latest ``/way_point``
at 2 m/s and publishes odometry and a ray-marched scan at 20 Hz (wall time).
"""

from __future__ import annotations

import json
import math
import threading
import time
from collections.abc import Iterator
from dataclasses import replace
from typing import Any

import numpy as np
import py_trees
import pytest
import rclpy
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import OccupancyGrid as OccupancyGridMsg
from nav_msgs.msg import Odometry
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from sensor_msgs.msg import LaserScan as LaserScanMsg
from std_msgs.msg import String
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from executive.ros import conversions as conv
from executive.ros import qos
from executive.ros.node import (
    CANCEL_SERVICE,
    INSTRUCTION_TOPIC,
    OCCUPANCY_TOPIC,
    REPORT_TOPIC,
    STATUS_TOPIC,
    TREE_TOPIC,
    MissionTree,
    VlnavNode,
    allow_tree_setup_off_main_thread,
    exploration_mission,
    mission_grid,
)
from executive.ros.params import MissionParams, NodeParams, RosRobotParams
from memory.types import Pose2D
from tests.executive.ros.conftest import wait_until
from trees.context import MissionContext
from trees.fakes import GridLidar

RES = 0.05


def _room() -> np.ndarray:
    """A 4 m x 3 m room with solid walls, 5 cm cells."""
    truth = np.zeros((60, 80), dtype=bool)
    truth[:2, :] = truth[-2:, :] = truth[:, :2] = truth[:, -2:] = True
    return truth


class FakeBase:
    """A point robot on DDS: drives to the latest way point, publishes odometry and scans."""

    def __init__(self, node: Node, speed_mps: float = 2.0) -> None:
        self.node = node
        self.pose = Pose2D(1.0, 1.0, 0.0)
        self.speed = speed_mps
        self.target: tuple[float, float] | None = None
        self.way_points: list[tuple[float, float]] = []
        self.publishing = True
        self.lidar = GridLidar(_room(), RES, beams=180, max_range=2.5)
        self.odom_pub = node.create_publisher(Odometry, "/state_estimation", qos.bridge_sensor_qos())
        self.scan_pub = node.create_publisher(LaserScanMsg, "/scan", qos.bridge_sensor_qos())
        node.create_subscription(PointStamped, "/way_point", self._on_way_point, qos.command_qos())
        node.create_timer(0.05, self._step)

    def _on_way_point(self, msg: PointStamped) -> None:
        xy = conv.xy_from_point_stamped(msg)
        self.way_points.append(xy)
        self.target = xy

    def _step(self) -> None:
        if self.target is not None:
            dx, dy = self.target[0] - self.pose.x, self.target[1] - self.pose.y
            d = math.hypot(dx, dy)
            step = min(d, self.speed * 0.05)
            if d > 1e-9:
                self.pose = Pose2D(
                    self.pose.x + step * dx / d, self.pose.y + step * dy / d, math.atan2(dy, dx)
                )
        if self.publishing:
            t = self.node.get_clock().now().nanoseconds * 1e-9
            self.odom_pub.publish(conv.pose_to_odometry(self.pose, t))
            self.scan_pub.publish(conv.laser_scan_to_msg(self.lidar(self.pose), t))


class Operator:
    """The operator's side: instruction publisher, cancel client, status/report/tree/map listeners."""

    def __init__(self, node: Node) -> None:
        self.node = node
        self.statuses: list[dict[str, Any]] = []
        self.reports: list[dict[str, Any]] = []
        self.trees: list[str] = []
        self.maps: list[OccupancyGridMsg] = []
        self.frontiers: list[MarkerArray] = []
        self.instruction_pub = node.create_publisher(String, INSTRUCTION_TOPIC, qos.operator_qos())
        self.cancel_client = node.create_client(Trigger, CANCEL_SERVICE)
        latched = qos.latched_state_qos()
        node.create_subscription(
            String, STATUS_TOPIC, lambda m: self.statuses.append(json.loads(m.data)), latched
        )
        node.create_subscription(
            String, REPORT_TOPIC, lambda m: self.reports.append(json.loads(m.data)), latched
        )
        node.create_subscription(String, TREE_TOPIC, lambda m: self.trees.append(m.data), qos.display_qos())
        node.create_subscription(OccupancyGridMsg, OCCUPANCY_TOPIC, self.maps.append, latched)
        node.create_subscription(MarkerArray, "/vlnav/frontiers", self.frontiers.append, qos.display_qos())

    @property
    def state(self) -> str | None:
        return self.statuses[-1]["state"] if self.statuses else None

    def instruct(self, text: str) -> None:
        assert wait_until(lambda: self.instruction_pub.get_subscription_count() > 0)
        self.instruction_pub.publish(String(data=text))

    def cancel(self) -> Trigger.Response:
        assert self.cancel_client.wait_for_service(timeout_sec=5.0)
        future = self.cancel_client.call_async(Trigger.Request())
        assert wait_until(future.done)
        result = future.result()
        assert result is not None
        return result


def _params(**robot: Any) -> NodeParams:
    defaults: dict[str, Any] = {
        "stale_pose_s": 0.5,
        "stale_scan_s": 0.5,
        "startup_timeout_s": 3.0,
        "republish_hz": 10.0,
    }
    return NodeParams(
        robot=RosRobotParams(**{**defaults, **robot}),
        mission=MissionParams(
            kind="exploration",
            bounds=(0.0, 0.0, 4.0, 3.0),
            margin_m=0.5,
            robot_radius_m=0.2,
            time_limit_s=60.0,
        ),
    )


@pytest.fixture
def make_world(ros_context: Context) -> Iterator[Any]:
    made: list[VlnavNode] = []
    side_nodes: list[Node] = []
    executor = SingleThreadedExecutor(context=ros_context)
    thread = threading.Thread(target=executor.spin, daemon=True)

    def make(
        params: NodeParams | None = None, base: bool = True, **kwargs: Any
    ) -> tuple[VlnavNode, FakeBase | None, Operator]:
        vlnav = VlnavNode(params or _params(), context=ros_context, **kwargs)
        made.append(vlnav)
        vlnav.start()
        base_node = rclpy.create_node("fake_base", context=ros_context)
        operator_node = rclpy.create_node("operator", context=ros_context)
        side_nodes.extend([base_node, operator_node])
        fake = FakeBase(base_node) if base else None
        operator = Operator(operator_node)
        executor.add_node(base_node)
        executor.add_node(operator_node)
        thread.start()
        return vlnav, fake, operator

    yield make
    for vlnav in made:
        vlnav.close(timeout_s=5.0)
    executor.shutdown(timeout_sec=1.0)
    thread.join(timeout=2.0)
    for node in side_nodes:
        node.destroy_node()


def test_instruction_runs_the_mission_to_success_with_waypoints_and_status(make_world) -> None:
    vlnav, base, operator = make_world()
    assert wait_until(lambda: operator.state == "idle")
    operator.instruct("find the mug")
    assert wait_until(lambda: operator.state == "running")
    running = operator.statuses[-1]
    assert running["instruction"] == "find the mug" and running["subtask"] == "explore"
    assert wait_until(lambda: len(base.way_points) >= 1)
    assert wait_until(lambda: operator.state == "succeeded", timeout_s=40.0), operator.statuses[-1]
    final = operator.statuses[-1]
    assert final["outcome"] == "succeeded" and final["failure_cause"] is None and final["targets_found"] == []
    assert wait_until(lambda: bool(operator.reports))
    report = operator.reports[-1]
    assert report["type"] == "mission" and report["success"] and report["instruction"] == "find the mug"
    assert report["waypoints_sent"] >= 1 and report["path_length_m"] > 0.5
    assert report["explored_area_m2"] > 8.0  # most of the 12 m² room (walls and margin excluded)
    assert wait_until(lambda: bool(operator.trees) and bool(operator.maps) and bool(operator.frontiers))
    assert "Explore" in operator.trees[-1]
    assert vlnav.last_result is not None and vlnav.last_result.ticks >= 3
    assert not vlnav.busy


def test_cancel_stops_the_robot_and_reports_cancelled(make_world) -> None:
    _, base, operator = make_world()
    base.speed = 0.2  # slow, so the mission is surely still running when cancelled
    operator.instruct("explore")
    assert wait_until(lambda: len(base.way_points) >= 1)
    response = operator.cancel()
    assert response.success and "cancelling mission" in response.message
    assert wait_until(lambda: operator.state == "cancelled")
    assert operator.statuses[-1]["failure_cause"] == "cancelled"
    # The last command is a hold at the robot, and nothing but a hold follows it: the status and the
    # commands travel on different topics, so a repeated hold may arrive just after the status.
    hold = base.way_points[-1]
    assert math.dist(hold, (base.pose.x, base.pose.y)) < 0.1
    n = len(base.way_points)
    time.sleep(0.5)
    assert all(math.dist(point, hold) < 0.1 for point in base.way_points[n - 1 :])
    assert operator.cancel().success is False  # nothing left to cancel


def test_stale_inputs_fail_the_mission_with_a_clear_status(make_world) -> None:
    _, base, operator = make_world()
    base.speed = 0.2
    operator.instruct("explore")
    assert wait_until(lambda: len(base.way_points) >= 1)
    base.publishing = False
    assert wait_until(lambda: operator.state == "failed", timeout_s=5.0)
    final = operator.statuses[-1]
    assert final["error"].startswith("stale pose: last /state_estimation message")
    assert math.dist(base.way_points[-1], (base.pose.x, base.pose.y)) < 0.15  # held where it was


def test_no_robot_inputs_fail_at_startup(make_world) -> None:
    _, _, operator = make_world(replace(_params(startup_timeout_s=0.5)), base=False)
    operator.instruct("explore")
    assert wait_until(lambda: operator.state == "failed", timeout_s=5.0)
    assert operator.statuses[-1]["error"] == "stale pose: nothing received on /state_estimation yet"
    assert wait_until(lambda: bool(operator.reports)) and operator.reports[-1]["ticks"] == 0


def test_an_instruction_during_a_mission_is_rejected_and_the_factory_is_used(make_world) -> None:
    built: list[str] = []

    def factory(ctx: MissionContext, instruction: str) -> MissionTree:
        built.append(instruction)
        return exploration_mission(ctx, instruction)

    vlnav, base, operator = make_world(factory=factory)
    base.speed = 0.2
    operator.instruct("first")
    assert wait_until(lambda: operator.state == "running")
    operator.instruct("second")
    assert wait_until(lambda: "rejected instruction 'second'" in (operator.statuses[-1].get("note") or ""))
    assert operator.statuses[-1]["instruction"] == "first" and built == ["first"]
    assert vlnav.cancel()


def test_mission_grid_from_bounds_or_centred_on_the_robot() -> None:
    assert mission_grid(_params(), (1.0, 1.0)).origin == (-0.5, -0.5)
    square = NodeParams(mission=MissionParams(map_size_m=10.0, resolution_m=0.5))
    grid = mission_grid(square, (3.0, -2.0))
    assert grid.origin == (-2.0, -7.0) and grid.shape == (20, 20)


def test_tree_setup_with_a_timeout_works_on_a_worker_thread() -> None:
    allow_tree_setup_off_main_thread()
    errors: list[Exception] = []

    def set_up() -> None:
        try:
            py_trees.trees.BehaviourTree(py_trees.behaviours.Success("ok")).setup(timeout=15.0)
        except Exception as exc:  # pragma: no cover - what the patch prevents
            errors.append(exc)

    worker = threading.Thread(target=set_up)
    worker.start()
    worker.join(5.0)
    assert errors == []
