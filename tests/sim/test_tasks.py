"""Suite loader and the built-in suites: every episode loads, every target resolves, bad files are named."""

from __future__ import annotations

import copy
import math
import pickle
from pathlib import Path
from typing import Any

import pytest
import yaml

from sim.scenes import load_scene
from sim.tasks import (
    EpisodeSpec,
    SuiteError,
    builtin_suite_names,
    episode_scene,
    load_suite,
    normalize_name,
    objects_matching,
    suite_from_dict,
)

TIAMAT = ("tiamat-indoor", "tiamat-outdoor")


def _good() -> dict[str, Any]:
    return {
        "name": "mini",
        "time_limit_s": 300,
        "success_radius_m": 1.5,
        "episodes": [
            {"id": "e1", "scene": "apartment_1", "instruction": "It is raining.", "targets": ["umbrella"]},
            {"id": "e2", "scene": "apartment_1", "instruction": "Tools!", "targets": ["hammer_1", "wrench"],
             "time_limit_s": 450, "start": [6.5, 2.5, 0.0]},
        ],
    }


# ---------------------------------------------------------------------------------------------
# Built-in suites
# ---------------------------------------------------------------------------------------------


def test_builtin_suite_names() -> None:
    assert builtin_suite_names() == ["real-world", "smoke", "tiamat-indoor", "tiamat-outdoor"]


@pytest.mark.parametrize(
    ("suite", "per_scene", "exact"),
    [
        ("tiamat-indoor", {"apartment_1": 8, "apartment_2": 8}, True),
        ("tiamat-outdoor", {"camping_site": 8, "factory": 8}, True),
        ("real-world", {"hallway": 5, "office": 5}, False),
    ],
)
def test_builtin_suite_has_the_paper_counts(suite: str, per_scene: dict[str, int], exact: bool) -> None:
    loaded = load_suite(suite)
    assert loaded.name == suite
    counts = {scene: sum(1 for e in loaded.episodes if e.scene_name == scene) for scene in loaded.scene_names}
    assert set(counts) == set(per_scene)
    for scene, n in per_scene.items():
        assert counts[scene] == n if exact else counts[scene] >= n


@pytest.mark.parametrize("suite", ["tiamat-indoor", "tiamat-outdoor", "real-world"])
def test_every_target_resolves_to_objects_of_its_scene(suite: str) -> None:
    for spec in load_suite(suite).episodes:
        scene = episode_scene(spec)
        assert scene.name == spec.scene_name
        for target in spec.targets:
            matches = objects_matching(scene, target)
            assert matches, f"{spec.episode_id}: {target!r}"
            names = [(normalize_name(o.id), normalize_name(o.label)) for o in matches]
            assert all(normalize_name(target) in pair for pair in names)


def test_multi_target_episodes_are_common_and_instructions_abstract() -> None:
    for suite in TIAMAT:
        episodes = load_suite(suite).episodes
        assert sum(1 for e in episodes if len(e.targets) >= 2) >= 8
        for spec in episodes:
            text = spec.instruction.lower()
            # Abstract: an instruction may name a generic noun, never the whole answer.
            assert not all(t.lower() in text for t in spec.targets), spec.episode_id


def test_time_limits_are_sized_to_the_scene() -> None:
    for spec in load_suite("tiamat-indoor").episodes:
        assert 300 <= spec.time_limit_s <= 600
    for spec in load_suite("tiamat-outdoor").episodes:
        assert 900 <= spec.time_limit_s <= 1200
    for spec in load_suite("real-world").episodes:
        assert 300 <= spec.time_limit_s <= 900


def test_real_world_picks_one_instance_among_look_alikes() -> None:
    specs = {e.episode_id: e for e in load_suite("real-world").episodes}
    office = load_scene("office")
    laptop = objects_matching(office, specs["office-black-laptop"].targets[0])
    assert [o.id for o in laptop] == ["laptop_3"]
    assert len(objects_matching(office, "laptop")) == 3
    assert laptop[0].color_name == "black"


def test_episode_ids_unique_across_builtin_suites() -> None:
    ids = [e.episode_id for name in builtin_suite_names() for e in load_suite(name).episodes]
    assert len(ids) == len(set(ids))


# ---------------------------------------------------------------------------------------------
# Loader behaviour
# ---------------------------------------------------------------------------------------------


def test_suite_defaults_overrides_and_start(tmp_path: Path) -> None:
    suite = suite_from_dict(_good(), source="mini.yaml")
    first, second = suite.episodes
    assert (first.time_limit_s, first.start, first.success_radius_m) == (300.0, None, 1.5)
    assert (second.time_limit_s, second.start) == (450.0, (6.5, 2.5, 0.0))
    assert second.key == ("mini", "e2")
    assert episode_scene(second).start == (6.5, 2.5, 0.0)
    assert episode_scene(first).start == load_scene("apartment_1").start
    assert pickle.loads(pickle.dumps(second)) == second


def test_load_by_name_and_by_path_agree(tmp_path: Path) -> None:
    by_name = load_suite("real-world")
    by_path = load_suite(Path(by_name.source))
    assert by_name.episodes == by_path.episodes


def test_scene_path_is_relative_to_the_suite_file(tmp_path: Path) -> None:
    scene_doc = yaml.safe_load(Path(load_scene("apartment_1").source).read_text())
    scene_doc["name"] = "my_flat"
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "flat.yaml").write_text(yaml.safe_dump(scene_doc))
    doc = _good()
    doc["episodes"] = [dict(doc["episodes"][0], scene="scenes/flat.yaml")]
    (tmp_path / "suite.yaml").write_text(yaml.safe_dump(doc))
    spec = load_suite(tmp_path / "suite.yaml").episodes[0]
    assert spec.scene_name == "my_flat"
    assert Path(spec.scene) == (tmp_path / "scenes" / "flat.yaml").resolve()
    assert episode_scene(spec).name == "my_flat"


