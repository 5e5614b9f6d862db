"""Planner benchmark: the FAR-style visibility-graph planner vs C++ grid A* (pyastar2d) and networkx A*.

Workloads, all at 0.05 m per cell with a 0.3 m robot radius, every planner on the same inflated
grid and the same start/goal cells, in this process, the planners' calls interleaved query by query
(so that load from other processes hits them alike). pyastar2d is called through its public
``astar_path`` (which copies the weight grid per call); ours includes validating the query.
pyastar2d prices a diagonal step like a straight one and lets diagonal steps squeeze between two
blocked cells (corner cutting, which our collision rule forbids), so its paths are usually longer
in Euclidean length but can occasionally slip through a pinch ours must go around.

* **Random-rectangle maps** at 1000^2, 2000^2 and 5000^2 cells (50, 100 and 250 m squares) with
  about one box per 50 m^2, sides 0.5-6 m. Reported: the median query time of ours and of
  pyastar2d (8-connected, ``allow_diagonal=True``) over random pairs of free cells, the ratio of
  our path length to pyastar2d's (Euclidean length of its cell path), the full-build time, and at
  1000^2 also networkx ``astar_path`` on the 8-connected grid graph (a graph of every free cell;
  at 2000^2 and beyond it does not fit a sensible time and memory budget, so it is skipped there).
* **LiDAR frames** at 2000^2: a robot random-walks through the same kind of world, unknown at
  first, integrating a 1440-beam, 10 m scan per 0.2 m step with
  :meth:`memory.occupancy.OccupancyGrid.integrate_rays`. Each frame's :class:`GridUpdate` goes to
  :meth:`VisibilityGraphPlanner.update` (ours, timed) and is compared with a full rebuild of the
  final map (peer). Afterwards the incrementally updated planner and a fresh one must plan the
  same path lengths (``identical``).
* **Built-in scenes** (``sim.scenes.load_scene`` + ``sim.geometry.rasterize_obstacles``): query
  time and path-length ratio against pyastar2d (skipped in quick mode).

Goals (issue 4) at 2000^2: query >= 5x faster than pyastar2d, one LiDAR-frame update <= 40 ms, a
full build <= 1 s; reported as ``goal_met`` in the records' ``extra``.
"""

from __future__ import annotations

import logging
import math
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from benchmarks.common import BenchRecord, median_ms, percentile
from memory.occupancy import FREE, OCCUPIED, OccupancyGrid
from skills.planning import PlannerParams, VisibilityGraphPlanner
from skills.planning.costmap import Costmap

logger = logging.getLogger(__name__)

RESOLUTION_M = 0.05
ROBOT_RADIUS_M = 0.3
BOX_DENSITY_PER_M2 = 1.0 / 50.0
LIDAR_RANGE_M = 10.0
LIDAR_BEAMS = 1440
STEP_M = 0.2
QUERY_SPEEDUP_GOAL = 5.0
UPDATE_GOAL_MS = 40.0
BUILD_GOAL_MS = 1000.0
GOAL_SIZE = 2000

BoolGrid = npt.NDArray[np.bool_]
Cell = tuple[int, int]


def random_rectangles(n: int, rng: np.random.Generator) -> BoolGrid:
    """``(n, n)`` true-world occupancy with random axis-aligned boxes (sides 0.5-6 m)."""
    occupied = np.zeros((n, n), dtype=bool)
    area_m2 = (n * RESOLUTION_M) ** 2
    for _ in range(round(area_m2 * BOX_DENSITY_PER_M2)):
        bh, bw = rng.integers(10, 120, size=2)
        r, c = rng.integers(0, n, size=2)
        occupied[r : r + bh, c : c + bw] = True
    return occupied


def known_grid(occupied: BoolGrid, origin: tuple[float, float] = (0.0, 0.0)) -> OccupancyGrid:
    """A fully known occupancy grid (FREE / OCCUPIED) of the mask."""
    grid = OccupancyGrid(occupied.shape, RESOLUTION_M, origin)
    grid.state[...] = np.where(occupied, OCCUPIED, FREE)
    return grid


def random_pairs(free: BoolGrid, k: int, rng: np.random.Generator) -> list[tuple[Cell, Cell]]:
    """``k`` random (start, goal) pairs of free cells."""
    cells = np.argwhere(free)
    picks = cells[rng.integers(0, len(cells), size=(k, 2))]
    return [((int(a[0]), int(a[1])), (int(b[0]), int(b[1]))) for a, b in picks]


