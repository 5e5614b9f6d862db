"""ROS 2 messages <-> ``memory.types`` and numpy: pure functions, no node, no I/O.

Conventions (REP 103 / 105 / 117 / 118): the map frame is ``map`` (x east, y north, z up, metres),
yaw is CCW from +x in radians; the robot frame has x forward, y left. ``nav_msgs/OccupancyGrid``
data is row-major from the origin cell with rows along +y, which is exactly ``memory.occupancy``'s
``(row, col)`` layout, so no flip is needed. Laser ranges outside ``[range_min, range_max]`` or
``inf`` mean no return; NaN is no measurement. Depth images are ``32FC1`` metres (``inf`` = nothing
within range) or ``16UC1`` millimetres (0 = no measurement). Segmentation images (simulation only)
are ``32SC1`` scene-object indices, ``-1`` where no object is seen.

Every malformed message raises :class:`ConversionError` naming the field.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from builtin_interfaces.msg import Time  # type: ignore[import-untyped]
from geometry_msgs.msg import Point, PointStamped, PoseStamped, Quaternion
from nav_msgs.msg import OccupancyGrid as OccupancyGridMsg
from nav_msgs.msg import Odometry, Path
from sensor_msgs.msg import CameraInfo, Image, PointCloud2, PointField
from sensor_msgs.msg import LaserScan as LaserScanMsg
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from executive.ros.params import CloudSlice
from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from memory.types import CameraIntrinsics, LaserScan, Pose2D

FloatArray = npt.NDArray[np.float64]

# Largest spread of the beam spacing still taken as uniform (a LaserScan message needs it), radians.
UNIFORM_ANGLE_TOL_RAD = 1e-6
# nav_msgs/OccupancyGrid values: -1 unknown, 0..100 occupancy probability in percent.
ROS_UNKNOWN, ROS_FREE, ROS_OCCUPIED = -1, 0, 100


class ConversionError(ValueError):
    """A message that cannot be converted; the text names the field and the reason."""


# ---------------------------------------------------------------------------- time and rotation


def time_to_msg(t: float) -> Time:
    """Seconds (ROS time) -> ``builtin_interfaces/Time``.

    Raises:
        ConversionError: for a negative or non-finite time.
    """
    if not (math.isfinite(t) and t >= 0.0):
        raise ConversionError(f"stamp: time must be finite and >= 0 s, got {t}")
    ns = round(t * 1e9)
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def time_from_msg(stamp: Time) -> float:
    """``builtin_interfaces/Time`` -> seconds."""
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


def header(t: float, frame_id: str) -> Header:
    """A header stamped ``t`` seconds in ``frame_id``."""
    return Header(stamp=time_to_msg(t), frame_id=frame_id)


def yaw_to_quaternion(yaw: float) -> Quaternion:
    """A rotation of ``yaw`` radians about +z."""
    return Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def quaternion_to_yaw(q: Quaternion) -> float:
    """The heading (rotation about +z, radians in ``(-pi, pi]``) of a quaternion; roll and pitch ignored."""
    siny = 2.0 * (q.w * q.z + q.x * q.y)
    cosy = 1.0 - 2.0 * (q.y * q.y + q.z * q.z)
    if siny == 0.0 and cosy == 0.0:
        raise ConversionError("orientation: quaternion has no defined heading")
    return math.atan2(siny, cosy)


# ---------------------------------------------------------------------------- pose


def pose_to_odometry(
    pose: Pose2D,
    t: float,
    frame_id: str = "map",
    child_frame_id: str = "base_link",
    v_mps: float = 0.0,
    omega_rps: float = 0.0,
) -> Odometry:
    """A planar pose (map frame) and its body-frame velocity -> ``nav_msgs/Odometry``."""
    msg = Odometry(header=header(t, frame_id), child_frame_id=child_frame_id)
    msg.pose.pose.position.x = float(pose.x)
    msg.pose.pose.position.y = float(pose.y)
    msg.pose.pose.orientation = yaw_to_quaternion(pose.yaw)
    msg.twist.twist.linear.x = float(v_mps)
    msg.twist.twist.angular.z = float(omega_rps)
    return msg


def odometry_to_pose(msg: Odometry) -> Pose2D:
    """``nav_msgs/Odometry`` -> the planar pose in the message's frame.

    Raises:
        ConversionError: for a non-finite position.
    """
    p = msg.pose.pose.position
    if not (math.isfinite(p.x) and math.isfinite(p.y)):
        raise ConversionError(f"pose.pose.position: not finite ({p.x}, {p.y})")
    return Pose2D(float(p.x), float(p.y), quaternion_to_yaw(msg.pose.pose.orientation))


def odometry_z(msg: Odometry) -> float:
    """The height of the odometry frame's origin, metres (the sensor for the CMU stack)."""
    return float(msg.pose.pose.position.z)


