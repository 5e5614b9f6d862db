"""Symbolic filter then neural verification: ordering, statuses, typed results, look-alikes."""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from executive.plan import Target
from memory.scene_graph import ObjectStatus, SceneGraph
from memory.types import Pose2D
from skills.perception import Detection, DetectionRegion
from skills.verification import (
    CandidateView,
    CaptionVerifier,
    TargetLike,
    TargetQuery,
    VerificationOutcome,
    VerificationParams,
    VerifierAnswer,
    candidate_views,
    symbolic_filter,
    verify,
)


def add(
    graph: SceneGraph, prompt: str, confidence: float, x: float, caption: str = "", pose: Pose2D | None = None
) -> str:
    d = Detection(
        prompt=prompt,
        confidence=confidence,
        bbox=(0, 0, 10, 10),
        pixel_count=100,
        centre_xyz=(x, 0.0, 0.3),
        distance_m=3.0,
        region=DetectionRegion(0.0, 0.1, confidence),
        camera="front",
        t=x,
        caption=caption,
    )
    [node_id] = graph.integrate([d], pose or Pose2D(x, -1.0, 1.5708))
    return node_id


class Scripted:
    """A verifier double that answers a fixed choice and records what it was shown."""

    def __init__(self, choice: str | None, scores: dict[str, float] | None = None) -> None:
        self.choice = choice
        self.scores = scores
        self.shown: list[CandidateView] = []

    def __call__(self, target: TargetLike, candidates: Sequence[CandidateView]) -> VerifierAnswer:
        self.shown = list(candidates)
        scores = self.scores if self.scores is not None else {c.node_id: 0.5 for c in candidates}
        return VerifierAnswer(self.choice, scores, "scripted")


def test_filter_proposes_top_k_by_confidence_and_skips_reported_and_rejected() -> None:
    graph = SceneGraph()
    ids = [add(graph, "rain jacket", c, 3.0 * i) for i, c in enumerate([0.3, 0.8, 0.5, 0.65, 0.9])]
    add(graph, "umbrella", 0.99, 30.0)
    target = TargetQuery("rain jacket")
    assert [n.node_id for n in symbolic_filter(graph, target, k=3)] == [ids[4], ids[1], ids[3]]
    graph.set_status(ids[4], "reported")
    graph.set_status(ids[1], "rejected", target="rain jacket")
    assert [n.node_id for n in symbolic_filter(graph, target, k=3)] == [ids[3], ids[2], ids[0]]
    # A bare name is its own prompt; a plan Target works as well. The node rejected for "rain
    # jacket" is still a candidate for another target with the same prompt.
    assert [n.node_id for n in symbolic_filter(graph, "rain jacket", k=1)] == [ids[3]]
    plan_target = Target(name="raincoat", prompts=["rain jacket"])
    assert [n.node_id for n in symbolic_filter(graph, plan_target, k=1)] == [ids[1]]


def test_verified_choice_gives_the_best_view_pose_and_demotes_the_others() -> None:
    graph = SceneGraph()
    a = add(graph, "rain boots", 0.7, 0.0, pose=Pose2D(0.5, -1.0, 0.25))
    b = add(graph, "rain boots", 0.6, 4.0, pose=Pose2D(4.5, -1.0, 0.75))
    c = add(graph, "rain boots", 0.5, 8.0)
    target = TargetQuery("rain boots")
    candidates = symbolic_filter(graph, target)
    verifier = Scripted(b, {a: 0.2, b: 0.9, c: 0.1})
    result = verify(target, candidates, verifier, graph, image_path=lambda n: f"/run/images/{n}_best.png")
    assert result.ok and result.outcome == VerificationOutcome.VERIFIED
    assert result.node_id == b
    assert result.goal_pose == Pose2D(4.5, -1.0, 0.75)
    assert result.demoted == (a, c)
    assert result.scores == {a: 0.2, b: 0.9, c: 0.1}
    assert graph.object(b).status == ObjectStatus.VERIFIED
    assert graph.object(a).status == ObjectStatus.REJECTED and graph.object(a).rejected_for == ("rain boots",)
    # The verifier saw each candidate's caption, confidence, neighbours and image.
    assert [v.node_id for v in verifier.shown] == [a, b, c]
    assert verifier.shown[1].image_path == f"/run/images/{b}_best.png"
    # Demoted nodes are not proposed again for this target.
    assert [n.node_id for n in symbolic_filter(graph, target)] == [b]


