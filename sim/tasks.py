"""Benchmark task suites: the DESIGN.md suite file format, a strict loader and the built-in suites.

A suite is a list of episodes over scenes; each episode gives the operator's instruction and the
ground-truth targets (object ids or labels, hidden from the agent) that the judge scores against.
Built-in suites live in ``sim/tasks/NAME.yaml``. Poses are map-frame metres and radians; times
are simulated seconds.
"""

from __future__ import annotations

import functools
import logging
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import NoReturn

from sim.geometry import point_box_distance, point_segment_distance, rotated_extent
from sim.scenes import (
    START_CLEARANCE_M,
    FileFieldError,
    Scene,
    SceneError,
    SceneObject,
    load_scene,
    load_strict_yaml,
)

TASKS_DIR = Path(__file__).parent / "tasks"

MAX_TIME_LIMIT_S = 86_400.0
"""Largest accepted episode time limit, simulated seconds (one day: anything longer is a typo)."""
MAX_SUCCESS_RADIUS_M = 10.0
"""Largest accepted success radius, metres (beyond it "found" stops meaning anything)."""

_ROOT_KEYS = {
    "name": True,
    "time_limit_s": True,
    "success_radius_m": True,
    "episodes": True,
    "description": False,
}
_EPISODE_KEYS = {
    "id": True,
    "scene": True,
    "instruction": True,
    "targets": True,
    "time_limit_s": False,
    "start": False,
}
# Ids end up in result keys, file names and table rows: keep them to one plain token.
_ID_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")

_log = logging.getLogger(__name__)


class SuiteError(FileFieldError):
    """A suite file that cannot be used: names the file, the field path and the reason."""


@dataclass(frozen=True)
class EpisodeSpec:
    """One benchmark episode, ready to run (picklable: strings, numbers and tuples only).

    Attributes:
        suite: name of the suite the episode belongs to.
        episode_id: the episode's id, unique in its suite.
        scene: what :func:`sim.scenes.load_scene` takes: a built-in scene name or an absolute path.
        scene_name: the scene's own ``name`` (the ``scene`` field of an episode record).
        instruction: the operator's instruction, as given to the agent.
        targets: ground-truth targets, each an object id or a label of the scene; hidden from the agent.
        time_limit_s: deadline, simulated seconds.
        success_radius_m: how close (metres, robot centre to object centre) a report must be made.
        start: map-frame start pose ``(x, y, yaw)`` in metres and radians, or ``None`` for the
            scene's own start.
    """

    suite: str
    episode_id: str
    scene: str
    scene_name: str
    instruction: str
    targets: tuple[str, ...]
    time_limit_s: float
    success_radius_m: float
    start: tuple[float, float, float] | None = None

    @property
    def key(self) -> tuple[str, str]:
        """``(suite, episode_id)``: identifies the episode across suites."""
        return (self.suite, self.episode_id)


@dataclass(frozen=True)
class Suite:
    """A loaded suite file.

    Attributes:
        name: the suite's name.
        source: the file it was read from.
        time_limit_s: default episode deadline, simulated seconds.
        success_radius_m: success radius of every episode, metres.
        episodes: the episodes, in file order.
        description: free text, or ``""``.
    """

    name: str
    source: str
    time_limit_s: float
    success_radius_m: float
    episodes: tuple[EpisodeSpec, ...]
    description: str = ""

    @property
    def scene_names(self) -> tuple[str, ...]:
        """The scenes the suite uses, in order of first use."""
        return tuple(dict.fromkeys(spec.scene_name for spec in self.episodes))


def builtin_suite_names() -> list[str]:
    """The names of the built-in suites (``sim/tasks/NAME.yaml``), sorted."""
    return sorted(path.stem for path in TASKS_DIR.glob("*.yaml"))


def load_suite(name_or_path: str | Path) -> Suite:
    """Load a built-in suite by name, or a suite file by path.

    A ``Path``, or a string with a path separator or a ``.yaml``/``.yml`` suffix, is a path; any
    other string is a built-in name first, then a path.

    Raises:
        SuiteError: the name is neither built in nor a file, the file cannot be read, or it is not
            a valid suite (the error names the file, the field path and the reason). A scene that
            does not load is reported at the episode's ``scene`` field.
    """
    text = str(name_or_path)
    looks_like_path = isinstance(name_or_path, Path) or "/" in text or "\\" in text
    if looks_like_path or text.endswith((".yaml", ".yml")):
        path = Path(name_or_path)
    elif (TASKS_DIR / f"{text}.yaml").is_file():
        path = TASKS_DIR / f"{text}.yaml"
    elif Path(text).is_file():
        path = Path(text)
    else:
        known = ", ".join(builtin_suite_names())
        raise SuiteError(text, "<name>", f"not a built-in suite (known: {known}) and not a file")
    try:
        source = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SuiteError(str(path), "<file>", f"cannot read the file: {exc.strerror or exc}") from exc
    suite = suite_from_dict(_parse_yaml(source, str(path)), source=str(path), base_dir=path.parent)
    _log.debug("loaded suite %s from %s: %d episodes", suite.name, path, len(suite.episodes))
    return suite


