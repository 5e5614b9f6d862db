"""Run one mission in the built-in simulator: build the world, the memory, the tree; tick it;
write the run folder; return the episode record.

This is what ``vlnav run`` and the benchmark call. Everything the agent uses is built from the
robot's own observations; the scene's ground truth is used only after the run, for metrics.
"""

from __future__ import annotations

import logging
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from executive.episode import EpisodeRecord, max_time_usage_ratio
from executive.mission import MissionExecutive, MissionLimits, MissionOutcome, MissionResult, TickObserver
from executive.recording import RerunRecorder, save_map_png
from executive.run_folder import RunFolder, default_run_dir
from executive.terminal_view import TerminalView
from memory.occupancy import OccupancyGrid
from sim.metrics import exploration_coverage, reachable_area_m2
from sim.scenes import Scene, load_scene
from sim.simulation import Simulation
from skills.planning import PlannerParams, VisibilityGraphPlanner
from trees.context import MissionContext
from trees.keys import BlackboardKeys
from trees.policies import ClosestFrontierPolicy
from trees.subtrees.exploration import build_exploration

log = logging.getLogger(__name__)

EXPLORATION_METHODS = ("frontier",)
VIZ_MODES = ("terminal", "rerun", "none")


@dataclass(frozen=True)
class SimRunConfig:
    """One simulated run.

    Attributes:
        scene: built-in scene name or scene file path.
        method: the method name (DESIGN.md); exploration-only runs use ``frontier``.
        robot: robot profile name (``spot`` or ``rover``).
        seed: seed of the simulation and every seeded model in it.
        time_limit_s: mission deadline, simulated seconds.
        tick_hz: tick rate, Hz of simulated time.
        resolution_m: occupancy grid cell size, metres.
        viz: ``terminal`` (live tree view + recording), ``rerun`` (recording only) or ``none``.
        out: run folder; ``None`` makes ``runs/<timestamp>/``.
        cameras: render the profile's cameras (exploration needs only the LiDAR).
        suite, episode, trial: identifiers copied into the episode record.
    """

    scene: str
    method: str = "frontier"
    robot: str = "spot"
    seed: int = 0
    time_limit_s: float = 600.0
    tick_hz: float = 10.0
    resolution_m: float = 0.1
    viz: str = "terminal"
    out: Path | None = None
    cameras: bool = True
    suite: str = ""
    episode: str = ""
    trial: int = 0
    extra: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.viz not in VIZ_MODES:
            raise ValueError(f"viz must be one of {', '.join(VIZ_MODES)}, got {self.viz!r}")
        if self.method not in EXPLORATION_METHODS:
            raise ValueError(
                f"method {self.method!r} is not available yet; available: {', '.join(EXPLORATION_METHODS)}"
            )


@dataclass
class SimRunOutput:
    """What a simulated run produced: the record, the mission result and where it was written."""

    record: EpisodeRecord
    result: MissionResult
    run_dir: Path
    coverage: float
    explored_area_m2: float


def run_in_simulation(config: SimRunConfig) -> SimRunOutput:
    """Run the mission of ``config`` in the simulator and write its run folder."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    scene = load_scene(config.scene)
    run_dir = config.out or default_run_dir()
    wall0 = time.perf_counter()
    with (
        Simulation.create(scene, config.robot, config.seed, cameras=config.cameras) as sim,
        RunFolder(run_dir) as folder,
    ):
        radius = sim.profile.radius_m
        grid = OccupancyGrid.from_bounds(scene.bounds, config.resolution_m, margin_m=2.0)
        planner = VisibilityGraphPlanner(PlannerParams(robot_radius_m=radius, goal_snap_radius_m=0.5))
        observers: list[TickObserver] = []
        view: TerminalView | None = None
        if config.viz == "terminal":
            view = TerminalView(f"vlnav · {scene.name} · {config.method} · seed {config.seed}")
            observers.append(view)
        if config.viz in ("terminal", "rerun"):
            observers.append(RerunRecorder(folder.recording_path))

        def emit(event: str, /, **data: object) -> None:
            folder.event(sim.clock.now(), event, **data)
            if view is not None:
                view.note(sim.clock.now(), event, **data)

        ctx = MissionContext(
            robot=sim.robot,
            clock=sim.clock,
            grid=grid,
            planner=planner,
            keys=BlackboardKeys.for_mission(f"run{os.getpid()}_{config.seed}"),
            emit=emit,
            robot_radius_m=radius,
        )
        root = build_exploration(ctx, ClosestFrontierPolicy())
        executive = MissionExecutive(MissionLimits(time_limit_s=config.time_limit_s, tick_hz=config.tick_hz))
        executive.setup(ctx, root, observers)
        result = executive.run()
        coverage = exploration_coverage(scene, grid, radius)
        record = _episode_record(config, scene, result, coverage, grid, radius, time.perf_counter() - wall0)
        record.write(folder.episode_path)
        save_map_png(grid, result.trajectory, folder.path / "map.png")
    return SimRunOutput(record, result, run_dir, coverage, grid.explored_area_m2())


def _episode_record(
    config: SimRunConfig,
    scene: Scene,
    result: MissionResult,
    coverage: float,
    grid: OccupancyGrid,
    robot_radius_m: float,
    wall_s: float,
) -> EpisodeRecord:
    """The DESIGN.md episode record of an exploration run (no targets: success = exploration done)."""
    success = result.outcome == MissionOutcome.SUCCEEDED
    return EpisodeRecord(
        suite=config.suite,
        episode=config.episode or f"{scene.name}-explore",
        scene=scene.name,
        method=config.method,
        trial=config.trial,
        seed=config.seed,
        success=success,
        targets_total=0,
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
            "coverage": round(coverage, 4),
            "explored_area_m2": round(grid.explored_area_m2(), 2),
            "reachable_area_m2": round(reachable_area_m2(scene, grid, robot_radius_m), 2),
            "ticks": result.ticks,
            "tick_overruns": result.overruns,
            "robot": config.robot,
            "error": result.error,
        },
    )
