"""The pybullet world of one scene: static bodies, the object table, footprints and sim time.

Every world owns its own pybullet client in DIRECT mode (headless, no GUI, no global client), so
several worlds live side by side in one process without interfering. Nothing is simulated
dynamically: bodies are static and the robot is kinematic, so a world is deterministic.

Frames: map frame, metres, z up; footprints are the bodies' outlines in the floor plane.
Every body is a vertical prism (walls and furniture boxes, object boxes rotated about z), so
its footprint is an exact oriented rectangle; collision checks and the LiDAR use these
rectangles directly (see ``sim.sensors.Lidar``), matching ``sim.geometry``'s rasterisation
(walls without end caps, objects rotated by their yaw).
"""

from __future__ import annotations

import enum
import logging
import math
from dataclasses import dataclass
from types import TracebackType

import numba
import numpy as np
import numpy.typing as npt
import pybullet

from sim.scenes import RGB, Scene

log = logging.getLogger(__name__)

WALL_COLOR: RGB = (0.88, 0.86, 0.80)
FLOOR_COLOR: RGB = (0.55, 0.52, 0.48)
ROBOT_COLOR: RGB = (0.15, 0.15, 0.18)
_FLOOR_THICKNESS_M = 0.02
_FLOOR_MARGIN_M = 0.5

# Collision filter groups: rays and collision queries can select which bodies they see.
GROUP_STATIC = 1  # walls, furniture, objects
GROUP_ROBOT = 2
GROUP_FLOOR = 4


class BodyKind(enum.IntEnum):
    """What a footprint belongs to."""

    WALL = 0
    FURNITURE = 1
    OBJECT = 2


@dataclass(frozen=True)
class Footprints:
    """The floor-plane outlines of all static bodies as oriented rectangles (arrays of length M).

    Attributes:
        centre: ``(M, 2)`` rectangle centres, metres, map frame.
        half: ``(M, 2)`` half-widths along the rectangle's own x and y axes, metres.
        cos: ``(M,)`` cosine of each rectangle's rotation about z.
        sin: ``(M,)`` sine of each rectangle's rotation about z.
        z_min: ``(M,)`` bottom of each body above the floor, metres.
        z_max: ``(M,)`` top of each body above the floor, metres.
        kind: ``(M,)`` :class:`BodyKind` values.
        index: ``(M,)`` index of the body in its scene list (``walls``, ``furniture``, ``objects``).
    """

    centre: npt.NDArray[np.float64]
    half: npt.NDArray[np.float64]
    cos: npt.NDArray[np.float64]
    sin: npt.NDArray[np.float64]
    z_min: npt.NDArray[np.float64]
    z_max: npt.NDArray[np.float64]
    kind: npt.NDArray[np.int64]
    index: npt.NDArray[np.int64]

    def __len__(self) -> int:
        return len(self.centre)

    def signed_distance(self, x: float, y: float) -> npt.NDArray[np.float64]:
        """``(M,)`` signed distance from ``(x, y)`` to each rectangle, metres (negative inside)."""
        rx, ry = x - self.centre[:, 0], y - self.centre[:, 1]
        qx = np.abs(self.cos * rx + self.sin * ry) - self.half[:, 0]
        qy = np.abs(-self.sin * rx + self.cos * ry) - self.half[:, 1]
        outside = np.hypot(np.maximum(qx, 0.0), np.maximum(qy, 0.0))
        inside = np.minimum(np.maximum(qx, qy), 0.0)
        result: npt.NDArray[np.float64] = outside + inside
        return result


