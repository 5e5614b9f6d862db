"""Run one mission in the built-in simulator: build the world, the memory, the tree; tick it;
write the run folder; return the episode record.

This is what ``vlnav run`` and the benchmark call. Everything the agent uses is built from the
robot's own observations; the scene's ground truth is used only after the run, by the judge.

Two kinds of mission:

- **exploration** (no instruction): the closest-frontier exploration tree until the map is done;
- **instruction** (any method of ``executive.methods``): the task planner's plans compiled into
  subtrees under the mission root and swapped by the ``PlanController``; the judge scores the
  reports against the episode's targets.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import time
from collections.abc import Callable, Mapping
from concurrent.futures import Executor, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees

from executive.controller import ControllerParams, PlanController
from executive.episode import EpisodeRecord, max_time_usage_ratio
from executive.keep_out import KeepOutPlanner, KeepOutZone
from executive.methods import METHODS, MethodSpec, get_method
from executive.mission import MissionExecutive, MissionLimits, MissionOutcome, MissionResult, TickObserver
from executive.oracle import oracle_reasoner
from executive.planner import TaskPlanner
from executive.reasoners.backends import KINDS as REASONER_KINDS
from executive.reasoners.protocol import Reasoner
from executive.recording import RerunRecorder, save_map_png
from executive.run_folder import RunFolder, default_run_dir
from executive.terminal_view import TerminalView
from memory.images import ImageMemory
from memory.occupancy import OccupancyGrid
from memory.scene_graph import SceneGraph
from sim.detector import SimulatedDetector
from sim.judge import Judgement, Report, judge_episode
from sim.metrics import exploration_coverage, reachable_area_m2
from sim.scenes import Scene, load_scene
from sim.simulation import Simulation
from sim.tasks import EpisodeSpec, episode_scene
from skills.embeddings import shared_embedder
from skills.instances import InstancePool
from skills.planning import PlannerParams, VisibilityGraphPlanner
from skills.scoring import VLScoreBook
from skills.value_map import ValueMap
from skills.view_coverage import ViewCoverage
from trees.actions.select_frontier_goal import FrontierPolicy
from trees.context import MissionContext, PathPlanner
from trees.keys import BlackboardKeys
from trees.policies import ClosestFrontierPolicy, NeSyPolicy, ValueMapPolicy
from trees.semantic import SemanticMemory
from trees.subtrees.exploration import build_exploration, build_search
from trees.subtrees.mission import build_mission_root

log = logging.getLogger(__name__)

EXPLORATION_METHODS = ("frontier",)
VIZ_MODES = ("terminal", "rerun", "none")
PLANNING_MARGIN_M = 0.0
"""Clearance the planner keeps beyond the robot radius, metres."""


@dataclass(frozen=True)
class SimRunConfig:
    """One simulated run.

    Attributes:
        scene: built-in scene name or scene file path.
        instruction: the operator's instruction; empty for an exploration mission.
        targets: ground-truth targets (object ids or labels) for the judge; hidden from the agent.
        method: the method name (``executive.methods``).
        robot: robot profile name (``spot`` or ``rover``).
        seed: seed of the simulation and every seeded model in it.
        time_limit_s: mission deadline, simulated seconds.
        success_radius_m: how close a report must be made, metres.
        start: start pose ``(x, y, yaw)``, or ``None`` for the scene's.
        tick_hz: tick rate, Hz of simulated time.
        resolution_m: occupancy grid cell size, metres.
        viz: ``terminal`` (live tree view + recording), ``rerun`` (recording only) or ``none``.
        out: run folder; ``None`` makes ``runs/<timestamp>/``.
        cameras: render the profile's cameras (exploration needs only the LiDAR).
        reasoner_latency_s: simulated latency of every reasoner answer, seconds (determinism).
        suite, episode, trial: identifiers copied into the episode record.
        reasoner: the task planner's backend (``executive.reasoners.backends`` kinds); methods
            with literal targets ignore it.
        reasoner_options: the backend's options for ``make_reasoner`` (no secrets: they are
            written to ``run.json``; API keys come from the environment).
        target_budgets_s: per-target time budgets ``(target name or prompt, seconds)``; see
            ``executive.controller``.
        keep_out: zones the path planner never enters (``executive.keep_out``).
    """

    scene: str
    instruction: str = ""
    targets: tuple[str, ...] = ()
    method: str = "vlnav"
    robot: str = "spot"
    seed: int = 0
    time_limit_s: float = 600.0
    success_radius_m: float = 1.5
    start: tuple[float, float, float] | None = None
    tick_hz: float = 10.0
    resolution_m: float = 0.1
    viz: str = "terminal"
    out: Path | None = None
    cameras: bool = True
    reasoner_latency_s: float = 1.0
    suite: str = ""
    episode: str = ""
    trial: int = 0
    extra: dict[str, str] = field(default_factory=dict)
    reasoner: str = "embedded"
    reasoner_options: dict[str, Any] = field(default_factory=dict)
    target_budgets_s: tuple[tuple[str, float], ...] = ()
    keep_out: tuple[KeepOutZone, ...] = ()

    def __post_init__(self) -> None:
        if self.viz not in VIZ_MODES:
            raise ValueError(f"viz must be one of {', '.join(VIZ_MODES)}, got {self.viz!r}")
        if self.reasoner not in REASONER_KINDS:
            raise ValueError(f"reasoner must be one of {', '.join(REASONER_KINDS)}, got {self.reasoner!r}")
        if self.target_budgets_s and not self.instruction:
            raise ValueError("target budgets apply to an instruction's targets; give an instruction too")
        known = METHODS if self.instruction else EXPLORATION_METHODS
        if self.method not in known:
            kind = "instruction missions" if self.instruction else "exploration missions (no instruction)"
            raise ValueError(
                f"method {self.method!r} is not available for {kind}; available: {', '.join(known)}"
            )
        if self.targets and not self.instruction:
            raise ValueError("targets are scored against an instruction; give --instruction too")


EventListener = Callable[[float, str, Mapping[str, Any]], None]
"""Called with ``(mission time s, event name, event data)`` for every event of a run."""


@dataclass(frozen=True)
class RunHooks:
    """What a caller attaches to one run besides its configuration (never written to ``run.json``).

    Attributes:
        reasoner: answers every task-planner call, fallbacks included (``vlnav replay`` passes the
            recorded answers); ``None`` builds ``config.reasoner``.
        listeners: called on the mission thread with every event, after it is written.
        on_executive: called with the executive before the first tick (so a caller can cancel it).
    """

    reasoner: Reasoner | None = None
    listeners: tuple[EventListener, ...] = ()
    on_executive: Callable[[MissionExecutive], None] | None = None


@dataclass
class SimRunOutput:
    """What a simulated run produced: the record, the mission result and where it was written."""

    record: EpisodeRecord
    result: MissionResult
    run_dir: Path
    coverage: float
    explored_area_m2: float
    judgement: Judgement | None = None


def episode_spec(config: SimRunConfig, scene: Scene) -> EpisodeSpec:
    """The judge's view of ``config``."""
    return EpisodeSpec(
        suite=config.suite or "adhoc",
        episode_id=config.episode or f"{scene.name}-run",
        scene=config.scene,
        scene_name=scene.name,
        instruction=config.instruction,
        targets=tuple(config.targets),
        time_limit_s=config.time_limit_s,
        success_radius_m=config.success_radius_m,
        start=config.start,
    )


