"""Scene files: the YAML format of DESIGN.md, a strict loader, and the built-in scenes.

All coordinates are metres in the map frame (z up); boxes are axis-aligned
``(xmin, ymin, xmax, ymax)``; colours are RGB in ``0..1``.
"""

from __future__ import annotations

import logging
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NoReturn

import yaml

from sim.geometry import point_box_distance, point_segment_distance, rotated_extent

try:  # libyaml's parser when PyYAML was built with it (several times faster); safe either way
    from yaml import CSafeLoader as _SafeLoader
except ImportError:  # pragma: no cover - depends on how PyYAML was built
    from yaml import SafeLoader as _SafeLoader  # type: ignore[assignment]

RGB = tuple[float, float, float]
Box = tuple[float, float, float, float]

SCENES_DIR = Path(__file__).parent / "scenes"

_log = logging.getLogger(__name__)


class FileFieldError(ValueError):
    """A file that cannot be used: names the file, the field path and the reason (the common
    base of scene, suite and mission file errors)."""

    def __init__(self, file: str, field_path: str, reason: str) -> None:
        super().__init__(f"{file}: {field_path}: {reason}")
        self.file = file
        self.field_path = field_path
        self.reason = reason


class SceneError(FileFieldError):
    """A scene file that cannot be used: names the file, the field path and the reason."""


@dataclass(frozen=True)
class Wall:
    """A straight wall segment from (x1, y1) to (x2, y2); doors are gaps between segments."""

    x1: float
    y1: float
    x2: float
    y2: float
    thickness: float = 0.15
    height: float = 2.5


@dataclass(frozen=True)
class Room:
    """Ground-truth room footprint; used by checks, never shown to the agent."""

    name: str
    box: Box


@dataclass(frozen=True)
class Furniture:
    """A static box obstacle that blocks motion and sight."""

    label: str
    box: Box
    height: float
    color: RGB


@dataclass(frozen=True)
class SceneObject:
    """A searchable object, drawn as a coloured box of ``size`` centred at ``position``.

    Attributes:
        id: unique in the scene.
        label: open-vocabulary name ("rain boots").
        position: footprint centre ``(x, y)``, metres.
        size: extent ``(sx, sy, sz)``, metres.
        color: RGB in 0..1.
        attributes: free-form descriptive words ("rubber", "waterproof").
        z: height of the object's base above the floor, metres; defaults to the top of the
            furniture whose footprint contains ``position``, else 0.
        yaw: rotation about z, radians.
        color_name: the CSS name the file gave, or ``None`` when given as RGB.
    """

    id: str
    label: str
    position: tuple[float, float]
    size: tuple[float, float, float]
    color: RGB
    attributes: tuple[str, ...] = ()
    z: float = 0.0
    yaw: float = 0.0
    color_name: str | None = None


@dataclass(frozen=True)
class Scene:
    """A whole scene. Indoor scenes get outer walls along ``bounds`` (included in ``walls``)."""

    name: str
    kind: str  # "indoor" | "outdoor"
    bounds: Box
    start: tuple[float, float, float]  # x, y, yaw
    walls: tuple[Wall, ...] = ()
    rooms: tuple[Room, ...] = ()
    furniture: tuple[Furniture, ...] = ()
    objects: tuple[SceneObject, ...] = ()
    source: str = "<memory>"
    extra: dict[str, object] = field(default_factory=dict, compare=False)


# ---------------------------------------------------------------------------------------------
# Colours: the 148 CSS Color Module Level 4 names (grey/gray spellings both), as hex sRGB.
# ---------------------------------------------------------------------------------------------

