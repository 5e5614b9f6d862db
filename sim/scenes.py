"""Scene files: the YAML format of DESIGN.md, a strict loader, and the built-in scenes.

All coordinates are metres in the map frame (z up); boxes are axis-aligned
``(xmin, ymin, xmax, ymax)``; colours are RGB in ``0..1``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

RGB = tuple[float, float, float]
Box = tuple[float, float, float, float]

SCENES_DIR = Path(__file__).parent / "scenes"


class SceneError(ValueError):
    """A scene file that cannot be used: names the file, the field path and the reason."""

    def __init__(self, file: str, field_path: str, reason: str) -> None:
        super().__init__(f"{file}: {field_path}: {reason}")
        self.file = file
        self.field_path = field_path
        self.reason = reason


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
