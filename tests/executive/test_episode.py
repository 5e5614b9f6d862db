import json

import pytest

from executive.episode import (
    EpisodeRecord,
    FailureCause,
    exception_cause,
    max_time_usage_ratio,
    success_weighted_path_length,
)

DESIGN_FIELDS = [
    "suite", "episode", "scene", "method", "trial", "seed", "success", "targets_total", "targets_found",
    "false_reports", "path_length_m", "shortest_path_m", "spl", "time_s", "time_limit_s", "mtur",
    "failure_cause", "reasoner_calls", "wall_s",
]  # fmt: skip


def _record(**overrides) -> EpisodeRecord:
    values = dict(
        suite="s", episode="e", scene="apartment_1", method="frontier", trial=0, seed=1, success=True,
        targets_total=3, targets_found=3, false_reports=0, path_length_m=40.0, shortest_path_m=30.0,
        spl=0.75, time_s=120.0, time_limit_s=600.0, mtur=0.2, failure_cause=None, reasoner_calls=4, wall_s=9.5,
    )  # fmt: skip
    values.update(overrides)
    return EpisodeRecord(**values)


def test_record_has_every_design_field_and_writes_json(tmp_path) -> None:
    path = tmp_path / "episode.json"
    _record().write(path)
    data = json.loads(path.read_text())
    assert list(data)[: len(DESIGN_FIELDS)] == DESIGN_FIELDS
    assert data["extra"] == {}


def test_mtur_is_time_over_limit_and_one_on_failure() -> None:
    assert max_time_usage_ratio(True, 150.0, 600.0) == pytest.approx(0.25)
    assert max_time_usage_ratio(False, 150.0, 600.0) == 1.0
    assert max_time_usage_ratio(True, 900.0, 600.0) == 1.0


def test_spl_per_episode() -> None:
    assert success_weighted_path_length(True, 30.0, 40.0) == pytest.approx(0.75)
    assert success_weighted_path_length(True, 30.0, 20.0) == pytest.approx(1.0)
    assert success_weighted_path_length(False, 30.0, 40.0) == 0.0
    assert success_weighted_path_length(True, None, 40.0) == 0.0


def test_failure_causes_follow_the_taxonomy() -> None:
    assert {c.value for c in FailureCause} >= {
        "timeout", "false_report", "never_saw_target", "saw_but_not_reported", "stuck", "planner_failure",
        "reasoner_failure",
    }  # fmt: skip
    assert exception_cause("Root/Explore/FollowPath") == "exception:Root/Explore/FollowPath"
