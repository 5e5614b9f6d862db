"""Mission files: the strict loader (file, field path, reason), the run config, the examples,
and the per-target budget helpers of the controller that mission files feed."""

from pathlib import Path

import pytest
import yaml

from executive.controller import budget_for, drop_given_up
from executive.keep_out import KeepOutZone
from executive.mission_file import (
    MissionFileError,
    RosWorld,
    SimWorld,
    load_mission_file,
    mission_from_dict,
)
from executive.plan import ExploreTask, GoToTask, Plan, Target

DOCS = Path(__file__).resolve().parents[2] / "docs" / "missions"

SCENE = {
    "name": "two_rooms",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],
    "objects": [
        {
            "id": "umbrella_1",
            "label": "umbrella",
            "position": [6.5, 1.5],
            "size": [0.1, 0.1, 0.9],
            "color": "navy",
        }
    ],
}


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "two_rooms.yaml").write_text(yaml.safe_dump(SCENE))
    return tmp_path


def mission(**fields):
    data = {"instruction": "Find me an umbrella.", "world": {"sim": {"scene": "scenes/two_rooms.yaml"}}}
    data.update(fields)
    return data


def load(folder: Path, data) -> object:
    path = folder / "mission.yaml"
    path.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return load_mission_file(path)


def test_a_full_sim_mission(folder: Path) -> None:
    spec = load(
        folder,
        mission(
            name="rain",
            world={
                "sim": {
                    "scene": "scenes/two_rooms.yaml",
                    "robot": "rover",
                    "seed": 3,
                    "start": [1.0, 2.0, 0.5],
                }
            },
            method="vlfm",
            reasoner={
                "kind": "openai",
                "base_url": "http://localhost:8080/v1",
                "model": "m",
                "timeout_s": 30,
            },
            time_budget_s=200,
            target_budgets_s={"Umbrella": 50},
            keep_out=[{"name": "rug", "box": [2, 0, 3, 1]}, {"polygon": [[5, 3], [6, 3], [5.5, 3.8]]}],
            report={"kind": "file", "path": "out/reports.jsonl"},
            viz="none",
            targets=["umbrella"],
            success_radius_m=1.0,
            out="runs/rain",
        ),
    )
    assert isinstance(spec.world, SimWorld)
    assert spec.world.scene == str((folder / "scenes" / "two_rooms.yaml").resolve())
    assert (spec.world.robot, spec.world.seed, spec.world.start) == ("rover", 3, (1.0, 2.0, 0.5))
    assert (spec.name, spec.method, spec.time_budget_s, spec.viz) == ("rain", "vlfm", 200.0, "none")
    assert spec.reasoner.kind == "openai"
    assert spec.reasoner.options == {"base_url": "http://localhost:8080/v1", "model": "m", "timeout_s": 30.0}
    assert spec.target_budgets_s == (("Umbrella", 50.0),)
    assert spec.keep_out == (
        KeepOutZone.box("rug", 2.0, 0.0, 3.0, 1.0),
        KeepOutZone("zone_1", ((5.0, 3.0), (6.0, 3.0), (5.5, 3.8))),
    )
    assert (spec.report.kind, spec.report.path) == ("file", Path("out/reports.jsonl"))
    config = spec.sim_config()
    assert config.scene == spec.world.scene and config.robot == "rover" and config.seed == 3
    assert (
        config.time_limit_s == 200.0 and config.targets == ("umbrella",) and config.start == (1.0, 2.0, 0.5)
    )
    assert config.reasoner == "openai" and config.reasoner_options["model"] == "m"
    assert config.keep_out == spec.keep_out and config.target_budgets_s == (("Umbrella", 50.0),)
    assert config.out == Path("runs/rain") and config.episode == "rain" and config.success_radius_m == 1.0
    assert spec.sim_config(out=Path("x"), viz="rerun").out == Path("x")


def test_defaults_of_a_minimal_mission(folder: Path) -> None:
    spec = load(folder, mission())
    assert spec.name == "two_rooms-mission" and spec.method == "vlnav" and spec.time_budget_s == 600.0
    assert spec.reasoner.kind == "embedded" and spec.reasoner.options == {}
    assert (spec.report.kind, spec.viz, spec.keep_out, spec.targets, spec.out) == (
        "log",
        "terminal",
        (),
        (),
        None,
    )


