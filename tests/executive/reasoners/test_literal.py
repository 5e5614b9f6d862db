"""The baselines' literal reasoner: the instruction's own nouns, no inference, no verification."""

import pytest

from executive.plan import ExploreTask, GoToTask, MemoryObject, MemorySummary, SubtaskEvent, Target
from executive.planner import TaskPlanner
from executive.reasoners.literal import LiteralReasoner
from executive.reasoners.protocol import Candidate, Reasoner, ReasonerError

RAIN = "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes."


@pytest.fixture(scope="module")
def literal() -> LiteralReasoner:
    return LiteralReasoner()


def _obj(node_id, label, status="candidate", confidence=0.8, target=None):
    return MemoryObject(
        node_id=node_id, label=label, confidence=confidence, status=status, target=target, position=[1.0, 2.0]
    )


@pytest.mark.parametrize(
    ("instruction", "nouns"),
    [
        (RAIN, ["umbrella", "jacket", "shoes"]),  # no "rain jacket", no "rain boots": nothing inferred
        ("Find the red mug in the kitchen.", ["mug"]),
        ("Find the mug next to the kettle.", ["mug"]),  # the kettle is a landmark, not a request
        ("Bring me something to drink.", []),  # an indefinite request has no noun of its own
    ],
)
def test_literal_nouns_are_the_requested_head_nouns(literal, instruction, nouns) -> None:
    assert literal.literal_nouns(instruction) == nouns


def test_decompose_makes_one_literal_target_per_noun_and_explores_for_all(literal) -> None:
    plan = literal.decompose(RAIN, MemorySummary())
    assert plan.targets == [
        Target(name="umbrella", need="literal", prompts=["umbrella"]),
        Target(name="jacket", need="literal", prompts=["jacket"]),
        Target(name="shoes", need="literal", prompts=["shoes"]),
    ]
    assert plan.subtasks == [
        ExploreTask(prompts=["umbrella", "jacket", "shoes"], for_targets=["umbrella", "jacket", "shoes"])
    ]
    assert not plan.done and plan.reasoning == "literal nouns"


def test_decompose_goes_to_a_known_candidate_first(literal) -> None:
    memory = MemorySummary(objects=[_obj("obj_3", "umbrella")])
    plan = literal.decompose("Find an umbrella and a jacket.", memory)
    assert plan.subtasks == [
        GoToTask(target="umbrella", node_id="obj_3"),
        ExploreTask(prompts=["jacket"], for_targets=["jacket"]),
    ]


def test_decompose_without_a_noun_is_a_reasoner_error(literal) -> None:
    with pytest.raises(ReasonerError, match="no object noun"):
        literal.decompose("Bring me something to drink.", MemorySummary())


def test_replan_follows_the_memory(literal) -> None:
    plan = literal.decompose("Find an umbrella and a jacket.", MemorySummary())
    event = SubtaskEvent(subtask=plan.subtasks[0], outcome="succeeded")
    memory = MemorySummary(
        objects=[
            _obj("obj_1", "umbrella", status="reported", target="umbrella"),
            _obj("obj_2", "jacket", status="rejected", target="jacket"),
            _obj("obj_4", "jacket", confidence=0.6, target="jacket"),
        ]
    )
    after = literal.replan("Find an umbrella and a jacket.", plan, memory, event)
    assert after.targets == plan.targets  # reported targets stay listed
    assert after.subtasks == [GoToTask(target="jacket", node_id="obj_4")]
    done = MemorySummary(
        objects=[
            _obj("obj_1", "umbrella", status="reported", target="umbrella"),
            _obj("obj_4", "jacket", status="reported", target="jacket"),
        ]
    )
    final = literal.replan("Find an umbrella and a jacket.", after, done, event)
    assert final.done and final.subtasks == [] and final.targets == plan.targets
    assert final.reasoning == "umbrella: reported 1/1; jacket: reported 1/1"


def test_verify_takes_the_most_confident_candidate(literal) -> None:
    target = Target(name="shoes", prompts=["shoes"])
    candidates = [
        Candidate(node_id="obj_1", label="shoes", caption="rain boots", confidence=0.6),
        Candidate(node_id="obj_2", label="shoes", caption="white sneakers", confidence=0.7),
    ]
    answer = literal.verify(target, candidates)
    assert answer.node_id == "obj_2"
    assert answer.scores == {"obj_1": 0.6, "obj_2": 0.7}
    assert literal.verify(target, []).node_id is None


def test_rooms_stay_unlabelled(literal) -> None:
    assert literal.label_room(["stove", "fridge", "kettle"]) == "unknown"


def test_it_is_a_reasoner_whose_answers_the_planner_accepts(literal) -> None:
    assert isinstance(literal, Reasoner)
    planner = TaskPlanner(literal, fallback=literal)
    plan = planner.first_plan(RAIN, MemorySummary())
    assert [t.name for t in plan.targets] == ["umbrella", "jacket", "shoes"]
    candidates = [Candidate(node_id="obj_1", label="jacket", confidence=0.9)]
    assert planner.verify(plan.target("jacket"), candidates).node_id == "obj_1"
    assert planner.fallback_count == 0 and all(call["valid"] for call in planner.calls)
