"""Where to stand to report an object: a free, clear-sighted spot close to it.

Pure geometry over the robot's own occupancy grid (map frame, metres; cells ``(row, col)`` with
row along +y).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy import ndimage

from memory.occupancy import FREE, OCCUPIED, UNKNOWN

# A sighting this close to the object is its own position (a known object never seen), metres.
_MIN_SIGHTING_DISTANCE_M = 0.2
# Added to the rank of spots beyond the preferred distance (more than any distance on a map), metres.
_FAR_TIER_M = 1.0e6
EYE_MARGIN_M = 0.1
"""How far above the cameras an object's centre must be to count as above them, metres."""


@dataclass(frozen=True)
class Sighting:
    """What the cameras told about an object, for looking over its support.

    Attributes:
        seen_from_xy: where the robot stood when a camera saw it (its best view), map frame,
            metres; the object's own position when it was never seen (a known object).
        object_z_m: height of its centre above the floor, metres.
    """

    seen_from_xy: tuple[float, float]
    object_z_m: float


@dataclass(frozen=True)
class ApproachParams:
    """Parameters of the approach point.

    Attributes:
        min_distance_m: stand at least this far from the object's centre, metres.
        max_distance_m: and at most this far (keep it under the success radius), metres.
        clearance_m: known-free margin around the standing spot (the robot's radius), metres.
        object_radius_m: occupied cells this close to the object's centre are the object itself and
            do not block the line of sight, metres.
        sight_margin_m: the line of sight must pass at least this far from any other occupied
            cell, metres: a line that grazes a door jamb on the robot's map may cross it in the
            world (map cells are coarse and walls are thin).
        support_radius_m: what the object stands on (a table, a bench, a shelf: the non-free cells
            connected to the object's own cell, :func:`support_cells`) does not hide it within this
            radius of its centre, metres, when no spot sees it past the footprint alone. The
            cameras look over a table top that the LiDAR band marks occupied; a cup 0.5 m in from
            the table's edge is in sight from beside the table. 0 turns this off.
        seen_side_deg: the support is looked over only from less than this angle, at the object,
            away from the direction a camera saw it from (:func:`on_seen_side`), degrees: on a 2D
            map a wall with a shelf behind it looks like a table's edge, and the shelf is seen
            from its own room, the far side of the wall.
        support_min_height_m: and only for an object whose centre is higher than this above the
            floor, metres: an object on the floor stands on nothing (the unknown cells behind it
            reach the wall it stands by).
        preferred_distance_m: spots at most this far are tried first, metres: the object's
            position is an estimate (a long object's centroid is drawn towards the face the
            cameras saw, 0.3 m off for a 1.5 m pallet jack), and the robot stops up to the path
            follower's goal tolerance short of the spot; standing closer keeps the report inside
            the success radius. Not for an object whose centre is more than ``eye_margin_m``
            above ``eye_height_m`` (the cameras' height, metres; None: unknown): on a vanity
            above the cameras, it is hidden by the vanity's edge from close by (a first aid kit
            seen at 2.6 m, not at 0.9 m).
        view_band_m: ``(near, far)`` metres, or None: for an object above the cameras, look at it
            from this band instead of ``min_distance_m``..``max_distance_m`` (to *view* it, not
            to report it: the report stands within reach and need not see it, ConfirmTarget). From
            closer, the edge of its support hides it; farther, it shrinks. With the spot cameras
            (112 x 84 px, 0.6 m high) a first aid kit on a 1.0 m cabinet shows 0 px at 0.8 m, 19
            at 1.0 m and 30-33 at 1.2-1.6 m, a welding helmet on a 1.0 m welder 0 px at 1.2 m and
            42-55 at 1.4-2.0 m; a caption needs 30 (``sim.detector``).
    """

    min_distance_m: float = 0.5
    max_distance_m: float = 1.1
    clearance_m: float = 0.3
    object_radius_m: float = 0.35
    sight_margin_m: float = 0.1
    support_radius_m: float = 0.7
    seen_side_deg: float = 135.0
    support_min_height_m: float = 0.45
    preferred_distance_m: float = 0.9
    eye_height_m: float | None = None
    eye_margin_m: float = EYE_MARGIN_M
    view_band_m: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if not 0.0 <= self.min_distance_m < self.max_distance_m:
            raise ValueError("need 0 <= min_distance_m < max_distance_m (metres)")
        if self.view_band_m is not None and not 0.0 <= self.view_band_m[0] < self.view_band_m[1]:
            raise ValueError(f"need 0 <= near < far in view_band_m (metres), got {self.view_band_m}")
        if self.clearance_m < 0.0 or self.sight_margin_m < 0.0 or self.support_radius_m < 0.0:
            raise ValueError(
                "clearance_m, sight_margin_m and support_radius_m must be >= 0 m, "
                f"got {self.clearance_m}, {self.sight_margin_m}, {self.support_radius_m}"
            )