def test_no_candidates_and_none_matched() -> None:
    graph = SceneGraph()
    result = verify("umbrella", [], Scripted(None), graph)
    assert result.outcome == VerificationOutcome.NO_CANDIDATES and not result.ok
    a = add(graph, "umbrella", 0.6, 0.0)
    b = add(graph, "umbrella", 0.5, 3.0)
    keep = verify(
        "umbrella",
        symbolic_filter(graph, "umbrella"),
        Scripted(None),
        graph,
        params=VerificationParams(reject_all_when_none=False),
    )
    assert keep.outcome == VerificationOutcome.NONE_MATCHED and keep.demoted == ()
    assert graph.object(a).status == ObjectStatus.CANDIDATE
    result = verify("umbrella", symbolic_filter(graph, "umbrella"), Scripted(None), graph)
    assert result.outcome == VerificationOutcome.NONE_MATCHED and result.demoted == (a, b)
    assert symbolic_filter(graph, "umbrella") == []


def test_a_choice_below_min_score_counts_as_none() -> None:
    graph = SceneGraph()
    a = add(graph, "mug", 0.6, 0.0)
    result = verify(
        "mug",
        symbolic_filter(graph, "mug"),
        Scripted(a, {a: 0.3}),
        graph,
        params=VerificationParams(min_score=0.5),
    )
    assert result.outcome == VerificationOutcome.NONE_MATCHED and result.node_id is None


@pytest.mark.parametrize(
    ("choice", "scores", "problem"),
    [
        ("obj_9", None, "not among the candidates"),
        (None, {"obj_9": 0.5}, "not shown"),
        ("obj_1", {"obj_1": 1.5}, "outside [0, 1]"),
    ],
)
def test_an_invalid_answer_changes_nothing(
    choice: str | None, scores: dict[str, float] | None, problem: str
) -> None:
    graph = SceneGraph()
    add(graph, "mug", 0.6, 0.0)
    add(graph, "mug", 0.5, 3.0)
    result = verify("mug", symbolic_filter(graph, "mug"), Scripted(choice, scores), graph)
    assert result.outcome == VerificationOutcome.INVALID_ANSWER
    assert problem in result.reason
    assert [n.status for n in graph.objects()] == [ObjectStatus.CANDIDATE, ObjectStatus.CANDIDATE]


def test_a_node_verified_for_another_target_keeps_its_status() -> None:
    graph = SceneGraph()
    a = add(graph, "shoes", 0.8, 0.0)
    b = add(graph, "shoes", 0.7, 3.0)
    graph.set_status(a, "verified")
    verify(
        "running shoes", symbolic_filter(graph, TargetQuery("running shoes", ("shoes",))), Scripted(b), graph
    )
    assert graph.object(a).status == ObjectStatus.VERIFIED
    assert graph.object(b).status == ObjectStatus.VERIFIED


def test_candidate_views_carry_neighbours() -> None:
    graph = SceneGraph()
    boots = add(graph, "rain boots", 0.6, 0.0, caption="yellow rubber rain boots")
    add(graph, "umbrella", 0.6, 0.5)
    [view] = candidate_views(graph, [graph.object(boots)])
    assert view.caption == "yellow rubber rain boots" and view.neighbours == ("next to umbrella",)
    assert view.image_path is None


# ---------------------------------------------------------------------- look-alikes

