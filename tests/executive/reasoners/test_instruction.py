"""The symbolic instruction parse: items, counts, attributes, indefinite requests, room hints."""

from __future__ import annotations

import pytest

from executive.reasoners.instruction import (
    CaptionSubject,
    InstructionParser,
    ItemRequest,
    ParsedInstruction,
    clause_distributes,
    colours_agree,
    group_size,
    is_distributive,
    purpose_phrase,
)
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


def test_a_trailing_that_clause_describes_every_bare_noun_of_the_list(parser: InstructionParser) -> None:
    jacket, boots = parser.parse("Find me a jacket and boots that will keep me dry.").items
    assert boots.description == "boots that will keep me dry"
    assert jacket.description == "jacket that will keep me dry"  # the clause qualifies both nouns
    # A noun with words of its own keeps them; a clause opened by a pronoun stays with its noun.
    red, boots = parser.parse("Find me a red jacket and boots that will keep me dry.").items
    assert red.description == "red jacket"
    jacket, shoes = parser.parse("Find me a jacket and the shoes he wears.").items
    assert (jacket.description, shoes.description) == ("jacket", "shoes he wears")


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


@pytest.mark.parametrize(
    ("instruction", "expected"),
    [
        # "wool" (a vocabulary alias of yarn) right before the head describes it (round 4).
        ("My neighbour dropped off a blue wool scarf this morning. Could you find it?",
         [("scarf", ("blue", "wool"), 1)]),
        ("Two folding chairs were left in the garden shed. Please find them.", [("folding chair", (), 2)]),
        # People are agents, not the antecedent; the object after them is.
        ("The kids hid a squeaky rubber duck somewhere upstairs. Can you find it for me?",
         [("rubber duck", ("squeaky",), 1)]),
        # A second article opens the next noun phrase.
        ("Our guest forgot a purple beach ball yesterday; please find it.", [("beach ball", ("purple",), 1)]),
    ],
)  # fmt: skip
def test_a_pronoun_request_refers_back_to_the_object_named_before(
    parser: InstructionParser, instruction: str, expected: list[tuple[str, tuple[str, ...], int]]
) -> None:
    parsed = parser.parse(instruction)
    assert _items(parsed) == expected
    assert expected[0][0] not in parsed.incidental


def test_a_pronoun_after_a_request_is_no_second_item(parser: InstructionParser) -> None:
    assert _items(parser.parse("Find the hammer. Then bring it to the garage.")) == [("hammer", (), 1)]
    # The nearest clause names only an unknown subject: no antecedent, the context decides.
    parsed = parser.parse("The plumbers should have spare parts. Please find them.")
    assert parsed.items == ()
    assert parser.parse("Find it.").items == ()


@pytest.mark.parametrize(
    ("instruction", "expected"),
    [
        ("Grab the umbrella somebody left by the door.", [("umbrella", (), 1)]),
        ("Find the lunch box someone packed for me.", [("lunch box", (), 1)]),
        ("Bring me the book you lent me.", [("book", (), 1)]),
    ],
)
def test_a_person_after_the_noun_ends_its_name(
    parser: InstructionParser, instruction: str, expected: list[tuple[str, tuple[str, ...], int]]
) -> None:
    assert _items(parser.parse(instruction)) == expected


def test_a_colour_before_an_unknown_head_is_an_attribute(parser: InstructionParser) -> None:
    pads = parser.parse("Find the yellow knee pads.").items[0]
    assert (pads.name, pads.head, pads.attributes) == (None, "knee pads", ("yellow",))
    # "orange" is also a fruit of the vocabulary: before another noun it is the colour.
    pump = parser.parse("Fetch the orange tyre inflator from the car.").items[0]
    assert (pump.name, pump.head, pump.attributes) == (None, "tyre inflator", ("orange",))
    # Before a known head the fruit name is kept as the colour attribute too.
    assert _items(parser.parse("Find the orange towel.")) == [("towel", ("orange",), 1)]
    assert _items(parser.parse("Find an orange.")) == [("orange", (), 1)]


