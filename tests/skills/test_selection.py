"""Tests of goal selection: section 3.3 as a table of cases, then hysteresis and the blacklist."""

from __future__ import annotations

import numpy as np
import pytest

from memory.types import Pose2D
from skills.selection import (
    FrontierCandidates,
    GoalKind,
    GoalSelector,
    InstanceCandidates,
    SelectionParams,
    closest_frontier,
)

ORIGIN = Pose2D(0.0, 0.0, 0.0)
NO_HYSTERESIS = SelectionParams(delta_reached_m=1.0, hysteresis_ratio=0.0)

Points = list[list[float]]


def inst(xy: Points, s_vl: list[float], ids: list[int] | None = None) -> InstanceCandidates:
    return InstanceCandidates.of(np.array(xy).reshape(-1, 2), s_vl, ids)


def front(xy: Points, s_nesy: list[float]) -> FrontierCandidates:
    return FrontierCandidates.of(np.array(xy).reshape(-1, 2), s_nesy)


# (case, params, instances, frontiers, expected kind, expected index)
SECTION_3_3 = [
    (
        "instance beats frontier",
        NO_HYSTERESIS,
        inst([[3, 0]], [0.4]),
        front([[2, 0]], [0.9]),
        GoalKind.INSTANCE,
        0,
    ),
    (
        "highest S_VL instance",
        NO_HYSTERESIS,
        inst([[3, 0], [0, 4]], [0.4, 0.7]),
        front([[2, 0]], [0.9]),
        GoalKind.INSTANCE,
        1,
    ),
    (
        "instance too close -> frontier",
        NO_HYSTERESIS,
        inst([[0.5, 0]], [0.9]),
        front([[2, 0], [0, 5]], [0.3, 0.6]),
        GoalKind.FRONTIER,
        1,
    ),
    (
        "instance exactly at delta is not beyond it",
        NO_HYSTERESIS,
        inst([[1.0, 0]], [0.9]),
        front([[2, 0]], [0.3]),
        GoalKind.FRONTIER,
        0,
    ),
    (
        "close frontier skipped",
        NO_HYSTERESIS,
        inst([], []),
        front([[0.5, 0], [3, 0]], [0.9, 0.2]),
        GoalKind.FRONTIER,
        1,
    ),
    (
        "nothing beyond delta -> hold",
        NO_HYSTERESIS,
        inst([[0.2, 0]], [0.9]),
        front([[0.5, 0.5]], [0.9]),
        GoalKind.HOLD,
        -1,
    ),
    (
        "no candidates -> hold",
        NO_HYSTERESIS,
        InstanceCandidates.none(),
        FrontierCandidates.none(),
        GoalKind.HOLD,
        -1,
    ),
    (
        "no-ibtp ignores instances",
        SelectionParams(use_instances=False, hysteresis_ratio=0.0),
        inst([[3, 0]], [0.9]),
        front([[2, 0], [0, 3]], [0.1, 0.2]),
        GoalKind.FRONTIER,
        1,
    ),
    (
        "no-ibtp with only instances -> hold",
        SelectionParams(use_instances=False),
        inst([[3, 0]], [0.9]),
        FrontierCandidates.none(),
        GoalKind.HOLD,
        -1,
    ),
    (
        "ties go to the lower index",
        NO_HYSTERESIS,
        inst([], []),
        front([[2, 0], [0, 2]], [0.5, 0.5]),
        GoalKind.FRONTIER,
        0,
    ),
]


@pytest.mark.parametrize(
    ("params", "instances", "frontiers", "kind", "index"),
    [case[1:] for case in SECTION_3_3],
    ids=[case[0] for case in SECTION_3_3],
)
def test_section_3_3(
    params: SelectionParams,
    instances: InstanceCandidates,
    frontiers: FrontierCandidates,
    kind: GoalKind,
    index: int,
) -> None:
    decision = GoalSelector(params).select(ORIGIN, instances, frontiers)
    assert decision.kind is kind
    assert decision.index == index
    if kind is GoalKind.HOLD:
        assert np.array_equal(decision.xy, ORIGIN.xy) and decision.score == 0.0
    elif kind is GoalKind.INSTANCE:
        assert np.array_equal(decision.xy, instances.xy[index])
        assert decision.score == instances.s_vl[index]
    else:
        assert np.array_equal(decision.xy, frontiers.xy[index])
        assert decision.score == frontiers.s_nesy[index]


def test_decision_carries_ids_and_terms() -> None:
    d = GoalSelector().select(ORIGIN, inst([[3, 0], [0, 4]], [0.2, 0.7], ids=[17, 42]), front([], []))
    assert d.candidate_id == 42 and d.terms == {"s_vl": 0.7}
    frontiers = FrontierCandidates.of([[2.0, 0.0]], [0.6], {"s_dist": [1 / 3], "s_vl": [0.5]})
    d = GoalSelector().select(ORIGIN, InstanceCandidates.none(), frontiers)
    assert d.candidate_id == -1 and d.terms == {"s_nesy": 0.6, "s_dist": 1 / 3, "s_vl": 0.5}
    with pytest.raises(ValueError):
        FrontierCandidates.of([[2.0, 0.0]], [0.6, 0.1])