def test_a_built_in_scene_keeps_its_name(folder: Path) -> None:
    spec = load(folder, mission(world={"sim": {"scene": "apartment_1"}}))
    assert spec.world.scene == "apartment_1"


@pytest.mark.parametrize(
    ("fields", "field_path", "reason"),
    [
        ({"colour": "red"}, "colour", "unknown key (allowed: name, instruction"),
        ({"instruction": ""}, "instruction", "must not be empty"),
        ({"instruction": 3}, "instruction", "must be a string, got int"),
        ({"world": {}}, "world", "exactly one of sim, ros"),
        ({"world": {"sim": {"scene": "a"}, "ros": {}}}, "world", "exactly one of sim, ros"),
        ({"world": {"mars": {}}}, "world.mars", "unknown key"),
        ({"world": {"sim": {}}}, "world.sim.scene", "missing required key"),
        ({"world": {"sim": {"scene": "atlantis"}}}, "world.sim.scene", "not a built-in scene"),
        ({"world": {"sim": {"scene": "scenes/nope.yaml"}}}, "world.sim.scene", "cannot read the file"),
        (
            {"world": {"sim": {"scene": "apartment_1", "robot": "r2d2"}}},
            "world.sim.robot",
            "one of rover, spot",
        ),
        ({"world": {"sim": {"scene": "apartment_1", "seed": -1}}}, "world.sim.seed", "must be >= 0"),
        ({"world": {"sim": {"scene": "apartment_1", "seed": 1.5}}}, "world.sim.seed", "must be an integer"),
        (
            {"world": {"sim": {"scene": "apartment_1", "start": [1, 2]}}},
            "world.sim.start",
            "list of 3 numbers",
        ),
        (
            {"world": {"sim": {"scene": "apartment_1", "start": [99, 2, 0]}}},
            "world.sim.start",
            "outside the scene",
        ),
        ({"method": "teleport"}, "method", "must be one of vlnav"),
        ({"time_budget_s": "ten"}, "time_budget_s", "must be a number, got str"),
        ({"time_budget_s": True}, "time_budget_s", "must be a number, got bool"),
        ({"time_budget_s": 0}, "time_budget_s", "must be > 0 s"),
        ({"time_budget_s": float("inf")}, "time_budget_s", "must be finite"),
        ({"target_budgets_s": ["umbrella"]}, "target_budgets_s", "mapping of target name to seconds"),
        ({"target_budgets_s": {"umbrella": -5}}, "target_budgets_s.umbrella", "must be > 0 s"),
        (
            {"target_budgets_s": {"umbrella": 700}},
            "target_budgets_s.umbrella",
            "exceeds the mission's time_budget_s",
        ),
        (
            {"target_budgets_s": {"Mug ": 5, "mug": 6}},
            "target_budgets_s.mug",
            "names the same target as 'Mug'",
        ),
        ({"keep_out": {"box": [0, 0, 1, 1]}}, "keep_out", "must be a list"),
        ({"keep_out": [{"name": "a"}]}, "keep_out[0]", "exactly one of box"),
        (
            {"keep_out": [{"box": [0, 0, 1, 1], "polygon": [[0, 0], [1, 0], [0, 1]]}]},
            "keep_out[0]",
            "exactly one",
        ),
        ({"keep_out": [{"box": [3, 0, 2, 1]}]}, "keep_out[0].box", "is degenerate"),
        ({"keep_out": [{"box": [3, 0, "x", 1]}]}, "keep_out[0].box[2]", "must be a number"),
        ({"keep_out": [{"polygon": [[0, 0], [1, 1]]}]}, "keep_out[0].polygon", "at least 3 vertices"),
        ({"keep_out": [{"polygon": [[0, 0], [1, 1], [2, 2]]}]}, "keep_out[0].polygon", "zero area"),
        (
            {"keep_out": [{"polygon": [[5, 0], [7, 2], [7, 0], [5, 3]]}]},
            "keep_out[0].polygon",
            "intersects itself (edges 0 and 2)",
        ),
        ({"keep_out": [{"box": [0.5, 0.5, 2, 2]}]}, "keep_out[0]", "contains the robot's start (1.0, 1.0)"),
        (
            {"keep_out": [{"name": "a", "box": [5, 0, 6, 1]}, {"name": "a", "box": [6, 0, 7, 1]}]},
            "keep_out[1].name",
            "duplicate",
        ),
        ({"report": "pigeon"}, "report.kind", "must be one of log, file, topic"),
        ({"report": "topic"}, "report.kind", "need a ROS world"),
        ({"report": {"kind": "log", "path": "x.jsonl"}}, "report.path", "only file reports have a path"),
        ({"viz": "hologram"}, "viz", "must be one of terminal, rerun, none"),
        ({"targets": "umbrella"}, "targets", "must be a list"),
        ({"targets": ["unicorn"]}, "targets[0]", "names no object id or label of scene 'two_rooms'"),
        ({"success_radius_m": -1}, "success_radius_m", "must be > 0 m"),
        ({"reasoner": "oracle"}, "reasoner.kind", "must be one of embedded, openai, llamacpp"),
        (
            {"reasoner": {"kind": "embedded", "model": "x"}},
            "reasoner.model",
            "not an option of the 'embedded'",
        ),
        ({"reasoner": {"kind": "openai", "api_key": "sk"}}, "reasoner.api_key", "unknown key"),
        (
            {"reasoner": {"kind": "openai", "base_url": "localhost:8080"}},
            "reasoner.base_url",
            "http:// or https://",
        ),
        ({"reasoner": {"kind": "llamacpp", "model_path": "no.gguf"}}, "reasoner.model_path", "no such file"),
        ({"reasoner": {"kind": "openai", "timeout_s": 0}}, "reasoner.timeout_s", "must be > 0 s"),
    ],
)
def test_every_error_names_the_file_the_field_and_the_reason(
    folder: Path, fields, field_path, reason
) -> None:
    with pytest.raises(MissionFileError) as caught:
        load(folder, mission(**fields))
    error = caught.value
    assert error.file == str(folder / "mission.yaml")
    assert error.field_path == field_path, error
    assert reason in error.reason, error
    assert str(error).startswith(f"{folder / 'mission.yaml'}: {field_path}: ")


