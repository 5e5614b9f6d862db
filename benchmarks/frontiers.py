"""Frontier benchmark: incremental wedge + changed-cell update vs a full-map numpy rescan.

Workload: a random-rectangles world at 0.05 m per cell (1000^2 = 50 m square, 5000^2 = 250 m
square), explored along a random walk by a simulated 360-degree LiDAR (10 m, 1800 beams), then a
timed stretch of the same walk: before each timed frame one more scan is integrated (untimed),
then :meth:`skills.frontiers.FrontierMap.update` (ours) and :func:`full_frontier_mask` (peer) run
on the same state, and the two masks are compared. The same frames time the incremental
:meth:`~skills.frontiers.FrontierMap.clusters` (only the components next to flipped cells are
clustered again) against a cold :func:`cluster_frontier_cells` of every cell, and compare them.

The scan integration here is a plain ray march that overwrites observed cells (free along the
beam, occupied at the hit) and reports exactly the cells whose state changed, which is the
contract of :class:`memory.occupancy.GridUpdate`.
"""

from __future__ import annotations

import math
import statistics
import time

import numpy as np
import numpy.typing as npt

from benchmarks.common import BenchRecord, median_ms, percentile
from memory.occupancy import FREE, OCCUPIED, GridUpdate, OccupancyGrid
from memory.types import Pose2D
from skills.frontiers import (
    FrontierCluster,
    FrontierMap,
    FrontierParams,
    cluster_frontier_cells,
    full_frontier_mask,
)

RESOLUTION_M = 0.05
LIDAR_RANGE_M = 10.0
LIDAR_BEAMS = 1800
STEP_M = 0.5


def random_rectangles_map(shape: tuple[int, int], rng: np.random.Generator) -> npt.NDArray[np.bool_]:
    """True-world occupancy: a walled square with random axis-aligned boxes (about 1 per 40 m^2)."""
    h, w = shape
    occupied = np.zeros(shape, dtype=bool)
    occupied[:2, :] = occupied[-2:, :] = occupied[:, :2] = occupied[:, -2:] = True
    area_m2 = h * w * RESOLUTION_M**2
    for _ in range(int(area_m2 / 40.0)):
        bh, bw = (rng.uniform(0.3, 4.0, size=2) / RESOLUTION_M).astype(int) + 1
        r, c = rng.integers(0, h - bh), rng.integers(0, w - bw)
        occupied[r : r + bh, c : c + bw] = True
    return occupied


def integrate_scan(grid: OccupancyGrid, truth: npt.NDArray[np.bool_], pose: Pose2D) -> GridUpdate:
    """Ray-march one LiDAR scan at ``pose`` into ``grid`` and return the consistent update."""
    h, w = grid.shape
    res = grid.resolution
    angles = pose.yaw + np.linspace(-math.pi, math.pi, LIDAR_BEAMS, endpoint=False)
    steps = np.arange(0.0, LIDAR_RANGE_M, res / 2.0)
    xs = pose.x + np.cos(angles)[:, None] * steps[None, :]
    ys = pose.y + np.sin(angles)[:, None] * steps[None, :]
    rows = np.clip(np.floor((ys - grid.origin[1]) / res).astype(np.int64), 0, h - 1)
    cols = np.clip(np.floor((xs - grid.origin[0]) / res).astype(np.int64), 0, w - 1)
    blocked = truth[rows, cols]
    first_hit = np.where(blocked.any(axis=1), blocked.argmax(axis=1), len(steps))
    before_hit = np.arange(len(steps))[None, :] < first_hit[:, None]
    hit_beams = np.flatnonzero(first_hit < len(steps))
    free_lin = np.unique(rows[before_hit] * w + cols[before_hit])
    hit_lin = np.unique(rows[hit_beams, first_hit[hit_beams]] * w + cols[hit_beams, first_hit[hit_beams]])
    flat = grid.state.reshape(-1)
    old_free, old_hit = flat[free_lin].copy(), flat[hit_lin].copy()
    flat[free_lin] = FREE
    flat[hit_lin] = OCCUPIED  # a hit wins over a grazing free pass through the same cell
    touched = np.concatenate([free_lin, hit_lin])
    was = np.concatenate([old_free, old_hit])
    changed_lin = np.unique(touched[flat[touched] != was])
    changed = np.stack(np.divmod(changed_lin, w), axis=1).astype(np.int64)
    r_all, c_all = np.divmod(touched, w)
    return GridUpdate(
        rows=slice(int(r_all.min()), int(r_all.max()) + 1),
        cols=slice(int(c_all.min()), int(c_all.max()) + 1),
        changed=changed,
    )


def random_walk(
    truth: npt.NDArray[np.bool_], start: Pose2D, n: int, rng: np.random.Generator
) -> list[Pose2D]:
    """``n`` poses ``STEP_M`` apart, turning away from obstacles (1 m clearance ahead)."""
    h, w = truth.shape
    poses: list[Pose2D] = []
    pose = start
    while len(poses) < n:
        yaw = pose.yaw + rng.normal(0.0, 0.1)
        for _ in range(16):
            ahead = [(pose.x + d * math.cos(yaw), pose.y + d * math.sin(yaw)) for d in (STEP_M, 1.0)]
            cells = [(int(y / RESOLUTION_M), int(x / RESOLUTION_M)) for x, y in ahead]
            if all(0 <= r < h and 0 <= c < w and not truth[r, c] for r, c in cells):
                break
            yaw += rng.choice((-1.0, 1.0)) * rng.uniform(0.3, 1.2)
        else:
            yaw += math.pi  # boxed in: turn round on the spot
            poses.append(Pose2D(pose.x, pose.y, yaw))
            pose = poses[-1]
            continue
        pose = Pose2D(pose.x + STEP_M * math.cos(yaw), pose.y + STEP_M * math.sin(yaw), yaw)
        poses.append(pose)
    return poses


