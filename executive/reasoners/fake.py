"""``ScriptedReasoner``: a test double of the ``Reasoner`` protocol that answers from queues.

Each queue item is an answer, an exception instance (raised, e.g. a ``pydantic.ValidationError``
standing for a model's malformed JSON), or a callable receiving the call's arguments and
returning the answer. Every call is logged in ``received`` with the feedback it carried, so a
test can check that a re-ask quoted the validation error.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from executive.plan import MemorySummary, Plan, SubtaskEvent, Target
from executive.reasoners.protocol import Candidate, ReasonerError, Verification


@dataclass(frozen=True)
class ReceivedCall:
    """One call a ``ScriptedReasoner`` answered: method name, arguments and feedback."""

    method: str
    arguments: dict[str, Any]
    feedback: str | None


class ScriptedReasoner:
    """Answers ``decompose`` / ``replan`` / ``verify`` / ``label_room`` from scripted queues.

    Args:
        decompose: answers for ``decompose`` calls, in order.
        replan: answers for ``replan`` calls, in order.
        verify: answers for ``verify`` calls, in order.
        label_room: answers for ``label_room`` calls, in order.

    Raises:
        ReasonerError: (from a call) when its queue is empty.
    """

    def __init__(
        self,
        decompose: Iterable[Any] = (),
        replan: Iterable[Any] = (),
        verify: Iterable[Any] = (),
        label_room: Iterable[Any] = (),
    ) -> None:
        self._queues: dict[str, deque[Any]] = {
            "decompose": deque(decompose),
            "replan": deque(replan),
            "verify": deque(verify),
            "label_room": deque(label_room),
        }
        self.received: list[ReceivedCall] = []

    def remaining(self, method: str) -> int:
        """How many scripted answers ``method`` has left."""
        return len(self._queues[method])

    def _next(self, method: str, arguments: dict[str, Any], feedback: str | None) -> Any:
        self.received.append(ReceivedCall(method, arguments, feedback))
        queue = self._queues[method]
        if not queue:
            raise ReasonerError(f"ScriptedReasoner: no scripted answer left for {method}")
        item = queue.popleft()
        if isinstance(item, BaseException):
            raise item
        return item(**arguments) if callable(item) else item

    def decompose(self, instruction: str, memory: MemorySummary, *, feedback: str | None = None) -> Plan:
        """The next scripted plan."""
        answer: Plan = self._next("decompose", {"instruction": instruction, "memory": memory}, feedback)
        return answer

    def replan(
        self,
        instruction: str,
        plan: Plan,
        memory: MemorySummary,
        event: SubtaskEvent,
        *,
        feedback: str | None = None,
    ) -> Plan:
        """The next scripted plan."""
        arguments = {"instruction": instruction, "plan": plan, "memory": memory, "event": event}
        answer: Plan = self._next("replan", arguments, feedback)
        return answer

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """The next scripted verification."""
        answer: Verification = self._next("verify", {"target": target, "candidates": candidates}, None)
        return answer

    def label_room(self, object_labels: list[str]) -> str:
        """The next scripted room label."""
        answer: str = self._next("label_room", {"object_labels": object_labels}, None)
        return answer
