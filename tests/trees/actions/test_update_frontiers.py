import numpy as np
import py_trees
from py_trees.common import Status

from memory.occupancy import FREE, UNKNOWN, GridUpdate, OccupancyGrid
from memory.types import Pose2D
from skills.frontiers import full_frontier_mask
from trees.actions.update_frontiers import UpdateFrontiers


def _reveal(grid: OccupancyGrid, rows: slice, cols: slice) -> GridUpdate:
    before = grid.state.copy()
    grid.state[rows, cols] = FREE
    changed = np.argwhere(before != grid.state).astype(np.int64)
    return GridUpdate(rows, cols, changed)


def test_publishes_targets_that_follow_every_pending_update(make_ctx) -> None:
    grid = OccupancyGrid((60, 60), 0.1)
    ctx = make_ctx(grid=grid, pose=Pose2D(1.0, 1.0, 0.0))
    leaf = UpdateFrontiers(ctx)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    assert len(py_trees.blackboard.Blackboard.get(ctx.keys.frontier_targets).points_xy) == 0
    # Two updates arrive before the next tick: both must be applied.
    ctx.map_updates.push(_reveal(grid, slice(0, 20), slice(0, 20)), Pose2D(1.0, 1.0, 0.0))
    ctx.map_updates.push(_reveal(grid, slice(0, 20), slice(20, 40)), Pose2D(3.0, 1.0, 0.0))
    leaf.tick_once()
    np.testing.assert_array_equal(leaf.frontier_map.mask, full_frontier_mask(grid.state))
    targets = py_trees.blackboard.Blackboard.get(ctx.keys.frontier_targets)
    assert len(targets.points_xy) > 0
    rc = grid.world_to_cell(targets.points_xy)
    assert (grid.state[rc[:, 0], rc[:, 1]] == FREE).all()
    assert (grid.state == UNKNOWN).any()
