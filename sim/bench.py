"""The benchmark runner: suites x methods x trials, in parallel worker processes (or on Ray), resumable.

Every finished episode is appended at once to ``OUT/episodes.jsonl`` (one EPISODE record per line,
flushed and fsynced), so an interrupted run started again with the same arguments skips what is
done and runs only the rest: no episode is lost or repeated (the key is suite, episode, method,
trial). The seed of an episode depends on (base seed, suite, episode, trial) only, so every method
meets the same seeded world. At the end the runner writes ``results.json`` (DESIGN.md schema),
``summary.md`` and ``summary.png``.

``run_episode(spec, method, trial, seed) -> dict`` runs one episode and returns its EPISODE
record; it must be picklable (a module-level function) because it is sent to the workers.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import math
import multiprocessing
import os
import sys
import time
import traceback
from collections import deque
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from executive.episode import exception_cause
from sim.summary import failure_breakdown, summarise, summarise_suites, write_summary_md, write_summary_png
from sim.tasks import EpisodeSpec, Suite, load_suite

KNOWN_METHODS: tuple[str, ...] = (
    "vlnav", "vlnav-no-ibtp", "vlnav-no-curiosity", "vlfm", "frontier", "oracle",
)
"""The method names of DESIGN.md."""

EPISODE_FIELDS: tuple[str, ...] = (
    "suite", "episode", "scene", "method", "trial", "seed", "success", "targets_total", "targets_found",
    "false_reports", "path_length_m", "shortest_path_m", "spl", "time_s", "time_limit_s", "mtur",
    "failure_cause", "reasoner_calls", "wall_s",
)
"""The fields of a DESIGN.md EPISODE record, in schema order."""

JOURNAL_NAME = "episodes.jsonl"
RESULTS_NAME = "results.json"
SUMMARY_MD_NAME = "summary.md"
SUMMARY_PNG_NAME = "summary.png"

RUN_EPISODE_CAUSE = exception_cause("bench/run_episode")
"""Failure cause of an episode whose ``run_episode`` raised or returned something unusable."""
WORKER_CRASH_CAUSE = exception_cause("bench/worker_crashed")
"""Failure cause of an episode whose worker process died (a crash in native code, ``os._exit``)."""

INTERRUPT_GRACE_S = 5.0
"""After an interrupt, how long (wall seconds) episodes already running may still finish and be kept."""

RunEpisode = Callable[[EpisodeSpec, str, int, int], dict[str, Any]]
EpisodeKey = tuple[str, str, str, int]

_log = logging.getLogger(__name__)


class BenchError(RuntimeError):
    """A benchmark that cannot run as asked (bad arguments, an output folder of another run, no Ray)."""


@dataclass(frozen=True)
class Job:
    """One cell of the grid: an episode, a method, a trial and its seed."""

    spec: EpisodeSpec
    method: str
    trial: int
    seed: int

    @property
    def key(self) -> EpisodeKey:
        """``(suite, episode, method, trial)``: what the journal is deduplicated on."""
        return (self.spec.suite, self.spec.episode_id, self.method, self.trial)


@dataclass(frozen=True)
class BenchRun:
    """What :func:`run_benchmark` did.

    Attributes:
        results: the results.json mapping.
        out_dir: the output folder.
        episodes_run: episodes run by this call.
        episodes_resumed: episodes found already done in the journal and skipped.
    """

    results: dict[str, Any]
    out_dir: Path
    episodes_run: int
    episodes_resumed: int

    @property
    def results_path(self) -> Path:
        """``OUT/results.json``."""
        return self.out_dir / RESULTS_NAME


def episode_seed(base_seed: int, suite: str, episode_id: str, trial: int) -> int:
    """The seed of one (episode, trial): stable across processes, machines and methods (31 bits)."""
    digest = hashlib.sha256(f"{base_seed}|{suite}|{episode_id}|{trial}".encode()).digest()
    return int.from_bytes(digest[:4], "big") & 0x7FFF_FFFF


def build_jobs(suites: Sequence[Suite], methods: Sequence[str], trials: int, seed: int) -> list[Job]:
    """The grid in run order: trial, then suite and episode in file order, then method.

    Trial-major order means an interrupted or partial run already holds whole trials for every
    method rather than every trial of the first methods.
    """
    return [
        Job(spec, method, trial, episode_seed(seed, spec.suite, spec.episode_id, trial))
        for trial in range(trials)
        for suite in suites
        for spec in suite.episodes
        for method in methods
    ]


def run_benchmark(
    suites: Sequence[str | Path | Suite],
    methods: Sequence[str],
    trials: int,
    workers: int,
    out_dir: Path,
    seed: int,
    run_episode: RunEpisode,
    progress: bool = True,
    ray_address: str | None = None,
) -> BenchRun:
    """Run (or resume) the benchmark grid and write results.json, summary.md and summary.png.

    Args:
        suites: suite names, suite files or loaded suites.
        methods: method names (any string ``run_episode`` understands).
        trials: trials per episode and method (>= 1).
        workers: worker processes (spawn context); 0 runs the episodes in this process.
        out_dir: the output folder (created); a journal already there is resumed.
        seed: the base seed the per-(episode, trial) seeds derive from.
        run_episode: picklable ``(spec, method, trial, seed) -> EPISODE dict``.
        progress: show a tqdm progress bar on stderr.
        ray_address: run the episodes as Ray tasks on this cluster (``"local"`` starts one here,
            ``"auto"`` joins a running one) instead of worker processes.

    Returns:
        The :class:`BenchRun`.

    Raises:
        BenchError: bad arguments, a journal of a run with other seeds, or Ray asked for but missing.
        SuiteError: a suite that does not load.
        KeyboardInterrupt: the run was interrupted; what finished is in the journal, run again to resume.
    """
    loaded = [s if isinstance(s, Suite) else load_suite(s) for s in suites]
    _check_arguments(loaded, methods, trials, workers)
    out_dir.mkdir(parents=True, exist_ok=True)
    jobs = build_jobs(loaded, methods, trials, seed)
    journal = out_dir / JOURNAL_NAME
    done = _read_journal(journal)
    _check_seeds(jobs, done, journal)
    keys = {job.key for job in jobs}
    resumed = sum(1 for key in done if key in keys)
    pending = [job for job in jobs if job.key not in done]
    if resumed:
        _log.info("resuming %s: %d of %d episodes already done", out_dir, resumed, len(jobs))
    bar = _progress_bar(len(jobs), resumed, progress)
    successes = sum(1 for key, record in done.items() if key in keys and record.get("success"))
    ran = 0

    with journal.open("a", encoding="utf-8") as sink:

        def on_record(record: dict[str, Any]) -> None:
            nonlocal ran, successes
            _append(sink, record)
            done[_record_key(record)] = record
            ran += 1
            successes += bool(record.get("success"))
            if bar is not None:
                bar.update(1)
                bar.set_postfix_str(f"{successes}/{resumed + ran} succeeded")

        try:
            if ray_address is not None:
                _run_on_ray(pending, run_episode, ray_address, on_record)
            elif workers == 0:
                for job in pending:
                    on_record(_execute(job, run_episode))
            else:
                _run_in_processes(pending, run_episode, workers, on_record)
        finally:
            if bar is not None:
                bar.close()

    results = build_results(loaded, methods, trials, seed, jobs, done)
    write_outputs(results, out_dir)
    return BenchRun(results=results, out_dir=out_dir, episodes_run=ran, episodes_resumed=resumed)


def build_results(
    suites: Sequence[Suite],
    methods: Sequence[str],
    trials: int,
    seed: int,
    jobs: Sequence[Job],
    records: dict[EpisodeKey, dict[str, Any]],
) -> dict[str, Any]:
    """The results.json mapping of the grid ``jobs`` from the finished ``records`` (grid order).

    Besides the DESIGN.md keys (suites, methods, episodes, summary) it carries ``suite_summary``
    ``{METHOD: {SUITE: {sr, spl, mtur, n}}}``, ``failure_causes`` ``{METHOD: {cause: n}}`` and ``run``.
    """
    episodes = [records[job.key] for job in jobs if job.key in records]
    suite_names = [suite.name for suite in suites]
    return {
        "suites": suite_names,
        "methods": list(methods),
        "episodes": episodes,
        "summary": summarise(episodes, methods),
        "suite_summary": summarise_suites(episodes, methods, suite_names),
        "failure_causes": failure_breakdown(episodes, methods),
        "run": {
            "trials": trials,
            "seed": seed,
            "episodes_expected": len(jobs),
            "suite_files": [suite.source for suite in suites],
        },
    }


def write_outputs(results: dict[str, Any], out_dir: Path) -> None:
    """Write ``results.json`` (atomically), ``summary.md`` and ``summary.png`` into ``out_dir``."""
    target = out_dir / RESULTS_NAME
    tmp = target.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(results, indent=1) + "\n", encoding="utf-8")
    os.replace(tmp, target)
    write_summary_md(results, out_dir / SUMMARY_MD_NAME)
    write_summary_png(results, out_dir / SUMMARY_PNG_NAME)


def failed_record(job: Job, cause: str, error: str, wall_s: float = 0.0) -> dict[str, Any]:
    """The EPISODE record of an episode that produced no record of its own (it raised, or crashed)."""
    spec = job.spec
    return {
        "suite": spec.suite, "episode": spec.episode_id, "scene": spec.scene_name, "method": job.method,
        "trial": job.trial, "seed": job.seed, "success": False, "targets_total": len(spec.targets),
        "targets_found": 0, "false_reports": 0, "path_length_m": 0.0, "shortest_path_m": None, "spl": 0.0,
        "time_s": 0.0, "time_limit_s": spec.time_limit_s, "mtur": 1.0, "failure_cause": cause,
        "reasoner_calls": 0, "wall_s": round(wall_s, 3), "extra": {"error": error},
    }


# ---------------------------------------------------------------------------------------------
# One episode (runs in a worker)
# ---------------------------------------------------------------------------------------------

_worker_run_episode: RunEpisode | None = None


def _init_worker(run_episode: RunEpisode) -> None:
    # Sent once per worker process instead of once per job.
    global _worker_run_episode
    _worker_run_episode = run_episode


def _execute_in_worker(job: Job) -> dict[str, Any]:
    if _worker_run_episode is None:  # pragma: no cover - the initializer always ran
        raise BenchError("worker started without a run_episode")
    return _execute(job, _worker_run_episode)


def _execute(job: Job, run_episode: RunEpisode) -> dict[str, Any]:
    """Run one job; an exception becomes a failed record (KeyboardInterrupt still interrupts)."""
    t0 = time.perf_counter()
    try:
        record = run_episode(job.spec, job.method, job.trial, job.seed)
    except Exception as exc:
        _log.warning("%s: run_episode raised %s: %s", job.key, type(exc).__name__, exc)
        error = f"{type(exc).__name__}: {exc}\n" + "".join(traceback.format_exc(limit=-8))
        return failed_record(job, RUN_EPISODE_CAUSE, error, time.perf_counter() - t0)
    return _checked_record(job, record, time.perf_counter() - t0)


def _checked_record(job: Job, record: object, wall_s: float) -> dict[str, Any]:
    """``record`` made JSON-safe and checked against the job; a failed record if it is not usable."""
    if not isinstance(record, dict):
        return failed_record(job, RUN_EPISODE_CAUSE, f"run_episode returned {type(record).__name__}", wall_s)
    record = dict(record)
    record.setdefault("scene", job.spec.scene_name)
    record.setdefault("time_limit_s", job.spec.time_limit_s)
    record.setdefault("wall_s", round(wall_s, 3))
    expected = {"suite": job.spec.suite, "episode": job.spec.episode_id, "method": job.method,
                "trial": job.trial, "seed": job.seed}
    for name, value in expected.items():
        record.setdefault(name, value)
        if record[name] != value:
            reason = f"the record's {name} is {record[name]!r}, the job's {value!r}"
            return failed_record(job, RUN_EPISODE_CAUSE, reason, wall_s)
    missing = [name for name in EPISODE_FIELDS if name not in record]
    if missing:
        return failed_record(job, RUN_EPISODE_CAUSE, f"the record lacks {', '.join(missing)}", wall_s)
    return _jsonable(record)


def _jsonable(value: Any) -> Any:
    """``value`` with numpy scalars as Python numbers, tuples as lists and NaN/inf as None."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if hasattr(value, "item") and callable(value.item) and not isinstance(value, str | bytes):
        try:
            value = value.item()  # numpy scalar
        except (TypeError, ValueError):
            return str(value)
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if value is None or isinstance(value, bool | int | float | str):
        return value
    return str(value)


