"""Target-set accuracy of a reasoner's first plan on the seen and unseen instruction sets.

``python -m executive.reasoner_eval [--json FILE] [--set seen|unseen|blind|blind2|dev2|...|dev6|all]`` prints
each set's accuracy, the per-kind breakdown, every failure and the decomposition latency.

Definitions (also in docs/reasoner.md):

- Names are *canonicalised* through the vocabulary's synonym groups (``raincoat`` -> ``rain
  jacket``, ``trainers`` -> ``sneakers``, plurals -> the listed form); a name outside the
  vocabulary is lower-cased with single spaces.
- An instruction is **correct** when the set of canonical target names of the first plan
  (decomposed on an empty memory) equals the expected set exactly, every expected attribute of
  a target is among the predicted target's attributes, and every expected count matches.
- **Target-set accuracy** = correct instructions / instructions.
- Also reported: micro-averaged per-target precision, recall and F1 over canonical names, and
  room-hint accuracy over the instructions that give an expected ``room_hint`` (the first
  ``explore`` subtask's hint must equal it).
- Latency: wall time of ``decompose`` per instruction after one warm-up call, milliseconds;
  median and 95th percentile.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import statistics
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import yaml

from executive.plan import ExploreTask, MemorySummary, Plan
from executive.reasoners.knowledge import Vocabulary, default_knowledge
from executive.reasoners.protocol import Reasoner

_LOG = logging.getLogger(__name__)

EVAL_DIR = Path(__file__).resolve().parent / "reasoners" / "eval"
SETS = {
    "seen": EVAL_DIR / "seen.yaml",
    "unseen": EVAL_DIR / "unseen.yaml",
    "blind": EVAL_DIR / "unseen_blind.yaml",
    "blind2": EVAL_DIR / "unseen_blind2.yaml",
    "dev2": EVAL_DIR / "unseen_dev2.yaml",
    "dev3": EVAL_DIR / "unseen_dev3.yaml",
    "dev4": EVAL_DIR / "unseen_dev4.yaml",
    "dev5": EVAL_DIR / "unseen_dev5.yaml",
    "dev6": EVAL_DIR / "unseen_dev6.yaml",
}
"""The instruction sets: ``seen`` (the knowledge base's own kinds), ``unseen`` (concepts outside
it, written before tuning but read since: a development set now), ``blind`` (written on
2026-12-14 by someone who had not read the reasoner or its results; never used for tuning),
``blind2`` (a second blind set, written the same way in a later session, after ``blind`` had been
run several times for its totals; never used for tuning), ``dev2`` (a second development set
of everyday concepts outside the knowledge base, written before it was first measured; read and
used for tuning like ``unseen``), ``dev3`` (a third development set over the domains of the
broadened knowledge base, written before that knowledge and before it was first measured; read and
used for development), ``dev4`` (a fourth development set weighted towards social occasions and
implicit needs, written on 2026-12-14 in round 5 from the writer's judgement before reading the
knowledge base or the reasoner in detail and before it was first measured; read and used for
development), ``dev5`` (a fifth development set weighted towards social occasions and
multi-target instructions, written on 2026-12-15 by a writer who read only the vocabulary and the
file format, before its first run, which is recorded in docs/reasoner.md; read and used for
development after that run), ``dev6`` (a sixth development set over all six kinds, written on
2026-12-25 the same way as ``dev5``, avoiding the concepts of ``blind2``, before its first run,
which is recorded in docs/reasoner.md; read and used for development after that run)."""
HELD_OUT = frozenset({"blind", "blind2"})
"""Sets whose failures are not printed (only their totals), so reading them cannot tune the reasoner;
``--show-held-out-failures`` prints them anyway."""
KINDS = ("implicit", "hierarchical", "social", "multi_target", "description", "count")


class EvalSetError(ValueError):
    """An instruction-set file is malformed (the message names the file and the entry)."""


@dataclass(frozen=True)
class ExpectedTarget:
    """An expected target: canonical ``name``, attributes that must be kept, and ``count``."""

    name: str
    attributes: tuple[str, ...] = ()
    count: int = 1


@dataclass(frozen=True)
class EvalCase:
    """One instruction with its expected targets, kind and optional room hint."""

    instruction: str
    kind: str
    targets: tuple[ExpectedTarget, ...]
    room_hint: str | None = None


def _expected(raw: Any, where: str) -> ExpectedTarget:
    if isinstance(raw, str):
        return ExpectedTarget(raw)
    if (
        isinstance(raw, dict)
        and isinstance(raw.get("name"), str)
        and set(raw) <= {"name", "attributes", "count"}
    ):
        attributes = raw.get("attributes", [])
        count = raw.get("count", 1)
        if (
            isinstance(attributes, list)
            and all(isinstance(a, str) for a in attributes)
            and isinstance(count, int)
        ):
            return ExpectedTarget(raw["name"], tuple(attributes), count)
    raise EvalSetError(f"{where}: a target is a name or {{name, attributes, count}}, got {raw!r}")


def load_cases(path: Path) -> list[EvalCase]:
    """Read an instruction set (``instructions: [{instruction, kind, targets, room_hint?}]``).

    Raises:
        EvalSetError: naming the file, the entry and the problem.
    """
    raw = yaml.safe_load(path.read_text())
    if not isinstance(raw, dict) or not isinstance(raw.get("instructions"), list):
        raise EvalSetError(f"{path}: expected a mapping with an 'instructions' list")
    cases = []
    for index, entry in enumerate(raw["instructions"]):
        where = f"{path}: instructions[{index}]"
        if not isinstance(entry, dict) or not set(entry) <= {"instruction", "kind", "targets", "room_hint"}:
            raise EvalSetError(f"{where}: unknown or missing keys in {entry!r}")
        if entry.get("kind") not in KINDS:
            raise EvalSetError(f"{where}.kind: expected one of {KINDS}, got {entry.get('kind')!r}")
        if not isinstance(entry.get("instruction"), str) or not isinstance(entry.get("targets"), list):
            raise EvalSetError(f"{where}: needs an 'instruction' string and a 'targets' list")
        targets = tuple(_expected(item, f"{where}.targets") for item in entry["targets"])
        cases.append(EvalCase(entry["instruction"], entry["kind"], targets, entry.get("room_hint")))
    return cases


@dataclass(frozen=True)
class CaseResult:
    """The outcome of one instruction."""

    instruction: str
    kind: str
    expected: list[str]
    predicted: list[str]
    correct: bool
    true_positives: int
    problems: list[str]
    room_hint_expected: str | None
    room_hint_predicted: str | None
    latency_ms: float


@dataclass
class SetReport:
    """Accuracy, F1, per-kind breakdown and latency over one instruction set."""

    name: str
    results: list[CaseResult] = field(default_factory=list)

    @property
    def accuracy(self) -> float:
        """Share of instructions whose target set is exactly right (0..1)."""
        return sum(result.correct for result in self.results) / max(1, len(self.results))

    def f1(self) -> dict[str, float]:
        """Micro precision, recall and F1 over canonical target names."""
        tp = sum(result.true_positives for result in self.results)
        predicted = sum(len(result.predicted) for result in self.results)
        expected = sum(len(result.expected) for result in self.results)
        precision = tp / max(1, predicted)
        recall = tp / max(1, expected)
        f1 = 2 * precision * recall / max(1e-12, precision + recall)
        return {"precision": precision, "recall": recall, "f1": f1}

    def per_kind(self) -> dict[str, dict[str, float]]:
        """Kind -> {"n", "accuracy"}."""
        table: dict[str, dict[str, float]] = {}
        for kind in KINDS:
            rows = [result for result in self.results if result.kind == kind]
            if rows:
                table[kind] = {"n": len(rows), "accuracy": sum(r.correct for r in rows) / len(rows)}
        return table

    def room_hint_accuracy(self) -> float | None:
        """Share of room-hinted instructions whose first explore carries that hint, or None if none."""
        rows = [result for result in self.results if result.room_hint_expected is not None]
        if not rows:
            return None
        return sum(r.room_hint_predicted == r.room_hint_expected for r in rows) / len(rows)

    def latency_ms(self) -> dict[str, float]:
        """Median and 95th percentile decomposition latency, milliseconds."""
        values = [result.latency_ms for result in self.results]
        return {
            "median": statistics.median(values),
            "p95": float(np.percentile(values, 95)),
            "max": max(values),
        }

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready summary with every result."""
        return {
            "set": self.name,
            "n": len(self.results),
            "accuracy": self.accuracy,
            **self.f1(),
            "room_hint_accuracy": self.room_hint_accuracy(),
            "per_kind": self.per_kind(),
            "latency_ms": self.latency_ms(),
            "results": [asdict(result) for result in self.results],
        }


