"""The ``oracle`` method's "reasoner": it knows the targets and where they are — the upper bound.

The benchmark gives it the episode's ground-truth targets and, for each, the instance on the
shortest tour (``sim.judge.shortest_tour``), already placed in the scene graph as a known object
node (``SceneGraph.add_known_object``). It never explores on purpose: its plans are ``go_to``
subtasks along the tour, in tour order, and its verification always picks the known node. What
still limits it is real: planning through a map it has not seen yet, driving, and the time limit.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from executive.plan import (
    GoToTask,
    MemorySummary,
    Plan,
    Subtask,
    SubtaskEvent,
    Target,
    is_satisfied,
)
from executive.reasoners.protocol import Candidate, ReasonerError, Verification
from executive.reasoners.symbolic import next_subtasks


@dataclass(frozen=True)
class OracleStop:
    """One target as the oracle knows it.

    Attributes:
        target: the episode's target name (what a report must name).
        label: the object's label (the detector prompt).
        node_id: the scene-graph node of the known instance.
    """

    target: str
    label: str
    node_id: str


class OracleReasoner:
    """Plans along known stops and verifies the known nodes (a ``Reasoner``).

    Args:
        stops: the targets in visiting order, each with its known node.

    Raises:
        ValueError: no stops, or two stops for one target.
    """

    def __init__(self, stops: Sequence[OracleStop]) -> None:
        if not stops:
            raise ValueError("OracleReasoner needs at least one stop")
        names = [stop.target for stop in stops]
        if len(set(names)) != len(names):
            raise ValueError(f"OracleReasoner: a target appears twice among {names}")
        self.stops = tuple(stops)
        self._by_target = {stop.target: stop for stop in self.stops}

    def targets(self) -> list[Target]:
        """The plan's targets, in tour order, each prompted by its object's label."""
        return [Target(name=stop.target, need="oracle", prompts=[stop.label]) for stop in self.stops]

    def decompose(self, instruction: str, memory: MemorySummary, *, feedback: str | None = None) -> Plan:
        """The tour from the start: one ``go_to`` per target (the instruction is not read)."""
        return self._plan(self.targets(), memory)

    def replan(
        self,
        instruction: str,
        plan: Plan,
        memory: MemorySummary,
        event: SubtaskEvent,
        *,
        feedback: str | None = None,
    ) -> Plan:
        """The rest of the tour: the targets not yet reported, in tour order."""
        return self._plan(plan.targets, memory)

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """The known node when it is among ``candidates``; else none (nothing else is the target)."""
        stop = self._by_target.get(target.name)
        known = stop.node_id if stop is not None else None
        scores = {c.node_id: 1.0 if c.node_id == known else 0.0 for c in candidates}
        if known is None or known not in scores:
            return Verification(node_id=None, scores=scores, reason="the known node is not a candidate")
        return Verification(node_id=known, scores=scores, reason="known position")

    def label_room(self, object_labels: list[str]) -> str:
        """The oracle does not label rooms."""
        return "unknown"

    def _plan(self, targets: list[Target], memory: MemorySummary) -> Plan:
        known = {obj.node_id for obj in memory.objects if obj.status in ("candidate", "verified")}
        subtasks: list[Subtask] = []
        lost: list[Target] = []
        for target in targets:
            if is_satisfied(target, memory):
                continue
            stop = self._by_target.get(target.name)
            if stop is None:
                raise ReasonerError(f"the oracle knows no target {target.name!r}")
            if stop.node_id in known:
                subtasks.append(GoToTask(target=target.name, node_id=stop.node_id, pose=None))
            else:
                lost.append(target)
        # A known node that left the candidates (it failed as a goal too often): that target is
        # searched for like any other, by the symbolic rules (other candidates, else explore).
        # (An unsatisfied target always gets one: a go_to to a candidate, else an explore.)
        subtasks.extend(next_subtasks(lost, memory))
        return Plan(targets=targets, subtasks=subtasks, done=not subtasks, reasoning="known target positions")