CSS_COLORS: dict[str, str] = {
    "aliceblue": "#f0f8ff",
    "antiquewhite": "#faebd7",
    "aqua": "#00ffff",
    "aquamarine": "#7fffd4",
    "azure": "#f0ffff",
    "beige": "#f5f5dc",
    "bisque": "#ffe4c4",
    "black": "#000000",
    "blanchedalmond": "#ffebcd",
    "blue": "#0000ff",
    "blueviolet": "#8a2be2",
    "brown": "#a52a2a",
    "burlywood": "#deb887",
    "cadetblue": "#5f9ea0",
    "chartreuse": "#7fff00",
    "chocolate": "#d2691e",
    "coral": "#ff7f50",
    "cornflowerblue": "#6495ed",
    "cornsilk": "#fff8dc",
    "crimson": "#dc143c",
    "cyan": "#00ffff",
    "darkblue": "#00008b",
    "darkcyan": "#008b8b",
    "darkgoldenrod": "#b8860b",
    "darkgray": "#a9a9a9",
    "darkgreen": "#006400",
    "darkgrey": "#a9a9a9",
    "darkkhaki": "#bdb76b",
    "darkmagenta": "#8b008b",
    "darkolivegreen": "#556b2f",
    "darkorange": "#ff8c00",
    "darkorchid": "#9932cc",
    "darkred": "#8b0000",
    "darksalmon": "#e9967a",
    "darkseagreen": "#8fbc8f",
    "darkslateblue": "#483d8b",
    "darkslategray": "#2f4f4f",
    "darkslategrey": "#2f4f4f",
    "darkturquoise": "#00ced1",
    "darkviolet": "#9400d3",
    "deeppink": "#ff1493",
    "deepskyblue": "#00bfff",
    "dimgray": "#696969",
    "dimgrey": "#696969",
    "dodgerblue": "#1e90ff",
    "firebrick": "#b22222",
    "floralwhite": "#fffaf0",
    "forestgreen": "#228b22",
    "fuchsia": "#ff00ff",
    "gainsboro": "#dcdcdc",
    "ghostwhite": "#f8f8ff",
    "gold": "#ffd700",
    "goldenrod": "#daa520",
    "gray": "#808080",
    "green": "#008000",
    "greenyellow": "#adff2f",
    "grey": "#808080",
    "honeydew": "#f0fff0",
    "hotpink": "#ff69b4",
    "indianred": "#cd5c5c",
    "indigo": "#4b0082",
    "ivory": "#fffff0",
    "khaki": "#f0e68c",
    "lavender": "#e6e6fa",
    "lavenderblush": "#fff0f5",
    "lawngreen": "#7cfc00",
    "lemonchiffon": "#fffacd",
    "lightblue": "#add8e6",
    "lightcoral": "#f08080",
    "lightcyan": "#e0ffff",
    "lightgoldenrodyellow": "#fafad2",
    "lightgray": "#d3d3d3",
    "lightgreen": "#90ee90",
    "lightgrey": "#d3d3d3",
    "lightpink": "#ffb6c1",
    "lightsalmon": "#ffa07a",
    "lightseagreen": "#20b2aa",
    "lightskyblue": "#87cefa",
    "lightslategray": "#778899",
    "lightslategrey": "#778899",
    "lightsteelblue": "#b0c4de",
    "lightyellow": "#ffffe0",
    "lime": "#00ff00",
    "limegreen": "#32cd32",
    "linen": "#faf0e6",
    "magenta": "#ff00ff",
    "maroon": "#800000",
    "mediumaquamarine": "#66cdaa",
    "mediumblue": "#0000cd",
    "mediumorchid": "#ba55d3",
    "mediumpurple": "#9370db",
    "mediumseagreen": "#3cb371",
    "mediumslateblue": "#7b68ee",
    "mediumspringgreen": "#00fa9a",
    "mediumturquoise": "#48d1cc",
    "mediumvioletred": "#c71585",
    "midnightblue": "#191970",
    "mintcream": "#f5fffa",
    "mistyrose": "#ffe4e1",
    "moccasin": "#ffe4b5",
    "navajowhite": "#ffdead",
    "navy": "#000080",
    "oldlace": "#fdf5e6",
    "olive": "#808000",
    "olivedrab": "#6b8e23",
    "orange": "#ffa500",
    "orangered": "#ff4500",
    "orchid": "#da70d6",
    "palegoldenrod": "#eee8aa",
    "palegreen": "#98fb98",
    "paleturquoise": "#afeeee",
    "palevioletred": "#db7093",
    "papayawhip": "#ffefd5",
    "peachpuff": "#ffdab9",
    "peru": "#cd853f",
    "pink": "#ffc0cb",
    "plum": "#dda0dd",
    "powderblue": "#b0e0e6",
    "purple": "#800080",
    "rebeccapurple": "#663399",
    "red": "#ff0000",
    "rosybrown": "#bc8f8f",
    "royalblue": "#4169e1",
    "saddlebrown": "#8b4513",
    "salmon": "#fa8072",
    "sandybrown": "#f4a460",
    "seagreen": "#2e8b57",
    "seashell": "#fff5ee",
    "sienna": "#a0522d",
    "silver": "#c0c0c0",
    "skyblue": "#87ceeb",
    "slateblue": "#6a5acd",
    "slategray": "#708090",
    "slategrey": "#708090",
    "snow": "#fffafa",
    "springgreen": "#00ff7f",
    "steelblue": "#4682b4",
    "tan": "#d2b48c",
    "teal": "#008080",
    "thistle": "#d8bfd8",
    "tomato": "#ff6347",
    "turquoise": "#40e0d0",
    "violet": "#ee82ee",
    "wheat": "#f5deb3",
    "white": "#ffffff",
    "whitesmoke": "#f5f5f5",
    "yellow": "#ffff00",
    "yellowgreen": "#9acd32",
}


