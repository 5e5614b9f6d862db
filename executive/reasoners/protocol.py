"""The ``Reasoner`` protocol every task-planner backend implements, and its answer models.

Backends: ``embedded`` (offline, neuro-symbolic, the default and the fallback), and later model
backends (OpenAI-compatible server, llama.cpp). A model backend asks its model for JSON matching
the answer model's ``model_json_schema()`` (``Plan``, ``Verification``, ``RoomLabel``) and
validates it with ``model_validate_json``; an answer that does not validate raises
``pydantic.ValidationError`` (or ``ReasonerError``), which the ``TaskPlanner`` re-asks with the
error as ``feedback``.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from pydantic import Field, field_validator, model_validator

from executive.plan import MemorySummary, Plan, PlanModel, SubtaskEvent, Target


class ReasonerError(RuntimeError):
    """A backend could not produce an answer (server down, unparsable output, model missing)."""


class Candidate(PlanModel):
    """One object node offered to ``verify`` (the symbolic filter's top-k).

    Attributes:
        node_id: scene-graph node id.
        label: detector label.
        caption: best-view caption (colour, material, size, ...), ``""`` if none.
        confidence: highest detection confidence, 0..1.
        neighbours: labels of neighbouring scene-graph nodes (objects nearby, the room).
        image_path: best-view image file, or None (text-only backends ignore it).
    """

    node_id: str
    label: str
    caption: str = ""
    confidence: float = Field(ge=0.0, le=1.0)
    neighbours: list[str] = Field(default_factory=list)
    image_path: str | None = None


class Verification(PlanModel):
    """Which candidate (if any) is the target.

    Attributes:
        node_id: the chosen node, or None when no candidate matches well enough.
        scores: match score per candidate node id, 0..1 (every candidate scored).
        reason: short justification.
    """

    node_id: str | None
    scores: dict[str, float]
    reason: str = ""

    @field_validator("scores")
    @classmethod
    def _scores_in_range(cls, value: dict[str, float]) -> dict[str, float]:
        bad = {node: score for node, score in value.items() if not 0.0 <= score <= 1.0}
        if bad:
            raise ValueError(f"scores must lie in [0, 1]: {bad}")
        return value

    @model_validator(mode="after")
    def _chosen_is_scored(self) -> Verification:
        if self.node_id is not None and self.node_id not in self.scores:
            raise ValueError(f"chosen node_id {self.node_id!r} has no score")
        return self


class RoomLabel(PlanModel):
    """A room's inferred type (the JSON a model backend returns for ``label_room``)."""

    label: str = Field(min_length=1)


@runtime_checkable
class Reasoner(Protocol):
    """The neural half of the NeSy task planner (sec. 3.1.2): decompose, replan, verify, label rooms.

    Calls are synchronous and may take seconds for model backends; the executive runs them in a
    worker thread. ``feedback`` carries the validation error of the previous answer when the
    planner re-asks.
    """

    def decompose(self, instruction: str, memory: MemorySummary, *, feedback: str | None = None) -> Plan:
        """Turn an operator instruction into targets and first subtasks."""
        ...

    def replan(
        self,
        instruction: str,
        plan: Plan,
        memory: MemorySummary,
        event: SubtaskEvent,
        *,
        feedback: str | None = None,
    ) -> Plan:
        """The next plan after ``event``, reasoning over the updated memory."""
        ...

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """Pick the candidate that best matches ``target`` (fine-grained neural verification)."""
        ...

    def label_room(self, object_labels: list[str]) -> str:
        """A room type (``"kitchen"``) inferred from the labels of the objects inside it."""
        ...
