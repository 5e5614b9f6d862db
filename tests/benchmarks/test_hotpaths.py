"""The hot-path kernels give bit-identical results to the numpy code they replaced (benchmark peers)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from benchmarks import hotpaths as bench
from memory.types import Pose2D
from sim.simulation import Simulation
from sim.world import _nearest_signed_distance
from skills.following import PathFollower, _arc_lengths, _clean_path, _point_at, _project
from skills.planning.costmap import CellBox
from trees.conditions.is_path_clear import blocked_points


def test_quick_run_records_are_identical_to_their_peers() -> None:
    records = bench.run(quick=True)
    assert [r.workload.split(":")[0] for r in records] == [
        "follower",
        "clearance",
        "path_clear",
        "lidar",
        "camera",
        "tangent",
        "crossing",
        "wedge",
        "doorways",
    ]
    for record in records:
        assert record.name == "hotpaths"
        assert record.ours_ms > 0 and record.peer_ms > 0
        assert record.extra["identical"] is True


def test_follower_projection_and_lookahead_match_numpy_bit_for_bit() -> None:
    rng = np.random.default_rng(1)
    for path in bench.random_paths(rng, 400, int(rng.integers(1, 8))) + bench.random_paths(rng, 200, 2):
        pts = _clean_path(path)
        cum = _arc_lengths(pts)
        xy = pts[0] + rng.normal(size=2)
        for s in (0.0, float(rng.uniform(0.0, cum[-1] + 1.0)), float(cum[-1]), float(cum[-1]) + 2.0):
            assert _project(pts, cum, xy, s) == bench.project_numpy(pts, cum, xy, s)
            assert _point_at(pts, cum, s).tolist() == bench.point_at_numpy(pts, cum, s).tolist()


def test_follower_commands_along_a_drive_match_the_numpy_follower() -> None:
    """Whole command sequences: the compiled follower against one whose helpers are the numpy peers."""
    import skills.following as following

    rng = np.random.default_rng(2)
    paths = bench.random_paths(rng, 60, 5)
    runs = []
    for project, point_at in (
        (following._project, following._point_at),
        (bench.project_numpy, bench.point_at_numpy),
    ):
        out = []
        saved = following._project, following._point_at
        following._project, following._point_at = project, point_at  # type: ignore[assignment]
        try:
            for path in paths:
                follower, pose = PathFollower(), Pose2D(float(path[0, 0] + 0.3), float(path[0, 1] + 0.3), 0.5)
                for _ in range(40):
                    cmd = follower.command(pose, path)
                    out.append(dataclasses.astuple(cmd))
                    yaw = pose.yaw + cmd.omega_rps * 0.05
                    pose = Pose2D(pose.x + 0.05 * math.cos(yaw), pose.y + 0.05 * math.sin(yaw), yaw)
        finally:
            following._project, following._point_at = saved
        runs.append(out)
    assert runs[0] == runs[1]
    assert any(c[2] for c in runs[0])  # some drives reach their goal


def test_clearance_kernel_matches_the_signed_distance_minimum() -> None:
    rng = np.random.default_rng(3)
    fp = bench.random_footprints(rng, 60, 20.0)
    for x, y in rng.uniform(-3.0, 23.0, (3000, 2)).tolist():
        for top in (math.inf, 0.5, 0.05, -1.0):
            ours = float(_nearest_signed_distance(fp.centre, fp.half, fp.cos, fp.sin, fp.z_min, x, y, top))
            assert ours == bench.clearance_numpy(fp, x, y, top)


def test_blocked_points_match_numpy_on_random_grids() -> None:
    rng = np.random.default_rng(4)
    for _ in range(100):
        shape = (int(rng.integers(5, 80)), int(rng.integers(5, 80)))
        grid = bench.random_grid(rng, shape, float(rng.uniform(0.0, 0.1)))
        pts = rng.uniform(-1.0, max(shape) * 0.1 + 1.0, (int(rng.integers(0, 200)), 2))
        clearance = float(rng.uniform(0.0, 0.5))
        ours = blocked_points(grid, pts, clearance)
        assert ours.tolist() == bench.blocked_points_numpy(grid, pts, clearance).tolist()
    assert blocked_points(grid, np.zeros((0, 2)), 0.2).shape == (0,)


def test_tangent_and_crossing_match_numpy_on_random_graphs() -> None:
    rng = np.random.default_rng(5)
    for trial in range(60):
        graph = bench.random_graph(rng, int(rng.integers(2, 300)), 60.0)
        if trial % 2:  # half-cell coordinates, as real nodes have: exact ties and parallel segments
            for name in ("pos", "_corner", "_prev", "_next", "_oprev", "_onext"):
                setattr(graph, name, np.round(getattr(graph, name) * 2.0) / 2.0)
        m = int(rng.integers(0, 2000))
        nodes = rng.integers(0, graph.capacity, m)
        points = np.round(rng.uniform(0.0, 60.0, (m, 2)) * 2.0) / 2.0
        points[: m // 4] = graph._corner[nodes[: m // 4]]  # zero-length directions
        exact = rng.random(m) < 0.3 if trial % 3 else bool(trial % 2)
        ours = graph.tangent_at(nodes, points, exact)
        assert ours.tolist() == bench.tangent_numpy(graph, nodes, points, exact).tolist()
        graph._cand_i = rng.integers(0, graph.capacity, m)
        graph._cand_j = rng.integers(0, graph.capacity, m)
        boxes = []
        for _ in range(int(rng.integers(0, 10))):
            r0, c0 = (int(v) for v in rng.integers(0, 60, 2))
            boxes.append(CellBox(r0, r0 + int(rng.integers(1, 15)), c0, c0 + int(rng.integers(1, 15))))
        got, want = graph._crossing(boxes), bench.crossing_numpy(graph, boxes)
        assert got[0].tolist() == want[0].tolist() and got[1].tolist() == want[1].tolist()


def test_lidar_scans_and_camera_frames_match_numpy_in_two_scenes() -> None:
    """Scans from poses anywhere (inside bodies and off the map too) and frames seen from them."""
    rng = np.random.default_rng(6)
    for scene in ("factory", "apartment_1"):
        with Simulation.create(scene, "spot") as sim:
            lidar = sim.robot.lidar
            poses = bench.random_poses(rng, sim, 120)
            # Axis-aligned headings on a 0.1 m lattice: beams parallel to sides, exact ties.
            poses += [
                Pose2D(round(q.x, 1), round(q.y, 1), round(q.yaw / (math.pi / 2)) * math.pi / 2)
                for q in poses[:60]
            ]
            for q in poses:
                assert lidar._scan_analytic(q).tolist() == bench.scan_analytic_numpy(lidar, q).tolist()
            for k, q in enumerate(poses[:100]):
                cam = sim.robot.cameras[k % len(sim.robot.cameras)]
                raw = bench.render_raw(cam, q)
                assert bench.frames_equal(
                    bench.finish_frame_compiled(cam, raw), bench.finish_frame_numpy(cam, raw)
                )
                frame = cam.render(q, 0.0)
                eye = cam.optical_centre(q)
                if cam.lens_clearance(eye) >= cam.spec.near_m:
                    assert bench.frames_equal(
                        (frame.rgb, frame.depth, frame.segmentation), bench.finish_frame_numpy(cam, raw)
                    )
