"""The plan controller: runs the task planner beside the tree and swaps subtask subtrees.

Lifecycle (paper section 3.1.2): the first plan is asked for at start; the robot explores while
the planner thinks; each plan's first subtask is compiled (``explore`` -> ``build_search``,
``go_to`` -> ``build_go_to``) and swapped into the mission root's slot; when that subtree succeeds
or fails the planner replans on the updated memory (asynchronously, in the worker) and the next
subtree replaces it. The mission succeeds when every target is reported.

Reasoner answers never block a tick. In simulation (``sim_latency_s`` set) an answer is applied
exactly ``sim_latency_s`` mission seconds after the call — waiting for the worker if it is slower —
so that a run is reproducible whatever the wall-clock speed of the model.

Per-target time budgets (``ControllerParams.target_budgets_s``, from a mission file): a target
still unreported when its budget runs out is *given up*: a ``target_given_up`` event is emitted,
a running subtask that serves only given-up targets is preempted (and replanned), later plans are
compiled without the work for given-up targets, and the mission goes on with the others. It ends
when every target is reported or given up: FAILED with cause ``timeout`` if any was given up.

A candidate the robot fails to plan to, find a view of or report ``max_go_to_failures`` times
for one target is rejected for that target (a ``candidate_dropped`` event): the planner then
explores on instead of sending the robot back to the same node until the deadline.
"""

from __future__ import annotations

import concurrent.futures
import logging
from collections.abc import Callable, Collection, Sequence
from concurrent.futures import Executor, Future
from dataclasses import dataclass
from typing import Any, Literal

import py_trees
from py_trees.common import Status

from executive.episode import FailureCause
from executive.methods import MethodSpec
from executive.mission import MissionOutcome, MissionVerdict
from executive.plan import (
    ExploreTask,
    GoToTask,
    MemorySummary,
    Plan,
    Subtask,
    SubtaskEvent,
    Target,
    normalise_name,
    objects_for_target,
)
from executive.planner import TaskPlanner
from executive.reasoners.protocol import Candidate
from memory.scene_graph import ObjectNode, ObjectStatus
from skills.verification import CandidateView, TargetLike
from trees.actions.hold_position import HoldPosition
from trees.actions.select_frontier_goal import FrontierPolicy
from trees.actions.verify_target import ConfirmParams, VerifyTargetParams
from trees.context import MissionContext
from trees.contract import check_blackboard_contract
from trees.subtrees.exploration import build_search
from trees.subtrees.go_to import build_go_to
from trees.subtrees.mission import swap_subtask

log = logging.getLogger(__name__)

_NODE_FAILURES = ("ComputePathToGoal", "SelectApproachGoal", "ReportTarget")
"""The go_to steps whose failure counts against the node (``max_go_to_failures``): no path to it,
no place to see it from, no report from where the robot got. A path found blocked on the way
(``IsPathClear``) or a stuck robot (``FollowPath``, with its own recovery) does not."""

# Mission times are float sums of tick periods (ten 0.1 s ticks make 0.9999999999999999 s): a
# shortfall this small is rounding, not time still to wait, seconds.
_TIME_EPS_S = 1e-9


@dataclass(frozen=True)
class ControllerParams:
    """Timing of the planner calls.

    Attributes:
        sim_latency_s: apply each answer this many mission seconds after the call (simulation);
            ``None`` applies answers as soon as they arrive (a real robot).
        wait_timeout_s: wall seconds to wait for a late answer before the call counts as failed.
        max_replans: a mission that replans more often is stuck in a loop and fails
            (``reasoner_failure``) rather than spinning until its deadline.
        exhausted_holds: when exploration is exhausted with targets missing, hold still this many
            times (``hold_s`` each, so every camera looks around) before the mission fails.
        hold_s: one such hold, mission seconds.
        target_budgets_s: per-target time budgets, ``(name, seconds)`` pairs: a plan target whose
            name or one of whose prompts is ``name`` (case- and space-insensitive) and that is not
            reported ``seconds`` of mission time after the start is given up (module docstring).
        max_go_to_failures: a candidate whose ``go_to`` for one target failed this many times
            at a step that concerns the node (no path to it, no view of it, no report: see
            ``_NODE_FAILURES``) is rejected for that target, so the planner moves on instead of
            sending the robot back to it until the deadline.
        max_go_to_attempts: ... and one whose ``go_to`` failed this many times for any reason
            (paths found blocked on the way included; default 10).
    """

    sim_latency_s: float | None = 1.0
    wait_timeout_s: float = 120.0
    max_replans: int = 200
    exhausted_holds: int = 2
    hold_s: float = 3.0
    target_budgets_s: tuple[tuple[str, float], ...] = ()
    max_go_to_failures: int = 3
    max_go_to_attempts: int = 10


