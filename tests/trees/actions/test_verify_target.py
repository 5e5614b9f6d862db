"""VerifyTarget, tick by tick: synchronous and worker verifier calls, simulated latency,
timeouts, failures, preemption, the ``ready`` filter, and what a verdict does to the memory."""

import threading
import time
from concurrent.futures import Executor, Future, ThreadPoolExecutor

import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.scene_graph import ObjectStatus, SceneGraph
from memory.types import Pose2D
from skills.instances import Detection as InstanceDetection
from skills.instances import InstancePool, RetireReason
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import TargetQuery, VerificationOutcome, VerifierAnswer
from trees.actions.verify_target import ConfirmParams, ConfirmTarget, VerifyTarget, VerifyTargetParams
from trees.fakes import tick_and_advance
from trees.semantic import SemanticMemory

UMBRELLA = TargetQuery("umbrella", attributes=("folding",), avoid=("walking cane",))
# node id -> (confidence, position, caption); ids follow confidence (the strongest is made first).
NODES = {
    "obj_1": (0.9, (4.0, 1.0), "navy folding umbrella"),
    "obj_2": (0.7, (6.0, 3.0), "brown walking cane"),
    "obj_3": (0.5, (2.0, 6.0), ""),
}
FAR_POINT = (8.0, 8.0)  # an instance point near no candidate


class ManualExecutor(Executor):
    """A worker that runs the submitted calls only when told to (or never)."""

    def __init__(self):
        self.jobs = []

    def submit(self, fn, /, *args, **kwargs):
        future = Future()
        self.jobs.append((future, fn, args, kwargs))
        return future

    def run_all(self):
        for future, fn, args, kwargs in self.jobs:
            if future.set_running_or_notify_cancel():
                try:
                    future.set_result(fn(*args, **kwargs))
                except Exception as exc:
                    future.set_exception(exc)
        self.jobs.clear()


class RecordingVerifier:
    """Answers with ``answer`` (or raises it), logging the candidates it was shown."""

    def __init__(self, answer, delay_s=0.0):
        self.answer = answer
        self.delay_s = delay_s
        self.shown = []

    def __call__(self, target, views):
        self.shown.append([v.node_id for v in views])
        if self.delay_s:
            time.sleep(self.delay_s)
        if isinstance(self.answer, BaseException):
            raise self.answer
        return self.answer


def _setup(make_ctx):
    ctx = make_ctx()
    events = []
    ctx.emit = lambda event, /, **data: events.append((event, data))
    grid = ctx.grid
    semantic = SemanticMemory(
        detector=None,
        graph=SceneGraph(),
        instances=InstancePool(),
        vl_book=VLScoreBook(grid.shape, grid.resolution, grid.origin),
        images=ImageMemory(None),
    )
    detections = [
        Detection(
            "umbrella",
            conf,
            (i, 0, i + 1, 1),
            20,
            (xy[0], xy[1], 0.5),
            2.0,
            DetectionRegion(0.0, 0.1, conf),
            "front",
            0.0,
            caption=caption,
        )
        for i, (conf, xy, caption) in enumerate(NODES.values())
    ]
    assert semantic.graph.integrate(detections, Pose2D(1.0, 1.0, 0.0)) == list(NODES)
    points = [InstanceDetection(xy[0], xy[1], conf, "umbrella") for conf, xy, _ in NODES.values()]
    semantic.instances.add([*points, InstanceDetection(*FAR_POINT, 0.6, "umbrella")], 0.0)
    ctx.semantic = semantic
    return ctx, semantic, events


def _answer(node_id, scores=None, reason="caption matches"):
    return VerifierAnswer(
        node_id, scores if scores is not None else {"obj_1": 0.9, "obj_2": 0.2, "obj_3": 0.1}, reason
    )


def _statuses(semantic):
    return {n.node_id: n.status for n in semantic.graph.objects()}


def _verified(ctx):
    bb = py_trees.blackboard.Blackboard
    return bb.get(ctx.keys.verified) if bb.exists(ctx.keys.verified) else None


def _run(leaf, ctx, ticks, dt=0.25):
    return [tick_and_advance(leaf, ctx, dt) for _ in range(ticks)]


