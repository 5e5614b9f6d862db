"""Message <-> memory.types / numpy conversions: round trips and hand-computed values (no DDS)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sensor_msgs.msg import Image, PointCloud2, PointField
from visualization_msgs.msg import Marker

from executive.ros import conversions as conv
from executive.ros.params import CloudSlice
from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from memory.types import CameraIntrinsics, LaserScan, Pose2D

finite = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False)
yaws = st.floats(min_value=-math.pi + 1e-6, max_value=math.pi, allow_nan=False)


@settings(max_examples=40, deadline=None)
@given(t=st.floats(min_value=0.0, max_value=2e9, allow_nan=False))
def test_time_round_trip_to_the_nanosecond(t: float) -> None:
    msg = conv.time_to_msg(t)
    assert 0 <= msg.nanosec < 1_000_000_000
    assert conv.time_from_msg(msg) == pytest.approx(t, abs=1e-9 * max(1.0, t) + 1e-9)


def test_time_rejects_negative_and_nan() -> None:
    for bad in (-1.0, math.nan, math.inf):
        with pytest.raises(conv.ConversionError, match="stamp"):
            conv.time_to_msg(bad)


@settings(max_examples=40, deadline=None)
@given(x=finite, y=finite, yaw=yaws, t=st.floats(min_value=0, max_value=1e6))
def test_odometry_round_trip(x: float, y: float, yaw: float, t: float) -> None:
    msg = conv.pose_to_odometry(Pose2D(x, y, yaw), t, "map", "base_link", 0.5, -0.2)
    assert msg.header.frame_id == "map" and msg.child_frame_id == "base_link"
    back = conv.odometry_to_pose(msg)
    assert (back.x, back.y) == pytest.approx((x, y))
    assert math.cos(back.yaw - yaw) == pytest.approx(1.0, abs=1e-9)
    assert msg.twist.twist.linear.x == 0.5 and msg.twist.twist.angular.z == -0.2


def test_quaternion_of_a_quarter_turn() -> None:
    q = conv.yaw_to_quaternion(math.pi / 2)
    assert (q.z, q.w) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    assert conv.quaternion_to_yaw(q) == pytest.approx(math.pi / 2)


def test_odometry_with_nan_position_is_rejected() -> None:
    msg = conv.pose_to_odometry(Pose2D(0.0, 0.0, 0.0), 1.0)
    msg.pose.pose.position.x = math.nan
    with pytest.raises(conv.ConversionError, match="position"):
        conv.odometry_to_pose(msg)


@settings(max_examples=30, deadline=None)
@given(
    n=st.integers(min_value=2, max_value=64),
    ranges=st.lists(st.floats(min_value=0.05, max_value=30.0) | st.just(math.inf), min_size=64, max_size=64),
)
def test_laser_scan_round_trip(n: int, ranges: list[float]) -> None:
    angles = np.linspace(-math.pi, math.pi, n, endpoint=False)
    scan = LaserScan(angles=angles, ranges=np.array(ranges[:n]), max_range=20.0)
    back = conv.laser_scan_from_msg(conv.laser_scan_to_msg(scan, 3.0, "laser"))
    np.testing.assert_allclose(back.angles, angles, atol=1e-6)
    expected = np.where(np.array(ranges[:n]) >= 20.0, np.inf, ranges[:n])
    np.testing.assert_allclose(back.ranges, expected, rtol=1e-6)  # float32 on the wire
    assert back.max_range == 20.0


def test_laser_scan_invalid_ranges() -> None:
    scan = LaserScan(
        angles=np.array([0.0, 0.1, 0.2, 0.3]), ranges=np.array([0.05, math.nan, 25.0, 2.0]), max_range=10.0
    )
    msg = conv.laser_scan_to_msg(scan, 0.0, range_min=0.1)
    back = conv.laser_scan_from_msg(msg)
    assert math.isnan(back.ranges[0])  # below range_min: no measurement
    assert math.isnan(back.ranges[1])
    assert back.ranges[2] == math.inf  # beyond range_max: no return
    assert back.ranges[3] == pytest.approx(2.0)


def test_uneven_scan_cannot_become_a_laser_scan_message() -> None:
    scan = LaserScan(angles=np.array([0.0, 0.1, 0.3]), ranges=np.ones(3), max_range=5.0)
    with pytest.raises(conv.ConversionError, match="evenly spaced"):
        conv.laser_scan_to_msg(scan, 0.0)


def test_point_cloud_round_trip_and_nan_points_dropped() -> None:
    pts = np.array([[1.0, 2.0, 3.0], [-1.5, 0.25, 0.0], [math.nan, 0.0, 0.0]])
    xyz = conv.point_cloud_xyz(conv.point_cloud_from_xyz(pts, 1.0, "map"))
    np.testing.assert_allclose(xyz, pts[:2])


def test_point_cloud_with_extra_fields_and_padding() -> None:
    """A Livox-style layout: x y z intensity as float32 plus 4 padding bytes per point."""
    pts = np.array([[1.0, 0.0, 0.5, 9.0], [0.0, 2.0, -0.5, 7.0]], dtype=np.float32)
    raw = np.zeros((2, 20), dtype=np.uint8)
    raw[:, :16] = pts.view(np.uint8).reshape(2, 16)
    msg = PointCloud2(height=1, width=2, point_step=20, row_step=40, is_bigendian=False)
    msg.fields = [
        PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1) for i, n in enumerate("xyzi")
    ]
    msg.data = raw.reshape(-1)
    np.testing.assert_allclose(conv.point_cloud_xyz(msg), pts[:, :3])
    msg.fields = msg.fields[:2]
    with pytest.raises(conv.ConversionError, match="no z field"):
        conv.point_cloud_xyz(msg)


def test_cloud_to_scan_keeps_the_nearest_obstacle_in_the_band() -> None:
    params = CloudSlice(beams=4, max_range_m=10.0, min_range_m=0.3, z_min_m=-0.2, z_max_m=1.0)
    pts = [
        [3.0, 0.0, 0.5],  # ahead (bin 2: angle 0), in the band
        [2.0, 0.0, 2.0],  # ahead, nearer, but above the band: ignored as an obstacle
        [0.0, 4.0, 0.0],  # left (bin 3: +pi/2), in the band
        [0.0, -5.0, -1.0],  # right (bin 1), below the band: open space
        [0.1, 0.0, 0.5],  # the robot itself (inside min range)
    ]
    scan = conv.cloud_to_scan(pts, params)
    np.testing.assert_allclose(scan.angles, [-math.pi, -math.pi / 2, 0.0, math.pi / 2])
    assert math.isnan(scan.ranges[0])  # behind: no point at all
    assert scan.ranges[1] == math.inf
    assert scan.ranges[2] == pytest.approx(3.0)
    assert scan.ranges[3] == pytest.approx(4.0)


def test_map_points_to_robot_frame() -> None:
    pose = Pose2D(1.0, 2.0, math.pi / 2)  # facing +y
    out = conv.map_points_to_robot([[1.0, 5.0, 1.5], [0.0, 2.0, 0.5]], pose, z_origin=0.5)
    np.testing.assert_allclose(out, [[3.0, 0.0, 1.0], [0.0, 1.0, 0.0]], atol=1e-12)


def test_occupancy_round_trip_keeps_layout_and_origin() -> None:
    grid = OccupancyGrid((3, 4), 0.25, origin=(-1.0, 2.0))
    grid.state[0, 0] = FREE
    grid.state[2, 3] = OCCUPIED  # top-right: row along +y
    msg = conv.occupancy_to_msg(grid, 5.0)
    assert (msg.info.width, msg.info.height, msg.info.resolution) == (4, 3, 0.25)
    assert list(msg.data)[:2] == [0, -1] and list(msg.data)[-1] == 100
    back = conv.occupancy_from_msg(msg)
    np.testing.assert_array_equal(back.state, grid.state)
    assert back.origin == (-1.0, 2.0) and back.resolution == 0.25 and back.t == 5.0


def test_occupancy_thresholds_and_bad_maps() -> None:
    grid = OccupancyGrid((1, 4), 1.0)
    msg = conv.occupancy_to_msg(grid, 0.0)
    msg.data = [-1, 20, 50, 70]
    assert list(conv.occupancy_from_msg(msg).state[0]) == [UNKNOWN, FREE, UNKNOWN, OCCUPIED]
    msg.data = [0, 0, 0]
    with pytest.raises(conv.ConversionError, match="data"):
        conv.occupancy_from_msg(msg)
    msg.data = [0, 0, 0, 0]
    msg.info.origin.orientation = conv.yaw_to_quaternion(0.3)
    with pytest.raises(conv.ConversionError, match="rotated"):
        conv.occupancy_from_msg(msg)


def test_resample_map_onto_a_finer_offset_grid() -> None:
    state = np.array([[FREE, OCCUPIED], [UNKNOWN, FREE]], dtype=np.int8)
    received = conv.ReceivedMap(state=state, resolution=1.0, origin=(0.0, 0.0))
    out = conv.resample_map(received, (3, 5), 0.5, (-0.5, 0.0))
    # Column centres x = -0.25 (outside), 0.25, 0.75 (col 0), 1.25, 1.75 (col 1); rows y = 0.25, 0.75, 1.25.
    np.testing.assert_array_equal(
        out,
        [
            [UNKNOWN, FREE, FREE, OCCUPIED, OCCUPIED],
            [UNKNOWN, FREE, FREE, OCCUPIED, OCCUPIED],
            [UNKNOWN, UNKNOWN, UNKNOWN, FREE, FREE],
        ],
    )


def test_rgb_and_depth_round_trip() -> None:
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 256, (4, 5, 3), dtype=np.uint8)
    depth = rng.uniform(0.1, 9.0, (4, 5)).astype(np.float32)
    depth[0, 0] = np.inf
    np.testing.assert_array_equal(conv.rgb_from_msg(conv.rgb_to_msg(rgb, 1.0, "cam")), rgb)
    np.testing.assert_array_equal(conv.depth_from_msg(conv.depth_to_msg(depth, 1.0, "cam")), depth)


def test_segmentation_round_trip_keeps_negative_indices() -> None:
    segmentation = np.array([[-1, 0, 7], [2**20, -1, 3]], dtype=np.int32)
    msg = conv.segmentation_to_msg(segmentation, 2.0, "cam")
    assert msg.encoding == "32SC1" and msg.step == 12
    back = conv.segmentation_from_msg(msg)
    assert back.dtype == np.int32
    np.testing.assert_array_equal(back, segmentation)
    with pytest.raises(conv.ConversionError, match="not a segmentation encoding"):
        conv.segmentation_from_msg(conv.depth_to_msg(np.zeros((2, 3), np.float32), 2.0, "cam"))


def test_bgr_with_row_padding_and_millimetre_depth() -> None:
    msg = Image(height=1, width=2, encoding="bgr8", step=8)
    msg.data = [3, 2, 1, 6, 5, 4, 0, 0]  # two BGR pixels and two padding bytes
    np.testing.assert_array_equal(conv.rgb_from_msg(msg), [[[1, 2, 3], [4, 5, 6]]])
    mm = Image(height=1, width=2, encoding="16UC1", step=4)
    mm.data = np.array([1500, 0], dtype="<u2").view(np.uint8)
    np.testing.assert_array_equal(conv.depth_from_msg(mm), [[1.5, np.inf]])
    with pytest.raises(conv.ConversionError, match="encoding"):
        conv.rgb_from_msg(mm)


def test_camera_info_round_trip() -> None:
    k = CameraIntrinsics(width=160, height=120, fx=80.0, fy=81.0, cx=80.0, cy=59.0)
    back = conv.intrinsics_from_camera_info(conv.camera_info_to_msg(k, 0.0, "cam"), near=k.near, far=k.far)
    assert back == k


def test_path_round_trip_and_headings() -> None:
    path = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]])
    msg = conv.path_to_msg(path, 2.0)
    np.testing.assert_allclose(conv.path_from_msg(msg), path)
    headings = [conv.quaternion_to_yaw(p.pose.orientation) for p in msg.poses]
    assert headings == pytest.approx([0.0, math.pi / 2, math.pi / 2])
    assert len(conv.path_to_msg(np.zeros((0, 2)), 0.0).poses) == 0


def test_point_and_pose_stamped_round_trips() -> None:
    assert conv.xy_from_point_stamped(conv.point_stamped((1.5, -2.0), 3.0)) == (1.5, -2.0)
    pose = conv.pose2d_from_pose_stamped(conv.pose_stamped((4.0, 5.0), 1.0, 3.0))
    assert (pose.x, pose.y, pose.yaw) == pytest.approx((4.0, 5.0, 1.0))


def test_marker_array_replaces_the_previous_set() -> None:
    msg = conv.points_marker_array([[1.0, 2.0], [3.0, 4.0]], 0.0, "frontiers", labels=["a", "b"])
    assert msg.markers[0].action == Marker.DELETEALL
    np.testing.assert_allclose(conv.marker_points(msg), [[1.0, 2.0], [3.0, 4.0]])
    assert [m.text for m in msg.markers if m.type == Marker.TEXT_VIEW_FACING] == ["a", "b"]
