"""SelectFrontierGoal: choose the next frontier target by the method's policy."""

from __future__ import annotations

from typing import Protocol

from py_trees.common import Status

from memory.types import Pose2D
from skills.frontiers import FrontierTargets
from skills.selection import Blacklist
from trees.base import MissionBehaviour
from trees.context import Goal, MissionContext


class FrontierPolicy(Protocol):
    """``policy(pose, targets, blacklist, t) -> Goal | None``: pick a target the blacklist allows.

    ``selects_instances`` says whether the policy may also choose instance-based target points
    (the semantic memory's); exploration is exhausted only when nothing the policy can choose
    is left (:class:`trees.conditions.is_exploration_complete.IsExplorationComplete`).
    """

    selects_instances: bool

    def __call__(self, pose: Pose2D, targets: FrontierTargets, blacklist: Blacklist, t: float) -> Goal | None:
        """The goal to explore next (map frame), or None when nothing is selectable."""
        ...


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
        if targets is None:
            self.clear(self.ctx.keys.goal)
            self.feedback_message = "no frontier map yet"
            return Status.FAILURE
        # Even with no frontier target left the policy is asked: it may choose an instance point.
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
