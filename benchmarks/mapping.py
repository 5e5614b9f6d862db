"""Mapping benchmark: scan integration vs a per-beam numpy rasteriser, and the two casters.

Workload: a 1000 x 1000 grid at 0.05 m (a 50 m square) holding a walled random-rectangles world
(about one box per 40 m^2, 0.3-4 m sides). A 360-degree LiDAR (max range 20 m) at a few free
poses gives ranges by exact ray-box intersection; each frame is integrated by
:meth:`memory.occupancy.OccupancyGrid.integrate_rays` (ours) and by :func:`reference_integrate_rays`
(peer: one beam at a time in a Python loop, numpy per beam), both from the same grid, and the
resulting states, log-odds and reported changes are compared. A third record uses uniform random
ranges up to 20 m (the worst case for the block decisions: neighbouring beams end at unrelated
distances). Ours is timed on fresh copies of the map as it stood before each frame, so every timed
call sees its frame for the first time; ``ours_ms`` is the wall-clock median, ``ours_cpu_ms`` the
process-time median (the two differ when other work shares the cores).

Two more records time :func:`memory.occupancy.cast_rays` on the same frames with each rasteriser:
``auto`` (ours) against the block caster alone (peer), with the beam walk's time in ``walk_ms``,
for a 720-beam LiDAR on a 0.1 m grid (the robots' case) and 5000 beams on a 0.05 m grid (dense).

The peer is also the reference of the property tests: it rasterises each beam on its own by
densely sampling the segment, taking every cell within one cell of a sample as a candidate and
keeping the candidates that the exact slab predicate of :mod:`memory.occupancy` accepts.
"""

from __future__ import annotations

import math
import statistics
import time

import numpy as np
import numpy.typing as npt

from benchmarks.common import BenchRecord, percentile
from memory.occupancy import (
    Caster,
    GridUpdate,
    OccupancyGrid,
    beam_directions,
    beam_reach,
    cast_rays,
    sorted_unique,
)

RESOLUTION_M = 0.05
GRID_CELLS = 1000
MAX_RANGE_M = 20.0
GOAL_MS = 20.0  # issue 2: a 20,000-beam frame into a 1000 x 1000 grid, median, one thread


def reference_cast_rays(
    grid: OccupancyGrid,
    origin_xy: tuple[float, float],
    angles_map_frame: npt.ArrayLike,
    ranges: npt.ArrayLike,
    max_range: float,
) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]:
    """Hit and miss cells of one scan, one beam at a time; flat indices ``row * W + col``, sorted.

    Same rules as :func:`memory.occupancy.cast_rays`. The beam directions are computed once for
    the whole scan (as the vectorised caster does) so that both see bit-identical floats.
    """
    angles = np.asarray(angles_map_frame, dtype=np.float64).reshape(-1)
    rng = np.asarray(ranges, dtype=np.float64).reshape(-1)
    ux_all, uy_all = beam_directions(angles)
    valid, reach_all, hit_all = beam_reach(rng, float(max_range))
    valid &= np.isfinite(angles)
    h, w = grid.shape
    res = grid.resolution
    gx, gy = grid.origin
    ox, oy = float(origin_xy[0]), float(origin_xy[1])
    step = res / 2.0  # every point of the segment is within res / 4 of a sample
    box = (gx - res, gy - res, gx + (w + 1) * res, gy + (h + 1) * res)
    neighbours = np.array([(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)], dtype=np.int64)
    hits: list[npt.NDArray[np.int64]] = []
    misses: list[npt.NDArray[np.int64]] = []
    for i in np.flatnonzero(valid):
        ux, uy, reach, has_hit = ux_all[i], uy_all[i], reach_all[i], bool(hit_all[i])
        # Only the part of the beam over the grid (grown by a cell) can touch a grid cell.
        t0, t1 = _segment_in_box(ox, oy, ux, uy, reach, box)
        if t0 > t1:
            continue
        ts = np.append(t0 + np.arange(int((t1 - t0) / step) + 1) * step, t1)
        rows = np.floor((oy + ts * uy - gy) / res).astype(np.int64)
        cols = np.floor((ox + ts * ux - gx) / res).astype(np.int64)
        cand = (np.stack([rows, cols], axis=1)[:, None, :] + neighbours[None, :, :]).reshape(-1, 2)
        cand = cand[(cand[:, 0] >= 0) & (cand[:, 0] < h) & (cand[:, 1] >= 0) & (cand[:, 1] < w)]
        flat = sorted_unique(cand[:, 0] * w + cand[:, 1])
        r, c = np.divmod(flat, w)
        inv_x, inv_y = 1.0 / ux, 1.0 / uy
        tx_a = ((gx + c.astype(np.float64) * res) - ox) * inv_x
        tx_b = ((gx + (c + 1).astype(np.float64) * res) - ox) * inv_x
        ty_a = ((gy + r.astype(np.float64) * res) - oy) * inv_y
        ty_b = ((gy + (r + 1).astype(np.float64) * res) - oy) * inv_y
        t_in = np.maximum(np.minimum(tx_a, tx_b), np.minimum(ty_a, ty_b))
        t_out = np.minimum(np.maximum(tx_a, tx_b), np.maximum(ty_a, ty_b))
        traversed = (t_in < t_out) & (t_out > 0.0) & (t_in < reach)
        if has_hit:
            hits.append(flat[traversed & (t_out >= reach)])
            misses.append(flat[traversed & (t_out < reach)])
        else:
            misses.append(flat[traversed])
    empty = np.zeros(0, dtype=np.int64)
    hit_flat = sorted_unique(np.concatenate([empty, *hits]))
    miss_flat = sorted_unique(np.concatenate([empty, *misses]))
    return hit_flat, miss_flat[~np.isin(miss_flat, hit_flat)]


