"""Operator mission files (``vlnav mission FILE.yaml``): the format, a strict loader, the run config.

A mission file says what to do (the instruction), where (a simulated scene, or the robot behind
the ROS 2 node), with which method and reasoner backend, within which time budgets, avoiding which
keep-out zones, what a report does, and how to watch it. ``docs/mission-format.md`` documents
every field; ``docs/missions/`` holds examples. Every error names the file, the field path and
the reason (:class:`MissionFileError`), like scene files.

Relative input paths (``world.sim.scene``, ``world.ros.params``, ``reasoner.model_path``,
``reasoner.mmproj_path``) are relative to the mission file's folder; output paths (``out``,
``report.path``) to the working directory, like ``vlnav run --out``. Frames and units: map frame,
metres, radians, seconds of mission time.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NoReturn

from executive.keep_out import KeepOutZone
from executive.methods import METHODS
from executive.plan import normalise_name
from executive.runner import VIZ_MODES, SimRunConfig
from sim.profiles import PROFILES
from sim.scenes import FileFieldError, Scene, SceneError, load_scene, load_strict_yaml
from sim.tasks import objects_matching

REASONER_OPTIONS: dict[str, tuple[str, ...]] = {
    "embedded": (),
    "openai": ("base_url", "model", "timeout_s"),
    "llamacpp": ("model_path", "mmproj_path", "timeout_s"),
}
"""Options a mission file may give per reasoner kind (secrets such as API keys come from the
environment, see ``executive.reasoners.backends``, so that they never land in a run folder)."""

REPORT_KINDS = ("log", "file", "topic")
DEFAULT_TIME_BUDGET_S = 600.0
DEFAULT_REPORT_FILE = "reports.jsonl"

_ROOT_KEYS = {
    "name": False, "instruction": True, "world": True, "method": False, "reasoner": False,
    "time_budget_s": False, "target_budgets_s": False, "keep_out": False, "report": False,
    "viz": False, "targets": False, "success_radius_m": False, "out": False,
}  # fmt: skip
_WORLD_KEYS = {"sim": False, "ros": False}
_SIM_KEYS = {"scene": True, "robot": False, "seed": False, "start": False}
_ROS_KEYS = {"params": False, "use_sim_time": False}
_ZONE_KEYS = {"name": False, "box": False, "polygon": False}
_REPORT_KEYS = {"kind": True, "path": False}
# Fields the ROS node does not apply (yet): a ROS mission file may not set them.
_SIM_ONLY = ("method", "reasoner", "target_budgets_s", "keep_out", "targets", "success_radius_m", "out")


class MissionFileError(FileFieldError):
    """A mission file that cannot be used: names the file, the field path and the reason."""


@dataclass(frozen=True)
class SimWorld:
    """A mission in the built-in simulator.

    Attributes:
        scene: built-in scene name, or an absolute scene file path.
        robot: robot profile name.
        seed: seed of the simulation and every seeded model in it.
        start: start pose ``(x, y, yaw)`` (metres, metres, radians), or ``None`` for the scene's.
    """

    scene: str
    robot: str = "spot"
    seed: int = 0
    start: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class RosWorld:
    """A mission on the robot behind the ROS 2 node (``vlnav ros``).

    Attributes:
        params: the node's parameters, validated (``executive.ros.params.NodeParams``).
        params_source: where they came from (a file path, ``<inline>`` or ``<defaults>``).
    """

    params: Any
    params_source: str = "<defaults>"


@dataclass(frozen=True)
class ReasonerSpec:
    """The task planner's backend: a ``make_reasoner`` kind and its options."""

    kind: str = "embedded"
    options: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class ReportSpec:
    """What a report does: ``log`` (a log line), ``file`` (a JSON line in ``path``) or ``topic``
    (the ROS node's ``/vlnav/report``). ``path`` ``None`` means ``reports.jsonl`` in the run folder."""

    kind: str = "log"
    path: Path | None = None


