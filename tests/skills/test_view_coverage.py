"""View coverage: cells viewed by camera wedges, closed rooms, view target points."""

import math

import numpy as np
import pytest

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from memory.types import CameraFrame, CameraIntrinsics, LaserScan, Observation, Pose2D
from skills.frontiers import FrontierTargets, full_frontier_mask
from skills.view_coverage import ViewCoverage, ViewCoverageParams, ViewTargets, with_view_targets

RES = 0.1


def _scan(ranges: float | np.ndarray = math.inf, beams: int = 720) -> LaserScan:
    angles = np.linspace(-math.pi, math.pi, beams, endpoint=False)
    values = np.broadcast_to(np.asarray(ranges, dtype=np.float64), angles.shape).copy()
    return LaserScan(angles=angles, ranges=values, max_range=20.0)


def _cabin_grid() -> OccupancyGrid:
    """A 20 m x 12 m known yard holding an 8 m x 6 m cabin (x 10-18, y 3-9) with a 1.2 m door in
    its west wall (y 5.4-6.6); walls 0.2 m thick, nothing unknown."""
    grid = OccupancyGrid((120, 200), RES)
    grid.state[:] = FREE

    def wall(x0: float, y0: float, x1: float, y1: float) -> None:
        r0, r1 = round(y0 / RES), round(y1 / RES)
        c0, c1 = round(x0 / RES), round(x1 / RES)
        grid.state[r0:r1, c0:c1] = OCCUPIED

    wall(10.0, 3.0, 18.0, 3.2)  # south
    wall(10.0, 8.8, 18.0, 9.0)  # north
    wall(17.8, 3.0, 18.0, 9.0)  # east
    wall(10.0, 3.0, 10.2, 5.4)  # west, below the door
    wall(10.0, 6.6, 10.2, 9.0)  # west, above the door
    return grid


def _inside_cabin(xy: np.ndarray) -> np.ndarray:
    return (xy[:, 0] > 10.2) & (xy[:, 0] < 17.8) & (xy[:, 1] > 3.2) & (xy[:, 1] < 8.8)


def _coverage(grid: OccupancyGrid, **params: float) -> ViewCoverage:
    defaults = {"max_room_area_m2": 60.0}
    defaults.update(params)
    return ViewCoverage(grid.shape, grid.resolution, grid.origin, ViewCoverageParams(**defaults))


def test_a_wedge_views_the_cells_ahead_out_to_the_view_range_and_no_further() -> None:
    grid = OccupancyGrid((100, 100), RES)
    views = ViewCoverage(grid.shape, RES, grid.origin, ViewCoverageParams(view_range_m=3.0))
    assert views.mark_wedge(Pose2D(5.0, 5.0, 0.0), _scan(), yaw=0.0, hfov=math.radians(90.0))
    viewed = views.viewed
    cell = grid.world_to_cell
    ahead = cell(np.array([[7.0, 5.05], [7.9, 5.05], [6.5, 6.0]]))  # 2 m, 2.9 m, 45 deg off: in
    assert viewed[ahead[:, 0], ahead[:, 1]].all()
    out = cell(np.array([[8.3, 5.05], [3.0, 5.05], [5.05, 7.0]]))  # beyond 3 m, behind, 90 deg off
    assert not viewed[out[:, 0], out[:, 1]].any()
    # The same wedge again views nothing new.
    assert not views.mark_wedge(Pose2D(5.0, 5.0, 0.0), _scan(), yaw=0.0, hfov=math.radians(90.0))


def test_a_wedge_stops_at_the_lidar_return() -> None:
    grid = OccupancyGrid((100, 100), RES)
    views = ViewCoverage(grid.shape, RES, grid.origin)
    views.mark_wedge(Pose2D(2.0, 5.0, 0.0), _scan(1.0), yaw=0.0, hfov=math.radians(60.0))
    cell = grid.world_to_cell(np.array([[2.95, 5.05], [3.3, 5.05]]))
    assert views.viewed[cell[0, 0], cell[0, 1]]  # the return at 1 m is seen
    assert not views.viewed[cell[1, 0], cell[1, 1]]  # behind it is not


def test_observe_marks_the_wedge_of_each_camera_frame_of_the_observation() -> None:
    grid = OccupancyGrid((100, 100), RES)
    views = ViewCoverage(grid.shape, RES, grid.origin)
    intrinsics = CameraIntrinsics(width=112, height=84, fx=56.0, fy=56.0, cx=56.0, cy=42.0)
    empty = np.zeros((84, 112), dtype=np.float32)
    frame = CameraFrame(
        "back",
        0.0,
        np.zeros((84, 112, 3), np.uint8),
        empty,
        np.full((84, 112), -1, np.int32),
        intrinsics,
        (5.0, 5.0, 0.6),
        math.pi,
    )
    pose = Pose2D(5.0, 5.0, 0.0)
    assert not views.observe(Observation(0.0, pose, _scan()))  # no frame, nothing viewed
    assert views.observe(Observation(0.0, pose, _scan(), cameras=(frame,)))
    behind, ahead = grid.world_to_cell(np.array([[3.5, 5.05], [6.5, 5.05]]))
    assert views.viewed[behind[0], behind[1]] and not views.viewed[ahead[0], ahead[1]]


