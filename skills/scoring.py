"""NeSy scoring policy of VL-Nav (paper section 3.2.3, equations 2–8).

Every candidate goal ``g`` (a frontier-based or instance-based target point, map-frame metres) is
scored against the robot pose ``(x_r, y_r, theta_r)``:

* eq. 2  ``dtheta = Angle(g, x_r) - theta_r``, wrapped to ``(-pi, pi]`` (radians);
* eq. 3  ``S_VL = clip(sum_k alpha_k exp(-0.5 ((dtheta - mu_k) / sigma_k)^2) * C(dtheta), 0, 1)``;
* eq. 4  ``C(dtheta) = cos^2(dtheta / (hfov / 2) * pi / 2)`` inside the field of view, 0 outside;
* eq. 5  ``S_dist = 1 / (1 + d(x_r, g))`` with ``d`` the Euclidean distance in metres;
* eq. 6  ``ratio = #unknown visited / #visited`` of a local BFS around ``g`` (see :func:`unknown_ratio`);
* eq. 7  ``S_unknown = 1 - exp(-k ratio)``;
* eq. 8  ``S_NeSy = w_dist S_dist + w_VL S_VL S_unknown``.

The paper assigns ``S_VL`` once, when a point is first detected (:class:`VLScoreBook` keeps it), and
evaluates the curiosity terms (eqs. 5–7) at selection time (:func:`score_frontiers`).

Grid cells are ``(row, col)`` with row along +y and col along +x, as in :mod:`memory.occupancy`.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from memory.occupancy import OCCUPIED, UNKNOWN
from memory.types import Pose2D

logger = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class ScoringParams:
    """Parameters of the NeSy scoring policy (eqs. 3–8).

    The paper publishes ``sigma`` only; ``k``, the weights and the BFS radius are our choices.

    Attributes:
        sigma: angular uncertainty ``sigma_k`` of a detection region used when a region gives none,
            radians (the paper fixes 0.1 for all detections).
        hfov_rad: horizontal field of view ``theta_fov`` of the detection camera, radians.
        k: steepness of the unknown-area mapping of eq. 7, dimensionless (``S_unknown`` reaches
            ``1 - e^-k`` at ratio 1).
        w_dist: weight ``w_dist`` of the distance term in eq. 8, dimensionless.
        w_vl: weight ``w_VL`` of the VL-times-unknown term in eq. 8, dimensionless.
        unknown_radius_m: radius of the local BFS of eq. 6, metres (Euclidean, see
            :func:`unknown_ratio`).
        use_distance: include ``w_dist S_dist`` in eq. 8.
        use_unknown: multiply ``S_VL`` by ``S_unknown`` in eq. 8. With both switches off (the
            ``vlnav-no-curiosity`` ablation) ``S_NeSy = w_VL S_VL``: the VL score alone ranks
            frontiers, and where no point carries a VL score all frontiers tie at 0.
    """

    sigma: float = 0.1
    hfov_rad: float = math.radians(90.0)
    k: float = 3.0
    w_dist: float = 0.5
    w_vl: float = 1.0
    unknown_radius_m: float = 5.0
    use_distance: bool = True
    use_unknown: bool = True

    def __post_init__(self) -> None:
        if self.sigma <= 0:
            raise ValueError(f"sigma must be > 0 rad, got {self.sigma}")
        if not 0 < self.hfov_rad <= 2 * math.pi:
            raise ValueError(f"hfov_rad must be in (0, 2 pi] rad, got {self.hfov_rad}")
        if self.k < 0 or self.w_dist < 0 or self.w_vl < 0:
            raise ValueError("k, w_dist and w_vl must be >= 0")
        if self.unknown_radius_m < 0:
            raise ValueError(f"unknown_radius_m must be >= 0 m, got {self.unknown_radius_m}")


@dataclass(frozen=True)
class FrontierScores:
    """The terms of eq. 8 for ``N`` frontier points, all ``(N,)`` float64.

    Attributes:
        s_vl: VL score (eq. 3) in ``[0, 1]``, as assigned at detection.
        s_dist: distance score (eq. 5) in ``(0, 1]``.
        ratio: unknown ratio (eq. 6) in ``[0, 1]``; 0 when ``use_unknown`` is off (not computed).
        s_unknown: unknown-area score (eq. 7) in ``[0, 1)``; 1 (neutral) when ``use_unknown`` is off.
        s_nesy: combined score (eq. 8).
    """

    s_vl: FloatArray
    s_dist: FloatArray
    ratio: FloatArray
    s_unknown: FloatArray
    s_nesy: FloatArray

    def __len__(self) -> int:
        return len(self.s_nesy)


def wrap_angle(angle: npt.ArrayLike) -> FloatArray:
    """Wrap angles (radians) to ``(-pi, pi]``."""
    a = np.asarray(angle, dtype=np.float64)
    return np.pi - np.mod(np.pi - a, 2.0 * np.pi)


def _as_points(points_xy: npt.ArrayLike) -> FloatArray:
    pts = np.asarray(points_xy, dtype=np.float64)
    if pts.size == 0:
        return np.zeros((0, 2), dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"points must have shape (N, 2), got {pts.shape}")
    return pts


def angular_offset(goals_xy: npt.ArrayLike, pose: Pose2D) -> FloatArray:
    """Eq. 2: bearing of each goal relative to the robot heading.

    Args:
        goals_xy: ``(N, 2)`` goal positions, map frame, metres.
        pose: robot pose, map frame.

    Returns:
        ``(N,)`` offsets in radians, in ``(-pi, pi]``, counter-clockwise positive (left of heading).
    """
    pts = _as_points(goals_xy)
    bearing = np.arctan2(pts[:, 1] - pose.y, pts[:, 0] - pose.x)
    return wrap_angle(bearing - pose.yaw)


def view_confidence(dtheta: npt.ArrayLike, fov: float) -> FloatArray:
    """Eq. 4: the VLFM view confidence ``cos^2(dtheta / (fov/2) * pi/2)``, 0 outside the FoV.

    Args:
        dtheta: angular offsets from the optical axis, radians.
        fov: horizontal field of view, radians.

    Returns:
        Confidences in ``[0, 1]``, the shape of ``dtheta``: 1 on the axis, 0 at and beyond the edge.
    """
    d = np.asarray(dtheta, dtype=np.float64)
    half = fov / 2.0
    conf = np.cos(d / half * (np.pi / 2.0)) ** 2
    return np.where(np.abs(d) < half, conf, 0.0)


def _as_regions(regions: npt.ArrayLike, default_sigma: float) -> FloatArray:
    reg = np.asarray(regions, dtype=np.float64)
    if reg.size == 0:
        return np.zeros((0, 3), dtype=np.float64)
    if reg.ndim != 2 or reg.shape[1] != 3:
        raise ValueError(f"regions must have shape (K, 3) as [mu, sigma, alpha], got {reg.shape}")
    reg = reg.copy()
    # A non-positive sigma means "not given": the paper's fixed constant applies.
    reg[:, 1] = np.where(reg[:, 1] > 0, reg[:, 1], default_sigma)
    return reg


def vl_score(
    goals_xy: npt.ArrayLike,
    pose: Pose2D,
    regions: npt.ArrayLike,
    hfov: float,
    default_sigma: float = 0.1,
) -> FloatArray:
    """Eqs. 3–4: the Gaussian-mixture VL score of each goal from one observation.

    Args:
        goals_xy: ``(N, 2)`` goal positions, map frame, metres.
        pose: robot (camera) pose at the observation, map frame.
        regions: ``(K, 3)`` detection regions ``[mu_k, sigma_k, alpha_k]``: mean offset angle in the
            FoV (radians, CCW positive, 0 = optical axis), angular uncertainty (radians; ``<= 0``
            means ``default_sigma``) and confidence weight (dimensionless). ``K`` may be 0.
        hfov: horizontal field of view, radians.
        default_sigma: ``sigma_k`` for regions that give none, radians.

    Returns:
        ``(N,)`` scores clipped to ``[0, 1]``; 0 for goals outside the FoV or when ``K == 0``.
    """
    pts = _as_points(goals_xy)
    reg = _as_regions(regions, default_sigma)
    out = np.zeros(len(pts), dtype=np.float64)
    if len(pts) == 0 or len(reg) == 0:
        return out
    dtheta = angular_offset(pts, pose)
    conf = view_confidence(dtheta, hfov)
    # Only goals in view can score; skipping the rest keeps the N x K work to the FoV wedge.
    seen = np.flatnonzero(conf > 0.0)
    if len(seen) == 0:
        return out
    z = (dtheta[seen, None] - reg[None, :, 0]) / reg[None, :, 1]
    mixture = np.exp(-0.5 * z * z) @ reg[:, 2]
    out[seen] = mixture * conf[seen]
    return np.clip(out, 0.0, 1.0)


def distance_score(goals_xy: npt.ArrayLike, robot_xy: npt.ArrayLike) -> FloatArray:
    """Eq. 5: ``1 / (1 + d)`` with ``d`` the Euclidean robot-goal distance in metres; ``(N,)``."""
    pts = _as_points(goals_xy)
    robot = np.asarray(robot_xy, dtype=np.float64).reshape(2)
    return 1.0 / (1.0 + np.hypot(pts[:, 0] - robot[0], pts[:, 1] - robot[1]))


def disc_offsets(radius_cells: float) -> npt.NDArray[np.bool_]:
    """The BFS disc of :func:`unknown_ratio`: ``(2R+1, 2R+1)`` mask of ``dr^2 + dc^2 <= radius^2``.

    ``R = floor(radius_cells)``; the centre element is the goal cell.
    """
    reach = math.floor(radius_cells)
    d = np.arange(-reach, reach + 1)
    return (d[:, None] ** 2 + d[None, :] ** 2) <= radius_cells**2


def unknown_ratio(
    state: npt.NDArray[np.int8],
    goal_cells: npt.ArrayLike,
    radius_cells: float,
) -> FloatArray:
    """Eq. 6: the share of unknown cells among those a local BFS from each goal visits.

    The BFS starts at the goal cell and steps to the 4 neighbours of a visited cell; it never enters
    an OCCUPIED cell (free and unknown cells are both passable) and never leaves the disc of cells
    whose centres lie within Euclidean distance ``radius_cells`` of the goal cell's centre
    (``dr^2 + dc^2 <= radius_cells^2``, in cells), nor the grid. Unknown cells behind a wall are
    therefore not counted unless the disc reaches them around the wall. A goal on an OCCUPIED cell
    visits nothing and gets ratio 0.

    The BFS sets are found without touching cells one by one: each disc row is cut from the runs
    of passable cells of the grid row (one pass over the grid per call), runs of adjacent disc rows
    that share a column are linked, and the goal's connected set of runs is its BFS set, found for
    all goals at once by one sparse connected-components call. The work grows with the number of
    runs (a few per disc row), not with the disc area.

    Args:
        state: ``(H, W)`` int8 occupancy (UNKNOWN -1 / FREE 0 / OCCUPIED 1).
        goal_cells: ``(N, 2)`` integer ``(row, col)`` goal cells, inside the grid.
        radius_cells: BFS radius in cells (``radius_m / resolution``), ``>= 0``.

    Returns:
        ``(N,)`` ratios in ``[0, 1]``.

    Raises:
        ValueError: a goal cell lies outside the grid, or the radius is negative.
    """
    cells = np.asarray(goal_cells, dtype=np.int64).reshape(-1, 2)
    if radius_cells < 0:
        raise ValueError(f"radius_cells must be >= 0, got {radius_cells}")
    if len(cells) == 0:
        return np.zeros(0, dtype=np.float64)
    h, w = state.shape
    outside = (cells[:, 0] < 0) | (cells[:, 0] >= h) | (cells[:, 1] < 0) | (cells[:, 1] >= w)
    if np.any(outside):
        raise ValueError(f"goal cells outside the {h}x{w} grid: {cells[outside][:3].tolist()}")
    disc = disc_offsets(radius_cells)
    reach = disc.shape[0] // 2
    # Only the bounding box of all discs matters; cropping keeps the per-call grid pass small.
    r0, c0 = np.maximum(cells.min(axis=0) - reach, 0)
    r1 = min(h, int(cells[:, 0].max()) + reach + 1)
    c1 = min(w, int(cells[:, 1].max()) + reach + 1)
    runs = _RowRuns.of(state[r0:r1, c0:c1])
    chords = _disc_chords(cells - np.array([r0, c0]), disc, runs.shape)
    return _chord_ratio(runs, chords)


@dataclass(frozen=True)
class _RowRuns:
    """Maximal horizontal runs of passable cells of a grid, in row-major order.

    ``stride`` turns ``(row, col)`` into a key ``row * stride + col`` that increases along the
    row-major order of runs, so run ranges can be found by ``searchsorted``.
    """

    shape: tuple[int, int]
    stride: int
    row: npt.NDArray[np.int64]
    start: npt.NDArray[np.int64]
    end: npt.NDArray[np.int64]  # exclusive
    unknown_prefix: npt.NDArray[np.int64]  # (H, W + 1): unknown cells in row r, cols [0, c)

    @staticmethod
    def of(state: npt.NDArray[np.int8]) -> _RowRuns:
        h, w = state.shape
        edges = np.zeros((h, w + 2), dtype=np.int8)
        edges[:, 1:-1] = state != OCCUPIED
        step = np.diff(edges, axis=1)
        row, start = np.nonzero(step == 1)
        _, end = np.nonzero(step == -1)
        prefix = np.zeros((h, w + 1), dtype=np.int64)
        np.cumsum(state == UNKNOWN, axis=1, out=prefix[:, 1:])
        return _RowRuns((h, w), w + 2, row, start, end, prefix)


@dataclass(frozen=True)
class _Chords:
    """One horizontal chord ``[lo, hi)`` of a goal's disc per grid row it covers, goal-major."""

    goal: npt.NDArray[np.int64]
    row: npt.NDArray[np.int64]
    lo: npt.NDArray[np.int64]
    hi: npt.NDArray[np.int64]
    centre: npt.NDArray[np.int64]  # (N,) index of each goal's own-row chord
    goal_col: npt.NDArray[np.int64]  # (N,)


