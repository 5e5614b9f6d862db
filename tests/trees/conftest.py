"""Shared fixtures for the tree tests: a mission context over fakes."""

from __future__ import annotations

import itertools
from collections.abc import Callable

import py_trees
import pytest

from memory.occupancy import FREE, OccupancyGrid
from memory.types import Pose2D
from trees.context import MissionContext
from trees.fakes import FakeRobot, ManualClock, StraightLinePlanner
from trees.keys import BlackboardKeys

_ids = itertools.count()

MakeCtx = Callable[..., MissionContext]


@pytest.fixture
def make_ctx() -> MakeCtx:
    """Build a context on a 10 m x 10 m free grid (0.1 m cells) with a fake robot at (1, 1)."""
    created: list[MissionContext] = []

    def make(
        pose: Pose2D | None = None,
        grid: OccupancyGrid | None = None,
        planner: StraightLinePlanner | None = None,
        speed_mps: float = 1.0,
    ) -> MissionContext:
        if grid is None:
            grid = OccupancyGrid((100, 100), 0.1)
            grid.state[:] = FREE
        robot = FakeRobot(pose or Pose2D(1.0, 1.0, 0.0), speed_mps=speed_mps)
        clock = ManualClock()
        clock.attach(robot.advance)
        ctx = MissionContext(
            robot=robot,
            clock=clock,
            grid=grid,
            planner=planner or StraightLinePlanner(),
            keys=BlackboardKeys.for_mission(f"test{next(_ids)}"),
        )
        ctx.observation = robot.observe()
        created.append(ctx)
        return ctx

    yield make
    for ctx in created:
        for key in ctx.keys.all():
            py_trees.blackboard.Blackboard.unset(key)
