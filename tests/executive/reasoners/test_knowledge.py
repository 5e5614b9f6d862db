"""The vocabulary and knowledge base: loading, checks, and what each context maps to."""

from __future__ import annotations

from pathlib import Path

import pytest

from executive.reasoners.instruction import HUES
from executive.reasoners.knowledge import (
    KnowledgeBase,
    KnowledgeError,
    LexicalIndex,
    Vocabulary,
    default_knowledge,
    load_knowledge,
    load_situations,
)
from executive.reasoners.text import stem, tokenize


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return default_knowledge()


def test_sizes(kb: KnowledgeBase) -> None:
    assert len(kb.vocabulary) >= 1000
    assert len(kb.contexts) >= 40
    assert len(kb.rooms) >= 20


def test_every_kb_object_is_a_canonical_vocabulary_name(kb: KnowledgeBase) -> None:
    names = set(kb.vocabulary.names)
    room_types = {room.name for room in kb.rooms}
    for context in kb.contexts:
        assert context.defaults, context.name
        assert context.room_hint is None or context.room_hint in room_types
        for obj in context.objects:
            assert obj.name in names, (context.name, obj.name)


def test_kb_objects_carry_no_colour(kb: KnowledgeBase) -> None:
    """A target's colours are requirements in verification (a caption in another colour fails), so
    the KB must not give an object a merely typical one: the black-tie suit may be any colour."""
    for context in kb.contexts:
        for obj in context.objects:
            colours = {word for attribute in obj.attributes for word in tokenize(attribute)} & HUES
            assert not colours, (context.name, obj.name, colours)


@pytest.mark.parametrize(
    ("context", "objects"),
    [
        ("rain", {"umbrella", "rain jacket", "rain boots"}),
        ("cold weather", {"winter coat", "scarf", "winter gloves"}),
        ("black-tie event", {"suit", "dress shoes", "bow tie"}),
        ("beach", {"swimsuit", "beach towel", "sunscreen"}),
        ("gardening", {"gardening gloves", "trowel", "watering can"}),
        ("cooking", {"frying pan", "spatula", "cutting board"}),
        ("baking", {"mixing bowl", "whisk", "baking tray"}),
        ("garage tools", {"hammer", "wrench", "screwdriver", "measuring tape"}),
        ("measuring round objects", {"measuring tape"}),
        ("first aid", {"first aid kit"}),
        ("fire", {"fire extinguisher"}),
        ("bedtime", {"pillow", "blanket"}),
        ("workout", {"dumbbells", "yoga mat", "water bottle"}),
        ("sweeping", {"broom", "dustpan"}),
        ("reading", {"book", "reading glasses"}),
    ],
)
def test_context_defaults(kb: KnowledgeBase, context: str, objects: set[str]) -> None:
    assert {obj.name for obj in kb.context(context).defaults} == objects


def test_hierarchical_and_look_alike_knowledge(kb: KnowledgeBase) -> None:
    tools = kb.context("garage tools")
    assert tools.room_hint == "garage"
    assert "tools" in tools.categories
    tape = kb.context("measuring round objects").objects[0]
    assert "ruler" in tape.avoid
    boots = next(obj for obj in kb.context("rain").objects if obj.name == "rain boots")
    assert {"shoes", "footwear"} <= set(boots.is_a)
    assert "sneakers" in boots.avoid
    assert "waterproof" in boots.attributes


def test_generics_collect_the_nouns_an_object_refines_in_every_context(kb: KnowledgeBase) -> None:
    assert {("shoe",), ("boot",), ("footwear",)} <= kb.generics("rain boots")
    assert ("jacket",) in kb.generics("suit")
    assert kb.generics("toaster") == frozenset()


def test_unseen_concepts_stay_out_of_the_kb(kb: KnowledgeBase) -> None:
    # The unseen evaluation set must remain unseen: none of its answers is a KB object or cue.
    unseen_answers = {
        "corkscrew", "needle", "thread", "ladder", "bicycle pump", "telescope", "mousetrap", "blender",
        "yarn", "knitting needles", "chessboard", "bouquet", "greeting card", "forklift", "fire hydrant",
        "clothes hanger", "lint roller", "photo album", "folding chair", "tennis racket", "tennis ball",
        "kite", "candle", "camera", "ladle",
    }  # fmt: skip
    kb_objects = {obj.name for context in kb.contexts for obj in context.objects}
    assert not kb_objects & unseen_answers
    kb_words = {
        word
        for context in kb.contexts
        for text in (*context.cues, *context.phrases)
        for word in tokenize(text)
    }
    assert not kb_words & {
        "corked",
        "sew",
        "knit",
        "telescope",
        "moon",
        "smoothie",
        "blend",
        "chess",
        "kite",
        "ladle",
    }