def _disc_chords(
    cells: npt.NDArray[np.int64], disc: npt.NDArray[np.bool_], shape: tuple[int, int]
) -> _Chords:
    reach = disc.shape[0] // 2
    half_width = disc.sum(axis=1).astype(np.int64) // 2
    span = disc.shape[0]
    goal = np.repeat(np.arange(len(cells)), span)
    offset = np.tile(np.arange(span), len(cells))
    row = cells[goal, 0] + offset - reach
    keep = (row >= 0) & (row < shape[0])
    lo = np.maximum(cells[goal, 1] - half_width[offset], 0)
    hi = np.minimum(cells[goal, 1] + half_width[offset] + 1, shape[1])
    # Rows outside the grid only ever trim the ends of a goal's chord list, so the kept chords
    # of one goal stay consecutive rows.
    kept_index = np.cumsum(keep) - 1
    centre = kept_index[np.arange(len(cells)) * span + reach]
    return _Chords(goal[keep], row[keep], lo[keep], hi[keep], centre, cells[:, 1].copy())


def _expand_ranges(
    first: npt.NDArray[np.int64], last: npt.NDArray[np.int64]
) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]:
    """Flatten the ranges ``[first_i, last_i)``: (owner ``i``, value) for every value in each range."""
    counts = np.maximum(last - first, 0)
    owner = np.repeat(np.arange(len(first)), counts)
    offsets = np.cumsum(counts) - counts
    return owner, first[owner] + (np.arange(int(counts.sum())) - offsets[owner])


