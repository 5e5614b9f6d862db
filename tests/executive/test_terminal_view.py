import io

import py_trees
from py_trees.common import Status

from executive.terminal_view import TerminalView
from memory.occupancy import FREE, OccupancyGrid
from memory.types import Pose2D
from trees.context import Goal, GoalSource, MissionContext
from trees.fakes import FakeRobot, ManualClock, ScriptedBehaviour, StraightLinePlanner
from trees.keys import BlackboardKeys


def test_off_a_tty_it_prints_snapshots_with_tree_goal_and_events() -> None:
    grid = OccupancyGrid((10, 10), 0.1)
    grid.state[:5] = FREE
    robot = FakeRobot(Pose2D(0.2, 0.3, 0.0))
    ctx = MissionContext(robot, ManualClock(), grid, StraightLinePlanner(), BlackboardKeys.for_mission("tv"))
    ctx.observation = robot.observe()
    py_trees.blackboard.Blackboard.set(
        ctx.keys.goal, Goal((1.0, 2.0), GoalSource.FRONTIER, 0.8, {"s_vl": 0.5})
    )
    root = py_trees.composites.Sequence(
        "Root", memory=False, children=[ScriptedBehaviour("Drive", [Status.RUNNING])]
    )
    root.tick_once()
    out = io.StringIO()
    view = TerminalView("test mission", stream=out)
    assert not view.live_mode
    view.note(0.0, "goal_selected", kind="frontier", xy=[1.0, 2.0])
    view.on_tick(1, ctx, root)
    ctx.clock.sleep(1.0)
    view.on_tick(2, ctx, root)  # within the refresh period: nothing new printed
    view.close()
    text = out.getvalue()
    assert text.count("test mission") == 1
    assert "Drive [⋯]" in text
    assert "explored=" in text and "0.5 m²" in text
    assert "goal frontier (1.00, 2.00) score=0.800 s_vl=0.500" in text
    assert "goal_selected kind=frontier" in text
    py_trees.blackboard.Blackboard.unset(ctx.keys.goal)
