"""Executive benchmarks (issue 7): the exploration tree's tick overhead, and the decision loop at 1000².

(a) **Tick overhead.** The mission's exploration tree (``trees.subtrees.exploration``, NeSy policy)
    is built over the fakes (``FakeRobot``, ``ManualClock``, ``StraightLinePlanner``) on a
    partly mapped rooms map and brought to its steady state: a goal selected, a path planned, the
    robot following it (RUNNING). Then nothing changes (no map update, the clock stands still), so
    every tick walks the same nodes with the same statuses. It is compared, in the same process and
    interleaved block by block, against a bare py_trees tree of the same shape (the same
    composites and decorators, with the same memory flags) whose leaves just return the statuses
    the real leaves return in that steady state. Two records:

    - *tree machinery*: our tree with every leaf's ``update`` replaced by one returning its
      steady-state status, so what is left is the tree itself (the composites, our behaviour base
      class with its exception wrapper, the registered blackboard clients); goal <= 1.5x the bare tree.
    - *with skills*: our tree as built (the leaves read the blackboard and run their skills: the
      open-target count, the goal-validity check, the path-clearance check, the path tracker).

(b) **Decision loop** on a 1000 x 1000 grid at 0.05 m (a 50 m square of rooms with doors and
    furniture). One iteration: integrate one LiDAR scan (720 beams, 10 m) into the occupancy grid
    and queue the update (as ``MissionExecutive`` does), tick the exploration tree once (its
    ``UpdateFrontiers`` leaf brings the frontier map up to date and re-clusters; selection, planning
    and the guards run as the tree decides), then the NeSy scoring of every current frontier target
    (``VLScoreBook.assign`` for the newly seen points, eqs. 3-4, then ``score_frontiers``, eqs. 5-8).
    The reasoner is excluded; the detector is not run (scoring needs only the VL score book and the
    instance pool). The robot's trajectory is scripted (a collision-free random walk, 0.1 m per
    iteration, about 1 m/s at 10 Hz) and the scans are simulated before the timing, so both loops
    see the same sensor stream; the tree's driving commands go to a frozen ``FakeRobot`` whose pose
    the benchmark sets. The peer is the same loop with the frontier map replaced by a full-map
    rescan (:func:`skills.frontiers.full_frontier_mask`) every iteration; ``identical`` says whether
    the two loops made the same decisions (frontier targets and goals) at every iteration.
"""

from __future__ import annotations

import itertools
import math
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt
import py_trees
from py_trees.common import Status

from benchmarks.common import BenchRecord, percentile
from memory.images import ImageMemory
from memory.occupancy import GridUpdate, OccupancyGrid
from memory.scene_graph import SceneGraph
from memory.types import LaserScan, Observation, Pose2D
from sim.detector import SimulatedDetector
from skills.embeddings import HashingEmbedder
from skills.frontiers import FrontierMap, FrontierParams, FrontierTargets, full_frontier_mask
from skills.instances import InstancePool
from skills.scoring import ScoringParams, VLScoreBook, score_frontiers
from trees.actions.update_frontiers import UpdateFrontiers
from trees.conditions.is_path_clear import blocked_points, resample_polyline
from trees.context import Goal, MissionContext
from trees.fakes import FakePlanResult, FakeRobot, GridLidar, ManualClock, StraightLinePlanner
from trees.keys import BlackboardKeys, peek
from trees.policies import NeSyPolicy
from trees.semantic import SemanticMemory
from trees.subtrees.exploration import build_exploration

RESOLUTION_M = 0.05
GRID_CELLS = 1000
LIDAR_BEAMS = 720
LIDAR_RANGE_M = 10.0
STEP_M = 0.1
TICK_S = 0.1
CAMERA_HFOV_RAD = math.radians(87.0)
TICK_RATIO_GOAL = 1.5
LOOP_P95_GOAL_MS = 33.0  # 30 Hz, as the paper reports on an Orin NX

_mission_ids = iter(range(1_000_000))


# --------------------------------------------------------------------------------------------- world


