"""The literal "reasoner" of the ``frontier`` and ``vlfm`` baselines: the instruction's own nouns
are the targets — no inference of implicit semantics, no disambiguation, no verification.

"Help Rob find an umbrella, an appropriate jacket, and shoes" becomes the targets ``umbrella``,
``jacket`` and ``shoes``; the symbolic replanning rules (``executive.reasoners.symbolic``) then
turn detections into ``go_to`` subtasks exactly as for VL-Nav.
"""

from __future__ import annotations

from executive.plan import MemorySummary, Plan, SubtaskEvent, Target
from executive.reasoners.instruction import InstructionParser
from executive.reasoners.knowledge import KnowledgeBase, default_knowledge
from executive.reasoners.protocol import Candidate, ReasonerError, Verification
from executive.reasoners.symbolic import advance, next_subtasks


class LiteralReasoner:
    """Targets = the literal nouns of the instruction (a ``Reasoner`` for the baselines).

    Args:
        knowledge: supplies the vocabulary the nouns are recognised with (default: the shipped KB).
    """

    def __init__(self, knowledge: KnowledgeBase | None = None) -> None:
        self.knowledge = knowledge or default_knowledge()
        self.parser = InstructionParser(self.knowledge.vocabulary, self.knowledge.room_names())

    def literal_nouns(self, instruction: str) -> list[str]:
        """The requested items' head nouns; else every object name mentioned; else nothing."""
        parsed = self.parser.parse(instruction)
        nouns = [item.head for item in parsed.items if item.head and not item.indefinite]
        if not nouns:
            nouns = [m.canonical for m in parsed.mentions]
        return list(dict.fromkeys(n.strip().lower() for n in nouns if n.strip()))

    def decompose(self, instruction: str, memory: MemorySummary, *, feedback: str | None = None) -> Plan:
        """One target per literal noun, prompted by that noun alone."""
        nouns = self.literal_nouns(instruction)
        if not nouns:
            raise ReasonerError(f"no object noun in instruction {instruction!r}")
        targets = [Target(name=noun, need="literal", prompts=[noun]) for noun in nouns]
        subtasks = next_subtasks(targets, memory)
        return Plan(targets=targets, subtasks=subtasks, done=not subtasks, reasoning="literal nouns")

    def replan(
        self,
        instruction: str,
        plan: Plan,
        memory: MemorySummary,
        event: SubtaskEvent,
        *,
        feedback: str | None = None,
    ) -> Plan:
        """The symbolic replanning rules."""
        return advance(plan, memory)

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """Take the most confident candidate (the baselines report on detection)."""
        if not candidates:
            return Verification(node_id=None, scores={}, reason="no candidates")
        best = max(candidates, key=lambda c: c.confidence)
        return Verification(
            node_id=best.node_id,
            scores={c.node_id: c.confidence for c in candidates},
            reason="highest confidence",
        )

    def label_room(self, object_labels: list[str]) -> str:
        """Baselines do not label rooms."""
        return "unknown"
