"""FollowPath: drive the robot along the planned path, watching progress and a watchdog."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from py_trees.common import Status

from skills.following import FollowerParams, PathFollower, ProgressMonitor
from trees.base import MissionBehaviour
from trees.context import FollowStatus, Goal, MissionContext, path_length


@dataclass(frozen=True)
class FollowPathParams:
    """Parameters of the FollowPath leaf.

    Attributes:
        follower: tracking tolerance and the stuck window (``skills.following``).
        nominal_speed_mps: speed used to size the watchdog, m/s.
        watchdog_factor: the leaf fails after ``factor * length / nominal_speed + slack`` seconds.
        watchdog_slack_s: fixed allowance added to the watchdog (turning on the spot), seconds.
    """

    follower: FollowerParams = field(default_factory=FollowerParams)
    nominal_speed_mps: float = 0.8
    watchdog_factor: float = 3.0
    watchdog_slack_s: float = 15.0


class FollowPath(MissionBehaviour):
    """Hand the path to the robot on start; RUNNING while it drives; SUCCESS at the end of the path.

    FAILURE when the robot stops making progress (stuck) or the watchdog expires; in both cases the
    goal is blacklisted. ``terminate`` stops the robot whenever the leaf did not succeed (failure or
    preemption), so a cancelled leaf never leaves the robot driving.
    """

    def __init__(
        self, ctx: MissionContext, params: FollowPathParams | None = None, name: str = "FollowPath"
    ) -> None:
        keys = ctx.keys
        super().__init__(name, ctx, reads=(keys.path, keys.goal), writes=(keys.follow_status,))
        self.params = params or FollowPathParams()
        self._tracker = PathFollower(self.params.follower)
        self._monitor = ProgressMonitor(self.params.follower)
        self._path: np.ndarray | None = None
        self._deadline = 0.0

    def initialise(self) -> None:
        """Send the current path to the robot and arm the watchdog."""
        path = self.read(self.ctx.keys.path)
        self._path = None if path is None else np.asarray(path, dtype=np.float64)
        self._tracker.reset()
        self._monitor.reset()
        if self._path is not None and len(self._path):
            self.ctx.robot.follow_path(self._path)
            p = self.params
            budget = p.watchdog_factor * path_length(self._path) / p.nominal_speed_mps + p.watchdog_slack_s
            self._deadline = self.ctx.clock.now() + budget

    def update(self) -> Status:
        """Track progress along the path."""
        if self._path is None or len(self._path) == 0:
            self.feedback_message = "no path"
            return Status.FAILURE
        now = self.ctx.clock.now()
        pose = self.ctx.pose
        tracked = self._tracker.command(pose, self._path)
        self.write(self.ctx.keys.follow_status, FollowStatus(tracked.progress, tracked.remaining_m))
        if tracked.done:
            self.feedback_message = "reached the end of the path"
            return Status.SUCCESS
        if self._monitor.update(now, pose, tracked.remaining_m):
            return self._fail("stuck", f"no progress for {self.params.follower.stuck_window_s:.0f} s")
        if now > self._deadline:
            return self._fail("watchdog", "watchdog expired")
        self.feedback_message = f"{tracked.remaining_m:.1f} m left ({100 * tracked.progress:.0f} %)"
        return Status.RUNNING

    def terminate(self, new_status: Status) -> None:
        """Stop the robot unless the path was completed."""
        if new_status != Status.SUCCESS and self._path is not None:
            self.ctx.robot.stop()
        self._path = None

    def _fail(self, reason: str, message: str) -> Status:
        goal: Goal | None = self.read(self.ctx.keys.goal)
        if goal is not None:
            self.ctx.report_goal_failure(goal.xy, reason, immediate=True)
        pose = self.ctx.pose
        self.ctx.emit("follow_failed", reason=reason, at=[round(pose.x, 2), round(pose.y, 2)])
        self.feedback_message = message
        return Status.FAILURE