def test_sync_verdict_verifies_the_choice_demotes_the_rest_and_retires_their_points(make_ctx) -> None:
    ctx, semantic, events = _setup(make_ctx)
    verifier = RecordingVerifier(_answer("obj_1"))
    leaf = VerifyTarget(ctx, UMBRELLA, verifier)
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert verifier.shown == [["obj_1", "obj_2", "obj_3"]]
    result = _verified(ctx)
    assert result.outcome == VerificationOutcome.VERIFIED and result.node_id == "obj_1"
    assert result.demoted == ("obj_2", "obj_3")
    assert _statuses(semantic) == {
        "obj_1": ObjectStatus.VERIFIED,
        "obj_2": ObjectStatus.REJECTED,
        "obj_3": ObjectStatus.REJECTED,
    }
    assert semantic.graph.object("obj_2").rejected_for == ("umbrella",)
    assert [p.xy for p in semantic.instances.active()] == [FAR_POINT]
    retired = {r.point.xy: r.reason for r in semantic.instances.retired()}
    assert retired == {
        (4.0, 1.0): RetireReason.VERIFIED,
        (6.0, 3.0): RetireReason.REJECTED,
        (2.0, 6.0): RetireReason.REJECTED,
    }
    assert [name for name, _ in events] == ["verify_started", "verified"]
    assert events[0][1]["candidates"] == ["obj_1", "obj_2", "obj_3"]
    assert leaf.feedback_message == "verified obj_1"


