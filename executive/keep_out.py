"""Keep-out zones: map-frame polygons the robot must not enter, enforced in the path planner.

A mission file's ``keep_out`` zones are handed to :class:`KeepOutPlanner`, a wrapper around the
mission's path planner. It plans on an *overlay*: a copy of the occupancy grid in which every cell
a zone touches is OCCUPIED, so the planner's own inflation keeps paths a robot radius away from
every zone and its visibility graph routes around them. The real grid (what the robot has seen,
what frontiers and the scene graph are built from) is left untouched, so the map stays honest.
On top of the overlay every returned path is checked exactly against the polygons: a goal inside
a zone is ``GOAL_OCCUPIED``, a path that would cross one is ``NO_PATH``; the leaves then handle
those codes as usual (the goal is blacklisted, another is chosen).

Frames and units: polygons are ``(x, y)`` vertices in the map frame, metres; grid cells are
``(row, col)`` with row along +y and col along +x.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np
import numpy.typing as npt

from memory.occupancy import OCCUPIED, GridUpdate, OccupancyGrid
from skills.planning import PlanErrorCode, PlanResult
from trees.context import PathPlanner

log = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

# Sub-cell precision of the polygon raster (cv2 fixed-point bits): 1/16 cell.
_RASTER_SHIFT = 4


@dataclass(frozen=True)
class KeepOutZone:
    """A simple polygon the robot must not enter.

    Attributes:
        name: shown in errors, events and plan failures.
        polygon: ``(x, y)`` vertices in the map frame, metres, in order (either winding), at least 3;
            the closing edge back to the first vertex is implied.
    """

    name: str
    polygon: tuple[tuple[float, float], ...]

    def __post_init__(self) -> None:
        if len(self.polygon) < 3:
            raise ValueError(
                f"keep-out zone {self.name!r} needs at least 3 vertices, got {len(self.polygon)}"
            )

    @classmethod
    def box(cls, name: str, xmin: float, ymin: float, xmax: float, ymax: float) -> KeepOutZone:
        """The axis-aligned box ``[xmin, xmax] x [ymin, ymax]`` (metres, map frame)."""
        return cls(name, ((xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)))

    @property
    def vertices(self) -> FloatArray:
        """``(N, 2)`` float64 vertices, metres."""
        return np.asarray(self.polygon, dtype=np.float64).reshape(-1, 2)

    def contains(self, xy: npt.ArrayLike) -> BoolArray:
        """Whether each point of ``(..., 2)`` ``(x, y)`` metres lies inside (boundary counts as inside)."""
        pts = np.asarray(xy, dtype=np.float64)
        flat = pts.reshape(-1, 2)
        inside = _even_odd(flat, self.vertices) | _on_boundary(flat, self.vertices)
        return inside.reshape(pts.shape[:-1])

    def crossed_by(self, a: npt.ArrayLike, b: npt.ArrayLike) -> BoolArray:
        """Whether each segment ``a[i] -> b[i]`` (``(M, 2)`` metres) touches the zone."""
        p = np.asarray(a, dtype=np.float64).reshape(-1, 2)
        q = np.asarray(b, dtype=np.float64).reshape(-1, 2)
        v = self.vertices
        hits = self.contains(p) | self.contains(q)
        edges_a, edges_b = v, np.roll(v, -1, axis=0)
        for e0, e1 in zip(edges_a, edges_b, strict=True):
            hits |= _segments_intersect(p, q, e0, e1)
        return hits


def zones_mask(grid: OccupancyGrid, zones: Sequence[KeepOutZone]) -> BoolArray:
    """``(H, W)`` True for every cell a zone covers or whose square its boundary passes through."""
    h, w = grid.shape
    mask = np.zeros((h, w), dtype=np.uint8)
    scale = float(1 << _RASTER_SHIFT)
    for zone in zones:
        v = zone.vertices
        # cv2 pixel (u, v) = (col, row), centred on integer coordinates.
        cols = (v[:, 0] - grid.origin[0]) / grid.resolution - 0.5
        rows = (v[:, 1] - grid.origin[1]) / grid.resolution - 0.5
        pts = np.round(np.stack([cols, rows], axis=1) * scale).astype(np.int32).reshape(-1, 1, 2)
        cv2.fillPoly(mask, [pts], 1, lineType=cv2.LINE_8, shift=_RASTER_SHIFT)
        # The outline too: a zone thinner than a cell still blocks the cells it crosses.
        cv2.polylines(mask, [pts], True, 1, thickness=1, lineType=cv2.LINE_8, shift=_RASTER_SHIFT)
    return mask.astype(bool)


class KeepOutPlanner:
    """A :class:`~trees.context.PathPlanner` that never plans into a keep-out zone (module docstring).

    Args:
        inner: the planner that does the work (a ``VisibilityGraphPlanner``); it only ever sees
            the overlay grid.
        zones: the keep-out zones (map frame, metres).
    """

    def __init__(self, inner: PathPlanner, zones: Sequence[KeepOutZone]) -> None:
        self.inner = inner
        self.zones = tuple(zones)
        self._overlay: OccupancyGrid | None = None
        self._mask: BoolArray | None = None

    @property
    def overlay(self) -> OccupancyGrid:
        """The grid the inner planner plans on (raises before the first :meth:`update`)."""
        if self._overlay is None:
            raise RuntimeError("KeepOutPlanner.update() has not been called")
        return self._overlay

    def update(self, grid: OccupancyGrid, update: GridUpdate | None) -> None:
        """Copy the changed part of ``grid`` into the overlay, re-mark the zones, update the planner."""
        overlay = self._overlay
        if update is None or overlay is None or not _same_geometry(overlay, grid):
            overlay = grid.copy()
            self._mask = zones_mask(grid, self.zones)
            overlay.state[self._mask] = OCCUPIED
            self._overlay = overlay
            self.inner.update(overlay, None)
            return
        assert self._mask is not None
        rows, cols = update.rows, update.cols
        window = grid.state[rows, cols].copy()
        window[self._mask[rows, cols]] = OCCUPIED
        overlay.state[rows, cols] = window
        self.inner.update(overlay, update)

    def plan(self, start_xy: Any, goal_xy: Any, attempt_unknown: bool | None = None) -> Any:
        """The inner planner's path, refused (typed error) when it would enter a zone."""
        goal = np.asarray(goal_xy, dtype=np.float64).reshape(2)
        start = np.asarray(start_xy, dtype=np.float64).reshape(2)
        for zone in self.zones:
            if bool(zone.contains(goal)):
                return PlanResult.failure(
                    PlanErrorCode.GOAL_OCCUPIED,
                    f"goal ({goal[0]:.2f}, {goal[1]:.2f}) is in keep-out zone {zone.name!r}",
                )
        result = self.inner.plan(start_xy, goal_xy, attempt_unknown)
        if not result.ok or len(result.path) < 2:
            return result
        path = np.asarray(result.path, dtype=np.float64)
        for zone in self.zones:
            if bool(zone.contains(start)):
                # The robot is already inside (pushed in, or it started there): let it drive out.
                log.warning("robot at (%.2f, %.2f) is inside keep-out zone %r", start[0], start[1], zone.name)
                continue
            if bool(zone.crossed_by(path[:-1], path[1:]).any()):
                return PlanResult.failure(
                    PlanErrorCode.NO_PATH, f"the path would cross keep-out zone {zone.name!r}"
                )
        return result

    def __getattr__(self, name: str) -> Any:
        # Everything else (path_blocked, costmap, graph...) is the inner planner's, over the overlay.
        if name == "inner":
            raise AttributeError(name)
        return getattr(self.inner, name)


