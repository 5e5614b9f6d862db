"""Summaries: per-scene numbers by hand, the failure breakdown, summary.md's tables and summary.png."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest

from sim.summary import (
    aggregate,
    cause_column,
    failure_breakdown,
    render_summary_md,
    summarise,
    summarise_suites,
    table_metrics,
    write_summary_png,
)


def rec(suite: str, scene: str, method: str, success: bool, spl: float, mtur: float,
        cause: str | None = None) -> dict[str, Any]:
    return {"suite": suite, "episode": f"{scene}-x", "scene": scene, "method": method, "trial": 0,
            "success": success, "spl": spl, "mtur": mtur, "failure_cause": cause}


RECORDS = [
    rec("tiamat-indoor", "apartment_1", "vlnav", True, 0.5, 0.25),
    rec("tiamat-indoor", "apartment_1", "vlnav", False, 0.0, 1.0, "timeout"),
    rec("tiamat-indoor", "apartment_2", "vlnav", True, 1.0, 0.5),
    rec("tiamat-indoor", "apartment_1", "frontier", False, 0.0, 1.0, "exception:root/explore"),
    rec("real-world", "hallway", "vlnav", True, 0.8, 0.4),
    rec("real-world", "hallway", "frontier", False, 0.0, 1.0, "never_saw_target"),
]
METHODS = ["vlnav", "frontier"]
SUITES = ["tiamat-indoor", "real-world"]


def results() -> dict[str, Any]:
    return {
        "suites": SUITES, "methods": METHODS, "episodes": RECORDS,
        "summary": summarise(RECORDS, METHODS),
        "suite_summary": summarise_suites(RECORDS, METHODS, SUITES),
        "failure_causes": failure_breakdown(RECORDS, METHODS),
        "run": {"trials": 1, "seed": 0, "episodes_expected": 6},
    }


def test_summary_numbers_by_hand() -> None:
    summary = summarise(RECORDS, METHODS)
    assert summary["vlnav"]["apartment_1"] == {"sr": 0.5, "spl": 0.25, "mtur": 0.625, "n": 2}
    assert summary["vlnav"]["apartment_2"] == {"sr": 1.0, "spl": 1.0, "mtur": 0.5, "n": 1}
    # all: 3 of 4 succeeded; SPL (0.5 + 0 + 1 + 0.8) / 4; MTUR (0.25 + 1 + 0.5 + 0.4) / 4
    assert summary["vlnav"]["all"] == {"sr": 0.75, "spl": 0.575, "mtur": 0.5375, "n": 4}
    assert summary["frontier"]["all"] == {"sr": 0.0, "spl": 0.0, "mtur": 1.0, "n": 2}
    assert "apartment_2" not in summary["frontier"]


def test_suite_summary_by_hand() -> None:
    per_suite = summarise_suites(RECORDS, METHODS, SUITES)
    assert per_suite["vlnav"]["tiamat-indoor"]["sr"] == pytest.approx(2 / 3, abs=1e-4)
    assert per_suite["vlnav"]["real-world"] == {"sr": 1.0, "spl": 0.8, "mtur": 0.4, "n": 1}
    assert per_suite["frontier"]["real-world"]["n"] == 1


def test_aggregate_tolerates_missing_and_non_finite_values() -> None:
    rows: list[dict[str, Any]] = [{"success": True, "spl": math.nan}, {"success": False}]
    assert aggregate(rows) == {"sr": 0.5, "spl": 0.0, "mtur": 1.0, "n": 2}
    assert aggregate([]) == {"sr": 0.0, "spl": 0.0, "mtur": 0.0, "n": 0}


def test_failure_breakdown_and_cause_columns() -> None:
    breakdown = failure_breakdown(RECORDS, METHODS)
    assert breakdown["vlnav"]["episodes"] == 4 and breakdown["vlnav"]["success"] == 3
    assert breakdown["vlnav"]["timeout"] == 1
    assert breakdown["frontier"]["exception"] == 1 and breakdown["frontier"]["never_saw_target"] == 1
    assert sum(v for k, v in breakdown["frontier"].items() if k not in ("episodes", "success")) == 2
    assert cause_column("exception:a/b") == "exception"
    assert cause_column("martians") == "other"
    assert cause_column(None) == "other"


def test_table_metrics_follow_the_paper() -> None:
    assert table_metrics("tiamat-indoor") == ("sr", "mtur")
    assert table_metrics("tiamat-outdoor") == ("sr", "mtur")
    assert table_metrics("real-world") == ("sr", "spl")


def test_summary_md_has_the_papers_table_shape() -> None:
    text = render_summary_md(results())
    lines = text.splitlines()
    header = next(line for line in lines if line.startswith("| Method | SR % apartment_1"))
    assert header == "| Method | SR % apartment_1 | SR % apartment_2 | MTUR apartment_1 | MTUR apartment_2 |"
    # Best per column in bold (higher SR, lower MTUR); a column with one value has no bold.
    assert "| vlnav | **50.0** | 100.0 | **0.625** | 0.500 |" in lines
    assert "| frontier | 0.0 | – | 1.000 | – |" in lines
    assert "| Method | SR % hallway | SPL hallway |" in lines
    assert "| vlnav | **100.0** | **0.800** |" in lines
    causes_header = next(line for line in lines if line.startswith("| Method | episodes | success"))
    columns = [c.strip() for c in causes_header.strip("|").split("|")]
    vlnav_row = next(line for line in lines if line.startswith("| vlnav | 4 | 3 |"))
    values = [c.strip() for c in vlnav_row.strip("|").split("|")]
    assert dict(zip(columns, values, strict=True))["timeout"] == "1"
    assert "`exception:root/explore` × 1" in text
    assert "episodes: 6 of 6" in text


def test_summary_md_sums_the_worker_time_per_suite_and_method() -> None:
    timed = [
        {**rec("tiamat-indoor", "apartment_1", "vlnav", True, 0.5, 0.25), "wall_s": 30.0, "time_s": 600.0},
        {**rec("real-world", "hallway", "vlnav", True, 0.8, 0.4), "wall_s": 90.0, "time_s": 1800.0},
        {**rec("real-world", "hallway", "frontier", False, 0.0, 1.0), "wall_s": 120.0, "time_s": 2400.0},
    ]
    text = render_summary_md({**results(), "episodes": timed})
    lines = text.splitlines()
    assert "| Method | tiamat-indoor | real-world | all | ms per sim s |" in lines
    # 30 s + 90 s of worker time over 2400 simulated seconds: 0.5 + 1.5 = 2.0 min, 50 ms per s.
    assert "| vlnav | 0.5 | 1.5 | 2.0 | 50.0 |" in lines
    assert "| frontier | 0.0 | 2.0 | 2.0 | 50.0 |" in lines
    assert "| all | 0.5 | 3.5 | 4.0 | 50.0 |" in lines


def test_summary_png_is_written(tmp_path: Path) -> None:
    path = tmp_path / "summary.png"
    write_summary_png(results(), path)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 10_000


def test_empty_results_still_render(tmp_path: Path) -> None:
    empty = {"suites": ["real-world"], "methods": ["vlnav"], "episodes": [],
             "summary": summarise([], ["vlnav"]), "suite_summary": {}, "failure_causes": {}}
    text = render_summary_md(empty)
    assert "| vlnav |" in text
    write_summary_png(empty, tmp_path / "empty.png")
    assert (tmp_path / "empty.png").stat().st_size > 0
