"""Validation of a query's start and goal, shared by both planners (error codes, start snapping)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from skills.planning.costmap import Costmap
from skills.planning.results import PlanErrorCode, PlanResult

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class Endpoints:
    """A validated query, in grid coordinates ``(row, col)`` (cells).

    Attributes:
        start: where the search starts: the asked start, or the centre of the cell it snapped to.
        goal: where the search ends (the asked goal, or its snapped cell centre).
        start_cell: ``(row, col)`` of the cell the search starts in.
        goal_cell: ``(row, col)`` of the cell the search ends in.
        start_snapped: the asked start was not traversable and was moved.
        goal_snapped: the asked goal was not traversable and was moved.
    """

    start: FloatArray
    goal: FloatArray
    start_cell: tuple[int, int]
    goal_cell: tuple[int, int]
    start_snapped: bool
    goal_snapped: bool

    @property
    def note(self) -> str:
        """Message fragment describing any snapping."""
        parts = []
        if self.start_snapped:
            parts.append(f"start snapped to free cell {self.start_cell}")
        if self.goal_snapped:
            parts.append(f"goal snapped to free cell {self.goal_cell}")
        return "; ".join(parts)


def resolve_endpoints(
    costmap: Costmap,
    start_xy: npt.ArrayLike,
    goal_xy: npt.ArrayLike,
    attempt_unknown: bool,
    start_snap_m: float,
    goal_snap_m: float,
) -> Endpoints | PlanResult:
    """Check a query and snap a start (or goal) that sits in the inflation margin.

    Args:
        costmap: the planner's costmap.
        start_xy: start ``(x, y)``, metres, map frame.
        goal_xy: goal ``(x, y)``, metres, map frame.
        attempt_unknown: whether unknown cells are traversable.
        start_snap_m: radius within which a blocked start moves to the nearest traversable cell, metres.
        goal_snap_m: the same for the goal, metres (0: no snapping), also for a goal in unknown
            space when unknown is not attempted.

    Returns:
        The validated endpoints, or the failure result (GOAL_OUTSIDE_MAP, START_OCCUPIED,
        GOAL_OCCUPIED, or NO_PATH for a goal in unknown space that is not attempted and has no
        traversable cell within the goal snap radius).
    """
    start = costmap.to_grid(np.asarray(start_xy, dtype=np.float64).reshape(2))
    goal = costmap.to_grid(np.asarray(goal_xy, dtype=np.float64).reshape(2))
    if not _inside(costmap, goal):
        return PlanResult.failure(PlanErrorCode.GOAL_OUTSIDE_MAP, f"goal {_fmt(goal_xy)} is outside the map")
    if not _inside(costmap, start):
        return PlanResult.failure(PlanErrorCode.START_OCCUPIED, f"start {_fmt(start_xy)} is outside the map")
    start_cell = _cell(start)
    start_snapped = False
    if not _traversable(costmap, start_cell, attempt_unknown):
        snapped = _nearest_traversable(costmap, attempt_unknown, start, start_snap_m / costmap.resolution)
        if snapped is None:
            what = "unknown space" if costmap.unknown[start_cell] else "an inflated obstacle"
            return PlanResult.failure(
                PlanErrorCode.START_OCCUPIED,
                f"start {_fmt(start_xy)} is in {what} with no traversable cell within {start_snap_m} m",
            )
        start_cell, start_snapped = snapped, True
        start = np.array([start_cell[0] + 0.5, start_cell[1] + 0.5])
    goal_cell = _cell(goal)
    goal_snapped = False
    if costmap.unknown[goal_cell] and not attempt_unknown and goal_snap_m <= 0.0:
        return PlanResult.failure(
            PlanErrorCode.NO_PATH, f"goal {_fmt(goal_xy)} is in unknown space and unknown is not attempted"
        )
    if not _traversable(costmap, goal_cell, attempt_unknown):
        # In an inflated obstacle, or in unknown space that is not attempted (an object on a table
        # whose top the LiDAR never saw): the nearest traversable cell within the snap radius.
        snapped = _nearest_traversable(costmap, attempt_unknown, goal, goal_snap_m / costmap.resolution)
        if snapped is None:
            if costmap.unknown[goal_cell]:
                return PlanResult.failure(
                    PlanErrorCode.NO_PATH,
                    f"goal {_fmt(goal_xy)} is in unknown space, unknown is not attempted and no "
                    f"known traversable cell is within {goal_snap_m} m",
                )
            return PlanResult.failure(
                PlanErrorCode.GOAL_OCCUPIED, f"goal {_fmt(goal_xy)} is inside an inflated obstacle"
            )
        goal_cell, goal_snapped = snapped, True
        goal = np.array([goal_cell[0] + 0.5, goal_cell[1] + 0.5])
    return Endpoints(start, goal, start_cell, goal_cell, start_snapped, goal_snapped)


def _inside(costmap: Costmap, rc: FloatArray) -> bool:
    h, w = costmap.shape
    r, c = float(rc[0]), float(rc[1])
    return math.isfinite(r) and math.isfinite(c) and 0.0 <= r < h and 0.0 <= c < w


def _cell(rc: FloatArray) -> tuple[int, int]:
    return math.floor(rc[0]), math.floor(rc[1])


def _traversable(costmap: Costmap, cell: tuple[int, int], attempt_unknown: bool) -> bool:
    return not costmap.blocked[cell] and (attempt_unknown or not costmap.unknown[cell])


def _nearest_traversable(
    costmap: Costmap, attempt_unknown: bool, rc: FloatArray, radius: float
) -> tuple[int, int] | None:
    """The traversable cell whose centre is nearest to ``rc`` within ``radius`` cells (None if none)."""

    def traversable(rows: slice, cols: slice) -> npt.NDArray[np.bool_]:
        window = ~costmap.blocked[rows, cols]
        return window if attempt_unknown else window & ~costmap.unknown[rows, cols]

    return nearest_cell(traversable, costmap.shape, rc, radius)


def nearest_cell(
    allowed: Callable[[slice, slice], npt.NDArray[np.bool_]],
    shape: tuple[int, int],
    rc: FloatArray,
    radius: float,
) -> tuple[int, int] | None:
    """The allowed cell whose centre is nearest to grid point ``rc`` within ``radius`` cells.

    Args:
        allowed: ``allowed(rows, cols)`` -> bool window of the cells that may be chosen (only the
            window around ``rc`` is asked for, so a full-map mask is never built).
        shape: the grid's ``(H, W)``.
        rc: continuous grid coordinates ``(row, col)``.
        radius: search radius, cells.

    Returns:
        ``(row, col)``, or None when no allowed cell is within the radius.
    """
    if radius <= 0.0:
        return None
    h, w = shape
    reach = math.ceil(radius) + 1
    r0, r1 = max(int(rc[0]) - reach, 0), min(int(rc[0]) + reach + 1, h)
    c0, c1 = max(int(rc[1]) - reach, 0), min(int(rc[1]) + reach + 1, w)
    if r0 >= r1 or c0 >= c1:
        return None
    rows, cols = np.mgrid[r0:r1, c0:c1]
    dist = np.hypot(rows + 0.5 - rc[0], cols + 0.5 - rc[1])
    ok = allowed(slice(r0, r1), slice(c0, c1)) & (dist <= radius)
    if not ok.any():
        return None
    flat = int(np.argmin(np.where(ok, dist, np.inf)))
    return int(rows.flat[flat]), int(cols.flat[flat])


def _fmt(xy: npt.ArrayLike) -> str:
    x, y = np.asarray(xy, dtype=np.float64).reshape(2)
    return f"({x:.2f}, {y:.2f})"
