"""The embedded reasoner's symbolic knowledge: the object vocabulary, room types and contexts.

``vocabulary.txt`` holds one canonical object name per line with optional ``" | "``-separated
aliases; ``knowledge.yaml`` holds room types and contexts (needs and situations -> objects, see
the file's header). Both are loaded once, checked strictly (every KB object must be a vocabulary
name, every room hint a room type) and then read-only.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import yaml

from executive.reasoners.text import content_stems, key_of, stem, tokenize

_LOG = logging.getLogger(__name__)

DATA_DIR = Path(__file__).resolve().parent
VOCABULARY_PATH = DATA_DIR / "vocabulary.txt"
KNOWLEDGE_PATH = DATA_DIR / "knowledge.yaml"
SITUATIONS_PATH = DATA_DIR / "situations.yaml"

_MAX_NAME_WORDS = 5
# Name words derived from a verb: the object is named for the action (blender, sewing kit).
_DERIVED = ("er", "ers", "ing", "or", "ors")
# Vocabulary sections of instruments whose one-word name is also the verb of their use: "to *drill*
# a hole" (drill), "to *iron* a shirt", "to *rake* the leaves", "to *whisk* the eggs". Elsewhere a
# verb that spells a name mostly means something else ("to *sign* the card", "to *book* a table").
INSTRUMENT_SECTIONS = frozenset(
    {"tools and hardware", "kitchen", "cleaning and laundry", "garden and outdoor"}
)


class KnowledgeError(ValueError):
    """The vocabulary or knowledge file is malformed (the message names the file and the field)."""


@dataclass(frozen=True)
class Mention:
    """A vocabulary name found in a token sequence: tokens ``[start, end)`` name ``canonical``."""

    start: int
    end: int
    canonical: str


@dataclass(frozen=True)
class Vocabulary:
    """Open vocabulary of object names with synonym groups.

    Attributes:
        names: canonical names, in file order.
        aliases: canonical name -> its aliases (without the canonical name itself).
        sections: canonical name -> the ``# --- SECTION`` header it is listed under (``"tools and
            hardware"``), ``""`` before any header: a coarse kind of each object.
    """

    names: tuple[str, ...]
    aliases: dict[str, tuple[str, ...]]
    _exact: dict[tuple[str, ...], str] = field(repr=False)
    _keyed: dict[tuple[str, ...], str] = field(repr=False)
    sections: dict[str, str] = field(default_factory=dict)

    def in_section(self, word: str) -> tuple[str, ...]:
        """Names whose section header has ``word`` as a word (singular or plural: "tools", "tool")."""
        key = key_of([word])
        return tuple(
            name
            for name in self.names
            if any(key_of([part]) == key for part in tokenize(self.sections.get(name, "")))
        )

    @classmethod
    def from_lines(cls, lines: list[str], source: str = "<vocabulary>") -> Vocabulary:
        """Parse ``canonical | alias | ...`` lines (``#`` starts a comment line).

        Raises:
            KnowledgeError: a name appears twice.
        """
        names: list[str] = []
        aliases: dict[str, tuple[str, ...]] = {}
        exact: dict[tuple[str, ...], str] = {}
        keyed: dict[tuple[str, ...], str] = {}
        sections: dict[str, str] = {}
        section = ""
        for number, raw in enumerate(lines, start=1):
            line = raw.strip()
            if line.startswith("# ---"):
                section = " ".join(tokenize(line[5:]))
            if not line or line.startswith("#"):
                continue
            group = [" ".join(tokenize(part)) for part in line.split("|")]
            group = [part for part in group if part]
            canonical = group[0]
            if canonical in aliases:
                raise KnowledgeError(f"{source}:{number}: duplicate canonical name {canonical!r}")
            names.append(canonical)
            sections[canonical] = section
            aliases[canonical] = tuple(group[1:])
            for surface in group:
                tokens = tuple(surface.split())
                if tokens in exact:
                    raise KnowledgeError(f"{source}:{number}: {surface!r} already names {exact[tokens]!r}")
                exact[tokens] = canonical
        _check_compact_duplicates(exact, source)
        # Singularised keys second, so an exact surface form always wins ("glasses" vs "glass").
        for tokens, canonical in exact.items():
            keyed.setdefault(key_of(tokens), canonical)
        return cls(tuple(names), aliases, exact, keyed, sections)

    def __len__(self) -> int:
        return len(self.names)

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and self.lookup(name) is not None

    def lookup(self, name: str) -> str | None:
        """The canonical name for ``name`` (any alias, any case, plural or singular), or None."""
        tokens = tuple(tokenize(name))
        return self._match(tokens)

    def canonical(self, name: str) -> str:
        """The canonical name for ``name`` if it is a vocabulary name, else ``name`` normalised."""
        found = self.lookup(name)
        return found if found is not None else " ".join(tokenize(name))

    def surfaces(self, canonical: str) -> tuple[str, ...]:
        """The canonical name followed by its aliases."""
        return (canonical, *self.aliases.get(canonical, ()))

    def mentions(self, tokens: list[str]) -> list[Mention]:
        """Vocabulary names in ``tokens``, longest match first, left to right, non-overlapping."""
        found: list[Mention] = []
        index = 0
        while index < len(tokens):
            for length in range(min(_MAX_NAME_WORDS, len(tokens) - index), 0, -1):
                canonical = self._match(tuple(tokens[index : index + length]))
                if canonical is not None:
                    found.append(Mention(index, index + length, canonical))
                    index += length
                    break
            else:
                index += 1
        return found

    def _match(self, tokens: tuple[str, ...]) -> str | None:
        if not tokens:
            return None
        exact = self._exact.get(tokens)
        if exact is not None:
            return exact
        # A single singular word must match exactly, or adjectives would turn into garments
        # ("short" -> shorts); plurals and multi-word names match through the singular key.
        key = key_of(tokens)
        return self._keyed.get(key) if key != tokens or len(tokens) > 1 else None


def _check_compact_duplicates(exact: dict[tuple[str, ...], str], source: str) -> None:
    """Reject two canonical names spelled alike up to spaces and hyphens ("stepladder", "step ladder").

    Raises:
        KnowledgeError: naming both surfaces and their canonical names.
    """
    seen: dict[str, tuple[str, str]] = {}
    for tokens, canonical in exact.items():
        compact = "".join(tokens).replace("-", "")
        other = seen.setdefault(compact, (" ".join(tokens), canonical))
        if other[1] != canonical:
            raise KnowledgeError(
                f"{source}: {' '.join(tokens)!r} ({canonical}) and {other[0]!r} ({other[1]}) are one name "
                "spelled two ways; make one an alias of the other"
            )


@dataclass(frozen=True)
class ContextObject:
    """An object a context calls for.

    Attributes:
        name: canonical vocabulary name.
        is_a: generic nouns this object refines (``"shoes"`` for rain boots).
        attributes: properties that tell it from look-alikes.
        avoid: look-alike object names.
        wear: True for clothing, footwear and worn accessories.
        default: False when only reachable by refining a generic request.
    """

    name: str
    is_a: tuple[str, ...] = ()
    attributes: tuple[str, ...] = ()
    avoid: tuple[str, ...] = ()
    wear: bool = False
    default: bool = True


@dataclass(frozen=True)
class Context:
    """A need, situation or activity (``"rain"``, ``"garage tools"``) and the objects it calls for."""

    name: str
    cues: tuple[str, ...]
    phrases: tuple[str, ...]
    objects: tuple[ContextObject, ...]
    room_hint: str | None = None
    categories: tuple[str, ...] = ()

    @property
    def defaults(self) -> tuple[ContextObject, ...]:
        """The objects an instruction that names only the context asks for."""
        return tuple(obj for obj in self.objects if obj.default)


@dataclass(frozen=True)
class RoomType:
    """A room type: its name, aliases and a description embedded for ``label_room``."""

    name: str
    aliases: tuple[str, ...]
    description: str


@dataclass(frozen=True)
class KnowledgeBase:
    """Contexts, room types and the vocabulary they are written in.

    Attributes:
        vocabulary: the object vocabulary.
        contexts: needs and situations -> objects.
        rooms: room types.
        uses: canonical name -> what the object is for (``"hammer"`` -> ``"drive nails ..."``).
        situations: canonical name -> everyday situations that call for it, in the words of the
            person who has the need and without the object's name (``"tweezers"`` -> ``("a
            splinter of wood is stuck in my finger", ...)``); from ``situations.yaml``.
    """

    vocabulary: Vocabulary
    contexts: tuple[Context, ...]
    rooms: tuple[RoomType, ...]
    uses: dict[str, str] = field(default_factory=dict)
    situations: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def description(self, name: str) -> str:
        """``"NAME: USE"`` for a name with a use, else the name: the text embedded for purposes."""
        use = self.uses.get(name)
        return f"{name}: {use}" if use else name

    def generics(self, name: str) -> frozenset[tuple[str, ...]]:
        """Keys (see ``text.key_of``) of the generic nouns ``name`` refines in any context.

        ``"rain boots"`` -> ``{("shoe",), ("boot",), ("footwear",)}``: a rain boot is a kind of shoe.
        """
        return frozenset(
            key_of(tokenize(generic))
            for context in self.contexts
            for obj in context.objects
            if obj.name == name
            for generic in obj.is_a
        )

    def context(self, name: str) -> Context:
        """The context called ``name``.

        Raises:
            KeyError: no such context.
        """
        for context in self.contexts:
            if context.name == name:
                return context
        raise KeyError(name)

    def room_names(self) -> dict[str, str]:
        """Every room surface form (name or alias) -> room type name."""
        table: dict[str, str] = {}
        for room in self.rooms:
            for surface in (room.name, *room.aliases):
                table[" ".join(tokenize(surface))] = room.name
        return table


class LexicalIndex:
    """Word-stem index over every vocabulary name: its surfaces and its use (the sparse half of retrieval).

    MiniLM often misses that a verb names its instrument ("blend" -> blender, "knit" -> knitting
    needles) or that a rare word of the instruction ("corked") is in an object's use ("pull the cork
    out of a wine bottle"). This index scores, per name, the stems the query shares with the
    name's surfaces (full weight) and with its use (``use_weight``), each weighted by its inverse
    document frequency, so a stem that few objects share says more than a common one.

    A purpose *verb* is matched apart: it names an object in full only through a derived word of
    the name ("blend" -> blend*er*, "sew" -> sew*ing* kit, "open" -> bottle open*er*) or through the
    head of an instrument's name when that head alone names it too (``INSTRUMENT_SECTIONS``: "drill"
    -> power drill, "iron" -> iron; not "lock" -> padlock); the same word used as a noun ("stand" in
    "tv stand", "fly" in "fly swatter") counts like a use word.

    Args:
        knowledge: the knowledge base whose vocabulary and uses are indexed.
        use_weight: weight of a stem found only in an object's use, relative to one in its name.
    """

    def __init__(self, knowledge: KnowledgeBase, use_weight: float = 0.6) -> None:
        vocabulary = knowledge.vocabulary
        self.names = vocabulary.names
        self.use_weight = use_weight
        self._name_stems: list[frozenset[str]] = []
        self._use_stems: list[frozenset[str]] = []
        self._derived_stems: list[frozenset[str]] = []
        for name in vocabulary.names:
            words = tokenize(" ".join(vocabulary.surfaces(name)))
            self._name_stems.append(frozenset(content_stems(words)))
            derived = {stem(word) for word in words if word.endswith(_DERIVED)}
            if vocabulary.sections.get(name, "") in INSTRUMENT_SECTIONS:
                # The head of the canonical name, when an alias or the name says it alone ("drill" of
                # power drill); not another alias ("lock" of padlock: the key locks a door).
                head = name.split()[-1]
                if head in vocabulary.surfaces(name) or name == head:
                    derived.add(stem(head))
            self._derived_stems.append(frozenset(derived))
            self._use_stems.append(frozenset(content_stems(tokenize(knowledge.uses.get(name, "")))))
        postings: dict[str, list[int]] = {}
        for index, (named, used) in enumerate(zip(self._name_stems, self._use_stems, strict=True)):
            for word in named | used:
                postings.setdefault(word, []).append(index)
        total = len(vocabulary.names)
        self._postings = {word: np.asarray(rows, dtype=int) for word, rows in postings.items()}
        # Inverse document frequency, scaled to 1.0 for a stem that only one name has.
        self._idf = {
            word: float(np.log((total + 1) / (len(rows) + 0.5)) / np.log((total + 1) / 1.5))
            for word, rows in postings.items()
        }

    def idf(self, word_stem: str) -> float:
        """The stem's weight, 0..1 (1.0: one name has it; 0.0 for an unindexed stem)."""
        return self._idf.get(word_stem, 0.0)

    def scores(
        self,
        query: Sequence[tuple[str, float]],
        verbs: Sequence[tuple[str, float]] = (),
        patients: frozenset[str] = frozenset(),
    ) -> npt.NDArray[np.float64]:
        """Per vocabulary name (in vocabulary order), unitless, >= 0.

        Args:
            query: ``(stem, weight)`` terms; each adds ``weight * idf(stem)`` to the names that have
                the stem in a surface, ``use_weight`` times that to those with it only in their use.
            verbs: ``(stem, weight)`` purpose verbs; full value only for a derived name word.
            patients: stems of the objects acted on ("coffee" in "keeps coffee hot"): a name that
                contains one is named for what it holds or works on, not for the purpose, so the
                stem counts there only ``use_weight`` ("coffee mug" gains no more than from its use).

        Each distinct stem counts once, at its largest weight (a verb term wins over a plain one).
        """
        plain: dict[str, float] = {}
        for word, weight in query:
            plain[word] = max(weight, plain.get(word, 0.0))
        verb_terms: dict[str, float] = {}
        for word, weight in verbs:
            verb_terms[word] = max(weight, verb_terms.get(word, 0.0))
            plain.pop(word, None)
        scores = np.zeros(len(self.names))
        for terms, named in ((plain, self._name_stems), (verb_terms, self._derived_stems)):
            for word, weight in terms.items():
                rows = self._postings.get(word)
                if rows is None:
                    continue
                value = weight * self._idf[word]
                full = word not in patients
                for row in rows:
                    scores[row] += value if full and word in named[row] else value * self.use_weight
        return scores


