import subprocess
import sys
from pathlib import Path

import numpy as np
import py_trees
import pytest

from executive.recording import RerunRecorder, grid_image, save_map_png, to_map_pixels
from memory.occupancy import FREE, OCCUPIED, OccupancyGrid
from memory.types import Pose2D
from trees.context import Goal, GoalSource, MissionContext
from trees.fakes import FakeRobot, ManualClock, ScriptedBehaviour, StraightLinePlanner
from trees.keys import BlackboardKeys

RERUN = Path(sys.executable).parent / "rerun"


def _ctx() -> MissionContext:
    grid = OccupancyGrid((20, 30), 0.1, origin=(-1.0, -1.0))
    grid.state[:10] = FREE
    grid.state[0] = OCCUPIED
    robot = FakeRobot(Pose2D(0.0, 0.0, 0.0))
    ctx = MissionContext(robot, ManualClock(), grid, StraightLinePlanner(), BlackboardKeys.for_mission("rec"))
    ctx.observation = robot.observe()
    return ctx


def test_grid_image_is_north_up_and_coloured_by_state() -> None:
    ctx = _ctx()
    img = grid_image(ctx.grid)
    assert img.shape == (20, 30, 3)
    assert tuple(img[-1, 0]) == (25, 25, 25)  # row 0 (south) is drawn at the bottom
    assert tuple(img[-2, 0]) == (235, 235, 235)
    assert tuple(img[0, 0]) == (128, 128, 128)


def test_map_pixels_match_the_image() -> None:
    grid = _ctx().grid
    px = to_map_pixels(grid, [(-1.0, -1.0), (2.0, 1.0)])
    np.testing.assert_allclose(px, [[0.0, 20.0], [30.0, 0.0]])


@pytest.mark.skipif(not RERUN.exists(), reason="rerun CLI not installed")
def test_recording_is_a_valid_rrd_with_the_fixed_entity_paths(tmp_path) -> None:
    ctx = _ctx()
    py_trees.blackboard.Blackboard.set(ctx.keys.goal, Goal((1.0, 0.5), GoalSource.FRONTIER, 0.7))
    py_trees.blackboard.Blackboard.set(ctx.keys.path, np.array([[0.0, 0.0], [1.0, 0.5]]))
    root = py_trees.composites.Sequence(
        "Root", memory=False, children=[ScriptedBehaviour("A", [py_trees.common.Status.RUNNING])]
    )
    recorder = RerunRecorder(tmp_path / "recording.rrd")
    try:
        for tick in range(1, 4):
            root.tick_once()
            recorder.on_tick(tick, ctx, root)
            ctx.clock.sleep(0.5)
    finally:
        recorder.close()
        for key in ctx.keys.all():
            py_trees.blackboard.Blackboard.unset(key)
    verify = subprocess.run(
        [str(RERUN), "rrd", "verify", str(tmp_path / "recording.rrd")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert verify.returncode == 0, verify.stderr
    printed = subprocess.run(
        [str(RERUN), "rrd", "print", str(tmp_path / "recording.rrd")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    for entity in ("/world/map", "/world/robot", "/world/path", "/world/goal", "/tree/graph", "/tree/status"):
        assert entity in printed.stdout


def test_map_png_is_written(tmp_path) -> None:
    ctx = _ctx()
    save_map_png(ctx.grid, [(0.0, 0.0), (1.0, 0.2)], tmp_path / "map.png", scale=2)
    import cv2

    img = cv2.imread(str(tmp_path / "map.png"))
    assert img is not None and img.shape == (40, 60, 3)
