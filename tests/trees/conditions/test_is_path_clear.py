import numpy as np
import py_trees
from py_trees.common import Status

from memory.occupancy import OCCUPIED
from memory.types import Pose2D
from trees.conditions.is_path_clear import IsPathClear, blocked_points, resample_polyline


def test_resample_polyline_spacing_and_ends() -> None:
    pts = resample_polyline(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.5]]), 0.25)
    np.testing.assert_allclose(pts[0], [0.0, 0.0])
    np.testing.assert_allclose(pts[-1], [1.0, 0.5])
    assert np.allclose(np.linalg.norm(np.diff(pts, axis=0), axis=1)[:-1], 0.25)


def test_clear_path_succeeds_and_a_new_obstacle_fails_it(make_ctx) -> None:
    ctx = make_ctx(pose=Pose2D(1.0, 1.0, 0.0))
    py_trees.blackboard.Blackboard.set(ctx.keys.path, np.array([[1.0, 1.0], [6.0, 1.0]]))
    leaf = IsPathClear(ctx, clearance_m=0.2)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    ctx.grid.state[12, 40] = OCCUPIED  # (4.05, 1.25): 0.25 m off the path, outside the clearance
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    ctx.grid.state[11, 40] = OCCUPIED  # (4.05, 1.15): 0.15 m off the path
    leaf.tick_once()
    assert leaf.status == Status.FAILURE
    assert "blocked at (4.0" in leaf.feedback_message


def test_obstacles_right_at_the_robot_are_ignored(make_ctx) -> None:
    ctx = make_ctx(pose=Pose2D(1.0, 1.0, 0.0))
    py_trees.blackboard.Blackboard.set(ctx.keys.path, np.array([[1.0, 1.0], [6.0, 1.0]]))
    ctx.grid.state[10, 11] = OCCUPIED  # 0.15 m from the robot, inside ignore_near_m
    leaf = IsPathClear(ctx, clearance_m=0.2, ignore_near_m=0.5)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS


def test_blocked_points_respects_grid_edges(make_ctx) -> None:
    ctx = make_ctx()
    ctx.grid.state[0, 0] = OCCUPIED
    hit = blocked_points(ctx.grid, np.array([[0.05, 0.05], [5.0, 5.0], [-3.0, -3.0]]), 0.2)
    assert hit.tolist() == [True, False, False]


def test_blocked_points_equals_a_brute_force_check_over_every_occupied_cell() -> None:
    from memory.occupancy import OccupancyGrid

    rng = np.random.default_rng(3)
    for res, clearance in ((0.1, 0.25), (0.05, 0.3), (0.2, 0.1), (0.1, 0.0)):
        grid = OccupancyGrid((40, 50), res, (-1.0, -2.0))
        grid.state[rng.random(grid.shape) < 0.03] = OCCUPIED
        points = rng.uniform([-1.5, -2.5], [-1.0 + 50 * res + 0.5, -2.0 + 40 * res + 0.5], size=(300, 2))
        centres = grid.cell_to_world(np.argwhere(grid.state == OCCUPIED))
        distance = np.linalg.norm(points[:, None, :] - centres[None, :, :], axis=2)
        expected = (distance <= clearance).any(axis=1)
        assert blocked_points(grid, points, clearance).tolist() == expected.tolist()
        assert expected.any() or clearance == 0.0
