"""PlanResult: successes carry their length, failures an empty (0, 2) path and a code."""

from __future__ import annotations

import math

import numpy as np

from skills.planning.results import PlanErrorCode, PlanResult


def test_success_computes_the_euclidean_length() -> None:
    result = PlanResult.success(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]]), "note")
    assert result.ok and result.error is None
    assert result.length_m == 6.0
    assert result.path.dtype == np.float64 and result.path.shape == (3, 2)
    assert result.message == "note"


def test_single_point_success_has_zero_length() -> None:
    assert PlanResult.success(np.array([[1.0, 2.0]])).length_m == 0.0


def test_failure_has_an_empty_path_and_the_code() -> None:
    for code in PlanErrorCode:
        result = PlanResult.failure(code, "why")
        assert not result.ok
        assert result.error is code
        assert result.path.shape == (0, 2)
        assert result.length_m == 0.0 and not math.isnan(result.length_m)
        assert result.message == "why"


def test_error_codes_are_the_four_of_the_issue() -> None:
    assert {c.name for c in PlanErrorCode} == {
        "START_OCCUPIED",
        "GOAL_OCCUPIED",
        "GOAL_OUTSIDE_MAP",
        "NO_PATH",
    }
