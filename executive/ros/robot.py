"""``RosRobot``: ``trees.protocols.Robot`` over ROS 2 topics.

Inputs: ``nav_msgs/Odometry`` (the pose, map frame) and one scan source, a planar
``sensor_msgs/LaserScan``, a ``sensor_msgs/PointCloud2`` flattened to a planar scan (the CMU
stack's ``/registered_scan``, registered in the map frame) or a ``nav_msgs/OccupancyGrid`` merged
into the mission map; optionally RGB-D cameras (from the simulator also their segmentation
images, ``32SC1``). Outputs: ``/way_point``
(``geometry_msgs/PointStamped``: the next path vertex, or a look-ahead point, re-published as the
robot advances) or ``/goal_pose`` (``geometry_msgs/PoseStamped``: the path's end, once per path),
and the whole path on ``/vlnav/path``.

Stopping. ``stop()`` drops the path and commands the robot to hold where it is (a way point or
goal pose at its latest position: FAR and Nav2 both stop there), then publishes nothing more.

Recovery motions. ``back_off(d)`` and ``rotate(a)`` go out on the same command output as paths,
as one target computed from the latest pose (the robot's stack does the driving and its own
collision checks): a back-off is the point ``d`` metres straight behind the robot (a goal pose
there keeps the current heading, so a stack that can reverse backs straight up); a turn is a goal
pose at the robot's position with the heading turned by ``a``. A way point carries no heading, so
in ``way_point`` mode a turn is the point :data:`TURN_WAY_POINT_M` away in the new heading,
which the local planner turns toward (it may creep forward a little). Way points are
re-published while the motion lasts, goal poses are sent once; ``stop()`` ends either.

Staleness. Ages are measured on the node's clock from when a message *arrived* (robust to clock
skew between the robot and this machine). ``observe()`` raises :class:`StaleInputError` when the
pose or the scan is older than its limit; a wall-clock watchdog does the same check while a path
is being followed and stops the robot at once, even if the mission thread is busy. With
``scan_source: map`` only the pose is checked (maps are latched and rarely republished).

Threading: subscriptions and timers run on the node's executor thread, the Robot methods on the
mission thread; one lock guards the shared state.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import OccupancyGrid as OccupancyGridMsg
from nav_msgs.msg import Odometry, Path
from rclpy.clock import Clock as RclpyClock
from rclpy.clock import ClockType
from rclpy.node import Node
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from sensor_msgs.msg import LaserScan as LaserScanMsg

from executive.ros import conversions as conv
from executive.ros import qos
from executive.ros.params import CameraParams, RosRobotParams
from executive.ros.sim_topics import robot_cameras
from memory.occupancy import FREE, OCCUPIED, GridUpdate, OccupancyGrid
from memory.types import CameraFrame, CameraIntrinsics, LaserScan, Observation, Pose2D

log = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]
PATH_TOPIC = "/vlnav/path"
TURN_WAY_POINT_M = 0.5
"""In ``way_point`` mode, a turn is commanded as a way point this far away in the new heading, metres."""
# Odometry samples kept to find the pose at a scan's or image's stamp.
_POSE_HISTORY = 200


class StaleInputError(RuntimeError):
    """The pose or the scan is missing or too old.

    Attributes:
        input: ``pose`` or ``scan``.
        topic: the topic it comes from.
        age_s: seconds since the last message arrived, ``None`` if none ever did.
        limit_s: the allowed age, seconds.
    """

    def __init__(self, input_name: str, topic: str, age_s: float | None, limit_s: float) -> None:
        if age_s is None:
            text = f"stale {input_name}: nothing received on {topic} yet"
        else:
            text = f"stale {input_name}: last {topic} message {age_s:.2f} s ago (limit {limit_s:.2f} s)"
        super().__init__(text)
        self.input = input_name
        self.topic = topic
        self.age_s = age_s
        self.limit_s = limit_s


# ---------------------------------------------------------------------------- path geometry (pure)


def path_arclength(path: FloatArray) -> FloatArray:
    """Cumulative length at each vertex of an ``(N, 2)`` polyline, metres (starts at 0)."""
    if len(path) < 2:
        return np.zeros(len(path))
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])


def project_onto_path(path: FloatArray, xy: tuple[float, float], min_s: float = 0.0) -> float:
    """Arclength (metres) of the point of ``path`` nearest to ``xy``, never less than ``min_s``.

    Only the part of the path at or beyond ``min_s`` is searched, so progress never runs backwards
    along a path that passes near itself.
    """
    s = path_arclength(path)
    if len(path) < 2:
        return 0.0
    a, b = path[:-1], path[1:]
    seg = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", seg, seg), 1e-18)
    p = np.asarray(xy, dtype=np.float64)
    u = np.clip(np.einsum("ij,ij->i", p - a, seg) / length2, 0.0, 1.0)
    foot = a + u[:, None] * seg
    dist = np.linalg.norm(foot - p, axis=1)
    along = s[:-1] + u * np.sqrt(length2)
    dist[s[1:] < min_s] = np.inf
    best = int(np.argmin(dist))
    return float(max(min_s, along[best]))


def point_at(path: FloatArray, s_m: float) -> tuple[float, float]:
    """The point of ``path`` at arclength ``s_m`` (clamped to the path), metres."""
    s = path_arclength(path)
    s_m = min(max(s_m, 0.0), float(s[-1]))
    i = int(np.searchsorted(s, s_m, side="right")) - 1
    i = min(max(i, 0), len(path) - 2) if len(path) >= 2 else 0
    if len(path) < 2 or s[i + 1] <= s[i]:
        return (float(path[i, 0]), float(path[i, 1]))
    u = (s_m - s[i]) / (s[i + 1] - s[i])
    x, y = path[i] + u * (path[i + 1] - path[i])
    return (float(x), float(y))


def next_vertex(path: FloatArray, s_m: float, reached_m: float) -> tuple[float, float]:
    """The first vertex more than ``reached_m`` ahead of arclength ``s_m``, or the last vertex."""
    s = path_arclength(path)
    ahead = np.nonzero(s > s_m + reached_m)[0]
    i = int(ahead[0]) if len(ahead) else len(path) - 1
    return (float(path[i, 0]), float(path[i, 1]))


def final_heading(path: FloatArray, fallback: float = 0.0) -> float:
    """Heading of the path's last non-zero segment, radians (``fallback`` for a point path)."""
    for i in range(len(path) - 1, 0, -1):
        d = path[i] - path[i - 1]
        if float(np.hypot(d[0], d[1])) > 1e-9:
            return math.atan2(float(d[1]), float(d[0]))
    return fallback