# ---------------------------------------------------------------------------- laser scans


def laser_scan_to_msg(
    scan: LaserScan, t: float, frame_id: str = "base_link", range_min: float = 0.0
) -> LaserScanMsg:
    """A ``memory.types.LaserScan`` -> ``sensor_msgs/LaserScan`` (no return -> ``inf``).

    Raises:
        ConversionError: when the beams are not evenly spaced (a LaserScan message cannot say so).
    """
    angles = np.asarray(scan.angles, dtype=np.float64)
    ranges = np.asarray(scan.ranges, dtype=np.float64).copy()
    if angles.shape != ranges.shape or angles.ndim != 1:
        raise ConversionError(f"scan: angles {angles.shape} and ranges {ranges.shape} differ")
    increment = 0.0
    if len(angles) >= 2:
        steps = np.diff(angles)
        increment = float(np.mean(steps))
        if float(np.max(np.abs(steps - increment))) > UNIFORM_ANGLE_TOL_RAD:
            raise ConversionError("scan.angles: beams are not evenly spaced")
    ranges[ranges >= scan.max_range] = np.inf
    msg = LaserScanMsg(header=header(t, frame_id))
    msg.angle_min = float(angles[0]) if len(angles) else 0.0
    msg.angle_max = float(angles[-1]) if len(angles) else 0.0
    msg.angle_increment = increment
    msg.range_min = float(range_min)
    msg.range_max = float(scan.max_range)
    msg.ranges = ranges.astype(np.float32)
    return msg


def laser_scan_from_msg(msg: LaserScanMsg) -> LaserScan:
    """``sensor_msgs/LaserScan`` -> ``memory.types.LaserScan``.

    Beams beyond ``range_max`` (or ``inf``) become "no return" (``inf``); NaN, negative ranges and
    returns below ``range_min`` become NaN (no measurement, dropped by the occupancy grid).

    Raises:
        ConversionError: for a non-positive ``range_max`` or non-finite angles.
    """
    if not (math.isfinite(msg.range_max) and msg.range_max > 0.0):
        raise ConversionError(f"range_max: must be a positive number of metres, got {msg.range_max}")
    if not (math.isfinite(msg.angle_min) and math.isfinite(msg.angle_increment)):
        raise ConversionError("angle_min/angle_increment: not finite")
    ranges = np.asarray(msg.ranges, dtype=np.float64)
    angles = msg.angle_min + msg.angle_increment * np.arange(len(ranges), dtype=np.float64)
    out = ranges.copy()
    out[~(ranges < msg.range_max)] = np.inf
    out[np.isnan(ranges) | (ranges < max(float(msg.range_min), 0.0)) | (ranges <= 0.0)] = np.nan
    return LaserScan(angles=angles, ranges=out, max_range=float(msg.range_max))


# ---------------------------------------------------------------------------- point clouds

_FIELD_DTYPES = {
    PointField.INT8: "i1",
    PointField.UINT8: "u1",
    PointField.INT16: "i2",
    PointField.UINT16: "u2",
    PointField.INT32: "i4",
    PointField.UINT32: "u4",
    PointField.FLOAT32: "f4",
    PointField.FLOAT64: "f8",
}