def path_length_cells(path: npt.NDArray[np.int32]) -> float:
    """Euclidean length of a cell path, cells."""
    if len(path) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(path.astype(np.float64), axis=0), axis=1).sum())


def _time_each(
    fns: list[Callable[[Cell, Cell], float]], pairs: list[tuple[Cell, Cell]]
) -> list[tuple[list[float], list[float]]]:
    """Run every ``fn(start, goal)`` per pair, interleaved (so load changes hit all alike).

    One warm-up call each first. Returns per function its times (ms) and returned lengths.
    """
    for fn in fns:
        fn(*pairs[0])
    out: list[tuple[list[float], list[float]]] = [([], []) for _ in fns]
    for s, g in pairs:
        for fn, (times, lengths) in zip(fns, out, strict=True):
            t0 = time.perf_counter()
            lengths.append(fn(s, g))
            times.append((time.perf_counter() - t0) * 1000.0)
    return out


def _ours(planner: VisibilityGraphPlanner, grid: OccupancyGrid) -> Callable[[Cell, Cell], float]:
    def run(s: Cell, g: Cell) -> float:
        result = planner.plan(grid.cell_to_world(s), grid.cell_to_world(g))
        return result.length_m / RESOLUTION_M if result.ok else math.nan

    return run


def _pyastar(blocked: BoolGrid) -> Callable[[Cell, Cell], float]:
    import pyastar2d

    weights = np.where(blocked, np.inf, 1.0).astype(np.float32)

    def run(s: Cell, g: Cell) -> float:
        path = pyastar2d.astar_path(weights, s, g, allow_diagonal=True)
        return math.nan if path is None else path_length_cells(path)

    return run


def _networkx(blocked: BoolGrid) -> tuple[Callable[[Cell, Cell], float], float]:
    """networkx A* on the 8-connected grid graph (no corner cutting); the runner and build time (ms)."""
    import networkx as nx

    t0 = time.perf_counter()
    free = ~blocked
    h, w = free.shape
    rr, cc = np.nonzero(free)
    graph = nx.Graph()
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        r2, c2 = rr + dr, cc + dc
        ok = (r2 < h) & (c2 >= 0) & (c2 < w)
        r1, c1, r2, c2 = rr[ok], cc[ok], r2[ok], c2[ok]
        ok = free[r2, c2]
        if dr and dc:
            ok &= free[r2, c1] & free[r1, c2]
        cost = math.hypot(dr, dc)
        sources = zip(r1[ok].tolist(), c1[ok].tolist(), strict=True)
        targets = zip(r2[ok].tolist(), c2[ok].tolist(), strict=True)
        graph.add_edges_from(zip(sources, targets, strict=True), weight=cost)
    build_ms = (time.perf_counter() - t0) * 1000.0

    def heuristic(u: Cell, v: Cell) -> float:
        return math.hypot(u[0] - v[0], u[1] - v[1])

    def run(s: Cell, g: Cell) -> float:
        try:
            return float(nx.astar_path_length(graph, s, g, heuristic=heuristic, weight="weight"))
        except (nx.NetworkXNoPath, nx.NodeNotFound):
            return math.nan

    return run, build_ms


def _ratio_stats(ours: list[float], peer: list[float]) -> dict[str, Any]:
    both = [
        (a, b) for a, b in zip(ours, peer, strict=True) if math.isfinite(a) and math.isfinite(b) and b > 0
    ]
    ratios = [a / b for a, b in both]
    mismatched = sum(math.isfinite(a) != math.isfinite(b) for a, b in zip(ours, peer, strict=True))
    return {
        "length_ratio_median": statistics.median(ratios) if ratios else None,
        "length_ratio_max": max(ratios) if ratios else None,
        "paths_compared": len(ratios),
        "found_mismatch": mismatched,
    }