@dataclass(frozen=True)
class MissionSpec:
    """One validated mission file.

    Attributes:
        source: the file it came from (or ``<memory>``).
        name: the mission's name (the episode id of its record).
        instruction: the operator's instruction.
        world: where it runs.
        method: the method name (``executive.methods``).
        reasoner: the task planner's backend.
        time_budget_s: mission deadline, seconds of mission time; ``None`` for a ROS world keeps
            the node's own ``mission.time_limit_s``.
        target_budgets_s: per-target budgets, ``(target name or prompt, seconds)``.
        keep_out: zones the planner never enters.
        report: what a report does.
        viz: ``terminal``, ``rerun`` or ``none``.
        targets: ground-truth targets (object ids or labels) for scoring, hidden from the agent.
        success_radius_m: how close a report must be to count, metres.
        out: run folder, or ``None`` for ``runs/<timestamp>/``.
    """

    source: str
    name: str
    instruction: str
    world: SimWorld | RosWorld
    method: str = "vlnav"
    reasoner: ReasonerSpec = field(default_factory=ReasonerSpec)
    time_budget_s: float | None = DEFAULT_TIME_BUDGET_S
    target_budgets_s: tuple[tuple[str, float], ...] = ()
    keep_out: tuple[KeepOutZone, ...] = ()
    report: ReportSpec = field(default_factory=ReportSpec)
    viz: str = "terminal"
    targets: tuple[str, ...] = ()
    success_radius_m: float = 1.5
    out: Path | None = None

    def sim_config(self, out: Path | None = None, viz: str | None = None) -> SimRunConfig:
        """The simulator run of this mission (``out`` and ``viz`` override the file's).

        Raises:
            MissionFileError: the mission's world is ROS.
        """
        world = self.world
        if not isinstance(world, SimWorld):
            raise MissionFileError(
                self.source, "world", "a ROS mission has no simulator run; use `vlnav mission`"
            )
        return SimRunConfig(
            scene=world.scene,
            instruction=self.instruction,
            targets=self.targets,
            method=self.method,
            robot=world.robot,
            seed=world.seed,
            time_limit_s=self.time_budget_s or DEFAULT_TIME_BUDGET_S,
            success_radius_m=self.success_radius_m,
            start=world.start,
            viz=viz or self.viz,
            out=out or self.out,
            episode=self.name,
            reasoner=self.reasoner.kind,
            reasoner_options=dict(self.reasoner.options),
            target_budgets_s=self.target_budgets_s,
            keep_out=self.keep_out,
        )


def load_mission_file(path: str | Path) -> MissionSpec:
    """Read and validate a mission file.

    Raises:
        MissionFileError: the file cannot be read, is not YAML, or any field is wrong.
    """
    file = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise MissionFileError(file, "<file>", f"cannot read the file: {exc.strerror or exc}") from exc
    return mission_from_dict(_parse_yaml(text, file), source=file, base_dir=Path(path).resolve().parent)


def mission_from_dict(data: object, source: str = "<memory>", base_dir: Path | None = None) -> MissionSpec:
    """Validate a parsed mission mapping (the YAML document).

    Args:
        data: the document, as ``yaml.safe_load`` gives it.
        source: the file name errors carry.
        base_dir: what relative input paths are relative to (default: the working directory).

    Raises:
        MissionFileError: on the first problem found, naming ``source``, the field path
            (``keep_out[1].polygon``) and the reason.
    """
    return _MissionParser(source, base_dir or Path.cwd()).mission(data)


def _parse_yaml(text: str, file: str) -> object:
    return load_strict_yaml(text, file, MissionFileError)


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _type_name(data: object) -> str:
    return "nothing" if data is None else type(data).__name__


