"""``vlnav tree``: compile the mission tree for an instruction and draw it to a file.

The tree is built over fakes of the robot, clock and planner (nothing moves and nothing
connects), so drawing a tree needs neither the simulator nor a robot.
"""

from __future__ import annotations

from pathlib import Path

import py_trees

from memory.occupancy import OccupancyGrid
from memory.types import Pose2D
from sim.scenes import load_scene
from trees.context import MissionContext
from trees.display import draw_tree, tree_dot, tree_text
from trees.fakes import FakeRobot, ManualClock, StraightLinePlanner
from trees.keys import BlackboardKeys
from trees.policies import ClosestFrontierPolicy
from trees.subtrees.exploration import build_exploration

FORMATS = (".txt", ".dot", ".svg", ".png", ".pdf")


def compile_for_drawing(scene_name: str, instruction: str) -> py_trees.behaviour.Behaviour:
    """The mission tree the executive would run for ``instruction`` in ``scene_name``."""
    if instruction:
        raise ValueError("instruction trees need the task planner, which `vlnav tree` does not use yet")
    scene = load_scene(scene_name)
    grid = OccupancyGrid.from_bounds(scene.bounds, 0.1, margin_m=2.0)
    ctx = MissionContext(
        robot=FakeRobot(Pose2D(*scene.start)),
        clock=ManualClock(),
        grid=grid,
        planner=StraightLinePlanner(),
        keys=BlackboardKeys.for_mission("drawing"),
    )
    return build_exploration(ctx, ClosestFrontierPolicy())


def draw_tree_file(scene_name: str, instruction: str, out: Path) -> None:
    """Write the compiled tree to ``out``; the format follows the suffix (``FORMATS``)."""
    suffix = out.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"{out}: unknown tree format {suffix!r}; use one of {', '.join(FORMATS)}")
    root = compile_for_drawing(scene_name, instruction)
    out.parent.mkdir(parents=True, exist_ok=True)
    if suffix == ".txt":
        out.write_text(tree_text(root, show_status=False) + "\n")
    elif suffix == ".dot":
        out.write_text(tree_dot(root))
    else:
        draw_tree(root, str(out))
