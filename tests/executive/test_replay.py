"""Record and replay: the replay reasoner, run.json round trips, and a recorded mission replayed
to the identical record (and loudly not, when the recording or the record was tampered with)."""

import dataclasses
import json
import shutil
from pathlib import Path

import pytest
import yaml

from executive.cli import main
from executive.keep_out import KeepOutZone
from executive.plan import ExploreTask, MemorySummary, Plan, Target
from executive.planner import TaskPlanner
from executive.reasoners.fake import ScriptedReasoner
from executive.reasoners.protocol import Candidate, ReasonerError, Verification
from executive.replay import (
    ReplayError,
    ReplayMismatchError,
    ReplayReasoner,
    load_run_config,
    record_differences,
    replay_run,
)
from executive.runner import SimRunConfig, run_in_simulation

UMBRELLA = Target(name="umbrella", prompts=["umbrella"])
PLAN = Plan(targets=[UMBRELLA], subtasks=[ExploreTask(prompts=["umbrella"], for_targets=["umbrella"])])
NO_TARGETS = Plan(targets=[], subtasks=[], done=True)  # valid JSON, refused by the planner's check
CANDIDATES = [Candidate(node_id="obj_1", label="umbrella", confidence=0.8)]
CHOSEN = Verification(node_id="obj_1", scores={"obj_1": 0.9}, reason="navy, folding")


def recorded_calls() -> list[dict]:
    """A planner session with an invalid answer, its re-ask, and a verification."""
    scripted = ScriptedReasoner(decompose=[NO_TARGETS, PLAN], verify=[CHOSEN])
    planner = TaskPlanner(scripted, fallback=scripted)
    planner.first_plan("Find me an umbrella.", MemorySummary())
    planner.verify(UMBRELLA, CANDIDATES)
    return json.loads(json.dumps(planner.calls))


def comparable(calls: list[dict]) -> list[dict]:
    return [{k: v for k, v in call.items() if k not in ("backend", "latency_ms")} for call in calls]


def test_a_replayed_planner_session_makes_the_same_calls_and_gets_the_same_answers() -> None:
    calls = recorded_calls()
    assert [(c["call"], c["valid"]) for c in calls] == [
        ("decompose", False),
        ("decompose", True),
        ("verify", True),
    ]
    replay = ReplayReasoner(calls)
    planner = TaskPlanner(replay, fallback=replay)
    assert planner.first_plan("Find me an umbrella.", MemorySummary()) == PLAN
    assert planner.verify(UMBRELLA, CANDIDATES) == CHOSEN
    # The invalid answer came back as the same validation error, so the re-ask carried it as feedback.
    assert comparable(planner.calls) == comparable(calls)
    assert calls[1]["inputs"]["feedback"] == calls[0]["error"]
    assert replay.remaining == 0 and replay.mismatch is None


def test_another_call_kind_fails_loudly_and_stays_failed() -> None:
    replay = ReplayReasoner(recorded_calls())
    with pytest.raises(ReplayMismatchError, match="reasoner call 0: asked verify, recorded decompose"):
        replay.verify(UMBRELLA, CANDIDATES)
    with pytest.raises(ReplayMismatchError):
        replay.decompose("Find me an umbrella.", MemorySummary())
    assert replay.mismatch == "reasoner call 0: asked verify, recorded decompose"


def test_other_inputs_than_recorded_fail_loudly() -> None:
    calls = recorded_calls()
    with pytest.raises(ReplayMismatchError, match=r"instruction 'Find a mug\.'"):
        ReplayReasoner(calls).decompose("Find a mug.", MemorySummary())
    other = [Candidate(node_id="obj_2", label="umbrella", confidence=0.8)]
    replay = ReplayReasoner(calls)
    with pytest.raises(ReasonerError):
        replay.decompose("Find me an umbrella.", MemorySummary())  # the recorded invalid answer
    replay.decompose("Find me an umbrella.", MemorySummary())
    with pytest.raises(
        ReplayMismatchError, match=r"reasoner call 2: candidates \['obj_2'\], recorded \['obj_1'\]"
    ):
        replay.verify(UMBRELLA, other)


def test_calls_beyond_the_recording_are_counted_not_invented() -> None:
    replay = ReplayReasoner([])
    with pytest.raises(ReasonerError, match="holds no more calls"):
        replay.label_room(["sofa"])
    assert replay.extra_calls == 1 and replay.mismatch is None


def test_record_differences_ignores_wall_clock_fields() -> None:
    a = {"spl": 1.0, "wall_s": 3.0, "extra": {"ticks": 10, "tick_overruns": 0, "reports": [1]}}
    b = {"spl": 0.5, "wall_s": 9.0, "extra": {"ticks": 10, "tick_overruns": 4, "reports": [1], "new": 2}}
    assert record_differences(a, b) == ["extra.new: '<missing>' -> 2", "spl: 1.0 -> 0.5"]
    assert record_differences(a, a) == []


