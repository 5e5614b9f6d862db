import json
import math

import numpy as np

from executive.run_folder import RunFolder, default_run_dir


def test_default_run_dir_is_unique(tmp_path) -> None:
    first = default_run_dir(tmp_path)
    first.mkdir()
    second = default_run_dir(tmp_path)
    assert second != first and second.parent == tmp_path


def test_events_and_calls_are_flushed_line_by_line_and_json_safe(tmp_path) -> None:
    folder = RunFolder(tmp_path / "run")
    folder.event(1.23456, "goal_selected", xy=np.array([1.0, 2.0]), score=np.float32(0.5), bad=math.inf)
    # Readable before close: nothing is lost if the process dies mid-mission.
    line = json.loads((tmp_path / "run" / "events.jsonl").read_text().strip())
    assert line == {"t": 1.235, "event": "goal_selected", "xy": [1.0, 2.0], "score": 0.5, "bad": None}
    folder.reasoner_call({"prompt": "p", "latency_ms": np.int64(12)})
    assert json.loads((tmp_path / "run" / "reasoner_calls.jsonl").read_text()) == {
        "prompt": "p",
        "latency_ms": 12,
    }
    folder.close()
    folder.close()
    assert (tmp_path / "run" / "images").is_dir()
    assert folder.episode_path.name == "episode.json" and folder.recording_path.name == "recording.rrd"
