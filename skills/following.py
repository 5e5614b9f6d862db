"""Path following: a pure-pursuit velocity controller and a stuck detector.

The robot is a unicycle in the map frame (x forward, yaw CCW from map +x, radians). A path is an
``(N, 2)`` polyline of waypoints in metres. Distances along the path ("arc length") are measured
from its first waypoint.

Pure pursuit (Coulter 1992) steers toward the point one lookahead distance ahead of the robot's
projection onto the path; the commanded curvature is ``2 sin(alpha) / d`` for a heading error
``alpha`` to a target ``d`` metres away. When the target lies far off the robot's heading the
controller turns in place instead, so a path that starts behind the robot is not cut short by a
wide arc through whatever is beside it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

from memory.types import Pose2D

# Consecutive waypoints closer than this are one waypoint (planners emit duplicates), metres.
_DUPLICATE_M = 1e-9


@dataclass(frozen=True)
class FollowerParams:
    """Parameters of :class:`PathFollower` and :class:`ProgressMonitor`.

    Attributes:
        lookahead_m: distance along the path from the robot's projection to the pursued point, metres.
        goal_tolerance_m: the path is done when the robot is this close to its last waypoint, metres.
        max_speed_mps: largest forward speed commanded, metres per second.
        max_turn_rate_rps: largest yaw rate commanded, radians per second.
        turn_in_place_rad: heading error to the pursued point above which the robot stops and
            turns in place, radians.
        turn_exit_rad: a turn in place ends once the heading error is below this, radians
            (smaller than ``turn_in_place_rad`` so the two modes do not chatter).
        heading_gain: yaw rate per radian of heading error while turning in place, 1/second.
        slowdown_radius_m: within this distance of the path's end the speed ramps down
            linearly, metres.
        min_speed_mps: the ramp never commands less than this forward speed, metres per second.
        stuck_window_s: :class:`ProgressMonitor` flags "stuck" after this long without progress,
            seconds.
        stuck_min_progress_m: progress means the remaining distance shrank by at least this
            much, metres.
    """

    lookahead_m: float = 0.6
    goal_tolerance_m: float = 0.2
    max_speed_mps: float = 1.0
    max_turn_rate_rps: float = 1.5
    turn_in_place_rad: float = 0.9
    turn_exit_rad: float = 0.3
    heading_gain: float = 2.5
    slowdown_radius_m: float = 1.0
    min_speed_mps: float = 0.15
    stuck_window_s: float = 6.0
    stuck_min_progress_m: float = 0.25

    def __post_init__(self) -> None:
        positive = ("lookahead_m", "goal_tolerance_m", "max_speed_mps", "max_turn_rate_rps", "heading_gain")
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"FollowerParams.{name} must be > 0, got {getattr(self, name)}")
        if not 0 <= self.turn_exit_rad <= self.turn_in_place_rad:
            raise ValueError("FollowerParams needs 0 <= turn_exit_rad <= turn_in_place_rad")
        if not 0 <= self.min_speed_mps <= self.max_speed_mps:
            raise ValueError("FollowerParams needs 0 <= min_speed_mps <= max_speed_mps")
        if self.slowdown_radius_m < 0 or self.stuck_window_s <= 0 or self.stuck_min_progress_m < 0:
            raise ValueError("FollowerParams: slowdown radius, stuck window and min progress must be >= 0")


@dataclass(frozen=True)
class VelocityCommand:
    """One controller output.

    Attributes:
        v_mps: forward speed, metres per second (never negative: the follower does not reverse).
        omega_rps: yaw rate, radians per second, CCW positive.
        done: True when the robot is within the goal tolerance of the path's end (the speeds
            are then zero).
        progress: fraction of the path's arc length behind the robot's projection, 0..1.
        remaining_m: arc length from the robot's projection to the path's end plus the robot's
            distance to that projection, metres.
    """

    v_mps: float
    omega_rps: float
    done: bool
    progress: float
    remaining_m: float


class PathFollower:
    """Pure pursuit with turn-in-place and an end-of-path slowdown.

    The follower remembers how far along the current path the robot has come, so a path that
    passes near itself never makes the projection jump ahead; call :meth:`reset` (or pass a
    different path) to start over.

    Args:
        params: controller parameters.
    """

    def __init__(self, params: FollowerParams | None = None) -> None:
        self.params = params or FollowerParams()
        self._raw: npt.NDArray[np.float64] | None = None
        self._pts = np.zeros((0, 2))
        self._cum = np.zeros(0)
        self._s_hint = 0.0
        self._turning = False

    def reset(self) -> None:
        """Forget the path and the progress along it."""
        self._raw = None
        self._s_hint = 0.0
        self._turning = False

    def command(self, pose: Pose2D, path: npt.ArrayLike) -> VelocityCommand:
        """The velocity command for the robot at ``pose`` following ``path``.

        Args:
            pose: robot pose, map frame.
            path: ``(N, 2)`` waypoints, metres, map frame, ``N >= 1``.

        Returns:
            The command; ``done`` once the robot is within ``goal_tolerance_m`` of the last waypoint
            and that waypoint is the pursued point.

        Raises:
            ValueError: if ``path`` is empty, not ``(N, 2)``, or not finite.
        """
        raw = np.asarray(path, dtype=np.float64)
        if self._raw is None or raw.shape != self._raw.shape or not np.array_equal(raw, self._raw):
            pts = _clean_path(raw)
            self.reset()
            self._raw, self._pts, self._cum = raw.copy(), pts, _arc_lengths(pts)
        pts, cum = self._pts, self._cum
        p = self.params
        xy = np.array([pose.x, pose.y])
        total = float(cum[-1])
        s_proj, lateral = _project(pts, cum, xy, self._s_hint)
        self._s_hint = s_proj
        remaining = (total - s_proj) + lateral
        progress = 1.0 if total == 0.0 else min(1.0, s_proj / total)
        s_look = min(s_proj + p.lookahead_m, total)
        target = _point_at(pts, cum, s_look)
        to_end = float(np.hypot(*(pts[-1] - xy)))
        if to_end <= p.goal_tolerance_m and s_look >= total:
            self._turning = False
            return VelocityCommand(0.0, 0.0, True, 1.0, to_end)
        dx, dy = float(target[0] - xy[0]), float(target[1] - xy[1])
        d = math.hypot(dx, dy)
        alpha = _wrap(math.atan2(dy, dx) - pose.yaw) if d > 0.0 else 0.0
        threshold = p.turn_exit_rad if self._turning else p.turn_in_place_rad
        self._turning = abs(alpha) > threshold
        if self._turning:
            omega = _clip(p.heading_gain * alpha, p.max_turn_rate_rps)
            return VelocityCommand(0.0, omega, False, progress, remaining)
        # Ramp the speed down over the last metres so the robot stops inside the tolerance.
        ramp = 1.0 if p.slowdown_radius_m == 0.0 else min(1.0, (total - s_proj) / p.slowdown_radius_m)
        v = max(p.min_speed_mps, p.max_speed_mps * ramp)
        curvature = 2.0 * math.sin(alpha) / d
        omega = v * curvature
        if abs(omega) > p.max_turn_rate_rps:
            # Keep the pursuit arc and slow down instead of flattening the turn.
            omega = math.copysign(p.max_turn_rate_rps, omega)
            v = p.max_turn_rate_rps / abs(curvature)
        return VelocityCommand(v, omega, False, progress, remaining)


class ProgressMonitor:
    """Flags a robot that stopped making progress toward the end of its path.

    Progress means ``remaining_m`` fell at least ``stuck_min_progress_m`` below the value it had
    at the last progress event; the robot is stuck when none happened for ``stuck_window_s``.
    Turning in place or oscillating back and forth therefore counts as stuck once it lasts a
    whole window.

    Args:
        params: the stuck window and minimum progress are read from here.
    """

    def __init__(self, params: FollowerParams | None = None) -> None:
        self.params = params or FollowerParams()
        self._anchor_t: float | None = None
        self._anchor_remaining = math.inf
        self.stuck = False
        self.stuck_pose: Pose2D | None = None

    def reset(self) -> None:
        """Start a new observation window (a new path, or after a recovery)."""
        self._anchor_t = None
        self._anchor_remaining = math.inf
        self.stuck = False
        self.stuck_pose = None

    def update(self, t: float, pose: Pose2D, remaining_m: float) -> bool:
        """Feed one sample and return whether the robot is stuck now.

        Args:
            t: sample time, seconds (non-decreasing between calls).
            pose: robot pose at ``t``, map frame; kept as :attr:`stuck_pose` when stuck.
            remaining_m: distance left to the path's end at ``t``, metres.
        """
        p = self.params
        if self._anchor_t is None or remaining_m <= self._anchor_remaining - p.stuck_min_progress_m:
            self._anchor_t = t
            self._anchor_remaining = remaining_m
        self.stuck = t - self._anchor_t >= p.stuck_window_s
        self.stuck_pose = pose if self.stuck else None
        return self.stuck

    def seconds_without_progress(self, t: float) -> float:
        """Seconds since the last progress event (0 before the first sample)."""
        return 0.0 if self._anchor_t is None else max(0.0, t - self._anchor_t)


def _clean_path(path: npt.ArrayLike) -> npt.NDArray[np.float64]:
    pts = np.asarray(path, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) == 0:
        raise ValueError(f"path must be a non-empty (N, 2) array of metres, got shape {pts.shape}")
    if not np.isfinite(pts).all():
        raise ValueError("path has non-finite waypoints")
    if len(pts) == 1:
        return pts
    keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > _DUPLICATE_M])
    return pts[keep]


def _arc_lengths(pts: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    seg = np.hypot(*np.diff(pts, axis=0).T) if len(pts) > 1 else np.zeros(0)
    return np.concatenate([[0.0], np.cumsum(seg)])


def _project(
    pts: npt.NDArray[np.float64], cum: npt.NDArray[np.float64], xy: npt.NDArray[np.float64], s_min: float
) -> tuple[float, float]:
    """Arc length of the path point nearest ``xy`` at or beyond arc length ``s_min``, and its distance.

    ``pts`` ``(N, 2)`` and ``xy`` are map-frame metres, ``cum`` the arc length at each waypoint.
    """
    s, dist = _project_kernel(pts, cum, float(xy[0]), float(xy[1]), float(s_min))
    return float(s), float(dist)


@numba.njit(cache=True)
def _project_kernel(
    pts: npt.NDArray[np.float64], cum: npt.NDArray[np.float64], x: float, y: float, s_min: float
) -> tuple[float, float]:  # pragma: no cover - compiled
    """:func:`_project` in one pass over the segments (the same float arithmetic, in the same order).

    Per segment ``a -> b``: ``t = ((x - a) . (b - a)) / len**2`` clamped to ``[t_min, 1]``, with
    ``t_min`` the clamped parameter of arc length ``s_min``; the distance from ``(x, y)`` to
    ``a + t (b - a)``; segments that end before ``s_min`` are skipped; the first nearest wins.
    """
    n = pts.shape[0]
    if n == 1:
        return 0.0, np.hypot(pts[0, 0] - x, pts[0, 1] - y)
    best_i = 0
    best_d = np.inf
    best_t = 0.0
    for i in range(n - 1):
        seg = cum[i + 1] - cum[i]
        ax, ay = pts[i, 0], pts[i, 1]
        dx, dy = pts[i + 1, 0] - ax, pts[i + 1, 1] - ay
        t = ((x - ax) * dx + (y - ay) * dy) / (seg * seg)
        t_min = min(max((s_min - cum[i]) / seg, 0.0), 1.0)
        t = min(max(t, t_min), 1.0)
        dist = np.inf if cum[i + 1] < s_min else np.hypot((ax + t * dx) - x, (ay + t * dy) - y)
        if i == 0 or dist < best_d:
            best_i, best_d, best_t = i, dist, t
    return cum[best_i] + best_t * (cum[best_i + 1] - cum[best_i]), best_d


def _point_at(
    pts: npt.NDArray[np.float64], cum: npt.NDArray[np.float64], s: float
) -> npt.NDArray[np.float64]:
    """The map-frame point ``(x, y)`` metres at arc length ``s`` metres along the path (clamped)."""
    if len(pts) == 1:
        return pts[0]
    x, y = _point_at_kernel(pts, cum, float(s))
    return np.array([x, y])


@numba.njit(cache=True)
def _point_at_kernel(
    pts: npt.NDArray[np.float64], cum: npt.NDArray[np.float64], s: float
) -> tuple[float, float]:  # pragma: no cover - compiled
    """:func:`_point_at` for ``N >= 2`` waypoints: the segment holding ``s`` (the last one whose
    start is at or before ``s``, clamped to the path), then its point at the clamped fraction."""
    i = int(np.searchsorted(cum, s, side="right")) - 1
    i = min(max(i, 0), pts.shape[0] - 2)
    frac = (s - cum[i]) / (cum[i + 1] - cum[i])
    f = min(max(frac, 0.0), 1.0)
    return pts[i, 0] + f * (pts[i + 1, 0] - pts[i, 0]), pts[i, 1] + f * (pts[i + 1, 1] - pts[i, 1])


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _clip(value: float, limit: float) -> float:
    return max(-limit, min(limit, value))