def suite_from_dict(data: object, source: str = "<memory>", base_dir: Path | None = None) -> Suite:
    """Validate a parsed suite mapping (the YAML document) and build the :class:`Suite`.

    Args:
        data: the document, as ``yaml.safe_load`` gives it.
        source: the file name the errors and ``Suite.source`` carry.
        base_dir: the folder scene paths are relative to (default: the current directory).

    Raises:
        SuiteError: on the first problem found, naming ``source``, the field path
            (``episodes[2].targets[1]``) and the reason.
    """
    return _SuiteParser(source, base_dir or Path.cwd()).suite(data)


def normalize_name(text: str) -> str:
    """A target or label compared loosely: lower case, runs of white space as one space."""
    return " ".join(text.lower().split())


def objects_matching(scene: Scene, target: str) -> tuple[SceneObject, ...]:
    """The objects of ``scene`` a target names: the object with that id, else every object with that label.

    Ids win over labels (an id is the more specific name); both compare case- and
    white-space-insensitively. An empty tuple means the target names nothing in the scene.
    """
    wanted = normalize_name(target)
    by_id = tuple(obj for obj in scene.objects if normalize_name(obj.id) == wanted)
    if by_id:
        return by_id
    return tuple(obj for obj in scene.objects if normalize_name(obj.label) == wanted)


def episode_scene(spec: EpisodeSpec) -> Scene:
    """The episode's scene, with the episode's start pose in place of the scene's when it has one.

    Raises:
        SceneError: if the scene no longer loads (the suite loader checked it once).
    """
    scene = _cached_scene(spec.scene)
    return scene if spec.start is None else replace(scene, start=spec.start)


@functools.lru_cache(maxsize=32)
def _cached_scene(ref: str) -> Scene:
    # Scenes are frozen: one parse per process serves every episode and trial that uses them.
    return load_scene(ref)


def _parse_yaml(text: str, file: str) -> object:
    return load_strict_yaml(text, file, SuiteError)


