"""RosRobot over loopback DDS with a fake base in the same process: observe, commands, stop, staleness."""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pytest
import rclpy
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import OccupancyGrid as OccupancyGridMsg
from nav_msgs.msg import Odometry, Path
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from sensor_msgs.msg import LaserScan as LaserScanMsg

from executive.ros import conversions as conv
from executive.ros import qos
from executive.ros.params import CameraParams, CloudSlice, RosRobotParams
from executive.ros.robot import (
    PATH_TOPIC,
    TURN_WAY_POINT_M,
    RosRobot,
    StaleInputError,
    apply_map_state,
    final_heading,
    next_vertex,
    point_at,
    project_onto_path,
)
from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from memory.types import CameraIntrinsics, LaserScan, Pose2D
from tests.executive.ros.conftest import wait_until
from trees.protocols import Robot

L_PATH = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]])


# ---------------------------------------------------------------------------- path geometry


def test_projection_never_runs_backwards() -> None:
    assert project_onto_path(L_PATH, (1.0, 0.3)) == pytest.approx(1.0)
    assert project_onto_path(L_PATH, (2.4, 1.5)) == pytest.approx(3.5)
    # Near the start again, but progress already at 3.0 m: stays on the second leg.
    assert project_onto_path(L_PATH, (0.1, 0.0), min_s=3.0) == pytest.approx(3.0)
    assert project_onto_path(np.array([[1.0, 1.0]]), (0.0, 0.0)) == 0.0


def test_points_along_the_path() -> None:
    assert point_at(L_PATH, 2.5) == pytest.approx((2.0, 0.5))
    assert point_at(L_PATH, 99.0) == (2.0, 2.0)
    assert next_vertex(L_PATH, 0.0, 0.3) == (2.0, 0.0)
    assert next_vertex(L_PATH, 1.8, 0.3) == (2.0, 2.0)  # within 0.3 m of the corner: the corner is passed
    assert next_vertex(L_PATH, 4.0, 0.3) == (2.0, 2.0)
    assert final_heading(L_PATH) == pytest.approx(math.pi / 2)
    assert final_heading(np.array([[1.0, 1.0], [1.0, 1.0]]), fallback=0.7) == 0.7


def test_apply_map_state_reports_the_changed_cells() -> None:
    grid = OccupancyGrid((3, 3), 0.5)
    state = np.full((3, 3), UNKNOWN, dtype=np.int8)
    state[0, 1], state[2, 2] = FREE, OCCUPIED
    update = apply_map_state(grid, state)
    np.testing.assert_array_equal(update.changed, [[0, 1], [2, 2]])
    assert (update.rows, update.cols) == (slice(0, 3), slice(1, 3))
    assert grid.log_odds[2, 2] == grid.params.max_log_odds and grid.log_odds[0, 1] == grid.params.min_log_odds
    assert apply_map_state(grid, state).is_empty


# ---------------------------------------------------------------------------- a fake base on DDS


@dataclass
class Base:
    """The robot side: publishes odometry, scans, clouds, maps and images; records commands."""

    node: Node
    executor: SingleThreadedExecutor
    way_points: list[tuple[float, float]] = field(default_factory=list)
    goals: list[Pose2D] = field(default_factory=list)
    paths: list[np.ndarray] = field(default_factory=list)
    pubs: dict[str, Any] = field(default_factory=dict)

    def pub(self, msg_type: type, topic: str, profile: Any = None) -> Any:
        if topic not in self.pubs:
            self.pubs[topic] = self.node.create_publisher(msg_type, topic, profile or qos.bridge_sensor_qos())
        return self.pubs[topic]

    def now(self) -> float:
        return self.node.get_clock().now().nanoseconds * 1e-9

    def pose(self, pose: Pose2D, stamp: float | None = None) -> None:
        msg = conv.pose_to_odometry(pose, self.now() if stamp is None else stamp)
        self.pub(Odometry, "/state_estimation").publish(msg)

    def scan(self, ranges: list[float], stamp: float | None = None) -> None:
        angles = np.linspace(-math.pi, math.pi, len(ranges), endpoint=False)
        scan = LaserScan(angles=angles, ranges=np.array(ranges), max_range=10.0)
        self.pub(LaserScanMsg, "/scan").publish(
            conv.laser_scan_to_msg(scan, self.now() if stamp is None else stamp)
        )


