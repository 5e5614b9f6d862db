"""Test doubles of the tree's protocols, shipped with the library so trees build and tick
without pybullet, ROS or a model server.

- :class:`ManualClock` — time that moves only when slept, advancing attached devices.
- :class:`FakeRobot` — a point robot that glides along its path (or backs off, or turns in
  place) at a fixed speed, stops at scripted obstacles and returns a scripted scan.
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
    """A point robot on a plane, moving along its path at ``speed_mps``, backing off at
    ``speed_mps`` and turning in place at ``turn_rate_rps``.

    With ``obstacle`` (``obstacle(x, y) -> bool``, map frame, metres: True where the robot's
    centre may not go) every move is checked in steps of :attr:`CHECK_STEP_M`: the robot stops
    just short of the first blocked point (a path stays set, the robot is stuck; a back-off ends).

    Attributes:
        pose: current pose.
        path: the path being followed (``None`` when stopped).
        stops: how many times :meth:`stop` was called.
        paths_sent: every path received, in order.
        motions: every bounded motion asked, in order: ``("back_off", metres)`` or
            ``("rotate", radians)``.
        motion: the bounded motion under way, ``(kind, amount left)`` (``None`` when there is none).
        frozen: when True the robot does not move (simulates being stuck).
        turn_rate_rps: in-place turn rate, radians per second.
    """

    CHECK_STEP_M = 0.01
    """Spacing of the obstacle checks along a move, metres."""

    def __init__(
        self,
        pose: Pose2D,
        speed_mps: float = 1.0,
        scan_fn: Callable[[Pose2D], LaserScan] | None = None,
        turn_rate_rps: float = 1.0,
        obstacle: Callable[[float, float], bool] | None = None,
    ) -> None:
        self.pose = pose
        self.speed_mps = speed_mps
        self.turn_rate_rps = turn_rate_rps
        self.obstacle = obstacle
        self.path: npt.NDArray[np.float64] | None = None
        self.stops = 0
        self.paths_sent: list[npt.NDArray[np.float64]] = []
        self.motions: list[tuple[str, float]] = []
        self.motion: tuple[str, float] | None = None
        self.frozen = False
        self._scan_fn = scan_fn or (lambda _pose: empty_scan())
        self._t = 0.0

    def observe(self) -> Observation:
        """Pose and scripted scan at the current time."""
        return Observation(t=self._t, pose=self.pose, scan=self._scan_fn(self.pose))

    def follow_path(self, path: npt.NDArray[np.float64]) -> None:
        """Start gliding along ``path`` (ends any bounded motion)."""
        self.motion = None
        self.path = np.asarray(path, dtype=np.float64).copy()
        self.paths_sent.append(self.path)

    def back_off(self, distance_m: float) -> None:
        """Start moving straight back (against the heading) by up to ``distance_m`` metres."""
        if not (math.isfinite(distance_m) and distance_m >= 0.0):
            raise ValueError(f"back_off distance_m must be a finite distance >= 0 m, got {distance_m}")
        self.path = None
        self.motions.append(("back_off", float(distance_m)))
        self.motion = ("back_off", float(distance_m))

    def rotate(self, angle_rad: float) -> None:
        """Start turning in place by ``angle_rad`` radians (CCW positive)."""
        if not math.isfinite(angle_rad):
            raise ValueError(f"rotate angle_rad must be finite, got {angle_rad}")
        self.path = None
        self.motions.append(("rotate", float(angle_rad)))
        self.motion = ("rotate", float(angle_rad))

    def stop(self) -> None:
        """Drop the path or motion."""
        self.path = None
        self.motion = None
        self.stops += 1

    def advance(self, dt: float) -> None:
        """Move ``dt`` seconds' worth along the path (dropping reached waypoints) or the motion."""
        self._t += dt
        if self.frozen:
            return
        if self.motion is not None:
            self._advance_motion(self.motion, dt)
            return
        if self.path is None:
            return
        budget = self.speed_mps * dt
        x, y, yaw = self.pose.x, self.pose.y, self.pose.yaw
        pts = list(self.path)
        while pts and budget > 0:
            tx, ty = float(pts[0][0]), float(pts[0][1])
            d = math.hypot(tx - x, ty - y)
            if d > 0:
                yaw = math.atan2(ty - y, tx - x)
            if self.obstacle is not None:
                step = min(d, budget)
                nx, ny = self._reach(x, y, yaw, step)
                if math.hypot(nx - x, ny - y) < step - 1e-12:
                    x, y = nx, ny  # blocked short of the waypoint: stuck, the path stays
                    break
            if d <= budget:
                budget -= d
                x, y = tx, ty
                pts.pop(0)
            else:
                x += (tx - x) * budget / d
                y += (ty - y) * budget / d
                budget = 0.0
        self.pose = Pose2D(x, y, yaw)
        self.path = np.asarray(pts, dtype=np.float64).reshape(-1, 2) if pts else None

    def _advance_motion(self, motion: tuple[str, float], dt: float) -> None:
        kind, left = motion
        x, y, yaw = self.pose.x, self.pose.y, self.pose.yaw
        if kind == "rotate":
            turn = math.copysign(min(abs(left), self.turn_rate_rps * dt), left)
            self.pose = Pose2D(x, y, _wrap(yaw + turn))
            left -= turn
            self.motion = (kind, left) if abs(left) > 1e-12 else None
            return
        step = min(left, self.speed_mps * dt)
        nx, ny = self._reach(x, y, yaw + math.pi, step)
        moved = math.hypot(nx - x, ny - y)
        self.pose = Pose2D(nx, ny, yaw)
        left -= moved
        blocked = moved < step - 1e-12
        self.motion = None if blocked or left <= 1e-12 else (kind, left)

    def _reach(self, x: float, y: float, heading: float, distance: float) -> tuple[float, float]:
        """How far from ``(x, y)`` along ``heading`` the robot gets within ``distance`` metres."""
        if self.obstacle is None or distance <= 0:
            return x + distance * math.cos(heading), y + distance * math.sin(heading)
        n = max(1, math.ceil(distance / self.CHECK_STEP_M))
        reached = (x, y)
        for k in range(1, n + 1):
            px = x + distance * k / n * math.cos(heading)
            py = y + distance * k / n * math.sin(heading)
            if self.obstacle(px, py):
                break
            reached = (px, py)
        return reached


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class FakePlanResult:
    """The shape of ``skills.planning.PlanResult`` that the leaves read."""

    ok: bool
    path: npt.NDArray[np.float64]
    length_m: float
    error: str | None
    message: str


