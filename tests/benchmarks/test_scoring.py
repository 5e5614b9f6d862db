"""Smoke test of the scoring benchmark, plus its peers and map against the library."""

from __future__ import annotations

import math

import numpy as np

from benchmarks.scoring import (
    frontier_cells,
    partially_explored_map,
    run,
    unknown_ratio_labelling,
    vl_score_loop,
)
from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from memory.types import Pose2D
from skills.scoring import unknown_ratio, vl_score


def test_quick_run_records() -> None:
    records = run(quick=True)
    assert [r.name for r in records] == ["scoring", "scoring"]
    for record in records:
        assert record.ours_ms > 0 and record.peer_ms > 0
        assert record.extra["identical"] is True
        assert isinstance(record.extra["goal_met"], bool)
        assert set(record.to_json()) >= {"name", "workload", "ours_ms", "peer", "peer_ms", "ratio", "extra"}


def test_peer_loop_matches_vectorised() -> None:
    rng = np.random.default_rng(3)
    goals = rng.uniform(-5, 5, (50, 2))
    regions = np.array([[0.1, 0.1, 0.5], [-0.3, 0.2, 0.4]])
    pose = Pose2D(0.3, -0.1, 0.7)
    assert np.allclose(
        vl_score(goals, pose, regions, math.pi / 2), vl_score_loop(goals, pose, regions, math.pi / 2)
    )


def test_map_is_partially_explored_and_peer_agrees() -> None:
    state = partially_explored_map()
    assert {UNKNOWN, FREE, OCCUPIED} <= set(np.unique(state).tolist())
    assert 0.1 < np.mean(state != UNKNOWN) < 0.9
    cells = frontier_cells(state, 30, seed=1)
    assert np.all(state[cells[:, 0], cells[:, 1]] == FREE)
    ours = unknown_ratio(state, cells, 50.0)
    assert np.array_equal(ours, unknown_ratio_labelling(state, cells, 50.0))
    assert 0.0 < ours.mean() < 1.0
