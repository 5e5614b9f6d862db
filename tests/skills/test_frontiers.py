"""Frontier detection: hand-made masks, the FoV wedge, incremental == full rescan, clustering."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, GridUpdate, OccupancyGrid
from memory.types import Pose2D
from skills.frontiers import (
    FrontierError,
    FrontierMap,
    FrontierParams,
    cluster_frontier_cells,
    flatten_targets,
    frontier_block,
    full_frontier_mask,
    in_fov_wedge,
)

U, F, X = UNKNOWN, FREE, OCCUPIED


def _grid(
    state: np.ndarray, resolution: float = 1.0, origin: tuple[float, float] = (0.0, 0.0)
) -> OccupancyGrid:
    grid = OccupancyGrid(state.shape, resolution, origin)
    grid.state[:] = state
    return grid


def _set(grid: OccupancyGrid, cells: list[tuple[int, int]], value: int) -> GridUpdate:
    """Write ``value`` into ``cells`` and return the consistent update (only real changes listed)."""
    changed = [(r, c) for r, c in cells if grid.state[r, c] != value]
    for r, c in cells:
        grid.state[r, c] = value
    rc = np.array(changed, dtype=np.int64).reshape(-1, 2)
    return GridUpdate(rows=slice(0, grid.shape[0]), cols=slice(0, grid.shape[1]), changed=rc)


# --- the frontier test itself ---------------------------------------------------------------


def test_full_mask_hand_computed_uses_4_neighbours_and_ignores_grid_edge() -> None:
    state = np.array(
        [
            [F, F, U],
            [F, F, X],
            [F, F, F],
        ],
        dtype=np.int8,
    )
    # (0, 1) touches the unknown (0, 2) across an edge; (1, 1) only across a corner; the grid
    # edge next to (0, 0) and the other border cells is not unknown.
    expected = np.zeros((3, 3), dtype=bool)
    expected[0, 1] = True
    assert np.array_equal(full_frontier_mask(state), expected)


def test_full_mask_ring_of_free_cells_around_an_obstacle() -> None:
    state = np.full((5, 5), U, dtype=np.int8)
    state[1:4, 1:4] = F
    state[2, 2] = X
    expected = np.zeros((5, 5), dtype=bool)
    expected[1:4, 1:4] = True
    expected[2, 2] = False  # occupied, never a frontier
    assert np.array_equal(full_frontier_mask(state), expected)


def test_frontier_block_equals_slice_of_full_mask() -> None:
    rng = np.random.default_rng(3)
    state = rng.choice(np.array([U, F, X], dtype=np.int8), size=(23, 31))
    full = full_frontier_mask(state)
    for r0, r1, c0, c1 in [(0, 23, 0, 31), (0, 1, 0, 1), (5, 9, 30, 31), (22, 23, 3, 17), (4, 20, 2, 29)]:
        assert np.array_equal(frontier_block(state, r0, r1, c0, c1), full[r0:r1, c0:c1])


# --- the FoV wedge of eq. 1 -----------------------------------------------------------------


def test_wedge_hand_values_with_heading_across_the_pi_wrap() -> None:
    hfov, radius = math.radians(90.0), 5.0
    dx = np.array([-1.0, -1.0, 1.0, 0.0, -3.5, -6.0, 0.0])
    dy = np.array([0.1, -0.1, 0.0, -1.0, -3.4, 0.0, 0.0])
    # Heading pi: points just above and below the -x axis are 5.7 deg off-axis despite atan2
    # jumping from +pi to -pi between them; 44.2 deg at 4.9 m is in; 6 m is beyond R; the origin is in.
    expected = np.array([True, True, False, False, True, False, True])
    assert np.array_equal(in_fov_wedge(dx, dy, math.pi, hfov, radius), expected)


@settings(max_examples=40, deadline=None)
@given(
    yaw=st.floats(-10.0, 10.0),
    hfov=st.floats(0.1, 2.0 * math.pi - 0.1),
    seed=st.integers(0, 2**16),
)
def test_wedge_matches_wrapped_angle_reference(yaw: float, hfov: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    dx, dy = rng.uniform(-6.0, 6.0, size=(2, 200))
    offset = np.angle(np.exp(1j * (np.arctan2(dy, dx) - yaw)))  # wrapped to (-pi, pi]
    reference = (np.abs(offset) <= hfov / 2.0) & (np.hypot(dx, dy) <= 5.0)
    margin = np.abs(np.abs(offset) - hfov / 2.0) > 1e-6  # skip float ties on the edge
    got = in_fov_wedge(dx, dy, yaw, hfov, 5.0)
    assert np.array_equal(got[margin], reference[margin])


def test_outside_wedge_is_not_retested_only_changed_cell_rule_keeps_the_set() -> None:
    state = np.full((20, 20), F, dtype=np.int8)
    pose = Pose2D(5.5, 10.5, 0.0)  # cell (10, 5), looking along +x
    params = FrontierParams(hfov_rad=math.radians(90.0), max_range_m=5.0)
    paper_only = FrontierMap(
        state.shape, FrontierParams(hfov_rad=params.hfov_rad, max_range_m=5.0, retest_changed_cells=False)
    )
    ours = FrontierMap(state.shape, params)
    grid = _grid(state)
    # A cell behind the robot becomes unknown (say, a dynamic obstacle cleared to unknown).
    update = _set(grid, [(10, 1)], U)
    paper_only.update(grid, update, pose)
    ours.update(grid, update, pose)
    assert not paper_only.mask.any()  # its 4 neighbours are frontiers now, but out of the wedge
    assert np.array_equal(ours.mask, full_frontier_mask(grid.state))
    assert ours.count == 4


def test_wedge_retests_inside_even_when_the_change_is_not_reported() -> None:
    grid = _grid(np.full((20, 20), F, dtype=np.int8))
    pose = Pose2D(5.5, 10.5, 0.0)
    params = FrontierParams(hfov_rad=math.radians(90.0), max_range_m=5.0, retest_changed_cells=False)
    frontiers = FrontierMap(grid.shape, params)
    grid.state[10, 8] = U  # in front, 3 m away
    grid.state[10, 1] = U  # behind
    silent = GridUpdate(slice(0, 0), slice(0, 0), np.zeros((0, 2), dtype=np.int64))
    frontiers.update(grid, silent, pose)
    found = {tuple(rc) for rc in np.argwhere(frontiers.mask)}
    assert found == {(9, 8), (11, 8), (10, 7), (10, 9)}  # the wedge cells only


# --- incremental == full rescan -------------------------------------------------------------


def _ray_scan(grid: OccupancyGrid, truth: np.ndarray, pose: Pose2D, beams: int, reach: float) -> GridUpdate:
    """Minimal ray march: free along each beam, occupied at the first true obstacle."""
    h, w = grid.shape
    cells: dict[tuple[int, int], int] = {}
    for a in pose.yaw + np.linspace(-math.pi, math.pi, beams, endpoint=False):
        for s in np.arange(0.0, reach, grid.resolution / 2.0):
            r = math.floor((pose.y + s * math.sin(a) - grid.origin[1]) / grid.resolution)
            c = math.floor((pose.x + s * math.cos(a) - grid.origin[0]) / grid.resolution)
            if not (0 <= r < h and 0 <= c < w):
                break
            if truth[r, c]:
                cells[(r, c)] = X
                break
            cells.setdefault((r, c), F)
    changed = [rc for rc, v in cells.items() if grid.state[rc] != v]
    for rc, v in cells.items():
        grid.state[rc] = v
    return GridUpdate(slice(0, h), slice(0, w), np.array(changed, dtype=np.int64).reshape(-1, 2))


def _patch(grid: OccupancyGrid, rng: np.random.Generator) -> GridUpdate:
    h, w = grid.shape
    if rng.random() < 0.5:  # a rectangle of new states
        r0, c0 = rng.integers(0, h), rng.integers(0, w)
        r1, c1 = rng.integers(r0 + 1, h + 1), rng.integers(c0 + 1, w + 1)
        cells = [(r, c) for r in range(r0, r1) for c in range(c0, c1)]
    else:  # a few scattered cells (exercises the cell-by-cell path)
        cells = [(int(rng.integers(0, h)), int(rng.integers(0, w))) for _ in range(rng.integers(1, 4))]
    new = rng.choice(np.array([U, F, X], dtype=np.int8), size=len(cells), p=[0.2, 0.6, 0.2])
    before = grid.state.copy()
    for (r, c), v in zip(cells, new, strict=True):
        grid.state[r, c] = v
    # A cell written twice keeps the last value; list only the cells that really differ now.
    changed = np.argwhere(grid.state != before).astype(np.int64)
    return GridUpdate(slice(0, h), slice(0, w), changed)


@settings(max_examples=25, deadline=None)
@given(
    h=st.integers(3, 140),
    w=st.integers(3, 140),
    seed=st.integers(0, 2**16),
    steps=st.integers(1, 6),
    hfov=st.floats(0.2, 2.0 * math.pi),
    radius=st.floats(0.5, 20.0),
)
def test_maintained_mask_equals_full_rescan_after_every_update(
    h: int, w: int, seed: int, steps: int, hfov: float, radius: float
) -> None:
    rng = np.random.default_rng(seed)
    grid = OccupancyGrid((h, w), 0.5, origin=(-1.0, 2.0))
    truth = rng.random((h, w)) < 0.1
    grid.state[:] = np.where(rng.random((h, w)) < 0.5, U, np.where(truth, X, F))
    frontiers = FrontierMap(grid.shape, FrontierParams(hfov_rad=hfov, max_range_m=radius))
    frontiers.rebuild(grid)
    for _ in range(steps):
        pose = Pose2D(
            float(rng.uniform(-3.0, w * 0.5 + 1.0)),  # sometimes off the grid
            float(rng.uniform(0.0, h * 0.5 + 5.0)),
            float(rng.uniform(-math.pi, math.pi)),
        )
        update = _ray_scan(grid, truth, pose, 24, 4.0) if rng.random() < 0.5 else _patch(grid, rng)
        frontiers.update(grid, update, pose)
        full = full_frontier_mask(grid.state)
        assert np.array_equal(frontiers.mask, full)
        assert frontiers.count == int(full.sum())
        assert np.array_equal(frontiers.frontier_cells(), np.argwhere(full))


def test_starts_empty_and_rejects_mismatched_input() -> None:
    frontiers = FrontierMap((4, 5))
    assert frontiers.count == 0 and frontiers.frontier_cells().shape == (0, 2)
    with pytest.raises(FrontierError):
        frontiers.rebuild(OccupancyGrid((5, 4), 1.0))
    bad = GridUpdate(slice(0, 4), slice(0, 5), np.array([[4, 0]], dtype=np.int64))
    with pytest.raises(FrontierError):
        frontiers.update(OccupancyGrid((4, 5), 1.0), bad, Pose2D(0.0, 0.0, 0.0))


def test_params_are_validated() -> None:
    with pytest.raises(ValueError, match="connectivity"):
        FrontierParams(connectivity=6)
    with pytest.raises(ValueError, match="hfov_rad"):
        FrontierParams(hfov_rad=0.0)


# --- clustering -----------------------------------------------------------------------------


def _cells(rcs: list[tuple[int, int]]) -> np.ndarray:
    arr = np.array(sorted(set(rcs)), dtype=np.int64)
    return arr


def test_clusters_sizes_drop_small_and_snap_centroid() -> None:
    grid = OccupancyGrid((20, 20), 0.1, origin=(1.0, 2.0))
    line = [(2, c) for c in range(2, 12)]  # 10 cells
    speck = [(10, c) for c in range(2, 5)]  # 3 cells, below min_cluster_cells
    diagonal = [(r, r) for r in range(12, 18)]  # 6 cells touching at corners
    params = FrontierParams(min_cluster_cells=5, large_cluster_cells=100)
    clusters = cluster_frontier_cells(_cells(line + speck + diagonal), grid, params)
    assert [c.size for c in clusters] == [10, 6]
    assert [c.id for c in clusters] == [0, 1]
    # Centroid (2, 6.5) is between cells; the snap picks the first nearest, (2, 6).
    assert clusters[0].points_rc.tolist() == [[2, 6]]
    assert np.allclose(clusters[0].points_xy, [[1.0 + 6.5 * 0.1, 2.0 + 2.5 * 0.1]])
    assert clusters[1].points_rc.tolist() == [[14, 14]]  # centroid (14.5, 14.5), snapped
    # With 4-connectivity the diagonal falls apart into single cells, all dropped.
    four = cluster_frontier_cells(
        _cells(line + speck + diagonal), grid, FrontierParams(min_cluster_cells=5, connectivity=4)
    )
    assert [c.size for c in four] == [10]


def test_large_cluster_sampled_every_spacing_along_it() -> None:
    grid = OccupancyGrid((10, 50), 0.1)
    line = [(5, c) for c in range(40)]  # 4.0 m long
    params = FrontierParams(min_cluster_cells=1, large_cluster_cells=20, sample_spacing_m=1.0)
    (cluster,) = cluster_frontier_cells(_cells(line), grid, params)
    # Bands of 10 cells from one end; each band's centroid snaps to its 5th cell.
    assert sorted(cluster.points_rc[:, 1].tolist()) == [4, 14, 24, 34]
    xs = np.sort(cluster.points_xy[:, 0])
    assert np.allclose(np.diff(xs), 1.0)
    small = cluster_frontier_cells(
        _cells(line), grid, FrontierParams(min_cluster_cells=1, large_cluster_cells=41)
    )
    assert len(small[0].points_rc) == 1


def test_large_branching_cluster_points_lie_on_the_cluster() -> None:
    grid = OccupancyGrid((60, 60), 0.1)
    arm_a = [(30, c) for c in range(5, 55)]  # 5 m horizontal
    arm_b = [(r, 30) for r in range(31, 55)]  # 2.4 m branch down from the middle
    params = FrontierParams(min_cluster_cells=1, large_cluster_cells=10, sample_spacing_m=1.0)
    (cluster,) = cluster_frontier_cells(_cells(arm_a + arm_b), grid, params)
    members = {tuple(rc) for rc in cluster.cells.tolist()}
    assert all(tuple(rc) in members for rc in cluster.points_rc.tolist())
    on_branch = cluster.points_rc[:, 0] > 31
    assert on_branch.any()  # the branch gets its own points, not only the long arm
    # 7.4 m of frontier at 1 m spacing: one point per band piece, about 7 to 9 of them.
    assert 7 <= len(cluster.points_rc) <= 9


def test_map_clusters_are_cached_per_version_and_flattened() -> None:
    state = np.full((12, 12), U, dtype=np.int8)
    state[2:10, 2:10] = F
    grid = _grid(state, resolution=0.5)
    params = FrontierParams(min_cluster_cells=3, large_cluster_cells=1000)
    frontiers = FrontierMap(grid.shape, params)
    frontiers.rebuild(grid)
    first = frontiers.clusters(grid)
    assert frontiers.clusters(grid) is first  # unchanged mask: no reclustering
    assert [c.size for c in first] == [28]  # the 8x8 free square's border ring
    update = _set(grid, [(r, c) for r in range(2, 10) for c in range(6, 10)], X)  # right half walls
    frontiers.update(grid, update, Pose2D(2.0, 3.0, 0.0))
    second = frontiers.clusters(grid)
    assert second is not first
    assert sum(c.size for c in second) == int(full_frontier_mask(grid.state).sum()) == 14
    targets = frontiers.target_points(grid)
    assert targets.points_xy.shape == (1, 2)
    assert targets.cluster_index.tolist() == [0] and targets.cluster_size.tolist() == [14]
    empty = flatten_targets([])
    assert empty.points_xy.shape == (0, 2) and len(empty.cluster_index) == 0


def _assert_same_clusters(got: list, expected: list) -> None:
    assert len(got) == len(expected)
    for a, b in zip(got, expected, strict=True):
        assert a.id == b.id and a.size == b.size
        assert np.array_equal(a.cells, b.cells)
        assert np.array_equal(a.points_rc, b.points_rc)
        assert np.allclose(a.points_xy, b.points_xy, rtol=0.0, atol=0.0)


@settings(max_examples=30, deadline=None)
@given(
    h=st.integers(3, 90),
    w=st.integers(3, 90),
    seed=st.integers(0, 2**16),
    steps=st.integers(1, 8),
    connectivity=st.sampled_from([4, 8]),
    large=st.integers(3, 30),
)
def test_incremental_clusters_equal_a_cold_clustering_after_every_update(
    h: int, w: int, seed: int, steps: int, connectivity: int, large: int
) -> None:
    """Only the components next to flipped cells are re-clustered; the result is the cold one."""
    rng = np.random.default_rng(seed)
    grid = OccupancyGrid((h, w), 0.5, origin=(-1.0, 2.0))
    truth = rng.random((h, w)) < 0.1
    grid.state[:] = np.where(rng.random((h, w)) < 0.5, U, np.where(truth, X, F))
    params = FrontierParams(
        hfov_rad=2.0,
        max_range_m=6.0,
        min_cluster_cells=3,
        large_cluster_cells=large,
        sample_spacing_m=1.0,
        connectivity=connectivity,
    )
    frontiers = FrontierMap(grid.shape, params)
    frontiers.rebuild(grid)
    _assert_same_clusters(
        frontiers.clusters(grid), cluster_frontier_cells(frontiers.frontier_cells(), grid, params)
    )
    for step in range(steps):
        pose = Pose2D(
            float(rng.uniform(0.0, w * 0.5)),
            float(rng.uniform(2.0, h * 0.5 + 2.0)),
            float(rng.uniform(-3, 3)),
        )
        update = _ray_scan(grid, truth, pose, 16, 3.0) if rng.random() < 0.5 else _patch(grid, rng)
        frontiers.update(grid, update, pose)
        if step % 2 == 0 or step == steps - 1:  # flips of several updates are gathered too
            expected = cluster_frontier_cells(frontiers.frontier_cells(), grid, params)
            _assert_same_clusters(frontiers.clusters(grid), expected)


def test_incremental_clusters_keep_far_clusters_and_follow_a_merge_and_a_split() -> None:
    state = np.full((10, 30), U, dtype=np.int8)
    state[1:9, 1:6] = F  # left room
    state[1:9, 20:29] = F  # right room, far from every change below
    grid = _grid(state)
    params = FrontierParams(min_cluster_cells=3, large_cluster_cells=1000)
    frontiers = FrontierMap(grid.shape, params)
    frontiers.rebuild(grid)
    left, right = frontiers.clusters(grid)
    # A corridor joins the left room to a new middle patch: one cluster there, the right one kept.
    frontiers.update(grid, _set(grid, [(4, c) for c in range(6, 14)], F), Pose2D(2.0, 4.0, 0.0))
    joined, right_again = frontiers.clusters(grid)
    assert right_again.cells is right.cells  # not re-clustered: no flip within one cell of it
    assert joined.size > left.size
    _assert_same_clusters(
        [joined, right_again], cluster_frontier_cells(frontiers.frontier_cells(), grid, params)
    )
    # A wall across the corridor leaves its cells frontier on both sides: two clusters again.
    frontiers.update(grid, _set(grid, [(r, 10) for r in range(10)], X), Pose2D(2.0, 4.0, 0.0))
    _assert_same_clusters(
        frontiers.clusters(grid), cluster_frontier_cells(frontiers.frontier_cells(), grid, params)
    )
    assert len(frontiers.clusters(grid)) == 3