def _random_map_records(n: int, n_queries: int, quick: bool, rng: np.random.Generator) -> list[BenchRecord]:
    grid = known_grid(random_rectangles(n, rng))
    params = PlannerParams(robot_radius_m=ROBOT_RADIUS_M)
    planner = VisibilityGraphPlanner(params)
    repeats = 1 if (quick or n > GOAL_SIZE) else 3
    build_ms, _ = median_ms(lambda: planner.update(grid, None), repeats=repeats, warmup=0)
    blocked = planner.costmap.blocked
    pairs = random_pairs(~blocked, n_queries, rng)
    (ours_t, ours_len), (peer_t, peer_len) = _time_each([_ours(planner, grid), _pyastar(blocked)], pairs)
    ours_ms, peer_ms = statistics.median(ours_t), statistics.median(peer_t)
    workload = f"query random-rects {n}x{n}"
    goal = not quick and n == GOAL_SIZE
    extra: dict[str, Any] = {
        "map_m": n * RESOLUTION_M,
        "queries": len(pairs),
        "ours_p90_ms": percentile(ours_t, 90),
        "peer_p90_ms": percentile(peer_t, 90),
        "full_build_ms": build_ms,
        "nodes": planner.graph.node_count,
        "edges": planner.graph.edge_count,
        **_ratio_stats(ours_len, peer_len),
    }
    if goal:
        extra["goal_speedup"] = QUERY_SPEEDUP_GOAL
        extra["goal_met"] = peer_ms / ours_ms >= QUERY_SPEEDUP_GOAL
        extra["build_goal_ms"] = BUILD_GOAL_MS
        extra["build_goal_met"] = build_ms <= BUILD_GOAL_MS
    records = [BenchRecord("planner", workload, ours_ms, "pyastar2d", peer_ms, extra)]
    if not quick and n <= 1000:
        nx_run, nx_build_ms = _networkx(blocked)
        few = pairs[: min(len(pairs), 8)]
        ((nx_t, nx_len),) = _time_each([nx_run], few)
        ours_few = ours_t[: len(few)]
        records.append(
            BenchRecord(
                "planner",
                workload,
                statistics.median(ours_few),
                "networkx astar",
                statistics.median(nx_t),
                {
                    "queries": len(few),
                    "graph_build_ms": nx_build_ms,
                    **_ratio_stats(ours_len[: len(few)], nx_len),
                },
            )
        )
    return records


def _lidar_ranges(
    truth: BoolGrid, xy: npt.NDArray[np.float64], angles: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]:
    """Ranges (metres, inf = no return) of beams from ``xy`` against the true occupancy."""
    h, w = truth.shape
    steps = np.arange(0.0, LIDAR_RANGE_M, RESOLUTION_M / 2.0)
    xs = xy[0] + np.cos(angles)[:, None] * steps[None, :]
    ys = xy[1] + np.sin(angles)[:, None] * steps[None, :]
    rows = np.floor(ys / RESOLUTION_M).astype(np.int64)
    cols = np.floor(xs / RESOLUTION_M).astype(np.int64)
    outside = (rows < 0) | (rows >= h) | (cols < 0) | (cols >= w)
    hit = outside | truth[np.clip(rows, 0, h - 1), np.clip(cols, 0, w - 1)]
    first = np.where(hit.any(axis=1), hit.argmax(axis=1), len(steps))
    return np.where(first < len(steps), steps[np.minimum(first, len(steps) - 1)], np.inf)


def _walk_step(
    xy: npt.NDArray[np.float64], heading: float, clear: BoolGrid, rng: np.random.Generator
) -> tuple[npt.NDArray[np.float64], float]:
    """One 0.2 m random-walk step that stays in ``clear`` cells (turning when blocked)."""
    h, w = clear.shape
    for _ in range(64):
        heading += rng.normal(0.0, 0.2)
        nxt = xy + STEP_M * np.array([math.cos(heading), math.sin(heading)])
        r, c = int(nxt[1] / RESOLUTION_M), int(nxt[0] / RESOLUTION_M)
        if 0 <= r < h and 0 <= c < w and clear[r, c]:
            return nxt, heading
        heading += rng.uniform(0.5, math.pi)
    return xy, heading


