"""The live terminal view of a mission: the tree with statuses, the goal and its score terms,
map statistics, reasoner activity and recent events — redrawn in place on a TTY, printed
periodically otherwise.

Reasoner activity comes from two inputs. The mission events (``note``) say when a call starts
and how it ended: ``mission_started`` (the first plan, once the plan controller has written the
prompts key), ``subtask_ended`` (a replan; ``replan_limit`` withdraws it), ``plan``,
``planner_failed`` and ``planner_timeout`` end a ``decompose``/``replan``; ``verify_started``,
``verified``, ``verify_timeout`` and ``verify_error`` bracket a ``verify`` (a ``subtree_swapped``
abandons one still open). The task planner's call records (``TaskPlanner.calls``, one per
attempt: backend, latency, validity, error, fallback), when attached with
:meth:`TerminalView.watch_reasoner_calls`, add the backend, the latency and the validation
outcome of every call.
"""

from __future__ import annotations

import sys
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, TextIO

import py_trees
from rich.console import Console, Group
from rich.live import Live
from rich.panel import Panel
from rich.text import Text

from memory.occupancy import UNKNOWN
from trees.context import Goal, MissionContext
from trees.display import tree_text
from trees.keys import peek

CallRecord = Mapping[str, Any]
"""One reasoner attempt as ``TaskPlanner`` records it: ``call``, ``backend``, ``attempt``,
``answer``, ``latency_ms``, ``valid``, ``error``, ``fallback``."""

# The controller's call names in events -> the planner's call kinds in its records.
_PLAN_CALLS = {"first_plan": "decompose", "replan": "replan"}
# Call kinds whose start and end the events report (their records wait for the ending event).
_EVENTED_KINDS = frozenset({"decompose", "replan", "verify"})
_ANSWER_CHARS = 90


@dataclass
class ReasonerCall:
    """One reasoner call as the view shows it (mission times in seconds, wall latency in ms).

    Attributes:
        kind: ``decompose``, ``replan``, ``verify`` (or another planner call kind, e.g.
            ``label_room``, seen only in the records).
        subject: what it is about (the ended subtask of a replan, the target of a verify).
        started_t: mission time the call was asked, seconds (``None``: not seen in the events).
        ended_t: mission time its answer was applied or it failed, seconds (``None``: in flight).
        outcome: ``answered``, ``failed``, ``timeout`` or ``abandoned`` (``None``: in flight).
        answer: a one-line summary of the answer or of the error.
        attempts: the planner's records of this call, oldest first.
    """

    kind: str
    subject: str = ""
    started_t: float | None = None
    ended_t: float | None = None
    outcome: str | None = None
    answer: str = ""
    attempts: list[CallRecord] = field(default_factory=list)

    @property
    def backend(self) -> str:
        """The backends that answered, in order (``a→b`` after a fallback), ``""`` when unknown."""
        names: list[str] = []
        for record in self.attempts:
            name = str(record.get("backend", "?"))
            if not names or names[-1] != name:
                names.append(name)
        return "→".join(names)

    @property
    def latency_ms(self) -> float | None:
        """Wall time the backends took over all attempts, milliseconds (``None`` when unknown)."""
        if not self.attempts:
            return None
        return float(sum(float(r.get("latency_ms", 0.0)) for r in self.attempts))

    @property
    def fallback(self) -> bool:
        """True when the embedded fallback answered after invalid answers."""
        return any(bool(r.get("fallback")) for r in self.attempts)

    def validation(self) -> str:
        """``valid``, ``invalid``, or ``N invalid, then valid`` (``""`` without records)."""
        if not self.attempts:
            return ""
        invalid = sum(1 for r in self.attempts if not r.get("valid"))
        last_valid = bool(self.attempts[-1].get("valid"))
        if invalid == 0:
            return "valid"
        if last_valid:
            return f"{invalid} invalid, then valid"
        return "invalid" if invalid == 1 else f"{invalid} invalid"


