"""BackOffAndRotate: the stuck recovery — reverse a little, then turn in place, to free the robot.

Frames: the map frame (metres, yaw CCW from +x, radians) for poses; the robot's body frame
(x forward, y left) for the LiDAR beams and the motions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
from py_trees.common import Status

from memory.types import LaserScan, Pose2D
from trees.base import MissionBehaviour
from trees.context import MissionContext


@dataclass(frozen=True)
class BackOffAndRotateParams:
    """Parameters of the BackOffAndRotate leaf.

    Attributes:
        back_off_m: the most the robot reverses, metres (less when the scan shows an obstacle
            behind, see ``rear_margin_m``).
        rotate_rad: how far it then turns in place, radians (magnitude; the side is the more
            open one in the latest scan, CCW on a tie).
        rear_margin_m: the back-off stops this far short of the nearest scan return in the
            corridor the robot's footprint sweeps behind it, metres.
        stall_window_s: a phase that made less than ``min_reverse_m`` / ``min_turn_rad`` of
            progress for this long is blocked, seconds.
        min_reverse_m: progress while reversing, metres (also the least back-off worth asking for).
        min_turn_rad: progress while turning, radians.
        tolerance_m: the back-off is done within this distance of its length, metres.
        tolerance_rad: the turn is done within this angle of its size, radians.
        nominal_reverse_mps: reverse speed used to size the watchdog, metres per second.
        nominal_turn_rps: turn rate used to size the watchdog, radians per second.
        watchdog_factor: the leaf fails after ``factor * (back-off time + turn time) + slack``.
        watchdog_slack_s: fixed allowance added to the watchdog (command latency), seconds.
    """

    back_off_m: float = 0.5
    rotate_rad: float = math.pi / 2
    rear_margin_m: float = 0.1
    stall_window_s: float = 1.5
    min_reverse_m: float = 0.03
    min_turn_rad: float = 0.05
    tolerance_m: float = 0.02
    tolerance_rad: float = 0.03
    nominal_reverse_mps: float = 0.3
    nominal_turn_rps: float = 1.0
    watchdog_factor: float = 3.0
    watchdog_slack_s: float = 5.0

    def __post_init__(self) -> None:
        positive = ("stall_window_s", "nominal_reverse_mps", "nominal_turn_rps", "watchdog_factor")
        for f in fields(self):
            value = getattr(self, f.name)
            if not math.isfinite(value):
                raise ValueError(f"BackOffAndRotateParams.{f.name} must be finite, got {value}")
            if f.name in positive and not value > 0:
                raise ValueError(f"BackOffAndRotateParams.{f.name} must be > 0, got {value}")
            if value < 0:
                raise ValueError(f"BackOffAndRotateParams.{f.name} must be >= 0, got {value}")


class BackOffAndRotate(MissionBehaviour):
    """Reverse up to ``back_off_m`` (stopping early when blocked behind), then turn in place by
    ``rotate_rad``; RUNNING while moving, SUCCESS once both phases ended having moved the robot.

    FAILURE when the robot moved neither back nor round ("cannot move"), or when the watchdog
    expires. The robot is stopped at the end and by ``terminate`` (failure or preemption), so the
    leaf never leaves it moving. Each run emits a ``back_off_and_rotate`` event with what it did.
    """

    def __init__(
        self,
        ctx: MissionContext,
        params: BackOffAndRotateParams | None = None,
        name: str = "BackOffAndRotate",
    ) -> None:
        super().__init__(name, ctx)
        self.params = params or BackOffAndRotateParams()
        self._phase = "idle"  # reverse -> turn -> idle
        self._moving = False
        self._start = Pose2D(0.0, 0.0, 0.0)
        self._asked_m = 0.0
        self._reversed_m = 0.0
        self._blocked_behind = False
        self._sign = 1.0
        self._turned_rad = 0.0
        self._last_yaw = 0.0
        self._anchor_t = 0.0
        self._anchor_value = 0.0
        self._deadline = 0.0
        self._started_t = 0.0

    # ------------------------------------------------------------------ lifecycle
    def initialise(self) -> None:
        """Pick the back-off length and the turn side from the latest scan; start reversing."""
        p = self.params
        now = self.ctx.clock.now()
        pose = self.ctx.pose
        scan = self.ctx.observation.scan if self.ctx.observation is not None else None
        room = rear_room_m(scan, self.ctx.robot_radius_m) if scan is not None else math.inf
        self._asked_m = max(0.0, min(p.back_off_m, room - p.rear_margin_m))
        self._sign = open_side(scan) if scan is not None else 1.0
        self._start, self._started_t = pose, now
        self._reversed_m, self._turned_rad, self._blocked_behind = 0.0, 0.0, False
        budget = self._asked_m / p.nominal_reverse_mps + p.rotate_rad / p.nominal_turn_rps
        self._deadline = now + p.watchdog_factor * budget + p.watchdog_slack_s
        if self._asked_m >= p.min_reverse_m:
            self._phase = "reverse"
            self._arm(now, 0.0)
            self.ctx.robot.back_off(self._asked_m)
        else:
            self._blocked_behind = True  # no room behind: turn only
            self._start_turn(now, pose)
        self._moving = True

    def update(self) -> Status:
        """Track the current phase from the pose; move on when it is done or blocked."""
        now = self.ctx.clock.now()
        pose = self.ctx.pose
        if self._phase == "reverse":
            self._reversed_m = max(self._reversed_m, reversed_along(self._start, pose))
            if self._reversed_m >= self._asked_m - self.params.tolerance_m:
                self._start_turn(now, pose)
            elif self._stalled(now, self._reversed_m, self.params.min_reverse_m):
                self._blocked_behind = True
                self._start_turn(now, pose)
        elif self._phase == "turn":
            self._turned_rad += self._sign * _wrap(pose.yaw - self._last_yaw)
            self._last_yaw = pose.yaw
            if self._turned_rad >= self.params.rotate_rad - self.params.tolerance_rad:
                return self._finish(turned_fully=True)
            if self._stalled(now, self._turned_rad, self.params.min_turn_rad):
                return self._finish(turned_fully=False)
        if now > self._deadline:
            return self._fail("watchdog", f"watchdog expired after {now - self._started_t:.1f} s")
        self.feedback_message = self._progress_text()
        return Status.RUNNING

    def terminate(self, new_status: Status) -> None:
        """Stop the robot if a motion of this leaf may still be under way."""
        if self._moving:
            self.ctx.robot.stop()
            self._moving = False
        self._phase = "idle"

    # ------------------------------------------------------------------ phases
    def _arm(self, now: float, value: float) -> None:
        self._anchor_t, self._anchor_value = now, value

    def _stalled(self, now: float, value: float, min_progress: float) -> bool:
        """True when ``value`` gained less than ``min_progress`` over the last stall window."""
        if value >= self._anchor_value + min_progress:
            self._arm(now, value)
            return False
        return now - self._anchor_t >= self.params.stall_window_s

    def _start_turn(self, now: float, pose: Pose2D) -> None:
        self._phase = "turn"
        self._last_yaw = pose.yaw
        self._arm(now, 0.0)
        self.ctx.robot.rotate(self._sign * self.params.rotate_rad)

    def _finish(self, turned_fully: bool) -> Status:
        self.ctx.robot.stop()
        self._moving = False
        self._phase = "idle"
        moved = self._reversed_m >= self.params.min_reverse_m or self._turned_rad >= self.params.min_turn_rad
        if not moved:
            return self._fail("cannot_move", "cannot move: blocked behind and unable to turn")
        self.feedback_message = self._summary() + ("" if turned_fully else ", could not turn further")
        self._emit("done")
        return Status.SUCCESS

    def _fail(self, outcome: str, message: str) -> Status:
        if self._moving:
            self.ctx.robot.stop()
            self._moving = False
        self._phase = "idle"
        self.feedback_message = f"{message} ({self._summary()})"
        self._emit(outcome)
        return Status.FAILURE

    def _emit(self, outcome: str) -> None:
        pose = self.ctx.pose
        self.ctx.emit(
            "back_off_and_rotate",
            outcome=outcome,
            reversed_m=round(self._reversed_m, 3),
            turned_rad=round(self._sign * self._turned_rad, 3),
            blocked_behind=self._blocked_behind,
            at=[round(pose.x, 2), round(pose.y, 2)],
        )

    def _summary(self) -> str:
        behind = " (blocked behind)" if self._blocked_behind else ""
        turned_deg = math.degrees(self._sign * self._turned_rad)
        return f"backed off {self._reversed_m:.2f} m{behind}, turned {turned_deg:+.0f}°"

    def _progress_text(self) -> str:
        if self._phase == "reverse":
            return f"backing off {self._reversed_m:.2f} of {self._asked_m:.2f} m"
        goal = math.degrees(self._sign * self.params.rotate_rad)
        return f"turning {math.degrees(self._sign * self._turned_rad):+.0f} of {goal:+.0f}°"


def reversed_along(start: Pose2D, pose: Pose2D) -> float:
    """How far ``pose`` lies behind ``start`` along ``start``'s heading, metres (negative ahead)."""
    return -((pose.x - start.x) * math.cos(start.yaw) + (pose.y - start.y) * math.sin(start.yaw))


