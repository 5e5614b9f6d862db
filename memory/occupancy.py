"""2-D occupancy grid in the map frame: unknown -1 / free 0 / occupied 1, as in the paper.

Cell indices are ``(row, col)`` with ``row`` along +y and ``col`` along +x; cell ``(r, c)`` covers
``[x0 + c*res, x0 + (c+1)*res) x [y0 + r*res, y0 + (r+1)*res)`` where ``(x0, y0)`` is the origin
(the map-frame position of the grid's lower-left corner, metres) and ``res`` the resolution
(metres per cell).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

UNKNOWN = -1
FREE = 0
OCCUPIED = 1


@dataclass(frozen=True)
class GridUpdate:
    """What one integration changed.

    Attributes:
        rows: the row range of every cell the update touched (observed), as a slice.
        cols: the column range of every cell the update touched, as a slice.
        changed: ``(M, 2)`` int64 ``(row, col)`` of every cell whose state changed in this update.
    """

    rows: slice
    cols: slice
    changed: npt.NDArray[np.int64]

    @property
    def is_empty(self) -> bool:
        """True when no cell changed state."""
        return len(self.changed) == 0


class OccupancyGrid:
    """A fixed-size occupancy grid (the state is recomputed from log-odds evidence).

    Attributes:
        state: ``(H, W)`` int8 array of ``UNKNOWN``/``FREE``/``OCCUPIED``.
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
    """

    def __init__(
        self,
        shape: tuple[int, int],
        resolution: float,
        origin: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        if resolution <= 0:
            raise ValueError(f"resolution must be > 0 m, got {resolution}")
        self.resolution = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self.state: npt.NDArray[np.int8] = np.full(shape, UNKNOWN, dtype=np.int8)

    @property
    def shape(self) -> tuple[int, int]:
        """``(rows, cols)``."""
        return (int(self.state.shape[0]), int(self.state.shape[1]))

    def world_to_cell(self, xy: npt.ArrayLike) -> npt.NDArray[np.int64]:
        """Map-frame points ``(..., 2)`` as ``(x, y)`` metres -> cell indices ``(..., 2)`` as ``(row, col)``.

        Points outside the grid give indices outside ``[0, H) x [0, W)``; use :meth:`in_bounds`.
        """
        pts = np.asarray(xy, dtype=np.float64)
        col = np.floor((pts[..., 0] - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((pts[..., 1] - self.origin[1]) / self.resolution).astype(np.int64)
        return np.stack([row, col], axis=-1)

    def cell_to_world(self, rc: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Cell indices ``(..., 2)`` as ``(row, col)`` -> map-frame cell centres ``(..., 2)`` as ``(x, y)``."""
        cells = np.asarray(rc, dtype=np.float64)
        x = self.origin[0] + (cells[..., 1] + 0.5) * self.resolution
        y = self.origin[1] + (cells[..., 0] + 0.5) * self.resolution
        return np.stack([x, y], axis=-1)

    def in_bounds(self, rc: npt.ArrayLike) -> npt.NDArray[np.bool_]:
        """Whether each ``(row, col)`` in ``(..., 2)`` lies inside the grid."""
        cells = np.asarray(rc)
        h, w = self.shape
        return (cells[..., 0] >= 0) & (cells[..., 0] < h) & (cells[..., 1] >= 0) & (cells[..., 1] < w)