def random_rooms_map(side: int, rng: np.random.Generator) -> npt.NDArray[np.bool_]:
    """True-world occupancy (True = solid) of a ``side`` x ``side`` cell square at 0.05 m.

    Outer walls; the square is cut into rooms 6-12 m wide by 0.15 m walls running the full length
    (each wall segment between two crossings has a 1 m door), and each room holds 1-4 furniture
    boxes (0.4-2 m sides) kept clear of the walls so that the doors stay passable.
    """
    solid = np.zeros((side, side), dtype=bool)
    wall = 3
    solid[:wall, :] = solid[-wall:, :] = solid[:, :wall] = solid[:, -wall:] = True

    def cuts() -> list[int]:
        out, pos = [0], 0
        while True:
            pos += int(rng.uniform(6.0, 12.0) / RESOLUTION_M)
            if pos > side - int(5.0 / RESOLUTION_M):
                return [*out, side]
            out.append(pos)

    row_cuts, col_cuts = cuts(), cuts()
    door = int(1.0 / RESOLUTION_M)
    for r in row_cuts[1:-1]:
        solid[r : r + wall, :] = True
        for c0, c1 in itertools.pairwise(col_cuts):
            d = int(rng.integers(c0 + wall + 5, c1 - door - 5))
            solid[r : r + wall, d : d + door] = False
    for c in col_cuts[1:-1]:
        solid[:, c : c + wall] = True
        for r0, r1 in itertools.pairwise(row_cuts):
            d = int(rng.integers(r0 + wall + 5, r1 - door - 5))
            solid[d : d + door, c : c + wall] = False
    margin = int(1.2 / RESOLUTION_M)
    for r0, r1 in itertools.pairwise(row_cuts):
        for c0, c1 in itertools.pairwise(col_cuts):
            for _ in range(int(rng.integers(1, 5))):
                bh, bw = (rng.uniform(0.4, 2.0, size=2) / RESOLUTION_M).astype(int) + 1
                lo_r, hi_r = r0 + margin, r1 - margin - bh
                lo_c, hi_c = c0 + margin, c1 - margin - bw
                if hi_r > lo_r and hi_c > lo_c:
                    r, c = int(rng.integers(lo_r, hi_r)), int(rng.integers(lo_c, hi_c))
                    solid[r : r + bh, c : c + bw] = True
    return solid


def _clear(solid: npt.NDArray[np.bool_], x: float, y: float, radius_m: float) -> bool:
    """Whether the disc-bounding square of ``radius_m`` around ``(x, y)`` is inside and free."""
    h, w = solid.shape
    r, c, k = int(y / RESOLUTION_M), int(x / RESOLUTION_M), int(radius_m / RESOLUTION_M)
    if not (k <= r < h - k and k <= c < w - k):
        return False
    return not solid[r - k : r + k + 1, c - k : c + k + 1].any()


def scripted_walk(solid: npt.NDArray[np.bool_], n: int, rng: np.random.Generator) -> list[Pose2D]:
    """``n`` poses ``STEP_M`` apart from a free start, keeping 0.4 m clearance and 1 m look-ahead."""
    side_m = solid.shape[0] * RESOLUTION_M
    while True:
        x, y = rng.uniform(0.3, 0.7, size=2) * side_m
        if _clear(solid, x, y, 0.6):
            break
    yaw = float(rng.uniform(-math.pi, math.pi))
    poses: list[Pose2D] = []
    while len(poses) < n:
        yaw += float(rng.normal(0.0, 0.05))
        for _ in range(24):
            ahead = (x + 1.0 * math.cos(yaw), y + 1.0 * math.sin(yaw))
            step = (x + STEP_M * math.cos(yaw), y + STEP_M * math.sin(yaw))
            if _clear(solid, *ahead, 0.4) and _clear(solid, *step, 0.4):
                x, y = step
                break
            yaw += float(rng.choice((-1.0, 1.0)) * rng.uniform(0.3, 1.5))
        poses.append(Pose2D(x, y, math.atan2(math.sin(yaw), math.cos(yaw))))
    return poses


# ------------------------------------------------------------------------------------------- mission


class ClearPrefixPlanner(StraightLinePlanner):
    """The straight-line fake, cut short where the known map blocks it: the path ends
    ``BACKOFF_M`` before the first point ``IsPathClear`` would reject, so a planned path is
    clear when planned (the plain fake's paths through mapped walls would make every step fail).

    Args:
        grid: the mission's occupancy grid.
        clearance_m: the margin ``IsPathClear`` checks, metres.
        ignore_near_m: the part near the start that ``IsPathClear`` skips, metres.
    """

    BACKOFF_M = 0.3

    def __init__(self, grid: OccupancyGrid, clearance_m: float = 0.2, ignore_near_m: float = 0.5) -> None:
        super().__init__()
        self.grid = grid
        self.clearance_m = clearance_m
        self.ignore_near_m = ignore_near_m

    def plan(self, start_xy: Any, goal_xy: Any, attempt_unknown: bool | None = None) -> FakePlanResult:
        """The straight segment up to the first blocked point (less the back-off), metres."""
        result = super().plan(start_xy, goal_xy, attempt_unknown)
        points = resample_polyline(result.path, self.grid.resolution)
        start = result.path[0]
        along = np.linalg.norm(points - start, axis=1)
        blocked = blocked_points(self.grid, points, self.clearance_m) & (along > self.ignore_near_m)
        if not blocked.any():
            return result
        stop = max(float(along[int(np.argmax(blocked))]) - self.BACKOFF_M, 0.0)
        end = points[int(np.searchsorted(along, stop, side="right")) - 1]
        path = np.stack([start, end])
        return FakePlanResult(True, path, float(np.linalg.norm(end - start)), None, "")


