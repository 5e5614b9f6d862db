"""VerifyTarget: symbolic filter to the top-k candidates, then the (neural) verifier picks one."""

from __future__ import annotations

import concurrent.futures
from collections.abc import Callable, Sequence
from concurrent.futures import Future
from dataclasses import dataclass, field

import numpy as np
from py_trees.common import Status

from memory.scene_graph import ObjectNode, ObjectStatus
from skills.approach import above_the_eyes
from skills.instances import RetireReason
from skills.verification import (
    CandidateView,
    TargetLike,
    VerificationOutcome,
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


@dataclass(frozen=True)
class ConfirmParams:
    """Parameters of ConfirmTarget's look from close by.

    Attributes:
        caption_wait_s: how long to wait by a node verified without a caption for its first
            caption, seconds of mission time (0: do not wait, and none of the rules below apply).
        same_object_radius_m: a rejected, captioned node this close to the node (centroids, map
            frame) and detected while waiting is taken for the same object, metres.
        reject_if_not_redetected: reject the node when no detection at all reached it while the
            robot waited by it (a look-alike seen from afar that the detector does not take for
            the target from close by). Flag.
    """

    caption_wait_s: float = 2.0
    same_object_radius_m: float = 0.75
    reject_if_not_redetected: bool = True

    def __post_init__(self) -> None:
        if self.caption_wait_s < 0.0 or self.same_object_radius_m < 0.0:
            raise ValueError(
                "caption_wait_s and same_object_radius_m must be >= 0, "
                f"got {self.caption_wait_s}, {self.same_object_radius_m}"
            )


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
        if self.ready is None:
            self._submit(symbolic_filter(semantic.graph, self.target, k))
            return
        # The ready nodes among all of the filter's: a cap before ``ready`` could leave out the
        # very node the planner went for, behind many weak far-off detections.
        nodes = symbolic_filter(semantic.graph, self.target, k=None)
        self._submit([n for n in nodes if self.ready(n)][:k])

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
    detector took a blue backpack for a "medical kit", a fishing rod for "firewood"). Standing by
    it, the cameras caption it: when the node has a caption now that it was not verified on, the
    verifier is asked again about that node alone. When it has none yet, the leaf waits up to
    ``caption_wait_s`` of mission time for one (the cameras fire in turn, so one may not have
    looked yet) and then asks. When none comes: with no detection at all of the node during the
    wait, the detector no longer takes it for the target from close by (a duffel bag scored a
    "medical kit" from 4 m) and the node is rejected, unless its centre is above the cameras
    (``skills.approach.above_the_eyes``: on a vanity, whose edge hides it from close by, a towel
    seen from 3 m); when the close-up detections went to another
    node of the same object (a 2 m fishing rod makes two nodes, one per end), a node within
    ``same_object_radius_m`` that was detected meanwhile, has a caption and was rejected for this
    target takes this node down with it; otherwise the detection stands. SUCCESS when the node
    still matches (or there is nothing new to judge); FAILURE, the node rejected for the target,
    when the close look says it is something else. See :class:`ConfirmParams`.
    """

    def __init__(
        self,
        ctx: MissionContext,
        target: TargetLike,
        verifier: VerifierFn,
        params: VerifyTargetParams | None = None,
        name: str | None = None,
        confirm: ConfirmParams | None = None,
    ) -> None:
        super().__init__(ctx, target, verifier, params, name=name or f"ConfirmTarget:{target.name}")
        self.confirm = confirm or ConfirmParams()
        self._seen_before: dict[str, int] = {}
        self._nothing_new = False
        self._node_id: str | None = None
        self._wait_until: float | None = None

    def initialise(self) -> None:
        """Ask again when the verified node has a caption it was not verified on; wait for one
        when it has no caption at all."""
        result: VerificationResult | None = self.read(self.ctx.keys.verified)
        graph = self.ctx.need_semantic().graph
        node = graph.object(result.node_id) if result is not None and result.node_id else None
        judged = "" if result is None else _judged_caption(result)
        self._node_id = None if node is None else node.node_id
        self._nodes, self._future, self._wait_until = [], None, None
        self._nothing_new = node is None or node.caption == judged
        if node is None:
            return
        if node.caption and node.caption != judged:
            self._ask_again()
        elif not node.caption and self.confirm.caption_wait_s > 0.0:
            self._nothing_new = False
            self._wait_until = self.ctx.clock.now() + self.confirm.caption_wait_s
            self._seen_before = {n.node_id: n.observations for n in [node, *self._neighbours(node)]}

    def update(self) -> Status:
        """SUCCESS at once when there is nothing new; RUNNING while waiting for a caption; else as
        VerifyTarget."""
        if self._nothing_new:
            self.feedback_message = "nothing new to confirm"
            return Status.SUCCESS
        if self._wait_until is not None:
            assert self._node_id is not None
            node = self.ctx.need_semantic().graph.object(self._node_id)
            if not node.caption:
                if self.ctx.clock.now() < self._wait_until - _TIME_EPS_S:
                    self.feedback_message = f"waiting for a close-up caption of {self._node_id}"
                    return Status.RUNNING
                return self._without_caption(node)
            self._ask_again()
        return super().update()

    def _neighbours(self, node: ObjectNode) -> list[ObjectNode]:
        """The other nodes whose centroids lie within ``same_object_radius_m`` of ``node``'s."""
        graph = self.ctx.need_semantic().graph
        x, y = node.centroid[0], node.centroid[1]
        return [
            other
            for other in graph.objects()
            if other.node_id != node.node_id
            and np.hypot(other.centroid[0] - x, other.centroid[1] - y) <= self.confirm.same_object_radius_m
        ]

    def _without_caption(self, node: ObjectNode) -> Status:
        """The wait ended without a caption: FAILURE (the node rejected) when no detection reached it
        or a rejected twin was detected meanwhile, else SUCCESS (the detection stands)."""
        name = self.target.name
        wait = self.confirm.caption_wait_s
        unseen = node.observations <= self._seen_before.get(node.node_id, 0)
        if self.confirm.reject_if_not_redetected and unseen:
            if above_the_eyes(node.centroid[2], self.ctx.eye_height_m):
                # On a vanity above the cameras: from close by its edge hides the object.
                self.feedback_message = f"{node.node_id} is above the cameras: the detection stands"
                return Status.SUCCESS
            return self._reject(node, f"not detected again in {wait:.1f} s by it")
        for other in self._neighbours(node):
            seen_meanwhile = other.observations > self._seen_before.get(other.node_id, 0)
            if seen_meanwhile and other.caption and name in other.rejected_for:
                return self._reject(
                    node, f"its close-up went to {other.node_id}, rejected: {other.caption!r}"
                )
        self.feedback_message = f"no close-up caption of {node.node_id}: the detection stands"
        return Status.SUCCESS

    def _reject(self, node: ObjectNode, reason: str) -> Status:
        """Reject ``node`` for the target after the close look (no verifier call): FAILURE."""
        name = self.target.name
        self.ctx.need_semantic().graph.set_status(node.node_id, ObjectStatus.REJECTED, target=name)
        self.clear(self.ctx.keys.verified)
        self._retire_near(node.centroid[:2])
        self.ctx.emit(
            "verified",
            target=name,
            outcome=str(VerificationOutcome.NONE_MATCHED),
            node=None,
            scores={},
            demoted=[node.node_id],
            reason=f"{node.node_id} {reason}",
        )
        self.feedback_message = f"{node.node_id} {reason}"
        return Status.FAILURE

    def _ask_again(self) -> None:
        """Submit the verified node alone, as a candidate again until the verifier answers."""
        assert self._node_id is not None
        graph = self.ctx.need_semantic().graph
        self._nothing_new, self._wait_until = False, None
        self.clear(self.ctx.keys.verified)
        self._submit([graph.set_status(self._node_id, ObjectStatus.CANDIDATE)])


def _judged_caption(result: VerificationResult) -> str:
    """The caption the verified node was judged on (``""``: none, a detection alone)."""
    return next((view.caption for view in result.candidates if view.node_id == result.node_id), "")
