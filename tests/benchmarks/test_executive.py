"""The executive benchmark: quick-run records, the bare tree copy, the rooms map and the scripted walk."""

from __future__ import annotations

import itertools

import numpy as np
import py_trees
from py_trees.common import Status

from benchmarks import executive as bench
from memory.occupancy import OccupancyGrid
from trees.fakes import ScriptedBehaviour


def test_quick_run_gives_the_three_records_in_the_record_format() -> None:
    records = [record.to_json() for record in bench.run(quick=True)]
    assert len(records) == 3
    for data in records:
        assert set(data) == {"name", "workload", "ours_ms", "peer", "peer_ms", "ratio", "extra"}
        assert data["name"] == "executive"
        assert data["ours_ms"] > 0 and data["peer_ms"] > 0
        assert data["ratio"] == data["peer_ms"] / data["ours_ms"]
    machinery, skills, loop = records
    assert "machinery" in machinery["workload"] and "skills" in skills["workload"]
    for tick in (machinery, skills):
        assert tick["extra"]["steady_state"] is True
        assert tick["extra"]["nodes"] == 16 and tick["extra"]["leaves"] == 9
        assert tick["extra"]["overhead_ratio"] == round(tick["ours_ms"] / tick["peer_ms"], 3)
    assert machinery["extra"]["goal_met"] == (machinery["extra"]["overhead_ratio"] <= 1.5)
    # The leaves' skills cost something on top of the bare machinery.
    assert skills["ours_ms"] > machinery["ours_ms"]
    extra = loop["extra"]
    assert extra["identical"] is True
    assert extra["grid_cells"] == 1000 * 1000
    assert extra["iterations_timed"] == 10
    assert extra["ours_p95_ms"] >= loop["ours_ms"] * 0.999
    assert extra["goal_met"] == (extra["ours_p95_ms"] <= 33.0)
    assert extra["frontier_targets_at_end"] > 0
    assert extra["tree_events"].get("goal_selected", 0) >= 1
    assert set(extra["phases_median_ms"]) == {
        "integrate_scan",
        "frontier_update",
        "tick_without_frontier_update",
        "nesy_scoring",
    }


def test_bare_copy_keeps_the_shape_and_returns_the_leaf_statuses() -> None:
    leaf_a = ScriptedBehaviour("a", [Status.SUCCESS])
    leaf_b = ScriptedBehaviour("b", [Status.RUNNING])
    inner = py_trees.composites.Sequence("inner", memory=True, children=[leaf_a, leaf_b])
    root = py_trees.composites.Selector(
        "root", memory=False, children=[py_trees.decorators.Inverter("inv", inner)]
    )
    root.tick_once()
    copy = bench.bare_copy(root)
    bare_nodes = list(copy.iterate())
    assert [type(n) for n in bare_nodes] == [
        bench.ConstantLeaf,
        bench.ConstantLeaf,
        py_trees.composites.Sequence,
        py_trees.decorators.Inverter,
        py_trees.composites.Selector,
    ]
    assert [n.name for n in bare_nodes] == ["a", "b", "inner", "inv", "root"]
    inner_copy = bare_nodes[2]
    assert isinstance(inner_copy, py_trees.composites.Sequence) and inner_copy.memory is True
    copy.tick_once()
    assert bench.statuses(copy) == bench.statuses(root)
    assert copy.status == Status.RUNNING


def test_frozen_leaves_return_their_status_without_running_update() -> None:
    leaf = ScriptedBehaviour("a", [Status.SUCCESS, Status.FAILURE])
    root = py_trees.composites.Sequence("root", memory=False, children=[leaf])
    root.tick_once()
    assert bench.freeze_leaves(root) == 1
    for _ in range(3):
        root.tick_once()
    assert leaf.updates == 1  # the scripted FAILURE never came: update() was replaced
    assert root.status == Status.SUCCESS


def test_rooms_map_is_walled_and_the_walk_stays_in_free_space() -> None:
    rng = np.random.default_rng(0)
    solid = bench.random_rooms_map(400, rng)
    assert solid[:3].all() and solid[-3:].all() and solid[:, :3].all() and solid[:, -3:].all()
    assert 0.03 < solid.mean() < 0.3
    poses = bench.scripted_walk(solid, 200, rng)
    assert len(poses) == 200
    for a, b in itertools.pairwise(poses):
        step = np.hypot(b.x - a.x, b.y - a.y)
        assert step <= bench.STEP_M + 1e-9
    cells = np.array([[int(p.y / bench.RESOLUTION_M), int(p.x / bench.RESOLUTION_M)] for p in poses])
    assert not solid[cells[:, 0], cells[:, 1]].any()


def test_clear_prefix_planner_stops_short_of_a_mapped_wall() -> None:
    grid = OccupancyGrid((100, 100), 0.05)
    grid.state[:] = 0
    grid.state[:, 60] = 1  # a wall at x = 3.0-3.05 m
    planner = bench.ClearPrefixPlanner(grid, clearance_m=0.2)
    result = planner.plan((1.0, 2.5), (4.0, 2.5))
    assert result.ok
    end_x = float(result.path[-1, 0])
    # Points every 0.05 m from x = 1.0; the first within 0.2 m of the wall's cell centres
    # (x = 3.025) is x = 2.85 (2.80 is 0.225 m away); the path ends 0.3 m before it.
    assert abs(end_x - 2.55) < 1e-9
    clear = planner.plan((1.0, 2.5), (2.0, 2.5))
    assert float(clear.path[-1, 0]) == 2.0