class SimWorld:
    """A scene built as static pybullet bodies, with its own client and simulated time.

    Args:
        scene: the scene; every wall in ``scene.walls`` is built (an indoor scene's outer walls
            are already among them).

    Attributes:
        scene: the scene.
        client: this world's pybullet physics client id (pass it to every pybullet call).
        time_s: simulated time, seconds since the world was built.
        footprints: outlines of walls, furniture and objects (for collisions and the LiDAR).
        floor_extent: ``(xmin, ymin, xmax, ymax)`` of the floor, metres (the bounds plus a margin).
        floor_body: body id of the floor slab (top face at z = 0; collision only, cameras paint
            the floor themselves).
        wall_bodies: body id per scene wall.
        furniture_bodies: body id per scene furniture item.
        object_bodies: body id per scene object.
    """

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.time_s = 0.0
        xmin, ymin, xmax, ymax = scene.bounds
        m = _FLOOR_MARGIN_M
        self.floor_extent: tuple[float, float, float, float] = (xmin - m, ymin - m, xmax + m, ymax + m)
        self.client: int = pybullet.connect(pybullet.DIRECT)
        if self.client < 0:
            raise RuntimeError("pybullet could not open a DIRECT physics client")
        self._closed = False
        self._body_to_object: dict[int, int] = {}
        try:
            self.floor_body = self._build_floor()
            self.wall_bodies, self.furniture_bodies, self.object_bodies = self._build_static()
        except Exception:
            self.close()
            raise
        self.footprints = _footprints(scene)
        self._segmentation_lut = self._make_lut()
        log.debug("world %s: %d bodies on client %d", scene.name, len(self.footprints) + 1, self.client)

    # ----------------------------------------------------------------- lifecycle
    def close(self) -> None:
        """Disconnect the pybullet client (idempotent)."""
        if not self._closed:
            self._closed = True
            pybullet.disconnect(physicsClientId=self.client)

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` was called."""
        return self._closed

    def __enter__(self) -> SimWorld:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    # ----------------------------------------------------------------- time
    def advance(self, dt: float) -> None:
        """Move simulated time forward by ``dt`` seconds (``dt >= 0``)."""
        if dt < 0:
            raise ValueError(f"time only moves forward, got dt={dt} s")
        self.time_s += dt

    # ----------------------------------------------------------------- queries
    def object_index(self, body_id: int) -> int:
        """The scene object index drawn by pybullet body ``body_id``; -1 for anything else."""
        return self._body_to_object.get(body_id, -1)

    @property
    def segmentation_lut(self) -> npt.NDArray[np.int32]:
        """``lut[body_id + 1]`` is the scene object index of pybullet body ``body_id`` (-1 for none;
        ``lut[0]`` for pybullet's empty -1); bodies created after the world fall outside it."""
        return self._segmentation_lut

    def segmentation_to_objects(self, seg: npt.NDArray[np.integer]) -> npt.NDArray[np.int32]:
        """Map a pybullet segmentation buffer (body ids, -1 empty) to scene object indices (-1 none)."""
        ids = np.asarray(seg, dtype=np.int64)
        lut = self._segmentation_lut
        # Bodies created after the world (the robot) fall outside the table: -1 as well.
        safe = np.where((ids >= -1) & (ids < len(lut) - 1), ids + 1, 0)
        result: npt.NDArray[np.int32] = lut[safe]
        return result

    def clearance(self, x: float, y: float, body_top_m: float = math.inf) -> float:
        """Distance from map point ``(x, y)`` to the nearest footprint, metres (negative inside one).

        Args:
            x, y: the point, metres, map frame.
            body_top_m: only bodies that start below this height count (a robot of that height
                passes under a coat on a hook or a table top it cannot hit), metres.
        """
        fp = self.footprints
        if len(fp) == 0:
            return math.inf
        # The minimum of Footprints.signed_distance over the bodies below body_top_m, in one pass.
        return float(
            _nearest_signed_distance(
                fp.centre, fp.half, fp.cos, fp.sin, fp.z_min, float(x), float(y), float(body_top_m)
            )
        )

    def disc_collides(self, x: float, y: float, radius: float, body_top_m: float = math.inf) -> bool:
        """Whether a disc of ``radius`` metres at ``(x, y)`` overlaps a footprint below ``body_top_m``."""
        return self.clearance(x, y, body_top_m) < radius

    # ----------------------------------------------------------------- bodies
    def add_cylinder(self, radius: float, height: float, color: RGB, group: int) -> int:
        """Add a kinematic upright cylinder (the robot's body); returns its body id."""
        shape = pybullet.createCollisionShape(
            pybullet.GEOM_CYLINDER, radius=radius, height=height, physicsClientId=self.client
        )
        visual = pybullet.createVisualShape(
            pybullet.GEOM_CYLINDER,
            radius=radius,
            length=height,
            rgbaColor=[*color, 1.0],
            physicsClientId=self.client,
        )
        body = int(
            pybullet.createMultiBody(
                0.0, shape, visual, [0.0, 0.0, height / 2.0], physicsClientId=self.client
            )
        )
        pybullet.setCollisionFilterGroupMask(body, -1, group, GROUP_STATIC, physicsClientId=self.client)
        return body

    def place_body(self, body: int, x: float, y: float, z: float, yaw: float) -> None:
        """Teleport ``body`` to ``(x, y, z)`` metres with heading ``yaw`` radians."""
        orientation = pybullet.getQuaternionFromEuler([0.0, 0.0, yaw])
        pybullet.resetBasePositionAndOrientation(body, [x, y, z], orientation, physicsClientId=self.client)

    def _box(
        self,
        half: tuple[float, float, float],
        centre: tuple[float, float, float],
        yaw: float,
        color: RGB,
        group: int,
        alpha: float = 1.0,
    ) -> int:
        c = self.client
        shape = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=list(half), physicsClientId=c)
        visual = pybullet.createVisualShape(
            pybullet.GEOM_BOX, halfExtents=list(half), rgbaColor=[*color, alpha], physicsClientId=c
        )
        orientation = pybullet.getQuaternionFromEuler([0.0, 0.0, yaw])
        body = int(pybullet.createMultiBody(0.0, shape, visual, list(centre), orientation, physicsClientId=c))
        pybullet.setCollisionFilterGroupMask(body, -1, group, -1, physicsClientId=c)
        return body

    def _build_floor(self) -> int:
        xmin, ymin, xmax, ymax = self.floor_extent
        half = (0.5 * (xmax - xmin), 0.5 * (ymax - ymin), 0.5 * _FLOOR_THICKNESS_M)
        centre = (0.5 * (xmin + xmax), 0.5 * (ymin + ymax), -0.5 * _FLOOR_THICKNESS_M)
        # Invisible to the renderer (alpha 0 is skipped): the floor's big triangles cost a third
        # of a frame, so sim.sensors.Camera paints the floor analytically instead.
        return self._box(half, centre, 0.0, FLOOR_COLOR, GROUP_FLOOR, alpha=0.0)

    def _build_static(self) -> tuple[list[int], list[int], list[int]]:
        walls = []
        for wall in self.scene.walls:
            length = math.hypot(wall.x2 - wall.x1, wall.y2 - wall.y1)
            half = (0.5 * length, 0.5 * wall.thickness, 0.5 * wall.height)
            centre = (0.5 * (wall.x1 + wall.x2), 0.5 * (wall.y1 + wall.y2), 0.5 * wall.height)
            yaw = math.atan2(wall.y2 - wall.y1, wall.x2 - wall.x1)
            walls.append(self._box(half, centre, yaw, WALL_COLOR, GROUP_STATIC))
        furniture = []
        for item in self.scene.furniture:
            x0, y0, x1, y1 = item.box
            half = (0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * item.height)
            centre = (0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * item.height)
            furniture.append(self._box(half, centre, 0.0, item.color, GROUP_STATIC))
        objects = []
        for k, obj in enumerate(self.scene.objects):
            sx, sy, sz = obj.size
            centre = (obj.position[0], obj.position[1], obj.z + 0.5 * sz)
            body = self._box((0.5 * sx, 0.5 * sy, 0.5 * sz), centre, obj.yaw, obj.color, GROUP_STATIC)
            objects.append(body)
            self._body_to_object[body] = k
        return walls, furniture, objects

    def _make_lut(self) -> npt.NDArray[np.int32]:
        """``lut[body_id + 1]`` is the object index of ``body_id`` (``lut[0]`` is pybullet's empty -1)."""
        top = max([self.floor_body, *self.wall_bodies, *self.furniture_bodies, *self.object_bodies])
        lut = np.full(top + 2, -1, dtype=np.int32)
        for body, k in self._body_to_object.items():
            lut[body + 1] = k
        return lut


@numba.njit(cache=True)
def _nearest_signed_distance(
    centre: npt.NDArray[np.float64],
    half: npt.NDArray[np.float64],
    cos: npt.NDArray[np.float64],
    sin: npt.NDArray[np.float64],
    z_min: npt.NDArray[np.float64],
    x: float,
    y: float,
    body_top_m: float,
) -> float:  # pragma: no cover - compiled
    """Smallest signed distance (metres, map frame) from ``(x, y)`` to the rectangles whose bottom
    ``z_min`` is below ``body_top_m`` (all of them when it is not finite); ``inf`` when none is.

    The same float arithmetic as :meth:`Footprints.signed_distance`, element by element.
    """
    every = not math.isfinite(body_top_m)
    best = math.inf
    for k in range(centre.shape[0]):
        if not (every or z_min[k] < body_top_m):
            continue
        d = footprint_signed_distance(centre, half, cos, sin, k, x, y)
        if d < best:
            best = d
    return best


@numba.njit(cache=True)
def footprint_signed_distance(
    centre: npt.NDArray[np.float64],
    half: npt.NDArray[np.float64],
    cos: npt.NDArray[np.float64],
    sin: npt.NDArray[np.float64],
    k: int,
    x: float,
    y: float,
) -> float:  # pragma: no cover - compiled
    """Signed distance (metres, map frame) from ``(x, y)`` to rectangle ``k``, negative inside:
    :meth:`Footprints.signed_distance` for one rectangle, the same float arithmetic."""
    rx, ry = x - centre[k, 0], y - centre[k, 1]
    qx = abs(cos[k] * rx + sin[k] * ry) - half[k, 0]
    qy = abs(-sin[k] * rx + cos[k] * ry) - half[k, 1]
    outside: float = np.hypot(max(qx, 0.0), max(qy, 0.0))
    inside = min(max(qx, qy), 0.0)
    return outside + inside


def _footprints(scene: Scene) -> Footprints:
    centre: list[tuple[float, float]] = []
    half: list[tuple[float, float]] = []
    yaw: list[float] = []
    z: list[tuple[float, float]] = []
    kind: list[int] = []
    index: list[int] = []
    for k, wall in enumerate(scene.walls):
        centre.append((0.5 * (wall.x1 + wall.x2), 0.5 * (wall.y1 + wall.y2)))
        half.append((0.5 * math.hypot(wall.x2 - wall.x1, wall.y2 - wall.y1), 0.5 * wall.thickness))
        yaw.append(math.atan2(wall.y2 - wall.y1, wall.x2 - wall.x1))
        z.append((0.0, wall.height))
        kind.append(BodyKind.WALL)
        index.append(k)
    for k, item in enumerate(scene.furniture):
        x0, y0, x1, y1 = item.box
        centre.append((0.5 * (x0 + x1), 0.5 * (y0 + y1)))
        half.append((0.5 * (x1 - x0), 0.5 * (y1 - y0)))
        yaw.append(0.0)
        z.append((0.0, item.height))
        kind.append(BodyKind.FURNITURE)
        index.append(k)
    for k, obj in enumerate(scene.objects):
        centre.append(obj.position)
        half.append((0.5 * obj.size[0], 0.5 * obj.size[1]))
        yaw.append(obj.yaw)
        z.append((obj.z, obj.z + obj.size[2]))
        kind.append(BodyKind.OBJECT)
        index.append(k)
    yaws = np.asarray(yaw, dtype=np.float64)
    zs = np.asarray(z, dtype=np.float64).reshape(-1, 2)
    return Footprints(
        centre=np.asarray(centre, dtype=np.float64).reshape(-1, 2),
        half=np.asarray(half, dtype=np.float64).reshape(-1, 2),
        cos=np.cos(yaws),
        sin=np.sin(yaws),
        z_min=zs[:, 0].copy(),
        z_max=zs[:, 1].copy(),
        kind=np.asarray(kind, dtype=np.int64),
        index=np.asarray(index, dtype=np.int64),
    )