@pytest.fixture
def make_rig(ros_context: Context) -> Iterator[Any]:
    nodes: list[Node] = []
    executor = SingleThreadedExecutor(context=ros_context)
    thread = threading.Thread(target=executor.spin, daemon=True)

    def make(**overrides: Any) -> tuple[RosRobot, Base]:
        defaults: dict[str, Any] = {"stale_pose_s": 0.4, "stale_scan_s": 0.4, "republish_hz": 20.0}
        params = RosRobotParams(**{**defaults, **overrides})
        robot_node = rclpy.create_node(f"vlnav_io_{len(nodes)}", context=ros_context)
        base_node = rclpy.create_node(f"fake_base_{len(nodes)}", context=ros_context)
        nodes.extend([robot_node, base_node])
        robot = RosRobot(robot_node, params)
        base = Base(base_node, executor)
        base_node.create_subscription(
            PointStamped,
            "/way_point",
            lambda m: base.way_points.append(conv.xy_from_point_stamped(m)),
            qos.command_qos(),
        )
        base_node.create_subscription(
            PoseStamped,
            "/goal_pose",
            lambda m: base.goals.append(conv.pose2d_from_pose_stamped(m)),
            qos.command_qos(),
        )
        base_node.create_subscription(
            Path, PATH_TOPIC, lambda m: base.paths.append(conv.path_from_msg(m)), qos.latched_state_qos()
        )
        executor.add_node(robot_node)
        executor.add_node(base_node)
        if not thread.is_alive():
            thread.start()
        pub = robot._way_point_pub if params.command == "way_point" else robot._goal_pub
        assert wait_until(lambda: pub.get_subscription_count() > 0)
        return robot, base

    yield make
    executor.shutdown(timeout_sec=1.0)
    thread.join(timeout=2.0)
    for node in nodes:
        node.destroy_node()


def _fresh(robot: RosRobot, base: Base, pose: Pose2D, ranges: list[float] | None = None) -> None:
    """Publish a pose and a scan until the robot has both fresh."""

    def ready() -> bool:
        base.pose(pose)
        base.scan(ranges or [5.0] * 8)
        try:
            robot.check_inputs()
        except StaleInputError:
            return False
        latest = robot.latest_pose
        return latest is not None and (latest.x, latest.y, latest.yaw) == pytest.approx(
            (pose.x, pose.y, pose.yaw)
        )

    assert wait_until(ready)


def test_observe_needs_inputs_then_pairs_the_scan_with_its_pose(make_rig) -> None:
    robot, base = make_rig()
    assert isinstance(robot, Robot)
    with pytest.raises(StaleInputError, match="nothing received on /state_estimation yet"):
        robot.observe()
    robot.reset()
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    t = base.now()
    base.pose(Pose2D(1.0, 0.0, 0.0), stamp=t)
    base.pose(Pose2D(2.0, 0.0, 0.0), stamp=t + 0.05)
    base.scan([1.0, 2.0, 3.0, 4.0], stamp=t)
    assert wait_until(lambda: len(robot.observe().scan.ranges) == 4)
    obs = robot.observe()
    assert obs.pose == Pose2D(1.0, 0.0, 0.0)  # the pose when the scan was taken, not the latest
    np.testing.assert_allclose(obs.scan.ranges, [1.0, 2.0, 3.0, 4.0])
    assert robot.latest_pose == Pose2D(2.0, 0.0, 0.0)


def test_way_points_follow_the_vertices_as_the_robot_advances(make_rig) -> None:
    robot, base = make_rig()
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    robot.follow_path(L_PATH)
    assert wait_until(lambda: bool(base.way_points) and bool(base.paths))
    assert base.way_points[0] == (2.0, 0.0)
    np.testing.assert_allclose(base.paths[-1], L_PATH)
    _fresh(robot, base, Pose2D(1.9, 0.05, 0.0))  # the corner is reached
    assert wait_until(lambda: base.way_points[-1] == (2.0, 2.0))
    n = len(base.way_points)
    assert wait_until(lambda: len(base.way_points) >= n + 2)  # re-published while following


def test_lookahead_way_points(make_rig) -> None:
    robot, base = make_rig(waypoint_mode="lookahead", lookahead_m=1.5)
    _fresh(robot, base, Pose2D(1.0, 0.0, 0.0))
    robot.follow_path(L_PATH)
    assert wait_until(lambda: bool(base.way_points))
    assert base.way_points[-1] == pytest.approx((2.0, 0.5))