# ---------------------------------------------------------------------------------------------
# Back ends
# ---------------------------------------------------------------------------------------------


def _run_in_processes(
    pending: Sequence[Job], run_episode: RunEpisode, workers: int, on_record: Callable[[dict[str, Any]], None]
) -> None:
    """Run ``pending`` on ``workers`` spawned processes, at most one job per worker in flight.

    Keeping no more jobs in flight than workers means that when a worker process dies, the jobs
    in flight are the only suspects; they are rerun one at a time so that the one that crashes
    alone is recorded as crashed and the others complete.
    """
    context = multiprocessing.get_context("spawn")
    queue: deque[Job] = deque(pending)
    suspects: deque[Job] = deque()
    while queue or suspects:
        pool = ProcessPoolExecutor(
            max_workers=workers, mp_context=context, initializer=_init_worker, initargs=(run_episode,)
        )
        in_flight: dict[Future[dict[str, Any]], Job] = {}
        broken = False
        try:
            while (queue or suspects or in_flight) and not broken:
                limit = 1 if suspects else workers
                while len(in_flight) < limit and (suspects or queue):
                    job = suspects.popleft() if suspects else queue.popleft()
                    in_flight[pool.submit(_execute_in_worker, job)] = job
                finished, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                crashed: list[Job] = []
                for future in finished:
                    job = in_flight.pop(future)
                    try:
                        on_record(future.result())
                    except BrokenProcessPool:
                        crashed.append(job)
                    except KeyboardInterrupt:
                        raise
                    except BaseException as exc:  # e.g. SystemExit in run_episode, an unpicklable result
                        on_record(failed_record(job, RUN_EPISODE_CAUSE, f"{type(exc).__name__}: {exc}"))
                if crashed:
                    broken = True
                    crashed += list(in_flight.values())  # the pool is gone: the rest never finish
                    in_flight.clear()
                    if len(crashed) == 1:
                        _log.warning("%s: the worker process died", crashed[0].key)
                        on_record(failed_record(crashed[0], WORKER_CRASH_CAUSE, "the worker process died"))
                    else:
                        suspects.extendleft(reversed(crashed))
        except KeyboardInterrupt:
            _finish_after_interrupt(in_flight, on_record)
            _terminate(pool)
            raise
        pool.shutdown(wait=not broken, cancel_futures=True)
        if broken:
            _terminate(pool)