def css_color(name: str) -> RGB:
    """The RGB (0..1) of a CSS colour name, case-insensitive.

    Raises:
        KeyError: if ``name`` is not a CSS colour name.
    """
    code = CSS_COLORS[name.strip().lower()]
    return (int(code[1:3], 16) / 255.0, int(code[3:5], 16) / 255.0, int(code[5:7], 16) / 255.0)


# ---------------------------------------------------------------------------------------------
# Loader
# ---------------------------------------------------------------------------------------------

KINDS = ("indoor", "outdoor")
START_CLEARANCE_M = 0.3
"""How far (metres) the start must be from every wall face, furniture box and object footprint."""
DEFAULT_FURNITURE_COLOR = "gray"
OUTER_WALL_THICKNESS_M = 0.15
"""Thickness (metres) of the outer walls added along an indoor scene's bounds, centred on them."""
OUTER_WALL_HEIGHT_M = 2.5
"""Height (metres) of the outer walls added along an indoor scene's bounds."""

_ROOT_KEYS = {
    "name": True,
    "kind": True,
    "bounds": True,
    "start": True,
    "walls": False,
    "rooms": False,
    "furniture": False,
    "objects": False,
    "lookalikes": False,
    "description": False,
}
_WALL_KEYS = {"segment": True, "thickness": False, "height": False}
_ROOM_KEYS = {"name": True, "box": True}
_FURNITURE_KEYS = {"label": True, "box": True, "height": True, "color": False}
_OBJECT_KEYS = {
    "id": False,
    "label": True,
    "position": True,
    "size": True,
    "color": True,
    "attributes": False,
    "z": False,
    "yaw": False,
}
# Slack (metres) for things that sit exactly on the bounds.
_BOUNDS_EPS = 1e-9


def builtin_scene_names() -> list[str]:
    """The names of the built-in scenes (``sim/scenes/NAME.yaml``), sorted."""
    return sorted(path.stem for path in SCENES_DIR.glob("*.yaml"))


def load_scene(name_or_path: str | Path) -> Scene:
    """Load a built-in scene by name, or a scene file by path.

    A ``Path``, or a string with a path separator or a ``.yaml``/``.yml`` suffix, is a path;
    any other string is a built-in name first, then a path.

    Raises:
        SceneError: the name is neither built in nor a file, the file cannot be read, or it is
            not a valid scene (the error names the file, the field path and the reason).
    """
    text = str(name_or_path)
    looks_like_path = isinstance(name_or_path, Path) or "/" in text or "\\" in text
    if looks_like_path or text.endswith((".yaml", ".yml")):
        path = Path(name_or_path)
    elif (SCENES_DIR / f"{text}.yaml").is_file():
        path = SCENES_DIR / f"{text}.yaml"
    elif Path(text).is_file():
        path = Path(text)
    else:
        known = ", ".join(builtin_scene_names())
        raise SceneError(text, "<name>", f"not a built-in scene (known: {known}) and not a file")
    try:
        source = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SceneError(str(path), "<file>", f"cannot read the file: {exc.strerror or exc}") from exc
    scene = scene_from_dict(_parse_yaml(source, str(path)), source=str(path))
    _log.debug("loaded scene %s from %s: %d objects", scene.name, path, len(scene.objects))
    return scene


