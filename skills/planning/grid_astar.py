"""8-connected grid A*: the reference the visibility graph is measured against, and its fallback.

Moves go to the 8 neighbouring cells (cost 1 or sqrt(2) cells, times ``unknown_cost_factor`` when
the destination cell is unknown and unknown is attempted). A diagonal move needs both cells it
cuts past to be traversable (no corner cutting), so every move is a segment that touches only
traversable cells: the same rule as :mod:`skills.planning.line_of_sight`. The heuristic is the
octile distance, admissible and consistent for these costs.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from memory.occupancy import GridUpdate, OccupancyGrid
from skills.planning.costmap import CellBox, Costmap
from skills.planning.endpoints import Endpoints, resolve_endpoints
from skills.planning.params import PlannerParams
from skills.planning.results import PlanErrorCode, PlannerNotReadyError, PlanResult

_SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class GridPath:
    """The result of one grid search.

    Attributes:
        found: whether the goal was reached.
        cells: ``(row, col)`` cells from start to goal inclusive (empty when not found).
        cost: total move cost in cells (``inf`` when not found).
    """

    found: bool
    cells: list[tuple[int, int]] = field(default_factory=list)
    cost: float = math.inf


def grid_astar(
    traversable: npt.NDArray[np.bool_],
    unknown: npt.NDArray[np.bool_],
    start: tuple[int, int],
    goal: tuple[int, int],
    unknown_cost_factor: float = 1.0,
) -> GridPath:
    """Cheapest 8-connected path between two traversable cells.

    Args:
        traversable: ``(H, W)`` bool, cells the path may use.
        unknown: ``(H, W)`` bool, cells whose entry costs ``unknown_cost_factor`` times the move length.
        start: ``(row, col)`` start cell (must be traversable).
        goal: ``(row, col)`` goal cell (must be traversable).
        unknown_cost_factor: cost multiplier (>= 1) for entering unknown cells.

    Returns:
        The path of cells, or ``found=False``.
    """
    w = traversable.shape[1]
    wp = w + 2
    # A one-cell untraversable border removes every bounds check from the inner loop.
    trav = np.pad(traversable, 1, constant_values=False).ravel().tolist()
    mult = np.where(np.pad(unknown, 1, constant_values=False), unknown_cost_factor, 1.0).ravel().tolist()
    s = (start[0] + 1) * wp + start[1] + 1
    g_idx = (goal[0] + 1) * wp + goal[1] + 1
    if not (trav[s] and trav[g_idx]):
        return GridPath(False)
    gr, gc = divmod(g_idx, wp)
    straight = ((1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0))
    diagonal = ((1, 1), (1, -1), (-1, 1), (-1, -1))
    cost = [math.inf] * len(trav)
    parent = [-1] * len(trav)
    cost[s] = 0.0
    open_list: list[tuple[float, float, int]] = [(0.0, 0.0, s)]
    diag_extra = _SQRT2 - 2.0
    while open_list:
        _, c, idx = heapq.heappop(open_list)
        if c > cost[idx]:
            continue
        if idx == g_idx:
            return GridPath(True, _unwind(parent, idx, wp), c)
        r, col = divmod(idx, wp)
        for dr, dc, step in straight:
            n = idx + dr * wp + dc
            if trav[n]:
                nc = c + step * mult[n]
                if nc < cost[n]:
                    cost[n] = nc
                    parent[n] = idx
                    ar, ac = abs(r + dr - gr), abs(col + dc - gc)
                    heapq.heappush(open_list, (nc + ar + ac + diag_extra * min(ar, ac), nc, n))
        for dr, dc in diagonal:
            n = idx + dr * wp + dc
            if trav[n] and trav[idx + dr * wp] and trav[idx + dc]:
                nc = c + _SQRT2 * mult[n]
                if nc < cost[n]:
                    cost[n] = nc
                    parent[n] = idx
                    ar, ac = abs(r + dr - gr), abs(col + dc - gc)
                    heapq.heappush(open_list, (nc + ar + ac + diag_extra * min(ar, ac), nc, n))
    return GridPath(False)


def _unwind(parent: list[int], idx: int, wp: int) -> list[tuple[int, int]]:
    cells = []
    while idx != -1:
        r, c = divmod(idx, wp)
        cells.append((r - 1, c - 1))
        idx = parent[idx]
    cells.reverse()
    return cells


def grid_path_points(endpoints: Endpoints, cells: list[tuple[int, int]]) -> npt.NDArray[np.float64]:
    """Grid-coordinate waypoints: the search start, the cell centres, the search end (duplicates dropped)."""
    pts = [endpoints.start, *(np.array([r + 0.5, c + 0.5]) for r, c in cells), endpoints.goal]
    out = [pts[0]]
    for p in pts[1:]:
        if not np.array_equal(p, out[-1]):
            out.append(p)
    return np.array(out, dtype=np.float64)


class GridAStarPlanner:
    """Grid A* with the same interface as the visibility-graph planner (reference and fallback).

    Args:
        params: planner parameters (inflation, unknown handling, snapping).
    """

    def __init__(self, params: PlannerParams | None = None) -> None:
        self.params = params or PlannerParams()
        self._costmap: Costmap | None = None

    @property
    def costmap(self) -> Costmap:
        """The current costmap (raises :class:`PlannerNotReadyError` before the first update)."""
        if self._costmap is None:
            raise PlannerNotReadyError("GridAStarPlanner.update() has not been called")
        return self._costmap

    def update(self, grid: OccupancyGrid, update: GridUpdate | None = None) -> None:
        """Mirror ``grid``; ``update`` None (or a new grid geometry) rebuilds, else refreshes locally."""
        if update is None or self._costmap is None or not self._costmap.matches(grid):
            self._costmap = Costmap(grid, self.params.robot_radius_m, self.params.fill_unknown_specks)
        elif not update.is_empty:
            self._costmap.refresh(grid, CellBox.around(update.changed))

    def plan(
        self, start_xy: npt.ArrayLike, goal_xy: npt.ArrayLike, attempt_unknown: bool | None = None
    ) -> PlanResult:
        """8-connected A* path from ``start_xy`` to ``goal_xy`` (metres, map frame)."""
        costmap = self.costmap
        attempt = self.params.attempt_unknown if attempt_unknown is None else attempt_unknown
        ep = resolve_endpoints(
            costmap,
            start_xy,
            goal_xy,
            attempt,
            self.params.start_snap_radius_m,
            self.params.goal_snap_radius_m,
        )
        if isinstance(ep, PlanResult):
            return ep
        return plan_on_grid(costmap, ep, attempt, self.params.unknown_cost_factor, start_xy, goal_xy)


def plan_on_grid(
    costmap: Costmap,
    ep: Endpoints,
    attempt_unknown: bool,
    unknown_cost_factor: float,
    start_xy: npt.ArrayLike,
    goal_xy: npt.ArrayLike,
) -> PlanResult:
    """Grid A* between validated endpoints, as a :class:`PlanResult` in the map frame."""
    found = grid_astar(
        costmap.traversable(attempt_unknown),
        costmap.unknown,
        ep.start_cell,
        ep.goal_cell,
        unknown_cost_factor,
    )
    if not found.found:
        return PlanResult.failure(PlanErrorCode.NO_PATH, "no path on the grid between start and goal")
    return PlanResult.success(
        world_path(costmap, ep, grid_path_points(ep, found.cells), start_xy, goal_xy), ep.note
    )


def world_path(
    costmap: Costmap,
    ep: Endpoints,
    grid_pts: npt.NDArray[np.float64],
    start_xy: npt.ArrayLike,
    goal_xy: npt.ArrayLike,
) -> npt.NDArray[np.float64]:
    """Grid waypoints -> map-frame ``(N, 2)`` metres; keeps the asked start (and unsnapped goal) exactly."""
    world = costmap.to_world(grid_pts)
    start = np.asarray(start_xy, dtype=np.float64).reshape(2)
    if ep.start_snapped:
        world = np.vstack([start, world])
    else:
        world[0] = start
    if not ep.goal_snapped:
        world[-1] = np.asarray(goal_xy, dtype=np.float64).reshape(2)
    return world
