"""The room-segmentation figure on the built-in indoor scenes (done-when: IoU >= 0.7 for >= 80 %)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from memory.rooms import RoomRegion, RoomSegmentation
from memory.rooms_eval import (
    GOAL_FRACTION,
    IOU_THRESHOLD,
    evaluate_scene,
    explored_state,
    indoor_scene_names,
    main,
    score_segmentation,
)
from sim.scenes import load_scene

SCENES = ["apartment_1", "apartment_2", "hallway", "office"]


def test_the_four_indoor_scenes_are_built_in() -> None:
    assert set(SCENES) <= set(indoor_scene_names())


@pytest.mark.parametrize("name", SCENES)
def test_segmentation_recovers_the_ground_truth_rooms(name: str) -> None:
    result = evaluate_scene(load_scene(name))
    assert result.gt_rooms == len(load_scene(name).rooms)
    assert result.fraction >= GOAL_FRACTION, [m for m in result.matches if m.iou < IOU_THRESHOLD]
    assert result.goal_met


def test_explored_state_is_known_inside_the_bounds_only() -> None:
    scene = load_scene("apartment_1")
    grid = explored_state(scene, 0.1)
    inside = grid.state[5:-5, 5:-5]  # the 0.5 m margin is 5 cells
    assert not np.any(inside == UNKNOWN)
    assert np.all(grid.state[:5, :] == UNKNOWN)
    # A wall and a free spot where the file puts them.
    assert grid.state[tuple(grid.world_to_cell([5.0, 1.0]))] == OCCUPIED
    assert grid.state[tuple(grid.world_to_cell([6.5, 2.5]))] == FREE


def test_scoring_matches_rooms_one_to_one() -> None:
    scene = load_scene("apartment_1")
    grid = explored_state(scene, 0.1)
    # One predicted room covering the whole map: at most one ground-truth room can match it.
    labels = np.where(grid.state != UNKNOWN, 1, 0).astype(np.int32)
    region = RoomRegion(1, labels == 1, float(labels.sum()) * 0.01, 0.0, (9.0, 6.5))
    result = score_segmentation(scene, grid, RoomSegmentation(labels, (region,), 0.1, grid.origin))
    assert result.predicted_rooms == 1
    assert sum(m.predicted_id == 1 for m in result.matches) == 1
    assert result.recovered == 0 and not result.goal_met


def test_command_prints_the_figure_and_writes_json(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "rooms.json"
    assert main(["apartment_1", "--resolution", "0.1", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "apartment_1" in text and "met" in text
    [record] = json.loads(out.read_text())
    assert record["scene"] == "apartment_1" and record["goal_met"] is True
