"""ReportTarget: announce the verified object as the target, once the robot stands by it."""

from __future__ import annotations

import math

from py_trees.common import Status

from skills.verification import VerificationResult
from trees.base import MissionBehaviour
from trees.context import MissionContext
from trees.semantic import TargetReport


class ReportTarget(MissionBehaviour):
    """Record a :class:`TargetReport` for ``target_name`` on the verified node, mark the node
    *reported*, emit a ``target_reported`` event. SUCCESS; FAILURE when nothing is verified.

    The robot must stand within ``report_radius_m`` of the object's estimated position (it may
    only report what it is next to); otherwise FAILURE and nothing is reported.

    Args:
        ctx: the mission context.
        target_name: the plan's name of the target.
        report_radius_m: the farthest the robot may stand from the object to report it, metres.
    """

    def __init__(
        self, ctx: MissionContext, target_name: str, report_radius_m: float = 1.3, name: str | None = None
    ) -> None:
        super().__init__(name or f"ReportTarget:{target_name}", ctx, reads=(ctx.keys.verified,))
        self.target_name = target_name
        self.report_radius_m = report_radius_m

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