def test_an_unseen_closed_room_offers_a_point_in_its_open_middle() -> None:
    grid = _cabin_grid()
    views = _coverage(grid)
    assert views.update(grid, full_frontier_mask(grid.state), now_s=0.0)
    targets = views.targets
    assert len(targets.points_xy) == 1  # the cabin; the yard is larger than max_room_area_m2
    assert _inside_cabin(targets.points_xy).all()
    assert targets.unviewed_ratio[0] == pytest.approx(1.0)
    # The point keeps at least clearance_cap_m (1 m) from every wall.
    x, y = targets.points_xy[0]
    assert 11.2 <= x <= 16.8 and 4.2 <= y <= 7.8
    assert views.version == 1


def test_viewing_a_room_moves_its_point_to_the_unseen_part_then_removes_it() -> None:
    grid = _cabin_grid()
    views = _coverage(grid)
    views.update(grid, full_frontier_mask(grid.state), now_s=0.0)
    # Standing in the doorway with cameras all round: the west part (within 3 m) is seen.
    views.mark_wedge(Pose2D(10.5, 6.0, 0.0), _scan(), yaw=0.0, hfov=2.0 * math.pi)
    assert views.update(grid, full_frontier_mask(grid.state), now_s=1.0)
    point = views.targets.points_xy
    assert len(point) == 1 and point[0, 0] > 13.5  # east of what the doorway view reached
    assert 0.0 < views.targets.unviewed_ratio[0] < 1.0
    # From the middle, a full turn sees the rest: no point is left.
    for x in (12.5, 14.5, 16.5):
        for y in (4.5, 7.5):
            views.mark_wedge(Pose2D(x, y, 0.0), _scan(), yaw=0.0, hfov=2.0 * math.pi)
    assert views.update(grid, full_frontier_mask(grid.state), now_s=2.0)
    assert len(views.targets.points_xy) == 0
    assert views.version == 3
    assert not views.update(grid, full_frontier_mask(grid.state), now_s=3.0)  # nothing changed


def test_a_room_still_being_mapped_offers_no_point() -> None:
    grid = _cabin_grid()
    grid.state[35:87, 140:177] = UNKNOWN  # the cabin's east half is not mapped yet
    views = _coverage(grid)
    views.update(grid, full_frontier_mask(grid.state), now_s=0.0)
    assert len(views.targets.points_xy) == 0


def test_a_room_larger_than_the_area_limit_offers_no_point() -> None:
    grid = _cabin_grid()
    views = _coverage(grid, max_room_area_m2=30.0)  # the cabin has about 43 m^2 of free space
    views.update(grid, full_frontier_mask(grid.state), now_s=0.0)
    assert len(views.targets.points_xy) == 0


def test_rooms_are_segmented_again_only_after_segment_every_s() -> None:
    grid = _cabin_grid()
    grid.state[35:87, 140:177] = UNKNOWN
    views = _coverage(grid, segment_every_s=15.0)
    views.update(grid, full_frontier_mask(grid.state), now_s=0.0)
    grid.state[35:87, 140:177] = FREE  # the LiDAR finishes the cabin
    views.update(grid, full_frontier_mask(grid.state), now_s=10.0)
    assert len(views.targets.points_xy) == 0  # not segmented again yet
    views.update(grid, full_frontier_mask(grid.state), now_s=15.0)
    assert len(views.targets.points_xy) == 1


def test_update_rejects_a_grid_of_another_shape() -> None:
    views = ViewCoverage((10, 10), RES, (0.0, 0.0))
    with pytest.raises(ValueError, match="shape"):
        views.update(OccupancyGrid((20, 20), RES), np.zeros((20, 20), bool), 0.0)


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("view_range_m", 0.0),
        ("segment_every_s", -1.0),
        ("max_frontier_share", 1.5),
        ("min_unviewed_area_m2", -1.0),
    ],
)
def test_params_reject_bad_values(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=field):
        ViewCoverageParams(**{field: value})


def test_with_view_targets_appends_the_points_and_marks_them() -> None:
    frontiers = FrontierTargets(np.array([[1.0, 1.0], [2.0, 2.0]]), np.array([0, 1]), np.array([7, 9]))
    assert with_view_targets(frontiers, ViewTargets.none()) is frontiers
    assert not frontiers.is_view.any()
    views = ViewTargets(np.array([[5.0, 5.0]]), np.array([0.4]), np.array([120]))
    merged = with_view_targets(frontiers, views)
    np.testing.assert_array_equal(merged.points_xy, [[1.0, 1.0], [2.0, 2.0], [5.0, 5.0]])
    np.testing.assert_array_equal(merged.cluster_index, [0, 1, -1])
    np.testing.assert_array_equal(merged.cluster_size, [7, 9, 120])
    np.testing.assert_array_equal(merged.is_view, [False, False, True])
    assert merged.unviewed_ratio is not None and merged.unviewed_ratio[2] == pytest.approx(0.4)


def test_the_compiled_wedge_marks_the_cells_of_the_numpy_formulation() -> None:
    from benchmarks.hotpaths import mark_wedge_numpy, random_wedges

    rng = np.random.default_rng(7)
    coverage = ViewCoverage((600, 600), 0.1, (0.0, 0.0))
    peer = np.zeros((600, 600), dtype=bool)
    for pose, scan, yaw in random_wedges(rng, 60):
        hfov = float(rng.uniform(0.3, 2.0))
        ours = coverage.mark_wedge(pose, scan, yaw, hfov)
        theirs = mark_wedge_numpy(
            peer, coverage._steps, 0.1, (0.0, 0.0), coverage.params.view_range_m, pose, scan, yaw, hfov
        )
        assert ours == theirs
        np.testing.assert_array_equal(coverage.viewed, peer)