def _finish_after_interrupt(
    in_flight: dict[Future[dict[str, Any]], Job], on_record: Callable[[dict[str, Any]], None]
) -> None:
    """Keep what the running episodes finish within the grace period; drop the rest (they rerun)."""
    if not in_flight:
        return
    finished, _ = wait(in_flight, timeout=INTERRUPT_GRACE_S)
    for future in finished:
        try:
            record = future.result()
        except BaseException:  # interrupted or crashed too: it reruns on resume
            continue
        on_record(record)


def _terminate(pool: ProcessPoolExecutor) -> None:
    # The executor has no public way to stop running workers before Python 3.14.
    processes = getattr(pool, "_processes", None) or {}
    for process in list(processes.values()):
        if process.is_alive():
            process.terminate()
    pool.shutdown(wait=False, cancel_futures=True)


def _run_on_ray(
    pending: Sequence[Job], run_episode: RunEpisode, address: str, on_record: Callable[[dict[str, Any]], None]
) -> None:
    """Run ``pending`` as Ray tasks on the cluster at ``address``, recording each as it finishes."""
    try:
        import ray
    except ImportError as exc:
        raise BenchError(
            "--ray needs the 'ray' package, which is not installed (pip install 'ray>=2.9,<3'); "
            "run without --ray to use local worker processes"
        ) from exc
    ray.init(address=address, ignore_reinit_error=True, log_to_driver=False)
    remote = ray.remote(max_retries=0)(_execute)
    capacity = max(1, int(ray.cluster_resources().get("CPU", 1)))
    run_ref = ray.put(run_episode)
    queue: deque[Job] = deque(pending)
    in_flight: dict[Any, Job] = {}
    try:
        while queue or in_flight:
            while queue and len(in_flight) < 2 * capacity:  # a little slack keeps every CPU busy
                job = queue.popleft()
                in_flight[remote.remote(job, run_ref)] = job
            ready, _ = ray.wait(list(in_flight), num_returns=1)
            for ref in ready:
                job = in_flight.pop(ref)
                try:
                    on_record(ray.get(ref))
                except ray.exceptions.RayTaskError as exc:
                    if isinstance(getattr(exc, "cause", None), KeyboardInterrupt):
                        raise KeyboardInterrupt from exc
                    on_record(failed_record(job, RUN_EPISODE_CAUSE, str(exc)))
                except ray.exceptions.RayError as exc:  # the worker died, the node went away...
                    on_record(failed_record(job, WORKER_CRASH_CAUSE, f"{type(exc).__name__}: {exc}"))
    except KeyboardInterrupt:
        for ref in in_flight:
            ray.cancel(ref, force=True)
        raise


