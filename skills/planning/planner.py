"""The visibility-graph planner facade: map updates, typed queries, path checks and the grid fallback."""

from __future__ import annotations

import dataclasses
import itertools
import logging
import math

import cv2
import numpy as np
import numpy.typing as npt

from memory.occupancy import GridUpdate, OccupancyGrid
from skills.planning.costmap import CellBox, Costmap
from skills.planning.endpoints import Endpoints, nearest_cell, resolve_endpoints
from skills.planning.graph_search import GOAL, START, astar
from skills.planning.grid_astar import plan_on_grid, world_path
from skills.planning.params import PlannerParams
from skills.planning.results import PlanErrorCode, PlannerNotReadyError, PlanResult
from skills.planning.visibility_graph import GraphUpdateStats, VisibilityGraph

logger = logging.getLogger(__name__)

NOTCH_CELLS = 2.0
"""A corner closer than this (cells) to the start or goal gets its edges tested with its exact wedge
for that query (the point may sit in a one-cell notch), see :meth:`VisibilityGraph.tangent_at`."""

FloatArray = npt.NDArray[np.float64]


class VisibilityGraphPlanner:
    """FAR-style planner: a visibility graph over convex obstacle corners, updated tile by tile.

    Call :meth:`update` with every map change (``None`` for a full build), then :meth:`plan`.

    Args:
        params: planner parameters.
    """

    def __init__(self, params: PlannerParams | None = None) -> None:
        self.params = params or PlannerParams()
        self._costmap: Costmap | None = None
        self._graph: VisibilityGraph | None = None
        self._labels: dict[bool, npt.NDArray[np.int32]] = {}
        self.last_update: GraphUpdateStats | None = None

    # ------------------------------------------------------------------------------ accessors
    @property
    def costmap(self) -> Costmap:
        """The current costmap (raises :class:`PlannerNotReadyError` before the first update)."""
        if self._costmap is None:
            raise PlannerNotReadyError("VisibilityGraphPlanner.update() has not been called")
        return self._costmap

    @property
    def graph(self) -> VisibilityGraph:
        """The current visibility graph (raises :class:`PlannerNotReadyError` before the first update)."""
        if self._graph is None:
            raise PlannerNotReadyError("VisibilityGraphPlanner.update() has not been called")
        return self._graph

    # ------------------------------------------------------------------------------- updating
    def update(self, grid: OccupancyGrid, update: GridUpdate | None = None) -> None:
        """Bring the planner up to date with ``grid``.

        Args:
            grid: the occupancy grid (the planner keeps its own inflated copy).
            update: what the last integration changed; ``None`` (or a grid of a new shape,
                resolution or origin) rebuilds everything, otherwise only the touched tiles and
                the edges crossing the changed cells are redone.
        """
        self._labels.clear()
        if update is None or self._costmap is None or self._graph is None or not self._costmap.matches(grid):
            self._costmap = Costmap(grid, self.params.robot_radius_m, self.params.fill_unknown_specks)
            self._graph = self._new_graph(grid.resolution)
            self._graph.build(self._costmap)
            self.last_update = None
            return
        if update.is_empty:
            return
        changed = self._costmap.refresh(grid, CellBox.around(update.changed))
        if len(changed):
            self.last_update = self._graph.update(self._costmap, changed)

    def _new_graph(self, resolution: float) -> VisibilityGraph:
        p = self.params
        return VisibilityGraph(
            tile_cells=max(round(p.tile_size_m / resolution), 8),
            tolerance_cells=p.simplify_tolerance_m / resolution,
            max_edge_cells=p.max_edge_length_m / resolution,
            unknown_cost_factor=p.unknown_cost_factor,
            unknown_tolerance_cells=p.unknown_simplify_tolerance_m / resolution,
        )

    # ------------------------------------------------------------------------------- planning
    def plan(
        self, start_xy: npt.ArrayLike, goal_xy: npt.ArrayLike, attempt_unknown: bool | None = None
    ) -> PlanResult:
        """Shortest path from ``start_xy`` to ``goal_xy`` (``(x, y)`` metres, map frame).

        Args:
            start_xy: the robot position. Inside the inflation margin it is snapped to the nearest
                traversable cell within ``start_snap_radius_m``; the path then starts with the short
                escape segment from the asked start to that cell. A start in a pocket that no
                4-connected path leaves is moved the same way into the goal's component.
            goal_xy: the goal position.
            attempt_unknown: plan through unknown space at ``unknown_cost_factor``; None uses
                ``params.attempt_unknown``.

        Returns:
            The path (first point = asked start, last = asked goal) or an error code and message.
        """
        attempt = self.params.attempt_unknown if attempt_unknown is None else attempt_unknown
        ep = resolve_endpoints(
            self.costmap,
            start_xy,
            goal_xy,
            attempt,
            self.params.start_snap_radius_m,
            self.params.goal_snap_radius_m,
        )
        if isinstance(ep, PlanResult):
            return ep
        if ep.goal_snapped:
            ep = self._snap_goal_to_start_side(ep, goal_xy, attempt)
        return self._search(ep, attempt, start_xy, goal_xy, may_escape=True)

    def _search(
        self,
        ep: Endpoints,
        attempt: bool,
        start_xy: npt.ArrayLike,
        goal_xy: npt.ArrayLike,
        may_escape: bool,
    ) -> PlanResult:
        """The shortest path between resolved endpoints: direct, visibility graph, or grid A*."""
        costmap, graph = self.costmap, self.graph
        direct = float(graph.edge_costs(costmap, ep.start[None], ep.goal[None], attempt)[0])
        direct_len = float(np.linalg.norm(ep.goal - ep.start))
        if ep.start_cell == ep.goal_cell or (math.isfinite(direct) and direct <= direct_len):
            return self._result(ep, np.array([ep.start, ep.goal]), start_xy, goal_xy, "direct")
        live = graph.usable(attempt)
        notch = self._notch_nodes(live, ep)
        start_edges, goal_edges = self._connect(live, ep, attempt, notch)
        heuristic = np.zeros(graph.capacity)
        heuristic[live] = np.hypot(graph.pos[live, 0] - ep.goal[0], graph.pos[live, 1] - ep.goal[1])
        found = astar(
            graph.adjacency(attempt),
            heuristic.tolist(),
            start_edges,
            goal_edges,
            direct,
            extra=self._notch_edges(live, notch, attempt),
        )
        if found.found:
            pts, clear = self._shortcut(np.array([self._point(ep, n) for n in found.nodes]), attempt)
            if clear:
                return self._result(ep, pts, start_xy, goal_xy, "visibility graph")
            logger.warning("visibility-graph path failed the grid check; falling back to grid A*")
        return self._fallback(ep, attempt, start_xy, goal_xy, may_escape)

    def _point(self, ep: Endpoints, node: int) -> FloatArray:
        if node == START:
            return ep.start
        if node == GOAL:
            return ep.goal
        return self.graph.pos[node]

    def _notch_nodes(self, live: npt.NDArray[np.int64], ep: Endpoints) -> npt.NDArray[np.bool_]:
        """Per node of ``live``: its corner lies within :data:`NOTCH_CELLS` of the start or goal.

        The graph's edges are pruned with each corner's wedge at the scale of its outline, which
        treats the notch of a one-cell staircase step as filled. A start or goal inside such a
        notch leaves through the corners next to it, so for those corners the exact wedge is used.
        """
        corners = self.graph.corner_points(live)
        near = np.zeros(len(live), dtype=bool)
        for point in (ep.start, ep.goal):
            near |= np.hypot(corners[:, 0] - point[0], corners[:, 1] - point[1]) < NOTCH_CELLS
        return near

    def _notch_edges(
        self, live: npt.NDArray[np.int64], notch: npt.NDArray[np.bool_], attempt: bool
    ) -> dict[int, dict[int, float]]:
        """Edges from the notch corners' nodes, tested with their exact wedge."""
        extra: dict[int, dict[int, float]] = {}
        for nid in live[notch].tolist():
            for other, cost in self._visible(
                live, self.graph.pos[nid], attempt, notch, exact_self=nid
            ).items():
                if other != nid:
                    extra.setdefault(nid, {})[other] = cost
                    extra.setdefault(other, {})[nid] = cost
        return extra

    def _shortcut(self, pts: FloatArray, attempt: bool) -> tuple[FloatArray, bool]:
        """Greedy string pulling, and the check of the result against the grid.

        From each kept point the path jumps to the farthest later point it sees, when that costs
        no more than the chain it replaces (node-to-node edges are range-limited, so in open space
        the graph path may chain through extra corners). Every segment of the result is one of the
        segments tested here, so this is also the final grid check.

        Returns:
            The shortened path (grid coordinates) and whether all its segments are clear.
        """
        n = len(pts)
        if n < 2:
            return pts, True
        # Consecutive segments and every chord that skips points, in one batch.
        i_idx, j_idx = np.triu_indices(n, k=1)
        cost = self.graph.edge_costs(self.costmap, pts[i_idx], pts[j_idx], attempt)
        consecutive = j_idx == i_idx + 1
        along = np.concatenate(([0.0], np.cumsum(cost[consecutive])))
        better = ~consecutive & (cost <= along[j_idx] - along[i_idx] + 1e-9)
        farthest = np.arange(1, n + 1)  # by default, the next point
        for i, j in zip(i_idx[better].tolist(), j_idx[better].tolist(), strict=True):
            farthest[i] = max(farthest[i], j)
        seg_cost = dict(zip(zip(i_idx.tolist(), j_idx.tolist(), strict=True), cost.tolist(), strict=True))
        keep = [0]
        while keep[-1] < n - 1:
            keep.append(int(farthest[keep[-1]]))
        clear = all(math.isfinite(seg_cost[(a, b)]) for a, b in itertools.pairwise(keep))
        return pts[keep], clear

    def _connect(
        self, live: npt.NDArray[np.int64], ep: Endpoints, attempt: bool, notch: npt.NDArray[np.bool_]
    ) -> tuple[dict[int, float], dict[int, float]]:
        """The start's and the goal's edges to the nodes they reach tangentially (one batch).

        Like node-to-node edges they are at most ``max_edge_length_m`` long (string pulling undoes
        most detours that causes); a point with no reachable node in range, in open space, is
        connected to every node it sees instead.
        """
        n = len(live)
        ids = np.concatenate([live, live])
        points = np.concatenate([np.broadcast_to(ep.start, (n, 2)), np.broadcast_to(ep.goal, (n, 2))])
        cost, reached = self._reach(ids, points, attempt, np.concatenate([notch, notch]), in_range=True)
        edges = []
        for half in (0, 1):
            mine = (reached >= half * n) & (reached < (half + 1) * n)
            if not mine.any():
                side = slice(half * n, (half + 1) * n)
                far_cost, far = self._reach(ids[side], points[side], attempt, notch)
                edges.append(dict(zip(live[far].tolist(), far_cost.tolist(), strict=True)))
            else:
                edges.append(dict(zip(ids[reached[mine]].tolist(), cost[mine].tolist(), strict=True)))
        return edges[0], edges[1]

    def _visible(
        self,
        ids: npt.NDArray[np.int64],
        point: FloatArray,
        attempt: bool,
        notch: npt.NDArray[np.bool_],
        exact_self: int = -1,
    ) -> dict[int, float]:
        """Cost of the segment from ``point`` to every node of ``ids`` in range it reaches tangentially.

        ``exact_self`` is the node at ``point`` when ``point`` is a node: its own tangency is tested
        too, with its exact wedge.
        """
        points = np.broadcast_to(point, (len(ids), 2))
        cost, reached = self._reach(ids, points, attempt, notch, exact_self, in_range=True)
        return dict(zip(ids[reached].tolist(), cost.tolist(), strict=True))

    def _reach(
        self,
        ids: npt.NDArray[np.int64],
        points: FloatArray,
        attempt: bool,
        notch: npt.NDArray[np.bool_],
        exact_self: int = -1,
        in_range: bool = False,
    ) -> tuple[FloatArray, npt.NDArray[np.int64]]:
        """Which segments ``points[k] -> node ids[k]`` are usable, and what they cost.

        Tangency at the nodes uses the exact wedge for notch nodes (``notch``, aligned with
        ``ids``) and the outline wedge otherwise. ``in_range`` keeps only segments up to
        ``max_edge_length_m``.

        Returns:
            The costs of the usable segments and their indices into ``ids``.
        """
        graph = self.graph
        idx = np.arange(len(ids))
        if in_range:  # first, as it is the cheapest test
            d = graph.pos[ids] - points
            idx = np.flatnonzero(
                d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] <= graph.max_edge_cells * graph.max_edge_cells
            )
        keep = graph.tangent_at(ids[idx], points[idx], exact=notch[idx])
        if exact_self >= 0:
            keep &= graph.tangent_at(np.full(len(idx), exact_self), graph.pos[ids[idx]], exact=True)
        idx = idx[keep]
        cost = graph.edge_costs(self.costmap, points[idx], graph.pos[ids[idx]], attempt)
        ok = np.isfinite(cost)
        return cost[ok], idx[ok]

    def path_clear_grid(self, grid_pts: FloatArray, attempt: bool) -> bool:
        """Whether every segment of a grid-coordinate polyline is clear in the current costmap."""
        if len(grid_pts) < 2:
            return True
        return bool(self.costmap.checker.clear(grid_pts[:-1], grid_pts[1:], attempt).all())

    def path_blocked(self, path_xy: npt.ArrayLike, attempt_unknown: bool | None = None) -> bool:
        """Whether a previously returned map-frame path now touches a blocked cell (re-plan then).

        An attempt through unknown space is blocked once the map reveals an obstacle on it. The
        escape segment from a snapped start (out of the inflation margin, or out of a pocket) to
        its free cell is not checked: the robot is already there.

        Args:
            path_xy: ``(N, 2)`` waypoints, metres, map frame (as returned by :meth:`plan`).
            attempt_unknown: whether unknown cells count as traversable; None uses the params.
        """
        attempt = self.params.attempt_unknown if attempt_unknown is None else attempt_unknown
        pts = self.costmap.to_grid(np.asarray(path_xy, dtype=np.float64).reshape(-1, 2))
        h, w = self.costmap.shape
        if len(pts) >= 2 and self._is_escape(pts[0], pts[1], attempt):
            pts = pts[1:]
        inside = (pts >= 0).all(axis=1) & (pts[:, 0] < h) & (pts[:, 1] < w)
        if not inside.all():
            return True
        return not self.path_clear_grid(pts, attempt)

    def _result(
        self, ep: Endpoints, grid_pts: FloatArray, start_xy: npt.ArrayLike, goal_xy: npt.ArrayLike, how: str
    ) -> PlanResult:
        world = world_path(self.costmap, ep, grid_pts, start_xy, goal_xy)
        note = f"{how}; {ep.note}" if ep.note else how
        return PlanResult.success(world, note)

    def _fallback(
        self,
        ep: Endpoints,
        attempt: bool,
        start_xy: npt.ArrayLike,
        goal_xy: npt.ArrayLike,
        may_escape: bool = False,
    ) -> PlanResult:
        labels = self._components(attempt)
        if labels[ep.start_cell] != labels[ep.goal_cell]:
            escaped = self._escape_start_pocket(ep, labels) if may_escape else None
            if escaped is not None:
                return self._search(escaped, attempt, start_xy, goal_xy, may_escape=False)
            return PlanResult.failure(PlanErrorCode.NO_PATH, "start and goal are not connected on the grid")
        if not self.params.fallback_to_grid:
            return PlanResult.failure(
                PlanErrorCode.NO_PATH, "visibility graph found no path (fallback disabled)"
            )
        logger.info("visibility graph found no path between connected cells; running grid A*")
        result = plan_on_grid(self.costmap, ep, attempt, self.params.unknown_cost_factor, start_xy, goal_xy)
        if not result.ok:
            return result
        return PlanResult.success(
            result.path, f"grid A* fallback; {result.message}" if result.message else "grid A* fallback"
        )

    def _snap_goal_to_start_side(self, ep: Endpoints, goal_xy: npt.ArrayLike, attempt: bool) -> Endpoints:
        """A snapped goal moved to the nearest cell (within the snap radius) the start can reach.

        The nearest traversable cell to a goal inside an obstacle can lie on the far side of a
        wall: a reachable one a little farther away is what the caller wants. Unchanged when the
        snapped cell is reachable or no reachable cell is within the radius.
        """
        labels = self._components(attempt)
        want = labels[ep.start_cell]
        if labels[ep.goal_cell] == want:
            return ep
        rc = self.costmap.to_grid(np.asarray(goal_xy, dtype=np.float64).reshape(2))
        cell = self._nearest_in_component(labels, want, rc, self.params.goal_snap_radius_m)
        if cell is None:
            return ep
        return dataclasses.replace(ep, goal=np.array([cell[0] + 0.5, cell[1] + 0.5]), goal_cell=cell)

    def _escape_start_pocket(self, ep: Endpoints, labels: npt.NDArray[np.int32]) -> Endpoints | None:
        """The start moved to the nearest cell (within the start snap radius) of the goal's component.

        A robot can stand where the inflated map leaves it a pocket no 4-connected path leaves: a
        diagonal chain of free cells between two inflated obstacles, one cell wide, that it
        squeezed into. Every goal is then "not connected", and a mission that blacklists them all
        gives up. The escape is a snapped start like one inside the inflation margin: the path
        begins with the short segment from the asked start to that cell. An inflated obstacle is
        at least two robot radii wide, more than the snap radius, so the escape never crosses
        one. None when no such cell is within the radius.
        """
        radius_m = self.params.start_snap_radius_m
        cell = self._nearest_in_component(labels, labels[ep.goal_cell], ep.start, radius_m)
        if cell is None:
            return None
        return dataclasses.replace(
            ep, start=np.array([cell[0] + 0.5, cell[1] + 0.5]), start_cell=cell, start_snapped=True
        )

    def _nearest_in_component(
        self, labels: npt.NDArray[np.int32], want: int, rc: FloatArray, radius_m: float
    ) -> tuple[int, int] | None:
        """The cell of component ``want`` nearest grid point ``rc`` within ``radius_m`` metres."""
        radius = radius_m / self.costmap.resolution
        return nearest_cell(lambda rows, cols: labels[rows, cols] == want, labels.shape, rc, radius)

    def _is_escape(self, a: FloatArray, b: FloatArray, attempt: bool) -> bool:
        """Whether the grid segment ``a -> b`` is a path's escape from a snapped start.

        It is when ``a``'s cell is not traversable (a start inside the inflation margin), or when
        the segment is blocked, no longer than the snap radius, and joins two cells that no
        4-connected path joins (a start in a pocket; see :meth:`_escape_start_pocket`).
        """
        h, w = self.costmap.shape
        ca, cb = _cell_of(a, h, w), _cell_of(b, h, w)
        if self.costmap.blocked[ca] or (not attempt and self.costmap.unknown[ca]):
            return True
        if float(np.hypot(*(b - a))) > self.params.start_snap_radius_m / self.costmap.resolution + 1.0:
            return False
        if bool(self.costmap.checker.clear(a[None], b[None], attempt)[0]):
            return False
        labels = self._components(attempt)
        return bool(labels[ca] != labels[cb])

    def _components(self, attempt: bool) -> npt.NDArray[np.int32]:
        """4-connected components of the traversable cells (what 8-moves without corner cutting connect)."""
        if attempt not in self._labels:
            mask = self.costmap.traversable(attempt).astype(np.uint8)
            _, labels = cv2.connectedComponents(mask, connectivity=4)
            self._labels[attempt] = np.asarray(labels, dtype=np.int32)
        return self._labels[attempt]


def _cell_of(rc: FloatArray, h: int, w: int) -> tuple[int, int]:
    return min(max(math.floor(rc[0]), 0), h - 1), min(max(math.floor(rc[1]), 0), w - 1)
