"""The Python mission API on a tiny two-room scene: start/status/wait, reports, keep-out zones,
per-target budgets (the controller's give-up hook), cancel, and the ``vlnav mission`` command."""

import json
import logging
from pathlib import Path

import numpy as np
import pytest
import yaml

from executive.api import Mission, MissionBusyError, ReportSink, RunFolderExistsError
from executive.cli import main
from executive.keep_out import KeepOutZone
from executive.mission_file import MissionFileError, ReportSpec

SCENE = {
    "name": "hall_and_study",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],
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
# Across the straight way from the start (1, 1) to the door (x = 4, y 1.5..2.7).
RUG = [2.0, 0.0, 3.0, 1.9]
UMBRELLA_AND_MUG = "It is raining outside. Find me an umbrella and a mug."


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    (tmp_path / "hall_and_study.yaml").write_text(yaml.safe_dump(SCENE))
    return tmp_path


def mission_data(**fields):
    data = {
        "name": "tiny",
        "instruction": UMBRELLA_AND_MUG,
        "world": {"sim": {"scene": "hall_and_study.yaml", "seed": 1}},
        "viz": "none",
        "targets": ["umbrella"],
    }
    data.update(fields)
    return data


def events(run_dir: Path) -> list[dict]:
    return [json.loads(line) for line in (run_dir / "events.jsonl").read_text().splitlines()]


def test_a_mission_runs_in_the_background_avoids_zones_and_gives_up_a_target(folder: Path) -> None:
    mission = Mission.from_dict(
        mission_data(
            time_budget_s=60,
            target_budgets_s={"mug": 5},  # there is no mug: given up, the umbrella is still found
            keep_out=[{"name": "rug", "box": RUG}],
            report="file",
        ),
        base_dir=folder,
    )
    handle = mission.start(out=folder / "run")
    assert handle.status().state in ("starting", "running")
    with pytest.raises(TimeoutError, match="still running"):
        handle.wait(timeout=0.01)
    with pytest.raises(MissionBusyError):
        mission.start(out=folder / "other")
    record = handle.wait(timeout=120.0)

    # The umbrella is reported after the mug was given up: the mission went on with the others.
    assert record.success and record.targets_found == 1, record.extra
    assert record.extra["outcome"] == "failed" and record.extra["given_up"] == {"mug": 5.0}
    names = [e["event"] for e in events(handle.run_dir)]
    assert names.index("target_given_up") < names.index("target_reported")
    status = handle.status()
    assert (status.state, status.outcome, status.failure_cause) == ("finished", "failed", "timeout")
    assert (status.reported, status.given_up, status.targets) == (
        ("umbrella",),
        ("mug",),
        ("umbrella", "mug"),
    )

    reports = [json.loads(line) for line in (handle.run_dir / "reports.jsonl").read_text().splitlines()]
    assert [(r["event"], r["target"]) for r in reports] == [
        ("target_given_up", "mug"),
        ("target_reported", "umbrella"),
    ]
    assert all(r["mission"] == "tiny" for r in reports)

    trajectory = np.asarray(handle.output.result.trajectory)
    assert len(trajectory) > 20 and record.path_length_m > 3.0
    assert not KeepOutZone.box("rug", *RUG).contains(trajectory).any()
    run = json.loads((handle.run_dir / "run.json").read_text())
    assert run["keep_out"] == [{"name": "rug", "polygon": [[2.0, 0.0], [3.0, 0.0], [3.0, 1.9], [2.0, 1.9]]}]
    with pytest.raises(RunFolderExistsError):
        mission.start(out=handle.run_dir)


def test_a_budget_that_runs_out_mid_subtask_preempts_it(folder: Path) -> None:
    handle = Mission.from_dict(
        mission_data(time_budget_s=12, target_budgets_s={"brolly": 5}), base_dir=folder
    ).start(out=folder / "run")
    record = handle.wait(timeout=120.0)
    log = events(folder / "run")
    given_up = next(i for i, e in enumerate(log) if e["event"] == "target_given_up")
    assert log[given_up]["target"] == "umbrella"  # matched through its prompt "brolly"
    ended = log[given_up + 1]
    assert ended["event"] == "subtask_ended" and ended["kind"] == "go_to"
    assert ended["reason"] == "the time budget of its targets ran out"
    swaps = [e["new"] for e in log[given_up:] if e["event"] == "subtree_swapped"]
    # Later plans are compiled without the given-up target.
    explores = [name for name in swaps if name.startswith("Explore:")]
    assert explores and set(explores) == {"Explore:mug"}
    assert not any(e["event"] == "target_reported" for e in log)
    assert record.extra["outcome"] == "timed_out" and not record.success
    # Without the keep-out zone of the other test the robot takes the short way, across the rug.
    assert KeepOutZone.box("rug", *RUG).contains(np.asarray(handle.output.result.trajectory)).any()