def point_cloud_from_xyz(points: npt.ArrayLike, t: float, frame_id: str = "map") -> PointCloud2:
    """``(N, 3)`` points (metres) -> an unordered ``sensor_msgs/PointCloud2`` with float32 x, y, z."""
    pts = np.asarray(points, dtype=np.float32).reshape(-1, 3)
    msg = PointCloud2(header=header(t, frame_id), height=1, width=len(pts), is_bigendian=False, is_dense=True)
    msg.fields = [
        PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1) for i, n in enumerate("xyz")
    ]
    msg.point_step = 12
    msg.row_step = 12 * len(pts)
    msg.data = np.ascontiguousarray(pts).view(np.uint8).reshape(-1)
    return msg


def point_cloud_xyz(msg: PointCloud2) -> FloatArray:
    """The finite ``(N, 3)`` x, y, z of a ``sensor_msgs/PointCloud2`` (any layout), float64 metres.

    Raises:
        ConversionError: when x, y or z is missing or the buffer is shorter than the header says.
    """
    fields = {f.name: f for f in msg.fields}
    missing = [n for n in "xyz" if n not in fields]
    if missing:
        raise ConversionError(f"fields: the cloud has no {', '.join(missing)} field")
    n_points = int(msg.width) * int(msg.height)
    if n_points == 0:
        return np.zeros((0, 3), dtype=np.float64)
    order = ">" if msg.is_bigendian else "<"
    names, formats, offsets = [], [], []
    for name in "xyz":
        f = fields[name]
        if f.datatype not in _FIELD_DTYPES:
            raise ConversionError(f"fields.{name}: unknown datatype {f.datatype}")
        names.append(name)
        formats.append(order + _FIELD_DTYPES[f.datatype])
        offsets.append(int(f.offset))
    dtype = np.dtype(
        {"names": names, "formats": formats, "offsets": offsets, "itemsize": int(msg.point_step)}
    )
    raw = np.asarray(msg.data, dtype=np.uint8)
    row_step = int(msg.row_step) or int(msg.point_step) * int(msg.width)
    if len(raw) < row_step * (int(msg.height) - 1) + int(msg.point_step) * int(msg.width):
        raise ConversionError(f"data: {len(raw)} bytes is shorter than {msg.height} rows of {row_step} bytes")
    rows = []
    for r in range(int(msg.height)):
        chunk = raw[r * row_step : r * row_step + int(msg.point_step) * int(msg.width)]
        rows.append(np.frombuffer(chunk.tobytes(), dtype=dtype, count=int(msg.width)))
    rec = np.concatenate(rows)
    xyz = np.stack([rec["x"], rec["y"], rec["z"]], axis=1).astype(np.float64)
    return xyz[np.isfinite(xyz).all(axis=1)]


def cloud_to_scan(points_robot: npt.ArrayLike, params: CloudSlice) -> LaserScan:
    """Flatten points in the robot frame (x forward, y left, z up from the odometry origin) into a scan.

    A bin's range is its nearest point inside the height band. A bin whose points all lie outside
    the band (floor, ceiling) saw open space: no return (``inf``). A bin with no point at all has
    no measurement (NaN), so sparse clouds never clear space they did not look at.
    """
    pts = np.asarray(points_robot, dtype=np.float64).reshape(-1, 3)
    angles = -math.pi + (2.0 * math.pi / params.beams) * np.arange(params.beams, dtype=np.float64)
    ranges = np.full(params.beams, np.nan)
    rho = np.hypot(pts[:, 0], pts[:, 1])
    keep = (rho >= params.min_range_m) & (rho <= params.max_range_m)
    pts, rho = pts[keep], rho[keep]
    if len(pts):
        phi = np.arctan2(pts[:, 1], pts[:, 0])
        # Bin k is centred on angles[k].
        bins = (
            np.floor((phi + math.pi) / (2.0 * math.pi) * params.beams + 0.5).astype(np.int64) % params.beams
        )
        seen = np.zeros(params.beams, dtype=bool)
        seen[bins] = True
        ranges[seen] = np.inf
        band = (pts[:, 2] >= params.z_min_m) & (pts[:, 2] <= params.z_max_m)
        nearest = np.full(params.beams, np.inf)
        np.minimum.at(nearest, bins[band], rho[band])
        hit = np.isfinite(nearest)
        ranges[hit] = nearest[hit]
    return LaserScan(angles=angles, ranges=ranges, max_range=params.max_range_m)


