"""The simulator bridge in-process: what it publishes, and how it drives the robot to commands."""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rclpy
import yaml
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Odometry
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image
from sensor_msgs.msg import LaserScan as LaserScanMsg
from std_msgs.msg import String

from executive.ros import conversions as conv
from executive.ros import qos
from executive.ros.bridge import BridgeParams, SimBridge, ground_truth_planner
from executive.ros.sim_topics import SCENE_OBJECTS_TOPIC, scene_objects_from_json
from sim.scenes import load_scene
from tests.executive.ros.conftest import spin_until

SCENE = {
    "name": "two_rooms",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],  # the door is y in (1.5, 2.7)
    "rooms": [{"name": "west", "box": [0.0, 0.0, 4.0, 4.0]}, {"name": "east", "box": [4.0, 0.0, 8.0, 4.0]}],
    "furniture": [],
    "objects": [
        {"id": "mug_1", "label": "mug", "position": [6.5, 1.5], "size": [0.1, 0.1, 0.1], "color": "white"}
    ],
}


@pytest.fixture
def scene_file(tmp_path: Path) -> Path:
    path = tmp_path / "two_rooms.yaml"
    path.write_text(yaml.safe_dump(SCENE))
    return path


class Listener:
    """Records what the bridge publishes and sends it commands."""

    def __init__(self, node: Node) -> None:
        self.clock: list[float] = []
        self.odom: list[Odometry] = []
        self.scans: list[LaserScanMsg] = []
        self.images: list[Image] = []
        self.infos: list[CameraInfo] = []
        node.create_subscription(
            Clock, "/clock", lambda m: self.clock.append(conv.time_from_msg(m.clock)), 10
        )
        node.create_subscription(Odometry, "/state_estimation", self.odom.append, qos.sensor_qos())
        node.create_subscription(LaserScanMsg, "/scan", self.scans.append, qos.sensor_qos())
        node.create_subscription(
            Image, "/camera/front_left/color/image_raw", self.images.append, qos.sensor_qos()
        )
        node.create_subscription(
            CameraInfo, "/camera/front_left/color/camera_info", self.infos.append, qos.sensor_qos()
        )
        self.way_point = node.create_publisher(PointStamped, "/way_point", qos.command_qos())
        self.goal_pose = node.create_publisher(PoseStamped, "/goal_pose", qos.command_qos())


@pytest.fixture
def make_bridge(ros_context: Context, scene_file: Path) -> Iterator[Any]:
    made: list[tuple[SimBridge, Node]] = []

    def make(**kwargs: Any) -> tuple[SimBridge, Listener, SingleThreadedExecutor]:
        bridge = SimBridge(BridgeParams(scene=str(scene_file), **kwargs), context=ros_context)
        node = rclpy.create_node("listener", context=ros_context)
        made.append((bridge, node))
        executor = SingleThreadedExecutor(context=ros_context)
        executor.add_node(node)
        listener = Listener(node)
        # Both sides discovered before anything is measured.
        assert spin_until(executor, lambda: listener.way_point.get_subscription_count() > 0)
        assert spin_until(executor, lambda: bridge._odom_pub.get_subscription_count() > 0)
        return bridge, listener, executor

    yield make
    for bridge, node in made:
        bridge.close()
        node.destroy_node()


def test_params_are_validated() -> None:
    with pytest.raises(ValueError, match="real_time_factor"):
        BridgeParams(scene="x", real_time_factor=0.0)
    with pytest.raises(ValueError, match="duration_s"):
        BridgeParams(scene="x", duration_s=-1.0)


def test_ground_truth_planner_goes_through_the_door(scene_file: Path) -> None:
    planner = ground_truth_planner(load_scene(scene_file), robot_radius_m=0.45)
    result = planner.plan((1.0, 1.0), (6.0, 1.0))
    assert result.ok
    # Crossing x = 4 happens inside the door gap, clear of both wall ends by the robot radius.
    crossing = [
        (a, b)
        for a, b in zip(result.path[:-1], result.path[1:], strict=True)
        if (a[0] - 4.0) * (b[0] - 4.0) <= 0
    ]
    (a, b), *_ = crossing
    y = a[1] + (b[1] - a[1]) * (4.0 - a[0]) / (b[0] - a[0])
    assert 1.5 + 0.3 < y < 2.7 - 0.3


def test_each_step_publishes_clock_odometry_and_scans(make_bridge) -> None:
    bridge, listener, executor = make_bridge()
    for _ in range(4):
        bridge.step()  # 0.2 s of sim time: clock/odometry every 0.05 s, scans every 0.1 s
    assert spin_until(executor, lambda: len(listener.clock) >= 4 and len(listener.scans) >= 2)
    assert spin_until(executor, lambda: conv.time_from_msg(listener.odom[-1].header.stamp) > 0.19)
    assert listener.clock[-1] == pytest.approx(0.2)
    odom = listener.odom[-1]
    assert conv.time_from_msg(odom.header.stamp) == pytest.approx(0.2)
    assert (odom.header.frame_id, odom.child_frame_id) == ("map", "base_link")
    pose = conv.odometry_to_pose(odom)
    assert (pose.x, pose.y) == pytest.approx((1.0, 1.0))  # no command yet: standing still
    scan = conv.laser_scan_from_msg(listener.scans[-1])
    assert len(scan.ranges) == 720 and scan.max_range == 20.0
    ahead = scan.ranges[np.argmin(np.abs(scan.angles))]
    assert ahead == pytest.approx(3.0 - 0.05, abs=0.1)  # the dividing wall (5 cm thick) at x = 4, 3 m ahead


