"""The benchmark runner with fake, fast episode runners: parallel runs, seeds, resume after interrupts."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections import Counter
from pathlib import Path
from typing import Any

import pytest

from sim.bench import (
    EPISODE_FIELDS,
    RUN_EPISODE_CAUSE,
    WORKER_CRASH_CAUSE,
    BenchError,
    add_bench_command,
    episode_seed,
    run_benchmark,
)
from sim.tasks import EpisodeSpec, Suite, suite_from_dict

METHODS = ["m1", "m2"]


def mini_suite(name: str = "mini") -> Suite:
    doc = {
        "name": name, "time_limit_s": 400, "success_radius_m": 1.5,
        "episodes": [
            {"id": eid, "scene": "apartment_1", "instruction": "find it", "targets": ["umbrella"]}
            for eid in ("a", "b", "c")
        ],
    }
    return suite_from_dict(doc, source=f"{name}.yaml")


def succeeds(seed: int, method: str) -> bool:
    """The fakes' deterministic outcome: depends on the seed and the method only."""
    return (seed + len(method) + (method == "m2")) % 2 == 0


def make_record(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    ok = succeeds(seed, method)
    return {
        "suite": spec.suite, "episode": spec.episode_id, "scene": spec.scene_name, "method": method,
        "trial": trial, "seed": seed, "success": ok, "targets_total": 1, "targets_found": int(ok),
        "false_reports": 0, "path_length_m": 20.0, "shortest_path_m": 10.0, "spl": 0.5 if ok else 0.0,
        "time_s": 100.0, "time_limit_s": spec.time_limit_s, "mtur": 0.25 if ok else 1.0,
        "failure_cause": None if ok else "timeout", "reasoner_calls": 2, "wall_s": 0.0,
    }


# --- fake episode runners (module level: the spawned workers import them) ----------------------


def fake_run_episode(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    return make_record(spec, method, trial, seed)


def _log_call(spec: EpisodeSpec, method: str, trial: int) -> None:
    with open(os.environ["BENCH_CALLS"], "a", encoding="utf-8") as log:
        log.write(f"{spec.episode_id} {method} {trial}\n")


def interrupting_run_episode(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    """Raises KeyboardInterrupt (like Ctrl-C) at episode b, m1, trial 0, the first time only."""
    _log_call(spec, method, trial)
    marker = Path(os.environ["BENCH_MARKER"])
    if (spec.episode_id, method, trial) == ("b", "m1", 0) and not marker.exists():
        marker.touch()
        raise KeyboardInterrupt
    return make_record(spec, method, trial, seed)


def flaky_run_episode(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    if (spec.episode_id, method) == ("b", "m2"):
        raise ValueError("the simulator fell over")
    return make_record(spec, method, trial, seed)


def crashing_run_episode(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    if (spec.episode_id, method) == ("c", "m2"):
        os._exit(3)  # a worker that dies without a Python exception (a segfault, an OOM kill)
    return make_record(spec, method, trial, seed)


def ctrl_c_run_episode(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    raise KeyboardInterrupt


def sloppy_run_episode(spec: EpisodeSpec, method: str, trial: int, seed: int) -> Any:
    record = make_record(spec, method, trial, seed)
    if spec.episode_id == "a":
        return "not a record"
    if spec.episode_id == "b":
        return dict(record, trial=trial + 7)
    del record["mtur"]
    return record


# --- helpers -------------------------------------------------------------------------------------


def journal(out: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines() if line.strip()]


def keys(records: list[dict[str, Any]]) -> list[tuple[str, str, str, int]]:
    return [(r["suite"], r["episode"], r["method"], r["trial"]) for r in records]


def run(out: Path, runner: Any, workers: int = 0, trials: int = 2, seed: int = 7, **kwargs: Any) -> Any:
    suites = [mini_suite()]
    return run_benchmark(suites, METHODS, trials, workers, out, seed, runner, progress=False, **kwargs)


# --- tests ---------------------------------------------------------------------------------------


def test_parallel_run_completes_with_the_right_numbers(tmp_path: Path) -> None:
    outcome = run(tmp_path, fake_run_episode, workers=2)
    assert (outcome.episodes_run, outcome.episodes_resumed) == (12, 0)
    results = json.loads((tmp_path / "results.json").read_text())
    assert results["suites"] == ["mini"] and results["methods"] == METHODS
    episodes = results["episodes"]
    assert len(episodes) == 12 and len(set(keys(episodes))) == 12
    assert all(set(EPISODE_FIELDS) <= set(e) for e in episodes)
    for method in METHODS:
        mine = [e for e in episodes if e["method"] == method]
        wins = sum(succeeds(e["seed"], method) for e in mine)
        expected = {"sr": round(wins / 6, 4), "spl": round(0.5 * wins / 6, 4),
                    "mtur": round((0.25 * wins + (6 - wins)) / 6, 4), "n": 6}
        assert results["summary"][method]["all"] == expected
        assert results["summary"][method]["apartment_1"] == expected
        assert results["failure_causes"][method]["timeout"] == 6 - wins
    assert sorted(keys(journal(tmp_path))) == sorted(keys(episodes))
    md = (tmp_path / "summary.md").read_text()
    assert "| m1 |" in md and "SR % apartment_1" in md
    assert (tmp_path / "summary.png").read_bytes()[:4] == b"\x89PNG"


def test_seeds_depend_on_episode_and_trial_only(tmp_path: Path) -> None:
    episodes = run(tmp_path, fake_run_episode).results["episodes"]
    by_cell: dict[tuple[str, int], set[int]] = {}
    for e in episodes:
        by_cell.setdefault((e["episode"], e["trial"]), set()).add(e["seed"])
    assert all(len(seeds) == 1 for seeds in by_cell.values())  # the same for every method
    seeds = {cell: next(iter(s)) for cell, s in by_cell.items()}
    assert len(set(seeds.values())) == len(seeds)  # different across episodes and trials
    assert seeds[("b", 1)] == episode_seed(7, "mini", "b", 1)
    assert episode_seed(8, "mini", "b", 1) != episode_seed(7, "mini", "b", 1)
    assert 0 <= episode_seed(7, "mini", "b", 1) < 2**31


def test_interrupted_run_resumes_with_no_episode_lost_or_repeated(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "out"
    monkeypatch.setenv("BENCH_MARKER", str(tmp_path / "interrupted"))
    monkeypatch.setenv("BENCH_CALLS", str(tmp_path / "calls.log"))
    with pytest.raises(KeyboardInterrupt):
        run(out, interrupting_run_episode, workers=2)
    first = journal(out)
    assert 0 < len(first) < 12
    assert len(set(keys(first))) == len(first)
    assert ("mini", "b", "m1", 0) not in keys(first)
    assert not (out / "results.json").exists()

    outcome = run(out, interrupting_run_episode, workers=2)
    assert outcome.episodes_resumed == len(first)
    assert outcome.episodes_run == 12 - len(first)
    final = journal(out)
    assert len(final) == 12 and len(set(keys(final))) == 12
    assert final[: len(first)] == first  # nothing rewritten
    assert len(json.loads((out / "results.json").read_text())["episodes"]) == 12
    # No finished episode ran twice: a second call only for episodes that never reached the journal.
    calls = Counter((tmp_path / "calls.log").read_text().splitlines())
    assert all(calls[f"{e} {m} {t}"] == 1 for _, e, m, t in keys(first))


def test_a_write_cut_short_is_dropped_and_rerun(tmp_path: Path) -> None:
    run(tmp_path, fake_run_episode)
    path = tmp_path / "episodes.jsonl"
    lines = path.read_text().splitlines(keepends=True)
    lost = json.loads(lines[-1])
    path.write_text("".join(lines[:-1]) + lines[-1][: len(lines[-1]) // 2])  # killed mid-write
    outcome = run(tmp_path, fake_run_episode)
    assert (outcome.episodes_run, outcome.episodes_resumed) == (1, 11)
    final = journal(tmp_path)
    assert len(final) == 12 and final[-1] == lost


def test_a_completed_run_resumes_to_nothing(tmp_path: Path) -> None:
    run(tmp_path, fake_run_episode)
    again = run(tmp_path, fake_run_episode)
    assert (again.episodes_run, again.episodes_resumed) == (0, 12)
    assert len(journal(tmp_path)) == 12


def test_an_exception_becomes_a_failed_record(tmp_path: Path) -> None:
    episodes = run(tmp_path, flaky_run_episode, workers=2, trials=1).results["episodes"]
    assert len(episodes) == 6
    failed = [e for e in episodes if e["failure_cause"] == RUN_EPISODE_CAUSE]
    assert keys(failed) == [("mini", "b", "m2", 0)]
    assert failed[0]["success"] is False and failed[0]["mtur"] == 1.0
    assert "ValueError: the simulator fell over" in failed[0]["extra"]["error"]
    assert set(EPISODE_FIELDS) <= set(failed[0])


def test_a_dead_worker_is_recorded_and_the_rest_complete(tmp_path: Path) -> None:
    episodes = run(tmp_path, crashing_run_episode, workers=2, trials=1).results["episodes"]
    assert len(episodes) == 6 and len(set(keys(episodes))) == 6
    crashed = [e for e in episodes if e["failure_cause"] == WORKER_CRASH_CAUSE]
    assert keys(crashed) == [("mini", "c", "m2", 0)]
    others = [e for e in episodes if e["failure_cause"] != WORKER_CRASH_CAUSE]
    assert all(e["success"] == succeeds(e["seed"], e["method"]) for e in others)


def test_unusable_records_become_failed_records(tmp_path: Path) -> None:
    episodes = run(tmp_path, sloppy_run_episode, trials=1).results["episodes"]
    errors = {e["episode"]: e["extra"]["error"] for e in episodes if e["failure_cause"] == RUN_EPISODE_CAUSE}
    assert set(errors) == {"a", "b", "c"}
    assert "returned str" in errors["a"]
    assert "trial is 7" in errors["b"]
    assert "lacks mtur" in errors["c"]


def test_resuming_with_another_seed_is_refused(tmp_path: Path) -> None:
    run(tmp_path, fake_run_episode, seed=7)
    with pytest.raises(BenchError, match="another --seed"):
        run(tmp_path, fake_run_episode, seed=8)


@pytest.mark.parametrize(
    ("methods", "trials", "message"),
    [(["m1", "m1"], 1, "given twice"), ([], 1, "no method"), (["m1"], 0, "trials must be")],
)
def test_bad_arguments(tmp_path: Path, methods: list[str], trials: int, message: str) -> None:
    with pytest.raises(BenchError, match=message):
        run_benchmark([mini_suite()], methods, trials, 0, tmp_path, 0, fake_run_episode, progress=False)


def test_ray_missing_is_a_clear_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    with pytest.raises(BenchError, match="pip install"):
        run(tmp_path, fake_run_episode, ray_address="local")


def test_ray_runs_the_same_grid(tmp_path: Path) -> None:
    ray = pytest.importorskip("ray")
    try:
        episodes = run(tmp_path, fake_run_episode, trials=1, ray_address="local").results["episodes"]
    finally:
        ray.shutdown()
    assert len(episodes) == 6 and len(set(keys(episodes))) == 6
    assert all(e["success"] == succeeds(e["seed"], e["method"]) for e in episodes)


def _cli(run_episode: Any) -> tuple[argparse.ArgumentParser, Any]:
    parser = argparse.ArgumentParser(prog="vlnav")
    handler = add_bench_command(parser.add_subparsers(dest="command"), run_episode=run_episode)
    return parser, handler


def test_cli_runs_a_suite_file(tmp_path: Path) -> None:
    suite_file = tmp_path / "mini.yaml"
    suite_file.write_text(json.dumps({
        "name": "mini", "time_limit_s": 400, "success_radius_m": 1.5,
        "episodes": [{"id": "a", "scene": "apartment_1", "instruction": "find it", "targets": ["umbrella"]}],
    }))
    parser, handler = _cli(fake_run_episode)
    out = tmp_path / "out"
    args = parser.parse_args(["bench", str(suite_file), "--methods", "vlnav,frontier", "--trials", "2",
                              "--workers", "0", "--out", str(out), "--seed", "3", "--no-progress"])
    assert handler(args) == 0
    results = json.loads((out / "results.json").read_text())
    assert results["methods"] == ["vlnav", "frontier"] and len(results["episodes"]) == 4
    assert results["run"]["seed"] == 3
    assert (out / "summary.md").exists() and (out / "summary.png").exists()


@pytest.mark.parametrize(
    "argv",
    [["bench", "real-world", "--methods", "telepathy"], ["bench", "no-such-suite"]],
)
def test_cli_rejects_bad_input_with_status_2(tmp_path: Path, argv: list[str],
                                             capsys: pytest.CaptureFixture[str]) -> None:
    parser, handler = _cli(fake_run_episode)
    args = parser.parse_args([*argv, "--out", str(tmp_path / "out"), "--workers", "0", "--no-progress"])
    assert handler(args) == 2
    assert "vlnav bench:" in capsys.readouterr().err


def test_cli_reports_an_interrupt_with_status_130(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    parser, handler = _cli(ctrl_c_run_episode)
    args = parser.parse_args(["bench", "real-world", "--methods", "vlnav", "--out", str(tmp_path / "o"),
                              "--workers", "0", "--no-progress"])
    assert handler(args) == 130
    assert "resume" in capsys.readouterr().err