def map_points_to_robot(points_map: npt.ArrayLike, pose: Pose2D, z_origin: float) -> FloatArray:
    """Points in the map frame -> the robot frame of ``pose`` whose origin is at height ``z_origin``."""
    pts = np.asarray(points_map, dtype=np.float64).reshape(-1, 3)
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    dx, dy = pts[:, 0] - pose.x, pts[:, 1] - pose.y
    return np.stack([c * dx + s * dy, -s * dx + c * dy, pts[:, 2] - z_origin], axis=1)


# ---------------------------------------------------------------------------- occupancy grids


@dataclass(frozen=True)
class ReceivedMap:
    """A ``nav_msgs/OccupancyGrid`` decoded into ``memory.occupancy`` states.

    Attributes:
        state: ``(H, W)`` int8 UNKNOWN / FREE / OCCUPIED, rows along +y.
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
        t: the message stamp, seconds.
    """

    state: npt.NDArray[np.int8]
    resolution: float
    origin: tuple[float, float]
    t: float = 0.0


def occupancy_to_msg(grid: OccupancyGrid, t: float, frame_id: str = "map") -> OccupancyGridMsg:
    """``memory.occupancy.OccupancyGrid`` -> ``nav_msgs/OccupancyGrid`` (unknown -1, free 0, occupied 100)."""
    msg = OccupancyGridMsg(header=header(t, frame_id))
    msg.info.map_load_time = time_to_msg(t)
    msg.info.resolution = float(grid.resolution)
    msg.info.height, msg.info.width = grid.shape
    msg.info.origin.position.x, msg.info.origin.position.y = grid.origin
    msg.info.origin.orientation.w = 1.0
    data = np.full(grid.state.shape, ROS_UNKNOWN, dtype=np.int8)
    data[grid.state == FREE] = ROS_FREE
    data[grid.state == OCCUPIED] = ROS_OCCUPIED
    msg.data = data.reshape(-1)
    return msg


def occupancy_from_msg(msg: OccupancyGridMsg, occupied_min: int = 65, free_max: int = 25) -> ReceivedMap:
    """``nav_msgs/OccupancyGrid`` -> :class:`ReceivedMap` (map_server's default thresholds, percent).

    Raises:
        ConversionError: for a rotated origin, a bad resolution or a data length that does not match.
    """
    info = msg.info
    if not (math.isfinite(info.resolution) and info.resolution > 0.0):
        raise ConversionError(f"info.resolution: must be > 0 m, got {info.resolution}")
    if abs(quaternion_to_yaw(info.origin.orientation)) > 1e-6:
        raise ConversionError("info.origin.orientation: rotated maps are not supported")
    h, w = int(info.height), int(info.width)
    data = np.asarray(msg.data, dtype=np.int8)
    if data.size != h * w:
        raise ConversionError(f"data: {data.size} cells for a {h} x {w} map")
    values = data.reshape(h, w)
    state = np.full((h, w), UNKNOWN, dtype=np.int8)
    state[(values >= 0) & (values <= free_max)] = FREE
    state[values >= occupied_min] = OCCUPIED
    origin = (float(info.origin.position.x), float(info.origin.position.y))
    return ReceivedMap(
        state=state, resolution=float(info.resolution), origin=origin, t=time_from_msg(msg.header.stamp)
    )


def resample_map(
    received: ReceivedMap, shape: tuple[int, int], resolution: float, origin: tuple[float, float]
) -> npt.NDArray[np.int8]:
    """The received map's state at the centre of every cell of another grid (UNKNOWN outside it).

    Args:
        received: the decoded map.
        shape: ``(rows, cols)`` of the target grid.
        resolution: the target grid's cell size, metres.
        origin: the target grid's lower-left corner, map frame, metres.
    """
    rows, cols = shape
    xs = origin[0] + (np.arange(cols) + 0.5) * resolution
    ys = origin[1] + (np.arange(rows) + 0.5) * resolution
    c = np.floor((xs - received.origin[0]) / received.resolution).astype(np.int64)
    r = np.floor((ys - received.origin[1]) / received.resolution).astype(np.int64)
    h, w = received.state.shape
    out = np.full(shape, UNKNOWN, dtype=np.int8)
    rin, cin = (r >= 0) & (r < h), (c >= 0) & (c < w)
    out[np.ix_(rin, cin)] = received.state[np.ix_(r[rin], c[cin])]
    return out


