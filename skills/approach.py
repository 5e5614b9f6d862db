"""Where to stand to report an object: a free, clear-sighted spot close to it.

Pure geometry over the robot's own occupancy grid (map frame, metres; cells ``(row, col)`` with
row along +y).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from memory.occupancy import FREE, OCCUPIED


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
    """

    min_distance_m: float = 0.5
    max_distance_m: float = 1.1
    clearance_m: float = 0.3
    object_radius_m: float = 0.35
    sight_margin_m: float = 0.1

    def __post_init__(self) -> None:
        if not 0.0 <= self.min_distance_m < self.max_distance_m:
            raise ValueError("need 0 <= min_distance_m < max_distance_m (metres)")
        if self.clearance_m < 0.0 or self.sight_margin_m < 0.0:
            raise ValueError(
                "clearance_m and sight_margin_m must be >= 0 m, "
                f"got {self.clearance_m}, {self.sight_margin_m}"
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


def approach_point(
    state: npt.NDArray[np.int8],
    resolution: float,
    origin: tuple[float, float],
    object_xy: tuple[float, float],
    robot_xy: tuple[float, float],
    params: ApproachParams | None = None,
) -> tuple[float, float] | None:
    """The free cell, between ``min_distance_m`` and ``max_distance_m`` from the object, with a
    known-free ``clearance_m`` around it and line of sight to the object, nearest the robot.

    Returns:
        The spot (cell centre, metres, map frame), or ``None`` when the map offers none yet.
    """
    p = params or ApproachParams()
    h, w = state.shape
    oc = (object_xy[0] - origin[0]) / resolution
    orow = (object_xy[1] - origin[1]) / resolution
    r_cells = int(np.ceil(p.max_distance_m / resolution)) + 1
    c0, c1 = max(0, int(oc) - r_cells), min(w, int(oc) + r_cells + 1)
    r0, r1 = max(0, int(orow) - r_cells), min(h, int(orow) + r_cells + 1)
    if c0 >= c1 or r0 >= r1:
        return None
    rows, cols = np.mgrid[r0:r1, c0:c1]
    xs = origin[0] + (cols + 0.5) * resolution
    ys = origin[1] + (rows + 0.5) * resolution
    dist = np.hypot(xs - object_xy[0], ys - object_xy[1])
    ok = (dist >= p.min_distance_m) & (dist <= p.max_distance_m) & (state[rows, cols] == FREE)
    ok &= _clear(state, rows, cols, int(np.ceil(p.clearance_m / resolution)))
    if not ok.any():
        return None
    to_robot = np.hypot(xs - robot_xy[0], ys - robot_xy[1])
    target_rc = (int(np.clip(np.floor(orow), 0, h - 1)), int(np.clip(np.floor(oc), 0, w - 1)))
    for flat in np.argsort(np.where(ok, to_robot, np.inf), axis=None):
        i, j = np.unravel_index(flat, ok.shape)
        if not ok[i, j]:
            break
        if line_of_sight(
            state,
            (rows[i, j], cols[i, j]),
            target_rc,
            p.object_radius_m / resolution,
            int(np.ceil(p.sight_margin_m / resolution - 1e-9)),
        ):
            return (float(xs[i, j]), float(ys[i, j]))
    return None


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
