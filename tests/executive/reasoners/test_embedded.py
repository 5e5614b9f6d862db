"""The embedded NeSy reasoner with real MiniLM embeddings (loaded once for this module)."""

from __future__ import annotations

import statistics
import time

import numpy as np
import pytest

from executive.plan import ExploreTask, GoToTask, MemoryObject, MemorySummary, Plan, SubtaskEvent, Target
from executive.reasoner_eval import SETS, load_cases
from executive.reasoners.embedded import (
    ContextMatch,
    CueIndex,
    EmbeddedReasoner,
    EmbeddedReasonerParams,
    _cue_present,
    _object_referent,
    _quoted_first,
    _without_bare_place,
    _without_modified_cues,
)
from executive.reasoners.knowledge import Context, ContextObject, default_knowledge
from executive.reasoners.protocol import Candidate, Reasoner, ReasonerError
from executive.reasoners.text import tokenize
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


def test_a_caption_naming_the_target_implies_its_knowledge_base_attributes(reasoner: EmbeddedReasoner) -> None:
    # The KB's measuring tape is "flexible"; the scene's caption never says so (factory-pipe).
    tape = reasoner.decompose("I need to measure the perimeter of a pipe.", EMPTY).target("measuring tape")
    assert "flexible" in tape.attributes
    caption = "yellow measuring tape (retractable, metal tape, 8 m, tool), about 0.09 m tall"
    named = reasoner.verify(tape, [Candidate(node_id="tape", label="measuring tape", caption=caption, confidence=0.9)])
    assert named.node_id == "tape"
    # An instruction's own attribute is not implied by the name: it must be read in the caption.
    bin_target = reasoner.decompose("Find the tall white trash bin.", EMPTY).targets[0]
    assert "tall" in bin_target.attributes
    short = Candidate(node_id="bin", label="trash bin", caption="white trash bin (plastic), about 0.4 m", confidence=0.9)
    tall = Candidate(node_id="bin", label="trash bin", caption="tall white trash bin (plastic)", confidence=0.9)
    assert reasoner.verify(bin_target, [short]).scores["bin"] < reasoner.verify(bin_target, [tall]).scores["bin"]


