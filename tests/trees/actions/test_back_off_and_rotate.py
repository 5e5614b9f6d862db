"""BackOffAndRotate tick by tick over the fake robot: reverse, turn, stop early, stop on preemption."""

import math

import numpy as np
import pytest
from py_trees.common import Status

from memory.types import LaserScan, Pose2D
from trees.actions.back_off_and_rotate import (
    BackOffAndRotate,
    BackOffAndRotateParams,
    open_side,
    rear_room_m,
    reversed_along,
)
from trees.fakes import tick_and_advance

R, S, F = Status.RUNNING, Status.SUCCESS, Status.FAILURE


def _scan(ranges: list[float], max_range: float = 10.0) -> LaserScan:
    """Beams at 0, 90, 180 and 270 degrees (front, left, back, right) in the body frame."""
    angles = np.array([0.0, math.pi / 2, math.pi, -math.pi / 2])
    return LaserScan(angles=angles, ranges=np.array(ranges, dtype=np.float64), max_range=max_range)


def _ctx(make_ctx, speed_mps=0.5, turn_rate_rps=1.0, obstacle=None, scan=None):
    ctx = make_ctx(pose=Pose2D(1.0, 1.0, 0.0), speed_mps=speed_mps)
    robot = ctx.robot
    robot.turn_rate_rps = turn_rate_rps
    robot.obstacle = obstacle
    if scan is not None:
        robot._scan_fn = lambda _pose: scan
    events = []
    ctx.emit = lambda event, /, **data: events.append((event, data))
    ctx.observation = robot.observe()
    return ctx, events


def _run(leaf, ctx, ticks, dt=0.25):
    statuses, poses = [], []
    for _ in range(ticks):
        statuses.append(tick_and_advance(leaf, ctx, dt))
        poses.append(ctx.robot.pose)
        if statuses[-1] != R:
            break
    return statuses, poses


def test_reverses_then_turns_to_the_open_side_then_succeeds(make_ctx) -> None:
    ctx, events = _ctx(make_ctx)
    leaf = BackOffAndRotate(ctx)
    statuses, _ = _run(leaf, ctx, 30)
    # 0.5 m at 0.5 m/s in 0.25 s ticks: reversed on the fifth tick, which starts the turn; 90 degrees
    # at 1 rad/s: 1.5 rad after six more ticks, the rest of pi/2 in the seventh.
    assert statuses == [R] * 11 + [S]
    robot = ctx.robot
    assert robot.motions == [("back_off", 0.5), ("rotate", pytest.approx(math.pi / 2))]
    assert (robot.pose.x, robot.pose.y, robot.pose.yaw) == pytest.approx((0.5, 1.0, math.pi / 2))
    assert robot.stops == 1 and robot.motion is None
    assert leaf.feedback_message == "backed off 0.50 m, turned +90°"
    assert events == [
        (
            "back_off_and_rotate",
            {
                "outcome": "done",
                "reversed_m": 0.5,
                "turned_rad": pytest.approx(math.pi / 2, abs=1e-3),
                "blocked_behind": False,
                "at": [0.5, 1.0],
            },
        )
    ]


def test_feedback_while_moving(make_ctx) -> None:
    ctx, _ = _ctx(make_ctx)
    leaf = BackOffAndRotate(ctx)
    _run(leaf, ctx, 3)
    assert leaf.feedback_message == "backing off 0.25 of 0.50 m"
    _run(leaf, ctx, 4)
    assert leaf.feedback_message == "turning +29 of +90°"  # 0.5 rad after two turning ticks


def test_turns_clockwise_when_the_right_is_more_open(make_ctx) -> None:
    ctx, _ = _ctx(make_ctx, scan=_scan([5.0, 0.6, np.inf, 4.0]))  # a wall close on the left
    statuses, _ = _run(BackOffAndRotate(ctx), ctx, 30)
    assert statuses[-1] == S
    assert ctx.robot.motions[1] == ("rotate", pytest.approx(-math.pi / 2))
    assert ctx.robot.pose.yaw == pytest.approx(-math.pi / 2)


