"""Tests of the NeSy scoring policy (eqs. 2–8) against hand-computed values."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import numpy.typing as npt
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from memory.types import Pose2D
from skills.scoring import (
    ScoringParams,
    VLScoreBook,
    angular_offset,
    distance_score,
    nesy_score,
    score_frontiers,
    unknown_ratio,
    unknown_score,
    view_confidence,
    vl_score,
)

HFOV = math.pi / 2


def grid(text: str) -> npt.NDArray[np.int8]:
    """A hand-drawn grid: one line per row (row 0 first), ``#`` occupied, ``.`` free, ``?`` unknown."""
    codes = {"#": OCCUPIED, ".": FREE, "?": UNKNOWN}
    rows = [line.split() for line in text.strip().splitlines()]
    return np.array([[codes[ch] for ch in row] for row in rows], dtype=np.int8)


def bfs_ratio(state: npt.NDArray[np.int8], goal: tuple[int, int], radius: float) -> float:
    """Oracle: the literal BFS of eq. 6 (4-neighbours, no obstacles, Euclidean disc)."""
    h, w = state.shape
    if state[goal] == OCCUPIED:
        return 0.0
    seen = {goal}
    queue = deque([goal])
    while queue:
        r, c = queue.popleft()
        for nr, nc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            inside = 0 <= nr < h and 0 <= nc < w
            in_disc = (nr - goal[0]) ** 2 + (nc - goal[1]) ** 2 <= radius**2
            if inside and in_disc and (nr, nc) not in seen and state[nr, nc] != OCCUPIED:
                seen.add((nr, nc))
                queue.append((nr, nc))
    return sum(state[cell] == UNKNOWN for cell in seen) / len(seen)


# --- eq. 2 ---------------------------------------------------------------------------------------


def test_angular_offset_by_hand() -> None:
    pose = Pose2D(1.0, 2.0, math.pi / 2)
    goals = [[1.0, 3.0], [0.0, 2.0], [2.0, 2.0], [1.0, 1.0]]
    # bearings pi/2, pi, 0, -pi/2 minus the heading pi/2; -pi wraps to +pi.
    assert np.allclose(angular_offset(goals, pose), [0.0, math.pi / 2, -math.pi / 2, math.pi])


@settings(max_examples=50, deadline=None)
@given(
    st.floats(-50, 50),
    st.floats(-50, 50),
    st.floats(-20, 20),
    st.lists(st.tuples(st.floats(-50, 50), st.floats(-50, 50)), min_size=1, max_size=8),
)
def test_angular_offset_wrapped(x: float, y: float, yaw: float, goals: list[tuple[float, float]]) -> None:
    d = angular_offset(np.array(goals), Pose2D(x, y, yaw))
    assert np.all(d > -math.pi) and np.all(d <= math.pi)
    bearing = np.arctan2(np.array(goals)[:, 1] - y, np.array(goals)[:, 0] - x)
    assert np.allclose(np.cos(d), np.cos(bearing - yaw)) and np.allclose(np.sin(d), np.sin(bearing - yaw))


# --- eqs. 3-4 ------------------------------------------------------------------------------------


def test_view_confidence_by_hand() -> None:
    d = np.array([0.0, math.pi / 8, -math.pi / 8, math.pi / 12, math.pi / 4, 1.0, -3.0])
    # cos^2(d / (pi/4) * pi/2) = cos^2(2 d): 1, cos^2(pi/4)=0.5, 0.5, cos^2(pi/6)=0.75, 0 at the edge;
    # 1.0 rad is outside the FoV (cos^2(2) = 0.17 would leak in without the cut).
    assert np.allclose(view_confidence(d, HFOV), [1.0, 0.5, 0.5, 0.75, 0.0, 0.0, 0.0])


