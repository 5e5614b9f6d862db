"""The ``vlnav ros`` node: an instruction in, a mission on the robot's topics, status and displays out.

Topics (``docs/ros.md`` has the full table with QoS):

- in: ``/vlnav/instruction`` (std_msgs/String) starts a mission in a worker thread; the robot's
  odometry, scan source and cameras (:mod:`executive.ros.robot`); ``/clock`` under
  ``use_sim_time``; for VL-Nav missions ``/vlnav/detections`` or the simulator's object table
  (:mod:`executive.ros.vlnav_mission`).
- service: ``/vlnav/cancel`` (std_srvs/Trigger) cancels the running mission: the executive stops
  at its next tick, every running leaf is terminated and the robot gets a hold command.
- out: ``/vlnav/status`` (String JSON: state, mission, instruction, subtask, active leaf, targets
  found, outcome), ``/vlnav/tree`` (String, ``trees.display.tree_text`` with statuses),
  ``/vlnav/occupancy`` (nav_msgs/OccupancyGrid), ``/vlnav/frontiers`` and ``/vlnav/candidates``
  (visualization_msgs/MarkerArray), ``/vlnav/report`` (String JSON, per reported target and per
  mission), ``/vlnav/prompts`` (VL-Nav missions), and the robot's ``/way_point`` or
  ``/goal_pose`` and ``/vlnav/path``.

Which mission runs is a :data:`MissionFactory`, chosen by ``mission.kind``: ``vlnav`` (default)
is :class:`executive.ros.vlnav_mission.VlnavMissionFactory`, the task planner's plan for the
instruction executed as swapped subtask subtrees (semantic memory, detector and reasoner from the
parameters); ``exploration`` is :func:`exploration_mission`, the closest-frontier exploration of
the simulated runner whatever the instruction says. The instruction text is recorded in the
status, the report and the log.

``/vlnav/report`` carries one ``{"type": "target", ...}`` message per reported target as it is
reported, and one ``{"type": "mission", ...}`` message when the mission ends.

One mission runs at a time; an instruction that arrives while one runs is rejected (the status
says so): cancel first. The node's executor spins in its own thread, the mission in another,
so callbacks (cancel included) are served while the tree ticks.
"""

from __future__ import annotations

import itertools
import json
import logging
import math
import os
import threading
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import py_trees
import rclpy
from nav_msgs.msg import OccupancyGrid as OccupancyGridMsg
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from std_msgs.msg import String
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from executive.mission import (
    MissionController,
    MissionExecutive,
    MissionLimits,
    MissionOutcome,
    MissionResult,
    TickObserver,
)
from executive.ros import conversions as conv
from executive.ros import ensure_ros_environment, qos
from executive.ros.clock import RosClock
from executive.ros.params import NodeParams
from executive.ros.robot import RosRobot, StaleInputError, apply_map_state
from memory.occupancy import OccupancyGrid
from skills.planning import PlannerParams, VisibilityGraphPlanner
from trees.context import Goal, MissionContext
from trees.display import tree_text
from trees.keys import BlackboardKeys, peek
from trees.policies import ClosestFrontierPolicy
from trees.subtrees.exploration import build_exploration

log = logging.getLogger(__name__)

INSTRUCTION_TOPIC = "/vlnav/instruction"
CANCEL_SERVICE = "/vlnav/cancel"
STATUS_TOPIC = "/vlnav/status"
TREE_TOPIC = "/vlnav/tree"
OCCUPANCY_TOPIC = "/vlnav/occupancy"
FRONTIERS_TOPIC = "/vlnav/frontiers"
CANDIDATES_TOPIC = "/vlnav/candidates"
REPORT_TOPIC = "/vlnav/report"

_mission_numbers = itertools.count(1)