def run_in_simulation(config: SimRunConfig, hooks: RunHooks | None = None) -> SimRunOutput:
    """Run the mission of ``config`` in the simulator and write its run folder."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    hooks = hooks or RunHooks()
    scene = load_scene(config.scene)
    spec = episode_spec(config, scene)
    if config.start is not None:
        scene = episode_scene(spec)
    run_dir = config.out or default_run_dir()
    wall0 = time.perf_counter()
    with (
        Simulation.create(scene, config.robot, config.seed, cameras=config.cameras) as sim,
        RunFolder(run_dir) as folder,
        ThreadPoolExecutor(max_workers=1, thread_name_prefix="reasoner") as worker,
    ):
        radius = sim.profile.radius_m
        grid = OccupancyGrid.from_bounds(scene.bounds, config.resolution_m, margin_m=2.0)
        # Plan with a margin over the footprint: pure pursuit cuts corners, and a path that grazes
        # the inflated obstacles scrapes walls and door jambs.
        # The oracle knows where the targets are before it has seen the way: it plans through
        # unknown space (every other method plans on what it has mapped).
        oracle_method = bool(config.instruction) and get_method(config.method).oracle
        planner: PathPlanner = VisibilityGraphPlanner(
            PlannerParams(
                robot_radius_m=radius + PLANNING_MARGIN_M,
                goal_snap_radius_m=1.0,
                attempt_unknown=oracle_method,
            )
        )
        if config.keep_out:
            planner = KeepOutPlanner(planner, config.keep_out)
        observers: list[TickObserver] = []
        view: TerminalView | None = None
        if config.viz == "terminal":
            title = f"vlnav · {scene.name} · {config.method} · seed {config.seed}"
            if config.instruction:
                title += f" · “{config.instruction}”"
            view = TerminalView(title)
            observers.append(view)
        recorder: RerunRecorder | None = None
        if config.viz in ("terminal", "rerun"):
            recorder = RerunRecorder(folder.recording_path)
            observers.append(recorder)

        def emit(event: str, /, **data: Any) -> None:
            folder.event(sim.clock.now(), event, **data)
            if view is not None:
                view.note(sim.clock.now(), event, **data)
            if recorder is not None:
                recorder.note(sim.clock.now(), event, **data)
            for listener in hooks.listeners:
                try:
                    listener(sim.clock.now(), event, data)
                except Exception:  # a broken listener (a report sink) must not fail the mission
                    log.exception("event listener failed on %s", event)

        ctx = MissionContext(
            robot=sim.robot,
            clock=sim.clock,
            grid=grid,
            planner=planner,
            keys=BlackboardKeys.for_mission(f"run{os.getpid()}_{config.seed}_{config.trial}"),
            emit=emit,
            robot_radius_m=radius,
            worker=worker,
        )
        executive = MissionExecutive(MissionLimits(time_limit_s=config.time_limit_s, tick_hz=config.tick_hz))
        task_planner: TaskPlanner | None = None
        controller: PlanController | None = None
        if config.instruction:
            method = get_method(config.method)
            ctx.semantic = _semantic_memory(scene, grid, config, folder, method)
            reasoner = hooks.reasoner
            if method.oracle:
                # The known nodes are placed even when a replay supplies the answers: they name them.
                oracle = oracle_reasoner(scene, config.targets, config.success_radius_m, ctx.semantic.graph)
                reasoner = reasoner or oracle
            task_planner = _task_planner(method, config, reasoner)
            if view is not None:
                view.watch_reasoner_calls(task_planner.calls)
            root, controller = build_plan_mission(
                ctx,
                config.instruction,
                method,
                task_planner,
                worker,
                config.reasoner_latency_s,
                target_budgets_s=config.target_budgets_s,
            )
            executive.setup(ctx, root, observers, controller, provided_keys=(ctx.keys.prompts,))
        else:
            executive.setup(ctx, build_exploration(ctx, ClosestFrontierPolicy()), observers)
        _write_run_config(folder, config)
        if hooks.on_executive is not None:
            hooks.on_executive(executive)
        result = executive.run()
        coverage = exploration_coverage(scene, grid, radius)
        judgement = None
        if task_planner is not None:
            for call in task_planner.calls:
                folder.reasoner_call(call)
            judgement = _judge(scene, spec, ctx, result)
        record = _episode_record(config, scene, result, coverage, grid, radius, time.perf_counter() - wall0)
        if judgement is not None:
            _apply_judgement(record, judgement, ctx, task_planner, controller)
        record.write(folder.episode_path)
        save_map_png(grid, result.trajectory, folder.path / "map.png")
        for key in ctx.keys.all():
            py_trees.blackboard.Blackboard.unset(key)
    return SimRunOutput(record, result, run_dir, coverage, grid.explored_area_m2(), judgement)


def build_plan_mission(
    ctx: MissionContext,
    instruction: str,
    method: MethodSpec,
    planner: TaskPlanner,
    worker: Executor,
    reasoner_latency_s: float | None,
    target_budgets_s: tuple[tuple[str, float], ...] = (),
) -> tuple[py_trees.behaviour.Behaviour, PlanController]:
    """The mission root and its plan controller for ``instruction`` (``ctx.semantic`` must be set).

    Shared by the simulator runner and the ROS 2 node: the robot exploring while the first plan
    is computed, then the plan's subtasks swapped in by the controller. ``target_budgets_s``:
    see ``ControllerParams``.
    """
    policy = _policy(method, ctx)
    grid = ctx.grid
    views = ViewCoverage(grid.shape, grid.resolution, grid.origin) if method.view_targets else None
    search = build_search(ctx, policy, [], name="ExploreWhilePlanning")
    root, slot = build_mission_root(ctx, search, views=views)
    controller = PlanController(
        instruction,
        planner,
        method,
        ctx,
        slot,
        policy,
        worker,
        ControllerParams(
            sim_latency_s=reasoner_latency_s,
            target_budgets_s=target_budgets_s,
            max_go_to_attempts=method.max_go_to_attempts,
        ),
    )
    return root, controller


def _write_run_config(folder: RunFolder, config: SimRunConfig) -> None:
    """``run.json``: everything needed to run the same mission again (``vlnav replay``)."""
    data = {k: (str(v) if isinstance(v, Path) else v) for k, v in dataclasses.asdict(config).items()}
    (folder.path / "run.json").write_text(json.dumps(data, indent=2) + "\n")


def _semantic_memory(
    scene: Scene, grid: OccupancyGrid, config: SimRunConfig, folder: RunFolder, method: MethodSpec
) -> SemanticMemory:
    """Detector, scene graph, instance points, VL scores, images (and the value map for vlfm)."""
    embedder = shared_embedder()
    return SemanticMemory(
        detector=SimulatedDetector(scene.objects, embedder, seed=config.seed),
        graph=SceneGraph(),
        instances=InstancePool(),
        vl_book=VLScoreBook(grid.shape, grid.resolution, grid.origin),
        images=ImageMemory(folder.images, max_images=64),
        value_map=ValueMap(grid.shape, grid.resolution, grid.origin) if method.value_map else None,
    )


def _task_planner(method: MethodSpec, config: SimRunConfig, reasoner: Reasoner | None) -> TaskPlanner:
    """The planner over the given reasoner, else the method's (the literal nouns, or the backend)."""
    if reasoner is not None:
        return TaskPlanner(reasoner, fallback=reasoner)
    if method.literal_targets:
        from executive.reasoners.literal import LiteralReasoner

        literal = LiteralReasoner()
        return TaskPlanner(literal, fallback=literal)
    if config.reasoner != "embedded":
        from executive.reasoners.backends import make_reasoner

        return TaskPlanner(make_reasoner(config.reasoner, **config.reasoner_options))
    from executive.reasoners.embedded import EmbeddedReasoner

    return TaskPlanner(EmbeddedReasoner())


