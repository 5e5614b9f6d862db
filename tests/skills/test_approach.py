import numpy as np
import pytest

from memory.occupancy import FREE, OCCUPIED, UNKNOWN
from skills.approach import (
    ApproachParams,
    Sighting,
    approach_point,
    line_of_sight,
    may_look_over_support,
    on_seen_side,
    support_cells,
    view_band_for,
    without_support,
)


def _room() -> np.ndarray:
    state = np.full((40, 40), FREE, dtype=np.int8)  # 4 m x 4 m at 0.1 m
    state[0, :] = state[-1, :] = state[:, 0] = state[:, -1] = OCCUPIED
    return state


def test_line_of_sight_is_blocked_by_an_occupied_cell_between() -> None:
    state = _room()
    assert line_of_sight(state, (10, 5), (10, 30))
    state[10, 20] = OCCUPIED
    assert not line_of_sight(state, (10, 5), (10, 30))
    assert line_of_sight(state, (10, 5), (10, 6))


def test_spot_is_within_the_ring_free_clear_and_nearest_the_robot() -> None:
    state = _room()
    params = ApproachParams(min_distance_m=0.5, max_distance_m=1.0, clearance_m=0.2)
    spot = approach_point(state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 2.0), params)
    assert spot is not None
    d = np.hypot(spot[0] - 2.0, spot[1] - 2.0)
    assert 0.5 <= d <= 1.0
    assert spot[0] < 2.0  # on the robot's side
    assert spot == pytest.approx((1.15, 1.95), abs=0.11)  # the preferred 0.9 m, not the ring's edge
    edge = approach_point(
        state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 2.0), ApproachParams(0.5, 1.0, 0.2, preferred_distance_m=1.0)
    )
    assert edge == pytest.approx((1.05, 1.95), abs=0.11)


def test_a_spot_beyond_the_preferred_distance_is_taken_when_no_nearer_one_is_free() -> None:
    state = _room()
    state[17:23, 12:28] = OCCUPIED  # a pallet jack, 1.6 m x 0.6 m, centred on the object
    params = ApproachParams(clearance_m=0.3, preferred_distance_m=0.6)  # beside it is >= 0.65 m
    spot = approach_point(state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 3.5), params)
    assert spot is not None and 0.6 < np.hypot(spot[0] - 2.0, spot[1] - 2.0) <= 1.1
    assert spot[1] > 2.3  # beside its north face, the robot's side


def test_a_wall_between_forces_the_far_side_and_unknown_space_is_never_chosen() -> None:
    state = _room()
    state[:, 15] = OCCUPIED  # a wall at x = 1.5 m with the robot behind it
    spot = approach_point(state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 2.0))
    assert spot is not None and spot[0] > 1.5
    state[:, 16:] = UNKNOWN
    no_support = ApproachParams(support_radius_m=0.0)
    assert approach_point(state, 0.1, (0.0, 0.0), (2.0, 2.0), (0.5, 2.0), no_support) is None


def test_bad_params_are_rejected() -> None:
    with pytest.raises(ValueError):
        ApproachParams(min_distance_m=1.0, max_distance_m=0.5)


def test_a_line_that_grazes_an_occupied_cell_is_blocked_with_a_margin() -> None:
    state = np.zeros((20, 40), dtype=np.int8)
    state[11, 15] = OCCUPIED  # one cell beside the line along row 10
    assert line_of_sight(state, (10, 5), (10, 30))
    assert not line_of_sight(state, (10, 5), (10, 30), margin_cells=1)
    # The object's own footprint stays exempt, margin or not.
    assert line_of_sight(state, (10, 5), (10, 16), ignore_near_b_cells=2.0, margin_cells=1)


def _table_room() -> np.ndarray:
    """A 4 m room with a 1.6 m x 1.0 m table at x 1.2..2.8, y 1.4..2.4: the LiDAR saw its edge
    (occupied ring), never its top (unknown inside)."""
    state = _room()
    state[14:25, 12:29] = OCCUPIED
    state[15:24, 13:28] = UNKNOWN
    return state


def test_the_support_is_the_non_free_region_around_the_object_within_the_radius() -> None:
    state = _table_room()
    (r0, _, c0, _), support = support_cells(state, (19, 20), radius_cells=6.0)
    assert support[19 - r0, 20 - c0] and support[14 - r0, 20 - c0]  # its top and its edge
    assert not support[24 - r0, 26 - c0]  # the table corner, 0.8 m away: beyond the radius
    # The room's wall is not connected to the table: never part of its support.
    (r0, _, c0, _), support = support_cells(state, (19, 20), radius_cells=30.0)
    assert not support[0 - r0, 20 - c0]
    # An object on free floor stands on nothing.
    _, support = support_cells(state, (5, 5), radius_cells=7.0)
    assert not support.any()