@dataclass(frozen=True)
class MissionTree:
    """What a mission factory returns: the tree and how to describe its progress.

    Attributes:
        root: the tree's root.
        subtask: the subtask being worked on, for the status (e.g. ``explore``, ``go_to umbrella``).
        targets_found: the targets reported so far (labels or object ids).
        candidates: goal candidates to draw, ``(x, y, label)`` in metres, map frame; ``None``
            draws the selected goal.
        controller: plans and swaps subtrees above the tree (``MissionExecutive.setup``), if any.
        provided_keys: blackboard keys written from outside the tree (by the controller).
        observers: extra tick observers of the mission (closed when it ends).
        target_reports: the targets reported so far, one JSON-ready dict each, in order; every
            new one is published on ``/vlnav/report`` (with ``mission_id`` and ``instruction``).
        details: extra fields for the final ``/vlnav/report`` message.
        close: releases what the factory started (worker threads), called once the mission ended.
    """

    root: py_trees.behaviour.Behaviour
    subtask: Callable[[], str]
    targets_found: Callable[[], list[str]]
    candidates: Callable[[], list[tuple[float, float, str]]] | None = None
    controller: MissionController | None = None
    provided_keys: tuple[str, ...] = ()
    observers: Sequence[TickObserver] = ()
    target_reports: Callable[[], list[dict[str, Any]]] | None = None
    details: Callable[[], dict[str, Any]] | None = None
    close: Callable[[], None] | None = None


MissionFactory = Callable[[MissionContext, str], MissionTree]


def exploration_mission(ctx: MissionContext, instruction: str) -> MissionTree:
    """The exploration mission of ``executive.runner`` for any instruction (the planner comes later)."""
    root = build_exploration(ctx, ClosestFrontierPolicy())
    return MissionTree(root=root, subtask=lambda: "explore", targets_found=list)


_original_tree_setup = py_trees.trees.BehaviourTree.setup


def _tree_setup_anywhere(
    self: py_trees.trees.BehaviourTree,
    timeout: float | py_trees.common.Duration = py_trees.common.Duration.INFINITE,
    visitor: py_trees.visitors.VisitorBase | None = None,
    **kwargs: Any,
) -> None:
    """``BehaviourTree.setup`` that drops its timeout off the main thread instead of raising."""
    if threading.current_thread() is not threading.main_thread():
        timeout = py_trees.common.Duration.INFINITE
    _original_tree_setup(self, timeout=timeout, visitor=visitor, **kwargs)


def allow_tree_setup_off_main_thread() -> None:
    """Let ``MissionExecutive.setup`` run on the node's mission worker thread (idempotent).

    ``MissionExecutive.setup`` asks py_trees for a 15 s setup timeout, which py_trees arms with a
    SIGALRM handler, and Python lets only the main thread install one: off the main thread the
    call raises ``ValueError``. This makes exactly those calls (and only those) run without the
    timeout; our leaves connect to nothing in ``setup`` (the context is injected), so nothing
    is lost. Remove it once ``MissionExecutive.setup`` skips the timeout off the main thread.
    """
    py_trees.trees.BehaviourTree.setup = _tree_setup_anywhere  # type: ignore[method-assign]


def mission_grid(params: NodeParams, first_pose_xy: tuple[float, float]) -> OccupancyGrid:
    """The mission map: ``mission.bounds`` (plus margin), or a ``map_size_m`` square centred on the robot."""
    m = params.mission
    if m.bounds is not None:
        return OccupancyGrid.from_bounds(m.bounds, m.resolution_m, margin_m=m.margin_m)
    half = 0.5 * m.map_size_m
    x, y = first_pose_xy
    return OccupancyGrid.from_bounds((x - half, y - half, x + half, y + half), m.resolution_m, margin_m=0.0)


