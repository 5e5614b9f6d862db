"""Compiled (numba) kernel of room segmentation's doorway step (:func:`memory.rooms.doorway_cells`).

The doorway step measures, per occupied cell, its occupied run along each axis, keeps the thin
straight walls, and marks each free run that is at most a door wide and ends on both sides at a
thin wall of its direction. Written with whole-array numpy operations it cost about half of a
segmentation of the factory yard; here each row and column is walked once. The float comparisons
are those of the numpy formulation (``run >= min_len - 1e-9`` and so on), so the mask is the same
cell for cell (``benchmarks/hotpaths.py`` keeps the numpy formulation as its peer; the tests compare).
"""

from __future__ import annotations

import numba
import numpy as np
import numpy.typing as npt

BoolArray = npt.NDArray[np.bool_]

_OCCUPIED = 1
_FREE = 0


def doorway_mask(state: npt.NDArray[np.int8], min_len: float, max_thick: float, max_gap: int) -> BoolArray:
    """``(H, W)`` True on the free cells that close a doorway.

    Args:
        state: ``(H, W)`` UNKNOWN (-1) / FREE (0) / OCCUPIED (1).
        min_len: shortest occupied run along a wall that makes it a wall, cells (may be fractional).
        max_thick: thickest occupied run across a wall, cells (may be fractional).
        max_gap: widest free run bridged between two jambs, cells.
    """
    grid = np.ascontiguousarray(state, dtype=np.int8)
    result: BoolArray = _doorway_mask(grid, float(min_len), float(max_thick), int(max_gap))
    return result


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _doorway_mask(state: npt.NDArray[np.int8], min_len: float, max_thick: float, max_gap: int) -> BoolArray:
    h, w = state.shape
    runs_x = np.zeros((h, w), dtype=np.int64)
    runs_y = np.zeros((h, w), dtype=np.int64)
    _occupied_runs(state, runs_x)
    _occupied_runs(state.T, runs_y.T)  # the columns, as rows of the transposed views
    walls_x = np.zeros((h, w), dtype=np.bool_)
    walls_y = np.zeros((h, w), dtype=np.bool_)
    for r in range(h):
        for c in range(w):
            if state[r, c] == _OCCUPIED:
                walls_x[r, c] = runs_x[r, c] >= min_len - 1e-9 and runs_y[r, c] <= max_thick + 1e-9
                walls_y[r, c] = runs_y[r, c] >= min_len - 1e-9 and runs_x[r, c] <= max_thick + 1e-9
    doors = np.zeros((h, w), dtype=np.bool_)
    _bridge_gaps(state, walls_x, max_gap, doors)
    _bridge_gaps(state.T, walls_y.T, max_gap, doors.T)
    return doors


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _occupied_runs(state: npt.NDArray[np.int8], runs: npt.NDArray[np.int64]) -> None:
    """Write into ``runs``, per occupied cell, the length of its occupied run along its row."""
    h, w = state.shape
    for r in range(h):
        c = 0
        while c < w:
            if state[r, c] != _OCCUPIED:
                c += 1
                continue
            end = c
            while end < w and state[r, end] == _OCCUPIED:
                end += 1
            for k in range(c, end):
                runs[r, k] = end - c
            c = end


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _bridge_gaps(state: npt.NDArray[np.int8], walls: BoolArray, max_gap: int, doors: BoolArray) -> None:
    """Mark in ``doors`` each free run along a row that is at most ``max_gap`` long and has a cell of
    ``walls`` at both ends (the two jambs)."""
    h, w = state.shape
    for r in range(h):
        c = 0
        while c < w:
            if state[r, c] != _FREE:
                c += 1
                continue
            end = c
            while end < w and state[r, end] == _FREE:
                end += 1
            if c > 0 and end < w and end - c <= max_gap and walls[r, c - 1] and walls[r, end]:
                for k in range(c, end):
                    doors[r, k] = True
            c = end
