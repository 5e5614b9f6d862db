"""IsGoalStillFrontier: is there still a frontier where the current exploration goal is?"""

from __future__ import annotations

import numpy as np
from py_trees.common import Status

from trees.base import MissionBehaviour
from trees.context import Goal, GoalSource, MissionContext


class IsGoalStillFrontier(MissionBehaviour):
    """SUCCESS while a frontier target lies within ``radius_m`` of the goal (or the goal is not a
    frontier goal); FAILURE once the area has been seen, so the robot re-selects instead of
    driving on to a place that no longer offers information.

    Args:
        ctx: the mission context.
        radius_m: how far a frontier point may have moved from the goal and still count, metres.
    """

    def __init__(self, ctx: MissionContext, radius_m: float = 1.0, name: str = "IsGoalStillFrontier") -> None:
        super().__init__(name, ctx, reads=(ctx.keys.goal, ctx.keys.frontier_targets))
        self.radius_m = radius_m

    def update(self) -> Status:
        """Look for a frontier point near the goal."""
        goal: Goal | None = self.read(self.ctx.keys.goal)
        if goal is None:
            return Status.FAILURE
        if goal.kind != GoalSource.FRONTIER:
            self.feedback_message = "not a frontier goal"
            return Status.SUCCESS
        targets = self.read(self.ctx.keys.frontier_targets)
        points = np.empty((0, 2)) if targets is None else np.asarray(targets.points_xy)
        if len(points) and np.min(np.linalg.norm(points - np.asarray(goal.xy), axis=1)) <= self.radius_m:
            self.feedback_message = "frontier still there"
            return Status.SUCCESS
        self.feedback_message = "goal area explored"
        return Status.FAILURE