def _policy(method: MethodSpec, ctx: MissionContext) -> FrontierPolicy:
    """The method's frontier policy (one per mission)."""
    semantic = ctx.need_semantic()
    if method.policy == "nesy":
        return NeSyPolicy(ctx.grid, semantic, ctx.blacklist, method.scoring, method.selection)
    if method.policy == "value_map":
        return ValueMapPolicy(semantic)
    return ClosestFrontierPolicy()


def _judge(scene: Scene, spec: EpisodeSpec, ctx: MissionContext, result: MissionResult) -> Judgement:
    """Score the reports against the ground truth."""
    semantic = ctx.need_semantic()
    reports = [
        Report(target=r.target, node_id=r.node_id, robot_pose=r.robot_pose, t=r.t, object_xy=r.object_xy)
        for r in semantic.reports
    ]
    seen = {scene.objects[i].id for i in semantic.seen_objects if 0 <= i < len(scene.objects)}
    cause = result.failure_cause if result.outcome != MissionOutcome.SUCCEEDED else None
    return judge_episode(
        scene, spec, reports, seen, result.path_length_m, result.time_s, executive_cause=cause
    )


def _apply_judgement(
    record: EpisodeRecord,
    judgement: Judgement,
    ctx: MissionContext,
    planner: TaskPlanner | None,
    controller: PlanController | None,
) -> None:
    """Overwrite the record's scored fields with the judge's and add the mission's details."""
    for name, value in judgement.record_fields().items():
        setattr(record, name, value)
    semantic = ctx.need_semantic()
    record.reasoner_calls = len(planner.calls) if planner else 0
    record.extra.update(
        {
            "matched": dict(judgement.matched),
            "late_reports": judgement.late_reports,
            "reports": [
                {"target": r.target, "node": r.node_id, "label": r.label, "t": round(r.t, 2)}
                for r in semantic.reports
            ],
            "replans": controller.replans if controller else 0,
            "subtree_swaps": controller.swaps if controller else 0,
            "reasoner_fallbacks": planner.fallback_count if planner else 0,
            "targets": [t.name for t in controller.plan.targets] if controller and controller.plan else [],
            "scene_graph_nodes": len(semantic.graph.objects()),
        }
    )
    if controller is not None and controller.params.target_budgets_s:
        record.extra["given_up"] = dict(controller.given_up)
        record.extra["unmatched_budgets"] = list(controller.unmatched_budgets)


