"""Symbolic replanning rules over the scene-graph memory (the "Sy" of the NeSy task planner).

Given the targets and the memory, the next subtasks follow from each target's object nodes:

- a target with enough reported nodes is dropped (it stays in the target list, without subtasks);
- a verified but unreported node becomes ``go_to`` (go and report it);
- otherwise the best candidate (highest detection confidence) becomes ``go_to``;
- rejected nodes never come back; a target left without candidates goes back to ``explore``;
- targets still short of instances share one ``explore`` subtask, after the ``go_to`` ones.

The embedded reasoner answers ``replan`` with these rules; the planner uses them to check model
backends' answers.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping

from executive.plan import (
    ExploreTask,
    GoToTask,
    MemoryObject,
    MemorySummary,
    Plan,
    Subtask,
    Target,
    is_satisfied,
    normalise_name,
    objects_for_target,
    reported_count,
)


def _next_node(target: Target, memory: MemorySummary, excluded: Collection[str]) -> MemoryObject | None:
    open_nodes = [
        obj
        for obj in objects_for_target(target, memory)
        if obj.status in ("verified", "candidate") and obj.node_id not in excluded
    ]
    if not open_nodes:
        return None
    # Verified nodes first (only the report is missing), then by detection confidence.
    return min(open_nodes, key=lambda obj: (obj.status != "verified", -obj.confidence, obj.node_id))


def room_hints_of(plan: Plan) -> dict[str, str | None]:
    """Target name (normalised) -> the room hint its last ``explore`` subtask carried."""
    hints: dict[str, str | None] = {}
    for subtask in plan.subtasks:
        if isinstance(subtask, ExploreTask):
            for name in subtask.for_targets:
                hints.setdefault(normalise_name(name), subtask.room_hint)
    return hints


def next_subtasks(
    targets: list[Target],
    memory: MemorySummary,
    room_hints: Mapping[str, str | None] | None = None,
    excluded_nodes: Collection[str] = (),
) -> list[Subtask]:
    """The subtasks that follow from ``memory`` for ``targets``.

    Args:
        targets: the plan's targets.
        memory: the current memory summary.
        room_hints: normalised target name -> room type to explore first (None: anywhere).
        excluded_nodes: node ids not to visit (e.g. unreachable ones).

    Returns:
        ``go_to`` subtasks (one per target that has an open node, in target order), then one
        ``explore`` for every target still short of instances; empty when all are satisfied.
    """
    hints = room_hints or {}
    go_tos: list[Subtask] = []
    exploring: list[Target] = []
    for target in targets:
        if is_satisfied(target, memory):
            continue
        node = _next_node(target, memory, excluded_nodes)
        if node is not None:
            go_tos.append(GoToTask(target=target.name, node_id=node.node_id, pose=node.best_view_pose))
        open_count = sum(
            obj.status in ("verified", "candidate") and obj.node_id not in excluded_nodes
            for obj in objects_for_target(target, memory)
        )
        if reported_count(target, memory) + open_count < target.count:
            exploring.append(target)
    explores: list[Subtask] = []
    if exploring:
        prompts = list(dict.fromkeys(prompt for target in exploring for prompt in target.prompts))
        room_votes = [hints.get(normalise_name(target.name)) for target in exploring]
        room_hint = next((room for room in room_votes if room is not None), None)
        explores.append(
            ExploreTask(
                prompts=prompts, for_targets=[target.name for target in exploring], room_hint=room_hint
            )
        )
    return go_tos + explores


def advance(
    plan: Plan,
    memory: MemorySummary,
    excluded_nodes: Collection[str] = (),
    reasoning: str = "",
) -> Plan:
    """The plan after applying the replanning rules to ``memory`` (room hints carried over).

    Args:
        plan: the current plan.
        memory: the updated memory summary.
        excluded_nodes: node ids not to visit.
        reasoning: text for the new plan's ``reasoning`` (default: a summary of the rules applied).
    """
    subtasks = next_subtasks(plan.targets, memory, room_hints_of(plan), excluded_nodes)
    summary = describe_progress(plan.targets, memory)
    return Plan(targets=plan.targets, subtasks=subtasks, done=not subtasks, reasoning=reasoning or summary)


def describe_progress(targets: list[Target], memory: MemorySummary) -> str:
    """One line per target state, e.g. ``"umbrella: reported 1/1; rain boots: 2 candidates"``."""
    parts = []
    for target in targets:
        nodes = objects_for_target(target, memory)
        reported = reported_count(target, memory)
        if reported >= target.count:
            parts.append(f"{target.name}: reported {reported}/{target.count}")
            continue
        open_nodes = [obj for obj in nodes if obj.status in ("candidate", "verified")]
        rejected = sum(obj.status == "rejected" for obj in nodes)
        state = f"{len(open_nodes)} open candidate(s)" if open_nodes else "explore"
        if rejected:
            state += f", {rejected} rejected"
        parts.append(f"{target.name}: {state}")
    return "; ".join(parts)