def _words(raw: Any, where: str) -> tuple[str, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list) or not all(isinstance(item, str) and item.strip() for item in raw):
        raise KnowledgeError(f"{where}: expected a list of non-empty strings, got {raw!r}")
    return tuple(item.strip() for item in raw)


_OBJECT_KEYS = {"name", "is_a", "attributes", "avoid", "wear", "default"}
_CONTEXT_KEYS = {"name", "cues", "phrases", "objects", "room_hint", "categories"}


def _parse_object(raw: Any, where: str, vocabulary: Vocabulary) -> ContextObject:
    if not isinstance(raw, dict) or not isinstance(raw.get("name"), str):
        raise KnowledgeError(f"{where}: expected a mapping with a 'name', got {raw!r}")
    unknown = set(raw) - _OBJECT_KEYS
    if unknown:
        raise KnowledgeError(f"{where}: unknown keys {sorted(unknown)}")
    canonical = vocabulary.lookup(raw["name"])
    if canonical is None:
        raise KnowledgeError(f"{where}.name: {raw['name']!r} is not in the vocabulary")
    for flag in ("wear", "default"):
        if flag in raw and not isinstance(raw[flag], bool):
            raise KnowledgeError(f"{where}.{flag}: expected true/false, got {raw[flag]!r}")
    return ContextObject(
        name=canonical,
        is_a=_words(raw.get("is_a"), f"{where}.is_a"),
        attributes=_words(raw.get("attributes"), f"{where}.attributes"),
        avoid=_words(raw.get("avoid"), f"{where}.avoid"),
        wear=bool(raw.get("wear", False)),
        default=bool(raw.get("default", True)),
    )