def test_vocabulary_lookup() -> None:
    vocabulary = Vocabulary.from_lines(
        ["# comment", "rain jacket | raincoat", "eyeglasses | glasses", "glass | tumbler", "shorts", "chair"]
    )
    assert vocabulary.lookup("Raincoat") == "rain jacket"
    assert vocabulary.lookup("rain jackets") == "rain jacket"
    assert vocabulary.lookup("chairs") == "chair"
    assert vocabulary.lookup("glasses") == "eyeglasses"  # exact form beats the singular "glass"
    assert vocabulary.lookup("glass") == "glass"
    assert vocabulary.lookup("short") is None  # an adjective is no garment
    assert vocabulary.canonical("Flux  Capacitor") == "flux capacitor"
    assert vocabulary.surfaces("rain jacket") == ("rain jacket", "raincoat")


def test_mentions_take_the_longest_name(kb: KnowledgeBase) -> None:
    tokens = tokenize("look for the short red fire hydrant and two folding chairs")
    mentions = kb.vocabulary.mentions(tokens)
    assert [(m.canonical, tokens[m.start : m.end]) for m in mentions] == [
        ("fire hydrant", ["fire", "hydrant"]),
        ("folding chair", ["folding", "chairs"]),
    ]


def test_duplicate_vocabulary_names_are_rejected() -> None:
    with pytest.raises(KnowledgeError, match=r"vocab:2: 'brolly' already names 'umbrella'"):
        Vocabulary.from_lines(["umbrella | brolly", "parasol | brolly"], "vocab")


_VOCAB = "umbrella\nrain boots\nhammer\n"
_ROOMS = "rooms:\n  garage: {aliases: [], description: a garage}\n"


def _load(tmp_path: Path, contexts: str) -> KnowledgeBase:
    (tmp_path / "v.txt").write_text(_VOCAB)
    (tmp_path / "k.yaml").write_text(_ROOMS + contexts)
    return load_knowledge(tmp_path / "k.yaml", tmp_path / "v.txt", None)


def test_a_small_knowledge_file_loads(tmp_path: Path) -> None:
    kb = _load(
        tmp_path,
        "contexts:\n  - {name: rain, cues: [rain], phrases: [it rains], objects: [{name: Umbrella}],"
        " room_hint: garage}\n",
    )
    assert kb.context("rain").objects[0].name == "umbrella"
    assert kb.room_names() == {"garage": "garage"}


@pytest.mark.parametrize(
    ("contexts", "message"),
    [
        (
            "contexts:\n  - {name: rain, phrases: [x], objects: [{name: kite}]}\n",
            r"objects\[0\]\.name: 'kite' is not in",
        ),
        (
            "contexts:\n  - {name: rain, phrases: [x], objects: [{name: umbrella}], colour: red}\n",
            "unknown keys",
        ),
        (
            "contexts:\n  - {name: rain, phrases: [x], objects: [{name: umbrella}], room_hint: moon}\n",
            "not a room type",
        ),
        ("contexts:\n  - {name: rain, objects: [{name: umbrella}]}\n", "phrases: at least one"),
        (
            "contexts:\n  - {name: rain, phrases: [x], objects: [{name: umbrella, default: false}]}\n",
            "at least one object",
        ),
        (
            "contexts:\n  - {name: rain, phrases: [x], objects: [{name: umbrella, wear: 1}]}\n",
            r"wear: expected true/false",
        ),
        (
            "contexts:\n  - {name: a, phrases: [x], objects: [{name: hammer}]}\n"
            "  - {name: a, phrases: [y], objects: [{name: hammer}]}\n",
            "duplicate context names",
        ),
    ],
)
def test_malformed_knowledge_names_file_and_field(tmp_path: Path, contexts: str, message: str) -> None:
    with pytest.raises(KnowledgeError, match=message) as caught:
        _load(tmp_path, contexts)
    assert "k.yaml" in str(caught.value)