class _SuiteParser:
    """Walks one suite document; every check names ``file`` and the field path it looked at."""

    def __init__(self, file: str, base_dir: Path) -> None:
        self.file = file
        self.base_dir = base_dir
        self.scenes: dict[str, Scene] = {}

    def fail(self, path: str, reason: str) -> NoReturn:
        raise SuiteError(self.file, path or "<root>", reason)

    def suite(self, data: object) -> Suite:
        root = self.mapping(data, "", _ROOT_KEYS)
        name = self.identifier(root["name"], "name")
        time_limit_s = self.time_limit(root["time_limit_s"], "time_limit_s")
        radius = self.number(root["success_radius_m"], "success_radius_m")
        if not 0.0 < radius <= MAX_SUCCESS_RADIUS_M:
            self.fail("success_radius_m", f"must be in (0, {MAX_SUCCESS_RADIUS_M}] m, got {radius}")
        description = self.string(root["description"], "description") if "description" in root else ""
        items = root["episodes"]
        if not isinstance(items, list):
            self.fail("episodes", f"must be a list, got {type(items).__name__}")
        if not items:
            self.fail("episodes", "must hold at least one episode")
        episodes: list[EpisodeSpec] = []
        first_seen: dict[str, int] = {}
        for i, item in enumerate(items):
            spec = self.episode(item, f"episodes[{i}]", name, time_limit_s, radius)
            if spec.episode_id in first_seen:
                reason = f"duplicate id {spec.episode_id!r}, first at episodes[{first_seen[spec.episode_id]}]"
                self.fail(f"episodes[{i}].id", reason)
            first_seen[spec.episode_id] = i
            episodes.append(spec)
        return Suite(
            name=name,
            source=self.file,
            time_limit_s=time_limit_s,
            success_radius_m=radius,
            episodes=tuple(episodes),
            description=description,
        )

    def episode(
        self, data: object, path: str, suite: str, default_limit: float, radius: float
    ) -> EpisodeSpec:
        fields = self.mapping(data, path, _EPISODE_KEYS)
        episode_id = self.identifier(fields["id"], f"{path}.id")
        scene_ref, scene = self.scene(fields["scene"], f"{path}.scene")
        instruction = self.string(fields["instruction"], f"{path}.instruction")
        targets = self.targets(fields["targets"], f"{path}.targets", scene)
        time_limit_s = (
            self.time_limit(fields["time_limit_s"], f"{path}.time_limit_s")
            if "time_limit_s" in fields
            else default_limit
        )
        start = self.start(fields["start"], f"{path}.start", scene) if "start" in fields else None
        return EpisodeSpec(
            suite=suite,
            episode_id=episode_id,
            scene=scene_ref,
            scene_name=scene.name,
            instruction=instruction,
            targets=targets,
            time_limit_s=time_limit_s,
            success_radius_m=radius,
            start=start,
        )

    def scene(self, data: object, path: str) -> tuple[str, Scene]:
        text = self.string(data, path)
        # A bare name is a built-in scene; anything path-like is relative to the suite file.
        is_path = "/" in text or "\\" in text or text.endswith((".yaml", ".yml"))
        ref = str((self.base_dir / text).resolve()) if is_path else text
        if ref not in self.scenes:
            try:
                self.scenes[ref] = _cached_scene(ref)
            except SceneError as exc:
                self.fail(path, f"scene {text!r} does not load: {exc}")
        return ref, self.scenes[ref]

    def targets(self, data: object, path: str, scene: Scene) -> tuple[str, ...]:
        if not isinstance(data, list):
            self.fail(path, f"must be a list of object ids or labels, got {type(data).__name__}")
        if not data:
            self.fail(path, "must name at least one target")
        targets: list[str] = []
        for j, item in enumerate(data):
            target = self.string(item, f"{path}[{j}]")
            if normalize_name(target) in (normalize_name(t) for t in targets):
                self.fail(f"{path}[{j}]", f"duplicate target {target!r}")
            if not objects_matching(scene, target):
                self.fail(f"{path}[{j}]", f"{target!r} is no object id or label in scene {scene.name!r}")
            targets.append(target)
        return tuple(targets)

    def start(self, data: object, path: str, scene: Scene) -> tuple[float, float, float]:
        if not isinstance(data, list) or len(data) != 3:
            self.fail(path, "must be [x, y, yaw] (metres, metres, radians)")
        x, y, yaw = (self.number(v, f"{path}[{k}]") for k, v in enumerate(data))
        xmin, ymin, xmax, ymax = scene.bounds
        if not (xmin <= x <= xmax and ymin <= y <= ymax):
            self.fail(path, f"({x}, {y}) is outside the bounds {scene.bounds} of scene {scene.name!r}")
        # The same clearance rule as a scene file's own start.
        for wall in scene.walls:
            gap = point_segment_distance(x, y, wall.x1, wall.y1, wall.x2, wall.y2) - 0.5 * wall.thickness
            if gap < START_CLEARANCE_M:
                self.fail(path, f"({x}, {y}) is {gap:.2f} m from a wall; needs {START_CLEARANCE_M} m")
        for item in scene.furniture:
            gap = point_box_distance(x, y, item.box)
            if gap < START_CLEARANCE_M:
                self.fail(
                    path,
                    f"({x}, {y}) is {gap:.2f} m from the {item.label}; needs {START_CLEARANCE_M} m clearance",
                )
        for obj in scene.objects:
            ex, ey = rotated_extent(obj.size[0], obj.size[1], obj.yaw)
            px, py = obj.position
            gap = point_box_distance(x, y, (px - ex, py - ey, px + ex, py + ey))
            if gap < START_CLEARANCE_M:
                self.fail(
                    path,
                    f"({x}, {y}) is {gap:.2f} m from object {obj.id!r}; "
                    f"needs {START_CLEARANCE_M} m clearance",
                )
        return (x, y, yaw)

    # -- value checks -----------------------------------------------------------------------

    def mapping(self, data: object, path: str, keys: dict[str, bool]) -> dict[str, object]:
        if not isinstance(data, dict):
            self.fail(path, f"must be a mapping, got {type(data).__name__}")
        for key in data:
            if key not in keys:
                self.fail(f"{path}.{key}" if path else str(key), f"unknown key (allowed: {', '.join(keys)})")
        for key, required in keys.items():
            if required and key not in data:
                self.fail(f"{path}.{key}" if path else key, "missing required key")
        return data

    def string(self, data: object, path: str) -> str:
        if not isinstance(data, str):
            self.fail(path, f"must be a string, got {type(data).__name__}")
        if not data.strip():
            self.fail(path, "must not be empty")
        return data.strip()

    def identifier(self, data: object, path: str) -> str:
        text = self.string(data, path)
        if not _ID_PATTERN.match(text):
            self.fail(path, f"{text!r} must be letters, digits, '_', '.' or '-' (no spaces)")
        return text

    def number(self, data: object, path: str) -> float:
        # bool is an int subclass: `true` in YAML must not read as 1.
        if isinstance(data, bool) or not isinstance(data, int | float):
            self.fail(path, f"must be a number, got {type(data).__name__}")
        value = float(data)
        if not math.isfinite(value):
            self.fail(path, f"must be finite, got {value}")
        return value

    def time_limit(self, data: object, path: str) -> float:
        value = self.number(data, path)
        if not 0.0 < value <= MAX_TIME_LIMIT_S:
            self.fail(path, f"must be in (0, {MAX_TIME_LIMIT_S:.0f}] simulated seconds, got {value}")
        return value


__all__ = [
    "MAX_SUCCESS_RADIUS_M",
    "MAX_TIME_LIMIT_S",
    "TASKS_DIR",
    "EpisodeSpec",
    "Suite",
    "SuiteError",
    "builtin_suite_names",
    "episode_scene",
    "load_suite",
    "normalize_name",
    "objects_matching",
    "suite_from_dict",
]