class _MissionParser:
    """Walks one mission document; every check names ``file`` and the field path it looked at."""

    def __init__(self, file: str, base_dir: Path) -> None:
        self.file = file
        self.base_dir = base_dir

    def fail(self, path: str, reason: str) -> NoReturn:
        raise MissionFileError(self.file, path or "<root>", reason)

    # -- the document -------------------------------------------------------------------------

    def mission(self, data: object) -> MissionSpec:
        root = self.mapping(data, "", _ROOT_KEYS)
        instruction = self.string(root["instruction"], "instruction")
        world_map = self.mapping(root["world"], "world", _WORLD_KEYS)
        if len(world_map) != 1:
            self.fail(
                "world", f"must name exactly one of sim, ros; got {sorted(map(str, world_map)) or 'none'}"
            )
        if "ros" in world_map:
            return self.ros_mission(root, instruction, world_map["ros"])
        world, scene = self.sim_world(world_map["sim"])
        time_budget = self.positive(root.get("time_budget_s", DEFAULT_TIME_BUDGET_S), "time_budget_s", "s")
        keep_out = self.keep_out(root.get("keep_out"), scene, world)
        targets = self.targets(root.get("targets"), scene)
        report = self.report(root.get("report", "log"), ros=False)
        viz = self.choice(root.get("viz", "terminal"), "viz", VIZ_MODES)
        return MissionSpec(
            source=self.file,
            name=self.string(root["name"], "name") if "name" in root else f"{scene.name}-mission",
            instruction=instruction,
            world=world,
            method=self.choice(root.get("method", "vlnav"), "method", tuple(METHODS)),
            reasoner=self.reasoner(root.get("reasoner", "embedded")),
            time_budget_s=time_budget,
            target_budgets_s=self.target_budgets(root.get("target_budgets_s"), time_budget),
            keep_out=keep_out,
            report=report,
            viz=viz,
            targets=targets,
            success_radius_m=self.positive(root.get("success_radius_m", 1.5), "success_radius_m", "m"),
            out=Path(self.string(root["out"], "out")) if "out" in root else None,
        )

    def ros_mission(self, root: dict[str, object], instruction: str, data: object) -> MissionSpec:
        for key in _SIM_ONLY:
            if key in root:
                self.fail(
                    key,
                    "is not supported for a ROS world: the ROS node (`vlnav ros`) does not apply it; "
                    "remove it, or run a simulated world",
                )
        fields = self.mapping({} if data is None else data, "world.ros", _ROS_KEYS)
        params, params_source = self.ros_params(fields.get("params"))
        if "use_sim_time" in fields:
            params = dataclasses.replace(
                params, use_sim_time=self.boolean(fields["use_sim_time"], "world.ros.use_sim_time")
            )
        time_budget = None
        if "time_budget_s" in root:
            time_budget = self.positive(root["time_budget_s"], "time_budget_s", "s")
        viz = self.choice(root.get("viz", "none"), "viz", VIZ_MODES)
        if viz != "none":
            self.fail(
                "viz", "a ROS mission is watched on the node's topics (/vlnav/tree, /vlnav/status): use none"
            )
        return MissionSpec(
            source=self.file,
            name=self.string(root["name"], "name") if "name" in root else "ros-mission",
            instruction=instruction,
            world=RosWorld(params, params_source),
            time_budget_s=time_budget,
            report=self.report(root.get("report", "topic"), ros=True),
            viz=viz,
        )

    # -- sections -----------------------------------------------------------------------------

    def sim_world(self, data: object) -> tuple[SimWorld, Scene]:
        fields = self.mapping(data, "world.sim", _SIM_KEYS)
        scene_ref = self.string(fields["scene"], "world.sim.scene")
        scene_path = self.base_dir / scene_ref
        if scene_path.is_file() or "/" in scene_ref or scene_ref.endswith((".yaml", ".yml")):
            scene_ref = str(scene_path.resolve())
        try:
            scene = load_scene(scene_ref)
        except SceneError as exc:
            self.fail("world.sim.scene", str(exc))
        robot = self.choice(fields.get("robot", "spot"), "world.sim.robot", tuple(sorted(PROFILES)))
        seed = self.integer(fields.get("seed", 0), "world.sim.seed")
        if seed < 0:
            self.fail("world.sim.seed", f"must be >= 0, got {seed}")
        start = None
        if "start" in fields:
            x, y, yaw = self.numbers(fields["start"], "world.sim.start", 3)
            xmin, ymin, xmax, ymax = scene.bounds
            if not (xmin < x < xmax and ymin < y < ymax):
                self.fail("world.sim.start", f"({x}, {y}) is outside the scene bounds {scene.bounds}")
            start = (x, y, yaw)
        return SimWorld(scene_ref, robot, seed, start), scene

    def ros_params(self, data: object) -> tuple[Any, str]:
        from executive.ros.params import NodeParams, ParamsError, load_params, params_from_dict

        if data is None:
            return NodeParams(), "<defaults>"
        try:
            if isinstance(data, str):
                path = self.base_dir / data
                return load_params(path), str(path)
            if isinstance(data, dict):
                return params_from_dict(data, "<inline>"), "<inline>"
        except ParamsError as exc:
            self.fail("world.ros.params", str(exc))
        self.fail("world.ros.params", f"must be a parameter file path or a mapping, got {_type_name(data)}")

    def reasoner(self, data: object) -> ReasonerSpec:
        if isinstance(data, str):
            data = {"kind": data}
        keys = {"kind": True, **{name: False for names in REASONER_OPTIONS.values() for name in names}}
        fields = self.mapping(data, "reasoner", keys)
        kind = self.choice(fields["kind"], "reasoner.kind", tuple(REASONER_OPTIONS))
        options: dict[str, Any] = {}
        for key, value in fields.items():
            if key == "kind":
                continue
            path = f"reasoner.{key}"
            if key not in REASONER_OPTIONS[kind]:
                accepted = ", ".join(REASONER_OPTIONS[kind]) or "none"
                self.fail(path, f"is not an option of the {kind!r} reasoner (accepted: {accepted})")
            if key == "timeout_s":
                options[key] = self.positive(value, path, "s")
            elif key in ("model_path", "mmproj_path"):
                file = (self.base_dir / self.string(value, path)).resolve()
                if not file.is_file():
                    self.fail(path, f"no such file: {file}")
                options[key] = str(file)
            elif key == "base_url":
                url = self.string(value, path)
                if not url.startswith(("http://", "https://")):
                    self.fail(path, f"must be an http:// or https:// URL, got {url!r}")
                options[key] = url
            else:
                options[key] = self.string(value, path)
        return ReasonerSpec(kind, options)

    def target_budgets(self, data: object, time_budget_s: float) -> tuple[tuple[str, float], ...]:
        if data is None:
            return ()
        if not isinstance(data, dict):
            self.fail(
                "target_budgets_s", f"must be a mapping of target name to seconds, got {_type_name(data)}"
            )
        budgets: list[tuple[str, float]] = []
        seen: dict[str, str] = {}
        for key, value in data.items():
            path = f"target_budgets_s.{key}"
            name = self.string(key, path)
            norm = normalise_name(name)
            if norm in seen:
                self.fail(path, f"names the same target as {seen[norm]!r}")
            seen[norm] = name
            seconds = self.positive(value, path, "s")
            if seconds > time_budget_s:
                self.fail(path, f"{seconds} s exceeds the mission's time_budget_s ({time_budget_s} s)")
            budgets.append((name, seconds))
        return tuple(budgets)

    def keep_out(self, data: object, scene: Scene, world: SimWorld) -> tuple[KeepOutZone, ...]:
        zones: list[KeepOutZone] = []
        start = world.start or scene.start
        for i, item in enumerate(self.sequence(data, "keep_out")):
            path = f"keep_out[{i}]"
            fields = self.mapping(item, path, _ZONE_KEYS)
            name = self.string(fields["name"], _join(path, "name")) if "name" in fields else f"zone_{i}"
            if any(zone.name == name for zone in zones):
                self.fail(_join(path, "name"), f"duplicate zone name {name!r}")
            if ("box" in fields) == ("polygon" in fields):
                self.fail(
                    path, "needs exactly one of box: [xmin, ymin, xmax, ymax] or polygon: [[x, y], ...]"
                )
            if "box" in fields:
                xmin, ymin, xmax, ymax = self.numbers(fields["box"], _join(path, "box"), 4)
                if xmin >= xmax or ymin >= ymax:
                    self.fail(
                        _join(path, "box"),
                        f"is degenerate: needs xmin < xmax and ymin < ymax, got {[xmin, ymin, xmax, ymax]}",
                    )
                zone = KeepOutZone.box(name, xmin, ymin, xmax, ymax)
            else:
                zone = KeepOutZone(name, self.polygon(fields["polygon"], _join(path, "polygon")))
            if bool(zone.contains([start[0], start[1]])):
                self.fail(path, f"contains the robot's start ({start[0]}, {start[1]})")
            zones.append(zone)
        return tuple(zones)

    def polygon(self, data: object, path: str) -> tuple[tuple[float, float], ...]:
        items = self.sequence(data, path)
        if len(items) < 3:
            self.fail(path, f"needs at least 3 vertices, got {len(items)}")
        vertices = tuple(self.numbers(item, f"{path}[{j}]", 2) for j, item in enumerate(items))
        pts = [(v[0], v[1]) for v in vertices]
        area = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1], strict=True))
        if abs(area) < 1e-9:
            self.fail(path, "has zero area (its vertices are collinear)")
        n = len(pts)
        for i in range(n):
            for j in range(i + 2, n):
                if i == 0 and j == n - 1:
                    continue  # neighbours through the closing edge
                if _proper_cross(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]):
                    self.fail(path, f"intersects itself (edges {i} and {j})")
        return tuple(pts)

    def targets(self, data: object, scene: Scene) -> tuple[str, ...]:
        names: list[str] = []
        for i, item in enumerate(self.sequence(data, "targets")):
            name = self.string(item, f"targets[{i}]")
            if not objects_matching(scene, name):
                self.fail(f"targets[{i}]", f"names no object id or label of scene {scene.name!r}")
            names.append(name)
        return tuple(names)

    def report(self, data: object, ros: bool) -> ReportSpec:
        if isinstance(data, str):
            data = {"kind": data}
        fields = self.mapping(data, "report", _REPORT_KEYS)
        kind = self.choice(fields["kind"], "report.kind", REPORT_KINDS)
        if kind == "topic" and not ros:
            self.fail(
                "report.kind", "topic reports go to the ROS node's /vlnav/report: they need a ROS world"
            )
        if kind == "file" and ros:
            self.fail("report.kind", "a ROS mission reports on /vlnav/report (topic) or in the log")
        path = None
        if "path" in fields:
            if kind != "file":
                self.fail("report.path", f"only file reports have a path (kind is {kind!r})")
            path = Path(self.string(fields["path"], "report.path"))
        return ReportSpec(kind, path)

    # -- value checks -------------------------------------------------------------------------

    def mapping(self, data: object, path: str, keys: dict[str, bool]) -> dict[str, object]:
        """``data`` as a mapping with only the given keys (True = required)."""
        if not isinstance(data, dict):
            self.fail(path, f"must be a mapping, got {_type_name(data)}")
        for key in data:
            if key not in keys:
                self.fail(_join(path, str(key)), f"unknown key (allowed: {', '.join(keys)})")
        for key, required in keys.items():
            if required and key not in data:
                self.fail(_join(path, key), "missing required key")
        return data

    def sequence(self, data: object, path: str) -> list[object]:
        if data is None:
            return []
        if not isinstance(data, list):
            self.fail(path, f"must be a list, got {_type_name(data)}")
        return data

    def string(self, data: object, path: str) -> str:
        if not isinstance(data, str):
            self.fail(path, f"must be a string, got {_type_name(data)}")
        if not data.strip():
            self.fail(path, "must not be empty")
        return data.strip()

    def choice(self, data: object, path: str, allowed: tuple[str, ...]) -> str:
        value = self.string(data, path)
        if value not in allowed:
            self.fail(path, f"must be one of {', '.join(allowed)}, got {value!r}")
        return value

    def boolean(self, data: object, path: str) -> bool:
        if not isinstance(data, bool):
            self.fail(path, f"must be true or false, got {_type_name(data)}")
        return data

    def integer(self, data: object, path: str) -> int:
        if isinstance(data, bool) or not isinstance(data, int):
            self.fail(path, f"must be an integer, got {_type_name(data)}")
        return data

    def number(self, data: object, path: str) -> float:
        # bool is an int subclass in Python; "yes" must not become 1.0.
        if isinstance(data, bool) or not isinstance(data, int | float):
            self.fail(path, f"must be a number, got {_type_name(data)}")
        value = float(data)
        if not math.isfinite(value):
            self.fail(path, f"must be finite, got {value}")
        return value

    def positive(self, data: object, path: str, unit: str) -> float:
        value = self.number(data, path)
        if value <= 0:
            self.fail(path, f"must be > 0 {unit}, got {value}")
        return value

    def numbers(self, data: object, path: str, count: int) -> tuple[float, ...]:
        if not isinstance(data, list) or len(data) != count:
            got = f"a list of {len(data)}" if isinstance(data, list) else _type_name(data)
            self.fail(path, f"must be a list of {count} numbers, got {got}")
        return tuple(self.number(value, f"{path}[{j}]") for j, value in enumerate(data))


def _proper_cross(
    a: tuple[float, float], b: tuple[float, float], c: tuple[float, float], d: tuple[float, float]
) -> bool:
    """Whether segments ``ab`` and ``cd`` cross or touch (used for non-adjacent polygon edges)."""

    def orient(p: tuple[float, float], q: tuple[float, float], r: tuple[float, float]) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    def between(p: tuple[float, float], q: tuple[float, float], r: tuple[float, float]) -> bool:
        return min(p[0], q[0]) <= r[0] <= max(p[0], q[0]) and min(p[1], q[1]) <= r[1] <= max(p[1], q[1])

    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return any(
        o == 0 and between(p, q, r)
        for o, p, q, r in ((o1, a, b, c), (o2, a, b, d), (o3, c, d, a), (o4, c, d, b))
    )