# ---------------------------------------------------------------------------- images


def rgb_to_msg(rgb: npt.NDArray[np.uint8], t: float, frame_id: str) -> Image:
    """``(H, W, 3)`` uint8 RGB -> ``sensor_msgs/Image`` (``rgb8``)."""
    img = np.ascontiguousarray(rgb, dtype=np.uint8)
    if img.ndim != 3 or img.shape[2] != 3:
        raise ConversionError(f"rgb: expected (H, W, 3) uint8, got {img.shape}")
    h, w, _ = img.shape
    return Image(
        header=header(t, frame_id),
        height=h,
        width=w,
        encoding="rgb8",
        is_bigendian=0,
        step=3 * w,
        data=img.reshape(-1),
    )


def depth_to_msg(depth: npt.NDArray[np.float32], t: float, frame_id: str) -> Image:
    """``(H, W)`` float32 metres -> ``sensor_msgs/Image`` (``32FC1``, ``inf`` kept)."""
    img = np.ascontiguousarray(depth, dtype="<f4")
    if img.ndim != 2:
        raise ConversionError(f"depth: expected (H, W) float32, got {img.shape}")
    h, w = img.shape
    return Image(
        header=header(t, frame_id),
        height=h,
        width=w,
        encoding="32FC1",
        is_bigendian=0,
        step=4 * w,
        data=img.view(np.uint8).reshape(-1),
    )


def segmentation_to_msg(segmentation: npt.NDArray[np.int32], t: float, frame_id: str) -> Image:
    """``(H, W)`` int32 object indices (``-1``: none) -> ``sensor_msgs/Image`` ``32SC1`` (simulation only)."""
    img = np.ascontiguousarray(segmentation, dtype="<i4")
    if img.ndim != 2:
        raise ConversionError(f"segmentation: expected (H, W) int32, got {img.shape}")
    h, w = img.shape
    return Image(
        header=header(t, frame_id),
        height=h,
        width=w,
        encoding="32SC1",
        is_bigendian=0,
        step=4 * w,
        data=img.view(np.uint8).reshape(-1),
    )


def segmentation_from_msg(msg: Image) -> npt.NDArray[np.int32]:
    """``sensor_msgs/Image`` (``32SC1``) -> ``(H, W)`` int32 object indices.

    Raises:
        ConversionError: for another encoding or a short buffer.
    """
    if msg.encoding.upper() != "32SC1":
        raise ConversionError(f"encoding: {msg.encoding!r} is not a segmentation encoding (32SC1)")
    order = ">" if msg.is_bigendian else "<"
    h, w = int(msg.height), int(msg.width)
    return _pixels(msg, 4).copy().view(order + "i4").reshape(h, w).astype(np.int32)


_RGB_LAYOUTS = {
    "rgb8": (3, (0, 1, 2)),
    "bgr8": (3, (2, 1, 0)),
    "rgba8": (4, (0, 1, 2)),
    "bgra8": (4, (2, 1, 0)),
}


def _pixels(msg: Image, bytes_per_pixel: int) -> npt.NDArray[np.uint8]:
    """The image bytes as ``(H, W * bpp)`` rows, with any row padding removed."""
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    if step < w * bytes_per_pixel:
        raise ConversionError(f"step: {step} bytes is less than {w} pixels of {bytes_per_pixel} bytes")
    raw = np.asarray(msg.data, dtype=np.uint8)
    if raw.size < h * step:
        raise ConversionError(f"data: {raw.size} bytes for {h} rows of {step} bytes")
    return raw[: h * step].reshape(h, step)[:, : w * bytes_per_pixel]


