"""The mission executive: a tick loop on the injected clock around one behaviour tree.

Each tick: observe -> integrate the scan into the occupancy grid (fanning the update out to the
incremental consumers) -> tick the tree -> notify observers (live view, recording) -> sleep one
period on the mission clock. The loop ends when the tree succeeds or fails, the mission deadline
passes, or the mission is cancelled; in every case every running node is terminated (so leaves
cancel what they started) and the robot is stopped. An exception in a leaf becomes a FAILED
mission whose cause names the node's path; nothing recorded before it is lost.
"""

from __future__ import annotations

import enum
import logging
import math
import threading
import time
from dataclasses import dataclass, field
from typing import Protocol

import py_trees
from py_trees.common import Status

from executive.episode import FailureCause, exception_cause
from trees.base import LeafError
from trees.context import MissionContext
from trees.contract import check_blackboard_contract

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class MissionLimits:
    """Timing of a mission.

    Attributes:
        time_limit_s: mission deadline, seconds of mission time from the first tick.
        tick_hz: tick rate on the mission clock, Hz.
        overrun_warn_ms: a tick whose wall time exceeds this is logged as an overrun, ms.
    """

    time_limit_s: float = 600.0
    tick_hz: float = 10.0
    overrun_warn_ms: float = 100.0

    def __post_init__(self) -> None:
        if not (self.time_limit_s > 0 and math.isfinite(self.time_limit_s)):
            raise ValueError(f"time_limit_s must be a positive number of seconds, got {self.time_limit_s}")
        if not self.tick_hz > 0:
            raise ValueError(f"tick_hz must be > 0 Hz, got {self.tick_hz}")


class MissionOutcome(enum.Enum):
    """How a mission ended."""

    SUCCEEDED = "succeeded"
    FAILED = "failed"
    TIMED_OUT = "timed_out"
    CANCELLED = "cancelled"


@dataclass
class MissionResult:
    """What the loop measured.

    Attributes:
        outcome: how it ended.
        failure_cause: the DESIGN.md failure cause, ``None`` on success.
        time_s: mission time used, seconds.
        ticks: ticks run.
        path_length_m: distance the robot travelled (sum of pose displacements), metres.
        wall_s: wall-clock seconds of the loop.
        overruns: ticks whose wall time exceeded ``MissionLimits.overrun_warn_ms``.
        error: the exception message when a leaf raised.
    """

    outcome: MissionOutcome
    failure_cause: str | None
    time_s: float
    ticks: int
    path_length_m: float
    wall_s: float
    overruns: int = 0
    error: str | None = None
    tick_ms: list[float] = field(default_factory=list, repr=False)
    trajectory: list[tuple[float, float]] = field(default_factory=list, repr=False)