# ---------------------------------------------------------------------------------------------
# Journal
# ---------------------------------------------------------------------------------------------


def _record_key(record: dict[str, Any]) -> EpisodeKey:
    return (str(record["suite"]), str(record["episode"]), str(record["method"]), int(record["trial"]))


def _append(sink: Any, record: dict[str, Any]) -> None:
    sink.write(json.dumps(record, allow_nan=False) + "\n")
    sink.flush()
    os.fsync(sink.fileno())  # on disk before the next episode counts as started


def _read_journal(path: Path) -> dict[EpisodeKey, dict[str, Any]]:
    """The records already in the journal, first one per key.

    A line that does not parse (the tail of a write cut short by a crash) or repeats a key is
    dropped, and the journal is rewritten without it so that appends start on a clean line.
    """
    if not path.exists():
        return {}
    records: dict[EpisodeKey, dict[str, Any]] = {}
    dropped = 0
    text = path.read_text(encoding="utf-8")
    for line in text.splitlines():
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            key = _record_key(record)
        except (ValueError, KeyError, TypeError):
            dropped += 1
            continue
        if key in records:
            dropped += 1
            continue
        records[key] = record
    if dropped or (text and not text.endswith("\n")):
        _log.warning("%s: dropped %d unreadable or repeated line(s)", path, dropped)
        tmp = path.with_suffix(".jsonl.tmp")
        tmp.write_text("".join(json.dumps(r) + "\n" for r in records.values()), encoding="utf-8")
        os.replace(tmp, path)
    return records