# ---------------------------------------------------------------------------- map input


def apply_map_state(grid: OccupancyGrid, state: npt.NDArray[np.int8]) -> GridUpdate:
    """Overwrite ``grid`` with an externally built state (``/map`` input) and report what changed.

    The log-odds of every changed cell are set to the clamp of its new state (0 for unknown), so
    later scans, if any, add evidence on a consistent base.
    """
    if state.shape != grid.state.shape:
        raise ValueError(f"map state {state.shape} does not match the grid {grid.state.shape}")
    changed = np.argwhere(state != grid.state).astype(np.int64)
    if len(changed) == 0:
        return GridUpdate(slice(0, 0), slice(0, 0), changed.reshape(0, 2))
    r, c = changed[:, 0], changed[:, 1]
    new = state[r, c]
    grid.state[r, c] = new
    p = grid.params
    grid.log_odds[r, c] = np.where(
        new == OCCUPIED, p.max_log_odds, np.where(new == FREE, p.min_log_odds, 0.0)
    )
    return GridUpdate(
        rows=slice(int(r.min()), int(r.max()) + 1),
        cols=slice(int(c.min()), int(c.max()) + 1),
        changed=changed,
    )


# ---------------------------------------------------------------------------- cameras


@dataclass
class _CameraState:
    """The latest unpaired colour and depth of one camera, and its intrinsics."""

    params: CameraParams
    intrinsics: CameraIntrinsics | None = None
    color: tuple[float, npt.NDArray[np.uint8]] | None = None
    depth: tuple[float, npt.NDArray[np.float32]] | None = None
    segmentation: tuple[float, npt.NDArray[np.int32]] | None = None


