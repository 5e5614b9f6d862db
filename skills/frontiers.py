"""Frontier cells of the occupancy grid, kept up to date incrementally, and their clusters (paper 3.2.1).

A *frontier* cell is FREE with at least one UNKNOWN **4-neighbour** (up, down, left, right).
Why 4 and not 8: a free cell that touches unknown space only across a corner usually sits where two
known cells meet diagonally (a wall corner); the robot cannot see or step into that unknown cell
straight across an edge, so 8-neighbour frontiers appear "through" wall corners and produce
goals that reveal nothing. The 4-neighbourhood also keeps what a cell's status depends on small
(the cell and its 4 neighbours), which bounds what the incremental update must re-test around a
changed cell. Cells outside the grid count as *not* unknown: the map edge is not something to
explore. Clustering (BFS over frontier cells) uses 8-connectivity by default, because a diagonal
frontier under the 4-rule is a staircase whose cells touch only at corners and must stay one
cluster.

Incremental maintenance: after every grid update the paper re-tests only the cells of the forward
FoV wedge (eq. 1). That alone goes stale where the LiDAR (360 degrees) changed cells outside the
camera wedge, so :class:`FrontierMap` also re-tests every changed cell and its 4-neighbours, the
exact set of cells whose status can change. The maintained mask therefore always equals
:func:`full_frontier_mask` of the current state. Each update works on the bounding boxes of the
wedge and of the changed cells only, never on the whole grid.

Grid cells are ``(row, col)`` with ``row`` along +y and ``col`` along +x; positions are metres in
the map frame; angles are radians, counter-clockwise from +x.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

from memory.occupancy import FREE, UNKNOWN, GridUpdate, OccupancyGrid
from memory.types import Pose2D

logger = logging.getLogger(__name__)

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]
# A cell box (r0, r1, c0, c1), ends exclusive.
Box = tuple[int, int, int, int]

# Side of the square tiles whose frontier counts let us list frontier cells without a full scan.
_TILE = 64
# Scattered changed cells are re-tested one by one when their bounding box is this many times
# larger than the cells themselves (a box scan would then cost more than the gathers).
_SPARSE_BOX_FACTOR = 64
# Tolerance on the wedge's angular edge so that cells exactly on it are in (float ties).
_EDGE_EPS = 1e-9
# Relative tolerance of the geodesic band boundaries (float sums of cell steps).
_BAND_EPS = 1e-9
# More cells flipped than this since the last clustering: cluster everything again (cheaper than
# gathering the neighbourhoods of that many cells).
_FULL_RECLUSTER_CELLS = 200_000
# The 3 x 3 neighbourhood offsets (the cell itself included) around a flipped cell.
_RING_ROWS = np.repeat(np.arange(-1, 2, dtype=np.int64), 3)
_RING_COLS = np.tile(np.arange(-1, 2, dtype=np.int64), 3)


class FrontierError(ValueError):
    """A frontier request that cannot be served (wrong grid shape, out-of-grid changed cells)."""


@dataclass(frozen=True)
class FrontierParams:
    """Parameters of frontier detection and clustering.

    Attributes:
        hfov_rad: horizontal field of view of the camera wedge re-tested each update, radians
            (default 87 degrees, an Intel RealSense D435 colour camera).
        max_range_m: R of eq. 1, the maximum effective sensor range of the wedge, metres.
        min_cluster_cells: clusters with fewer cells are dropped (noise), cells.
        large_cluster_cells: clusters with at least this many cells are represented by points
            sampled along them; smaller ones by their (snapped) centroid, cells.
        sample_spacing_m: spacing of the points sampled along a large cluster, metres (geodesic,
            along the frontier).
        connectivity: neighbourhood of the BFS clustering, 4 or 8 (cells).
        retest_changed_cells: also re-test changed cells and their neighbours (beyond the paper's
            wedge-only rule); with ``False`` the mask may go stale outside the wedge. Flag, no unit.
    """

    hfov_rad: float = math.radians(87.0)
    max_range_m: float = 8.0
    min_cluster_cells: int = 5
    large_cluster_cells: int = 40
    sample_spacing_m: float = 1.5
    connectivity: int = 8
    retest_changed_cells: bool = True

    def __post_init__(self) -> None:
        if not 0.0 < self.hfov_rad <= 2.0 * math.pi:
            raise ValueError(f"hfov_rad must be in (0, 2*pi] rad, got {self.hfov_rad}")
        if self.max_range_m <= 0.0:
            raise ValueError(f"max_range_m must be > 0 m, got {self.max_range_m}")
        if self.min_cluster_cells < 1:
            raise ValueError(f"min_cluster_cells must be >= 1, got {self.min_cluster_cells}")
        if self.large_cluster_cells < 1:
            raise ValueError(f"large_cluster_cells must be >= 1, got {self.large_cluster_cells}")
        if self.sample_spacing_m <= 0.0:
            raise ValueError(f"sample_spacing_m must be > 0 m, got {self.sample_spacing_m}")
        if self.connectivity not in (4, 8):
            raise ValueError(f"connectivity must be 4 or 8, got {self.connectivity}")


@dataclass(frozen=True)
class FrontierCluster:
    """One connected group of frontier cells and its target points.

    Attributes:
        id: index of the cluster in the list returned for the current mask version (clusters are
            ordered by their first cell in row-major order); not stable across mask changes.
        cells: ``(M, 2)`` int64 ``(row, col)`` of the cluster's cells, row-major order.
        size: ``M``, the number of cells.
        points_xy: ``(P, 2)`` target points, metres, map frame (centres of frontier cells).
        points_rc: ``(P, 2)`` int64 ``(row, col)`` of the cells under ``points_xy``.
    """

    id: int
    cells: IntArray
    size: int
    points_xy: FloatArray
    points_rc: IntArray


@dataclass(frozen=True)
class FrontierTargets:
    """All frontier target points flat, for vectorised scoring.

    Attributes:
        points_xy: ``(N, 2)`` target points, metres, map frame.
        cluster_index: ``(N,)`` int64 index of each point's cluster in the cluster list; ``-1``
            for a view target point (:mod:`skills.view_coverage`).
        cluster_size: ``(N,)`` int64 size of each point's cluster (a view point: of its unviewed
            component), cells.
        unviewed_ratio: ``None`` when every point is a LiDAR frontier point; otherwise ``(N,)``,
            NaN for the frontier points and, for each view target point, the unviewed share of
            its room's free cells, in ``[0, 1]``.
    """

    points_xy: FloatArray
    cluster_index: IntArray
    cluster_size: IntArray
    unviewed_ratio: FloatArray | None = None

    @property
    def is_view(self) -> BoolArray:
        """``(N,)`` True for the view target points."""
        if self.unviewed_ratio is None:
            return np.zeros(len(self.points_xy), dtype=bool)
        return ~np.isnan(self.unviewed_ratio)


def full_frontier_mask(state: npt.NDArray[np.int8]) -> BoolArray:
    """Frontier cells of a whole grid by one numpy scan (the reference the incremental map matches).

    Args:
        state: ``(H, W)`` int8 occupancy states (UNKNOWN -1 / FREE 0 / OCCUPIED 1).

    Returns:
        ``(H, W)`` bool, True at FREE cells with an UNKNOWN 4-neighbour.
    """
    unknown = state == UNKNOWN
    near_unknown = np.zeros_like(unknown)
    near_unknown[1:, :] |= unknown[:-1, :]
    near_unknown[:-1, :] |= unknown[1:, :]
    near_unknown[:, 1:] |= unknown[:, :-1]
    near_unknown[:, :-1] |= unknown[:, 1:]
    near_unknown &= state == FREE
    return near_unknown


def frontier_block(state: npt.NDArray[np.int8], r0: int, r1: int, c0: int, c1: int) -> BoolArray:
    """Frontier test of the cells ``[r0, r1) x [c0, c1)`` only, reading one ring of cells around them.

    Args:
        state: ``(H, W)`` int8 occupancy states.
        r0: first row (inclusive); r1: last row (exclusive); c0, c1: the same for columns.

    Returns:
        ``(r1 - r0, c1 - c0)`` bool frontier mask of the block.
    """
    h, w = state.shape
    pr0, pr1, pc0, pc1 = max(r0 - 1, 0), min(r1 + 1, h), max(c0 - 1, 0), min(c1 + 1, w)
    # Padded with "not unknown" so the grid edge never makes a frontier.
    unknown = np.zeros((r1 - r0 + 2, c1 - c0 + 2), dtype=bool)
    unknown[pr0 - r0 + 1 : pr1 - r0 + 1, pc0 - c0 + 1 : pc1 - c0 + 1] = state[pr0:pr1, pc0:pc1] == UNKNOWN
    near = unknown[:-2, 1:-1] | unknown[2:, 1:-1]
    near |= unknown[1:-1, :-2]
    near |= unknown[1:-1, 2:]
    near &= state[r0:r1, c0:c1] == FREE
    return near


def _frontier_cells_test(state: npt.NDArray[np.int8], rows: IntArray, cols: IntArray) -> BoolArray:
    """Frontier test of scattered cells (in-grid ``rows``/``cols`` arrays of equal length)."""
    h, w = state.shape
    near = np.zeros(rows.shape, dtype=bool)
    for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        nr, nc = rows + dr, cols + dc
        inside = (nr >= 0) & (nr < h) & (nc >= 0) & (nc < w)
        near |= inside & (state[np.clip(nr, 0, h - 1), np.clip(nc, 0, w - 1)] == UNKNOWN)
    return near & (state[rows, cols] == FREE)


def in_fov_wedge(
    dx: npt.ArrayLike, dy: npt.ArrayLike, yaw: float, hfov_rad: float, max_range_m: float
) -> BoolArray:
    """Eq. 1: whether offsets from the robot lie in its forward wedge.

    ``|wrap(atan2(dy, dx) - yaw)| <= hfov/2`` is evaluated as ``d . h >= |d| cos(hfov/2)`` with
    ``h`` the heading unit vector: the angle between ``d`` and ``h`` is the wrapped angular offset
    (in ``[0, pi]``, where cos is monotonic), so no explicit wrapping or arctan is needed.
    The robot's own position (``d = 0``) is inside.

    Args:
        dx: offsets along map x, metres (any shape, broadcast with ``dy``); float32 inputs are
            computed in float32 (faster, for callers that only need cell-level accuracy).
        dy: offsets along map y, metres.
        yaw: robot heading, radians, map frame.
        hfov_rad: full horizontal field of view, radians.
        max_range_m: wedge radius R, metres.

    Returns:
        bool array of the broadcast shape.
    """
    ddx, ddy = np.asarray(dx), np.asarray(dy)
    if not (np.issubdtype(ddx.dtype, np.floating) and np.issubdtype(ddy.dtype, np.floating)):
        ddx, ddy = ddx.astype(np.float64), ddy.astype(np.float64)
    dist = np.sqrt(ddx * ddx + ddy * ddy)
    inside = dist <= max_range_m
    if hfov_rad < 2.0 * math.pi:
        along = ddx * math.cos(yaw) + ddy * math.sin(yaw)
        inside &= along >= dist * (math.cos(hfov_rad / 2.0) - _EDGE_EPS)
    return inside


def _wedge_box(grid: OccupancyGrid, pose: Pose2D, params: FrontierParams) -> Box | None:
    """Cell bounding box ``(r0, r1, c0, c1)`` (exclusive ends) of the wedge, or None if off the grid."""
    half, radius = params.hfov_rad / 2.0, params.max_range_m
    angles = [pose.yaw - half, pose.yaw + half]
    # The arc reaches an axis extreme where a cardinal direction falls inside the wedge.
    for k in range(4):
        offset = math.remainder(k * math.pi / 2.0 - pose.yaw, 2.0 * math.pi)
        if abs(offset) <= half:
            angles.append(k * math.pi / 2.0)
    xs = [pose.x] + [pose.x + radius * math.cos(a) for a in angles]
    ys = [pose.y] + [pose.y + radius * math.sin(a) for a in angles]
    res, (x0, y0) = grid.resolution, grid.origin
    h, w = grid.shape
    # One cell of margin absorbs floor() rounding at the box edges.
    c0 = max(math.floor((min(xs) - x0) / res) - 1, 0)
    c1 = min(math.floor((max(xs) - x0) / res) + 2, w)
    r0 = max(math.floor((min(ys) - y0) / res) - 1, 0)
    r1 = min(math.floor((max(ys) - y0) / res) + 2, h)
    if r0 >= r1 or c0 >= c1:
        return None
    return r0, r1, c0, c1


class FrontierMap:
    """The frontier mask of one occupancy grid, maintained update by update.

    The map starts empty, which is the frontier mask of an all-unknown grid; call :meth:`rebuild`
    when attaching to a grid that already holds observations.

    Args:
        shape: ``(H, W)`` of the grid, cells.
        params: detection and clustering parameters.
    """

    def __init__(self, shape: tuple[int, int], params: FrontierParams | None = None) -> None:
        self.params = params if params is not None else FrontierParams()
        self._shape = (int(shape[0]), int(shape[1]))
        h, w = self._shape
        self._tile_rows, self._tile_cols = -(-h // _TILE), -(-w // _TILE)
        # Padded to whole tiles so the (tile, row, tile, col) view below needs no copy.
        self._mask = np.zeros((self._tile_rows * _TILE, self._tile_cols * _TILE), dtype=bool)
        self._tile_counts = np.zeros(self._tile_rows * self._tile_cols, dtype=np.int64)
        self._version = 0
        self._cluster_cache: tuple[tuple[object, ...], list[FrontierCluster]] | None = None
        self._components: _ComponentIndex | None = None
        # Flat (row * W + col) indices of the cells flipped since the last clustering.
        self._flipped: list[IntArray] = []
        self._flipped_count = 0

    @property
    def shape(self) -> tuple[int, int]:
        """``(H, W)`` of the grid, cells."""
        return self._shape

    @property
    def mask(self) -> BoolArray:
        """``(H, W)`` read-only view of the current frontier mask."""
        view = self._mask[: self._shape[0], : self._shape[1]]
        view.flags.writeable = False
        return view

    @property
    def version(self) -> int:
        """Counter that increases whenever the mask changes (clusters are cached per version)."""
        return self._version

    @property
    def count(self) -> int:
        """Number of frontier cells."""
        return int(self._tile_counts.sum())

    def rebuild(self, grid: OccupancyGrid) -> None:
        """Recompute the whole mask from ``grid`` by a full scan (attach to a non-empty grid)."""
        self._check_shape(grid)
        h, w = self._shape
        self._mask[:h, :w] = full_frontier_mask(grid.state)
        tiles = self._mask.reshape(self._tile_rows, _TILE, self._tile_cols, _TILE)
        self._tile_counts = tiles.sum(axis=(1, 3)).ravel().astype(np.int64)
        self._version += 1
        self._forget_components()

    def update(self, grid: OccupancyGrid, update: GridUpdate, pose: Pose2D) -> None:
        """Re-test the wedge of eq. 1 at ``pose`` and (by default) every changed cell and its neighbours.

        Args:
            grid: the occupancy grid *after* the integration that produced ``update``.
            update: what that integration changed (``changed`` is all that is read).
            pose: the robot pose of the observation, map frame.

        Raises:
            FrontierError: ``grid`` has another shape, or a changed cell lies outside the grid.
        """
        self._check_shape(grid)
        state = grid.state
        wedge = _wedge_box(grid, pose, self.params)
        wedge_job: tuple[Box, BoolArray] | None = None
        if wedge is not None:
            r0, r1, c0, c1 = wedge
            res, (x0, y0) = grid.resolution, grid.origin
            # Offsets in float64 (map coordinates can be large), the wedge test in float32: the
            # wedge only picks what to re-test, exactness comes from the changed-cell rule.
            dx = (x0 + (np.arange(c0, c1) + 0.5) * res - pose.x).astype(np.float32)
            dy = (y0 + (np.arange(r0, r1) + 0.5) * res - pose.y).astype(np.float32)
            inside = in_fov_wedge(
                dx[None, :], dy[:, None], pose.yaw, self.params.hfov_rad, self.params.max_range_m
            )
            wedge_job = (wedge, inside)
        changed_job = None
        if self.params.retest_changed_cells and len(update.changed) > 0:
            changed_job = self._changed_job(state, update.changed)
        for box, retest in self._merge_jobs(wedge_job, changed_job):
            self._retest_box(state, box, retest)

    def frontier_cells(self) -> IntArray:
        """``(N, 2)`` int64 ``(row, col)`` of all frontier cells, row-major; reads non-empty tiles only."""
        tiles = np.flatnonzero(self._tile_counts)
        if len(tiles) == 0:
            return np.zeros((0, 2), dtype=np.int64)
        tile_r, tile_c = np.divmod(tiles, self._tile_cols)
        blocks = self._mask.reshape(self._tile_rows, _TILE, self._tile_cols, _TILE)[tile_r, :, tile_c, :]
        k, r, c = np.nonzero(blocks)
        rows = tile_r[k] * _TILE + r
        cols = tile_c[k] * _TILE + c
        order = np.argsort(rows * self._shape[1] + cols, kind="stable")
        return np.stack([rows[order], cols[order]], axis=1).astype(np.int64)

    def clusters(self, grid: OccupancyGrid) -> list[FrontierCluster]:
        """Frontier clusters with their target points, equal to :func:`cluster_frontier_cells` of
        :meth:`frontier_cells`.

        Cached per mask version; after a change only the components within one cell of a flipped
        cell are clustered again (the others keep their clusters, renumbered by first cell), so the
        cost follows the size of the change, not of the whole frontier.
        """
        self._check_shape(grid)
        key = (self._version, grid.resolution, grid.origin, self.params)
        if self._cluster_cache is not None and self._cluster_cache[0] == key:
            return self._cluster_cache[1]
        geometry = (grid.resolution, grid.origin, self.params)
        index = self._components
        if index is None or index.geometry != geometry or self._flipped_count > _FULL_RECLUSTER_CELLS:
            index = _ComponentIndex(self._shape, geometry)
            index.add(self.frontier_cells(), grid, self.params)
            self._components = index
        elif self._flipped:
            index.recluster_around(np.concatenate(self._flipped), self.mask, grid, self.params)
        self._flipped.clear()
        self._flipped_count = 0
        found = index.ordered_clusters()
        self._cluster_cache = (key, found)
        return found

    def target_points(self, grid: OccupancyGrid) -> FrontierTargets:
        """All clusters' target points as flat arrays (see :class:`FrontierTargets`)."""
        return flatten_targets(self.clusters(grid))

    def _check_shape(self, grid: OccupancyGrid) -> None:
        if grid.shape != self._shape:
            raise FrontierError(f"grid shape {grid.shape} differs from the frontier map's {self._shape}")

    def _changed_job(self, state: npt.NDArray[np.int8], changed: IntArray) -> tuple[Box, BoolArray] | None:
        """The box and mask of changed cells plus 4-neighbours; scattered sets are re-tested here."""
        h, w = self._shape
        rows, cols = changed[:, 0], changed[:, 1]
        if rows.min() < 0 or rows.max() >= h or cols.min() < 0 or cols.max() >= w:
            raise FrontierError("a changed cell lies outside the grid")
        r0, r1 = max(int(rows.min()) - 1, 0), min(int(rows.max()) + 2, h)
        c0, c1 = max(int(cols.min()) - 1, 0), min(int(cols.max()) + 2, w)
        if (r1 - r0) * (c1 - c0) > _SPARSE_BOX_FACTOR * 5 * len(rows):
            self._retest_scattered(state, rows, cols)
            return None
        seed = np.zeros((r1 - r0, c1 - c0), dtype=bool)
        seed[rows - r0, cols - c0] = True
        touched = seed.copy()
        touched[1:, :] |= seed[:-1, :]
        touched[:-1, :] |= seed[1:, :]
        touched[:, 1:] |= seed[:, :-1]
        touched[:, :-1] |= seed[:, 1:]
        return (r0, r1, c0, c1), touched

    @staticmethod
    def _merge_jobs(
        *jobs: tuple[Box, BoolArray] | None,
    ) -> list[tuple[Box, BoolArray]]:
        """One box for overlapping jobs (re-test once), separate boxes when far apart."""
        present = [job for job in jobs if job is not None]
        if len(present) < 2:
            return present
        (a, ma), (b, mb) = present
        union = (min(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), max(a[3], b[3]))

        def area(box: Box) -> int:
            return (box[1] - box[0]) * (box[3] - box[2])

        if area(union) > area(a) + area(b):
            return present
        retest = np.zeros((union[1] - union[0], union[3] - union[2]), dtype=bool)
        for (r0, r1, c0, c1), m in ((a, ma), (b, mb)):
            retest[r0 - union[0] : r1 - union[0], c0 - union[2] : c1 - union[2]] |= m
        return [(union, retest)]

    def _retest_box(self, state: npt.NDArray[np.int8], box: Box, retest: BoolArray) -> None:
        r0, r1, c0, c1 = box
        fresh = frontier_block(state, r0, r1, c0, c1)
        view = self._mask[r0:r1, c0:c1]
        flips = (view != fresh) & retest
        if not flips.any():
            return
        rr, cc = np.nonzero(flips)
        self._apply_flips(rr + r0, cc + c0, fresh[rr, cc])

    def _retest_scattered(self, state: npt.NDArray[np.int8], rows: IntArray, cols: IntArray) -> None:
        h, w = self._shape
        cand_r = np.concatenate([rows, rows - 1, rows + 1, rows, rows])
        cand_c = np.concatenate([cols, cols, cols, cols - 1, cols + 1])
        inside = (cand_r >= 0) & (cand_r < h) & (cand_c >= 0) & (cand_c < w)
        lin = np.unique(cand_r[inside] * w + cand_c[inside])
        cr, cc = np.divmod(lin, w)
        fresh = _frontier_cells_test(state, cr, cc)
        flips = self._mask[cr, cc] != fresh
        if flips.any():
            self._apply_flips(cr[flips], cc[flips], fresh[flips])

    def _apply_flips(self, rows: IntArray, cols: IntArray, values: BoolArray) -> None:
        self._mask[rows, cols] = values
        tiles = (rows // _TILE) * self._tile_cols + cols // _TILE
        np.add.at(self._tile_counts, tiles, np.where(values, 1, -1))
        self._version += 1
        if self._components is not None:
            self._flipped.append(rows * self._shape[1] + cols)
            self._flipped_count += len(rows)

    def _forget_components(self) -> None:
        """Drop the component index (the next :meth:`clusters` clusters every cell again)."""
        self._components = None
        self._flipped.clear()
        self._flipped_count = 0


@dataclass
class _Component:
    """One connected component of frontier cells as last clustered.

    Attributes:
        cells: ``(M, 2)`` int64 ``(row, col)``, row-major.
        first: flat index ``row * W + col`` of its first cell (orders the clusters).
        cluster: its cluster, or None when the component is too small to keep.
    """

    cells: IntArray
    first: int
    cluster: FrontierCluster | None


class _ComponentIndex:
    """Every frontier component of a map with its cluster, and a raster of which cell is in which.

    Args:
        shape: ``(H, W)`` of the grid, cells.
        geometry: ``(resolution, origin, params)`` the clusters were computed with.
    """

    def __init__(self, shape: tuple[int, int], geometry: tuple[object, ...]) -> None:
        self.geometry = geometry
        self._width = shape[1]
        self._owner = np.full(shape, -1, dtype=np.int64)  # component id per cell, -1 for none
        self._components: dict[int, _Component] = {}
        self._next_id = 0

    def add(self, cells: IntArray, grid: OccupancyGrid, params: FrontierParams) -> None:
        """Cluster ``cells`` (row-major, none of them in a component yet) and index the components."""
        component, clusters = _cluster_components(cells, grid, params)
        if not clusters:
            return
        ids = self._next_id + component
        self._owner[cells[:, 0], cells[:, 1]] = ids
        order = np.argsort(component, kind="stable")
        starts = np.searchsorted(component[order], np.arange(len(clusters) + 1))
        for k, cluster in enumerate(clusters):
            members = cells[order[starts[k] : starts[k + 1]]]
            first = int(members[0, 0]) * self._width + int(members[0, 1])
            self._components[self._next_id + k] = _Component(members, first, cluster)
        self._next_id += len(clusters)

    def recluster_around(
        self, flipped: IntArray, mask: BoolArray, grid: OccupancyGrid, params: FrontierParams
    ) -> None:
        """Re-cluster the components within one cell of a flipped cell, with the flipped cells.

        A component none of whose cells is within one cell (8-neighbourhood) of a flip kept its
        cells and cannot have merged with anything, so its cluster stands.

        Args:
            flipped: flat ``row * W + col`` indices of the cells whose frontier status changed.
            mask: the current ``(H, W)`` frontier mask.
        """
        h, w = self._owner.shape
        rows, cols = np.divmod(np.unique(flipped), w)
        near_r = (rows[:, None] + _RING_ROWS[None, :]).reshape(-1)
        near_c = (cols[:, None] + _RING_COLS[None, :]).reshape(-1)
        inside = (near_r >= 0) & (near_r < h) & (near_c >= 0) & (near_c < w)
        owners = np.unique(self._owner[near_r[inside], near_c[inside]])
        affected = [self._components.pop(int(k)) for k in owners[owners >= 0]]
        parts = [rows * w + cols] + [comp.cells[:, 0] * w + comp.cells[:, 1] for comp in affected]
        for comp in affected:
            self._owner[comp.cells[:, 0], comp.cells[:, 1]] = -1
        flat = np.unique(np.concatenate(parts))
        r, c = np.divmod(flat, w)
        keep = mask[r, c]
        self.add(np.stack([r[keep], c[keep]], axis=1).astype(np.int64), grid, params)

    def ordered_clusters(self) -> list[FrontierCluster]:
        """The kept clusters by first cell (row-major), ``id`` set to the list index."""
        kept = sorted((c for c in self._components.values() if c.cluster is not None), key=lambda c: c.first)
        found: list[FrontierCluster] = []
        for new_id, component in enumerate(kept):
            cluster = component.cluster
            assert cluster is not None
            if cluster.id != new_id:
                cluster = component.cluster = replace(cluster, id=new_id)
            found.append(cluster)
        return found


@dataclass(frozen=True)
class _Adjacency:
    """The neighbour graph of row-major sorted cells in CSR form, every edge stored both ways.

    Built straight as CSR arrays (no COO conversion, no transpose): the csgraph routines then run
    on it as a directed graph, which on a symmetric graph gives the undirected answers.

    Attributes:
        n: number of cells (graph nodes).
        src: ``(E,)`` source cell of each stored edge, non-decreasing.
        dst: ``(E,)`` int32 destination cell of each stored edge.
        steps: ``(E,)`` edge length, cells (1 or sqrt 2).
    """

    n: int
    src: IntArray
    dst: npt.NDArray[np.int32]
    steps: FloatArray

    def graph(self, weight: FloatArray, keep: BoolArray | None = None) -> csr_matrix:
        """The graph with edge weights ``weight`` (per stored edge), only the ``keep`` edges if given.

        ``keep`` must be symmetric (an edge kept both ways or neither) for the graph to stay so.
        """
        src, dst = (self.src, self.dst) if keep is None else (self.src[keep], self.dst[keep])
        weights = weight if keep is None else weight[keep]
        indptr = np.zeros(self.n + 1, dtype=np.int32)
        np.cumsum(np.bincount(src, minlength=self.n), out=indptr[1:])
        return csr_matrix((weights, dst, indptr), shape=(self.n, self.n))


def _adjacency(cells: IntArray, connectivity: int) -> _Adjacency:
    """The symmetric neighbour graph of a row-major sorted ``(N, 2)`` cell array."""
    # Stride W+1 (W > every col + 1) keeps col-1 / col+1 from wrapping onto the next row.
    stride = int(cells[:, 1].max()) + 2
    lin = cells[:, 0] * stride + cells[:, 1]
    n = len(lin)
    offsets = [(0, -1, 1.0), (0, 1, 1.0), (-1, 0, 1.0), (1, 0, 1.0)]
    if connectivity == 8:
        diagonal = math.sqrt(2.0)
        offsets += [(-1, -1, diagonal), (-1, 1, diagonal), (1, -1, diagonal), (1, 1, diagonal)]
    # Neighbours in increasing index order, so each cell's stored edges come sorted.
    offsets.sort(key=lambda o: o[0] * stride + o[1])
    neighbour = np.full((n, len(offsets)), -1, dtype=np.int64)
    for k, (dr, dc, _) in enumerate(offsets):
        target = lin + dr * stride + dc
        pos = np.searchsorted(lin, target)
        hit = pos < n
        hit[hit] = lin[pos[hit]] == target[hit]
        neighbour[hit, k] = pos[hit]
    present = neighbour >= 0
    step = np.array([o[2] for o in offsets])
    return _Adjacency(
        n=n,
        src=np.nonzero(present)[0],
        dst=neighbour[present].astype(np.int32),
        steps=np.broadcast_to(step, present.shape)[present],
    )


def _first_per_group(groups: IntArray, key: FloatArray) -> IntArray:
    """Index of the smallest ``key`` within each group, for groups in ascending order."""
    order = np.lexsort((key, groups))
    starts = np.flatnonzero(np.r_[True, groups[order][1:] != groups[order][:-1]])
    return order[starts]


def cluster_frontier_cells(
    cells: IntArray, grid: OccupancyGrid, params: FrontierParams | None = None
) -> list[FrontierCluster]:
    """BFS-cluster frontier cells and place each cluster's target points.

    A cluster smaller than ``large_cluster_cells`` gets one point: its centroid snapped to the
    nearest cell of the cluster (so the point is a free, reachable frontier cell). A larger one is
    cut into bands ``sample_spacing_m`` long by geodesic distance from one of its ends (found by a
    double sweep); each connected piece of a band gives one point, its snapped centroid. Clusters
    smaller than ``min_cluster_cells`` are dropped.

    Every cluster depends on its own cells only (ties are broken by row-major cell order), which is
    what lets :class:`FrontierMap` re-cluster just the components a mask change touched.

    Args:
        cells: ``(N, 2)`` int64 ``(row, col)`` frontier cells, unique, row-major sorted.
        grid: the grid they belong to (resolution and origin turn cells into map-frame points).
        params: clustering parameters.

    Returns:
        The kept clusters, ordered by their first cell (row-major); ``id`` is the list index.
    """
    params = params if params is not None else FrontierParams()
    _, per_component = _cluster_components(cells, grid, params)
    kept = [cluster for cluster in per_component if cluster is not None]
    logger.debug("%d frontier cells -> %d clusters", len(cells), len(kept))
    return kept


def _cluster_components(
    cells: IntArray, grid: OccupancyGrid, params: FrontierParams
) -> tuple[IntArray, list[FrontierCluster | None]]:
    """The connected components of ``cells`` and their clusters.

    Returns:
        Per cell its component, numbered ``0..K-1`` by first cell (row-major); per component its
        cluster (``id`` = its index among the kept ones), or None when it is smaller than
        ``min_cluster_cells``.
    """
    n = len(cells)
    if n == 0:
        return np.zeros(0, dtype=np.int64), []
    adjacency = _adjacency(cells, params.connectivity)
    _, labels = connected_components(adjacency.graph(adjacency.steps), directed=True, connection="strong")
    sizes = np.bincount(labels)
    first = _first_per_group(labels, np.arange(n, dtype=np.float64))  # cells are row-major sorted
    by_first = labels[np.sort(first)]  # labels in first-cell order
    rank = np.empty(len(sizes), dtype=np.int64)
    rank[by_first] = np.arange(len(sizes))
    component = rank[labels]
    band = np.zeros(n, dtype=np.int64)
    large = sizes[labels] >= params.large_cluster_cells
    if large.any():
        band[large] = _geodesic_bands(adjacency, labels, large, grid.resolution, params)
    same_band = band[adjacency.src] == band[adjacency.dst]
    _, pieces = connected_components(
        adjacency.graph(np.ones(len(adjacency.src)), keep=same_band), directed=True, connection="strong"
    )
    reps = _snapped_centroids(cells, pieces)
    # Group cells and points by cluster once (stable sorts keep row-major / band order inside).
    by_label = np.argsort(labels, kind="stable")
    cell_starts = np.searchsorted(labels[by_label], np.arange(len(sizes) + 1))
    reps = reps[np.lexsort((reps, band[reps], labels[reps]))]
    rep_starts = np.searchsorted(labels[reps], np.arange(len(sizes) + 1))
    per_component: list[FrontierCluster | None] = []
    kept = 0
    for lab in by_first.tolist():
        if sizes[lab] < params.min_cluster_cells:
            per_component.append(None)
            continue
        members = by_label[cell_starts[lab] : cell_starts[lab + 1]]
        points_rc = cells[reps[rep_starts[lab] : rep_starts[lab + 1]]]
        per_component.append(
            FrontierCluster(
                id=kept,
                cells=cells[members],
                size=len(members),
                points_xy=grid.cell_to_world(points_rc).reshape(-1, 2),
                points_rc=points_rc,
            )
        )
        kept += 1
    return component, per_component


def _geodesic_bands(
    adjacency: _Adjacency,
    labels: IntArray,
    large: BoolArray,
    resolution: float,
    params: FrontierParams,
) -> IntArray:
    """Band index ``floor(d / spacing)`` of each large-cluster cell, ``d`` measured from a cluster end."""
    graph = adjacency.graph(adjacency.steps * resolution)
    large_idx = np.flatnonzero(large)
    start = _first_per_group(labels[large_idx], np.zeros(len(large_idx)))
    # Double sweep: the farthest cell from any cell is an end of the cluster.
    dist = dijkstra(graph, directed=True, indices=large_idx[start], min_only=True)
    far = _first_per_group(labels[large_idx], -dist[large_idx])
    dist = dijkstra(graph, directed=True, indices=large_idx[far], min_only=True)
    # The epsilon keeps sums like ten 0.1 m steps (0.999... m) in the band they mean to reach.
    return np.floor(dist[large_idx] / params.sample_spacing_m + _BAND_EPS).astype(np.int64)


def _snapped_centroids(cells: IntArray, groups: IntArray) -> IntArray:
    """Per group, the index of the member cell nearest the group's centroid (ties: first cell)."""
    count = np.bincount(groups).astype(np.float64)
    mean_r = np.bincount(groups, weights=cells[:, 0]) / count
    mean_c = np.bincount(groups, weights=cells[:, 1]) / count
    d2 = (cells[:, 0] - mean_r[groups]) ** 2 + (cells[:, 1] - mean_c[groups]) ** 2
    return _first_per_group(groups, d2)


def flatten_targets(clusters: list[FrontierCluster]) -> FrontierTargets:
    """Concatenate the clusters' points into :class:`FrontierTargets`."""
    if not clusters:
        empty = np.zeros(0, dtype=np.int64)
        return FrontierTargets(np.zeros((0, 2)), empty, empty.copy())
    counts = [len(c.points_xy) for c in clusters]
    return FrontierTargets(
        points_xy=np.concatenate([c.points_xy for c in clusters]),
        cluster_index=np.repeat(np.array([c.id for c in clusters], dtype=np.int64), counts),
        cluster_size=np.repeat(np.array([c.size for c in clusters], dtype=np.int64), counts),
    )