def test_run_json_round_trips_into_the_same_config(tmp_path: Path) -> None:
    config = SimRunConfig(
        scene="apartment_1",
        instruction="Find me an umbrella.",
        targets=("umbrella",),
        start=(1.0, 2.0, 0.5),
        out=tmp_path / "run",
        target_budgets_s=(("umbrella", 30.0),),
        keep_out=(KeepOutZone.box("rug", 2.0, 0.0, 3.0, 1.9),),
        reasoner_options={},
    )
    data = {k: (str(v) if isinstance(v, Path) else v) for k, v in dataclasses.asdict(config).items()}
    (tmp_path / "run.json").write_text(json.dumps(data))
    assert load_run_config(tmp_path) == config
    (tmp_path / "run.json").write_text(json.dumps({**data, "warp": 9}))
    with pytest.raises(ReplayError, match=r"unknown fields \['warp'\]"):
        load_run_config(tmp_path)
    (tmp_path / "run.json").write_text(json.dumps({**data, "viz": "hologram"}))
    with pytest.raises(ReplayError, match="viz must be one of"):
        load_run_config(tmp_path)
    with pytest.raises(ReplayError, match="cannot read the run's configuration"):
        load_run_config(tmp_path / "absent")


SCENE = {
    "name": "hall_and_study",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],
    "objects": [
        {
            "id": "umbrella_1",
            "label": "umbrella",
            "position": [6.5, 1.5],
            "size": [0.15, 0.15, 0.9],
            "color": "navy",
        },
        {
            "id": "cane_1",
            "label": "walking cane",
            "position": [2.5, 3.2],
            "size": [0.05, 0.05, 0.9],
            "color": "brown",
        },
    ],
}


@pytest.fixture(scope="module")
def recorded_run(tmp_path_factory) -> Path:
    """A small recorded mission: an umbrella found, a mug given up, a zone kept out of."""
    folder = tmp_path_factory.mktemp("replay")
    scene = folder / "hall_and_study.yaml"
    scene.write_text(yaml.safe_dump(SCENE))
    config = SimRunConfig(
        scene=str(scene),
        instruction="It is raining outside. Find me an umbrella and a mug.",
        targets=("umbrella",),
        viz="none",
        out=folder / "run",
        time_limit_s=60.0,
        seed=1,
        target_budgets_s=(("mug", 5.0),),
        keep_out=(KeepOutZone.box("rug", 2.0, 0.0, 3.0, 1.9),),
    )
    record = run_in_simulation(config).record
    assert record.success and record.extra["given_up"] == {"mug": 5.0}, record.extra
    return folder / "run"


def test_a_recorded_mission_replays_to_the_identical_record(
    recorded_run: Path, tmp_path: Path, capsys
) -> None:
    out = tmp_path / "replay"
    assert main(["replay", str(recorded_run), "--out", str(out)]) == 0
    assert "identical: the replayed episode record equals the original" in capsys.readouterr().out
    original = json.loads((recorded_run / "episode.json").read_text())
    replayed = json.loads((out / "episode.json").read_text())
    for record in (original, replayed):
        record.pop("wall_s")
        record["extra"].pop("tick_overruns")
    assert replayed == original and original["reasoner_calls"] >= 3
    calls = [json.loads(line) for line in (out / "reasoner_calls.jsonl").read_text().splitlines()]
    assert {c["backend"] for c in calls} == {"ReplayReasoner"}
    assert (out / "run.json").is_file() and json.loads((out / "run.json").read_text())["out"] == str(out)


def test_a_tampered_recording_diverges_loudly(recorded_run: Path, tmp_path: Path, capsys) -> None:
    run = tmp_path / "run"
    shutil.copytree(recorded_run, run)
    lines = (run / "reasoner_calls.jsonl").read_text().splitlines()
    first = json.loads(lines[0])
    assert first["call"] == "decompose"
    lines[0] = json.dumps({**first, "call": "verify"})
    (run / "reasoner_calls.jsonl").write_text("\n".join(lines) + "\n")
    with pytest.raises(ReplayMismatchError, match="reasoner call 0: asked decompose, recorded verify"):
        replay_run(run, out=tmp_path / "replay1")
    assert main(["replay", str(run), "--out", str(tmp_path / "replay2")]) == 1
    assert "diverged from the recording" in capsys.readouterr().out


def test_a_record_that_differs_is_reported_field_by_field(recorded_run: Path, tmp_path: Path) -> None:
    run = tmp_path / "run"
    shutil.copytree(recorded_run, run)
    episode = json.loads((run / "episode.json").read_text())
    true_length = episode["path_length_m"]
    (run / "episode.json").write_text(json.dumps({**episode, "path_length_m": 99.0}))
    result = replay_run(run)
    assert result.replay_dir == tmp_path / "run-replay"
    assert result.differences == [f"path_length_m: 99.0 -> {true_length!r}"] and not result.identical
