"""Exact, batched segment-versus-grid checks (line of sight) on a blocked/unknown cell grid.

Coordinates here are *grid coordinates*: continuous ``(row, col)`` in cell units, where cell
``(r, c)`` is the closed square ``[r, r+1] x [c, c+1]`` and its centre is ``(r + 0.5, c + 0.5)``.

A segment *touches* every cell whose closed square it intersects (a segment through a cell corner
touches all four cells there). It is *clear* when it touches no blocked cell. This is the same rule
as 8-connected grid A* without corner cutting, so every grid A* move is a clear segment.

Why prefix sums: a segment whose row extent is smaller than its column extent crosses each row
strip in one contiguous run of columns, so the number of blocked cells it touches in that strip
is one difference of a per-row cumulative sum. The cost of a check is therefore proportional to
the segment's *minor* extent (rows for flat segments, columns for steep ones) and no per-cell
loop is needed; thousands of segments are checked in one vectorised pass.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
CountTable = npt.NDArray[np.int32] | npt.NDArray[np.int64]
"""Cumulative encoded counts (int32 where they fit, else int64)."""
BoolGrid = npt.NDArray[np.bool_]

# Slack, in cells, so that coordinates that are exactly integers up to float rounding still count
# as touching the cell boundary they lie on (conservative).
_EPS = 1e-9
# Largest number of (segment, strip) pairs evaluated at once; bounds temporary memory (~200 MB).
_CHUNK_STRIPS = 1 << 21
# Default sample spacing (cells) and samples per first vectorised round of the rejection pass.
_SAMPLE_SPACING = 4.0
_SAMPLES_PER_ROUND = 8


@dataclass(frozen=True)
class SegmentCounts:
    """What each segment of a batch touches.

    Attributes:
        blocked: ``(N,)`` bool, the segment touches at least one blocked cell.
        unknown: ``(N,)`` number of unknown cells touched (exact where ``blocked`` is False).
        cells: ``(N,)`` number of cells touched (>= 1; exact where ``blocked`` is False).
    """

    blocked: npt.NDArray[np.bool_]
    unknown: IntArray
    cells: IntArray


class SegmentChecker:
    """Line-of-sight queries against boolean ``blocked`` and ``unknown`` grids, kept up to date by box.

    The arrays are held by reference: after changing cells in place, call :meth:`refresh` for them.

    Args:
        blocked: ``(H, W)`` bool, cells no path may touch.
        unknown: ``(H, W)`` bool, unknown cells (counted so that paths through them can be costed).
        sample_spacing: cells between the samples of the quick rejection pass. Only speed depends on
            it (results are exact either way): about the narrowest blocked region is best, e.g. the
            inflation radius, since obstacles that wide are rarely stepped over.
    """

    def __init__(self, blocked: BoolGrid, unknown: BoolGrid, sample_spacing: float = _SAMPLE_SPACING) -> None:
        h, w = blocked.shape
        self._h, self._w = int(h), int(w)
        # One cumulative sum carries both counts: value = blocked * K + unknown, K > any row length.
        self._k = max(h, w) + 1
        self._dtype = np.int32 if self._k * self._k < np.iinfo(np.int32).max else np.int64
        self._blocked = blocked
        self._unknown = unknown
        self._spacing = max(float(sample_spacing), 1.0)
        # Row r of _rows is [0, cumsum(row r)]: column m holds the sum of the cells left of m.
        self._rows = _count_table((h, w + 1), self._dtype is np.int64)
        self._cols = _count_table((w, h + 1), self._dtype is np.int64)
        vals = self._encoded(slice(0, h), slice(0, w))
        np.cumsum(vals, axis=1, out=self._rows[:, 1:])
        np.cumsum(vals.T, axis=1, out=self._cols[:, 1:])

    def refresh(self, rows: slice, cols: slice) -> None:
        """Update the cumulative sums after the cells in ``rows x cols`` changed (in place).

        Only the box is re-summed; the sums past it shift by the box's change in each row (column).
        """
        r0, r1 = max(rows.start or 0, 0), min(rows.stop if rows.stop is not None else self._h, self._h)
        c0, c1 = max(cols.start or 0, 0), min(cols.stop if cols.stop is not None else self._w, self._w)
        if r1 <= r0 or c1 <= c0:
            return
        box = self._encoded(slice(r0, r1), slice(c0, c1))
        _resum(self._rows[r0:r1], box, c0, c1)
        _resum(self._cols[c0:c1], box.T, r0, r1)

    def _encoded(self, rows: slice, cols: slice) -> npt.NDArray[np.int32] | npt.NDArray[np.int64]:
        b = self._blocked[rows, cols].astype(self._dtype)
        u = self._unknown[rows, cols].astype(self._dtype)
        return b * self._k + u  # type: ignore[no-any-return]

    def counts(self, p0: npt.ArrayLike, p1: npt.ArrayLike) -> SegmentCounts:
        """Whether each segment ``p0[i] -> p1[i]`` is blocked, and the unknown and total cells it touches.

        Args:
            p0: ``(N, 2)`` segment starts, grid coordinates ``(row, col)``; must lie inside the grid.
            p1: ``(N, 2)`` segment ends, grid coordinates.

        Returns:
            The per-segment counts.
        """
        a = np.asarray(p0, dtype=np.float64).reshape(-1, 2)
        b = np.asarray(p1, dtype=np.float64).reshape(-1, 2)
        n = len(a)
        blocked = np.zeros(n, dtype=bool)
        unknown = np.zeros(n, dtype=np.int64)
        cells = np.ones(n, dtype=np.int64)
        if n == 0:
            return SegmentCounts(blocked, unknown, cells)
        # Cheap exact rejection first: a sample point inside a blocked cell means the segment
        # touches it. Most candidate pairs of a visibility graph are blocked, usually by the first
        # obstacles along the way, so marching samples out from the start settles them early;
        # only the survivors get the exact strip count.
        alive = np.flatnonzero(~self._marched_hit(a, b))
        blocked[:] = True
        blocked[alive] = False
        if len(alive) == 0:
            return SegmentCounts(blocked, unknown, cells)
        a, b = a[alive], b[alive]
        flat = np.abs(b[:, 0] - a[:, 0]) <= np.abs(b[:, 1] - a[:, 1])
        for mask, table, strip_axis, n_strips, n_along in (
            (flat, self._rows, 0, self._h, self._w),
            (~flat, self._cols, 1, self._w, self._h),
        ):
            idx = np.flatnonzero(mask)
            if len(idx) == 0:
                continue
            along_axis = 1 - strip_axis
            nb, nu, nc = _strip_counts(
                a[idx, strip_axis],
                a[idx, along_axis],
                b[idx, strip_axis],
                b[idx, along_axis],
                table,
                n_strips,
                n_along,
                self._k,
            )
            target = alive[idx]
            blocked[target], unknown[target], cells[target] = nb > 0, nu, nc
        return SegmentCounts(blocked, unknown, cells)

    def _marched_hit(self, a: FloatArray, b: FloatArray) -> npt.NDArray[np.bool_]:
        """Whether points sampled every few cells along each segment, from its start, hit a blocked cell."""
        n = len(a)
        d = b - a
        length = np.hypot(d[:, 0], d[:, 1])
        n_samples = np.maximum(np.ceil(length / self._spacing).astype(np.int64), 1)
        hit = np.zeros(n, dtype=bool)
        flat_blocked = self._blocked.reshape(-1)
        alive = np.arange(n)
        k0, per_round = 0, _SAMPLES_PER_ROUND
        while len(alive):
            # One round: the next samples of every segment still alive. Rounds grow geometrically,
            # so a few long clear segments cost a handful of rounds, not one per few cells.
            k = k0 + np.arange(per_round)
            t = (k[None, :] + 0.5) / n_samples[alive, None]
            # Samples past the end repeat the end point (t clamped), which lies inside the grid.
            np.minimum(t, 1.0, out=t)
            rows = a[alive, 0, None] + t * d[alive, 0, None]
            cols = a[alive, 1, None] + t * d[alive, 1, None]
            idx = rows.astype(np.int64) * self._w + cols.astype(np.int64)
            inside = flat_blocked[idx].any(axis=1)
            hit[alive[inside]] = True
            k0 += per_round
            per_round *= 2
            alive = alive[~inside & (n_samples[alive] > k0)]
        return hit

    def clear(self, p0: npt.ArrayLike, p1: npt.ArrayLike, allow_unknown: bool) -> npt.NDArray[np.bool_]:
        """Whether each segment touches no blocked cell (and no unknown cell unless ``allow_unknown``)."""
        c = self.counts(p0, p1)
        ok: npt.NDArray[np.bool_] = ~c.blocked
        if not allow_unknown:
            ok &= c.unknown == 0
        return ok


def _count_table(shape: tuple[int, int], wide: bool) -> CountTable:
    """Zeros of ``shape``, int64 when ``wide`` else int32."""
    return np.zeros(shape, dtype=np.int64) if wide else np.zeros(shape, dtype=np.int32)


def _resum(
    table: npt.NDArray[np.int32] | npt.NDArray[np.int64],
    vals: npt.NDArray[np.int32] | npt.NDArray[np.int64],
    lo: int,
    hi: int,
) -> None:
    """Re-sum ``table`` rows (cumulative, column m = sum left of m) whose cells ``lo:hi`` are now ``vals``."""
    start = table[:, lo : lo + 1]
    old_end = table[:, hi].copy()
    np.cumsum(vals, axis=1, out=table[:, lo + 1 : hi + 1])
    table[:, lo + 1 : hi + 1] += start
    table[:, hi + 1 :] += (table[:, hi] - old_end)[:, None]


def _strip_counts(
    s0: FloatArray,
    t0: FloatArray,
    s1: FloatArray,
    t1: FloatArray,
    table: npt.NDArray[np.int32] | npt.NDArray[np.int64],
    n_strips: int,
    n_along: int,
    k: int,
) -> tuple[IntArray, IntArray, IntArray]:
    """Exact counts for segments in (strip, along) coordinates; strips index the rows of ``table``.

    Within the closed strip ``[s, s + 1]`` the segment spans the along-range between its values at
    the two strip edges, clamped to the segment's own along-range (the along coordinate is
    monotonic in the strip coordinate), so no per-strip clamping of the strip coordinate is needed.
    """
    smin, smax = np.minimum(s0, s1), np.maximum(s0, s1)
    lo_strip = np.clip(np.ceil(smin - _EPS).astype(np.int64) - 1, 0, n_strips - 1)
    hi_strip = np.clip(np.floor(smax + _EPS).astype(np.int64), 0, n_strips - 1)
    n_per = hi_strip - lo_strip + 1
    ds = s1 - s0
    # Below float resolution of the coordinates a segment is level (and the slope would overflow).
    level = np.abs(ds) < 1e-9
    slope = np.where(level, 0.0, (t1 - t0) / np.where(level, 1.0, ds))
    intercept = t0 - s0 * slope
    tmin, tmax = np.minimum(t0, t1), np.maximum(t0, t1)
    out_b = np.zeros(len(s0), dtype=np.int64)
    out_u = np.zeros(len(s0), dtype=np.int64)
    out_c = np.zeros(len(s0), dtype=np.int64)
    flat_table = table.reshape(-1)
    width = n_along + 1
    ends = np.cumsum(n_per)
    start = 0
    while start < len(s0):
        # Largest run of segments whose strips fit the budget (at least one segment).
        base = ends[start - 1] if start > 0 else 0
        stop = max(int(np.searchsorted(ends, base + _CHUNK_STRIPS, side="right")), start + 1)
        sl = slice(start, stop)
        counts = n_per[sl]
        offsets = np.concatenate(([0], np.cumsum(counts)[:-1]))
        strip = np.repeat(lo_strip[sl] - offsets, counts) + np.arange(int(offsets[-1] + counts[-1]))
        slope_r = np.repeat(slope[sl], counts)
        ta = np.repeat(intercept[sl], counts) + strip * slope_r
        tb = ta + slope_r
        lo_t = np.repeat(tmin[sl], counts)
        hi_t = np.repeat(tmax[sl], counts)
        # A segment at constant strip coordinate spans its whole along-range in its strips.
        level_r = np.repeat(level[sl], counts)
        t_lo = np.where(level_r, lo_t, np.maximum(np.minimum(ta, tb), lo_t))
        t_hi = np.where(level_r, hi_t, np.minimum(np.maximum(ta, tb), hi_t))
        # Table column m holds the sum of the cells left of column m (m = 0..n_along).
        row_base = strip * width
        c_first = np.ceil(t_lo - _EPS).astype(np.int64) - 1
        c_last = np.floor(t_hi + _EPS).astype(np.int64)
        # Clamp to the grid (a segment on the grid's edge touches the outside cells too).
        np.maximum(c_first, 0, out=c_first)
        np.minimum(c_last, n_along - 1, out=c_last)
        diff = flat_table[row_base + c_last + 1].astype(np.int64) - flat_table[row_base + c_first]
        nb = diff // k
        out_b[sl] = np.add.reduceat(nb, offsets)
        out_u[sl] = np.add.reduceat(diff - nb * k, offsets)
        out_c[sl] = np.add.reduceat(c_last - c_first + 1, offsets)
        start = stop
    return out_b, out_u, out_c