def _segment_in_box(
    ox: float, oy: float, ux: float, uy: float, reach: float, box: tuple[float, float, float, float]
) -> tuple[float, float]:
    """Parameter range ``[t0, t1]`` (metres) of the segment ``o + t u``, ``0 <= t <= reach``, in ``box``."""
    t0, t1 = 0.0, reach
    for o, u, lo, hi in ((ox, ux, box[0], box[2]), (oy, uy, box[1], box[3])):
        a, b = (lo - o) / u, (hi - o) / u
        t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
    return t0, t1


def reference_integrate_rays(
    grid: OccupancyGrid,
    origin_xy: tuple[float, float],
    angles_map_frame: npt.ArrayLike,
    ranges: npt.ArrayLike,
    max_range: float,
) -> GridUpdate:
    """:meth:`OccupancyGrid.integrate_rays` through :func:`reference_cast_rays`."""
    hit_flat, miss_flat = reference_cast_rays(grid, origin_xy, angles_map_frame, ranges, max_range)
    w = grid.shape[1]
    return grid.apply_evidence(
        np.stack(np.divmod(hit_flat, w), axis=1), np.stack(np.divmod(miss_flat, w), axis=1)
    )


# ---------------------------------------------------------------------- workload


def random_boxes(side_m: float, rng: np.random.Generator) -> npt.NDArray[np.float64]:
    """``(K, 4)`` boxes ``(xmin, ymin, xmax, ymax)`` in metres: four outer walls and random clutter."""
    t = 0.1
    walls = [
        (0.0, 0.0, side_m, t),
        (0.0, side_m - t, side_m, side_m),
        (0.0, 0.0, t, side_m),
        (side_m - t, 0.0, side_m, side_m),
    ]
    n = int(side_m * side_m / 40.0)
    size = rng.uniform(0.3, 4.0, size=(n, 2))
    lo = rng.uniform(0.0, side_m - size)
    return np.vstack([np.array(walls), np.hstack([lo, lo + size])])


