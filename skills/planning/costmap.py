"""The planners' view of an occupancy grid: inflated obstacles, unknown space, and local refreshes.

Each cell is in one of three classes:

* *blocked*: its centre lies within ``robot_radius_m`` of the centre of an OCCUPIED cell (the
  occupied cells dilated by a disc). No path may touch a blocked cell.
* *unknown*: UNKNOWN in the occupancy grid and not blocked. Traversable only when unknown space
  is attempted (at a cost); otherwise it is an obstacle, but it is never inflated, so frontier
  goals next to unknown space stay reachable. Unknown *specks* - unknown cells that a 3x3
  morphological opening removes, i.e. unknown patches thinner than 3 cells such as the gaps
  between far LiDAR rays - count as free when ``fill_unknown_specks`` is on (the default):
  otherwise every speck would become an obstacle polygon of its own.
* *free*: everything else.

A refresh recomputes the classes only in the window a map change can influence (the change's box
grown by the inflation radius) and reports the box of cells whose class actually changed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import numpy.typing as npt

from memory.occupancy import OCCUPIED, UNKNOWN, OccupancyGrid
from skills.planning.line_of_sight import SegmentChecker

BoolGrid = npt.NDArray[np.bool_]


@dataclass(frozen=True)
class CellBox:
    """A half-open box of cells ``[r0, r1) x [c0, c1)`` (rows along +y, columns along +x)."""

    r0: int
    r1: int
    c0: int
    c1: int

    @property
    def rows(self) -> slice:
        """The row range as a slice."""
        return slice(self.r0, self.r1)

    @property
    def cols(self) -> slice:
        """The column range as a slice."""
        return slice(self.c0, self.c1)

    @property
    def is_empty(self) -> bool:
        """True when the box holds no cell."""
        return self.r1 <= self.r0 or self.c1 <= self.c0

    def grown(self, margin: int, shape: tuple[int, int]) -> CellBox:
        """The box grown by ``margin`` cells on every side and clipped to a grid of ``shape``."""
        return CellBox(
            max(self.r0 - margin, 0),
            min(self.r1 + margin, shape[0]),
            max(self.c0 - margin, 0),
            min(self.c1 + margin, shape[1]),
        )

    def intersects(self, other: CellBox) -> bool:
        """Whether the two boxes share at least one cell."""
        return self.r0 < other.r1 and other.r0 < self.r1 and self.c0 < other.c1 and other.c0 < self.c1

    @staticmethod
    def around(cells: npt.ArrayLike) -> CellBox:
        """The smallest box holding every ``(row, col)`` of the ``(M, 2)`` array ``cells`` (M >= 1)."""
        rc = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
        return CellBox(
            int(rc[:, 0].min()), int(rc[:, 0].max()) + 1, int(rc[:, 1].min()), int(rc[:, 1].max()) + 1
        )


def disc_kernel(radius_cells: float) -> npt.NDArray[np.uint8]:
    """Square uint8 kernel of the cell offsets whose centres lie within ``radius_cells`` (cells)."""
    half = math.floor(radius_cells + 1e-9)
    offs = np.arange(-half, half + 1)
    dist2 = offs[:, None] ** 2 + offs[None, :] ** 2
    return (dist2 <= radius_cells * radius_cells + 1e-9).astype(np.uint8)


class Costmap:
    """Blocked / unknown / free cell classes of an occupancy grid, with line-of-sight queries.

    Args:
        grid: the occupancy grid to mirror (read on construction and on :meth:`refresh`).
        robot_radius_m: inflation radius, metres.
        fill_unknown_specks: treat unknown patches thinner than 3 cells as free.
    """

    def __init__(self, grid: OccupancyGrid, robot_radius_m: float, fill_unknown_specks: bool = True) -> None:
        self.resolution = grid.resolution
        self.origin = grid.origin
        self.shape = grid.shape
        self._radius_cells = robot_radius_m / grid.resolution
        self._kernel = disc_kernel(self._radius_cells)
        self.inflation_cells = self._kernel.shape[0] // 2
        self._fill_specks = fill_unknown_specks
        # How far (cells) a change of one occupancy cell can reach in the classes.
        self.reach_cells = max(self.inflation_cells, 2 if fill_unknown_specks else 0)
        self.blocked: BoolGrid = self._inflate(grid.state == OCCUPIED)
        self.unknown: BoolGrid = self._unknown_of(grid.state, self.blocked)
        # Inflated obstacles are at least 2 * inflation + 1 cells wide, so samples this far apart
        # rarely step over one (and when they do the exact count still catches it).
        self.checker = SegmentChecker(
            self.blocked, self.unknown, sample_spacing=max(4.0, 2.0 * self.inflation_cells)
        )

    def matches(self, grid: OccupancyGrid) -> bool:
        """Whether ``grid`` has this costmap's shape, resolution and origin (so a refresh is valid)."""
        return grid.shape == self.shape and grid.resolution == self.resolution and grid.origin == self.origin

    def _inflate(self, occupied: BoolGrid) -> BoolGrid:
        if self.inflation_cells == 0:
            return occupied.copy()
        dilated = cv2.dilate(occupied.astype(np.uint8), self._kernel)
        return dilated.astype(bool)  # type: ignore[no-any-return]

    def _unknown_of(self, state: npt.NDArray[np.int8], blocked: BoolGrid) -> BoolGrid:
        unknown = state == UNKNOWN
        if self._fill_specks:
            opened = cv2.morphologyEx(unknown.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
            unknown = opened.astype(bool)
        return unknown & ~blocked  # type: ignore[no-any-return]

    def refresh(self, grid: OccupancyGrid, changed: CellBox) -> npt.NDArray[np.int64]:
        """Recompute the classes around the raw cells ``changed``; the cells whose class changed.

        Args:
            grid: the updated occupancy grid (same geometry as at construction).
            changed: box of the occupancy cells whose state changed.

        Returns:
            ``(M, 2)`` int64 ``(row, col)`` of the cells whose class changed (M may be 0).
        """
        inner = changed.grown(self.reach_cells, self.shape)
        outer = changed.grown(2 * self.reach_cells, self.shape)
        window = grid.state[outer.rows, outer.cols]
        blocked = self._inflate(window == OCCUPIED)
        crop = (
            slice(inner.r0 - outer.r0, inner.r1 - outer.r0),
            slice(inner.c0 - outer.c0, inner.c1 - outer.c0),
        )
        new_blocked = blocked[crop]
        new_unknown = self._unknown_of(window, blocked)[crop]
        diff = (new_blocked != self.blocked[inner.rows, inner.cols]) | (
            new_unknown != self.unknown[inner.rows, inner.cols]
        )
        cells = np.argwhere(diff).astype(np.int64)
        if len(cells) == 0:
            return cells
        self.blocked[inner.rows, inner.cols] = new_blocked
        self.unknown[inner.rows, inner.cols] = new_unknown
        cells += np.array([inner.r0, inner.c0], dtype=np.int64)
        box = CellBox.around(cells)
        self.checker.refresh(box.rows, box.cols)
        return cells

    def traversable(self, attempt_unknown: bool) -> BoolGrid:
        """``(H, W)`` bool of the cells a path may use (free, plus unknown when attempted)."""
        if attempt_unknown:
            return ~self.blocked
        return ~(self.blocked | self.unknown)

    def to_grid(self, xy: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Map-frame ``(..., 2)`` ``(x, y)`` metres -> continuous grid coordinates ``(row, col)``."""
        pts = np.asarray(xy, dtype=np.float64)
        col = (pts[..., 0] - self.origin[0]) / self.resolution
        row = (pts[..., 1] - self.origin[1]) / self.resolution
        return np.stack([row, col], axis=-1)

    def to_world(self, rc: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Continuous grid coordinates ``(..., 2)`` ``(row, col)`` -> map-frame ``(x, y)`` metres."""
        pts = np.asarray(rc, dtype=np.float64)
        x = self.origin[0] + pts[..., 1] * self.resolution
        y = self.origin[1] + pts[..., 0] * self.resolution
        return np.stack([x, y], axis=-1)