def test_an_object_in_the_middle_of_a_table_is_approached_from_beside_the_table() -> None:
    state = _table_room()
    # The cup at (2.05, 1.95) is 0.5 m in from the table's long edges: they hide it on the map.
    cup, robot = (2.05, 1.95), (2.0, 0.5)
    strict = ApproachParams(max_distance_m=1.1, support_radius_m=0.0)
    assert approach_point(state, 0.1, (0.0, 0.0), cup, robot, strict) is None
    params = ApproachParams(max_distance_m=1.1)
    # Never seen (a known object's own position as its view): the support is not looked over.
    assert approach_point(state, 0.1, (0.0, 0.0), cup, robot, params, Sighting(cup, 0.8)) is None
    spot = approach_point(state, 0.1, (0.0, 0.0), cup, robot, params, Sighting((1.8, 0.6), 0.8))
    assert spot is not None and spot[1] < 1.4  # south of the table, on the robot's side
    assert 0.5 <= np.hypot(spot[0] - cup[0], spot[1] - cup[1]) <= 1.1
    # Seen from the north: the spot is north of the table, though the robot is south of it.
    spot = approach_point(state, 0.1, (0.0, 0.0), cup, robot, params, Sighting((2.0, 3.5), 0.8))
    assert spot is not None and spot[1] > 2.5
    cleared = without_support(state, (19, 20), 6.0)
    assert cleared[14, 20] == UNKNOWN and cleared[0, 20] == OCCUPIED  # the edge, not the wall


def test_a_spot_that_sees_past_the_footprint_is_preferred_over_one_that_looks_over_the_support() -> None:
    state = _table_room()
    # A cup on the table's west end, 0.3 m in: seen from the west past its footprint alone.
    params = ApproachParams(max_distance_m=1.1)
    spot = approach_point(state, 0.1, (0.0, 0.0), (1.45, 2.0), (2.0, 0.5), params, Sighting((2.0, 0.6), 0.8))
    assert spot is not None
    cells = (int(spot[1] / 0.1), int(spot[0] / 0.1))
    assert line_of_sight(state, cells, (20, 14), params.object_radius_m / 0.1, 1)


def test_a_shelf_behind_a_wall_is_looked_over_only_from_the_side_it_was_seen_from() -> None:
    state = _room()
    state[20, :] = OCCUPIED  # a wall along y = 2.0 m between a south and a north room
    state[21:30, 1:39] = UNKNOWN  # north of it, a deep shelf wall to wall, its top never seen
    state[30, 1:39] = OCCUPIED  # its front edge, seen from the north room
    obj, robot = (2.05, 2.55), (2.0, 1.0)  # 0.5 m from the wall and from the shelf's edge
    assert approach_point(state, 0.1, (0.0, 0.0), obj, robot) is None  # never seen: nothing
    # Seen from the north room: approached from there, though the robot is in the south room.
    spot = approach_point(state, 0.1, (0.0, 0.0), obj, robot, sighting=Sighting((2.0, 3.5), 0.8))
    assert spot is not None and spot[1] > 3.0
    # The map alone cannot tell the wall from the shelf's edge: the side it was seen from decides.
    spot = approach_point(state, 0.1, (0.0, 0.0), obj, robot, sighting=Sighting((2.0, 1.2), 0.8))
    assert spot is not None and spot[1] < 2.0


def test_the_seen_side_is_an_angle_at_the_object_from_where_it_was_seen() -> None:
    obj, seen = (0.0, 0.0), (0.0, 3.0)  # seen from the north
    assert on_seen_side((0.0, 1.0), obj, seen)  # the same direction
    assert on_seen_side((1.0, -0.5), obj, seen)  # 117 degrees away: beside it
    assert not on_seen_side((0.3, -1.0), obj, seen)  # 163 degrees: the far side
    assert not on_seen_side((1.0, -0.5), obj, seen, max_angle_deg=90.0)
    assert not on_seen_side((0.0, 1.0), obj, (0.05, 0.0))  # never seen from anywhere else


def test_an_object_on_the_floor_by_a_wall_is_never_looked_at_through_the_wall() -> None:
    state = _room()
    state[20, :] = OCCUPIED  # a wall along y = 2.0 m; the robot is south of it
    state[21:, 1:39] = UNKNOWN  # the north room, never seen but through a gap far east
    obj, robot = (2.05, 2.55), (2.0, 1.0)  # 0.5 m north of the wall
    # Seen from the south room's east end: the same side, within the angle. On the floor
    # (centre 0.3 m up) it stands on nothing: the unknown cells behind it are not a support.
    assert approach_point(state, 0.1, (0.0, 0.0), obj, robot, sighting=Sighting((3.5, 1.5), 0.3)) is None


