"""A kinematic unicycle robot in a :class:`sim.world.SimWorld`; implements ``trees.protocols.Robot``.

The robot is a disc of ``profile.radius_m`` in the floor plane, driven along waypoint paths by
``skills.following.PathFollower`` within the profile's speed and turn-rate limits, or through a
bounded motion of the stuck recovery (:meth:`SimRobot.back_off`, :meth:`SimRobot.rotate`). Motion
is integrated in sub-steps no longer than :attr:`SimRobot.MAX_SUBSTEP_M`, each checked against
the world's footprints, so even the thinnest wall is never tunnelled; a sub-step that would
overlap an obstacle is not taken (the heading still turns) and the step counts as blocked. A
blocked back-off ends there: reversing never slides and never touches what is behind.

Frames: map frame, metres, yaw in radians CCW from +x.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from memory.types import CameraFrame, LaserScan, Observation, Pose2D
from sim.profiles import RobotProfile
from sim.sensors import CAMERA_STANDOFF_M, Camera, Lidar
from sim.world import GROUP_ROBOT, ROBOT_COLOR, SimWorld
from skills.following import FollowerParams, PathFollower, VelocityCommand

log = logging.getLogger(__name__)

# A bounded motion with less than this left is done, metres or radians.
_MOTION_EPS = 1e-9


@dataclass
class _Motion:
    """A bounded recovery motion in progress: ``remaining`` metres (reverse) or radians (turn),
    and the turn's direction (+1 CCW, -1 CW)."""

    kind: Literal["reverse", "turn"]
    remaining: float
    sign: float = 1.0


