"""Scan kernels: the beam walk (hand-traced beams, corners, off-grid origins, buffer reuse) and the evidence update."""

from __future__ import annotations

import math

import numpy as np
import pytest

from benchmarks.mapping import reference_cast_rays
from memory.occupancy import OccupancyGrid, beam_directions, beam_reach
from memory.scan_kernels import WalkBuffers, add_evidence, walk_beams


def _walk(
    grid: OccupancyGrid, origin: tuple[float, float], angles: list[float], ranges: list[float], max_range: float,
    buffers: WalkBuffers | None = None,
) -> tuple[list[int], list[int]]:
    ux, uy = beam_directions(np.asarray(angles, dtype=np.float64))
    valid, reach, has_hit = beam_reach(np.asarray(ranges, dtype=np.float64), max_range)
    bufs = buffers if buffers is not None else WalkBuffers(grid.state.size)
    hits, misses = walk_beams(
        grid.shape, grid.resolution, grid.origin, origin, ux[valid], uy[valid], reach[valid], has_hit[valid], bufs
    )
    return hits.tolist(), sorted(misses.tolist())


def test_beam_along_x_misses_the_cells_it_crosses_and_hits_its_end_cell() -> None:
    grid = OccupancyGrid((3, 10), 1.0)
    hits, misses = _walk(grid, (0.5, 1.5), [0.0], [4.2], 20.0)
    w = 10
    assert hits == [1 * w + 4]
    assert misses == [1 * w + c for c in range(4)]


def test_a_beam_along_a_grid_line_belongs_to_the_cells_on_its_plus_side() -> None:
    # y = 1.0 is the line between rows 0 and 1; sin(0) = 0 counts as a tiny positive y component.
    grid = OccupancyGrid((3, 6), 1.0)
    hits, misses = _walk(grid, (0.5, 1.0), [0.0], [3.2], 20.0)
    assert hits == [1 * 6 + 3]
    assert misses == [1 * 6 + c for c in range(3)]


def test_corner_ties_agree_with_the_reference() -> None:
    grid = OccupancyGrid((12, 12), 1.0, (-6.0, -6.0))
    angles = list(np.arange(16) * math.pi / 8)
    ranges = [3.0, 2.0 * math.sqrt(2), 4.0, math.inf] * 4
    for origin in [(0.0, 0.0), (0.5, 0.5), (-6.0, -6.0), (6.0, 6.0)]:
        ref_hits, ref_misses = reference_cast_rays(grid, origin, angles, ranges, 5.0)
        assert _walk(grid, origin, angles, ranges, 5.0) == (ref_hits.tolist(), ref_misses.tolist()), origin


def test_a_beam_with_no_return_misses_every_cell_up_to_max_range() -> None:
    grid = OccupancyGrid((1, 10), 1.0)
    hits, misses = _walk(grid, (0.5, 0.5), [0.0], [math.inf], 3.7)
    assert hits == []
    assert misses == [0, 1, 2, 3, 4]  # the reach ends at x = 4.2, inside cell 4


def test_origin_far_off_the_grid_walks_into_it() -> None:
    grid = OccupancyGrid((8, 8), 0.5, (10.0, -2.0))
    origin = (-5.0, 0.3)
    angles = list(np.linspace(-0.2, 0.2, 9))
    ranges = [18.0] * 9
    ref_hits, ref_misses = reference_cast_rays(grid, origin, angles, ranges, 25.0)
    hits, misses = _walk(grid, origin, angles, ranges, 25.0)
    assert misses and hits == ref_hits.tolist() and misses == ref_misses.tolist()


def test_hits_win_over_misses_and_buffers_come_back_clear() -> None:
    grid = OccupancyGrid((10, 10), 1.0)
    buffers = WalkBuffers(grid.state.size)
    # The first beam ends in cell (5, 2); the second passes through it and goes on.
    hits, misses = _walk(grid, (0.5, 5.5), [0.0, 0.0], [2.2, 6.0], 20.0, buffers)
    assert hits == [5 * 10 + 2, 5 * 10 + 6]
    assert 5 * 10 + 2 not in misses
    assert not buffers.flags.any()
    again = _walk(grid, (0.5, 5.5), [0.0, 0.0], [2.2, 6.0], 20.0, buffers)
    assert again == (hits, misses)


def test_buffers_of_another_grid_are_rejected() -> None:
    grid = OccupancyGrid((10, 10), 1.0)
    with pytest.raises(ValueError, match="buffers hold 50 cells"):
        _walk(grid, (0.5, 0.5), [0.0], [2.0], 20.0, WalkBuffers(50))


def test_add_evidence_matches_numpy_float32_arithmetic_and_reports_flips() -> None:
    rng = np.random.default_rng(0)
    log_odds = rng.uniform(-2.5, 4.0, 500).astype(np.float32)
    state = np.where(log_odds > 0, 1, np.where(log_odds < 0, 0, -1)).astype(np.int8)
    cells = rng.choice(500, 300, replace=False).astype(np.int64)
    expected = log_odds.copy()
    expected[cells] = np.clip(expected[cells] + np.float32(-0.4), np.float32(-2.0), np.float32(3.5))
    expected_state = np.where(expected > 0, 1, np.where(expected < 0, 0, -1)).astype(np.int8)
    flipped = np.empty(300, dtype=np.int64)
    before = state.copy()
    count = add_evidence(log_odds, state, cells, -0.4, (-2.0, 3.5), (0.0, 0.0), flipped)
    assert np.array_equal(log_odds, expected)  # bit for bit
    assert np.array_equal(state, expected_state)
    assert count > 0
    assert flipped[:count].tolist() == [int(c) for c in cells if before[c] != expected_state[c]]
