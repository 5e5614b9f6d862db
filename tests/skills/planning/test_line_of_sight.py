"""Segment checks against a brute-force closed-square test, and in-place refreshes of the sums."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from skills.planning.line_of_sight import SegmentChecker

H, W = 9, 13


def touched_cells(p0: np.ndarray, p1: np.ndarray, h: int, w: int) -> set[tuple[int, int]]:
    """Every cell whose closed square meets the segment (Liang-Barsky per cell, 1e-9 slack)."""
    cells = set()
    d = p1 - p0
    for r in range(h):
        for c in range(w):
            t0, t1, ok = 0.0, 1.0, True
            for axis, lo, hi in ((0, r, r + 1), (1, c, c + 1)):
                if abs(d[axis]) < 1e-9:
                    ok &= lo - 1e-9 <= p0[axis] <= hi + 1e-9
                else:
                    a = (lo - 1e-9 - p0[axis]) / d[axis]
                    b = (hi + 1e-9 - p0[axis]) / d[axis]
                    t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
            if ok and t0 <= t1:
                cells.add((r, c))
    return cells


point = st.one_of(
    st.tuples(st.floats(0.0, H - 1e-6), st.floats(0.0, W - 1e-6)),
    st.tuples(st.floats(0.0, H - 1e-6), st.integers(0, W - 1)).map(lambda p: (p[0], float(p[1]))),
    st.tuples(st.integers(0, H - 1), st.integers(0, W - 1)).map(lambda rc: (rc[0] + 0.5, rc[1] + 0.5)),
)


@settings(max_examples=150, deadline=None)
@given(seed=st.integers(0, 2**31), a=point, b=point)
def test_counts_match_the_brute_force_closed_square_rule(
    seed: int, a: tuple[float, float], b: tuple[float, float]
) -> None:
    rng = np.random.default_rng(seed)
    blocked = rng.random((H, W)) < 0.08
    unknown = (rng.random((H, W)) < 0.25) & ~blocked
    p0, p1 = np.array(a), np.array(b)
    cells = touched_cells(p0, p1, H, W)
    counts = SegmentChecker(blocked, unknown).counts(p0[None], p1[None])
    assert bool(counts.blocked[0]) == any(blocked[c] for c in cells)
    if not counts.blocked[0]:
        assert counts.unknown[0] == sum(bool(unknown[c]) for c in cells)
        assert counts.cells[0] == len(cells)


def test_a_diagonal_through_a_corner_touches_all_four_cells() -> None:
    blocked = np.zeros((3, 3), dtype=bool)
    checker = SegmentChecker(blocked, np.zeros_like(blocked))
    counts = checker.counts([[0.5, 0.5]], [[1.5, 1.5]])
    assert counts.cells.tolist() == [4]
    blocked[0, 1] = True  # one of the two cells the move cuts past
    checker.refresh(slice(0, 1), slice(1, 2))
    assert checker.clear([[0.5, 0.5]], [[1.5, 1.5]], allow_unknown=True).tolist() == [False]
    # A move along the centre of row 1 stays off row 0, blocked cell included.
    assert checker.clear([[1.5, 0.5]], [[1.5, 2.5]], allow_unknown=True).tolist() == [True]


def test_unknown_cells_block_only_when_not_allowed() -> None:
    blocked = np.zeros((3, 5), dtype=bool)
    unknown = np.zeros_like(blocked)
    unknown[1, 2] = True
    checker = SegmentChecker(blocked, unknown)
    p0, p1 = [[1.5, 0.5]], [[1.5, 4.5]]
    assert checker.clear(p0, p1, allow_unknown=True).tolist() == [True]
    assert checker.clear(p0, p1, allow_unknown=False).tolist() == [False]
    counts = checker.counts(p0, p1)
    assert counts.unknown.tolist() == [1] and counts.cells.tolist() == [5]


def test_long_batches_agree_with_single_checks() -> None:
    rng = np.random.default_rng(3)
    blocked = rng.random((200, 300)) < 0.01
    unknown = np.zeros_like(blocked)
    checker = SegmentChecker(blocked, unknown)
    p0 = rng.uniform(0, [200, 300], size=(400, 2))
    p1 = rng.uniform(0, [200, 300], size=(400, 2))
    batch = checker.clear(p0, p1, allow_unknown=False)
    single = [
        bool(checker.clear(a[None], b[None], allow_unknown=False)[0]) for a, b in zip(p0, p1, strict=True)
    ]
    assert batch.tolist() == single
    assert 0 < batch.sum() < len(batch)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_refresh_of_a_box_equals_a_rebuild(seed: int) -> None:
    rng = np.random.default_rng(seed)
    h, w = (int(v) for v in rng.integers(1, 25, size=2))
    blocked = rng.random((h, w)) < 0.3
    unknown = (rng.random((h, w)) < 0.3) & ~blocked
    checker = SegmentChecker(blocked, unknown)
    r0, c0 = int(rng.integers(0, h)), int(rng.integers(0, w))
    r1, c1 = int(rng.integers(r0, h + 1)), int(rng.integers(c0, w + 1))
    blocked[r0:r1, c0:c1] = rng.random((r1 - r0, c1 - c0)) < 0.5
    unknown[r0:r1, c0:c1] = (rng.random((r1 - r0, c1 - c0)) < 0.3) & ~blocked[r0:r1, c0:c1]
    checker.refresh(slice(r0, r1), slice(c0, c1))
    fresh = SegmentChecker(blocked.copy(), unknown.copy())
    p0 = rng.uniform(0, [h, w], size=(50, 2))
    p1 = rng.uniform(0, [h, w], size=(50, 2))
    a, b = checker.counts(p0, p1), fresh.counts(p0, p1)
    assert a.blocked.tolist() == b.blocked.tolist()
    assert a.unknown[~a.blocked].tolist() == b.unknown[~b.blocked].tolist()
