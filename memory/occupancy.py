"""2-D occupancy grid in the map frame: unknown -1 / free 0 / occupied 1, as in the paper.

Cell indices are ``(row, col)`` with ``row`` along +y and ``col`` along +x; cell ``(r, c)`` covers
``[x0 + c*res, x0 + (c+1)*res) x [y0 + r*res, y0 + (r+1)*res)`` where ``(x0, y0)`` is the origin
(the map-frame position of the grid's lower-left corner, metres) and ``res`` the resolution
(metres per cell).

Evidence is kept as float32 log-odds per cell and the state is recomputed from it
(:class:`OccupancyParams`). Range scans are integrated by exact ray casting (supercover):

* A beam from the sensor at ``o`` along the unit direction ``u`` is the half-line ``o + t*u``,
  ``t >= 0`` metres. Its parameter interval inside cell ``(r, c)`` is the intersection of the open
  slab intervals ``t`` in ``((X_c, X_{c+1}) - o_x) / u_x`` and ``((Y_r, Y_{r+1}) - o_y) / u_y``,
  computed in float64 as ``(boundary - o) * (1 / u)`` with ``X_c = x0 + c*res``. A direction
  component with magnitude below ``1e-300`` is taken as ``+1e-300``, so a beam running exactly
  along a grid line belongs to the cells on its + side (as ``floor`` does for points).
* The beam *traverses* a cell when that interval ``(t_in, t_out)`` is non-empty, ends after 0 and
  starts before the beam's reach (its range, or ``max_range`` for a beam with no return). Passing
  exactly through a cell corner touches neither side cell.
* A returning beam puts one hit on its end cell (the traversed cell with ``t_in < r <= t_out``)
  and one miss on every traversed cell it leaves before the end (``t_out < r``). A beam with no
  return (range ``inf`` or ``>= max_range``) puts misses on every traversed cell up to
  ``max_range`` and no hit. Beams with a ``nan``, zero or negative range or a non-finite angle are
  dropped. Per update each cell gets at most one hit or one miss, never both: a cell hit by any
  beam of the update gets no miss. Cells outside the grid are ignored.

Two rasterisers give the same cells; :func:`cast_rays` takes the one estimated cheaper. The beam
walk (:mod:`memory.scan_kernels`, compiled) follows each beam cell to cell: its work grows with the
cells the beams cross, so it is the fast one for a robot's LiDAR (hundreds of beams). The block
caster (:class:`_Caster`, vectorised numpy) wins for dense scans (thousands of beams) over a small
area. It never walks the beams one by one: it sorts the beams by angle and decides
whole square blocks of cells at once: a block is certainly missed when every beam through it
reaches beyond its far corner and the beams are denser than its cells, certainly untouched when
no beam through it reaches its near corner, and otherwise split (16 -> 4 -> 1 cells). Only the
cells left undecided (about the beam ends) are checked against their individual beams with the
exact float predicate above, so the result equals a per-beam rasterisation bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from memory.scan_kernels import WalkBuffers, add_evidence, walk_beams
from memory.types import LaserScan, Observation, Pose2D

UNKNOWN = -1
FREE = 0
OCCUPIED = 1

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

# Smallest direction component magnitude used by the slab arithmetic (keeps 1/u finite).
TINY_DIRECTION = 1e-300
# Margins that keep the block decisions strictly on the safe side of float rounding: the
# angles (atan2, about 1e-16 rad error) and distances (about 1e-14 m error) they compare are
# far more accurate than this, so every certain decision agrees with the exact predicate.
_EPS_ANGLE = 1e-9  # rad
_EPS_DIST = 1e-6  # m
# Block spans lie in [-pi, pi], or up to 2 pi for blocks straddling the -x axis; the sorted beam
# angles are kept over this interval, and uniform bins over it map an angle to a beam index.
_FAN_LO = -math.pi - 0.05
_FAN_HI = 2.0 * math.pi + 0.05
_ANGLE_BINS = 1 << 16
_BIN_SCALE = _ANGLE_BINS / (_FAN_HI - _FAN_LO)
# Block edge lengths in cells, coarse to fine; the finest blocks are split into single cells.
_BLOCK_SIZES = (16, 4)
# Finest blocks decided cell by cell per chunk (1024 blocks of 4 x 4 = 16k cells).
_CELL_CHUNK_BLOCKS = 1024


@dataclass(frozen=True)
class GridUpdate:
    """What one integration changed.

    Attributes:
        rows: the row range of every cell the update touched (observed), as a slice.
        cols: the column range of every cell the update touched, as a slice.
        changed: ``(M, 2)`` int64 ``(row, col)`` of every cell whose state changed in this update,
            in row-major order.
    """

    rows: slice
    cols: slice
    changed: npt.NDArray[np.int64]

    @property
    def is_empty(self) -> bool:
        """True when no cell changed state."""
        return len(self.changed) == 0


@dataclass(frozen=True)
class OccupancyParams:
    """Log-odds evidence model of the occupancy grid.

    The defaults follow OctoMap (hit p = 0.7, miss p = 0.4, clamps at p = 0.12 / 0.97): one hit
    makes an unknown cell occupied, one miss makes it free, but an occupied cell needs three
    misses (ten once saturated) to turn free, so a beam grazing a wall corner does not erase it.

    Attributes:
        hit_log_odds: evidence added by a hit, log-odds (> 0).
        miss_log_odds: evidence added by a miss, log-odds (< 0).
        min_log_odds: lower clamp of the accumulated evidence, log-odds (< 0).
        max_log_odds: upper clamp of the accumulated evidence, log-odds (> 0).
        occupied_threshold: a cell is OCCUPIED where its log-odds is strictly above this.
        free_threshold: a cell is FREE where its log-odds is strictly below this; cells between
            the thresholds (never observed, or evidence that cancels out) are UNKNOWN.
    """

    hit_log_odds: float = 0.85
    miss_log_odds: float = -0.4
    min_log_odds: float = -2.0
    max_log_odds: float = 3.5
    occupied_threshold: float = 0.0
    free_threshold: float = 0.0

    def __post_init__(self) -> None:
        if not self.hit_log_odds > 0.0:
            raise ValueError(f"hit_log_odds must be > 0, got {self.hit_log_odds}")
        if not self.miss_log_odds < 0.0:
            raise ValueError(f"miss_log_odds must be < 0, got {self.miss_log_odds}")
        if not self.min_log_odds < 0.0 < self.max_log_odds:
            raise ValueError(
                f"need min_log_odds < 0 < max_log_odds, got {self.min_log_odds}, {self.max_log_odds}"
            )
        if not self.min_log_odds <= self.free_threshold <= self.occupied_threshold <= self.max_log_odds:
            raise ValueError(
                "need min_log_odds <= free_threshold <= occupied_threshold <= max_log_odds, got "
                f"{self.free_threshold}, {self.occupied_threshold}"
            )


class OccupancyGrid:
    """A fixed-size occupancy grid (the state is recomputed from log-odds evidence).

    Attributes:
        state: ``(H, W)`` int8 array of ``UNKNOWN``/``FREE``/``OCCUPIED``.
        log_odds: ``(H, W)`` float32 accumulated evidence, log-odds (0 = never observed).
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
        params: the evidence model.
    """

    def __init__(
        self,
        shape: tuple[int, int],
        resolution: float,
        origin: tuple[float, float] = (0.0, 0.0),
        params: OccupancyParams | None = None,
    ) -> None:
        if resolution <= 0:
            raise ValueError(f"resolution must be > 0 m, got {resolution}")
        if len(shape) != 2 or shape[0] <= 0 or shape[1] <= 0:
            raise ValueError(f"shape must be two positive cell counts, got {shape}")
        self.resolution = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self.params = params if params is not None else OccupancyParams()
        self.state: npt.NDArray[np.int8] = np.full(shape, UNKNOWN, dtype=np.int8)
        self.log_odds: npt.NDArray[np.float32] = np.zeros(shape, dtype=np.float32)
        self._scratch = _Scratch()  # work buffers of the ray caster, reused between scans
        self._walk: WalkBuffers | None = None  # work arrays of the beam walk, made on first use

    @classmethod
    def from_bounds(
        cls,
        bounds: tuple[float, float, float, float],
        resolution: float,
        margin_m: float = 1.0,
        params: OccupancyParams | None = None,
    ) -> OccupancyGrid:
        """A grid covering the map-frame box ``(xmin, ymin, xmax, ymax)`` (metres) plus ``margin_m``.

        The origin is ``(xmin - margin_m, ymin - margin_m)``; the shape is the smallest that covers
        ``xmax + margin_m`` and ``ymax + margin_m``.
        """
        xmin, ymin, xmax, ymax = (float(v) for v in bounds)
        if not (xmax > xmin and ymax > ymin):
            raise ValueError(f"bounds must be (xmin, ymin, xmax, ymax) with max > min, got {bounds}")
        if margin_m < 0:
            raise ValueError(f"margin_m must be >= 0 m, got {margin_m}")
        if resolution <= 0:
            raise ValueError(f"resolution must be > 0 m, got {resolution}")
        # The tolerance keeps an exact multiple (18.0 / 0.05 = 360.00000000000006) at 360 cells.
        cols = max(1, math.ceil((xmax - xmin + 2.0 * margin_m) / resolution - 1e-9))
        rows = max(1, math.ceil((ymax - ymin + 2.0 * margin_m) / resolution - 1e-9))
        return cls((rows, cols), resolution, (xmin - margin_m, ymin - margin_m), params)

    @property
    def shape(self) -> tuple[int, int]:
        """``(rows, cols)``."""
        return (int(self.state.shape[0]), int(self.state.shape[1]))

    @property
    def cell_area_m2(self) -> float:
        """Area of one cell, square metres."""
        return self.resolution * self.resolution

    def world_to_cell(self, xy: npt.ArrayLike) -> npt.NDArray[np.int64]:
        """Map-frame points ``(..., 2)`` as ``(x, y)`` metres -> cell indices ``(..., 2)`` as ``(row, col)``.

        Points outside the grid give indices outside ``[0, H) x [0, W)``; use :meth:`in_bounds`.
        """
        pts = np.asarray(xy, dtype=np.float64)
        col = np.floor((pts[..., 0] - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((pts[..., 1] - self.origin[1]) / self.resolution).astype(np.int64)
        return np.stack([row, col], axis=-1)

    def cell_to_world(self, rc: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Cell indices ``(..., 2)`` as ``(row, col)`` -> map-frame cell centres ``(..., 2)``, ``(x, y)``."""
        cells = np.asarray(rc, dtype=np.float64)
        x = self.origin[0] + (cells[..., 1] + 0.5) * self.resolution
        y = self.origin[1] + (cells[..., 0] + 0.5) * self.resolution
        return np.stack([x, y], axis=-1)

    def in_bounds(self, rc: npt.ArrayLike) -> npt.NDArray[np.bool_]:
        """Whether each ``(row, col)`` in ``(..., 2)`` lies inside the grid."""
        cells = np.asarray(rc)
        h, w = self.shape
        return (cells[..., 0] >= 0) & (cells[..., 0] < h) & (cells[..., 1] >= 0) & (cells[..., 1] < w)

    # ------------------------------------------------------------------ queries

    def known_mask(self) -> BoolArray:
        """``(H, W)`` True where the state is FREE or OCCUPIED."""
        return self.state != UNKNOWN

    def free_mask(self) -> BoolArray:
        """``(H, W)`` True where the state is FREE."""
        return self.state == FREE

    def occupied_mask(self) -> BoolArray:
        """``(H, W)`` True where the state is OCCUPIED."""
        return self.state == OCCUPIED

    def count(self, state: int) -> int:
        """Number of cells in ``state`` (``UNKNOWN``, ``FREE`` or ``OCCUPIED``)."""
        if state not in (UNKNOWN, FREE, OCCUPIED):
            raise ValueError(f"state must be UNKNOWN (-1), FREE (0) or OCCUPIED (1), got {state}")
        return int(np.count_nonzero(self.state == state))

    def explored_area_m2(self) -> float:
        """Area of the known (free or occupied) cells, square metres."""
        return float(np.count_nonzero(self.state != UNKNOWN)) * self.cell_area_m2

    def copy(self) -> OccupancyGrid:
        """An independent grid with the same geometry, parameters, evidence and state."""
        other = OccupancyGrid(self.shape, self.resolution, self.origin, self.params)
        other.state[...] = self.state
        other.log_odds[...] = self.log_odds
        return other

    # ------------------------------------------------------------------ integration

    def _walk_buffers(self) -> WalkBuffers:
        """The beam walk's work arrays for this grid (made on first use, then reused)."""
        if self._walk is None:
            self._walk = WalkBuffers(self.state.size)
        return self._walk

    def integrate(self, observation: Observation) -> GridUpdate:
        """Integrate the LiDAR scan of one observation (see :meth:`integrate_scan`)."""
        return self.integrate_scan(observation.pose, observation.scan)

    def integrate_scan(self, pose: Pose2D, scan: LaserScan) -> GridUpdate:
        """Integrate one planar scan taken by a sensor at ``pose`` (map frame, scan angles robot frame)."""
        angles = pose.yaw + np.asarray(scan.angles, dtype=np.float64)
        return self.integrate_rays((pose.x, pose.y), angles, scan.ranges, scan.max_range)

    def integrate_rays(
        self,
        origin_xy: tuple[float, float] | npt.ArrayLike,
        angles_map_frame: npt.ArrayLike,
        ranges: npt.ArrayLike,
        max_range: float,
    ) -> GridUpdate:
        """Cast beams from one map-frame point and add their hit and miss evidence.

        Args:
            origin_xy: the sensor position ``(x, y)`` in the map frame, metres (may lie outside).
            angles_map_frame: ``(N,)`` beam directions, radians CCW from the map +x axis (a
                non-finite angle drops the beam).
            ranges: ``(N,)`` measured ranges, metres; ``inf`` or ``>= max_range`` means no return,
                ``nan`` or ``<= 0`` drops the beam.
            max_range: the sensor's maximum range, metres (> 0).

        Returns:
            The touched bounding box and the exact list of cells whose state changed.

        Raises:
            ValueError: ``angles`` and ``ranges`` differ in length, ``max_range <= 0`` or the
                origin is not finite.
        """
        hits, misses = _cast(self, origin_xy, angles_map_frame, ranges, max_range)
        return self._apply(hits, misses)

    def apply_evidence(self, hits: npt.ArrayLike, misses: npt.ArrayLike) -> GridUpdate:
        """Add one hit to each cell of ``hits`` and one miss to each cell of ``misses``.

        Duplicates count once, cells outside the grid are ignored and a cell in both lists only
        gets the hit (the same rules as one scan).

        Args:
            hits: ``(K, 2)`` ``(row, col)`` cells.
            misses: ``(M, 2)`` ``(row, col)`` cells.
        """
        w = self.shape[1]
        flat = []
        for cells in (hits, misses):
            rc = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
            rc = rc[self.in_bounds(rc)]
            flat.append(sorted_unique(rc[:, 0] * w + rc[:, 1]))
        hit_flat, miss_flat = flat
        miss_flat = miss_flat[~_contains(hit_flat, miss_flat)]
        return self._apply(hit_flat, miss_flat)

    def _apply(self, hit_flat: IntArray, miss_flat: IntArray) -> GridUpdate:
        """Add evidence to disjoint, duplicate-free, in-grid flat cell indices."""
        w = self.shape[1]
        if hit_flat.size + miss_flat.size == 0:
            return GridUpdate(slice(0, 0), slice(0, 0), np.zeros((0, 2), dtype=np.int64))
        p = self.params
        log_odds = self.log_odds.reshape(-1)
        state = self.state.reshape(-1)
        flipped: list[IntArray] = []
        row_lo, row_hi, col_lo, col_hi = self.shape[0], -1, w, -1
        for cells, delta in ((hit_flat, p.hit_log_odds), (miss_flat, p.miss_log_odds)):
            if cells.size == 0:
                continue
            out = np.empty(cells.size, dtype=np.int64)
            count = add_evidence(
                log_odds,
                state,
                np.ascontiguousarray(cells, dtype=np.int64),
                delta,
                (p.min_log_odds, p.max_log_odds),
                (p.occupied_threshold, p.free_threshold),
                out,
            )
            flipped.append(out[:count])
            row_lo, row_hi = min(row_lo, int(cells.min()) // w), max(row_hi, int(cells.max()) // w)
            col = cells % w
            col_lo, col_hi = min(col_lo, int(col.min())), max(col_hi, int(col.max()))
        changed = np.sort(np.concatenate(flipped))
        return GridUpdate(
            rows=slice(row_lo, row_hi + 1),
            cols=slice(col_lo, col_hi + 1),
            changed=np.stack(np.divmod(changed, w), axis=1).astype(np.int64),
        )


# ---------------------------------------------------------------------- ray casting


def sorted_unique(values: IntArray) -> IntArray:
    """The distinct values, ascending (sort and drop repeats: ``np.unique`` is far slower on int64)."""
    ordered = np.sort(values)
    if ordered.size < 2:
        return ordered
    keep = np.empty(ordered.size, dtype=bool)
    keep[0] = True
    np.not_equal(ordered[1:], ordered[:-1], out=keep[1:])
    result: IntArray = ordered[keep]
    return result


def _contains(sorted_values: IntArray, queries: IntArray) -> BoolArray:
    """Whether each query occurs in the ascending array ``sorted_values``."""
    if sorted_values.size == 0:
        return np.zeros(queries.size, dtype=bool)
    pos = np.minimum(np.searchsorted(sorted_values, queries), sorted_values.size - 1)
    result: BoolArray = sorted_values[pos] == queries
    return result


def beam_directions(angles: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Unit directions ``(ux, uy)`` of beams at ``angles`` (radians), as the exact predicate uses them.

    Components below ``TINY_DIRECTION`` in magnitude become ``+TINY_DIRECTION``. Always call this
    on the whole angle array at once: a per-beam reference that wants bit-identical cells must
    use the very same floats.
    """
    ux = np.cos(angles)
    uy = np.sin(angles)
    ux = np.where(np.abs(ux) < TINY_DIRECTION, TINY_DIRECTION, ux)
    uy = np.where(np.abs(uy) < TINY_DIRECTION, TINY_DIRECTION, uy)
    return ux, uy


def beam_reach(ranges: FloatArray, max_range: float) -> tuple[BoolArray, FloatArray, BoolArray]:
    """Per beam: whether it is used, how far it reaches (metres) and whether it ends in a hit."""
    with np.errstate(invalid="ignore"):
        valid = ~np.isnan(ranges) & (ranges > 0.0)
        has_hit = valid & (ranges < max_range)
    reach = np.where(has_hit, ranges, max_range)
    return valid, reach, has_hit


Caster = Literal["auto", "walk", "blocks"]
"""How a scan is rasterised: ``walk`` (each beam cell to cell, :mod:`memory.scan_kernels`), ``blocks``
(block decisions, :class:`_Caster`) or ``auto`` (the one estimated cheaper). All give the same cells."""

# ``auto`` walks scans of up to WALK_ALWAYS_BEAMS beams, and denser ones unless their beams are
# closer than WALK_MIN_BEAM_SPACING_CELLS cells apart at their mean reach (taken as spread over a
# full turn). The walk's work grows with beams x reach / cell, the block decisions' with the area
# (plus a cost per beam), so dense fans are cheaper in blocks. Measured (``python -m benchmarks
# mapping``, and 200 factory scans of 720 beams on 0.1 m cells): the walk was 4-10x faster for
# 720 and 1440 beams on every scan, 5000 beams on 0.05 m cells (0.15-0.2 cell apart) and 20,000
# were 1.3x and 3.5x faster in blocks.
WALK_ALWAYS_BEAMS = 2048
WALK_MIN_BEAM_SPACING_CELLS = 0.2


def cast_rays(
    grid: OccupancyGrid,
    origin_xy: tuple[float, float] | npt.ArrayLike,
    angles_map_frame: npt.ArrayLike,
    ranges: npt.ArrayLike,
    max_range: float,
    caster: Caster = "auto",
) -> tuple[IntArray, IntArray]:
    """The cells one scan hits and misses, as disjoint sorted flat indices ``row * W + col``.

    Geometry and rules are those of the module docstring; nothing in ``grid`` is modified.
    ``caster`` chooses the rasteriser (the cells do not depend on it).
    """
    hits, misses = _cast(grid, origin_xy, angles_map_frame, ranges, max_range, caster)
    return hits, np.sort(misses)


def _cast(
    grid: OccupancyGrid,
    origin_xy: tuple[float, float] | npt.ArrayLike,
    angles_map_frame: npt.ArrayLike,
    ranges: npt.ArrayLike,
    max_range: float,
    caster: Caster = "auto",
) -> tuple[IntArray, IntArray]:
    """:func:`cast_rays` with the misses in no particular order."""
    angles = np.asarray(angles_map_frame, dtype=np.float64).reshape(-1)
    rng = np.asarray(ranges, dtype=np.float64).reshape(-1)
    if angles.shape != rng.shape:
        raise ValueError(f"angles and ranges must have the same length, got {angles.shape} and {rng.shape}")
    if not max_range > 0:
        raise ValueError(f"max_range must be > 0 m, got {max_range}")
    if caster not in ("auto", "walk", "blocks"):
        raise ValueError(f"caster must be 'auto', 'walk' or 'blocks', got {caster!r}")
    ox, oy = (float(v) for v in np.asarray(origin_xy, dtype=np.float64).reshape(2))
    if not (math.isfinite(ox) and math.isfinite(oy)):
        raise ValueError(f"origin_xy must be finite metres, got {origin_xy!r}")
    ux_all, uy_all = beam_directions(angles)
    valid, reach_all, hit_all = beam_reach(rng, float(max_range))
    valid &= np.isfinite(angles)
    empty = np.zeros(0, dtype=np.int64)
    if not valid.any():
        return empty, empty
    ux, uy, reach, has_hit = ux_all[valid], uy_all[valid], reach_all[valid], hit_all[valid]
    if caster == "auto":
        spacing_m = 2.0 * math.pi * float(reach.mean()) / reach.size
        sparse = reach.size <= WALK_ALWAYS_BEAMS or spacing_m >= WALK_MIN_BEAM_SPACING_CELLS * grid.resolution
        caster = "walk" if sparse else "blocks"
    if caster == "walk":
        return walk_beams(
            grid.shape, grid.resolution, grid.origin, (ox, oy), ux, uy, reach, has_hit, grid._walk_buffers()
        )
    return _Caster(grid, ox, oy, ux, uy, reach, has_hit).run()


class _Scratch:
    """Work buffers kept between scans.

    Fresh multi-megabyte arrays come from new memory maps that cost a page fault per 4 KiB on
    first touch (a few milliseconds per scan here); reusing the buffers avoids that.
    """

    def __init__(self) -> None:
        self._floats: dict[str, FloatArray] = {}
        self._flags: dict[str, BoolArray] = {}

    def floats(self, name: str, size: int) -> FloatArray:
        """A float64 buffer of ``size`` elements with undefined content."""
        buf = self._floats.get(name)
        if buf is None or buf.size < size:
            buf = self._floats[name] = np.empty(size, dtype=np.float64)
        return buf[:size]

    def cleared_flags(self, name: str, size: int) -> BoolArray:
        """A bool buffer of ``size`` elements, all False (callers must clear what they set)."""
        buf = self._flags.get(name)
        if buf is None or buf.size != size:
            buf = self._flags[name] = np.zeros(size, dtype=bool)
        return buf


class _SparseTable:
    """O(1) range max (or min) queries over a fixed array (a doubling table in a scratch buffer)."""

    def __init__(self, values: FloatArray, op: np.ufunc, scratch: _Scratch, name: str) -> None:
        n = values.shape[0]
        levels = max(1, n.bit_length())
        table = scratch.floats(name, levels * n).reshape(levels, n)
        table[0] = values
        span = 1
        for k in range(1, levels):
            prev = table[k - 1]
            m = n - 2 * span + 1
            table[k, :m] = op(prev[:m], prev[span : span + m])
            table[k, m:] = prev[m:]  # never queried: ranges of 2^k start at most at n - 2^k
            span *= 2
        self._flat = table.reshape(-1)
        self._n = n
        self._op = op

    def query(self, lo: IntArray, hi: IntArray) -> FloatArray:
        """``op`` over ``values[lo:hi]`` per query; garbage where ``hi <= lo`` (callers mask it)."""
        length = np.maximum(hi - lo, 1)
        k = np.frexp(length.astype(np.float64))[1].astype(np.int64) - 1  # floor(log2(length))
        base = k * self._n
        a = self._flat[base + lo]
        b = self._flat[base + np.maximum(hi - np.left_shift(1, k), lo)]
        result: FloatArray = self._op(a, b)
        return result


class _Fan:
    """Beams from one origin sorted by angle, with range queries over angular intervals.

    The sorted angles are extended by the copies shifted by -2 pi / +2 pi that fall inside
    ``[_FAN_LO, _FAN_HI]`` and framed by two sentinels, so that every block span is one contiguous
    index range of this *extended* array, each beam appearing in it at most once.
    """

    def __init__(self, phi: FloatArray, reach: FloatArray, scratch: _Scratch) -> None:
        order = _sorting_order(phi)
        phi_s = phi[order]
        below = phi_s - 2.0 * math.pi >= _FAN_LO
        above = phi_s + 2.0 * math.pi <= _FAN_HI
        finite = np.concatenate([phi_s[below] - 2.0 * math.pi, phi_s, phi_s[above] + 2.0 * math.pi])
        ext_phi = np.concatenate([[-np.inf], finite, [np.inf]])
        self._ext_beam = np.concatenate([[0], order[below], order, order[above], [0]]).astype(np.int64)
        ext_reach = reach[self._ext_beam]
        ext_reach[0] = ext_reach[-1] = -np.inf
        n_below = int(np.count_nonzero(below))
        self._middle = (1 + n_below, 1 + n_below + phi.size)
        counts = np.bincount(_angle_bin(finite), minlength=_ANGLE_BINS + 1)
        # first[b] = extended index of the first beam in bin >= b (the -inf sentinel is index 0).
        # One extra bin past the end absorbs an angle rounded onto _FAN_HI.
        first = 1 + np.cumsum(counts)
        self._first = np.concatenate([[1], first, first[-1:], first[-1:]]).astype(np.int64)
        self.max_reach = _SparseTable(ext_reach, np.maximum, scratch, "max_reach")
        self.min_reach = _SparseTable(ext_reach, np.minimum, scratch, "min_reach")
        # gap k: between extended beams k and k + 1
        self.max_gap = _SparseTable(np.diff(ext_phi), np.maximum, scratch, "max_gap")

    def covering(self, a_lo: FloatArray, a_hi: FloatArray) -> tuple[IntArray, IntArray]:
        """Extended index range ``[lo, hi)`` holding every beam with angle in ``[a_lo, a_hi]`` (or more)."""
        return self._first[_angle_bin(a_lo)], self._first[_angle_bin(a_hi) + 1]

    def inside(self, a_lo: FloatArray, a_hi: FloatArray) -> tuple[IntArray, IntArray]:
        """Extended index range ``[lo, hi)`` of beams strictly inside ``(a_lo, a_hi)`` (maybe fewer)."""
        return self._first[_angle_bin(a_lo) + 1], self._first[_angle_bin(a_hi)]

    def everything(self) -> tuple[int, int]:
        """Extended index range of every beam once."""
        return self._middle

    def beam(self, ext_index: IntArray) -> IntArray:
        """Extended index -> index into the caller's (unsorted) beam arrays."""
        result: IntArray = self._ext_beam[ext_index]
        return result


def _sorting_order(phi: FloatArray) -> IntArray:
    """Indices that sort ``phi``; a LiDAR scan is already sorted up to one wrap, so skip the sort then."""
    n = phi.size
    drops = np.flatnonzero(np.diff(phi) < 0.0)
    if drops.size == 0:
        return np.arange(n, dtype=np.int64)
    if drops.size == 1 and phi[-1] <= phi[0]:
        k = int(drops[0]) + 1
        return np.concatenate([np.arange(k, n, dtype=np.int64), np.arange(k, dtype=np.int64)])
    result: IntArray = np.argsort(phi, kind="stable")
    return result


def _angle_bin(angle: FloatArray) -> IntArray:
    """Monotone bin index in ``[0, _ANGLE_BINS]`` of angles in ``[_FAN_LO, _FAN_HI]``.

    Every angle passed here is an ``arctan2`` (unwrapped by at most 2 pi) moved by a tiny margin,
    so it lies well inside the range and needs no clipping.
    """
    result: IntArray = ((angle - _FAN_LO) * _BIN_SCALE).astype(np.int64)
    return result


@dataclass
class _Blocks:
    """Square blocks of ``size`` x ``size`` cells with their lower-left cell ``(r0, c0)``."""

    r0: IntArray
    c0: IntArray
    size: int


class _Caster:
    """One scan's ray casting into one grid (see the module docstring for the rules)."""

    def __init__(
        self,
        grid: OccupancyGrid,
        ox: float,
        oy: float,
        ux: FloatArray,
        uy: FloatArray,
        reach: FloatArray,
        has_hit: BoolArray,
    ) -> None:
        self.h, self.w = grid.shape
        self.res = grid.resolution
        self.gx, self.gy = grid.origin
        self.ox, self.oy = ox, oy
        self.ux, self.uy = ux, uy
        self.inv_x, self.inv_y = 1.0 / ux, 1.0 / uy
        self.reach = reach
        self.has_hit = has_hit
        self.fan = _Fan(np.arctan2(uy, ux), reach, grid._scratch)
        # Flat per-cell "hit in this scan" flags; all False again once run() returns.
        self.hit_mask = grid._scratch.cleared_flags("hit_mask", self.h * self.w)

    def run(self) -> tuple[IntArray, IntArray]:
        """Hit and miss cells as disjoint, duplicate-free flat indices (misses in no particular order)."""
        hits = self._end_cells()
        empty = np.zeros(0, dtype=np.int64)
        box = self._bounding_box()
        if box is None:
            return hits, empty
        self.hit_mask[hits] = True
        try:
            miss = self._misses(box)
        finally:
            self.hit_mask[hits] = False
        return hits, miss

    def _misses(self, box: tuple[int, int, int, int]) -> IntArray:
        """Missed cells inside ``box`` that no beam hits (flat, unique, in no particular order)."""
        r_lo, r_hi, c_lo, c_hi = box
        top = _BLOCK_SIZES[0]
        rr = np.arange(r_lo, r_hi, top, dtype=np.int64)
        cc = np.arange(c_lo, c_hi, top, dtype=np.int64)
        blocks = _Blocks(np.repeat(rr, cc.size), np.tile(cc, rr.size), top)
        missed: list[IntArray] = []
        for finer in (*_BLOCK_SIZES[1:], 1):
            all_missed, split, beyond = self._decide_blocks(blocks)
            missed.append(self._cells_of(blocks, all_missed))
            if finer == 1:
                r0, c0, past = blocks.r0[split], blocks.c0[split], beyond[split]
                # Chunks keep the temporaries small: cache-resident and recycled by the allocator
                # instead of fresh (page-faulting) memory maps.
                for i in range(0, r0.size, _CELL_CHUNK_BLOCKS):
                    part = slice(i, i + _CELL_CHUNK_BLOCKS)
                    missed.append(self._decide_cells(_Blocks(r0[part], c0[part], blocks.size), past[part]))
            else:
                blocks = self._split(blocks, split, finer)
        miss = np.concatenate(missed)
        result: IntArray = miss[~self.hit_mask[miss]]
        return result

    # -------------------------------------------------------------- geometry

    def _bounding_box(self) -> tuple[int, int, int, int] | None:
        """Grid cell range ``[r_lo, r_hi) x [c_lo, c_hi)`` holding every beam segment, or None if off-grid."""
        ex = self.ox + self.reach * self.ux
        ey = self.oy + self.reach * self.uy
        c_lo = math.floor((min(float(ex.min()), self.ox) - self.gx) / self.res) - 1
        c_hi = math.floor((max(float(ex.max()), self.ox) - self.gx) / self.res) + 2
        r_lo = math.floor((min(float(ey.min()), self.oy) - self.gy) / self.res) - 1
        r_hi = math.floor((max(float(ey.max()), self.oy) - self.gy) / self.res) + 2
        c_lo, c_hi = max(c_lo, 0), min(c_hi, self.w)
        r_lo, r_hi = max(r_lo, 0), min(r_hi, self.h)
        if c_lo >= c_hi or r_lo >= r_hi:
            return None
        return r_lo, r_hi, c_lo, c_hi

    def _x_offset(self, col: IntArray) -> FloatArray:
        """Map-frame x of the left boundary of column ``col`` minus the origin x, metres."""
        result: FloatArray = (self.gx + col.astype(np.float64) * self.res) - self.ox
        return result

    def _y_offset(self, row: IntArray) -> FloatArray:
        """Map-frame y of the lower boundary of row ``row`` minus the origin y, metres."""
        result: FloatArray = (self.gy + row.astype(np.float64) * self.res) - self.oy
        return result

    def _end_cells(self) -> IntArray:
        """Flat indices of the in-grid end cells of the returning beams (sorted, unique)."""
        idx = np.flatnonzero(self.has_hit)
        if idx.size == 0:
            return np.zeros(0, dtype=np.int64)
        reach = self.reach[idx]
        cols = self._end_index(
            self.ox + reach * self.ux[idx], self.gx, self._x_offset, self.inv_x[idx], reach
        )
        rows = self._end_index(
            self.oy + reach * self.uy[idx], self.gy, self._y_offset, self.inv_y[idx], reach
        )
        ok = (rows >= 0) & (rows < self.h) & (cols >= 0) & (cols < self.w)
        return sorted_unique(rows[ok] * self.w + cols[ok])

    def _end_index(
        self,
        end: FloatArray,
        g0: float,
        offset: Callable[[IntArray], FloatArray],
        inv: FloatArray,
        reach: FloatArray,
    ) -> IntArray:
        """The slab index with ``t_in < reach <= t_out`` along one axis, per beam.

        ``floor`` of the end point is within one slab of it; the exact slab test picks among the
        three candidates so that the end cell agrees with the traversal predicate.
        """
        guess = np.floor((end - g0) / self.res).astype(np.int64)
        best = guess.copy()
        todo = np.arange(guess.size)
        for shift in (0, -1, 1):  # the guess almost always qualifies; its neighbours only at ties
            cand = guess[todo] + shift
            t_a = offset(cand) * inv[todo]
            t_b = offset(cand + 1) * inv[todo]
            ok = (np.minimum(t_a, t_b) < reach[todo]) & (reach[todo] <= np.maximum(t_a, t_b))
            best[todo[ok]] = cand[ok]
            todo = todo[~ok]
            if todo.size == 0:
                break
        return best

    def _geometry(
        self, r0: IntArray, c0: IntArray, size: int
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, BoolArray]:
        """Angular span ``[a_lo, a_hi]`` (rad), near and far distance (m), and origin contact per block."""
        x0, x1 = self._x_offset(c0), self._x_offset(c0 + size)
        y0, y1 = self._y_offset(r0), self._y_offset(r0 + size)
        dx = np.maximum(np.maximum(x0, -x1), 0.0)
        dy = np.maximum(np.maximum(y0, -y1), 0.0)
        near = np.sqrt(dx * dx + dy * dy)
        fx, fy = np.maximum(-x0, x1), np.maximum(-y0, y1)
        far = np.sqrt(fx * fx + fy * fy)
        at_origin = (dx == 0.0) & (dy == 0.0)  # the closed block contains the sensor
        corners = np.arctan2(np.stack([y0, y0, y1, y1]), np.stack([x0, x1, x0, x1]))
        a_lo, a_hi = _unwrapped_span(corners)
        return a_lo, a_hi, near, far, at_origin

    # -------------------------------------------------------------- decisions

    def _decide_blocks(self, blocks: _Blocks) -> tuple[BoolArray, BoolArray, BoolArray]:
        """Per block: all cells certainly missed; undecided (to split); every beam through it goes past it."""
        a_lo, a_hi, near, far, at_origin = self._geometry(blocks.r0, blocks.c0, blocks.size)
        lo, hi = self.fan.covering(a_lo - _EPS_ANGLE, a_hi + _EPS_ANGLE)
        some = hi > lo
        untouched = ~at_origin & (~some | (self.fan.max_reach.query(lo, hi) < near - _EPS_DIST))
        beyond = ~at_origin & some & (self.fan.min_reach.query(lo, hi) > far + _EPS_DIST)
        # Every cell of the block subtends at least res / far (its extent across the line of sight is
        # at least res, all of it within far), so when consecutive beams are closer than that (minus
        # the margins) every cell has a beam well inside it, and when all those beams reach beyond
        # the block's far corner each cell is left by one of them before its end.
        cell_width = self.res / far
        dense = self.fan.max_gap.query(lo - 1, hi) < cell_width - 2.0 * _EPS_ANGLE
        all_missed = beyond & dense
        return all_missed, ~(untouched | all_missed), beyond

    def _decide_cells(self, blocks: _Blocks, beyond: BoolArray) -> IntArray:
        """Flat indices of the missed in-grid cells of ``blocks`` (hit cells may be among them).

        ``beyond`` marks blocks whose every beam reaches past the block, so that a beam through one
        of its cells certainly misses it. The corner lattice of each block is shared by its cells.
        """
        s = blocks.size
        k = np.arange(s + 1, dtype=np.int64)
        rows = blocks.r0[:, None] + k
        cols = blocks.c0[:, None] + k
        xs, ys = self._x_offset(cols), self._y_offset(rows)
        lattice = np.arctan2(ys[:, :, None], xs[:, None, :])
        v00, v01 = lattice[:, :-1, :-1], lattice[:, :-1, 1:]
        v10, v11 = lattice[:, 1:, :-1], lattice[:, 1:, 1:]
        a_lo = np.minimum(np.minimum(v00, v01), np.minimum(v10, v11)).reshape(-1)
        a_hi = np.maximum(np.maximum(v00, v01), np.maximum(v10, v11)).reshape(-1)
        wrap = np.flatnonzero((a_hi - a_lo) > math.pi)
        if wrap.size:
            quad = np.stack([v.reshape(-1)[wrap] for v in (v00, v01, v10, v11)])
            a_lo[wrap], a_hi[wrap] = _unwrapped_span(quad)
        r, c = rows[:, :-1], cols[:, :-1]
        flat = (r[:, :, None] * self.w + c[:, None, :]).reshape(-1)
        dx = np.maximum(np.maximum(xs[:, :-1], -xs[:, 1:]), 0.0)
        dy = np.maximum(np.maximum(ys[:, :-1], -ys[:, 1:]), 0.0)
        x_at, y_at = dx == 0.0, dy == 0.0
        if (x_at.any(axis=1) & y_at.any(axis=1)).any():
            at_origin = (y_at[:, :, None] & x_at[:, None, :]).reshape(-1)
        else:
            at_origin = np.zeros(flat.size, dtype=bool)

        lo, hi = self.fan.covering(a_lo - _EPS_ANGLE, a_hi + _EPS_ANGLE)
        in_lo, in_hi = self.fan.inside(a_lo + _EPS_ANGLE, a_hi - _EPS_ANGLE)
        missed = (in_hi > in_lo) & ~at_origin
        untouched = (hi <= lo) & ~at_origin
        check = np.flatnonzero(~np.repeat(beyond, s * s) & ~at_origin)  # only there can reach tell more
        if check.size:
            fx = np.maximum(-xs[:, :-1], xs[:, 1:])
            fy = np.maximum(-ys[:, :-1], ys[:, 1:])
            near = _norm(dy, dx, check)
            far = _norm(fy, fx, check)
            missed[check] &= self.fan.max_reach.query(in_lo[check], in_hi[check]) > far + _EPS_DIST
            untouched[check] |= self.fan.max_reach.query(lo[check], hi[check]) < near - _EPS_DIST
        row_ok = (r >= 0) & (r < self.h)
        col_ok = (c >= 0) & (c < self.w)
        if not (row_ok.all() and col_ok.all()):
            in_grid = (row_ok[:, :, None] & col_ok[:, None, :]).reshape(-1)
            missed &= in_grid
            untouched |= ~in_grid
        open_ = np.flatnonzero(~(untouched | missed))
        open_ = open_[~self.hit_mask[flat[open_]]]  # a hit cell gets no miss: no need to check it
        all_lo, all_hi = self.fan.everything()
        origin_open = at_origin[open_]
        lo = np.where(origin_open, all_lo, lo[open_])
        hi = np.where(origin_open, all_hi, hi[open_])
        cells = flat[open_]
        exact = self._exact_misses(cells // self.w, cells % self.w, lo, hi)
        return np.concatenate([flat[missed], cells[exact]])

    def _exact_misses(self, rows: IntArray, cols: IntArray, lo: IntArray, hi: IntArray) -> BoolArray:
        """Per cell, whether any beam of its extended range ``[lo, hi)`` misses it (exact predicate)."""
        counts = np.maximum(hi - lo, 0)
        total = int(counts.sum())
        if total == 0:
            return np.zeros(rows.size, dtype=bool)
        owner = np.repeat(np.arange(rows.size), counts)
        starts = np.cumsum(counts) - counts
        ext = np.arange(total, dtype=np.int64) - np.repeat(starts - lo, counts)
        beam = self.fan.beam(ext)
        r, c = rows[owner], cols[owner]
        inv_x, inv_y = self.inv_x[beam], self.inv_y[beam]
        tx_a, tx_b = self._x_offset(c) * inv_x, self._x_offset(c + 1) * inv_x
        ty_a, ty_b = self._y_offset(r) * inv_y, self._y_offset(r + 1) * inv_y
        t_in = np.maximum(np.minimum(tx_a, tx_b), np.minimum(ty_a, ty_b))
        t_out = np.minimum(np.maximum(tx_a, tx_b), np.maximum(ty_a, ty_b))
        reach = self.reach[beam]
        miss = (t_in < t_out) & (t_out > 0.0) & (t_in < reach) & (~self.has_hit[beam] | (t_out < reach))
        return np.bincount(owner[miss], minlength=rows.size) > 0

    # -------------------------------------------------------------- block bookkeeping

    def _cells_of(self, blocks: _Blocks, which: BoolArray) -> IntArray:
        """Flat indices of the in-grid cells of the selected blocks."""
        offs = np.arange(blocks.size, dtype=np.int64)
        rows = blocks.r0[which][:, None] + offs
        cols = blocks.c0[which][:, None] + offs
        flat = rows[:, :, None] * self.w + cols[:, None, :]
        row_ok = (rows >= 0) & (rows < self.h)
        col_ok = (cols >= 0) & (cols < self.w)
        if row_ok.all() and col_ok.all():
            return flat.reshape(-1)
        return flat[row_ok[:, :, None] & col_ok[:, None, :]]

    def _split(self, blocks: _Blocks, which: BoolArray, size: int) -> _Blocks:
        """The sub-blocks of edge ``size`` of the selected blocks that overlap the grid."""
        k = blocks.size // size
        offs = np.arange(k, dtype=np.int64) * size
        r0 = np.repeat(blocks.r0[which][:, None] + offs, k, axis=1).reshape(-1)
        c0 = np.tile(blocks.c0[which][:, None] + offs, (1, k)).reshape(-1)
        keep = (r0 < self.h) & (c0 < self.w) & (r0 + size > 0) & (c0 + size > 0)
        return _Blocks(r0[keep], c0[keep], size)


def _norm(a: FloatArray, b: FloatArray, which: IntArray) -> FloatArray:
    """``sqrt(a[i, j]^2 + b[i, k]^2)`` at the flat indices ``which`` of the ``(n, s, s)`` outer grid."""
    s = a.shape[1]
    block, rest = np.divmod(which, s * s)
    j, k = np.divmod(rest, s)
    result: FloatArray = np.sqrt(a[block, j] ** 2 + b[block, k] ** 2)
    return result


def _unwrapped_span(corners: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``[a_lo, a_hi]`` of ``(4, N)`` corner angles, unwrapped across the -x axis when needed.

    A block away from the sensor spans less than pi; a wider raw span means it straddles the
    +-pi cut, and adding 2 pi to its negative corners gives the true span (inside ``(0, 2 pi)``).
    """
    a_lo, a_hi = corners.min(axis=0), corners.max(axis=0)
    wrap = (a_hi - a_lo) > math.pi
    if wrap.any():
        unwrapped = corners[:, wrap]
        unwrapped = np.where(unwrapped < 0.0, unwrapped + 2.0 * math.pi, unwrapped)
        a_lo[wrap], a_hi[wrap] = unwrapped.min(axis=0), unwrapped.max(axis=0)
    return a_lo, a_hi