def test_final_way_point_mode_sends_the_path_end(make_rig) -> None:
    robot, base = make_rig(waypoint_mode="final")
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    robot.follow_path(L_PATH)
    assert wait_until(lambda: len(base.way_points) >= 2)
    assert set(base.way_points) == {(2.0, 2.0)}


def test_goal_pose_is_sent_once_per_path(make_rig) -> None:
    robot, base = make_rig(command="goal_pose")
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    robot.follow_path(L_PATH)
    assert wait_until(lambda: bool(base.goals))
    time.sleep(0.3)  # six republish periods
    assert len(base.goals) == 1
    goal = base.goals[0]
    assert (goal.x, goal.y, goal.yaw) == pytest.approx((2.0, 2.0, math.pi / 2))


def test_stop_holds_at_the_robot_and_then_sends_nothing(make_rig) -> None:
    robot, base = make_rig()
    _fresh(robot, base, Pose2D(0.5, 0.0, 0.0))
    robot.follow_path(L_PATH)
    assert wait_until(lambda: bool(base.way_points))
    robot.stop()
    assert wait_until(lambda: base.way_points[-1] == (0.5, 0.0))
    assert wait_until(lambda: len(base.paths) >= 2 and len(base.paths[-1]) == 0)  # the drawn path is cleared
    n = len(base.way_points)
    time.sleep(0.3)
    assert len(base.way_points) == n and not robot.is_following and robot.stops == 1


def test_stale_pose_stops_the_robot_and_fails_observe(make_rig) -> None:
    robot, base = make_rig(stale_pose_s=0.3, watchdog_hz=20.0)
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    robot.follow_path(L_PATH)
    assert wait_until(lambda: bool(base.way_points))
    # Inputs stop: the watchdog stops the robot on its own, without anyone calling observe().
    assert wait_until(lambda: robot.halt_error is not None, timeout_s=2.0)
    assert not robot.is_following
    assert wait_until(lambda: base.way_points[-1] == (0.0, 0.0))  # the hold command
    with pytest.raises(
        StaleInputError, match=r"stale pose: last /state_estimation message \d+\.\d+ s ago"
    ) as info:
        robot.observe()
    assert info.value.input == "pose" and info.value.age_s is not None and info.value.age_s > 0.3
    # Fresh inputs do not undo the halt: the mission must fail, not sit still.
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    with pytest.raises(StaleInputError):
        robot.observe()
    robot.reset()
    assert robot.observe().pose == Pose2D(0.0, 0.0, 0.0)


def test_stale_scan_is_detected_while_the_pose_is_fresh(make_rig) -> None:
    robot, base = make_rig(stale_scan_s=0.3)
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))

    def scan_stale() -> bool:
        base.pose(Pose2D(0.0, 0.0, 0.0))
        return (robot.input_ages()["scan"] or 0.0) > 0.35

    assert wait_until(scan_stale)
    with pytest.raises(StaleInputError, match="stale scan: last /scan message"):
        robot.observe()


def test_registered_cloud_in_the_map_frame_becomes_a_robot_frame_scan(make_rig) -> None:
    robot, base = make_rig(
        scan_source="cloud", cloud=CloudSlice(beams=4, max_range_m=10.0, z_min_m=-0.5, z_max_m=0.5)
    )
    pose = Pose2D(1.0, 1.0, math.pi / 2)  # facing +y
    # A wall 3 m ahead of the robot (map y = 4), at sensor height.
    cloud = conv.point_cloud_from_xyz([[1.0, 4.0, 0.0]], 0.0, "map")

    def ready() -> bool:
        base.pose(pose)
        cloud.header.stamp = conv.time_to_msg(base.now())
        base.pub(PointCloud2, "/registered_scan").publish(cloud)
        try:
            robot.check_inputs()
            return True
        except StaleInputError:
            return False

    assert wait_until(ready)
    scan = robot.observe().scan
    assert scan.ranges[2] == pytest.approx(3.0)  # bin 2 is straight ahead
    assert np.isnan(scan.ranges[[0, 1, 3]]).all()