def test_uses_describe_many_objects(kb: KnowledgeBase) -> None:
    assert len(kb.uses) >= len(kb.vocabulary) // 2
    assert all(name in kb.vocabulary.names for name in kb.uses)
    assert kb.description("hammer").startswith("hammer: ")
    assert kb.description("flux capacitor") == "flux capacitor"
    assert "hammer" in kb.vocabulary.in_section("tools")
    assert "umbrella" not in kb.vocabulary.in_section("tool")


@pytest.mark.parametrize(
    ("uses", "message"),
    [("uses:\n  kite: fly it\n", "not in the vocabulary"), ("uses:\n  umbrella: ''\n", "non-empty string")],
)
def test_malformed_uses_name_file_and_field(tmp_path: Path, uses: str, message: str) -> None:
    contexts = "contexts:\n  - {name: rain, phrases: [x], objects: [{name: umbrella}]}\n"
    with pytest.raises(KnowledgeError, match=message):
        _load(tmp_path, contexts + uses)


def test_every_fetchable_vocabulary_name_has_situations_that_do_not_name_it(kb: KnowledgeBase) -> None:
    vocabulary = kb.vocabulary
    fetchable = {name for name in vocabulary.names if vocabulary.sections.get(name) != "people"}
    assert set(kb.situations) == fetchable
    for name, sentences in kb.situations.items():
        assert 2 <= len(sentences) <= 4, name
        for sentence in sentences:
            words = f" {' '.join(tokenize(sentence))} "
            assert not any(f" {' '.join(tokenize(surface))} " in words for surface in vocabulary.surfaces(name)), (
                f"{name}: {sentence!r} names its object"
            )


@pytest.mark.parametrize(
    ("situations", "message"),
    [
        ('situations:\n  kite: ["the wind is up"]\n', "situations.kite: 'kite' is not in the vocabulary"),
        ("situations:\n  umbrella: []\n", "situations.umbrella: expected a non-empty list"),
        ('situations:\n  umbrella: ["", "x"]\n', "situations.umbrella: expected a non-empty list"),
        ('situations:\n  umbrella: ["a"]\n  Umbrella: ["b"]\n', "a second entry for 'umbrella'"),
        ("uses: {}\n", "one top-level key 'situations'"),
    ],
)
def test_malformed_situations_name_file_and_entry(tmp_path: Path, situations: str, message: str) -> None:
    (tmp_path / "v.txt").write_text(_VOCAB)
    (tmp_path / "s.yaml").write_text(situations)
    vocabulary = Vocabulary.from_lines(_VOCAB.splitlines(), "v.txt")
    with pytest.raises(KnowledgeError, match=message) as caught:
        load_situations(tmp_path / "s.yaml", vocabulary)
    assert "s.yaml" in str(caught.value)


def test_a_knowledge_base_loads_without_situations(tmp_path: Path) -> None:
    contexts = "contexts:\n  - {name: rain, phrases: [x], objects: [{name: umbrella}]}\n"
    (tmp_path / "s.yaml").write_text('situations:\n  umbrella: ["it is pouring outside"]\n')
    assert _load(tmp_path, contexts).situations == {}
    kb = load_knowledge(tmp_path / "k.yaml", tmp_path / "v.txt", tmp_path / "s.yaml")
    assert kb.situations == {"umbrella": ("it is pouring outside",)}


def test_every_vocabulary_name_has_a_use(kb: KnowledgeBase) -> None:
    # Purposes are matched against what objects are for, so no object may lack a use.
    assert set(kb.uses) == set(kb.vocabulary.names)


def test_one_name_spelled_two_ways_is_rejected() -> None:
    with pytest.raises(
        KnowledgeError, match=r"vocab: 'stepladder' \(stepladder\) and 'step ladder' \(ladder\)"
    ):
        Vocabulary.from_lines(["ladder | step ladder", "stepladder"], "vocab")
    assert Vocabulary.from_lines(["ladder | step ladder | stepladder"]).lookup("stepladder") == "ladder"


def _lexical_kb() -> KnowledgeBase:
    vocabulary = Vocabulary.from_lines(
        ["blender", "fly swatter", "kite", "food container", "tv stand", "sewing kit"]
    )
    uses = {"kite": "fly in the wind", "fly swatter": "kill flies", "food container": "store fruit"}
    return KnowledgeBase(vocabulary, (), (), uses)