def _lidar_record(
    n: int, warm_frames: int, timed_frames: int, quick: bool, rng: np.random.Generator
) -> BenchRecord:
    truth = random_rectangles(n, rng)
    params = PlannerParams(robot_radius_m=ROBOT_RADIUS_M)
    clear = ~known_planner_blocked(truth, params)
    cells = np.argwhere(clear[n // 3 : 2 * n // 3, n // 3 : 2 * n // 3]) + n // 3
    start = cells[rng.integers(len(cells))]
    xy = (start[::-1].astype(np.float64) + 0.5) * RESOLUTION_M
    heading = float(rng.uniform(-math.pi, math.pi))
    angles = np.linspace(-math.pi, math.pi, LIDAR_BEAMS, endpoint=False)
    grid = OccupancyGrid((n, n), RESOLUTION_M)
    for _ in range(warm_frames):
        grid.integrate_rays(xy, angles, _lidar_ranges(truth, xy, angles), LIDAR_RANGE_M)
        xy, heading = _walk_step(xy, heading, clear, rng)
    planner = VisibilityGraphPlanner(params)
    planner.update(grid, None)
    times, changed, tested = [], [], []
    for _ in range(timed_frames):
        update = grid.integrate_rays(xy, angles, _lidar_ranges(truth, xy, angles), LIDAR_RANGE_M)
        t0 = time.perf_counter()
        planner.update(grid, update)
        times.append((time.perf_counter() - t0) * 1000.0)
        changed.append(len(update.changed))
        tested.append(planner.last_update.pairs_tested if planner.last_update else 0)
        xy, heading = _walk_step(xy, heading, clear, rng)
    rebuilt = VisibilityGraphPlanner(params)
    rebuild_ms, _ = median_ms(lambda: rebuilt.update(grid, None), repeats=1 if quick else 3, warmup=0)
    known_free = ~(rebuilt.costmap.blocked | rebuilt.costmap.unknown)
    pairs = random_pairs(known_free, 5 if quick else 20, rng)
    inc = [planner.plan(grid.cell_to_world(s), grid.cell_to_world(g)).length_m for s, g in pairs]
    ref = [rebuilt.plan(grid.cell_to_world(s), grid.cell_to_world(g)).length_m for s, g in pairs]
    ours_ms = statistics.median(times)
    extra: dict[str, Any] = {
        "frames": timed_frames,
        "beams": LIDAR_BEAMS,
        "range_m": LIDAR_RANGE_M,
        "ours_p90_ms": percentile(times, 90),
        "ours_max_ms": max(times),
        "changed_cells_median": statistics.median(changed),
        "pairs_tested_median": statistics.median(tested),
        "known_fraction": float(np.mean(grid.state != -1)),
        "nodes": planner.graph.node_count,
        "identical": bool(np.allclose(inc, ref, rtol=1e-9, atol=1e-9)),
    }
    if not quick and n == GOAL_SIZE:
        extra["goal_ms"] = UPDATE_GOAL_MS
        extra["goal_met"] = ours_ms <= UPDATE_GOAL_MS
    return BenchRecord("planner", f"lidar-frame update {n}x{n}", ours_ms, "full rebuild", rebuild_ms, extra)


def known_planner_blocked(truth: BoolGrid, params: PlannerParams) -> BoolGrid:
    """The inflated obstacles a planner sees for the fully known ``truth``."""
    return Costmap(known_grid(truth), params.robot_radius_m).blocked


def _builder(planner: VisibilityGraphPlanner, grid: OccupancyGrid) -> Callable[[], None]:
    def build() -> None:
        planner.update(grid, None)

    return build


def _scene_records(n_queries: int, rng: np.random.Generator) -> list[BenchRecord]:
    from sim.geometry import rasterize_obstacles
    from sim.scenes import builtin_scene_names, load_scene

    records = []
    for name in builtin_scene_names():
        scene = load_scene(name)
        mask, origin = rasterize_obstacles(scene, RESOLUTION_M)
        grid = known_grid(mask, origin)
        planner = VisibilityGraphPlanner(PlannerParams(robot_radius_m=ROBOT_RADIUS_M))
        build_ms, _ = median_ms(_builder(planner, grid), repeats=3, warmup=0)
        blocked = planner.costmap.blocked
        pairs = random_pairs(~blocked, n_queries, rng)
        (ours_t, ours_len), (peer_t, peer_len) = _time_each([_ours(planner, grid), _pyastar(blocked)], pairs)
        extra = {
            "shape": list(mask.shape),
            "queries": len(pairs),
            "full_build_ms": build_ms,
            "nodes": planner.graph.node_count,
            **_ratio_stats(ours_len, peer_len),
        }
        records.append(
            BenchRecord(
                "planner",
                f"query scene {name}",
                statistics.median(ours_t),
                "pyastar2d",
                statistics.median(peer_t),
                extra,
            )
        )
    return records


def run(quick: bool = False) -> list[BenchRecord]:
    """All planner records; ``quick`` uses a small map and few queries (a smoke test)."""
    rng = np.random.default_rng(7)
    if quick:
        return [*_random_map_records(300, 6, True, rng), _lidar_record(300, 10, 4, True, rng)]
    records: list[BenchRecord] = []
    for n in (1000, 2000, 5000):
        records += _random_map_records(n, 40 if n <= GOAL_SIZE else 20, False, rng)
    records.append(_lidar_record(GOAL_SIZE, 150, 40, False, rng))
    records += _scene_records(30, rng)
    return records