def rear_room_m(scan: LaserScan, radius_m: float) -> float:
    """How far a disc of ``radius_m`` can reverse straight back before it touches a scan return,
    metres (``inf`` when nothing behind is in range). Beams are in the body frame."""
    ranges = np.asarray(scan.ranges, dtype=np.float64)
    hit = np.isfinite(ranges) & (ranges < scan.max_range) & (ranges > 0.0)
    if not hit.any():
        return math.inf
    angles = np.asarray(scan.angles, dtype=np.float64)[hit]
    x, y = ranges[hit] * np.cos(angles), ranges[hit] * np.sin(angles)
    in_corridor = (x < 0.0) & (np.abs(y) < radius_m)
    if not in_corridor.any():
        return math.inf
    # A return at (x, y) behind meets the disc's rim once the centre is sqrt(r² - y²) short of it.
    room = -x[in_corridor] - np.sqrt(radius_m**2 - y[in_corridor] ** 2)
    return float(max(0.0, room.min()))


def open_side(scan: LaserScan) -> float:
    """+1 (CCW, left) or -1 (CW, right): the side whose beams see farther on average (left on a tie,
    or when the scan has no beams). Beams with no return count as ``max_range``."""
    ranges = np.asarray(scan.ranges, dtype=np.float64)
    if ranges.size == 0:
        return 1.0
    seen = np.where(np.isfinite(ranges), np.minimum(ranges, scan.max_range), scan.max_range)
    angles = _wrap_array(np.asarray(scan.angles, dtype=np.float64))
    left, right = seen[(angles > 0.0) & (angles < math.pi)], seen[(angles < 0.0) & (angles > -math.pi)]
    left_mean = float(left.mean()) if left.size else 0.0
    right_mean = float(right.mean()) if right.size else 0.0
    return -1.0 if right_mean > left_mean else 1.0


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _wrap_array(angles: np.ndarray) -> np.ndarray:
    return np.asarray((angles + np.pi) % (2.0 * np.pi) - np.pi, dtype=np.float64)