class _MissionPublisher:
    """A ``TickObserver`` that publishes the status, tree, frontiers, candidates and map at their rates."""

    def __init__(self, owner: VlnavNode, tree: MissionTree, mission_id: str, instruction: str) -> None:
        self.owner = owner
        self.tree = tree
        self.mission_id = mission_id
        self.instruction = instruction
        self.reports_published = 0
        self._last_subtask: str | None = None
        self._next_status = -math.inf
        self._next_map = -math.inf

    def on_tick(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> None:
        now = ctx.clock.now()
        rates = self.owner.params.publish
        self.publish_reports()
        subtask = self.tree.subtask()
        # A new subtask is news: published at once, not at the next status period.
        if now >= self._next_status or subtask != self._last_subtask:
            self._next_status = now + 1.0 / rates.status_hz
            self.publish_status(ctx, root, tick)
        if now >= self._next_map:
            self._next_map = now + 1.0 / rates.map_hz
            self.owner.publish_map(ctx.grid, now)

    def publish_status(self, ctx: MissionContext, root: py_trees.behaviour.Behaviour, tick: int) -> None:
        owner, now, frame = self.owner, ctx.clock.now(), self.owner.params.robot.map_frame
        tip = root.tip()
        active = None if tip is None else {"name": tip.name, "feedback": tip.feedback_message}
        self._last_subtask = self.tree.subtask()
        owner.update_status(
            subtask=self._last_subtask, targets_found=self.tree.targets_found(), active=active, ticks=tick
        )
        owner.tree_pub.publish(String(data=tree_text(root)))
        targets = peek(ctx.keys.frontier_targets)
        points = getattr(targets, "points_xy", None)
        frontier_xy = np.zeros((0, 2)) if points is None else points
        owner.frontiers_pub.publish(conv.points_marker_array(frontier_xy, now, "frontiers", frame))
        owner.candidates_pub.publish(self._candidates(ctx, now, frame))

    def publish_reports(self) -> None:
        """Publish each target report not published yet on ``/vlnav/report``."""
        if self.tree.target_reports is None:
            return
        reports = self.tree.target_reports()
        new = reports[self.reports_published :]
        for report in new:
            message = {"mission_id": self.mission_id, "instruction": self.instruction, **report}
            self.owner.report_pub.publish(String(data=json.dumps(message)))
            log.info("mission %s: reported %s", self.mission_id, report.get("target", report))
        self.reports_published += len(new)
        if new:
            self.owner.update_status(targets_found=self.tree.targets_found())

    def _candidates(self, ctx: MissionContext, now: float, frame: str) -> MarkerArray:
        if self.tree.candidates is not None:
            items = self.tree.candidates()
        else:
            goal: Goal | None = peek(ctx.keys.goal)
            items = [] if goal is None else [(goal.xy[0], goal.xy[1], f"{goal.kind.value} {goal.score:.2f}")]
        xy = [(x, y) for x, y, _ in items]
        labels = [label for _, _, label in items]
        return conv.points_marker_array(xy, now, "candidates", frame, (0.9, 0.15, 0.8, 1.0), 0.3, labels)

    def close(self) -> None:
        """Nothing to release (the node owns the publishers)."""


class VlnavNode:
    """The vlnav ROS 2 node: robot I/O, mission worker, status and displays.

    Args:
        params: the node's parameters.
        factory: builds the mission tree for an instruction; ``None`` picks it by
            ``params.mission.kind`` (a :class:`~executive.ros.vlnav_mission.VlnavMissionFactory`,
            whose reasoner is built here, or :func:`exploration_mission`).
        context: the rclpy context (``None``: the default one, which must be initialised).

    Raises:
        executive.reasoners.backends.BackendConfigError: the configured reasoner cannot be built.

    Attributes:
        node: the rclpy node.
        robot: the robot over topics.
        last_result: the latest mission's result (``None`` until one ends).
    """

    def __init__(
        self,
        params: NodeParams,
        factory: MissionFactory | None = None,
        context: Context | None = None,
    ) -> None:
        ensure_ros_environment()
        allow_tree_setup_off_main_thread()
        self.params = params
        self.context = context
        self.node = rclpy.create_node(
            params.node_name,
            context=context,
            parameter_overrides=[Parameter("use_sim_time", Parameter.Type.BOOL, params.use_sim_time)],
        )
        try:
            self.factory = factory if factory is not None else self._default_factory()
        except Exception:
            self.node.destroy_node()
            raise
        self.robot = RosRobot(self.node, params.robot)
        self.status_pub = self.node.create_publisher(String, STATUS_TOPIC, qos.latched_state_qos())
        self.report_pub = self.node.create_publisher(String, REPORT_TOPIC, qos.report_qos())
        self.tree_pub = self.node.create_publisher(String, TREE_TOPIC, qos.display_qos())
        self.occupancy_pub = self.node.create_publisher(
            OccupancyGridMsg, OCCUPANCY_TOPIC, qos.latched_state_qos()
        )
        self.frontiers_pub = self.node.create_publisher(MarkerArray, FRONTIERS_TOPIC, qos.display_qos())
        self.candidates_pub = self.node.create_publisher(MarkerArray, CANDIDATES_TOPIC, qos.display_qos())
        self.node.create_subscription(String, INSTRUCTION_TOPIC, self._on_instruction, qos.operator_qos())
        self.node.create_service(Trigger, CANCEL_SERVICE, self._on_cancel)
        self._lock = threading.Lock()
        self._status: dict[str, Any] = {"state": "idle", "instruction": None, "mission_id": None}
        self._worker: threading.Thread | None = None
        self._executive: MissionExecutive | None = None
        self._clock: RosClock | None = None
        self._cancel = threading.Event()
        self.last_result: MissionResult | None = None
        self._executor = SingleThreadedExecutor(context=context)
        self._executor.add_node(self.node)
        self._spin_thread: threading.Thread | None = None
        self._publish_status()

    def _default_factory(self) -> MissionFactory:
        """The mission ``params.mission.kind`` names."""
        if self.params.mission.kind == "exploration":
            return exploration_mission
        from executive.ros.vlnav_mission import VlnavMissionFactory

        return VlnavMissionFactory(self.params, self.node)

    # ------------------------------------------------------------------ lifecycle
    def start(self) -> None:
        """Spin the node's executor in a background thread."""
        if self._spin_thread is None:
            self._spin_thread = threading.Thread(target=self._spin, name="vlnav-ros-spin", daemon=True)
            self._spin_thread.start()

    def _spin(self) -> None:
        try:
            self._executor.spin()
        except Exception:  # context shut down under us: nothing left to serve
            log.debug("executor stopped", exc_info=True)

    def close(self, timeout_s: float = 10.0) -> None:
        """Cancel any mission, wait for it (up to ``timeout_s``), stop spinning, destroy the node."""
        self.cancel()
        self.wait(timeout_s)
        self._executor.shutdown(timeout_sec=1.0)
        if self._spin_thread is not None:
            self._spin_thread.join(timeout=2.0)
        self.node.destroy_node()

    # ------------------------------------------------------------------ missions
    @property
    def busy(self) -> bool:
        """True while a mission worker runs."""
        with self._lock:
            return self._worker is not None and self._worker.is_alive()

    def start_mission(self, instruction: str) -> bool:
        """Start a mission for ``instruction`` in a worker thread; False (and a status note) if one runs."""
        with self._lock:
            if self._worker is not None and self._worker.is_alive():
                busy_id = self._status.get("mission_id")
                self._status["note"] = (
                    f"rejected instruction {instruction!r}: mission {busy_id} is running; cancel first"
                )
                rejected = True
            else:
                rejected = False
                mission_id = f"ros{os.getpid()}_{next(_mission_numbers)}"
                self._cancel.clear()
                self._executive, self._clock = None, None
                self._status = {
                    "state": "starting",
                    "mission_id": mission_id,
                    "instruction": instruction,
                    "subtask": None,
                    "active": None,
                    "targets_found": [],
                    "outcome": None,
                    "failure_cause": None,
                    "error": None,
                    "note": None,
                }
                self._worker = threading.Thread(
                    target=self._run_mission,
                    args=(mission_id, instruction),
                    name=f"vlnav-{mission_id}",
                    daemon=True,
                )
        if rejected:
            log.warning("instruction rejected while a mission runs: %r", instruction)
            self._publish_status()
            return False
        log.info("mission %s: instruction %r", mission_id, instruction)
        self._publish_status()
        self._worker.start()
        return True

    def cancel(self) -> bool:
        """Cancel the running mission (thread-safe); False when none runs."""
        with self._lock:
            running = self._worker is not None and self._worker.is_alive()
            executive, clock = self._executive, self._clock
            self._cancel.set()
        if executive is not None:
            executive.cancel()
        if clock is not None:
            clock.interrupt()
        return running

    def wait(self, timeout_s: float | None = None) -> bool:
        """Wait for the running mission to end; True when none runs any more."""
        with self._lock:
            worker = self._worker
        if worker is not None:
            worker.join(timeout_s)
            return not worker.is_alive()
        return True

    def status(self) -> dict[str, Any]:
        """A copy of the current status (what ``/vlnav/status`` carries)."""
        with self._lock:
            return dict(self._status)

    def update_status(self, **fields: Any) -> None:
        """Merge ``fields`` into the status and publish it."""
        with self._lock:
            self._status.update(fields)
        self._publish_status()

    def publish_map(self, grid: OccupancyGrid, t: float) -> None:
        """Publish the mission map on ``/vlnav/occupancy``."""
        self.occupancy_pub.publish(conv.occupancy_to_msg(grid, t, self.params.robot.map_frame))

    def _publish_status(self) -> None:
        with self._lock:
            payload = dict(self._status)
        payload["stamp"] = round(self.node.get_clock().now().nanoseconds * 1e-9, 3)
        self.status_pub.publish(String(data=json.dumps(payload)))

    # ------------------------------------------------------------------ callbacks
    def _on_instruction(self, msg: String) -> None:
        self.start_mission(msg.data.strip())

    def _on_cancel(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        with self._lock:
            mission_id = self._status.get("mission_id")
        if self.cancel():
            response.success, response.message = True, f"cancelling mission {mission_id}"
        else:
            response.success, response.message = False, "no mission is running"
        log.info("cancel requested: %s", response.message)
        return response

    # ------------------------------------------------------------------ the worker
    def _run_mission(self, mission_id: str, instruction: str) -> None:
        """Wait for inputs, build the context and tree, run the executive, publish the report."""
        events: Counter[str] = Counter()
        ctx: MissionContext | None = None
        result: MissionResult | None = None
        error: str | None = None
        observer: _MissionPublisher | None = None
        try:
            self.robot.reset()
            clock = RosClock(self.node, self.params.clock)
            with self._lock:
                self._clock = clock
            if self.params.use_sim_time and not clock.wait_until_started(self.params.robot.startup_timeout_s):
                raise StaleInputError("clock", "/clock", None, self.params.robot.startup_timeout_s)
            self.robot.wait_for_inputs(self.params.robot.startup_timeout_s, self._cancel)
            ctx, executive, observer = self._build(mission_id, instruction, clock, events)
            with self._lock:
                self._executive = executive
            if self._cancel.is_set():
                executive.cancel()
            self.update_status(state="running", subtask=observer.tree.subtask())
            result = executive.run()
            observer.publish_reports()
            observer.publish_status(ctx, executive.root, result.ticks)
            self.publish_map(ctx.grid, clock.now())
        except StaleInputError as exc:
            error = str(exc)
        except Exception as exc:  # a mission that cannot start must still end with a status
            log.exception("mission %s could not run", mission_id)
            error = repr(exc)
        finally:
            tree = None if observer is None else observer.tree
            details: dict[str, Any] = {}
            if tree is not None and tree.details is not None:
                try:
                    details = tree.details()
                except Exception:
                    log.exception("mission %s: could not collect the report details", mission_id)
            self._finish(mission_id, instruction, ctx, result, error, events, details)
            if tree is not None and tree.close is not None:
                tree.close()

    def _build(
        self, mission_id: str, instruction: str, clock: RosClock, events: Counter[str]
    ) -> tuple[MissionContext, MissionExecutive, _MissionPublisher]:
        m = self.params.mission
        pose = self.robot.latest_pose
        assert pose is not None  # wait_for_inputs guarantees it
        grid = mission_grid(self.params, (pose.x, pose.y))
        planner = VisibilityGraphPlanner(
            PlannerParams(robot_radius_m=m.robot_radius_m, goal_snap_radius_m=0.5)
        )

        def emit(event: str, /, **data: object) -> None:
            events[event] += 1
            log.info("mission %s: %s %s", mission_id, event, data)

        ctx = MissionContext(
            robot=self.robot,
            clock=clock,
            grid=grid,
            planner=planner,
            keys=BlackboardKeys.for_mission(mission_id),
            emit=emit,
            robot_radius_m=m.robot_radius_m,
        )
        if self.params.robot.scan_source == "map":
            self.robot.set_map_consumer(lambda received: self._merge_map(ctx, received))
        tree = self.factory(ctx, instruction)
        executive = MissionExecutive(MissionLimits(time_limit_s=m.time_limit_s, tick_hz=m.tick_hz))
        observer = _MissionPublisher(self, tree, mission_id, instruction)
        try:
            executive.setup(
                ctx,
                tree.root,
                [observer, *tree.observers],
                tree.controller,
                provided_keys=tree.provided_keys,
            )
        except Exception:
            if tree.close is not None:
                tree.close()
            raise
        return ctx, executive, observer

    def _merge_map(self, ctx: MissionContext, received: conv.ReceivedMap) -> None:
        """Merge a received ``/map`` into the mission map and hand the change to the map consumers."""
        grid = ctx.grid
        update = apply_map_state(grid, conv.resample_map(received, grid.shape, grid.resolution, grid.origin))
        pose = self.robot.latest_pose
        if not update.is_empty and pose is not None:
            ctx.map_updates.push(update, pose)

    def _finish(
        self,
        mission_id: str,
        instruction: str,
        ctx: MissionContext | None,
        result: MissionResult | None,
        error: str | None,
        events: Counter[str],
        details: dict[str, Any] | None = None,
    ) -> None:
        """Publish the final status and the report; a mission that never ran is failed or cancelled."""
        if result is not None:
            outcome, cause = result.outcome.value, result.failure_cause
            error = error or result.error
        elif self._cancel.is_set():
            outcome, cause, error = MissionOutcome.CANCELLED.value, "cancelled", None
        else:
            outcome, cause = MissionOutcome.FAILED.value, "exception:startup"
        halted = self.robot.halt_error
        if halted is not None and outcome == MissionOutcome.FAILED.value:
            error = str(halted)
        status = self.status()
        report = {
            "type": "mission",
            "mission_id": mission_id,
            "instruction": instruction,
            "outcome": outcome,
            "success": outcome == MissionOutcome.SUCCEEDED.value,
            "failure_cause": cause,
            "error": error,
            "time_s": None if result is None else round(result.time_s, 3),
            "wall_s": None if result is None else round(result.wall_s, 3),
            "ticks": 0 if result is None else result.ticks,
            "tick_overruns": 0 if result is None else result.overruns,
            "path_length_m": 0.0 if result is None else round(result.path_length_m, 3),
            "explored_area_m2": None if ctx is None else round(ctx.grid.explored_area_m2(), 2),
            "targets_found": status.get("targets_found", []),
            "waypoints_sent": self.robot.waypoints_sent,
            "events": dict(events),
            **(details or {}),
        }
        with self._lock:
            self.last_result = result
            self._executive = None
        self.update_status(state=outcome, outcome=outcome, failure_cause=cause, error=error, active=None)
        self.report_pub.publish(String(data=json.dumps(report)))
        log.info("mission %s ended: %s%s", mission_id, outcome, f" ({error})" if error else "")
        self.robot.set_map_consumer(None)