class PlannerVerifier:
    """The go-to leaves' verifier: the task planner's (recorded, validated) ``verify``."""

    def __init__(self, planner: TaskPlanner) -> None:
        self.planner = planner

    def __call__(self, target: TargetLike, views: Sequence[CandidateView]) -> Any:
        """Ask the planner which view is ``target`` (``target`` is a plan ``Target``)."""
        if not isinstance(target, Target):
            raise TypeError(f"the planner verifies plan targets, got {type(target).__name__}")
        candidates = [
            Candidate(
                node_id=v.node_id,
                label=v.label,
                caption=v.caption,
                confidence=min(1.0, max(0.0, v.confidence)),
                neighbours=list(v.neighbours),
                image_path=v.image_path,
            )
            for v in views
        ]
        return self.planner.verify(target, candidates)


class PlanController:
    """Drives one mission with a plan (a ``MissionController``; see the module docstring).

    Args:
        instruction: the operator's instruction.
        planner: the task planner (its reasoner decides the method's targets).
        method: the method's settings.
        ctx: the mission context (with semantic memory and worker).
        slot: the mission root's subtask slot.
        policy: the method's frontier policy (one per mission, so hysteresis carries over).
        worker: runs the planner calls.
        params: timing.
    """

    def __init__(
        self,
        instruction: str,
        planner: TaskPlanner,
        method: MethodSpec,
        ctx: MissionContext,
        slot: py_trees.composites.Sequence,
        policy: FrontierPolicy,
        worker: Executor,
        params: ControllerParams | None = None,
    ) -> None:
        self.instruction = instruction
        self.planner = planner
        self.method = method
        self.ctx = ctx
        self.slot = slot
        self.policy = policy
        self.worker = worker
        self.params = params or ControllerParams()
        self.verifier = PlannerVerifier(planner)
        self.plan: Plan | None = None
        self.subtask: Subtask | None = None
        self.replans = 0
        self.swaps = 0
        self._pending: Future[Plan] | None = None
        self._pending_kind = ""
        self._pending_t = 0.0
        self._explore_failed = False
        self._exhausted_holds = 0
        self.given_up: dict[str, float] = {}
        """Given-up target name -> mission seconds after the start when it was given up."""
        self.unmatched_budgets: list[str] = []
        """Budget names that matched no target of the first plan."""
        self.go_to_failures: dict[tuple[str, str], int] = {}
        """``(target, node id)`` -> ``go_to`` subtasks failed at a step about the node so far."""
        self.go_to_attempts_failed: dict[tuple[str, str], int] = {}
        """``(target, node id)`` -> ``go_to`` subtasks failed for any reason so far."""
        self._t0 = 0.0
        # candidate_for runs every tick: the planner's view (without the explored share) is kept
        # while the plan and every scene-graph node are the same objects (nodes are frozen and
        # replaced on each change, room edges with them), see _planner_view.
        self._view_key: tuple[object, ...] = ()
        self._view: MemorySummary | None = None

    # --- MissionController -------------------------------------------------------------------

    def start(self, tree: py_trees.trees.BehaviourTree, ctx: MissionContext) -> None:
        """Ask for the first plan; keep exploring meanwhile."""
        self._t0 = ctx.clock.now()
        self._write(ctx.keys.prompts, [])
        self._submit("first_plan", self.planner.first_plan, self.instruction, self.memory_summary())

    def after_tick(self, tree: py_trees.trees.BehaviourTree, ctx: MissionContext) -> MissionVerdict | None:
        """Apply a ready plan, or replan when the current subtask has finished (or was given up)."""
        if self.plan is not None:
            self._check_budgets()
            verdict = self._finished()
            if verdict is not None:
                return verdict
        if self._pending is not None:
            return self._collect()
        current = self.slot.children[0]
        ended = current.status in (Status.SUCCESS, Status.FAILURE)
        given_up = not ended and self.subtask is not None and self._serves_only_given_up(self.subtask)
        if self.subtask is not None and (ended or given_up):
            outcome: Literal["succeeded", "failed"] = (
                "succeeded" if current.status == Status.SUCCESS else "failed"
            )
            self._explore_failed = isinstance(self.subtask, ExploreTask) and ended and outcome == "failed"
            reason = "the time budget of its targets ran out" if given_up else _deepest_feedback(current)
            event = SubtaskEvent(subtask=self.subtask, outcome=outcome, reason=reason[:500])
            ctx.emit("subtask_ended", kind=self.subtask.kind, outcome=outcome, reason=reason)
            if isinstance(self.subtask, GoToTask) and ended and outcome == "failed":
                self._count_go_to_failure(self.subtask, reason)
            if self.replans >= self.params.max_replans:
                ctx.emit("replan_limit", replans=self.replans)
                return MissionVerdict(MissionOutcome.FAILED, "reasoner_failure")
            self._submit("replan", self.planner.replan, event, self.memory_summary())
            self._install(build_search(ctx, self.policy, [], name="ExploreWhilePlanning"), None)
        return None

    def shutdown(self) -> None:
        """Drop the pending call (its answer is no longer wanted)."""
        if self._pending is not None:
            self._pending.cancel()
            self._pending = None

    # --- memory as the planner sees it -------------------------------------------------------

    def ready(self, node: ObjectNode) -> bool:
        """Whether a node is evidence enough to go and verify it (seen close up, or strong)."""
        c = self.method.candidate
        if node.caption or not c.need_caption:
            return node.confidence >= c.min_confidence
        return node.confidence >= c.strong_confidence

    def memory_summary(self, with_explored: bool = True) -> MemorySummary:
        """The scene graph as the planner reads it: decided nodes, and candidates that are ready.

        ``with_explored=False`` leaves ``explored_fraction`` at 0 (a pass over the whole grid
        that only the reasoner's prompt reads; :meth:`candidate_for` runs every tick).
        """
        semantic = self.ctx.need_semantic()
        targets = {t.name: list(t.prompts) for t in self.plan.targets} if self.plan else None
        explored = self._explored_fraction() if with_explored else None
        summary = semantic.graph.summary(targets=targets, explored_fraction=explored)
        nodes = {n.node_id: n for n in semantic.graph.objects()}
        objects = []
        for obj in summary["objects"]:
            node = nodes[obj["node_id"]]
            if (
                obj["status"] == "rejected"
                and obj["target"] is not None
                and obj["target"] not in node.rejected_for
            ):
                # Rejected as a look-alike of another target only: still a candidate for its own.
                obj = {**obj, "status": "candidate"}
            if obj["status"] == "candidate" and not self.ready(node):
                continue
            objects.append(obj)
        summary["objects"] = objects
        return MemorySummary.model_validate(summary)

    def _planner_view(self) -> MemorySummary:
        """``memory_summary(with_explored=False)``, rebuilt only when the plan or a node changed.

        The summary reads nothing but the plan's targets and the graph's object and room nodes
        (fields, and the room edges that change with them); the key holds those objects
        themselves, so an identity match is a match of state.
        """
        graph = self.ctx.need_semantic().graph
        key = (self.plan, *graph.objects(), *graph.rooms())
        kept, old = self._view, self._view_key
        if kept is None or len(key) != len(old) or any(a is not b for a, b in zip(key, old, strict=True)):
            kept = self._view = self.memory_summary(with_explored=False)
            self._view_key = key
        return kept

    def candidate_for(self, targets: Sequence[TargetLike]) -> str | None:
        """A ready candidate (or verified node) for one of ``targets`` as the planner sees memory."""
        summary = self._planner_view()
        for target in targets:
            if not isinstance(target, Target):
                continue
            for obj in objects_for_target(target, summary):
                if obj.status in ("candidate", "verified"):
                    return f"{target.name}: {obj.label} ({obj.node_id}, {obj.confidence:.2f})"
        return None

    # --- internals ---------------------------------------------------------------------------

    def _submit(self, kind: str, fn: Callable[..., Plan], *args: Any) -> None:
        self._pending = self.worker.submit(fn, *args)
        self._pending_kind = kind
        self._pending_t = self.ctx.clock.now()
        if kind == "replan":
            self.replans += 1

    def _collect(self) -> MissionVerdict | None:
        assert self._pending is not None
        latency = self.params.sim_latency_s
        if latency is not None:
            if self.ctx.clock.now() - self._pending_t < latency - _TIME_EPS_S:
                return None
            concurrent.futures.wait([self._pending], timeout=self.params.wait_timeout_s)
        if not self._pending.done():
            if latency is None:
                return None
            self._pending.cancel()
            self._pending = None
            self.ctx.emit("planner_timeout", call=self._pending_kind)
            return MissionVerdict(MissionOutcome.FAILED, "reasoner_failure")
        future, self._pending = self._pending, None
        try:
            plan = future.result()
        except Exception as exc:
            log.exception("planner call %s failed", self._pending_kind)
            self.ctx.emit("planner_failed", call=self._pending_kind, error=repr(exc))
            return MissionVerdict(MissionOutcome.FAILED, "reasoner_failure")
        return self._apply(plan)

    def _apply(self, plan: Plan) -> MissionVerdict | None:
        self.plan = plan
        self.ctx.emit(
            "plan",
            call=self._pending_kind,
            targets=[t.name for t in plan.targets],
            subtasks=[_describe(s) for s in plan.subtasks],
            done=plan.done,
            reasoning=plan.reasoning,
        )
        if self.params.target_budgets_s and self._pending_kind == "first_plan":
            self._note_unmatched_budgets(plan)
        verdict = self._finished()
        if verdict is not None:
            return verdict
        subtasks = drop_given_up(plan, self.given_up)
        outstanding = self._outstanding()
        if not subtasks and self.given_up and outstanding:
            # The plan only had work for given-up targets: look for the others.
            subtasks = [
                ExploreTask(
                    prompts=list(dict.fromkeys(p for t in outstanding for p in t.prompts)),
                    for_targets=[t.name for t in outstanding],
                )
            ]
        if not subtasks:
            return MissionVerdict(MissionOutcome.FAILED, None)
        first = subtasks[0]
        if self._explore_failed and isinstance(first, ExploreTask):
            if self._exhausted_holds >= self.params.exhausted_holds:
                # Exploration is exhausted and the plan has nothing else: nowhere left to look.
                self.ctx.emit("exploration_exhausted", targets=first.for_targets)
                return MissionVerdict(MissionOutcome.FAILED, None)
            # The map is done (the LiDAR sees far): hold so every camera has had a look — their
            # detections become instance points to approach — before giving up.
            self._exhausted_holds += 1
            self._install(HoldPosition(self.ctx, self.params.hold_s, name="LookAround"), first)
            return None
        self._write(self.ctx.keys.prompts, list(dict.fromkeys(p for t in outstanding for p in t.prompts)))
        self._install(self._compile(first, plan), first)
        return None

    def _compile(self, subtask: Subtask, plan: Plan) -> py_trees.behaviour.Behaviour:
        if isinstance(subtask, GoToTask):
            params = VerifyTargetParams(sim_latency_s=self.params.sim_latency_s)
            confirm = ConfirmParams() if self.method.close_look else ConfirmParams(caption_wait_s=0.0)
            return build_go_to(
                self.ctx,
                plan.target(subtask.target),
                self.verifier,
                params,
                ready=self.ready,
                confirm=confirm,
            )
        targets = [plan.target(name) for name in subtask.for_targets]
        return build_search(self.ctx, self.policy, targets, self.method.candidate, check=self.candidate_for)

    def _install(self, subtree: py_trees.behaviour.Behaviour, subtask: Subtask | None) -> None:
        old = self.slot.children[0].name
        swap_subtask(self.slot, subtree)
        root: py_trees.behaviour.Behaviour = self.slot
        while root.parent is not None:
            root = root.parent
        check_blackboard_contract(root, provided=(self.ctx.keys.prompts,))
        self.subtask = subtask
        self.swaps += 1
        self._write(self.ctx.keys.subtask, subtask)
        self.ctx.emit("subtree_swapped", old=old, new=subtree.name)

    def _count_go_to_failure(self, subtask: GoToTask, reason: str) -> None:
        """Count a failed ``go_to``; at the limit reject its node for that target (module docstring)."""
        key = (subtask.target, subtask.node_id)
        attempts = self.go_to_attempts_failed.get(key, 0) + 1
        self.go_to_attempts_failed[key] = attempts
        failures = self.go_to_failures.get(key, 0)
        if reason.startswith(_NODE_FAILURES):
            failures += 1
            self.go_to_failures[key] = failures
        # A path blocked by what the robot just mapped says little about the node; only many of
        # them in a row (the same approach failing again and again) give it up.
        if failures < self.params.max_go_to_failures and attempts < self.params.max_go_to_attempts:
            return
        graph = self.ctx.need_semantic().graph
        try:
            node = graph.object(subtask.node_id)
        except KeyError:
            return
        if node.status == ObjectStatus.REPORTED or subtask.target in node.rejected_for:
            return
        graph.set_status(subtask.node_id, ObjectStatus.REJECTED, target=subtask.target)
        self.ctx.emit(
            "candidate_dropped",
            target=subtask.target,
            node=subtask.node_id,
            failures=failures,
            attempts=attempts,
            reason=reason[:200],
        )

    def _outstanding(self) -> list[Target]:
        """The plan's targets neither reported nor given up."""
        assert self.plan is not None
        reported = self.ctx.need_semantic().reported_targets()
        return [t for t in self.plan.targets if t.name not in reported and t.name not in self.given_up]

    def _finished(self) -> MissionVerdict | None:
        """The verdict once every target is reported or given up, else None."""
        if self._outstanding():
            return None
        if self.given_up:
            return MissionVerdict(MissionOutcome.FAILED, FailureCause.TIMEOUT.value)
        return MissionVerdict(MissionOutcome.SUCCEEDED)

    def _check_budgets(self) -> None:
        """Give up every outstanding target whose time budget has run out."""
        budgets = self.params.target_budgets_s
        if not budgets:
            return
        elapsed = self.ctx.clock.now() - self._t0
        for target in self._outstanding():
            budget = budget_for(target, budgets)
            if budget is not None and elapsed >= budget - _TIME_EPS_S:
                self.given_up[target.name] = round(elapsed, 3)
                self.ctx.emit(
                    "target_given_up", target=target.name, budget_s=budget, after_s=round(elapsed, 3)
                )

    def _serves_only_given_up(self, subtask: Subtask) -> bool:
        gone = {normalise_name(name) for name in self.given_up}
        if isinstance(subtask, GoToTask):
            return normalise_name(subtask.target) in gone
        return all(normalise_name(name) in gone for name in subtask.for_targets)

    def _note_unmatched_budgets(self, plan: Plan) -> None:
        for name, budget in self.params.target_budgets_s:
            probe = [(name, budget)]
            if not any(budget_for(target, probe) is not None for target in plan.targets):
                self.unmatched_budgets.append(name)
                self.ctx.emit("target_budget_unmatched", name=name, targets=[t.name for t in plan.targets])

    def _explored_fraction(self) -> float:
        grid = self.ctx.grid
        return float((grid.state != -1).mean())

    @staticmethod
    def _write(key: str, value: object) -> None:
        py_trees.blackboard.Blackboard.set(key, value)