def _chord_ratio(runs: _RowRuns, chords: _Chords) -> FloatArray:
    stride = runs.stride
    ratio = np.zeros(len(chords.centre), dtype=np.float64)
    # Pieces: each run cut to each chord it meets (end > lo and start < hi, same row).
    first = np.searchsorted(runs.row * stride + runs.end, chords.row * stride + chords.lo, side="right")
    last = np.searchsorted(runs.row * stride + runs.start, chords.row * stride + chords.hi, side="left")
    chord, run = _expand_ranges(first, last)
    if len(chord) == 0:
        return ratio
    lo = np.maximum(runs.start[run], chords.lo[chord])
    hi = np.minimum(runs.end[run], chords.hi[chord])
    row = chords.row[chord]
    unknown = runs.unknown_prefix[row, hi] - runs.unknown_prefix[row, lo]
    # Links: a piece meets the pieces of the goal's next chord (one row up) that share a column.
    key_lo, key_hi = chord * stride + lo, chord * stride + hi
    has_next = np.zeros(len(chords.row), dtype=bool)
    has_next[:-1] = chords.goal[1:] == chords.goal[:-1]
    up_first = np.searchsorted(key_hi, (chord + 1) * stride + lo, side="right")
    up_last = np.where(has_next[chord], np.searchsorted(key_lo, (chord + 1) * stride + hi, side="left"), 0)
    below, above = _expand_ranges(up_first, up_last)
    graph = coo_matrix(
        (np.ones(len(below), dtype=np.int8), (below, above)), shape=(len(chord), len(chord))
    ).tocsr()
    _, component = connected_components(graph, directed=False)
    visited = np.bincount(component, weights=hi - lo)
    unknown_total = np.bincount(component, weights=unknown)
    # The goal's own piece: the first piece of its centre chord ending right of the goal column.
    own = np.searchsorted(key_hi, chords.centre * stride + chords.goal_col, side="right")
    own = np.minimum(own, len(chord) - 1)
    covers = (lo[own] <= chords.goal_col) & (hi[own] > chords.goal_col)
    on_goal = (chord[own] == chords.centre) & covers
    comp = component[own[on_goal]]
    ratio[on_goal] = unknown_total[comp] / visited[comp]
    return ratio


