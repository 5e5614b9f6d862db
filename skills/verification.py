"""Coarse-to-fine target verification (paper 3.1.2): symbolic filtering, then neural verification.

1. :func:`symbolic_filter` proposes the top-k object nodes of the scene graph by detection
   confidence for the target's prompts, skipping nodes already reported and nodes rejected for
   this target.
2. :func:`verify` shows those candidates (label, best-view caption, confidence, scene-graph
   neighbours, best-view image) to a :class:`Verifier`, which picks the one that semantically
   matches the target, or none. The chosen node becomes ``verified`` and its best-view pose is
   the ``go_to`` goal; the other candidates are demoted (``rejected`` for this target) so they
   are not proposed again.

The verifier is the reasoner's job (a VLM looking at the images; the embedded reasoner with text
embeddings). :class:`CaptionVerifier` is a small embedding-free one for tests and as a fallback:
it matches the words of the target's name and attributes against each candidate's caption.

Poses are in the map frame (metres, radians).
"""

from __future__ import annotations

import logging
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Protocol, runtime_checkable

from memory.scene_graph import ObjectNode, ObjectStatus, SceneGraph
from memory.types import Pose2D

logger = logging.getLogger(__name__)

ImagePathFn = Callable[[str], "str | None"]
"""``node_id -> best-view image file`` (``ImageMemory.image_path``), None when there is none."""


class TargetLike(Protocol):
    """What verification reads of a target (``executive.plan.Target`` fits it)."""

    @property
    def name(self) -> str: ...

    @property
    def prompts(self) -> Sequence[str]: ...

    @property
    def attributes(self) -> Sequence[str]: ...

    @property
    def avoid(self) -> Sequence[str]: ...


@dataclass(frozen=True)
class TargetQuery:
    """A plain target description (for callers without a plan, and tests).

    Attributes:
        name: canonical name (``"rain boots"``).
        prompts: detector prompts; defaults to ``(name,)``.
        attributes: distinguishing properties (``"rubber"``).
        avoid: look-alikes that must not be taken for it (``"sneakers"``).
    """

    name: str
    prompts: tuple[str, ...] = ()
    attributes: tuple[str, ...] = ()
    avoid: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.name.strip():
            raise ValueError("a target needs a non-empty name")
        if not self.prompts:
            object.__setattr__(self, "prompts", (self.name,))


@dataclass(frozen=True)
class VerificationParams:
    """Parameters of the coarse-to-fine check.

    Attributes:
        k: number of candidates the symbolic filter proposes (the paper's top-k, 3).
        min_score: least verifier score (0..1) the chosen node needs; below it the answer
            counts as "none matches".
        reject_all_when_none: when the verifier picks none, demote every candidate for this
            target (they were looked at and judged not to match).
    """

    k: int = 3
    min_score: float = 0.0
    reject_all_when_none: bool = True

    def __post_init__(self) -> None:
        if self.k < 1:
            raise ValueError(f"k must be >= 1, got {self.k}")
        if not 0.0 <= self.min_score <= 1.0:
            raise ValueError(f"min_score must be in [0, 1], got {self.min_score}")


@dataclass(frozen=True)
class CandidateView:
    """One candidate as the verifier sees it.

    Attributes:
        node_id: scene-graph object node.
        label: detector label.
        caption: best-view caption, ``""`` if none.
        confidence: highest detection score, 0..1.
        neighbours: readable scene-graph neighbourhood (``"on workbench"``, ``"in garage"``).
        image_path: best-view image file, or None.
    """

    node_id: str
    label: str
    caption: str
    confidence: float
    neighbours: tuple[str, ...] = ()
    image_path: str | None = None


class VerifierAnswerLike(Protocol):
    """A verifier's answer (``executive.reasoners.protocol.Verification`` fits it)."""

    @property
    def node_id(self) -> str | None: ...

    @property
    def scores(self) -> Mapping[str, float]: ...

    @property
    def reason(self) -> str: ...


@dataclass(frozen=True)
class VerifierAnswer:
    """A verifier's answer.

    Attributes:
        node_id: the chosen candidate, or None when none matches.
        scores: match score per candidate node id, 0..1.
        reason: short justification.
    """

    node_id: str | None
    scores: Mapping[str, float] = field(default_factory=dict)
    reason: str = ""


@runtime_checkable
class Verifier(Protocol):
    """Fine-grained check: which candidate (if any) is the target."""

    def __call__(self, target: TargetLike, candidates: Sequence[CandidateView]) -> VerifierAnswerLike: ...