@pytest.mark.parametrize(
    ("caption", "subject"),
    [
        ("black umbrella (waterproof, folding, nylon canopy, curved handle), about 0.89 m tall",
         CaptionSubject("umbrella", ("black", "umbrella"), ("black",))),
        ("a black umbrella leaning on the wall", CaptionSubject("umbrella", ("a", "black", "umbrella"), ("black",))),
        ("There is a yellow raincoat next to the door",
         CaptionSubject("rain jacket", ("there", "is", "a", "yellow", "raincoat"), ("yellow",))),
        ("a first aid kit mounted on the wall", CaptionSubject("first aid kit", ("a", "first", "aid", "kit"))),
        ("a bottle of shampoo", CaptionSubject("shampoo", ("a", "bottle", "of", "shampoo"))),
        # A place first, then the object: the place's nouns are no subject.
        ("on the table, a red flask", CaptionSubject("thermos", ("a", "red", "flask"), ("red",))),
        # The head is an unknown noun after a name: no vocabulary object.
        ("black pen holder", CaptionSubject(None, ("black", "pen", "holder"))),
        ("something blurry", CaptionSubject(None)),
        ("", CaptionSubject(None)),
    ],
)  # fmt: skip
def test_caption_subject_finds_the_object_a_caption_is_about(
    parser: InstructionParser, caption: str, subject: CaptionSubject
) -> None:
    assert parser.caption_subject(caption) == subject


def test_colours_agree_with_their_neighbours_only() -> None:
    assert colours_agree("black", "black") and colours_agree("black", "navy")
    assert not colours_agree("black", "gray") and not colours_agree("black", "silver")
    assert colours_agree("black", "charcoal") and colours_agree("gray", "charcoal")
    assert colours_agree("red", "maroon") and colours_agree("blue", "navy")
    assert not colours_agree("black", "white")
    assert not colours_agree("red", "green")
    assert colours_agree("striped", "white")  # a pattern is no hue


@pytest.mark.parametrize(
    ("instruction", "expected"),
    [
        ("Where did I put my keys?", [("keys", (), 1)]),
        ("Where do we keep the spare batteries?", [("batteries", ("spare",), 1)]),
        ("Have you seen my keys anywhere?", [("keys", (), 1)]),
        ("Would you mind fetching the stapler from the office?", [("stapler", (), 1)]),
        ("Do we have a stapler?", [("stapler", (), 1)]),
        ("I could use a stapler right now.", [("stapler", (), 1)]),
        ("I'd like the stapler, please.", [("stapler", (), 1)]),
        ("I'm missing my keys; they might be in the bedroom.", [("keys", (), 1)]),
        ("Pick the stapler up from the desk.", [("stapler", (), 1)]),
        ("Our guests will arrive soon, so set out the wine glasses.", [("wine glass", (), 1)]),
    ],
)
def test_questions_and_polite_requests_name_their_object(
    parser: InstructionParser, instruction: str, expected: list[tuple[str, tuple[str, ...], int]]
) -> None:
    parsed = parser.parse(instruction)
    assert _items(parsed) == expected
    assert expected[0][0] not in parsed.incidental


def test_a_question_without_a_request_verb_asks_for_its_object(parser: InstructionParser) -> None:
    parsed = parser.parse("Is the stapler in the kitchen? Go check.")
    assert _items(parsed) == [("stapler", (), 1)]  # the kitchen is where, not what
    assert parsed.room_hint == "kitchen"
    # A statement about an object asks for nothing ("the toilet is clogged" is the context's job).
    assert parser.parse("The toilet is clogged again.").items == ()


@pytest.mark.parametrize(
    ("instruction", "expected"),
    [
        ("My keys are missing.", "keys"),
        ("The umbrella has gone missing.", "umbrella"),
        ("We're out of toilet paper in the bathroom.", "toilet paper"),
        ("The printer ran out of paper.", "paper"),
        ("No more milk in the fridge.", "milk"),
    ],
)
def test_a_lost_or_used_up_object_is_the_need(
    parser: InstructionParser, instruction: str, expected: str
) -> None:
    assert [item.name for item in parser.parse(instruction).items] == [expected]


