"""The exploration subtree end to end over fakes: a disk 'sensor' reveals a walled ground truth."""

import numpy as np
import py_trees
from py_trees.common import Status

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, GridUpdate, OccupancyGrid
from memory.types import Pose2D
from trees.contract import check_blackboard_contract
from trees.policies import ClosestFrontierPolicy
from trees.subtrees.exploration import build_exploration


def _truth() -> np.ndarray:
    """60 x 80 cells (6 m x 8 m at 0.1 m): outer walls and an inner wall with a door."""
    truth = np.full((60, 80), FREE, dtype=np.int8)
    truth[0, :] = truth[-1, :] = OCCUPIED
    truth[:, 0] = truth[:, -1] = OCCUPIED
    truth[:, 40] = OCCUPIED
    truth[25:35, 40] = FREE  # a 1 m door
    return truth


def _reveal(grid: OccupancyGrid, truth: np.ndarray, pose: Pose2D, radius_m: float) -> GridUpdate:
    """Copy the ground truth inside a disk around the robot, stopping at walls by line of sight."""
    before = grid.state.copy()
    rc = grid.world_to_cell([pose.x, pose.y])
    r = int(radius_m / grid.resolution)
    for angle in np.linspace(-np.pi, np.pi, 360, endpoint=False):
        for step in range(r):
            row = int(rc[0] + step * np.sin(angle))
            col = int(rc[1] + step * np.cos(angle))
            if not (0 <= row < truth.shape[0] and 0 <= col < truth.shape[1]):
                break
            grid.state[row, col] = truth[row, col]
            if truth[row, col] == OCCUPIED:
                break
    changed = np.argwhere(before != grid.state).astype(np.int64)
    return GridUpdate(slice(0, truth.shape[0]), slice(0, truth.shape[1]), changed)


def test_explores_both_rooms_then_reports_done(make_ctx) -> None:
    truth = _truth()
    grid = OccupancyGrid(truth.shape, 0.1)
    ctx = make_ctx(grid=grid, pose=Pose2D(1.0, 1.0, 0.0), speed_mps=1.0)
    root = build_exploration(ctx, ClosestFrontierPolicy(delta_reached_m=0.5))
    check_blackboard_contract(root)
    tree = py_trees.trees.BehaviourTree(root)
    statuses = []
    for _ in range(3000):
        ctx.observation = ctx.robot.observe()
        ctx.map_updates.push(_reveal(grid, truth, ctx.pose, 2.5), ctx.pose)
        tree.tick()
        statuses.append(root.status)
        if root.status != Status.RUNNING:
            break
        ctx.clock.sleep(0.1)
    assert root.status == Status.SUCCESS
    assert Status.FAILURE not in statuses
    free_truth = truth == FREE
    assert (grid.state[free_truth] != UNKNOWN).mean() > 0.97
    assert ctx.robot.pose.x > 4.0 or len(ctx.robot.paths_sent) > 3  # it went through the door
    assert (grid.state[:, 41:] != UNKNOWN).any()
