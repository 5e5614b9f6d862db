"""Ground-truth scene geometry: distances, obstacle rasterisation and the robot-reachable floor.

This is the simulator's truth, used for collision checks, SPL shortest paths and coverage; the
agent never sees it. All coordinates are metres in the map frame. Grids follow
``memory.occupancy``: cell ``(row, col)`` covers ``[x0 + col*res, x0 + (col+1)*res) x
[y0 + row*res, y0 + (row+1)*res)`` with ``(x0, y0)`` the grid origin, so ``row`` runs along +y
and ``col`` along +x.

Rasterisation is conservative: a cell is an obstacle when any obstacle footprint overlaps the
cell's square with positive area (touching an edge does not count). Footprints are rectangles:
a wall is the rectangle of its segment widened by ``thickness`` (no end caps, so door gaps keep
the width the file gives), furniture is its box, an object is its ``size`` footprint rotated by
``yaw`` about ``position``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
from scipy import ndimage

if TYPE_CHECKING:
    from sim.scenes import Box, Scene

BoolGrid = npt.NDArray[np.bool_]

# Slack, in cells, for coordinates that land exactly on a cell edge up to float rounding.
_EDGE_EPS = 1e-9


class GeometryError(ValueError):
    """A geometry query that has no answer (bad resolution, a start that is not free...)."""


def point_segment_distance(px: float, py: float, x1: float, y1: float, x2: float, y2: float) -> float:
    """Euclidean distance from point ``(px, py)`` to the segment ``(x1, y1)-(x2, y2)``, metres."""
    dx, dy = x2 - x1, y2 - y1
    length_sq = dx * dx + dy * dy
    t = 0.0 if length_sq == 0.0 else min(1.0, max(0.0, ((px - x1) * dx + (py - y1) * dy) / length_sq))
    return math.hypot(px - (x1 + t * dx), py - (y1 + t * dy))


def point_box_distance(px: float, py: float, box: Box) -> float:
    """Distance from ``(px, py)`` to the axis-aligned ``box`` ``(xmin, ymin, xmax, ymax)``; 0 inside."""
    xmin, ymin, xmax, ymax = box
    return math.hypot(max(xmin - px, 0.0, px - xmax), max(ymin - py, 0.0, py - ymax))


def segment_intersects_box(x1: float, y1: float, x2: float, y2: float, box: Box) -> bool:
    """Whether the segment ``(x1, y1)-(x2, y2)`` touches the closed axis-aligned ``box``.

    Liang-Barsky clipping of the segment's parameter range against the four slabs.
    """
    xmin, ymin, xmax, ymax = box
    t0, t1 = 0.0, 1.0
    dx, dy = x2 - x1, y2 - y1
    for p, q in ((-dx, x1 - xmin), (dx, xmax - x1), (-dy, y1 - ymin), (dy, ymax - y1)):
        if p == 0.0:
            if q < 0.0:
                return False
            continue
        t = q / p
        if p < 0.0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return False
    return True


def segment_box_distance(x1: float, y1: float, x2: float, y2: float, box: Box) -> float:
    """Distance between the segment ``(x1, y1)-(x2, y2)`` and the axis-aligned ``box``; 0 if they touch.

    Two disjoint convex shapes are closest at a vertex of one of them, so the answer is the
    smallest of the endpoint-to-box and corner-to-segment distances.
    """
    if segment_intersects_box(x1, y1, x2, y2, box):
        return 0.0
    xmin, ymin, xmax, ymax = box
    corners = ((xmin, ymin), (xmin, ymax), (xmax, ymin), (xmax, ymax))
    return min(
        point_box_distance(x1, y1, box),
        point_box_distance(x2, y2, box),
        *(point_segment_distance(cx, cy, x1, y1, x2, y2) for cx, cy in corners),
    )


def rotated_extent(sx: float, sy: float, yaw: float) -> tuple[float, float]:
    """Half-widths along map x and y of a ``sx`` by ``sy`` rectangle rotated by ``yaw`` radians."""
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    return (0.5 * (sx * c + sy * s), 0.5 * (sx * s + sy * c))


def distance_to_footprint(
    x: float | npt.NDArray[np.float64],
    y: float | npt.NDArray[np.float64],
    centre: tuple[float, float],
    size_xy: tuple[float, float],
    yaw: float,
) -> npt.NDArray[np.float64]:
    """Distance, metres, from map-frame points ``(x, y)`` to a ``size_xy`` rectangle (metres)
    centred at ``centre`` and rotated by ``yaw`` radians (CCW from +x); 0 inside it.

    ``x`` and ``y`` may be arrays of the same shape (the result has that shape) or floats.
    """
    dx = np.asarray(x, dtype=np.float64) - centre[0]
    dy = np.asarray(y, dtype=np.float64) - centre[1]
    c, s = math.cos(yaw), math.sin(yaw)
    along = np.abs(c * dx + s * dy) - 0.5 * size_xy[0]  # in the rectangle's own frame
    across = np.abs(-s * dx + c * dy) - 0.5 * size_xy[1]
    return np.asarray(np.hypot(np.maximum(along, 0.0), np.maximum(across, 0.0)), dtype=np.float64)


def grid_shape(bounds: Box, resolution: float) -> tuple[int, int]:
    """``(rows, cols)`` of the smallest grid at ``resolution`` metres that covers ``bounds``."""
    _check_resolution(resolution)
    xmin, ymin, xmax, ymax = bounds
    rows = math.ceil((ymax - ymin) / resolution - _EDGE_EPS)
    cols = math.ceil((xmax - xmin) / resolution - _EDGE_EPS)
    return (max(rows, 1), max(cols, 1))


def rasterize_obstacles(
    scene: Scene,
    resolution: float,
    origin: tuple[float, float] | None = None,
    shape: tuple[int, int] | None = None,
    *,
    include_objects: bool = True,
) -> tuple[BoolGrid, tuple[float, float]]:
    """Mark every cell that a wall, a furniture box or (optionally) an object footprint overlaps.

    Args:
        scene: the scene (walls include an indoor scene's outer walls).
        resolution: cell size, metres.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres;
            defaults to the lower-left corner of ``scene.bounds``.
        shape: ``(rows, cols)``; defaults to the grid that covers ``scene.bounds`` from ``origin``.
        include_objects: also mark the footprints of searchable objects (they stand on the
            floor or on furniture and block motion either way).

    Returns:
        ``(mask, origin)``: a bool ``(rows, cols)`` array, True where an obstacle is, and the
        origin used. Parts of obstacles outside the grid are dropped.
    """
    _check_resolution(resolution)
    xmin, ymin, xmax, ymax = scene.bounds
    if origin is None:
        origin = (xmin, ymin)
    origin = (float(origin[0]), float(origin[1]))
    if shape is None:
        shape = grid_shape((origin[0], origin[1], xmax, ymax), resolution)
    mask = np.zeros(shape, dtype=np.bool_)
    for wall in scene.walls:
        centre = (0.5 * (wall.x1 + wall.x2), 0.5 * (wall.y1 + wall.y2))
        length = math.hypot(wall.x2 - wall.x1, wall.y2 - wall.y1)
        angle = math.atan2(wall.y2 - wall.y1, wall.x2 - wall.x1)
        _mark_rectangle(mask, origin, resolution, centre, (0.5 * length, 0.5 * wall.thickness), angle)
    for item in scene.furniture:
        bx0, by0, bx1, by1 = item.box
        centre = (0.5 * (bx0 + bx1), 0.5 * (by0 + by1))
        _mark_rectangle(mask, origin, resolution, centre, (0.5 * (bx1 - bx0), 0.5 * (by1 - by0)), 0.0)
    if include_objects:
        for obj in scene.objects:
            half = (0.5 * obj.size[0], 0.5 * obj.size[1])
            _mark_rectangle(mask, origin, resolution, obj.position, half, obj.yaw)
    return mask, origin


def reachable_free(
    scene: Scene,
    resolution: float,
    robot_radius: float,
    *,
    origin: tuple[float, float] | None = None,
    shape: tuple[int, int] | None = None,
) -> BoolGrid:
    """The free cells a disc robot of ``robot_radius`` metres can reach from ``scene.start``.

    Obstacles (walls, furniture, objects) are rasterised, every cell whose centre lies within
    ``robot_radius`` of an obstacle cell's centre is blocked, and the rest is flood-filled from the
    start cell with 4-connectivity (a robot never squeezes through a diagonal corner).

    Args:
        scene: the scene.
        resolution: cell size, metres.
        robot_radius: clearance the robot's centre keeps from obstacles, metres (>= 0).
        origin: as in :func:`rasterize_obstacles` (defaults to the lower-left of the bounds).
        shape: as in :func:`rasterize_obstacles`.

    Returns:
        A bool ``(rows, cols)`` mask, True for cells the robot's centre can reach.

    Raises:
        GeometryError: if ``robot_radius`` is negative, or the start cell is outside the grid
            or not free after inflation.
    """
    if robot_radius < 0:
        raise GeometryError(f"robot_radius must be >= 0 m, got {robot_radius}")
    obstacles, origin = rasterize_obstacles(scene, resolution, origin, shape)
    free = ~inflate(obstacles, resolution, robot_radius)
    start_rc = cell_of(scene.start[0], scene.start[1], origin, resolution)
    rows, cols = free.shape
    if not (0 <= start_rc[0] < rows and 0 <= start_rc[1] < cols):
        raise GeometryError(f"start {scene.start[:2]} is outside the grid")
    if not free[start_rc]:
        raise GeometryError(
            f"start {scene.start[:2]} is within {robot_radius} m of an obstacle at {resolution} m cells"
        )
    labels, _ = ndimage.label(free)
    result: BoolGrid = labels == labels[start_rc]
    return result


def inflate(obstacles: BoolGrid, resolution: float, radius: float) -> BoolGrid:
    """Cells whose centre is within ``radius`` metres of an obstacle cell's centre (obstacles included)."""
    if not obstacles.any():
        return obstacles.copy()
    distance_cells = ndimage.distance_transform_edt(~obstacles)
    # Compare in cells with slack: 3 cells * 0.1 m is 0.30000000000000004 in floating point.
    inflated: BoolGrid = distance_cells <= radius / resolution + _EDGE_EPS
    return inflated


def distance_to_mask(mask: BoolGrid, resolution: float) -> npt.NDArray[np.float64]:
    """For every cell, the distance in metres from its centre to the nearest True cell's centre.

    Raises:
        GeometryError: if ``mask`` has no True cell.
    """
    if not mask.any():
        raise GeometryError("the mask has no True cell to measure a distance to")
    distance: npt.NDArray[np.float64] = ndimage.distance_transform_edt(~mask) * resolution
    return distance


def object_view_distances(scene: Scene, resolution: float, robot_radius: float) -> dict[str, float]:
    """For each object id, how far (metres) its centre is from the nearest robot-reachable cell centre.

    Objects whose centre lies outside the bounds-covering grid get ``inf``.
    """
    reachable = reachable_free(scene, resolution, robot_radius)
    distance = distance_to_mask(reachable, resolution)
    origin = (scene.bounds[0], scene.bounds[1])
    result: dict[str, float] = {}
    for obj in scene.objects:
        r, c = cell_of(obj.position[0], obj.position[1], origin, resolution)
        inside = 0 <= r < distance.shape[0] and 0 <= c < distance.shape[1]
        result[obj.id] = float(distance[r, c]) if inside else math.inf
    return result


def cell_of(x: float, y: float, origin: tuple[float, float], resolution: float) -> tuple[int, int]:
    """The ``(row, col)`` of the cell containing map-frame point ``(x, y)`` (may be off the grid)."""
    return (
        math.floor((y - origin[1]) / resolution),
        math.floor((x - origin[0]) / resolution),
    )


def _check_resolution(resolution: float) -> None:
    if not (math.isfinite(resolution) and resolution > 0):
        raise GeometryError(f"resolution must be a finite number > 0 m, got {resolution}")


def _mark_rectangle(
    mask: BoolGrid,
    origin: tuple[float, float],
    resolution: float,
    centre: tuple[float, float],
    half: tuple[float, float],
    angle: float,
) -> None:
    """Set the cells whose squares overlap the rectangle (separating-axis test, vectorised).

    The rectangle has half-widths ``half`` along its own axes, rotated by ``angle`` radians.
    """
    ex, ey = rotated_extent(2.0 * half[0], 2.0 * half[1], angle)
    x0, y0 = origin
    # The map x/y axes are two of the four separating axes: they give the candidate window.
    c_lo = math.floor((centre[0] - ex - x0) / resolution + _EDGE_EPS)
    c_hi = math.ceil((centre[0] + ex - x0) / resolution - _EDGE_EPS)
    r_lo = math.floor((centre[1] - ey - y0) / resolution + _EDGE_EPS)
    r_hi = math.ceil((centre[1] + ey - y0) / resolution - _EDGE_EPS)
    rows, cols = mask.shape
    c_lo, c_hi = max(c_lo, 0), min(c_hi, cols)
    r_lo, r_hi = max(r_lo, 0), min(r_hi, rows)
    if c_lo >= c_hi or r_lo >= r_hi:
        return
    window = mask[r_lo:r_hi, c_lo:c_hi]
    if abs(math.sin(angle) * math.cos(angle)) < 1e-12:
        window[...] = True  # axis-aligned: the window is exactly the overlapping cells
        return
    xs = x0 + (np.arange(c_lo, c_hi) + 0.5) * resolution - centre[0]
    ys = y0 + (np.arange(r_lo, r_hi) + 0.5) * resolution - centre[1]
    dx, dy = np.meshgrid(xs, ys)
    ux, uy = math.cos(angle), math.sin(angle)
    # A cell square's half-width projected onto a unit axis (a, b) is res/2 * (|a| + |b|).
    cell_half = 0.5 * resolution * (abs(ux) + abs(uy))
    slack = _EDGE_EPS * resolution
    along = np.abs(dx * ux + dy * uy) < half[0] + cell_half - slack
    across = np.abs(-dx * uy + dy * ux) < half[1] + cell_half - slack
    window |= along & across
