"""The embedded, offline, neuro-symbolic reasoner: the default backend and every backend's fallback.

Decomposition = symbolic parse (``instruction.py``) + neural grounding with MiniLM:

1. Contexts. Each KB context scores the best cosine similarity between any instruction clause
   and its paraphrases; a cue word outside object names activates it outright. This carries
   unseen phrasings ("the forecast calls for showers") onto known contexts ("rain").
2. Items. A requested item that names a context category ("tools") expands to the context's
   objects; a generic item that an active context refines ("jacket" + rain) becomes the
   refined object ("rain jacket", with its attributes and look-alikes to avoid); any other
   item is kept as asked, attributes included ("tall white trash bin"), its head mapped onto
   the vocabulary (lexically, else by embedding when it is a near-synonym).
3. Indefinite requests ("something to ...", "get me ready", or no item at all) take the best
   context's default objects (only the wearable ones for "something to wear"); with no context
   above threshold, the instruction is matched against the whole vocabulary (>= 1000 names), so
   concepts the KB has never heard of still yield targets; objects the instruction merely
   mentions ("the pipe" in "measure the perimeter of a pipe") are excluded.
4. Readings of abstract requests (all knowledge-driven, none tied to an instruction): a collective
   request with two goals takes one object per goal ("what we need to row it and to stay afloat");
   "the tool we use to X" is chosen by its own clause, outside the tool sections when that fits
   clearly better; a pronoun after a situation cue ("set alight ... put it out") means that
   situation; a context evoked only inside another item ("the novel he was reading") does not
   choose for the other requests; a generic noun that one KB object alone refines ("medical
   supplies", "hot drink") names it; a stated difficulty ("can't make out the small print") keeps
   only the context's objects that overcome it; idioms are spelled out before embedding
   (``text.plain_words``); what a request acts on ("keeps coffee hot") earns no name-word bonus.

Replanning is symbolic (``symbolic.py``); ``verify`` scores best-view captions against the
target description with attribute and look-alike terms; ``label_room`` compares the room's
objects with room-type descriptions.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from executive.plan import GoToTask, MemorySummary, Plan, SubtaskEvent, Target, normalise_name
from executive.reasoners.instruction import (
    DETERMINERS,
    HUES,
    InstructionParser,
    ItemRequest,
    ParsedInstruction,
    colours_agree,
)
from executive.reasoners.knowledge import (
    Context,
    ContextObject,
    KnowledgeBase,
    LexicalIndex,
    Mention,
    default_knowledge,
)
from executive.reasoners.protocol import Candidate, ReasonerError, Verification
from executive.reasoners.symbolic import advance, next_subtasks
from executive.reasoners.text import STOP_WORDS, content_stems, key_of, plain_words, singular, stem, tokenize
from skills.embeddings import Embedder, Vectors, cosine, shared_embedder

_LOG = logging.getLogger(__name__)


@dataclass(frozen=True)
class EmbeddedReasonerParams:
    """Thresholds of the embedded reasoner (all similarities are MiniLM cosines, unitless, -1..1).

    Attributes:
        context_threshold: a context is active when a clause is at least this similar to one of
            its phrases (and its objects agree, see ``agreement_margin``).
        weak_context_threshold: the most similar context is also active from this similarity on
            when it leads the runner-up by ``context_margin``.
        context_margin: lead over the runner-up context needed below ``context_threshold``.
        agreement_margin: a context found by similarity is dropped when some vocabulary name is
            more similar to the instruction than all the context's objects by more than this.
        sure_context_threshold: from this similarity on a context is kept without that check
            (the instruction all but quotes one of its phrases).
        synonym_threshold: an unknown noun is replaced by the nearest vocabulary name at or above this.
        retrieval_threshold: minimum similarity of a vocabulary name retrieved for an unknown concept.
        retrieval_margin: further names are retrieved when within this similarity of the best one.
        retrieval_max: at most this many names are retrieved for one unknown concept (count).
        verify_threshold: ``verify`` accepts its best candidate only at or above this score (0..1).
        wrong_colour_score: a candidate whose caption names the target in a colour that contradicts
            the target's colour attribute scores at most this (0..1, below ``verify_threshold``).
        foreign_name_threshold: for a target outside the vocabulary, a caption naming a vocabulary
            object less similar than this to the target's name is a different object (cosine).
        max_prompts: detector prompts per target (count).
        description_threshold: an unknown noun with a description ("the aid he walks with") is
            replaced by the vocabulary object whose name or use is at least this similar to it.
        outside_context_margin: a "something ..." request takes an object outside the active
            context when that object fits the request better by more than this, and at least
            ``outside_context_threshold``.
        outside_context_threshold: see ``outside_context_margin``.
        difficulty_margin: when the instruction states a difficulty ("can't make out the small
            print"), a context expands only to the objects whose use fits overcoming it within this
            of the best one.
        poor_fit_threshold: below this fit, the active context's best object does not serve a
            "something ..." request at all, and an outside object that fits better by
            ``outside_context_margin`` wins even under ``outside_context_threshold``.
        name_discount: for an object with a known use, a purpose query's similarity to its name
            counts this much less than the similarity to its use ("NAME: USE").
        lexical_weight: cosine units added per unit of ``LexicalIndex`` score (shared word stems
            weighted by rarity) when objects are retrieved by name or use.
        lexical_cap: the largest lexical score counted (one rare shared stem scores about 1.0).
        verb_weight: query weight of a purpose's verb ("to *blend* fruit"), against 1.0 for the
            request's own words and ``context_word_weight`` for the rest of the instruction.
        context_word_weight: see ``verb_weight``.
        quoted_context_threshold: a context found by similarity at least this high, and
            ``quoted_context_margin`` above every cue-evoked context's own similarity, comes first
            among the active contexts (the instruction all but quotes one of its phrases).
        quoted_context_margin: see ``quoted_context_threshold``.
        cue_sense_floor: a cue-evoked context whose phrases are all less similar than this to the
            instruction, while another context reaches ``cue_sense_rival``, is the cue word in another
            sense ("the toddler's nose keeps *running*" is no run) and stays inactive.
        cue_sense_rival: see ``cue_sense_floor``.
        stranded_preposition_bonus: cosine units added, for a request that ends on its verb's
            preposition ("something to write *with*", "somewhere to sit *on*"), to the objects
            whose use says that verb with that preposition ("pen: write with ink"); MiniLM hears
            "write with" and "write in" (a notebook) alike.
        situation_discount: a query's similarity to one of an object's situations (the knowledge
            base's ``situations``: "a splinter of wood is stuck in my finger" for tweezers) counts
            this much less than its similarity to the object's use; a whole sentence about a
            problem resembles an instruction more than a use does, whatever the object.
    """

    context_threshold: float = 0.55
    weak_context_threshold: float = 0.45
    context_margin: float = 0.08
    agreement_margin: float = 0.10
    sure_context_threshold: float = 0.62
    synonym_threshold: float = 0.82
    retrieval_threshold: float = 0.30
    retrieval_margin: float = 0.20
    retrieval_max: int = 2
    verify_threshold: float = 0.45
    wrong_colour_score: float = 0.2
    foreign_name_threshold: float = 0.40
    max_prompts: int = 3
    description_threshold: float = 0.45
    outside_context_margin: float = 0.10
    outside_context_threshold: float = 0.50
    poor_fit_threshold: float = 0.25
    difficulty_margin: float = 0.10
    name_discount: float = 0.10
    lexical_weight: float = 0.08
    lexical_cap: float = 2.0
    verb_weight: float = 1.5
    context_word_weight: float = 0.5
    quoted_context_threshold: float = 0.65
    quoted_context_margin: float = 0.20
    cue_sense_floor: float = 0.25
    cue_sense_rival: float = 0.45
    stranded_preposition_bonus: float = 0.05
    situation_discount: float = 0.15


_BODY_PARTS = frozenset(
    {"neck", "hand", "foot", "ear", "eye", "face", "nose", "lip", "knee", "shoulder", "skin", "hair", "tooth",
     "finger", "toe", "leg", "arm", "wrist", "ankle", "throat", "chest"}
)  # fmt: skip
"""Body parts (singular) an instruction's complaint and an object's use can both name; not "head"
or "back", which are as often a verb or an adverb ("we head out", "bring it back")."""

_STRANDED_PREPOSITIONS = frozenset({"with", "on", "in", "into", "onto", "under", "from"})
"""Prepositions a "something to VERB ..." request can end on, naming how the object serves."""


@dataclass(frozen=True)
class ContextMatch:
    """A context's activation for one instruction: cosine ``score`` and whether a cue word fired."""

    context: Context
    score: float
    cue: str | None

    @property
    def strength(self) -> float:
        """Cue hits count as a perfect match."""
        return 1.0 if self.cue else self.score


@dataclass(frozen=True)
class CaptionReading:
    """What a candidate's best-view caption says about it, against one target.

    Attributes:
        subject: the canonical vocabulary object the caption is about, None when it names none.
        rejection: why the caption rules the candidate out (it names another object, or a
            look-alike of ``target.avoid``), None when it does not.
        wrong_colours: the caption's colours when they contradict every colour the target asks for.
    """

    subject: str | None
    rejection: str | None = None
    wrong_colours: tuple[str, ...] = ()


@dataclass
class Grounding:
    """What decomposition found: targets, per-target room hints and a human-readable trace."""

    targets: list[Target] = field(default_factory=list)
    room_hints: dict[str, str | None] = field(default_factory=dict)
    contexts: list[ContextMatch] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def keep(self, targets: list[Target], note: str) -> None:
        """Keep only ``targets`` (a subset of :attr:`targets`), noting why."""
        self.targets = list(targets)
        kept = {normalise_name(target.name) for target in targets}
        self.room_hints = {key: hint for key, hint in self.room_hints.items() if key in kept}
        self.notes.append(note)

    def add(self, target: Target, room_hint: str | None, note: str) -> None:
        """Add ``target`` unless a target of that name exists (then keep the larger count)."""
        key = normalise_name(target.name)
        for index, existing in enumerate(self.targets):
            if normalise_name(existing.name) == key:
                if target.count > existing.count:
                    self.targets[index] = existing.model_copy(update={"count": target.count})
                return
        self.targets.append(target)
        self.room_hints[key] = room_hint
        self.notes.append(note)


class EmbeddedReasoner:
    """Offline NeSy reasoner over the packaged knowledge base and MiniLM embeddings.

    Args:
        embedder: the sentence embedder (default: ``skills.embeddings.shared_embedder()``, the
            process-wide MiniLM that the simulated detector shares).
        knowledge: the knowledge base (default: the packaged one).
        params: thresholds.

    Raises:
        EmbeddingUnavailable: when no embedder is given and MiniLM cannot be loaded.
    """

    def __init__(
        self,
        embedder: Embedder | None = None,
        knowledge: KnowledgeBase | None = None,
        params: EmbeddedReasonerParams | None = None,
    ) -> None:
        self.embedder = embedder if embedder is not None else shared_embedder()
        self.knowledge = knowledge or default_knowledge()
        self.params = params or EmbeddedReasonerParams()
        self.parser = InstructionParser(self.knowledge.vocabulary, self.knowledge.room_names())
        vocabulary = self.knowledge.vocabulary
        self._context_rows: list[int] = []
        phrases: list[str] = []
        for index, context in enumerate(self.knowledge.contexts):
            phrases.extend(context.phrases)
            self._context_rows.extend([index] * len(context.phrases))
        self._phrase_bank = self.embedder.embed_bank(phrases)
        surfaces: list[str] = []
        self._surface_rows: list[int] = []
        for index, name in enumerate(vocabulary.names):
            for surface in vocabulary.surfaces(name):
                surfaces.append(surface)
                self._surface_rows.append(index)
        self._surface_bank = self.embedder.embed_bank(surfaces)
        self._room_bank = self.embedder.embed_bank([room.description for room in self.knowledge.rooms])
        used = [name for name in vocabulary.names if name in self.knowledge.uses]
        self._use_bank = self.embedder.embed_bank([self.knowledge.description(name) for name in used])
        self._use_index = np.asarray([vocabulary.names.index(name) for name in used], dtype=int)
        # Every situation sentence, and the vocabulary row of the object it calls for.
        situations = self.knowledge.situations
        situated = [(name, text) for name in vocabulary.names for text in situations.get(name, ())]
        self._situation_bank = self.embedder.embed_bank([text for _, text in situated])
        row_of = {name: row for row, name in enumerate(vocabulary.names)}
        self._situation_index = np.asarray([row_of[name] for name, _ in situated], dtype=int)
        self._context_index = np.asarray(self._context_rows)
        self._surface_index = np.asarray(self._surface_rows)
        self._name_index = {name: index for index, name in enumerate(vocabulary.names)}
        self._by_last_word: dict[str, list[int]] = {}
        for index, name in enumerate(vocabulary.names):
            self._by_last_word.setdefault(name.split()[-1], []).append(index)
        # Each use's words and their stems (``_stranded_preposition_bonus``).
        self._use_words = {
            self._name_index[name]: (words, [stem(word) for word in words])
            for name in used
            for words in [tokenize(self.knowledge.uses[name])]
        }
        # The body parts each object's use names ("scarf: keeps the neck warm" -> neck).
        self._use_body_parts = {
            name: frozenset(singular(word) for word in tokenize(use) if singular(word) in _BODY_PARTS)
            for name, use in self.knowledge.uses.items()
        }
        self._lexical = LexicalIndex(self.knowledge)
        self._cues = CueIndex(self.knowledge.contexts)
        # What the knowledge base says each object is (any context): implied by naming it.
        inherent: dict[str, set[str]] = {}
        for context in self.knowledge.contexts:
            for obj in context.objects:
                inherent.setdefault(obj.name, set()).update(obj.attributes)
        self._inherent_attributes = {name: frozenset(attrs) for name, attrs in inherent.items()}
        # People are found when named ("the man in white"), never chosen to serve a purpose.
        self._people = np.asarray(
            [vocabulary.sections.get(name) == "people" for name in vocabulary.names], dtype=bool
        )

    # --- Reasoner protocol ---------------------------------------------------------------------

    def decompose(self, instruction: str, memory: MemorySummary, *, feedback: str | None = None) -> Plan:
        """Targets and first subtasks for ``instruction`` (``feedback`` is ignored: answers are valid).

        Raises:
            ReasonerError: the instruction is empty or no target could be derived from it.
        """
        try:
            grounding = self.ground(instruction)
        except ValueError as error:  # an empty instruction
            raise ReasonerError(str(error)) from error
        if not grounding.targets:
            raise ReasonerError(f"no target found in instruction {instruction!r}")
        subtasks = next_subtasks(grounding.targets, memory, grounding.room_hints)
        return Plan(
            targets=grounding.targets,
            subtasks=subtasks,
            done=not subtasks,
            reasoning="; ".join(grounding.notes),
        )

    def replan(
        self,
        instruction: str,
        plan: Plan,
        memory: MemorySummary,
        event: SubtaskEvent,
        *,
        feedback: str | None = None,
    ) -> Plan:
        """Apply the symbolic replanning rules; a node whose ``go_to`` just failed is skipped once."""
        excluded: set[str] = set()
        subtask = event.subtask
        if isinstance(subtask, GoToTask) and event.outcome == "failed":
            excluded.add(subtask.node_id)
        return advance(plan, memory, excluded_nodes=excluded)

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """Score each candidate's best-view caption against the target; pick the best if good enough.

        First the symbolic check (``read_caption``): a caption that names another vocabulary
        object than the target (not one of its prompts, a kind of it or its generic noun), or a
        look-alike of ``target.avoid``, scores 0 whatever the detector label says; one that names
        the target in a contradicting colour scores at most ``wrong_colour_score``. Then the
        neural score (0..1) mixes caption-vs-description similarity (0.75), the share of the
        target's attributes the caption states (0.25), and a penalty when the caption is closer to
        a look-alike than to the target; the detector label does not count when there is a
        caption (it is the detector's best prompt, so it always matches). A candidate without a
        caption scores its label: 0.5 label-as-caption, 0.25 label-vs-prompt, 0.25 attributes.
        """
        if not candidates:
            return Verification(node_id=None, scores={}, reason="no candidates")
        scores: dict[str, float] = {}
        rejections: list[str] = []
        for candidate in candidates:
            reading = self.read_caption(target, candidate)
            if reading.rejection is not None:
                scores[candidate.node_id] = 0.0
                rejections.append(f"{candidate.node_id} rejected: {reading.rejection}")
                continue
            score = self._match_score(target, candidate, reading.subject)
            if reading.wrong_colours:
                score = min(score, self.params.wrong_colour_score)
                rejections.append(
                    f"{candidate.node_id} is {'/'.join(reading.wrong_colours)}, "
                    f"not {'/'.join(_colours(target))}"
                )
            scores[candidate.node_id] = score
        best = max(scores, key=lambda node: scores[node])
        threshold = self.params.verify_threshold
        notes = "".join(f"; {note}" for note in rejections)
        if scores[best] < threshold:
            reason = f"best candidate {best} scores {scores[best]:.2f} < {threshold:.2f}{notes}"
            return Verification(node_id=None, scores=scores, reason=reason)
        return Verification(
            node_id=best, scores=scores, reason=f"{best} matches {target.description!r} best{notes}"
        )

    def read_caption(self, target: Target, candidate: Candidate) -> CaptionReading:
        """The symbolic half of ``verify``: what object ``candidate.caption`` names, and whether that
        rules the candidate out for ``target`` (see ``CaptionReading``).

        Object names are found with the vocabulary (``InstructionParser.caption_subject``), so the
        simulator's ``"<colour> <label> (...)"`` and a free VLM caption read alike; the detector
        label is not evidence here. A caption that names no vocabulary object rules nothing out.
        """
        subject = self.parser.caption_subject(candidate.caption) if candidate.caption else None
        if subject is None or subject.name is None:
            return CaptionReading(subject=None)
        name = subject.name
        wanted = self._target_names(target)
        avoided = {found for term in target.avoid if (found := self.parser.object_named(term))}
        if name not in wanted and name in avoided:
            return CaptionReading(name, rejection=f"the caption names {name}, a look-alike of {target.name}")
        if not wanted:
            # The target is outside the vocabulary: only a clearly unrelated name rules it out.
            vectors = self.embedder.embed([name, target.name])
            similarity = float(vectors[0] @ vectors[1])
            if similarity < self.params.foreign_name_threshold:
                return CaptionReading(
                    name, rejection=f"the caption names {name}, not {target.name} ({similarity:.2f})"
                )
        elif not any(self._related(name, other) for other in wanted):
            return CaptionReading(name, rejection=f"the caption names {name}, not {target.name}")
        colours = _colours(target)
        seen = subject.colours
        if colours and seen and not any(colours_agree(want, hue) for want in colours for hue in seen):
            return CaptionReading(name, wrong_colours=seen)
        return CaptionReading(name)

    def _target_names(self, target: Target) -> set[str]:
        """The vocabulary objects the target's name and prompts are about ("medical kit" -> first aid kit)."""
        return {found for text in (target.name, *target.prompts) if (found := self.parser.object_named(text))}

    def _related(self, named: str, wanted: str) -> bool:
        """True when a caption naming ``named`` may show ``wanted``: the same object, a kind of it
        ("wall clock" for "clock"; "rain boots" for "shoes", by the KB's ``is_a``) or the head noun
        of its name ("jacket" for "rain jacket"), or the head noun of one of its vocabulary aliases
        ("teddy bear | plush toy" for "toy"). Siblings ("snow boots" for "rain boots") and objects the
        KB merely lets stand in ("ruler" for "measuring tape") are different objects."""
        if named == wanted or key_of(wanted.split()) in self.knowledge.generics(named):
            return True
        named_words, wanted_words = named.split(), wanted.split()
        if _ends_with(wanted_words, named_words):
            return True
        surfaces = self.knowledge.vocabulary.surfaces(named)  # the name itself, then its aliases
        return any(_ends_with(surface.split(), wanted_words) for surface in surfaces)

    def label_room(self, object_labels: list[str]) -> str:
        """The room type whose description is most similar to the room's objects (``"unknown"`` if none)."""
        labels = [label for label in object_labels if label.strip()]
        if not labels:
            return "unknown"
        vectors = self.embedder.embed([f"a room with {', '.join(labels)}", *labels])
        similarity = cosine(vectors, self._room_bank)
        # The whole-room sentence and the per-object average vote equally.
        score = 0.5 * similarity[0] + 0.5 * similarity[1:].mean(axis=0)
        return self.knowledge.rooms[int(np.argmax(score))].name

    # --- grounding -----------------------------------------------------------------------------

    def ground(self, instruction: str) -> Grounding:
        """Targets, room hints and the trace for ``instruction`` (the decomposition without memory)."""
        parsed = self.parser.parse(instruction)
        # Idioms are spelled out for the embedding only ("under the weather" -> "feeling ill").
        clauses = [plain_words(clause) for clause in parsed.clauses]
        unknown = [item.head for item in parsed.items if not item.indefinite and item.name is None]
        purpose = next((item.purpose for item in parsed.items if item.indefinite and item.purpose), "")
        purpose = purpose or (parsed.purposes[0] if parsed.purposes else "")
        # A template turns the purpose into an object description MiniLM can compare with names.
        purpose_texts = [f"an object used {purpose}"] if purpose else []
        # Each described item ("something cosy for his feet", "the aid he walks with") and each
        # stated goal ("to tighten a bolt") is embedded on its own, to choose objects by use.
        described = [item for item in parsed.items if _has_description(item)]
        goals = _goals(parsed)
        # What an indefinite request is, not where it is: "anything better *in the car*".
        extra = [
            _without_bare_place(plain_words(item.description))
            if item.indefinite
            else plain_words(item.description)
            for item in described
        ]
        extra += [f"an object used {plain_words(goal)}" for goal in goals]
        vectors = self.embedder.embed(clauses + unknown + purpose_texts + extra)
        clause_vectors = vectors[: len(clauses)]
        head_vectors = vectors[len(clauses) : len(clauses) + len(unknown)]
        purpose_vectors = vectors[
            len(clauses) + len(unknown) : len(clauses) + len(unknown) + len(purpose_texts)
        ]
        extra_vectors = vectors[len(vectors) - len(extra) :] if extra else vectors[:0]
        item_vectors = {id(item): extra_vectors[index] for index, item in enumerate(described)}
        goal_vectors = extra_vectors[len(described) :]
        name_scores = self._name_scores(
            np.vstack([clause_vectors, _mean_row(clause_vectors), purpose_vectors])
        )
        grounding = Grounding(contexts=self._match_contexts(parsed, clause_vectors))
        active = self._active_contexts(grounding.contexts, name_scores, parsed)
        heads = dict(zip(unknown, head_vectors, strict=True))
        singles = [item for item in parsed.items if item.indefinite and item.single and not item.wear]
        consumed: set[int] = set()
        evoked: list[ContextMatch] = []
        grounded_as: dict[int, str] = {}  # id(item) -> the name of the target it became
        for item in parsed.items:
            if item.indefinite or self._is_event(item):
                continue
            before = len(grounding.targets)
            category = self._category_context(item.head)
            if category is not None and id(item) in item_vectors and _has_relative_clause(item):
                # "the tool we use to move the pallets": the item says itself what it is for.
                self._choose_in_category(
                    item,
                    category,
                    [(item_vectors[id(item)], item.description)],
                    parsed,
                    grounding,
                    widen=True,
                )
                continue
            if category is not None:
                # "check the garage for tools: something to knock a nail in": the purposes choose.
                queries = [
                    (item_vectors[id(request)], request.description)
                    for request in singles
                    if id(request) in item_vectors
                ]
                queries = queries or list(zip(goal_vectors, goals, strict=True))
                if queries:
                    self._choose_in_category(item, category, queries, parsed, grounding)
                    consumed |= {id(request) for request in singles}
                    continue
            self._ground_item(
                item, heads.get(item.head), item_vectors.get(id(item)), active, evoked, parsed, grounding
            )
            if len(grounding.targets) > before:
                grounded_as[id(item)] = grounding.targets[-1].name
        gist = _mean_row(clause_vectors)[0]
        for request in singles:
            if id(request) not in consumed and id(request) in item_vectors:
                governing = self._governing_contexts(active, request, parsed)
                governing += [match for match in evoked if match not in governing]
                # "find the bubbly and something to pour it into": "it" is the item asked for before.
                situation = _object_referent(request, parsed, grounded_as)
                situation = situation or self._situation_referent(request, governing, parsed)
                own = item_vectors[id(request)]
                if situation is not None:
                    # "... set some cardboard alight. Find something to put it out": "it" is the fire.
                    own = self.embedder.embed([_replace_pronouns(request.description, situation)])[0]
                # The whole instruction says what "it" is ("the wine bottle ... something to open it").
                query = _mean_row(np.vstack([own, gist]))[0]
                self._ground_single(request, query, governing, parsed, grounding)
                consumed.add(id(request))
        goal_queries = dict(zip(goals, goal_vectors, strict=True))
        for request in parsed.items:
            collective = request.indefinite and not request.single and not request.wear
            if (
                collective
                and id(request) not in consumed
                and self._ground_per_goal(request, goal_queries, active, parsed, grounding)
            ):
                consumed.add(id(request))
                if not request.purpose:
                    goal_queries = {}  # the instruction's goals are served once
        indefinite = [item for item in parsed.items if item.indefinite and id(item) not in consumed]
        if indefinite or not grounding.targets:
            single = bool(indefinite) and all(item.single and not item.wear for item in indefinite)
            wear = any(item.wear for item in indefinite)
            purpose_scores = self._name_scores(purpose_vectors) if len(purpose_vectors) else name_scores
            if active and not parsed.items and purpose and not any(match.cue for match in active):
                # "I need to drill a hole for a shelf": a bare purpose and a context that is only
                # similar (repairs) is one "something to X" request; the context's object wins unless
                # an outside one fits the purpose clearly better (a power drill drills holes).
                request = ItemRequest(
                    purpose, None, "", indefinite=True, single=True, purpose=purpose, description=purpose
                )
                self._ground_single(request, _mean_row(np.vstack([gist, purpose_vectors[0]]))[0], active,
                                    parsed, grounding)  # fmt: skip
            elif active:
                self._ground_context(active, wear, single, purpose_scores, parsed, grounding)
            else:
                # What the objects are for decides: a stated purpose ("I'd like to blend some fruit")
                # with the gist, else the gist alone ("my shirt is badly wrinkled" -> press wrinkles).
                query = _mean_row(np.vstack([gist, purpose_vectors[0]]))[0] if len(purpose_vectors) else gist
                uses = self._use_scores(query)
                if len(purpose_vectors):
                    # A purpose may only be a deadline ("I have to leave in ten minutes"): the gist
                    # alone ("my shirt is all creased" -> press wrinkles) counts as well.
                    uses = np.maximum(uses, self._use_scores(gist))
                name_scores = np.maximum(name_scores - self.params.name_discount, uses)
                self._ground_unknown_concept(parsed, name_scores, single, grounding)
        wanted = [target for target in grounding.targets if target.name not in parsed.ruled_out]
        if wanted and len(wanted) < len(grounding.targets):
            # "the stuff I lather on my chin. Not the razor, I've got that."
            grounding.keep(wanted, f"ruled out by the speaker: {', '.join(parsed.ruled_out)}")
        if not grounding.targets:
            # Nothing asked for and nothing retrieved ("the wifi router needs a reboot"): the object
            # the instruction is about is where the robot should go, better than no plan at all.
            about = next((name for name in parsed.incidental if not self._is_person(name)), None)
            if about is not None:
                grounding.add(
                    self._plain_target(about, (), 1, need="inferred"),
                    parsed.room_hint,
                    f"nothing requested or retrieved; the object mentioned: {about}",
                )
        return grounding

    def _is_person(self, name: str) -> bool:
        index = self._name_index.get(name)
        return index is not None and bool(self._people[index])

    def _use_scores(
        self, query: Vectors, bonus: npt.NDArray[np.float64] | None = None
    ) -> npt.NDArray[np.float64]:
        """Per vocabulary name: the best cosine of ``query`` (a unit vector) to its surfaces, its use or
        (less ``situation_discount``) its situations, plus the lexical ``bonus`` (see
        ``_lexical_bonus``) when given."""
        scores = self._name_scores(query[None, :])
        if len(self._use_index):
            # What an object is FOR decides a purpose: its "NAME: USE" text counts in full, its
            # name alone (a word of it may echo the purpose: "stand" in "tv stand") at a discount.
            uses = cosine(query[None, :], self._use_bank)[0].astype(np.float64)
            named = scores[self._use_index] - self.params.name_discount
            scores[self._use_index] = np.maximum(uses, named)
        if len(self._situation_index):
            # The situation that calls for the object, best of its sentences.
            situations = cosine(query[None, :], self._situation_bank)[0].astype(np.float64)
            np.maximum.at(scores, self._situation_index, situations - self.params.situation_discount)
        return scores if bonus is None else scores + bonus

    def _lexical_bonus(self, parsed: ParsedInstruction, own: str = "") -> npt.NDArray[np.float64]:
        """Per vocabulary name: cosine units earned by word stems shared with the request.

        ``own`` (the request's own words, e.g. ``"something to open it"``) weighs 1.0, the rest of
        the instruction ``context_word_weight``, and each purpose verb ("to *ladle* it") ``verb_weight``.
        With ``own`` empty the whole instruction is the request.
        """
        params = self.params
        own_words = tokenize(own) if own else list(parsed.tokens)
        # A word right after its subject is a verb ("the pointy thing I *thread*"), no object's name.
        said = relative_verbs(own_words) if own else []
        terms = [(word, params.context_word_weight) for word in content_stems(parsed.tokens)]
        terms += [(word, 1.0) for word in content_stems([w for w in own_words if w not in said])]
        verbs = purpose_verbs(own_words) or (purpose_verbs(list(parsed.tokens)) if not own else [])
        verb_terms = [(stem(verb), params.verb_weight) for verb in verbs]
        # What the request acts on ("keeps *coffee* hot") names no instrument: only uses count it.
        patients = frozenset(content_stems([word for name in parsed.incidental for word in name.split()]))
        lexical = np.minimum(self._lexical.scores(terms, verb_terms, patients), params.lexical_cap)
        return params.lexical_weight * lexical

    def _stranded_preposition_bonus(self, request: str) -> npt.NDArray[np.float64]:
        """Per vocabulary name: ``stranded_preposition_bonus`` where the object's use has the verb
        and preposition a request ends on ("something to write with" -> "pen: write with ink"),
        the preposition right after the verb or ending the use ("notebook: write notes in")."""
        bonus = np.zeros(len(self.knowledge.vocabulary.names), dtype=np.float64)
        words = tokenize(request)
        if len(words) < 3 or words[-1] not in _STRANDED_PREPOSITIONS or words[-3] != "to":
            return bonus
        verb, preposition = stem(words[-2]), words[-1]
        for index, (use_words, stems) in self._use_words.items():
            if verb not in stems:
                continue
            after = stems.index(verb) + 1
            if (after < len(use_words) and use_words[after] == preposition) or use_words[-1] == preposition:
                bonus[index] = self.params.stranded_preposition_bonus
        return bonus

    def _choose_in_category(
        self,
        item: ItemRequest,
        category: Context,
        queries: list[tuple[Vectors, str]],
        parsed: ParsedInstruction,
        grounding: Grounding,
        *,
        widen: bool = False,
    ) -> None:
        """One object of the category (its context's objects and its vocabulary section) per purpose.

        With ``widen``, an object outside the category that fits the purpose better by
        ``outside_context_margin``, and at least ``outside_context_threshold``, wins: the word
        "tool" is loose ("the tool we use to move pallets" is a pallet jack, no hand tool).
        """
        vocabulary = self.knowledge.vocabulary
        members = [obj.name for obj in category.objects]
        for word in item.head.split()[-1:]:
            members += list(vocabulary.in_section(word))
        members = [name for name in dict.fromkeys(members) if not self._is_incidental(name, parsed)]
        by_name = {obj.name: obj for obj in category.objects}
        rows = [self._name_index[name] for name in members]
        params = self.params
        for query, own in queries:
            every = self._without_incidental(
                self._use_scores(query, self._lexical_bonus(parsed, own)), parsed
            )
            scores = every[rows]
            name = members[int(np.argmax(scores))]
            outside = int(np.argmax(every))
            if widen and float(every[outside]) >= max(
                float(np.max(scores)) + params.outside_context_margin, params.outside_context_threshold
            ):
                name, scores = vocabulary.names[outside], every
            obj = by_name.get(name)
            target = (
                self._target(obj, category, item.attributes, 1)
                if obj is not None
                else self._plain_target(name, item.attributes, 1, need=category.name)
            )
            grounding.add(
                target,
                parsed.room_hint or category.room_hint,
                f"{item.head!r} -> {name} ({category.name}, purpose match {float(np.max(scores)):.2f})",
            )

    def _ground_single(
        self,
        item: ItemRequest,
        query: Vectors,
        active: list[ContextMatch],
        parsed: ParsedInstruction,
        grounding: Grounding,
    ) -> None:
        """A "something to X" request: the object whose name or use fits X best (active context first)."""
        bonus = self._lexical_bonus(parsed, _without_place(plain_words(item.description)))
        bonus = bonus + self._stranded_preposition_bonus(item.description)
        scores = self._without_incidental(self._use_scores(query, bonus), parsed)
        # What is already a target, or asked for by name ("the wheel we keep"), is not this request.
        taken = [target.name for target in grounding.targets]
        taken += [other.name for other in parsed.items if other.name is not None and other is not item]
        for name in taken:
            if name in self._name_index:
                scores[self._name_index[name]] = -1.0
        best = int(np.argmax(scores))
        context = self._serving_context(active, scores)
        if context is not None:
            options = [obj for obj in context.objects if scores[self._name_index[obj.name]] > -1.0]
            if options:
                obj = max(options, key=lambda option: float(scores[self._name_index[option.name]]))
                inside = float(scores[self._name_index[obj.name]])
                outside = float(scores[best])
                # The context's object wins unless an outside one fits clearly better and well, or
                # clearly better while the context's best does not fit the request at all.
                fits = inside >= self.params.poor_fit_threshold
                if outside <= inside + self.params.outside_context_margin or (
                    outside < self.params.outside_context_threshold and fits
                ):
                    grounding.add(
                        self._target(obj, context, (), item.count),
                        parsed.room_hint or context.room_hint,
                        f"{item.description!r} -> {obj.name} ({context.name}, {inside:.2f})",
                    )
                    return
        name = self.knowledge.vocabulary.names[best]
        grounding.add(
            self._plain_target(name, (), item.count, need="inferred"),
            parsed.room_hint,
            f"{item.description!r} -> {name} (use match {float(scores[best]):.2f})",
        )

    def _serving_context(self, active: list[ContextMatch], scores: npt.NDArray[np.float64]) -> Context | None:
        """The context that answers a "something to X" request: the first active one with an object
        that fits X (``scores`` at least ``poor_fit_threshold``), else the first active one; None
        when none is active. "A hiker is overdue on the trails ... to call the other rangers":
        hiking (cue "trail") has nothing to call with, search and rescue has the radio."""
        floor = self.params.poor_fit_threshold
        for match in active:
            if any(scores[self._name_index[obj.name]] >= floor for obj in match.context.objects):
                return match.context
        return active[0].context if active else None

    def _is_incidental(self, name: str, parsed: ParsedInstruction) -> bool:
        heads = {mentioned.split()[-1] for mentioned in parsed.incidental}
        return name in parsed.incidental or name.split()[-1] in heads

    def _name_scores(self, query_vectors: Vectors) -> npt.NDArray[np.float64]:
        """Per vocabulary name: best cosine of any of its surfaces to any query."""
        similarity = cosine(query_vectors, self._surface_bank).max(axis=0)
        per_name = np.full(len(self.knowledge.vocabulary), -1.0)
        np.maximum.at(per_name, self._surface_index, similarity)
        return per_name

    def _match_contexts(self, parsed: ParsedInstruction, clause_vectors: Vectors) -> list[ContextMatch]:
        similarity = cosine(clause_vectors, self._phrase_bank).max(axis=0)
        best = np.full(len(self.knowledge.contexts), -1.0)
        np.maximum.at(best, self._context_index, similarity)
        # A cue word that names the room searched is no situation ("it's in the *study*").
        rooms = self.parser.room_spans(parsed.tokens, parsed.mentions)
        cues = self._cues.first_cues(list(parsed.tokens), parsed.mentions, [(a, b) for a, b, _ in rooms])
        matches = [
            ContextMatch(context, float(best[index]), cues.get(index))
            for index, context in enumerate(self.knowledge.contexts)
        ]
        return sorted(matches, key=lambda match: (match.cue is None, -match.score))

    def _active_contexts(
        self, matches: list[ContextMatch], name_scores: npt.NDArray[np.float64], parsed: ParsedInstruction
    ) -> list[ContextMatch]:
        """Contexts the instruction evokes: by a cue word, or by similarity that the objects agree with."""
        params = self.params
        by_similarity = [match for match in matches if not match.cue]
        rival = max((match.score for match in by_similarity), default=-1.0)
        # A cue word in another sense: the instruction is like nothing the context describes, and
        # another context describes it well ("the toddler's nose keeps running" is no run).
        active = [
            match
            for match in matches
            if match.cue and (match.score >= params.cue_sense_floor or rival < params.cue_sense_rival)
        ]
        if any(item.wear for item in parsed.items):
            # "make Rob look presentable": only contexts with something to wear compete, so a
            # dinner table laid for the boss is no runner-up to the formal event.
            by_similarity = [
                match for match in by_similarity if any(obj.wear for obj in match.context.objects)
            ]
        best_name = float(np.max(self._without_incidental(name_scores, parsed)))
        for rank, match in enumerate(by_similarity):
            strong = match.score >= params.context_threshold
            clear = rank == 0 and match.score >= params.weak_context_threshold
            if clear:
                # The runner-up is the best other reading: a context calling for some of the same
                # objects ("cooking" beside "boiling pasta") is the same reading, not a rival.
                own = {obj.name for obj in match.context.defaults}
                runner_up = next(
                    (
                        other.score
                        for other in by_similarity[rank + 1 :]
                        if not own & {obj.name for obj in other.context.defaults}
                    ),
                    -1.0,
                )
                clear = match.score - runner_up >= params.context_margin
            if not (strong or clear):
                continue
            # A context whose objects are far less related to the instruction than some other
            # vocabulary name is a near miss ("cut the hedge" is no lawn mowing).
            object_score = max(
                float(name_scores[self._name_index[obj.name]]) for obj in match.context.defaults
            )
            if (
                match.score >= params.sure_context_threshold
                or object_score >= best_name - params.agreement_margin
            ):
                active.append(match)
        return _quoted_first(_without_modified_cues(active, list(parsed.tokens)), params)

    def _is_event(self, item: ItemRequest) -> bool:
        """An unknown head that names a situation, not an object ("a formal gala", "smoke coming")."""
        if item.name is not None or self._category_context(item.head) is not None:
            return False
        words = item.head.split()
        if self._refines(words[-1]):
            return False  # "the formal outfit": a cue word may qualify a generic object noun
        # A participle says what happens ("smoke coming", "flooded basement"); an "-ing" word before
        # the head noun only classifies it ("hearing protectors", "climbing rope").
        if any(
            word.endswith("ed") or (word.endswith("ing") and position == len(words) - 1)
            for position, word in enumerate(words)
            if word not in self.knowledge.vocabulary
        ):
            return True
        if words[-1] in _ACTION_NOUNS or words == ["rid", "of"]:
            return True  # "the router needs a reboot", "get rid of": something to do, not an object
        return bool(self._cues.first_cues(words, ()))

    def _ground_item(
        self,
        item: ItemRequest,
        head_vector: Vectors | None,
        description_vector: Vectors | None,
        active: list[ContextMatch],
        evoked: list[ContextMatch],
        parsed: ParsedInstruction,
        grounding: Grounding,
    ) -> None:
        category = self._category_context(item.head)
        if category is not None:
            for obj in category.defaults:
                grounding.add(
                    self._target(obj, category, item.attributes, 1),
                    parsed.room_hint or category.room_hint,
                    f"{item.head!r} -> {obj.name} ({category.name})",
                )
            return
        # A generic noun is itself evidence for a context that refines it ("coat" + showers ->
        # rain), so refinement also considers contexts that are merely similar enough.
        similar = [
            m for m in grounding.contexts if m not in active and m.score >= self.params.weak_context_threshold
        ]
        attributes = item.attributes
        *modifiers, last = item.head.split()
        generic_head = item.name is None and bool(modifiers) and self._refines(last)
        name = item.name
        if generic_head and self._refine(last, active + evoked + similar) is not None:
            # "the formal outfit" at a gala: the context refines the head noun before any near
            # synonym of the whole phrase ("formal dress") is tried.
            name, attributes = last, tuple(dict.fromkeys([*attributes, *modifiers]))
        name = name or self._synonym(head_vector)
        if name is None and generic_head:
            # "a formal outfit": the head noun is the last word, the rest describes it.
            name, attributes = last, tuple(dict.fromkeys([*attributes, *modifiers]))
        if name is None and self._sole_refinement(item.head) is not None:
            name = item.head  # "my hot drink": the one object that the KB says it means, see below
        if name is None and description_vector is not None:
            name = self._described_object(description_vector, parsed)
        if name is None and head_vector is not None and description_vector is not None:
            # "cycling to work ... find us both our lids so we don't crack our heads": a word the
            # vocabulary does not know, in a situation a cue names, is that situation's object.
            name = self._cued_context_object(description_vector, active, parsed)
        name = name or item.head
        refined = self._refine(name, active + evoked + similar)
        if refined is None and description_vector is not None and _has_relative_clause(item):
            refined = self._refine_by_description(name, description_vector)
            if refined is not None:
                # "a jacket that will keep her dry" evokes rain for the footwear that follows.
                evoked.append(next(m for m in grounding.contexts if m.context is refined[1]))
        if refined is None and item.name is None and name == item.head:
            refined = self._sole_refinement(name)
        if refined is not None:
            obj, context = refined
            # "the wheel we keep for this" names a wheel change: it bears on the other requests.
            evoked.extend(m for m in similar if m.context is context and m not in evoked)
            grounding.add(
                self._target(obj, context, attributes, item.count),
                parsed.room_hint,
                f"{item.head!r} + {context.name} -> {obj.name}",
            )
            return
        if description_vector is not None and (_says_use(item.appositive) or _has_relative_clause(item)):
            # "the round wooden board, the one we slice the cheese on": the description chooses
            # among the names the head word ends (cutting board, ironing board, ...).
            name = self._family_choice(name, description_vector, parsed)
        grounding.add(
            self._plain_target(name, attributes, item.count),
            parsed.room_hint,
            f"requested {name}" + (f" ({' '.join(attributes)})" if attributes else ""),
        )

    def _family_choice(self, name: str, query: Vectors, parsed: ParsedInstruction) -> str:
        """The vocabulary name ending in the one-word ``name`` ("board" -> "cutting board", "case" ->
        "briefcase") whose use fits ``query`` best; ``name`` itself when it has several words or ends
        no other name,
        or when it is a vocabulary name that fits better by ``name_discount`` (the description
        repeats the generic word, which favours its name)."""
        if " " in name:
            return name  # "work gloves" is specific already
        word = name
        family = [
            index
            for index, other in enumerate(self.knowledge.vocabulary.names)
            if other != name
            and not self._people[index]
            and (other.split()[-1] == word or _compound_of(other, word))
            and not self._is_incidental(other, parsed)
        ]
        if not family:
            return name
        scores = self._use_scores(query)
        best = max(family, key=lambda index: float(scores[index]))
        own = self._name_index.get(name)
        if own is not None and float(scores[own]) >= float(scores[best]) + self.params.name_discount:
            return name
        return self.knowledge.vocabulary.names[best]

    def _refines(self, noun: str) -> bool:
        """True when some context object refines the generic ``noun`` ("outfit", "jacket")."""
        key = key_of([noun])
        return any(
            key_of(generic.split()) == key
            for context in self.knowledge.contexts
            for obj in context.objects
            for generic in obj.is_a
        )

    def _ground_per_goal(
        self,
        request: ItemRequest,
        goal_queries: dict[str, Vectors],
        active: list[ContextMatch],
        parsed: ParsedInstruction,
        grounding: Grounding,
    ) -> bool:
        """One object per stated goal for a collective request with two goals or more ("what we need
        to row the boat and to keep dry"; "she has to X and then Y. Find what she needs"); a goal
        that names an object already requested ("pack it into her *school bag*") is served by it.
        The request's own purpose gives its goals, else the instruction's. Returns False (nothing
        grounded) when there are fewer than two goals."""
        own = [goal for goal in _goals_of([request.purpose]) if goal in goal_queries]
        goals = own if request.purpose else list(goal_queries)
        if len(goals) < 2:
            return False
        for goal in goals:
            named = {m.canonical for m in self.knowledge.vocabulary.mentions(goal.split())}
            if named & {target.name for target in grounding.targets}:
                continue
            # The goal is explicit: the rest of the instruction ("a hiker is overdue on the trails")
            # would only pull every goal toward the same context.
            query = goal_queries[goal]
            step = ItemRequest(goal, None, "", indefinite=True, single=True, purpose=goal, description=goal)
            self._ground_single(step, query, self._governing_contexts(active, request, parsed), parsed,
                                grounding)  # fmt: skip
        return True

    def _governing_contexts(
        self, active: list[ContextMatch], request: ItemRequest, parsed: ParsedInstruction
    ) -> list[ContextMatch]:
        """The active contexts that bear on ``request``: a context evoked only by a cue inside another
        requested item ("the novel he was *reading*") is about that item, not about "something cosy
        for his feet"; contexts found by similarity, or by a cue elsewhere, bear on every request."""
        words = list(parsed.tokens)
        for item in parsed.items:
            if item is request or item.indefinite:
                continue
            start = _find_words(item.text.split(), words)
            if start is not None:
                words[start : start + len(item.text.split())] = [""] * len(item.text.split())
        return [
            match
            for match in active
            if match.cue is None or any(_cue_present(cue, words, parsed) for cue in match.context.cues)
        ]

    def _situation_referent(
        self, request: ItemRequest, active: list[ContextMatch], parsed: ParsedInstruction
    ) -> str | None:
        """What a pronoun of ``request`` ("something to put *it* out") refers to when the instruction
        names a situation before it by a cue word ("set the cardboard *alight*"): the name of the
        cue's context whose cue comes last before the request; None when the request has no
        pronoun or no cue comes before it."""
        if not set(request.description.split()) & _SITUATION_PRONOUNS:
            return None
        words = list(parsed.tokens)
        end = _find_words(request.text.split(), words)
        before = words[: end if end is not None else len(words)]
        named = {index for mention in parsed.mentions for index in range(mention.start, mention.end)}
        # A cue word that names an object ("tent") is no situation.
        situation_words = ["" if index in named else word for index, word in enumerate(before)]
        best: tuple[int, str] | None = None
        for match in active:
            for cue in match.context.cues:
                position = _last_position(cue.split(), situation_words)
                if position is not None and (best is None or position > best[0]):
                    best = (position, match.context.name)
        if best is None:
            return None
        # An object named after the cue, other than as a place ("near the containers"), is what the
        # pronoun means: "the tent pegs won't go in ... something to pound them with".
        named_after = any(
            best[0] < mention.start < len(before) and not _is_place(before, mention.start)
            for mention in parsed.mentions
        )
        return None if named_after else best[1]

    def _sole_refinement(self, noun: str) -> tuple[ContextObject, Context] | None:
        """The one object that refines the generic ``noun`` in any context ("medical supplies" -> first
        aid kit), None when none does or several different objects do ("jacket")."""
        key = key_of(tokenize(noun))
        options = [
            (obj, context)
            for context in self.knowledge.contexts
            for obj in context.objects
            if any(key_of(generic.split()) == key for generic in obj.is_a)
        ]
        return options[0] if options and len({obj.name for obj, _ in options}) == 1 else None

    def _described_object(self, query: Vectors, parsed: ParsedInstruction) -> str | None:
        """The vocabulary object an unknown noun's description names ("the aid he walks with"), if any."""
        scores = self._without_incidental(self._use_scores(query), parsed)
        best = int(np.argmax(scores))
        if float(scores[best]) < self.params.description_threshold:
            return None
        return self.knowledge.vocabulary.names[best]

    def _cued_context_object(
        self, query: Vectors, active: list[ContextMatch], parsed: ParsedInstruction
    ) -> str | None:
        """Among the objects of the active contexts that a cue word names, the one whose use fits
        ``query`` (an unknown noun's description) best, if it fits at least ``poor_fit_threshold``."""
        options = [
            self._name_index[obj.name]
            for match in active
            if match.cue
            for obj in match.context.objects
            if obj.name in self._name_index
        ]
        if not options:
            return None
        scores = self._without_incidental(self._use_scores(query), parsed)
        best = max(options, key=lambda index: float(scores[index]))
        if float(scores[best]) < self.params.poor_fit_threshold:
            return None
        return self.knowledge.vocabulary.names[best]

    def _refine_by_description(self, name: str, query: Vectors) -> tuple[ContextObject, Context] | None:
        """Among every context's refinements of ``name``, the one whose use fits the description best."""
        key = key_of(tokenize(name))
        options = [
            (obj, context)
            for context in self.knowledge.contexts
            for obj in context.objects
            if obj.name != name and any(key_of(generic.split()) == key for generic in obj.is_a)
        ]
        if not options:
            return None
        scores = self._use_scores(query)
        return max(options, key=lambda option: float(scores[self._name_index[option[0].name]]))

    def _ground_context(
        self,
        active: list[ContextMatch],
        wear: bool,
        single: bool,
        purpose_scores: npt.NDArray[np.float64],
        parsed: ParsedInstruction,
        grounding: Grounding,
    ) -> None:
        primary = active[0]
        if single:
            # "something for sunburn": the one object of the context that fits the purpose best.
            taken = {target.name for target in grounding.targets}
            options = [obj for obj in primary.context.objects if obj.name not in taken] or list(
                primary.context.objects
            )
            best = max(options, key=lambda obj: float(purpose_scores[self._name_index[obj.name]]))
            grounding.add(
                self._target(best, primary.context, (), 1),
                parsed.room_hint or primary.context.room_hint,
                f"{primary.context.name} -> {best.name} (fits the purpose best)",
            )
            return
        # A context found by similarity comes first only when the instruction all but quotes it
        # (``_quoted_first``); the cue contexts it outranks were side mentions and add nothing.
        chosen = [primary] + [
            match
            for match in active[1:]
            if primary.cue and match.cue and match.score >= self.params.context_threshold
        ]
        covered: set[str] = set()
        difficulty = _difficulty(parsed)
        difficulty_scores = (
            self._use_scores(self.embedder.embed([f"an object that helps when you {difficulty}"])[0])
            if difficulty
            else None
        )
        parts = {singular(word) for word in parsed.tokens if singular(word) in _BODY_PARTS}
        for match in chosen:
            objects = [obj for obj in match.context.defaults if obj.wear] if wear else []
            objects = objects or list(match.context.defaults)
            if parts and len(objects) > 1:
                # "My neck is freezing": of the cold-weather clothes, what the neck needs (a scarf,
                # "keeps the neck warm"), when some object's use names that body part.
                named = [obj for obj in objects if parts & self._use_body_parts.get(obj.name, frozenset())]
                objects = named or objects
            if difficulty_scores is not None and len(objects) > 1:
                # "she wants to read but can't make out the small print": of the context's objects,
                # those that overcome the stated difficulty (reading glasses, not a book).
                fit = {obj.name: float(difficulty_scores[self._name_index[obj.name]]) for obj in objects}
                best_fit = max(fit.values())
                objects = [
                    obj for obj in objects if fit[obj.name] >= best_fit - self.params.difficulty_margin
                ]
            for obj in objects:
                generic = set(obj.is_a)
                if generic & covered:
                    continue  # a second context must not add a second jacket
                covered |= generic
                why = f"cue {match.cue!r}" if match.cue else f"similarity {match.score:.2f}"
                grounding.add(
                    self._target(obj, match.context, (), 1),
                    parsed.room_hint or match.context.room_hint,
                    f"{match.context.name} ({why}) -> {obj.name}",
                )

    def _without_incidental(
        self, name_scores: npt.NDArray[np.float64], parsed: ParsedInstruction
    ) -> npt.NDArray[np.float64]:
        """Scores with the merely mentioned objects, and kinds of them, taken out, and people (a
        retrieved object serves a purpose: "the *boy's* bike chain keeps slipping" wants no boy)."""
        scores = name_scores.copy()
        scores[self._people] = -1.0
        for mentioned in parsed.incidental:
            words = mentioned.split()
            # A name spelled inside a mentioned object's name is that mention ("bus" in "bus stop").
            for first in range(len(words)):
                for stop in range(first + 1, len(words) + 1):
                    index = self._name_index.get(" ".join(words[first:stop]))
                    if index is not None:
                        scores[index] = -1.0
            scores[self._by_last_word.get(words[-1], [])] = -1.0  # and kinds of it
        return scores

    def _ground_unknown_concept(
        self,
        parsed: ParsedInstruction,
        name_scores: npt.NDArray[np.float64],
        single: bool,
        grounding: Grounding,
    ) -> None:
        vocabulary = self.knowledge.vocabulary
        scores = self._without_incidental(name_scores + self._lexical_bonus(parsed), parsed)
        for target in grounding.targets:
            if target.name in self._name_index:
                scores[self._name_index[target.name]] = -1.0
        order = np.argsort(-scores)
        best = float(scores[order[0]])
        if best < self.params.retrieval_threshold:
            grounding.notes.append(
                f"no context and no vocabulary name above {self.params.retrieval_threshold}"
            )
            return
        # One object per need: a bare purpose ("I'd like to blend some fruit"), "something" or "what
        # we keep the petrol in" asks for one; a collective request ("her supplies", "the
        # equipment", "what I need") for the few that serve it.
        several = any(item.indefinite and set(item.text.split()) & _SEVERAL for item in parsed.items)
        limit = self.params.retrieval_max if several and not single else 1
        heads: set[str] = set()
        for index in order[: 4 * limit]:
            score = float(scores[index])
            if score < best - self.params.retrieval_margin or len(heads) >= limit:
                break
            name = vocabulary.names[int(index)]
            if name.split()[-1] in heads:
                continue  # "wall clock" adds nothing to "clock"
            heads.add(name.split()[-1])
            grounding.add(
                self._plain_target(name, (), 1, need="inferred"),
                parsed.room_hint,
                f"no KB context; vocabulary match {name} ({score:.2f})",
            )

    # --- helpers -------------------------------------------------------------------------------

    def _category_context(self, head: str) -> Context | None:
        key = key_of(tokenize(head))
        for context in self.knowledge.contexts:
            if any(key_of(category.split()) == key for category in context.categories):
                return context
        return None

    def _synonym(self, head_vector: Vectors | None) -> str | None:
        if head_vector is None:
            return None
        similarity = cosine(head_vector[None, :], self._surface_bank)[0]
        best = int(np.argmax(similarity))
        if similarity[best] < self.params.synonym_threshold:
            return None
        return self.knowledge.vocabulary.names[self._surface_rows[best]]

    def _refine(self, name: str, active: list[ContextMatch]) -> tuple[ContextObject, Context] | None:
        """The object of the first of ``active`` that is ``name`` itself or refines it: a context that
        lists the requested object keeps it ("a bar of soap" at a shower is soap, not the shampoo
        that is also a kind of soap)."""
        key = key_of(tokenize(name))
        for match in active:
            same = next((obj for obj in match.context.objects if obj.name == name), None)
            if same is not None:
                return same, match.context
            for obj in match.context.objects:
                if any(key_of(generic.split()) == key for generic in obj.is_a):
                    return obj, match.context
        return None

    def _prompts(self, name: str, attributes: tuple[str, ...] | list[str]) -> list[str]:
        surfaces = (
            list(self.knowledge.vocabulary.surfaces(name)) if name in self.knowledge.vocabulary else [name]
        )
        prompts = [" ".join([*attributes, name])] if attributes else []
        prompts += surfaces
        return list(dict.fromkeys(prompts))[: self.params.max_prompts]

    def _target(
        self, obj: ContextObject, context: Context, attributes: tuple[str, ...], count: int
    ) -> Target:
        merged = list(dict.fromkeys([*attributes, *obj.attributes]))
        return Target(
            name=obj.name,
            need=context.name,
            prompts=self._prompts(obj.name, list(attributes)),
            attributes=merged,
            avoid=list(obj.avoid),
            count=count,
        )

    def _plain_target(
        self, name: str, attributes: tuple[str, ...], count: int, need: str = "requested"
    ) -> Target:
        return Target(
            name=name,
            need=need,
            prompts=self._prompts(name, attributes),
            attributes=list(attributes),
            count=count,
        )

    def _match_score(self, target: Target, candidate: Candidate, subject: str | None = None) -> float:
        """The neural half of ``verify`` (see there); ``subject`` is the object the caption names.

        A caption that names the target itself implies the properties the knowledge base gives
        that object ("a measuring tape" is flexible, "a rain jacket" waterproof): those count as
        stated. Other attributes (the instruction's own: "the *tall white* trash bin") must be read
        in the caption or the label.
        """
        text = candidate.caption or candidate.label
        look_alikes = list(target.avoid)
        vectors = self.embedder.embed(
            [text, candidate.label, target.description, *target.prompts, *look_alikes]
        )
        caption, label, description = vectors[0], vectors[1], vectors[2]
        prompts = vectors[3 : 3 + len(target.prompts)]
        avoid = vectors[3 + len(target.prompts) :]
        caption_match = float(caption @ description)
        label_match = float(np.max(prompts @ label))
        words = set(tokenize(f"{candidate.caption} {candidate.label}"))
        implied: frozenset[str] = frozenset()
        if subject is not None and subject in self._target_names(target):
            implied = self._inherent_attributes.get(subject, frozenset())
        stated = [
            attr in implied or all(word in words for word in tokenize(attr)) for attr in target.attributes
        ]
        attribute_share = sum(stated) / len(stated) if stated else 1.0
        penalty = 0.0
        if len(avoid):
            closest_look_alike = float(np.max(avoid @ caption))
            penalty = max(0.0, closest_look_alike - float(np.max(prompts @ caption)))
        if candidate.caption:
            # The label is the detector's best prompt, which matches the target's prompts by
            # construction: with a caption to read, only the caption is evidence.
            score = 0.75 * caption_match + 0.25 * attribute_share - penalty
        else:
            score = 0.5 * caption_match + 0.25 * label_match + 0.25 * attribute_share - penalty
        return float(np.clip(score, 0.0, 1.0))


def _colours(target: Target) -> list[str]:
    """The hue words among the target's attributes ("black" of "black umbrella")."""
    return [word for attribute in target.attributes for word in tokenize(attribute) if word in HUES]


def _has_description(item: ItemRequest) -> bool:
    """True when an item says more than its head noun: a purpose, a relative clause, a quality."""
    if item.indefinite:
        return item.single and not item.wear and bool(item.description)
    return bool(item.description) and len(item.description.split()) > len(item.head.split())


# Indefinite requests for several objects at once.
_SEVERAL = frozenset(
    {
        "supplies", "equipment", "gear", "stuff", "things", "items", "essentials", "necessities", "kit",
        "need", "needs",
    }
)  # fmt: skip
_RELATIVE = frozenset({"that", "which", "who", "he", "she", "i", "we", "they", "you"})


_SITUATION_PRONOUNS = frozenset({"it", "them"})
# Nouns that name something to do ("needs *a reboot*", "give him *a trim*"), never an object to find.
_ACTION_NOUNS = frozenset(
    {
        "reboot", "restart", "reset", "wash", "clean", "trim", "repair", "repairs", "fix", "service",
        "refill", "polish", "tidy", "tune-up", "update", "check", "check-up", "checkup", "rinse", "scrub",
        "makeover", "haircut", "shave", "bath", "shower", "nap", "rest", "break", "hand", "go", "try",
        "look", "wipe", "dusting", "clean-up", "cleanup", "spin", "walk",
    }
)  # fmt: skip
# Words before a noun that make it a place: "near the shipping containers", "in the shed".
_PLACE_WORDS = frozenset(
    {"in", "on", "at", "near", "by", "beside", "behind", "under", "inside", "outside", "into", "onto", "from",
     "across", "along", "around", "next", "over", "toward", "towards", "through"}
)  # fmt: skip


# Words that state what someone cannot do: "she *can't* make out the small print".
_CANNOT = frozenset({"can't", "cannot", "couldn't", "unable", "struggles", "struggling"})


def _difficulty(parsed: ParsedInstruction) -> str:
    """The difficulty an instruction states: "cannot" and the words after its first "can't" to the end
    of that clause ("she can't make out the small print" -> "cannot make out the small print");
    "" when it states none."""
    for clause in parsed.clauses:
        words = tokenize(clause)
        for index, word in enumerate(words):
            if word in _CANNOT and index + 1 < len(words):
                return " ".join(["cannot", *words[index + 1 :]])
    return ""


def _says_use(words: str) -> bool:
    """True when an apposition says what the thing is for or what is done with it ("the one *I
    carry* to meetings", "the one *for* cheese"), not only how it looks ("the one with the chipped
    handle")."""
    tokens = words.split()
    after = tokens[tokens.index("one") + 1 :] if "one" in tokens else tokens
    return bool(after) and after[0] in _USE_WORDS


# What opens a clause about use after "the ... one": a subject ("I carry", "my pencils live in"),
# a purpose ("to", "for") or a relative pronoun.
_USE_WORDS = frozenset(
    {"i", "we", "you", "he", "she", "they", "to", "for", "that", "which", "my", "our", "his", "her", "their",
     "your", "the"}
)  # fmt: skip


def _compound_of(name: str, word: str) -> bool:
    """True for a one-word name that ends in ``word`` after a stem of 3 letters or more ("briefcase")."""
    return " " not in name and name.endswith(word) and len(name) > len(word) + 2


def _without_place(request: str) -> str:
    """``request`` cut before its first place phrase ("what we hand out *at the door*", "something to
    sit on *round the campfire*"): a place's words name where, not what."""
    words = request.split()
    for index in range(1, len(words) - 1):
        if words[index] in _PLACE_WORDS and words[index + 1] in DETERMINERS:
            return " ".join(words[:index])
    return request


def _without_bare_place(request: str) -> str:
    """``request`` without a place phrase that follows no verb ("anything better *in the car*"), as
    it is otherwise; a place after a verb is part of the purpose ("something to stick *in the
    corner*", "what we hand out *at the door*")."""
    cut = _without_place(request)
    before = cut.split()
    if cut == request or "to" in before or _RELATIVE_SUBJECTS & set(before):
        return request
    return cut


def _is_place(words: list[str], start: int) -> bool:
    """True when the noun phrase whose name starts at ``start`` follows a place preposition."""
    position = start - 1
    while position >= 0 and words[position] in DETERMINERS:
        position -= 1
    return position >= 0 and words[position] in _PLACE_WORDS


def _quoted_first(active: list[ContextMatch], params: EmbeddedReasonerParams) -> list[ContextMatch]:
    """``active`` with the contexts the instruction all but quotes first: one found by similarity at
    ``quoted_context_threshold`` or more, and ``quoted_context_margin`` more similar than every
    context a cue word evoked, is what the instruction is about ("the *puppy* needs to go outside
    for a walk" is a dog walk, not play; "my legs feel stiff after the *marathon*" is recovery)."""
    cue_scores = [match.score for match in active if match.cue]
    if not cue_scores:
        return active
    bar = max(params.quoted_context_threshold, max(cue_scores) + params.quoted_context_margin)
    quoted = [match for match in active if not match.cue and match.score >= bar]
    return [*quoted, *(match for match in active if match not in quoted)]


def _object_referent(
    request: ItemRequest, parsed: ParsedInstruction, grounded_as: dict[int, str]
) -> str | None:
    """What a pronoun of the indefinite ``request`` ("something to pour *it* into") refers to when an
    object was asked for before it ("find the bubbly and ..."): the name of the target the latest
    earlier requested item became; None without a pronoun or such an item."""
    if not set(request.description.split()) & _SITUATION_PRONOUNS:
        return None
    referent = None
    for item in parsed.items:
        if item is request:
            return referent
        referent = grounded_as.get(id(item), referent)
    return None


def _replace_pronouns(text: str, referent: str) -> str:
    """``text`` with each "it"/"them" replaced by "the ``referent``" ("put it out" -> "put the fire out")."""
    return " ".join(f"the {referent}" if word in _SITUATION_PRONOUNS else word for word in text.split())


def _without_modified_cues(active: list[ContextMatch], words: list[str]) -> list[ContextMatch]:
    """``active`` without the contexts evoked by a generic head noun whose modifier is another
    context's cue: a "*tea* party" or a "*pool* party" is the modifier's occasion, not a birthday
    party (the head's context), and a "*black-tie* party" is the black-tie event."""
    ends = set()
    for match in active:
        if match.cue:
            start = _last_position(match.cue.split(), words)
            if start is not None:
                ends.add(start + len(match.cue.split()))
    kept = []
    for match in active:
        cue = match.cue.split() if match.cue else []
        start = _last_position(cue, words) if len(cue) == 1 else None
        if start is not None and start in ends:
            continue  # the word before the cue ends another context's cue
        kept.append(match)
    return kept


def _find_words(needle: list[str], words: list[str]) -> int | None:
    """The start of the last occurrence of ``needle`` in ``words``, None when absent or empty."""
    return _last_position(needle, words, exact=True)


def _last_position(needle: list[str], words: list[str], *, exact: bool = False) -> int | None:
    """The start of the last occurrence of ``needle`` in ``words`` (plurals folded unless ``exact``)."""
    if not needle:
        return None
    for start in range(len(words) - len(needle), -1, -1):
        piece = words[start : start + len(needle)]
        if piece == needle or (not exact and key_of(piece) == key_of(needle)):
            return start
    return None


def _has_relative_clause(item: ItemRequest) -> bool:
    """True for "a jacket that will keep her dry", "the shoes he wears": the clause qualifies the noun."""
    words = item.description.split()
    head = item.head.split()
    for index in range(len(words) - len(head) + 1):
        if words[index : index + len(head)] == head:
            tail = words[index + len(head) :]
            return bool(tail) and tail[0] in _RELATIVE
    return False


_GOAL_BREAK = (" and then ", " then ", " and to ", " so ")


def _goals(parsed: ParsedInstruction) -> list[str]:
    """The separate goals the clauses state ("to bore a hole in the wall", "to tighten a bolt")."""
    return _goals_of(list(parsed.purposes))


def _goals_of(purposes: list[str]) -> list[str]:
    """The separate goals of purpose phrases ("to move it ... and to stay safe" -> two goals)."""
    goals: list[str] = []
    for purpose in purposes:
        if not purpose.startswith("to "):
            continue  # "for tools" names a thing, not a goal
        parts = [purpose]
        for marker in _GOAL_BREAK:
            parts = [piece for part in parts for piece in part.split(marker)]
        goals += [part if part.startswith("to ") else f"to {part}" for part in parts if part.strip()]
    return goals


def purpose_verbs(words: list[str]) -> list[str]:
    """The verbs of the purposes in ``words``: the content word after each "to" (``"to *sew* it"``)."""
    return [
        following
        for word, following in itertools.pairwise(words)
        if word == "to" and following not in STOP_WORDS and following.isalpha()
    ]


def relative_verbs(words: list[str]) -> list[str]:
    """The verbs of the relative clauses in ``words``: the content word after a subject pronoun
    (``"the thing I *thread*"``, ``"the one you *pull* out"``)."""
    return [
        following
        for word, following in itertools.pairwise(words)
        if word in _RELATIVE_SUBJECTS and following not in STOP_WORDS and following.isalpha()
    ]


_RELATIVE_SUBJECTS = frozenset({"i", "we", "you", "he", "she", "they"})


def _mean_row(vectors: Vectors) -> Vectors:
    """The normalised mean of unit rows, ``(1, D)``: the gist of several clauses together."""
    mean = vectors.mean(axis=0, keepdims=True)
    return np.asarray(mean / max(float(np.linalg.norm(mean)), 1e-12), dtype=np.float32)


class CueIndex:
    """Every context's cue words, indexed by their first word, so that finding the cues of one
    instruction costs a look-up per word instead of a scan of every cue (hundreds of contexts).

    A cue matches whole words with the last one singularised (``key_of``), the way
    ``_cue_present`` matches one cue.
    """

    def __init__(self, contexts: Sequence[Context]) -> None:
        # first word (exact; singularised for a one-word cue) -> (context index, cue rank, words, key)
        self._by_first: dict[str, list[tuple[int, int, tuple[str, ...], tuple[str, ...]]]] = {}
        for index, context in enumerate(contexts):
            for rank, cue in enumerate(context.cues):
                words = tuple(cue.split())
                if not words:
                    continue
                first = singular(words[0]) if len(words) == 1 else words[0]
                self._by_first.setdefault(first, []).append((index, rank, words, key_of(words)))

    def first_cues(
        self, words: list[str], mentions: Sequence[Mention], places: Sequence[tuple[int, int]] = ()
    ) -> dict[int, str]:
        """Context index -> its first cue (in the knowledge file's order) that occurs in ``words`` as
        whole words, not strictly inside a longer object name of ``mentions`` and not inside a room
        named as a place (``places``: token spans ``(start, end)``)."""
        found: dict[int, tuple[int, str]] = {}
        for start, word in enumerate(words):
            candidates = self._by_first.get(word, [])
            one_word = singular(word)
            if one_word != word:
                candidates = candidates + self._by_first.get(one_word, [])
            for index, rank, cue_words, cue_key in candidates:
                length = len(cue_words)
                if key_of(words[start : start + length]) != cue_key:
                    continue
                if any(
                    m.start <= start < start + length <= m.end and m.end - m.start > length for m in mentions
                ):
                    continue  # "fire" in "fire hydrant"
                if any(begin <= start and start + length <= end for begin, end in places):
                    continue  # "study" in "it's in the study"
                if index not in found or rank < found[index][0]:
                    found[index] = (rank, " ".join(cue_words))
        return {index: cue for index, (_, cue) in found.items()}


def _cue_present(cue: str, words: list[str], parsed: ParsedInstruction) -> bool:
    """True when ``cue`` occurs as whole words, not strictly inside a longer object name."""
    cue_words = cue.split()
    cue_key = key_of(cue_words)
    length = len(cue_words)
    for start in range(len(words) - length + 1):
        if key_of(words[start : start + length]) != cue_key:
            continue
        inside_longer = any(
            m.start <= start and start + length <= m.end and m.end - m.start > length for m in parsed.mentions
        )
        if not inside_longer:
            return True
    return False


def _ends_with(longer: list[str], shorter: list[str]) -> bool:
    """True when ``longer`` has more words than ``shorter`` and ends with it (plurals folded)."""
    return len(longer) > len(shorter) and key_of(longer[-len(shorter) :]) == key_of(shorter)