def test_lexical_index_names_an_instrument_by_its_derived_verb() -> None:
    index = LexicalIndex(_lexical_kb())
    scores = dict(zip(index.names, index.scores([("fruit", 1.0)], verbs=[(stem("blend"), 1.5)]), strict=True))
    assert scores["blender"] > scores["food container"] > 0.0  # the verb outweighs a shared use word
    assert scores["kite"] == scores["tv stand"] == 0.0
    sewing = dict(zip(index.names, index.scores([], verbs=[(stem("sew"), 1.0)]), strict=True))
    assert sewing["sewing kit"] == pytest.approx(index.idf(stem("sew")))


def test_lexical_index_counts_a_noun_that_echoes_the_verb_like_a_use_word() -> None:
    index = LexicalIndex(_lexical_kb(), use_weight=0.6)
    fly = dict(zip(index.names, index.scores([(stem("windy"), 1.0)], verbs=[("fly", 1.0)]), strict=True))
    # "fly" in "fly swatter" is the insect, not the action: it counts no more than kite's use does.
    assert fly["kite"] > fly["fly swatter"] > 0.0
    assert fly["fly swatter"] == pytest.approx(0.6 * index.idf("fly"))


def test_lexical_index_weighs_rare_stems_more() -> None:
    index = LexicalIndex(_lexical_kb())
    assert index.idf("blend") == pytest.approx(1.0)  # one name has it
    assert 0.0 < index.idf("fly") < 1.0  # two names have it
    assert index.idf("unheard") == 0.0


def _instrument_kb() -> KnowledgeBase:
    vocabulary = Vocabulary.from_lines(
        [
            "# --- tools and hardware",
            "power drill | drill | cordless drill",
            "drill bits",
            "padlock | lock",
            "# --- office and school",
            "sign",
            "# --- misc",
            "keys",
        ]
    )
    uses = {"keys": "lock and unlock doors", "sign": "shows a notice", "drill bits": "fit a drill"}
    return KnowledgeBase(vocabulary, (), (), uses)


def test_lexical_index_names_an_instrument_by_its_one_word_head() -> None:
    index = LexicalIndex(_instrument_kb(), use_weight=0.6)
    drill = dict(zip(index.names, index.scores([], verbs=[(stem("drill"), 1.0)]), strict=True))
    # "to drill": the power drill (its head "drill" names it alone) in full, the bits as a name word.
    assert drill["power drill"] == pytest.approx(index.idf("drill"))
    assert drill["drill bits"] == pytest.approx(0.6 * index.idf("drill"))
    # An alias that is no head ("lock" of padlock) and a name outside the instrument sections ("to
    # sign the card") are not named by the verb.
    lock = dict(zip(index.names, index.scores([], verbs=[(stem("lock"), 1.0)]), strict=True))
    assert lock["padlock"] == pytest.approx(0.6 * index.idf("lock"))
    sign = dict(zip(index.names, index.scores([], verbs=[(stem("sign"), 1.0)]), strict=True))
    assert sign["sign"] == pytest.approx(0.6 * index.idf("sign"))


def test_food_is_its_own_section_apart_from_kitchen_instruments(kb: KnowledgeBase) -> None:
    assert kb.vocabulary.sections["bread"] == "food and drink"
    assert kb.vocabulary.sections["water"] == "food and drink"
    assert kb.vocabulary.sections["whisk"] == "kitchen"


def test_lexical_index_counts_what_is_acted_on_in_a_name_like_a_use_word() -> None:
    vocabulary = Vocabulary.from_lines(["coffee mug", "thermos", "kettle", "teapot"])
    uses = {"thermos": "keeps coffee or tea hot for hours"}
    index = LexicalIndex(KnowledgeBase(vocabulary, (), (), uses), use_weight=0.6)
    coffee = stem("coffee")
    plain = dict(zip(index.names, index.scores([(coffee, 1.0)]), strict=True))
    assert plain["coffee mug"] > plain["thermos"] > 0.0  # a name word counts in full ...
    acted_on = index.scores([(coffee, 1.0)], patients=frozenset({coffee}))
    scores = dict(zip(index.names, acted_on, strict=True))
    # ... unless it is what the request acts on ("keeps *coffee* hot"): then it is one use word.
    assert scores["coffee mug"] == pytest.approx(scores["thermos"]) == pytest.approx(0.6 * index.idf(coffee))


