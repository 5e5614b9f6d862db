"""IsGoalStillValid: is the current exploration goal still worth driving to?"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from py_trees.common import Status

from trees.base import MissionBehaviour
from trees.context import Goal, GoalSource, MissionContext


def _near(points: npt.ArrayLike, xy: tuple[float, float], radius_m: float) -> bool:
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    return bool(len(pts)) and float(np.min(np.hypot(pts[:, 0] - xy[0], pts[:, 1] - xy[1]))) <= radius_m


class IsGoalStillValid(MissionBehaviour):
    """SUCCESS while the goal still stands: a frontier goal while a frontier point lies within
    ``radius_m`` of it, an instance goal while an active instance point does; any other goal
    always. FAILURE once it is gone (the area was seen, the instance was retired), so the robot
    re-selects instead of driving on to a place that no longer offers anything.

    A frontier goal that vanishes counts one goal failure at its position
    (:meth:`MissionContext.report_goal_failure`). A frontier that was really resolved never comes
    back, so the count is harmless; one that *flickers* (cells at an object's edge turned free by
    grazing beams from afar and occupied again from close by, next to the object's never-seen
    interior) reappears at the same place once the robot leaves, and without the count the robot
    drives back and forth between two such places until the deadline. At the context's failure
    limit the place is blacklisted like any other failed goal.

    Args:
        ctx: the mission context.
        radius_m: how far the point may have moved from the goal and still count, metres.
    """

    def __init__(self, ctx: MissionContext, radius_m: float = 1.0, name: str = "IsGoalStillValid") -> None:
        super().__init__(name, ctx, reads=(ctx.keys.goal, ctx.keys.frontier_targets))
        self.radius_m = radius_m

    def update(self) -> Status:
        """Look for the goal's point among the current candidates."""
        goal: Goal | None = self.read(self.ctx.keys.goal)
        if goal is None:
            self.feedback_message = "no goal"
            return Status.FAILURE
        if goal.kind == GoalSource.FRONTIER:
            targets = self.read(self.ctx.keys.frontier_targets)
            valid = targets is not None and _near(targets.points_xy, goal.xy, self.radius_m)
            self.feedback_message = "frontier still there" if valid else "goal area explored"
            if not valid:
                self.ctx.report_goal_failure(goal.xy, "frontier vanished before arrival, then came back")
        elif goal.kind == GoalSource.INSTANCE and self.ctx.semantic is not None:
            valid = _near(self.ctx.semantic.instances.arrays().xy, goal.xy, self.radius_m)
            self.feedback_message = "instance still active" if valid else "instance retired"
        else:
            valid = True
            self.feedback_message = "fixed goal"
        return Status.SUCCESS if valid else Status.FAILURE