def test_vl_score_two_regions_by_hand() -> None:
    pose = Pose2D(0.0, 0.0, 0.0)
    regions = [[0.0, 0.1, 0.6], [math.pi / 8, 0.1, 0.5]]
    goals = [
        [1.0, 0.0],  # dtheta 0: 0.6 + 0.5 exp(-0.5 (pi/8 / 0.1)^2) = 0.600224
        [math.cos(math.pi / 8), math.sin(math.pi / 8)],  # (0.6 exp(-7.71) + 0.5) * C=0.5 = 0.250134
        [0.0, -3.0],  # dtheta -pi/2: outside the FoV
        [math.cos(0.05), math.sin(0.05)],  # (0.529498 + 0.001408) * cos^2(0.1)=0.990033 = 0.525615
    ]
    expected = [0.6002240199, 0.2501344119, 0.0, 0.5256151784]
    assert np.allclose(vl_score(goals, pose, regions, HFOV), expected, atol=1e-9)


def test_vl_score_is_clipped_and_defaults_sigma() -> None:
    pose = Pose2D(0.0, 0.0, 0.0)
    # Two strong regions on the axis sum to 1.6 before clipping.
    assert vl_score([[2.0, 0.0]], pose, [[0.0, 0.1, 0.8], [0.0, 0.1, 0.8]], HFOV)[0] == 1.0
    # sigma <= 0 means "not given": the default 0.1 rad applies.
    goal = [[math.cos(0.1), math.sin(0.1)]]
    given_sigma = vl_score(goal, pose, [[0.0, 0.1, 0.5]], HFOV)
    assert np.allclose(vl_score(goal, pose, [[0.0, 0.0, 0.5]], HFOV), given_sigma)
    assert np.allclose(given_sigma, 0.5 * math.exp(-0.5) * math.cos(0.2) ** 2)


def test_vl_score_without_regions_is_zero() -> None:
    assert np.array_equal(vl_score([[1.0, 0.0], [2.0, 1.0]], Pose2D(0, 0, 0), np.zeros((0, 3)), HFOV), [0, 0])
    with pytest.raises(ValueError):
        vl_score([[1.0, 0.0]], Pose2D(0, 0, 0), [[0.0, 0.1]], HFOV)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-10, 10), st.floats(-10, 10)), min_size=1, max_size=20),
    st.lists(
        st.tuples(st.floats(-0.8, 0.8), st.floats(0.01, 1.0), st.floats(0.0, 3.0)), min_size=0, max_size=6
    ),
    st.floats(-4, 4),
)
def test_vl_score_in_unit_range(
    goals: list[tuple[float, float]], regions: list[tuple[float, float, float]], yaw: float
) -> None:
    s = vl_score(np.array(goals), Pose2D(0.1, -0.2, yaw), np.array(regions).reshape(-1, 3), HFOV)
    assert s.shape == (len(goals),)
    assert np.all(s >= 0.0) and np.all(s <= 1.0)


# --- eqs. 5, 7, 8 --------------------------------------------------------------------------------


def test_distance_score_by_hand() -> None:
    assert np.allclose(distance_score([[3.0, 4.0], [0.0, 0.0], [1.0, 0.0]], [0.0, 0.0]), [1 / 6, 1.0, 0.5])


def test_unknown_score_by_hand() -> None:
    # 1 - exp(-k ratio) with k = 3: 0, 1 - e^-1.5, 1 - e^-3.
    assert np.allclose(unknown_score([0.0, 0.5, 1.0], 3.0), [0.0, 0.7768698399, 0.9502129316])


def test_nesy_score_and_curiosity_switches() -> None:
    base = ScoringParams(w_dist=0.5, w_vl=1.0)
    # 0.5 * 0.5 + 1.0 * 0.4 * 0.75 = 0.55
    assert np.allclose(nesy_score([0.5], [0.4], [0.75], base), [0.55])
    no_unknown = ScoringParams(w_dist=0.5, w_vl=1.0, use_unknown=False)
    assert np.allclose(nesy_score([0.5], [0.4], [0.75], no_unknown), [0.65])
    no_distance = ScoringParams(w_dist=0.5, w_vl=1.0, use_distance=False)
    assert np.allclose(nesy_score([0.5], [0.4], [0.75], no_distance), [0.3])
    no_curiosity = ScoringParams(w_dist=0.5, w_vl=2.0, use_distance=False, use_unknown=False)
    assert np.allclose(nesy_score([0.5], [0.4], [0.75], no_curiosity), [0.8])


