"""IsExplorationComplete: has the map run out of frontiers worth visiting?"""

from __future__ import annotations

import numpy as np
from py_trees.common import Status

from trees.base import MissionBehaviour
from trees.context import MissionContext


class IsExplorationComplete(MissionBehaviour):
    """SUCCESS when no frontier target is left outside the blacklist (and, with
    ``include_instances``, no active instance point either); FAILURE otherwise.

    Targets within ``min_distance_m`` of the robot do not count: the policies never select them
    (section 3.3's delta_reached), and one that stays there after the robot arrived cannot be
    seen from anywhere reachable.

    Before the first frontier update (no targets on the blackboard yet) it answers FAILURE, so a
    mission never ends before it has looked around.
    """

    def __init__(
        self,
        ctx: MissionContext,
        include_instances: bool = False,
        min_distance_m: float = 1.0,
        name: str = "IsExplorationComplete",
    ) -> None:
        super().__init__(name, ctx, reads=(ctx.keys.frontier_targets,))
        self.include_instances = include_instances
        self.min_distance_m = min_distance_m

    def update(self) -> Status:
        """Count the frontier targets that are still selectable."""
        targets = self.read(self.ctx.keys.frontier_targets)
        if targets is None:
            self.feedback_message = "no frontier map yet"
            return Status.FAILURE
        points = np.asarray(targets.points_xy, dtype=np.float64).reshape(-1, 2)
        if self.include_instances and self.ctx.semantic is not None:
            points = np.concatenate([points, self.ctx.semantic.instances.arrays().xy.reshape(-1, 2)])
        pose = self.ctx.pose
        far = np.hypot(points[:, 0] - pose.x, points[:, 1] - pose.y) > self.min_distance_m
        open_points = int((far & ~self.ctx.blacklist.blocked(points, self.ctx.clock.now())).sum())
        self.feedback_message = f"{open_points} open targets"
        return Status.SUCCESS if open_points == 0 else Status.FAILURE
