"""PlannerParams: defaults are valid and every bad value is rejected with the field's name."""

from __future__ import annotations

import dataclasses

import pytest

from skills.planning.params import PlannerParams


def test_defaults_are_valid_and_frozen() -> None:
    params = PlannerParams()
    assert params.robot_radius_m == 0.3
    assert params.unknown_cost_factor >= 1.0
    assert params.attempt_unknown is False
    with pytest.raises(dataclasses.FrozenInstanceError):
        params.robot_radius_m = 1.0  # type: ignore[misc]


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("robot_radius_m", -0.1),
        ("simplify_tolerance_m", -1.0),
        ("unknown_simplify_tolerance_m", -1.0),
        ("unknown_cost_factor", 0.5),
        ("tile_size_m", 0.0),
        ("max_edge_length_m", 0.0),
        ("start_snap_radius_m", -0.5),
        ("goal_snap_radius_m", float("nan")),
        ("robot_radius_m", float("inf")),
    ],
)
def test_bad_values_name_the_field(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=f"PlannerParams.{field}"):
        PlannerParams(**{field: value})  # type: ignore[arg-type]