def test_params_reject_nonsense() -> None:
    with pytest.raises(ValueError):
        ScoringParams(sigma=0.0)
    with pytest.raises(ValueError):
        ScoringParams(unknown_radius_m=-1.0)


# --- eq. 6 ---------------------------------------------------------------------------------------

WALL = grid(
    """
    . . # ? ?
    . . # ? ?
    . . # ? ?
    """
)


def test_unknown_ratio_wall_blocks_bfs() -> None:
    # From the free side the wall hides all six unknown cells; from the unknown side no free cell.
    assert np.array_equal(unknown_ratio(WALL, [[1, 0], [1, 3]], 10.0), [0.0, 1.0])


def test_unknown_ratio_radius_is_euclidean_disc() -> None:
    row = grid(". . ? ? ? ? ?")
    # radius 3: cols 0..3 -> 2 unknown of 4; radius 4.5: cols 0..4 -> 3 of 5; radius 0: the goal only.
    assert np.allclose(unknown_ratio(row, [[0, 0]], 3.0), [0.5])
    assert np.allclose(unknown_ratio(row, [[0, 0]], 4.5), [0.6])
    assert np.allclose(unknown_ratio(row, [[0, 0], [0, 2]], 0.0), [0.0, 1.0])
    # All unknown but a free centre, radius 3: the Euclidean disc has 29 cells (BFS steps would
    # give the 25-cell diamond, ratio 24/25).
    open_grid = np.full((7, 7), UNKNOWN, dtype=np.int8)
    open_grid[3, 3] = FREE
    assert np.allclose(unknown_ratio(open_grid, [[3, 3]], 3.0), [28 / 29])


def test_unknown_ratio_detour_must_stay_in_disc() -> None:
    room = grid(
        """
        ? ? ? ? ?
        # # # # .
        . . . . .
        """
    )
    # The only way to row 0 is the gap at (1, 4), 17 cells^2 from the goal (2, 0), then (0, 4) at 20.
    assert np.allclose(unknown_ratio(room, [[2, 0]], 4.0), [0.0])  # gap outside the disc
    assert np.allclose(unknown_ratio(room, [[2, 0]], 4.2), [0.0])  # gap inside, (0, 4) not
    assert np.allclose(unknown_ratio(room, [[2, 0]], 4.5), [5 / 11])  # 5 unknown of 5 + 1 + 5
    assert np.allclose(unknown_ratio(room, [[2, 0]], 10.0), [5 / 11])


def test_unknown_ratio_edge_cases() -> None:
    assert np.allclose(unknown_ratio(WALL, [[0, 2]], 5.0), [0.0])  # goal on the wall
    # ...also when it is the last cell of the grid, right of a passable run.
    assert np.allclose(unknown_ratio(grid("? . #"), [[0, 1], [0, 2]], 2.0), [0.5, 0.0])
    assert unknown_ratio(WALL, np.zeros((0, 2), dtype=np.int64), 5.0).shape == (0,)
    with pytest.raises(ValueError):
        unknown_ratio(WALL, [[3, 0]], 5.0)
    with pytest.raises(ValueError):
        unknown_ratio(WALL, [[0, 0]], -1.0)


