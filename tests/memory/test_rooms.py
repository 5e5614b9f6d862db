"""Room segmentation: doorways cut, corridors kept, furniture ignored, masks and labels."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from memory.rooms import (
    UNLABELLED_ROOM,
    RoomParams,
    RoomSegmentationError,
    doorway_cells,
    label_rooms,
    match_rooms,
    segment_rooms,
)

RES = 0.1  # metres per cell in every map below


def box_map(width_m: float, height_m: float) -> npt.NDArray[np.int8]:
    """Free floor with a one-cell outer wall, ``width_m`` x ``height_m`` metres."""
    state = np.full((round(height_m / RES), round(width_m / RES)), FREE, dtype=np.int8)
    state[0, :] = state[-1, :] = state[:, 0] = state[:, -1] = OCCUPIED
    return state


def fill(
    state: npt.NDArray[np.int8], x0: float, y0: float, x1: float, y1: float, value: int = OCCUPIED
) -> None:
    """Set the cells whose centre lies in ``[x0, x1) x [y0, y1)`` metres."""
    state[round(y0 / RES) : round(y1 / RES), round(x0 / RES) : round(x1 / RES)] = value


def two_rooms_with_a_door() -> npt.NDArray[np.int8]:
    """10 x 5 m, wall at x 4.9-5.1 m with a door at y 2.0-3.0 m."""
    state = box_map(10.0, 5.0)
    fill(state, 4.9, 0.0, 5.1, 5.0)
    fill(state, 4.9, 2.0, 5.1, 3.0, FREE)
    return state


def test_doorway_cells_are_exactly_the_door_gap() -> None:
    state = two_rooms_with_a_door()
    doors = doorway_cells(state, RES, RoomParams())
    expected = np.zeros_like(doors)
    expected[20:30, 49:51] = True
    np.testing.assert_array_equal(doors, expected)


def test_a_wall_with_a_door_makes_two_rooms() -> None:
    state = two_rooms_with_a_door()
    seg = segment_rooms(state, RES)
    assert [r.room_id for r in seg.regions] == [1, 2]
    left, right = seg.room_at(2.0, 2.5), seg.room_at(8.0, 2.5)
    assert {left, right} == {1, 2}
    # Every free cell left of the wall is the left room's; the door cells are split between them.
    free_left = state[:, :49] == FREE
    assert np.all(seg.labels[:, :49][free_left] == left)
    assert np.all(seg.labels[:, 51:][state[:, 51:] == FREE] == right)
    region = seg.region(left)
    assert 48 * 48 * RES**2 <= region.free_area_m2 <= (48 * 48 + 20) * RES**2 + 1e-9
    # With the obstacles filled in, the two masks tile the whole known map.
    assert sum(r.area_m2 for r in seg.regions) == pytest.approx(state.size * RES**2)
    assert region.centroid_xy[0] == pytest.approx(2.5, abs=0.1)
    assert region.centroid_xy[1] == pytest.approx(2.5, abs=0.1)


def test_a_three_metre_opening_is_cut_and_a_two_metre_corridor_kept() -> None:
    # Corridor y 0.1-1.9 m along the whole 12 m; wall at y 1.9-2.1 m with an opening at x 4-7 m.
    state = box_map(12.0, 8.0)
    fill(state, 0.0, 1.9, 4.0, 2.1)
    fill(state, 7.0, 1.9, 12.0, 2.1)
    seg = segment_rooms(state, RES)
    assert len(seg.regions) == 2
    corridor = seg.room_at(1.0, 1.0)
    assert corridor != 0 and seg.room_at(11.0, 1.0) == corridor and seg.room_at(5.5, 1.0) == corridor
    assert seg.room_at(5.5, 5.0) not in (0, corridor)
    # An erosion by a 3 m disc would have erased the corridor; here every corridor cell is kept.
    assert np.all(seg.labels[1:19, 1:-1] == corridor)


def test_an_opening_wider_than_a_door_joins_the_rooms() -> None:
    state = box_map(12.0, 8.0)
    fill(state, 0.0, 1.9, 2.0, 2.1)
    fill(state, 7.0, 1.9, 12.0, 2.1)  # a 5 m opening > max_door_width_m (4.5 m)
    seg = segment_rooms(state, RES)
    assert len(seg.regions) == 1


def test_furniture_and_a_free_standing_shelf_do_not_split_a_room() -> None:
    state = box_map(6.0, 6.0)
    fill(state, 2.0, 2.5, 4.0, 3.5)  # a table
    fill(state, 1.0, 4.5, 5.0, 4.7)  # a thin free-standing shelf, 1 m from both walls
    fill(state, 0.0, 1.0, 0.9, 1.2)  # a thin shelf against the west wall
    seg = segment_rooms(state, RES)
    assert len(seg.regions) == 1
    assert seg.room_at(3.0, 3.0) == 1  # the table's cells are filled into the room


def test_a_door_without_a_second_jamb_is_not_cut() -> None:
    # The door reaches the north wall: only one collinear jamb, so no virtual wall is drawn.
    state = box_map(10.0, 6.0)
    fill(state, 4.9, 0.0, 5.1, 4.9)
    assert not doorway_cells(state, RES, RoomParams()).any()
    assert len(segment_rooms(state, RES).regions) == 1


def test_unknown_cells_stay_unassigned_and_fill_can_be_disabled() -> None:
    state = two_rooms_with_a_door()
    fill(state, 7.0, 0.0, 10.0, 5.0, UNKNOWN)
    seg = segment_rooms(state, RES)
    assert np.all(seg.labels[state == UNKNOWN] == 0)
    bare = segment_rooms(state, RES, RoomParams(fill_obstacles=False))
    assert np.all(bare.labels[state == OCCUPIED] == 0)
    assert np.all(bare.labels[(state == FREE)] > 0)


def test_small_regions_are_dropped() -> None:
    state = two_rooms_with_a_door()
    fill(state, 1.0, 1.0, 2.2, 2.2)  # a closed 1 x 1 m cupboard: a free pocket inside
    fill(state, 1.1, 1.1, 2.1, 2.1, FREE)
    seg = segment_rooms(state, RES, RoomParams(min_room_area_m2=1.5))
    assert len(seg.regions) == 2
    # The pocket is filled into the room around it, not left as a room of its own.
    assert seg.room_at(1.6, 1.6) == seg.room_at(0.5, 0.5)
    unfilled = segment_rooms(state, RES, RoomParams(min_room_area_m2=1.5, fill_obstacles=False))
    assert unfilled.room_at(1.6, 1.6) == 0


def test_accepts_an_occupancy_grid_and_uses_its_geometry() -> None:
    state = two_rooms_with_a_door()
    grid = OccupancyGrid(state.shape, RES, origin=(-3.0, 10.0))
    grid.state[...] = state
    seg = segment_rooms(grid)
    assert seg.origin == (-3.0, 10.0) and seg.resolution == RES
    assert seg.room_at(-1.0, 12.5) != seg.room_at(5.0, 12.5)
    assert seg.room_at(-10.0, 0.0) == 0  # off the grid


@pytest.mark.parametrize(
    ("state", "resolution", "message"),
    [
        (np.zeros((3, 3, 3), dtype=np.int8), 0.1, "2-D"),
        (np.full((3, 3), 7, dtype=np.int8), 0.1, "UNKNOWN"),
        (np.zeros((3, 3), dtype=np.int8), None, "resolution"),
        (np.zeros((3, 3), dtype=np.int8), -1.0, "resolution"),
    ],
)
def test_bad_input_raises_a_typed_error(
    state: npt.NDArray[np.int8], resolution: float | None, message: str
) -> None:
    with pytest.raises(RoomSegmentationError, match=message):
        segment_rooms(state, resolution)


def test_params_are_validated() -> None:
    with pytest.raises(ValueError, match="max_door_width_m"):
        RoomParams(max_door_width_m=0.0)
    with pytest.raises(ValueError, match="seed_erosion_m"):
        RoomParams(seed_erosion_m=-0.1)


def test_label_rooms_asks_the_labeller_per_room_with_objects() -> None:
    seg = segment_rooms(two_rooms_with_a_door(), RES)
    calls: list[list[str]] = []

    def labeller(labels: list[str]) -> str:
        calls.append(labels)
        return "kitchen" if "kettle" in labels else "bedroom"

    objects = [("kettle", 8.0, 1.0), ("mug", 9.0, 4.0), ("pillow", 20.0, 20.0)]
    labels = label_rooms(seg, objects, labeller)
    assert labels == {seg.room_at(8.0, 1.0): "kitchen", seg.room_at(2.0, 2.0): UNLABELLED_ROOM}
    assert calls == [["kettle", "mug"]]


def test_match_rooms_pairs_overlapping_rooms() -> None:
    state = two_rooms_with_a_door()
    before = segment_rooms(state, RES)
    fill(state, 4.9, 2.0, 5.1, 3.0)  # the door closes: still two rooms, same places
    after = segment_rooms(state, RES)
    assert match_rooms(before, after) == {1: 1, 2: 2}
    other = segment_rooms(box_map(3.0, 3.0), RES)
    assert match_rooms(before, other) == {}


@settings(max_examples=15, deadline=None)
@given(st.floats(0.8, 4.0), st.floats(0.6, 4.0))
def test_property_any_door_with_jambs_separates_two_rooms(door_m: float, door_y: float) -> None:
    # Doors anywhere in the wall, with at least 0.5 m of wall (a jamb) left on both sides.
    state = box_map(10.0, 6.0)
    fill(state, 4.9, 0.0, 5.1, 6.0)
    lo = round(door_y, 1)
    hi = min(round(door_y + door_m, 1), 5.4)
    fill(state, 4.9, lo, 5.1, hi, FREE)
    seg = segment_rooms(state, RES)
    assert len(seg.regions) == 2
    assert seg.room_at(2.0, 3.0) != seg.room_at(8.0, 3.0)
    # The labels cover every known cell and nothing else.
    np.testing.assert_array_equal(seg.labels > 0, state != UNKNOWN)
