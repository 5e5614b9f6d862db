"""Compiled (numba) kernels of scan integration: the exact beam walk and the log-odds update.

**Beam walk** (:func:`walk_beams`): exact scan rasterisation by walking each beam cell to cell.

The same geometry and rules as :mod:`memory.occupancy` (its module docstring): a beam from ``o``
along the unit direction ``u`` traverses cell ``(r, c)`` when the open slab interval
``(t_in, t_out)`` of the cell is non-empty, ends after 0 and starts before the beam's reach, with
the slab parameters computed as ``((x0 + c * res) - o_x) * (1 / u_x)`` in float64. The walk
evaluates exactly that predicate, so its cells equal a per-beam rasterisation bit for bit:

* it starts at the traversed cell with the smallest ``t_in`` among the 3 x 3 cells around the
  origin's cell (the first cell holds the points just after the origin);
* from a cell it steps across the side it leaves first: the x side when its exit parameter is
  smaller, the y side when that one is, both (a diagonal step) when they are equal, since a beam
  through a corner touches neither side cell. Neighbouring cells share their boundary parameters
  (the same floats), and the boundary parameters are monotone in the cell index, so the next cell
  traversed is always the one stepped to. The walk keeps the current cell's four side
  parameters and a step computes only the new side's (the shared side's value is the same float),
  which makes it about 1.5x cheaper than recomputing all four;
* it stops at the cell the beam ends in (``t_out >= reach``) or once it has left the grid and is
  moving away from it.

Work is proportional to the cells the beams cross (about ``sum(reach) / res``), not to the area
they cover: for the robot's 720-beam LiDAR it is 5-10x cheaper than the block decisions of
:mod:`memory.occupancy`, for dense scans (thousands of beams) the block decisions win, and
:func:`memory.occupancy.cast_rays` picks one by the beams' spacing. The numba kernel is compiled
on first use and cached on disk next to this module (``__pycache__``).

**Evidence** (:func:`add_evidence`): the grid's float32 log-odds update and state recomputation
for a list of cells, the same arithmetic as numpy's, in one pass.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import numpy.typing as npt

IntArray = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

# Per-cell flags while one scan is walked (cleared before the kernel returns).
_HIT = np.uint8(1)
_MISSED = np.uint8(2)


class WalkBuffers:
    """Work arrays of the walk, sized to the grid and reused between scans (``cells`` = H * W)."""

    def __init__(self, cells: int) -> None:
        self.cells = cells
        self.flags = np.zeros(cells, dtype=np.uint8)  # all zero between calls
        self.hits = np.empty(cells, dtype=np.int64)
        self.misses = np.empty(cells, dtype=np.int64)


def walk_beams(
    shape: tuple[int, int],
    resolution: float,
    grid_origin: tuple[float, float],
    sensor_xy: tuple[float, float],
    ux: FloatArray,
    uy: FloatArray,
    reach: FloatArray,
    has_hit: BoolArray,
    buffers: WalkBuffers,
) -> tuple[IntArray, IntArray]:
    """Hit and miss cells of one scan, as disjoint, duplicate-free flat indices ``row * W + col``.

    Args:
        shape: the grid's ``(H, W)`` cells.
        resolution: metres per cell.
        grid_origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
        sensor_xy: the beams' common origin, map frame, metres (finite; may lie off the grid).
        ux, uy: ``(N,)`` unit beam directions, as :func:`memory.occupancy.beam_directions` makes them
            (no component is exactly 0).
        reach: ``(N,)`` distance each beam reaches, metres (> 0).
        has_hit: ``(N,)`` whether each beam ends in a hit on its end cell.
        buffers: work arrays for a grid of ``H * W`` cells.

    Returns:
        ``(hits, misses)``: hits ascending, misses in no particular order; a cell hit by any beam
        is never among the misses.
    """
    h, w = shape
    if buffers.cells != h * w:
        raise ValueError(f"buffers hold {buffers.cells} cells, the grid {h * w}")
    n_hit, n_miss = _walk(
        float(sensor_xy[0]),
        float(sensor_xy[1]),
        np.ascontiguousarray(ux, dtype=np.float64),
        np.ascontiguousarray(uy, dtype=np.float64),
        np.ascontiguousarray(reach, dtype=np.float64),
        np.ascontiguousarray(has_hit, dtype=np.bool_),
        float(grid_origin[0]),
        float(grid_origin[1]),
        float(resolution),
        int(h),
        int(w),
        buffers.flags,
        buffers.hits,
        buffers.misses,
    )
    hits = np.sort(buffers.hits[:n_hit])
    misses = buffers.misses[:n_miss].copy()
    return hits, misses


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _boundary(g: float, k: int, res: float, o: float, inv: float) -> float:
    """Slab parameter of the grid line ``k`` (a column's or a row's lower side) for one beam axis."""
    return ((g + float(k) * res) - o) * inv


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _cell_interval(
    r: int, c: int, ox: float, oy: float, inv_x: float, inv_y: float, gx: float, gy: float, res: float
) -> tuple[float, float, float]:
    """``(t_in, x_exit, y_exit)`` of cell ``(r, c)``: its slab interval is ``(t_in, min(x_exit, y_exit))``."""
    tx_a = _boundary(gx, c, res, ox, inv_x)
    tx_b = _boundary(gx, c + 1, res, ox, inv_x)
    ty_a = _boundary(gy, r, res, oy, inv_y)
    ty_b = _boundary(gy, r + 1, res, oy, inv_y)
    return max(min(tx_a, tx_b), min(ty_a, ty_b)), max(tx_a, tx_b), max(ty_a, ty_b)


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _walk(
    ox: float,
    oy: float,
    ux: FloatArray,
    uy: FloatArray,
    reach: FloatArray,
    has_hit: BoolArray,
    gx: float,
    gy: float,
    res: float,
    h: int,
    w: int,
    flags: npt.NDArray[np.uint8],
    hits: IntArray,
    misses: IntArray,
) -> tuple[int, int]:
    """Walk every beam; write hit / miss cells to ``hits`` / ``misses``; return their counts."""
    n_hit = 0
    n_miss = 0
    r_origin = math.floor((oy - gy) / res)
    c_origin = math.floor((ox - gx) / res)
    for b in range(ux.size):
        inv_x = 1.0 / ux[b]
        inv_y = 1.0 / uy[b]
        step_c = 1 if ux[b] > 0.0 else -1
        step_r = 1 if uy[b] > 0.0 else -1
        beam_reach = reach[b]
        first_t = math.inf
        r = 0
        c = 0
        for dr in range(-1, 2):
            for dc in range(-1, 2):
                t_in, x_exit, y_exit = _cell_interval(
                    r_origin + dr, c_origin + dc, ox, oy, inv_x, inv_y, gx, gy, res
                )
                t_out = min(x_exit, y_exit)
                if t_in < t_out and t_out > 0.0 and t_in < beam_reach and t_in < first_t:
                    first_t = t_in
                    r = r_origin + dr
                    c = c_origin + dc
        if first_t == math.inf:
            continue
        # Slab parameters of the current cell's four sides (_boundary, as in _cell_interval); a
        # step reuses the shared side's value and computes only the new one.
        tx_lo = _boundary(gx, c, res, ox, inv_x)
        tx_hi = _boundary(gx, c + 1, res, ox, inv_x)
        ty_lo = _boundary(gy, r, res, oy, inv_y)
        ty_hi = _boundary(gy, r + 1, res, oy, inv_y)
        while True:
            x_exit = max(tx_lo, tx_hi)
            y_exit = max(ty_lo, ty_hi)
            t_in = max(min(tx_lo, tx_hi), min(ty_lo, ty_hi))
            t_out = min(x_exit, y_exit)
            if not (t_in < t_out and t_out > 0.0 and t_in < beam_reach):
                break  # cannot happen for monotone boundaries; ends the beam safely if it did
            if 0 <= r < h and 0 <= c < w:
                i = r * w + c
                if has_hit[b] and t_out >= beam_reach:
                    if (flags[i] & _HIT) == 0:
                        flags[i] |= _HIT
                        hits[n_hit] = i
                        n_hit += 1
                elif (flags[i] & _MISSED) == 0:
                    flags[i] |= _MISSED
                    misses[n_miss] = i
                    n_miss += 1
            elif (
                (c < 0 and step_c < 0)
                or (c >= w and step_c > 0)
                or (r < 0 and step_r < 0)
                or (r >= h and step_r > 0)
            ):
                break  # off the grid and moving away from it
            if t_out >= beam_reach:
                break
            if x_exit <= y_exit:
                c += step_c
                if step_c > 0:
                    tx_lo, tx_hi = tx_hi, _boundary(gx, c + 1, res, ox, inv_x)
                else:
                    tx_lo, tx_hi = _boundary(gx, c, res, ox, inv_x), tx_lo
            if y_exit <= x_exit:
                r += step_r
                if step_r > 0:
                    ty_lo, ty_hi = ty_hi, _boundary(gy, r + 1, res, oy, inv_y)
                else:
                    ty_lo, ty_hi = _boundary(gy, r, res, oy, inv_y), ty_lo
    kept = 0
    for k in range(n_miss):
        i = misses[k]
        if (flags[i] & _HIT) == 0:
            misses[kept] = i
            kept += 1
        flags[i] = 0
    for k in range(n_hit):
        flags[hits[k]] = 0
    return n_hit, kept


def add_evidence(
    log_odds: npt.NDArray[np.float32],
    state: npt.NDArray[np.int8],
    cells: IntArray,
    delta: float,
    clamp: tuple[float, float],
    thresholds: tuple[float, float],
    flipped: IntArray,
) -> int:
    """Add ``delta`` log-odds to each of ``cells`` (flat, distinct) and recompute their state in place.

    The arithmetic is float32 as in numpy (``log_odds[cells] + float32(delta)``, clipped to
    ``clamp``); a cell is OCCUPIED (1) above ``thresholds[0]``, FREE (0) below ``thresholds[1]``,
    else UNKNOWN (-1).

    Args:
        log_odds, state: the grid's flat float32 evidence and int8 state, modified in place.
        cells: flat indices of distinct cells.
        delta: evidence to add, log-odds.
        clamp: ``(min, max)`` log-odds.
        thresholds: ``(occupied, free)`` log-odds thresholds.
        flipped: output buffer of at least ``len(cells)`` entries.

    Returns:
        How many cells changed state; their indices are ``flipped[:count]``, in ``cells`` order.
    """
    return int(
        _add_evidence(
            log_odds,
            state,
            cells,
            np.float32(delta),
            np.float32(clamp[0]),
            np.float32(clamp[1]),
            np.float32(thresholds[0]),
            np.float32(thresholds[1]),
            flipped,
        )
    )


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _add_evidence(
    log_odds: npt.NDArray[np.float32],
    state: npt.NDArray[np.int8],
    cells: IntArray,
    delta: np.float32,
    lo: np.float32,
    hi: np.float32,
    occupied_above: np.float32,
    free_below: np.float32,
    flipped: IntArray,
) -> int:
    """:func:`add_evidence` on already-converted scalars."""
    n = 0
    for k in range(cells.size):
        i = cells[k]
        value = min(max(log_odds[i] + delta, lo), hi)
        log_odds[i] = value
        new = np.int8(1) if value > occupied_above else (np.int8(0) if value < free_below else np.int8(-1))
        if state[i] != new:
            state[i] = new
            flipped[n] = i
            n += 1
    return n
