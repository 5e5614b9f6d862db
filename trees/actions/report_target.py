"""ReportTarget: announce the verified object as the target, once the robot stands by it."""

from __future__ import annotations

import math

from py_trees.common import Status

from memory.scene_graph import ObjectNode
from skills.approach import ApproachParams, Sighting, line_of_sight, may_look_over_support, without_support
from skills.verification import VerificationResult
from trees.base import MissionBehaviour
from trees.context import MissionContext
from trees.semantic import TargetReport


class ReportTarget(MissionBehaviour):
    """Record a :class:`TargetReport` for ``target_name`` on the verified node, mark the node
    *reported*, emit a ``target_reported`` event. SUCCESS; FAILURE when nothing is verified.

    The robot must stand within ``report_radius_m`` of the object's estimated position and see it
    on its own map (:func:`skills.approach.line_of_sight`: no occupied cell between them, outside
    the object's footprint, or outside what it stands on (:func:`skills.approach.support_cells`)
    where :func:`skills.approach.may_look_over_support` allows it; a goal snapped behind a wall
    does not count); otherwise FAILURE and
    nothing is reported. The approach point was chosen with a wider sight margin, so standing
    near it passes. A camera that detected the object in the last ``fresh_sighting_s`` from
    within ``fresh_sighting_radius_m`` of where the robot stands settles it without the map: the
    map's 2D test only stands in for the cameras (it cannot see over a table edge it has mapped
    from a side the object was never seen from).

    Args:
        ctx: the mission context.
        target_name: the plan's name of the target.
        report_radius_m: the farthest the robot may stand from the object to report it, metres.
        sight: the object footprint and sight margin of the line-of-sight check (default: the
            approach's footprint, no margin).
        support_margin_m: the sight margin of a line that looks over the object's support, metres
            (the approach's: a door jamb beside the support; the robot stops near the spot).
        fresh_sighting_s: how recent a detection of the node settles the sight test, seconds of
            mission time (0 turns this off).
        fresh_sighting_radius_m: how near the robot must still be to where it stood then, metres.
    """

    def __init__(
        self,
        ctx: MissionContext,
        target_name: str,
        report_radius_m: float = 1.3,
        name: str | None = None,
        sight: ApproachParams | None = None,
        support_margin_m: float = 0.1,
        fresh_sighting_s: float = 1.0,
        fresh_sighting_radius_m: float = 0.3,
    ) -> None:
        super().__init__(name or f"ReportTarget:{target_name}", ctx, reads=(ctx.keys.verified,))
        self.target_name = target_name
        self.report_radius_m = report_radius_m
        self.sight = sight or ApproachParams(sight_margin_m=0.0)
        self.support_margin_m = support_margin_m
        self.fresh_sighting_s = fresh_sighting_s
        self.fresh_sighting_radius_m = fresh_sighting_radius_m

    def update(self) -> Status:
        """Report once."""
        result: VerificationResult | None = self.read(self.ctx.keys.verified)
        if result is None or result.node_id is None:
            self.feedback_message = "nothing verified to report"
            return Status.FAILURE
        semantic = self.ctx.need_semantic()
        node = semantic.graph.object(result.node_id)
        pose = self.ctx.pose
        distance = math.hypot(node.centroid[0] - pose.x, node.centroid[1] - pose.y)
        if distance > self.report_radius_m:
            self.feedback_message = f"{distance:.1f} m from {node.label}: too far to report"
            return Status.FAILURE
        sighting = Sighting((node.best_pose.x, node.best_pose.y), node.centroid[2])
        if not self._seen_from_here(node) and not self._in_sight(node.xy, sighting):
            self.feedback_message = f"{node.label} is not in line of sight on the map: not reported"
            return Status.FAILURE
        report = TargetReport(
            target=self.target_name,
            node_id=node.node_id,
            label=node.label,
            object_xy=(node.centroid[0], node.centroid[1]),
            robot_pose=(pose.x, pose.y, pose.yaw),
            t=self.ctx.clock.now(),
        )
        semantic.reports.append(report)
        semantic.graph.set_status(node.node_id, "reported", target=self.target_name)
        semantic.images.set_status(node.node_id, "reported")
        self.ctx.emit(
            "target_reported",
            target=self.target_name,
            node=node.node_id,
            label=node.label,
            object_xy=list(report.object_xy),
            robot_pose=list(report.robot_pose),
        )
        self.feedback_message = f"reported {node.label} as {self.target_name}"
        return Status.SUCCESS

    def _seen_from_here(self, node: ObjectNode) -> bool:
        """Whether a camera detected ``node`` just now from about where the robot stands."""
        seen = node.last_seen_pose
        if seen is None or self.fresh_sighting_s <= 0.0:
            return False
        recent = self.ctx.clock.now() - node.last_seen_time <= self.fresh_sighting_s
        pose = self.ctx.pose
        return recent and math.hypot(seen.x - pose.x, seen.y - pose.y) <= self.fresh_sighting_radius_m

    def _in_sight(self, object_xy: tuple[float, float], sighting: Sighting) -> bool:
        grid, pose = self.ctx.grid, self.ctx.pose
        cells = grid.world_to_cell([(pose.x, pose.y), object_xy])
        if not bool(grid.in_bounds(cells).all()):
            return False
        res = grid.resolution
        margin = math.ceil(self.sight.sight_margin_m / res - 1e-9)
        footprint = self.sight.object_radius_m / res
        if line_of_sight(grid.state, cells[0], cells[1], footprint, margin):
            return True
        if self.sight.support_radius_m <= 0.0:
            return False
        object_rc = (int(cells[1][0]), int(cells[1][1]))
        seen_over = without_support(grid.state, object_rc, self.sight.support_radius_m / res)
        if not may_look_over_support(
            seen_over, res, grid.origin, (pose.x, pose.y), object_xy, sighting, self.sight
        ):
            return False
        # Over the support the line keeps the approach's margin from what still blocks (a door jamb
        # beside the support): the spot was chosen with it, and the robot stops near the spot.
        over_margin = max(margin, math.ceil(self.support_margin_m / res - 1e-9))
        return line_of_sight(seen_over, cells[0], cells[1], footprint, over_margin)
