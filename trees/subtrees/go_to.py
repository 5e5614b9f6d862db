"""The ``go_to`` subtask: verify the target's candidates, drive to the chosen one, report it.

::

    [→] GoTo:<target> (memory)
        VerifyTarget          symbolic filter top-k -> verifier (in the worker; RUNNING meanwhile)
        SelectApproachGoal    a free, clear-sighted spot near the verified object
        ComputePathToGoal
        [?] Approach          RecoverWhenStuck (trees.subtrees.recovery), retrying after a recovery
            [→] Drive         (no memory: the guard is re-checked every tick)
                IsPathClear
                FollowPath
            [→] Unstick       (memory) only after FollowPath failed "stuck", at most N times per goal
                BackOffAndRotate
                ReplanFromHere  ComputePathToGoal from the freed pose; then Drive starts over
        ReportTarget
"""

from __future__ import annotations

from collections.abc import Callable

import py_trees

from memory.scene_graph import ObjectNode
from skills.verification import TargetLike
from trees.actions.back_off_and_rotate import BackOffAndRotate
from trees.actions.compute_path_to_goal import ComputePathToGoal
from trees.actions.follow_path import FollowPath, FollowPathParams
from trees.actions.report_target import ReportTarget
from trees.actions.select_approach_goal import SelectApproachGoal
from trees.actions.verify_target import (
    ConfirmParams,
    ConfirmTarget,
    VerifierFn,
    VerifyTarget,
    VerifyTargetParams,
)
from trees.conditions.is_path_clear import IsPathClear
from trees.context import MissionContext
from trees.subtrees.recovery import RecoverWhenStuck, RecoveryParams


def build_go_to(
    ctx: MissionContext,
    target: TargetLike,
    verifier: VerifierFn,
    verify_params: VerifyTargetParams | None = None,
    follow_params: FollowPathParams | None = None,
    ready: Callable[[ObjectNode], bool] | None = None,
    recovery: RecoveryParams | None = None,
    confirm: ConfirmParams | None = None,
) -> py_trees.behaviour.Behaviour:
    """The go-to subtree for ``target``; SUCCESS once reported, FAILURE if any step fails.

    ``confirm`` sets the close look before the report (:class:`ConfirmParams`).

    A stuck robot is freed and the approach re-planned and retried, at most
    ``recovery.max_recoveries_per_goal`` times per goal (default :class:`RecoveryParams`).
    """
    rec = recovery or RecoveryParams()
    drive = py_trees.composites.Sequence(
        "Drive", memory=False, children=[IsPathClear(ctx), FollowPath(ctx, follow_params)]
    )
    unstick = py_trees.composites.Sequence(
        "Unstick",
        memory=True,
        children=[BackOffAndRotate(ctx, rec.back_off), ComputePathToGoal(ctx, name="ReplanFromHere")],
    )
    approach = RecoverWhenStuck("Approach", ctx, drive, unstick, rec.max_recoveries_per_goal, retry=True)
    return py_trees.composites.Sequence(
        f"GoTo:{target.name}",
        memory=True,
        children=[
            VerifyTarget(ctx, target, verifier, verify_params, ready=ready),
            SelectApproachGoal(ctx),
            ComputePathToGoal(ctx),
            approach,
            ConfirmTarget(ctx, target, verifier, verify_params, confirm=confirm),
            ReportTarget(ctx, target.name),
        ],
    )
