"""The run-folder check behind `make test`'s smoke benchmark: lost, repeated, crashed, failed oracle."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from sim.bench import RESULTS_NAME, run_benchmark
from sim.bench_check import check_run, main
from sim.tasks import EpisodeSpec

METHODS = ["vlnav", "oracle"]


def _record(spec: EpisodeSpec, method: str, trial: int, seed: int) -> dict[str, Any]:
    ok = method == "oracle"
    return {
        "suite": spec.suite, "episode": spec.episode_id, "scene": spec.scene_name, "method": method,
        "trial": trial, "seed": seed, "success": ok, "targets_total": 1, "targets_found": int(ok),
        "false_reports": 0, "path_length_m": 20.0, "shortest_path_m": 10.0, "spl": 0.5 if ok else 0.0,
        "time_s": 100.0, "time_limit_s": spec.time_limit_s, "mtur": 0.25 if ok else 1.0,
        "failure_cause": None if ok else "timeout", "reasoner_calls": 2, "wall_s": 0.0,
    }


@pytest.fixture
def run_dir(tmp_path: Path) -> Path:
    out = tmp_path / "smoke"
    run_benchmark(["smoke"], METHODS, 1, 0, out, 0, _record, progress=False)
    return out


def _edit(out: Path, change: Any) -> None:
    path = out / RESULTS_NAME
    results = json.loads(path.read_text())
    change(results["episodes"])
    path.write_text(json.dumps(results))


def test_a_complete_run_passes(run_dir: Path) -> None:
    assert check_run(run_dir, ["smoke"], METHODS, 1, must_succeed=["oracle"]) == []
    assert main([str(run_dir), "--suites", "smoke", "--methods", "vlnav,oracle", "--must-succeed", "oracle"]) == 0


def test_a_method_that_must_succeed_and_did_not_fails_the_check(run_dir: Path) -> None:
    problems = check_run(run_dir, ["smoke"], METHODS, 1, must_succeed=["vlnav"])
    assert len(problems) == 2 and all("did not succeed (cause timeout)" in p for p in problems)


def test_lost_repeated_and_crashed_episodes_are_each_reported(run_dir: Path) -> None:
    def damage(episodes: list[dict[str, Any]]) -> None:
        episodes.append(dict(episodes[0]))  # repeated
        episodes.pop(1)  # lost
        episodes[2]["failure_cause"] = "exception:Root/GoTo/FollowPath"

    _edit(run_dir, damage)
    problems = check_run(run_dir, ["smoke"], METHODS, 1)
    assert any("is missing" in p for p in problems)
    assert any("appears 2 times" in p for p in problems)
    assert any("crashed: exception:Root/GoTo/FollowPath" in p for p in problems)
    assert main([str(run_dir), "--suites", "smoke", "--methods", "vlnav,oracle"]) == 1


def test_a_missing_summary_or_results_file_is_reported(run_dir: Path, tmp_path: Path) -> None:
    (run_dir / "summary.png").unlink()
    assert check_run(run_dir, ["smoke"], METHODS, 1) == ["summary.png is missing"]
    assert main([str(tmp_path / "nowhere"), "--suites", "smoke", "--methods", "vlnav"]) == 2


def test_a_run_over_its_wall_budget_fails(run_dir: Path) -> None:
    args = [str(run_dir), "--suites", "smoke", "--methods", "vlnav,oracle", "--started", "0", "--max-wall-s", "60"]
    assert main(args) == 1