def test_stops_early_at_an_obstacle_behind_and_still_turns(make_ctx) -> None:
    # Something the scan does not show (below the LiDAR) is 0.2 m behind the robot's centre.
    ctx, events = _ctx(make_ctx, obstacle=lambda x, y: x < 0.8)
    leaf = BackOffAndRotate(ctx, BackOffAndRotateParams(stall_window_s=1.0))
    statuses, poses = _run(leaf, ctx, 40)
    assert statuses[-1] == S
    assert min(p.x for p in poses) >= 0.8  # never into it
    assert ctx.robot.motions[0] == ("back_off", 0.5)
    assert ctx.robot.motions[1][0] == "rotate"  # it gave up reversing and turned
    # Blocked at 0.2 m during the second step (last progress seen on tick 3, t = 0.5 s): the 1 s
    # stall window ends the reverse on tick 7 (t = 1.5 s), then the turn takes seven ticks.
    assert statuses.index(S) == 6 + 7
    # The fake stops at its last free check point, under CHECK_STEP_M short of the obstacle.
    assert events[-1][1]["reversed_m"] == pytest.approx(0.2, abs=ctx.robot.CHECK_STEP_M)
    assert leaf.feedback_message == "backed off 0.19 m (blocked behind), turned +90°"
    assert events[-1][1]["blocked_behind"] is True


def test_the_scan_shortens_the_back_off_to_the_room_behind(make_ctx) -> None:
    # A return 0.6 m straight behind: a 0.3 m disc has 0.3 m of room, less the 0.1 m margin.
    ctx, _ = _ctx(make_ctx, scan=_scan([np.inf, np.inf, 0.6, np.inf]))
    assert ctx.robot_radius_m == 0.3
    statuses, poses = _run(BackOffAndRotate(ctx), ctx, 30)
    assert statuses[-1] == S
    assert ctx.robot.motions[0] == ("back_off", pytest.approx(0.2))
    assert min(p.x for p in poses) == pytest.approx(0.8)


def test_no_room_behind_only_turns(make_ctx) -> None:
    ctx, _ = _ctx(make_ctx, scan=_scan([np.inf, np.inf, 0.35, np.inf]))
    leaf = BackOffAndRotate(ctx)
    statuses, _ = _run(leaf, ctx, 30)
    assert statuses == [R] * 7 + [S]
    assert [kind for kind, _ in ctx.robot.motions] == ["rotate"]
    assert ctx.robot.pose.x == 1.0
    assert leaf.feedback_message == "backed off 0.00 m (blocked behind), turned +90°"


def test_a_robot_that_cannot_move_at_all_fails_clearly(make_ctx) -> None:
    ctx, events = _ctx(make_ctx)
    ctx.robot.frozen = True
    leaf = BackOffAndRotate(ctx, BackOffAndRotateParams(stall_window_s=1.0))
    statuses, _ = _run(leaf, ctx, 30)
    # 1 s without reversing (tick 5 at t = 1.0 s), then 1 s without turning (tick 9).
    assert statuses == [R] * 8 + [F]
    assert leaf.feedback_message == (
        "cannot move: blocked behind and unable to turn (backed off 0.00 m (blocked behind), turned +0°)"
    )
    assert ctx.robot.stops == 1 and ctx.robot.motion is None
    assert events[-1][1]["outcome"] == "cannot_move"


def test_watchdog_expires_on_a_slow_robot(make_ctx) -> None:
    # 0.05 m/s keeps making progress (no stall) but far too slowly for the watchdog:
    # 0.5 m / 0.3 m/s + (pi/2) / 1 rad/s = 3.24 s, no slack.
    ctx, events = _ctx(make_ctx, speed_mps=0.05)
    params = BackOffAndRotateParams(watchdog_factor=1.0, watchdog_slack_s=0.0)
    leaf = BackOffAndRotate(ctx, params)
    statuses, _ = _run(leaf, ctx, 40)
    assert statuses == [R] * 13 + [F]  # the tick at t = 3.25 s
    assert leaf.feedback_message.startswith("watchdog expired after 3.2 s")
    assert ctx.robot.stops == 1 and ctx.robot.motion is None
    assert events[-1][1]["outcome"] == "watchdog"