def test_cancel_before_the_first_tick_ends_the_mission_cancelled(folder: Path) -> None:
    handle = Mission.from_dict(mission_data(), base_dir=folder).start(out=folder / "run")
    handle.cancel()
    record = handle.wait(timeout=60.0)
    assert record.extra["outcome"] == "cancelled" and record.failure_cause == "cancelled"
    assert record.extra["ticks"] == 0 and handle.status().outcome == "cancelled"


def test_ros_missions_are_not_run_through_the_api(folder: Path) -> None:
    mission = Mission.from_dict({"instruction": "Find a mug.", "world": {"ros": {}}}, base_dir=folder)
    with pytest.raises(MissionFileError, match="the Python API runs simulated missions"):
        mission.start()


def test_log_reports_go_to_the_reports_logger(tmp_path: Path, caplog) -> None:
    sink = ReportSink(ReportSpec("log"), tmp_path, "m")
    with caplog.at_level(logging.INFO, logger="vlnav.reports"):
        sink(3.25, "target_reported", {"target": "umbrella", "label": "umbrella", "node": "obj_1"})
        sink(4.0, "target_given_up", {"target": "mug", "budget_s": 4.0, "after_s": 4.0})
        sink(5.0, "plan", {"targets": ["mug"]})
    assert caplog.messages == [
        "m: reported 'umbrella': umbrella (obj_1) at t=3.2 s",
        "m: gave up 'mug' after 4.0 s (its time budget ran out)",
    ]
    assert not (tmp_path / "reports.jsonl").exists()
    with pytest.raises(ValueError, match="log or file"):
        ReportSink(ReportSpec("topic"), tmp_path, "m")


def test_the_mission_command_checks_files_and_names_errors(folder: Path, capsys) -> None:
    good = folder / "good.yaml"
    good.write_text(yaml.safe_dump(mission_data()))
    assert main(["mission", "--check", str(good)]) == 0
    assert "valid (simulated mission 'tiny')" in capsys.readouterr().out
    good.write_text(yaml.safe_dump(mission_data(instruction="It is raining outside. Find me an umbrella.")))
    assert main(["mission", str(good), "--out", str(folder / "run")]) == 0
    out = capsys.readouterr().out
    assert "tiny · hall_and_study · vlnav · succeeded" in out and "reported 'umbrella'" in out
    assert f"run folder: {folder / 'run'}" in out and (folder / "run" / "episode.json").is_file()
    assert main(["mission", str(good), "--out", str(folder / "run")]) == 2  # the folder holds a run
    assert "already holds a run" in capsys.readouterr().err
    bad = folder / "bad.yaml"
    bad.write_text(yaml.safe_dump(mission_data(viz="hologram")))
    assert main(["mission", str(bad)]) == 2
    assert f"vlnav mission: {bad}: viz: must be one of terminal, rerun, none" in capsys.readouterr().err


def test_a_ros_mission_is_handed_to_the_node(folder: Path, monkeypatch, capsys) -> None:
    pytest.importorskip("rclpy")
    import rclpy

    import executive.ros.node as ros_node
    from executive.api import run_ros_mission

    made = []

    class FakeNode:
        def __init__(self, params) -> None:
            self.params, self.instructions, self.closed = params, [], False
            made.append(self)

        def start(self) -> None: ...

        def start_mission(self, instruction: str) -> bool:
            self.instructions.append(instruction)
            return True

        def wait(self, timeout_s=None) -> bool:
            return True

        def cancel(self) -> bool:
            return False

        def status(self) -> dict:
            return {"outcome": "succeeded", "failure_cause": None}

        def close(self) -> None:
            self.closed = True

    monkeypatch.setattr(ros_node, "VlnavNode", FakeNode)
    monkeypatch.setattr(rclpy, "init", lambda *a, **k: None)
    monkeypatch.setattr(rclpy, "try_shutdown", lambda *a, **k: None)
    spec = Mission.from_dict(
        {"name": "on-robot", "instruction": "Find a mug.", "world": {"ros": {}}, "time_budget_s": 90},
        base_dir=folder,
    ).spec
    assert run_ros_mission(spec) == 0
    [node] = made
    assert node.instructions == ["Find a mug."] and node.closed
    assert node.params.mission.time_limit_s == 90.0
    assert "on-robot: succeeded" in capsys.readouterr().out