class VerificationOutcome(StrEnum):
    """How a verification ended."""

    VERIFIED = "verified"  # a candidate was chosen; go to its best-view pose
    NO_CANDIDATES = "no_candidates"  # the filter found nothing: explore more
    NONE_MATCHED = "none_matched"  # the verifier rejected every candidate
    INVALID_ANSWER = "invalid_answer"  # the verifier chose a node it was not shown, or bad scores


@dataclass(frozen=True)
class VerificationResult:
    """The typed result of :func:`verify`.

    Attributes:
        outcome: how it ended.
        node_id: the verified node, or None.
        goal_pose: the verified node's best-view pose (the ``go_to`` goal), or None.
        scores: the verifier's score per candidate.
        demoted: candidates rejected for this target by this check.
        candidates: what the verifier was shown.
        reason: the verifier's justification, or why the check failed.
    """

    outcome: VerificationOutcome
    node_id: str | None = None
    goal_pose: Pose2D | None = None
    scores: Mapping[str, float] = field(default_factory=dict)
    demoted: tuple[str, ...] = ()
    candidates: tuple[CandidateView, ...] = ()
    reason: str = ""

    @property
    def ok(self) -> bool:
        """True when a node was verified."""
        return self.outcome == VerificationOutcome.VERIFIED


def symbolic_filter(graph: SceneGraph, target: TargetLike | str, k: int | None = 3) -> list[ObjectNode]:
    """Top-``k`` object nodes for ``target`` by detection confidence (the paper's symbolic filtering).

    Args:
        graph: the scene graph.
        target: the target, or a bare name (its own prompt).
        k: how many to propose (None: every node that scores).

    Returns:
        Nodes, best first; reported nodes and nodes rejected for this target are left out.
    """
    query = _as_target(target)
    prompts = list(dict.fromkeys([*query.prompts, query.name]))
    return graph.candidates(prompts, k, target=query.name)


def candidate_views(
    graph: SceneGraph, nodes: Sequence[ObjectNode], image_path: ImagePathFn | None = None
) -> list[CandidateView]:
    """What the verifier is shown for ``nodes``: label, caption, confidence, neighbours, image."""
    return [
        CandidateView(
            node_id=node.node_id,
            label=node.label,
            caption=node.caption,
            confidence=float(node.confidence),
            neighbours=tuple(graph.neighbours(node.node_id)),
            image_path=image_path(node.node_id) if image_path is not None else None,
        )
        for node in nodes
    ]


def verify(
    target: TargetLike | str,
    candidates: Sequence[ObjectNode],
    verifier: Verifier | Callable[[TargetLike, Sequence[CandidateView]], VerifierAnswerLike],
    graph: SceneGraph,
    image_path: ImagePathFn | None = None,
    params: VerificationParams | None = None,
) -> VerificationResult:
    """Ask ``verifier`` which of ``candidates`` is ``target`` and update their statuses in ``graph``.

    Args:
        target: the target (or a bare name).
        candidates: the filter's proposal (:func:`symbolic_filter`).
        verifier: the fine-grained check.
        graph: the scene graph the candidates belong to; statuses are set in it.
        image_path: best-view image file per node (e.g. ``ImageMemory.image_path``).
        params: thresholds and the demotion policy.

    Returns:
        The result. On ``VERIFIED`` the chosen node is ``verified`` and the other candidates are
        ``rejected`` for this target; on ``NONE_MATCHED`` every candidate is demoted when
        ``params.reject_all_when_none``; ``NO_CANDIDATES`` and ``INVALID_ANSWER`` change nothing.
    """
    params = params if params is not None else VerificationParams()
    query = _as_target(target)
    views = tuple(candidate_views(graph, candidates, image_path))
    if not views:
        return VerificationResult(
            VerificationOutcome.NO_CANDIDATES, reason=f"no candidate for {query.name!r}"
        )
    answer = verifier(query if isinstance(target, str) else target, views)
    shown = {view.node_id for view in views}
    scores = {str(node): float(score) for node, score in answer.scores.items()}
    problem = _answer_problem(answer.node_id, scores, shown)
    if problem:
        logger.warning("verifier answer for %r rejected: %s", query.name, problem)
        return VerificationResult(
            VerificationOutcome.INVALID_ANSWER, scores=scores, candidates=views, reason=problem
        )
    chosen = answer.node_id
    if chosen is not None and scores.get(chosen, 1.0) < params.min_score:
        chosen = None
    if chosen is None:
        demoted = tuple(view.node_id for view in views) if params.reject_all_when_none else ()
        _demote(graph, demoted, query.name)
        return VerificationResult(
            VerificationOutcome.NONE_MATCHED,
            scores=scores,
            demoted=demoted,
            candidates=views,
            reason=answer.reason or "no candidate matches",
        )
    graph.set_status(chosen, ObjectStatus.VERIFIED)
    demoted = tuple(view.node_id for view in views if view.node_id != chosen)
    _demote(graph, demoted, query.name)
    return VerificationResult(
        VerificationOutcome.VERIFIED,
        node_id=chosen,
        goal_pose=graph.object(chosen).best_pose,
        scores=scores,
        demoted=demoted,
        candidates=views,
        reason=answer.reason,
    )