def _episode_record(
    config: SimRunConfig,
    scene: Scene,
    result: MissionResult,
    coverage: float,
    grid: OccupancyGrid,
    robot_radius_m: float,
    wall_s: float,
) -> EpisodeRecord:
    """The DESIGN.md episode record (exploration missions: success = exploration done)."""
    success = result.outcome == MissionOutcome.SUCCEEDED
    return EpisodeRecord(
        suite=config.suite,
        episode=config.episode or f"{scene.name}-{'run' if config.instruction else 'explore'}",
        scene=scene.name,
        method=config.method,
        trial=config.trial,
        seed=config.seed,
        success=success,
        targets_total=len(config.targets),
        targets_found=0,
        false_reports=0,
        path_length_m=round(result.path_length_m, 3),
        shortest_path_m=None,
        spl=0.0,
        time_s=round(result.time_s, 3),
        time_limit_s=config.time_limit_s,
        mtur=round(max_time_usage_ratio(success, result.time_s, config.time_limit_s), 4),
        failure_cause=result.failure_cause,
        reasoner_calls=0,
        wall_s=round(wall_s, 3),
        extra={
            "outcome": result.outcome.value,
            "instruction": config.instruction,
            "coverage": round(coverage, 4),
            "explored_area_m2": round(grid.explored_area_m2(), 2),
            "reachable_area_m2": round(reachable_area_m2(scene, grid, robot_radius_m), 2),
            "ticks": result.ticks,
            "tick_overruns": result.overruns,
            "robot": config.robot,
            "error": result.error,
        },
    )