def test_preemption_stops_the_robot(make_ctx) -> None:
    ctx, _ = _ctx(make_ctx)
    leaf = BackOffAndRotate(ctx)
    _run(leaf, ctx, 2)
    assert ctx.robot.motion is not None
    leaf.stop(Status.INVALID)
    assert ctx.robot.stops == 1 and ctx.robot.motion is None
    pose = ctx.robot.pose
    ctx.clock.sleep(1.0)
    assert ctx.robot.pose == pose
    leaf.stop(Status.INVALID)  # a second stop has nothing left to stop
    assert ctx.robot.stops == 1


def test_running_again_starts_from_the_new_pose(make_ctx) -> None:
    ctx, _ = _ctx(make_ctx)
    leaf = BackOffAndRotate(ctx)
    assert _run(leaf, ctx, 30)[0][-1] == S
    assert _run(leaf, ctx, 30)[0][-1] == S
    # Facing +y after the first run: the second backs off along -y and turns to face -x.
    robot = ctx.robot
    assert (robot.pose.x, robot.pose.y, abs(robot.pose.yaw)) == pytest.approx((0.5, 0.5, math.pi))


@pytest.mark.parametrize(
    ("field", "value", "reason"),
    [
        ("back_off_m", -0.1, "must be >= 0"),
        ("stall_window_s", 0.0, "must be > 0"),
        ("nominal_turn_rps", 0.0, "must be > 0"),
        ("rotate_rad", math.inf, "must be finite"),
    ],
)
def test_bad_parameters_are_refused(field, value, reason) -> None:
    with pytest.raises(ValueError, match=f"BackOffAndRotateParams.{field} {reason}"):
        BackOffAndRotateParams(**{field: value})


def test_rear_room_of_a_disc() -> None:
    assert rear_room_m(_scan([np.inf] * 4), 0.3) == math.inf
    assert rear_room_m(_scan([1.0, 1.0, np.inf, 1.0]), 0.3) == math.inf  # nothing behind
    assert rear_room_m(_scan([np.inf, np.inf, 1.0, np.inf]), 0.3) == pytest.approx(0.7)
    assert rear_room_m(_scan([np.inf, np.inf, 0.2, np.inf]), 0.3) == 0.0  # already touching
    # A return behind and 0.2 m to the side meets the rim sqrt(0.3² - 0.2²) before the centre line.
    side = LaserScan(np.array([math.pi - math.atan2(0.2, 1.0)]), np.array([math.hypot(1.0, 0.2)]), 10.0)
    assert rear_room_m(side, 0.3) == pytest.approx(1.0 - math.sqrt(0.3**2 - 0.2**2))
    # Out of the swept corridor: no limit.
    beside = LaserScan(np.array([math.pi - math.atan2(0.4, 1.0)]), np.array([math.hypot(1.0, 0.4)]), 10.0)
    assert rear_room_m(beside, 0.3) == math.inf


def test_open_side_and_reversed_distance() -> None:
    assert open_side(_scan([1.0, 5.0, 1.0, 2.0])) == 1.0
    assert open_side(_scan([1.0, 2.0, 1.0, np.inf])) == -1.0  # no return counts as max range
    assert open_side(_scan([1.0, 3.0, 1.0, 3.0])) == 1.0  # a tie turns left
    assert open_side(LaserScan(np.zeros(0), np.zeros(0), 1.0)) == 1.0
    start = Pose2D(1.0, 1.0, math.pi / 2)
    assert reversed_along(start, Pose2D(1.0, 0.6, 0.0)) == pytest.approx(0.4)
    assert reversed_along(start, Pose2D(1.3, 1.2, 0.0)) == pytest.approx(-0.2)
