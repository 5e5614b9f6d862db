"""ComputePathToGoal: plan from the robot to the selected goal on the current map."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from py_trees.common import Status

from memory.occupancy import FREE
from skills.approach import ApproachParams, approach_point
from trees.base import MissionBehaviour
from trees.context import Goal, GoalSource, MissionContext, merge_updates, path_length

PLANNER_CONSUMER = "planner"
SNAP_TOLERANCE_M = 0.3
"""A frontier goal the planner had to move farther than this counts as a failed goal, metres."""


class ComputePathToGoal(MissionBehaviour):
    """Bring the planner up to date with the map, then plan to the goal on the blackboard.

    SUCCESS with the path written; FAILURE when there is no goal or the planner returns an error
    code (the error is written to ``plan_error`` and the goal is blacklisted so selection moves on).
    An instance point off the known free floor is planned to a spot that looks at it (see
    :meth:`_destination`). A goal that is not a frontier (an instance point, an object) with no
    path in known space is planned once more, to itself, through unknown space before it counts
    as failed.
    """

    def __init__(self, ctx: MissionContext, name: str = "ComputePathToGoal") -> None:
        keys = ctx.keys
        super().__init__(name, ctx, reads=(keys.goal,), writes=(keys.path, keys.plan_error))
        ctx.map_updates.subscribe(PLANNER_CONSUMER)
        self._built = False

    def update(self) -> Status:
        """Plan once per activation; this leaf never stays RUNNING."""
        goal: Goal | None = self.read(self.ctx.keys.goal)
        if goal is None:
            self.feedback_message = "no goal to plan to"
            return Status.FAILURE
        self.sync_planner()
        goal_xy = np.asarray(goal.xy, dtype=np.float64)
        result = self.ctx.planner.plan(self.ctx.pose.xy, self._destination(goal))
        if not result.ok and goal.kind != GoalSource.FRONTIER:
            # Something seen (an instance point, an object) beyond the known map, or on a table top
            # the LiDAR never saw: head for it through unknown space; the path is re-planned as
            # the map fills in (IsPathClear).
            result = self.ctx.planner.plan(self.ctx.pose.xy, goal_xy, attempt_unknown=True)
        if not result.ok:
            self.write(self.ctx.keys.plan_error, result)
            self.clear(self.ctx.keys.path)
            self.ctx.report_goal_failure(goal.xy, f"plan failed: {result.error}", immediate=True)
            self.ctx.emit("plan_failed", goal=list(goal.xy), error=str(result.error), message=result.message)
            self.feedback_message = f"{result.error}: {result.message}"
            return Status.FAILURE
        path = np.asarray(result.path, dtype=np.float64)
        snapped = float(np.hypot(*(path[-1] - np.asarray(goal.xy)))) if len(path) else 0.0
        if goal.kind == GoalSource.FRONTIER and snapped > SNAP_TOLERANCE_M:
            # The planner moved an unreachable frontier goal to the nearest free spot; going there
            # once may reveal the way, going there again would loop without seeing anything new.
            self.ctx.report_goal_failure(goal.xy, "goal unreachable (snapped)")
        self.write(self.ctx.keys.path, path)
        self.ctx.emit(
            "path_planned", goal=list(goal.xy), length_m=round(path_length(path), 3), waypoints=len(path)
        )
        self.feedback_message = f"path {path_length(path):.1f} m, {len(path)} waypoints"
        return Status.SUCCESS

    def _destination(self, goal: Goal) -> npt.NDArray[np.float64]:
        """Where to plan to: the goal itself, except for an instance point off the known free floor.

        An instance point is where a detection's 3D centre lies: on a table top, on a shelf, or
        in unknown space under what the LiDAR saw. The robot is to look at it from near by, so
        the destination is a known-free spot with a line of sight to it
        (:func:`skills.approach.approach_point`) when the map offers one. The goal on the
        blackboard stays the point (its validity and retirement are judged there).
        """
        goal_xy = np.asarray(goal.xy, dtype=np.float64)
        if goal.kind != GoalSource.INSTANCE:
            return goal_xy
        grid, pose = self.ctx.grid, self.ctx.pose
        cell = grid.world_to_cell(goal_xy.reshape(1, 2))[0]
        if bool(grid.in_bounds(cell.reshape(1, 2))[0]) and grid.state[cell[0], cell[1]] == FREE:
            return goal_xy
        spot = approach_point(
            grid.state,
            grid.resolution,
            grid.origin,
            goal.xy,
            (pose.x, pose.y),
            ApproachParams(clearance_m=self.ctx.robot_radius_m),
        )
        return goal_xy if spot is None else np.asarray(spot, dtype=np.float64)

    def sync_planner(self) -> None:
        """Feed the planner every map update since the last plan (a full build the first time)."""
        pending = [update for update, _pose in self.ctx.map_updates.drain(PLANNER_CONSUMER)]
        if not self._built:
            self.ctx.planner.update(self.ctx.grid, None)
            self._built = True
            return
        merged = merge_updates(pending)
        if merged is not None and not merged.is_empty:
            self.ctx.planner.update(self.ctx.grid, merged)
