"""Every blackboard key the mission trees use, declared in one place.

Keys live under a per-mission namespace (``/<mission>/...``) so that two missions in one process
(tests, benchmark workers) never share state through py_trees' process-wide blackboard storage.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import py_trees


@dataclass(frozen=True)
class BlackboardKeys:
    """Absolute blackboard key names for one mission.

    Attributes:
        frontier_targets: ``skills.frontiers.FrontierTargets`` of the current map (written by
            UpdateFrontiers).
        goal: the selected goal, a ``trees.context.Goal`` (written by goal selectors).
        path: the path to the goal, ``(N, 2)`` float64 metres in the map frame (written by
            ComputePathToGoal).
        plan_error: the last planning failure as a ``skills.planning.PlanResult`` (ComputePathToGoal).
        follow_status: the follower's latest progress, a ``trees.context.FollowStatus`` (FollowPath).
        prompts: the detector prompts of the mission now, ``list[str]`` (written by the mission
            controller from the plan's outstanding targets).
        subtask: the plan's current subtask, an ``executive.plan`` model (mission controller).
        verified: the node chosen for the current go-to target, a ``skills.verification``
            result (VerifyTarget).
        recoveries: stuck recoveries run so far this mission, per goal: ``dict[tuple[float,
            float], int]`` keyed by the goal's map-frame position in metres rounded to 0.1 m
            (written by ``trees.subtrees.recovery.RecoverWhenStuck``).
    """

    namespace: str
    frontier_targets: str
    goal: str
    path: str
    plan_error: str
    follow_status: str
    prompts: str
    subtask: str
    verified: str
    recoveries: str

    @classmethod
    def for_mission(cls, mission_id: str) -> BlackboardKeys:
        """Keys under ``/<mission_id>/``; ``mission_id`` must be a plain identifier."""
        if not mission_id.replace("_", "").isalnum():
            raise ValueError(f"mission id must be alphanumeric or '_', got {mission_id!r}")
        ns = f"/{mission_id}"
        return cls(
            namespace=ns,
            frontier_targets=f"{ns}/frontier_targets",
            goal=f"{ns}/goal",
            path=f"{ns}/path",
            plan_error=f"{ns}/plan_error",
            follow_status=f"{ns}/follow_status",
            prompts=f"{ns}/prompts",
            subtask=f"{ns}/subtask",
            verified=f"{ns}/verified",
            recoveries=f"{ns}/recoveries",
        )

    def all(self) -> list[str]:
        """Every key name (the namespace excluded)."""
        return [getattr(self, f.name) for f in fields(self) if f.name != "namespace"]


def peek(key: str) -> Any:
    """Read a key for display (views, recordings) without a client; ``None`` when unset."""
    if py_trees.blackboard.Blackboard.exists(key):
        return py_trees.blackboard.Blackboard.get(key)
    return None
