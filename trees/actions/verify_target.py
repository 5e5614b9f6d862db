"""VerifyTarget: symbolic filter to the top-k candidates, then the (neural) verifier picks one."""

from __future__ import annotations

import concurrent.futures
from collections.abc import Callable, Sequence
from concurrent.futures import Future
from dataclasses import dataclass, field

import numpy as np
from py_trees.common import Status

from memory.scene_graph import ObjectNode, ObjectStatus
from skills.instances import RetireReason
from skills.verification import (
    CandidateView,
    TargetLike,
    VerificationParams,
    VerificationResult,
    VerifierAnswerLike,
    candidate_views,
    symbolic_filter,
    verify,
)
from trees.base import MissionBehaviour
from trees.context import MissionContext

# Mission times are float sums of tick periods (ten 0.1 s ticks make 0.9999999999999999 s): a
# shortfall this small is rounding, not time still to wait, seconds.
_TIME_EPS_S = 1e-9

VerifierFn = Callable[[TargetLike, Sequence[CandidateView]], VerifierAnswerLike]


@dataclass(frozen=True)
class VerifyTargetParams:
    """Parameters of VerifyTarget.

    Attributes:
        top_k: candidates the symbolic filter proposes (the paper: top-3).
        timeout_s: a verifier that has not answered after this long (mission time) fails the
            leaf, seconds.
        retire_radius_m: instance points within this distance of a rejected node are retired,
            metres, so the robot does not go back to look at a rejected look-alike.
        verification: thresholds and the demotion policy (``skills.verification``).
        sim_latency_s: in simulation, the answer is applied exactly this long (mission time) after
            the call, waiting for the worker if needed, so a run is deterministic whatever the
            wall-clock speed of the model; ``None`` (a real robot) applies it as soon as it comes.
    """

    top_k: int = 3
    timeout_s: float = 60.0
    retire_radius_m: float = 0.75
    sim_latency_s: float | None = None
    verification: VerificationParams = field(default_factory=VerificationParams)