def test_a_leak_out_of_an_object_does_not_request_it(parser: InstructionParser) -> None:
    assert parser.parse("Water is leaking out of the dishwasher.").items == ()


def test_the_modal_can_is_no_tin_can(parser: InstructionParser) -> None:
    parsed = parser.parse("I can't find my keys, can you help?")
    assert _items(parsed) == [("keys", (), 1)]
    assert "can" not in {mention.canonical for mention in parsed.mentions}
    assert _items(parser.parse("Find the can.")) == [("can", (), 1)]  # a noun after an article
    assert [m.canonical for m in parser.parse("Can you find the can opener?").mentions] == ["can opener"]
    assert parser.parse("We can fix it.").mentions == ()


def test_a_searched_place_is_no_item(parser: InstructionParser) -> None:
    parsed = parser.parse("Go to the garden and check the shed for pruning shears.")
    assert _items(parsed) == [("pruning shears", (), 1)]
    assert parsed.room_hint == "garden"
    assert "shed" in parsed.incidental


def test_counts_with_dozens_and_pairs(parser: InstructionParser) -> None:
    assert _items(parser.parse("We need a dozen eggs for the cake.")) == [("eggs", (), 12)]
    assert _items(parser.parse("Grab half a dozen plates.")) == [("plate", (), 6)]
    assert _items(parser.parse("I need two pairs of gloves.")) == [("gloves", (), 2)]


def test_choice_and_quantity_words_are_no_attributes(parser: InstructionParser) -> None:
    assert _items(parser.parse("Get me either a pen or a pencil.")) == [("pen", (), 1), ("pencil", (), 1)]
    assert _items(parser.parse("Bring an extra chair and some more napkins.")) == [
        ("chair", (), 1),
        ("napkin", (), 1),
    ]


def test_a_participle_after_a_name_describes_it(parser: InstructionParser) -> None:
    assert _items(parser.parse("Grab the keys hanging by the door.")) == [("keys", (), 1)]
    # "-ing" before another noun is part of an unknown head, not a description.
    (item,) = parser.parse("Find the orange sanding discs.").items
    assert (item.name, item.head, item.attributes) == (None, "sanding discs", ("orange",))


def test_a_room_ends_an_indefinite_purpose(parser: InstructionParser) -> None:
    parsed = parser.parse("Find something to clean the air in the guest room.")
    (item,) = parsed.items
    assert item.purpose == "to clean the air"
    assert item.description == "something to clean the air"
    assert parsed.room_hint == "bedroom"


def test_the_container_things_are_packed_into_is_the_item(parser: InstructionParser) -> None:
    (item,) = parser.parse("Pack everything into my gym bag.").items
    assert (item.name, item.indefinite) == ("duffel bag", False)
    # Only after a packing verb: "find everything in the drawer" asks for the drawer's contents.
    (found,) = parser.parse("Find everything in the drawer.").items
    assert found.indefinite


def test_a_purpose_that_ends_with_its_preposition_ends_the_item(parser: InstructionParser) -> None:
    sit, blanket = parser.parse("Find something to sit on and a blanket for the picnic.").items
    assert (sit.indefinite, sit.purpose) == (True, "to sit on")
    assert (blanket.name, blanket.indefinite) == ("blanket", False)
    # Without the stranded preposition the purpose runs on: "the wall" is what to measure.
    (measure,) = parser.parse("Find something to measure the pipe and the wall.").items
    assert measure.purpose == "to measure the pipe and the wall"


@pytest.mark.parametrize(
    ("instruction", "name", "head"),
    [
        ("Find protection for his hands.", "work gloves", "hand protection"),
        ("I need some protection for my ears.", "earmuffs", "ear protection"),
    ],
)
def test_protection_for_a_body_part_is_the_compound_name(
    parser: InstructionParser, instruction: str, name: str, head: str
) -> None:
    (item,) = parser.parse(instruction).items
    assert (item.name, item.head) == (name, head)


