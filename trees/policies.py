"""Frontier policies: how each method turns frontier targets into a goal.

A policy is ``policy(pose, targets, blacklist, t) -> Goal | None`` (see
``trees.actions.select_frontier_goal``); the methods differ by policy and parameters, never by
copies of the behaviours.
"""

from __future__ import annotations

from memory.types import Pose2D
from skills.frontiers import FrontierTargets
from skills.selection import Blacklist, GoalDecision, GoalKind, closest_frontier
from trees.context import Goal
from trees.context import GoalSource


def goal_from_decision(decision: GoalDecision, t: float) -> Goal | None:
    """The tree's goal for a selection decision; ``None`` for HOLD."""
    if decision.kind == GoalKind.HOLD:
        return None
    kind = GoalSource.INSTANCE if decision.kind == GoalKind.INSTANCE else GoalSource.FRONTIER
    xy = (float(decision.xy[0]), float(decision.xy[1]))
    return Goal(xy=xy, kind=kind, score=float(decision.score), terms=dict(decision.terms), selected_t=t)


class ClosestFrontierPolicy:
    """The classic baseline: the nearest frontier point (Euclidean) beyond ``delta_reached_m``.

    Args:
        delta_reached_m: frontier points nearer than this count as reached, metres.
    """

    def __init__(self, delta_reached_m: float = 1.0) -> None:
        self.delta_reached_m = delta_reached_m

    def __call__(self, pose: Pose2D, targets: FrontierTargets, blacklist: Blacklist, t: float) -> Goal | None:
        """Pick the nearest selectable frontier target."""
        decision = closest_frontier(pose, targets.points_xy, self.delta_reached_m, blacklist, t)
        return goal_from_decision(decision, t)
