"""IsExplorationComplete: has the map run out of frontiers worth visiting?"""

from __future__ import annotations

import numpy as np
from py_trees.common import Status

from trees.base import MissionBehaviour
from trees.context import MissionContext


class IsExplorationComplete(MissionBehaviour):
    """SUCCESS when no frontier target is left outside the blacklist (and, with
    ``include_instances``, no active instance point either); FAILURE otherwise.

    Before the first frontier update (no targets on the blackboard yet) it answers FAILURE, so a
    mission never ends before it has looked around.
    """

    def __init__(
        self, ctx: MissionContext, include_instances: bool = False, name: str = "IsExplorationComplete"
    ) -> None:
        super().__init__(name, ctx, reads=(ctx.keys.frontier_targets,))
        self.include_instances = include_instances

    def update(self) -> Status:
        """Count the frontier targets that are still selectable."""
        targets = self.read(self.ctx.keys.frontier_targets)
        if targets is None:
            self.feedback_message = "no frontier map yet"
            return Status.FAILURE
        points = np.asarray(targets.points_xy, dtype=np.float64).reshape(-1, 2)
        open_points = int((~self.ctx.blacklist.blocked(points, self.ctx.clock.now())).sum())
        if self.include_instances and self.ctx.semantic is not None:
            instances = self.ctx.semantic.instances.arrays().xy
            open_points += int((~self.ctx.blacklist.blocked(instances, self.ctx.clock.now())).sum())
        self.feedback_message = f"{open_points} open targets"
        return Status.SUCCESS if open_points == 0 else Status.FAILURE