class ReasonerActivity:
    """The reasoner calls of one mission: the ones in flight and the most recent finished ones.

    Args:
        recent: how many finished calls to keep.
    """

    def __init__(self, recent: int = 5) -> None:
        self.recent: deque[ReasonerCall] = deque(maxlen=recent)
        self._pending: list[ReasonerCall] = []
        self._first_plan_t: float | None = None
        self._planner_seen = False
        self._calls: Sequence[CallRecord] | None = None
        self._consumed = 0
        self._unmatched: deque[CallRecord] = deque()

    # ------------------------------------------------------------------ inputs
    def watch(self, calls: Sequence[CallRecord]) -> None:
        """Read the planner's call records from ``calls`` (a list the planner appends to, from its
        worker thread; only read here, never changed)."""
        self._calls = calls
        self._consumed = 0

    def planner_active(self) -> None:
        """The mission has a plan controller (it wrote the prompts): the first plan is being asked."""
        if self._planner_seen:
            return
        self._planner_seen = True
        if self._first_plan_t is not None:
            self._pending.append(ReasonerCall("decompose", "the instruction", self._first_plan_t))

    def note(self, t: float, event: str, data: Mapping[str, Any]) -> None:
        """Follow one mission event (see the module docstring)."""
        if event == "mission_started":
            self._first_plan_t = t
        elif event == "subtask_ended":
            subject = f"after {data.get('kind', '?')} {data.get('outcome', '?')}"
            self._pending.append(ReasonerCall("replan", subject, t))
        elif event == "replan_limit":
            self._drop("replan")
        elif event == "plan":
            self._finish(_PLAN_CALLS.get(str(data.get("call")), "replan"), t, "answered", _plan_summary(data))
        elif event == "planner_failed":
            kind = _PLAN_CALLS.get(str(data.get("call")), "replan")
            self._finish(kind, t, "failed", f"failed: {data.get('error', '')}")
        elif event == "planner_timeout":
            self._finish(_PLAN_CALLS.get(str(data.get("call")), "replan"), t, "timeout", "timed out")
        elif event == "verify_started":
            candidates = data.get("candidates") or []
            count = len(candidates)
            subject = f"{data.get('target', '?')} ({count} candidate{'' if count == 1 else 's'})"
            self._pending.append(ReasonerCall("verify", subject, t))
        elif event == "verified":
            node = data.get("node") or "none"
            answer = f"{data.get('outcome', '?')} {node}: {data.get('reason', '')}"
            self._finish("verify", t, "answered", answer)
        elif event == "verify_timeout":
            self._finish("verify", t, "timeout", "timed out")
        elif event == "verify_error":
            self._finish("verify", t, "failed", f"failed: {data.get('error', '')}")
        elif event == "subtree_swapped":
            for call in [c for c in self._pending if c.kind == "verify"]:
                self._pending.remove(call)
                self._close(call, t, "abandoned", "abandoned: its subtree was swapped out")

    # ------------------------------------------------------------------ views
    def in_flight(self) -> list[ReasonerCall]:
        """Calls asked and not answered yet, oldest first, with the attempts recorded so far."""
        self._absorb()
        for call in self._pending:
            call.attempts = [r for r in self._unmatched if r.get("call") == call.kind]
        return list(self._pending)

    def lines(self, now: float) -> list[str]:
        """The panel's text: one line per call in flight, then per recent call (newest last)."""
        out = [_in_flight_line(call, now) for call in self.in_flight()]
        self._orphans()
        out += [_recent_line(call) for call in self.recent]
        return out

    # ------------------------------------------------------------------ internals
    def _absorb(self) -> None:
        """Move the records the planner appended since the last look into the unmatched queue."""
        if self._calls is None:
            return
        total = len(self._calls)
        if total > self._consumed:
            self._unmatched.extend(self._calls[self._consumed : total])
            self._consumed = total

    def _take_records(self, kind: str) -> list[CallRecord]:
        """The records of the call of ``kind`` that just ended: the next run of that kind in the
        queue (records of other kinds before it, e.g. an abandoned call's, become their own rows)."""
        self._absorb()
        if not any(r.get("call") == kind for r in self._unmatched):
            return []
        while self._unmatched and self._unmatched[0].get("call") != kind:
            self._orphan(self._unmatched.popleft())
        taken = []
        while self._unmatched and self._unmatched[0].get("call") == kind:
            taken.append(self._unmatched.popleft())
        return taken

    def _finish(self, kind: str, t: float, outcome: str, answer: str) -> None:
        if kind == "decompose":
            self._planner_seen = True  # the first plan is over: nothing left to infer
        call = next((c for c in self._pending if c.kind == kind), None)
        if call is None:
            call = ReasonerCall(kind)
        else:
            self._pending.remove(call)
        call.attempts = self._take_records(kind)
        self._close(call, t, outcome, answer)

    def _close(self, call: ReasonerCall, t: float, outcome: str, answer: str) -> None:
        call.ended_t, call.outcome, call.answer = t, outcome, answer
        self.recent.append(call)

    def _drop(self, kind: str) -> None:
        call = next((c for c in reversed(self._pending) if c.kind == kind), None)
        if call is not None:
            self._pending.remove(call)

    def _orphans(self) -> None:
        """Records no event will claim (kinds never evented, e.g. ``label_room``) become rows."""
        while self._unmatched and self._unmatched[0].get("call") not in _EVENTED_KINDS:
            self._orphan(self._unmatched.popleft())

    def _orphan(self, record: CallRecord) -> None:
        call = ReasonerCall(str(record.get("call", "?")), attempts=[record])
        call.outcome = "answered" if record.get("valid") else "failed"
        call.answer = _record_summary(record)
        self.recent.append(call)