class StraightLinePlanner:
    """Plans the straight segment start -> goal; goals listed in ``unreachable`` fail with NO_PATH,
    and so do those in ``unknown`` unless unknown space is attempted.

    Attributes:
        updates: every ``update`` call's argument (``None`` for a full build).
        plans: every ``(start, goal)`` asked.
        attempts: every call's ``attempt_unknown``, in the same order.
    """

    def __init__(
        self, unreachable: Iterable[tuple[float, float]] = (), unknown: Iterable[tuple[float, float]] = ()
    ) -> None:
        self.unreachable = {(round(x, 3), round(y, 3)) for x, y in unreachable}
        self.unknown = {(round(x, 3), round(y, 3)) for x, y in unknown}
        self.updates: list[GridUpdate | None] = []
        self.plans: list[tuple[tuple[float, float], tuple[float, float]]] = []
        self.attempts: list[bool | None] = []

    def update(self, grid: OccupancyGrid, update: GridUpdate | None) -> None:
        """Record the update."""
        self.updates.append(update)

    def plan(self, start_xy: Any, goal_xy: Any, attempt_unknown: bool | None = None) -> FakePlanResult:
        """The straight segment, or NO_PATH for an unreachable goal (or an ``unknown`` one unless
        unknown space is attempted)."""
        start = (float(start_xy[0]), float(start_xy[1]))
        goal = (float(goal_xy[0]), float(goal_xy[1]))
        self.plans.append((start, goal))
        self.attempts.append(attempt_unknown)
        key = (round(goal[0], 3), round(goal[1], 3))
        if key in self.unreachable:
            return FakePlanResult(False, np.empty((0, 2)), 0.0, "NO_PATH", "scripted: unreachable")
        if key in self.unknown and not attempt_unknown:
            return FakePlanResult(False, np.empty((0, 2)), 0.0, "NO_PATH", "scripted: in unknown space")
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