def test_map_input_is_handed_to_the_consumer_in_observe(make_rig) -> None:
    robot, base = make_rig(scan_source="map")
    received: list[conv.ReceivedMap] = []
    robot.set_map_consumer(received.append)
    grid = OccupancyGrid((2, 2), 1.0)
    grid.state[:] = FREE
    base.pub(OccupancyGridMsg, "/map", qos.map_input_qos()).publish(conv.occupancy_to_msg(grid, base.now()))

    def ready() -> bool:
        base.pose(Pose2D(0.5, 0.5, 0.0))
        try:
            robot.check_inputs()
            return True
        except StaleInputError:
            return False

    assert wait_until(ready)
    obs = robot.observe()
    assert len(obs.scan.ranges) == 0 and len(received) == 1
    np.testing.assert_array_equal(received[0].state, grid.state)
    time.sleep(0.5)  # an old map is not stale: maps are latched
    base.pose(Pose2D(0.5, 0.5, 0.0))
    assert wait_until(lambda: (robot.input_ages()["pose"] or 1.0) < 0.2)
    robot.observe()
    assert len(received) == 1  # handed over once


def test_camera_frames_are_paired_and_placed_on_the_robot(make_rig) -> None:
    cam = CameraParams(
        "front", "/cam/color", "/cam/depth", "/cam/info", forward_m=0.5, height_m=0.6, yaw_offset_rad=0.1
    )
    robot, base = make_rig(cameras=(cam,))
    pose = Pose2D(1.0, 2.0, math.pi / 2)
    _fresh(robot, base, pose)
    intr = CameraIntrinsics(width=4, height=3, fx=2.0, fy=2.0, cx=2.0, cy=1.5)
    rgb = np.full((3, 4, 3), 200, dtype=np.uint8)
    depth = np.full((3, 4), 2.5, dtype=np.float32)
    frames: list[Any] = []

    def got_frame() -> bool:
        t = base.now()
        base.pub(CameraInfo, "/cam/info").publish(conv.camera_info_to_msg(intr, t, "front_optical"))
        base.pub(Image, "/cam/color").publish(conv.rgb_to_msg(rgb, t, "front_optical"))
        base.pub(Image, "/cam/depth").publish(conv.depth_to_msg(depth, t, "front_optical"))
        base.pose(pose)
        base.scan([5.0] * 8)
        frames.extend(robot.observe().cameras)
        return bool(frames)

    assert wait_until(got_frame)
    frame = frames[0]
    assert frame.name == "front" and frame.intrinsics == intr
    assert frame.position == pytest.approx((1.0, 2.5, 0.6))
    assert frame.yaw == pytest.approx(math.pi / 2 + 0.1)
    np.testing.assert_array_equal(frame.rgb, rgb)
    assert (frame.segmentation == -1).all()


def test_segmentation_is_paired_too_and_side_mounts_are_placed(make_rig) -> None:
    cam = CameraParams(
        "left",
        "/cam/color",
        "/cam/depth",
        "/cam/info",
        forward_m=0.1,
        left_m=0.4,
        yaw_offset_rad=math.pi / 2,
        segmentation_topic="/cam/segmentation",
    )
    robot, base = make_rig(cameras=(cam,))
    pose = Pose2D(1.0, 2.0, 0.0)
    _fresh(robot, base, pose)
    intr = CameraIntrinsics(width=4, height=3, fx=2.0, fy=2.0, cx=2.0, cy=1.5)
    segmentation = np.array([[-1, 0, 0, 1], [-1, -1, 1, 1], [2, 2, 2, -1]], dtype=np.int32)
    frames: list[Any] = []
    t = base.now()

    def publish_without_segmentation() -> None:
        base.pub(CameraInfo, "/cam/info").publish(conv.camera_info_to_msg(intr, t, "left_optical"))
        base.pub(Image, "/cam/color").publish(
            conv.rgb_to_msg(np.zeros((3, 4, 3), np.uint8), t, "left_optical")
        )
        base.pub(Image, "/cam/depth").publish(
            conv.depth_to_msg(np.ones((3, 4), np.float32), t, "left_optical")
        )
        base.pose(pose, stamp=t)
        base.scan([5.0] * 8)

    deadline = time.monotonic() + 0.5
    while time.monotonic() < deadline:  # colour and depth alone never make a frame
        publish_without_segmentation()
        frames.extend(robot.observe().cameras)
        time.sleep(0.02)
    assert frames == []

    def got_frame() -> bool:
        base.pub(Image, "/cam/segmentation").publish(
            conv.segmentation_to_msg(segmentation, t, "left_optical")
        )
        base.pose(pose, stamp=t)
        base.scan([5.0] * 8)
        frames.extend(robot.observe().cameras)
        return bool(frames)

    assert wait_until(got_frame)
    frame = frames[0]
    np.testing.assert_array_equal(frame.segmentation, segmentation)
    assert frame.position == pytest.approx((1.1, 2.4, 0.6))  # 0.1 m ahead, 0.4 m to the left
    assert frame.yaw == pytest.approx(math.pi / 2)


