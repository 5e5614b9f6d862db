"""MarkGoalVisited: a frontier still there once the robot stands on it is given up; an instance
point the robot has reached is used up."""

from __future__ import annotations

import numpy as np
from py_trees.common import Status

from skills.instances import RetireReason
from trees.base import MissionBehaviour
from trees.context import Goal, GoalSource, MissionContext


class MarkGoalVisited(MissionBehaviour):
    """After the robot reached a frontier goal: if frontier points remain within ``radius_m`` of it,
    looking from there did not resolve them (unknown space the sensors cannot reach: under
    furniture, behind glass, outside the map), so the goal is blacklisted and exploration moves
    on instead of coming back to it. After it reached an instance point (IBTP), the point and any
    other active point within ``radius_m`` are retired as *reached*: the robot has looked from
    there, and if what it saw had been a ready candidate the explore subtask would have ended;
    without this two look-alike points can draw the robot back and forth until the deadline.
    Always SUCCESS.

    Args:
        ctx: the mission context.
        radius_m: frontier points this close to the goal count as "still there", metres.
    """

    def __init__(self, ctx: MissionContext, radius_m: float = 1.0, name: str = "MarkGoalVisited") -> None:
        super().__init__(name, ctx, reads=(ctx.keys.goal, ctx.keys.frontier_targets))
        self.radius_m = radius_m

    def update(self) -> Status:
        """Blacklist a reached frontier goal that did not go away."""
        goal: Goal | None = self.read(self.ctx.keys.goal)
        if goal is not None and goal.kind == GoalSource.INSTANCE and self.ctx.semantic is not None:
            self._retire_instances(goal.xy)
            return Status.SUCCESS
        targets = self.read(self.ctx.keys.frontier_targets)
        if goal is None or goal.kind != GoalSource.FRONTIER or targets is None:
            self.feedback_message = "nothing to mark"
            return Status.SUCCESS
        points = np.asarray(targets.points_xy, dtype=np.float64).reshape(-1, 2)
        near = np.hypot(points[:, 0] - goal.xy[0], points[:, 1] - goal.xy[1]) <= self.radius_m
        if near.any():
            self.ctx.report_goal_failure(goal.xy, "frontier persists after a visit", immediate=True)
            self.feedback_message = "frontier persists: blacklisted"
        else:
            self.feedback_message = "frontier resolved"
        return Status.SUCCESS

    def _retire_instances(self, xy: tuple[float, float]) -> None:
        pool = self.ctx.need_semantic().instances
        retired = [
            point.id
            for point in pool.active()
            if np.hypot(point.xy[0] - xy[0], point.xy[1] - xy[1]) <= self.radius_m
        ]
        for point_id in retired:
            pool.retire(point_id, RetireReason.REACHED)
        if retired:
            self.ctx.emit("instances_retired", xy=list(xy), points=retired, reason=RetireReason.REACHED.value)
        self.feedback_message = f"instance reached: {len(retired)} point(s) retired"