class TimedFrontierMap(FrontierMap):
    """The incremental frontier map, accumulating the wall time of its updates, ms."""

    def __init__(self, shape: tuple[int, int], params: FrontierParams | None = None) -> None:
        super().__init__(shape, params)
        self.update_ms = 0.0

    def update(self, grid: OccupancyGrid, update: GridUpdate, pose: Pose2D) -> None:
        """Incremental update (``FrontierMap.update``), timed."""
        t0 = time.perf_counter()
        super().update(grid, update, pose)
        self.update_ms += (time.perf_counter() - t0) * 1000.0


class FullRescanFrontierMap(TimedFrontierMap):
    """The peer: every update recomputes the whole mask, then applies the cells that flipped.

    Applying only the flips keeps the version counter (and so the re-clustering) exactly as the
    incremental map has it, so the loops differ by the frontier update alone.
    """

    def update(self, grid: OccupancyGrid, update: GridUpdate, pose: Pose2D) -> None:
        """Full-map rescan, timed."""
        t0 = time.perf_counter()
        fresh = full_frontier_mask(grid.state)
        flips = fresh != self.mask
        if flips.any():
            rows, cols = np.nonzero(flips)
            self._apply_flips(rows.astype(np.int64), cols.astype(np.int64), fresh[rows, cols])
        self.update_ms += (time.perf_counter() - t0) * 1000.0


@dataclass
class Mission:
    """One exploration mission over fakes: the context, its tree, and what the loop needs."""

    ctx: MissionContext
    tree: py_trees.trees.BehaviourTree
    frontiers: TimedFrontierMap
    semantic: SemanticMemory
    events: dict[str, int] = field(default_factory=dict)

    def targets(self) -> FrontierTargets | None:
        """The frontier targets on the blackboard (``None`` before the first update)."""
        return peek(self.ctx.keys.frontier_targets)

    def goal(self) -> Goal | None:
        """The goal on the blackboard."""
        return peek(self.ctx.keys.goal)

    def close(self) -> None:
        """Unset this mission's blackboard keys."""
        for key in self.ctx.keys.all():
            py_trees.blackboard.Blackboard.unset(key)


def build_mission(grid: OccupancyGrid, pose: Pose2D, full_rescan: bool = False) -> Mission:
    """The exploration tree (NeSy policy) over fakes on ``grid``, robot frozen at ``pose``."""
    robot = FakeRobot(pose)
    robot.frozen = True  # the benchmark sets the pose; the tree's commands are not executed
    events: dict[str, int] = {}

    def count(event: str, /, **_data: Any) -> None:
        events[event] = events.get(event, 0) + 1

    semantic = SemanticMemory(
        detector=SimulatedDetector([], HashingEmbedder(dim=32)),
        graph=SceneGraph(),
        instances=InstancePool(),
        vl_book=VLScoreBook(grid.shape, grid.resolution, grid.origin),
        images=ImageMemory(None),
    )
    ctx = MissionContext(
        robot=robot,
        clock=ManualClock(),
        grid=grid,
        planner=ClearPrefixPlanner(grid),
        keys=BlackboardKeys.for_mission(f"bench_executive{next(_mission_ids)}"),
        emit=count,
        semantic=semantic,
    )
    ctx.observation = robot.observe()
    root = build_exploration(ctx, NeSyPolicy(grid, semantic, ctx.blacklist))
    leaf = next(node for node in root.iterate() if isinstance(node, UpdateFrontiers))
    frontiers = (FullRescanFrontierMap if full_rescan else TimedFrontierMap)(
        grid.shape, leaf.frontier_map.params
    )
    leaf.frontier_map = frontiers
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(timeout=15.0)
    return Mission(ctx, tree, frontiers, semantic, events)