class CaptionVerifier:
    """Embedding-free verifier: words of the target's name and attributes found in each caption.

    A candidate's score is ``0.6 * name coverage + 0.4 * attribute coverage`` over the words of
    its caption (its label when it has no caption), minus ``avoid_penalty`` when the caption
    names one of the target's look-alikes, clipped to 0..1. Words are compared lower-case with a
    plural ``s`` dropped. The best candidate is chosen when it reaches ``min_match``.

    Args:
        min_match: least score (0..1) to choose a candidate.
        avoid_penalty: score removed when a look-alike is named (0..1).
    """

    def __init__(self, min_match: float = 0.5, avoid_penalty: float = 0.6) -> None:
        if not 0.0 <= min_match <= 1.0 or not 0.0 <= avoid_penalty <= 1.0:
            raise ValueError("min_match and avoid_penalty must lie in [0, 1]")
        self.min_match = min_match
        self.avoid_penalty = avoid_penalty

    def score(self, target: TargetLike, candidate: CandidateView) -> float:
        """How well ``candidate``'s caption describes ``target``, 0..1."""
        words = _words(candidate.caption or candidate.label)
        name = _words(target.name)
        attributes = set().union(*(_words(a) for a in target.attributes)) if target.attributes else set()
        name_cov = len(name & words) / len(name) if name else 0.0
        attr_cov = len(attributes & words) / len(attributes) if attributes else name_cov
        score = 0.6 * name_cov + 0.4 * attr_cov
        if any(_words(a) and _words(a) <= words and not _words(a) <= name for a in target.avoid):
            score -= self.avoid_penalty
        return min(max(score, 0.0), 1.0)

    def __call__(self, target: TargetLike, candidates: Sequence[CandidateView]) -> VerifierAnswer:
        """Score every candidate and choose the best one that reaches ``min_match``."""
        scores = {c.node_id: round(self.score(target, c), 6) for c in candidates}
        if not scores:
            return VerifierAnswer(None, {}, "no candidates")
        best = min(candidates, key=lambda c: (-scores[c.node_id], -c.confidence, c.node_id))
        if scores[best.node_id] < self.min_match:
            return VerifierAnswer(
                None, scores, f"best caption match {scores[best.node_id]:.2f} < {self.min_match}"
            )
        return VerifierAnswer(best.node_id, scores, f"caption {best.caption!r} matches {target.name!r}")


# ---------------------------------------------------------------------- helpers


def _as_target(target: TargetLike | str) -> TargetLike:
    if isinstance(target, str):
        return TargetQuery(target)
    return target


def _answer_problem(node_id: str | None, scores: Mapping[str, float], shown: set[str]) -> str:
    if node_id is not None and node_id not in shown:
        return f"chose {node_id!r}, which is not among the candidates {sorted(shown)}"
    unknown = sorted(set(scores) - shown)
    if unknown:
        return f"scored nodes it was not shown: {unknown}"
    bad = {n: s for n, s in scores.items() if not 0.0 <= s <= 1.0}
    if bad:
        return f"scores outside [0, 1]: {bad}"
    return ""


def _demote(graph: SceneGraph, node_ids: Sequence[str], target: str) -> None:
    for node_id in node_ids:
        # A node verified or reported for another target keeps that status; it only learns
        # that it is not this target.
        status = graph.object(node_id).status
        if status in (ObjectStatus.CANDIDATE, ObjectStatus.REJECTED):
            graph.set_status(node_id, ObjectStatus.REJECTED, target=target)


_WORD = re.compile(r"[a-z0-9]+(?:-[a-z0-9]+)*")


def _words(text: str) -> set[str]:
    words = set()
    for word in _WORD.findall(text.lower()):
        words.add(word[:-1] if len(word) > 3 and word.endswith("s") and not word.endswith("ss") else word)
    return words
