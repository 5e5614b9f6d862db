"""The visibility graph over convex obstacle vertices, built per tile and updated locally (FAR's idea).

Nodes come from :func:`skills.planning.polygons.tile_nodes`. An edge joins two nodes when

1. they are at most ``max_edge_cells`` apart (FAR connects nodes within a local range),
2. the segment passes both nodes *tangentially*: at each node's obstacle corner, the two sides of
   the obstacle's outline lie on the same side of the segment's line (a shortest path only bends
   around a corner that it wraps; other edges can never be on one - the reduced visibility graph;
   see :meth:`VisibilityGraph.tangent_at`), and
3. the segment touches no blocked cell (exact grid line of sight).

Edges that touch no unknown cell serve both kinds of query. Edges between two obstacle nodes that
touch unknown cells serve attempt queries only, which pay ``unknown_cost_factor`` on the unknown
fraction of their length. Nodes on the outline of unknown space get known-space edges only: in
attempt mode unknown space is no obstacle to wrap around.

Because each of these conditions depends only on the two nodes and the cells under the segment,
a local update stays exact: when cells change, the tiles whose windows touch them are
re-extracted; nodes that come out identical keep their id and edges, the others are dropped and
the new ones linked to every node within range; and every remaining candidate pair (in range and
tangent, visible or not - kept in a list) whose segment crosses a changed box is re-tested. The
graph afterwards equals the graph a full rebuild would give (node ids aside).

Positions are grid coordinates ``(row, col)`` in cells; lengths are in cells.
"""

from __future__ import annotations

import itertools
import logging
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt
from scipy.spatial import cKDTree

from skills.planning.costmap import CellBox, Costmap
from skills.planning.polygons import TileNodes, tile_nodes

logger = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

# Cells the contour window extends beyond its tile: covers what a node depends on beyond its vertex
# (its cell one step away, the outline up to two steps away), with slack. Sides longer than that are
# clipped at the window's edge, which keeps their direction.
WINDOW_MARGIN_CELLS = 8
TANGENT_SLACK = 0.02
"""Sine (about 1 degree) by which a line must cut into a corner to be pruned (see
:meth:`VisibilityGraph.tangent_at`); lines closer to tangent are kept, to be safe."""
# Candidate searches use a slightly larger radius; the exact range test is in _candidates.
_RANGE_SLACK = 1e-6


@dataclass(frozen=True)
class GraphUpdateStats:
    """What one graph update did.

    Attributes:
        tiles: tiles re-extracted.
        removed_nodes: nodes dropped.
        added_nodes: nodes created.
        pairs_tested: node pairs whose line of sight was (re)tested.
    """

    tiles: int
    removed_nodes: int
    added_nodes: int
    pairs_tested: int