def test_hysteresis_keeps_near_equal_goal() -> None:
    sel = GoalSelector(SelectionParams(hysteresis_ratio=0.1, goal_match_radius_m=1.0))
    none = InstanceCandidates.none()
    assert sel.select(ORIGIN, none, front([[3, 0], [0, 3]], [0.50, 0.45])).index == 0
    # The current goal moved 0.2 m; the rival's 0.54 does not beat 0.50 * 1.1 = 0.55.
    kept = sel.select(ORIGIN, none, front([[0, 3], [3, 0.2]], [0.54, 0.50]))
    assert kept.index == 1 and kept.reason == "kept current goal (hysteresis)"
    assert np.array_equal(kept.xy, [3.0, 0.2])
    # 0.60 does beat it.
    assert sel.select(ORIGIN, none, front([[0, 3], [3, 0.2]], [0.60, 0.50])).index == 0


def test_hysteresis_lets_go_of_vanished_goal_and_yields_to_instances() -> None:
    sel = GoalSelector(SelectionParams(hysteresis_ratio=0.5))
    none = InstanceCandidates.none()
    assert sel.select(ORIGIN, none, front([[3, 0], [0, 3]], [0.50, 0.45])).index == 0
    # The current goal is no longer near any candidate: the best one wins even though it is weaker.
    assert sel.select(ORIGIN, none, front([[0, 3], [5, 5]], [0.45, 0.40])).index == 0
    # An instance appears: section 3.3 priority, whatever the frontier scores.
    d = sel.select(ORIGIN, inst([[4, 4]], [0.1]), front([[0, 3]], [0.9]))
    assert d.kind is GoalKind.INSTANCE


def test_hysteresis_margin_is_absolute() -> None:
    sel = GoalSelector(SelectionParams(hysteresis_ratio=0.0, hysteresis_margin=0.2))
    none = InstanceCandidates.none()
    sel.select(ORIGIN, none, front([[3, 0], [0, 3]], [0.5, 0.1]))
    assert sel.select(ORIGIN, none, front([[3, 0], [0, 3]], [0.5, 0.7])).index == 0  # 0.7 <= 0.5 + 0.2
    assert sel.select(ORIGIN, none, front([[3, 0], [0, 3]], [0.5, 0.71])).index == 1


def test_blacklist_skips_and_expires() -> None:
    sel = GoalSelector(SelectionParams(blacklist_radius_m=1.0, blacklist_ttl_s=10.0, hysteresis_ratio=0.0))
    frontiers = front([[3.5, 0], [0, 3]], [0.9, 0.2])
    assert sel.select(ORIGIN, InstanceCandidates.none(), frontiers, now_s=0.0).index == 0
    sel.blacklist([3.0, 0.0], t=1.0, reason="unreachable")
    assert sel.current is None  # the blacklisted current goal is dropped
    assert sel.select(ORIGIN, InstanceCandidates.none(), frontiers, now_s=5.0).index == 1
    assert sel.select(ORIGIN, InstanceCandidates.none(), frontiers, now_s=11.5).index == 0
    assert sel.blacklist_store.entries == []


def test_blacklist_applies_to_instances() -> None:
    sel = GoalSelector()
    sel.blacklist([3.0, 0.0], t=0.0, reason="verified: not the target")
    d = sel.select(ORIGIN, inst([[3.2, 0.1]], [0.9]), front([[0, 3]], [0.1]))
    assert d.kind is GoalKind.FRONTIER


def test_closest_frontier_policy() -> None:
    pts = np.array([[5, 0], [0.5, 0], [2, 2], [-2, -1.5]])  # distances 5, 0.5 (reached), 2.83, 2.5
    d = closest_frontier(ORIGIN, pts, delta_reached_m=1.0)
    assert d.kind is GoalKind.FRONTIER and d.index == 3 and d.score == pytest.approx(2.5)
    sel = GoalSelector()
    sel.blacklist([-2.0, -1.5], t=0.0, reason="stuck")
    assert closest_frontier(ORIGIN, pts, 1.0, sel.blacklist_store).index == 2
    assert closest_frontier(ORIGIN, [[0.5, 0.0]], 1.0).is_hold
    assert closest_frontier(ORIGIN, np.zeros((0, 2)), 1.0).is_hold


def test_params_reject_nonsense() -> None:
    with pytest.raises(ValueError):
        SelectionParams(delta_reached_m=-1.0)
    with pytest.raises(ValueError):
        SelectionParams(blacklist_ttl_s=0.0)