def test_bad_paths_are_rejected(make_rig) -> None:
    robot, _ = make_rig()
    for bad in (np.zeros((0, 2)), np.array([[0.0, math.nan]]), np.zeros((3, 3))):
        with pytest.raises(ValueError, match="path must be"):
            robot.follow_path(bad)


# ---------------------------------------------------------------------------- recovery motions


def test_back_off_sends_the_point_behind_the_robot_until_stopped(make_rig) -> None:
    robot, base = make_rig()
    _fresh(robot, base, Pose2D(1.0, 1.0, math.pi / 2))
    robot.follow_path(L_PATH)
    assert wait_until(lambda: bool(base.way_points) and bool(base.paths))
    robot.back_off(0.5)
    assert robot.is_moving and not robot.is_following
    assert wait_until(lambda: base.way_points[-1] == pytest.approx((1.0, 0.5)))
    assert wait_until(lambda: len(base.paths) >= 2 and len(base.paths[-1]) == 0)  # the path is undrawn
    n = len(base.way_points)
    assert wait_until(lambda: len(base.way_points) >= n + 2)  # re-published while it lasts
    assert all(point == pytest.approx((1.0, 0.5)) for point in base.way_points[n:])
    assert robot.last_command_yaw == pytest.approx(math.pi / 2)
    robot.stop()
    assert wait_until(lambda: base.way_points[-1] == pytest.approx((1.0, 1.0)))  # the hold
    n = len(base.way_points)
    time.sleep(0.3)
    assert len(base.way_points) == n and not robot.is_moving


def test_rotate_as_a_goal_pose_turns_on_the_spot_once(make_rig) -> None:
    robot, base = make_rig(command="goal_pose")
    _fresh(robot, base, Pose2D(2.0, 1.0, 3.0))
    robot.rotate(1.0)
    assert wait_until(lambda: bool(base.goals))
    time.sleep(0.3)  # six republish periods
    assert len(base.goals) == 1
    goal = base.goals[0]
    assert (goal.x, goal.y, goal.yaw) == pytest.approx((2.0, 1.0, 4.0 - 2 * math.pi))  # wrapped
    robot.back_off(0.4)  # a back-off keeps the heading: a stack that can reverse backs straight up
    assert wait_until(lambda: len(base.goals) == 2)
    goal = base.goals[1]
    assert (goal.x, goal.y, goal.yaw) == pytest.approx(
        (2.0 - 0.4 * math.cos(3.0), 1.0 - 0.4 * math.sin(3.0), 3.0)
    )


def test_rotate_as_a_way_point_points_the_new_heading(make_rig) -> None:
    robot, base = make_rig()
    _fresh(robot, base, Pose2D(1.0, 1.0, 0.0))
    robot.rotate(-math.pi / 2)
    expected = (1.0, 1.0 - TURN_WAY_POINT_M)
    assert wait_until(lambda: bool(base.way_points) and base.way_points[-1] == pytest.approx(expected))
    robot.follow_path(L_PATH)  # a path replaces the motion
    assert wait_until(lambda: base.way_points[-1] == (2.0, 0.0))
    assert robot.is_following


def test_a_motion_is_halted_on_stale_inputs_too(make_rig) -> None:
    robot, base = make_rig(stale_pose_s=0.3, watchdog_hz=20.0)
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    robot.back_off(1.0)
    assert wait_until(lambda: robot.halt_error is not None, timeout_s=2.0)
    assert not robot.is_moving
    assert wait_until(lambda: base.way_points[-1] == (0.0, 0.0))  # the hold


def test_bad_motions_are_rejected(make_rig) -> None:
    robot, base = make_rig()
    with pytest.raises(StaleInputError, match="nothing received on /state_estimation yet"):
        robot.back_off(0.5)  # no pose to measure from
    _fresh(robot, base, Pose2D(0.0, 0.0, 0.0))
    for bad in (-0.1, math.nan):
        with pytest.raises(ValueError, match="back_off distance_m must be a finite distance >= 0 m"):
            robot.back_off(bad)
    with pytest.raises(ValueError, match="rotate angle_rad must be finite"):
        robot.rotate(math.inf)
    assert not robot.is_moving