def _free_start(truth: npt.NDArray[np.bool_], rng: np.random.Generator) -> Pose2D:
    h = truth.shape[0]
    while True:
        r, c = rng.integers(h // 4, 3 * h // 4, size=2)
        if not truth[r - 20 : r + 20, c - 20 : c + 20].any():
            return Pose2D((c + 0.5) * RESOLUTION_M, (r + 0.5) * RESOLUTION_M, rng.uniform(-math.pi, math.pi))


def bench_size(side: int, explore_frames: int, timed_frames: int, seed: int = 0) -> BenchRecord:
    """One record: ``side``^2 grid, ``explore_frames`` untimed scans, then ``timed_frames`` timed."""
    rng = np.random.default_rng(seed)
    truth = random_rectangles_map((side, side), rng)
    grid = OccupancyGrid((side, side), RESOLUTION_M)
    params = FrontierParams()
    frontiers = FrontierMap(grid.shape, params)
    poses = random_walk(truth, _free_start(truth, rng), explore_frames + timed_frames, rng)
    for pose in poses[:explore_frames]:
        frontiers.update(grid, integrate_scan(grid, truth, pose), pose)
    frontiers.clusters(grid)  # the component index the timed frames update
    ours, peer, changed_counts, identical = [], [], [], True
    cluster_ours, cluster_cold, same_clusters = [], [], True
    for pose in poses[explore_frames:]:
        update = integrate_scan(grid, truth, pose)
        changed_counts.append(len(update.changed))
        t0 = time.perf_counter()
        frontiers.update(grid, update, pose)
        t1 = time.perf_counter()
        reference = full_frontier_mask(grid.state)
        t2 = time.perf_counter()
        ours.append((t1 - t0) * 1000.0)
        peer.append((t2 - t1) * 1000.0)
        identical = identical and bool(np.array_equal(frontiers.mask, reference))
        t3 = time.perf_counter()
        incremental = frontiers.clusters(grid)
        t4 = time.perf_counter()
        cold = _recluster(frontiers, grid)
        t5 = time.perf_counter()
        cluster_ours.append((t4 - t3) * 1000.0)
        cluster_cold.append((t5 - t4) * 1000.0)
        same_clusters = same_clusters and _same(incremental, cold)
    cluster_ms, _ = median_ms(lambda: _recluster(frontiers, grid), repeats=3, warmup=0)
    ours_ms, peer_ms = statistics.median(ours), statistics.median(peer)
    ratio = peer_ms / ours_ms if ours_ms > 0 else float("inf")
    extra: dict[str, object] = {
        "grid_cells": side * side,
        "resolution_m": RESOLUTION_M,
        "frames_timed": timed_frames,
        "changed_cells_median": int(statistics.median(changed_counts)),
        "ours_p90_ms": round(percentile(ours, 90), 3),
        "peer_p90_ms": round(percentile(peer, 90), 3),
        "identical": identical,
        "frontier_cells": frontiers.count,
        "clusters": len(frontiers.clusters(grid)),
        "cluster_ms": round(cluster_ms, 3),
        "incremental_cluster_ms": round(statistics.median(cluster_ours), 3),
        "cold_cluster_ms": round(statistics.median(cluster_cold), 3),
        "incremental_cluster_speedup": round(
            statistics.median(cluster_cold) / max(statistics.median(cluster_ours), 1e-9), 2
        ),
        "incremental_clusters_identical": same_clusters,
    }
    if side >= 5000:
        extra["goal"] = "<= 3 ms median per update and >= 20x faster than the full scan at 5000^2"
        extra["goal_met"] = bool(ours_ms <= 3.0 and ratio >= 20.0 and identical)
    return BenchRecord(
        name="frontiers",
        workload=f"{side}x{side} @ {RESOLUTION_M} m, 1 LiDAR frame/update",
        ours_ms=ours_ms,
        peer="numpy full-map scan",
        peer_ms=peer_ms,
        extra=extra,
    )


def _recluster(frontiers: FrontierMap, grid: OccupancyGrid) -> list[FrontierCluster]:
    # A cold clustering (listing cells + BFS + points), not the per-version cache hit.
    return cluster_frontier_cells(frontiers.frontier_cells(), grid, frontiers.params)


def _same(a: list[FrontierCluster], b: list[FrontierCluster]) -> bool:
    """Whether two cluster lists hold the same clusters (ids, cells, points)."""
    return len(a) == len(b) and all(
        x.id == y.id and np.array_equal(x.cells, y.cells) and np.array_equal(x.points_rc, y.points_rc)
        for x, y in zip(a, b, strict=True)
    )


def run(quick: bool = False) -> list[BenchRecord]:
    """The benchmark records; ``quick`` runs a small 1000^2 case only (a few seconds)."""
    if quick:
        return [bench_size(1000, explore_frames=4, timed_frames=4)]
    return [
        bench_size(1000, explore_frames=40, timed_frames=30),
        bench_size(5000, explore_frames=80, timed_frames=30),
    ]
