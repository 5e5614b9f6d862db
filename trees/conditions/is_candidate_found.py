"""IsCandidateFound: does the scene graph hold a candidate worth a go-to for these targets?"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from py_trees.common import Status

from skills.verification import TargetLike, symbolic_filter
from trees.base import MissionBehaviour
from trees.context import MissionContext


@dataclass(frozen=True)
class CandidateParams:
    """When a detection is good enough to stop exploring and go verify it.

    Attributes:
        min_confidence: a node with a close-up caption needs at least this detection score (0..1).
        strong_confidence: a node without a caption (seen only from afar) needs this much (0..1).
        need_caption: False for the baselines that report on detection (any node at
            ``min_confidence`` counts).
    """

    min_confidence: float = 0.35
    strong_confidence: float = 0.75
    need_caption: bool = True


CandidateCheck = Callable[[Sequence[TargetLike]], str | None]
"""``check(targets) -> description of a candidate, or None``: the planner's own view of memory."""


class IsCandidateFound(MissionBehaviour):
    """SUCCESS when some target of ``targets`` has a candidate node: seen close up (a caption)
    with at least ``min_confidence``, or at least ``strong_confidence`` from anywhere.

    With ``check`` the question is put to the mission's planner view instead (the controller
    passes one), so that "a candidate was found" means exactly what the planner will act on.
    """

    def __init__(
        self,
        ctx: MissionContext,
        targets: Sequence[TargetLike],
        params: CandidateParams | None = None,
        check: CandidateCheck | None = None,
        name: str = "IsCandidateFound",
    ) -> None:
        super().__init__(name, ctx)
        self.targets = list(targets)
        self.params = params or CandidateParams()
        self.check = check

    def update(self) -> Status:
        """Look at the symbolic filter's best node for each target (or ask ``check``)."""
        if self.check is not None:
            if not self.targets:
                self.feedback_message = "no targets"
                return Status.FAILURE
            found = self.check(self.targets)
            self.feedback_message = found or "no candidate yet"
            return Status.SUCCESS if found else Status.FAILURE
        graph = self.ctx.need_semantic().graph
        p = self.params
        for target in self.targets:
            for node in symbolic_filter(graph, target, k=3):
                score = graph.relevance(node.node_id, [*target.prompts, target.name])
                close_up = bool(node.caption) or not p.need_caption
                if (close_up and score >= p.min_confidence) or score >= p.strong_confidence:
                    self.feedback_message = f"{target.name}: {node.label} ({node.node_id}, {score:.2f})"
                    return Status.SUCCESS
        self.feedback_message = "no candidate yet"
        return Status.FAILURE
