"""RecoverWhenStuck tick by tick: the recovery runs only after a *stuck* failure, a bounded number
of times per goal; everything else passes through as if it were not there.

Each row is one tick: the statuses of the body, the recovery, then of the node itself
(R running, S success, F failure, - not ticked / reset).
"""

import py_trees
import pytest
from py_trees.common import Status

from trees.contract import check_blackboard_contract
from trees.fakes import ScriptedBehaviour
from trees.subtrees.recovery import STUCK, RecoverWhenStuck, RecoveryParams, goal_key

R, S, F = Status.RUNNING, Status.SUCCESS, Status.FAILURE
CODE = {R: "R", S: "S", F: "F", Status.INVALID: "-"}
GOAL = (3.0, 1.0)


class _Follow(ScriptedBehaviour):
    """A scripted FollowPath: on FAILURE it records ``reason`` for its goal, as FollowPath does."""

    def __init__(self, ctx, script, reason=STUCK, goal=GOAL) -> None:
        super().__init__("Follow", script)
        self.ctx, self.reason, self.goal = ctx, reason, goal

    def update(self) -> Status:
        status = super().update()
        if status == F:
            self.ctx.report_goal_failure(self.goal, self.reason, immediate=True)
        return status


def _node(make_ctx, body_script, recovery_script, reason=STUCK, goal=GOAL, **kwargs):
    ctx = make_ctx()
    events = []  # the node's own events (the blacklisting ones are FollowPath's business)
    ctx.emit = lambda event, /, **data: event == "goal_blacklisted" or events.append((event, data))
    body = _Follow(ctx, body_script, reason, goal)
    recovery = ScriptedBehaviour("Recover", recovery_script)
    return ctx, events, RecoverWhenStuck("Travel", ctx, body, recovery, **kwargs)


def _run(node, ctx, ticks, dt=0.5):
    rows = []
    for _ in range(ticks):
        node.tick_once()
        rows.append("".join(CODE[c.status] for c in node.children) + " " + CODE[node.status])
        ctx.clock.sleep(dt)
        if node.status != R:
            break
    return rows


def test_running_and_success_pass_through(make_ctx) -> None:
    ctx, events, node = _node(make_ctx, [R, R, S], [S])
    assert _run(node, ctx, 5) == ["R- R", "R- R", "S- S"]
    assert node.recovery.initialised == 0 and events == []


@pytest.mark.parametrize("reason", ["watchdog", "plan failed: NO_PATH"])
def test_other_failures_pass_straight_through(make_ctx, reason) -> None:
    ctx, events, node = _node(make_ctx, [R, F], [S], reason=reason)
    assert _run(node, ctx, 5) == ["R- R", "F- F"]
    assert node.recovery.initialised == 0
    assert node.recoveries(GOAL) == 0 and events == []


def test_a_failure_without_any_blacklisting_passes_through(make_ctx) -> None:
    ctx = make_ctx()
    body = ScriptedBehaviour("Guard", [F])  # e.g. IsPathClear: no blacklist entry at all
    node = RecoverWhenStuck("Travel", ctx, body, ScriptedBehaviour("Recover", [S]))
    assert _run(node, ctx, 3) == ["F- F"]


def test_stuck_runs_the_recovery_once_then_fails(make_ctx) -> None:
    ctx, events, node = _node(make_ctx, [R, F], [R, R, S])
    # The recovery starts in the tick the body fails; the node fails once it is done.
    assert _run(node, ctx, 10) == ["R- R", "FR R", "FR R", "FS F"]
    assert node.recovery.initialised == 1
    assert node.recoveries(GOAL) == 1
    assert node.feedback_message == "stuck: recovery 1 of 1"
    assert events == [("stuck_recovery", {"goal": [3.0, 1.0], "attempt": 1, "limit": 1, "retry": False})]


def test_a_failed_recovery_fails_the_node(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [F], [R, F], retry=True)
    assert _run(node, ctx, 10) == ["FR R", "FF F"]
    assert node.body.initialised == 1  # no retry after a recovery that did not move the robot


def test_recoveries_are_bounded_per_goal(make_ctx) -> None:
    ctx, events, node = _node(make_ctx, [F], [S], max_recoveries_per_goal=2)
    assert _run(node, ctx, 3) == ["FS F"]
    assert _run(node, ctx, 3) == ["FS F"]
    # The third stuck failure at the same goal (0.04 m off: the same 0.1 m key) gets no recovery.
    node.body.goal = (3.04, 1.0)
    assert _run(node, ctx, 3) == ["F- F"]
    assert node.recovery.initialised == 2
    assert node.feedback_message == "stuck again: 2 recoveries used for this goal"
    # Another goal has its own allowance.
    node.body.goal = (5.0, 5.0)
    assert _run(node, ctx, 3) == ["FS F"]
    assert [data["attempt"] for _, data in events] == [1, 2, 1]


def test_the_count_holds_across_subtree_swaps(make_ctx) -> None:
    ctx, _, first = _node(make_ctx, [F], [S])
    assert _run(first, ctx, 3) == ["FS F"]
    again = RecoverWhenStuck("Travel", ctx, _Follow(ctx, [F]), ScriptedBehaviour("Recover", [S]))
    assert again.recoveries(GOAL) == 1
    assert _run(again, ctx, 3) == ["F- F"]


def test_zero_recoveries_turns_it_off(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [F], [S], max_recoveries_per_goal=0)
    assert _run(node, ctx, 3) == ["F- F"]
    with pytest.raises(ValueError, match="max_recoveries_per_goal must be >= 0"):
        RecoveryParams(max_recoveries_per_goal=-1)


def test_retry_starts_the_body_again_after_a_recovery(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [R, F, R, S], [R, S], retry=True)
    # Stuck on tick 2; recovered on tick 4, when the body starts over (the recovery is reset).
    assert _run(node, ctx, 10) == ["R- R", "FR R", "R- R", "S- S"]
    assert node.body.initialised == 2 and node.recovery.terminated[-1] == Status.INVALID


def test_retry_is_bounded_too(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [F], [S], retry=True, max_recoveries_per_goal=2)
    # Stuck, recovered, stuck, recovered, stuck: out of recoveries.
    assert _run(node, ctx, 3) == ["F- F"]
    assert node.body.initialised == 3 and node.recovery.initialised == 2


def test_an_old_stuck_entry_is_not_this_failure(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [F], [S], reason="watchdog")
    ctx.blacklist.add(GOAL, ctx.clock.now() - 1.0, STUCK)  # from an earlier drive
    assert _run(node, ctx, 3) == ["F- F"]


def test_preemption_during_the_recovery_stops_it(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [F], [R])
    assert _run(node, ctx, 2) == ["FR R", "FR R"]
    node.stop(Status.INVALID)
    assert node.recovery.terminated[-1] == Status.INVALID
    assert node.status == Status.INVALID


def test_a_new_run_clears_the_last_recovery(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [F, R], [S], max_recoveries_per_goal=1)
    assert _run(node, ctx, 3) == ["FS F"]
    assert _run(node, ctx, 1) == ["R- R"]


def test_the_recovery_key_is_declared(make_ctx) -> None:
    ctx, _, node = _node(make_ctx, [F], [S])
    check_blackboard_contract(node)
    _run(node, ctx, 3)
    assert py_trees.blackboard.Blackboard.get(ctx.keys.recoveries) == {goal_key(GOAL): 1}
    assert goal_key((3.04, 0.96)) == (3.0, 1.0)