# (target name, attributes, look-alike to avoid, true caption, look-alike caption, look-alike label)
# In each row the far-away detector scored the look-alike *higher* for the target's prompt.
LOOKALIKES = [
    (
        "rain boots",
        ["rubber", "waterproof"],
        "sneakers",
        "yellow rubber waterproof tall rain boots, about 0.40 m tall",
        "white canvas sneakers with laces, about 0.12 m tall",
    ),
    (
        "rain jacket",
        ["waterproof", "hooded"],
        "leather jacket",
        "gold waterproof hooded nylon rain jacket",
        "black leather biker jacket with a zip",
    ),
    (
        "umbrella",
        ["folding", "waterproof"],
        "walking cane",
        "black waterproof folding umbrella, curved handle",
        "black wooden walking cane, curved handle",
    ),
    (
        "suit",
        ["formal", "wool"],
        "bathrobe",
        "black formal wool tailored suit",
        "white soft terry cloth bathrobe",
    ),
    (
        "measuring tape",
        ["retractable", "metal"],
        "ruler",
        "yellow retractable metal measuring tape",
        "silver metal straight ruler, 30 cm",
    ),
    (
        "dress shoes",
        ["leather", "formal"],
        "slippers",
        "black polished leather formal dress shoes",
        "brown plush fleece-lined slippers",
    ),
    (
        "hammer",
        ["claw", "steel"],
        "mallet",
        "grey steel claw hammer, wooden handle",
        "silver aluminium kitchen mallet, textured head",
    ),
    (
        "tall white trash bin",
        ["tall", "white"],
        "short black trash bin",
        "white plastic tall trash bin with a pedal",
        "black plastic short trash bin, open top",
    ),
    (
        "fire extinguisher",
        ["pressurized", "red"],
        "red thermos",
        "red pressurized metal fire extinguisher with a hose",
        "red insulated stainless steel thermos",
    ),
    (
        "first aid kit",
        ["medical", "cross"],
        "toolbox",
        "red first aid kit, medical, white cross",
        "red metal toolbox with a handle",
    ),
]


@pytest.mark.parametrize(("name", "attributes", "avoid", "true_caption", "fake_caption"), LOOKALIKES)
def test_caption_aware_verification_beats_the_filter_on_lookalikes(
    name: str, attributes: list[str], avoid: str, true_caption: str, fake_caption: str
) -> None:
    graph = SceneGraph()
    # Both answered the target's prompt; the look-alike (seen from afar) scored higher.
    fake = add(graph, name, 0.74, 0.0, caption=fake_caption, pose=Pose2D(0.0, -2.0, 1.57))
    true = add(graph, name, 0.58, 6.0, caption=true_caption, pose=Pose2D(6.0, -1.0, 1.57))
    add(graph, name, 0.41, 12.0, caption=f"a blurry {avoid}")  # a third, weaker look-alike
    target = Target(name=name, prompts=[name], attributes=attributes, avoid=[avoid])
    candidates = symbolic_filter(graph, target, k=3)
    assert candidates[0].node_id == fake  # the filter alone would pick the look-alike
    result = verify(target, candidates, CaptionVerifier(), graph)
    assert result.ok and result.node_id == true
    assert result.goal_pose == Pose2D(6.0, -1.0, 1.57)
    assert result.scores[true] > result.scores[fake]
    assert graph.object(fake).status == ObjectStatus.REJECTED


def test_lookalike_table_filter_alone_is_not_enough() -> None:
    # The table as a whole: verification right on every row, the filter alone right on none.
    filter_right = verifier_right = 0
    for name, attributes, avoid, true_caption, fake_caption in LOOKALIKES:
        graph = SceneGraph()
        add(graph, name, 0.74, 0.0, caption=fake_caption)
        true = add(graph, name, 0.58, 6.0, caption=true_caption)
        target = TargetQuery(name, (name,), tuple(attributes), (avoid,))
        candidates = symbolic_filter(graph, target)
        filter_right += candidates[0].node_id == true
        verifier_right += verify(target, candidates, CaptionVerifier(), graph).node_id == true
    assert verifier_right == len(LOOKALIKES)
    assert filter_right < len(LOOKALIKES)


def test_caption_verifier_scores_and_declines() -> None:
    verifier = CaptionVerifier(min_match=0.5)
    target = TargetQuery("rain boots", attributes=("rubber",), avoid=("sneakers",))
    boots = CandidateView("a", "rain boots", "yellow rubber rain boots", 0.5)
    sneakers = CandidateView("b", "rain boots", "white canvas sneakers", 0.7)
    uncaptioned = CandidateView("c", "rain boots", "", 0.6)
    assert verifier.score(target, boots) == pytest.approx(1.0)
    assert verifier.score(target, sneakers) == 0.0
    assert verifier.score(target, uncaptioned) == pytest.approx(0.6)  # the label names it, no attribute seen
    answer = verifier(target, [sneakers])
    assert answer.node_id is None and answer.scores == {"b": 0.0}
    assert verifier(target, [uncaptioned, boots]).node_id == "a"