def test_top_k_limits_what_the_verifier_sees_and_what_is_demoted(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    verifier = RecordingVerifier(_answer("obj_1", {"obj_1": 0.9, "obj_2": 0.2}))
    leaf = VerifyTarget(ctx, UMBRELLA, verifier, VerifyTargetParams(top_k=2))
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert verifier.shown == [["obj_1", "obj_2"]]
    assert _statuses(semantic)["obj_3"] == ObjectStatus.CANDIDATE
    assert sorted(p.xy for p in semantic.instances.active()) == [(2.0, 6.0), FAR_POINT]


def test_worker_call_keeps_the_leaf_running_until_it_answers(make_ctx) -> None:
    ctx, _, _ = _setup(make_ctx)
    worker = ManualExecutor()
    ctx.worker = worker
    verifier = RecordingVerifier(_answer("obj_1"))
    leaf = VerifyTarget(ctx, UMBRELLA, verifier)
    assert _run(leaf, ctx, 3) == [Status.RUNNING] * 3
    assert verifier.shown == [] and len(worker.jobs) == 1  # submitted once, on start
    worker.run_all()
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert _verified(ctx).node_id == "obj_1"


def test_a_real_thread_worker_answers_without_blocking_the_ticks(make_ctx) -> None:
    ctx, _, _ = _setup(make_ctx)
    release = threading.Event()

    def slow_verifier(target, views):
        release.wait(5.0)
        return _answer("obj_1")

    with ThreadPoolExecutor(max_workers=1) as worker:
        ctx.worker = worker
        leaf = VerifyTarget(ctx, UMBRELLA, slow_verifier)
        assert _run(leaf, ctx, 2) == [Status.RUNNING] * 2
        release.set()
        statuses = []
        deadline = time.monotonic() + 5.0
        while (not statuses or statuses[-1] == Status.RUNNING) and time.monotonic() < deadline:
            statuses.append(tick_and_advance(leaf, ctx))
            time.sleep(0.005)
    assert statuses[-1] == Status.SUCCESS


@pytest.mark.parametrize("wall_delay_s", [0.0, 0.2])
def test_sim_latency_applies_the_answer_exactly_then_whatever_the_model_speed(make_ctx, wall_delay_s) -> None:
    ctx, _, _ = _setup(make_ctx)
    with ThreadPoolExecutor(max_workers=1) as worker:
        ctx.worker = worker
        verifier = RecordingVerifier(_answer("obj_1"), delay_s=wall_delay_s)
        leaf = VerifyTarget(ctx, UMBRELLA, verifier, VerifyTargetParams(sim_latency_s=1.0))
        # Ticks at t = 0, 0.25, 0.5, 0.75 wait; the tick at t = 1.0 (waiting for a slow worker) applies.
        assert _run(leaf, ctx, 5) == [Status.RUNNING] * 4 + [Status.SUCCESS]
    assert ctx.clock.now() == pytest.approx(1.25)


def test_sim_latency_with_a_sync_verifier_still_waits_the_latency(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    leaf = VerifyTarget(
        ctx, UMBRELLA, RecordingVerifier(_answer("obj_1")), VerifyTargetParams(sim_latency_s=0.5)
    )
    assert _run(leaf, ctx, 2) == [Status.RUNNING, Status.RUNNING]
    # The answer is known, but the memory changes only when it is applied.
    assert _statuses(semantic)["obj_1"] == ObjectStatus.CANDIDATE
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]


def test_sim_latency_gives_up_when_the_worker_never_answers(make_ctx) -> None:
    ctx, semantic, events = _setup(make_ctx)
    ctx.worker = ManualExecutor()  # never runs the call
    params = VerifyTargetParams(sim_latency_s=0.25, timeout_s=0.05)  # 0.05 s of wall time to wait
    leaf = VerifyTarget(ctx, UMBRELLA, RecordingVerifier(_answer("obj_1")), params)
    assert _run(leaf, ctx, 2) == [Status.RUNNING, Status.FAILURE]
    assert leaf.feedback_message == "verifier timed out"
    assert ctx.worker.jobs[0][0].cancelled()
    assert events[-1][0] == "verify_timeout"
    assert set(_statuses(semantic).values()) == {ObjectStatus.CANDIDATE}


def test_timeout_fails_after_timeout_s_of_mission_time(make_ctx) -> None:
    ctx, semantic, events = _setup(make_ctx)
    ctx.worker = ManualExecutor()
    leaf = VerifyTarget(ctx, UMBRELLA, RecordingVerifier(_answer("obj_1")), VerifyTargetParams(timeout_s=1.0))
    # t = 0, 0.5, 1.0 (waited 1.0 s, not more): running; t = 1.5: timed out.
    assert _run(leaf, ctx, 4, dt=0.5) == [Status.RUNNING] * 3 + [Status.FAILURE]
    assert leaf.feedback_message == "verifier timed out"
    assert ctx.worker.jobs[0][0].cancelled()
    assert [name for name, _ in events] == ["verify_started", "verify_timeout"]
    assert set(_statuses(semantic).values()) == {ObjectStatus.CANDIDATE}
    assert _verified(ctx) is None


@pytest.mark.parametrize("use_worker", [False, True])
def test_a_verifier_exception_fails_the_leaf_and_changes_nothing(make_ctx, use_worker) -> None:
    ctx, semantic, events = _setup(make_ctx)
    worker = ManualExecutor()
    if use_worker:
        ctx.worker = worker
    leaf = VerifyTarget(ctx, UMBRELLA, RecordingVerifier(RuntimeError("model server down")))
    if use_worker:
        assert _run(leaf, ctx, 1) == [Status.RUNNING]
        worker.run_all()
    assert _run(leaf, ctx, 1) == [Status.FAILURE]
    assert leaf.feedback_message == "verifier failed: model server down"
    assert events[-1][0] == "verify_error" and "model server down" in events[-1][1]["error"]
    assert set(_statuses(semantic).values()) == {ObjectStatus.CANDIDATE}
    assert len(semantic.instances.active()) == 4


def test_preemption_cancels_the_pending_call(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    worker = ManualExecutor()
    ctx.worker = worker
    verifier = RecordingVerifier(_answer("obj_1"))
    leaf = VerifyTarget(ctx, UMBRELLA, verifier)
    assert _run(leaf, ctx, 1) == [Status.RUNNING]
    future = worker.jobs[0][0]
    leaf.stop(Status.INVALID)
    assert future.cancelled()
    worker.run_all()
    assert verifier.shown == []  # the cancelled call never ran
    assert set(_statuses(semantic).values()) == {ObjectStatus.CANDIDATE}


def test_ready_filters_the_candidates_before_top_k(make_ctx) -> None:
    ctx, _, _ = _setup(make_ctx)
    captioned = RecordingVerifier(_answer("obj_1", {"obj_1": 0.9, "obj_2": 0.1}))
    leaf = VerifyTarget(ctx, UMBRELLA, captioned, ready=lambda node: bool(node.caption))
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert captioned.shown == [["obj_1", "obj_2"]]
    # With top_k = 1 the filter still looks past the best nodes for a ready one.
    ctx, _, _ = _setup(make_ctx)
    weakest = RecordingVerifier(_answer("obj_3", {"obj_3": 0.8}))
    params = VerifyTargetParams(top_k=1)
    leaf = VerifyTarget(ctx, UMBRELLA, weakest, params, ready=lambda node: node.node_id == "obj_3")
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert weakest.shown == [["obj_3"]] and _verified(ctx).node_id == "obj_3"


def test_a_ready_node_behind_many_unready_stronger_ones_is_still_proposed(make_ctx) -> None:
    # Twenty far-off detections outrank the one node seen close up (the planner's choice).
    ctx, _, _ = _setup(make_ctx)
    graph = ctx.semantic.graph
    for i in range(20):
        far = Detection("umbrella", 0.95, (0, 0, 1, 1), 20, (10.0 + 3.0 * i, 30.0, 0.5), 9.0,
                        DetectionRegion(0.0, 0.1, 0.95), "front", float(i))
        graph.integrate([far], Pose2D(10.0 + 3.0 * i, 21.0, 1.57))
    assert len(graph.objects()) == 23
    verifier = RecordingVerifier(_answer("obj_3", {"obj_3": 0.8}))
    leaf = VerifyTarget(ctx, UMBRELLA, verifier, VerifyTargetParams(top_k=1), ready=lambda n: n.node_id == "obj_3")
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert verifier.shown == [["obj_3"]]


def test_no_ready_candidate_fails_without_calling_the_verifier(make_ctx) -> None:
    ctx, _, events = _setup(make_ctx)
    verifier = RecordingVerifier(_answer("obj_1"))
    leaf = VerifyTarget(ctx, UMBRELLA, verifier, ready=lambda node: False)
    assert _run(leaf, ctx, 1) == [Status.FAILURE]
    assert leaf.feedback_message == "no candidate for umbrella"
    assert verifier.shown == [] and events == []


def test_an_empty_graph_fails_and_clears_a_stale_verdict(make_ctx) -> None:
    ctx, _, _ = _setup(make_ctx)
    for node_id in NODES:
        ctx.semantic.graph.set_status(node_id, ObjectStatus.REPORTED)  # reported nodes are never proposed
    py_trees.blackboard.Blackboard.set(ctx.keys.verified, "stale verdict of an earlier run")
    leaf = VerifyTarget(ctx, UMBRELLA, RecordingVerifier(_answer("obj_1")))
    assert _run(leaf, ctx, 1) == [Status.FAILURE]
    assert _verified(ctx) is None


def test_none_matched_demotes_every_candidate_and_retires_their_points(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    leaf = VerifyTarget(ctx, UMBRELLA, RecordingVerifier(_answer(None, reason="none is folding")))
    assert _run(leaf, ctx, 1) == [Status.FAILURE]
    assert leaf.feedback_message == "none_matched: none is folding"
    assert set(_statuses(semantic).values()) == {ObjectStatus.REJECTED}
    assert [p.xy for p in semantic.instances.active()] == [FAR_POINT]
    assert {r.reason for r in semantic.instances.retired()} == {RetireReason.REJECTED}
    assert _verified(ctx) is None


def test_an_invalid_answer_fails_and_changes_nothing(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    leaf = VerifyTarget(ctx, UMBRELLA, RecordingVerifier(_answer("obj_9", {"obj_9": 0.9})))
    assert _run(leaf, ctx, 1) == [Status.FAILURE]
    assert leaf.feedback_message.startswith("invalid_answer: chose 'obj_9'")
    assert set(_statuses(semantic).values()) == {ObjectStatus.CANDIDATE}
    assert len(semantic.instances.active()) == 4


def test_sim_latency_counts_whole_tick_periods_despite_float_sums(make_ctx) -> None:
    ctx, _, _ = _setup(make_ctx)
    leaf = VerifyTarget(
        ctx, UMBRELLA, RecordingVerifier(_answer("obj_1")), VerifyTargetParams(sim_latency_s=1.0)
    )
    # Ten 0.1 s ticks sum to 0.9999999999999999 s of mission time: the eleventh tick still applies it.
    assert _run(leaf, ctx, 11, dt=0.1) == [Status.RUNNING] * 10 + [Status.SUCCESS]


# ------------------------------------------------------------------------------- ConfirmTarget


def _verify_uncaptioned_obj_3(ctx):
    """obj_3 is verified on its detection alone (no caption yet); returns the events so far."""
    leaf = VerifyTarget(
        ctx, UMBRELLA, RecordingVerifier(_answer("obj_3", {"obj_1": 0.1, "obj_2": 0.1, "obj_3": 0.9}))
    )
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert _verified(ctx).node_id == "obj_3"


def _caption_close_up(semantic, caption):
    close = Detection(
        "umbrella", 0.6, (0, 0, 4, 4), 400, (2.0, 6.0, 0.5), 1.0, DetectionRegion(0.0, 0.1, 0.6), "front", 5.0,
        caption=caption,
    )  # fmt: skip
    assert semantic.graph.integrate([close], Pose2D(2.0, 5.0, 1.57)) == ["obj_3"]


def test_confirm_rejects_a_node_whose_close_up_caption_names_something_else(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    _caption_close_up(semantic, "royalblue backpack (nylon, zip), about 0.45 m tall")
    verifier = RecordingVerifier(VerifierAnswer(None, {"obj_3": 0.1}, "the caption names backpack"))
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier)
    assert leaf.name == "ConfirmTarget:umbrella"
    assert _run(leaf, ctx, 1) == [Status.FAILURE]
    assert verifier.shown == [["obj_3"]]  # the verified node alone
    assert _statuses(semantic)["obj_3"] == ObjectStatus.REJECTED
    assert _verified(ctx) is None


def test_confirm_keeps_a_node_whose_caption_still_matches(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    _caption_close_up(semantic, "black folding umbrella, about 0.9 m tall")
    verifier = RecordingVerifier(VerifierAnswer("obj_3", {"obj_3": 0.9}, "caption matches"))
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier, VerifyTargetParams(sim_latency_s=0.5))
    assert _run(leaf, ctx, 3) == [Status.RUNNING, Status.RUNNING, Status.SUCCESS]
    assert _verified(ctx).node_id == "obj_3" and _statuses(semantic)["obj_3"] == ObjectStatus.VERIFIED


def test_confirm_asks_nothing_when_the_node_was_verified_on_its_caption(make_ctx) -> None:
    ctx, _, _ = _setup(make_ctx)
    assert _run(VerifyTarget(ctx, UMBRELLA, RecordingVerifier(_answer("obj_1"))), ctx, 1) == [Status.SUCCESS]
    verifier = RecordingVerifier(VerifierAnswer(None, {}, "must not be asked"))
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier)
    assert _run(leaf, ctx, 1) == [Status.SUCCESS]
    assert verifier.shown == [] and _verified(ctx).node_id == "obj_1"


def test_confirm_waits_for_a_first_caption_then_asks_about_it(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    verifier = RecordingVerifier(VerifierAnswer(None, {"obj_3": 0.1}, "the caption names fishing rod"))
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=2.0))
    assert _run(leaf, ctx, 2) == [Status.RUNNING, Status.RUNNING]  # no caption yet: wait by it
    assert verifier.shown == []
    _caption_close_up(semantic, "black fishing rod (fibreglass, reel), about 0.05 m tall")
    assert _run(leaf, ctx, 1) == [Status.FAILURE]  # the caption came: asked, and it is not one
    assert verifier.shown == [["obj_3"]]
    assert _statuses(semantic)["obj_3"] == ObjectStatus.REJECTED and _verified(ctx) is None


def test_confirm_lets_the_detection_stand_when_no_caption_comes_in_time(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    verifier = RecordingVerifier(VerifierAnswer(None, {}, "must not be asked"))
    leaf = ConfirmTarget(
        ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=1.0, reject_if_not_redetected=False)
    )
    # 0.25 s ticks: waiting at 0, 0.25, 0.5, 0.75 s of the wait; at 1.0 s it gives up.
    assert _run(leaf, ctx, 5) == [Status.RUNNING] * 4 + [Status.SUCCESS]
    assert verifier.shown == [] and _verified(ctx).node_id == "obj_3"
    assert _statuses(semantic)["obj_3"] == ObjectStatus.VERIFIED
    no_wait = ConfirmTarget(ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=0.0))
    assert _run(no_wait, ctx, 1) == [Status.SUCCESS]
    with pytest.raises(ValueError, match="caption_wait_s"):
        ConfirmParams(caption_wait_s=-1.0)


def _twin_of_obj_3(semantic, t):
    """A captioned detection 0.7 m from obj_3: node obj_4, the other end of the same long object."""
    twin = Detection(
        "umbrella", 0.6, (0, 0, 4, 4), 400, (2.7, 6.0, 0.5), 1.0, DetectionRegion(0.0, 0.1, 0.6), "front", t,
        caption="olive fishing rod (fibreglass, reel), about 0.05 m tall",
    )  # fmt: skip
    assert semantic.graph.integrate([twin], Pose2D(2.7, 5.0, 1.57)) == ["obj_4"]


def test_confirm_rejects_a_node_whose_close_up_went_to_a_rejected_twin(make_ctx) -> None:
    ctx, semantic, events = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    _twin_of_obj_3(semantic, 1.0)
    semantic.graph.set_status("obj_4", ObjectStatus.REJECTED, target="umbrella")
    verifier = RecordingVerifier(VerifierAnswer(None, {}, "must not be asked"))
    leaf = ConfirmTarget(
        ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=0.5, reject_if_not_redetected=False)
    )
    assert _run(leaf, ctx, 1) == [Status.RUNNING]
    _twin_of_obj_3(semantic, 2.0)  # seen again while waiting: the cameras looked there
    assert _run(leaf, ctx, 2) == [Status.RUNNING, Status.FAILURE]
    assert _statuses(semantic)["obj_3"] == ObjectStatus.REJECTED and _verified(ctx) is None
    assert "umbrella" in semantic.graph.object("obj_3").rejected_for
    assert verifier.shown == [] and events[-1][0] == "verified"
    assert "obj_4" in events[-1][1]["reason"]