class TerminalView:
    """A tick observer that shows the mission in the terminal.

    Args:
        title: the panel title (scene, instruction).
        refresh_s: on a TTY, redraw at most this often (mission seconds); off a TTY, print a
            snapshot this often.
        stream: where to write (stdout by default).
    """

    def __init__(self, title: str, refresh_s: float = 0.5, stream: TextIO | None = None) -> None:
        self.title = title
        self.stream = stream or sys.stdout
        self.console = Console(file=self.stream, highlight=False)
        self.live_mode = self.console.is_terminal
        self.refresh_s = refresh_s if self.live_mode else max(refresh_s, 20.0)
        self._live: Live | None = None
        self._last_t = -float("inf")
        self.events: deque[str] = deque(maxlen=6)
        self.reasoner = ReasonerActivity()

    def watch_reasoner_calls(self, calls: Sequence[CallRecord]) -> None:
        """Show the backend, latency, validation and fallback of each reasoner call from the task
        planner's records (pass ``TaskPlanner.calls``; it is read, never changed)."""
        self.reasoner.watch(calls)

    def note(self, t: float, event: str, /, **data: Any) -> None:
        """Remember an event line for the 'recent events' panel (and follow reasoner calls)."""
        brief = ", ".join(f"{k}={v}" for k, v in data.items() if not isinstance(v, list | dict))
        self.events.append(f"{t:7.1f}s {event} {brief}".rstrip())
        self.reasoner.note(t, event, data)

    def on_tick(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> None:
        """Redraw (or print) when the refresh period has passed."""
        if peek(ctx.keys.prompts) is not None:
            self.reasoner.planner_active()
        t = ctx.clock.now()
        if t - self._last_t < self.refresh_s:
            return
        self._last_t = t
        view = self.render(tick, ctx, root)
        if self.live_mode:
            if self._live is None:
                self._live = Live(view, console=self.console, auto_refresh=False, transient=False)
                self._live.start()
            self._live.update(view, refresh=True)
        else:
            self.console.print(view)

    def render(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> Group:
        """The panels for the current state."""
        grid = ctx.grid
        known_m2 = float((grid.state != UNKNOWN).sum()) * grid.resolution**2
        pose = ctx.pose
        status = Text(
            f"t={ctx.clock.now():7.1f} s  tick={tick}  "
            f"pose=({pose.x:6.2f}, {pose.y:6.2f}, {pose.yaw:+5.2f} rad)  explored={known_m2:7.1f} m²"
        )
        goal: Goal | None = peek(ctx.keys.goal)
        if goal is not None:
            terms = "  ".join(f"{k}={v:.3f}" for k, v in goal.terms.items())
            status.append(
                f"\ngoal {goal.kind.value} ({goal.xy[0]:.2f}, {goal.xy[1]:.2f}) "
                f"score={goal.score:.3f} {terms}"
            )
        panels = [
            Panel(status, title=self.title, border_style="cyan"),
            Panel(Text(tree_text(root)), title="behaviour tree", border_style="green"),
        ]
        reasoner = self.reasoner.lines(ctx.clock.now())
        if reasoner:
            panels.append(Panel(Text("\n".join(reasoner)), title="reasoner", border_style="yellow"))
        if self.events:
            panels.append(Panel(Text("\n".join(self.events)), title="events", border_style="magenta"))
        return Group(*panels)

    def close(self) -> None:
        """Stop the live display, leaving the last frame on screen."""
        if self._live is not None:
            self._live.stop()
            self._live = None


# ---------------------------------------------------------------------------- formatting


def _in_flight_line(call: ReasonerCall, now: float) -> str:
    waited = "" if call.started_t is None else f"{now - call.started_t:5.1f} s"
    text = f"⋯ {call.kind:<9} {waited:>7}  {call.subject}".rstrip()
    if call.attempts:
        if call.attempts[-1].get("valid"):
            # The worker has the answer; the mission applies it after the (simulated) latency.
            text += f" · answer ready ({call.validation()}, {call.latency_ms:.0f} ms)"
        else:
            text += f" · attempt {len(call.attempts) + 1} ({len(call.attempts)} invalid so far)"
    return text


def _recent_line(call: ReasonerCall) -> str:
    mark = "✔" if call.outcome == "answered" else "✘"
    waited = ""
    if call.started_t is not None and call.ended_t is not None:
        waited = f"{call.ended_t - call.started_t:5.1f} s"
    parts = [f"{mark} {call.kind:<9} {waited:>7}"]
    if call.subject:
        parts.append(call.subject)
    if call.attempts:
        count = len(call.attempts)
        parts.append(f"{call.backend} · {count} attempt{'s' if count > 1 else ''} · {call.latency_ms:.0f} ms")
        parts.append(call.validation() + (" · fallback" if call.fallback else ""))
    elif call.outcome == "answered":
        parts.append("no planner record")
    parts.append(f"→ {_short(call.answer)}")
    return "  ".join(part for part in parts if part)


def _plan_summary(data: Mapping[str, Any]) -> str:
    subtasks = [str(s) for s in data.get("subtasks") or []]
    # The targets are news in the first plan only; a replan repeats them.
    targets = [str(t) for t in data.get("targets") or []] if data.get("call") == "first_plan" else []
    head = f"targets {', '.join(targets)}; " if targets else ""
    if not subtasks:
        return head + ("done" if data.get("done") else "no subtask")
    more = f" +{len(subtasks) - 1}" if len(subtasks) > 1 else ""
    return f"{head}{subtasks[0]}{more}"


def _record_summary(record: CallRecord) -> str:
    if not record.get("valid"):
        return f"invalid: {record.get('error', '')}"
    answer = record.get("answer")
    if isinstance(answer, Mapping):
        if "subtasks" in answer:
            return f"{len(answer['subtasks'] or [])} subtasks"
        if "node_id" in answer:
            return f"node {answer['node_id']}"
    return str(answer)


def _short(text: str) -> str:
    line = " ".join(text.split())
    return line if len(line) <= _ANSWER_CHARS else line[: _ANSWER_CHARS - 1] + "…"
