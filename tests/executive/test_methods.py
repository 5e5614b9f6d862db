"""The benchmark's methods: one behaviour set, settings that differ only where the table says."""

import dataclasses

import pytest

from executive.methods import METHODS, MethodSpec, get_method
from skills.scoring import ScoringParams
from skills.selection import SelectionParams
from trees.conditions.is_candidate_found import CandidateParams


def test_the_design_method_names_with_instructions() -> None:
    assert list(METHODS) == ["vlnav", "vlnav-no-ibtp", "vlnav-no-curiosity", "vlfm", "frontier", "oracle"]
    assert all(spec.name == name for name, spec in METHODS.items())


def test_vlnav_is_the_full_method_with_default_parameters() -> None:
    spec = get_method("vlnav")
    assert (spec.literal_targets, spec.policy, spec.verify_with_reasoner, spec.value_map) == (
        False,
        "nesy",
        True,
        False,
    )
    assert spec.scoring == ScoringParams() and spec.selection == SelectionParams()
    assert spec.candidate == CandidateParams()


def test_each_ablation_changes_exactly_its_switch() -> None:
    full = get_method("vlnav")
    no_ibtp = get_method("vlnav-no-ibtp")
    no_curiosity = get_method("vlnav-no-curiosity")
    assert dataclasses.replace(no_ibtp, name="vlnav", selection=SelectionParams()) == full
    assert no_ibtp.selection == dataclasses.replace(SelectionParams(), use_instances=False)
    assert dataclasses.replace(no_curiosity, name="vlnav", scoring=ScoringParams()) == full
    assert (no_curiosity.scoring.use_distance, no_curiosity.scoring.use_unknown) == (False, False)
    assert no_curiosity.scoring.w_vl == ScoringParams().w_vl


@pytest.mark.parametrize(
    ("name", "policy", "value_map"), [("vlfm", "value_map", True), ("frontier", "closest", False)]
)
def test_baselines_take_literal_nouns_and_report_on_detection(name, policy, value_map) -> None:
    spec = get_method(name)
    assert spec.literal_targets and not spec.verify_with_reasoner
    assert (spec.policy, spec.value_map) == (policy, value_map)
    # Any node at 0.5 counts, close up or not: no caption, no strong-evidence bar.
    assert spec.candidate == CandidateParams(min_confidence=0.5, strong_confidence=0.5, need_caption=False)


def test_unknown_method_names_the_known_ones() -> None:
    with pytest.raises(ValueError, match="unknown method 'warp-drive'; known: vlnav, vlnav-no-ibtp"):
        get_method("warp-drive")


def test_a_method_is_immutable() -> None:
    with pytest.raises(dataclasses.FrozenInstanceError):
        get_method("vlnav").policy = "closest"  # type: ignore[misc]
    assert isinstance(get_method("frontier"), MethodSpec)


def test_only_the_oracle_knows_the_ground_truth() -> None:
    assert [name for name, spec in METHODS.items() if spec.oracle] == ["oracle"]
    oracle = get_method("oracle")
    assert not oracle.literal_targets and not oracle.value_map


def test_only_the_vlnav_family_offers_view_target_points() -> None:
    with_views = {name for name, spec in METHODS.items() if spec.view_targets}
    assert with_views == {"vlnav", "vlnav-no-ibtp", "vlnav-no-curiosity"}
