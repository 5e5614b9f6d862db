"""The embedded NeSy reasoner with real MiniLM embeddings (loaded once for this module)."""

from __future__ import annotations

import statistics
import time

import pytest

from executive.plan import ExploreTask, GoToTask, MemoryObject, MemorySummary, Plan, SubtaskEvent
from executive.reasoners.embedded import EmbeddedReasoner
from executive.reasoners.protocol import Candidate, Reasoner, ReasonerError
from skills.embeddings import shared_embedder

EMPTY = MemorySummary()


@pytest.fixture(scope="module")
def reasoner() -> EmbeddedReasoner:
    return EmbeddedReasoner(embedder=shared_embedder())


def test_the_default_reasoner_shares_the_process_model_and_its_banks(
    reasoner: EmbeddedReasoner, monkeypatch: pytest.MonkeyPatch
) -> None:
    embedder = shared_embedder()  # what the simulated detector gets in runs (executive.runner)

    def refuse(texts: list[str]) -> None:
        raise AssertionError(f"a second reasoner re-encoded {len(texts)} texts")

    monkeypatch.setattr(embedder, "_encode", refuse)
    second = EmbeddedReasoner()  # no model load and no bank encode: both are the process's
    assert second.embedder is reasoner.embedder is embedder


def _names(plan: Plan) -> set[str]:
    return {target.name for target in plan.targets}


def test_it_is_a_reasoner(reasoner: EmbeddedReasoner) -> None:
    assert isinstance(reasoner, Reasoner)


