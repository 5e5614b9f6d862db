"""IsCandidateFound: a close-up detection at min_confidence, or a strong one from anywhere."""

import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.scene_graph import ObjectStatus, SceneGraph
from memory.types import Pose2D
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import TargetQuery
from trees.conditions.is_candidate_found import CandidateParams, IsCandidateFound
from trees.semantic import SemanticMemory

UMBRELLA = TargetQuery("umbrella", prompts=("umbrella", "brolly"))
BOOTS = TargetQuery("rain boots")


def _ctx_with(make_ctx, *detections):
    """``detections``: ``(prompt, confidence, (x, y), caption)``, one node each."""
    ctx = make_ctx()
    grid = ctx.grid
    graph = SceneGraph()
    dets = [
        Detection(
            prompt,
            conf,
            (i, 0, i + 1, 1),
            20,
            (xy[0], xy[1], 0.3),
            2.0,
            DetectionRegion(0.0, 0.1, conf),
            "front",
            0.0,
            caption=caption,
        )
        for i, (prompt, conf, xy, caption) in enumerate(detections)
    ]
    graph.integrate(dets, Pose2D(1.0, 1.0, 0.0))
    ctx.semantic = SemanticMemory(
        None, graph, InstancePool(), VLScoreBook(grid.shape, grid.resolution, grid.origin), ImageMemory(None)
    )
    return ctx


def _tick(ctx, targets, params=None, check=None):
    leaf = IsCandidateFound(ctx, targets, params, check)
    leaf.tick_once()
    return leaf


def test_an_empty_memory_has_no_candidate(make_ctx) -> None:
    leaf = _tick(_ctx_with(make_ctx), [UMBRELLA])
    assert leaf.status == Status.FAILURE and leaf.feedback_message == "no candidate yet"


@pytest.mark.parametrize(
    ("confidence", "caption", "found"),
    [
        (0.36, "navy umbrella", True),  # close up, above min_confidence (0.35)
        (0.30, "navy umbrella", False),  # close up, too weak
        (0.70, "", False),  # only seen from afar, under strong_confidence (0.75)
        (0.80, "", True),  # seen from afar but strong
    ],
)
def test_close_up_needs_min_confidence_far_needs_strong(make_ctx, confidence, caption, found) -> None:
    leaf = _tick(_ctx_with(make_ctx, ("brolly", confidence, (4.0, 1.0), caption)), [UMBRELLA])
    assert leaf.status == (Status.SUCCESS if found else Status.FAILURE)


def test_report_on_detection_baselines_need_no_caption(make_ctx) -> None:
    ctx = _ctx_with(make_ctx, ("umbrella", 0.5, (4.0, 1.0), ""))
    params = CandidateParams(min_confidence=0.5, strong_confidence=0.5, need_caption=False)
    assert _tick(ctx, [UMBRELLA], params).status == Status.SUCCESS
    assert (
        _tick(ctx, [UMBRELLA], CandidateParams(min_confidence=0.6, need_caption=False)).status
        == Status.FAILURE
    )


def test_scores_are_for_the_targets_prompts_not_any_detection(make_ctx) -> None:
    # A strong detection of something else is no candidate for the umbrella.
    ctx = _ctx_with(make_ctx, ("walking cane", 0.95, (4.0, 1.0), "brown walking cane"))
    assert _tick(ctx, [UMBRELLA]).status == Status.FAILURE


def test_any_target_with_a_candidate_is_enough_and_is_named(make_ctx) -> None:
    ctx = _ctx_with(
        make_ctx, ("umbrella", 0.2, (4.0, 1.0), "navy umbrella"), ("rain boots", 0.9, (6.0, 2.0), "")
    )
    leaf = _tick(ctx, [UMBRELLA, BOOTS])
    assert leaf.status == Status.SUCCESS
    assert leaf.feedback_message == "rain boots: rain boots (obj_1, 0.90)"


def test_rejected_and_reported_nodes_are_no_candidates(make_ctx) -> None:
    ctx = _ctx_with(
        make_ctx, ("umbrella", 0.9, (4.0, 1.0), "navy umbrella"), ("umbrella", 0.8, (7.0, 1.0), "")
    )
    graph = ctx.semantic.graph
    graph.set_status("obj_1", ObjectStatus.REJECTED, target="umbrella")
    graph.set_status("obj_2", ObjectStatus.REPORTED)
    assert _tick(ctx, [UMBRELLA]).status == Status.FAILURE
    # Rejected only as a look-alike of another target, it is still a candidate for this one.
    ctx2 = _ctx_with(make_ctx, ("umbrella", 0.9, (4.0, 1.0), "navy umbrella"))
    ctx2.semantic.graph.set_status("obj_1", ObjectStatus.REJECTED, target="walking cane")
    assert _tick(ctx2, [UMBRELLA]).status == Status.SUCCESS


def test_a_check_puts_the_question_to_the_planners_view_instead(make_ctx) -> None:
    ctx = _ctx_with(make_ctx, ("umbrella", 0.9, (4.0, 1.0), "navy umbrella"))
    asked = []

    def nothing_yet(targets):
        asked.append([t.name for t in targets])
        return None

    # A node the graph rule would accept does not count when the planner's view has no candidate.
    leaf = _tick(ctx, [UMBRELLA, BOOTS], check=nothing_yet)
    assert leaf.status == Status.FAILURE and leaf.feedback_message == "no candidate yet"
    assert asked == [["umbrella", "rain boots"]]
    leaf = _tick(ctx, [BOOTS], check=lambda targets: "rain boots: rain boots (obj_7, 0.80)")
    assert leaf.status == Status.SUCCESS and leaf.feedback_message == "rain boots: rain boots (obj_7, 0.80)"


def test_a_check_without_targets_is_not_asked(make_ctx) -> None:
    asked = []
    leaf = _tick(_ctx_with(make_ctx), [], check=lambda targets: asked.append(targets) or "anything")
    assert leaf.status == Status.FAILURE and leaf.feedback_message == "no targets"
    assert asked == []