def free_poses(
    boxes: npt.NDArray[np.float64], side_m: float, n: int, rng: np.random.Generator
) -> list[tuple[float, float]]:
    """``n`` sensor positions at least 0.3 m clear of every box."""
    poses: list[tuple[float, float]] = []
    while len(poses) < n:
        x, y = rng.uniform(2.0, side_m - 2.0, size=2)
        dx = np.maximum(np.maximum(boxes[:, 0] - x, x - boxes[:, 2]), 0.0)
        dy = np.maximum(np.maximum(boxes[:, 1] - y, y - boxes[:, 3]), 0.0)
        if np.hypot(dx, dy).min() > 0.3:
            poses.append((float(x), float(y)))
    return poses


def cast_against_boxes(
    boxes: npt.NDArray[np.float64],
    origin: tuple[float, float],
    angles: npt.NDArray[np.float64],
    max_range: float,
) -> npt.NDArray[np.float64]:
    """Ranges from ``origin`` along ``angles`` to the nearest box (slab test); ``inf`` past ``max_range``."""
    ux, uy = np.cos(angles)[:, None], np.sin(angles)[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        tx1, tx2 = (boxes[None, :, 0] - origin[0]) / ux, (boxes[None, :, 2] - origin[0]) / ux
        ty1, ty2 = (boxes[None, :, 1] - origin[1]) / uy, (boxes[None, :, 3] - origin[1]) / uy
        t_near = np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2))
        t_far = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
    hit = (t_near <= t_far) & (t_far > 0.0)
    dist = np.where(hit, np.maximum(t_near, 0.0), np.inf).min(axis=1)
    return np.where(dist < max_range, dist, np.inf)


def _frames(
    n_beams: int, n_frames: int, uniform: bool, seed: int
) -> list[tuple[tuple[float, float], npt.NDArray[np.float64], npt.NDArray[np.float64]]]:
    rng = np.random.default_rng(seed)
    side = GRID_CELLS * RESOLUTION_M
    boxes = random_boxes(side, rng)
    frames = []
    for origin in free_poses(boxes, side, n_frames, rng):
        angles = rng.uniform(-math.pi, math.pi) + np.linspace(-math.pi, math.pi, n_beams, endpoint=False)
        if uniform:
            ranges = rng.uniform(0.0, MAX_RANGE_M, size=n_beams)
        else:
            ranges = cast_against_boxes(boxes, origin, angles, MAX_RANGE_M)
        frames.append((origin, angles, ranges))
    return frames


def _record(n_beams: int, uniform: bool, quick: bool, seed: int, goal: bool = False) -> BenchRecord:
    cells = 200 if quick else GRID_CELLS
    n_frames = 2 if quick else 4
    frames = _frames(n_beams, n_frames, uniform, seed)
    if quick:  # a 10 m square: keep only the frames' beams, on a smaller grid centred on the first pose
        ox, oy = frames[0][0]
        origin = (ox - cells * RESOLUTION_M / 2.0, oy - cells * RESOLUTION_M / 2.0)
    else:
        origin = (0.0, 0.0)
    base = OccupancyGrid((cells, cells), RESOLUTION_M, origin)
    ours, peer = base.copy(), base.copy()
    samples: list[float] = []
    cpu_samples: list[float] = []  # CPU time: what the wall clock shows on an unshared core
    ours_updates = []
    for o, a, r in frames:
        # Ours is timed on copies of the map as it stands before this frame, so that every timed
        # call sees the frame for the first time (cells flip state), as the robot does.
        before = ours.copy()
        for i in range((2 if quick else 6) + 1):
            trial = before.copy()
            t0, c0 = time.perf_counter(), time.process_time()
            trial.integrate_rays(o, a, r, MAX_RANGE_M)
            if i:  # the first call warms the caches
                samples.append((time.perf_counter() - t0) * 1000.0)
                cpu_samples.append((time.process_time() - c0) * 1000.0)
        ours_updates.append(ours.integrate_rays(o, a, r, MAX_RANGE_M))
    changed_equal = True
    peer_samples: list[float] = []
    for (o, a, r), up_ours in zip(frames, ours_updates, strict=True):
        t0 = time.perf_counter()  # the peer is slow: one timed call per frame
        up_peer = reference_integrate_rays(peer, o, a, r, MAX_RANGE_M)
        peer_samples.append((time.perf_counter() - t0) * 1000.0)
        changed_equal &= bool(
            np.array_equal(up_ours.changed, up_peer.changed)
            and up_ours.rows == up_peer.rows
            and up_ours.cols == up_peer.cols
        )
    identical = bool(np.array_equal(ours.state, peer.state) and np.array_equal(ours.log_odds, peer.log_odds))
    ours_ms = statistics.median(samples)
    peer_ms = statistics.median(peer_samples)
    finite = np.concatenate([np.minimum(f[2], MAX_RANGE_M) for f in frames])
    extra: dict[str, object] = {
        "beams": n_beams,
        "grid": f"{cells}x{cells}@{RESOLUTION_M}m",
        "ranges": "uniform(0, 20 m)" if uniform else "random-rectangles world, max 20 m",
        "mean_reach_m": round(float(finite.mean()), 2),
        "frames": len(frames),
        "ours_p90_ms": round(percentile(samples, 90.0), 3),
        "ours_cpu_ms": round(statistics.median(cpu_samples), 3),
        "identical": identical,
        "changed_identical": changed_equal,
        "cells_known": int(np.count_nonzero(ours.known_mask())),
    }
    if goal:  # the goal is set for the full 20,000-beam frame; quick runs do not judge it
        extra["goal_ms"] = GOAL_MS
        extra["goal_met"] = None if quick else bool(ours_ms <= GOAL_MS)
    return BenchRecord(
        name="mapping",
        workload=f"{n_beams} beams -> {cells}^2 grid, {'uniform' if uniform else 'rect world'}",
        ours_ms=ours_ms,
        peer="per-beam numpy loop",
        peer_ms=peer_ms,
        extra=extra,
    )