def _first_room_hint(plan: Plan) -> str | None:
    return next((task.room_hint for task in plan.subtasks if isinstance(task, ExploreTask)), None)


def score_case(case: EvalCase, plan: Plan, vocabulary: Vocabulary, latency_ms: float) -> CaseResult:
    """Compare ``plan``'s targets with the case's expectation (see the module docstring)."""
    predicted = {vocabulary.canonical(target.name): target for target in plan.targets}
    expected = {vocabulary.canonical(target.name): target for target in case.targets}
    problems: list[str] = []
    missing = sorted(set(expected) - set(predicted))
    extra = sorted(set(predicted) - set(expected))
    if missing:
        problems.append(f"missing {missing}")
    if extra:
        problems.append(f"extra {extra}")
    for name, want in expected.items():
        got = predicted.get(name)
        if got is None:
            continue
        have = {attribute.lower() for attribute in got.attributes}
        lacking = [attribute for attribute in want.attributes if attribute.lower() not in have]
        if lacking:
            problems.append(f"{name}: attributes {lacking} lost (have {sorted(have)})")
        if got.count != want.count:
            problems.append(f"{name}: count {got.count} != {want.count}")
    return CaseResult(
        instruction=case.instruction,
        kind=case.kind,
        expected=sorted(expected),
        predicted=sorted(predicted),
        correct=not problems,
        true_positives=len(set(expected) & set(predicted)),
        problems=problems,
        room_hint_expected=case.room_hint,
        room_hint_predicted=_first_room_hint(plan),
        latency_ms=latency_ms,
    )