def observe(mission: Mission, pose: Pose2D, scan: LaserScan) -> None:
    """What ``MissionExecutive`` does before a tick: integrate the scan, fan the update out."""
    ctx = mission.ctx
    mission.ctx.robot.pose = pose  # type: ignore[attr-defined]  # FakeRobot: the scripted pose
    ctx.observation = Observation(t=ctx.clock.now(), pose=pose, scan=scan)
    update = ctx.grid.integrate_scan(pose, scan)
    ctx.map_updates.push(update, pose)


def score_targets(mission: Mission, pose: Pose2D, regions: npt.NDArray[np.float64]) -> int:
    """NeSy scoring of every frontier target: S_VL for newly seen points, then eqs. 5-8; count."""
    targets = mission.targets()
    if targets is None or len(targets.points_xy) == 0:
        return 0
    book, grid = mission.semantic.vl_book, mission.ctx.grid
    book.assign(targets.points_xy, pose, regions, CAMERA_HFOV_RAD, max_range_m=8.0)
    s_vl = book.lookup(targets.points_xy)
    scores = score_frontiers(
        targets.points_xy, s_vl, pose, grid.state, grid.resolution, grid.origin, ScoringParams()
    )
    return len(scores)


@dataclass
class SensorStream:
    """The scripted trajectory, its simulated scans and per-frame detection regions."""

    poses: list[Pose2D]
    scans: list[LaserScan]
    regions: list[npt.NDArray[np.float64]]


def make_stream(solid: npt.NDArray[np.bool_], frames: int, seed: int) -> SensorStream:
    """Walk ``frames`` poses and simulate a scan and 0-2 detection regions at each."""
    rng = np.random.default_rng(seed)
    poses = scripted_walk(solid, frames, rng)
    lidar = GridLidar(solid, RESOLUTION_M, beams=LIDAR_BEAMS, max_range=LIDAR_RANGE_M)
    scans = [lidar(pose) for pose in poses]
    regions = []
    for _ in poses:
        k = int(rng.integers(0, 3))
        mu = rng.uniform(-0.6, 0.6, size=k)
        regions.append(np.stack([mu, np.full(k, 0.1), rng.uniform(0.2, 0.9, size=k)], axis=1))
    return SensorStream(poses, scans, regions)


# ---------------------------------------------------------------------------------------- (b) loop


@dataclass
class LoopTimes:
    """Per-iteration wall times of one decision loop, ms, and its decisions."""

    total: list[float] = field(default_factory=list)
    integrate: list[float] = field(default_factory=list)
    frontier: list[float] = field(default_factory=list)
    tick: list[float] = field(default_factory=list)
    scoring: list[float] = field(default_factory=list)
    decisions: list[tuple[Any, ...]] = field(default_factory=list)
    events: dict[str, int] = field(default_factory=dict)
    targets: int = 0


def _decision(mission: Mission) -> tuple[Any, ...]:
    targets = mission.targets()
    goal = mission.goal()
    pts = () if targets is None else tuple(np.round(targets.points_xy, 6).ravel().tolist())
    return (pts, None if goal is None else goal.xy, mission.tree.root.status)


def run_loop(stream: SensorStream, warmup: int, full_rescan: bool) -> LoopTimes:
    """Run the decision loop over ``stream``; time every iteration after ``warmup``."""
    grid = OccupancyGrid((GRID_CELLS, GRID_CELLS), RESOLUTION_M)
    mission = build_mission(grid, stream.poses[0], full_rescan)
    out = LoopTimes()
    try:
        for i, (pose, scan, regions) in enumerate(
            zip(stream.poses, stream.scans, stream.regions, strict=True)
        ):
            front0 = mission.frontiers.update_ms
            t0 = time.perf_counter()
            observe(mission, pose, scan)
            t1 = time.perf_counter()
            mission.tree.tick()
            t2 = time.perf_counter()
            score_targets(mission, pose, regions)
            t3 = time.perf_counter()
            mission.ctx.clock.sleep(TICK_S)
            out.decisions.append(_decision(mission))
            if i < warmup:
                continue
            frontier_ms = mission.frontiers.update_ms - front0
            out.total.append((t3 - t0) * 1000.0)
            out.integrate.append((t1 - t0) * 1000.0)
            out.frontier.append(frontier_ms)
            out.tick.append((t2 - t1) * 1000.0 - frontier_ms)
            out.scoring.append((t3 - t2) * 1000.0)
        targets = mission.targets()
        out.targets = 0 if targets is None else len(targets.points_xy)
        out.events = dict(mission.events)
    finally:
        mission.close()
    return out