def test_protection_for_something_else_keeps_its_unknown_head(parser: InstructionParser) -> None:
    (item,) = parser.parse("Find protection for the seedlings.").items
    assert (item.name, item.head) == (None, "protection")


@pytest.mark.parametrize(
    ("instruction", "name"),
    [
        ("A parcel arrived for us this morning.", "package"),
        ("The package was delivered to the lobby.", "package"),
    ],
)
def test_a_delivery_for_the_user_is_asked_for(parser: InstructionParser, instruction: str, name: str) -> None:
    assert [item.name for item in parser.parse(instruction).items] == [name]


def test_an_arrival_that_is_no_delivery_asks_for_nothing(parser: InstructionParser) -> None:
    assert parser.parse("The bus arrived late this morning.").items == ()


# --- round 4 (issue 6): parser mechanisms found on everyday instructions ----------------------------


def test_a_list_after_a_colon_says_what_an_occasion_needs(parser: InstructionParser) -> None:
    parsed = parser.parse("Pack for the fishing trip: the rod, the tackle box and some bait.")
    assert [item.head for item in parsed.items] == ["rod", "tackle box", "bait"]
    # Without a list the occasion stays what it was: the only request.
    alone = parser.parse("Pack for the fishing trip.")
    assert [item.text for item in alone.items] == ["for the fishing trip"]


def test_a_noun_right_before_the_head_describes_it_but_a_container_does_not(
    parser: InstructionParser,
) -> None:
    # "wool" is a vocabulary alias (of yarn); before "scarf" it is what the scarf is made of.
    assert _items(parser.parse("Find the striped wool scarf hanging in the hallway.")) == [
        ("scarf", ("striped", "wool"), 1)
    ]
    assert _items(parser.parse("Bring a bottle of shampoo.")) == [("shampoo", (), 1)]


def test_a_clause_with_its_own_subject_ends_a_purpose(parser: InstructionParser) -> None:
    (item,) = parser.parse("A client is waiting; find him something to read while he waits.").items
    assert item.indefinite and item.purpose == "to read"
    assert item.description == "something to read"
    # Without a subject the words still say what the object is for.
    (cooking,) = parser.parse("Find something to stir the soup while cooking.").items
    assert cooking.purpose == "to stir the soup while cooking"


def test_a_place_outside_the_house_is_not_an_object(parser: InstructionParser) -> None:
    parsed = parser.parse("Go to the park and find the dog.")
    assert [item.name for item in parsed.items] == ["dog"]


@pytest.mark.parametrize(
    ("instruction", "name", "count"),
    [
        ("Grab four glasses for the table.", "glass", 4),
        ("Find my glasses.", "eyeglasses", 1),
        ("Bring two pairs of glasses.", "eyeglasses", 2),
    ],
)
def test_several_glasses_are_drinking_glasses_unless_counted_in_pairs(
    parser: InstructionParser, instruction: str, name: str, count: int
) -> None:
    assert _items(parser.parse(instruction)) == [(name, (), count)]


@pytest.mark.parametrize(
    ("instruction", "name"),
    [
        ("I want to practise the violin before my lesson.", "violin"),
        ("Let's play football later.", "football"),
    ],
)
def test_the_object_of_a_use_verb_is_asked_for(
    parser: InstructionParser, instruction: str, name: str
) -> None:
    assert [item.name for item in parser.parse(instruction).items] == [name]
    # What is acted on is not what is needed.
    assert parser.parse("I want to sharpen my pencil.").items == ()


def test_room_spans_are_rooms_read_as_places(parser: InstructionParser) -> None:
    tokens = ["the", "router", "is", "in", "the", "study", "so", "i", "can", "study"]
    assert parser.room_spans(tokens, []) == [(5, 6, "office")]
    parsed = parser.parse("Get the laundry basket from the garage.")
    assert [name for _, _, name in parser.room_spans(parsed.tokens, parsed.mentions)] == ["garage"]


