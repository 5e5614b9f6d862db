"""The plan model: targets, ``explore`` / ``go_to`` subtasks, the memory summary the planner reads.

Every reasoner answer is one of these pydantic models; a model backend (an OpenAI-compatible
server, llama.cpp) must produce JSON that validates against ``Plan.model_json_schema()``. The
models are strict (no type coercion, unknown keys rejected) and immutable, so a plan that exists
is a plan that passed validation.

Frames and units: positions and poses are in the map frame, metres; yaw in radians (CCW from +x).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

ObjectStatus = Literal["candidate", "verified", "rejected", "reported"]
"""Lifecycle of an object node w.r.t. its target: detected -> verified (or rejected) -> reported."""


class PlanModel(BaseModel):
    """Base of every plan/answer model: strict types, no unknown keys, immutable."""

    model_config = ConfigDict(strict=True, extra="forbid", frozen=True)


def _non_empty(text: str, what: str) -> str:
    stripped = text.strip()
    if not stripped:
        raise ValueError(f"{what} must be a non-empty string")
    return stripped


def _non_empty_list(items: list[str], what: str) -> list[str]:
    return [_non_empty(item, what) for item in items]


def normalise_name(name: str) -> str:
    """Case- and space-insensitive key for target names (``" Rain  Jacket"`` -> ``"rain jacket"``)."""
    return " ".join(name.lower().split())


class Target(PlanModel):
    """One object the mission must find and report.

    Attributes:
        name: canonical object name, e.g. ``"rain jacket"`` (unique within a plan).
        need: why it is wanted: the context that implied it (``"rain"``) or ``"requested"``.
        prompts: open-vocabulary detector prompts, most specific first, e.g.
            ``["rain jacket", "raincoat"]``; at least one.
        attributes: properties that distinguish it from look-alikes (``"waterproof"``, ``"white"``).
        avoid: look-alike objects that must not be reported for it (``"sneakers"`` for rain boots).
        count: how many distinct instances must be reported (``"two folding chairs"`` -> 2).
    """

    name: str
    need: str = "requested"
    prompts: list[str] = Field(min_length=1)
    attributes: list[str] = Field(default_factory=list)
    avoid: list[str] = Field(default_factory=list)
    count: int = Field(default=1, ge=1, le=20)

    @field_validator("name")
    @classmethod
    def _name_non_empty(cls, value: str) -> str:
        return _non_empty(value, "target name")

    @field_validator("prompts")
    @classmethod
    def _prompts_non_empty(cls, value: list[str]) -> list[str]:
        return _non_empty_list(value, "detector prompt")

    @field_validator("attributes", "avoid")
    @classmethod
    def _words_non_empty(cls, value: list[str]) -> list[str]:
        return _non_empty_list(value, "attribute / look-alike")

    @property
    def description(self) -> str:
        """Attributes and name as one phrase, e.g. ``"tall white trash bin"``."""
        return " ".join([*self.attributes, self.name])


class ExploreTask(PlanModel):
    """Explore the unknown space looking for ``prompts`` (serves the targets in ``for_targets``).

    Attributes:
        kind: discriminator, always ``"explore"``.
        prompts: detector prompts that steer the semantic score of frontiers (at least one).
        for_targets: names of the plan's targets this exploration is for (at least one).
        room_hint: a room type to prefer (``"garage"``), or None.
    """

    kind: Literal["explore"] = "explore"
    prompts: list[str] = Field(min_length=1)
    for_targets: list[str] = Field(min_length=1)
    room_hint: str | None = None

    @field_validator("prompts", "for_targets")
    @classmethod
    def _items_non_empty(cls, value: list[str]) -> list[str]:
        return _non_empty_list(value, "prompt / target name")


class GoToTask(PlanModel):
    """Go to object node ``node_id`` (a candidate for ``target``), verify it and report it.

    Attributes:
        kind: discriminator, always ``"go_to"``.
        target: name of the plan's target this node is a candidate for.
        node_id: scene-graph object node id.
        pose: ``[x, y, yaw]`` navigation goal (metres, metres, radians; map frame), normally the
            node's best-view pose, or None to let the executive choose a viewpoint.
    """

    kind: Literal["go_to"] = "go_to"
    target: str
    node_id: str
    pose: list[float] | None = Field(default=None, min_length=3, max_length=3)

    @field_validator("target", "node_id")
    @classmethod
    def _ids_non_empty(cls, value: str) -> str:
        return _non_empty(value, "go_to target / node_id")


Subtask = Annotated[ExploreTask | GoToTask, Field(discriminator="kind")]
"""One atomic subtask; ``kind`` selects the model."""


class Plan(PlanModel):
    """The task planner's current plan: the dynamic target list and the ordered subtasks.

    The first subtask is the one the executive runs now.

    Attributes:
        targets: every object the mission must report (found ones stay listed).
        subtasks: what to do, in order; empty only when ``done``.
        done: True when nothing is left to do (every target verified and reported).
        reasoning: short free-text justification (logged, shown to operators).
    """

    targets: list[Target]
    subtasks: list[Subtask]
    done: bool = False
    reasoning: str = ""

    @model_validator(mode="after")
    def _consistent(self) -> Plan:
        names = [normalise_name(target.name) for target in self.targets]
        duplicates = sorted({name for name in names if names.count(name) > 1})
        if duplicates:
            raise ValueError(f"duplicate targets: {duplicates}")
        known = set(names)
        for index, subtask in enumerate(self.subtasks):
            referenced = [subtask.target] if isinstance(subtask, GoToTask) else subtask.for_targets
            unknown = [name for name in referenced if normalise_name(name) not in known]
            if unknown:
                raise ValueError(
                    f"subtasks[{index}] ({subtask.kind}) names unknown target(s) {unknown}; "
                    f"known targets: {sorted(known)}"
                )
        if self.done and self.subtasks:
            raise ValueError("a plan that is done must have no subtasks")
        if not self.done and not self.subtasks:
            raise ValueError("empty plan: a plan that is not done needs at least one subtask")
        if not self.done and not self.targets:
            raise ValueError("empty plan: a plan that is not done needs at least one target")
        return self

    def target(self, name: str) -> Target:
        """The target called ``name`` (case-insensitive).

        Raises:
            KeyError: no such target.
        """
        key = normalise_name(name)
        for target in self.targets:
            if normalise_name(target.name) == key:
                return target
        raise KeyError(name)


class MemoryObject(PlanModel):
    """One object node of the scene graph as the planner sees it.

    Attributes:
        node_id: scene-graph node id.
        label: detector label (``"rain boots"``).
        caption: best-view caption or description, ``""`` if none yet.
        confidence: highest detection confidence, 0..1.
        status: candidate | verified | rejected | reported.
        target: name of the target whose prompts detected it, or None (then matched by label).
        room: id of the room node containing it, or None.
        position: ``[x, y]`` centroid, metres, map frame.
        best_view_pose: ``[x, y, yaw]`` of the best detection's viewpoint, or None.
        best_view_image: image-memory id of the best view, or None.
    """

    node_id: str
    label: str
    caption: str = ""
    confidence: float = Field(ge=0.0, le=1.0)
    status: ObjectStatus = "candidate"
    target: str | None = None
    room: str | None = None
    position: list[float] = Field(min_length=2, max_length=2)
    best_view_pose: list[float] | None = Field(default=None, min_length=3, max_length=3)
    best_view_image: str | None = None


class MemoryRoom(PlanModel):
    """One room node: ``room_id`` and its inferred label (``"kitchen"``)."""

    room_id: str
    label: str


class MemorySummary(PlanModel):
    """What the task planner reasons over: object and room nodes, and exploration progress.

    Attributes:
        objects: object nodes (unique ``node_id``).
        rooms: room nodes (unique ``room_id``).
        explored_fraction: known (free or occupied) share of the map, 0..1.
    """

    objects: list[MemoryObject] = Field(default_factory=list)
    rooms: list[MemoryRoom] = Field(default_factory=list)
    explored_fraction: float = Field(default=0.0, ge=0.0, le=1.0)

    @model_validator(mode="after")
    def _unique_ids(self) -> MemorySummary:
        node_ids = [obj.node_id for obj in self.objects]
        if len(set(node_ids)) != len(node_ids):
            raise ValueError("duplicate object node ids in memory summary")
        room_ids = [room.room_id for room in self.rooms]
        if len(set(room_ids)) != len(room_ids):
            raise ValueError("duplicate room ids in memory summary")
        return self

    def node(self, node_id: str) -> MemoryObject:
        """The object node ``node_id``.

        Raises:
            KeyError: no such node.
        """
        for obj in self.objects:
            if obj.node_id == node_id:
                return obj
        raise KeyError(node_id)


class SubtaskEvent(PlanModel):
    """Why the planner is asked to replan: a subtask finished.

    Attributes:
        subtask: the subtask that ended.
        outcome: succeeded | failed | preempted.
        reason: short cause (``"no path"``, ``"verification rejected"``), ``""`` if none.
    """

    subtask: Subtask
    outcome: Literal["succeeded", "failed", "preempted"]
    reason: str = ""


class PlanCheckError(ValueError):
    """A plan is well-formed but inconsistent with the memory it was made for."""

    def __init__(self, problems: list[str]) -> None:
        super().__init__("; ".join(problems))
        self.problems = problems


def objects_for_target(target: Target, memory: MemorySummary) -> list[MemoryObject]:
    """The memory nodes that belong to ``target``: assigned to it, or unassigned with a matching label.

    Args:
        target: the target.
        memory: the memory summary.

    Returns:
        Matching nodes, highest confidence first.
    """
    key = normalise_name(target.name)
    labels = {key, *(normalise_name(prompt) for prompt in target.prompts)}
    matches = [
        obj
        for obj in memory.objects
        if (obj.target is not None and normalise_name(obj.target) == key)
        or (obj.target is None and normalise_name(obj.label) in labels)
    ]
    return sorted(matches, key=lambda obj: -obj.confidence)


def reported_count(target: Target, memory: MemorySummary) -> int:
    """How many distinct nodes of ``target`` are reported."""
    return sum(obj.status == "reported" for obj in objects_for_target(target, memory))


def is_satisfied(target: Target, memory: MemorySummary) -> bool:
    """True when ``target.count`` of its nodes are verified and reported."""
    return reported_count(target, memory) >= target.count


def check_against_memory(plan: Plan, memory: MemorySummary) -> None:
    """Check that ``plan`` only refers to what ``memory`` holds and respects the object lifecycle.

    Rules: every ``go_to`` names an existing node that is not rejected or already reported, and a
    target that is not yet satisfied; ``done`` only when every target is satisfied.

    Raises:
        PlanCheckError: listing every violated rule.
    """
    problems: list[str] = []
    nodes = {obj.node_id: obj for obj in memory.objects}
    for index, subtask in enumerate(plan.subtasks):
        if not isinstance(subtask, GoToTask):
            continue
        node = nodes.get(subtask.node_id)
        if node is None:
            problems.append(
                f"subtasks[{index}] go_to unknown node_id {subtask.node_id!r}; known: {sorted(nodes)}"
            )
        elif node.status in ("rejected", "reported"):
            problems.append(f"subtasks[{index}] go_to node {subtask.node_id!r} which is {node.status}")
        if is_satisfied(plan.target(subtask.target), memory):
            problems.append(f"subtasks[{index}] go_to for target {subtask.target!r} already reported")
    unsatisfied = [target.name for target in plan.targets if not is_satisfied(target, memory)]
    if plan.done and unsatisfied:
        problems.append(f"plan is done but targets {unsatisfied} are not reported")
    if problems:
        raise PlanCheckError(problems)