def _same_geometry(a: OccupancyGrid, b: OccupancyGrid) -> bool:
    return a.shape == b.shape and a.resolution == b.resolution and a.origin == b.origin


def _even_odd(pts: FloatArray, poly: FloatArray) -> BoolArray:
    """Ray-casting point-in-polygon test (interior only; boundary points may go either way)."""
    x, y = pts[:, 0:1], pts[:, 1:2]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    straddles = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    crossings = straddles & (x < x_cross)
    return (np.count_nonzero(crossings, axis=1) % 2 == 1).astype(bool)


def _on_boundary(pts: FloatArray, poly: FloatArray, eps: float = 1e-9) -> BoolArray:
    a, b = poly, np.roll(poly, -1, axis=0)
    d = b - a  # (E, 2)
    rel = pts[:, None, :] - a[None, :, :]  # (N, E, 2)
    length2 = np.maximum((d * d).sum(axis=1), eps)
    t = np.clip((rel * d[None]).sum(axis=2) / length2, 0.0, 1.0)
    closest = a[None] + t[..., None] * d[None]
    dist = np.linalg.norm(pts[:, None, :] - closest, axis=2)
    return (dist <= 1e-7).any(axis=1).astype(bool)


def _segments_intersect(p: FloatArray, q: FloatArray, a: FloatArray, b: FloatArray) -> BoolArray:
    """Whether segments ``p[i]q[i]`` touch segment ``ab`` (collinear overlaps included)."""

    def orient(u: FloatArray, v: FloatArray, w: FloatArray) -> FloatArray:
        return np.asarray(
            (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1])
            - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])
        )

    def within(u: FloatArray, v: FloatArray, w: FloatArray) -> BoolArray:
        # w lies in the bounding box of uv (used when the three are collinear).
        return np.asarray(
            (np.minimum(u[..., 0], v[..., 0]) - 1e-12 <= w[..., 0])
            & (w[..., 0] <= np.maximum(u[..., 0], v[..., 0]) + 1e-12)
            & (np.minimum(u[..., 1], v[..., 1]) - 1e-12 <= w[..., 1])
            & (w[..., 1] <= np.maximum(u[..., 1], v[..., 1]) + 1e-12)
        )

    a2 = np.broadcast_to(a, p.shape)
    b2 = np.broadcast_to(b, p.shape)
    o1, o2 = orient(p, q, a2), orient(p, q, b2)
    o3, o4 = orient(a2, b2, p), orient(a2, b2, q)
    eps = 1e-12
    proper = (o1 * o2 < -eps) & (o3 * o4 < -eps)
    touch = (
        ((np.abs(o1) <= eps) & within(p, q, a2))
        | ((np.abs(o2) <= eps) & within(p, q, b2))
        | ((np.abs(o3) <= eps) & within(a2, b2, p))
        | ((np.abs(o4) <= eps) & within(a2, b2, q))
    )
    return np.asarray(proper | touch, dtype=bool)
