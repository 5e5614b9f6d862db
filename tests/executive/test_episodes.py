"""The benchmark's run_episode on a tiny scene (real simulator, real reasoner)."""

import json

import yaml

from executive.episodes import BENCH_TICK_HZ, RUNS_ENV, run_episode
from sim.tasks import EpisodeSpec

SCENE = {
    "name": "one_room",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 5.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [],
    "rooms": [{"name": "room", "box": [0.0, 0.0, 5.0, 4.0]}],
    "furniture": [],
    "objects": [
        {
            "id": "umbrella_1",
            "label": "umbrella",
            "position": [3.5, 2.5],
            "size": [0.1, 0.1, 0.9],
            "color": "black",
            "attributes": ["waterproof"],
        },
    ],
}


def _spec(tmp_path) -> EpisodeSpec:
    path = tmp_path / "one_room.yaml"
    path.write_text(yaml.safe_dump(SCENE))
    return EpisodeSpec(
        "adhoc", "rain", str(path), "one_room", "It is raining; find my umbrella.", ("umbrella",), 120.0, 1.5
    )


def test_run_episode_returns_the_record_and_keeps_run_folders_only_when_asked(tmp_path, monkeypatch) -> None:
    monkeypatch.delenv(RUNS_ENV, raising=False)
    record = run_episode(_spec(tmp_path), "vlnav", 0, 7)
    assert record["success"] and record["scene"] == "one_room" and record["seed"] == 7
    assert record["method"] == "vlnav" and record["episode"] == "rain"
    json.dumps(record)
    runs = tmp_path / "runs"
    monkeypatch.setenv(RUNS_ENV, str(runs))
    run_episode(_spec(tmp_path), "frontier", 1, 7)
    assert (runs / "adhoc" / "rain" / "frontier" / "trial1" / "episode.json").exists()


def test_benchmark_episodes_tick_at_the_bench_rate(tmp_path, monkeypatch) -> None:
    runs = tmp_path / "runs"
    monkeypatch.setenv(RUNS_ENV, str(runs))
    run_episode(_spec(tmp_path), "frontier", 0, 3)
    config = json.loads((runs / "adhoc" / "rain" / "frontier" / "trial0" / "run.json").read_text())
    assert config["tick_hz"] == BENCH_TICK_HZ == 5.0