class RosRobot:
    """The robot seen through ROS topics; implements ``trees.protocols.Robot``.

    Args:
        node: the node to create subscriptions, publishers and timers on (someone spins it).
        params: topics, staleness limits and the command output.

    Attributes:
        waypoints_sent: commands published (way points or goal poses, holds included).
        stops: how many times :meth:`stop` ran (including watchdog stops).
        last_command_xy: the latest commanded point (map frame, metres), holds included.
        last_command_yaw: the heading of the latest command (map frame, radians; a way point's
            is the direction it was meant for).
    """

    def __init__(self, node: Node, params: RosRobotParams | None = None) -> None:
        self.node = node
        self.params = params or RosRobotParams()
        p = self.params
        self._lock = threading.Lock()
        self._poses: deque[tuple[float, Pose2D, float]] = deque(maxlen=_POSE_HISTORY)  # (stamp, pose, z)
        self._pose_rx: float | None = None
        self._scan: tuple[Pose2D, LaserScan] | None = None
        self._scan_rx: float | None = None
        self._pending_map: conv.ReceivedMap | None = None
        self._map_consumer: Callable[[conv.ReceivedMap], None] | None = None
        self._frames: list[CameraFrame] = []
        self._path: FloatArray | None = None
        self._progress_s = 0.0
        self._motion: tuple[tuple[float, float], float] | None = None  # (target xy, heading)
        self.waypoints_sent = 0
        self.stops = 0
        self._halt_error: StaleInputError | None = None
        self.last_command_xy: tuple[float, float] | None = None
        self.last_command_yaw: float | None = None

        node.create_subscription(Odometry, p.odometry_topic, self._on_odometry, qos.sensor_qos())
        if p.scan_source == "scan":
            node.create_subscription(LaserScanMsg, p.scan_topic, self._on_scan, qos.sensor_qos())
        elif p.scan_source == "cloud":
            node.create_subscription(PointCloud2, p.cloud_topic, self._on_cloud, qos.sensor_qos())
        else:
            node.create_subscription(OccupancyGridMsg, p.map_topic, self._on_map, qos.map_input_qos())
        self._cameras: dict[str, _CameraState] = {}
        for cam in robot_cameras(p):
            self._cameras[cam.name] = _CameraState(cam)
            if cam.segmentation_topic is not None:
                node.create_subscription(
                    Image, cam.segmentation_topic, self._camera_cb(cam.name, "segmentation"), qos.sensor_qos()
                )
            node.create_subscription(
                Image, cam.color_topic, self._camera_cb(cam.name, "color"), qos.sensor_qos()
            )
            node.create_subscription(
                Image, cam.depth_topic, self._camera_cb(cam.name, "depth"), qos.sensor_qos()
            )
            node.create_subscription(
                CameraInfo, cam.info_topic, self._camera_cb(cam.name, "info"), qos.sensor_qos()
            )
        if p.command == "way_point":
            self._way_point_pub = node.create_publisher(PointStamped, p.way_point_topic, qos.command_qos())
        else:
            self._goal_pub = node.create_publisher(PoseStamped, p.goal_pose_topic, qos.command_qos())
        self._path_pub = node.create_publisher(Path, PATH_TOPIC, qos.latched_state_qos())
        node.create_timer(1.0 / p.republish_hz, self._republish)
        # The watchdog runs on wall time: under sim time a dead simulator also stops ROS time.
        node.create_timer(
            1.0 / p.watchdog_hz, self._watchdog, clock=RclpyClock(clock_type=ClockType.STEADY_TIME)
        )

    # ------------------------------------------------------------------ topics in
    @property
    def scan_topic(self) -> str:
        """The topic of the configured scan source."""
        p = self.params
        return {"scan": p.scan_topic, "cloud": p.cloud_topic, "map": p.map_topic}[p.scan_source]

    def _now(self) -> float:
        return self.node.get_clock().now().nanoseconds * 1e-9

    def _on_odometry(self, msg: Odometry) -> None:
        try:
            pose = conv.odometry_to_pose(msg)
        except conv.ConversionError as exc:
            log.warning("dropping odometry: %s", exc)
            return
        with self._lock:
            self._poses.append((conv.time_from_msg(msg.header.stamp), pose, conv.odometry_z(msg)))
            self._pose_rx = self._now()

    def _pose_at(self, stamp: float) -> tuple[Pose2D, float] | None:
        """The odometry sample nearest in time to ``stamp`` (call with the lock held)."""
        if not self._poses:
            return None
        _, pose, z = min(self._poses, key=lambda item: abs(item[0] - stamp))
        return pose, z

    def _on_scan(self, msg: LaserScanMsg) -> None:
        try:
            scan = conv.laser_scan_from_msg(msg)
        except conv.ConversionError as exc:
            log.warning("dropping scan: %s", exc)
            return
        with self._lock:
            matched = self._pose_at(conv.time_from_msg(msg.header.stamp))
            if matched is None:
                return
            self._scan, self._scan_rx = (matched[0], scan), self._now()

    def _on_cloud(self, msg: PointCloud2) -> None:
        try:
            points = conv.point_cloud_xyz(msg)
        except conv.ConversionError as exc:
            log.warning("dropping cloud: %s", exc)
            return
        with self._lock:
            matched = self._pose_at(conv.time_from_msg(msg.header.stamp))
            if matched is None:
                return
            pose, z = matched
        if msg.header.frame_id == self.params.map_frame:
            points = conv.map_points_to_robot(points, pose, z)
        scan = conv.cloud_to_scan(points, self.params.cloud)
        with self._lock:
            self._scan, self._scan_rx = (pose, scan), self._now()

    def _on_map(self, msg: OccupancyGridMsg) -> None:
        try:
            received = conv.occupancy_from_msg(msg)
        except conv.ConversionError as exc:
            log.warning("dropping map: %s", exc)
            return
        with self._lock:
            self._pending_map, self._scan_rx = received, self._now()

    def _camera_cb(self, name: str, kind: str) -> Callable[[object], None]:
        def callback(msg: object) -> None:
            try:
                self._on_camera(name, kind, msg)
            except conv.ConversionError as exc:
                log.warning("dropping %s %s image: %s", name, kind, exc)

        return callback

    def _on_camera(self, name: str, kind: str, msg: object) -> None:
        cam = self._cameras[name]
        if isinstance(msg, CameraInfo):
            cam.intrinsics = conv.intrinsics_from_camera_info(msg)
            return
        assert isinstance(msg, Image)
        stamp = conv.time_from_msg(msg.header.stamp)
        if kind == "color":
            cam.color = (stamp, conv.rgb_from_msg(msg))
        elif kind == "depth":
            cam.depth = (stamp, conv.depth_from_msg(msg))
        else:
            cam.segmentation = (stamp, conv.segmentation_from_msg(msg))
        if cam.color is None or cam.depth is None or cam.intrinsics is None:
            return
        skew = cam.params.max_skew_s
        if abs(cam.color[0] - cam.depth[0]) > skew:
            return
        wants_segmentation = cam.params.segmentation_topic is not None
        if wants_segmentation and (
            cam.segmentation is None or abs(cam.color[0] - cam.segmentation[0]) > skew
        ):
            return
        with self._lock:
            matched = self._pose_at(cam.color[0])
            if matched is None:
                return
            self._frames.append(_camera_frame(cam, matched[0]))
        cam.color = cam.depth = cam.segmentation = None

    # ------------------------------------------------------------------ staleness
    def input_ages(self) -> dict[str, float | None]:
        """Seconds since the last pose and scan arrived (node clock); ``None`` if never."""
        now = self._now()
        with self._lock:
            return {
                "pose": None if self._pose_rx is None else now - self._pose_rx,
                "scan": None if self._scan_rx is None else now - self._scan_rx,
            }

    def check_inputs(self) -> None:
        """Raise :class:`StaleInputError` if the pose or (except for map input) the scan is stale."""
        p = self.params
        ages = self.input_ages()
        pose_age = ages["pose"]
        if pose_age is None or pose_age > p.stale_pose_s:
            raise StaleInputError("pose", p.odometry_topic, pose_age, p.stale_pose_s)
        scan_age = ages["scan"]
        if scan_age is None or (p.scan_source != "map" and scan_age > p.stale_scan_s):
            raise StaleInputError("scan", self.scan_topic, scan_age, p.stale_scan_s)

    def wait_for_inputs(self, timeout_s: float, cancelled: threading.Event | None = None) -> None:
        """Block (wall clock) until the pose and the scan are fresh.

        Raises:
            StaleInputError: still missing or stale after ``timeout_s`` seconds.
        """
        waker = cancelled or threading.Event()
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                self.check_inputs()
                return
            except StaleInputError:
                if time.monotonic() >= deadline or waker.is_set():
                    raise
            waker.wait(0.02)

    @property
    def latest_pose(self) -> Pose2D | None:
        """The newest odometry pose, ``None`` before the first one."""
        with self._lock:
            return self._poses[-1][1] if self._poses else None

    def set_map_consumer(self, consumer: Callable[[conv.ReceivedMap], None] | None) -> None:
        """For ``scan_source: map``: ``consumer`` gets each new map in :meth:`observe` (mission thread)."""
        with self._lock:
            self._map_consumer = consumer

    # ------------------------------------------------------------------ Robot protocol
    def observe(self) -> Observation:
        """The latest pose and scan (the scan paired with the pose at its stamp) and new camera frames.

        Raises:
            StaleInputError: the pose or the scan is missing or older than its limit (the robot is
                stopped first), or the watchdog stopped the robot for that reason since the last
                :meth:`follow_path`.
        """
        with self._lock:
            halted = self._halt_error
        if halted is not None:
            raise halted
        try:
            self.check_inputs()
        except StaleInputError as exc:
            self._halt(exc)
            raise
        t = self._now()
        with self._lock:
            frames, self._frames = tuple(self._frames), []
            pending, consumer = self._pending_map, self._map_consumer
            self._pending_map = None
            latest = self._poses[-1][1]
            scan_pair = self._scan
        if self.params.scan_source == "map":
            if pending is not None and consumer is not None:
                consumer(pending)
            return Observation(t=t, pose=latest, scan=_empty_scan(), cameras=frames)
        assert scan_pair is not None
        pose, scan = scan_pair
        return Observation(t=t, pose=pose, scan=scan, cameras=frames)

    def follow_path(self, path: npt.NDArray[np.float64]) -> None:
        """Start following ``path`` (``(N, 2)`` waypoints, metres, map frame); replaces any current path.

        Publishes the path on ``/vlnav/path`` and the first command at once.

        Raises:
            ValueError: if ``path`` is not a non-empty finite ``(N, 2)`` array.
        """
        pts = np.array(path, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) == 0 or not np.isfinite(pts).all():
            raise ValueError(f"path must be a non-empty finite (N, 2) array of metres, got shape {pts.shape}")
        with self._lock:
            self._path = pts
            self._progress_s = 0.0
            self._halt_error = None
        self._path_pub.publish(conv.path_to_msg(pts, self._now(), self.params.map_frame))
        self._send_command(first=True)

    def back_off(self, distance_m: float) -> None:
        """Command the point ``distance_m`` metres straight behind the robot (its latest pose);
        replaces any current path or motion. The stack drives there with its own collision checks.

        Raises:
            ValueError: if ``distance_m`` is negative or not finite.
            StaleInputError: no pose has arrived yet (nothing to measure from).
        """
        if not (math.isfinite(distance_m) and distance_m >= 0.0):
            raise ValueError(f"back_off distance_m must be a finite distance >= 0 m, got {distance_m}")
        pose = self._pose_for_motion()
        target = (pose.x - distance_m * math.cos(pose.yaw), pose.y - distance_m * math.sin(pose.yaw))
        self._start_motion(target, pose.yaw)

    def rotate(self, angle_rad: float) -> None:
        """Command a turn in place by ``angle_rad`` radians (CCW positive) from the latest pose;
        replaces any current path or motion (see the module docstring for ``way_point`` mode).

        Raises:
            ValueError: if ``angle_rad`` is not finite.
            StaleInputError: no pose has arrived yet.
        """
        if not math.isfinite(angle_rad):
            raise ValueError(f"rotate angle_rad must be finite, got {angle_rad}")
        pose = self._pose_for_motion()
        yaw = math.atan2(math.sin(pose.yaw + angle_rad), math.cos(pose.yaw + angle_rad))
        if self.params.command == "way_point":
            target = (pose.x + TURN_WAY_POINT_M * math.cos(yaw), pose.y + TURN_WAY_POINT_M * math.sin(yaw))
        else:
            target = (pose.x, pose.y)
        self._start_motion(target, yaw)

    @property
    def is_moving(self) -> bool:
        """True while a path or a recovery motion is being commanded."""
        with self._lock:
            return self._path is not None or self._motion is not None

    def _pose_for_motion(self) -> Pose2D:
        pose = self.latest_pose
        if pose is None:
            raise StaleInputError("pose", self.params.odometry_topic, None, self.params.stale_pose_s)
        return pose

    def _start_motion(self, target: tuple[float, float], yaw: float) -> None:
        with self._lock:
            had_path = self._path is not None
            self._path = None
            self._motion = (target, yaw)
            self._halt_error = None
        if had_path:  # the drawn path no longer applies
            self._path_pub.publish(conv.path_to_msg(np.zeros((0, 2)), self._now(), self.params.map_frame))
        self._publish_target(target, yaw)

    def stop(self) -> None:
        """Drop the path or motion and command the robot to hold at its latest position (then
        publish nothing more)."""
        with self._lock:
            had_path, pose = self._drop_path_locked()
        self._publish_hold(had_path, pose)

    def _drop_path_locked(self) -> tuple[bool, Pose2D | None]:
        """Forget the path and any motion (lock held); returns whether there was a path and the
        pose to hold at."""
        had_path = self._path is not None
        self._path = None
        self._motion = None
        self.stops += 1
        return had_path, (self._poses[-1][1] if self._poses else None)

    def _publish_hold(self, had_path: bool, pose: Pose2D | None) -> None:
        """Clear the drawn path and command a hold at ``pose``."""
        if had_path:
            self._path_pub.publish(conv.path_to_msg(np.zeros((0, 2)), self._now(), self.params.map_frame))
        if pose is not None:
            self._publish_target((pose.x, pose.y), pose.yaw)

    # ------------------------------------------------------------------ commands out
    @property
    def is_following(self) -> bool:
        """True while a path is being commanded."""
        with self._lock:
            return self._path is not None

    def current_target(self) -> tuple[float, float] | None:
        """The command the robot should get now (advancing the progress along the path), or ``None``."""
        p = self.params
        with self._lock:
            if self._path is None or not self._poses:
                return None
            path, pose = self._path, self._poses[-1][1]
            if p.command == "goal_pose":
                return (float(path[-1, 0]), float(path[-1, 1]))
            self._progress_s = project_onto_path(path, (pose.x, pose.y), self._progress_s)
            s = self._progress_s
        if p.waypoint_mode == "lookahead":
            return point_at(path, s + p.lookahead_m)
        if p.waypoint_mode == "final":
            return (float(path[-1, 0]), float(path[-1, 1]))
        return next_vertex(path, s, p.vertex_reached_m)

    def _send_command(self, first: bool = False) -> None:
        # Nav2 starts a new navigation for every /goal_pose, so a goal is sent once per path.
        if self.params.command == "goal_pose" and not first:
            return
        target = self.current_target()
        if target is None:
            return
        with self._lock:
            path = self._path
        yaw = final_heading(path) if path is not None else 0.0
        self._publish_target(target, yaw)

    def _publish_target(self, xy: tuple[float, float], yaw: float) -> None:
        t = self._now()
        if self.params.command == "way_point":
            self._way_point_pub.publish(conv.point_stamped(xy, t, self.params.map_frame))
        else:
            self._goal_pub.publish(conv.pose_stamped(xy, yaw, t, self.params.map_frame))
        with self._lock:
            self.waypoints_sent += 1
            self.last_command_xy = xy
            self.last_command_yaw = yaw

    def _republish(self) -> None:
        if self.is_following:
            self._send_command()
            return
        with self._lock:
            motion = self._motion
        # Nav2 starts a new navigation for every /goal_pose: a motion's goal is sent once.
        if motion is not None and self.params.command == "way_point":
            self._publish_target(*motion)

    def _watchdog(self) -> None:
        if not self.is_moving:
            return
        try:
            self.check_inputs()
        except StaleInputError as exc:
            self._halt(exc)

    def reset(self) -> None:
        """Forget the current path or motion and any stale-input halt (a new mission starts)."""
        with self._lock:
            self._path = None
            self._motion = None
            self._halt_error = None
            self._progress_s = 0.0

    @property
    def halt_error(self) -> StaleInputError | None:
        """Why the robot was stopped for stale inputs since the last path, ``None`` if it was not."""
        with self._lock:
            return self._halt_error

    def _halt(self, error: StaleInputError) -> None:
        """Stop the robot because an input went stale (logged once per halt)."""
        with self._lock:
            if self._halt_error is not None:
                return
            # The error and the dropped path change together: nobody sees a halted robot still following.
            self._halt_error = error
            had_path, pose = self._drop_path_locked()
        log.error("stopping the robot: %s", error)
        self._publish_hold(had_path, pose)