def unknown_score(ratio: npt.ArrayLike, k: float) -> FloatArray:
    """Eq. 7: ``1 - exp(-k ratio)``, in ``[0, 1)`` for ratios in ``[0, 1]``."""
    return 1.0 - np.exp(-k * np.asarray(ratio, dtype=np.float64))


def nesy_score(
    s_dist: npt.ArrayLike,
    s_vl: npt.ArrayLike,
    s_unknown: npt.ArrayLike,
    params: ScoringParams,
) -> FloatArray:
    """Eq. 8: ``w_dist S_dist + w_VL S_VL S_unknown``, with the curiosity switches of ``params``.

    ``use_distance=False`` drops the first term; ``use_unknown=False`` replaces ``S_unknown`` by 1.
    """
    vl = params.w_vl * np.asarray(s_vl, dtype=np.float64)
    if params.use_unknown:
        vl = vl * np.asarray(s_unknown, dtype=np.float64)
    if params.use_distance:
        return params.w_dist * np.asarray(s_dist, dtype=np.float64) + vl
    return np.asarray(vl, dtype=np.float64)


def world_to_cells(
    points_xy: npt.ArrayLike, resolution: float, origin: tuple[float, float]
) -> npt.NDArray[np.int64]:
    """Map-frame points ``(N, 2)`` metres -> ``(N, 2)`` ``(row, col)`` cells of a grid's geometry."""
    pts = _as_points(points_xy)
    col = np.floor((pts[:, 0] - origin[0]) / resolution).astype(np.int64)
    row = np.floor((pts[:, 1] - origin[1]) / resolution).astype(np.int64)
    return np.stack([row, col], axis=-1)