class VerifyTarget(MissionBehaviour):
    """Coarse-to-fine check for one target (paper section 3.1.2).

    On start: the symbolic filter proposes the top-k nodes and the verifier is called in the
    mission's worker (RUNNING meanwhile, so ticks never wait on a model). When it answers, the
    result is applied on the tick thread: the chosen node becomes *verified* and is written to
    ``verified`` (SUCCESS); the others are demoted and their instance points retired. No candidate,
    no match, an invalid answer, an exception or a timeout: FAILURE. Preemption cancels the call.
    With ``ready``, only nodes it accepts (e.g. seen close up) are proposed.
    """

    def __init__(
        self,
        ctx: MissionContext,
        target: TargetLike,
        verifier: VerifierFn,
        params: VerifyTargetParams | None = None,
        ready: Callable[[ObjectNode], bool] | None = None,
        name: str | None = None,
    ) -> None:
        super().__init__(name or f"VerifyTarget:{target.name}", ctx, writes=(ctx.keys.verified,))
        self.target = target
        self.verifier = verifier
        self.ready = ready
        self.params = params or VerifyTargetParams()
        self._future: Future[VerifierAnswerLike] | None = None
        self._nodes: list[ObjectNode] = []
        self._started = 0.0

    def initialise(self) -> None:
        """Propose candidates and start the verifier call."""
        semantic = self.ctx.need_semantic()
        self.clear(self.ctx.keys.verified)
        k = self.params.top_k
        nodes = symbolic_filter(semantic.graph, self.target, k if self.ready is None else 4 * k)
        self._submit([n for n in nodes if self.ready is None or self.ready(n)][:k])

    def _submit(self, nodes: list[ObjectNode]) -> None:
        """Start the verifier call on ``nodes`` (none: the leaf will fail)."""
        semantic = self.ctx.need_semantic()
        self._nodes = nodes
        self._future = None
        self._started = self.ctx.clock.now()
        if not self._nodes:
            return
        views = candidate_views(semantic.graph, self._nodes, semantic.images.image_path)
        if self.ctx.worker is None:
            done: Future[VerifierAnswerLike] = Future()
            try:
                done.set_result(self.verifier(self.target, views))
            except Exception as exc:
                done.set_exception(exc)
            self._future = done
        else:
            self._future = self.ctx.worker.submit(self.verifier, self.target, views)
        self.ctx.emit("verify_started", target=self.target.name, candidates=[n.node_id for n in self._nodes])

    def update(self) -> Status:
        """Wait for the answer, then apply it."""
        if not self._nodes or self._future is None:
            self.feedback_message = f"no candidate for {self.target.name}"
            return Status.FAILURE
        waited = self.ctx.clock.now() - self._started
        latency = self.params.sim_latency_s
        if latency is not None:
            if waited < latency - _TIME_EPS_S:
                self.feedback_message = f"verifying {len(self._nodes)} candidates"
                return Status.RUNNING
            concurrent.futures.wait([self._future], timeout=self.params.timeout_s)
        if not self._future.done():
            if waited > self.params.timeout_s or latency is not None:
                self._future.cancel()
                self.feedback_message = "verifier timed out"
                self.ctx.emit("verify_timeout", target=self.target.name)
                return Status.FAILURE
            self.feedback_message = f"verifying {len(self._nodes)} candidates"
            return Status.RUNNING
        try:
            answer = self._future.result()
        except Exception as exc:
            self.feedback_message = f"verifier failed: {exc}"
            self.ctx.emit("verify_error", target=self.target.name, error=repr(exc))
            return Status.FAILURE
        result = self._apply(answer)
        self.ctx.emit(
            "verified",
            target=self.target.name,
            outcome=str(result.outcome),
            node=result.node_id,
            scores=dict(result.scores),
            demoted=list(result.demoted),
            reason=result.reason,
        )
        if not result.ok:
            self.feedback_message = f"{result.outcome}: {result.reason}"
            return Status.FAILURE
        self.write(self.ctx.keys.verified, result)
        self.feedback_message = f"verified {result.node_id}"
        return Status.SUCCESS

    def terminate(self, new_status: Status) -> None:
        """Cancel an unfinished verifier call."""
        if self._future is not None and not self._future.done():
            self._future.cancel()
        self._future = None

    def _apply(self, answer: VerifierAnswerLike) -> VerificationResult:
        semantic = self.ctx.need_semantic()
        result = verify(
            self.target,
            self._nodes,
            lambda _target, _views: answer,
            semantic.graph,
            semantic.images.image_path,
            self.params.verification,
        )
        for node_id in result.demoted:
            self._retire_near(semantic.graph.object(node_id).centroid[:2])
        if result.node_id is not None:
            self._retire_near(semantic.graph.object(result.node_id).centroid[:2], RetireReason.VERIFIED)
        return result

    def _retire_near(self, xy: tuple[float, ...], reason: RetireReason = RetireReason.REJECTED) -> None:
        pool = self.ctx.need_semantic().instances
        for point in pool.active():
            if np.hypot(point.xy[0] - xy[0], point.xy[1] - xy[1]) <= self.params.retire_radius_m:
                pool.retire(point.id, reason)


class ConfirmTarget(VerifyTarget):
    """Re-verify the verified node from close by, before it is reported.

    A node can be verified on a strong detection alone, from afar, with no caption yet (the
    detector took a blue backpack for a "medical kit"). Standing by it, the cameras caption it:
    when the node has a caption now that it was not verified on, the verifier is asked again
    about that node alone. SUCCESS when it still matches (or there is nothing new to judge);
    FAILURE, the node rejected for the target, when the caption says it is something else.
    """

    def __init__(
        self,
        ctx: MissionContext,
        target: TargetLike,
        verifier: VerifierFn,
        params: VerifyTargetParams | None = None,
        name: str | None = None,
    ) -> None:
        super().__init__(ctx, target, verifier, params, name=name or f"ConfirmTarget:{target.name}")
        self._nothing_new = False

    def initialise(self) -> None:
        """Ask again when the verified node has a caption it was not verified on."""
        result: VerificationResult | None = self.read(self.ctx.keys.verified)
        graph = self.ctx.need_semantic().graph
        node = graph.object(result.node_id) if result is not None and result.node_id else None
        judged = "" if result is None else _judged_caption(result)
        if node is None or not node.caption or node.caption == judged:
            self._nothing_new = True
            self._nodes, self._future = [], None
            return
        self._nothing_new = False
        self.clear(self.ctx.keys.verified)
        # Judged afresh: a candidate again until the verifier answers (verified, or rejected).
        self._submit([graph.set_status(node.node_id, ObjectStatus.CANDIDATE)])

    def update(self) -> Status:
        """SUCCESS at once when there is nothing new; else as VerifyTarget."""
        if self._nothing_new:
            self.feedback_message = "nothing new to confirm"
            return Status.SUCCESS
        return super().update()


def _judged_caption(result: VerificationResult) -> str:
    """The caption the verified node was judged on (``""``: none, a detection alone)."""
    return next((view.caption for view in result.candidates if view.node_id == result.node_id), "")