def line_of_sight(
    state: npt.NDArray[np.int8],
    a_rc: npt.ArrayLike,
    b_rc: npt.ArrayLike,
    ignore_near_b_cells: float = 0.0,
    margin_cells: int = 0,
) -> bool:
    """True when no OCCUPIED cell lies on the segment between two cells (or within ``margin_cells``
    of it, Chebyshev distance).

    The end cells are excluded, and so are cells within ``ignore_near_b_cells`` of ``b`` (the
    target object's own footprint).
    """
    a = np.asarray(a_rc, dtype=np.float64)
    b = np.asarray(b_rc, dtype=np.float64)
    steps = int(np.ceil(np.abs(b - a).max() * 2.0)) + 1
    if steps <= 2:
        return True
    ts = np.linspace(0.0, 1.0, steps)[1:-1]
    cells = np.rint(a[None, :] + ts[:, None] * (b - a)[None, :]).astype(np.int64)
    h, w = state.shape
    m = max(int(margin_cells), 0)
    span = np.arange(-m, m + 1, dtype=np.int64)
    offsets = np.array([(dr, dc) for dr in span for dc in span], dtype=np.int64)
    cells = np.unique((cells[:, None, :] + offsets[None, :, :]).reshape(-1, 2), axis=0)
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < h) & (cells[:, 1] >= 0) & (cells[:, 1] < w)
    cells = cells[inside]
    far = np.hypot(*(cells - b[None, :]).T) > max(ignore_near_b_cells, 0.5)
    start = np.abs(cells - a[None, :]).max(axis=1) >= 1
    cells = cells[far & start]
    return not bool((state[cells[:, 0], cells[:, 1]] == OCCUPIED).any())


def above_the_eyes(object_z_m: float, eye_height_m: float | None, margin_m: float = EYE_MARGIN_M) -> bool:
    """Whether an object's centre (``object_z_m`` above the floor) is more than ``margin_m`` above
    the cameras (``eye_height_m``; None: unknown, never above), metres.

    A small object's centre lies a few centimetres above what it stands on, so such a centre marks
    a support whose top is above the cameras, whose edge hides the object from close by.
    """
    return eye_height_m is not None and object_z_m > eye_height_m + margin_m


VIEW_BAND_SLOPE = (2.1, 2.6)
"""A view band's ``(near, far)`` ends per metre of the object centre's rise above the cameras
(:func:`view_band_for`), read from ``python -m sim.view_calibration`` (synthetic supports, spot
cameras): with the centre 0.6-0.7 m above the cameras 61 % of the objects a caption can be had of
show 30 px at 1.2 m and 98 % at 1.4 m; 0.7-0.9 m above, 10 % at 1.2 m and 97 % at 1.6 m."""


def view_band_for(
    object_z_m: float,
    eye_height_m: float,
    floor_m: tuple[float, float],
    slope: tuple[float, float] = VIEW_BAND_SLOPE,
) -> tuple[float, float]:
    """The ``(near, far)`` distances (metres) to view an object from whose centre is
    ``object_z_m`` above the floor with the cameras ``eye_height_m`` up: ``slope`` times the rise,
    never nearer than ``floor_m``. The higher its support's edge above the cameras, the farther
    out it stops hiding the object."""
    rise = max(0.0, object_z_m - eye_height_m)
    return (max(floor_m[0], slope[0] * rise), max(floor_m[1], slope[1] * rise))


def _above_the_eyes(sighting: Sighting | None, p: ApproachParams) -> bool:
    return sighting is not None and above_the_eyes(sighting.object_z_m, p.eye_height_m, p.eye_margin_m)


