"""The ``vlnav ros`` node's parameters: frozen dataclasses with defaults and units, and one strict
YAML loader that names the bad field.

A parameter file is either the plain mapping of :class:`NodeParams` or the usual ROS 2 layout
``vlnav: {ros__parameters: {...}}`` (any node name, or ``/**``). Unknown keys, wrong types
(``"yes"`` is not a bool, ``true`` is not a number), out-of-range values and bad choices are
rejected as ``FILE: inputs.stale_pose_s: must be > 0 s, got -1``. ``docs/ros.md`` lists every field.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml

ScanSource = Literal["scan", "cloud", "map"]
CommandOutput = Literal["way_point", "goal_pose"]
WaypointMode = Literal["vertex", "lookahead", "final"]
MissionKind = Literal["vlnav", "exploration"]
DetectorSource = Literal["auto", "simulated", "topic"]
ReasonerKind = Literal["embedded", "openai", "llamacpp"]


class ParamsError(ValueError):
    """A parameter file that does not load: the file, the field path and the reason."""

    def __init__(self, file: str, field_path: str, reason: str) -> None:
        super().__init__(f"{file}: {field_path}: {reason}" if field_path else f"{file}: {reason}")
        self.file = file
        self.field_path = field_path
        self.reason = reason


class FieldError(ValueError):
    """A value rejected by a dataclass's own check; ``field`` is the attribute's name."""

    def __init__(self, field_name: str, reason: str) -> None:
        super().__init__(f"{field_name}: {reason}")
        self.field = field_name
        self.reason = reason


def _require_positive(obj: object, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not (math.isfinite(value) and value > 0):
            raise FieldError(name, f"must be > 0, got {value}")


@dataclass(frozen=True)
class CloudSlice:
    """How a 3-D point cloud is flattened into a planar scan (the paper's terrain analysis, simplified).

    Attributes:
        beams: number of angular bins over a full turn starting at -pi (robot frame).
        max_range_m: points farther than this (horizontally) are ignored; the scan's max range, metres.
        min_range_m: points nearer than this (horizontally) are the robot itself and ignored, metres.
        z_min_m: lowest obstacle height relative to the odometry frame's z, metres.
        z_max_m: highest obstacle height relative to the odometry frame's z, metres.
    """

    beams: int = 720
    max_range_m: float = 20.0
    min_range_m: float = 0.3
    z_min_m: float = -0.5
    z_max_m: float = 0.5

    def __post_init__(self) -> None:
        if self.beams < 1:
            raise FieldError("beams", f"must be >= 1, got {self.beams}")
        if not 0.0 <= self.min_range_m < self.max_range_m:
            raise FieldError(
                "min_range_m",
                f"need 0 <= min_range_m < max_range_m, got {self.min_range_m}, {self.max_range_m}",
            )
        if not self.z_min_m < self.z_max_m:
            raise FieldError("z_max_m", f"need z_min_m < z_max_m, got {self.z_min_m}, {self.z_max_m}")


@dataclass(frozen=True)
class CameraParams:
    """One RGB-D camera the node listens to, and where it sits on the robot.

    Attributes:
        name: camera name (``CameraFrame.name``; external detections name their camera by it).
        color_topic: ``sensor_msgs/Image`` colour topic.
        depth_topic: ``sensor_msgs/Image`` depth topic (``32FC1`` metres or ``16UC1`` mm), aligned to colour.
        info_topic: ``sensor_msgs/CameraInfo`` topic of the colour image.
        forward_m: optical centre ahead of the odometry origin, metres (robot frame x).
        left_m: optical centre left of the odometry origin, metres (robot frame y).
        height_m: optical centre above the floor, metres.
        yaw_offset_rad: optical axis heading relative to the robot's x axis, radians CCW.
        pitch_rad: downward tilt, radians (positive looks down).
        max_skew_s: colour and depth (and segmentation) whose stamps differ more than this are not
            paired, seconds.
        segmentation_topic: simulation only: a ``32SC1`` ``sensor_msgs/Image`` of scene-object
            indices (``-1``: none) aligned to colour, as ``vlnav sim-ros`` publishes for its
            simulated detector; ``null`` on a real camera (frames then carry no segmentation).
    """

    name: str
    color_topic: str
    depth_topic: str
    info_topic: str
    forward_m: float = 0.0
    left_m: float = 0.0
    height_m: float = 0.6
    yaw_offset_rad: float = 0.0
    pitch_rad: float = 0.0
    max_skew_s: float = 0.1
    segmentation_topic: str | None = None

    def __post_init__(self) -> None:
        _require_positive(self, "max_skew_s")


@dataclass(frozen=True)
class RosRobotParams:
    """How :class:`executive.ros.robot.RosRobot` reads the robot's state and commands it.

    Attributes:
        map_frame: the fixed frame of poses, scans in map frame, waypoints and paths.
        odometry_topic: ``nav_msgs/Odometry`` of the robot in ``map_frame`` (the CMU stack's
            ``/state_estimation``).
        scan_source: ``scan`` (a planar ``sensor_msgs/LaserScan`` in the odometry child frame),
            ``cloud`` (a ``sensor_msgs/PointCloud2`` flattened by ``cloud``; clouds whose frame is
            ``map_frame`` are moved into the robot frame with the latest pose, as the CMU stack's
            ``/registered_scan``), or ``map`` (a ``nav_msgs/OccupancyGrid`` merged into the mission map).
        scan_topic: the LaserScan topic.
        cloud_topic: the PointCloud2 topic.
        map_topic: the OccupancyGrid topic.
        cloud: how a cloud is flattened (beams, ranges in metres, height band relative to the
            odometry z in metres).
        stale_pose_s: odometry older than this (node clock) stops the robot and fails the mission, seconds.
        stale_scan_s: a scan (or cloud, or map) older than this does the same, seconds.
        startup_timeout_s: a mission waits this long (wall clock) for the first pose and scan, seconds.
        command: ``way_point`` (``geometry_msgs/PointStamped``, the CMU stack / FAR) or
            ``goal_pose`` (``geometry_msgs/PoseStamped``, Nav2).
        way_point_topic: where way points go.
        goal_pose_topic: where goal poses go.
        waypoint_mode: ``vertex`` (the next path vertex not yet reached), ``lookahead`` (the point
            ``lookahead_m`` ahead of the robot's projection on the path) or ``final`` (the path's
            end: for a global planner such as FAR listening on ``/goal_point``).
        lookahead_m: look-ahead distance along the path, metres.
        vertex_reached_m: a vertex within this distance (along the path) is passed, metres.
        republish_hz: way points (or the goal pose) are re-published this often while following, Hz.
        watchdog_hz: how often stale inputs are checked while following (wall clock), Hz.
        cameras: the cameras to listen to (none by default: exploration needs only the scan).
        sim_camera_profile: simulation only: also listen to every camera ``vlnav sim-ros --cameras``
            publishes for this robot profile (``spot``, ``rover``), with the profile's mounts and
            the segmentation topics (``executive.ros.sim_topics``); ``null`` on a robot.
    """

    map_frame: str = "map"
    odometry_topic: str = "/state_estimation"
    scan_source: ScanSource = "scan"
    scan_topic: str = "/scan"
    cloud_topic: str = "/registered_scan"
    map_topic: str = "/map"
    cloud: CloudSlice = field(default_factory=CloudSlice)
    stale_pose_s: float = 0.5
    stale_scan_s: float = 1.0
    startup_timeout_s: float = 10.0
    command: CommandOutput = "way_point"
    way_point_topic: str = "/way_point"
    goal_pose_topic: str = "/goal_pose"
    waypoint_mode: WaypointMode = "vertex"
    lookahead_m: float = 1.5
    vertex_reached_m: float = 0.3
    republish_hz: float = 5.0
    watchdog_hz: float = 10.0
    cameras: tuple[CameraParams, ...] = ()
    sim_camera_profile: str | None = None

    def __post_init__(self) -> None:
        _require_positive(
            self,
            "stale_pose_s",
            "stale_scan_s",
            "startup_timeout_s",
            "lookahead_m",
            "vertex_reached_m",
            "republish_hz",
            "watchdog_hz",
        )
        names = [c.name for c in self.cameras]
        if len(set(names)) != len(names):
            raise FieldError("cameras", f"camera names must be unique, got {names}")
        if self.sim_camera_profile is not None:
            from sim.profiles import PROFILES  # here: params must stay importable on its own

            if self.sim_camera_profile not in PROFILES:
                raise FieldError(
                    "sim_camera_profile",
                    f"must be one of {', '.join(sorted(PROFILES))}, got {self.sim_camera_profile!r}",
                )


@dataclass(frozen=True)
class RosClockParams:
    """How :class:`executive.ros.clock.RosClock` waits.

    Attributes:
        poll_s: wall time between checks of ROS time while sleeping, seconds.
        stall_timeout_s: a sleep in which ROS time does not move for this long (wall clock) raises
            ``ClockStalledError`` (``/clock`` stopped), seconds.
    """

    poll_s: float = 0.005
    stall_timeout_s: float = 5.0

    def __post_init__(self) -> None:
        _require_positive(self, "poll_s", "stall_timeout_s")


@dataclass(frozen=True)
class MissionParams:
    """The mission the node runs for an instruction.

    Attributes:
        kind: ``vlnav`` (the task planner's plan for the instruction, executed as swapped subtask
            subtrees until every target is reported) or ``exploration`` (explore until the map is
            done, whatever the instruction says).
        method: the VL-Nav variant or baseline (``executive.methods``: ``vlnav``, ``vlnav-no-ibtp``,
            ``vlnav-no-curiosity``, ``vlfm``, ``frontier``); ``vlfm`` and ``frontier`` take the
            instruction's literal nouns as targets whatever ``reasoner.kind`` says.
        time_limit_s: mission deadline, seconds of ROS time.
        tick_hz: tree tick rate, Hz of ROS time.
        resolution_m: occupancy grid cell size, metres.
        bounds: ``[xmin, ymin, xmax, ymax]`` of the mission map, metres, map frame; ``null``
            centres a ``map_size_m`` square on the robot's first pose.
        map_size_m: side of the square mission map when ``bounds`` is null, metres.
        margin_m: extra map around ``bounds``, metres.
        robot_radius_m: footprint radius used by the planner, metres.
    """

    kind: MissionKind = "vlnav"
    method: str = "vlnav"
    time_limit_s: float = 600.0
    tick_hz: float = 10.0
    resolution_m: float = 0.1
    bounds: tuple[float, float, float, float] | None = None
    map_size_m: float = 40.0
    margin_m: float = 2.0
    robot_radius_m: float = 0.35

    def __post_init__(self) -> None:
        _require_positive(self, "time_limit_s", "tick_hz", "resolution_m", "map_size_m", "robot_radius_m")
        if not (math.isfinite(self.margin_m) and self.margin_m >= 0):
            raise FieldError("margin_m", f"must be >= 0, got {self.margin_m}")
        if self.bounds is not None and not (
            self.bounds[2] > self.bounds[0] and self.bounds[3] > self.bounds[1]
        ):
            raise FieldError(
                "bounds", f"must be [xmin, ymin, xmax, ymax] with max > min, got {list(self.bounds)}"
            )
        from executive.methods import METHODS  # here: params must stay importable on its own

        if self.method not in METHODS:
            raise FieldError("method", f"must be one of {', '.join(METHODS)}, got {self.method!r}")


@dataclass(frozen=True)
class PerceptionParams:
    """Where a VL-Nav mission's detections come from, and where its best views go.

    Attributes:
        detector: ``simulated`` (the in-process simulated detector over the segmentation images of
            ``vlnav sim-ros``; needs the scene's object table from ``scene_topic``), ``topic``
            (detections of an external detector node on ``detections_topic``), or ``auto``
            (``simulated`` when the object table has arrived by the time a mission starts,
            else ``topic``).
        detections_topic: ``std_msgs/String`` JSON detections in (``executive.ros.detections``).
        prompts_topic: ``std_msgs/String`` JSON list of the prompts to detect, out (latched), for
            the external detector.
        scene_topic: ``std_msgs/String`` JSON object table of the simulated scene, in (latched;
            simulation only, ``executive.ros.sim_topics``).
        scene_wait_s: with ``auto``/``simulated``, how long a mission start waits for the object
            table when it has not arrived yet, seconds (wall clock).
        max_detection_age_s: external detections older than this (ROS time, against the frame
            they would be attached to) are dropped, seconds.
        match_tolerance_s: an external detection stamped up to this much after a frame still
            belongs to it (stamps rounded differently), seconds.
        seed: seed of the simulated detector's noise.
        images_dir: where best-view images are written (one folder per mission; the reasoner sees
            their paths); ``null`` keeps them in memory only.
        max_images: best views whose pixels are held in memory (count).
    """

    detector: DetectorSource = "auto"
    detections_topic: str = "/vlnav/detections"
    prompts_topic: str = "/vlnav/prompts"
    scene_topic: str = "/sim/scene_objects"
    scene_wait_s: float = 2.0
    max_detection_age_s: float = 2.0
    match_tolerance_s: float = 0.05
    seed: int = 0
    images_dir: str | None = None
    max_images: int = 64

    def __post_init__(self) -> None:
        _require_positive(self, "max_detection_age_s")
        for name in ("scene_wait_s", "match_tolerance_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise FieldError(name, f"must be >= 0, got {value}")
        if self.max_images < 1:
            raise FieldError("max_images", f"must be >= 1, got {self.max_images}")


@dataclass(frozen=True)
class ReasonerParams:
    """The task planner's reasoner (``executive.reasoners.backends.make_reasoner``).

    Options left ``null`` fall back to their environment variables (``VLNAV_OPENAI_BASE_URL``,
    ``VLNAV_OPENAI_MODEL``, ``VLNAV_LLAMACPP_MODEL``, ...); the API key is read from
    ``VLNAV_OPENAI_API_KEY`` only, so it never sits in a parameter file.

    Attributes:
        kind: ``embedded`` (offline, default), ``openai`` (an OpenAI-compatible server, e.g. on a
            GPU machine) or ``llamacpp`` (a GGUF model in this process).
        base_url: ``openai``: the server's base URL, e.g. ``http://gpu-host:8000/v1``.
        model: ``openai``: the model name the server serves.
        model_path: ``llamacpp``: the GGUF file.
        mmproj_path: ``llamacpp``: the vision projector GGUF, if any.
        timeout_s: ``openai``/``llamacpp``: per-request timeout, seconds (wall clock).
        latency_s: apply each planner answer exactly this long after the call (ROS time) for
            reproducible simulation runs; ``null`` applies answers as soon as they arrive (a robot).
    """

    kind: ReasonerKind = "embedded"
    base_url: str | None = None
    model: str | None = None
    model_path: str | None = None
    mmproj_path: str | None = None
    timeout_s: float | None = None
    latency_s: float | None = None

    def __post_init__(self) -> None:
        if self.timeout_s is not None:
            _require_positive(self, "timeout_s")
        if self.latency_s is not None and not (math.isfinite(self.latency_s) and self.latency_s >= 0):
            raise FieldError("latency_s", f"must be >= 0, got {self.latency_s}")

    def backend_options(self) -> dict[str, Any]:
        """The options ``make_reasoner`` takes for ``kind`` (unset ones left out)."""
        names = {
            "embedded": (),
            "openai": ("base_url", "model", "timeout_s"),
            "llamacpp": ("model_path", "mmproj_path", "timeout_s"),
        }[self.kind]
        return {name: getattr(self, name) for name in names if getattr(self, name) is not None}


@dataclass(frozen=True)
class PublishParams:
    """How often the node's displays are published (ROS time).

    Attributes:
        status_hz: ``/vlnav/status``, ``/vlnav/tree``, ``/vlnav/frontiers``, ``/vlnav/candidates``, Hz.
        map_hz: ``/vlnav/occupancy``, Hz.
    """

    status_hz: float = 2.0
    map_hz: float = 1.0

    def __post_init__(self) -> None:
        _require_positive(self, "status_hz", "map_hz")


@dataclass(frozen=True)
class NodeParams:
    """Every parameter of the ``vlnav ros`` node.

    Attributes:
        node_name: the ROS node name.
        use_sim_time: follow ``/clock`` instead of the system clock (the ``use_sim_time`` ROS parameter).
        robot: inputs, staleness and command output.
        clock: sleeping on ROS time.
        mission: the mission kind, method, map and limits.
        perception: where detections come from (VL-Nav missions).
        reasoner: the task planner's reasoner (VL-Nav missions).
        publish: display rates.
    """

    node_name: str = "vlnav"
    use_sim_time: bool = False
    robot: RosRobotParams = field(default_factory=RosRobotParams)
    clock: RosClockParams = field(default_factory=RosClockParams)
    mission: MissionParams = field(default_factory=MissionParams)
    perception: PerceptionParams = field(default_factory=PerceptionParams)
    reasoner: ReasonerParams = field(default_factory=ReasonerParams)
    publish: PublishParams = field(default_factory=PublishParams)


# ---------------------------------------------------------------------------- the loader


def load_params(path: str | Path) -> NodeParams:
    """Read a parameter file.

    Raises:
        ParamsError: when the file is missing, is not YAML, or any field is wrong (named in the message).
    """
    file = str(path)
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise ParamsError(file, "", f"cannot read: {exc.strerror or exc}") from exc
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ParamsError(file, "", f"not valid YAML: {exc}") from exc
    return params_from_dict({} if data is None else data, file)


def params_from_dict(data: object, source: str = "<memory>") -> NodeParams:
    """Build :class:`NodeParams` from parsed YAML (plain or ``node: {ros__parameters: ...}``).

    Raises:
        ParamsError: naming the first bad field.
    """
    data = _unwrap_ros_layout(data)
    result = _build(NodeParams, data, "", source)
    assert isinstance(result, NodeParams)
    return result


def _unwrap_ros_layout(data: object) -> object:
    if isinstance(data, dict) and len(data) == 1:
        (inner,) = data.values()
        if isinstance(inner, dict) and set(inner) == {"ros__parameters"}:
            return inner["ros__parameters"]
    return data


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _build(cls: type, data: object, path: str, source: str) -> object:
    """A dataclass instance from a mapping, every field checked against its annotation."""
    if not isinstance(data, dict):
        raise ParamsError(source, path, f"expected a mapping, got {_kind(data)}")
    hints = typing.get_type_hints(cls)
    known = {f.name: f for f in dataclasses.fields(cls)}
    unknown = [str(k) for k in data if k not in known]
    if unknown:
        raise ParamsError(source, _join(path, unknown[0]), f"unknown key (known: {', '.join(sorted(known))})")
    kwargs: dict[str, Any] = {}
    for name, value in data.items():
        kwargs[name] = _value(hints[name], value, _join(path, name), source)
    missing = [
        f.name
        for f in known.values()
        if f.name not in kwargs
        and f.default is dataclasses.MISSING
        and f.default_factory is dataclasses.MISSING
    ]
    if missing:
        raise ParamsError(source, _join(path, missing[0]), "is required")
    try:
        return cls(**kwargs)
    except FieldError as exc:
        raise ParamsError(source, _join(path, exc.field), exc.reason) from exc
    except ValueError as exc:
        raise ParamsError(source, path, str(exc)) from exc


def _value(hint: Any, value: object, path: str, source: str) -> object:
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        options = [a for a in args if a is not type(None)]
        if value is None and len(options) < len(args):
            return None
        return _value(options[0], value, path, source)
    if origin is Literal:
        if value not in args:
            raise ParamsError(source, path, f"must be one of {', '.join(map(str, args))}, got {value!r}")
        return value
    if origin is tuple:
        if not isinstance(value, list):
            raise ParamsError(source, path, f"expected a list, got {_kind(value)}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_value(args[0], v, f"{path}[{i}]", source) for i, v in enumerate(value))
        if len(value) != len(args):
            raise ParamsError(source, path, f"expected a list of {len(args)} values, got {len(value)}")
        return tuple(
            _value(a, v, f"{path}[{i}]", source) for i, (a, v) in enumerate(zip(args, value, strict=True))
        )
    if dataclasses.is_dataclass(hint) and isinstance(hint, type):
        return _build(hint, value, path, source)
    if hint is bool:
        if not isinstance(value, bool):
            raise ParamsError(source, path, f"expected true or false, got {value!r}")
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ParamsError(source, path, f"expected an integer, got {value!r}")
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ParamsError(source, path, f"expected a number, got {value!r}")
        return float(value)
    if hint is str:
        if not isinstance(value, str) or not value:
            raise ParamsError(source, path, f"expected a non-empty string, got {value!r}")
        return value
    raise TypeError(f"parameter {path} has an annotation the loader does not handle: {hint!r}")


def _kind(value: object) -> str:
    return "nothing" if value is None else type(value).__name__


__all__ = [
    "CameraParams",
    "CloudSlice",
    "CommandOutput",
    "DetectorSource",
    "FieldError",
    "MissionKind",
    "MissionParams",
    "NodeParams",
    "ParamsError",
    "PerceptionParams",
    "PublishParams",
    "ReasonerKind",
    "ReasonerParams",
    "RosClockParams",
    "RosRobotParams",
    "ScanSource",
    "WaypointMode",
    "load_params",
    "params_from_dict",
]