def score_frontiers(
    points_xy: npt.ArrayLike,
    s_vl: npt.ArrayLike,
    pose: Pose2D,
    state: npt.NDArray[np.int8],
    resolution: float,
    origin: tuple[float, float],
    params: ScoringParams,
) -> FrontierScores:
    """Selection-time scoring of frontier points: eqs. 5–8 on top of their assigned ``S_VL``.

    Args:
        points_xy: ``(N, 2)`` frontier points, map frame, metres, inside the grid.
        s_vl: ``(N,)`` VL scores assigned at detection (e.g. :meth:`VLScoreBook.lookup`).
        pose: current robot pose, map frame.
        state: ``(H, W)`` int8 occupancy grid state.
        resolution: metres per cell of ``state``.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
        params: scoring parameters.

    Returns:
        The per-point terms; see :class:`FrontierScores`.

    Raises:
        ValueError: shapes disagree, or a point lies outside the grid.
    """
    pts = _as_points(points_xy)
    vl = np.asarray(s_vl, dtype=np.float64).reshape(-1)
    if len(vl) != len(pts):
        raise ValueError(f"s_vl has {len(vl)} entries for {len(pts)} points")
    s_dist = distance_score(pts, pose.xy)
    if params.use_unknown:
        cells = world_to_cells(pts, resolution, origin)
        ratio = unknown_ratio(state, cells, params.unknown_radius_m / resolution)
        s_unknown = unknown_score(ratio, params.k)
    else:
        ratio = np.zeros(len(pts), dtype=np.float64)
        s_unknown = np.ones(len(pts), dtype=np.float64)
    return FrontierScores(
        s_vl=vl,
        s_dist=s_dist,
        ratio=ratio,
        s_unknown=s_unknown,
        s_nesy=nesy_score(s_dist, vl, s_unknown, params),
    )


