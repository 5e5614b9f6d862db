"""Whole missions in the real simulator on small two-room scenes: exploration, and an instruction."""

import json

import pytest
import yaml

from executive.runner import SimRunConfig, run_in_simulation

SCENE = {
    "name": "two_rooms",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],
    "rooms": [{"name": "west", "box": [0.0, 0.0, 4.0, 4.0]}, {"name": "east", "box": [4.0, 0.0, 8.0, 4.0]}],
    "furniture": [{"label": "table", "box": [6.0, 1.0, 7.0, 2.0], "height": 0.75, "color": "brown"}],
    "objects": [
        {"id": "mug_1", "label": "mug", "position": [6.5, 1.5], "size": [0.1, 0.1, 0.1], "color": "white"}
    ],
}


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "two_rooms.yaml"
    path.write_text(yaml.safe_dump(SCENE))
    return path


def test_exploration_run_covers_the_scene_and_writes_the_run_folder(tmp_path, scene_file) -> None:
    out = tmp_path / "run"
    output = run_in_simulation(
        SimRunConfig(
            scene=str(scene_file),
            method="frontier",
            viz="rerun",
            out=out,
            cameras=False,
            time_limit_s=200.0,
            seed=3,
        )
    )
    assert output.record.success, output.record.extra
    assert output.coverage >= 0.95
    assert output.record.time_s < 200.0 and output.record.path_length_m > 2.0
    for name in ("episode.json", "events.jsonl", "reasoner_calls.jsonl", "recording.rrd", "map.png"):
        assert (out / name).exists(), name
    episode = json.loads((out / "episode.json").read_text())
    assert episode["scene"] == "two_rooms" and episode["method"] == "frontier" and episode["seed"] == 3
    assert episode["extra"]["coverage"] == pytest.approx(output.coverage, abs=1e-4)
    events = [json.loads(line)["event"] for line in (out / "events.jsonl").read_text().splitlines()]
    assert events[0] == "mission_started" and events[-1] == "mission_ended" and "path_planned" in events


def test_same_seed_same_record(tmp_path, scene_file) -> None:
    records = []
    for name in ("a", "b"):
        config = SimRunConfig(
            scene=str(scene_file),
            method="frontier",
            viz="none",
            out=tmp_path / name,
            cameras=False,
            time_limit_s=60.0,
        )
        record = run_in_simulation(config).record.to_json()
        record.pop("wall_s")
        record["extra"].pop("tick_overruns", None)  # wall-clock, not behaviour
        records.append(record)
    assert records[0] == records[1]


def test_unknown_method_and_viz_are_rejected() -> None:
    with pytest.raises(ValueError, match="not available for exploration missions"):
        SimRunConfig(scene="apartment_1", method="warp-drive")
    with pytest.raises(ValueError, match="not available for instruction missions"):
        SimRunConfig(scene="apartment_1", instruction="Find a mug.", method="warp-drive")
    with pytest.raises(ValueError, match="give --instruction too"):
        SimRunConfig(scene="apartment_1", method="frontier", targets=("mug",))
    with pytest.raises(ValueError, match="viz must be one of"):
        SimRunConfig(scene="apartment_1", viz="hologram")


RAIN_SCENE = {
    "name": "hall_and_study",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],
    "rooms": [{"name": "hall", "box": [0.0, 0.0, 4.0, 4.0]}, {"name": "study", "box": [4.0, 0.0, 8.0, 4.0]}],
    "furniture": [],
    "objects": [
        {
            "id": "cane_1",
            "label": "walking cane",
            "position": [2.5, 3.2],
            "size": [0.05, 0.05, 0.9],
            "color": "brown",
        },
        {
            "id": "umbrella_1",
            "label": "umbrella",
            "position": [6.5, 1.5],
            "size": [0.15, 0.15, 0.9],
            "color": "navy",
            "attributes": ["folding"],
        },
    ],
}
RAIN = "It is raining outside. Find me an umbrella."


def _rain_run(tmp_path, name, method="vlnav"):
    scene = tmp_path / "hall_and_study.yaml"
    scene.write_text(yaml.safe_dump(RAIN_SCENE))
    config = SimRunConfig(
        scene=str(scene),
        instruction=RAIN,
        targets=("umbrella",),
        method=method,
        viz="none",
        out=tmp_path / name,
        time_limit_s=120.0,
        seed=1,
    )
    return run_in_simulation(config)


def test_instruction_mission_finds_reports_and_replays_the_same(tmp_path) -> None:
    output = _rain_run(tmp_path, "a")
    record = output.record
    assert record.success and record.failure_cause is None, record.extra
    assert (record.targets_found, record.false_reports) == (1, 0)
    assert record.extra["matched"] == {"umbrella": "umbrella_1"}
    [report] = record.extra["reports"]
    assert (report["target"], report["label"]) == ("umbrella", "umbrella")
    assert record.extra["replans"] >= 1 and record.extra["targets"] == ["umbrella"]
    calls = [json.loads(line) for line in (tmp_path / "a" / "reasoner_calls.jsonl").read_text().splitlines()]
    assert len(calls) == record.reasoner_calls >= 3
    assert [c["call"] for c in calls][:1] == ["decompose"] and {"replan", "verify"} <= {
        c["call"] for c in calls
    }
    assert all(c["valid"] for c in calls)
    events = [json.loads(line) for line in (tmp_path / "a" / "events.jsonl").read_text().splitlines()]
    reported = [e for e in events if e["event"] == "target_reported"]
    assert [e["node"] for e in reported] == [report["node"]]
    first, second = record.to_json(), _rain_run(tmp_path, "b").record.to_json()
    for record in (first, second):
        record.pop("wall_s")
        record["extra"].pop("tick_overruns", None)  # wall-clock, not behaviour
    assert first == second


def test_the_oracle_drives_to_the_known_target_through_unmapped_space(tmp_path) -> None:
    record = _rain_run(tmp_path, "oracle", method="oracle").record
    assert record.success and record.extra["matched"] == {"umbrella": "umbrella_1"}, record.extra
    assert record.extra["targets"] == ["umbrella"]
    events = [json.loads(line) for line in (tmp_path / "oracle" / "events.jsonl").read_text().splitlines()]
    # Its first plan is already the go-to: it never plans to explore for a target it knows.
    plans = [e for e in events if e["event"] == "plan"]
    assert plans and all(p["subtasks"] in ([], ["go_to(umbrella, obj_1)"]) for p in plans), plans
    # Near the tour's length: it goes straight there (door at x = 4, 1.5..2.7 m).
    assert record.shortest_path_m is not None
    assert record.path_length_m <= 1.5 * record.shortest_path_m + 1.0