def test_put_and_place_are_requests_where_an_imperative_starts(parser: InstructionParser) -> None:
    parsed = parser.parse("Put the shampoo, a towel and the rubber duck by the bathtub.")
    assert [item.name for item in parsed.items] == ["shampoo", "towel", "rubber duck"]
    assert "bathtub" in parsed.incidental
    assert [item.name for item in parser.parse("Place the red mug on the table.").items] == ["mug"]


@pytest.mark.parametrize(
    "instruction",
    [
        "It's raining and I have to walk to the bus stop.",
        "We need to drive to the station early.",
        "She's going to head to the office after lunch.",
    ],
)
def test_where_the_speaker_must_go_is_no_request(parser: InstructionParser, instruction: str) -> None:
    parsed = parser.parse(instruction)
    assert not [item for item in parsed.items if not item.indefinite]


def test_a_motion_request_to_the_robot_is_still_one(parser: InstructionParser) -> None:
    assert [item.name for item in parser.parse("Walk to the bus stop.").items] == ["bus stop"]
    kettle = parser.parse("I need you to go to the kitchen and find the kettle.")
    assert [item.name for item in kettle.items] == ["kettle"] and kettle.room_hint == "kitchen"


@pytest.mark.parametrize(
    ("instruction", "purpose"),
    [
        (
            "I want to hang this picture but there's nothing to knock the nail in with.",
            "to knock the nail in with",
        ),
        ("Her desk has nothing to write with.", "to write with"),
    ],
)
def test_a_lack_asks_for_something_that_fills_it(
    parser: InstructionParser, instruction: str, purpose: str
) -> None:
    (item,) = parser.parse(instruction).items
    assert item.indefinite and item.single and item.purpose == purpose


def test_take_asks_for_an_object_only_as_an_imperative(parser: InstructionParser) -> None:
    assert _items(parser.parse("Take the watering can from the shed.")) == [("watering can", (), 1)]
    # After "to" it is the speaker's plan: the canoe is what they will use, not what is wanted.
    assert _items(parser.parse("Check down by the lake: we want to take the canoe out.")) == []


def test_an_alternative_ruled_out_is_no_item(parser: InstructionParser) -> None:
    parsed = parser.parse("Get me the yellow striped umbrella by the front door, not the black one.")
    assert [(item.name, item.attributes) for item in parsed.items] == [("umbrella", ("yellow", "striped"))]


def test_the_one_describes_an_item_named_before_or_asks_like_something(parser: InstructionParser) -> None:
    parsed = parser.parse("Bring me the heavy cast-iron frying pan, the one hanging above the stove.")
    assert _items(parsed) == [("frying pan", ("heavy", "cast-iron"), 1)]
    assert "stove" in parsed.incidental
    parsed = parser.parse(
        "There are all sorts of gardening tools in the shed; find me the one for trimming the rose bush."
    )
    assert [item.head for item in parsed.items if not item.indefinite] == ["gardening tools"]  # no "sorts of"
    request = next(item for item in parsed.items if item.indefinite)
    assert request.single and request.purpose == "for trimming the rose bush"


def test_one_per_member_of_the_group_the_instruction_speaks_of(parser: InstructionParser) -> None:
    parsed = parser.parse("There'll be eight of us in the meeting; bring a coffee mug for each person.")
    assert _items(parsed) == [("mug", (), 8)]
    parsed = parser.parse("Three visitors are waiting in the lobby. Bring a chair for each of them.")
    assert _items(parsed) == [("chair", (), 3)]
    # Without a group the count stays; without a distributive phrase the group size is no count.
    assert _items(parser.parse("Bring a chair for each of them.")) == [("chair", (), 1)]
    assert _items(parser.parse("Three visitors are waiting in the lobby. Bring a chair.")) == [
        ("chair", (), 1)
    ]
    assert group_size(["the", "six", "of", "us"]) == 6 and group_size(["two", "guests"]) == 2
    assert group_size(["one", "of", "us"]) is None and group_size(["three", "chairs"]) is None
    assert is_distributive(["a", "mug", "for", "each", "person"])
    assert not is_distributive(["a", "mug", "for", "me"])


