"""The exploration subtree: keep the frontier map current, pick a frontier, plan, drive there.

::

    [→] Explore                                  (sequence, no memory: re-ticked every tick)
        UpdateFrontiers                           frontier map <- every grid update
        [?] ExploreUntilDone                      (selector, no memory)
            IsExplorationComplete                 SUCCESS ends the subtree
            [◇] KeepExploring                     each finished or failed step -> RUNNING
                [→] ExploreStep                   (sequence with memory)
                    SelectFrontierGoal            goal <- policy(frontier targets)
                    ComputePathToGoal             path <- planner (blacklists on failure)
                    [?] Travel                    RecoverWhenStuck (trees.subtrees.recovery)
                        [→] Drive                 (sequence, no memory: guards re-checked)
                            IsGoalStillValid      re-select once the goal area is seen
                            IsPathClear           re-plan when a new obstacle blocks the path
                            FollowPath            RUNNING while driving
                        BackOffAndRotate          only after FollowPath failed "stuck" (at most
                                                  N times per goal); the step still fails after
                                                  it (the goal is blacklisted) and the next one
                                                  starts from the freed pose
                    MarkGoalVisited
"""

from __future__ import annotations

from collections.abc import Sequence

import py_trees

from skills.frontiers import FrontierParams
from skills.verification import TargetLike
from trees.actions.back_off_and_rotate import BackOffAndRotate
from trees.actions.compute_path_to_goal import ComputePathToGoal
from trees.actions.follow_path import FollowPath, FollowPathParams
from trees.actions.mark_goal_visited import MarkGoalVisited
from trees.actions.select_frontier_goal import FrontierPolicy, SelectFrontierGoal
from trees.actions.update_frontiers import UpdateFrontiers
from trees.conditions.is_candidate_found import CandidateCheck, CandidateParams, IsCandidateFound
from trees.conditions.is_exploration_complete import IsExplorationComplete
from trees.conditions.is_goal_still_valid import IsGoalStillValid
from trees.conditions.is_path_clear import IsPathClear
from trees.context import MissionContext
from trees.subtrees.recovery import RecoverWhenStuck, RecoveryParams


def build_exploration(
    ctx: MissionContext,
    policy: FrontierPolicy,
    frontier_params: FrontierParams | None = None,
    follow_params: FollowPathParams | None = None,
    recovery: RecoveryParams | None = None,
) -> py_trees.behaviour.Behaviour:
    """The exploration subtree for ``ctx``, choosing frontiers by ``policy``; SUCCESS when done.

    ``recovery``: the stuck recovery's bound and parameters (default :class:`RecoveryParams`).
    """
    until_done = py_trees.composites.Selector(
        "ExploreUntilDone",
        memory=False,
        children=[IsExplorationComplete(ctx), _keep_exploring(ctx, policy, follow_params, recovery)],
    )
    return py_trees.composites.Sequence(
        "Explore", memory=False, children=[UpdateFrontiers(ctx, frontier_params), until_done]
    )


def build_search(
    ctx: MissionContext,
    policy: FrontierPolicy,
    targets: Sequence[TargetLike],
    candidate_params: CandidateParams | None = None,
    follow_params: FollowPathParams | None = None,
    name: str = "Explore",
    check: CandidateCheck | None = None,
    recovery: RecoveryParams | None = None,
) -> py_trees.behaviour.Behaviour:
    """The ``explore`` subtask: explore (frontiers and instance points, by ``policy``) until a
    candidate for one of ``targets`` appears (SUCCESS) or nothing is left to explore (FAILURE).

    The frontier map and perception are kept current by the mission root, not here::

        [?] Explore:<targets>
            IsCandidateFound
            [→] ExploreOn
                [◇] NotExhausted (Inverter)  IsExplorationComplete (frontiers, and instance points
                                             when the policy selects them)
                [◇] KeepExploring            ExploreStep ... (with the stuck recovery, ``recovery``)
    """
    label = ", ".join(t.name for t in targets) or "anything"
    not_exhausted = py_trees.decorators.Inverter(
        "NotExhausted", IsExplorationComplete(ctx, include_instances=policy.selects_instances)
    )
    explore_on = py_trees.composites.Sequence(
        "ExploreOn",
        memory=False,
        children=[not_exhausted, _keep_exploring(ctx, policy, follow_params, recovery)],
    )
    return py_trees.composites.Selector(
        f"{name}:{label}",
        memory=False,
        children=[IsCandidateFound(ctx, targets, candidate_params, check), explore_on],
    )


def _keep_exploring(
    ctx: MissionContext,
    policy: FrontierPolicy,
    follow_params: FollowPathParams | None,
    recovery: RecoveryParams | None,
) -> py_trees.behaviour.Behaviour:
    """Select -> plan -> travel, forever: a finished or failed step just starts the next one."""
    rec = recovery or RecoveryParams()
    drive = py_trees.composites.Sequence(
        "Drive",
        memory=False,
        children=[IsGoalStillValid(ctx), IsPathClear(ctx), FollowPath(ctx, follow_params)],
    )
    travel = RecoverWhenStuck(
        "Travel", ctx, drive, BackOffAndRotate(ctx, rec.back_off), rec.max_recoveries_per_goal, retry=False
    )
    step = py_trees.composites.Sequence(
        "ExploreStep",
        memory=True,
        children=[SelectFrontierGoal(ctx, policy), ComputePathToGoal(ctx), travel, MarkGoalVisited(ctx)],
    )
    return py_trees.decorators.FailureIsRunning(
        "KeepExploring", py_trees.decorators.SuccessIsRunning("StepDone", step)
    )
