"""Tests for sim.geometry: distances, conservative rasterisation, inflation and reachability."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sim.geometry import (
    GeometryError,
    cell_of,
    distance_to_footprint,
    distance_to_mask,
    grid_shape,
    inflate,
    object_view_distances,
    point_box_distance,
    point_segment_distance,
    rasterize_obstacles,
    reachable_free,
    rotated_extent,
    segment_box_distance,
    segment_intersects_box,
)
from sim.scenes import Furniture, Scene, SceneObject, Wall

GREY = (0.5, 0.5, 0.5)


def outdoor(bounds: tuple[float, float, float, float] = (0.0, 0.0, 2.0, 1.0), **parts: object) -> Scene:
    return Scene(name="t", kind="outdoor", bounds=bounds, start=(0.05, 0.05, 0.0), **parts)  # type: ignore[arg-type]


def thing(x: float, y: float, sx: float, sy: float, yaw: float = 0.0) -> SceneObject:
    return SceneObject(id="o", label="o", position=(x, y), size=(sx, sy, 0.1), color=GREY, yaw=yaw)


# -- distances ---------------------------------------------------------------------------------


def test_point_segment_distance_hand_values() -> None:
    assert point_segment_distance(0.0, 1.0, -1.0, 0.0, 1.0, 0.0) == 1.0  # above the middle
    assert point_segment_distance(3.0, 0.0, -1.0, 0.0, 1.0, 0.0) == 2.0  # beyond an end
    assert point_segment_distance(3.0, 4.0, 0.0, 0.0, 0.0, 0.0) == 5.0  # a degenerate segment


def test_point_box_distance_hand_values() -> None:
    box = (0.0, 0.0, 1.0, 1.0)
    assert point_box_distance(0.5, 0.5, box) == 0.0
    assert point_box_distance(4.0, 5.0, box) == 5.0  # from the corner (1, 1)
    assert point_box_distance(0.5, -0.25, box) == 0.25


def test_segment_box_intersection_and_distance_hand_values() -> None:
    box = (0.0, 0.0, 1.0, 1.0)
    assert segment_intersects_box(-1.0, 0.5, 2.0, 0.5, box)  # crosses with both ends outside
    assert segment_intersects_box(2.0, 0.0, 0.0, 2.0, box)  # touches the corner (1, 1)
    assert not segment_intersects_box(-1.0, 1.5, 2.0, 1.5, box)
    assert segment_box_distance(-1.0, 1.5, 2.0, 1.5, box) == pytest.approx(0.5)
    assert segment_box_distance(3.0, 0.0, 0.0, 3.0, box) == pytest.approx(1.0 / math.sqrt(2.0))
    assert segment_box_distance(-1.0, 0.5, 2.0, 0.5, box) == 0.0


coordinate = st.floats(-3.0, 3.0, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(coordinate, coordinate, coordinate, coordinate)
def test_segment_box_distance_matches_dense_sampling(x1: float, y1: float, x2: float, y2: float) -> None:
    box = (-0.5, -0.25, 0.75, 0.5)
    t = np.linspace(0.0, 1.0, 2001)
    xs, ys = x1 + t * (x2 - x1), y1 + t * (y2 - y1)
    sampled = min(point_box_distance(float(x), float(y), box) for x, y in zip(xs, ys, strict=True))
    step = math.hypot(x2 - x1, y2 - y1) / 2000
    assert segment_box_distance(x1, y1, x2, y2, box) == pytest.approx(sampled, abs=step + 1e-9)


def test_rotated_extent_hand_values() -> None:
    assert rotated_extent(2.0, 1.0, 0.0) == (1.0, 0.5)
    assert rotated_extent(2.0, 1.0, math.pi / 2) == pytest.approx((0.5, 1.0))
    assert rotated_extent(1.0, 1.0, math.pi / 4) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))


# -- grids -------------------------------------------------------------------------------------


def test_grid_shape_covers_the_bounds_without_float_spill() -> None:
    assert grid_shape((0.0, 0.0, 18.0, 13.0), 0.1) == (130, 180)
    assert grid_shape((0.0, 0.0, 1.05, 0.3), 0.1) == (3, 11)
    with pytest.raises(GeometryError):
        grid_shape((0.0, 0.0, 1.0, 1.0), 0.0)


def test_furniture_box_marks_every_cell_it_overlaps() -> None:
    scene = outdoor(furniture=(Furniture("crate", (0.25, 0.25, 0.55, 0.45), 1.0, GREY),))
    mask, origin = rasterize_obstacles(scene, 0.1)
    assert origin == (0.0, 0.0) and mask.shape == (10, 20)
    expected = np.zeros((10, 20), dtype=bool)
    expected[2:5, 2:6] = True  # x 0.2-0.6 -> cols 2..5, y 0.2-0.5 -> rows 2..4
    assert np.array_equal(mask, expected)


def test_a_box_on_cell_edges_does_not_spill_into_neighbours() -> None:
    scene = outdoor(furniture=(Furniture("crate", (0.2, 0.2, 0.5, 0.4), 1.0, GREY),))
    mask, _ = rasterize_obstacles(scene, 0.1)
    assert np.argwhere(mask).tolist() == [[r, c] for r in (2, 3) for c in (2, 3, 4)]


def test_wall_thickness_is_rasterised_without_end_caps() -> None:
    scene = outdoor(walls=(Wall(1.0, 0.0, 1.0, 0.6, thickness=0.15),))
    mask, _ = rasterize_obstacles(scene, 0.1)
    expected = np.zeros((10, 20), dtype=bool)
    expected[0:6, 9:11] = True  # x 0.925-1.075 -> cols 9, 10; y 0-0.6 -> rows 0..5
    assert np.array_equal(mask, expected)


def test_indoor_outer_walls_fill_the_border_cells() -> None:
    walls = (Wall(0, 0, 1, 0), Wall(1, 0, 1, 1), Wall(1, 1, 0, 1), Wall(0, 1, 0, 0))
    scene = Scene(name="box", kind="indoor", bounds=(0.0, 0.0, 1.0, 1.0), start=(0.5, 0.5, 0.0), walls=walls)
    mask, _ = rasterize_obstacles(scene, 0.1)
    expected = np.ones((10, 10), dtype=bool)
    expected[1:-1, 1:-1] = False
    assert np.array_equal(mask, expected)


def test_rotated_object_marks_only_the_cells_its_diamond_touches() -> None:
    scene = outdoor(objects=(thing(0.5, 0.5, 0.1, 0.1, yaw=math.pi / 4),))
    mask, _ = rasterize_obstacles(scene, 0.1)
    assert np.argwhere(mask).tolist() == [[4, 4], [4, 5], [5, 4], [5, 5]]
    mask, _ = rasterize_obstacles(scene, 0.1, include_objects=False)
    assert not mask.any()


def test_diagonal_wall_marks_a_band_and_not_the_far_corners() -> None:
    scene = outdoor(bounds=(0.0, 0.0, 1.0, 1.0), walls=(Wall(0.0, 0.0, 1.0, 1.0, thickness=0.02),))
    mask, _ = rasterize_obstacles(scene, 0.1)
    assert all(mask[i, i] for i in range(10))
    assert not mask[0, 9] and not mask[9, 0] and not mask[0, 2]
    assert mask.sum() == 10 + 2 * 9  # the diagonal and the cells sharing its corner points


@settings(max_examples=30, deadline=None)
@given(
    st.floats(0.5, 1.5),
    st.floats(0.3, 0.7),
    st.floats(0.02, 0.8),
    st.floats(0.02, 0.8),
    st.floats(-math.pi, math.pi),
    st.integers(0, 10_000),
)
def test_rasterised_object_covers_every_point_of_its_footprint(
    x: float, y: float, sx: float, sy: float, yaw: float, seed: int
) -> None:
    mask, origin = rasterize_obstacles(outdoor(objects=(thing(x, y, sx, sy, yaw),)), 0.05)
    rng = np.random.default_rng(seed)
    u, v = rng.uniform(-0.5, 0.5, (2, 200)) * 0.999
    px = x + u * sx * math.cos(yaw) - v * sy * math.sin(yaw)
    py = y + u * sx * math.sin(yaw) + v * sy * math.cos(yaw)
    rows = np.floor((py - origin[1]) / 0.05).astype(int)
    cols = np.floor((px - origin[0]) / 0.05).astype(int)
    inside = (rows >= 0) & (rows < mask.shape[0]) & (cols >= 0) & (cols < mask.shape[1])
    assert mask[rows[inside], cols[inside]].all()
    ex, ey = rotated_extent(sx, sy, yaw)
    assert mask.sum() <= math.ceil(2 * ex / 0.05 + 1) * math.ceil(2 * ey / 0.05 + 1)


def test_origin_and_shape_shift_the_grid() -> None:
    scene = outdoor(furniture=(Furniture("crate", (0.2, 0.2, 0.5, 0.4), 1.0, GREY),))
    mask, origin = rasterize_obstacles(scene, 0.1, origin=(-1.0, -1.0), shape=(40, 40))
    assert origin == (-1.0, -1.0) and mask.shape == (40, 40)
    assert np.argwhere(mask).tolist() == [[r, c] for r in (12, 13) for c in (12, 13, 14)]


def test_inflate_grows_by_the_radius_in_cell_centres() -> None:
    grid = np.zeros((5, 5), dtype=bool)
    grid[2, 2] = True
    assert inflate(grid, 0.1, 0.1).sum() == 5  # the 4-neighbours are 0.1 m away
    assert inflate(grid, 0.1, 0.15).sum() == 9  # the diagonals are 0.141 m away
    assert not inflate(np.zeros((3, 3), dtype=bool), 0.1, 1.0).any()


def test_distance_to_mask_hand_values() -> None:
    grid = np.zeros((1, 5), dtype=bool)
    grid[0, 0] = True
    assert distance_to_mask(grid, 0.5).tolist() == [[0.0, 0.5, 1.0, 1.5, 2.0]]
    with pytest.raises(GeometryError):
        distance_to_mask(np.zeros((2, 2), dtype=bool), 0.1)


def test_cell_of_uses_floor_on_both_axes() -> None:
    assert cell_of(0.35, 0.05, (0.0, 0.0), 0.1) == (0, 3)
    assert cell_of(-0.01, 0.25, (0.0, 0.0), 0.1) == (2, -1)


# -- reachability ------------------------------------------------------------------------------


def two_rooms(door_width: float) -> Scene:
    """A 4 x 2 m indoor box split at x = 2 by a wall with a door gap centred at y = 1."""
    lo, hi = 1.0 - door_width / 2, 1.0 + door_width / 2
    walls = (
        Wall(2.0, 0.0, 2.0, lo),
        Wall(2.0, hi, 2.0, 2.0),
        Wall(0, 0, 4, 0),
        Wall(4, 0, 4, 2),
        Wall(4, 2, 0, 2),
        Wall(0, 2, 0, 0),
    )
    return Scene(name="two", kind="indoor", bounds=(0.0, 0.0, 4.0, 2.0), start=(1.0, 1.0, 0.0), walls=walls)


def test_a_one_metre_door_lets_the_robot_through() -> None:
    reachable = reachable_free(two_rooms(1.0), 0.1, 0.3)
    assert reachable[10, 10] and reachable[10, 30]
    assert not reachable[0, 10]  # the outer wall and its 0.3 m margin
    # In the door (x = 2, cols 19-20), centres more than 0.3 m from the jamb cells (rows 0-4 and
    # 15-19, centres y 0.45 and 1.55) are rows 8..11 (y 0.85..1.15).
    assert np.flatnonzero(reachable[:, 20]).tolist() == [8, 9, 10, 11]


def test_a_narrow_door_cuts_the_far_room_off() -> None:
    reachable = reachable_free(two_rooms(0.5), 0.1, 0.3)
    assert reachable[10, 10] and not reachable[10, 30]
    assert not reachable[:, 20:].any()


def test_a_blocked_start_or_bad_radius_is_an_error() -> None:
    with pytest.raises(GeometryError, match="start"):
        reachable_free(two_rooms(1.0), 0.1, 1.2)
    with pytest.raises(GeometryError, match="robot_radius"):
        reachable_free(two_rooms(1.0), 0.1, -0.1)


def test_object_view_distance_of_a_mug_on_a_table() -> None:
    table = Furniture("table", (2.5, 0.5, 3.5, 1.5), 0.75, GREY)
    mug = SceneObject(id="mug", label="mug", position=(3.02, 1.02), size=(0.1, 0.1, 0.1), color=GREY, z=0.75)
    scene = Scene(
        name="t",
        kind="outdoor",
        bounds=(0.0, 0.0, 4.0, 2.0),
        start=(0.5, 1.0, 0.0),
        furniture=(table,),
        objects=(mug,),
    )
    # The table covers rows 5-14 and cols 25-34; the mug is in cell (10, 30). Cells more than 0.3 m
    # from the table cells: row >= 18 above it, row <= 1 below, col <= 21 left; (18, 30) is nearest.
    (distance,) = object_view_distances(scene, 0.1, 0.3).values()
    assert distance == pytest.approx(0.8, abs=1e-9)


def test_distance_to_footprint_of_a_rotated_rectangle() -> None:
    # A 2 m x 0.2 m rectangle at (1, 1) turned 90 degrees spans y 0..2 and x 0.9..1.1.
    quarter = math.pi / 2
    assert float(distance_to_footprint(1.0, 1.5, (1.0, 1.0), (2.0, 0.2), quarter)) == 0.0  # inside
    assert float(distance_to_footprint(1.0, 3.0, (1.0, 1.0), (2.0, 0.2), quarter)) == pytest.approx(1.0)
    assert float(distance_to_footprint(2.1, 1.0, (1.0, 1.0), (2.0, 0.2), quarter)) == pytest.approx(1.0)
    corner = distance_to_footprint(np.array([2.1]), np.array([3.0]), (1.0, 1.0), (2.0, 0.2), quarter)
    assert corner.shape == (1,) and corner[0] == pytest.approx(math.hypot(1.0, 1.0))