def test_confirm_keeps_a_node_whose_rejected_neighbour_was_not_seen_while_waiting(make_ctx) -> None:
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    _twin_of_obj_3(semantic, 1.0)
    semantic.graph.set_status("obj_4", ObjectStatus.REJECTED, target="umbrella")
    leaf = ConfirmTarget(
        ctx,
        UMBRELLA,
        RecordingVerifier(VerifierAnswer(None, {}, "unused")),
        confirm=ConfirmParams(caption_wait_s=0.5, reject_if_not_redetected=False),
    )
    assert _run(leaf, ctx, 3) == [Status.RUNNING, Status.RUNNING, Status.SUCCESS]
    assert _statuses(semantic)["obj_3"] == ObjectStatus.VERIFIED


def _uncaptioned_close_up(semantic, t):
    """A detection of obj_3 from close by that is too small for a caption."""
    close = Detection(
        "umbrella", 0.6, (0, 0, 2, 2), 4, (2.0, 6.0, 0.5), 1.0, DetectionRegion(0.0, 0.1, 0.6), "front", t,
    )  # fmt: skip
    assert semantic.graph.integrate([close], Pose2D(2.0, 5.0, 1.57)) == ["obj_3"]


def test_confirm_rejects_a_node_no_detection_reached_while_waiting_by_it(make_ctx) -> None:
    ctx, semantic, events = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    verifier = RecordingVerifier(VerifierAnswer(None, {}, "must not be asked"))
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=0.5))
    assert _run(leaf, ctx, 3) == [Status.RUNNING, Status.RUNNING, Status.FAILURE]
    assert _statuses(semantic)["obj_3"] == ObjectStatus.REJECTED and _verified(ctx) is None
    assert verifier.shown == [] and "not detected again" in events[-1][1]["reason"]
    # Detected again (too small for a caption): the detection stands.
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=0.5))
    assert _run(leaf, ctx, 1) == [Status.RUNNING]
    _uncaptioned_close_up(semantic, 1.0)
    assert _run(leaf, ctx, 2) == [Status.RUNNING, Status.SUCCESS]
    assert _statuses(semantic)["obj_3"] == ObjectStatus.VERIFIED and _verified(ctx).node_id == "obj_3"


def test_confirm_keeps_a_node_above_the_cameras_that_no_detection_reached(make_ctx) -> None:
    # On a vanity above the cameras the object is hidden from close by: not seeing it again from
    # the approach spot says nothing about it, so the detection stands.
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    ctx.eye_height_m = semantic.graph.object("obj_3").centroid[2] - 0.2
    verifier = RecordingVerifier(VerifierAnswer(None, {}, "must not be asked"))
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=0.5))
    assert _run(leaf, ctx, 3) == [Status.RUNNING, Status.RUNNING, Status.SUCCESS]
    assert _statuses(semantic)["obj_3"] != ObjectStatus.REJECTED and "above the cameras" in leaf.feedback_message
    # With the cameras above it, the same wait rejects it.
    ctx, semantic, _ = _setup(make_ctx)
    _verify_uncaptioned_obj_3(ctx)
    ctx.eye_height_m = semantic.graph.object("obj_3").centroid[2]
    leaf = ConfirmTarget(ctx, UMBRELLA, verifier, confirm=ConfirmParams(caption_wait_s=0.5))
    assert _run(leaf, ctx, 3) == [Status.RUNNING, Status.RUNNING, Status.FAILURE]