def rgb_from_msg(msg: Image) -> npt.NDArray[np.uint8]:
    """``sensor_msgs/Image`` (``rgb8``, ``bgr8``, ``rgba8``, ``bgra8``, ``mono8``) -> ``(H, W, 3)`` uint8 RGB.

    Raises:
        ConversionError: for another encoding or a short buffer.
    """
    enc = msg.encoding.lower()
    h, w = int(msg.height), int(msg.width)
    if enc == "mono8":
        grey = _pixels(msg, 1).reshape(h, w)
        return np.repeat(grey[:, :, None], 3, axis=2)
    if enc not in _RGB_LAYOUTS:
        raise ConversionError(f"encoding: {msg.encoding!r} is not a colour encoding vlnav reads")
    channels, order = _RGB_LAYOUTS[enc]
    px = _pixels(msg, channels).reshape(h, w, channels)
    return np.ascontiguousarray(px[:, :, list(order)])


def depth_from_msg(msg: Image) -> npt.NDArray[np.float32]:
    """``sensor_msgs/Image`` (``32FC1`` metres or ``16UC1`` millimetres) -> ``(H, W)`` float32 metres.

    A ``16UC1`` zero (no measurement) becomes ``inf``, as the simulator reports pixels that see nothing.

    Raises:
        ConversionError: for another encoding or a short buffer.
    """
    enc = msg.encoding.upper()
    h, w = int(msg.height), int(msg.width)
    order = ">" if msg.is_bigendian else "<"
    if enc == "32FC1":
        return _pixels(msg, 4).copy().view(order + "f4").reshape(h, w).astype(np.float32)
    if enc in ("16UC1", "MONO16"):
        mm = _pixels(msg, 2).copy().view(order + "u2").reshape(h, w)
        metres = mm.astype(np.float32) / np.float32(1000.0)
        metres[mm == 0] = np.inf
        return metres
    raise ConversionError(f"encoding: {msg.encoding!r} is not a depth encoding vlnav reads")


