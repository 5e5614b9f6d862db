"""Record and replay (``vlnav replay RUN_DIR``): re-run a recorded mission with its recorded answers.

Every run folder holds ``run.json`` (the run's :class:`~executive.runner.SimRunConfig`) and
``reasoner_calls.jsonl`` (every task-planner call, in the order it was asked, with its answer).
A replay runs the same configuration again with a :class:`ReplayReasoner` that answers each call
with the recorded answer, so the mission is reproduced without the model that answered it (a
remote server, a GGUF file) and a field failure becomes a regression test: the replayed episode
record must equal the original, field for field, except the wall-clock ones
(:data:`WALL_CLOCK_FIELDS`).

The simulation itself is deterministic for a seed (sim time, seeded detector noise), and answers
are applied a fixed simulated latency after each call whatever the backend's speed, so the only
thing a replay has to supply is the answers. A recorded invalid answer is replayed as the same
validation error, so the planner's retries and fallbacks happen exactly as they did. A call that
asks something else than the recording holds (another call kind, other candidates to verify)
means the run diverged: the replay fails loudly with :class:`ReplayMismatchError`.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import threading
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from executive.episode import EpisodeRecord
from executive.keep_out import KeepOutZone
from executive.plan import MemorySummary, Plan, SubtaskEvent, Target
from executive.reasoners.protocol import Candidate, ReasonerError, Verification
from executive.runner import VIZ_MODES, RunHooks, SimRunConfig, run_in_simulation

log = logging.getLogger(__name__)

WALL_CLOCK_FIELDS = ("wall_s", "extra.tick_overruns")
"""Record fields that measure wall-clock time (ticks over their wall budget), not the mission."""

RUN_CONFIG = "run.json"
REASONER_CALLS = "reasoner_calls.jsonl"
EPISODE = "episode.json"


class ReplayError(ValueError):
    """A run folder that cannot be replayed (missing or malformed ``run.json`` / call records)."""


class ReplayMismatchError(RuntimeError):
    """The replayed mission asked the reasoner something the recording does not hold."""


class ReplayReasoner:
    """A ``Reasoner`` that answers every call with the next recorded answer (see the module docstring).

    Args:
        calls: the recorded call records, in order (``TaskPlanner.calls`` / ``reasoner_calls.jsonl``).

    Attributes:
        mismatch: the first divergence found (also raised as :class:`ReplayMismatchError`).
        extra_calls: calls asked after the recording ran out (only harmless once the mission is
            over: an answer the original run never waited for).
    """

    def __init__(self, calls: Sequence[Mapping[str, Any]]) -> None:
        self._calls = list(calls)
        self._next = 0
        self._lock = threading.Lock()
        self.mismatch: str | None = None
        self.extra_calls = 0

    @classmethod
    def from_file(cls, path: Path) -> ReplayReasoner:
        """The recording in ``reasoner_calls.jsonl``.

        Raises:
            ReplayError: the file is missing or a line is not a call record.
        """
        return cls(read_calls(path))

    @property
    def remaining(self) -> int:
        """Recorded calls not asked (yet)."""
        with self._lock:
            return len(self._calls) - self._next

    # -- the Reasoner protocol ----------------------------------------------------------------------

    def decompose(self, instruction: str, memory: MemorySummary, *, feedback: str | None = None) -> Plan:
        """The recorded plan of the next ``decompose`` call."""
        record = self._take("decompose", lambda r: _expect(r, "instruction", instruction))
        return Plan.model_validate_json(json.dumps(record["answer"]))

    def replan(
        self,
        instruction: str,
        plan: Plan,
        memory: MemorySummary,
        event: SubtaskEvent,
        *,
        feedback: str | None = None,
    ) -> Plan:
        """The recorded plan of the next ``replan`` call."""
        record = self._take("replan", lambda r: _expect(r, "instruction", instruction))
        return Plan.model_validate_json(json.dumps(record["answer"]))

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """The recorded verification of the next ``verify`` call (same target, same candidates)."""
        ids = sorted(c.node_id for c in candidates)

        def check(record: Mapping[str, Any]) -> str | None:
            inputs = record.get("inputs", {})
            recorded_target = inputs.get("target", {}).get("name")
            if recorded_target != target.name:
                return f"target {target.name!r}, recorded {recorded_target!r}"
            recorded_ids = sorted(c.get("node_id") for c in inputs.get("candidates", []))
            if recorded_ids != ids:
                return f"candidates {ids}, recorded {recorded_ids}"
            return None

        record = self._take("verify", check)
        return Verification.model_validate_json(json.dumps(record["answer"]))

    def label_room(self, object_labels: list[str]) -> str:
        """The recorded label of the next ``label_room`` call."""
        record = self._take("label_room", lambda r: _expect(r, "object_labels", list(object_labels)))
        return str(record["answer"])

    # -- internals ----------------------------------------------------------------------------------

    def _take(self, call: str, check: Callable[[Mapping[str, Any]], str | None]) -> Mapping[str, Any]:
        """The next record, which must be a ``call``; a recorded invalid answer is raised again."""
        with self._lock:
            if self.mismatch is not None:
                raise ReplayMismatchError(self.mismatch)
            if self._next >= len(self._calls):
                self.extra_calls += 1
                raise ReasonerError(f"replay: the recording holds no more calls (asked {call})")
            index = self._next
            record = self._calls[index]
            recorded = record.get("call")
            problem = None if recorded == call else f"asked {call}, recorded {recorded}"
            problem = problem or check(record)
            if problem is not None:
                self.mismatch = f"reasoner call {index}: {problem}"
                log.error("replay diverged: %s", self.mismatch)
                raise ReplayMismatchError(self.mismatch)
            self._next += 1
        if record.get("answer") is None:
            # An invalid answer: the planner sees the same validation error and re-asks the same way.
            raise ReasonerError(str(record.get("error") or "recorded invalid answer"))
        return record


def _expect(record: Mapping[str, Any], key: str, value: object) -> str | None:
    recorded = record.get("inputs", {}).get(key)
    return None if recorded == value else f"{key} {value!r}, recorded {recorded!r}"


@dataclass
class ReplayResult:
    """What a replay found.

    Attributes:
        run_dir: the original run folder.
        replay_dir: the replay's run folder.
        original: the original ``episode.json``.
        replayed: the replayed record.
        differences: ``field: original -> replayed`` for every field that differs (wall-clock
            fields ignored); empty when the replay reproduced the run.
        unused_calls: recorded calls the replay never asked.
        extra_calls: calls asked beyond the recording (after the mission ended).
    """

    run_dir: Path
    replay_dir: Path
    original: dict[str, Any]
    replayed: EpisodeRecord
    differences: list[str] = field(default_factory=list)
    unused_calls: int = 0
    extra_calls: int = 0

    @property
    def identical(self) -> bool:
        """Whether the replayed record equals the original (wall-clock fields aside)."""
        return not self.differences


def read_calls(path: Path) -> list[dict[str, Any]]:
    """The call records of a ``reasoner_calls.jsonl``.

    Raises:
        ReplayError: the file is missing or a line is not a JSON call record.
    """
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise ReplayError(f"{path}: cannot read the reasoner calls: {exc.strerror or exc}") from exc
    calls = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as exc:
            raise ReplayError(f"{path}:{number}: not JSON: {exc.msg}") from exc
        if not isinstance(record, dict) or "call" not in record or "answer" not in record:
            raise ReplayError(f"{path}:{number}: not a reasoner call record (needs call and answer)")
        calls.append(record)
    return calls


def load_run_config(run_dir: Path) -> SimRunConfig:
    """The :class:`SimRunConfig` a run folder's ``run.json`` records.

    Raises:
        ReplayError: no ``run.json``, not JSON, unknown fields, or values the config rejects.
    """
    path = run_dir / RUN_CONFIG
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ReplayError(f"{path}: cannot read the run's configuration: {exc.strerror or exc}") from exc
    except json.JSONDecodeError as exc:
        raise ReplayError(f"{path}: not JSON: {exc.msg}") from exc
    if not isinstance(data, dict):
        raise ReplayError(f"{path}: must hold a JSON object")
    known = {f.name for f in dataclasses.fields(SimRunConfig)}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ReplayError(f"{path}: unknown fields {unknown} (recorded by another version of vlnav?)")
    try:
        return SimRunConfig(**_config_values(data))
    except (TypeError, ValueError) as exc:
        raise ReplayError(f"{path}: {exc}") from exc


def _config_values(data: dict[str, Any]) -> dict[str, Any]:
    """JSON values back into the config's types (tuples, paths, zones)."""
    values = dict(data)
    if "targets" in values:
        values["targets"] = tuple(values["targets"])
    if values.get("start") is not None:
        values["start"] = tuple(values["start"])
    if values.get("out") is not None:
        values["out"] = Path(values["out"])
    if "target_budgets_s" in values:
        values["target_budgets_s"] = tuple((str(n), float(s)) for n, s in values["target_budgets_s"])
    if "keep_out" in values:
        values["keep_out"] = tuple(
            KeepOutZone(z["name"], tuple((float(x), float(y)) for x, y in z["polygon"]))
            for z in values["keep_out"]
        )
    return values


