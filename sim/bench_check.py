"""Check a finished benchmark run folder: ``python -m sim.bench_check OUT --methods a,b --suites s``.

What ``make test`` asserts after its smoke run (docs/benchmark.md):

- ``results.json``, ``summary.md`` and ``summary.png`` exist and ``results.json`` holds one record
  per (suite episode, method, trial) — none lost, none repeated;
- no episode failed with an ``exception:`` cause (a crash in the executive or the runner);
- every method named with ``--must-succeed`` succeeded on every episode (the ``oracle``: if the
  upper bound fails an easy episode, something between planning and the judge is broken);
- the wall time, when ``--max-wall-s`` is given, stayed under it (read from ``--started`` , the
  Unix time the run began).

Exit status 0 when every check passes, 1 otherwise (each failure printed), 2 for a bad folder.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from sim.bench import RESULTS_NAME, SUMMARY_MD_NAME, SUMMARY_PNG_NAME
from sim.tasks import load_suite


def check_run(
    out_dir: Path,
    suites: Sequence[str],
    methods: Sequence[str],
    trials: int,
    must_succeed: Sequence[str] = (),
) -> list[str]:
    """The failed checks of the run in ``out_dir`` (empty: all passed).

    Raises:
        FileNotFoundError: ``out_dir`` has no ``results.json``.
        ValueError: ``results.json`` is not JSON with an ``episodes`` list.
    """
    path = out_dir / RESULTS_NAME
    try:
        results: Any = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not JSON ({exc})") from exc
    if not isinstance(results, dict) or not isinstance(results.get("episodes"), list):
        raise ValueError(f"{path}: field 'episodes': missing or not a list")
    outputs = (SUMMARY_MD_NAME, SUMMARY_PNG_NAME)
    problems = [f"{name} is missing" for name in outputs if not (out_dir / name).is_file()]
    expected = Counter(
        (suite, episode.episode_id, method, trial)
        for suite in suites
        for episode in load_suite(suite).episodes
        for method in methods
        for trial in range(trials)
    )
    records = [r for r in results["episodes"] if isinstance(r, dict)]
    found = Counter((r.get("suite"), r.get("episode"), r.get("method"), r.get("trial")) for r in records)
    for key in sorted(set(expected) - set(found), key=str):
        problems.append(f"episode {key} is missing")
    for found_key, count in sorted(found.items(), key=str):
        if found_key not in expected:
            problems.append(f"episode {found_key} was not asked for")
        elif count > 1:
            problems.append(f"episode {found_key} appears {count} times")
    for record in records:
        record_key = (record.get("suite"), record.get("episode"), record.get("method"), record.get("trial"))
        cause = record.get("failure_cause")
        if isinstance(cause, str) and cause.startswith("exception:"):
            error = record.get("extra", {}).get("error", "") if isinstance(record.get("extra"), dict) else ""
            problems.append(f"episode {record_key} crashed: {cause} {str(error)[:200]}")
        if record.get("method") in must_succeed and not record.get("success"):
            problems.append(f"episode {record_key} did not succeed (cause {cause})")
    return problems


def main(argv: Sequence[str] | None = None) -> int:
    """The command line; see the module docstring."""
    parser = argparse.ArgumentParser(prog="python -m sim.bench_check", description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path, help="the benchmark output folder")
    parser.add_argument("--suites", required=True, help="comma-separated suites the run was given")
    parser.add_argument("--methods", required=True, help="comma-separated methods the run was given")
    parser.add_argument("--trials", type=int, default=1)
    parser.add_argument("--must-succeed", default="", help="methods that must succeed everywhere")
    parser.add_argument("--started", type=float, default=None, help="Unix time the run started")
    parser.add_argument("--max-wall-s", type=float, default=None, help="largest allowed wall time, seconds")
    args = parser.parse_args(argv)

    def names(text: str) -> list[str]:
        return [name.strip() for name in text.split(",") if name.strip()]

    try:
        problems = check_run(
            args.out, names(args.suites), names(args.methods), args.trials, names(args.must_succeed)
        )
    except (OSError, ValueError) as exc:
        print(f"bench_check: {exc}", file=sys.stderr)
        return 2
    if args.started is not None:
        wall = time.time() - args.started
        print(f"bench_check: the run took {wall:.0f} s")
        if args.max_wall_s is not None and wall > args.max_wall_s:
            problems.append(f"the run took {wall:.0f} s > {args.max_wall_s:.0f} s")
    for problem in problems:
        print(f"bench_check: FAILED: {problem}", file=sys.stderr)
    if not problems:
        print(f"bench_check: {args.out}: all checks passed")
    return 1 if problems else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
