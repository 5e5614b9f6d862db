"""Scoring benchmarks: S_VL over many candidates (eqs. 3–4) and the unknown ratio (eq. 6).

(a) ``vl_score`` for 1000 candidates x 10 detection regions against a plain per-candidate Python
    loop computing the same equations (goal: <= 1 ms median).
(b) ``unknown_ratio`` at a 5 m radius for 200 frontier points of a partially explored 40 m x 30 m
    map at 0.1 m against a scipy window-labelling reference (per goal: cut the window, label the
    passable cells of the disc, count the goal's component); goal: at least as fast, same results.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt
from scipy import ndimage

from benchmarks.common import BenchRecord, median_ms
from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from memory.types import Pose2D
from skills.scoring import disc_offsets, unknown_ratio, vl_score

VL_GOAL_MS = 1.0


def vl_score_loop(
    goals_xy: npt.NDArray[np.float64], pose: Pose2D, regions: npt.NDArray[np.float64], hfov: float
) -> npt.NDArray[np.float64]:
    """Peer for (a): eqs. 2–4 one candidate and one region at a time, in plain Python."""
    out = np.zeros(len(goals_xy))
    half = hfov / 2.0
    for i, (gx, gy) in enumerate(goals_xy.tolist()):
        d = math.atan2(gy - pose.y, gx - pose.x) - pose.yaw
        d = math.pi - (math.pi - d) % (2.0 * math.pi)
        if abs(d) >= half:
            continue
        conf = math.cos(d / half * math.pi / 2.0) ** 2
        total = 0.0
        for mu, sigma, alpha in regions.tolist():
            total += alpha * math.exp(-0.5 * ((d - mu) / sigma) ** 2) * conf
        out[i] = min(max(total, 0.0), 1.0)
    return out


def unknown_ratio_labelling(
    state: npt.NDArray[np.int8], goal_cells: npt.NDArray[np.int64], radius_cells: float
) -> npt.NDArray[np.float64]:
    """Peer for (b): per goal, label the disc's passable cells in its window and count its component."""
    disc = disc_offsets(radius_cells)
    reach = disc.shape[0] // 2
    padded = np.pad(state, reach, mode="constant", constant_values=OCCUPIED)
    out = np.zeros(len(goal_cells))
    for i, (r, c) in enumerate(goal_cells.tolist()):
        window = padded[r : r + 2 * reach + 1, c : c + 2 * reach + 1]
        labels, _ = ndimage.label((window != OCCUPIED) & disc)
        goal = labels[reach, reach]
        if goal == 0:
            continue
        component = labels == goal
        out[i] = np.count_nonzero(component & (window == UNKNOWN)) / np.count_nonzero(component)
    return out


def apartment_truth(rows: int = 300, cols: int = 400) -> npt.NDArray[np.bool_]:
    """A 40 m x 30 m floor at 0.1 m: outer walls, a grid of rooms with 1 m doors, some furniture."""
    occ = np.zeros((rows, cols), dtype=bool)
    occ[[0, -1], :] = True
    occ[:, [0, -1]] = True
    rng = np.random.default_rng(7)
    for c in range(80, cols, 80):
        occ[:, c : c + 2] = True
        for r0 in range(0, rows, 60):
            door = r0 + int(rng.integers(10, 40))
            occ[door : door + 10, c : c + 2] = False
    for r in range(60, rows, 60):
        occ[r : r + 2, :] = True
        for c0 in range(0, cols, 80):
            door = c0 + int(rng.integers(10, 60))
            occ[r : r + 2, door : door + 10] = False
    for _ in range(25):
        r, c = int(rng.integers(5, rows - 20)), int(rng.integers(5, cols - 20))
        occ[r : r + int(rng.integers(4, 15)), c : c + int(rng.integers(4, 15))] = True
    return occ


def explore(
    truth: npt.NDArray[np.bool_], viewpoints: list[tuple[int, int]], max_range_cells: int = 80
) -> npt.NDArray[np.int8]:
    """Mark what 360-degree ray casts from ``viewpoints`` (cells) see: free up to the first hit."""
    state = np.full(truth.shape, UNKNOWN, dtype=np.int8)
    angles = np.linspace(-np.pi, np.pi, 1440, endpoint=False)
    steps = np.arange(0.0, max_range_cells, 0.5)
    for r0, c0 in viewpoints:
        rr = np.floor(r0 + 0.5 + np.sin(angles)[:, None] * steps[None, :]).astype(np.int64)
        cc = np.floor(c0 + 0.5 + np.cos(angles)[:, None] * steps[None, :]).astype(np.int64)
        inside = (rr >= 0) & (rr < truth.shape[0]) & (cc >= 0) & (cc < truth.shape[1])
        rr, cc = np.clip(rr, 0, truth.shape[0] - 1), np.clip(cc, 0, truth.shape[1] - 1)
        hit = truth[rr, cc] | ~inside
        first = np.where(hit.any(axis=1), hit.argmax(axis=1), len(steps))
        before = np.arange(len(steps))[None, :] < first[:, None]
        state[rr[before], cc[before]] = FREE
        rays = np.flatnonzero(first < len(steps))
        hit_r, hit_c = rr[rays, first[rays]], cc[rays, first[rays]]
        state[hit_r, hit_c] = np.where(truth[hit_r, hit_c], OCCUPIED, state[hit_r, hit_c])
    return state