def test_the_support_is_looked_over_only_from_the_room_it_was_seen_from() -> None:
    state = _room()
    state[20, :] = OCCUPIED  # a wall along y = 2.0 m
    state[21:30, 1:39] = UNKNOWN  # a deep shelf against its north face, top never seen
    state[30, 1:39] = OCCUPIED
    state[31:, 30:] = OCCUPIED  # the north room's east part is a block: seen from its west end
    obj = (2.05, 2.55)
    seen_over = without_support(state, (25, 20), 7.0)
    params = ApproachParams()
    seen = Sighting((0.5, 3.5), 0.8)  # from the north room's west end, far to the side
    # South of the wall, 80 degrees from where it was seen: the angle allows it, the room not.
    assert on_seen_side((1.2, 1.6), obj, seen.seen_from_xy)
    assert not may_look_over_support(seen_over, 0.1, (0.0, 0.0), (1.2, 1.6), obj, seen, params)
    assert may_look_over_support(seen_over, 0.1, (0.0, 0.0), (2.0, 3.5), obj, seen, params)


def test_a_raised_object_is_approached_nearest_where_it_was_seen_from() -> None:
    # A cup on the table's west end (seen past its footprint from both sides of the table): the
    # robot is south-east, the cameras saw it from the north-west; the spot goes north-west.
    state = _table_room()
    cup, robot, params = (1.45, 2.0), (3.0, 0.6), ApproachParams(max_distance_m=1.1)
    spot = approach_point(state, 0.1, (0.0, 0.0), cup, robot, params, Sighting((0.8, 3.0), 0.8))
    assert spot is not None and spot[0] < 1.45 and spot[1] > 2.0
    # On the floor (not raised) the nearest spot to the robot wins, whatever the sighting.
    low = approach_point(state, 0.1, (0.0, 0.0), cup, robot, params, Sighting((0.8, 3.0), 0.1))
    assert low is not None and low[1] < 2.0


def test_an_object_above_the_cameras_is_approached_from_where_it_was_seen_not_from_close_by() -> None:
    # A first aid kit on a 0.85 m vanity, centre 0.91 m: the 0.6 m cameras saw it from 2.6 m; from
    # 0.9 m the vanity's edge hides it. The robot's nearest preferred spot is not taken.
    state = _room()
    state[18:24, 20:26] = OCCUPIED  # the vanity, x 2.0-2.6, y 1.8-2.4
    kit, robot = (2.1, 2.1), (1.8, 3.6)
    seen = Sighting((0.5, 2.1), 0.91)
    low_eyes = ApproachParams(clearance_m=0.2, eye_height_m=0.6)
    spot = approach_point(state, 0.1, (0.0, 0.0), kit, robot, low_eyes, seen)
    assert spot is not None and np.hypot(spot[0] - kit[0], spot[1] - kit[1]) > 0.9
    assert spot[0] < 1.25  # on the side it was seen from, as far out as the ring allows
    # To view it rather than report it, a band farther out; the band leaves lower objects alone.
    viewing = ApproachParams(clearance_m=0.2, eye_height_m=0.6, view_band_m=(1.2, 1.6))
    view = approach_point(state, 0.1, (0.0, 0.0), kit, robot, viewing, seen)
    assert view is not None and 1.2 <= np.hypot(view[0] - kit[0], view[1] - kit[1]) <= 1.6
    low = approach_point(state, 0.1, (0.0, 0.0), kit, robot, viewing, Sighting((0.5, 2.1), 0.3))
    assert low is not None and np.hypot(low[0] - kit[0], low[1] - kit[1]) <= 0.9
    with pytest.raises(ValueError, match="view_band_m"):
        ApproachParams(view_band_m=(1.6, 1.2))
    # With cameras above it (or the cameras' height unknown) the preferred distance comes first.
    high_eyes = ApproachParams(clearance_m=0.2, eye_height_m=1.2)
    for params in (high_eyes, ApproachParams(clearance_m=0.2)):
        near = approach_point(state, 0.1, (0.0, 0.0), kit, robot, params, seen)
        assert near is not None and np.hypot(near[0] - kit[0], near[1] - kit[1]) <= 0.9


def test_the_view_band_grows_with_the_rise_above_the_cameras_from_its_floor() -> None:
    floor = (1.2, 1.6)
    # A kit on a 1.0 m cabinet (centre 1.06 m, 0.46 m above 0.6 m cameras): the floor band.
    assert view_band_for(1.06, 0.6, floor) == floor
    # A drill on a 1.2 m shelf (0.71 m above): 2.1 and 2.6 times the rise.
    near, far = view_band_for(1.31, 0.6, floor)
    assert near == pytest.approx(2.1 * 0.71) and far == pytest.approx(2.6 * 0.71)
    assert view_band_for(0.4, 0.6, floor) == floor  # below the cameras: no rise
    assert view_band_for(1.31, 0.6, floor, slope=(1.0, 1.0)) == floor