class TickObserver(Protocol):
    """Something that watches the mission tick by tick (live view, recorder)."""

    def on_tick(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> None:
        """Called after every tick, with the tree's statuses of that tick."""
        ...

    def close(self) -> None:
        """Called once when the mission ends."""
        ...


@dataclass(frozen=True)
class MissionVerdict:
    """A controller's decision to end the mission: the outcome and, unless it succeeded, why."""

    outcome: MissionOutcome
    failure_cause: str | None = None


class MissionController(Protocol):
    """Drives a mission above the tree: plans, swaps subtrees, decides when the mission is over.

    Without a controller the mission ends when the root succeeds or fails.
    """

    def start(self, tree: py_trees.trees.BehaviourTree, ctx: MissionContext) -> None:
        """Called once before the first tick (e.g. ask for the first plan)."""
        ...

    def after_tick(self, tree: py_trees.trees.BehaviourTree, ctx: MissionContext) -> MissionVerdict | None:
        """Called after every tick; a verdict ends the mission."""
        ...

    def shutdown(self) -> None:
        """Called once when the mission ends, whatever the reason (cancel pending work)."""
        ...


class MissionExecutive:
    """Runs one mission tree to completion on the mission clock.

    Construct with limits only (no I/O); :meth:`setup` binds the context (robot, clock, map,
    planner) and the tree; :meth:`run` ticks until the end; :meth:`cancel` may be called from
    another thread.
    """

    def __init__(self, limits: MissionLimits) -> None:
        self.limits = limits
        self._cancel = threading.Event()
        self._ctx: MissionContext | None = None
        self._tree: py_trees.trees.BehaviourTree | None = None
        self._observers: list[TickObserver] = []
        self._controller: MissionController | None = None

    def setup(
        self,
        ctx: MissionContext,
        root: py_trees.behaviour.Behaviour,
        observers: list[TickObserver] | None = None,
        controller: MissionController | None = None,
        provided_keys: tuple[str, ...] = (),
    ) -> None:
        """Bind the mission: checks the tree's blackboard contract, then sets every node up.

        Args:
            ctx: the mission context.
            root: the tree.
            observers: tick observers (views, recorders).
            controller: plans and swaps subtrees (see :class:`MissionController`).
            provided_keys: blackboard keys written from outside the tree (by the controller).
        """
        check_blackboard_contract(root, provided=provided_keys)
        self._controller = controller
        self._ctx = ctx
        self._tree = py_trees.trees.BehaviourTree(root)
        # py_trees enforces a setup timeout with SIGALRM, which only the main thread may use (a ROS
        # node runs missions on a worker thread).
        on_main = threading.current_thread() is threading.main_thread()
        self._tree.setup(timeout=15.0 if on_main else py_trees.common.Duration.INFINITE)
        self._observers = list(observers or [])

    def cancel(self) -> None:
        """Ask the loop to stop at the next tick (thread-safe)."""
        self._cancel.set()

    @property
    def root(self) -> py_trees.behaviour.Behaviour:
        """The tree's root (after :meth:`setup`)."""
        if self._tree is None:
            raise RuntimeError("MissionExecutive.setup() was not called")
        return self._tree.root

    def run(self) -> MissionResult:
        """Tick until the tree finishes, the deadline passes, or the mission is cancelled."""
        if self._ctx is None or self._tree is None:
            raise RuntimeError("MissionExecutive.setup() was not called")
        ctx, tree = self._ctx, self._tree
        period = 1.0 / self.limits.tick_hz
        t0 = ctx.clock.now()
        wall0 = time.perf_counter()
        ticks = 0
        travelled = 0.0
        last_xy: tuple[float, float] | None = None
        tick_ms: list[float] = []
        trajectory: list[tuple[float, float]] = []
        overruns = 0
        outcome: MissionOutcome | None = None
        cause: str | None = None
        error: str | None = None
        ctx.emit("mission_started", time_limit_s=self.limits.time_limit_s, tick_hz=self.limits.tick_hz)
        controller = self._controller
        try:
            if controller is not None:
                controller.start(tree, ctx)
            while outcome is None:
                if self._cancel.is_set():
                    outcome, cause = MissionOutcome.CANCELLED, FailureCause.CANCELLED.value
                    break
                if ctx.clock.now() - t0 >= self.limits.time_limit_s:
                    outcome, cause = MissionOutcome.TIMED_OUT, FailureCause.TIMEOUT.value
                    break
                tick_start = time.perf_counter()
                self._observe(ctx)
                pose = ctx.pose
                if last_xy is not None:
                    travelled += math.hypot(pose.x - last_xy[0], pose.y - last_xy[1])
                last_xy = (pose.x, pose.y)
                trajectory.append(last_xy)
                tree.tick()
                ticks += 1
                for observer in self._observers:
                    observer.on_tick(ticks, ctx, tree.root)
                elapsed_ms = (time.perf_counter() - tick_start) * 1000.0
                tick_ms.append(elapsed_ms)
                if elapsed_ms > self.limits.overrun_warn_ms:
                    overruns += 1
                    if overruns == 1 or overruns % 100 == 0:
                        log.warning(
                            "tick %d overran: %.1f ms > %.1f ms (%d overruns so far)",
                            ticks,
                            elapsed_ms,
                            self.limits.overrun_warn_ms,
                            overruns,
                        )
                if controller is not None:
                    verdict = controller.after_tick(tree, ctx)
                    if verdict is not None:
                        outcome, cause = verdict.outcome, verdict.failure_cause
                    else:
                        ctx.clock.sleep(period)
                    continue
                status = tree.root.status
                if status == Status.SUCCESS:
                    outcome = MissionOutcome.SUCCEEDED
                elif status == Status.FAILURE:
                    outcome = MissionOutcome.FAILED
                    # Without a controller the only failing root is a mission that found no way on.
                    cause = FailureCause.PLANNER_FAILURE.value
                else:
                    ctx.clock.sleep(period)
        except LeafError as exc:
            log.exception("leaf raised; mission fails")
            outcome, cause, error = MissionOutcome.FAILED, exception_cause(exc.node_path), str(exc)
        except Exception as exc:
            log.exception("executive raised; mission fails")
            outcome, cause, error = MissionOutcome.FAILED, exception_cause("executive"), repr(exc)
        finally:
            self._shutdown(ctx, tree)
        time_s = ctx.clock.now() - t0
        ctx.emit(
            "mission_ended", outcome=outcome.value, failure_cause=cause, time_s=round(time_s, 3), ticks=ticks
        )
        return MissionResult(
            outcome=outcome,
            failure_cause=None if outcome == MissionOutcome.SUCCEEDED else cause,
            time_s=time_s,
            ticks=ticks,
            path_length_m=travelled,
            wall_s=time.perf_counter() - wall0,
            overruns=overruns,
            error=error,
            tick_ms=tick_ms,
            trajectory=trajectory,
        )

    def _observe(self, ctx: MissionContext) -> None:
        """Take the latest observation and integrate its scan into the map."""
        obs = ctx.robot.observe()
        ctx.observation = obs
        if obs.cameras:
            ctx.eye_height_m = min(float(frame.position[2]) for frame in obs.cameras)
        update = ctx.grid.integrate_scan(obs.pose, obs.scan)
        ctx.map_updates.push(update, obs.pose)

    def _shutdown(self, ctx: MissionContext, tree: py_trees.trees.BehaviourTree) -> None:
        """Terminate every running node, stop the robot, close observers, clear the blackboard."""
        try:
            if self._controller is not None:
                self._controller.shutdown()
        except Exception:
            log.exception("controller failed to shut down")
        try:
            tree.root.stop(Status.INVALID)
        finally:
            ctx.robot.stop()
            for observer in self._observers:
                try:
                    observer.close()
                except Exception:
                    log.exception("observer failed to close")
            for key in ctx.keys.all():
                py_trees.blackboard.Blackboard.unset(key)
