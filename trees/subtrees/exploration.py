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
                    [→] Travel                    (sequence, no memory: guards re-checked)
                        IsGoalStillFrontier       re-select once the goal area is seen
                        IsPathClear               re-plan when a new obstacle blocks the path
                        FollowPath                RUNNING while driving
"""

from __future__ import annotations

import py_trees

from skills.frontiers import FrontierParams
from trees.actions.compute_path_to_goal import ComputePathToGoal
from trees.actions.follow_path import FollowPath, FollowPathParams
from trees.actions.select_frontier_goal import FrontierPolicy, SelectFrontierGoal
from trees.actions.update_frontiers import UpdateFrontiers
from trees.conditions.is_exploration_complete import IsExplorationComplete
from trees.conditions.is_goal_still_frontier import IsGoalStillFrontier
from trees.conditions.is_path_clear import IsPathClear
from trees.context import MissionContext


def build_exploration(
    ctx: MissionContext,
    policy: FrontierPolicy,
    frontier_params: FrontierParams | None = None,
    follow_params: FollowPathParams | None = None,
) -> py_trees.behaviour.Behaviour:
    """The exploration subtree for ``ctx``, choosing frontiers by ``policy``; SUCCESS when done."""
    travel = py_trees.composites.Sequence(
        "Travel",
        memory=False,
        children=[
            IsGoalStillFrontier(ctx),
            IsPathClear(ctx),
            FollowPath(ctx, follow_params),
        ],
    )
    step = py_trees.composites.Sequence(
        "ExploreStep",
        memory=True,
        children=[SelectFrontierGoal(ctx, policy), ComputePathToGoal(ctx), travel],
    )
    keep_exploring = py_trees.decorators.FailureIsRunning(
        "KeepExploring", py_trees.decorators.SuccessIsRunning("StepDone", step)
    )
    until_done = py_trees.composites.Selector(
        "ExploreUntilDone", memory=False, children=[IsExplorationComplete(ctx), keep_exploring]
    )
    return py_trees.composites.Sequence(
        "Explore", memory=False, children=[UpdateFrontiers(ctx, frontier_params), until_done]
    )
