"""SelectApproachGoal: where to stand to report the verified object."""

from __future__ import annotations

import dataclasses

from py_trees.common import Status

from skills.approach import ApproachParams, Sighting, approach_point
from skills.verification import VerificationResult
from trees.base import MissionBehaviour
from trees.context import Goal, GoalSource, MissionContext


class SelectApproachGoal(MissionBehaviour):
    """Write a goal near the verified node: a known-free spot with a clear line of sight, close
    enough to report (``skills.approach``); when the map offers no such spot yet, the object's own
    position (the planner snaps it to the nearest free cell). FAILURE when nothing was verified.
    The cameras' height, unless ``params`` set one, is the mission's latest (``eye_height_m``).
    """

    def __init__(
        self, ctx: MissionContext, params: ApproachParams | None = None, name: str = "SelectApproachGoal"
    ) -> None:
        super().__init__(name, ctx, reads=(ctx.keys.verified,), writes=(ctx.keys.goal,))
        self.params = params or ApproachParams(clearance_m=ctx.robot_radius_m)

    def update(self) -> Status:
        """Compute the approach point once per activation."""
        result: VerificationResult | None = self.read(self.ctx.keys.verified)
        if result is None or result.node_id is None:
            self.feedback_message = "nothing verified"
            return Status.FAILURE
        node = self.ctx.need_semantic().graph.object(result.node_id)
        grid, pose = self.ctx.grid, self.ctx.pose
        object_xy = (node.centroid[0], node.centroid[1])
        sighting = Sighting((node.best_pose.x, node.best_pose.y), node.centroid[2])
        params = self.params
        if params.eye_height_m is None and self.ctx.eye_height_m is not None:
            params = dataclasses.replace(params, eye_height_m=self.ctx.eye_height_m)
        spot = approach_point(
            grid.state, grid.resolution, grid.origin, object_xy, (pose.x, pose.y), params, sighting
        )
        if spot is None:
            spot = object_xy
            how = "object position"
        else:
            how = "approach point"
        goal = Goal(xy=spot, kind=GoalSource.OBJECT, score=node.confidence, selected_t=self.ctx.clock.now())
        self.write(self.ctx.keys.goal, goal)
        self.feedback_message = f"{how} ({spot[0]:.1f}, {spot[1]:.1f}) for {node.label}"
        return Status.SUCCESS
