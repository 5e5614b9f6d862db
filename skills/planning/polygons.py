"""Obstacle polygons of the inflated grid and the graph nodes at their convex vertices (FAR-style).

Per tile of the map, the blocked cells of a window (the tile grown by a margin) are traced with
OpenCV contours (on the mask upsampled 2x, so that the outline follows the cells' squares) and
simplified with Douglas-Peucker (``cv2.approxPolyDP``). A vertex that is convex *for the obstacle*
(a square corner a shortest path can bend around) yields a graph node in the free cell diagonally
across that corner; with zero tolerance these are exactly the corners that 8-connected grid paths
turn at, which makes the graph's paths no longer than grid A*'s. Each node also records the
wedge of its corner twice: the corner's own two sides, and the sides of the outline it belongs to
with one-cell staircase steps looked past (rounded and slanted outlines are made of such steps),
which the graph uses to prune edges. A tile keeps only the vertices that lie inside the tile
itself, so the nodes of a tile depend only on its window: a map change rebuilds exactly the tiles
whose windows it touches, and a rebuilt map gives the same nodes as a local update.

Two masks are traced: the blocked cells alone (nodes for planning through unknown space) and, when
the window holds unknown cells, blocked together with unknown (nodes that let known-space paths
wrap around unexplored regions). Outside the map counts as blocked, so obstacles that touch the
map edge get no false corners there.

Coordinates: cells are ``(row, col)`` (row along +y, col along +x); points are grid coordinates
with cell ``(r, c)`` centred at ``(r + 0.5, c + 0.5)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import numpy.typing as npt

from skills.planning.costmap import CellBox

BoolGrid = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]

# Longest side (cells) of a staircase step whose inner corner is looked past (see _side_neighbour).
_STEP_CELLS = 1.5
# Diagonal offsets tried around the points of degenerate (zero-area) polygons, e.g. thin lines.
_DIAGONALS = ((1, 1), (1, -1), (-1, 1), (-1, -1))


@dataclass(frozen=True)
class Polygon:
    """One simplified contour of a blocked region.

    Attributes:
        points: ``(K, 2)`` float vertices in grid coordinates ``(row, col)``, in contour order; each
            lies a quarter cell inside the corner of its cell's square that the outline turns at.
        cells: ``(K, 2)`` int64 cell ``(row, col)`` of each vertex.
        is_hole: True for the boundary of a free hole inside an obstacle.
        convex: ``(K,)`` bool, the vertex is convex for the obstacle (a path can bend around it).
        degenerate: True when the polygon has no area (fewer than three vertices).
    """

    points: FloatArray
    cells: IntArray
    is_hole: bool
    convex: npt.NDArray[np.bool_]
    degenerate: bool


@dataclass(frozen=True)
class TileNodes:
    """Graph nodes of one tile.

    Attributes:
        cells: ``(K, 2)`` int64 node cells ``(row, col)`` (traversable, not blocked).
        corner_pts: ``(K, 2)`` grid coordinates of the obstacle corner the node wraps: the point of
            its vertex cell's square nearest to the node (a cell corner, or an edge midpoint).
        prev_pts: ``(K, 2)`` grid coordinates of the polygon vertex before the node's vertex.
        next_pts: ``(K, 2)`` grid coordinates of the polygon vertex after it (both are vertex
            points as in :class:`Polygon`): the exact wedge of the corner.
        outline_prev_pts: ``(K, 2)`` the same, looking past one-cell staircase steps (see
            :func:`_side_neighbour`): the wedge of the outline the corner belongs to.
        outline_next_pts: ``(K, 2)`` likewise after the vertex.
        always_tangent: ``(K,)`` bool, the node sits at the tip of a degenerate polygon, so every
            direction passes it tangentially.
        in_unknown: ``(K,)`` bool, the node cell is unknown (usable only when unknown is attempted).
        on_unknown_outline: ``(K,)`` bool, the node comes from the outline of blocked-or-unknown
            space (it only serves known-space paths), not from the obstacles alone.
    """

    cells: IntArray
    corner_pts: FloatArray
    prev_pts: FloatArray
    next_pts: FloatArray
    outline_prev_pts: FloatArray
    outline_next_pts: FloatArray
    always_tangent: npt.NDArray[np.bool_]
    in_unknown: npt.NDArray[np.bool_]
    on_unknown_outline: npt.NDArray[np.bool_]

    def __len__(self) -> int:
        return len(self.cells)


def extract_polygons(mask: BoolGrid | npt.NDArray[np.uint8], tolerance_cells: float) -> list[Polygon]:
    """Simplified contours of the ``True`` regions of ``mask``, with obstacle-convexity per vertex.

    The mask is traced upsampled 2x, so that the contours follow the outline of the cells'
    squares: a diagonal staircase of single cells then shows every step's corner, where the
    contour through cell centres would be one straight (8-connected) line that hides the notches.

    Args:
        mask: ``(H, W)`` bool (or 0/1 uint8), True where blocked.
        tolerance_cells: Douglas-Peucker tolerance, cells (0 keeps every corner of the staircase).

    Returns:
        One polygon per outer boundary and per hole boundary.
    """
    image = np.repeat(np.repeat(mask.astype(np.uint8, copy=False), 2, axis=0), 2, axis=1)
    contours, hierarchy = cv2.findContours(image, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    polygons: list[Polygon] = []
    for i, contour in enumerate(contours):
        simplified = cv2.approxPolyDP(contour, 2.0 * float(tolerance_cells), True)
        half = simplified.reshape(-1, 2)[:, ::-1].astype(np.int64)  # OpenCV points are (x, y)
        is_hole = bool(hierarchy[0][i][3] != -1)
        points: FloatArray = ((half + 0.5) / 2.0).astype(np.float64)
        polygons.append(_classify(points, half // 2, is_hole))
    return polygons


def _classify(points: FloatArray, cells: IntArray, is_hole: bool) -> Polygon:
    k = len(points)
    if k < 3:
        return Polygon(points, cells, is_hole, np.ones(k, dtype=bool), degenerate=True)
    prev = np.concatenate((points[-1:], points[:-1]))
    nxt = np.concatenate((points[1:], points[:1]))
    # Shoelace in (row, col) coordinates; the same handedness as the turn below.
    area2 = float(np.sum(prev[:, 0] * points[:, 1] - prev[:, 1] * points[:, 0]))
    if area2 == 0.0:
        return Polygon(points, cells, is_hole, np.ones(k, dtype=bool), degenerate=True)
    a = points - prev
    b = nxt - points
    turn = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    convex = (turn * area2 > 0) != is_hole
    return Polygon(points, cells, is_hole, convex, degenerate=False)


def tile_nodes(
    blocked: BoolGrid,
    unknown: BoolGrid,
    tile: CellBox,
    margin: int,
    tolerance_cells: float,
    unknown_tolerance_cells: float,
) -> TileNodes:
    """The graph nodes owned by ``tile``: convex polygon vertices inside it, placed in free cells.

    Args:
        blocked: ``(H, W)`` bool, the inflated obstacles of the whole map.
        unknown: ``(H, W)`` bool, unknown and not blocked cells of the whole map.
        tile: the tile's cell box.
        margin: cells the contour window extends beyond the tile on each side.
        tolerance_cells: Douglas-Peucker tolerance of the obstacle outlines, cells.
        unknown_tolerance_cells: Douglas-Peucker tolerance of the blocked-or-unknown outlines, cells.

    Returns:
        The tile's nodes; each depends only on the cells of the window.
    """
    shape = (int(blocked.shape[0]), int(blocked.shape[1]))
    window = tile.grown(margin, shape)
    win_blocked = blocked[window.rows, window.cols]
    win_unknown = unknown[window.rows, window.cols]
    masks = [(win_blocked, False, tolerance_cells)]
    if win_unknown.any():
        masks.append((win_blocked | win_unknown, True, unknown_tolerance_cells))
    placer = _NodePlacer(blocked, unknown, tile)
    for mask, known_only, tol in masks:
        for poly in extract_polygons(_pad_window(mask, window, shape), tol):
            placer.add(poly, (window.r0 - 1, window.c0 - 1), known_only)
    return placer.nodes()


def _pad_window(mask: BoolGrid, window: CellBox, shape: tuple[int, int]) -> npt.NDArray[np.uint8]:
    """The window as uint8, padded by one cell: blocked beyond the map edge, free beyond its inner sides."""
    h, w = mask.shape
    padded = np.zeros((h + 2, w + 2), dtype=np.uint8)
    padded[1:-1, 1:-1] = mask
    if window.r0 == 0:
        padded[0, :] = 1
    if window.r1 == shape[0]:
        padded[-1, :] = 1
    if window.c0 == 0:
        padded[:, 0] = 1
    if window.c1 == shape[1]:
        padded[:, -1] = 1
    return padded


def _side_neighbour(pts: list[tuple[float, float]], convex: npt.NDArray[np.bool_], j: int, step: int) -> int:
    """The vertex that bounds the corner at ``j`` on one side, seen at the scale of the outline.

    Normally the adjacent vertex. When the outline only steps in (reflex vertices) and out again
    to a convex vertex at most :data:`_STEP_CELLS` away - one step of a staircase, as rounded or
    slanted outlines are made of - that convex vertex is taken, so that the wedge follows the
    outline rather than the single step.
    """
    k = len(pts)
    n = (j + step) % k
    m = n
    while not convex[m] and m != j:
        m = (m + step) % k
    if m != n and m != j and math.dist(pts[m], pts[j]) <= _STEP_CELLS:
        return m
    return n


class _NodePlacer:
    """Collects the nodes of one tile: one per convex square corner (four per degenerate point)."""

    def __init__(self, blocked: BoolGrid, unknown: BoolGrid, tile: CellBox) -> None:
        self._blocked = blocked
        self._unknown = unknown
        self._tile = tile
        self._h, self._w = int(blocked.shape[0]), int(blocked.shape[1])
        # (node cell, vertex point): two corners may share a node cell (a gap between two
        # obstacles) and each keeps its own node, since which edges bend there depends on the corner.
        self._seen: set[tuple[int, int, float, float]] = set()
        self._cells: list[tuple[int, int]] = []
        self._corners: list[tuple[float, float]] = []
        self._prevs: list[tuple[float, float]] = []
        self._nexts: list[tuple[float, float]] = []
        self._outline_prevs: list[tuple[float, float]] = []
        self._outline_nexts: list[tuple[float, float]] = []
        self._tips: list[bool] = []
        self._outline: list[bool] = []

    def add(self, poly: Polygon, origin: tuple[int, int], known_only: bool) -> None:
        """Place nodes for the convex vertices of ``poly`` (window cells offset by ``origin``) in the tile."""
        pts = [(r + origin[0], c + origin[1]) for r, c in poly.points.tolist()]
        cells = [(r + origin[0], c + origin[1]) for r, c in poly.cells.tolist()]
        k = len(pts)
        t = self._tile
        for j in np.flatnonzero(poly.convex).tolist():
            cell = cells[j]
            if not (t.r0 <= cell[0] < t.r1 and t.c0 <= cell[1] < t.c1):
                continue
            sides: tuple[tuple[float, float], ...]
            if poly.degenerate:
                sides = (pts[j],) * 4
                offsets: tuple[tuple[int, int], ...] = _DIAGONALS
            else:
                sides = (
                    pts[(j - 1) % k],
                    pts[(j + 1) % k],
                    pts[_side_neighbour(pts, poly.convex, j, -1)],
                    pts[_side_neighbour(pts, poly.convex, j, +1)],
                )
                # The cell diagonally across the square corner the vertex turns at: the vertex lies
                # a quarter cell inside that corner. (If it is blocked the corner is a pinch
                # between two diagonal obstacles, which no path passes.)
                offsets = ((1 if pts[j][0] > cell[0] + 0.5 else -1, 1 if pts[j][1] > cell[1] + 0.5 else -1),)
            for offset in offsets:
                self._place(cell, pts[j], offset, sides, poly.degenerate, known_only)

    def _place(
        self,
        cell: tuple[int, int],
        point: tuple[float, float],
        offset: tuple[int, int],
        sides: tuple[tuple[float, float], ...],
        tip: bool,
        known_only: bool,
    ) -> None:
        dr, dc = offset
        r, c = cell[0] + dr, cell[1] + dc
        if not (0 <= r < self._h and 0 <= c < self._w) or self._blocked[r, c]:
            return
        if known_only and self._unknown[r, c]:
            return
        key = (r, c, point[0], point[1])
        if key in self._seen:
            return
        self._seen.add(key)
        self._cells.append((r, c))
        # The square corner itself: half a cell from the vertex cell's centre towards the node.
        self._corners.append((cell[0] + 0.5 + 0.5 * dr, cell[1] + 0.5 + 0.5 * dc))
        self._prevs.append(sides[0])
        self._nexts.append(sides[1])
        self._outline_prevs.append(sides[2])
        self._outline_nexts.append(sides[3])
        self._tips.append(tip)
        self._outline.append(known_only)

    def nodes(self) -> TileNodes:
        """The collected nodes."""
        if not self._cells:
            empty = np.zeros((0, 2))
            none = np.zeros(0, dtype=bool)
            return TileNodes(
                cells=empty.astype(np.int64),
                corner_pts=empty,
                prev_pts=empty,
                next_pts=empty,
                outline_prev_pts=empty,
                outline_next_pts=empty,
                always_tangent=none,
                in_unknown=none,
                on_unknown_outline=none,
            )
        cells = np.array(self._cells, dtype=np.int64)
        return TileNodes(
            cells=cells,
            corner_pts=np.array(self._corners, dtype=np.float64),
            prev_pts=np.array(self._prevs, dtype=np.float64),
            next_pts=np.array(self._nexts, dtype=np.float64),
            outline_prev_pts=np.array(self._outline_prevs, dtype=np.float64),
            outline_next_pts=np.array(self._outline_nexts, dtype=np.float64),
            always_tangent=np.array(self._tips, dtype=bool),
            in_unknown=self._unknown[cells[:, 0], cells[:, 1]].copy(),
            on_unknown_outline=np.array(self._outline, dtype=bool),
        )