def _parse_context(raw: Any, where: str, vocabulary: Vocabulary, rooms: set[str]) -> Context:
    if not isinstance(raw, dict) or not isinstance(raw.get("name"), str):
        raise KnowledgeError(f"{where}: expected a mapping with a 'name', got {raw!r}")
    unknown = set(raw) - _CONTEXT_KEYS
    if unknown:
        raise KnowledgeError(f"{where}: unknown keys {sorted(unknown)}")
    where = f"{where} ({raw['name']})"
    objects_raw = raw.get("objects")
    if not isinstance(objects_raw, list) or not objects_raw:
        raise KnowledgeError(f"{where}.objects: expected a non-empty list")
    objects = tuple(
        _parse_object(item, f"{where}.objects[{index}]", vocabulary) for index, item in enumerate(objects_raw)
    )
    if not any(obj.default for obj in objects):
        raise KnowledgeError(f"{where}.objects: at least one object must be a default")
    phrases = _words(raw.get("phrases"), f"{where}.phrases")
    if not phrases:
        raise KnowledgeError(f"{where}.phrases: at least one phrase is required")
    room_hint = raw.get("room_hint")
    if room_hint is not None and room_hint not in rooms:
        raise KnowledgeError(f"{where}.room_hint: {room_hint!r} is not a room type")
    return Context(
        name=raw["name"],
        cues=tuple(" ".join(tokenize(cue)) for cue in _words(raw.get("cues"), f"{where}.cues")),
        phrases=phrases,
        objects=objects,
        room_hint=room_hint,
        categories=tuple(" ".join(tokenize(c)) for c in _words(raw.get("categories"), f"{where}.categories")),
    )


