"""SimClock: simulated time advances exactly and moves the robot."""

from __future__ import annotations

import numpy as np
import pytest

from memory.types import Pose2D
from sim.clock import SimClock
from sim.profiles import get_profile
from sim.robot import SimRobot
from sim.scenes import Scene, Wall
from sim.world import SimWorld
from trees.protocols import Clock

ROVER = get_profile("rover").without_cameras()
ROOM = Scene(
    "room",
    "indoor",
    (0.0, 0.0, 10.0, 8.0),
    (1.0, 1.0, 0.0),
    walls=(Wall(0, 0, 10, 0), Wall(10, 0, 10, 8), Wall(10, 8, 0, 8), Wall(0, 8, 0, 0)),
)


class CountingRobot(SimRobot):
    """Records the length of every physics step."""

    def __init__(self, world: SimWorld) -> None:
        super().__init__(world, ROVER, Pose2D(2.0, 4.0, 0.0))
        self.steps: list[float] = []

    def step(self, dt: float) -> None:
        self.steps.append(dt)
        super().step(dt)


def test_is_a_clock_and_starts_at_zero() -> None:
    with SimWorld(ROOM) as world:
        clock = SimClock(world, SimRobot(world, ROVER, Pose2D(2.0, 4.0, 0.0)))
        assert isinstance(clock, Clock)
        assert clock.now() == 0.0


def test_sleep_advances_time_in_fixed_physics_steps() -> None:
    with SimWorld(ROOM) as world:
        robot = CountingRobot(world)
        clock = SimClock(world, robot, physics_dt=0.05)
        clock.sleep(0.12)
        assert clock.now() == pytest.approx(0.12)
        assert robot.steps == pytest.approx([0.05, 0.05, 0.02])
        for _ in range(100):
            clock.sleep(0.1)
        assert clock.now() == pytest.approx(10.12, abs=1e-9)
        assert len(robot.steps) == 3 + 200
        clock.sleep(0.0)
        assert len(robot.steps) == 203


def test_sleep_moves_the_robot() -> None:
    with SimWorld(ROOM) as world:
        robot = SimRobot(world, ROVER, Pose2D(2.0, 4.0, 0.0))
        clock = SimClock(world, robot)
        robot.follow_path(np.array([[2.0, 4.0], [8.0, 4.0]]))
        clock.sleep(2.0)
        assert robot.pose.x == pytest.approx(2.0 + 2.0 * ROVER.max_speed_mps, abs=1e-6)
        assert robot.observe().t == pytest.approx(2.0)


def test_bad_arguments() -> None:
    with SimWorld(ROOM) as world:
        robot = SimRobot(world, ROVER, Pose2D(2.0, 4.0, 0.0))
        with pytest.raises(ValueError):
            SimClock(world, robot, physics_dt=0.0)
        with pytest.raises(ValueError):
            SimClock(world, robot).sleep(-1.0)
