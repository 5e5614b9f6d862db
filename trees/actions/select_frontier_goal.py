"""SelectFrontierGoal: choose the next frontier target by the method's policy."""

from __future__ import annotations

from collections.abc import Callable

from py_trees.common import Status

from memory.types import Pose2D
from skills.frontiers import FrontierTargets
from skills.selection import Blacklist
from trees.base import MissionBehaviour
from trees.context import Goal, MissionContext

FrontierPolicy = Callable[[Pose2D, FrontierTargets, Blacklist, float], Goal | None]
"""``policy(pose, targets, blacklist, t) -> Goal | None``: pick a target the blacklist allows."""


class SelectFrontierGoal(MissionBehaviour):
    """Write the policy's choice among the non-blacklisted frontier targets to ``goal``.

    SUCCESS with a goal; FAILURE when no target is selectable (the goal is cleared).
    """

    def __init__(self, ctx: MissionContext, policy: FrontierPolicy, name: str = "SelectFrontierGoal") -> None:
        super().__init__(name, ctx, reads=(ctx.keys.frontier_targets,), writes=(ctx.keys.goal,))
        self.policy = policy

    def update(self) -> Status:
        """Run the policy once per activation."""
        targets: FrontierTargets | None = self.read(self.ctx.keys.frontier_targets)
        now = self.ctx.clock.now()
        if targets is None or len(targets.points_xy) == 0:
            self.clear(self.ctx.keys.goal)
            self.feedback_message = "no frontier targets"
            return Status.FAILURE
        goal = self.policy(self.ctx.pose, targets, self.ctx.blacklist, now)
        if goal is None:
            self.clear(self.ctx.keys.goal)
            self.feedback_message = "no selectable frontier"
            return Status.FAILURE
        self.write(self.ctx.keys.goal, goal)
        self.ctx.emit(
            "goal_selected", kind=goal.kind.value, xy=list(goal.xy), score=goal.score, terms=goal.terms
        )
        self.feedback_message = f"({goal.xy[0]:.1f}, {goal.xy[1]:.1f}) score {goal.score:.2f}"
        return Status.SUCCESS