def budget_for(target: Target, budgets: Sequence[tuple[str, float]]) -> float | None:
    """The time budget (seconds) of ``target``: the first budget naming it or one of its prompts."""
    names = {normalise_name(target.name), *(normalise_name(p) for p in target.prompts)}
    for name, seconds in budgets:
        if normalise_name(name) in names:
            return seconds
    return None


def drop_given_up(plan: Plan, given_up: Collection[str]) -> list[Subtask]:
    """``plan.subtasks`` without the work for the ``given_up`` targets (names, case-insensitive).

    A ``go_to`` for a given-up target is dropped; an ``explore`` loses the given-up targets from
    ``for_targets`` (dropped when none is left) and the prompts only they use (it keeps its
    targets' own prompts when nothing else is left).
    """
    gone = {normalise_name(name) for name in given_up}
    if not gone:
        return list(plan.subtasks)
    kept = [t for t in plan.targets if normalise_name(t.name) not in gone]
    kept_prompts = {normalise_name(p) for t in kept for p in t.prompts}
    gone_prompts = {
        normalise_name(p) for t in plan.targets if normalise_name(t.name) in gone for p in t.prompts
    } - kept_prompts
    subtasks: list[Subtask] = []
    for subtask in plan.subtasks:
        if isinstance(subtask, GoToTask):
            if normalise_name(subtask.target) not in gone:
                subtasks.append(subtask)
            continue
        for_targets = [name for name in subtask.for_targets if normalise_name(name) not in gone]
        if not for_targets:
            continue
        prompts = [p for p in subtask.prompts if normalise_name(p) not in gone_prompts]
        if not prompts:
            prompts = list(dict.fromkeys(p for name in for_targets for p in plan.target(name).prompts))
        subtasks.append(ExploreTask(prompts=prompts, for_targets=for_targets, room_hint=subtask.room_hint))
    return subtasks


def _describe(subtask: Subtask) -> str:
    if isinstance(subtask, GoToTask):
        return f"go_to({subtask.target}, {subtask.node_id})"
    return f"explore({', '.join(subtask.prompts)} for {', '.join(subtask.for_targets)})"


def _deepest_feedback(node: py_trees.behaviour.Behaviour) -> str:
    """The feedback of the last failed/succeeded leaf under ``node`` (why the subtask ended)."""
    message = node.feedback_message
    for child in node.iterate():
        if not child.children and child.status in (Status.FAILURE, Status.SUCCESS) and child.feedback_message:
            message = f"{child.name}: {child.feedback_message}"
    return message