def test_an_unknown_head_keeps_its_colour_and_is_grounded_by_meaning(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("Bring the grey ear defenders from the workshop.", EMPTY)
    assert [(target.name, target.attributes) for target in plan.targets] == [("earmuffs", ["grey"])]
    # With no name near enough, the head itself is the target, never the colour.
    kneeler = reasoner.decompose("Bring me the green garden kneeler.", EMPTY).targets
    assert [(target.name, target.attributes) for target in kneeler] == [("garden kneeler", ["green"])]


def test_find_it_grounds_the_object_named_before(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("Somebody dropped a green thermos near the stairs. Please find it.", EMPTY)
    assert [(target.name, target.attributes) for target in plan.targets] == [("thermos", ["green"])]


FIRST_AID = Target(
    name="first aid kit",
    need="first aid",
    prompts=["first aid kit", "medical kit", "first-aid kit"],
)
UMBRELLA = "black umbrella (waterproof, folding, nylon canopy, curved handle), about 0.89 m tall"


def _one(caption: str, label: str = "first aid kit", node_id: str = "obj_5") -> list[Candidate]:
    return [Candidate(node_id=node_id, label=label, caption=caption, confidence=0.5655)]


def test_verify_rejects_a_caption_that_names_another_object_whatever_the_label(
    reasoner: EmbeddedReasoner,
) -> None:
    # The detector scored an umbrella 0.57 for "first aid kit"; the close-up caption says umbrella.
    verdict = reasoner.verify(FIRST_AID, _one(UMBRELLA))
    assert verdict.node_id is None
    assert verdict.scores == {"obj_5": 0.0}
    assert "umbrella" in verdict.reason and "first aid kit" in verdict.reason
    # A free-form VLM caption is read the same way.
    free = reasoner.verify(FIRST_AID, _one("a black umbrella leaning against the wall"))
    assert free.node_id is None and free.scores["obj_5"] == 0.0


def test_verify_accepts_the_object_the_caption_names(reasoner: EmbeddedReasoner) -> None:
    kit = "white first aid kit (plastic, red cross, first aid), about 0.25 m tall"
    verdict = reasoner.verify(FIRST_AID, _one(kit, node_id="kit") + _one(UMBRELLA))
    assert verdict.node_id == "kit"
    assert verdict.scores["kit"] >= reasoner.params.verify_threshold and verdict.scores["obj_5"] == 0.0
    # A prompt's synonym ("medical kit") in the caption names the same object.
    assert reasoner.verify(FIRST_AID, _one("a green medical kit on a shelf")).node_id == "obj_5"


def test_verify_accepts_a_synonym_and_a_kind_of_the_target_but_not_a_sibling(
    reasoner: EmbeddedReasoner,
) -> None:
    jacket = Target(name="rain jacket", need="rain", prompts=["rain jacket", "raincoat"])
    assert reasoner.verify(jacket, _one("yellow raincoat (hooded), about 0.9 m tall", "rain jacket")).node_id
    # The caption may name only the head noun of the target ("jacket" for a rain jacket) ...
    assert reasoner.read_caption(jacket, _one("a yellow jacket with a hood")[0]).rejection is None
    # ... or a kind of it: rain boots are shoes (the KB's is_a), a leather jacket is a jacket.
    shoes = Target(name="shoes", prompts=["shoes"])
    assert reasoner.read_caption(shoes, _one("yellow rain boots")[0]).rejection is None
    plain = Target(name="jacket", prompts=["jacket"])
    assert reasoner.read_caption(plain, _one("brown leather jacket")[0]).rejection is None
    # ... or a kind of it by one of its vocabulary aliases: "teddy bear | plush toy" is a toy.
    toy = Target(name="toy", prompts=["soft toy", "toy"], attributes=["soft"])
    assert reasoner.read_caption(toy, _one("tan teddy bear (plush, toy, soft)")[0]).rejection is None
    assert reasoner.read_caption(toy, _one("white coffee mug (ceramic)")[0]).rejection is not None
    # Two kinds of the same thing are different objects.
    boots = Target(name="rain boots", need="rain", prompts=["rain boots"])
    assert reasoner.verify(boots, _one("white snow boots (insulated)", "rain boots")).node_id is None


def test_verify_scores_the_target_in_the_wrong_colour_low(reasoner: EmbeddedReasoner) -> None:
    black = Target(name="umbrella", prompts=["black umbrella", "umbrella"], attributes=["black"])
    white = reasoner.verify(black, _one("white umbrella (folding), about 0.9 m tall", "black umbrella"))
    assert white.node_id is None
    assert white.scores["obj_5"] <= reasoner.params.wrong_colour_score
    assert "white" in white.reason
    assert reasoner.verify(black, _one(UMBRELLA, "black umbrella")).node_id == "obj_5"
    # Gray is no black (shading scales a colour; black stays black), navy and charcoal may be.
    gray = reasoner.verify(black, _one("gray umbrella (folding), about 0.9 m tall", "black umbrella"))
    assert gray.node_id is None and "gray" in gray.reason
    navy = reasoner.verify(black, _one("navy umbrella (folding), about 0.9 m tall", "black umbrella"))
    assert navy.node_id == "obj_5"


def test_verify_rejects_a_look_alike_the_target_must_avoid(reasoner: EmbeddedReasoner) -> None:
    boots = Target(
        name="rain boots",
        need="rain",
        prompts=["rain boots"],
        attributes=["waterproof", "rubber"],
        avoid=["sneakers", "sandals"],
    )
    verdict = reasoner.verify(boots, _one("white canvas sneakers, about 0.12 m tall", "rain boots"))
    assert verdict.node_id is None and verdict.scores["obj_5"] == 0.0
    assert "look-alike" in verdict.reason


def test_verify_without_a_caption_scores_the_label(reasoner: EmbeddedReasoner) -> None:
    verdict = reasoner.verify(FIRST_AID, _one(""))
    assert reasoner.read_caption(FIRST_AID, _one("")[0]).subject is None
    assert verdict.node_id == "obj_5"
    assert verdict.scores["obj_5"] == pytest.approx(reasoner._match_score(FIRST_AID, _one("")[0]))
    # A caption that names no vocabulary object ("pen holder": the head is "holder") rules nothing out.
    assert reasoner.read_caption(FIRST_AID, _one("black pen holder")[0]).rejection is None


def test_verify_of_a_target_outside_the_vocabulary_rejects_only_unrelated_names(
    reasoner: EmbeddedReasoner,
) -> None:
    supplies = Target(name="medical supplies", prompts=["medical supplies"])
    assert reasoner.read_caption(supplies, _one("white first aid kit")[0]).rejection is None
    assert reasoner.read_caption(supplies, _one(UMBRELLA)[0]).rejection is not None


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


@pytest.mark.parametrize(
    ("name", "caption"),
    [
        ("measuring tape", "firewood bundle (dry, split logs), about 0.3 m tall"),
        ("hammer", "brown package (cardboard, taped), about 0.3 m tall"),
    ],
)
def test_a_caption_of_an_object_outside_the_vocabulary_is_not_the_target(reasoner, name, caption) -> None:
    # The detector label always matches the prompt; only the caption says what the object is.
    target = Target(name=name, prompts=[name])
    candidate = Candidate(node_id="obj_1", label=name, caption=caption, confidence=0.7)
    assert reasoner.verify(target, [candidate]).node_id is None


def test_a_bare_purpose_with_a_merely_similar_context_takes_what_serves_it(
    reasoner: EmbeddedReasoner,
) -> None:
    # "Repairs" is only similar (no cue word): its hammer loses to the object the verb names.
    plan = reasoner.decompose("I need to drill a hole in the wall for a new shelf.", EMPTY)
    assert _names(plan) == {"power drill"}


def test_a_situation_without_a_purpose_is_matched_against_uses(reasoner: EmbeddedReasoner) -> None:
    # No request, no purpose, no context: what the objects are for ("press wrinkles out of clothes")
    # decides, not how their names sound.
    plan = reasoner.decompose("My shirt is badly wrinkled and I have a meeting in an hour.", EMPTY)
    assert _names(plan) == {"iron"}


def test_a_request_ending_on_its_preposition_favours_the_use_with_that_preposition(
    reasoner: EmbeddedReasoner,
) -> None:
    index = reasoner._name_index
    weight = reasoner.params.stranded_preposition_bonus
    write_with = reasoner._stranded_preposition_bonus("something to write with")
    assert write_with[index["pen"]] == weight  # "write with ink"
    assert write_with[index["notebook"]] == 0.0  # "write notes in"
    write_in = reasoner._stranded_preposition_bonus("something to write in")
    assert write_in[index["notebook"]] == weight and write_in[index["pen"]] == 0.0
    assert not reasoner._stranded_preposition_bonus("something to write a letter").any()
    # MiniLM alone ranks the new colleague's notebook above the pen for "nothing to write with".
    plan = reasoner.decompose("A new colleague starts tomorrow and her desk has nothing to write with.", EMPTY)
    assert _names(plan) == {"pen"}


def test_a_purpose_that_is_only_a_deadline_does_not_outweigh_the_situation(
    reasoner: EmbeddedReasoner,
) -> None:
    # "to leave in ten minutes" parses as a purpose; blended with the situation it made a towel
    # (for a quick wash) the best use. The situation alone counts too: creases -> an iron.
    parsed = reasoner.parser.parse("My shirt is all creased and I have to leave in ten minutes.")
    assert parsed.purposes == ("to leave in ten minutes",)
    plan = reasoner.decompose("My shirt is all creased and I have to leave in ten minutes.", EMPTY)
    assert _names(plan) == {"iron"}


@pytest.mark.parametrize(
    "instruction",
    ["Where did I leave the stapler?", "Is the stapler in the kitchen?", "Do we have a stapler?"],
)
def test_a_question_about_an_object_targets_that_object(reasoner: EmbeddedReasoner, instruction: str) -> None:
    # Not a neighbour of the merely mentioned object ("staples"): the question asks for it.
    assert _names(reasoner.decompose(instruction, EMPTY)) == {"stapler"}


def test_a_used_up_object_is_the_target(reasoner: EmbeddedReasoner) -> None:
    assert _names(reasoner.decompose("We're out of toilet paper in the bathroom.", EMPTY)) == {"toilet paper"}


# --- reading the suites' kinds of phrasing by general means (phrasings of our own, not the suites')


@pytest.mark.parametrize(
    ("instruction", "targets"),
    [
        # A cue word that qualifies a generic object noun ("formal outfit") does not make it an event,
        # and the active context refines it before any near synonym of the phrase ("formal dress").
        ("A black-tie ball is on Saturday; find the formal outfit.", {"suit"}),
        # A generic noun that one KB object alone refines names that object, context or not.
        ("Grandad slipped on the ice. Bring the medical supplies from the cupboard.", {"first aid kit"}),
        ("Bring me my warm drink from the car.", {"thermos"}),
        # "them" is the situation the cue word names: the curtains are the fire to put out.
        ("The curtains are ablaze! Find something to put them out.", {"fire extinguisher"}),
        # A context evoked only inside another request ("the novel she was reading") does not choose
        # for "something warm for her feet".
        ("Bring the novel she was reading and something warm for her feet.", {"book", "wool socks"}),
        (
            "We are taking the kayak out on the river. Find what we need to row it and to stay afloat "
            "if it capsizes.",
            {"oar", "life jacket"},
        ),
        # "the tool we use to ..." says itself what it is for; "tool" is loose, so an object outside
        # the tool sections that fits clearly better wins.
        ("Find the tool we use to lift the car.", {"car jack"}),
        # A container that the goods are packed into is what is wanted; the other goal takes its object.
        ("Find a ruler to draw a straight line and then pack everything into her school bag.",
         {"ruler", "backpack"}),
        # A stated difficulty keeps only the context's objects that overcome it.
        ("Grandpa wants to do the crossword but he can't read the tiny letters. Find what will help him.",
         {"reading glasses"}),
        # An idiom spelled out ("easy to see" -> highly visible) before it is embedded.
        ("The road crew needs something that makes them easy for drivers to see.", {"safety vest"}),
        # A work site refines the generic helmet into the hard hat.
        ("She needs a helmet for the construction site tour.", {"hard hat"}),
        # A delivery addressed to the user is to be collected.
        ("A package was delivered this morning.", {"package"}),
    ],
)  # fmt: skip
def test_general_readings_of_abstract_requests(
    reasoner: EmbeddedReasoner, instruction: str, targets: set[str]
) -> None:
    assert _names(reasoner.decompose(instruction, EMPTY)) == targets


def test_a_collective_request_with_two_goals_takes_one_object_per_goal(reasoner: EmbeddedReasoner) -> None:
    names = _names(reasoner.decompose("Find what we need to chop the firewood and to light the campfire.", EMPTY))
    assert len(names) == 2 and "axe" in names and names & {"lighter", "matches"}


def test_a_pronoun_means_the_situation_only_when_no_object_is_named_after_the_cue(
    reasoner: EmbeddedReasoner,
) -> None:
    fire = reasoner.parser.parse("The bin caught fire near the sheds. Find something to put it out.")
    request = next(item for item in fire.items if item.indefinite)
    contexts = reasoner.ground(fire.text).contexts
    active = [match for match in contexts if match.cue]
    # "near the sheds" is a place, so "it" still means the fire.
    assert reasoner._situation_referent(request, active, fire) == "fire"
    pegs = reasoner.parser.parse(
        "We reached the campsite and the tent pegs are too loose. Find something to knock them in with."
    )
    request = next(item for item in pegs.items if item.indefinite)
    active = [match for match in reasoner.ground(pegs.text).contexts if match.cue]
    assert reasoner._situation_referent(request, active, pegs) is None  # "them" are the pegs


def test_a_tool_category_without_its_own_purpose_still_serves_the_listed_goals(
    reasoner: EmbeddedReasoner,
) -> None:
    # "tools" with goals stated apart: one tool per goal, from the tool sections (no widening).
    plan = reasoner.decompose(
        "Check the garage for tools. I have to bore a hole and then tighten a nut.", EMPTY
    )
    assert _names(plan) == {"power drill", "wrench"}


def test_verify_reads_the_new_names_and_aliases(reasoner: EmbeddedReasoner) -> None:
    earmuffs = Target(name="earmuffs", prompts=["orange earmuffs", "earmuffs"], attributes=["orange"])
    assert reasoner.verify(earmuffs, _one("orange earmuffs (hearing protection, padded)", "earmuffs")).node_id
    assert reasoner.verify(earmuffs, _one("orange traffic cone (plastic)", "earmuffs")).node_id is None
    jack = Target(name="pallet jack", prompts=["pallet jack", "pallet truck"])
    assert reasoner.verify(jack, _one("red pallet jack (hydraulic, steel forks)", "pallet jack")).node_id
    # A pallet is no pallet jack any more: the two are different objects of a warehouse.
    assert reasoner.verify(jack, _one("brown pallet (wooden)", "pallet jack")).node_id is None
    package = Target(name="package", prompts=["package", "parcel"])
    assert reasoner.verify(package, _one("brown parcel (cardboard, taped)", "package")).node_id
    assert reasoner.verify(package, _one("white envelope (paper)", "package")).node_id is None
    firewood = Target(name="firewood", prompts=["firewood", "firewood bundle"])
    assert reasoner.verify(firewood, _one("brown firewood bundle (logs, tied)", "firewood")).node_id
    assert reasoner.verify(firewood, _one("silver camp stove (gas burner)", "firewood")).node_id is None


# --- round 4 (issue 6): a broader knowledge base and the mechanisms it needed --------------------


def _context(name: str, cues: tuple[str, ...] = (), objects: tuple[str, ...] = ("box",)) -> Context:
    return Context(name, cues, (f"{name} phrase",), tuple(ContextObject(obj) for obj in objects))


def test_the_cue_index_finds_the_first_cue_of_each_context_in_file_order(reasoner: EmbeddedReasoner) -> None:
    index = CueIndex(
        [_context("a", ("walk the dog", "dogs")), _context("b", ("fire",)), _context("c", ("x y",))]
    )
    parsed = reasoner.parser.parse("Walk the dog past the fire hydrant, then feed the dogs.")
    # "dogs" and "walk the dog" both occur: the first listed wins; "fire" is inside "fire hydrant".
    assert index.first_cues(list(parsed.tokens), parsed.mentions) == {0: "walk the dog"}
    # The last cue word is matched in its singular, the others exactly.
    assert index.first_cues(["feed", "the", "dog"], ()) == {0: "dogs"}
    only_walk = CueIndex([_context("a", ("walk the dog",))])
    assert only_walk.first_cues(["walk", "the", "dogs"], ()) == {0: "walk the dog"}
    assert only_walk.first_cues(["walks", "the", "dog"], ()) == {}
    # A cue inside a room named as a place is no situation.
    assert index.first_cues(["a", "fire", "in", "the", "x", "y"], (), [(4, 6)]) == {1: "fire"}


def test_the_cue_index_agrees_with_matching_every_cue_one_by_one(reasoner: EmbeddedReasoner) -> None:
    """The index is a speed-up (hundreds of contexts): on every seen and development instruction it
    finds exactly the cues that ``_cue_present`` finds one cue at a time."""
    contexts = reasoner.knowledge.contexts
    index = CueIndex(contexts)
    for name in ("seen", "unseen", "dev2", "dev3"):
        for case in load_cases(SETS[name]):
            parsed = reasoner.parser.parse(case.instruction)
            words = list(parsed.tokens)
            slow = {
                number: cue
                for number, context in enumerate(contexts)
                if (cue := next((c for c in context.cues if _cue_present(c, words, parsed)), None))
                is not None
            }
            assert index.first_cues(words, parsed.mentions) == slow, case.instruction


def test_a_context_the_instruction_all_but_quotes_outranks_a_cue_context() -> None:
    params = EmbeddedReasonerParams()
    play = ContextMatch(_context("play"), 0.62, "puppy")
    walk = ContextMatch(_context("walk"), 0.89, None)
    near = ContextMatch(_context("near"), 0.70, None)
    assert _quoted_first([play, walk], params) == [walk, play]
    # Not far enough above the cue context's own similarity (0.62 + 0.20): the cue keeps the lead.
    assert _quoted_first([play, near], params) == [play, near]
    assert _quoted_first([walk], params) == [walk]


def test_a_quoted_context_decides_alone(reasoner: EmbeddedReasoner) -> None:
    # "puppy" evokes play with the dog, but the sentence is a dog walk: only the leash.
    assert _names(reasoner.decompose("The puppy needs to go outside for a walk.", EMPTY)) == {"dog leash"}


def test_a_pronoun_after_a_requested_object_refers_to_it(reasoner: EmbeddedReasoner) -> None:
    text = "Fetch the bubbly and something to pour it into."
    parsed = reasoner.parser.parse(text)
    first, request = parsed.items
    assert _object_referent(request, parsed, {id(first): "champagne"}) == "champagne"
    assert _object_referent(request, parsed, {}) is None  # nothing requested before it became a target
    assert _names(reasoner.decompose(text, EMPTY)) == {"champagne", "champagne flute"}


def test_a_context_that_lists_the_requested_object_keeps_it(reasoner: EmbeddedReasoner) -> None:
    # The shower context lists shampoo (a kind of soap) before soap itself.
    shower = reasoner.knowledge.context("shower")
    assert [obj.name for obj in shower.objects].index("shampoo") < [obj.name for obj in shower.objects].index(
        "soap"
    )
    assert _names(reasoner.decompose("Get a bar of soap for the shower.", EMPTY)) == {"soap"}


def test_something_to_do_is_no_object(reasoner: EmbeddedReasoner) -> None:
    for text in ("The old armchair needs a clean.", "The wifi router needs a reboot."):
        names = _names(reasoner.decompose(text, EMPTY))
        assert names and not names & {"clean", "reboot", "a clean", "a reboot"}
    # With nothing else to go on, the object the instruction is about is where to go.
    assert _names(reasoner.decompose("The wifi router needs a reboot.", EMPTY)) == {"router"}


def test_people_are_never_retrieved_for_a_purpose(reasoner: EmbeddedReasoner) -> None:
    parsed = reasoner.parser.parse("The boy's bike chain keeps slipping.")
    scores = reasoner._without_incidental(np.zeros(len(reasoner.knowledge.vocabulary)), parsed)
    names = reasoner.knowledge.vocabulary.names
    assert scores[names.index("boy")] == -1.0 and scores[names.index("security guard")] == -1.0
    assert scores[names.index("wrench")] == 0.0


def test_a_room_named_as_the_place_evokes_no_context(reasoner: EmbeddedReasoner) -> None:
    cued = {
        match.context.name for match in reasoner.ground("The router is in the study.").contexts if match.cue
    }
    assert "homework" not in cued
    assert "homework" in {
        m.context.name for m in reasoner.ground("I have to study for my exam.").contexts if m.cue
    }


@pytest.mark.parametrize(
    ("instruction", "expected"),
    [
        ("I'm going to my grandfather's funeral; find me something to wear.", {"suit"}),
        ("Take the new neighbours something nice.", {"gift"}),
        ("Our cat has to see the vet on Monday.", {"pet carrier"}),
        ("I'm going fishing at the lake on Saturday.", {"fishing rod", "tackle box"}),
    ],
)
def test_social_occasions_and_errands_of_the_broader_knowledge(
    reasoner: EmbeddedReasoner, instruction: str, expected: set[str]
) -> None:
    assert _names(reasoner.decompose(instruction, EMPTY)) == expected


def test_the_knowledge_base_is_broad_and_its_cues_fast(reasoner: EmbeddedReasoner) -> None:
    assert len(default_knowledge().contexts) >= 150
    parsed = reasoner.parser.parse(
        "Today's weather report indicates rain. Help Rob find an umbrella and shoes."
    )
    index = CueIndex(reasoner.knowledge.contexts)
    start = time.perf_counter()
    for _ in range(20):
        index.first_cues(list(parsed.tokens), parsed.mentions)
    assert (time.perf_counter() - start) / 20 < 0.005  # seconds per instruction, all contexts


def test_a_context_calling_for_the_same_objects_is_no_rival_reading(reasoner: EmbeddedReasoner) -> None:
    """With hundreds of contexts, a near-duplicate (same objects) must not rob the best one of its
    lead: the "clear best" margin is taken over contexts that call for other objects."""
    best = ContextMatch(_context("boil", objects=("saucepan",)), 0.50, None)
    same = ContextMatch(_context("cook", objects=("saucepan", "colander")), 0.47, None)
    other = ContextMatch(_context("rain", objects=("umbrella",)), 0.30, None)
    rival = ContextMatch(_context("rain", objects=("umbrella",)), 0.47, None)
    names = reasoner.knowledge.vocabulary.names
    scores = np.zeros(len(names))
    scores[names.index("saucepan")] = 0.5
    parsed = reasoner.parser.parse("Find it.")
    assert [m.context.name for m in reasoner._active_contexts([best, same, other], scores, parsed)] == [
        "boil"
    ]
    assert reasoner._active_contexts([best, rival, other], scores, parsed) == []


def test_how_someone_should_look_asks_for_clothes(reasoner: EmbeddedReasoner) -> None:
    (item,) = reasoner.parser.parse("Make Rob look presentable.").items
    assert item.indefinite and item.wear
    plan = reasoner.decompose("The boss is coming over for a fancy dinner, make Rob look presentable.", EMPTY)
    assert "suit" in _names(plan) and "plate" not in _names(plan)


def test_a_cue_word_in_another_sense_evokes_no_context(reasoner: EmbeddedReasoner) -> None:
    """"Running" is a cue of the running context, but a runny nose is like nothing it describes
    while another context (a child's cold) is close: the cue is the word in another sense."""
    instruction = "The toddler's nose keeps running."
    assert not {"running shoes", "water bottle"} & _names(reasoner.decompose(instruction, EMPTY))
    literal = EmbeddedReasoner(
        embedder=reasoner.embedder, params=EmbeddedReasonerParams(cue_sense_floor=-1.0)
    )
    assert "running shoes" in _names(literal.decompose(instruction, EMPTY))
    # The cue still fires in its own sense.
    assert "running shoes" in _names(reasoner.decompose("I'm going running in the park.", EMPTY))


def test_a_name_inside_a_mentioned_object_is_that_mention(reasoner: EmbeddedReasoner) -> None:
    parsed = reasoner.parser.parse("I have to walk to the bus stop.")
    assert "bus stop" in parsed.incidental
    names = reasoner.knowledge.vocabulary.names
    scores = reasoner._without_incidental(np.zeros(len(names)), parsed)
    assert scores[names.index("bus")] == -1.0 and scores[names.index("bus stop")] == -1.0
    assert scores[names.index("umbrella")] == 0.0


def test_an_idiom_reaches_the_embedding_and_the_speakers_walk_is_no_target(
    reasoner: EmbeddedReasoner,
) -> None:
    """"Pouring" is spelled out as heavy rain for the context match, the bus stop the speaker must
    walk to is no target, and "bus" (a word of that mention) does not outrank the rain objects."""
    plan = reasoner.decompose("It's started pouring and I have to walk to the bus stop.", EMPTY)
    assert _names(plan) == {"umbrella"}


@pytest.mark.parametrize(
    ("instruction", "expected"),
    [
        ("Her grandmother passed away last night; I'd like to send my condolences.", [{"flowers"}]),
        ("My brother is going to pop the question at dinner tonight.", [{"ring"}]),
        ("My elderly father gets chilly in his armchair in the evenings.", [{"blanket"}]),
        # One present for the hosts: either is what a guest brings.
        ("We're going round to friends for dinner and need something for the hosts.",
         [{"flowers"}, {"wine bottle"}]),
    ],
)  # fmt: skip
def test_round_five_social_occasions(
    reasoner: EmbeddedReasoner, instruction: str, expected: list[set[str]]
) -> None:
    assert _names(reasoner.decompose(instruction, EMPTY)) in expected


def test_a_generic_occasion_noun_yields_to_its_modifiers_context() -> None:
    """"tea party": "party" (a birthday party's cue) is modified by "tea" (tea time's cue)."""
    birthday = ContextMatch(_context("birthday party", ("party",)), 0.62, "party")
    tea = ContextMatch(_context("tea time", ("tea",)), 0.46, "tea")
    words = tokenize("the children want to throw a tea party for their dolls")
    assert _without_modified_cues([birthday, tea], words) == [tea]
    # A cue that nothing modifies stays: "tea" after the "party" is no modifier of it.
    assert _without_modified_cues([birthday, tea], tokenize("a party with tea")) == [birthday, tea]


def test_a_tea_party_is_no_birthday(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("The children want to throw a tea party for their dolls this afternoon.", EMPTY)
    assert "teacup" in _names(plan) and not {"birthday cake", "balloon"} & _names(plan)


def test_a_lack_is_served_by_the_context_object_that_fills_it(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("I want to hang this picture but there's nothing to knock the nail in with.", EMPTY)
    assert _names(plan) == {"hammer"}  # not the whole picture-hanging kit


def test_a_request_is_served_by_the_first_active_context_with_an_object_that_fits(
    reasoner: EmbeddedReasoner,
) -> None:
    index = reasoner._name_index
    scores = np.full(len(reasoner.knowledge.vocabulary.names), 0.1)
    scores[index["radio"]] = reasoner.params.poor_fit_threshold + 0.05
    hiking = ContextMatch(_context("hiking", objects=("backpack", "water bottle")), 0.49, "trail")
    rescue = ContextMatch(_context("rescue", objects=("radio", "map")), 0.49, "missing hiker")
    assert reasoner._serving_context([hiking, rescue], scores) is rescue.context
    # No context has a fitting object: the first one still decides (and may lose to an outside object).
    scores[index["radio"]] = 0.1
    assert reasoner._serving_context([hiking, rescue], scores) is hiking.context
    assert reasoner._serving_context([], scores) is None


def test_the_rangers_are_called_by_radio_not_with_a_hockey_stick(reasoner: EmbeddedReasoner) -> None:
    # "the other rangers" alone makes MiniLM think of hockey (a hockey stick was the best use); the
    # trail evokes hiking first, whose objects call nobody, and search and rescue has the radio.
    plan = reasoner.decompose(
        "A hiker is overdue on the trails. Get me what we need to call the other rangers and to see "
        "which routes she might have taken.",
        EMPTY,
    )
    assert _names(plan) == {"radio", "map"}


@pytest.mark.parametrize(
    ("instruction", "without", "with_situations"),
    [
        # A problem stated in the speaker's words: only a situation sentence is close to it.
        ("A friend just lost her job and is crying at the kitchen table.", "pacifier", "handkerchief"),
        ("There's a wasp buzzing around the kitchen window.", "insect spray", "fly swatter"),
    ],
)
def test_a_situation_sentence_reaches_the_object_its_use_does_not(
    reasoner: EmbeddedReasoner, instruction: str, without: str, with_situations: str
) -> None:
    assert _names(reasoner.decompose(instruction, EMPTY)) == {with_situations}
    no_situations = EmbeddedReasoner(params=EmbeddedReasonerParams(situation_discount=9.0))
    assert _names(no_situations.decompose(instruction, EMPTY)) == {without}


def test_a_complaint_about_a_body_part_keeps_the_context_objects_for_it(reasoner: EmbeddedReasoner) -> None:
    # Of the cold-weather defaults (coat, scarf, gloves), the one whose use names the neck.
    assert _names(reasoner.decompose("Look in the hall closet with the winter things. My neck is freezing.", EMPTY)) == {
        "scarf"
    }
    assert _names(reasoner.decompose("It's freezing outside and my hands are numb.", EMPTY)) == {"winter gloves"}
    # No body part: the context's defaults as before.
    assert {"winter coat", "scarf", "winter gloves"} <= _names(
        reasoner.decompose("A blizzard is on its way; help me dress warmly.", EMPTY)
    )


def test_a_described_thing_is_chosen_by_its_description(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose(
        "We're decorating for Christmas. Bring the round evergreen thing we hang on the front door.", EMPTY
    )
    assert _names(plan) == {"wreath"}  # not the Christmas context's other defaults
    plan = reasoner.decompose("Bring my laptop from the study, and the little thing I click with.", EMPTY)
    assert _names(plan) == {"laptop", "mouse"}


def test_a_described_generic_noun_becomes_the_name_of_its_kind(reasoner: EmbeddedReasoner) -> None:
    # "board" and "case" end several names; the words about them choose, the adjectives stay.
    plan = reasoner.decompose("Hand me the big wooden board, the one I chop the onions on.", EMPTY)
    assert [(t.name, t.attributes) for t in plan.targets] == [("cutting board", ["big", "wooden"])]
    plan = reasoner.decompose("Bring the grey case, the small one my pencils live in.", EMPTY)
    assert [(t.name, t.attributes) for t in plan.targets] == [("pencil case", ["grey", "small"])]
    # A specific name stays as it is, and so does a generic one nothing more is said of.
    assert _names(reasoner.decompose("Bring the case.", EMPTY)) == {"case"}


def test_an_unknown_word_in_a_cued_situation_is_that_situations_object(reasoner: EmbeddedReasoner) -> None:
    # "lid" is no vocabulary name; "cycling" cues the bike ride, whose helmet fits "my skull".
    plan = reasoner.decompose("Off cycling this morning, so grab my lid so I don't crack my skull.", EMPTY)
    assert _names(plan) == {"bike helmet"}
    # An unknown word that no object of the situation fits stays the target itself.
    plan = reasoner.decompose("I'm cycling into town; bring the garden kneeler I knelt on yesterday.", EMPTY)
    assert _names(plan) == {"garden kneeler"}


def test_several_requests_of_one_clause_each_get_their_own_object(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("I need something to wrap the present in and something to tie it with.", EMPTY)
    assert _names(plan) == {"wrapping paper", "ribbon"}
    plan = reasoner.decompose("We're off on a bike ride; find us both something to protect our heads.", EMPTY)
    assert [(t.name, t.count) for t in plan.targets] == [("bike helmet", 2)]


def test_what_the_speaker_rules_out_is_no_target(reasoner: EmbeddedReasoner) -> None:
    plan = reasoner.decompose("The shelf with my shaving things: the stuff I lather on. Not the razor.", EMPTY)
    assert "razor" not in _names(plan) and _names(plan)
    plan = reasoner.decompose("I'm off shaving; bring the razor.", EMPTY)
    assert "razor" in _names(plan)  # nothing ruled out: the shaving context stands


def test_where_a_bare_request_is_says_not_what_it_is() -> None:
    # "in the van" is where to look; after a verb the place is part of the purpose.
    assert _without_bare_place("anything better in the van") == "anything better"
    assert _without_bare_place("something to stick in the corner") == "something to stick in the corner"
    assert _without_bare_place("what we hand out at the door") == "what we hand out at the door"
    assert _without_bare_place("a torch") == "a torch"


def test_an_apposition_about_looks_keeps_the_plain_name(reasoner: EmbeddedReasoner) -> None:
    # How it looks says which mug, not what kind: no beer mug for "the one with the chipped handle".
    plan = reasoner.decompose("Bring me the big blue mug, the one with the chipped handle.", EMPTY)
    assert [(t.name, t.attributes) for t in plan.targets] == [("mug", ["big", "blue"])]