def test_a_vague_head_with_a_description_asks_like_something(parser: InstructionParser) -> None:
    parsed = parser.parse(
        "Bring my laptop from the study, and the little thing I click with that goes with it."
    )
    assert _items(parsed) == [("laptop", (), 1)]
    request = next(item for item in parsed.items if item.indefinite)
    assert request.single and request.description.startswith("little thing i click with")


def test_the_adjective_one_after_an_item_says_more_about_it(parser: InstructionParser) -> None:
    parsed = parser.parse("Fetch the brown satchel, the old one I take to lectures, not the new bag.")
    assert len(parsed.items) == 1
    (item,) = parsed.items
    assert item.attributes == ("brown", "old")
    assert item.appositive == "old one i take to lectures"
    assert item.description.endswith(", old one i take to lectures")
    # Without an item before it, "the one for ..." still asks like "something for ...".
    (request,) = parser.parse("Find me the one for cutting paper.").items
    assert request.indefinite and request.single and request.appositive == ""


def test_a_floating_quantifier_before_need_keeps_the_request(parser: InstructionParser) -> None:
    (item,) = parser.parse("The boys each need something to write with.").items
    assert item.indefinite and item.purpose == "to write with"
    (item,) = parser.parse("We all want something to drink.").items
    assert item.indefinite
    assert parser.parse("Each need is different.").items == ()


def test_one_each_when_the_clause_hands_items_out(parser: InstructionParser) -> None:
    parsed = parser.parse("Four guests are staying over and they each need something to sleep on.")
    assert [(item.indefinite, item.count) for item in parsed.items] == [(True, 4)]
    assert _items(parser.parse("Dinner is for six tonight. Bring a plate for every one of them.")) == [
        ("plate", (), 6)
    ]
    assert [item.count for item in parser.parse("Find us both a raincoat.").items] == [2]
    # Without a distributive word the group is no count.
    assert [item.count for item in parser.parse("Four guests are here; bring a teapot.").items] == [1]
    assert group_size(["a", "table", "for", "eight"]) == 8 and group_size(["us", "both"]) == 2
    assert group_size(["for", "two", "hours"]) is None
    assert clause_distributes(["they", "each", "need", "one"])
    assert not clause_distributes(["they", "help", "each", "other"])


def test_and_something_ends_the_purpose_of_the_item_before(parser: InstructionParser) -> None:
    parsed = parser.parse("I need something to wrap the present in and something to tie it with.")
    assert [(item.indefinite, item.purpose) for item in parsed.items] == [
        (True, "to wrap the present in"),
        (True, "to tie it with"),
    ]
    # "put" after "something to" is the purpose's verb, not a second request.
    (item,) = parser.parse("Bring something to put the pens in.").items
    assert item.purpose == "to put the pens in"


def test_a_verbless_so_something_to_clause_is_a_request(parser: InstructionParser) -> None:
    parsed = parser.parse("It gets dark early at the cabin, so something to light the way.")
    assert [(item.indefinite, item.purpose) for item in parsed.items] == [(True, "to light the way")]


def test_what_with_its_own_verb_asks_for_one_object(parser: InstructionParser) -> None:
    (item,) = parser.parse("Bring me what opens the garage door.").items
    assert item.indefinite and item.single
    (item,) = parser.parse("Bring me what I need for the trip.").items
    assert item.indefinite and not item.single


def test_a_noun_phrase_with_its_own_relative_clause_is_a_listed_item(parser: InstructionParser) -> None:
    parsed = parser.parse("Bring me what holds the door open and the key we hide under the mat.")
    assert [(item.indefinite, item.name) for item in parsed.items] == [(True, None), (False, "keys")]
    # An article phrase without one stays in the purpose: "the wall" is measured too.
    (item,) = parser.parse("Find something to measure the pipe and the wall.").items
    assert item.purpose == "to measure the pipe and the wall"


