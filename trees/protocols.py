"""The protocols the behaviour tree talks to: the robot and the clock.

Each has a real implementation (``sim.robot.SimRobot``, the ROS 2 node) and a fake for tests, so
trees build and tick without pybullet, ROS or a model server.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

from memory.types import Observation


@runtime_checkable
class Clock(Protocol):
    """Mission time: simulated seconds in simulation, ROS time on a robot."""

    def now(self) -> float:
        """Current time, seconds."""
        ...

    def sleep(self, dt: float) -> None:
        """Let ``dt`` seconds pass (in simulation this advances the world)."""
        ...


@runtime_checkable
class Robot(Protocol):
    """A mobile base with a LiDAR and cameras, driven along waypoint paths in the map frame."""

    def observe(self) -> Observation:
        """The latest observation (pose, scan, due camera frames)."""
        ...

    def follow_path(self, path: npt.NDArray[np.float64]) -> None:
        """Start following ``path`` (``(N, 2)`` waypoints, metres, map frame); replaces any current path."""
        ...

    def stop(self) -> None:
        """Stop moving now and drop the current path."""
        ...