def bench_loop(frames: int, warmup: int, seed: int = 0) -> BenchRecord:
    """Record (b): the decision loop at 1000², incremental frontiers vs a full rescan."""
    solid = random_rooms_map(GRID_CELLS, np.random.default_rng(seed))
    stream = make_stream(solid, frames, seed + 1)
    ours = run_loop(stream, warmup, full_rescan=False)
    peer = run_loop(stream, warmup, full_rescan=True)
    p95 = percentile(ours.total, 95)

    def r(x: float) -> float:
        return round(x, 3)

    extra: dict[str, Any] = {
        "grid_cells": GRID_CELLS * GRID_CELLS,
        "resolution_m": RESOLUTION_M,
        "lidar_beams": LIDAR_BEAMS,
        "iterations_timed": len(ours.total),
        "ours_p95_ms": r(p95),
        "ours_max_ms": r(max(ours.total)),
        "peer_p95_ms": r(percentile(peer.total, 95)),
        "phases_median_ms": {
            "integrate_scan": r(statistics.median(ours.integrate)),
            "frontier_update": r(statistics.median(ours.frontier)),
            "tick_without_frontier_update": r(statistics.median(ours.tick)),
            "nesy_scoring": r(statistics.median(ours.scoring)),
        },
        "phases_p95_ms": {
            "integrate_scan": r(percentile(ours.integrate, 95)),
            "frontier_update": r(percentile(ours.frontier, 95)),
            "tick_without_frontier_update": r(percentile(ours.tick, 95)),
            "nesy_scoring": r(percentile(ours.scoring, 95)),
        },
        "peer_frontier_update_median_ms": r(statistics.median(peer.frontier)),
        "frontier_targets_at_end": ours.targets,
        "tree_events": ours.events,
        "identical": ours.decisions == peer.decisions,
        "goal": f"p95 <= {LOOP_P95_GOAL_MS} ms per iteration (30 Hz), reasoner excluded",
        "goal_met": bool(p95 <= LOOP_P95_GOAL_MS),
    }
    return BenchRecord(
        name="executive",
        workload=f"decision loop {GRID_CELLS}^2 @ {RESOLUTION_M} m, rooms",
        ours_ms=statistics.median(ours.total),
        peer="loop, full frontier rescan",
        peer_ms=statistics.median(peer.total),
        extra=extra,
    )


# -------------------------------------------------------------------------------- (a) tick overhead


class ConstantLeaf(py_trees.behaviour.Behaviour):
    """A bare py_trees leaf that returns one status every tick."""

    def __init__(self, name: str, status: Status) -> None:
        super().__init__(name=name)
        self.status_to_return = status

    def update(self) -> Status:
        """The fixed status."""
        return self.status_to_return


def bare_copy(node: py_trees.behaviour.Behaviour) -> py_trees.behaviour.Behaviour:
    """A bare tree of ``node``'s shape: same composite/decorator types and memory flags; each leaf
    a :class:`ConstantLeaf` returning the status the original leaf has now."""
    if isinstance(node, py_trees.composites.Sequence | py_trees.composites.Selector):
        children = [bare_copy(child) for child in node.children]
        # A mission composite (RecoverWhenStuck) is, bare, the plain py_trees composite it extends.
        plain = py_trees.composites.Sequence if isinstance(node, py_trees.composites.Sequence) else (
            py_trees.composites.Selector
        )
        return plain(node.name, memory=node.memory, children=children)
    if isinstance(node, py_trees.decorators.Decorator):
        return type(node)(name=node.name, child=bare_copy(node.decorated))
    if node.children:
        raise TypeError(f"bare_copy does not know how to copy {type(node).__name__}")
    return ConstantLeaf(node.name, node.status)


def freeze_leaves(root: py_trees.behaviour.Behaviour) -> int:
    """Replace every leaf's ``update`` by one returning its current status; how many leaves."""
    leaves = [node for node in root.iterate() if not node.children]
    for leaf in leaves:
        status = leaf.status

        def frozen(status: Status = status) -> Status:
            return status

        vars(leaf)["update"] = frozen  # an instance attribute shadows the class's method
    return len(leaves)


def statuses(root: py_trees.behaviour.Behaviour) -> list[tuple[str, Status]]:
    """Every node's name and status, in tree order."""
    return [(node.name, node.status) for node in root.iterate()]