def test_the_paper_example_refines_each_requested_item(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose(
        "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes.",
        EMPTY,
    )
    assert [target.name for target in plan.targets] == ["umbrella", "rain jacket", "rain boots"]
    boots = plan.target("rain boots")
    assert boots.need == "rain"
    assert {"waterproof", "rubber"} <= set(boots.attributes)
    assert "sneakers" in boots.avoid
    assert plan.target("rain jacket").prompts[:2] == ["rain jacket", "raincoat"]
    (explore,) = plan.subtasks
    assert isinstance(explore, ExploreTask)
    assert explore.for_targets == ["umbrella", "rain jacket", "rain boots"]


def test_hierarchical_search_expands_tools_in_the_garage(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("Check the garage for tools.", EMPTY)
    assert _names(plan) == {"hammer", "wrench", "screwdriver", "measuring tape"}
    assert isinstance(plan.subtasks[0], ExploreTask)
    assert plan.subtasks[0].room_hint == "garage"


def test_implicit_semantics(reasoner: EmbeddedReasoner) -> None:
    tape = reasoner.decompose("Find something to measure the perimeter of a pipe.", EMPTY)
    assert _names(tape) == {"measuring tape"}
    assert "ruler" in tape.targets[0].avoid
    assert _names(
        reasoner.decompose("Rob is attending a black-tie party tonight; help him get dressed.", EMPTY)
    ) == {
        "suit",
        "dress shoes",
        "bow tie",
    }
    sunburn = reasoner.decompose("We are at the beach; find a towel and something for sunburn.", EMPTY)
    assert _names(sunburn) == {"beach towel", "sunscreen"}  # "something" asks for one object


def test_uncommon_descriptions_keep_their_attributes(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("Find the tall white trash bin.", EMPTY)
    (bin_,) = plan.targets
    assert bin_.name == "trash bin"
    assert bin_.attributes == ["tall", "white"]
    assert bin_.prompts[0] == "tall white trash bin"


def test_open_vocabulary_targets(reasoner: EmbeddedReasoner) -> None:
    assert _names(reasoner.decompose("Find Anna a flux capacitor.", EMPTY)) == {"flux capacitor"}
    # No KB context: the vocabulary answers, minus what the instruction merely mentions.
    hedge = reasoner.decompose("I want to cut the hedge.", EMPTY)
    assert _names(hedge) == {"hedge trimmer"}
    assert hedge.targets[0].need == "inferred"


@pytest.mark.parametrize(
    ("instruction", "context", "target"),
    [
        ("The forecast calls for showers all afternoon; find Rob a coat.", "rain", "rain jacket"),
        ("It's bitterly chilly outside today, find me a coat.", "cold weather", "winter coat"),
        ("The boss is coming over for a fancy dinner, make Rob look presentable.", "black-tie event", "suit"),
        ("He sliced his thumb open while chopping onions.", "first aid", "first aid kit"),
        ("The lawn looks shaggy and untidy.", "lawn mowing", "lawn mower"),
        ("I can't see a thing, the electricity just died.", "power outage", "flashlight"),
    ],
)
def test_unseen_phrasings_reach_the_right_context(
    reasoner: EmbeddedReasoner, instruction: str, context: str, target: str
) -> None:
    grounding = reasoner.ground(instruction)
    best = grounding.contexts[0]
    assert best.context.name == context
    assert best.cue is None  # reached by similarity, no cue word of the KB
    assert target in {t.name for t in grounding.targets}


def test_existing_candidates_become_go_to_in_the_first_plan(reasoner: EmbeddedReasoner) -> None:
    memory = MemorySummary(
        objects=[
            MemoryObject(
                node_id="u1", label="umbrella", confidence=0.8, position=[1.0, 1.0], best_view_pose=[0, 1, 0]
            ),
        ]
    )
    plan = reasoner.decompose("Find an umbrella and a laptop.", memory)
    assert isinstance(plan.subtasks[0], GoToTask)
    assert plan.subtasks[0].node_id == "u1" and plan.subtasks[0].pose == [0.0, 1.0, 0.0]
    event = SubtaskEvent(subtask=plan.subtasks[0], outcome="failed", reason="no path")
    after = reasoner.replan("Find an umbrella and a laptop.", plan, memory, event)
    assert [task.kind for task in after.subtasks] == ["explore"]  # the failed node is skipped


def test_an_empty_instruction_is_a_reasoner_error(reasoner: EmbeddedReasoner) -> None:
    with pytest.raises(ReasonerError, match="empty instruction"):
        reasoner.decompose("  ?! ", EMPTY)


def test_verify_picks_the_caption_that_matches_among_look_alikes(reasoner: EmbeddedReasoner) -> None:
    boots = reasoner.decompose("It is raining, find my shoes.", EMPTY).target("rain boots")
    candidates = [
        Candidate(node_id="sneakers", label="rain boots", caption="white canvas sneakers", confidence=0.9),
        Candidate(
            node_id="boots", label="rain boots", caption="yellow rubber waterproof rain boots", confidence=0.6
        ),
    ]
    verdict = reasoner.verify(boots, candidates)
    assert verdict.node_id == "boots"
    assert verdict.scores["boots"] > verdict.scores["sneakers"] + 0.3
    alone = reasoner.verify(boots, candidates[:1])
    assert alone.node_id is None and 0.0 <= alone.scores["sneakers"] < reasoner.params.verify_threshold
    assert reasoner.verify(boots, []).node_id is None


def test_verify_weighs_the_attributes_that_matter(reasoner: EmbeddedReasoner) -> None:
    suit = reasoner.decompose("There's a formal gala tonight; find Rob a jacket.", EMPTY).target("suit")
    assert "formal" in suit.attributes
    verdict = reasoner.verify(
        suit,
        [
            Candidate(node_id="hoodie", label="suit", caption="grey cotton hoodie, casual", confidence=0.8),
            Candidate(node_id="suit", label="suit", caption="black formal wool suit jacket", confidence=0.5),
        ],
    )
    assert verdict.node_id == "suit"


@pytest.mark.parametrize(
    ("labels", "room"),
    [
        (["stove", "refrigerator", "sink"], "kitchen"),
        (["bed", "pillow", "wardrobe"], "bedroom"),
        (["toilet", "towel", "shampoo"], "bathroom"),
        (["car", "workbench", "hammer"], "garage"),
        (["sofa", "television", "rug"], "living room"),
    ],
)
def test_label_room(reasoner: EmbeddedReasoner, labels: list[str], room: str) -> None:
    assert reasoner.label_room(labels) == room


def test_label_room_without_objects(reasoner: EmbeddedReasoner) -> None:
    assert reasoner.label_room([]) == "unknown"


def test_decomposition_takes_at_most_50_ms(reasoner: EmbeddedReasoner) -> None:
    instructions = [
        "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes.",
        "Check the garage for tools.",
        "Find something to measure the perimeter of a pipe.",
        "There seems to be a man in white, find him.",
        "Grandpa is flying abroad on holiday tomorrow; find what he needs for the trip.",
        "I want to cut the hedge.",
    ]
    best_of_three = []
    for instruction in instructions:
        times = []
        for _ in range(3):  # best of three: the machine is shared, the code is not slower
            start = time.perf_counter()
            reasoner.decompose(instruction, EMPTY)
            times.append((time.perf_counter() - start) * 1000.0)
        best_of_three.append(min(times))
    assert statistics.median(best_of_three) <= 50.0, best_of_three


@pytest.mark.parametrize(
    ("instruction", "targets"),
    [
        # The purposes choose among the category's tools instead of expanding all of them.
        ("Check the garage for tools: I need something to cut metal and something to turn screws.",
         {"hacksaw", "screwdriver"}),
        ("Check the garage for tools. I want to tighten a nut and then cut a plank.", {"wrench", "saw"}),
        # Each "something to X" is grounded on its own, through the objects' uses.
        ("Find something to sweep the floor with and something to brush my teeth.", {"broom", "toothbrush"}),
        # A relative clause chooses among the refinements of a generic noun.
        ("Bring me the jacket that keeps me warm in the snow.", {"winter coat"}),
        ("Find the thing she rides to school.", {"bicycle"}),
    ],
)  # fmt: skip
def test_purposes_and_relative_clauses_choose_objects(
    reasoner: EmbeddedReasoner, instruction: str, targets: set[str]
) -> None:
    assert _names(reasoner.decompose(instruction, EMPTY)) == targets


@pytest.mark.parametrize(
    ("instruction", "targets"),
    [
        # Novel concepts (no KB context): written for these mechanisms, not taken from any eval set.
        # A purpose verb names its instrument through a derived name word ("mix" -> mixer).
        ("Mum wants to mix the batter for pancakes.", {"mixer"}),
        # A bare purpose asks for one object: no second target for the same need.
        ("The kids want to sled down the hill after lunch.", {"sled"}),
        ("The kids want to skip in the playground during the break.", {"jump rope"}),
        # A collective request ("the equipment", "his gear") takes the few objects that serve it.
        ("We want to play badminton in the garden after lunch; find the equipment.",
         {"badminton racket", "shuttlecock"}),
        ("My nephew wants to play baseball this weekend; get his gear.", {"baseball glove", "baseball bat"}),
    ],
)  # fmt: skip
def test_novel_purposes_are_grounded_by_use_and_word_stems(
    reasoner: EmbeddedReasoner, instruction: str, targets: set[str]
) -> None:
    assert _names(reasoner.decompose(instruction, EMPTY)) == targets


def test_the_lexical_bonus_favours_the_instrument_named_for_the_purpose_verb(
    reasoner: EmbeddedReasoner,
) -> None:
    parsed = reasoner.parser.parse("Mum wants to mix the batter for pancakes.")
    bonus = reasoner._lexical_bonus(parsed)
    index = reasoner.knowledge.vocabulary.names.index
    # "mix" -> mix*er*, mix*ing* bowl: derived name words; the cake tin shares no stem.
    assert bonus[index("mixer")] > 0.0 and bonus[index("mixing bowl")] > 0.0
    assert bonus[index("cake tin")] == 0.0
    assert float(bonus.max()) <= reasoner.params.lexical_weight * reasoner.params.lexical_cap