def _parse_rooms(raw: Any, where: str) -> tuple[RoomType, ...]:
    if not isinstance(raw, dict) or not raw:
        raise KnowledgeError(f"{where}: expected a non-empty mapping of room types")
    rooms = []
    for name, spec in raw.items():
        if not isinstance(spec, dict) or not isinstance(spec.get("description"), str):
            raise KnowledgeError(f"{where}.{name}: expected a mapping with a 'description'")
        rooms.append(
            RoomType(str(name), _words(spec.get("aliases"), f"{where}.{name}.aliases"), spec["description"])
        )
    return tuple(rooms)


def load_knowledge(
    knowledge_path: Path = KNOWLEDGE_PATH,
    vocabulary_path: Path = VOCABULARY_PATH,
    situations_path: Path | None = SITUATIONS_PATH,
) -> KnowledgeBase:
    """Load and check the vocabulary, the knowledge file and (unless ``None``) the situations file.

    Raises:
        KnowledgeError: naming the file, the field path and the problem.
    """
    vocabulary = Vocabulary.from_lines(vocabulary_path.read_text().splitlines(), str(vocabulary_path))
    raw = _read_yaml(knowledge_path)
    source = str(knowledge_path)
    if not isinstance(raw, dict) or not {"rooms", "contexts"} <= set(raw) <= {"rooms", "contexts", "uses"}:
        raise KnowledgeError(f"{source}: expected the top-level keys 'rooms', 'contexts' and optional 'uses'")
    rooms = _parse_rooms(raw["rooms"], f"{source}: rooms")
    room_names = {room.name for room in rooms}
    contexts_raw = raw["contexts"]
    if not isinstance(contexts_raw, list):
        raise KnowledgeError(f"{source}: contexts: expected a list")
    contexts = tuple(
        _parse_context(item, f"{source}: contexts[{index}]", vocabulary, room_names)
        for index, item in enumerate(contexts_raw)
    )
    names = [context.name for context in contexts]
    duplicates = sorted({name for name in names if names.count(name) > 1})
    if duplicates:
        raise KnowledgeError(f"{source}: duplicate context names {duplicates}")
    uses = _parse_uses(raw.get("uses"), f"{source}: uses", vocabulary)
    situations = {} if situations_path is None else load_situations(situations_path, vocabulary)
    _LOG.debug(
        "loaded %d contexts, %d rooms, %d vocabulary names, situations for %d",
        len(contexts),
        len(rooms),
        len(vocabulary),
        len(situations),
    )
    return KnowledgeBase(vocabulary, contexts, rooms, uses, situations)