def test_unknown_suite_name_lists_the_known_ones() -> None:
    with pytest.raises(SuiteError) as err:
        load_suite("no-such-suite")
    assert err.value.field_path == "<name>"
    assert "tiamat-indoor" in err.value.reason


def test_ids_win_over_labels_and_names_compare_loosely() -> None:
    scene = load_scene("office")
    assert [o.id for o in objects_matching(scene, "  Laptop_2 ")] == ["laptop_2"]
    assert [o.id for o in objects_matching(scene, "TALL  white trash bin")] == ["tall_white_trash_bin_1"]
    assert objects_matching(scene, "unicorn") == ()


def _mutate(path: str, value: object) -> dict[str, Any]:
    """A copy of the good document with ``path`` (dotted, ``[i]`` for list items) set or deleted."""
    doc = copy.deepcopy(_good())
    parts = path.replace("[", ".").replace("]", "").split(".")
    node: Any = doc
    for part in parts[:-1]:
        node = node[int(part)] if part.isdigit() else node[part]
    last: Any = int(parts[-1]) if parts[-1].isdigit() else parts[-1]
    if value is _DELETE:
        del node[last]
    else:
        node[last] = value
    return doc


_DELETE = object()

BAD_SUITES = [
    # (mutation path, value, expected field path, words of the reason)
    ("colour", "red", "colour", "unknown key"),
    ("episodes[0].difficulty", "hard", "episodes[0].difficulty", "unknown key"),
    ("name", _DELETE, "name", "missing required key"),
    ("episodes[1].targets", _DELETE, "episodes[1].targets", "missing required key"),
    ("time_limit_s", "ten minutes", "time_limit_s", "must be a number"),
    ("time_limit_s", 0, "time_limit_s", "must be in (0"),
    ("episodes[1].time_limit_s", math.inf, "episodes[1].time_limit_s", "must be finite"),
    ("episodes[1].time_limit_s", True, "episodes[1].time_limit_s", "must be a number"),
    ("success_radius_m", -1.0, "success_radius_m", "must be in (0"),
    ("success_radius_m", 50.0, "success_radius_m", "must be in (0"),
    ("episodes", [], "episodes", "at least one"),
    ("episodes", {"id": "x"}, "episodes", "must be a list"),
    ("episodes[1].id", "e1", "episodes[1].id", "duplicate id"),
    ("episodes[0].id", "has space", "episodes[0].id", "letters, digits"),
    ("episodes[0].scene", "atlantis", "episodes[0].scene", "does not load"),
    ("episodes[0].scene", "missing/scene.yaml", "episodes[0].scene", "does not load"),
    ("episodes[0].targets[0]", "unicorn", "episodes[0].targets[0]", "no object id or label"),
    ("episodes[0].targets", [], "episodes[0].targets", "at least one target"),
    ("episodes[0].targets", "umbrella", "episodes[0].targets", "must be a list"),
    ("episodes[1].targets[1]", "hammer_1", "episodes[1].targets[1]", "duplicate target"),
    ("episodes[0].instruction", "   ", "episodes[0].instruction", "must not be empty"),
    ("episodes[0].instruction", 42, "episodes[0].instruction", "must be a string"),
    ("episodes[1].start", [1.0, 2.0], "episodes[1].start", "[x, y, yaw]"),
    ("episodes[1].start", [99.0, 2.0, 0.0], "episodes[1].start", "outside the bounds"),
    ("episodes[1].start", [10.5, 2.2, 0.0], "episodes[1].start", "coffee table"),
    ("episodes[1].start", [5.05, 5.0, 0.0], "episodes[1].start", "from a wall"),
    ("episodes[0]", "just a string", "episodes[0]", "must be a mapping"),
]


@pytest.mark.parametrize(("path", "value", "field", "reason"), BAD_SUITES, ids=[b[0] + ":" + str(b[1])[:12]
                                                                               for b in BAD_SUITES])
def test_bad_suite_is_rejected_with_file_and_field(path: str, value: object, field: str, reason: str) -> None:
    with pytest.raises(SuiteError) as err:
        suite_from_dict(_mutate(path, value), source="bad.yaml")
    assert err.value.file == "bad.yaml"
    assert err.value.field_path == field
    assert reason in err.value.reason
    assert str(err.value).startswith(f"bad.yaml: {field}: ")


def test_root_must_be_a_mapping() -> None:
    with pytest.raises(SuiteError) as err:
        suite_from_dict(["not", "a", "mapping"], source="bad.yaml")
    assert err.value.field_path == "<root>"


@pytest.mark.parametrize(
    ("text", "reason"),
    [("name: [unclosed\n", "YAML syntax error"), ("name: a\nname: b\n", "duplicate key")],
)
def test_yaml_errors_name_the_file(tmp_path: Path, text: str, reason: str) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text(text)
    with pytest.raises(SuiteError) as err:
        load_suite(path)
    assert err.value.file == str(path)
    assert err.value.field_path == "<yaml>"
    assert reason in err.value.reason


def test_unreadable_file_is_a_suite_error(tmp_path: Path) -> None:
    with pytest.raises(SuiteError) as err:
        load_suite(tmp_path / "absent.yaml")
    assert err.value.field_path == "<file>"


def test_episode_spec_is_frozen() -> None:
    spec = load_suite("real-world").episodes[0]
    assert isinstance(spec, EpisodeSpec)
    with pytest.raises(AttributeError):
        spec.time_limit_s = 1.0  # type: ignore[misc]
