"""The symbolic instruction parse: items, counts, attributes, indefinite requests, room hints."""

from __future__ import annotations

import pytest

from executive.reasoners.instruction import InstructionParser, ItemRequest, ParsedInstruction, purpose_phrase
from executive.reasoners.knowledge import default_knowledge


@pytest.fixture(scope="module")
def parser() -> InstructionParser:
    kb = default_knowledge()
    return InstructionParser(kb.vocabulary, kb.room_names())


def _items(parsed: ParsedInstruction) -> list[tuple[str | None, tuple[str, ...], int]]:
    return [(item.name, item.attributes, item.count) for item in parsed.items if not item.indefinite]


def test_the_paper_example(parser: InstructionParser) -> None:
    parsed = parser.parse(
        "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes."
    )
    # "report" is a noun here, "appropriate" asks for the context's choice and is no attribute.
    assert _items(parsed) == [("umbrella", (), 1), ("jacket", (), 1), ("shoes", (), 1)]
    assert parsed.room_hint is None
    assert len(parsed.clauses) == 2


def test_counts_and_attributes(parser: InstructionParser) -> None:
    assert _items(parser.parse("Find three mugs.")) == [("mug", (), 3)]
    assert _items(parser.parse("Locate a couple of towels and a bottle of shampoo.")) == [
        ("towel", (), 2),
        ("shampoo", (), 1),
    ]
    assert _items(parser.parse("Find the tall white trash bin.")) == [("trash bin", ("tall", "white"), 1)]
    assert _items(parser.parse("There seems to be a man in white, find him.")) == [("man", ("white",), 1)]
    assert _items(parser.parse("Look for the short red fire hydrant.")) == [
        ("fire hydrant", ("short", "red"), 1)
    ]


def test_names_and_possessives_are_not_items(parser: InstructionParser) -> None:
    assert _items(parser.parse("Bring Rob his keys and Anna's wallet.")) == [
        ("keys", (), 1),
        ("wallet", (), 1),
    ]


def test_a_second_request_verb_starts_new_items(parser: InstructionParser) -> None:
    parsed = parser.parse("Find the dog leash and the cat bowl, then look for the vacuum cleaner.")
    assert [name for name, _, _ in _items(parsed)] == ["dog leash", "pet bowl", "vacuum cleaner"]


def test_room_hints(parser: InstructionParser) -> None:
    garage = parser.parse("Check the garage for tools.")
    assert garage.room_hint == "garage"
    assert [(item.name, item.head) for item in garage.items] == [(None, "tools")]
    assert parser.parse("Go to the kitchen and find three mugs.").room_hint == "kitchen"
    assert parser.parse("Search the laundry room for a lint roller.").room_hint == "laundry room"
    assert parser.parse("Find the garden hose.").room_hint is None  # an object, not a place
    assert parser.parse("I need to study for my exam, find a pen.").room_hint is None  # a verb


def test_indefinite_requests(parser: InstructionParser) -> None:
    tape = parser.parse("Find something to measure the perimeter of a pipe.")
    (item,) = tape.items
    assert item == ItemRequest(
        text="something to measure the perimeter of a pipe",
        name=None,
        head="",
        indefinite=True,
        single=True,
        purpose="to measure the perimeter of a pipe",
        description="something to measure the perimeter of a pipe",
    )
    assert tape.incidental == ("pipe",)  # mentioned, not requested
    (ready,) = parser.parse("It's raining, get me ready.").items
    assert ready.indefinite and not ready.single and not ready.wear
    (dressed,) = parser.parse("Rob is going to a gala; help him get dressed.").items
    assert dressed.indefinite and dressed.wear
    (party,) = parser.parse("It's Mia's birthday, get the party ready.").items
    assert party.indefinite


def test_purpose_clauses_request_nothing(parser: InstructionParser) -> None:
    parsed = parser.parse("I need to measure the perimeter of a pipe.")
    assert parsed.items == ()
    assert parsed.purposes == ("to measure the perimeter of a pipe",)
    assert parser.parse("Rob needs an umbrella.").items[0].name == "umbrella"


def test_a_vocabulary_word_used_as_verb_is_not_incidental(parser: InstructionParser) -> None:
    parsed = parser.parse("The soup is ready and I need to ladle it into the bowls.")
    assert "ladle" not in parsed.incidental
    assert {"soup", "bowl"} <= set(parsed.incidental)


def test_empty_instruction_is_an_error(parser: InstructionParser) -> None:
    with pytest.raises(ValueError, match="empty instruction"):
        parser.parse(" ... ")


def test_purpose_phrase() -> None:
    words = ["what", "i", "need", "to", "sew", "it", "back", "on"]
    assert purpose_phrase(words) == "to sew it back on"
    assert purpose_phrase(["for", "sunburn"]) == "for sunburn"
    assert purpose_phrase(["the", "equipment"]) == ""


def test_relative_clauses_end_the_head_noun(parser: InstructionParser) -> None:
    parsed = parser.parse("Bring him the aid he walks with, something cosy for his feet, and the novel.")
    aid, cosy, novel = parsed.items
    assert (aid.head, aid.description) == ("aid", "aid he walks with")
    assert cosy.indefinite and cosy.single and cosy.description == "something cosy for his feet"
    assert novel.head == "novel"  # the listed item after the indefinite one is not lost


def test_two_purposes_give_two_indefinite_items(parser: InstructionParser) -> None:
    parsed = parser.parse("Find me something to dry off with and something to wrap myself in.")
    assert [item.purpose for item in parsed.items] == ["to dry off with", "to wrap myself in"]
    # Without a listed item after it, the purpose runs to the end of the clause.
    (tape,) = parser.parse("Find something to measure the pipe and the wall.").items
    assert tape.purpose == "to measure the pipe and the wall"


def test_a_list_after_a_colon_says_what_ready_means(parser: InstructionParser) -> None:
    parsed = parser.parse(
        "Get Maria ready to head out: an umbrella, a jacket that will keep her dry and some suitable footwear."
    )
    assert [item.name for item in parsed.items] == ["umbrella", "jacket", "shoes"]
    assert not any(item.indefinite for item in parsed.items)
    assert "suit" not in {m.canonical for m in parsed.mentions}  # whole words only
    # A colon without a preceding "ready" request does not turn a clause into items.
    assert parser.parse("Note: umbrellas are great.").items == ()
