"""Symbolic parse of an operator instruction: requested items, counts, attributes, room hints.

No embeddings here: this is the rule-based half of the embedded reasoner. It finds the request
verbs ("find", "bring", "look for", "there is", "check the garage for"), splits what follows
into items ("an umbrella, an appropriate jacket, and shoes"), and for each item keeps its head
noun (a vocabulary name when it is one), its count, its descriptive attributes ("tall white"),
and whether it is *indefinite* ("something to measure the pipe", "what I need", "the
equipment"), which leaves the choice of objects to the context. Everything that is not an
item is context text, for the grounding step to match against the knowledge base.

A few English patterns are read apart: the container of "pack everything into her school bag"
is the item; "protection for her eyes" is the compound "eye protection"; a purpose that ends with
its preposition ("the thing to cook on and some wood") ends the item; and a statement that
something was delivered to the user ("a parcel arrived for me") asks for it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace
from itertools import pairwise

from executive.reasoners.knowledge import Mention, Vocabulary
from executive.reasoners.text import parse_count

_WORD = re.compile(r"[A-Za-z0-9]+(?:['\-][A-Za-z0-9]+)*|,")
_CLAUSE_BREAK = re.compile(r"([.!?;:\n]+)")
# A lack is a request: "her desk has *nothing to write with*" asks for something to write with.
_LACK = re.compile(
    r"\b(?:(?:there's|there is|there was|has|have|had|got|with) )?nothing (?:else )?to\b", re.IGNORECASE
)

# (tokens, strictness): 0 anywhere; 1 not after a determiner ("the need"); 2 only where an
# imperative can start ("weather report indicates" is no request); 3 likewise, but not after "to"
# ("*take* the watering can from the shed" asks for it, "we want to *take* the canoe out" does not).
_TRIGGERS: tuple[tuple[tuple[str, ...], int], ...] = tuple(
    (tuple(phrase.split()), strictness)
    for phrase, strictness in (
        ("find", 0),
        ("locate", 0),
        ("fetch", 0),
        ("bring", 0),
        ("grab", 0),
        ("get", 0),
        ("get out", 0),
        ("retrieve", 0),
        ("pick up", 0),
        ("look for", 0),
        ("looking for", 0),
        ("search for", 0),
        ("searching for", 0),
        ("hunt for", 0),
        ("seek", 0),
        ("go to", 0),
        ("head to", 0),
        ("navigate to", 0),
        ("walk to", 0),
        ("move to", 0),
        ("drive to", 0),
        ("take me to", 0),
        ("show me", 0),
        ("hand me", 0),
        ("pass me", 0),
        ("give me", 0),
        ("where is", 0),
        ("where are", 0),
        ("where's", 0),
        ("there is", 0),
        ("there are", 0),
        ("there's", 0),
        ("there seems to be", 0),
        ("there might be", 0),
        ("there may be", 0),
        ("there should be", 0),
        ("is there", 0),
        ("are there", 0),
        ("can't find", 0),
        ("cannot find", 0),
        # A gerund after "mind", "try", "help": "would you mind fetching the stapler".
        ("finding", 0),
        ("fetching", 0),
        ("bringing", 0),
        ("grabbing", 0),
        ("locating", 0),
        ("retrieving", 0),
        # Questions about an object: "have you seen my keys?", "do we have any aspirin?".
        ("have you seen", 0),
        ("has anyone seen", 0),
        ("has anybody seen", 0),
        ("did you see", 0),
        ("do we have", 1),
        ("do you have", 1),
        ("have we got", 1),
        ("do we still have", 1),
        ("could use", 1),
        ("i'd like", 1),
        ("would like", 1),
        ("i'd love", 1),
        ("would love", 1),
        ("missing", 1),
        ("need", 1),
        ("needs", 1),
        ("want", 1),
        ("wants", 1),
        ("require", 1),
        ("requires", 1),
        ("lost", 1),
        ("misplaced", 1),
        ("report", 2),
        ("spot", 2),
        ("identify", 2),
        ("collect", 2),
        ("gather", 2),
        ("prepare", 2),
        ("pack", 2),
        ("pick", 2),
        ("put", 2),
        ("place", 2),
        ("take", 3),
        ("count", 2),
        ("set out", 2),
        ("lay out", 2),
        ("set up", 2),
    )
)
_TRIGGERS_LONGEST_FIRST = tuple(sorted(_TRIGGERS, key=lambda entry: -len(entry[0])))
# Quantifiers that float after a subject: "the kids *each* need", "we *all* want".
_FLOATING_QUANTIFIERS = frozenset({"each", "all", "both"})
# "Where did I put my keys?": "where", an auxiliary, a subject and one of these verbs open a request.
_WHERE_AUXILIARIES = frozenset(
    {"did", "do", "does", "have", "has", "had", "could", "can", "would", "should", "might", "may"}
)
_WHERE_SUBJECTS = frozenset(
    {"i", "you", "we", "he", "she", "they", "someone", "somebody", "anyone", "anybody", "last", "just",
     "ever", "usually", "always", "normally"}
)  # fmt: skip
_WHERE_VERBS = frozenset(
    {"put", "leave", "left", "keep", "kept", "store", "stored", "hide", "hid", "hidden", "place", "placed",
     "stash", "stashed", "see", "seen", "saw", "drop", "dropped", "set"}
)  # fmt: skip
# Subject pronouns: a one-word name right after one is a verb ("I saw", "we iron"), and "can" before
# one is the modal ("can you help?"), not a tin can.
_SUBJECT_PRONOUNS = frozenset({"i", "we", "he", "she", "they"})
_MODAL_NAMES = frozenset({"can"})
_MODAL_FOLLOWERS = _SUBJECT_PRONOUNS | frozenset(
    {"you", "it", "someone", "somebody", "anyone", "anybody", "not", "also", "only", "still", "now"}
)
# A state that says the object itself is wanted: it is lost ("my keys are missing") or used up
# ("we're out of toilet paper", "no more milk").
_LOST_STATES = frozenset({"missing", "gone", "lost", "nowhere", "disappeared", "vanished", "misplaced"})
_COPULAS = frozenset(
    {"is", "are", "was", "were", "be", "been", "has", "have", "had", "seems", "seem", "must", "all", "just",
     "completely", "totally", "still", "somehow", "gone"}
)  # fmt: skip
_DEPLETED_BEFORE_OUT = frozenset(
    {"is", "are", "we're", "i'm", "they're", "run", "ran", "running", "all", "completely", "totally",
     "almost", "nearly", "clean", "fresh", "we've", "i've"}
)  # fmt: skip
_PLACE_PREPOSITIONS = frozenset({"to", "of", "from", "into", "onto", "through", "toward", "towards"})
# Verbs whose object is a place, with the sought items after "for": "check the garage for tools".
_SEARCH_VERBS = frozenset({"check", "search", "look", "inspect", "explore", "scan", "comb", "hunt", "try"})
_IMPERATIVE_START = frozenset(
    {"", ",", "and", "then", "please", "to", "also", "you", "can", "could", "will", "so", "now", "first",
     "just", "quickly", "kindly"}
)  # fmt: skip

_MOTIONS = frozenset(
    tuple(phrase.split()) for phrase in ("go to", "head to", "walk to", "move to", "drive to", "navigate to")
)
"""Request triggers that send the robot somewhere; after "I have to" they say where the speaker goes."""
_PLAN_MODALS = frozenset({"have", "has", "need", "needs", "got", "going", "want", "wants", "ought", "plan"})
_SPEAKERS = frozenset({"i", "we", "he", "she", "they", "i've", "we've", "i'm", "we're", "still", "also"})


def _own_plan(tokens: list[str], index: int) -> bool:
    """True when the words before ``index`` are a subject's plan ("I have to", "we need to",
    "she's going to"), so a motion verb at ``index`` says where that person goes."""
    if index < 3 or tokens[index - 1] != "to" or tokens[index - 2] not in _PLAN_MODALS:
        return False
    return tokens[index - 3] in _SPEAKERS or tokens[index - 3].endswith("'s")


DETERMINERS = frozenset(
    {
        "a", "an", "the", "some", "any", "my", "his", "her", "their", "our", "your", "its", "this",
        "that", "these", "those", "me", "him", "us", "them", "you", "please", "also", "just",
        "another", "each", "every", "all", "of", "for", "pair", "pairs", "couple", "quickly", "again",
    }
)  # fmt: skip
_PRONOUNS = frozenset({"it", "them", "her", "him", "me", "us", "one", "ones", "there", "here"})
INDEFINITE = frozenset(
    {
        "something", "anything", "everything", "stuff", "things", "thing", "items", "item", "gear",
        "equipment", "supplies", "essentials", "necessities", "whatever", "what", "ready", "dressed",
        "prepared", "equipped", "clothes", "clothing", "outfit", "attire", "garments", "kit",
    }
)  # fmt: skip
_WEAR_WORDS = frozenset({"wear", "wearing", "dressed", "clothes", "clothing", "outfit", "attire", "garments"})
_SINGLE = frozenset({"something", "anything", "thing", "item"})
# "get the party ready", "get Rob dressed": the object is left to the context.
_STATES = frozenset({"ready", "dressed", "prepared", "equipped"})
# Evaluative modifiers: they ask for the context's choice, they do not describe the object.
VAGUE = frozenset(
    {
        "appropriate", "suitable", "proper", "right", "correct", "good", "nice", "necessary", "needed",
        "relevant", "matching", "fitting", "adequate", "decent", "sensible", "useful", "required",
        "best", "favourite", "favorite", "usual", "own", "perfect", "ideal", "certain",
        # Quantity and choice words: "an *extra* chair", "*either* a pen or a pencil", "some *more* napkins".
        "either", "neither", "extra", "additional", "more", "no", "other", "else",
    }
)  # fmt: skip
# An indefinite person ends a noun phrase too: "the water bottle somebody left on the stairs".
_SOMEONE = frozenset({"somebody", "someone", "anybody", "anyone", "everybody", "everyone", "nobody"})
# Words that end an item's noun phrase; what follows is context ("a jacket for the rain").
_CUT = frozenset(
    {
        "for", "to", "in", "on", "at", "near", "from", "by", "with", "that", "which", "who", "so",
        "because", "since", "if", "when", "before", "after", "while", "under", "inside", "behind",
        "beside", "next", "outside", "into", "onto", "around", "somewhere", "anywhere", "everywhere",
        "nowhere", "where", "over", "there",
        "here", "please", "today", "tonight", "now", "first", "too", "wearing", "is", "are", "was",
        "were", "and", "or", "then", "as", "than", "like", "up", "down", "off", "out", "this",
        "tomorrow", "soon", "asap", "immediately", "yesterday", "earlier", "later", "recently",
        # An auxiliary verb follows a subject, never a part of its name: "the rangers should have".
        "should", "would", "could", "must", "might", "shall", "have", "has", "had",
        # A subject pronoun after a noun opens a relative clause: "the aid he walks with".
        "he", "she", "i", "we", "they", "i'm", "i'd", "i've", "i'll", "he's", "she's", "we're",
        "they're", "you",
    }
) | _SOMEONE  # fmt: skip
_SEPARATORS = frozenset({",", "and", "or", "plus", "then"})
_TAIL_DESCRIBERS = frozenset({"in", "with", "wearing"})
COLOURS = frozenset(
    {
        "red", "green", "blue", "yellow", "orange", "purple", "pink", "brown", "black", "white",
        "grey", "gray", "silver", "gold", "golden", "beige", "navy", "maroon", "teal", "turquoise",
        "cyan", "magenta", "violet", "tan", "cream", "ivory", "khaki", "olive", "striped", "spotted",
        "checkered", "plaid", "floral",
    }
)  # fmt: skip
# Overlapping neighbourhoods of hue words: a colour seen under shading reads as a neighbour ("red"
# as "maroon", "navy" as "black"), so only colours that share no neighbourhood contradict each other.
# Black and gray do contradict: shading scales a colour, and black stays black (the simulated
# captions undo the shading; a gray laptop read 0.43-0.66 grey, never black), while "a black
# laptop" among gray and silver ones is exactly what an uncommon description asks to tell apart.
# "charcoal" (dark gray) bridges the two.
_COLOUR_NEIGHBOURHOODS: tuple[frozenset[str], ...] = tuple(
    frozenset(group.split())
    for group in (
        "black charcoal navy",
        "gray grey charcoal silver white",
        "white cream ivory beige",
        "beige tan khaki brown cream",
        "brown maroon orange tan",
        "red maroon pink magenta crimson",
        "red orange",
        "orange yellow gold golden",
        "yellow gold golden olive lime khaki",
        "green lime olive teal",
        "teal turquoise cyan blue",
        "blue navy purple violet",
        "purple violet magenta pink",
    )
)
HUES = frozenset(word for group in _COLOUR_NEIGHBOURHOODS for word in group)


def colours_agree(wanted: str, seen: str) -> bool:
    """True when a caption's colour ``seen`` may be the ``wanted`` one (the same or a neighbour).

    Words that are no hue (patterns such as "striped", unknown words) agree with anything.
    """
    if wanted not in HUES or seen not in HUES:
        return True
    return any(wanted in group and seen in group for group in _COLOUR_NEIGHBOURHOODS)


@dataclass(frozen=True)
class ItemRequest:
    """One requested item of an instruction.

    Attributes:
        text: the item's words as written (lower case), e.g. ``"an appropriate jacket"``.
        name: the head noun's canonical vocabulary name, or None when it is not a vocabulary name.
        head: the head noun phrase (``"jacket"``, ``"tools"``, ``"flux capacitor"``); ``""`` for
            indefinite items.
        attributes: descriptive modifiers kept for the target (``("tall", "white")``).
        count: how many are wanted (``"two chairs"`` -> 2).
        indefinite: True when the context must decide what the item is ("something to ...").
        single: True for an indefinite item that asks for one thing ("something", "anything").
        wear: True when the item is to be worn ("something to wear", "get him dressed").
        purpose: what an indefinite item is for (``"to measure the perimeter of a pipe"``,
            ``"for sunburn"``), ``""`` if not said.
        description: the item's own words without articles, relative clause included
            (``"aid he walks with"``, ``"something cosy for his feet"``, ``"jacket that will
            keep her dry"``): what the grounding embeds to choose among objects.
        appositive: what a following "the ... one" said of the item (``"hard one i carry to
            meetings"`` in "the case, the hard one I carry to meetings"), ``""`` if nothing.
    """

    text: str
    name: str | None
    head: str
    attributes: tuple[str, ...] = ()
    count: int = 1
    indefinite: bool = False
    single: bool = False
    wear: bool = False
    purpose: str = ""
    description: str = ""
    appositive: str = ""


@dataclass(frozen=True)
class ParsedInstruction:
    """The symbolic parse of an instruction.

    Attributes:
        text: the instruction as given.
        clauses: its sentences / clauses, lower case.
        items: requested items in order of mention (may be empty: pure context).
        room_hint: the room type named as the place to search, or None.
        tokens: all tokens (lower-case words and commas), for cue matching.
        mentions: vocabulary names found in ``tokens``.
        incidental: canonical names mentioned but not requested ("pipe" in "measure a pipe").
        purposes: each clause's purpose phrase ("to play a round of tennis"), where it has one.
        ruled_out: canonical names the speaker says are not wanted ("not the razor", "no knives
            or forks needed").
    """

    text: str
    clauses: tuple[str, ...]
    items: tuple[ItemRequest, ...]
    room_hint: str | None
    tokens: tuple[str, ...]
    mentions: tuple[Mention, ...]
    incidental: tuple[str, ...]
    purposes: tuple[str, ...] = ()
    ruled_out: tuple[str, ...] = ()

    @property
    def has_specific_items(self) -> bool:
        """True when at least one item names a concrete object."""
        return any(not item.indefinite for item in self.items)


@dataclass(frozen=True)
class CaptionSubject:
    """What a caption (or any short description) says the object is.

    Attributes:
        name: canonical vocabulary name of the head of the caption's first noun phrase
            (``"umbrella"`` in ``"a black umbrella leaning on the wall"``), None when it names none.
        words: that noun phrase up to and including its head, lower case.
        colours: the hue words of ``words`` (``("black",)``).
    """

    name: str | None
    words: tuple[str, ...] = ()
    colours: tuple[str, ...] = ()


# Pieces of a caption that describe its subject apart: "black umbrella (waterproof, folding), about 0.9 m".
_CAPTION_BREAK = re.compile(r"[()\[\],.;:!?\n]+")
# A place named before any object: its nouns are no subject ("on the table, a black umbrella").
_LOCATIVE = frozenset(
    {
        "in", "on", "at", "near", "under", "beside", "next", "behind", "by", "against", "inside", "outside",
        "over", "above", "below", "beneath", "atop", "between", "among", "along", "across", "underneath",
    }
)  # fmt: skip
# After the head, these end the noun phrase too ("an umbrella propped against the wall").
_CAPTION_CUT = _CUT | _LOCATIVE | frozenset({"has", "have", "having", "sits", "stands", "lies", "hangs"})


@dataclass(frozen=True)
class _Clause:
    """A parsed clause: lower-case ``tokens``, their ``raw`` spelling, its ``mentions`` and the
    ``offset`` of its first token in the whole instruction."""

    tokens: list[str]
    raw: list[str]
    mentions: list[Mention]
    offset: int


# Pronouns that refer back to an object named before: "please find it", "bring them here".
_REFERRING = frozenset({"it", "them", "those", "these"})
ANAPHORIC_ONE = "one"
"""The head of an item that is the pronoun "one" ("get me one from the fridge") until resolved."""
# What may follow an anaphoric "one": a place or the end ("one from the fridge", "one for me").
_AFTER_ONE = frozenset({"from", "in", "out", "off", "on", "at", "by", "over", "for", "too", "as", "please"})


def _before(mentions: list[Mention], end: int) -> list[Mention]:
    """The mentions that end at or before token ``end``."""
    return [mention for mention in mentions if mention.end <= end]


def _words(text: str) -> tuple[list[str], list[str]]:
    raw = _WORD.findall(text)
    return [word.lower() for word in raw], raw


class InstructionParser:
    """Parses instructions against a vocabulary and a table of room names.

    Args:
        vocabulary: the object vocabulary.
        rooms: room surface form (``"living room"``, ``"lounge"``) -> room type name.
    """

    def __init__(self, vocabulary: Vocabulary, rooms: dict[str, str]) -> None:
        self.vocabulary = vocabulary
        self._rooms = {tuple(surface.split()): name for surface, name in rooms.items()}
        self._room_lengths = sorted({len(key) for key in self._rooms}, reverse=True)
        self._people = frozenset(vocabulary.in_section("people"))

    def parse(self, instruction: str) -> ParsedInstruction:
        """Parse ``instruction``.

        Raises:
            ValueError: the instruction has no words.
        """
        clauses, elaborations, questions = _clauses(_LACK.sub("find something to", instruction))
        if not clauses or not any(_WORD.search(clause) for clause in clauses):
            raise ValueError("empty instruction")
        all_tokens: list[str] = []
        all_mentions: list[Mention] = []
        items: list[ItemRequest] = []
        requested_spans: list[tuple[int, int]] = []
        room_hint: str | None = None
        purposes: list[str] = []
        previous: list[tuple[ItemRequest, tuple[int, int]]] = []
        earlier: list[_Clause] = []
        distributed: set[int] = set()  # id() of the items of a clause that hands one to each
        ruled: list[str] = []
        for number, clause in enumerate(clauses):
            tokens, raw = _words(clause)
            purpose = purpose_phrase(tokens)
            if purpose:
                purposes.append(purpose)
            offset = len(all_tokens)
            mentions = _without_verb_homonyms(tokens, self.vocabulary.mentions(tokens))
            clause_room = self._room_hint(tokens, mentions)
            room_hint = room_hint or clause_room
            found = self._clause_items(tokens, raw, mentions) or _appearance_request(tokens)
            if not found and number in questions:
                found = _what_question(tokens)  # "What can I roll it on?" asks for something
            if not found:
                found = self._described_phrase(tokens, raw, mentions) or self._topic_asked_after(
                    tokens, raw, mentions
                )
            if not found and "please" in tokens[-1:] and tokens[0] in _ARTICLES:
                # "My costume from the drawer and the goggles, please.": a verbless polite request.
                found = self._list_items(tokens[:-1], raw[:-1], mentions)
            if not found and number in elaborations and _is_state_request(previous):
                # "Get Maria ready: an umbrella, a jacket and boots": the list says what "ready" means.
                found = self._list_items(tokens, raw, mentions)
                if any(not item.indefinite for item, _ in found):
                    items.pop()
                    requested_spans.pop()
            referent = None if found or items else self._pronoun_request(tokens, mentions)
            if referent is not None:
                # "Someone left a red flask upstairs. Please find it.": the object named before.
                here = _Clause(tokens[:referent], raw[:referent], _before(mentions, referent), offset)
                antecedent = self._antecedent([*earlier, here])
                if antecedent is not None:
                    item, span = antecedent
                    items.append(item)
                    requested_spans.append(span)
            found = self._resolve_one(found, earlier)
            previous = found
            for item, span in found:
                if clause_distributes(tokens):
                    distributed.add(id(item))
                items.append(item)
                requested_spans.append((span[0] + offset, span[1] + offset))
            ruled.extend(ruled_out(tokens, mentions))
            earlier.append(_Clause(tokens, raw, mentions, offset))
            all_tokens.extend(tokens)
            all_mentions.extend(Mention(m.start + offset, m.end + offset, m.canonical) for m in mentions)
        if not items:
            # No request verb at all: a question about an object ("Is the stapler in the office?")
            # or a state that makes the object itself the need ("my keys are missing", "we're out of
            # toilet paper") asks for it.
            for number, clause_parts in enumerate(earlier):
                for item, span in self._asked_about(clause_parts, question=number in questions):
                    items.append(item)
                    requested_spans.append(span)
        group = group_size(all_tokens)
        if group is not None:
            # "There'll be eight of us; bring a mug for each person": one mug per member.
            items = [
                replace(item, count=group)
                if item.count == 1 and (is_distributive(item.text.split()) or id(item) in distributed)
                else item
                for item in items
            ]
        incidental = tuple(
            dict.fromkeys(
                mention.canonical
                for mention in all_mentions
                if not any(start <= mention.start and mention.end <= end for start, end in requested_spans)
                and not _used_as_verb(all_tokens, mention.start)
            )
        )
        return ParsedInstruction(
            text=instruction,
            clauses=tuple(clause.lower() for clause in clauses),
            items=tuple(items),
            room_hint=room_hint,
            tokens=tuple(all_tokens),
            mentions=tuple(all_mentions),
            incidental=incidental,
            purposes=tuple(purposes),
            ruled_out=tuple(dict.fromkeys(ruled)),
        )

    def caption_subject(self, caption: str) -> CaptionSubject:
        """The object ``caption`` is about: the head of its first noun phrase that names one.

        Works on the simulator's ``"<colour> <label> (<attributes>), about <h> m tall"`` and on free
        captions ("there is a black umbrella next to the door"); "of" keeps the phrase going, so
        "a bottle of shampoo" is about shampoo. A caption that names no vocabulary object gives
        ``CaptionSubject(None)``.
        """
        for piece in _CAPTION_BREAK.split(caption):
            tokens = [word.lower() for word in _WORD.findall(piece) if word != ","]
            subject = self._phrase_subject(tokens)
            if subject is not None:
                return subject
        return CaptionSubject(None)

    def object_named(self, text: str) -> str | None:
        """The canonical vocabulary name ``text`` is about ("black first aid kit" -> "first aid kit")."""
        return self.caption_subject(text).name

    def _phrase_subject(self, tokens: list[str]) -> CaptionSubject | None:
        """The last vocabulary name of the first noun phrase of ``tokens``, or None."""
        starts = {mention.start: mention for mention in self.vocabulary.mentions(tokens)}
        head: Mention | None = None
        index = 0
        while index < len(tokens):
            mention = starts.get(index)
            if mention is not None:
                head, index = mention, mention.end
                continue
            word = tokens[index]
            if head is None and word in _LOCATIVE:
                return None  # a place comes first; its nouns are no subject
            if head is not None and word != "of":
                if word in _CAPTION_CUT or word.isdigit() or word.endswith(("ing", "ed")):
                    break  # "umbrella leaning on ...", "kit with a red cross", "kit mounted on ..."
                # Another noun follows the name: it is the head ("pen holder", "hose reel"), and it
                # is no vocabulary object.
                return CaptionSubject(None, tuple(tokens[: index + 1]))
            index += 1
        if head is None:
            return None
        words = tuple(tokens[: head.end])
        return CaptionSubject(head.canonical, words, tuple(word for word in words if word in HUES))

    # --- rooms ---------------------------------------------------------------------------------

    def _room_at(self, tokens: list[str], index: int) -> tuple[str, int] | None:
        for length in self._room_lengths:
            name = self._rooms.get(tuple(tokens[index : index + length]))
            if name is not None:
                return name, length
        return None

    def _room_hint(self, tokens: list[str], mentions: list[Mention]) -> str | None:
        spans = self.room_spans(tokens, mentions)
        return spans[0][2] if spans else None

    def room_spans(self, tokens: Sequence[str], mentions: Sequence[Mention]) -> list[tuple[int, int, str]]:
        """Every room named as a place in ``tokens``: ``(start, end, room type)``, token indices.

        A room must read as a place ("the garage", "in my bedroom"), not a verb ("study"), and not be
        part of an object name ("garden hose", "laundry basket").
        """
        spans = []
        for index in range(len(tokens)):
            if index == 0 or tokens[index - 1] not in DETERMINERS | {"in", "into", "at", "from"}:
                continue
            found = self._room_at(list(tokens), index)
            if found is None:
                continue
            name, length = found
            if any(m.start <= index and index + length <= m.end for m in mentions):
                continue
            spans.append((index, index + length, name))
        return spans

    def _place_start(self, tokens: list[str], start: int, stop: int) -> int:
        """Where a room phrase ("in the guest room", "from the garage") begins in ``[start, stop)``,
        else ``stop``."""
        for index in range(start + 1, stop):
            if tokens[index] not in {"in", "at", "from", "into", "inside"}:
                continue
            position = index + 1
            while position < stop and tokens[position] in DETERMINERS:
                position += 1
            if position < stop and self._room_at(tokens, position) is not None:
                return index
        return stop

    # --- requests ------------------------------------------------------------------------------

    def _trigger_at(self, tokens: list[str], index: int) -> int:
        """Length of the request trigger starting at ``index`` (0 when there is none)."""
        previous = tokens[index - 1] if index > 0 else ""
        for phrase, strictness in _TRIGGERS_LONGEST_FIRST:
            if tuple(tokens[index : index + len(phrase)]) != phrase:
                continue
            if strictness == 1 and (
                (previous in DETERMINERS and previous not in _FLOATING_QUANTIFIERS)
                or tokens[index + len(phrase) : index + len(phrase) + 1] == ["to"]
            ):
                continue  # "the need", "I need to measure" (a purpose, not an object)
            if strictness >= 2 and previous not in _IMPERATIVE_START:
                continue
            if strictness == 3 and previous == "to":
                continue
            if phrase == ("get", "out") and tokens[index + 2 : index + 3] == ["of"]:
                continue  # "get out of the rain": not "get out the good plates"
            if strictness >= 2 and previous == "to" and index > 1 and tokens[index - 2] in INDEFINITE:
                continue  # "something to *put* them in": the purpose of the item, not a request
            if phrase in _MOTIONS and _own_plan(tokens, index):
                continue  # "I have to walk to the bus stop": where the speaker goes, not a request
            return len(phrase)
        where = _where_request(tokens, index)
        if where:
            return where
        if (
            tokens[index] in {"so", ","}
            and tokens[index + 1 : index + 2] in (["something"], ["anything"])
            and tokens[index + 2 : index + 3] in (["to"], ["for"])
        ):
            return 1  # "we'll want to read in the tent, so something to hang up for light"
        if tokens[index] == "for" and any(token in _SEARCH_VERBS for token in tokens[:index]):
            return 1
        return 0

    def _clause_items(
        self, tokens: list[str], raw: list[str], mentions: list[Mention]
    ) -> list[tuple[ItemRequest, tuple[int, int]]]:
        protected = {index for m in mentions for index in range(m.start, m.end)}
        found: list[tuple[ItemRequest, tuple[int, int]]] = []
        index = 0
        while index < len(tokens):
            length = self._trigger_at(tokens, index) if index not in protected else 0
            if not length:
                index += 1
                continue
            start = index + length
            chunks = self._split(tokens, start, protected)
            listed_from = len(found)
            for number, (chunk_start, chunk_end) in enumerate(chunks):
                if tokens[chunk_start] in _SEARCH_VERBS:
                    continue  # "... and check the shed for shears": the shed is where to look
                following = chunks[number + 1][0] if number + 1 < len(chunks) else None
                listed = following is not None and _starts_next_item(tokens, following)
                if len(found) > listed_from and not found[-1][0].indefinite:
                    apposition = _apposition(tokens, chunk_start, chunk_end, mentions)
                    if apposition is not None:
                        # "the round wooden board, the one we slice the cheese on": more words
                        # about the item just named, not a second item.
                        found[-1] = (_described_further(found[-1][0], *apposition), found[-1][1])
                        continue
                # An indefinite item's purpose runs on ("something to measure the pipe and the
                # wall") unless a listed item follows ("something to dry off with and something to ...").
                item = self._item(tokens, raw, chunk_start, chunk_end, mentions, run_on=not listed)
                if item is None:
                    continue
                found.append(item)
                if item[0].indefinite and not listed:
                    # The rest of the clause says what the indefinite item is for, up to another
                    # "and something ...": "something to put them in and something to stick on".
                    cut = _next_indefinite(tokens, chunk_start, len(tokens))
                    while cut < len(tokens):
                        more = self._item(tokens, raw, cut + 1, len(tokens), mentions)
                        if more is None or not more[0].indefinite:
                            break
                        found.append(more)
                        cut = _next_indefinite(tokens, cut + 1, len(tokens))
                    return found
            found[listed_from:] = _share_relative_clause(found[listed_from:])
            index = chunks[-1][1] if chunks else start
            index = max(index, start)
        return found

    def _asked_about(self, clause: _Clause, *, question: bool) -> list[tuple[ItemRequest, tuple[int, int]]]:
        """The objects a clause without a request verb asks for (spans in whole-instruction tokens).

        In a question, every noun phrase naming a vocabulary object that is no person and no place
        ("Is *the stapler* in the kitchen?"); in a statement, a phrase whose object is lost ("*my keys*
        are missing"), used up ("we're out of *toilet paper*", "no more *milk*") or about to be used
        ("I want to practise *the violin*", "let's play *football*").
        """
        tokens = clause.tokens
        found: list[tuple[ItemRequest, tuple[int, int]]] = []
        for start, (item, span) in self._noun_phrases(clause):
            if item.name is None or item.name in self._people:
                continue
            previous = tokens[start - 1] if start > 0 else ""
            at_place = previous in _PLACE_PREPOSITIONS and not _depleted_before(tokens, start)
            if previous in _LOCATIVE or at_place:
                continue  # "in the kitchen", "next to the door": where it is, not what is wanted
            if (
                question
                or _lost_after(tokens, span[1])
                or _depleted_before(tokens, start)
                or _delivered_after(tokens, span[1])
                or previous in _USE_VERBS
            ):
                found.append((item, (span[0] + clause.offset, span[1] + clause.offset)))
        return found

    def _noun_phrases(self, clause: _Clause) -> list[tuple[int, tuple[ItemRequest, tuple[int, int]]]]:
        """The clause's noun phrases, each opened by an article, a possessive or a count, or by a
        vocabulary name right after "of"/"more" ("out of toilet paper"): the start token of each and
        the item it makes."""
        tokens = clause.tokens
        starts = [
            index
            for index, token in enumerate(tokens)
            if (
                (token in _ARTICLES or (parse_count(token) is not None and token != "one"))
                and (index == 0 or tokens[index - 1] not in DETERMINERS)
            )
            or (
                index > 0
                and (tokens[index - 1] in {"of", "more"} or tokens[index - 1] in _USE_VERBS)
                and any(m.start == index for m in clause.mentions)
            )
        ]
        phrases = []
        for start, end in zip(starts, [*starts[1:], len(tokens)], strict=False):
            found = self._item(tokens, clause.raw, start, end, clause.mentions, run_on=False)
            if found is not None and not found[0].indefinite:
                phrases.append((start, found))
        return phrases

    def _pronoun_request(self, tokens: list[str], mentions: list[Mention]) -> int | None:
        """Where a request for a pronoun starts ("please *find* it", "find them for me"), or None."""
        protected = {index for m in mentions for index in range(m.start, m.end)}
        for index in range(len(tokens)):
            length = self._trigger_at(tokens, index) if index not in protected else 0
            following = tokens[index + length : index + length + 1]
            if length and following and following[0] in _REFERRING:
                return index
        return None

    def _antecedent(self, clauses: list[_Clause]) -> tuple[ItemRequest, tuple[int, int]] | None:
        """The object a pronoun refers back to, from the latest clause with noun phrases: its first
        phrase that names a vocabulary object other than a person ("a red insulated flask", not "the
        rooms"), else its first unknown one after the subject; None when that clause has neither.
        The span is in whole-instruction tokens."""
        for clause in reversed(clauses):
            tokens = clause.tokens
            starts = [
                index
                for index, token in enumerate(tokens)
                if (token in _ARTICLES or (parse_count(token) is not None and token != "one"))
                and (index == 0 or tokens[index - 1] not in DETERMINERS)
            ]
            phrases: list[tuple[int, tuple[ItemRequest, tuple[int, int]]]] = []
            for start, end in zip(starts, [*starts[1:], len(tokens)], strict=False):
                # A second article opens the next noun phrase ("our guest forgot *a* purple ball").
                found = self._item(tokens, clause.raw, start, end, clause.mentions, run_on=False)
                if found is not None and not found[0].indefinite:
                    phrases.append((start, found))
            # People are agents, not the thing to find ("the kids hid a rubber duck"), and so is an
            # unknown noun that opens the clause ("the rangers should have ...").
            named = [found for _, found in phrases if found[0].name not in (None, *self._people)]
            unnamed = [found for start, found in phrases if found[0].name is None and start > 0]
            for item, (start, end) in named[:1] or unnamed[:1]:
                return item, (start + clause.offset, end + clause.offset)
            if phrases:
                return None  # the nearest clause with noun phrases names no object to refer to
        return None

    def _list_items(
        self, tokens: list[str], raw: list[str], mentions: list[Mention]
    ) -> list[tuple[ItemRequest, tuple[int, int]]]:
        """The items of a bare list clause ("an umbrella, a jacket and some boots"), no verb needed."""
        protected = {index for m in mentions for index in range(m.start, m.end)}
        found = []
        for chunk_start, chunk_end in self._split(tokens, 0, protected):
            item = self._item(tokens, raw, chunk_start, chunk_end, mentions, run_on=False)
            if item is not None:
                found.append(item)
        return found

    def _split(self, tokens: list[str], start: int, protected: set[int]) -> list[tuple[int, int]]:
        """Item chunks ``[a, b)`` after a trigger, split at separators and at the next trigger."""
        chunks: list[tuple[int, int]] = []
        chunk_start = start
        index = start
        while index < len(tokens):
            token = tokens[index]
            if index not in protected and token in _SEPARATORS:
                if index > chunk_start:
                    chunks.append((chunk_start, index))
                chunk_start = index + 1
            elif index not in protected and index > start and self._trigger_at(tokens, index):
                if index > chunk_start:
                    chunks.append((chunk_start, index))
                return chunks  # the next request verb starts its own items
            index += 1
        if len(tokens) > chunk_start:
            chunks.append((chunk_start, len(tokens)))
        return chunks

    def _resolve_one(
        self, found: list[tuple[ItemRequest, tuple[int, int]]], earlier: list[_Clause]
    ) -> list[tuple[ItemRequest, tuple[int, int]]]:
        """``found`` with each anaphoric "one" replaced by the object an earlier clause names, or
        dropped when no earlier clause names one."""
        resolved = []
        for item, span in found:
            if item.head != ANAPHORIC_ONE or item.name is not None:
                resolved.append((item, span))
                continue
            antecedent = self._antecedent(earlier)
            if antecedent is not None and antecedent[0].name is not None:
                resolved.append((replace(antecedent[0], count=item.count), span))
        return resolved

    def _described_phrase(
        self, tokens: list[str], raw: list[str], mentions: list[Mention]
    ) -> list[tuple[ItemRequest, tuple[int, int]]]:
        """A verbless clause that is one described thing ("the stuff I lather on my chin"), as a
        request for it; [] for any other clause."""
        if len(tokens) < 4 or tokens[0] not in _ARTICLES | {"that", "this"} or _STATES & set(tokens):
            return []  # "the soup is ready": a state, no request
        found = self._item(tokens, raw, 0, len(tokens), mentions, run_on=False)
        if found is None or not found[0].indefinite or len(found[0].description.split()) < 4:
            return []
        return [(replace(found[0], single=True), found[1])]

    def _topic_asked_after(
        self, tokens: list[str], raw: list[str], mentions: list[Mention]
    ) -> list[tuple[ItemRequest, tuple[int, int]]]:
        """A described thing put first and then asked after ("that blue mug I drink tea from,
        where did it go?"), as a request for it; [] for any other clause."""
        if "," not in tokens:
            return []
        comma = tokens.index(",")
        rest = tokens[comma + 1 :]
        if (
            comma < 2
            or tokens[0] not in _ARTICLES | {"that", "this"}
            or rest[:1] != ["where"]
            or not _ASKED_AFTER & set(rest)
        ):
            return []
        found = self._item(tokens, raw, 0, comma, mentions, run_on=False)
        if found is None:
            return []
        return [(replace(found[0], single=True), found[1])]

    def _is_name(self, word: str, index: int) -> bool:
        """A capitalised word inside a clause that is no object name: a person ("Rob")."""
        if word == "I" or word.startswith("I'"):
            return False  # the speaker, capitalised as always
        return index > 0 and word[:1].isupper() and self.vocabulary.lookup(word) is None

    def _guard_for_body_part(
        self, tokens: list[str], index: int, head_end: int, end: int
    ) -> tuple[str, str, int] | None:
        """``(name, "eye protection", new head end)`` for "protection for her eyes" when the vocabulary
        names the compound of body part and protective noun, else None."""
        if head_end - index != 1 or tokens[index] not in _PROTECTIVE_NOUNS:
            return None
        position = head_end
        if position >= end or tokens[position] != "for":
            return None
        position += 1
        while position < end and tokens[position] in DETERMINERS:
            position += 1
        part = _BODY_PARTS.get(tokens[position]) if position < end else None
        if part is None:
            return None
        compound = f"{part} {tokens[index]}"
        name = self.vocabulary.lookup(compound)
        return (name, compound, position + 1) if name is not None else None

    def _packing_destination(
        self, tokens: list[str], raw: list[str], start: int, index: int, end: int, mentions: list[Mention]
    ) -> tuple[ItemRequest, tuple[int, int]] | None:
        """The container of "pack everything into her school bag": what is packed is already at hand,
        so the named container is the object wanted. None for any other phrase."""
        if start == 0 or tokens[start - 1] not in _PACKING_VERBS or tokens[index] not in _EVERYTHING:
            return None
        if index + 1 >= end or tokens[index + 1] not in _INTO:
            return None
        found = self._item(tokens, raw, index + 2, end, mentions, run_on=False)
        if found is None or found[0].indefinite or found[0].name is None:
            return None
        return found

    def _item(
        self,
        tokens: list[str],
        raw: list[str],
        start: int,
        end: int,
        mentions: list[Mention],
        *,
        run_on: bool = True,
    ) -> tuple[ItemRequest, tuple[int, int]] | None:
        if tokens[start] == "not":
            return None  # "the yellow umbrella, not the black one": an alternative ruled out
        lead = start
        while lead < end and tokens[lead] in _RECIPIENTS:
            lead += 1  # "find *me* the one for ..."
        pronoun_one = end - lead > 1 and tokens[lead] == "the" and tokens[lead + 1] in {"one", "ones"}
        if pronoun_one and (lead + 2 >= end or tokens[lead + 2] not in _ONE_PURPOSE):
            return None  # "the frying pan, the one hanging above the stove": said of an item named before
        count = 1
        half = False
        index = lead + 1 if pronoun_one else start
        while index < end and not pronoun_one:
            token = tokens[index]
            number = parse_count(token)
            if number is not None and not (token == "one" and index + 1 < end and tokens[index + 1] == "of"):
                count = max(1, number // 2) if half else number
            elif token == "half":
                half = True  # "half a dozen eggs"
            elif token in DETERMINERS or token.endswith("'s") or self._is_name(raw[index], index):
                pass  # articles, possessives ("Rob's"), names ("find Rob a coat")
            elif token in _QUANTITY_NOUNS and index + 1 < end and tokens[index + 1] == "of":
                index += 1  # "all sorts of gardening tools": the tools
            else:
                break
            index += 1
        text = " ".join(tokens[start:end])
        if index > start and tokens[index - 1] == "one" and (index >= end or tokens[index] in _AFTER_ONE):
            # "I fancy an egg. Get me *one* from the fridge": one more of the object named before.
            return ItemRequest(text, None, ANAPHORIC_ONE, count=count), (index - 1, index)
        if index >= end:
            return None
        if tokens[index] in _MODAL_NAMES and index + 1 < end and tokens[index + 1] in _MODAL_FOLLOWERS:
            return None  # "..., can you help?": a clause, not a noun phrase
        if tokens[index].split("'")[0] in _SUBJECT_PRONOUNS:
            return None  # "find my keys, I think they're upstairs": a clause with its own subject
        in_name = any(m.start == index and m.end > index + 1 for m in mentions)
        needs = start > 0 and tokens[start - 1] in {"need", "needs"}
        if needs and _is_gerund(tokens[index], mentions, index):
            return None  # "the pallet needs *shifting*": something to do, not an object
        destination = self._packing_destination(tokens, raw, start, index, end, mentions)
        if destination is not None:
            return destination
        state = next((i for i in range(index, end) if tokens[i] in _STATES), None)
        if (tokens[index] in INDEFINITE and not in_name) or state is not None or pronoun_one:
            # "the one for trimming the rose bush" asks, like "something for ...", for what serves.
            # The purpose ends where a room is named: "something to clean the air *in the guest room*",
            # and where a clause with its own subject begins: "something to read *while he waits*".
            stop = self._place_start(tokens, index, len(tokens) if run_on else end)
            stop = _subordinate_start(tokens, index, stop)
            stop = _next_indefinite(tokens, index, stop)
            rest = (
                tokens[index + 1 : stop]
                if state is None
                else [*tokens[index:state], *tokens[state + 1 : stop]]
            )
            wear = tokens[index] in _WEAR_WORDS or any(word in _WEAR_WORDS for word in rest)
            item = ItemRequest(
                text,
                None,
                "",
                count=count,
                indefinite=True,
                single=state is None
                and (tokens[index] in _SINGLE or pronoun_one or _free_relative(tokens, index, stop)),
                wear=wear,
                purpose=purpose_phrase(rest),
                description=_describe(tokens[index:stop]),
            )
            return item, (index, index + 1)  # nouns of the purpose stay incidental ("a pipe")
        head_end = index
        while head_end < end and (tokens[head_end] not in _CUT or _inside(head_end, mentions)):
            if head_end > index and tokens[head_end] in _SOMEONE:
                break  # "the umbrella somebody left": a person ends the name, even a vocabulary one
            if _describes(tokens, head_end) and any(m.end == head_end for m in mentions):
                break  # "the keys hanging by the door": a participle after a name describes it
            head_end += 1
        words = tokens[index:head_end]
        if not words or all(word in _PRONOUNS for word in words):
            return None
        guarded = self._guard_for_body_part(tokens, index, head_end, end)
        if guarded is not None:
            # "protection for her eyes" is "eye protection", a name the vocabulary may know.
            guard_name, guard_head, guard_end = guarded
            request = ItemRequest(
                text, guard_name, guard_head, count=count, description=_describe(tokens[index:end])
            )
            return request, (index, guard_end)
        named_inside = any(index <= m.start < head_end for m in mentions)
        if words[-1] in _VAGUE_HEADS and len(words) > 1 and not named_inside:
            # "the round evergreen thing we hang on the door": a thing its words describe, asked
            # for like "something ..." (the description and the context choose it).
            request = ItemRequest(
                text,
                None,
                "",
                count=count,
                indefinite=True,
                single=True,
                purpose=purpose_phrase(tokens[head_end:end]),
                description=_describe(tokens[index:end]),
            )
            return request, (index, head_end)
        room = self._room_at(tokens, index)
        if room is not None and room[1] == len(words):
            return None  # "go to the kitchen": a place, not an object
        if " ".join(words) in PLACES and not any(index <= m.start < head_end for m in mentions):
            return None  # "go to the park": a place outside the house, not an object either
        inside = [m for m in mentions if index <= m.start and m.end <= head_end]
        if inside and not _trails_unknown_noun(tokens[inside[-1].end : head_end]):
            head_mention = inside[-1]  # English noun phrases end with their head
            name: str | None = head_mention.canonical
            head = " ".join(tokens[head_mention.start : head_mention.end])
            modifiers = tokens[index : head_mention.start]
        else:
            # An unknown head ("hearing protectors" of "orange hearing protectors", which no name
            # ends): its leading colours are attributes, even a colour that names a fruit, not the head.
            lead = index
            while lead < head_end - 1 and tokens[lead] in COLOURS:
                lead += 1
            name, head, modifiers = None, " ".join(tokens[lead:head_end]), tokens[index:lead]
        if (
            name == "eyeglasses"
            and words[-1] == "glasses"
            and count > 1
            and not {"pair", "pairs"} & set(tokens[start:index])
        ):
            name, head = "glass", "glasses"  # "four glasses for the table": drinking glasses, not spectacles
        # Nouns before the head and an "of" are containers or measures ("a bottle of shampoo"), not
        # attributes; a noun right before the head modifies it ("the striped *wool* scarf").
        nouns = {i for m in mentions for i in range(m.start, m.end)}
        head_start = index + len(modifiers)
        attributes = [
            word
            for position, word in enumerate(modifiers, start=index)
            if word not in VAGUE
            and word not in DETERMINERS
            and (position not in nouns or word in COLOURS or "of" not in tokens[position:head_start])
        ]
        attributes += _tail_attributes(tokens[head_end:end], mentions, head_end)
        return (
            ItemRequest(
                text,
                name,
                head,
                tuple(dict.fromkeys(attributes)),
                count=count,
                description=_describe(tokens[index:end]),
            ),
            (index, head_end),
        )


# Head nouns that name nothing: "the little *thing* I click with" is described, not named.
_VAGUE_HEADS = frozenset({"thing", "things", "stuff", "item", "gadget", "gizmo", "contraption", "doohickey",
                          "thingy", "whatsit", "object", "device"})  # fmt: skip
# After "the one(s)", these start what the pronoun is for: "the one for trimming the roses".
_ONE_PURPOSE = frozenset({"for", "to", "that", "which", "you", "we", "i"})
# "all sorts of X", "lots of X": the quantity noun and its "of" are no part of the item.
_QUANTITY_NOUNS = frozenset(
    {"sorts", "sort", "kinds", "kind", "types", "type", "lots", "lot", "plenty", "bunch"}
)
# A distributive phrase: "a mug *for each* person" wants one per member of the group.
_DISTRIBUTIVE = frozenset({("for", "each"), ("for", "every"), ("for", "everyone"), ("for", "everybody"),
                           ("each", "of"), ("one", "each"), ("per", "person"), ("per", "guest")})  # fmt: skip
# Who a group is: "eight of us", "three visitors", "the six guests".
_GROUP_NOUNS = frozenset(
    {"people", "persons", "guests", "visitors", "kids", "children", "colleagues", "friends", "players",
     "diners", "adults", "students", "participants", "attendees", "workers", "employees", "members", "boys",
     "girls", "men", "women", "passengers", "campers", "volunteers", "customers", "clients", "residents"}
)  # fmt: skip


def group_size(tokens: Sequence[str]) -> int | None:
    """The size of the group an instruction speaks of ("eight of us", "three visitors", "a table for
    eight", "us both"), if any."""
    for index, token in enumerate(tokens):
        if token == "both" and {*tokens[index - 1 : index], *tokens[index + 1 : index + 3]} & _RECIPIENTS:
            return 2  # "find us both our helmets", "both of you"
        number = parse_count(token)
        if number is None or number < 2:
            continue
        after = tokens[index + 1] if index + 1 < len(tokens) else ""
        of_pronoun = after == "of" and index + 2 < len(tokens) and tokens[index + 2] in _RECIPIENTS
        for_number = index > 0 and tokens[index - 1] == "for" and after in _AFTER_FOR_NUMBER
        if after in _GROUP_NOUNS or of_pronoun or for_number:
            return number
    return None


# What may follow "a table for eight" when the number counts people, not hours or pages.
_AFTER_FOR_NUMBER = frozenset({"", ",", "tonight", "today", "tomorrow", "please"})


def is_distributive(tokens: Sequence[str]) -> bool:
    """Whether an item's words ask for one per member of a group ("a chair for each of them")."""
    return not _DISTRIBUTIVE.isdisjoint(pairwise(tokens)) or "apiece" in tokens


def clause_distributes(tokens: Sequence[str]) -> bool:
    """Whether a clause hands its items out one per member of a group: "the kids *each* need
    something to sit on", "*every one of them* will want one", "find us *both* our helmets"."""
    pairs = set(pairwise(tokens))
    each = any(
        token == "each" and (index + 1 == len(tokens) or tokens[index + 1] != "other")
        for index, token in enumerate(tokens)
    )
    return each or ("every", "one") in pairs or "both" in tokens or "apiece" in tokens


# Protective nouns that English also puts after the body part: "protection for the eyes" = "eye protection".
_PROTECTIVE_NOUNS = frozenset({"protection", "protector", "protectors", "guard", "guards", "cover", "covers",
                               "shield", "warmers"})  # fmt: skip
_BODY_PARTS = {
    "eye": "eye", "eyes": "eye", "ear": "ear", "ears": "ear", "hand": "hand", "hands": "hand",
    "foot": "foot", "feet": "foot", "head": "head", "face": "face", "knee": "knee", "knees": "knee",
    "hearing": "hearing", "shin": "shin", "shins": "shin", "elbow": "elbow", "elbows": "elbow",
}  # fmt: skip
_PACKING_VERBS = frozenset({"pack", "packing", "load", "loading"})
_EVERYTHING = frozenset({"everything", "all", "stuff", "things"})
_INTO = frozenset({"into", "in", "inside"})


def _where_request(tokens: list[str], index: int) -> int:
    """Length of a "where did I put" request at ``index`` ("where", an auxiliary, subject words and
    a placing verb), 0 when there is none."""
    if tokens[index] != "where" or index + 2 >= len(tokens) or tokens[index + 1] not in _WHERE_AUXILIARIES:
        return 0
    position = index + 2
    while position < len(tokens) and position - index <= 5 and tokens[position] in _WHERE_SUBJECTS:
        position += 1
    if position > index + 2 and position < len(tokens) and tokens[position] in _WHERE_VERBS:
        return position - index + 1
    return 0


def _without_verb_homonyms(tokens: list[str], mentions: list[Mention]) -> list[Mention]:
    """``mentions`` without one-word names used as verbs: after a subject pronoun ("I *saw* it") or the
    modal "can" before its subject ("*can* you help?")."""
    kept = []
    for mention in mentions:
        if mention.end - mention.start == 1:
            before = tokens[mention.start - 1] if mention.start > 0 else ""
            after = tokens[mention.end] if mention.end < len(tokens) else ""
            if before in _SUBJECT_PRONOUNS:
                continue
            if tokens[mention.start] in _MODAL_NAMES and (after in _MODAL_FOLLOWERS or before in {"", ","}):
                continue
        kept.append(mention)
    return kept


def _lost_after(tokens: list[str], end: int) -> bool:
    """True when the words after a noun phrase say it is lost: "my keys *are missing*", "*have gone*"."""
    position = end
    while position < len(tokens) and tokens[position] in _COPULAS:
        position += 1
    return position > end and position < len(tokens) and tokens[position] in _LOST_STATES


# Verbs whose object is the thing used: "I want to practise the violin" asks for the violin (unlike
# "sharpen my pencil", where what is acted on is not what is needed).
_USE_VERBS = frozenset({"play", "practise", "practice", "ride", "wear", "use"})
_ARRIVAL_STATES = frozenset({"arrived", "came", "delivered", "waiting", "dropped"})
_RECIPIENTS = frozenset({"me", "us", "you", "him", "her", "them"})


def _delivered_after(tokens: list[str], end: int) -> bool:
    """True when the words after a noun phrase say it was delivered to the speaker or the robot's user:
    "a parcel *arrived for me*", "the package *was delivered*" (someone is to collect it)."""
    position = end
    while position < len(tokens) and tokens[position] in _COPULAS | {"finally", "already", "only"}:
        position += 1
    if position >= len(tokens) or tokens[position] not in _ARRIVAL_STATES:
        return False
    following = tokens[position + 1 : position + 3]
    addressed = len(following) == 2 and following[0] == "for" and following[1] in _RECIPIENTS
    return tokens[position] == "delivered" or addressed


def _depleted_before(tokens: list[str], start: int) -> bool:
    """True when a noun phrase is what has run out: "we're out of *milk*", "no more *coffee*"."""
    before = tokens[max(0, start - 3) : start]
    if before[-1:] == ["more"] and before[-2:-1] == ["no"]:
        return True
    return len(before) >= 3 and before[-2:] == ["out", "of"] and before[-3] in _DEPLETED_BEFORE_OUT


def _trails_unknown_noun(words: list[str]) -> bool:
    """True when content words follow the last vocabulary name of a noun phrase: they are its head
    ("hearing protectors" after "orange"), so the name is only a modifier. A participle right after
    the name starts a description instead ("the keys *hanging* by the door")."""
    content = [word for word in words if word.isalpha() and word not in DETERMINERS and word not in VAGUE]
    return bool(content) and not _describes(words, 0)


def _describes(tokens: list[str], index: int) -> bool:
    """True when ``tokens[index]`` is a participle that opens a description of the noun before it:
    an -ing/-ed word followed by a preposition, an article or nothing ("the keys *hanging* by the
    door", "the coat *folded* on the chair"), unlike "hearing" in "hearing protectors"."""
    word = tokens[index] if index < len(tokens) else ""
    if len(word) <= 4 or not word.endswith(("ing", "ed")):
        return False
    following = tokens[index + 1] if index + 1 < len(tokens) else ""
    return following == "" or following in _CUT or following in DETERMINERS


_VERB_CONTEXT = frozenset({"", ",", "to", "i", "we", "you", "they", "please", "let's", "can", "will", "and"})


def _used_as_verb(tokens: list[str], index: int) -> bool:
    """True for a vocabulary word read as a verb ("I need to *ladle* it"), not a thing acted on."""
    return (tokens[index - 1] if index > 0 else "") in _VERB_CONTEXT


def _clauses(instruction: str) -> tuple[list[str], set[int], set[int]]:
    """The instruction's clauses, the indices of those that follow a colon (an elaboration) and the
    indices of those that end with a question mark."""
    parts = _CLAUSE_BREAK.split(instruction)
    clauses: list[str] = []
    elaborations: set[int] = set()
    questions: set[int] = set()
    after_colon = False
    for position, part in enumerate(parts):
        if position % 2:  # the captured break
            after_colon = ":" in part
            if "?" in part and clauses and parts[position - 1].strip():
                questions.add(len(clauses) - 1)
            continue
        if part.strip():
            if after_colon:
                elaborations.add(len(clauses))
            clauses.append(part.strip())
    return clauses, elaborations, questions


def _is_state_request(found: list[tuple[ItemRequest, tuple[int, int]]]) -> bool:
    """True when a clause's only request is a state ("get Maria ready", "get him dressed") or an
    occasion ("pack for the fishing trip"), which a list after a colon spells out."""
    if len(found) != 1:
        return False
    item = found[0][0]
    words = item.text.split()
    occasion = bool(words) and words[0] == "for" and not item.indefinite
    return occasion or (item.indefinite and any(word in _STATES for word in words))


# A preposition that ends a purpose ("something to cook *on*") closes its verb phrase.
_STRANDED = frozenset({"on", "with", "in", "into", "onto", "under", "off", "out", "at", "from"})


def _starts_next_item(tokens: list[str], chunk_start: int) -> bool:
    """True when the chunk at ``chunk_start`` is a listed item: after a comma, "and something", or a
    noun phrase after a purpose that ended with its preposition ("the thing to cook on and *some
    wood*"; not "something to measure the pipe and the wall")."""
    before = tokens[max(0, chunk_start - 2) : chunk_start]
    if "," in before or (chunk_start < len(tokens) and tokens[chunk_start] in INDEFINITE):
        return True
    opens_phrase = chunk_start < len(tokens) and (
        tokens[chunk_start] in _ARTICLES or parse_count(tokens[chunk_start]) is not None
    )
    # "what lifts the van and *the wheel we keep for this*": a noun phrase with its own relative
    # clause is a thing asked for, not more of the purpose.
    relative = opens_phrase and bool(_OWN_RELATIVE & set(tokens[chunk_start + 2 : chunk_start + 4]))
    return (len(before) == 2 and before[0] in _STRANDED and opens_phrase) or relative


_OWN_RELATIVE = frozenset({"that", "which", "we", "i", "you", "they"})


_ARTICLES = frozenset({"a", "an", "the", "some", "any", "my", "his", "her", "their", "our", "your", "its"})
# The pronouns of a question that asks after the thing named before it ("..., where did *it* go?").
_ASKED_AFTER = frozenset({"it", "they", "them"})


# Words that open a relative clause a list of nouns can share ("a jacket and boots *that* keep me dry").
_SHARED_RELATIVES = frozenset({"that", "which"})


def _share_relative_clause(
    listed: list[tuple[ItemRequest, tuple[int, int]]],
) -> list[tuple[ItemRequest, tuple[int, int]]]:
    """The items of one request, the last one's relative clause given to the bare nouns before it.

    "Find me a jacket and boots that will keep me dry": the clause qualifies both nouns, so the
    jacket is described as "jacket that will keep me dry" too. Only bare named nouns (no words of
    their own beyond the head, not indefinite) take it, and only a clause opened by "that" or
    "which" right after the last item's head.
    """
    if len(listed) < 2:
        return listed
    last = listed[-1][0]
    words, head = last.description.split(), last.head.split()
    if last.indefinite or not head or words[: len(head)] != head:
        return listed
    clause = words[len(head) :]
    if not clause or clause[0] not in _SHARED_RELATIVES:
        return listed
    shared = []
    for item, span in listed[:-1]:
        bare = item.name is not None and not item.indefinite and item.description == item.head
        if bare:
            item = replace(item, description=" ".join([*item.head.split(), *clause]))
        shared.append((item, span))
    return [*shared, listed[-1]]


def _apposition(
    tokens: list[str], start: int, end: int, mentions: list[Mention]
) -> tuple[tuple[str, ...], str] | None:
    """``(adjectives, description)`` of a chunk "the [adjectives] one(s) ..." that says more about the
    item before it ("the case, *the hard one I carry to meetings*"), else None."""
    if end - start < 2 or tokens[start] != "the":
        return None
    position = start + 1
    while position < end and tokens[position] not in {"one", "ones"}:
        if _inside(position, mentions) or tokens[position] in DETERMINERS or tokens[position] == "not":
            return None
        position += 1
    if position >= end or position - start > 3:
        return None
    adjectives = tuple(word for word in tokens[start + 1 : position] if word not in VAGUE)
    return adjectives, _describe(tokens[start:end])


def _described_further(item: ItemRequest, adjectives: tuple[str, ...], description: str) -> ItemRequest:
    """``item`` with an apposition's adjectives among its attributes and its words in its description."""
    return replace(
        item,
        attributes=tuple(dict.fromkeys([*item.attributes, *adjectives])),
        description=f"{item.description}, {description}",
        appositive=description,
    )


def _describe(words: list[str]) -> str:
    """An item's words for embedding: commas and leading articles dropped."""
    words = [word for word in words if word != ","]
    while words and words[0] in _ARTICLES:
        words = words[1:]
    return " ".join(words)


def _inside(index: int, mentions: list[Mention]) -> bool:
    return any(m.start <= index < m.end for m in mentions)


def _tail_attributes(tail: list[str], mentions: list[Mention], offset: int) -> list[str]:
    """Attributes given after the noun: "a man in white", "a woman in a green dress"."""
    if not tail or tail[0] not in _TAIL_DESCRIBERS:
        return []
    found: list[str] = []
    for position, word in enumerate(tail[1:], start=1):
        if word in _CUT:
            break
        if word in COLOURS or any(m.start == offset + position for m in mentions):
            found.append(word)
    return found


# "make Rob look presentable": how someone should look asks for clothes, like "get him dressed".
_APPEARANCE = frozenset(
    {
        "presentable",
        "smart",
        "respectable",
        "professional",
        "elegant",
        "sharp",
        "decent",
        "dapper",
        "the part",
    }
)


def _appearance_request(tokens: list[str]) -> list[tuple[ItemRequest, tuple[int, int]]]:
    """An indefinite request for something to wear when a clause says how someone should look
    ("make Rob *look presentable*", "I want to look smart"); empty when it does not."""
    for index, token in enumerate(tokens[:-1]):
        if token not in {"look", "looks", "looking"}:
            continue
        following = tokens[index + 1 : index + 3]
        if following[0] in _APPEARANCE or " ".join(following) in _APPEARANCE:
            text = " ".join(tokens[index : index + 3])
            item = ItemRequest(text, None, "", indefinite=True, wear=True, description=f"clothes to {text}")
            return [(item, (index, index + 1))]
    return []


# Places outside the house that a request may name ("go to the park"); none is an object to find.
PLACES = frozenset(
    {
        "park", "playground", "beach", "shop", "shops", "store", "supermarket", "market", "town", "city",
        "village", "school", "church", "hospital", "station", "train station", "airport", "library",
        "forest", "woods", "lake", "river", "sea", "seaside", "mountains", "hills", "countryside",
        "zoo", "museum", "cinema", "restaurant", "cafe", "pub", "bank", "post office", "pharmacy",
        "campsite", "stadium", "pool", "swimming pool", "office building", "mall", "shopping centre",
    }
)  # fmt: skip

# Conjunctions that open a clause of their own: "something to read *while he waits*".
_SUBORDINATORS = frozenset(
    {"while", "when", "whilst", "until", "till", "because", "since", "before", "after"}
)
_CLAUSE_SUBJECTS = (
    _SUBJECT_PRONOUNS | _SOMEONE | frozenset({"you", "it", "the", "my", "his", "her", "our", "their"})
)


def _subordinate_start(tokens: list[str], start: int, stop: int) -> int:
    """Where a subordinate clause with its own subject ("while he waits", "when the guests arrive")
    begins in ``(start, stop)``, else ``stop``; "while cooking" (no subject) stays in the purpose."""
    for index in range(start + 1, stop - 1):
        if tokens[index] in _SUBORDINATORS and tokens[index + 1] in _CLAUSE_SUBJECTS:
            return index
    return stop


def ruled_out(tokens: Sequence[str], mentions: Sequence[Mention]) -> tuple[str, ...]:
    """The names the words rule out: a noun phrase right after a "not" that opens a phrase ("*not the
    razor*, I have it", "not the chunky mugs"), the object of a negated "need" or "want" ("I *don't
    need* the hammer"), or a list after "no" that ends on "needed" ("*no knives or forks* needed")."""
    names: list[str] = []
    for mention in mentions:
        position = mention.start - 1
        while position >= 0 and tokens[position] in DETERMINERS:
            position -= 1
        # Up to two describing words before the name: "not the *big blue* bag".
        described = position
        while described >= 0 and mention.start - described <= 3 and tokens[described].isalpha():
            if tokens[described] in {"not", "no"}:
                break
            described -= 1
        opener = described if described >= 0 and tokens[described] in {"not", "no"} else position
        if position >= 1 and tokens[position] in _WANT_VERBS and tokens[position - 1] in _NEGATIONS:
            names.append(mention.canonical)  # "I *don't need* the hammer"
            continue
        if opener < 0 or (opener > 0 and tokens[opener - 1] not in _BEFORE_NOT):
            continue  # "I do *not* have a towel" negates a verb, it rules nothing out
        needed = tokens[opener] == "no" and _needed_after(tokens, mention.end, mentions)
        if tokens[opener] == "not" or needed:
            names.append(mention.canonical)
    return tuple(dict.fromkeys(names))


def _needed_after(tokens: Sequence[str], end: int, mentions: Sequence[Mention]) -> bool:
    """True when "needed" (or "necessary", "required") follows ``end``, past the other names of a list."""
    position = end
    while position < len(tokens):
        if tokens[position] in _NEEDED:
            return True
        inside = next((m for m in mentions if m.start == position), None)
        if inside is not None:
            position = inside.end
        elif tokens[position] in {"or", "and", ","} or tokens[position] in DETERMINERS:
            position += 1
        else:
            return False
    return False


_NEEDED = frozenset({"needed", "necessary", "required", "wanted"})
_WANT_VERBS = frozenset({"need", "needs", "want", "wants"})
_NEGATIONS = frozenset({"don't", "doesn't", "not", "won't", "never", "dont"})
# What may come before a "not" that opens a phrase ("..., *not* the mugs", "but not the knife").
_BEFORE_NOT = frozenset({",", "and", "but", "or", "just", "only", "so", ";"})


def _what_question(tokens: list[str]) -> list[tuple[ItemRequest, tuple[int, int]]]:
    """A question "what can I roll it on?", "what's missing on top?" as a request for one object
    ("something I can roll it on"); [] for other questions."""
    if len(tokens) < 3 or tokens[0] not in {"what", "what's"}:
        return []
    if tokens[0] == "what" and tokens[1] not in _QUESTION_AUXILIARIES:
        return []
    subject = tokens[1] if tokens[0] == "what's" else tokens[2]
    if subject in DETERMINERS and subject not in _RECIPIENTS:
        return []  # "what's the weather like?", "what is your name?": a question about a thing
    rest = tokens[1:]
    if tokens[0] == "what's":
        words = ["something", *rest]  # "something missing on top"
    elif rest[1] in _CLAUSE_SUBJECTS:
        words = ["something", rest[1], rest[0], *rest[2:]]  # "something I can roll it on"
    else:
        words = ["something", "that", *rest]  # "something that should go by the bowls"
    item = ItemRequest(
        " ".join(tokens),
        None,
        "",
        indefinite=True,
        single=True,
        purpose=purpose_phrase(rest),
        description=_describe(words),
    )
    return [(item, (0, 1))]


# "What *can* I roll it on?", "what *should* go by the bowls?": the question asks for an object.
_QUESTION_AUXILIARIES = frozenset({"can", "could", "should", "would", "will", "might", "goes", "is", "do"})


def _is_gerund(word: str, mentions: list[Mention], index: int) -> bool:
    """True for an -ing word that names no object: "shifting" in "the pallet needs shifting"."""
    return len(word) > 5 and word.endswith("ing") and word not in INDEFINITE and not _inside(index, mentions)


def _free_relative(tokens: list[str], index: int, stop: int) -> bool:
    """True for "what" opening a clause about one object ("what keeps him by my side", "what I clean
    up after him with"), not about a set ("what I need for the trip", "what we'll want")."""
    return tokens[index] == "what" and not _NEED_WORDS & set(tokens[index + 1 : min(stop, index + 5)])


_NEED_WORDS = frozenset({"need", "needs", "needed", "require", "requires", "want", "wants", "should"})


def _next_indefinite(tokens: list[str], start: int, stop: int) -> int:
    """Where "and something ..." (a separator, then an indefinite word) begins in ``(start, stop)``,
    else ``stop``: the next listed item ends the purpose of the one before."""
    for index in range(start + 1, stop - 1):
        if tokens[index] in _SEPARATORS and tokens[index + 1] in INDEFINITE:
            return index
    return stop


def purpose_phrase(words: list[str]) -> str:
    """The purpose in a clause, from its first "to" / "for": ``"to sew it back on"``, ``"for sunburn"``.

    Returns ``""`` when the words state no purpose.
    """
    words = [word for word in words if word != ","]
    for index, word in enumerate(words[:-1]):
        if word in ("to", "for"):
            return " ".join(words[index:])
    return ""