def camera_info_to_msg(intrinsics: CameraIntrinsics, t: float, frame_id: str) -> CameraInfo:
    """Pinhole intrinsics -> ``sensor_msgs/CameraInfo`` (no distortion)."""
    k = intrinsics
    msg = CameraInfo(header=header(t, frame_id), width=k.width, height=k.height, distortion_model="plumb_bob")
    msg.d = [0.0] * 5
    msg.k = [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0]
    msg.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.p = [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg


def intrinsics_from_camera_info(msg: CameraInfo, near: float = 0.05, far: float = 20.0) -> CameraIntrinsics:
    """``sensor_msgs/CameraInfo`` -> pinhole intrinsics (pixels), with the given depth range (metres).

    Raises:
        ConversionError: for a zero focal length or image size.
    """
    fx, fy, cx, cy = float(msg.k[0]), float(msg.k[4]), float(msg.k[2]), float(msg.k[5])
    if not (fx > 0 and fy > 0):
        raise ConversionError(f"k: focal lengths must be > 0 px, got fx={fx}, fy={fy}")
    if not (msg.width > 0 and msg.height > 0):
        raise ConversionError(f"width/height: must be > 0 px, got {msg.width} x {msg.height}")
    return CameraIntrinsics(
        width=int(msg.width), height=int(msg.height), fx=fx, fy=fy, cx=cx, cy=cy, near=near, far=far
    )


# ---------------------------------------------------------------------------- paths and goals


def path_to_msg(path: npt.ArrayLike, t: float, frame_id: str = "map") -> Path:
    """``(N, 2)`` waypoints (metres, map frame) -> ``nav_msgs/Path``; each pose faces the next waypoint."""
    pts = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    msg = Path(header=header(t, frame_id))
    if len(pts) == 0:
        return msg
    # Pose i faces along segment i; the last pose keeps the last segment's heading.
    steps = np.diff(pts, axis=0)
    yaws = np.arctan2(steps[:, 1], steps[:, 0]) if len(steps) else np.zeros(0)
    yaws = np.append(yaws, yaws[-1] if len(yaws) else 0.0)
    for (x, y), yaw in zip(pts, yaws, strict=True):
        msg.poses.append(pose_stamped((float(x), float(y)), float(yaw), t, frame_id))
    return msg


def path_from_msg(msg: Path) -> FloatArray:
    """``nav_msgs/Path`` -> ``(N, 2)`` waypoints, metres."""
    return np.array([[p.pose.position.x, p.pose.position.y] for p in msg.poses], dtype=np.float64).reshape(
        -1, 2
    )


def point_stamped(xy: tuple[float, float], t: float, frame_id: str = "map", z: float = 0.0) -> PointStamped:
    """A map-frame point -> ``geometry_msgs/PointStamped`` (the CMU stack's ``/way_point``)."""
    return PointStamped(header=header(t, frame_id), point=Point(x=float(xy[0]), y=float(xy[1]), z=float(z)))


def xy_from_point_stamped(msg: PointStamped) -> tuple[float, float]:
    """``geometry_msgs/PointStamped`` -> ``(x, y)`` metres.

    Raises:
        ConversionError: for a non-finite point.
    """
    x, y = float(msg.point.x), float(msg.point.y)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ConversionError(f"point: not finite ({x}, {y})")
    return (x, y)


def pose_stamped(xy: tuple[float, float], yaw: float, t: float, frame_id: str = "map") -> PoseStamped:
    """A map-frame planar pose -> ``geometry_msgs/PoseStamped`` (Nav2's ``/goal_pose``)."""
    msg = PoseStamped(header=header(t, frame_id))
    msg.pose.position.x, msg.pose.position.y = float(xy[0]), float(xy[1])
    msg.pose.orientation = yaw_to_quaternion(yaw)
    return msg


def pose2d_from_pose_stamped(msg: PoseStamped) -> Pose2D:
    """``geometry_msgs/PoseStamped`` -> planar pose.

    Raises:
        ConversionError: for a non-finite position.
    """
    p = msg.pose.position
    if not (math.isfinite(p.x) and math.isfinite(p.y)):
        raise ConversionError(f"pose.position: not finite ({p.x}, {p.y})")
    return Pose2D(float(p.x), float(p.y), quaternion_to_yaw(msg.pose.orientation))


# ---------------------------------------------------------------------------- markers


def _rgba(color: tuple[float, float, float, float]) -> ColorRGBA:
    return ColorRGBA(r=float(color[0]), g=float(color[1]), b=float(color[2]), a=float(color[3]))


def points_marker_array(
    points: npt.ArrayLike,
    t: float,
    ns: str,
    frame_id: str = "map",
    color: tuple[float, float, float, float] = (1.0, 0.55, 0.0, 1.0),
    diameter_m: float = 0.15,
    labels: list[str] | None = None,
) -> MarkerArray:
    """Map-frame points as RViz markers: a DELETEALL (drops the previous set), one SPHERE_LIST, and a
    TEXT_VIEW_FACING marker per label when ``labels`` is given."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    clear = Marker(header=header(t, frame_id), ns=ns, id=0, action=Marker.DELETEALL)
    spheres = Marker(header=header(t, frame_id), ns=ns, id=1, type=Marker.SPHERE_LIST, action=Marker.ADD)
    spheres.pose.orientation.w = 1.0
    spheres.scale.x = spheres.scale.y = spheres.scale.z = float(diameter_m)
    spheres.color = _rgba(color)
    spheres.points = [Point(x=float(x), y=float(y), z=0.05) for x, y in pts]
    markers = [clear, spheres]
    for i, text in enumerate(labels or []):
        label = Marker(header=header(t, frame_id), ns=ns + "/labels", id=2 + i, type=Marker.TEXT_VIEW_FACING)
        label.pose.position.x, label.pose.position.y, label.pose.position.z = (
            float(pts[i, 0]),
            float(pts[i, 1]),
            0.5,
        )
        label.pose.orientation.w = 1.0
        label.scale.z = 0.25
        label.color = _rgba((1.0, 1.0, 1.0, 1.0))
        label.text = text
        markers.append(label)
    return MarkerArray(markers=markers)


def marker_points(msg: MarkerArray) -> FloatArray:
    """The ``(N, 2)`` points of every SPHERE_LIST in a :func:`points_marker_array` message, metres."""
    pts = [
        [p.x, p.y]
        for m in msg.markers
        if m.type == Marker.SPHERE_LIST and m.action == Marker.ADD
        for p in m.points
    ]
    return np.array(pts, dtype=np.float64).reshape(-1, 2)