def approach_point(
    state: npt.NDArray[np.int8],
    resolution: float,
    origin: tuple[float, float],
    object_xy: tuple[float, float],
    robot_xy: tuple[float, float],
    params: ApproachParams | None = None,
    sighting: Sighting | None = None,
) -> tuple[float, float] | None:
    """The free cell, between ``min_distance_m`` and ``max_distance_m`` from the object, with a
    known-free ``clearance_m`` around it and line of sight to the object, nearest the robot (for a
    raised object with a ``sighting``: nearest where it was seen from); cells within
    ``preferred_distance_m`` of the object are tried before the farther ones, unless the object
    is above the cameras (``eye_height_m``); such an object is looked at from ``view_band_m``
    when that is set.

    A spot that sees the object past its footprint alone is preferred; only when there is none is
    the object's support (:func:`support_cells`, within ``support_radius_m``) looked over, from
    where :func:`may_look_over_support` allows it (never without a ``sighting``).

    Returns:
        The spot (cell centre, metres, map frame), or ``None`` when the map offers none yet.
    """
    p = params or ApproachParams()
    raised = _above_the_eyes(sighting, p)
    band = p.view_band_m if raised else None
    near_m, far_m = band if band is not None else (p.min_distance_m, p.max_distance_m)
    h, w = state.shape
    oc = (object_xy[0] - origin[0]) / resolution
    orow = (object_xy[1] - origin[1]) / resolution
    r_cells = int(np.ceil(far_m / resolution)) + 1
    c0, c1 = max(0, int(oc) - r_cells), min(w, int(oc) + r_cells + 1)
    r0, r1 = max(0, int(orow) - r_cells), min(h, int(orow) + r_cells + 1)
    if c0 >= c1 or r0 >= r1:
        return None
    rows, cols = np.mgrid[r0:r1, c0:c1]
    xs = origin[0] + (cols + 0.5) * resolution
    ys = origin[1] + (rows + 0.5) * resolution
    dist = np.hypot(xs - object_xy[0], ys - object_xy[1])
    ok = (dist >= near_m) & (dist <= far_m) & (state[rows, cols] == FREE)
    ok &= _clear(state, rows, cols, int(np.ceil(p.clearance_m / resolution)))
    if not ok.any():
        return None
    # A raised object is seen over what it stands on only from some sides and distances, which the
    # 2D map cannot tell: the spots nearest where the cameras did see it come first, then the robot.
    anchor = robot_xy
    if sighting is not None and sighting.object_z_m > p.support_min_height_m:
        seen_x, seen_y = sighting.seen_from_xy
        if math.hypot(seen_x - object_xy[0], seen_y - object_xy[1]) >= _MIN_SIGHTING_DISTANCE_M:
            anchor = sighting.seen_from_xy
    to_anchor = np.hypot(xs - anchor[0], ys - anchor[1])
    # Spots within the preferred distance come first, each tier nearest the anchor first; not for
    # an object above the cameras (on a vanity: from close by, the vanity's edge hides it).
    rank = to_anchor
    if not raised:
        rank = rank + np.where(dist > p.preferred_distance_m, _FAR_TIER_M, 0.0)
    target_rc = (int(np.clip(np.floor(orow), 0, h - 1)), int(np.clip(np.floor(oc), 0, w - 1)))
    ranked = np.argsort(np.where(ok, rank, np.inf), axis=None, kind="stable")[: int(ok.sum())]
    order = [np.unravel_index(flat, ok.shape) for flat in ranked]
    margin = int(np.ceil(p.sight_margin_m / resolution - 1e-9))
    footprint = p.object_radius_m / resolution
    for i, j in order:
        if line_of_sight(state, (rows[i, j], cols[i, j]), target_rc, footprint, margin):
            return (float(xs[i, j]), float(ys[i, j]))
    if p.support_radius_m <= 0.0 or sighting is None:
        return None
    seen_over = without_support(state, target_rc, p.support_radius_m / resolution)
    for i, j in order:
        spot = (float(xs[i, j]), float(ys[i, j]))
        if may_look_over_support(
            seen_over, resolution, origin, spot, object_xy, sighting, p
        ) and line_of_sight(seen_over, (rows[i, j], cols[i, j]), target_rc, footprint, margin):
            return spot
    return None