def _caster_record(n_beams: int, resolution_m: float, quick: bool, seed: int) -> BenchRecord:
    """The two rasterisers on the same frames: ``auto`` (ours) against the block caster alone (peer)."""
    frames = _frames(n_beams, 2 if quick else 6, False, seed)
    cells = round(GRID_CELLS * RESOLUTION_M / resolution_m)
    grid = OccupancyGrid((cells, cells), resolution_m, (0.0, 0.0))
    casters: tuple[Caster, ...] = ("auto", "walk", "blocks")
    timings: dict[str, list[float]] = {caster: [] for caster in casters}
    identical = True
    for o, a, r in frames:
        results = {}
        for caster in casters:
            cast_rays(grid, o, a, r, MAX_RANGE_M, caster)  # warm-up (and the walk's compilation)
            t0 = time.perf_counter()
            results[caster] = cast_rays(grid, o, a, r, MAX_RANGE_M, caster)
            timings[caster].append((time.perf_counter() - t0) * 1000.0)
        base = results["blocks"]
        identical &= all(np.array_equal(base[k], res[k]) for res in results.values() for k in (0, 1))
    return BenchRecord(
        name="mapping",
        workload=f"{n_beams} beams -> {cells}^2 grid @ {resolution_m} m, caster choice",
        ours_ms=statistics.median(timings["auto"]),
        peer="block caster alone",
        peer_ms=statistics.median(timings["blocks"]),
        extra={
            "walk_ms": round(statistics.median(timings["walk"]), 3),
            "frames": len(frames),
            "identical": identical,
        },
    )


def run(quick: bool = False) -> list[BenchRecord]:
    """The benchmark records: 1440 and 20,000 beams in the rectangles world, 20,000 uniform ranges,
    and the caster choice for the robots' 720-beam LiDAR on 0.1 m and 0.05 m grids."""
    n_small, n_big = (720, 1000) if quick else (1440, 20000)
    return [
        _record(n_small, uniform=False, quick=quick, seed=1),
        _record(n_big, uniform=False, quick=quick, seed=2, goal=True),
        _record(n_big, uniform=True, quick=quick, seed=3),
        _caster_record(720, 0.1, quick, seed=4),
        _caster_record(720 if quick else 5000, 0.05, quick, seed=5),
    ]