def _send_until_received(bridge: SimBridge, executor: SingleThreadedExecutor, send: Any) -> None:
    def received() -> bool:
        send()
        bridge._executor.spin_once(timeout_sec=0.02)
        return bridge.targets_received > 0

    assert spin_until(executor, received)


def test_way_point_drives_the_robot_through_the_door(make_bridge) -> None:
    bridge, listener, executor = make_bridge()
    _send_until_received(
        bridge, executor, lambda: listener.way_point.publish(conv.point_stamped((6.0, 1.0), 0.0))
    )
    for _ in range(400):  # 20 s of sim time at most
        bridge.step()
        if not bridge.sim.robot.is_following:
            break
    pose = bridge.sim.robot.pose
    assert math.dist((pose.x, pose.y), (6.0, 1.0)) <= 0.25
    assert bridge.replans == 1 and bridge.sim.robot.blocked_steps == 0


def test_goal_pose_works_too_and_a_target_at_the_robot_stops_it(make_bridge) -> None:
    bridge, listener, executor = make_bridge()
    _send_until_received(
        bridge, executor, lambda: listener.goal_pose.publish(conv.pose_stamped((2.5, 1.0), 0.0, 0.0))
    )
    for _ in range(10):
        bridge.step()
    assert bridge.sim.robot.is_following
    here = bridge.sim.robot.pose
    bridge.targets_received = 0
    _send_until_received(
        bridge, executor, lambda: listener.way_point.publish(conv.point_stamped((here.x, here.y), 0.0))
    )
    bridge.step()
    bridge.step()
    assert not bridge.sim.robot.is_following


def test_cameras_are_published_with_their_intrinsics(make_bridge) -> None:
    bridge, listener, executor = make_bridge(cameras=True)
    bridge.publish_state()  # t = 0: the first camera (front_left, phase 0) is due
    assert spin_until(executor, lambda: bool(listener.images) and bool(listener.infos))
    image, info = listener.images[0], listener.infos[0]
    assert image.encoding == "rgb8" and conv.rgb_from_msg(image).shape == (84, 112, 3)
    assert (info.width, info.height) == (112, 84) and info.header.frame_id == "front_left_optical_frame"


def test_segmentation_and_the_object_table_are_published_for_the_simulated_detector(
    make_bridge, ros_context: Context
) -> None:
    bridge, listener, executor = make_bridge(cameras=True)
    node = rclpy.create_node("perception_listener", context=ros_context)
    try:
        segmentations: list[Image] = []
        tables: list[String] = []
        node.create_subscription(
            Image, "/camera/front_left/segmentation", segmentations.append, qos.sensor_qos()
        )
        node.create_subscription(String, SCENE_OBJECTS_TOPIC, tables.append, qos.latched_state_qos())
        executor.add_node(node)
        assert spin_until(executor, lambda: bool(tables))  # latched: published once, at start
        name, objects = scene_objects_from_json(tables[0].data)
        assert name == "two_rooms" and objects == bridge.sim.scene.objects
        assert spin_until(
            executor, lambda: bridge._segmentation_pubs["front_left"].get_subscription_count() > 0
        )
        bridge.publish_state()
        assert spin_until(executor, lambda: bool(segmentations) and bool(listener.images))
        segmentation, image = segmentations[0], listener.images[0]
        assert segmentation.encoding == "32SC1" and segmentation.header.stamp == image.header.stamp
        ids = conv.segmentation_from_msg(segmentation)
        rendered = bridge.sim.robot.cameras[0].render(bridge.sim.robot.pose, 0.0)  # the same view again
        np.testing.assert_array_equal(ids, rendered.segmentation)
        assert ids.shape == (84, 112) and set(np.unique(ids)) <= {-1, 0}
    finally:
        node.destroy_node()


def test_without_ground_truth_perception_neither_is_published(make_bridge) -> None:
    bridge, _, _ = make_bridge(cameras=True, ground_truth_perception=False)
    assert bridge._segmentation_pubs == {}
    topics = {name for name, _ in bridge.node.get_topic_names_and_types()}
    assert SCENE_OBJECTS_TOPIC not in topics and "/camera/front_left/color/image_raw" in topics


def test_run_stops_after_the_duration_at_the_real_time_factor(make_bridge) -> None:
    bridge, _, _ = make_bridge(real_time_factor=4.0, duration_s=1.0)
    wall0 = time.monotonic()
    bridge.run()
    wall = time.monotonic() - wall0
    assert bridge.sim.clock.now() == pytest.approx(1.0)
    assert 0.2 <= wall < 3.0  # 1 s of sim time at 4x is 0.25 s of wall time