class VisibilityGraph:
    """Nodes, edges and their local maintenance.

    Args:
        tile_cells: side of a tile, cells.
        tolerance_cells: obstacle polygon simplification tolerance, cells.
        max_edge_cells: longest edge, cells.
        unknown_cost_factor: multiplier (>= 1) on the part of an edge's length through unknown cells.
        unknown_tolerance_cells: simplification tolerance of unknown-space outlines, cells
            (default: ``tolerance_cells``).
    """

    def __init__(
        self,
        tile_cells: int,
        tolerance_cells: float,
        max_edge_cells: float,
        unknown_cost_factor: float,
        unknown_tolerance_cells: float | None = None,
    ) -> None:
        self.tile_cells = max(int(tile_cells), 1)
        self.tolerance_cells = float(tolerance_cells)
        self.unknown_tolerance_cells = float(
            tolerance_cells if unknown_tolerance_cells is None else unknown_tolerance_cells
        )
        self.max_edge_cells = float(max_edge_cells)
        self.unknown_cost_factor = float(unknown_cost_factor)
        self._shape = (0, 0)
        self._reset(capacity=64)

    def _reset(self, capacity: int) -> None:
        self.pos: FloatArray = np.zeros((capacity, 2))
        self._corner = np.zeros((capacity, 2))
        self._prev = np.zeros((capacity, 2))
        self._next = np.zeros((capacity, 2))
        self._oprev = np.zeros((capacity, 2))
        self._onext = np.zeros((capacity, 2))
        self._tip = np.zeros(capacity, dtype=bool)
        self.in_unknown = np.zeros(capacity, dtype=bool)
        self.on_outline = np.zeros(capacity, dtype=bool)
        self.alive = np.zeros(capacity, dtype=bool)
        self._count = 0
        # Ids of removed nodes, reused so that the arrays do not grow with every map update.
        self._free: list[int] = []
        self._tiles: dict[tuple[int, int], list[int]] = {}
        # Every pair in range and tangent at both ends (visible or not): only their visibility can
        # change with the map, so an update re-tests those of them that cross the changed cells.
        self._cand_i = np.zeros(0, dtype=np.int64)
        self._cand_j = np.zeros(0, dtype=np.int64)
        self.known_adj: dict[int, dict[int, float]] = {}
        self.attempt_adj: dict[int, dict[int, float]] = {}

    # ----------------------------------------------------------------------------------- queries
    @property
    def capacity(self) -> int:
        """Size of the per-node arrays (node ids are < capacity)."""
        return len(self.alive)

    @property
    def node_count(self) -> int:
        """Number of live nodes."""
        return int(self.alive.sum())

    @property
    def edge_count(self) -> int:
        """Number of undirected edges, known-space and attempt-only together."""
        known = sum(len(v) for v in self.known_adj.values())
        attempt_only = sum(len(v.keys() - self.known_adj[k].keys()) for k, v in self.attempt_adj.items())
        return (known + attempt_only) // 2

    def snapshot(
        self,
    ) -> tuple[list[tuple[float, ...]], set[tuple[str, tuple[float, ...], tuple[float, ...], float]]]:
        """The graph without ids: sorted node signatures and ``(kind, node, node, cost)`` edges.

        Two graphs with equal snapshots plan identically; tests compare a locally updated graph
        with a rebuilt one this way. ``kind`` is ``"known"`` or ``"attempt"``; costs are rounded
        to 1e-9 cells.
        """
        ids = np.flatnonzero(self.alive).tolist()
        sig = {nid: self.node_signature(nid) for nid in ids}
        edges = set()
        for kind, adj in (("known", self.known_adj), ("attempt", self.attempt_adj)):
            for a in ids:
                for b, cost in adj[a].items():
                    edges.add((kind, sig[a], sig[b], round(cost, 9)))
        return sorted(sig.values()), edges

    def adjacency(self, attempt_unknown: bool) -> dict[int, dict[int, float]]:
        """Node id -> {neighbour: cost}: known-space edges (lengths), or all edges (weighted costs)."""
        return self.attempt_adj if attempt_unknown else self.known_adj

    def usable(self, attempt_unknown: bool) -> IntArray:
        """Ids of the nodes a query may use (live; in known space unless unknown is attempted)."""
        mask = self.alive if attempt_unknown else self.alive & ~self.in_unknown
        return np.flatnonzero(mask)

    def corner_points(self, nodes: IntArray) -> FloatArray:
        """``(K, 2)`` grid coordinates of the obstacle corners the ``nodes`` wrap."""
        out: FloatArray = self._corner[nodes]
        return out

    def tangent_at(
        self, nodes: IntArray, points: FloatArray, exact: bool | npt.NDArray[np.bool_] = False
    ) -> npt.NDArray[np.bool_]:
        """Whether the segment from ``nodes[i]`` to ``points[i]`` may bend around the node's corner.

        The test is made at the obstacle corner the node wraps, not at the node (which sits about
        a cell outside it): the segment is rejected when the directions from the corner to its two
        sides lie strictly on opposite sides of the direction towards ``points[i]`` (by more than
        :data:`TANGENT_SLACK` in sine). Such a line runs into the obstacle right at the corner, so
        no shortest path bends there along it.

        By default the sides are those of the outline the corner belongs to, one-cell staircase
        steps looked past, which prunes far more on rounded and slanted obstacles; stored edges use
        it. ``exact`` (per node, or for all) uses the corner's own two sides instead: only they let
        a path into the notch of a single step, where a query's start or goal may sit.
        """
        nodes = np.ascontiguousarray(nodes, dtype=np.int64)
        pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
        own = np.ascontiguousarray(np.broadcast_to(np.asarray(exact, dtype=bool), (len(nodes),)))
        ok: npt.NDArray[np.bool_] = _tangent_kernel(
            self._corner, self._prev, self._next, self._oprev, self._onext, self._tip, nodes, pts, own
        )
        return ok

    def edge_costs(
        self, costmap: Costmap, p0: FloatArray, p1: FloatArray, attempt_unknown: bool
    ) -> FloatArray:
        """Cost of each segment ``p0[i] -> p1[i]`` (cells): ``inf`` when not clear in this mode."""
        counts = costmap.checker.counts(p0, p1)
        length = np.linalg.norm(p1 - p0, axis=1)
        frac = counts.unknown / counts.cells
        cost = length * (1.0 + (self.unknown_cost_factor - 1.0) * frac)
        ok = ~counts.blocked
        if not attempt_unknown:
            ok &= counts.unknown == 0
        return np.where(ok, cost, np.inf)

    # ------------------------------------------------------------------------------ maintenance
    def build(self, costmap: Costmap) -> None:
        """Extract every tile and link every pair of nodes (a full rebuild)."""
        self._shape = costmap.shape
        self._reset(capacity=64)
        for key in self._all_tiles():
            self._add_tile(costmap, key)
        ids = np.flatnonzero(self.alive)
        if len(ids) > 1:
            pairs = cKDTree(self.pos[ids]).query_pairs(
                self.max_edge_cells + _RANGE_SLACK, output_type="ndarray"
            )
            self._cand_i, self._cand_j = self._candidates(ids[pairs[:, 0]], ids[pairs[:, 1]])
            self._link(costmap, self._cand_i, self._cand_j, fresh=True)
        logger.debug("visibility graph built: %d nodes, %d edges", self.node_count, self.edge_count)

    def update(self, costmap: Costmap, changed: IntArray) -> GraphUpdateStats:
        """Bring the graph up to date after the class of the cells ``changed`` changed.

        The changed cells are grouped per tile, so that a ring of changes around a moving sensor
        does not re-test the pairs inside the ring.

        Args:
            costmap: the refreshed costmap.
            changed: ``(M, 2)`` ``(row, col)`` of the cells whose class changed.

        Returns:
            Counts of what was redone.
        """
        boxes = self._boxes_per_tile(changed)
        keys = sorted(
            {k for b in boxes for k in self._tiles_touching(b.grown(WINDOW_MARGIN_CELLS, self._shape))}
        )
        removed: list[int] = []
        added: list[IntArray] = []
        for key in keys:
            gone, ids = self._replace_tile(costmap, key)
            removed += gone
            added.append(ids)
        new_ids = np.concatenate(added) if added else np.zeros(0, dtype=np.int64)
        is_new = np.zeros(self.capacity, dtype=bool)
        is_new[new_ids] = True
        # Candidates of dropped nodes go (their ids may already be reused by new nodes).
        dropped = np.zeros(self.capacity, dtype=bool)
        dropped[removed] = True
        stale = dropped[self._cand_i] | dropped[self._cand_j]
        self._cand_i, self._cand_j = self._cand_i[~stale], self._cand_j[~stale]
        # Pairs of surviving nodes whose segment crosses the change: visibility may have changed.
        cross_i, cross_j = self._crossing(boxes)
        # Pairs with a new node: new against every live node in range (new-new pairs once).
        pair_i = np.zeros(0, dtype=np.int64)
        pair_j = np.zeros(0, dtype=np.int64)
        live = np.flatnonzero(self.alive)
        if len(new_ids) and len(live) > 1:
            tree = cKDTree(self.pos[live])
            hits = tree.query_ball_point(self.pos[new_ids], self.max_edge_cells + _RANGE_SLACK)
            # Every new node's neighbours in the order the tree lists them, new node by new node.
            sizes = np.fromiter((len(near) for near in hits), dtype=np.int64, count=len(hits))
            flat = np.fromiter(itertools.chain.from_iterable(hits), dtype=np.int64, count=int(sizes.sum()))
            pair_i = np.repeat(new_ids, sizes)
            pair_j = live[flat]
            keep = (pair_j != pair_i) & (~is_new[pair_j] | (pair_j > pair_i))
            pair_i, pair_j = pair_i[keep], pair_j[keep]
        fresh_i, fresh_j = self._candidates(pair_i, pair_j)
        self._cand_i = np.concatenate([self._cand_i, fresh_i])
        self._cand_j = np.concatenate([self._cand_j, fresh_j])
        tested = self._link(costmap, cross_i, cross_j)
        tested += self._link(costmap, fresh_i, fresh_j, fresh=True)
        return GraphUpdateStats(len(keys), len(removed), len(new_ids), tested)

    def _boxes_per_tile(self, cells: IntArray) -> list[CellBox]:
        """The bounding box of the changed cells within each tile."""
        rc = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
        n_c = -(-self._shape[1] // self.tile_cells)
        keys = (rc[:, 0] // self.tile_cells) * n_c + rc[:, 1] // self.tile_cells
        order = np.argsort(keys, kind="stable")
        keys, rc = keys[order], rc[order]
        starts = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]])
        ends = np.r_[starts[1:], len(keys)]
        boxes = []
        for a, b in zip(starts.tolist(), ends.tolist(), strict=True):
            part = rc[a:b]
            boxes.append(
                CellBox(
                    int(part[:, 0].min()),
                    int(part[:, 0].max()) + 1,
                    int(part[:, 1].min()),
                    int(part[:, 1].max()) + 1,
                )
            )
        return boxes

    def _crossing(self, boxes: list[CellBox]) -> tuple[IntArray, IntArray]:
        """The candidate pairs whose segment may touch a cell of any of ``boxes``."""
        i, j = self._cand_i, self._cand_j
        if len(i) == 0 or not boxes:
            return i[:0], j[:0]
        # Boxes grown by one cell: a segment touching a cell of the box meets the grown box.
        lo = np.array([[b.r0 - 1.0, b.c0 - 1.0] for b in boxes])
        hi = np.array([[b.r1 + 1.0, b.c1 + 1.0] for b in boxes])
        touch = _crossing_kernel(self.pos, i, j, lo, hi)
        return i[touch], j[touch]

    def _candidates(self, i: IntArray, j: IntArray) -> tuple[IntArray, IntArray]:
        """The pairs in range and tangent at both ends (both tests depend on the two nodes only)."""
        if len(i) == 0:
            return i, j
        # Exact range test (integer offsets between cell centres), so that a pair at exactly the
        # limit is decided the same way by a full build and an update.
        d = self.pos[j] - self.pos[i]
        in_range = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] <= self.max_edge_cells * self.max_edge_cells
        i, j = i[in_range], j[in_range]
        keep = self.tangent_at(i, self.pos[j]) & self.tangent_at(j, self.pos[i])
        return i[keep], j[keep]

    def _link(
        self,
        costmap: Costmap,
        i: IntArray,
        j: IntArray,
        fresh: bool = False,
    ) -> int:
        """(Re)compute the edge of every candidate pair ``(i[k], j[k])``; the number of LoS tests.

        ``fresh`` means no pair has an edge yet (new nodes, or a full build), so nothing needs
        dropping.
        """
        if len(i) == 0:
            return 0
        counts = costmap.checker.counts(self.pos[i], self.pos[j])
        visible = ~counts.blocked
        stale = np.flatnonzero(~visible) if not fresh else np.zeros(0, dtype=np.int64)
        for a, b in zip(i[stale].tolist(), j[stale].tolist(), strict=True):
            if b in self.attempt_adj[a] or b in self.known_adj[a]:
                self._drop_edge(a, b)
        iv, jv = i[visible], j[visible]
        length = np.linalg.norm(self.pos[jv] - self.pos[iv], axis=1)
        unknown = counts.unknown[visible]
        frac = unknown / counts.cells[visible]
        cost = length * (1.0 + (self.unknown_cost_factor - 1.0) * frac)
        known = unknown == 0
        # Through unknown space only obstacle-to-obstacle edges are kept (see the module doc).
        attemptable = known | ~(self.on_outline[iv] | self.on_outline[jv])
        rows = zip(
            iv.tolist(),
            jv.tolist(),
            known.tolist(),
            attemptable.tolist(),
            length.tolist(),
            cost.tolist(),
            strict=True,
        )
        attempt_adj, known_adj = self.attempt_adj, self.known_adj
        for a, b, kn, att, ln, co in rows:
            if att:
                attempt_adj[a][b] = co
                attempt_adj[b][a] = co
            elif not fresh:
                attempt_adj[a].pop(b, None)
                attempt_adj[b].pop(a, None)
            if kn:
                known_adj[a][b] = ln
                known_adj[b][a] = ln
            elif not fresh:
                known_adj[a].pop(b, None)
                known_adj[b].pop(a, None)
        return len(i)

    def _drop_edge(self, a: int, b: int) -> None:
        for adj in (self.attempt_adj, self.known_adj):
            adj[a].pop(b, None)
            adj[b].pop(a, None)

    # ------------------------------------------------------------------------------------ tiles
    def _all_tiles(self) -> list[tuple[int, int]]:
        n_r = -(-self._shape[0] // self.tile_cells)
        n_c = -(-self._shape[1] // self.tile_cells)
        return [(tr, tc) for tr in range(n_r) for tc in range(n_c)]

    def _tiles_touching(self, box: CellBox) -> list[tuple[int, int]]:
        t = self.tile_cells
        if box.is_empty:
            return []
        return [
            (tr, tc)
            for tr in range(box.r0 // t, (box.r1 - 1) // t + 1)
            for tc in range(box.c0 // t, (box.c1 - 1) // t + 1)
        ]

    def _tile_box(self, key: tuple[int, int]) -> CellBox:
        t = self.tile_cells
        return CellBox(
            key[0] * t,
            min((key[0] + 1) * t, self._shape[0]),
            key[1] * t,
            min((key[1] + 1) * t, self._shape[1]),
        )

    def _drop_nodes(self, ids: list[int]) -> None:
        for nid in ids:
            for adj in (self.attempt_adj, self.known_adj):
                for nbr in adj.pop(nid, {}):
                    adj[nbr].pop(nid, None)
            self.alive[nid] = False
        self._free.extend(ids)

    def _extract(self, costmap: Costmap, key: tuple[int, int]) -> TileNodes:
        return tile_nodes(
            costmap.blocked,
            costmap.unknown,
            self._tile_box(key),
            WINDOW_MARGIN_CELLS,
            self.tolerance_cells,
            self.unknown_tolerance_cells,
        )

    def _add_tile(self, costmap: Costmap, key: tuple[int, int]) -> IntArray:
        """Extract the nodes of one tile; their ids."""
        return self._insert(key, self._extract(costmap, key), [])

    def _replace_tile(self, costmap: Costmap, key: tuple[int, int]) -> tuple[list[int], IntArray]:
        """Re-extract a tile, keeping the nodes that came out identical (with their edges).

        Returns:
            The ids of the nodes dropped and of the nodes created (a dropped id may be reused).
        """
        found = self._extract(costmap, key)
        old = {self.node_signature(nid): nid for nid in self._tiles.pop(key, [])}
        fresh_rows, kept = [], []
        for row in range(len(found)):
            nid = old.pop(_signature_of(found, row), -1)
            if nid >= 0:
                kept.append(nid)
            else:
                fresh_rows.append(row)
        gone = list(old.values())
        self._drop_nodes(gone)
        return gone, self._insert(key, _take(found, fresh_rows), kept)

    def node_signature(self, nid: int) -> tuple[float, ...]:
        """What identifies node ``nid`` independently of its id: position, corner and flags."""
        return (
            *self.pos[nid].tolist(),
            *self._corner[nid].tolist(),
            *self._prev[nid].tolist(),
            *self._next[nid].tolist(),
            *self._oprev[nid].tolist(),
            *self._onext[nid].tolist(),
            float(self._tip[nid]),
            float(self.in_unknown[nid]),
            float(self.on_outline[nid]),
        )

    def _insert(self, key: tuple[int, int], found: TileNodes, kept: list[int]) -> IntArray:
        ids = self._append(found) if len(found) else np.zeros(0, dtype=np.int64)
        for nid in ids.tolist():
            self.attempt_adj[nid] = {}
            self.known_adj[nid] = {}
        if kept or len(ids):
            self._tiles[key] = kept + ids.tolist()
        return ids

    def _append(self, found: TileNodes) -> IntArray:
        n = len(found)
        reused = [self._free.pop() for _ in range(min(n, len(self._free)))]
        fresh = n - len(reused)
        if self._count + fresh > self.capacity:
            self._grow(max(2 * self.capacity, self._count + fresh))
        ids = np.array(reused + list(range(self._count, self._count + fresh)), dtype=np.int64)
        self._count += fresh
        self.pos[ids] = found.cells + 0.5
        self._corner[ids] = found.corner_pts
        self._prev[ids] = found.prev_pts
        self._next[ids] = found.next_pts
        self._oprev[ids] = found.outline_prev_pts
        self._onext[ids] = found.outline_next_pts
        self._tip[ids] = found.always_tangent
        self.in_unknown[ids] = found.in_unknown
        self.on_outline[ids] = found.on_unknown_outline
        self.alive[ids] = True
        return ids

    def _grow(self, capacity: int) -> None:
        def grown(a: npt.NDArray[np.generic]) -> npt.NDArray[np.generic]:
            out = np.zeros((capacity, *a.shape[1:]), dtype=a.dtype)
            out[: len(a)] = a
            return out

        self.pos = grown(self.pos)  # type: ignore[assignment]
        self._corner = grown(self._corner)  # type: ignore[assignment]
        self._prev = grown(self._prev)  # type: ignore[assignment]
        self._next = grown(self._next)  # type: ignore[assignment]
        self._oprev = grown(self._oprev)  # type: ignore[assignment]
        self._onext = grown(self._onext)  # type: ignore[assignment]
        self._tip = grown(self._tip)  # type: ignore[assignment]
        self.in_unknown = grown(self.in_unknown)  # type: ignore[assignment]
        self.on_outline = grown(self.on_outline)  # type: ignore[assignment]
        self.alive = grown(self.alive)  # type: ignore[assignment]


def _signature_of(found: TileNodes, row: int) -> tuple[float, ...]:
    """What identifies a node: the same tuple as :meth:`VisibilityGraph.node_signature`."""
    return (
        float(found.cells[row, 0]) + 0.5,
        float(found.cells[row, 1]) + 0.5,
        *found.corner_pts[row].tolist(),
        *found.prev_pts[row].tolist(),
        *found.next_pts[row].tolist(),
        *found.outline_prev_pts[row].tolist(),
        *found.outline_next_pts[row].tolist(),
        float(found.always_tangent[row]),
        float(found.in_unknown[row]),
        float(found.on_unknown_outline[row]),
    )


def _take(found: TileNodes, rows: list[int]) -> TileNodes:
    idx = np.asarray(rows, dtype=np.int64)
    return TileNodes(
        found.cells[idx],
        found.corner_pts[idx],
        found.prev_pts[idx],
        found.next_pts[idx],
        found.outline_prev_pts[idx],
        found.outline_next_pts[idx],
        found.always_tangent[idx],
        found.in_unknown[idx],
        found.on_unknown_outline[idx],
    )


@numba.njit(cache=True)
def _tangent_kernel(
    corner: FloatArray,
    prev: FloatArray,
    nxt: FloatArray,
    oprev: FloatArray,
    onext: FloatArray,
    tip: npt.NDArray[np.bool_],
    nodes: IntArray,
    points: FloatArray,
    own: npt.NDArray[np.bool_],
) -> npt.NDArray[np.bool_]:  # pragma: no cover - compiled
    """:meth:`VisibilityGraph.tangent_at` per node (grid coordinates, cells): the sines of the angles
    from the direction corner -> point to the corner's two sides (its own sides where ``own``, the
    outline's otherwise), the same float arithmetic as the vectorised form it replaced."""
    out = np.empty(nodes.shape[0], dtype=np.bool_)
    for k in range(nodes.shape[0]):
        n = nodes[k]
        cx, cy = corner[n, 0], corner[n, 1]
        dx, dy = points[k, 0] - cx, points[k, 1] - cy
        scale_d = np.hypot(dx, dy)
        if own[k]:
            ax, ay, bx, by = prev[n, 0] - cx, prev[n, 1] - cy, nxt[n, 0] - cx, nxt[n, 1] - cy
        else:
            ax, ay, bx, by = oprev[n, 0] - cx, oprev[n, 1] - cy, onext[n, 0] - cx, onext[n, 1] - cy
        sa = (dx * ay - dy * ax) / (scale_d * np.hypot(ax, ay) + 1e-12)
        sb = (dx * by - dy * bx) / (scale_d * np.hypot(bx, by) + 1e-12)
        through = (sa > TANGENT_SLACK and sb < -TANGENT_SLACK) or (sa < -TANGENT_SLACK and sb > TANGENT_SLACK)
        out[k] = tip[n] or not through
    return out


@numba.njit(cache=True)
def _crossing_kernel(
    pos: FloatArray, i: IntArray, j: IntArray, lo: FloatArray, hi: FloatArray
) -> npt.NDArray[np.bool_]:  # pragma: no cover - compiled
    """Per pair ``(i[k], j[k])``: the segment between the nodes' positions (grid coordinates) has a
    bounding box that overlaps one of the boxes ``[lo[b], hi[b]]`` and meets one of them
    (a Liang-Barsky test)."""
    out = np.zeros(i.shape[0], dtype=np.bool_)
    n_boxes = lo.shape[0]
    for k in range(i.shape[0]):
        p0r, p0c = pos[i[k], 0], pos[i[k], 1]
        p1r, p1c = pos[j[k], 0], pos[j[k], 1]
        lo_r, hi_r = min(p0r, p1r), max(p0r, p1r)
        lo_c, hi_c = min(p0c, p1c), max(p0c, p1c)
        overlap = False
        for b in range(n_boxes):
            if lo_r <= hi[b, 0] and lo_c <= hi[b, 1] and hi_r >= lo[b, 0] and hi_c >= lo[b, 1]:
                overlap = True
                break
        if not overlap:
            continue
        dr, dc = p1r - p0r, p1c - p0c
        for b in range(n_boxes):
            t0, t1 = 0.0, 1.0
            for axis in range(2):
                p, da = (p0r, dr) if axis == 0 else (p0c, dc)
                if da == 0.0:
                    inside = lo[b, axis] <= p <= hi[b, axis]
                    t_enter, t_exit = (0.0, 1.0) if inside else (2.0, -1.0)
                else:
                    ta = (lo[b, axis] - p) / da
                    tb = (hi[b, axis] - p) / da
                    t_enter, t_exit = min(ta, tb), max(ta, tb)
                t0 = max(t0, t_enter)
                t1 = min(t1, t_exit)
            if t0 <= t1:
                out[k] = True
                break
    return out
