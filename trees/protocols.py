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
    """A mobile base with a LiDAR and cameras, driven along waypoint paths in the map frame.

    Besides paths it makes two short bounded motions in its body frame (x forward, yaw CCW), the
    stuck recovery's moves: :meth:`back_off` and :meth:`rotate`. Each replaces any current path
    or motion, ends by itself, and is cancelled by :meth:`stop`; the caller watches the pose to
    see how far it got (a motion blocked by an obstacle ends early, it never pushes into it).
    """

    def observe(self) -> Observation:
        """The latest observation (pose, scan, due camera frames)."""
        ...

    def follow_path(self, path: npt.NDArray[np.float64]) -> None:
        """Start following ``path`` (``(N, 2)`` waypoints, metres, map frame); replaces any current path."""
        ...

    def back_off(self, distance_m: float) -> None:
        """Start reversing straight back (body -x) by up to ``distance_m`` metres (>= 0), then stand.

        The robot stops early rather than touch an obstacle behind it.
        """
        ...

    def rotate(self, angle_rad: float) -> None:
        """Start turning in place by ``angle_rad`` radians (CCW positive), then stand."""
        ...

    def stop(self) -> None:
        """Stop moving now and drop the current path or motion."""
        ...
