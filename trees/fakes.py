"""Test doubles of the tree's protocols, shipped with the library so trees build and tick
without pybullet, ROS or a model server.

- :class:`ManualClock` — time that moves only when slept, advancing attached devices.
- :class:`FakeRobot` — a point robot that glides along its path at a fixed speed and returns
  a scripted scan.
- :class:`StraightLinePlanner` — plans straight segments, failing on request.
- :class:`ScriptedBehaviour` — returns a scripted status per tick and counts its lifecycle calls.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
import py_trees
from py_trees.common import Status

from memory.occupancy import GridUpdate, OccupancyGrid
from memory.types import LaserScan, Observation, Pose2D


class ManualClock:
    """A clock that advances only in :meth:`sleep`, stepping every attached device first.

    Args:
        start: initial time, seconds.
    """

    def __init__(self, start: float = 0.0) -> None:
        self.t = start
        self._devices: list[Callable[[float], None]] = []

    def attach(self, step: Callable[[float], None]) -> None:
        """Call ``step(dt)`` on every sleep (e.g. ``FakeRobot.advance``)."""
        self._devices.append(step)

    def now(self) -> float:
        """Current time, seconds."""
        return self.t

    def sleep(self, dt: float) -> None:
        """Advance the devices by ``dt`` seconds, then the time."""
        for step in self._devices:
            step(dt)
        self.t += dt


def empty_scan(beams: int = 8, max_range: float = 10.0) -> LaserScan:
    """A scan in which no beam returns."""
    angles = np.linspace(-math.pi, math.pi, beams, endpoint=False)
    return LaserScan(angles=angles, ranges=np.full(beams, np.inf), max_range=max_range)


class FakeRobot:
    """A point robot on a plane with no obstacles, moving along its path at ``speed_mps``.

    Attributes:
        pose: current pose.
        path: the path being followed (``None`` when stopped).
        stops: how many times :meth:`stop` was called.
        paths_sent: every path received, in order.
        frozen: when True the robot does not move (simulates being stuck).
    """

    def __init__(
        self, pose: Pose2D, speed_mps: float = 1.0, scan_fn: Callable[[Pose2D], LaserScan] | None = None
    ) -> None:
        self.pose = pose
        self.speed_mps = speed_mps
        self.path: npt.NDArray[np.float64] | None = None
        self.stops = 0
        self.paths_sent: list[npt.NDArray[np.float64]] = []
        self.frozen = False
        self._scan_fn = scan_fn or (lambda _pose: empty_scan())
        self._t = 0.0

    def observe(self) -> Observation:
        """Pose and scripted scan at the current time."""
        return Observation(t=self._t, pose=self.pose, scan=self._scan_fn(self.pose))

    def follow_path(self, path: npt.NDArray[np.float64]) -> None:
        """Start gliding along ``path``."""
        self.path = np.asarray(path, dtype=np.float64).copy()
        self.paths_sent.append(self.path)

    def stop(self) -> None:
        """Drop the path."""
        self.path = None
        self.stops += 1

    def advance(self, dt: float) -> None:
        """Move ``speed_mps * dt`` metres along the path (dropping reached waypoints)."""
        self._t += dt
        if self.path is None or self.frozen:
            return
        budget = self.speed_mps * dt
        x, y, yaw = self.pose.x, self.pose.y, self.pose.yaw
        pts = list(self.path)
        while pts and budget > 0:
            tx, ty = float(pts[0][0]), float(pts[0][1])
            d = math.hypot(tx - x, ty - y)
            if d <= budget:
                budget -= d
                if d > 0:
                    yaw = math.atan2(ty - y, tx - x)
                x, y = tx, ty
                pts.pop(0)
            else:
                yaw = math.atan2(ty - y, tx - x)
                x += (tx - x) * budget / d
                y += (ty - y) * budget / d
                budget = 0.0
        self.pose = Pose2D(x, y, yaw)
        self.path = np.asarray(pts, dtype=np.float64).reshape(-1, 2) if pts else None


@dataclass(frozen=True)
class FakePlanResult:
    """The shape of ``skills.planning.PlanResult`` that the leaves read."""

    ok: bool
    path: npt.NDArray[np.float64]
    length_m: float
    error: str | None
    message: str


class StraightLinePlanner:
    """Plans the straight segment start -> goal; goals listed in ``unreachable`` fail with NO_PATH.

    Attributes:
        updates: every ``update`` call's argument (``None`` for a full build).
        plans: every ``(start, goal)`` asked.
    """

    def __init__(self, unreachable: Iterable[tuple[float, float]] = ()) -> None:
        self.unreachable = {(round(x, 3), round(y, 3)) for x, y in unreachable}
        self.updates: list[GridUpdate | None] = []
        self.plans: list[tuple[tuple[float, float], tuple[float, float]]] = []

    def update(self, grid: OccupancyGrid, update: GridUpdate | None) -> None:
        """Record the update."""
        self.updates.append(update)

    def plan(self, start_xy: Any, goal_xy: Any, attempt_unknown: bool | None = None) -> FakePlanResult:
        """The straight segment, or NO_PATH for an unreachable goal."""
        start = (float(start_xy[0]), float(start_xy[1]))
        goal = (float(goal_xy[0]), float(goal_xy[1]))
        self.plans.append((start, goal))
        if (round(goal[0], 3), round(goal[1], 3)) in self.unreachable:
            return FakePlanResult(False, np.empty((0, 2)), 0.0, "NO_PATH", "scripted: unreachable")
        path = np.array([start, goal], dtype=np.float64)
        return FakePlanResult(True, path, math.dist(start, goal), None, "")


class ScriptedBehaviour(py_trees.behaviour.Behaviour):
    """Returns the scripted statuses one per tick (the last repeats), counting lifecycle calls.

    Attributes:
        initialised: number of ``initialise`` calls.
        updates: number of ``update`` calls.
        terminated: the ``new_status`` of every ``terminate`` call, in order.
    """

    def __init__(self, name: str, script: Iterable[Status]) -> None:
        super().__init__(name=name)
        self.script = list(script)
        if not self.script:
            raise ValueError("a scripted behaviour needs at least one status")
        self.initialised = 0
        self.updates = 0
        self.terminated: list[Status] = []

    def initialise(self) -> None:
        """Count."""
        self.initialised += 1

    def update(self) -> Status:
        """The next scripted status."""
        status = self.script[min(self.updates, len(self.script) - 1)]
        self.updates += 1
        return status

    def terminate(self, new_status: Status) -> None:
        """Record how it ended."""
        self.terminated.append(new_status)


def tick_and_advance(node: py_trees.behaviour.Behaviour, ctx: Any, dt: float = 0.1) -> Status:
    """Observe into ``ctx`` (a ``MissionContext``), tick ``node`` once, then let ``dt`` seconds pass."""
    ctx.observation = ctx.robot.observe()
    node.tick_once()
    ctx.clock.sleep(dt)
    return node.status


class GridLidar:
    """A fake 360° LiDAR that ray-marches a ground-truth occupancy array (for ``FakeRobot``).

    Args:
        truth: ``(H, W)`` bool, True where the world is solid; cell ``(r, c)`` as in
            ``memory.occupancy`` (row along +y).
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of cell ``(0, 0)``'s lower-left corner, metres.
        beams: number of beams over 360°.
        max_range: metres.
    """

    def __init__(
        self,
        truth: npt.NDArray[np.bool_],
        resolution: float,
        origin: tuple[float, float] = (0.0, 0.0),
        beams: int = 180,
        max_range: float = 6.0,
    ) -> None:
        self.truth = truth
        self.resolution = resolution
        self.origin = origin
        self.angles = np.linspace(-math.pi, math.pi, beams, endpoint=False)
        self.max_range = max_range

    def __call__(self, pose: Pose2D) -> LaserScan:
        """The scan at ``pose``: range to the first solid cell along each beam, ``inf`` if none."""
        steps = np.arange(0.0, self.max_range, self.resolution / 2.0)
        world = self.angles + pose.yaw
        xs = pose.x + np.cos(world)[:, None] * steps[None, :]
        ys = pose.y + np.sin(world)[:, None] * steps[None, :]
        cols = np.floor((xs - self.origin[0]) / self.resolution).astype(np.int64)
        rows = np.floor((ys - self.origin[1]) / self.resolution).astype(np.int64)
        h, w = self.truth.shape
        inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        solid = np.zeros_like(inside)
        solid[inside] = self.truth[rows[inside], cols[inside]]
        first = np.where(solid.any(axis=1), solid.argmax(axis=1), -1)
        ranges = np.where(first >= 0, steps[np.maximum(first, 0)], np.inf)
        return LaserScan(angles=self.angles.copy(), ranges=ranges, max_range=self.max_range)