def record_differences(
    original: Mapping[str, Any], replayed: Mapping[str, Any], ignore: Sequence[str] = WALL_CLOCK_FIELDS
) -> list[str]:
    """``path: a -> b`` for every field that differs between two records (nested ``extra`` too)."""
    out: list[str] = []

    def walk(a: object, b: object, path: str) -> None:
        if path in ignore:
            return
        if isinstance(a, dict) and isinstance(b, dict):
            for key in sorted(set(a) | set(b), key=str):
                sub = f"{path}.{key}" if path else str(key)
                if key not in a or key not in b:
                    if sub not in ignore:
                        out.append(f"{sub}: {a.get(key, '<missing>')!r} -> {b.get(key, '<missing>')!r}")
                    continue
                walk(a[key], b[key], sub)
        elif a != b:
            out.append(f"{path}: {a!r} -> {b!r}")

    walk(dict(original), dict(replayed), "")
    return out


def default_replay_dir(run_dir: Path) -> Path:
    """``<run_dir>-replay`` beside the original, made unique with a suffix if it exists."""
    candidate = run_dir.parent / f"{run_dir.name}-replay"
    n = 1
    while candidate.exists():
        candidate = run_dir.parent / f"{run_dir.name}-replay-{n}"
        n += 1
    return candidate