class SimRobot:
    """The simulated robot: pose, path following, collision-checked motion and sensing.

    Args:
        world: the world the robot drives in (it adds its body cylinder there).
        profile: footprint, limits and sensors.
        start: initial pose, map frame.
        follower: path-follower parameters; defaults to :class:`FollowerParams` capped at the
            profile's speed and turn-rate limits.
        reverse_speed_mps: speed of :meth:`back_off`, metres per second; defaults to half the
            profile's top speed (capped at it).

    Attributes:
        blocked_steps: number of :meth:`step` calls in which a move was refused by a collision.
        odometer_m: path length actually driven, metres.
        last_command: the follower's latest command (``None`` before the first step on a path).
        motion_blocked: True when the latest back-off ended early at an obstacle behind.
    """

    # Longest translation checked as one move, metres: far below wall thickness + robot diameter.
    MAX_SUBSTEP_M = 0.05
    # Longest rotation integrated as one arc, radians.
    MAX_SUBSTEP_RAD = 0.1
    SLIDE_ANGLES_RAD = (0.35, -0.35, 0.7, -0.7)
    """Deflections tried for a blocked sub-step, radians (about 20 and 40 degrees each way)."""

    def __init__(
        self,
        world: SimWorld,
        profile: RobotProfile,
        start: Pose2D,
        follower: FollowerParams | None = None,
        reverse_speed_mps: float | None = None,
    ) -> None:
        self.world = world
        self.profile = profile
        speed = 0.5 * profile.max_speed_mps if reverse_speed_mps is None else reverse_speed_mps
        if not (math.isfinite(speed) and speed > 0.0):
            raise ValueError(f"reverse_speed_mps must be a finite speed > 0 m/s, got {speed}")
        self.reverse_speed_mps = min(speed, profile.max_speed_mps)
        self.follower_params = follower or FollowerParams(
            max_speed_mps=profile.max_speed_mps, max_turn_rate_rps=profile.max_turn_rate_rps
        )
        self._follower = PathFollower(self.follower_params)
        self.lidar = Lidar(world, profile.lidar)
        mount = profile.radius_m + CAMERA_STANDOFF_M
        self.cameras = tuple(Camera(world, spec, mount) for spec in profile.cameras)
        self.body = world.add_cylinder(profile.radius_m, profile.body_height_m, ROBOT_COLOR, GROUP_ROBOT)
        self._path: npt.NDArray[np.float64] | None = None
        self._motion: _Motion | None = None
        self.motion_blocked = False
        self._scan_cache: tuple[Pose2D, LaserScan] | None = None
        self.blocked_steps = 0
        self.odometer_m = 0.0
        self.last_command: VelocityCommand | None = None
        self._pose = start
        self.set_pose(start)
        if world.disc_collides(start.x, start.y, profile.radius_m, profile.body_height_m):
            log.warning("robot starts overlapping an obstacle at (%.2f, %.2f)", start.x, start.y)

    # ----------------------------------------------------------------- state
    @property
    def pose(self) -> Pose2D:
        """Current pose, map frame."""
        return self._pose

    @property
    def path(self) -> npt.NDArray[np.float64] | None:
        """The path being followed (a copy), or ``None`` when idle."""
        return None if self._path is None else self._path.copy()

    @property
    def is_following(self) -> bool:
        """True while a path is being followed (False once done or stopped)."""
        return self._path is not None

    @property
    def is_moving(self) -> bool:
        """True while a path or a bounded motion (back-off, turn) is under way."""
        return self._path is not None or self._motion is not None

    def set_pose(self, pose: Pose2D) -> None:
        """Teleport the robot to ``pose`` (no collision check; used for starts and resets)."""
        self._pose = Pose2D(float(pose.x), float(pose.y), _wrap(float(pose.yaw)))
        self.world.place_body(self.body, pose.x, pose.y, self.profile.body_height_m / 2.0, pose.yaw)

    # ----------------------------------------------------------------- Robot protocol
    def observe(self) -> Observation:
        """Pose, LiDAR scan and the camera frames due at the world's current time."""
        t = self.world.time_s
        pose = self._pose
        frames: list[CameraFrame] = [cam.render(pose, t) for cam in self.cameras if cam.due(t)]
        return Observation(t=t, pose=pose, scan=self._scan(pose), cameras=tuple(frames))

    def follow_path(self, path: npt.NDArray[np.float64]) -> None:
        """Start following ``path`` (``(N, 2)`` waypoints, metres, map frame); replaces any current path.

        Raises:
            ValueError: if ``path`` is not a non-empty finite ``(N, 2)`` array.
        """
        pts = np.array(path, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) == 0 or not np.isfinite(pts).all():
            raise ValueError(f"path must be a non-empty finite (N, 2) array of metres, got shape {pts.shape}")
        self._motion = None
        self._path = pts
        self._follower.reset()
        self.last_command = None

    def back_off(self, distance_m: float) -> None:
        """Start reversing straight back (body -x) by up to ``distance_m`` metres at
        :attr:`reverse_speed_mps`; replaces any current path or motion.

        Every sub-step is collision-checked and never deflected: the back-off ends at the first
        sub-step that would touch an obstacle (:attr:`motion_blocked` is then True).

        Raises:
            ValueError: if ``distance_m`` is negative or not finite.
        """
        if not (math.isfinite(distance_m) and distance_m >= 0.0):
            raise ValueError(f"back_off distance_m must be a finite distance >= 0 m, got {distance_m}")
        self.stop()
        self.motion_blocked = False
        self._motion = _Motion("reverse", float(distance_m)) if distance_m > _MOTION_EPS else None

    def rotate(self, angle_rad: float) -> None:
        """Start turning in place by ``angle_rad`` radians (CCW positive) at the profile's top turn
        rate; replaces any current path or motion. A disc turning in place never collides.

        Raises:
            ValueError: if ``angle_rad`` is not finite.
        """
        if not math.isfinite(angle_rad):
            raise ValueError(f"rotate angle_rad must be finite, got {angle_rad}")
        self.stop()
        self.motion_blocked = False
        if abs(angle_rad) > _MOTION_EPS:
            self._motion = _Motion("turn", abs(float(angle_rad)), math.copysign(1.0, angle_rad))

    def stop(self) -> None:
        """Stop now and drop the current path or motion."""
        self._path = None
        self._motion = None
        self._follower.reset()

    # ----------------------------------------------------------------- motion
    def step(self, dt: float) -> None:
        """Advance the robot's motion by ``dt`` seconds along the current path or through the
        current bounded motion (no-op when idle)."""
        if dt <= 0:
            return
        if self._motion is not None:
            self._step_motion(self._motion, dt)
            return
        if self._path is None:
            return
        cmd = self._follower.command(self._pose, self._path)
        self.last_command = cmd
        if cmd.done:
            self._path = None
            return
        v = min(max(cmd.v_mps, 0.0), self.profile.max_speed_mps)
        omega = max(-self.profile.max_turn_rate_rps, min(self.profile.max_turn_rate_rps, cmd.omega_rps))
        if self._drive(v, omega, dt):
            self.blocked_steps += 1

    def _step_motion(self, motion: _Motion, dt: float) -> None:
        """Advance a bounded motion by ``dt`` seconds; it ends when done or (reversing) blocked."""
        if motion.kind == "turn":
            rate = min(self.profile.max_turn_rate_rps, motion.remaining / dt)
            self._drive(0.0, motion.sign * rate, dt)
            motion.remaining -= rate * dt
        else:
            speed = min(self.reverse_speed_mps, motion.remaining / dt)
            before = self.odometer_m
            if self._drive(-speed, 0.0, dt, slide=False):
                self.blocked_steps += 1
                self.motion_blocked = True
                motion.remaining = 0.0
            motion.remaining -= self.odometer_m - before
        if motion.remaining <= _MOTION_EPS:
            self._motion = None

    def _drive(self, v: float, omega: float, dt: float, slide: bool = True) -> bool:
        """Integrate ``(v, omega)`` (m/s, body x; rad/s) for ``dt`` seconds in checked sub-steps;
        True if any was refused. ``v < 0`` reverses; ``slide`` lets a blocked sub-step deflect.
        A refused sub-step ends all translation for this call (the heading still turns)."""
        n = max(
            1, math.ceil(abs(v) * dt / self.MAX_SUBSTEP_M), math.ceil(abs(omega) * dt / self.MAX_SUBSTEP_RAD)
        )
        h = dt / n
        x, y, yaw = self._pose.x, self._pose.y, self._pose.yaw
        clearance = self.world.clearance(x, y, self.profile.body_height_m)
        blocked = False
        for _ in range(n):
            if v != 0.0 and not blocked:
                mid = yaw + 0.5 * omega * h  # midpoint heading: second-order accurate arcs
                heading = mid if v > 0.0 else mid + math.pi
                step = self._free_step(x, y, heading, abs(v) * h, clearance, slide)
                if step is None:
                    blocked = True
                else:
                    nx, ny, new_clearance = step
                    self.odometer_m += math.hypot(nx - x, ny - y)
                    x, y, clearance = nx, ny, new_clearance
            yaw = _wrap(yaw + omega * h)
        self._pose = Pose2D(x, y, yaw)
        self.world.place_body(self.body, x, y, self.profile.body_height_m / 2.0, yaw)
        return blocked

    def _free_step(
        self, x: float, y: float, heading: float, length: float, clearance: float, slide: bool = True
    ) -> tuple[float, float, float] | None:
        """The sub-step of ``length`` metres along ``heading`` — or, when that one touches an
        obstacle and ``slide`` is set, along a heading deflected by up to ``SLIDE_ANGLES_RAD`` (the
        robot slides along a door jamb instead of pressing into it, as a local planner would) — or
        ``None`` if all are blocked. Returns ``(x, y, clearance)`` of the accepted step."""
        radius = self.profile.radius_m
        deflections = (0.0, *self.SLIDE_ANGLES_RAD) if slide else (0.0,)
        for deflection in deflections:
            nx = x + length * math.cos(heading + deflection)
            ny = y + length * math.sin(heading + deflection)
            new_clearance = self.world.clearance(nx, ny, self.profile.body_height_m)
            # A robot that starts overlapping may still move out of the overlap.
            if new_clearance >= radius or new_clearance > clearance:
                return nx, ny, new_clearance
        return None

    def _scan(self, pose: Pose2D) -> LaserScan:
        # The executive observes every tick; a robot standing still sees the same static world.
        if self._scan_cache is not None and self._scan_cache[0] == pose:
            return self._scan_cache[1]
        scan = self.lidar.scan(pose)
        self._scan_cache = (pose, scan)
        return scan


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
