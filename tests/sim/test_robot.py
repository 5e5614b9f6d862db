"""SimRobot: collision-checked unicycle motion, path following, odometry and observations."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from py_trees.common import Status

from memory.occupancy import OccupancyGrid
from memory.types import Pose2D
from sim.clock import SimClock
from sim.profiles import get_profile
from sim.robot import SimRobot
from sim.scenes import Scene, Wall
from sim.world import SimWorld
from trees.actions.back_off_and_rotate import BackOffAndRotate
from trees.context import MissionContext
from trees.fakes import StraightLinePlanner
from trees.keys import BlackboardKeys
from trees.protocols import Robot

ROVER = get_profile("rover").without_cameras()


def room(*extra: Wall) -> Scene:
    walls = (Wall(0, 0, 10, 0), Wall(10, 0, 10, 8), Wall(10, 8, 0, 8), Wall(0, 8, 0, 0), *extra)
    return Scene("room", "indoor", (0.0, 0.0, 10.0, 8.0), (1.0, 1.0, 0.0), walls=walls)


def run(robot: SimRobot, seconds: float, dt: float = 0.05) -> list[Pose2D]:
    poses = []
    for _ in range(round(seconds / dt)):
        robot.step(dt)
        poses.append(robot.pose)
    return poses


def test_is_a_robot() -> None:
    with SimWorld(room()) as world:
        assert isinstance(SimRobot(world, ROVER, Pose2D(2.0, 2.0, 0.0)), Robot)


def test_drive_at_a_wall_stays_on_its_side() -> None:
    wall = Wall(5.0, 0.0, 5.0, 8.0, thickness=0.05)
    with SimWorld(room(wall)) as world:
        robot = SimRobot(world, ROVER, Pose2D(3.0, 4.0, 0.0))
        robot.follow_path(np.array([[3.0, 4.0], [8.0, 4.0]]))
        poses = run(robot, 8.0)
        limit = 5.0 - 0.025 - ROVER.radius_m
        assert max(p.x for p in poses) <= limit + 1e-9
        assert robot.pose.x == pytest.approx(limit, abs=SimRobot.MAX_SUBSTEP_M)
        assert robot.blocked_steps > 100
        assert robot.is_following  # it never arrives; the tree's ProgressMonitor decides
        # Head-on, sliding finds no way past: the odometer is what it drove, all but ~0.1 m of it in x.
        driven = sum(np.hypot(b.x - a.x, b.y - a.y) for a, b in itertools.pairwise(poses))
        assert robot.odometer_m == pytest.approx(driven + (poses[0].x - 3.0), abs=0.02)
        assert robot.odometer_m == pytest.approx(robot.pose.x - 3.0, abs=0.1)


def test_a_blocked_robot_slides_along_a_wall_it_meets_at_an_angle() -> None:
    wall = Wall(5.0, 0.0, 5.0, 8.0, thickness=0.05)
    with SimWorld(room(wall)) as world:
        robot = SimRobot(world, ROVER, Pose2D(3.0, 2.0, 0.6))
        robot.follow_path(np.array([[3.0, 2.0], [7.0, 4.8]]))  # ends behind the wall, 30 deg off its normal
        poses = run(robot, 6.0)
        assert max(p.x for p in poses) <= 5.0 - 0.025 - ROVER.radius_m + 1e-9  # never through
        assert robot.pose.y > 3.0  # it slid up along the wall instead of sticking where it hit


def test_one_long_step_does_not_tunnel() -> None:
    with SimWorld(room(Wall(5.0, 0.0, 5.0, 8.0, thickness=0.02))) as world:
        robot = SimRobot(world, ROVER, Pose2D(4.0, 4.0, 0.0))
        robot.follow_path(np.array([[4.0, 4.0], [9.0, 4.0]]))
        robot.step(5.0)
        assert robot.pose.x < 5.0 - ROVER.radius_m
        assert robot.blocked_steps == 1


@settings(max_examples=10, deadline=None)
@given(
    angle=st.floats(0.0, math.pi),
    thickness=st.floats(0.02, 0.3),
    gap=st.floats(0.05, 1.5),
    heading_offset=st.floats(-1.2, 1.2),
    dt=st.sampled_from([0.05, 0.2, 0.5]),
)
def test_never_passes_through_a_wall(
    angle: float, thickness: float, gap: float, heading_offset: float, dt: float
) -> None:
    # A long wall through the room centre at `angle`; the robot starts `gap` clear of it and
    # is sent along a path that crosses it.
    cx, cy = 5.0, 4.0
    ux, uy = math.cos(angle), math.sin(angle)
    nx, ny = -uy, ux  # wall normal
    wall = Wall(cx - 20 * ux, cy - 20 * uy, cx + 20 * ux, cy + 20 * uy, thickness=thickness)
    scene = Scene("open", "outdoor", (-20.0, -20.0, 30.0, 30.0), (0.0, 0.0, 0.0), walls=(wall,))
    start_offset = thickness / 2 + ROVER.radius_m + gap
    sx, sy = cx - start_offset * nx, cy - start_offset * ny
    heading = math.atan2(ny, nx) + heading_offset
    goal = (sx + 6.0 * math.cos(heading), sy + 6.0 * math.sin(heading))
    with SimWorld(scene) as world:
        robot = SimRobot(world, ROVER, Pose2D(sx, sy, heading))
        robot.follow_path(np.array([[sx, sy], goal]))
        for pose in run(robot, 10.0, dt):
            side = (pose.x - cx) * nx + (pose.y - cy) * ny
            assert side <= -(thickness / 2 + ROVER.radius_m) + 1e-9
        assert robot.blocked_steps > 0


def test_reaches_the_end_of_a_free_path() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(1.0, 1.0, math.pi / 2))
        path = np.array([[1.0, 1.0], [1.0, 5.0], [6.0, 5.0], [6.0, 2.0]])
        robot.follow_path(path)
        for _ in range(600):
            robot.step(0.05)
            if not robot.is_following:
                break
        assert not robot.is_following
        assert robot.last_command is not None and robot.last_command.done
        end = path[-1]
        assert (
            math.hypot(robot.pose.x - end[0], robot.pose.y - end[1]) <= robot.follower_params.goal_tolerance_m
        )
        assert robot.blocked_steps == 0
        # Pure pursuit cuts corners a little; it never drives much more than the path.
        assert 0.9 * 12.0 <= robot.odometer_m <= 12.0 + 0.1
        pose = robot.pose
        robot.step(1.0)
        assert robot.pose == pose  # idle after arriving


def test_speed_and_turn_limits() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(2.0, 4.0, 0.0))
        robot.follow_path(np.array([[2.0, 4.0], [9.0, 4.0]]))
        robot.step(1.0)
        assert robot.pose.x - 2.0 == pytest.approx(ROVER.max_speed_mps * 1.0, abs=1e-6)
        robot.follow_path(np.array([[robot.pose.x, 4.0], [2.0, 4.0]]))  # now behind: turn in place
        yaw0, x0 = robot.pose.yaw, robot.pose.x
        robot.step(0.5)
        assert abs(robot.pose.yaw - yaw0) == pytest.approx(ROVER.max_turn_rate_rps * 0.5)
        assert robot.pose.x == x0


def test_stop_drops_the_path() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(2.0, 4.0, 0.0))
        robot.follow_path(np.array([[2.0, 4.0], [9.0, 4.0]]))
        robot.step(0.5)
        robot.stop()
        pose = robot.pose
        robot.step(1.0)
        assert robot.pose == pose and not robot.is_following and robot.path is None


def test_bad_paths_are_refused() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(2.0, 4.0, 0.0))
        for bad in (np.zeros((0, 2)), np.zeros((2, 3)), np.array([[1.0, np.inf]])):
            with pytest.raises(ValueError):
                robot.follow_path(bad)


def test_a_robot_started_in_an_overlap_can_back_out() -> None:
    with SimWorld(room(Wall(5.0, 0.0, 5.0, 8.0))) as world:
        robot = SimRobot(world, ROVER, Pose2D(4.8, 4.0, math.pi))  # overlapping the wall
        robot.follow_path(np.array([[4.8, 4.0], [2.0, 4.0]]))
        run(robot, 2.0)
        assert robot.pose.x < 4.8 - 1.0


def test_observe_returns_scan_and_due_camera_frames() -> None:
    rover = get_profile("rover")  # one camera at 2 Hz
    with SimWorld(room()) as world:
        robot = SimRobot(world, rover, Pose2D(2.0, 4.0, 0.0))
        counts = []
        for _ in range(6):  # t = 0, 0.25, ..., 1.25
            obs = robot.observe()
            counts.append(len(obs.cameras))
            world.advance(0.25)
        assert counts == [1, 0, 1, 0, 1, 0]
        obs = robot.observe()
        assert obs.t == pytest.approx(1.5) and obs.pose == robot.pose
        assert obs.scan.ranges.shape == (rover.lidar.beams,)
        assert obs.cameras[0].name == "front" and obs.cameras[0].t == pytest.approx(1.5)
        # The body stands where the robot is, and its own sensors do not see it.
        assert np.all(obs.scan.ranges > 1.5)


def test_spot_cameras_fire_staggered() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, get_profile("spot"), Pose2D(5.0, 4.0, 0.0))
        fired: list[str] = []
        for _ in range(10):  # one second at 10 Hz
            fired += [frame.name for frame in robot.observe().cameras]
            world.advance(0.1)
        assert sorted(fired) == sorted(cam.name for cam in robot.profile.cameras)


# ---------------------------------------------------------------------------- recovery motions


def test_back_off_reverses_exactly_the_distance_then_stands() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(5.0, 4.0, math.pi / 2))
        assert robot.reverse_speed_mps == pytest.approx(0.5 * ROVER.max_speed_mps)
        robot.back_off(0.6)
        assert robot.is_moving and not robot.is_following
        robot.step(0.5)
        assert robot.pose.y == pytest.approx(4.0 - 0.5 * robot.reverse_speed_mps)
        run(robot, 3.0)
        assert (robot.pose.x, robot.pose.y, robot.pose.yaw) == pytest.approx((5.0, 3.4, math.pi / 2))
        assert not robot.is_moving and not robot.motion_blocked
        assert robot.odometer_m == pytest.approx(0.6)


def test_rotate_turns_in_place_by_the_angle_at_the_turn_rate() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(5.0, 4.0, 0.0))
        robot.rotate(-2.0)
        robot.step(0.5)
        assert robot.pose.yaw == pytest.approx(-ROVER.max_turn_rate_rps * 0.5)
        run(robot, 3.0)
        assert (robot.pose.x, robot.pose.y, robot.pose.yaw) == pytest.approx((5.0, 4.0, -2.0))
        assert not robot.is_moving and robot.odometer_m == 0.0


def test_a_new_command_or_stop_replaces_the_motion() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(5.0, 4.0, 0.0))
        robot.follow_path(np.array([[5.0, 4.0], [8.0, 4.0]]))
        robot.back_off(1.0)
        assert not robot.is_following and robot.path is None
        robot.step(0.5)
        robot.stop()
        pose = robot.pose
        run(robot, 1.0)
        assert robot.pose == pose and not robot.is_moving
        robot.rotate(1.0)
        robot.follow_path(np.array([[pose.x, pose.y], [8.0, 4.0]]))
        robot.step(0.2)
        assert robot.is_following and robot.pose.yaw == pytest.approx(0.0)  # no turn: the path won


def test_bad_motions_are_refused() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, ROVER, Pose2D(5.0, 4.0, 0.0))
        for bad in (-0.1, math.inf, math.nan):
            with pytest.raises(ValueError, match="back_off distance_m must be a finite distance >= 0 m"):
                robot.back_off(bad)
        with pytest.raises(ValueError, match="rotate angle_rad must be finite"):
            robot.rotate(math.inf)
        with pytest.raises(ValueError, match="reverse_speed_mps must be a finite speed > 0 m/s"):
            SimRobot(world, ROVER, Pose2D(2.0, 2.0, 0.0), reverse_speed_mps=0.0)


def test_backing_into_a_wall_stops_short_and_does_not_slide() -> None:
    wall = Wall(3.0, 0.0, 3.0, 8.0, thickness=0.05)
    with SimWorld(room(wall)) as world:
        # Facing away from the wall, 30 degrees off its normal: reversing meets it at an angle.
        robot = SimRobot(world, ROVER, Pose2D(4.0, 4.0, math.radians(-30.0)))
        robot.back_off(3.0)
        poses = run(robot, 10.0)
        limit = 3.0 + 0.025 + ROVER.radius_m
        assert min(p.x for p in poses) >= limit - 1e-9
        assert robot.pose.x == pytest.approx(limit, abs=SimRobot.MAX_SUBSTEP_M)
        assert robot.motion_blocked and not robot.is_moving and robot.blocked_steps == 1
        # Straight back along the heading it had, never deflected along the wall.
        dx, dy = robot.pose.x - 4.0, robot.pose.y - 4.0
        assert math.atan2(dy, dx) == pytest.approx(math.radians(150.0), abs=1e-6)
        assert robot.pose.yaw == pytest.approx(math.radians(-30.0))


@settings(max_examples=10, deadline=None)
@given(
    angle=st.floats(0.0, math.pi),
    thickness=st.floats(0.02, 0.3),
    gap=st.floats(0.0, 1.0),
    heading_offset=st.floats(-1.2, 1.2),
    dt=st.sampled_from([0.05, 0.2, 0.5, 2.0]),
)
def test_reversing_never_enters_a_wall(
    angle: float, thickness: float, gap: float, heading_offset: float, dt: float
) -> None:
    # A long wall through the room centre at `angle`; the robot stands `gap` clear of it with its
    # back to it and backs off farther than the gap.
    cx, cy = 5.0, 4.0
    ux, uy = math.cos(angle), math.sin(angle)
    nx, ny = -uy, ux  # wall normal
    wall = Wall(cx - 20 * ux, cy - 20 * uy, cx + 20 * ux, cy + 20 * uy, thickness=thickness)
    scene = Scene("open", "outdoor", (-20.0, -20.0, 30.0, 30.0), (0.0, 0.0, 0.0), walls=(wall,))
    start_offset = thickness / 2 + ROVER.radius_m + gap
    sx, sy = cx - start_offset * nx, cy - start_offset * ny
    heading = math.atan2(-ny, -nx) + heading_offset  # facing away: reversing goes toward the wall
    with SimWorld(scene) as world:
        robot = SimRobot(world, ROVER, Pose2D(sx, sy, heading))
        robot.back_off(gap / max(math.cos(heading_offset), 0.3) + 1.0)
        for pose in run(robot, 8.0, dt):
            side = (pose.x - cx) * nx + (pose.y - cy) * ny
            assert side <= -(thickness / 2 + ROVER.radius_m) + 1e-9
        assert robot.motion_blocked and not robot.is_moving


def test_the_stuck_recovery_frees_a_robot_pressed_against_a_wall() -> None:
    with SimWorld(room(Wall(5.0, 0.0, 5.0, 8.0, thickness=0.05))) as world:
        robot = SimRobot(world, ROVER, Pose2D(3.0, 4.0, 0.0))
        robot.follow_path(np.array([[3.0, 4.0], [8.0, 4.0]]))
        run(robot, 4.0)  # pressed against the wall, as FollowPath finds it when it reports "stuck"
        pressed = robot.pose
        assert pressed.x == pytest.approx(5.0 - 0.025 - ROVER.radius_m, abs=SimRobot.MAX_SUBSTEP_M)
        robot.stop()
        clock = SimClock(world, robot)
        ctx = MissionContext(
            robot,
            clock,
            OccupancyGrid((10, 10), 1.0),
            StraightLinePlanner(),
            BlackboardKeys.for_mission("simrec"),
        )
        ctx.robot_radius_m = ROVER.radius_m
        leaf = BackOffAndRotate(ctx)
        statuses = []
        for _ in range(100):
            ctx.observation = robot.observe()
            leaf.tick_once()
            statuses.append(leaf.status)
            if leaf.status != Status.RUNNING:
                break
            clock.sleep(0.1)
        assert statuses[-1] == Status.SUCCESS, leaf.feedback_message
        assert robot.pose.x == pytest.approx(pressed.x - 0.5, abs=0.03)  # 0.5 m off the wall
        assert abs(robot.pose.yaw) == pytest.approx(math.pi / 2, abs=0.05)  # and turned aside
        assert not robot.is_moving and robot.motion_blocked is False