def test_a_what_question_asks_for_one_object(parser: InstructionParser) -> None:
    (item,) = parser.parse("The crate is too heavy to lift. What can I stand on?").items
    assert item.indefinite and item.single and item.description == "something i can stand on"
    (item,) = parser.parse("What's missing from the toolbox?").items
    assert item.description == "something missing from the toolbox"
    (item,) = parser.parse("What should go next to the plates?").items
    assert item.description == "something that should go next to the plates"
    # A question about a thing, "what" before a noun, or "what" outside a question asks for nothing.
    assert parser.parse("What's the weather like today?").items == ()
    assert parser.parse("What time is it?").items == ()
    assert parser.parse("What a lovely day.").items == ()


def test_needs_with_a_gerund_is_something_to_do(parser: InstructionParser) -> None:
    parsed = parser.parse("The carpet needs cleaning before the party.")
    assert all(item.head != "cleaning" for item in parsed.items)
    (item,) = parser.parse("The shelf needs something to hold it up.").items
    assert item.indefinite  # "something" ends in -ing but is no gerund


def test_a_thing_put_first_and_asked_after_is_a_request(parser: InstructionParser) -> None:
    (item,) = parser.parse("That blue mug I drink tea from, where did it go?").items
    assert (item.name, item.attributes, item.single) == ("mug", ("blue",), True)
    (item,) = parser.parse("My red scarf, where did I leave it?").items
    assert (item.name, item.attributes) == ("scarf", ("red",))
    # Without the question back at it, the phrase is no request.
    assert parser.parse("That blue mug I drink tea from, it is chipped.").items == ()


def test_a_verbless_described_thing_is_asked_for(parser: InstructionParser) -> None:
    parsed = parser.parse("The kitchen drawer, the middle one: the stuff we wrap the sandwiches in.")
    (item,) = parsed.items
    assert item.indefinite and item.single and "wrap the sandwiches in" in item.description


def test_a_verbless_list_ending_on_please_is_a_request(parser: InstructionParser) -> None:
    assert _items(parser.parse("My reading glasses and the blue notebook, please.")) == [
        ("reading glasses", (), 1),
        ("notebook", ("blue",), 1),
    ]
    assert parser.parse("Thanks, please.").items == ()


def test_an_anaphoric_one_is_one_more_of_the_object_named_before(parser: InstructionParser) -> None:
    parsed = parser.parse("I could murder a banana. Get me one from the kitchen, and a napkin.")
    assert [item.name for item in parsed.items] == ["banana", "napkin"]
    # With nothing named before, the pronoun asks for nothing.
    assert [item.name for item in parser.parse("Get me one from the kitchen, and a napkin.").items] == [
        "napkin"
    ]


def test_get_out_fetches_unless_it_is_get_out_of(parser: InstructionParser) -> None:
    assert [item.name for item in parser.parse("Could you get out the good plates?").items] == ["plate"]
    assert [item.name for item in parser.parse("Get out of the rain and find an umbrella.").items] == [
        "umbrella"
    ]


def test_what_the_speaker_rules_out(parser: InstructionParser) -> None:
    assert parser.parse("Bring my satchel, not the big backpack.").ruled_out == ("backpack",)
    assert parser.parse("Soup tonight: just spoons; no knives or forks needed.").ruled_out == (
        "knife",
        "fork",
    )
    assert parser.parse("I don't need the hammer, just the screwdriver.").ruled_out == ("hammer",)
    # A negated verb and a depleted stock rule nothing out.
    assert parser.parse("I do not have a towel, bring one.").ruled_out == ()
    assert parser.parse("There is no milk left.").ruled_out == ()


def test_a_verbless_described_thing_may_open_with_that(parser: InstructionParser) -> None:
    (item,) = parser.parse("That tiny silver thing on a chain I wind every morning. Where is it?").items
    assert item.indefinite and item.single and item.description.startswith("tiny silver thing")


def test_a_listed_clause_with_its_own_subject_is_no_item(parser: InstructionParser) -> None:
    assert _items(parser.parse("Find my keys, I think they're in the hallway.")) == [("keys", (), 1)]
    assert _items(parser.parse("Bring my wallet and my phone, we're late.")) == [
        ("wallet", (), 1),
        ("phone", (), 1),
    ]