def _check_seeds(jobs: Sequence[Job], done: dict[EpisodeKey, dict[str, Any]], journal: Path) -> None:
    for job in jobs:
        record = done.get(job.key)
        if record is not None and record.get("seed") != job.seed:
            raise BenchError(
                f"{journal} holds {job.key} with seed {record.get('seed')}, this run gives it {job.seed}: "
                "it belongs to a run with another --seed; use another --out folder"
            )


def _check_arguments(suites: Sequence[Suite], methods: Sequence[str], trials: int, workers: int) -> None:
    if not suites:
        raise BenchError("no suite given")
    names = [suite.name for suite in suites]
    if len(set(names)) != len(names):
        raise BenchError(f"a suite is given twice: {', '.join(names)}")
    if not methods:
        raise BenchError("no method given")
    if len(set(methods)) != len(methods):
        raise BenchError(f"a method is given twice: {', '.join(methods)}")
    if trials < 1:
        raise BenchError(f"trials must be >= 1, got {trials}")
    if workers < 0:
        raise BenchError(f"workers must be >= 0, got {workers}")


def _progress_bar(total: int, initial: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(
        total=total, initial=initial, desc="bench", unit="episode", file=sys.stderr, dynamic_ncols=True
    )


# ---------------------------------------------------------------------------------------------
# CLI: vlnav bench
# ---------------------------------------------------------------------------------------------


def add_bench_command(
    subparsers: argparse._SubParsersAction,  # type: ignore[type-arg]
    *,
    run_episode: RunEpisode | None = None,
) -> Callable[[argparse.Namespace], int]:
    """Add ``vlnav bench`` to ``subparsers`` and return its handler.

    ``vlnav bench SUITE [SUITE ...] --methods LIST --trials N --workers N --out DIR [--seed N]
    [--ray ADDRESS]``. The handler returns the exit status: 0 done, 2 bad arguments, 130
    interrupted (run the same command again to resume).

    Args:
        subparsers: the ``vlnav`` sub-command parsers.
        run_episode: the episode runner to use; by default ``executive.episodes.run_episode``,
            imported when the command runs.
    """
    parser = subparsers.add_parser(
        "bench", help="run benchmark suites (SR, SPL, MTUR)",
        description="Run every episode of the suites with every method, resumably, in parallel.",
    )
    parser.add_argument("suites", nargs="+", metavar="SUITE", help="built-in suite name or suite file (YAML)")
    parser.add_argument("--methods", default=",".join(KNOWN_METHODS),
                        help=f"comma-separated methods (default: all of {', '.join(KNOWN_METHODS)})")
    parser.add_argument("--trials", type=_count(1), default=3, help="trials per episode and method")
    parser.add_argument("--workers", type=_count(0), default=2, help="worker processes (0: in this process)")
    parser.add_argument("--out", type=Path, required=True, help="output folder (an interrupted run resumes)")
    parser.add_argument("--seed", type=int, default=0, help="base seed of the per-episode seeds")
    parser.add_argument("--ray", default=None, metavar="ADDRESS",
                        help="run on a Ray cluster ('auto', 'local' or ray://HOST:PORT)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")

    def handle(args: argparse.Namespace) -> int:
        methods = [m.strip() for m in args.methods.split(",") if m.strip()]
        unknown = [m for m in methods if m not in KNOWN_METHODS]
        if unknown or not methods:
            print(f"vlnav bench: unknown method(s) {', '.join(unknown) or '(none given)'}; "
                  f"known: {', '.join(KNOWN_METHODS)}", file=sys.stderr)
            return 2
        try:
            runner = run_episode or _default_run_episode()
        except ImportError as exc:
            print(f"vlnav bench: no episode runner available ({exc})", file=sys.stderr)
            return 2
        # One BLAS/OpenMP thread per worker: the workers already use every core.
        os.environ.setdefault("OMP_NUM_THREADS", "1")
        try:
            run = run_benchmark(
                args.suites, methods, args.trials, args.workers, args.out, args.seed, runner,
                progress=not args.no_progress, ray_address=args.ray,
            )
        except KeyboardInterrupt:
            print(f"\nvlnav bench: interrupted; finished episodes are in {args.out / JOURNAL_NAME}. "
                  "Run the same command again to resume.", file=sys.stderr)
            return 130
        except (BenchError, ValueError) as exc:  # SuiteError is a ValueError
            print(f"vlnav bench: {exc}", file=sys.stderr)
            return 2
        print(f"{len(run.results['episodes'])} episodes ({run.episodes_run} run now, "
              f"{run.episodes_resumed} resumed) -> {run.results_path}, {args.out / SUMMARY_MD_NAME}, "
              f"{args.out / SUMMARY_PNG_NAME}")
        return 0

    return handle


def _default_run_episode() -> RunEpisode:
    # Imported late: the executive sits above sim in the dependency order.
    from executive.episodes import run_episode  # type: ignore[import-not-found,unused-ignore]

    runner: RunEpisode = run_episode
    return runner


def _count(minimum: int) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from exc
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {value}")
        return value

    return parse


__all__ = [
    "EPISODE_FIELDS",
    "KNOWN_METHODS",
    "RUN_EPISODE_CAUSE",
    "WORKER_CRASH_CAUSE",
    "BenchError",
    "BenchRun",
    "Job",
    "add_bench_command",
    "build_jobs",
    "build_results",
    "episode_seed",
    "failed_record",
    "run_benchmark",
    "write_outputs",
]