def scene_from_dict(data: object, source: str = "<memory>") -> Scene:
    """Validate a parsed scene mapping (the YAML document) and build the :class:`Scene`.

    Args:
        data: the document, as ``yaml.safe_load`` gives it.
        source: the file name the errors and ``Scene.source`` carry.

    Raises:
        SceneError: on the first problem found, naming ``source``, the field path
            (``objects[3].position``) and the reason.
    """
    return _SceneParser(source).scene(data)


def rooms_containing(scene: Scene, x: float, y: float) -> tuple[Room, ...]:
    """The ground-truth rooms whose box contains map-frame point ``(x, y)`` metres (edges included)."""
    return tuple(room for room in scene.rooms if _box_contains(room.box, x, y))


def lookalike_pairs(scene: Scene) -> tuple[tuple[str, str], ...]:
    """The scene's declared look-alike label pairs (``lookalikes`` in the file), in file order."""
    pairs = scene.extra.get("lookalikes", ())
    if not isinstance(pairs, tuple):
        raise TypeError(f"Scene.extra['lookalikes'] must be a tuple of pairs, got {type(pairs).__name__}")
    return pairs


class _StrictLoader(_SafeLoader):
    """A safe loader that refuses duplicate mapping keys (PyYAML silently keeps the last one)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[object] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                duplicate = key in seen
            except TypeError:
                continue  # unhashable keys: the base class reports them
            if duplicate:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep)


def load_strict_yaml(text: str, file: str, error: Callable[[str, str, str], Exception]) -> object:
    """Parse ``text`` with the safe loader, refusing duplicate keys; a YAML error becomes
    ``error(file, "<yaml>", reason)`` with the line and column (scene, suite and mission files)."""
    try:
        return yaml.load(text, Loader=_StrictLoader)  # safe constructor: no arbitrary objects
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise error(file, "<yaml>", f"YAML syntax error{where}: {problem}") from exc


def _parse_yaml(text: str, file: str) -> object:
    return load_strict_yaml(text, file, SceneError)


def _box_contains(box: Box, x: float, y: float) -> bool:
    return box[0] <= x <= box[2] and box[1] <= y <= box[3]


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


class _SceneParser:
    """Walks one scene document; every check names ``file`` and the field path it looked at."""

    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, path: str, reason: str) -> NoReturn:
        raise SceneError(self.file, path or "<root>", reason)

    # -- the document ---------------------------------------------------------------------

    def scene(self, data: object) -> Scene:
        root = self.mapping(data, "", _ROOT_KEYS)
        name = self.string(root["name"], "name")
        kind = self.string(root["kind"], "kind")
        if kind not in KINDS:
            self.fail("kind", f"must be one of {', '.join(KINDS)}, got {kind!r}")
        bounds = self.box(root["bounds"], "bounds")
        walls = tuple(
            self.wall(item, f"walls[{i}]", bounds) for i, item in enumerate(self.items(root, "walls"))
        )
        rooms = self.rooms(self.items(root, "rooms"), bounds)
        furniture = tuple(
            self.furniture(item, f"furniture[{i}]", bounds)
            for i, item in enumerate(self.items(root, "furniture"))
        )
        objects = self.objects(self.items(root, "objects"), bounds, furniture)
        file_walls = len(walls)
        if kind == "indoor":
            walls += _outer_walls(bounds)
        start = self.start(root["start"], bounds, walls, file_walls, furniture, objects)
        extra: dict[str, object] = {
            "lookalikes": self.lookalikes(self.items(root, "lookalikes"), objects),
        }
        if "description" in root:
            extra["description"] = self.string(root["description"], "description")
        return Scene(
            name=name,
            kind=kind,
            bounds=bounds,
            start=start,
            walls=walls,
            rooms=rooms,
            furniture=furniture,
            objects=objects,
            source=self.file,
            extra=extra,
        )

    def wall(self, data: object, path: str, bounds: Box) -> Wall:
        if isinstance(data, dict):
            fields = self.mapping(data, path, _WALL_KEYS)
            segment = self.numbers(fields["segment"], _join(path, "segment"), 4)
            thickness = self.positive(fields.get("thickness", Wall.thickness), _join(path, "thickness"))
            height = self.positive(fields.get("height", Wall.height), _join(path, "height"))
        else:
            segment = self.numbers(data, path, 4)
            thickness, height = Wall.thickness, Wall.height
        x1, y1, x2, y2 = segment
        if math.hypot(x2 - x1, y2 - y1) < 1e-6:
            self.fail(path, f"has zero length ({x1}, {y1}) -> ({x2}, {y2})")
        for x, y in ((x1, y1), (x2, y2)):
            if not self.inside(bounds, x, y):
                self.fail(path, f"end point ({x}, {y}) is outside the bounds {bounds}")
        return Wall(x1, y1, x2, y2, thickness=thickness, height=height)

    def rooms(self, items: list[object], bounds: Box) -> tuple[Room, ...]:
        rooms: list[Room] = []
        for i, item in enumerate(items):
            path = f"rooms[{i}]"
            fields = self.mapping(item, path, _ROOM_KEYS)
            name = self.string(fields["name"], _join(path, "name"))
            if any(room.name == name for room in rooms):
                self.fail(_join(path, "name"), f"duplicate room name {name!r}")
            box = self.box(fields["box"], _join(path, "box"))
            self.box_inside(bounds, box, _join(path, "box"))
            rooms.append(Room(name, box))
        return tuple(rooms)

    def furniture(self, data: object, path: str, bounds: Box) -> Furniture:
        fields = self.mapping(data, path, _FURNITURE_KEYS)
        label = self.string(fields["label"], _join(path, "label"))
        box = self.box(fields["box"], _join(path, "box"))
        self.box_inside(bounds, box, _join(path, "box"))
        height = self.positive(fields["height"], _join(path, "height"))
        color, _ = self.color(fields.get("color", DEFAULT_FURNITURE_COLOR), _join(path, "color"))
        return Furniture(label, box, height, color)

    def objects(
        self, items: list[object], bounds: Box, furniture: tuple[Furniture, ...]
    ) -> tuple[SceneObject, ...]:
        fields_list = [self.mapping(item, f"objects[{i}]", _OBJECT_KEYS) for i, item in enumerate(items)]
        explicit_ids: dict[str, str] = {}
        for i, fields in enumerate(fields_list):
            if "id" in fields:
                path = f"objects[{i}].id"
                obj_id = self.string(fields["id"], path)
                if obj_id in explicit_ids:
                    self.fail(path, f"duplicate object id {obj_id!r} (first at {explicit_ids[obj_id]})")
                explicit_ids[obj_id] = path
        next_number: dict[str, int] = {}
        objects: list[SceneObject] = []
        for i, fields in enumerate(fields_list):
            path = f"objects[{i}]"
            label = self.string(fields["label"], _join(path, "label"))
            if "id" in fields:
                obj_id = str(fields["id"]).strip()
            else:
                # <label>_<n>, skipping numbers an explicit id already uses.
                stem = re.sub(r"\s+", "_", label)
                number = next_number.get(stem, 1)
                while f"{stem}_{number}" in explicit_ids:
                    number += 1
                next_number[stem] = number + 1
                obj_id = f"{stem}_{number}"
            objects.append(self.scene_object(fields, path, obj_id, label, bounds, furniture))
        return tuple(objects)

    def scene_object(
        self,
        fields: dict[str, object],
        path: str,
        obj_id: str,
        label: str,
        bounds: Box,
        furniture: tuple[Furniture, ...],
    ) -> SceneObject:
        x, y = self.numbers(fields["position"], _join(path, "position"), 2)
        sx, sy, sz = self.numbers(fields["size"], _join(path, "size"), 3)
        for axis, value in zip("xyz", (sx, sy, sz), strict=True):
            if value <= 0:
                self.fail(_join(path, "size"), f"the {axis} size must be > 0 m, got {value}")
        yaw = self.number(fields.get("yaw", 0.0), _join(path, "yaw"))
        ex, ey = rotated_extent(sx, sy, yaw)
        footprint = (x - ex, y - ey, x + ex, y + ey)
        if not all(self.inside(bounds, px, py) for px, py in ((footprint[0], footprint[1]), footprint[2:])):
            self.fail(_join(path, "position"), f"the footprint {footprint} is not inside the bounds {bounds}")
        if "z" in fields:
            z = self.number(fields["z"], _join(path, "z"))
            if z < 0:
                self.fail(_join(path, "z"), f"must be >= 0 m, got {z}")
        else:
            z = max((item.height for item in furniture if _box_contains(item.box, x, y)), default=0.0)
        color, color_name = self.color(fields["color"], _join(path, "color"))
        attributes = tuple(
            self.string(word, f"{path}.attributes[{j}]")
            for j, word in enumerate(self.sequence(fields.get("attributes", []), _join(path, "attributes")))
        )
        return SceneObject(
            id=obj_id,
            label=label,
            position=(x, y),
            size=(sx, sy, sz),
            color=color,
            attributes=attributes,
            z=z,
            yaw=yaw,
            color_name=color_name,
        )

    def start(
        self,
        data: object,
        bounds: Box,
        walls: tuple[Wall, ...],
        file_walls: int,
        furniture: tuple[Furniture, ...],
        objects: tuple[SceneObject, ...],
    ) -> tuple[float, float, float]:
        """The start pose; ``walls[file_walls:]`` are the outer walls the loader added."""
        x, y, yaw = self.numbers(data, "start", 3)
        if not self.inside(bounds, x, y):
            self.fail("start", f"({x}, {y}) is outside the bounds {bounds}")
        need = START_CLEARANCE_M
        for i, wall in enumerate(walls):
            gap = point_segment_distance(x, y, wall.x1, wall.y1, wall.x2, wall.y2) - 0.5 * wall.thickness
            if gap < need:
                what = f"walls[{i}]" if i < file_walls else "an outer wall (the bounds)"
                self.fail("start", f"({x}, {y}) is {gap:.2f} m from {what}; needs {need} m clearance")
        for i, item in enumerate(furniture):
            gap = point_box_distance(x, y, item.box)
            if gap < need:
                self.fail("start", f"({x}, {y}) is {gap:.2f} m from furniture[{i}]; needs {need} m clearance")
        for i, obj in enumerate(objects):
            ex, ey = rotated_extent(obj.size[0], obj.size[1], obj.yaw)
            px, py = obj.position
            gap = point_box_distance(x, y, (px - ex, py - ey, px + ex, py + ey))
            if gap < need:
                self.fail("start", f"({x}, {y}) is {gap:.2f} m from objects[{i}]; needs {need} m clearance")
        return (x, y, yaw)

    def lookalikes(
        self, items: list[object], objects: tuple[SceneObject, ...]
    ) -> tuple[tuple[str, str], ...]:
        labels = {obj.label for obj in objects}
        pairs: list[tuple[str, str]] = []
        for i, item in enumerate(items):
            path = f"lookalikes[{i}]"
            values = self.sequence(item, path)
            if len(values) != 2:
                self.fail(path, f"must be a pair of object labels, got {len(values)} items")
            first, second = (self.string(value, f"{path}[{j}]") for j, value in enumerate(values))
            if first == second:
                self.fail(path, f"pairs {first!r} with itself")
            for j, label in enumerate((first, second)):
                if label not in labels:
                    self.fail(f"{path}[{j}]", f"no object has the label {label!r}")
            pairs.append((first, second))
        return tuple(pairs)

    # -- value checks -----------------------------------------------------------------------

    def mapping(self, data: object, path: str, keys: dict[str, bool]) -> dict[str, object]:
        """``data`` as a mapping with only the given keys (True = required)."""
        if not isinstance(data, dict):
            self.fail(path, f"must be a mapping, got {_type_name(data)}")
        for key in data:
            if key not in keys:
                allowed = ", ".join(keys)
                self.fail(_join(path, str(key)), f"unknown key (allowed: {allowed})")
        for key, required in keys.items():
            if required and key not in data:
                self.fail(_join(path, key), "missing required key")
        return data

    def items(self, root: dict[str, object], key: str) -> list[object]:
        return self.sequence(root.get(key, []), key)

    def sequence(self, data: object, path: str) -> list[object]:
        if data is None:
            return []  # "walls:" with nothing under it
        if not isinstance(data, list):
            self.fail(path, f"must be a list, got {_type_name(data)}")
        return data

    def string(self, data: object, path: str) -> str:
        if not isinstance(data, str):
            self.fail(path, f"must be a string, got {_type_name(data)}")
        if not data.strip():
            self.fail(path, "must not be empty")
        return data.strip()

    def number(self, data: object, path: str) -> float:
        # bool is an int subclass in Python; "yes" must not become 1.0.
        if isinstance(data, bool) or not isinstance(data, int | float):
            self.fail(path, f"must be a number, got {_type_name(data)}")
        value = float(data)
        if not math.isfinite(value):
            self.fail(path, f"must be finite, got {value}")
        return value

    def numbers(self, data: object, path: str, count: int) -> tuple[float, ...]:
        if not isinstance(data, list) or len(data) != count:
            self.fail(path, f"must be a list of {count} numbers, got {_describe(data)}")
        values = []
        for j, value in enumerate(data):
            if isinstance(value, bool) or not isinstance(value, int | float):
                self.fail(path, f"item {j} must be a number, got {_type_name(value)}")
            if not math.isfinite(value):
                self.fail(path, f"item {j} must be finite, got {value}")
            values.append(float(value))
        return tuple(values)

    def positive(self, data: object, path: str) -> float:
        value = self.number(data, path)
        if value <= 0:
            self.fail(path, f"must be > 0 m, got {value}")
        return value

    def box(self, data: object, path: str) -> Box:
        xmin, ymin, xmax, ymax = self.numbers(data, path, 4)
        if xmin >= xmax or ymin >= ymax:
            corners = [xmin, ymin, xmax, ymax]
            self.fail(path, f"is degenerate: needs xmin < xmax and ymin < ymax, got {corners}")
        return (xmin, ymin, xmax, ymax)

    def box_inside(self, bounds: Box, box: Box, path: str) -> None:
        if not (self.inside(bounds, box[0], box[1]) and self.inside(bounds, box[2], box[3])):
            self.fail(path, f"{box} is not inside the bounds {bounds}")

    def inside(self, bounds: Box, x: float, y: float) -> bool:
        eps = _BOUNDS_EPS
        return bounds[0] - eps <= x <= bounds[2] + eps and bounds[1] - eps <= y <= bounds[3] + eps

    def color(self, data: object, path: str) -> tuple[RGB, str | None]:
        """A CSS name or ``[r, g, b]`` in 0..1 -> (RGB, the lower-case name or None)."""
        if isinstance(data, str):
            name = data.strip().lower()
            if name not in CSS_COLORS:
                self.fail(path, f"unknown CSS colour name {data!r}")
            return css_color(name), name
        if isinstance(data, list):
            r, g, b = self.numbers(data, path, 3)
            for channel, value in zip("rgb", (r, g, b), strict=True):
                if not 0.0 <= value <= 1.0:
                    self.fail(path, f"{channel} = {value} is outside 0..1")
            return (r, g, b), None
        self.fail(path, f"must be a CSS colour name or [r, g, b] in 0..1, got {_type_name(data)}")


def _outer_walls(bounds: Box) -> tuple[Wall, ...]:
    xmin, ymin, xmax, ymax = bounds
    corners = ((xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax))
    return tuple(
        Wall(*corners[i], *corners[(i + 1) % 4], thickness=OUTER_WALL_THICKNESS_M, height=OUTER_WALL_HEIGHT_M)
        for i in range(4)
    )


def _type_name(data: object) -> str:
    return "nothing" if data is None else type(data).__name__


def _describe(data: object) -> str:
    if isinstance(data, list):
        return f"a list of {len(data)} items"
    return _type_name(data)