@pytest.mark.parametrize(
    ("surface", "canonical"),
    [
        ("walking aid", "walking cane"),
        ("soft toy", "teddy bear"),
        ("parcel", "package"),
        ("hearing protectors", "earmuffs"),
        ("welding helmet", "welding mask"),
        ("school bag", "backpack"),
        ("camp stove", "camping stove"),
        ("firewood bundle", "firewood"),
        ("trail map", "map"),
        ("novel", "book"),
        ("eye protection", "safety goggles"),
        ("pallet truck", "pallet jack"),
    ],
)
def test_common_names_of_objects_are_aliases(kb: KnowledgeBase, surface: str, canonical: str) -> None:
    assert kb.vocabulary.lookup(surface) == canonical


def test_a_pallet_jack_is_not_a_pallet(kb: KnowledgeBase) -> None:
    assert kb.vocabulary.lookup("pallet jack") != kb.vocabulary.lookup("pallet")


@pytest.mark.parametrize(
    ("context", "objects"),
    [
        ("campfire", {"firewood"}),
        ("hot work", {"welding mask"}),
        ("industrial site", {"hard hat", "safety vest"}),
        ("packed lunch", {"thermos", "lunch box"}),
    ],
)
def test_work_and_outdoor_context_defaults(kb: KnowledgeBase, context: str, objects: set[str]) -> None:
    assert {obj.name for obj in kb.context(context).defaults} == objects


def test_a_work_site_refines_generic_protective_gear(kb: KnowledgeBase) -> None:
    site = {obj.name: obj for obj in kb.context("industrial site").objects}
    assert "helmet" in site["hard hat"].is_a and "gloves" in site["work gloves"].is_a
    assert ("medical", "supply") in kb.generics("first aid kit")


# --- round 4 (issue 6): a broader knowledge base ---------------------------------------------------


def test_the_knowledge_base_covers_many_everyday_domains(kb: KnowledgeBase) -> None:
    assert len(kb.contexts) >= 150
    assert len({context.name for context in kb.contexts}) == len(kb.contexts)
    for context in kb.contexts:
        assert context.phrases, context.name  # every context can be found by similarity too


@pytest.mark.parametrize(
    ("context", "objects"),
    [
        ("funeral", {"suit"}),
        ("wedding", {"suit", "dress shoes"}),
        ("welcoming new neighbours", {"gift"}),
        ("comforting someone", {"tissues"}),
        ("vet visit", {"pet carrier"}),
        ("teething", {"teether"}),
        ("changing a wheel", {"car jack", "spare tire"}),
        ("internet trouble", {"router"}),
        ("burn", {"first aid kit"}),
        ("heavy boxes", {"hand truck"}),
    ],
)
def test_round_four_context_defaults(kb: KnowledgeBase, context: str, objects: set[str]) -> None:
    assert {obj.name for obj in kb.context(context).defaults} == objects


@pytest.mark.parametrize(
    ("context", "objects"),
    [
        ("visiting as a guest", {"flowers"}),
        ("condolences", {"flowers"}),
        ("caring for an elderly relative", {"blanket"}),
        ("new colleague", {"pen", "notebook"}),
        ("leaving do", {"gift"}),
        ("engagement", {"ring"}),
        ("christening", {"gift"}),
        ("parents' day", {"gift"}),
        ("making amends", {"flowers"}),
    ],
)
def test_round_five_social_context_defaults(kb: KnowledgeBase, context: str, objects: set[str]) -> None:
    assert {obj.name for obj in kb.context(context).defaults} == objects


def test_social_occasions_refine_generic_clothing(kb: KnowledgeBase) -> None:
    suit = next(obj for obj in kb.context("funeral").objects if obj.name == "suit")
    assert {"jacket", "outfit", "clothes"} <= set(suit.is_a)
    assert "formal" in suit.attributes and "costume" in suit.avoid
    # A burn's ice pack is only reached when asked for something cold.
    ice = next(obj for obj in kb.context("burn").objects if obj.name == "ice pack")
    assert not ice.default


def test_cue_words_that_name_a_participant_or_a_room_are_avoided(kb: KnowledgeBase) -> None:
    """Cues fire outright, so they must name a situation: not a participant ("puppy", "crying" of a
    baby) and not a room alias ("study" aside, which the reasoner skips when it reads as a place)."""
    cues = {cue for context in kb.contexts for cue in context.cues}
    assert not cues & {"puppy", "kitten", "crying", "wake", "toast", "pasta", "stream", "laundry"}
