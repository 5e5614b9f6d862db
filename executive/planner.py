"""The NeSy task planner: asks a reasoner for plans, validates every answer, falls back, records.

``TaskPlanner`` owns the mission's plan. ``first_plan`` decomposes the instruction; ``replan``
runs after each subtask on the updated memory (new candidates become ``go_to``, rejected ones
send the target back to ``explore``, reported targets are dropped; see
``executive.reasoners.symbolic``). Every answer is validated against the plan model and the
memory: a schema error, an unknown node id, a ``go_to`` for an unknown or finished target, an
empty plan, a target silently dropped... An invalid answer is asked again with the validation
error as ``feedback``, at most ``max_retries`` times; then the embedded reasoner answers and the
fallback is counted. Every call is recorded as a JSON-ready dict in ``calls`` (the executive
writes them to ``reasoner_calls.jsonl``).

The API is synchronous; the executive runs it in a worker thread so ticks never wait on it.
"""

from __future__ import annotations

import enum
import json
import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Generic, TypeVar

import pydantic

from executive.plan import (
    MemorySummary,
    Plan,
    SubtaskEvent,
    Target,
    check_against_memory,
    is_satisfied,
    normalise_name,
)
from executive.reasoners.protocol import Candidate, Reasoner, ReasonerError, Verification

_LOG = logging.getLogger(__name__)

T = TypeVar("T")


class PlannerErrorCode(enum.Enum):
    """Why the planner could not produce an answer."""

    NO_PLAN = "no_plan"  # replan/is_complete before first_plan
    FALLBACK_FAILED = "fallback_failed"  # the embedded reasoner's answer was invalid too


class PlannerError(RuntimeError):
    """The planner has no valid answer; ``code`` says why."""

    def __init__(self, code: PlannerErrorCode, message: str) -> None:
        super().__init__(f"{code.value}: {message}")
        self.code = code


class InvalidAnswerError(ValueError):
    """A reasoner answer failed validation (the message is fed back to the reasoner)."""


@dataclass(frozen=True)
class PlannerParams:
    """Task-planner parameters.

    Attributes:
        max_retries: re-asks after an invalid answer before the embedded fallback (count, K).
        record_memory: include the memory summary in each call record (bool; large but complete).
    """

    max_retries: int = 2
    record_memory: bool = True


def _error_text(error: Exception) -> str:
    if isinstance(error, pydantic.ValidationError):
        return "; ".join(
            f"{'.'.join(str(part) for part in item['loc']) or '<plan>'}: {item['msg']}"
            for item in error.errors()
        )
    return str(error)


