"""Simulated mission time: ``SimClock`` implements ``trees.protocols.Clock`` over a ``SimWorld``.

``sleep(dt)`` is where simulated time passes: it steps the robot in fixed physics steps and
advances the world's clock, so the behaviour tree's "wait one tick period" moves the robot.
"""

from __future__ import annotations

from sim.robot import SimRobot
from sim.world import SimWorld

# Sim times are float sums; a remainder shorter than this is rounding, not a step, seconds.
_EPS_S = 1e-9


class SimClock:
    """Simulated seconds, advanced by stepping the robot.

    Args:
        world: the world whose ``time_s`` is the clock.
        robot: the robot stepped while time passes.
        physics_dt: length of one physics step, seconds; a sleep that is not a whole number of
            steps ends with one shorter step, so ``now()`` always lands exactly on the target.
    """

    def __init__(self, world: SimWorld, robot: SimRobot, physics_dt: float = 0.05) -> None:
        if not physics_dt > 0:
            raise ValueError(f"physics_dt must be > 0 s, got {physics_dt}")
        self.world = world
        self.robot = robot
        self.physics_dt = physics_dt

    def now(self) -> float:
        """Simulated time, seconds."""
        return self.world.time_s

    def sleep(self, dt: float) -> None:
        """Let ``dt`` simulated seconds pass, stepping the robot every ``physics_dt``.

        Raises:
            ValueError: if ``dt`` is negative.
        """
        if dt < 0:
            raise ValueError(f"cannot sleep a negative time, got {dt} s")
        target = self.world.time_s + dt
        while target - self.world.time_s > _EPS_S:
            h = min(self.physics_dt, target - self.world.time_s)
            self.robot.step(h)
            self.world.advance(h)
        self.world.time_s = target