def replay_run(run_dir: Path, out: Path | None = None, viz: str = "none") -> ReplayResult:
    """Re-run the mission recorded in ``run_dir`` with its recorded reasoner answers.

    Args:
        run_dir: a run folder (``run.json``, ``reasoner_calls.jsonl``, ``episode.json``).
        out: the replay's run folder (default :func:`default_replay_dir`).
        viz: ``none``, ``rerun`` or ``terminal`` for the replay (it does not change the record).

    Returns:
        The comparison of the two records.

    Raises:
        ReplayError: the run folder is incomplete or malformed.
        ReplayMismatchError: the replay asked the reasoner something the recording does not hold.
    """
    config = load_run_config(run_dir)
    reasoner = ReplayReasoner.from_file(run_dir / REASONER_CALLS)
    try:
        original = json.loads((run_dir / EPISODE).read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise ReplayError(f"{run_dir / EPISODE}: cannot read the original record: {exc}") from exc
    replay_dir = out or default_replay_dir(run_dir)
    config = dataclasses.replace(config, out=replay_dir, viz=viz)
    output = run_in_simulation(config, RunHooks(reasoner=reasoner))
    if reasoner.mismatch is not None:
        raise ReplayMismatchError(f"{run_dir}: the replay diverged from the recording: {reasoner.mismatch}")
    replayed = output.record
    result = ReplayResult(
        run_dir=run_dir,
        replay_dir=replay_dir,
        original=original,
        replayed=replayed,
        differences=record_differences(original, replayed.to_json()),
        unused_calls=reasoner.remaining,
        extra_calls=reasoner.extra_calls,
    )
    if result.unused_calls:
        log.warning("%s: %d recorded reasoner calls were never asked", run_dir, result.unused_calls)
    return result


# ---------------------------------------------------------------------------------- the command


def add_replay_command(sub: argparse._SubParsersAction) -> Callable[[argparse.Namespace], int]:  # type: ignore[type-arg]
    """Add ``vlnav replay RUN_DIR`` to the ``vlnav`` parser; returns its handler."""
    cmd = sub.add_parser("replay", help="re-run a recorded mission with its recorded reasoner answers")
    cmd.add_argument("run_dir", type=Path, help="the run folder to replay")
    cmd.add_argument(
        "--out", type=Path, default=None, help="the replay's run folder (default RUN_DIR-replay)"
    )
    cmd.add_argument("--viz", default="none", choices=list(VIZ_MODES))
    return cmd_replay


def cmd_replay(args: argparse.Namespace) -> int:
    """``vlnav replay``: 0 when the record is reproduced, 1 when it differs or diverged, 2 bad folder."""
    try:
        result = replay_run(args.run_dir, args.out, args.viz)
    except ReplayMismatchError as exc:
        print(f"vlnav replay: {exc}")
        return 1
    record = result.replayed
    print(
        f"replayed {args.run_dir} -> {result.replay_dir}: {record.extra.get('outcome')} "
        f"in {record.time_s:.1f} s simulated, {record.reasoner_calls} recorded answers replayed"
    )
    if result.identical:
        print("identical: the replayed episode record equals the original (wall-clock fields aside)")
        return 0
    print(f"DIFFERENT: {len(result.differences)} fields differ from the original record:")
    for line in result.differences:
        print(f"  {line}")
    return 1


__all__ = [
    "WALL_CLOCK_FIELDS",
    "ReplayError",
    "ReplayMismatchError",
    "ReplayReasoner",
    "ReplayResult",
    "add_replay_command",
    "cmd_replay",
    "load_run_config",
    "read_calls",
    "record_differences",
    "replay_run",
]
