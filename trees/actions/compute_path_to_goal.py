"""ComputePathToGoal: plan from the robot to the selected goal on the current map."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt
from py_trees.common import Status

from memory.occupancy import FREE
from skills.approach import ApproachParams, Sighting, above_the_eyes, approach_point, view_band_for
from trees.base import MissionBehaviour
from trees.context import Goal, GoalSource, MissionContext, merge_updates, path_length

PLANNER_CONSUMER = "planner"
SNAP_TOLERANCE_M = 0.3
"""A frontier goal the planner had to move farther than this counts as a failed goal, metres."""
INSTANCE_MATCH_M = 0.5
"""An instance goal's object is the scene-graph node nearest it within this distance, metres."""
VIEW_BAND_M = (1.2, 1.6)
"""An instance point above the cameras is looked at from at least this far, metres
(``ApproachParams.view_band_m``; farther the higher it is, ``skills.approach.view_band_for``): a
glimpse is to be seen close up; its support's edge hides it from nearer."""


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
        """Where to plan to: the goal itself, except for an instance point off the known free floor
        or above the cameras.

        An instance point is where a detection's 3D centre lies: on a table top, on a shelf, or
        in unknown space under what the LiDAR saw. The robot is to look at it from near by, so
        the destination is a known-free spot with a line of sight to it
        (:func:`skills.approach.approach_point`) when the map offers one, chosen from how the
        cameras saw its node (:meth:`_sighting`): near where they saw it from, and for an object
        above the cameras from ``VIEW_BAND_M`` away or farther the higher it is
        (:func:`skills.approach.view_band_for`), where it shows enough pixels for a close-up
        caption. The goal on the blackboard stays the point (its validity and retirement are
        judged there).
        """
        goal_xy = np.asarray(goal.xy, dtype=np.float64)
        if goal.kind != GoalSource.INSTANCE:
            return goal_xy
        grid, pose = self.ctx.grid, self.ctx.pose
        sighting = self._sighting(goal.xy)
        raised = sighting is not None and above_the_eyes(sighting.object_z_m, self.ctx.eye_height_m)
        cell = grid.world_to_cell(goal_xy.reshape(1, 2))[0]
        on_free_floor = bool(grid.in_bounds(cell.reshape(1, 2))[0]) and grid.state[cell[0], cell[1]] == FREE
        if on_free_floor and not raised:  # a table above the LiDAR's band leaves its top free
            return goal_xy
        eye = self.ctx.eye_height_m
        band = VIEW_BAND_M
        if raised and sighting is not None and eye is not None:
            band = view_band_for(sighting.object_z_m, eye, VIEW_BAND_M)
        spot = approach_point(
            grid.state,
            grid.resolution,
            grid.origin,
            goal.xy,
            (pose.x, pose.y),
            ApproachParams(
                clearance_m=self.ctx.robot_radius_m,
                eye_height_m=self.ctx.eye_height_m,
                view_band_m=band,
            ),
            sighting,
        )
        return goal_xy if spot is None else np.asarray(spot, dtype=np.float64)

    def _sighting(self, goal_xy: tuple[float, float]) -> Sighting | None:
        """How the cameras saw the object at the instance point ``goal_xy``: the best view's
        position and the centre's height of the scene-graph object node nearest the point (within
        ``INSTANCE_MATCH_M``, metres; the point merges the same detections the node does);
        ``None`` without semantic memory or without such a node."""
        semantic = self.ctx.semantic
        if semantic is None:
            return None
        nodes = semantic.graph.objects()
        if not nodes:
            return None
        distances = [math.hypot(n.centroid[0] - goal_xy[0], n.centroid[1] - goal_xy[1]) for n in nodes]
        nearest = min(range(len(nodes)), key=distances.__getitem__)
        if distances[nearest] > INSTANCE_MATCH_M:
            return None
        node = nodes[nearest]
        return Sighting((node.best_pose.x, node.best_pose.y), node.centroid[2])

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