def may_look_over_support(
    seen_over: npt.NDArray[np.int8],
    resolution: float,
    origin: tuple[float, float],
    xy: tuple[float, float],
    object_xy: tuple[float, float],
    sighting: Sighting,
    params: ApproachParams,
) -> bool:
    """Whether the object's support may be looked over from ``xy`` (map frame, metres).

    On a 2D map a wall with a shelf behind it looks like a table's edge, so three tests stand in
    for the cameras: the object is raised (centre above ``support_min_height_m``: on something),
    ``xy`` is on the side it was seen from (:func:`on_seen_side`), and ``xy`` is in sight of where
    it was seen from on ``seen_over`` (the map without the support, :func:`without_support`): the
    same room, not the far side of a wall.
    """
    if sighting.object_z_m <= params.support_min_height_m:
        return False
    if not on_seen_side(xy, object_xy, sighting.seen_from_xy, params.seen_side_deg):
        return False
    h, w = seen_over.shape
    cells = [
        (
            int(np.clip(np.floor((y - origin[1]) / resolution), 0, h - 1)),
            int(np.clip(np.floor((x - origin[0]) / resolution), 0, w - 1)),
        )
        for x, y in (xy, sighting.seen_from_xy)
    ]
    return line_of_sight(seen_over, cells[0], cells[1])


def on_seen_side(
    xy: tuple[float, float],
    object_xy: tuple[float, float],
    seen_from_xy: tuple[float, float],
    max_angle_deg: float = 135.0,
) -> bool:
    """Whether ``xy`` lies on the side of the object it was seen from: less than ``max_angle_deg``,
    at the object, between the directions to ``xy`` and to ``seen_from_xy`` (map frame, metres).
    False when either point is the object's own position (a known object never seen)."""
    sx, sy = seen_from_xy[0] - object_xy[0], seen_from_xy[1] - object_xy[1]
    px, py = xy[0] - object_xy[0], xy[1] - object_xy[1]
    norms = math.hypot(sx, sy) * math.hypot(px, py)
    if math.hypot(sx, sy) < _MIN_SIGHTING_DISTANCE_M or norms == 0.0:
        return False
    return (px * sx + py * sy) / norms > math.cos(math.radians(max_angle_deg))


def support_cells(
    state: npt.NDArray[np.int8], object_rc: tuple[int, int], radius_cells: float
) -> tuple[tuple[int, int, int, int], npt.NDArray[np.bool_]]:
    """What the object at ``object_rc`` stands on, as the robot's map shows it.

    The non-free cells (occupied or unknown) 8-connected to the object's own cell or its eight
    neighbours, within ``radius_cells`` of the object's cell: a table top the LiDAR saw only at its
    edge, the object's own footprint. An object on free floor has none beyond its own cells.

    Returns:
        ``((r0, r1, c0, c1), mask)``: the window of the grid (rows ``r0:r1``, cols ``c0:c1``) and
        the support's cells in it.
    """
    h, w = state.shape
    r, c = object_rc
    span = int(np.ceil(radius_cells))
    r0, r1, c0, c1 = max(0, r - span), min(h, r + span + 1), max(0, c - span), min(w, c + span + 1)
    rows, cols = np.mgrid[r0:r1, c0:c1]
    near = np.hypot(rows - r, cols - c) <= radius_cells
    labels, _ = ndimage.label(near & (state[r0:r1, c0:c1] != FREE), structure=np.ones((3, 3), dtype=bool))
    seeds = labels[max(0, r - 1 - r0) : r + 2 - r0, max(0, c - 1 - c0) : c + 2 - c0]
    ids = np.unique(seeds[seeds > 0])
    return (r0, r1, c0, c1), np.isin(labels, ids) & (labels > 0)


def without_support(
    state: npt.NDArray[np.int8], object_rc: tuple[int, int], radius_cells: float
) -> npt.NDArray[np.int8]:
    """A copy of ``state`` where the occupied cells of the object's support (:func:`support_cells`)
    are unknown: the map a line of sight to an object on a table is checked against."""
    (r0, r1, c0, c1), support = support_cells(state, object_rc, radius_cells)
    out = state.copy()
    window = out[r0:r1, c0:c1]
    window[support & (window == OCCUPIED)] = UNKNOWN
    return out


def _clear(
    state: npt.NDArray[np.int8], rows: npt.NDArray[np.int64], cols: npt.NDArray[np.int64], r: int
) -> npt.NDArray[np.bool_]:
    """Whether the disc of ``r`` cells around each cell holds no OCCUPIED cell (off-grid = blocked)."""
    if r == 0:
        return np.ones(rows.shape, dtype=bool)
    h, w = state.shape
    out = np.ones(rows.shape, dtype=bool)
    for dr in range(-r, r + 1):
        for dc in range(-r, r + 1):
            if dr * dr + dc * dc > r * r:
                continue
            rr, cc = rows + dr, cols + dc
            inside = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
            blocked = np.ones(rows.shape, dtype=bool)
            blocked[inside] = state[rr[inside], cc[inside]] == OCCUPIED
            out &= ~blocked
    return out
