"""The frontier benchmark: quick run record format, and its scan integration's GridUpdate contract."""

from __future__ import annotations

import numpy as np

from benchmarks import frontiers as bench
from memory.occupancy import OccupancyGrid
from memory.types import Pose2D


def test_quick_run_reports_identical_masks_in_the_record_format() -> None:
    (record,) = bench.run(quick=True)
    data = record.to_json()
    assert set(data) == {"name", "workload", "ours_ms", "peer", "peer_ms", "ratio", "extra"}
    assert data["name"] == "frontiers"
    assert data["ours_ms"] > 0 and data["peer_ms"] > 0
    assert data["extra"]["identical"] is True
    assert data["extra"]["incremental_clusters_identical"] is True
    assert data["extra"]["frontier_cells"] > 0


def test_scan_integration_lists_exactly_the_changed_cells() -> None:
    rng = np.random.default_rng(1)
    truth = bench.random_rectangles_map((300, 300), rng)
    truth[140:160, 140:160] = False  # a clear spot for the robot
    grid = OccupancyGrid((300, 300), bench.RESOLUTION_M)
    pose = Pose2D(7.5, 7.5, 0.3)
    for step in range(3):
        before = grid.state.copy()
        update = bench.integrate_scan(grid, truth, Pose2D(pose.x + 0.5 * step, pose.y, pose.yaw))
        assert np.array_equal(update.changed, np.argwhere(grid.state != before))
        assert not update.is_empty or step > 0
