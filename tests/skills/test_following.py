"""Pure pursuit and the stuck monitor on hand-computed cases, plus a closed-loop property."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.types import Pose2D
from skills.following import FollowerParams, PathFollower, ProgressMonitor

PARAMS = FollowerParams(
    lookahead_m=0.5,
    goal_tolerance_m=0.2,
    max_speed_mps=1.0,
    max_turn_rate_rps=1.5,
    turn_in_place_rad=0.9,
    turn_exit_rad=0.3,
    heading_gain=2.5,
    slowdown_radius_m=1.0,
    min_speed_mps=0.15,
)


def test_straight_path_full_speed_no_turn() -> None:
    cmd = PathFollower(PARAMS).command(Pose2D(0.0, 0.0, 0.0), np.array([[0.0, 0.0], [5.0, 0.0]]))
    assert cmd.v_mps == pytest.approx(1.0)
    assert cmd.omega_rps == pytest.approx(0.0)
    assert not cmd.done
    assert cmd.progress == pytest.approx(0.0)
    assert cmd.remaining_m == pytest.approx(5.0)


def test_progress_and_remaining_include_lateral_offset() -> None:
    # Robot 0.3 m left of the path at x = 2: projection at s = 2 of 5.
    cmd = PathFollower(PARAMS).command(Pose2D(2.0, 0.3, 0.0), np.array([[0.0, 0.0], [5.0, 0.0]]))
    assert cmd.progress == pytest.approx(0.4)
    assert cmd.remaining_m == pytest.approx(3.0 + 0.3)
    # Target (2.5, 0): alpha = atan2(-0.3, 0.5), d = hypot(0.5, 0.3); curvature = 2 sin(alpha) / d.
    alpha = math.atan2(-0.3, 0.5)
    d = math.hypot(0.5, 0.3)
    assert cmd.omega_rps == pytest.approx(cmd.v_mps * 2.0 * math.sin(alpha) / d)
    assert cmd.omega_rps < 0.0  # steer right, back onto the path


def test_path_behind_turns_in_place() -> None:
    cmd = PathFollower(PARAMS).command(Pose2D(0.0, 0.0, 0.0), np.array([[0.0, 0.0], [-3.0, 0.0]]))
    assert cmd.v_mps == 0.0
    assert abs(cmd.omega_rps) == pytest.approx(PARAMS.max_turn_rate_rps)
    assert not cmd.done


def test_target_to_the_left_turns_left_in_place() -> None:
    cmd = PathFollower(PARAMS).command(Pose2D(0.0, 0.0, 0.0), np.array([[0.0, 0.0], [0.0, 3.0]]))
    assert cmd.v_mps == 0.0
    assert cmd.omega_rps == pytest.approx(PARAMS.max_turn_rate_rps)  # alpha = pi/2, gain 2.5 -> clipped


def test_turn_in_place_hysteresis() -> None:
    follower = PathFollower(PARAMS)
    path = np.array([[0.0, 0.0], [0.0, 5.0]])
    assert follower.command(Pose2D(0.0, 0.0, 0.0), path).v_mps == 0.0  # error pi/2 > 0.9
    # Error now 0.6 rad: below the entry threshold but above the exit one, so keep turning.
    assert follower.command(Pose2D(0.0, 0.0, math.pi / 2 - 0.6), path).v_mps == 0.0
    cmd = follower.command(Pose2D(0.0, 0.0, math.pi / 2 - 0.2), path)
    assert cmd.v_mps > 0.0
    # A fresh follower at 0.6 rad error drives (it never entered the turn).
    assert PathFollower(PARAMS).command(Pose2D(0.0, 0.0, math.pi / 2 - 0.6), path).v_mps > 0.0


def test_done_at_goal() -> None:
    cmd = PathFollower(PARAMS).command(Pose2D(4.9, 0.05, 1.0), np.array([[0.0, 0.0], [5.0, 0.0]]))
    assert cmd.done
    assert (cmd.v_mps, cmd.omega_rps) == (0.0, 0.0)
    assert cmd.progress == 1.0
    assert cmd.remaining_m == pytest.approx(math.hypot(0.1, 0.05))


def test_slows_down_near_the_end() -> None:
    path = np.array([[0.0, 0.0], [5.0, 0.0]])
    # 0.5 m left of a 1 m slowdown radius -> half speed.
    assert PathFollower(PARAMS).command(Pose2D(4.5, 0.0, 0.0), path).v_mps == pytest.approx(0.5)
    # Never below the minimum speed.
    assert PathFollower(PARAMS).command(Pose2D(4.75, 0.0, 0.0), path).v_mps == pytest.approx(0.25)
    params = FollowerParams(goal_tolerance_m=0.05, min_speed_mps=0.15, lookahead_m=0.5)
    assert PathFollower(params).command(Pose2D(4.9, 0.0, 0.0), path).v_mps == pytest.approx(0.15)


def test_turn_rate_limit_slows_instead_of_flattening() -> None:
    params = FollowerParams(lookahead_m=0.5, max_turn_rate_rps=0.5, turn_in_place_rad=1.2, turn_exit_rad=0.3)
    # Target at (0.5, 0.5) relative: alpha = pi/4, d = sqrt(0.5); curvature = 2 sin(pi/4) / d = 2.
    path = np.array([[0.0, 0.0], [0.0, 0.5], [0.0, 5.0]])
    cmd = PathFollower(params).command(Pose2D(-0.5, 0.0, 0.0), path)
    assert cmd.omega_rps == pytest.approx(0.5)
    assert cmd.v_mps == pytest.approx(0.5 / 2.0)


def test_projection_never_jumps_back_on_a_hairpin() -> None:
    # A hairpin: out along y = 0 and back along y = 0.4. On the way back the robot drifts to
    # y = 0.15, nearer the outbound leg; its projection must stay on the return leg.
    path = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 0.4], [0.0, 0.4]])
    follower = PathFollower(PARAMS)
    follower.command(Pose2D(3.0, 0.0, 0.0), path)
    follower.command(Pose2D(4.0, 0.2, 2.2), path)  # heading error 0.35 rad: driving, not turning
    cmd = follower.command(Pose2D(1.0, 0.15, math.pi), path)
    total = 8.4
    assert cmd.progress == pytest.approx((4.0 + 0.4 + 3.0) / total)
    assert cmd.remaining_m == pytest.approx(1.0 + 0.25)
    assert cmd.v_mps > 0.0  # pursues the return leg ahead, not the outbound leg behind


def test_single_point_path_and_duplicates() -> None:
    cmd = PathFollower(PARAMS).command(Pose2D(0.0, 0.0, 0.0), np.array([[2.0, 0.0]]))
    assert cmd.v_mps > 0.0 and cmd.remaining_m == pytest.approx(2.0)
    cmd = PathFollower(PARAMS).command(Pose2D(0.0, 0.0, 0.0), np.array([[0.0, 0.0], [0.0, 0.0], [3.0, 0.0]]))
    assert cmd.remaining_m == pytest.approx(3.0) and cmd.omega_rps == pytest.approx(0.0)


@pytest.mark.parametrize(
    "bad", [np.zeros((0, 2)), np.zeros((3,)), np.array([[0.0, np.nan]]), np.zeros((2, 3))]
)
def test_bad_path_raises(bad: np.ndarray) -> None:
    with pytest.raises(ValueError):
        PathFollower(PARAMS).command(Pose2D(0.0, 0.0, 0.0), bad)


def test_params_validated() -> None:
    with pytest.raises(ValueError):
        FollowerParams(lookahead_m=0.0)
    with pytest.raises(ValueError):
        FollowerParams(turn_exit_rad=1.0, turn_in_place_rad=0.5)


def _drive(path: np.ndarray, start: Pose2D, seconds: float, dt: float = 0.05) -> tuple[Pose2D, bool]:
    """Integrate an ideal unicycle under the follower; return the final pose and whether it finished."""
    follower = PathFollower(PARAMS)
    x, y, yaw = start.x, start.y, start.yaw
    for _ in range(int(seconds / dt)):
        cmd = follower.command(Pose2D(x, y, yaw), path)
        if cmd.done:
            return Pose2D(x, y, yaw), True
        x += cmd.v_mps * dt * math.cos(yaw)
        y += cmd.v_mps * dt * math.sin(yaw)
        yaw += cmd.omega_rps * dt
    return Pose2D(x, y, yaw), False


@settings(max_examples=15, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-5, 5), st.floats(-5, 5)), min_size=1, max_size=5),
    st.floats(-math.pi, math.pi),
)
def test_closed_loop_reaches_the_end(points: list[tuple[float, float]], yaw: float) -> None:
    path = np.array([(0.0, 0.0), *points])
    length = float(np.sum(np.hypot(*np.diff(path, axis=0).T)))
    # Generous budget: full length at the minimum speed plus a half turn at every corner.
    budget = length / PARAMS.min_speed_mps + len(path) * math.pi / 0.5 + 5.0
    final, done = _drive(path, Pose2D(0.0, 0.0, yaw), budget)
    assert done
    assert math.hypot(final.x - path[-1, 0], final.y - path[-1, 1]) <= PARAMS.goal_tolerance_m


# ------------------------------------------------------------------ ProgressMonitor
def test_monitor_flags_no_progress_after_the_window() -> None:
    monitor = ProgressMonitor(FollowerParams(stuck_window_s=5.0, stuck_min_progress_m=0.25))
    pose = Pose2D(0.0, 0.0, 0.0)
    stuck = [monitor.update(t, pose, 10.0 - 0.01 * t) for t in np.arange(0.0, 6.01, 0.5)]
    # 0.06 m of progress in 6 s is below 0.25 m: stuck from t = 5 s on, not before.
    assert stuck[:10] == [False] * 10
    assert all(stuck[10:])
    assert monitor.stuck_pose == pose
    assert monitor.seconds_without_progress(6.0) == pytest.approx(6.0)


def test_monitor_not_stuck_while_progressing() -> None:
    monitor = ProgressMonitor(FollowerParams(stuck_window_s=5.0, stuck_min_progress_m=0.25))
    for t in np.arange(0.0, 30.0, 0.5):
        assert not monitor.update(float(t), Pose2D(float(t) * 0.2, 0.0, 0.0), 10.0 - 0.2 * float(t))


def test_monitor_oscillation_is_stuck_and_reset_clears() -> None:
    monitor = ProgressMonitor(FollowerParams(stuck_window_s=4.0, stuck_min_progress_m=0.25))
    remaining = [5.0, 4.9, 5.0, 4.9, 5.0, 4.9, 5.0, 4.9, 5.0]
    flags = [monitor.update(float(t), Pose2D(0.0, 0.0, 0.0), r) for t, r in enumerate(remaining)]
    assert flags[:4] == [False] * 4 and flags[4]
    monitor.reset()
    assert not monitor.stuck
    assert not monitor.update(9.0, Pose2D(0.0, 0.0, 0.0), 5.0)