class TextCache(Protocol):
    """An embedder's per-text cache that can be copied and put back (see ``evaluate``'s ``repeat``)."""

    def text_cache_state(self) -> Any: ...

    def restore_text_cache(self, state: Any) -> None: ...


def evaluate(
    reasoner: Reasoner,
    cases: list[EvalCase],
    name: str,
    vocabulary: Vocabulary,
    repeat: int = 1,
    cache: TextCache | None = None,
) -> SetReport:
    """Decompose every case on an empty memory and score it; reasoner failures count as wrong.

    With ``repeat`` > 1 and the reasoner's embedding ``cache``, each case is decomposed ``repeat``
    times from the same cache state and its latency is the fastest run: the same work each time,
    with the other load on the machine filtered out. The first run's plan is scored.
    """
    if repeat < 1:
        raise ValueError(f"repeat must be >= 1, got {repeat}")
    report = SetReport(name)
    memory = MemorySummary()
    for case in cases:
        state = cache.text_cache_state() if cache is not None and repeat > 1 else None
        start = time.perf_counter()
        try:
            plan = reasoner.decompose(case.instruction, memory)
            latency = (time.perf_counter() - start) * 1000.0
            if cache is not None and state is not None:
                for _ in range(repeat - 1):
                    cache.restore_text_cache(state)
                    again = time.perf_counter()
                    reasoner.decompose(case.instruction, memory)
                    latency = min(latency, (time.perf_counter() - again) * 1000.0)
        except Exception as error:  # a failing backend is scored, not fatal
            latency = (time.perf_counter() - start) * 1000.0
            # A held-out set's instructions are never printed, not even in a warning.
            if name in HELD_OUT:
                _LOG.warning("decompose failed on a held-out instruction: %s", type(error).__name__)
            else:
                _LOG.warning("decompose failed on %r: %s", case.instruction, error)
            report.results.append(
                CaseResult(case.instruction, case.kind, sorted(t.name for t in case.targets), [], False, 0,
                           [f"reasoner error: {error}"], case.room_hint, None, latency)
            )  # fmt: skip
            continue
        report.results.append(score_case(case, plan, vocabulary, latency))
    return report


