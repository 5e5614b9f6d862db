"""Instance-based target points: threshold, voxel merge, persistence, retirement."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from skills.instances import Detection, InstanceError, InstanceParams, InstancePool, RetireReason


def _pool(tau: float = 0.5, voxel: float = 1.0) -> InstancePool:
    return InstancePool(InstanceParams(tau_det=tau, voxel_m=voxel))


def test_threshold_keeps_only_confidence_strictly_above_tau() -> None:
    pool = _pool(tau=0.5)
    report = pool.add(
        [
            Detection(1.0, 1.0, 0.49, "umbrella"),
            Detection(3.0, 3.0, 0.5, "umbrella"),  # equal is not "larger than"
            Detection(5.0, 5.0, 0.51, "umbrella"),
        ],
        t=2.0,
    )
    assert report.below_threshold == 2
    assert len(report.created) == 1
    (point,) = pool.active()
    assert point.xy == (5.0, 5.0) and point.confidence == 0.51 and point.first_seen_t == 2.0


def test_merge_in_same_voxel_keeps_max_confidence_and_weighted_position() -> None:
    pool = _pool(tau=0.1, voxel=1.0)
    pool.add([Detection(2.1, 3.1, 0.6, "rain boots", node_id="obj_7")], t=1.0)
    report = pool.add([Detection(2.9, 3.9, 0.2, "rain boots")], t=2.0)  # same voxel (2, 3)
    assert report.created == () and report.merged == (0,)
    (point,) = pool.active()
    # Weighted mean: (0.6 * 2.1 + 0.2 * 2.9) / 0.8 = 2.3, (0.6 * 3.1 + 0.2 * 3.9) / 0.8 = 3.3.
    assert point.xy == pytest.approx((2.3, 3.3))
    assert point.confidence == 0.6
    assert point.node_id == "obj_7"
    assert (point.first_seen_t, point.last_seen_t, point.hits) == (1.0, 2.0, 2)


def test_merge_across_voxel_border_within_voxel_m() -> None:
    pool = _pool(tau=0.1, voxel=1.0)
    pool.add([Detection(0.95, 0.5, 0.5, "jacket")], t=0.0)
    pool.add([Detection(1.05, 0.5, 0.5, "jacket")], t=0.0)  # voxel (1, 0) but 0.1 m away
    assert len(pool) == 1
    assert pool.active()[0].xy == pytest.approx((1.0, 0.5))


def test_far_points_and_other_labels_stay_separate() -> None:
    pool = _pool(tau=0.1, voxel=0.5)
    pool.add(
        [
            Detection(0.0, 0.0, 0.9, "umbrella"),
            Detection(3.0, 0.0, 0.8, "umbrella"),
            Detection(0.0, 0.0, 0.7, "jacket"),
        ],
        t=0.0,
    )
    assert [p.label for p in pool.active()] == ["umbrella", "umbrella", "jacket"]
    assert [p.id for p in pool.active("umbrella")] == [0, 1]
    arrays = pool.arrays("umbrella")
    assert arrays.ids.tolist() == [0, 1]
    assert np.allclose(arrays.xy, [[0.0, 0.0], [3.0, 0.0]])
    assert np.allclose(arrays.confidence, [0.9, 0.8])


def test_points_persist_across_ticks_until_retired() -> None:
    pool = _pool()
    pool.add([Detection(4.0, 4.0, 0.9, "shoes")], t=0.0)
    for t in (1.0, 2.0, 3.0):
        pool.add([], t=t)
    assert [p.id for p in pool.active()] == [0]
    retired = pool.retire(0, RetireReason.REACHED)
    assert retired.id == 0 and len(pool) == 0
    assert pool.retired()[0].reason is RetireReason.REACHED


def test_retired_location_never_comes_back_for_that_label() -> None:
    pool = _pool(tau=0.3, voxel=1.0)
    pool.add([Detection(5.2, 5.2, 0.8, "rain boots", node_id=3)], t=0.0)  # a sneaker look-alike
    pool.retire(0, RetireReason.REJECTED)
    report = pool.add(
        [
            Detection(5.8, 5.8, 0.95, "rain boots"),  # same voxel
            Detection(4.9, 5.2, 0.95, "rain boots"),  # next voxel but 0.3 m away
            Detection(9.0, 9.0, 0.95, "rain boots", node_id=3),  # the same scene-graph node
            Detection(5.5, 5.5, 0.95, "umbrella"),  # another label: not blocked
            Detection(8.0, 5.2, 0.95, "rain boots"),  # elsewhere: a new candidate
        ],
        t=1.0,
    )
    assert report.suppressed == 3
    assert [(p.label, p.xy) for p in pool.active()] == [("umbrella", (5.5, 5.5)), ("rain boots", (8.0, 5.2))]
    assert [p.id for p in pool.active()] == [1, 2]  # ids are never reused


def test_retire_unknown_or_twice_raises() -> None:
    pool = _pool()
    pool.add([Detection(0.0, 0.0, 0.9, "x")], t=0.0)
    pool.retire(0, RetireReason.VERIFIED)
    with pytest.raises(InstanceError):
        pool.retire(0, RetireReason.VERIFIED)
    with pytest.raises(InstanceError):
        pool.get(42)


def test_params_are_validated() -> None:
    with pytest.raises(ValueError, match="tau_det"):
        InstanceParams(tau_det=1.5)
    with pytest.raises(ValueError, match="voxel_m"):
        InstanceParams(voxel_m=0.0)


@settings(max_examples=30, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(-20, 20), st.floats(-20, 20), st.floats(0.0, 1.0), st.sampled_from(["a", "b"])),
        max_size=40,
    )
)
def test_active_points_are_voxel_sparse_and_confidence_is_the_max(
    raw: list[tuple[float, float, float, str]],
) -> None:
    pool = _pool(tau=0.3, voxel=1.0)
    report = pool.add([Detection(x, y, c, lab) for x, y, c, lab in raw], t=0.0)
    kept = [(x, y, c, lab) for x, y, c, lab in raw if c > 0.3]
    assert report.below_threshold == len(raw) - len(kept)
    points = pool.active()
    assert len(points) == len(report.created)
    for p in points:
        assert p.confidence > 0.3
    # Every retained detection went somewhere; the best confidence of each label survives.
    assert sum(p.hits for p in points) == len(kept)
    for lab in ("a", "b"):
        best = max((c for *_, c, la in kept if la == lab), default=None)
        got = max((p.confidence for p in points if p.label == lab), default=None)
        assert best == got
