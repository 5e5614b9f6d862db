"""Occupancy grid: evidence model, hand-traced beams, exact changed regions, vectorised == per-beam."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from benchmarks.mapping import cast_against_boxes, reference_cast_rays, reference_integrate_rays
from memory.occupancy import (
    FREE,
    OCCUPIED,
    UNKNOWN,
    Caster,
    GridUpdate,
    OccupancyGrid,
    OccupancyParams,
    cast_rays,
    sorted_unique,
)
from memory.types import LaserScan, Observation, Pose2D

HIT = np.float32(0.85)
MISS = np.float32(-0.4)
CASTERS: tuple[Caster, ...] = ("auto", "walk", "blocks")


def _cells(grid: OccupancyGrid, state: int) -> set[tuple[int, int]]:
    return {(int(r), int(c)) for r, c in np.argwhere(grid.state == state)}


def _ray(
    grid: OccupancyGrid, xy: tuple[float, float], angle: float, rng: float, max_range: float = 50.0
) -> GridUpdate:
    return grid.integrate_rays(xy, [angle], [rng], max_range)


# ---------------------------------------------------------------------- parameters and construction


def test_default_evidence_one_hit_occupies_one_miss_frees_three_misses_clear_a_hit() -> None:
    grid = OccupancyGrid((1, 2), 1.0)
    grid.apply_evidence([(0, 0)], [(0, 1)])
    assert grid.state.tolist() == [[OCCUPIED, FREE]]
    assert grid.log_odds.tolist() == [[HIT, MISS]]
    grid.apply_evidence([], [(0, 0)])
    grid.apply_evidence([], [(0, 0)])
    assert grid.state[0, 0] == OCCUPIED  # 0.85 - 0.8 = 0.05 > 0: still occupied after two misses
    grid.apply_evidence([], [(0, 0)])
    assert grid.state[0, 0] == FREE


def test_evidence_is_clamped() -> None:
    grid = OccupancyGrid((1, 1), 1.0)
    for _ in range(10):
        grid.apply_evidence([(0, 0)], [])
    assert grid.log_odds[0, 0] == np.float32(3.5)
    for _ in range(20):
        grid.apply_evidence([], [(0, 0)])
    assert grid.log_odds[0, 0] == np.float32(-2.0)


def test_thresholds_leave_weak_evidence_unknown() -> None:
    params = OccupancyParams(occupied_threshold=1.0, free_threshold=-0.5)
    grid = OccupancyGrid((1, 2), 1.0, params=params)
    grid.apply_evidence([(0, 0)], [(0, 1)])
    assert grid.state.tolist() == [[UNKNOWN, UNKNOWN]]
    update = grid.apply_evidence([(0, 0)], [(0, 1)])
    assert grid.state.tolist() == [[OCCUPIED, FREE]]
    assert update.changed.tolist() == [[0, 0], [0, 1]]


@pytest.mark.parametrize(
    "kwargs",
    [
        {"hit_log_odds": 0.0},
        {"miss_log_odds": 0.1},
        {"min_log_odds": 0.5},
        {"max_log_odds": -1.0},
        {"free_threshold": 0.5, "occupied_threshold": 0.2},
        {"occupied_threshold": 5.0},
    ],
)
def test_params_reject_inconsistent_values(kwargs: dict[str, float]) -> None:
    with pytest.raises(ValueError):
        OccupancyParams(**kwargs)


def test_constructor_keeps_positional_signature_and_validates() -> None:
    grid = OccupancyGrid((3, 4), 0.5, (1.0, -2.0))
    assert grid.shape == (3, 4)
    assert grid.origin == (1.0, -2.0)
    assert grid.log_odds.dtype == np.float32
    assert (grid.state == UNKNOWN).all()
    with pytest.raises(ValueError):
        OccupancyGrid((3, 4), 0.0)
    with pytest.raises(ValueError):
        OccupancyGrid((0, 4), 0.1)


def test_from_bounds_adds_the_margin() -> None:
    grid = OccupancyGrid.from_bounds((0.0, 0.0, 16.0, 12.0), 0.05)
    assert grid.origin == (-1.0, -1.0)
    assert grid.shape == (280, 360)  # (12 + 2) / 0.05 rows, (16 + 2) / 0.05 columns
    tight = OccupancyGrid.from_bounds((2.0, 3.0, 4.5, 4.0), 1.0, margin_m=0.0)
    assert tight.origin == (2.0, 3.0)
    assert tight.shape == (1, 3)  # 2.5 m rounds up to 3 cells
    with pytest.raises(ValueError):
        OccupancyGrid.from_bounds((0.0, 0.0, -1.0, 1.0), 0.1)


def test_masks_counts_area_and_copy() -> None:
    grid = OccupancyGrid((2, 3), 0.5)
    grid.apply_evidence([(0, 0)], [(0, 1), (1, 2)])
    assert grid.known_mask().tolist() == [[True, True, False], [False, False, True]]
    assert grid.free_mask().tolist() == [[False, True, False], [False, False, True]]
    assert grid.occupied_mask().tolist() == [[True, False, False], [False, False, False]]
    assert (grid.count(UNKNOWN), grid.count(FREE), grid.count(OCCUPIED)) == (3, 2, 1)
    assert grid.explored_area_m2() == pytest.approx(3 * 0.25)
    with pytest.raises(ValueError):
        grid.count(7)
    other = grid.copy()
    other.apply_evidence([(1, 1)], [])
    assert grid.state[1, 1] == UNKNOWN and other.state[1, 1] == OCCUPIED
    assert other.params is grid.params and other.origin == grid.origin


def test_apply_evidence_dedups_ignores_outside_and_prefers_hits() -> None:
    grid = OccupancyGrid((2, 2), 1.0)
    update = grid.apply_evidence([(0, 0), (0, 0), (5, 5)], [(0, 0), (1, 1), (1, 1), (-1, 0)])
    assert grid.log_odds.tolist() == [[HIT, 0.0], [0.0, MISS]]
    assert update.changed.tolist() == [[0, 0], [1, 1]]
    assert (update.rows, update.cols) == (slice(0, 2), slice(0, 2))
    empty = grid.apply_evidence([(9, 9)], [])
    assert empty.is_empty and empty.rows == slice(0, 0)


def test_sorted_unique() -> None:
    assert sorted_unique(np.array([3, 1, 3, 2, 1], dtype=np.int64)).tolist() == [1, 2, 3]
    assert sorted_unique(np.array([7], dtype=np.int64)).tolist() == [7]
    assert sorted_unique(np.zeros(0, dtype=np.int64)).tolist() == []


@given(
    x=st.floats(-20.0, 20.0),
    y=st.floats(-20.0, 20.0),
    res=st.sampled_from([0.05, 0.1, 0.25, 1.0]),
    ox=st.floats(-5.0, 5.0),
    oy=st.floats(-5.0, 5.0),
)
@settings(max_examples=60, deadline=None)
def test_world_cell_round_trips(x: float, y: float, res: float, ox: float, oy: float) -> None:
    grid = OccupancyGrid((10, 10), res, (ox, oy))
    cell = grid.world_to_cell([x, y])
    centre = grid.cell_to_world(cell)
    assert abs(centre[0] - x) <= res / 2 + 1e-9 and abs(centre[1] - y) <= res / 2 + 1e-9
    assert grid.world_to_cell(centre).tolist() == cell.tolist()


# ---------------------------------------------------------------------- hand-traced beams


def test_beam_along_x_from_a_cell_centre() -> None:
    grid = OccupancyGrid((3, 8), 1.0)
    update = _ray(grid, (0.5, 1.5), 0.0, 3.7)  # ends at x = 4.2, inside column 4
    assert _cells(grid, FREE) == {(1, 0), (1, 1), (1, 2), (1, 3)}
    assert _cells(grid, OCCUPIED) == {(1, 4)}
    assert grid.log_odds[1, 4] == HIT and grid.log_odds[1, 0] == MISS
    assert (update.rows, update.cols) == (slice(1, 2), slice(0, 5))
    assert update.changed.tolist() == [[1, 0], [1, 1], [1, 2], [1, 3], [1, 4]]


def test_beam_ending_on_a_cell_boundary_hits_the_cell_it_leaves() -> None:
    grid = OccupancyGrid((1, 8), 1.0)
    _ray(grid, (0.5, 0.5), 0.0, 3.5)  # the end point x = 4.0 closes column 3 (t_in < r <= t_out)
    assert _cells(grid, FREE) == {(0, 0), (0, 1), (0, 2)}
    assert _cells(grid, OCCUPIED) == {(0, 3)}


def test_beam_along_minus_y() -> None:
    grid = OccupancyGrid((6, 3), 0.5, (-1.0, -1.0))
    _ray(grid, (0.25, 1.6), -math.pi / 2, 1.5)  # column 2, rows 5 -> 2 (y = 0.1 lies in row 2)
    assert _cells(grid, FREE) == {(5, 2), (4, 2), (3, 2)}
    assert _cells(grid, OCCUPIED) == {(2, 2)}


@pytest.mark.parametrize(("sx", "sy"), [(1, 1), (-1, 1), (-1, -1), (1, -1)])
def test_diagonal_beam_staircase(sx: int, sy: int) -> None:
    # From (0.5, 0.25) relative to the centre cell's corner the beam y = x - 0.25 crosses every
    # column boundary 0.25 below a row boundary: it visits (k, k) then (k, k + 1), no corners.
    grid = OccupancyGrid((9, 9), 1.0, (-4.0, -4.0))
    angle = math.atan2(sy, sx)
    _ray(grid, (0.5 * sx, 0.25 * sy), angle, 2.6 * math.sqrt(2.0))  # ends at (3.1, 2.85) mirrored
    path = [(0, 0), (0, 1), (1, 1), (1, 2), (2, 2), (2, 3)]
    # Rows and columns mirror about the lines y = 0 / x = 0, where row / column 4 starts.
    expected = [(4 + r if sy > 0 else 3 - r, 4 + c if sx > 0 else 3 - c) for r, c in path]
    assert _cells(grid, FREE) == set(expected[:-1])
    assert _cells(grid, OCCUPIED) == {expected[-1]}


def test_no_return_beams_miss_up_to_max_range() -> None:
    for rng in (math.inf, 3.0, 7.5):
        grid = OccupancyGrid((1, 8), 1.0)
        update = _ray(grid, (0.5, 0.5), 0.0, rng, max_range=3.0)
        assert _cells(grid, FREE) == {(0, 0), (0, 1), (0, 2), (0, 3)}  # column 3 is entered at 2.5 m
        assert _cells(grid, OCCUPIED) == set()
        assert update.cols == slice(0, 4)


def test_nan_and_non_positive_ranges_are_dropped() -> None:
    grid = OccupancyGrid((3, 3), 1.0)
    update = grid.integrate_rays((1.5, 1.5), [0.0, 1.0, 2.0], [math.nan, 0.0, -1.0], 5.0)
    assert update.is_empty and (grid.log_odds == 0).all()


def test_beams_are_clipped_at_the_grid_boundary() -> None:
    grid = OccupancyGrid((3, 5), 1.0)
    update = _ray(grid, (0.5, 1.5), 0.0, 10.0)  # ends outside: no hit
    assert _cells(grid, FREE) == {(1, c) for c in range(5)}
    assert _cells(grid, OCCUPIED) == set()
    assert update.cols == slice(0, 5)
    outside = OccupancyGrid((3, 5), 1.0)
    _ray(outside, (-2.5, 1.5), 0.0, 4.2)  # the sensor is off the grid; the beam ends at x = 1.7
    assert _cells(outside, FREE) == {(1, 0)}
    assert _cells(outside, OCCUPIED) == {(1, 1)}
    missed = OccupancyGrid((3, 5), 1.0)
    assert _ray(missed, (-2.5, 1.5), math.pi, 4.0).is_empty  # pointing away from the grid


def test_a_cell_hit_in_a_scan_gets_no_miss_from_another_beam() -> None:
    grid = OccupancyGrid((1, 8), 1.0)
    # Beam 1 ends in column 2; beam 2 (slightly tilted, same row) passes through it to column 5.
    grid.integrate_rays((0.5, 0.5), [0.0, 0.01], [2.2, 5.2], 10.0)
    assert grid.log_odds[0, 2] == HIT
    assert grid.state[0, 2] == OCCUPIED
    assert grid.log_odds[0, 1] == MISS  # two beams cross column 1, it still gets one miss


def test_integrate_scan_and_observation_rotate_by_the_pose_yaw() -> None:
    grid = OccupancyGrid((5, 3), 1.0)
    scan = LaserScan(angles=np.array([0.0]), ranges=np.array([2.0]), max_range=10.0)
    pose = Pose2D(1.5, 0.5, math.pi / 2)
    grid.integrate_scan(pose, scan)
    assert _cells(grid, FREE) == {(0, 1), (1, 1)}
    assert _cells(grid, OCCUPIED) == {(2, 1)}
    again = OccupancyGrid((5, 3), 1.0)
    again.integrate(Observation(t=0.0, pose=pose, scan=scan))
    assert np.array_equal(again.state, grid.state)


def test_integrate_rejects_bad_input() -> None:
    grid = OccupancyGrid((3, 3), 1.0)
    with pytest.raises(ValueError):
        grid.integrate_rays((0.5, 0.5), [0.0, 1.0], [1.0], 5.0)
    with pytest.raises(ValueError):
        grid.integrate_rays((0.5, 0.5), [0.0], [1.0], 0.0)


# ---------------------------------------------------------------------- updates and equivalence


def _boxes_scan(n: int, seed: int) -> tuple[tuple[float, float], np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    boxes = np.array([[1.0, 1.0, 2.0, 6.0], [6.0, 3.0, 7.5, 4.0], [3.0, 7.0, 9.0, 7.3], [0, 0, 10, 0.1]])
    angles = np.linspace(-math.pi, math.pi, n, endpoint=False) + rng.uniform(0, 0.01)
    origin = (4.3, 3.1)
    return origin, angles, cast_against_boxes(boxes, origin, angles, 6.0)


def test_changed_region_is_exact_and_repeat_is_idempotent() -> None:
    grid = OccupancyGrid((100, 100), 0.1)
    grid.apply_evidence([(30, 40), (31, 40)], [(5, 5)])  # some prior map
    origin, angles, ranges = _boxes_scan(700, 0)
    before_state, before_odds = grid.state.copy(), grid.log_odds.copy()
    update = grid.integrate_rays(origin, angles, ranges, 6.0)
    assert update.changed.tolist() == np.argwhere(grid.state != before_state).tolist()
    touched = np.argwhere(grid.log_odds != before_odds)
    assert update.rows == slice(int(touched[:, 0].min()), int(touched[:, 0].max()) + 1)
    assert update.cols == slice(int(touched[:, 1].min()), int(touched[:, 1].max()) + 1)
    state = grid.state.copy()
    again = grid.integrate_rays(origin, angles, ranges, 6.0)
    assert again.is_empty and np.array_equal(grid.state, state)
    assert (again.rows, again.cols) == (update.rows, update.cols)


@pytest.mark.parametrize("caster", CASTERS)
def test_dense_scan_matches_the_per_beam_reference(caster: Caster) -> None:
    # Thousands of beams over a fine grid: the whole-block decisions carry most of the area.
    grid = OccupancyGrid((200, 200), 0.05, (0.0, 0.0))
    origin, angles, ranges = _boxes_scan(2500, 1)
    hits, misses = cast_rays(grid, origin, angles, ranges, 6.0, caster)
    ref_hits, ref_misses = reference_cast_rays(grid, origin, angles, ranges, 6.0)
    assert hits.tolist() == ref_hits.tolist()
    assert misses.tolist() == ref_misses.tolist()
    assert len(misses) > 5000


@pytest.mark.parametrize("caster", CASTERS)
def test_rays_from_grid_corners_and_axes_match_the_reference(caster: Caster) -> None:
    # Exact corners and axis-parallel beams: the tie-break rules must agree cell for cell.
    grid = OccupancyGrid((12, 12), 1.0, (-6.0, -6.0))
    angles = np.concatenate([np.arange(8) * math.pi / 4, np.arange(8) * math.pi / 4 + 1e-12])
    ranges = np.array([3.0, 2.0 * math.sqrt(2), 4.0, math.inf] * 4)
    for origin in [(0.0, 0.0), (0.5, 0.5), (0.5, 0.0), (-6.0, -6.0)]:
        hits, misses = cast_rays(grid, origin, angles, ranges, 5.0, caster)
        ref_hits, ref_misses = reference_cast_rays(grid, origin, angles, ranges, 5.0)
        assert hits.tolist() == ref_hits.tolist(), origin
        assert misses.tolist() == ref_misses.tolist(), origin


def test_auto_walks_a_sparse_scan_and_decides_blocks_for_a_dense_one(monkeypatch: pytest.MonkeyPatch) -> None:
    import memory.occupancy as occupancy

    walked: list[int] = []
    real_walk = occupancy.walk_beams

    def counting_walk(*args: object, **kwargs: object) -> tuple[np.ndarray, np.ndarray]:
        walked.append(1)
        return real_walk(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(occupancy, "walk_beams", counting_walk)
    grid = OccupancyGrid((200, 200), 0.05, (0.0, 0.0))
    for n_beams, expect_walk in ((120, True), (6000, False)):
        walked.clear()
        origin, angles, ranges = _boxes_scan(n_beams, 1)
        hits, misses = cast_rays(grid, origin, angles, ranges, 6.0)
        ref_hits, ref_misses = reference_cast_rays(grid, origin, angles, ranges, 6.0)
        assert bool(walked) is expect_walk, n_beams
        assert hits.tolist() == ref_hits.tolist() and misses.tolist() == ref_misses.tolist()


def test_unknown_caster_is_rejected() -> None:
    grid = OccupancyGrid((4, 4), 1.0)
    with pytest.raises(ValueError, match="caster"):
        cast_rays(grid, (1.0, 1.0), [0.0], [1.0], 5.0, "bresenham")  # type: ignore[arg-type]


@st.composite
def _scans(draw: st.DrawFn) -> tuple[OccupancyGrid, tuple[float, float], np.ndarray, np.ndarray, float]:
    h, w = draw(st.integers(1, 40)), draw(st.integers(1, 40))
    res = draw(st.sampled_from([0.05, 0.1, 0.3, 1.0]))
    gx, gy = draw(st.floats(-3.0, 3.0)), draw(st.floats(-3.0, 3.0))
    grid = OccupancyGrid((h, w), res, (gx, gy))
    if draw(st.booleans()):  # on the lattice: cell corners, edges and centres (the tie cases)
        ox = gx + draw(st.integers(-2, 2 * w + 2)) * res / 2
        oy = gy + draw(st.integers(-2, 2 * h + 2)) * res / 2
    else:
        ox = gx + draw(st.floats(-0.3, 1.3)) * w * res
        oy = gy + draw(st.floats(-0.3, 1.3)) * h * res
    n = draw(st.integers(1, 200))
    if draw(st.booleans()):
        start = draw(st.sampled_from([0.0, math.pi / 4, draw(st.floats(-4.0, 4.0))]))
        angles = start + np.linspace(-math.pi, math.pi, n, endpoint=False)
    else:
        seed = draw(st.integers(0, 2**31))
        angles = np.random.default_rng(seed).uniform(-4.0, 4.0, n)
    max_range = draw(st.floats(0.2, 1.5)) * max(h, w) * res
    seed = draw(st.integers(0, 2**31))
    r = np.random.default_rng(seed)
    ranges = r.uniform(0.0, 1.3 * max_range, n)
    kind = r.random(n)
    ranges[kind < 0.05] = math.inf
    ranges[(kind >= 0.05) & (kind < 0.08)] = math.nan
    if draw(st.booleans()):  # ranges on cell boundaries
        ranges = np.round(ranges / res) * res
    return grid, (ox, oy), angles, ranges, max_range


@given(_scans(), st.sampled_from(CASTERS))
@settings(max_examples=80, deadline=None)
def test_every_caster_equals_the_per_beam_reference(
    scan: tuple[OccupancyGrid, tuple[float, float], np.ndarray, np.ndarray, float], caster: Caster
) -> None:
    grid, origin, angles, ranges, max_range = scan
    hits, misses = cast_rays(grid, origin, angles, ranges, max_range, caster)
    ref_hits, ref_misses = reference_cast_rays(grid, origin, angles, ranges, max_range)
    assert hits.tolist() == ref_hits.tolist()
    assert misses.tolist() == ref_misses.tolist()
    assert not set(hits.tolist()) & set(misses.tolist())


@given(_scans(), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
@settings(max_examples=25, deadline=None)
def test_integration_sequence_equals_reference(
    scan: tuple[OccupancyGrid, tuple[float, float], np.ndarray, np.ndarray, float], dx: float, dy: float
) -> None:
    grid, origin, angles, ranges, max_range = scan
    peer = grid.copy()
    for o in (origin, (origin[0] + dx, origin[1] + dy)):
        ours_update = grid.integrate_rays(o, angles, ranges, max_range)
        peer_update = reference_integrate_rays(peer, o, angles, ranges, max_range)
        assert ours_update.changed.tolist() == peer_update.changed.tolist()
        assert (ours_update.rows, ours_update.cols) == (peer_update.rows, peer_update.cols)
    assert np.array_equal(grid.state, peer.state)
    assert np.array_equal(grid.log_odds, peer.log_odds)


@given(
    n=st.integers(500, 1500),
    seed=st.integers(0, 2**31),
    res=st.sampled_from([0.05, 0.1]),
    uniform=st.booleans(),
    caster=st.sampled_from(CASTERS),
)
@settings(max_examples=10, deadline=None)
def test_dense_random_scans_equal_reference(n: int, seed: int, res: float, uniform: bool, caster: Caster) -> None:
    # Dense fans over 64-96 cell grids: whole 16- and 4-cell blocks get decided at once here.
    rng = np.random.default_rng(seed)
    side = int(rng.integers(64, 97))
    grid = OccupancyGrid((side, side), res, (0.0, 0.0))
    origin = (float(rng.uniform(0.0, side * res)), float(rng.uniform(0.0, side * res)))
    angles = rng.uniform(-math.pi, math.pi) + np.linspace(-math.pi, math.pi, n, endpoint=False)
    max_range = side * res * 0.8
    if uniform:
        ranges = rng.uniform(0.0, max_range * 1.1, n)
    else:
        lo = rng.uniform(0.0, side * res, size=(6, 2))
        boxes = np.hstack([lo, lo + rng.uniform(0.2, 1.5, size=(6, 2))])
        ranges = cast_against_boxes(boxes, origin, angles, max_range)
    hits, misses = cast_rays(grid, origin, angles, ranges, max_range, caster)
    ref_hits, ref_misses = reference_cast_rays(grid, origin, angles, ranges, max_range)
    assert hits.tolist() == ref_hits.tolist()
    assert misses.tolist() == ref_misses.tolist()