def steady_mission(frames: int = 40, seed: int = 3) -> Mission:
    """An exploration mission on a rooms map, driven until it follows a path, then left unchanged."""
    side = 400  # a 20 m square is plenty for the tree; the steady state tick does not scale with it
    solid = random_rooms_map(side, np.random.default_rng(seed))
    rng = np.random.default_rng(seed + 1)
    lidar = GridLidar(solid, RESOLUTION_M, beams=LIDAR_BEAMS, max_range=LIDAR_RANGE_M)
    poses = scripted_walk(solid, frames, rng)
    grid = OccupancyGrid((side, side), RESOLUTION_M)
    mission = build_mission(grid, poses[0])
    for pose in poses:
        observe(mission, pose, lidar(pose))
        mission.tree.tick()
        mission.ctx.clock.sleep(TICK_S)
    # Settle: a few ticks with nothing new, until the tree is driving (FollowPath RUNNING).
    for _ in range(50):
        mission.tree.tick()
        if _following(mission.tree.root):
            break
    if not _following(mission.tree.root):
        mission.close()
        raise RuntimeError(
            f"the exploration tree did not settle into following a path: {statuses(mission.tree.root)}"
        )
    mission.tree.tick()
    return mission


def _following(root: py_trees.behaviour.Behaviour) -> bool:
    return any(node.name == "FollowPath" and node.status == Status.RUNNING for node in root.iterate())


def _interleaved_per_tick_us(
    trees: dict[str, py_trees.trees.BehaviourTree], blocks: int, ticks_per_block: int
) -> dict[str, list[float]]:
    """Per-tick µs of each tree, measured in blocks taking turns (fair under shared cores)."""
    samples: dict[str, list[float]] = {name: [] for name in trees}
    for _ in range(blocks):
        for name, tree in trees.items():
            tick: Callable[[], None] = tree.tick
            t0 = time.perf_counter()
            for _ in range(ticks_per_block):
                tick()
            samples[name].append((time.perf_counter() - t0) * 1e6 / ticks_per_block)
    return samples


def bench_ticks(blocks: int, ticks_per_block: int) -> list[BenchRecord]:
    """Records (a): tick overhead of the exploration tree, machinery and with skills, vs bare."""
    with_skills = steady_mission()
    machinery = steady_mission()
    try:
        expected = statuses(with_skills.tree.root)
        bare_root = bare_copy(with_skills.tree.root)
        bare = py_trees.trees.BehaviourTree(bare_root)
        bare.setup(timeout=15.0)
        bare.tick()  # walks the memory sequence to the same resume point as ours
        n_leaves = freeze_leaves(machinery.tree.root)
        trees = {"skills": with_skills.tree, "machinery": machinery.tree, "bare": bare}
        samples = _interleaved_per_tick_us(trees, blocks, ticks_per_block)
        steady = all(statuses(t.root) == expected for t in trees.values())
        n_nodes = len(expected)
    finally:
        with_skills.close()
        machinery.close()
    med = {name: statistics.median(values) for name, values in samples.items()}
    records = []
    for kind, label in (("machinery", "tree machinery"), ("skills", "with skills")):
        ratio = med[kind] / med["bare"]
        extra: dict[str, Any] = {
            "nodes": n_nodes,
            "leaves": n_leaves,
            "ticks": blocks * ticks_per_block,
            "ours_us_per_tick": round(med[kind], 2),
            "bare_us_per_tick": round(med["bare"], 2),
            "overhead_ratio": round(ratio, 3),
            "steady_state": steady,
        }
        if kind == "machinery":
            extra["goal"] = f"ours <= {TICK_RATIO_GOAL}x a bare py_trees tree of the same shape"
            extra["goal_met"] = bool(ratio <= TICK_RATIO_GOAL)
        else:
            extra["note"] = "leaves run their skills (guards, tracker); no goal, reported for scale"
        records.append(
            BenchRecord(
                name="executive",
                workload=f"exploration tree tick, steady state, {label}",
                ours_ms=med[kind] / 1000.0,
                peer="bare py_trees tree, same shape",
                peer_ms=med["bare"] / 1000.0,
                extra=extra,
            )
        )
    return records


def run(quick: bool = False) -> list[BenchRecord]:
    """Both benchmarks; ``quick`` shrinks the workloads to a few seconds (for tests)."""
    if quick:
        return [*bench_ticks(blocks=5, ticks_per_block=40), bench_loop(frames=14, warmup=4)]
    return [*bench_ticks(blocks=30, ticks_per_block=200), bench_loop(frames=600, warmup=100)]