def test_missing_keys_and_bad_documents(folder: Path) -> None:
    with pytest.raises(MissionFileError, match=r"mission.yaml: instruction: missing required key"):
        load(folder, {"world": {"sim": {"scene": "apartment_1"}}})
    with pytest.raises(MissionFileError, match=r"<root>: must be a mapping, got list"):
        load(folder, "- a\n- b\n")
    with pytest.raises(MissionFileError, match=r"<yaml>: YAML syntax error at line 2.*duplicate key 'viz'"):
        load(folder, "viz: none\nviz: rerun\n")
    with pytest.raises(MissionFileError, match=r"<yaml>: YAML syntax error at line"):
        load(folder, "instruction: [unclosed\n")
    with pytest.raises(MissionFileError, match=r"<file>: cannot read the file"):
        load_mission_file(folder / "absent.yaml")


def test_a_ros_mission_hands_its_parameters_to_the_node(folder: Path) -> None:
    (folder / "node.yaml").write_text(yaml.safe_dump({"mission": {"time_limit_s": 42.0}}))
    spec = load(folder, {"instruction": "Find me an umbrella.", "world": {"ros": {"params": "node.yaml"}}})
    assert isinstance(spec.world, RosWorld)
    assert spec.world.params.mission.time_limit_s == 42.0 and spec.world.params_source == str(
        folder / "node.yaml"
    )
    assert (spec.time_budget_s, spec.report.kind, spec.viz) == (None, "topic", "none")
    inline = load(
        folder,
        {
            "instruction": "Find me an umbrella.",
            "world": {"ros": {"params": {"robot": {"scan_source": "cloud"}}, "use_sim_time": True}},
            "time_budget_s": 90,
            "report": "log",
        },
    )
    assert inline.world.params.robot.scan_source == "cloud" and inline.world.params.use_sim_time is True
    assert inline.time_budget_s == 90.0 and inline.report.kind == "log"
    with pytest.raises(MissionFileError, match="a ROS mission has no simulator run"):
        inline.sim_config()


