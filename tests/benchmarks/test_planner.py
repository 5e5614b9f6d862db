"""The planner benchmark: quick-run record format and its workload helpers."""

from __future__ import annotations

import json
import math

import numpy as np

from benchmarks import planner as bench


def test_quick_run_reports_records_in_the_design_format() -> None:
    records = bench.run(quick=True)
    assert [r.workload for r in records] == ["query random-rects 300x300", "lidar-frame update 300x300"]
    for record in records:
        data = record.to_json()
        json.dumps(data)
        assert set(data) == {"name", "workload", "ours_ms", "peer", "peer_ms", "ratio", "extra"}
        assert data["name"] == "planner"
        assert data["ours_ms"] > 0 and data["peer_ms"] > 0
        assert "goal_met" not in data["extra"]  # quick workloads do not judge the goals
    query, lidar = (r.extra for r in records)
    assert query["paths_compared"] == query["queries"] and query["found_mismatch"] == 0
    assert query["length_ratio_max"] <= 1.0  # any-angle paths beat pyastar2d's cell paths
    assert query["full_build_ms"] > 0 and query["nodes"] > 0
    assert lidar["identical"] is True
    assert lidar["changed_cells_median"] > 0 and 0.0 < lidar["known_fraction"] <= 1.0


def test_random_rectangles_and_pairs() -> None:
    rng = np.random.default_rng(0)
    occupied = bench.random_rectangles(200, rng)
    assert occupied.shape == (200, 200) and 0.05 < occupied.mean() < 0.6
    grid = bench.known_grid(occupied)
    assert set(np.unique(grid.state).tolist()) == {0, 1}
    pairs = bench.random_pairs(~occupied, 5, rng)
    assert len(pairs) == 5 and all(not occupied[s] and not occupied[g] for s, g in pairs)


def test_path_length_of_cell_paths() -> None:
    path = np.array([[0, 0], [1, 1], [1, 2], [1, 2]], dtype=np.int32)
    assert math.isclose(bench.path_length_cells(path), math.sqrt(2) + 1)
    assert bench.path_length_cells(path[:1]) == 0.0


def test_lidar_ranges_hit_the_first_obstacle() -> None:
    truth = np.zeros((100, 100), dtype=bool)
    truth[:, 60] = True  # a wall at x = 3.0 m
    angles = np.array([0.0, math.pi])
    ranges = bench._lidar_ranges(truth, np.array([2.0, 2.5]), angles)
    assert math.isclose(ranges[0], 1.0, abs_tol=bench.RESOLUTION_M / 2)
    assert math.isclose(ranges[1], 2.0, abs_tol=bench.RESOLUTION_M / 2)  # the map edge at x = 0