@settings(max_examples=60, deadline=None)
@given(
    st.integers(1, 10),
    st.integers(1, 12),
    st.floats(0.0, 7.0),
    st.integers(0, 2**31 - 1),
)
def test_unknown_ratio_matches_literal_bfs(h: int, w: int, radius: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    state = rng.choice(np.array([UNKNOWN, FREE, OCCUPIED], dtype=np.int8), size=(h, w), p=[0.4, 0.4, 0.2])
    goals = np.stack([rng.integers(0, h, 6), rng.integers(0, w, 6)], axis=1)
    ours = unknown_ratio(state, goals, radius)
    expected = [bfs_ratio(state, (int(r), int(c)), radius) for r, c in goals]
    assert np.allclose(ours, expected, rtol=0, atol=1e-12)
    assert np.all((ours >= 0) & (ours <= 1))


# --- VLScoreBook ---------------------------------------------------------------------------------


def test_score_book_assigns_once_and_only_in_view() -> None:
    book = VLScoreBook((10, 10), 1.0, (0.0, 0.0))
    ahead, left = [5.5, 0.5], [0.5, 5.5]
    facing_x = Pose2D(0.5, 0.5, 0.0)
    assert book.assign([ahead, left], facing_x, [[0.0, 0.1, 0.8]], HFOV) == 1
    assert np.allclose(book.lookup([ahead, left]), [0.8, 0.0])
    assert np.array_equal(book.assigned([ahead, left]), [True, False])
    # Turning left: "ahead" keeps its first score, "left" gets this view's.
    facing_y = Pose2D(0.5, 0.5, math.pi / 2)
    assert book.assign([ahead, left], facing_y, [[0.0, 0.1, 0.3]], HFOV) == 1
    assert np.allclose(book.lookup([ahead, left]), [0.8, 0.3])
    # A point in view without any detection region is assigned 0.
    assert book.assign([[0.5, 8.5]], facing_y, np.zeros((0, 3)), HFOV) == 1
    assert book.assigned([[0.5, 8.5]])[0] and book.lookup([[0.5, 8.5]], fill=-1.0)[0] == 0.0
    book.clear()
    assert not book.assigned([ahead, left, [0.5, 8.5]]).any()


def test_score_book_cells_range_and_bounds() -> None:
    book = VLScoreBook((10, 10), 1.0, (0.0, 0.0))
    pose = Pose2D(0.5, 0.5, 0.0)
    # Two points in one cell share it; a point beyond max range and one off the grid stay unassigned.
    pts = [[5.2, 0.5], [5.8, 0.9], [9.5, 0.5], [20.0, 0.5]]
    assert book.assign(pts, pose, [[0.0, 0.1, 0.8]], HFOV, max_range_m=6.0) == 1
    assert np.array_equal(book.assigned(pts), [True, True, False, False])
    assert np.allclose(book.lookup(pts, fill=-1.0), [0.8, 0.8, -1.0, -1.0])


# --- score_frontiers -----------------------------------------------------------------------------


def test_score_frontiers_combines_terms() -> None:
    state = WALL  # 3 x 5 cells of 1 m, origin (0, 0): x = col + 0.5, y = row + 0.5
    params = ScoringParams(k=3.0, w_dist=0.5, w_vl=1.0, unknown_radius_m=10.0)
    pose = Pose2D(0.5, 1.5, 0.0)
    pts = [[1.5, 1.5], [3.5, 1.5]]  # cells (1, 1): ratio 0; (1, 3): ratio 1
    scores = score_frontiers(pts, [0.4, 0.4], pose, state, 1.0, (0.0, 0.0), params)
    assert np.allclose(scores.ratio, [0.0, 1.0])
    assert np.allclose(scores.s_dist, [1 / 2, 1 / 4])
    assert np.allclose(scores.s_unknown, [0.0, 1 - math.exp(-3.0)])
    # 0.5 * 0.5 + 0 = 0.25;  0.5 * 0.25 + 0.4 * 0.950213 = 0.505085
    assert np.allclose(scores.s_nesy, [0.25, 0.125 + 0.4 * 0.9502129316])
    off = score_frontiers(pts, [0.4, 0.4], pose, state, 1.0, (0.0, 0.0), ScoringParams(use_unknown=False))
    assert np.array_equal(off.s_unknown, [1.0, 1.0]) and np.array_equal(off.ratio, [0.0, 0.0])
    with pytest.raises(ValueError):
        score_frontiers(pts, [0.4], pose, state, 1.0, (0.0, 0.0), params)