def _read_yaml(path: Path) -> Any:
    """A YAML file, with the C loader (libyaml) when present: the knowledge file has hundreds of
    contexts and the situations file thousands of sentences (~0.3 s faster each)."""
    return yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def load_situations(path: Path, vocabulary: Vocabulary) -> dict[str, tuple[str, ...]]:
    """The situations file: ``situations:`` mapping canonical names to lists of sentences.

    Raises:
        KnowledgeError: naming the file, the entry and the problem (an unknown or repeated name, an
            empty list, a sentence that is not a non-empty string).
    """
    raw = _read_yaml(path)
    where = f"{path}: situations"
    if not isinstance(raw, dict) or set(raw) != {"situations"} or not isinstance(raw["situations"], dict):
        raise KnowledgeError(f"{path}: expected one top-level key 'situations' holding a mapping")
    situations: dict[str, tuple[str, ...]] = {}
    for name, sentences in raw["situations"].items():
        canonical = vocabulary.lookup(str(name))
        if canonical is None:
            raise KnowledgeError(f"{where}.{name}: {name!r} is not in the vocabulary")
        if canonical in situations:
            raise KnowledgeError(f"{where}.{name}: a second entry for {canonical!r}")
        if (
            not isinstance(sentences, list)
            or not sentences
            or not all(isinstance(text, str) and text.strip() for text in sentences)
        ):
            raise KnowledgeError(f"{where}.{name}: expected a non-empty list of sentences, got {sentences!r}")
        situations[canonical] = tuple(text.strip() for text in sentences)
    return situations


def _parse_uses(raw: Any, where: str, vocabulary: Vocabulary) -> dict[str, str]:
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise KnowledgeError(f"{where}: expected a mapping of object name -> use")
    uses: dict[str, str] = {}
    for name, use in raw.items():
        canonical = vocabulary.lookup(str(name))
        if canonical is None:
            raise KnowledgeError(f"{where}.{name}: {name!r} is not in the vocabulary")
        if not isinstance(use, str) or not use.strip():
            raise KnowledgeError(f"{where}.{name}: expected a non-empty string, got {use!r}")
        if canonical in uses:
            raise KnowledgeError(f"{where}.{name}: a second use for {canonical!r}")
        uses[canonical] = use.strip()
    return uses


@lru_cache(maxsize=1)
def default_knowledge() -> KnowledgeBase:
    """The packaged knowledge base, loaded once per process."""
    return load_knowledge()
