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


def test_with_view_coverage_publishes_the_view_points_after_the_frontier_points(make_ctx) -> None:
    from memory.occupancy import OCCUPIED
    from memory.types import LaserScan
    from skills.view_coverage import ViewCoverage, ViewCoverageParams

    # A 10 m x 10 m known map with a closed 4 m x 4 m room (a door in its west wall).
    grid = OccupancyGrid((100, 100), 0.1)
    grid.state[:] = FREE
    grid.state[30:32, 30:70] = OCCUPIED
    grid.state[68:70, 30:70] = OCCUPIED
    grid.state[30:70, 68:70] = OCCUPIED
    grid.state[30:45, 30:32] = OCCUPIED
    grid.state[55:70, 30:32] = OCCUPIED
    ctx = make_ctx(grid=grid, pose=Pose2D(1.0, 1.0, 0.0))
    views = ViewCoverage(grid.shape, grid.resolution, grid.origin, ViewCoverageParams(max_room_area_m2=30.0))
    leaf = UpdateFrontiers(ctx, views=views)
    leaf.tick_once()
    targets = py_trees.blackboard.Blackboard.get(ctx.keys.frontier_targets)
    assert targets.is_view.tolist() == [True]  # nothing is unknown: no frontier, one view point
    x, y = targets.points_xy[0]
    assert 3.2 < x < 6.8 and 3.2 < y < 6.8
    # Once a camera has looked round the room's middle the point is withdrawn.
    angles = np.linspace(-np.pi, np.pi, 720, endpoint=False)
    scan = LaserScan(angles=angles, ranges=np.full(720, np.inf), max_range=20.0)
    views.mark_wedge(Pose2D(5.0, 5.0, 0.0), scan, 0.0, 2.0 * np.pi)
    leaf.tick_once()
    assert len(py_trees.blackboard.Blackboard.get(ctx.keys.frontier_targets).points_xy) == 0
