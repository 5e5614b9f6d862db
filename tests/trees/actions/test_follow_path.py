import numpy as np
import py_trees
from py_trees.common import Status

from memory.types import Pose2D
from skills.following import FollowerParams
from trees.actions.follow_path import FollowPath, FollowPathParams
from trees.context import Goal, GoalSource
from trees.fakes import tick_and_advance


def _setup(make_ctx, path):
    ctx = make_ctx(pose=Pose2D(1.0, 1.0, 0.0), speed_mps=1.0)
    py_trees.blackboard.Blackboard.set(ctx.keys.path, np.asarray(path, dtype=np.float64))
    py_trees.blackboard.Blackboard.set(ctx.keys.goal, Goal(tuple(path[-1]), GoalSource.FRONTIER))
    return ctx


def test_running_while_driving_then_success_at_the_end(make_ctx) -> None:
    ctx = _setup(make_ctx, [(1.0, 1.0), (3.0, 1.0)])
    leaf = FollowPath(ctx)
    statuses = [tick_and_advance(leaf, ctx, dt=0.5)]
    while statuses[-1] == Status.RUNNING and len(statuses) < 20:
        statuses.append(tick_and_advance(leaf, ctx, dt=0.5))
    # 2 m at 1 m/s in 0.5 s steps: within the 0.2 m tolerance after 2 s, i.e. on the fifth tick.
    assert statuses == [Status.RUNNING] * 4 + [Status.SUCCESS]
    assert len(ctx.robot.paths_sent) == 1
    assert ctx.robot.stops == 0
    assert py_trees.blackboard.Blackboard.get(ctx.keys.follow_status).progress >= 0.9


def test_stuck_robot_fails_blacklists_and_is_stopped(make_ctx) -> None:
    ctx = _setup(make_ctx, [(1.0, 1.0), (6.0, 1.0)])
    ctx.robot.frozen = True
    leaf = FollowPath(ctx, FollowPathParams(follower=FollowerParams(stuck_window_s=2.0)))
    statuses = [tick_and_advance(leaf, ctx, dt=0.5) for _ in range(6)]
    assert Status.FAILURE in statuses
    assert statuses.index(Status.FAILURE) == 4  # t = 2.0 s without progress
    assert ctx.robot.stops == 1
    assert ctx.blacklist.blocked(np.array([[6.0, 1.0]]), ctx.clock.now()).tolist() == [True]


def test_watchdog_expires_on_a_slow_robot(make_ctx) -> None:
    ctx = _setup(make_ctx, [(1.0, 1.0), (9.0, 1.0)])
    ctx.robot.speed_mps = 0.1  # progresses, so not "stuck", but far too slowly
    params = FollowPathParams(nominal_speed_mps=1.0, watchdog_factor=1.0, watchdog_slack_s=1.0)
    leaf = FollowPath(ctx, params)
    statuses = []
    while Status.FAILURE not in statuses and len(statuses) < 20:
        statuses.append(tick_and_advance(leaf, ctx, dt=1.0))
    assert len(statuses) == 11  # 8 m / 1 m/s + 1 s slack = 9 s budget: the tick at t = 10 s fails
    assert leaf.feedback_message == "watchdog expired"


def test_preemption_stops_the_robot(make_ctx) -> None:
    ctx = _setup(make_ctx, [(1.0, 1.0), (6.0, 1.0)])
    leaf = FollowPath(ctx)
    tick_and_advance(leaf, ctx)
    assert ctx.robot.path is not None
    leaf.stop(Status.INVALID)
    assert ctx.robot.stops == 1 and ctx.robot.path is None
