import numpy as np
import pytest
from py_trees.common import Status

from memory.types import Pose2D
from trees.fakes import FakeRobot, ManualClock, ScriptedBehaviour, StraightLinePlanner
from trees.protocols import Clock, Robot


def test_fakes_implement_the_protocols() -> None:
    assert isinstance(FakeRobot(Pose2D(0, 0, 0)), Robot)
    assert isinstance(ManualClock(), Clock)


def test_fake_robot_glides_along_its_path_with_the_clock() -> None:
    robot = FakeRobot(Pose2D(0.0, 0.0, 0.0), speed_mps=1.0)
    clock = ManualClock()
    clock.attach(robot.advance)
    robot.follow_path(np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]]))
    clock.sleep(1.5)
    assert (robot.pose.x, robot.pose.y) == pytest.approx((1.5, 0.0))
    clock.sleep(1.0)
    assert (robot.pose.x, robot.pose.y) == pytest.approx((2.0, 0.5))
    assert robot.pose.yaw == pytest.approx(np.pi / 2)
    clock.sleep(5.0)
    assert (robot.pose.x, robot.pose.y) == pytest.approx((2.0, 2.0))
    assert robot.path is None
    assert clock.now() == pytest.approx(7.5)


def test_straight_line_planner_scripts_failures() -> None:
    planner = StraightLinePlanner(unreachable=[(3.0, 3.0)])
    ok = planner.plan((0, 0), (0, 4))
    assert ok.ok and ok.length_m == pytest.approx(4.0)
    bad = planner.plan((0, 0), (3.0, 3.0))
    assert not bad.ok and bad.error == "NO_PATH" and bad.path.shape == (0, 2)


def test_scripted_behaviour_follows_its_script_and_counts() -> None:
    b = ScriptedBehaviour("s", [Status.RUNNING, Status.SUCCESS])
    assert [b.tick_once() or b.status for _ in range(3)] == [Status.RUNNING, Status.SUCCESS, Status.SUCCESS]
    assert b.initialised == 2 and b.updates == 3
    assert b.terminated == [Status.SUCCESS, Status.SUCCESS]
    with pytest.raises(ValueError):
        ScriptedBehaviour("empty", [])


def test_fake_robot_backs_off_and_turns_in_place() -> None:
    robot = FakeRobot(Pose2D(1.0, 1.0, np.pi / 2), speed_mps=0.5, turn_rate_rps=1.0)
    clock = ManualClock()
    clock.attach(robot.advance)
    robot.back_off(0.4)
    clock.sleep(0.5)
    assert (robot.pose.x, robot.pose.y, robot.pose.yaw) == pytest.approx((1.0, 0.75, np.pi / 2))
    clock.sleep(0.5)
    assert robot.pose.y == pytest.approx(0.6) and robot.motion is None  # 0.4 m, not a bit more
    robot.rotate(-np.pi)
    clock.sleep(2.0)
    assert robot.pose.yaw == pytest.approx(np.pi / 2 - 2.0) and robot.motion is not None
    clock.sleep(2.0)
    assert robot.pose.yaw == pytest.approx(-np.pi / 2) and robot.motion is None
    assert (robot.pose.x, robot.pose.y) == pytest.approx((1.0, 0.6))
    assert robot.motions == [("back_off", 0.4), ("rotate", -np.pi)]
    robot.rotate(1.0)
    robot.stop()
    clock.sleep(1.0)
    assert robot.pose.yaw == pytest.approx(-np.pi / 2) and robot.stops == 1
    with pytest.raises(ValueError, match="distance_m must be a finite distance >= 0 m"):
        robot.back_off(-0.1)
    with pytest.raises(ValueError, match="angle_rad must be finite"):
        robot.rotate(float("nan"))


def test_fake_robot_stops_short_of_scripted_obstacles() -> None:
    robot = FakeRobot(Pose2D(1.0, 1.0, 0.0), speed_mps=1.0, obstacle=lambda x, y: x > 2.0 or x < 0.7)
    clock = ManualClock()
    clock.attach(robot.advance)
    path = np.array([[1.0, 1.0], [3.0, 1.0]])
    robot.follow_path(path)
    clock.sleep(2.0)
    assert 2.0 - robot.CHECK_STEP_M <= robot.pose.x <= 2.0
    np.testing.assert_array_equal(robot.path, path[1:])  # still following: stuck, not done
    robot.back_off(2.0)
    assert robot.path is None
    clock.sleep(3.0)
    assert 0.7 <= robot.pose.x <= 0.7 + robot.CHECK_STEP_M and robot.motion is None  # ended at it