def _camera_frame(cam: _CameraState, pose: Pose2D) -> CameraFrame:
    """A ``CameraFrame`` from a paired colour + depth at ``pose`` (the robot pose at the image stamp)."""
    assert cam.color is not None and cam.depth is not None and cam.intrinsics is not None
    p = cam.params
    rgb, depth = cam.color[1], cam.depth[1]
    if depth.shape != rgb.shape[:2]:
        raise conv.ConversionError(f"depth: {depth.shape} does not match colour {rgb.shape[:2]}")
    if cam.segmentation is not None and cam.params.segmentation_topic is not None:
        segmentation = cam.segmentation[1]
        if segmentation.shape != rgb.shape[:2]:
            raise conv.ConversionError(
                f"segmentation: {segmentation.shape} does not match colour {rgb.shape[:2]}"
            )
    else:
        segmentation = np.full(depth.shape, -1, dtype=np.int32)
    return CameraFrame(
        name=p.name,
        t=cam.color[0],
        rgb=rgb,
        depth=depth,
        segmentation=segmentation,
        intrinsics=cam.intrinsics,
        position=camera_position(p, pose),
        yaw=camera_yaw(p, pose),
        pitch=p.pitch_rad,
    )


def camera_position(params: CameraParams, pose: Pose2D) -> tuple[float, float, float]:
    """Map-frame optical centre of a camera mounted per ``params`` on the robot at ``pose``, metres."""
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return (
        pose.x + params.forward_m * c - params.left_m * s,
        pose.y + params.forward_m * s + params.left_m * c,
        params.height_m,
    )


def camera_yaw(params: CameraParams, pose: Pose2D) -> float:
    """Map-frame heading of the camera's optical axis, radians in ``(-pi, pi]``."""
    yaw = pose.yaw + params.yaw_offset_rad
    return math.atan2(math.sin(yaw), math.cos(yaw))


def _empty_scan() -> LaserScan:
    return LaserScan(angles=np.zeros(0), ranges=np.zeros(0), max_range=1.0)


__all__ = [
    "PATH_TOPIC",
    "TURN_WAY_POINT_M",
    "RosRobot",
    "StaleInputError",
    "apply_map_state",
    "camera_position",
    "camera_yaw",
    "final_heading",
    "next_vertex",
    "point_at",
    "project_onto_path",
]