@pytest.mark.parametrize(
    ("fields", "field_path", "reason"),
    [
        ({"keep_out": []}, "keep_out", "not supported for a ROS world"),
        ({"target_budgets_s": {"mug": 3}}, "target_budgets_s", "not supported for a ROS world"),
        ({"targets": ["mug"]}, "targets", "not supported for a ROS world"),
        ({"viz": "terminal"}, "viz", "watched on the node's topics"),
        ({"report": "file"}, "report.kind", "reports on /vlnav/report"),
        ({"world": {"ros": {"params": {"mission": {"tick_hz": -1}}}}}, "world.ros.params", "tick_hz"),
        ({"world": {"ros": {"params": "absent.yaml"}}}, "world.ros.params", "cannot read"),
        ({"world": {"ros": {"params": 5}}}, "world.ros.params", "parameter file path or a mapping"),
        ({"world": {"ros": {"use_sim_time": "yes"}}}, "world.ros.use_sim_time", "true or false"),
    ],
)
def test_ros_missions_refuse_what_the_node_does_not_apply(folder: Path, fields, field_path, reason) -> None:
    data = {"instruction": "Find me an umbrella.", "world": {"ros": {}}, **fields}
    with pytest.raises(MissionFileError) as caught:
        load(folder, data)
    assert caught.value.field_path == field_path and reason in caught.value.reason, caught.value


def test_from_dict_resolves_relative_to_base_dir(folder: Path) -> None:
    spec = mission_from_dict(mission(), source="<script>", base_dir=folder)
    assert spec.source == "<script>" and Path(spec.world.scene).is_file()
    with pytest.raises(MissionFileError, match=r"^<script>: viz: "):
        mission_from_dict(mission(viz=1), source="<script>", base_dir=folder)


@pytest.mark.parametrize("name", ["rain.yaml", "keep_out.yaml", "openai.yaml", "ros_robot.yaml"])
def test_the_documented_examples_are_valid(name: str) -> None:
    spec = load_mission_file(DOCS / name)
    assert spec.instruction.startswith("Today's weather report indicates rain")


def test_the_keep_out_example_zones_stay_clear_of_the_start() -> None:
    spec = load_mission_file(DOCS / "keep_out.yaml")
    assert [zone.name for zone in spec.keep_out] == ["garage", "wet floor"]
    assert dict(spec.target_budgets_s) == {"umbrella": 240.0, "rain jacket": 300.0, "rain boots": 300.0}


# --- the controller's per-target budget helpers (what target_budgets_s drives) -------------------

UMBRELLA = Target(name="umbrella", prompts=["umbrella", "brolly"])
MUG = Target(name="mug", prompts=["mug", "coffee mug"])
PLAN = Plan(
    targets=[UMBRELLA, MUG],
    subtasks=[
        GoToTask(target="mug", node_id="obj_3"),
        ExploreTask(prompts=["umbrella", "brolly", "mug", "coffee mug"], for_targets=["umbrella", "mug"]),
        ExploreTask(prompts=["cup"], for_targets=["mug"]),
    ],
)


def test_budget_for_matches_names_and_prompts_case_insensitively() -> None:
    budgets = (("Coffee  Mug", 30.0), ("umbrella", 10.0), ("mug", 99.0))
    assert budget_for(MUG, budgets) == 30.0  # first match wins: a prompt of the mug
    assert budget_for(UMBRELLA, budgets) == 10.0
    assert budget_for(Target(name="jacket", prompts=["jacket"]), budgets) is None


def test_drop_given_up_removes_only_the_given_up_work() -> None:
    assert drop_given_up(PLAN, []) == PLAN.subtasks
    kept = drop_given_up(PLAN, ["MUG"])
    assert kept == [ExploreTask(prompts=["umbrella", "brolly"], for_targets=["umbrella"])]
    only_prompts_of_the_gone = Plan(
        targets=[UMBRELLA, MUG], subtasks=[ExploreTask(prompts=["mug"], for_targets=["umbrella", "mug"])]
    )
    # Nothing of its own left to look for: the explore falls back to its remaining targets' prompts.
    assert drop_given_up(only_prompts_of_the_gone, ["mug"]) == [
        ExploreTask(prompts=["umbrella", "brolly"], for_targets=["umbrella"])
    ]
    assert drop_given_up(PLAN, ["mug", "umbrella"]) == []