class TaskPlanner:
    """Plans and replans one mission with a reasoner backend.

    Args:
        reasoner: the backend asked first (embedded, OpenAI-compatible, llama.cpp, a fake).
        fallback: the backend that answers after ``max_retries`` invalid answers; default: the
            embedded reasoner, built on first use (``reasoner`` itself if it is one).
        params: retry and recording parameters.
        timer: monotonic clock for latencies, seconds (injectable for tests).
    """

    def __init__(
        self,
        reasoner: Reasoner,
        fallback: Reasoner | Callable[[], Reasoner] | None = None,
        params: PlannerParams | None = None,
        timer: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.reasoner = reasoner
        self.params = params or PlannerParams()
        self._fallback = fallback
        self._timer = timer
        self._lock = threading.Lock()
        self.instruction: str | None = None
        self.plan: Plan | None = None
        self.calls: list[dict[str, Any]] = []
        self.fallback_count = 0

    # --- public API ----------------------------------------------------------------------------

    def first_plan(self, instruction: str, memory: MemorySummary) -> Plan:
        """Decompose ``instruction`` into targets and subtasks; becomes the current plan.

        Raises:
            PlannerError: FALLBACK_FAILED when no backend gave a valid plan.
        """
        with self._lock:
            self.instruction = instruction

            def ask(backend: Reasoner, feedback: str | None) -> Plan:
                return backend.decompose(instruction, memory, feedback=feedback)

            def check(plan: Plan) -> None:
                if not plan.targets:
                    raise InvalidAnswerError("the plan names no target; every instruction asks for something")
                check_against_memory(plan, memory)

            inputs = {"instruction": instruction, **self._memory_record(memory)}
            self.plan = self._ask("decompose", inputs, ask, check, _dump)
            return self.plan

    def replan(self, event: SubtaskEvent, memory: MemorySummary) -> Plan:
        """The next plan after ``event`` on the updated ``memory``; becomes the current plan.

        A candidate that keeps failing its ``go_to`` is rejected in the memory itself (for that
        target, by ``executive.controller``), so the reasoner, the executive's candidate check and
        the summary all see the same thing.

        Raises:
            PlannerError: NO_PLAN before ``first_plan``; FALLBACK_FAILED when no backend gave a
                valid plan.
        """
        with self._lock:
            plan, instruction = self._current()

            def ask(backend: Reasoner, feedback: str | None) -> Plan:
                return backend.replan(instruction, plan, memory, event, feedback=feedback)

            def check(answer: Plan) -> None:
                check_against_memory(answer, memory)
                kept = {normalise_name(target.name) for target in answer.targets}
                dropped = [
                    t.name
                    for t in plan.targets
                    if not is_satisfied(t, memory) and normalise_name(t.name) not in kept
                ]
                if dropped:
                    raise InvalidAnswerError(f"targets {dropped} were dropped before being reported")

            inputs = {
                "instruction": instruction,
                "plan": _dump(plan),
                "event": event.model_dump(mode="json"),
                **self._memory_record(memory),
            }
            self.plan = self._ask("replan", inputs, ask, check, _dump)
            return self.plan

    def is_complete(self, memory: MemorySummary) -> bool:
        """True when every target of the current plan is verified and reported in ``memory``.

        Raises:
            PlannerError: NO_PLAN before ``first_plan``.
        """
        plan, _ = self._current()
        return all(is_satisfied(target, memory) for target in plan.targets)

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """Neural verification of the symbolic filter's top-k, validated and recorded.

        Raises:
            PlannerError: FALLBACK_FAILED when no backend gave a valid answer.
        """
        ids = {candidate.node_id for candidate in candidates}

        def ask(backend: Reasoner, feedback: str | None) -> Verification:
            return backend.verify(target, candidates)

        def check(answer: Verification) -> None:
            if answer.node_id is not None and answer.node_id not in ids:
                raise InvalidAnswerError(f"chose {answer.node_id!r}, not one of the candidates {sorted(ids)}")
            if set(answer.scores) != ids:
                raise InvalidAnswerError(f"scores must cover exactly the candidates {sorted(ids)}")

        inputs = {
            "target": target.model_dump(mode="json"),
            "candidates": [candidate.model_dump(mode="json") for candidate in candidates],
        }
        with self._lock:
            return self._ask("verify", inputs, ask, check, lambda answer: answer.model_dump(mode="json"))

    def label_room(self, object_labels: list[str]) -> str:
        """A room type for a room holding ``object_labels``, validated and recorded.

        Raises:
            PlannerError: FALLBACK_FAILED when no backend gave a valid answer.
        """

        def ask(backend: Reasoner, feedback: str | None) -> str:
            return backend.label_room(object_labels)

        def check(answer: str) -> None:
            if not isinstance(answer, str) or not answer.strip():
                raise InvalidAnswerError("the room label must be a non-empty string")

        with self._lock:
            return self._ask("label_room", {"object_labels": list(object_labels)}, ask, check, lambda a: a)

    def write_calls(self, path: Path) -> None:
        """Write every call record as one JSON line to ``path`` (``reasoner_calls.jsonl``)."""
        with self._lock:
            lines = [json.dumps(call, default=str) for call in self.calls]
        path.write_text("".join(line + "\n" for line in lines))

    # --- internals -----------------------------------------------------------------------------

    def _current(self) -> tuple[Plan, str]:
        if self.plan is None or self.instruction is None:
            raise PlannerError(PlannerErrorCode.NO_PLAN, "first_plan() must come first")
        return self.plan, self.instruction

    def _fallback_reasoner(self) -> Reasoner:
        """The fallback backend, built on first use (loading MiniLM takes seconds)."""
        fallback = self._fallback
        resolved: Reasoner
        if fallback is None:
            from executive.reasoners.embedded import EmbeddedReasoner

            resolved = self.reasoner if isinstance(self.reasoner, EmbeddedReasoner) else EmbeddedReasoner()
        elif isinstance(fallback, Reasoner):
            resolved = fallback
        else:
            resolved = fallback()
        self._fallback = resolved
        return resolved

    def _memory_record(self, memory: MemorySummary) -> dict[str, Any]:
        return {"memory": memory.model_dump(mode="json")} if self.params.record_memory else {}

    def _ask(
        self,
        call: str,
        inputs: dict[str, Any],
        ask: Callable[[Reasoner, str | None], T],
        check: Callable[[T], None],
        dump: Callable[[T], Any],
    ) -> T:
        feedback: str | None = None
        attempts = 1 + self.params.max_retries
        for attempt in range(attempts):
            outcome = self._attempt(call, inputs, self.reasoner, attempt, feedback, ask, check, dump, False)
            if outcome.answer is not None:
                return outcome.answer
            feedback = outcome.error
        self.fallback_count += 1
        _LOG.warning("%s: %d invalid answers, the embedded reasoner answers instead", call, attempts)
        outcome = self._attempt(
            call, inputs, self._fallback_reasoner(), attempts, None, ask, check, dump, True
        )
        if outcome.answer is None:
            raise PlannerError(PlannerErrorCode.FALLBACK_FAILED, f"{call}: {outcome.error}")
        return outcome.answer

    def _attempt(
        self,
        call: str,
        inputs: dict[str, Any],
        backend: Reasoner,
        attempt: int,
        feedback: str | None,
        ask: Callable[[Reasoner, str | None], T],
        check: Callable[[T], None],
        dump: Callable[[T], Any],
        fallback: bool,
    ) -> _Outcome[T]:
        """One call, validated and recorded."""
        start = self._timer()
        outcome: _Outcome[T]
        try:
            answer = ask(backend, feedback)
            check(answer)
            outcome = _Outcome(answer, None)
        except (ValueError, ReasonerError) as exc:  # pydantic, PlanCheckError, InvalidAnswerError
            outcome = _Outcome(None, _error_text(exc))
        self.calls.append(
            {
                "call": call,
                "backend": type(backend).__name__,
                "attempt": attempt,
                "inputs": {**inputs, "feedback": feedback},
                "answer": dump(outcome.answer) if outcome.answer is not None else None,
                "latency_ms": (self._timer() - start) * 1000.0,
                "valid": outcome.error is None,
                "error": outcome.error,
                "fallback": fallback,
            }
        )
        if outcome.error is not None:
            _LOG.info("%s attempt %d by %s invalid: %s", call, attempt, type(backend).__name__, outcome.error)
        return outcome


@dataclass(frozen=True)
class _Outcome(Generic[T]):
    """One attempt: the valid answer, or None and the validation error."""

    answer: T | None
    error: str | None


def _dump(plan: Plan) -> dict[str, Any]:
    return plan.model_dump(mode="json")
