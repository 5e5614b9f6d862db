"""Keep-out zones: geometry, the planning overlay, and that no planned path ever enters a zone."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.keep_out import KeepOutPlanner, KeepOutZone, zones_mask
from memory.occupancy import FREE, OCCUPIED, GridUpdate, OccupancyGrid
from skills.planning import PlanErrorCode, PlannerParams, VisibilityGraphPlanner

TRIANGLE = KeepOutZone("tri", ((0.0, 0.0), (4.0, 0.0), (0.0, 4.0)))


def free_grid(size_m: float = 10.0, resolution: float = 0.1) -> OccupancyGrid:
    grid = OccupancyGrid.from_bounds((0.0, 0.0, size_m, size_m), resolution, margin_m=0.0)
    grid.state[...] = FREE
    return grid


def planner_with(zones, grid=None):
    grid = grid if grid is not None else free_grid()
    planner = KeepOutPlanner(VisibilityGraphPlanner(PlannerParams(robot_radius_m=0.3)), zones)
    planner.update(grid, None)
    return planner, grid


def test_contains_interior_boundary_and_outside() -> None:
    inside = TRIANGLE.contains([[1.0, 1.0], [2.0, 2.0], [0.0, 2.0], [3.0, 3.0], [-0.1, 1.0]])
    assert inside.tolist() == [True, True, True, False, False]  # (2, 2) lies on the hypotenuse


def test_crossed_by_segments() -> None:
    box = KeepOutZone.box("box", 2.0, 2.0, 4.0, 4.0)
    a = np.array([[0.0, 3.0], [0.0, 0.0], [0.0, 5.0], [3.0, 3.0], [0.0, 2.0]])
    b = np.array([[6.0, 3.0], [1.0, 5.0], [6.0, 5.0], [3.5, 3.5], [6.0, 2.0]])
    # through, clear, above, wholly inside, along the bottom edge
    assert box.crossed_by(a, b).tolist() == [True, False, False, True, True]


def test_zone_needs_three_vertices() -> None:
    with pytest.raises(ValueError, match="at least 3 vertices"):
        KeepOutZone("line", ((0.0, 0.0), (1.0, 1.0)))


def test_mask_covers_the_box_and_little_more() -> None:
    grid = OccupancyGrid.from_bounds((0.0, 0.0, 6.0, 6.0), 1.0, margin_m=0.0)
    mask = zones_mask(grid, [KeepOutZone.box("b", 1.0, 2.0, 3.0, 4.0)])
    # cells (row, col) whose centre is inside: rows 2..3 (y 2..4), cols 1..2 (x 1..3)
    assert mask[2:4, 1:3].all()
    rows, cols = np.nonzero(mask)
    assert rows.min() >= 1 and rows.max() <= 4 and cols.min() >= 0 and cols.max() <= 3


def test_a_zone_thinner_than_a_cell_still_blocks_cells() -> None:
    grid = free_grid(resolution=0.5)
    mask = zones_mask(grid, [KeepOutZone.box("wire", 1.0, 0.0, 1.05, 10.0)])
    assert mask[:, 2].all() or mask[:, 1].all()


def test_overlay_marks_zones_and_follows_incremental_updates() -> None:
    planner, grid = planner_with([KeepOutZone.box("b", 2.0, 2.0, 3.0, 3.0)])
    overlay = planner.overlay
    assert (overlay.state[22:28, 22:28] == OCCUPIED).all()
    assert grid.state[25, 25] == FREE  # the real map is untouched
    # An obstacle appears outside the zone, and the zone's cells are observed free again.
    grid.state[5, 5] = OCCUPIED
    update = GridUpdate(rows=slice(0, 30), cols=slice(0, 30), changed=np.array([[5, 5], [25, 25]]))
    planner.update(grid, update)
    assert overlay.state[5, 5] == OCCUPIED and overlay.state[25, 25] == OCCUPIED
    outside = ~zones_mask(grid, planner.zones)
    assert (overlay.state[outside] == grid.state[outside]).all()


def test_path_goes_around_a_zone_between_start_and_goal() -> None:
    wall = KeepOutZone.box("wall", 4.0, 0.0, 6.0, 8.0)  # leaves a gap at y > 8
    planner, _ = planner_with([wall])
    result = planner.plan((2.0, 2.0), (8.0, 2.0))
    assert result.ok, result.message
    assert result.length_m > 2 * np.hypot(2.0, 6.0) - 0.5  # up over the wall and down again
    assert not wall.crossed_by(result.path[:-1], result.path[1:]).any()
    assert result.path[:, 1].max() > 8.0


def test_goal_inside_a_zone_is_refused_with_a_code() -> None:
    planner, _ = planner_with([KeepOutZone.box("b", 4.0, 4.0, 6.0, 6.0)])
    result = planner.plan((1.0, 1.0), (5.0, 5.0))
    assert not result.ok and result.error == PlanErrorCode.GOAL_OCCUPIED and "'b'" in result.message


def test_without_zones_the_straight_path_is_kept() -> None:
    planner, _ = planner_with([KeepOutZone.box("far", 8.0, 8.0, 9.0, 9.0)])
    result = planner.plan((1.0, 1.0), (5.0, 1.0))
    assert result.ok and result.length_m == pytest.approx(4.0)
    assert planner.path_blocked(result.path) is False  # delegated to the inner planner


def test_a_zone_that_seals_the_goal_off_gives_no_path() -> None:
    ring = [
        KeepOutZone.box("s", 3.0, 3.0, 7.0, 3.5),
        KeepOutZone.box("n", 3.0, 6.5, 7.0, 7.0),
        KeepOutZone.box("w", 3.0, 3.0, 3.5, 7.0),
        KeepOutZone.box("e", 6.5, 3.0, 7.0, 7.0),
    ]
    planner, _ = planner_with(ring)
    result = planner.plan((1.0, 1.0), (5.0, 5.0))
    assert not result.ok and result.error == PlanErrorCode.NO_PATH


@settings(max_examples=25, deadline=None)
@given(
    x0=st.floats(1.5, 6.0),
    y0=st.floats(1.5, 6.0),
    w=st.floats(0.3, 3.0),
    h=st.floats(0.3, 3.0),
    sx=st.floats(0.5, 9.5),
    sy=st.floats(0.5, 9.5),
    gx=st.floats(0.5, 9.5),
    gy=st.floats(0.5, 9.5),
)
def test_no_planned_path_enters_a_zone(x0, y0, w, h, sx, sy, gx, gy) -> None:
    zone = KeepOutZone.box("z", x0, y0, x0 + w, y0 + h)
    planner, _ = planner_with([zone])
    if zone.contains([[sx, sy]])[0]:
        return  # a robot already inside may drive out; covered by the start exemption
    result = planner.plan((sx, sy), (gx, gy))
    if zone.contains([[gx, gy]])[0]:
        assert not result.ok and result.error == PlanErrorCode.GOAL_OCCUPIED
        return
    if not result.ok:
        return
    # Sample every segment densely (independently of crossed_by) and test the points.
    path = result.path
    t = np.linspace(0.0, 1.0, 200)[:, None]
    samples = np.concatenate([a + t * (b - a) for a, b in itertools.pairwise(path)])
    assert not zone.contains(samples).any()
