"""The mapping benchmark: quick-run record format, ours == per-beam reference, and its workload helpers."""

from __future__ import annotations

import json
import math

import numpy as np

from benchmarks import mapping as bench


def test_quick_run_reports_identical_maps_in_the_record_format() -> None:
    records = bench.run(quick=True)
    assert len(records) == 5
    for record in records:
        data = record.to_json()
        json.dumps(data)  # JSON-ready, goal_met None included
        assert set(data) == {"name", "workload", "ours_ms", "peer", "peer_ms", "ratio", "extra"}
        assert data["name"] == "mapping"
        assert data["ours_ms"] > 0 and data["peer_ms"] > 0
        assert data["ratio"] == data["peer_ms"] / data["ours_ms"]
        assert data["extra"]["identical"] is True
    integration, casters = records[:3], records[3:]
    for record in integration:
        extra = record.extra
        assert extra["changed_identical"] is True
        assert extra["cells_known"] > 1000
        assert 0.0 < extra["mean_reach_m"] <= bench.MAX_RANGE_M
    for record in casters:
        assert record.peer == "block caster alone" and record.extra["walk_ms"] > 0
    goal = [r.extra for r in records if "goal_ms" in r.extra]
    assert len(goal) == 1 and goal[0]["goal_ms"] == bench.GOAL_MS
    assert goal[0]["goal_met"] is None  # quick workloads do not judge the goal
    assert {r.extra["ranges"] for r in integration} == {
        "random-rectangles world, max 20 m",
        "uniform(0, 20 m)",
    }


def test_boxes_are_cast_exactly() -> None:
    boxes = np.array([[2.0, -1.0, 3.0, 1.0], [-1.0, 4.0, 1.0, 5.0]])
    angles = np.array([0.0, math.pi / 2, math.pi, math.atan2(1.0, 2.5)])
    ranges = bench.cast_against_boxes(boxes, (0.0, 0.0), angles, 10.0)
    assert ranges[0] == 2.0  # the near face of the first box
    assert ranges[1] == 4.0
    assert ranges[2] == math.inf  # nothing behind the sensor
    assert math.isclose(ranges[3], math.hypot(2.0, 0.8))  # enters the first box at x = 2, y = 0.8
    assert bench.cast_against_boxes(boxes, (0.0, 0.0), np.array([0.0]), 1.5)[0] == math.inf


def test_free_poses_are_clear_of_every_box() -> None:
    rng = np.random.default_rng(0)
    boxes = bench.random_boxes(20.0, rng)
    assert len(boxes) == 4 + int(20.0 * 20.0 / 40.0)
    for x, y in bench.free_poses(boxes, 20.0, 5, rng):
        dx = np.maximum(np.maximum(boxes[:, 0] - x, x - boxes[:, 2]), 0.0)
        dy = np.maximum(np.maximum(boxes[:, 1] - y, y - boxes[:, 3]), 0.0)
        assert np.hypot(dx, dy).min() > 0.3