def frontier_cells(state: npt.NDArray[np.int8], count: int, seed: int = 0) -> npt.NDArray[np.int64]:
    """``count`` random free cells with an unknown 4-neighbour (fewer if the map has fewer)."""
    unknown = state == UNKNOWN
    near_unknown = ndimage.binary_dilation(unknown, structure=ndimage.generate_binary_structure(2, 1))
    cells = np.argwhere((state == FREE) & near_unknown)
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(cells), size=min(count, len(cells)), replace=False)
    return cells[np.sort(pick)]


def partially_explored_map() -> npt.NDArray[np.int8]:
    """The benchmark map: the apartment after a tour through five of its twenty rooms."""
    return explore(apartment_truth(), [(30, 40), (30, 120), (90, 120), (150, 130), (150, 200), (100, 40)])


def _bench_vl(quick: bool) -> BenchRecord:
    rng = np.random.default_rng(0)
    n, k = (200, 10) if quick else (1000, 10)
    pose = Pose2D(1.0, 2.0, 0.3)
    goals = np.stack([rng.uniform(-20, 20, n), rng.uniform(-20, 20, n)], axis=1)
    hfov = math.radians(90.0)
    regions = np.stack([rng.uniform(-hfov / 2, hfov / 2, k), np.full(k, 0.1), rng.uniform(0, 0.5, k)], axis=1)
    ours = vl_score(goals, pose, regions, hfov)
    peer = vl_score_loop(goals, pose, regions, hfov)
    repeats = 20 if quick else 200
    ours_ms, _ = median_ms(lambda: vl_score(goals, pose, regions, hfov), repeats, warmup=3)
    peer_ms, _ = median_ms(lambda: vl_score_loop(goals, pose, regions, hfov), max(3, repeats // 10))
    return BenchRecord(
        name="scoring",
        workload=f"S_VL {n} candidates x {k} regions",
        ours_ms=ours_ms,
        peer="python per-candidate loop",
        peer_ms=peer_ms,
        extra={
            "candidates": n,
            "regions": k,
            "in_fov": int(np.count_nonzero(ours > 0)),
            "goal_ms": VL_GOAL_MS,
            "goal_met": ours_ms <= VL_GOAL_MS,
            "max_abs_diff": float(np.max(np.abs(ours - peer))),
            "identical": bool(np.allclose(ours, peer, rtol=0, atol=1e-12)),
        },
    )


def _bench_unknown(quick: bool) -> BenchRecord:
    state = partially_explored_map()
    resolution, radius_m = 0.1, 5.0
    count = 40 if quick else 200
    cells = frontier_cells(state, count)
    radius = radius_m / resolution
    ours = unknown_ratio(state, cells, radius)
    peer = unknown_ratio_labelling(state, cells, radius)
    repeats = 3 if quick else 15
    ours_ms, _ = median_ms(lambda: unknown_ratio(state, cells, radius), repeats)
    peer_ms, _ = median_ms(lambda: unknown_ratio_labelling(state, cells, radius), repeats)
    return BenchRecord(
        name="scoring",
        workload=f"unknown ratio r={radius_m:g} m, {len(cells)} goals, {state.shape[1]}x{state.shape[0]}",
        ours_ms=ours_ms,
        peer="scipy window labelling",
        peer_ms=peer_ms,
        extra={
            "goals": len(cells),
            "radius_m": radius_m,
            "resolution_m": resolution,
            "known_fraction": float(np.mean(state != UNKNOWN)),
            "mean_ratio": float(ours.mean()),
            "goal_met": ours_ms <= peer_ms,
            "identical": bool(np.array_equal(ours, peer)),
        },
    )


def run(quick: bool = False) -> list[BenchRecord]:
    """Both scoring benchmarks; ``quick`` shrinks the workloads to a few seconds in total."""
    return [_bench_vl(quick), _bench_unknown(quick)]