def format_report(report: SetReport, show_failures: bool = True) -> str:
    """A human-readable summary: accuracy, F1, per-kind table, latency and (if asked) the failures."""
    f1 = report.f1()
    latency = report.latency_ms()
    room = report.room_hint_accuracy()
    lines = [
        f"[{report.name}] target-set accuracy {report.accuracy:.3f} "
        f"({sum(r.correct for r in report.results)}/{len(report.results)}); "
        f"per-target P {f1['precision']:.3f} R {f1['recall']:.3f} F1 {f1['f1']:.3f}; "
        f"room hint {'n/a' if room is None else f'{room:.3f}'}",
        f"  decomposition latency: median {latency['median']:.1f} ms, p95 {latency['p95']:.1f} ms, "
        f"max {latency['max']:.1f} ms",
    ]
    for kind, row in report.per_kind().items():
        lines.append(f"  {kind:<13} n={int(row['n']):>3}  accuracy {row['accuracy']:.3f}")
    failures = [result for result in report.results if not result.correct]
    if failures and not show_failures:
        lines.append(f"  failures: {len(failures)} (held-out set: not printed)")
    elif failures:
        lines.append("  failures:")
        for result in failures:
            lines.append(f"    - {result.instruction}")
            lines.append(
                f"      expected {result.expected}, got {result.predicted}: {'; '.join(result.problems)}"
            )
    return "\n".join(lines)


def run(set_names: list[str], reasoner: Reasoner | None = None, repeat: int = 1) -> dict[str, SetReport]:
    """Evaluate the embedded reasoner (or ``reasoner``) on the named sets, after one warm-up call.

    ``repeat`` times each decomposition that often from the same embedding cache (the fastest run
    counts) when the reasoner's embedder can copy its cache; otherwise once.
    """
    if reasoner is None:
        from executive.reasoners.embedded import EmbeddedReasoner

        reasoner = EmbeddedReasoner()
    reasoner.decompose("Find an umbrella.", MemorySummary())  # warm-up: first torch call is slow
    vocabulary = default_knowledge().vocabulary
    embedder = getattr(reasoner, "embedder", None)
    cache = embedder if callable(getattr(embedder, "restore_text_cache", None)) else None
    return {
        name: evaluate(reasoner, load_cases(SETS[name]), name, vocabulary, repeat, cache)
        for name in set_names
    }


def main(argv: list[str] | None = None) -> int:
    """Command line entry point; returns the exit status."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    parser = argparse.ArgumentParser(
        prog="python -m executive.reasoner_eval", description=__doc__.split("\n")[0]
    )
    parser.add_argument("--set", choices=[*SETS, "all"], default="all", help="which instruction set(s)")
    parser.add_argument("--json", type=Path, help="also write the full results to this file")
    parser.add_argument(
        "--show-held-out-failures",
        action="store_true",
        help=f"also print the failures of the held-out set(s) {sorted(HELD_OUT)} (spoils them for tuning)",
    )
    parser.add_argument(
        "--repeat",
        type=int,
        default=1,
        help="time each decomposition this many times from the same embedding cache and report the "
        "fastest (filters out other load on the machine; answers are those of the first run)",
    )
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be >= 1")
    logging.basicConfig(level=logging.WARNING)
    names = list(SETS) if args.set == "all" else [args.set]
    reports = run(names, repeat=args.repeat)
    text = [
        format_report(report, show_failures=args.show_held_out_failures or name not in HELD_OUT)
        for name, report in reports.items()
    ]
    sys.stdout.write("\n\n".join(text) + "\n")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(
            json.dumps({name: report.to_json() for name, report in reports.items()}, indent=2)
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