class VLScoreBook:
    """``S_VL`` per frontier point, assigned once when the point is first seen (paper sec. 3.2.3).

    Points are keyed by the grid cell they fall in: a float32 grid holds the score, NaN meaning
    "not yet assigned". Call :meth:`clear` when the prompt (subtask target) changes, since the
    scores belong to the prompt they were computed for.

    Args:
        shape: ``(H, W)`` of the occupancy grid the points live on.
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
    """

    def __init__(self, shape: tuple[int, int], resolution: float, origin: tuple[float, float]) -> None:
        if resolution <= 0:
            raise ValueError(f"resolution must be > 0 m, got {resolution}")
        self.resolution = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self.scores: npt.NDArray[np.float32] = np.full(shape, np.nan, dtype=np.float32)

    def _cells(self, points_xy: npt.ArrayLike) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.bool_]]:
        cells = world_to_cells(points_xy, self.resolution, self.origin)
        h, w = self.scores.shape
        inside = (cells[:, 0] >= 0) & (cells[:, 0] < h) & (cells[:, 1] >= 0) & (cells[:, 1] < w)
        return cells, inside

    def assign(
        self,
        points_xy: npt.ArrayLike,
        pose: Pose2D,
        regions: npt.ArrayLike,
        hfov: float,
        max_range_m: float = math.inf,
        default_sigma: float = 0.1,
    ) -> int:
        """Give every unassigned point that the current view covers its ``S_VL`` (eq. 3).

        A point is covered when it lies strictly inside the FoV and within ``max_range_m`` of the
        pose; covered points with no detection region near their bearing (or ``K == 0``) get 0.
        Points already assigned keep their score; points out of view stay unassigned; points
        outside the grid are ignored.

        Args:
            points_xy: ``(N, 2)`` frontier points, map frame, metres.
            pose: camera pose of the observation, map frame.
            regions: ``(K, 3)`` detection regions ``[mu, sigma, alpha]`` of this observation.
            hfov: horizontal field of view, radians.
            max_range_m: farthest point the view covers, metres.
            default_sigma: ``sigma_k`` for regions that give none, radians.

        Returns:
            How many points were assigned by this call.
        """
        pts = _as_points(points_xy)
        cells, inside = self._cells(pts)
        fresh = np.zeros(len(pts), dtype=bool)
        fresh[inside] = np.isnan(self.scores[cells[inside, 0], cells[inside, 1]])
        if not fresh.any():
            return 0
        cand = np.flatnonzero(fresh)
        dist = np.hypot(pts[cand, 0] - pose.x, pts[cand, 1] - pose.y)
        in_view = (np.abs(angular_offset(pts[cand], pose)) < hfov / 2.0) & (dist <= max_range_m)
        cand = cand[in_view]
        # Two points in one cell: the first keeps the cell, matching the cell-keyed lookup.
        _, first = np.unique(cells[cand, 0] * self.scores.shape[1] + cells[cand, 1], return_index=True)
        cand = cand[np.sort(first)]
        if len(cand) == 0:
            return 0
        values = vl_score(pts[cand], pose, regions, hfov, default_sigma)
        self.scores[cells[cand, 0], cells[cand, 1]] = values
        return len(cand)

    def lookup(self, points_xy: npt.ArrayLike, fill: float = 0.0) -> FloatArray:
        """``(N,)`` assigned ``S_VL`` of each point; ``fill`` where unassigned or outside the grid."""
        pts = _as_points(points_xy)
        cells, inside = self._cells(pts)
        out = np.full(len(pts), fill, dtype=np.float64)
        vals = self.scores[cells[inside, 0], cells[inside, 1]].astype(np.float64)
        out[inside] = np.where(np.isnan(vals), fill, vals)
        return out

    def assigned(self, points_xy: npt.ArrayLike) -> npt.NDArray[np.bool_]:
        """``(N,)`` whether each point's cell already holds a score."""
        pts = _as_points(points_xy)
        cells, inside = self._cells(pts)
        out = np.zeros(len(pts), dtype=bool)
        out[inside] = ~np.isnan(self.scores[cells[inside, 0], cells[inside, 1]])
        return out

    def clear(self) -> None:
        """Forget every score (a new prompt needs new VL scores)."""
        self.scores.fill(np.nan)
