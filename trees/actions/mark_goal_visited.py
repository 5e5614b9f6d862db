"""MarkGoalVisited: a frontier that is still there once the robot stands on it is given up."""

from __future__ import annotations

import numpy as np
from py_trees.common import Status

from trees.base import MissionBehaviour
from trees.context import Goal, GoalSource, MissionContext


class MarkGoalVisited(MissionBehaviour):
    """After the robot reached a frontier goal: if frontier points remain within ``radius_m`` of it,
    looking from there did not resolve them (unknown space the sensors cannot reach: under
    furniture, behind glass, outside the map), so the goal is blacklisted and exploration moves
    on instead of coming back to it. Always SUCCESS.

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
