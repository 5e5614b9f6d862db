"""Tests for sim.scenes: the strict loader, its error messages, and the six built-in scenes."""

from __future__ import annotations

import copy
import itertools
import math
from pathlib import Path
from typing import Any

import matplotlib.colors
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from sim.geometry import object_view_distances, reachable_free, segment_box_distance
from sim.scenes import (
    CSS_COLORS,
    SCENES_DIR,
    Scene,
    SceneError,
    builtin_scene_names,
    css_color,
    load_scene,
    lookalike_pairs,
    rooms_containing,
    scene_from_dict,
)

BUILTINS = ("apartment_1", "apartment_2", "office", "hallway", "camping_site", "factory")
ROBOT_RADIUS_M = 0.3
VIEW_REACH_M = 1.2
RESOLUTION_M = 0.1


@pytest.fixture(scope="module")
def scenes() -> dict[str, Scene]:
    return {name: load_scene(name) for name in BUILTINS}


def minimal() -> dict[str, Any]:
    """A small valid indoor scene: a 10 x 8 m box, one inner wall, a table, a pair of boots."""
    return {
        "name": "tiny",
        "kind": "indoor",
        "bounds": [0.0, 0.0, 10.0, 8.0],
        "start": [1.0, 1.0, 0.0],
        "walls": [[5.0, 0.0, 5.0, 3.0]],
        "rooms": [
            {"name": "west", "box": [0.0, 0.0, 5.0, 8.0]},
            {"name": "east", "box": [5.0, 0.0, 10.0, 8.0]},
        ],
        "furniture": [{"label": "table", "box": [6.0, 1.0, 7.0, 2.0], "height": 0.7, "color": "brown"}],
        "objects": [
            {"label": "rain boots", "position": [8.0, 5.0], "size": [0.3, 0.3, 0.4], "color": "yellow"}
        ],
    }


# ---------------------------------------------------------------------------------------------
# The built-in scenes
# ---------------------------------------------------------------------------------------------

# name -> (kind, (min width, min height), (max width, max height)) in metres
SIZE_RULES: dict[str, tuple[str, tuple[float, float], tuple[float, float]]] = {
    "apartment_1": ("indoor", (16.0, 12.0), (20.0, 14.0)),
    "apartment_2": ("indoor", (16.0, 12.0), (20.0, 14.0)),
    "office": ("indoor", (22.0, 17.0), (28.0, 23.0)),
    "hallway": ("indoor", (60.0, 6.0), (100.0, 30.0)),
    "camping_site": ("outdoor", (50.0, 50.0), (120.0, 120.0)),
    "factory": ("outdoor", (60.0, 40.0), (120.0, 100.0)),
}


def test_builtin_names_are_the_six_scenes() -> None:
    assert builtin_scene_names() == sorted(BUILTINS)


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_kind_size_and_name(scenes: dict[str, Scene], name: str) -> None:
    scene = scenes[name]
    kind, (min_w, min_h), (max_w, max_h) = SIZE_RULES[name]
    xmin, ymin, xmax, ymax = scene.bounds
    assert scene.name == name
    assert scene.kind == kind
    assert min_w <= xmax - xmin <= max_w
    assert min_h <= ymax - ymin <= max_h
    assert scene.source == str(SCENES_DIR / f"{name}.yaml")


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_has_enough_objects_and_lookalike_pairs(scenes: dict[str, Scene], name: str) -> None:
    scene = scenes[name]
    assert len(scene.objects) >= 25
    pairs = lookalike_pairs(scene)
    assert len(pairs) >= 8
    assert len({frozenset(pair) for pair in pairs}) == len(pairs)
    labels = {obj.label for obj in scene.objects}
    assert all(a in labels and b in labels for a, b in pairs)


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_lookalikes_are_in_different_places(scenes: dict[str, Scene], name: str) -> None:
    scene = scenes[name]
    different_rooms = 0
    for a, b in lookalike_pairs(scene):
        first = [obj for obj in scene.objects if obj.label == a]
        second = [obj for obj in scene.objects if obj.label == b]
        gap = min(math.dist(p.position, q.position) for p, q in itertools.product(first, second))
        assert gap >= 2.0, f"{a} and {b} are only {gap:.2f} m apart"
        rooms_a = {room.name for obj in first for room in rooms_containing(scene, *obj.position)}
        rooms_b = {room.name for obj in second for room in rooms_containing(scene, *obj.position)}
        different_rooms += not (rooms_a & rooms_b)
    assert different_rooms >= len(lookalike_pairs(scene)) // 2


@pytest.mark.parametrize("name", ["apartment_1", "apartment_2"])
def test_apartments_have_six_rooms(scenes: dict[str, Scene], name: str) -> None:
    assert len(scenes[name].rooms) >= 6


@pytest.mark.parametrize("name", BUILTINS)
def test_indoor_objects_lie_in_rooms_and_outer_walls_exist(scenes: dict[str, Scene], name: str) -> None:
    scene = scenes[name]
    xmin, ymin, xmax, ymax = scene.bounds
    corner_walls = {(w.x1, w.y1, w.x2, w.y2) for w in scene.walls[-4:]}
    outer = {
        (xmin, ymin, xmax, ymin),
        (xmax, ymin, xmax, ymax),
        (xmax, ymax, xmin, ymax),
        (xmin, ymax, xmin, ymin),
    }
    if scene.kind == "indoor":
        assert corner_walls == outer
        for obj in scene.objects:
            assert rooms_containing(scene, *obj.position), f"{obj.id} is in no room"
    else:
        assert not outer & {(w.x1, w.y1, w.x2, w.y2) for w in scene.walls}


def test_apartment_1_has_the_benchmark_labels(scenes: dict[str, Scene]) -> None:
    scene = scenes["apartment_1"]
    labels = {obj.label for obj in scene.objects}
    needed = {
        "umbrella",
        "rain jacket",
        "rain boots",
        "suit",
        "dress shoes",
        "bow tie",
        "walking cane",
        "leather jacket",
        "sneakers",
        "bathrobe",
        "slippers",
        "scarf",
        "hammer",
        "wrench",
        "measuring tape",
        "screwdriver",
    }
    assert needed <= labels
    for tool in ("hammer", "wrench", "measuring tape", "screwdriver"):
        (obj,) = [o for o in scene.objects if o.label == tool]
        assert {room.name for room in rooms_containing(scene, *obj.position)} & {"garage", "storage"}
    pairs = {frozenset(pair) for pair in lookalike_pairs(scene)}
    for pair in [
        ("rain boots", "sneakers"),
        ("rain jacket", "leather jacket"),
        ("umbrella", "walking cane"),
        ("suit", "bathrobe"),
        ("dress shoes", "slippers"),
        ("bow tie", "scarf"),
    ]:
        assert frozenset(pair) in pairs


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_objects_are_sized_coloured_and_described(scenes: dict[str, Scene], name: str) -> None:
    for obj in scenes[name].objects:
        assert all(0.005 <= s <= 3.0 for s in obj.size), obj.id
        assert obj.color_name is not None, obj.id
        assert len(obj.attributes) >= 2, obj.id
    for item in scenes[name].furniture:
        assert 0.1 <= item.height <= 15.0, item.label


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_objects_rest_on_furniture_or_stand_clear_of_it(scenes: dict[str, Scene], name: str) -> None:
    """No object cuts a wall or hides inside a furniture box; one resting on a top fits on it."""
    scene = scenes[name]
    for obj in scene.objects:
        hx, hy = obj.size[0] / 2, obj.size[1] / 2  # the built-ins keep yaw 0
        assert obj.yaw == 0.0
        footprint = (obj.position[0] - hx, obj.position[1] - hy, obj.position[0] + hx, obj.position[1] + hy)
        for wall in scene.walls:
            gap = segment_box_distance(wall.x1, wall.y1, wall.x2, wall.y2, footprint)
            assert gap >= wall.thickness / 2 - 1e-9, f"{obj.id} cuts a wall"
        for item in scene.furniture:
            overlap_x = min(footprint[2], item.box[2]) - max(footprint[0], item.box[0])
            overlap_y = min(footprint[3], item.box[3]) - max(footprint[1], item.box[1])
            if overlap_x <= 1e-9 or overlap_y <= 1e-9:
                continue
            assert obj.z >= item.height - 1e-9, f"{obj.id} is inside the {item.label}"
            if math.isclose(obj.z, item.height):
                assert item.box[0] - 1e-9 <= footprint[0] and footprint[2] <= item.box[2] + 1e-9, obj.id
                assert item.box[1] - 1e-9 <= footprint[1] and footprint[3] <= item.box[3] + 1e-9, obj.id


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_objects_do_not_overlap_each_other(scenes: dict[str, Scene], name: str) -> None:
    boxes = [
        (
            obj.id,
            obj.position[0] - obj.size[0] / 2,
            obj.position[1] - obj.size[1] / 2,
            obj.position[0] + obj.size[0] / 2,
            obj.position[1] + obj.size[1] / 2,
        )
        for obj in scenes[name].objects
    ]
    for (id_a, *a), (id_b, *b) in itertools.combinations(boxes, 2):
        overlap = min(a[2], b[2]) - max(a[0], b[0]) > 1e-9 and min(a[3], b[3]) - max(a[1], b[1]) > 1e-9
        assert not overlap, f"{id_a} overlaps {id_b}"


@pytest.mark.parametrize("name", BUILTINS)
def test_every_builtin_object_can_be_viewed_from_reachable_floor(scenes: dict[str, Scene], name: str) -> None:
    distances = object_view_distances(scenes[name], RESOLUTION_M, ROBOT_RADIUS_M)
    far = {obj_id: round(d, 2) for obj_id, d in distances.items() if d > VIEW_REACH_M}
    assert not far


@pytest.mark.parametrize("name", BUILTINS)
def test_every_builtin_room_is_reachable(scenes: dict[str, Scene], name: str) -> None:
    scene = scenes[name]
    reachable = reachable_free(scene, RESOLUTION_M, ROBOT_RADIUS_M)
    x0, y0 = scene.bounds[:2]
    for room in scene.rooms:
        c0, r0 = (
            math.floor((room.box[0] - x0) / RESOLUTION_M),
            math.floor((room.box[1] - y0) / RESOLUTION_M),
        )
        c1, r1 = (math.ceil((room.box[2] - x0) / RESOLUTION_M), math.ceil((room.box[3] - y0) / RESOLUTION_M))
        assert reachable[r0:r1, c0:c1].sum() * RESOLUTION_M**2 >= 1.0, f"{room.name} is cut off"


# ---------------------------------------------------------------------------------------------
# Loader features
# ---------------------------------------------------------------------------------------------


def test_minimal_scene_gets_outer_walls_and_defaults() -> None:
    scene = scene_from_dict(minimal(), source="tiny.yaml")
    assert len(scene.walls) == 5
    assert (scene.walls[0].x1, scene.walls[0].thickness, scene.walls[0].height) == (5.0, 0.15, 2.5)
    assert [(w.x1, w.y1, w.x2, w.y2) for w in scene.walls[1:]] == [
        (0.0, 0.0, 10.0, 0.0),
        (10.0, 0.0, 10.0, 8.0),
        (10.0, 8.0, 0.0, 8.0),
        (0.0, 8.0, 0.0, 0.0),
    ]
    (boots,) = scene.objects
    assert boots.id == "rain_boots_1"
    assert boots.z == 0.0 and boots.yaw == 0.0 and boots.attributes == ()
    assert boots.color == (1.0, 1.0, 0.0) and boots.color_name == "yellow"
    assert scene.furniture[0].color == pytest.approx((165 / 255, 42 / 255, 42 / 255))
    assert scene.source == "tiny.yaml"
    assert lookalike_pairs(scene) == ()


def test_outdoor_scene_gets_no_outer_walls() -> None:
    data = minimal()
    data["kind"] = "outdoor"
    assert len(scene_from_dict(data).walls) == 1


def test_object_ids_default_to_label_and_number_skipping_explicit_ids() -> None:
    data = minimal()
    boots = data["objects"][0]
    data["objects"] = [
        dict(boots),
        dict(boots, position=[8.0, 6.0], id="rain_boots_2"),
        dict(boots, position=[8.0, 7.0]),
        dict(boots, position=[9.0, 7.0], label="  walking  cane "),
    ]
    ids = [obj.id for obj in scene_from_dict(data).objects]
    assert ids == ["rain_boots_1", "rain_boots_2", "rain_boots_3", "walking_cane_1"]
    assert scene_from_dict(data).objects[3].label == "walking  cane"


def test_object_z_defaults_to_the_furniture_under_it() -> None:
    data = minimal()
    data["furniture"].append({"label": "shelf", "box": [6.5, 1.5, 8.0, 3.0], "height": 1.5})
    data["objects"] = [
        {"label": "mug", "position": [6.2, 1.2], "size": [0.1, 0.1, 0.1], "color": "white"},
        {"label": "mug", "position": [6.8, 1.8], "size": [0.1, 0.1, 0.1], "color": "white"},  # both: the top
        {"label": "mug", "position": [8.5, 5.0], "size": [0.1, 0.1, 0.1], "color": "white"},
        {"label": "mug", "position": [6.2, 1.2], "size": [0.1, 0.1, 0.1], "color": "white", "z": 0.3},
    ]
    scene = scene_from_dict(data)
    assert [obj.z for obj in scene.objects] == [0.7, 1.5, 0.0, 0.3]
    assert scene.furniture[1].color == css_color("gray")


def test_colours_by_name_any_case_or_rgb() -> None:
    data = minimal()
    data["objects"][0]["color"] = " Navy "
    obj = scene_from_dict(data).objects[0]
    assert obj.color == (0.0, 0.0, 128 / 255) and obj.color_name == "navy"
    data["objects"][0]["color"] = [0.2, 0.4, 1]
    obj = scene_from_dict(data).objects[0]
    assert obj.color == (0.2, 0.4, 1.0) and obj.color_name is None


def test_css_table_is_the_148_css_colours() -> None:
    assert len(CSS_COLORS) == 148
    reference = {name: str(code).lower() for name, code in matplotlib.colors.CSS4_COLORS.items()}
    assert reference == CSS_COLORS
    assert css_color("rebeccapurple") == pytest.approx((0.4, 0.2, 0.6))
    assert css_color("grey") == css_color("gray") == pytest.approx((128 / 255,) * 3)


def test_wall_mapping_form_and_description_and_lookalikes() -> None:
    data = minimal()
    data["walls"] = [{"segment": [5.0, 0.0, 5.0, 3.0], "thickness": 0.3, "height": 1.0}]
    data["description"] = "a test"
    data["objects"].append(
        {"label": "sneakers", "position": [8.0, 2.0], "size": [0.3, 0.1, 0.1], "color": "white"}
    )
    data["lookalikes"] = [["rain boots", "sneakers"]]
    scene = scene_from_dict(data)
    assert (scene.walls[0].thickness, scene.walls[0].height) == (0.3, 1.0)
    assert scene.extra["description"] == "a test"
    assert lookalike_pairs(scene) == (("rain boots", "sneakers"),)


def test_load_scene_by_name_and_by_path_agree(tmp_path: Path) -> None:
    by_name = load_scene("apartment_1")
    by_path = load_scene(SCENES_DIR / "apartment_1.yaml")
    assert by_name == by_path
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(minimal()), encoding="utf-8")
    assert load_scene(str(path)).name == "tiny"


def test_unknown_scene_name_lists_the_builtins() -> None:
    with pytest.raises(SceneError) as info:
        load_scene("moon_base")
    assert info.value.field_path == "<name>" and "apartment_1" in info.value.reason


def test_missing_file_is_a_scene_error(tmp_path: Path) -> None:
    with pytest.raises(SceneError) as info:
        load_scene(tmp_path / "nope.yaml")
    assert info.value.file == str(tmp_path / "nope.yaml") and info.value.field_path == "<file>"


# ---------------------------------------------------------------------------------------------
# Bad files: each is rejected with the file, the field path and the reason
# ---------------------------------------------------------------------------------------------


def _set(path: tuple[Any, ...], value: Any) -> Any:
    def mutate(data: dict[str, Any]) -> None:
        target: Any = data
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value

    return mutate


def _delete(path: tuple[Any, ...]) -> Any:
    def mutate(data: dict[str, Any]) -> None:
        target: Any = data
        for key in path[:-1]:
            target = target[key]
        del target[path[-1]]

    return mutate


def _append(key: str, value: Any) -> Any:
    return lambda data: data[key].append(value)


_BOOTS = {"label": "rain boots", "position": [8.0, 6.0], "size": [0.3, 0.3, 0.4], "color": "yellow"}

BAD_CASES: list[tuple[str, Any, str, str]] = [
    ("unknown root key", _set(("colour",), 1), "colour", "unknown key"),
    ("unknown object key", _set(("objects", 0, "colour"), "red"), "objects[0].colour", "unknown key"),
    ("unknown room key", _set(("rooms", 1, "area"), 3), "rooms[1].area", "unknown key"),
    ("missing bounds", _delete(("bounds",)), "bounds", "missing required key"),
    ("missing object label", _delete(("objects", 0, "label")), "objects[0].label", "missing required key"),
    ("position of wrong type", _set(("objects", 0, "position"), "here"), "objects[0].position", "list of 2"),
    ("name of wrong type", _set(("name",), 3), "name", "must be a string"),
    ("bool for a number", _set(("furniture", 0, "height"), True), "furniture[0].height", "must be a number"),
    ("objects not a list", _set(("objects",), {"a": 1}), "objects", "must be a list"),
    (
        "non-finite position",
        _set(("objects", 0, "position"), [math.nan, 1.0]),
        "objects[0].position",
        "finite",
    ),
    ("infinite yaw", _set(("objects", 0, "yaw"), math.inf), "objects[0].yaw", "finite"),
    ("bad kind", _set(("kind",), "underwater"), "kind", "must be one of indoor, outdoor"),
    (
        "degenerate furniture",
        _set(("furniture", 0, "box"), [7.0, 1.0, 6.0, 2.0]),
        "furniture[0].box",
        "degenerate",
    ),
    ("zero-area bounds", _set(("bounds",), [0.0, 0.0, 0.0, 8.0]), "bounds", "degenerate"),
    ("zero-length wall", _append("walls", [3.0, 3.0, 3.0, 3.0]), "walls[1]", "zero length"),
    ("wall outside", _append("walls", [3.0, 3.0, 3.0, 9.0]), "walls[1]", "outside the bounds"),
    ("object outside", _set(("objects", 0, "position"), [12.0, 5.0]), "objects[0].position", "bounds"),
    ("object poking out", _set(("objects", 0, "position"), [9.9, 5.0]), "objects[0].position", "bounds"),
    ("furniture outside", _set(("furniture", 0, "box"), [9.0, 1.0, 11.0, 2.0]), "furniture[0].box", "bounds"),
    ("room outside", _set(("rooms", 0, "box"), [-1.0, 0.0, 5.0, 8.0]), "rooms[0].box", "bounds"),
    (
        "duplicate object id",
        _set(("objects",), [dict(_BOOTS, id="b"), dict(_BOOTS, id="b", position=[8.0, 7.0])]),
        "objects[1].id",
        "duplicate object id",
    ),
    ("duplicate room", _set(("rooms", 1, "name"), "west"), "rooms[1].name", "duplicate room name"),
    ("start in a wall", _set(("start",), [5.1, 1.0, 0.0]), "start", "walls[0]"),
    ("start at furniture", _set(("start",), [6.5, 0.8, 0.0]), "start", "furniture[0]"),
    ("start at an object", _set(("start",), [8.0, 5.4, 0.0]), "start", "objects[0]"),
    ("start at the outer wall", _set(("start",), [0.2, 4.0, 0.0]), "start", "outer wall"),
    ("start outside", _set(("start",), [-3.0, 4.0, 0.0]), "start", "outside the bounds"),
    ("unknown colour", _set(("objects", 0, "color"), "bluish"), "objects[0].color", "unknown CSS colour"),
    (
        "colour out of range",
        _set(("objects", 0, "color"), [1.2, 0.0, 0.0]),
        "objects[0].color",
        "outside 0..1",
    ),
    ("negative size", _set(("objects", 0, "size"), [0.3, -0.3, 0.4]), "objects[0].size", "must be > 0"),
    ("negative height", _set(("furniture", 0, "height"), -1.0), "furniture[0].height", "must be > 0"),
    (
        "negative thickness",
        _set(("walls", 0), {"segment": [5.0, 0.0, 5.0, 3.0], "thickness": -0.1}),
        "walls[0].thickness",
        "must be > 0",
    ),
    ("negative z", _set(("objects", 0, "z"), -0.5), "objects[0].z", "must be >= 0"),
    ("empty label", _set(("objects", 0, "label"), "  "), "objects[0].label", "must not be empty"),
    (
        "attribute not a string",
        _set(("objects", 0, "attributes"), ["rubber", 3]),
        "objects[0].attributes[1]",
        "must be a string",
    ),
    ("unknown look-alike", _set(("lookalikes",), [["rain boots", "clogs"]]), "lookalikes[0][1]", "no object"),
]


@pytest.mark.parametrize(
    ("mutate", "field_path", "reason"), [c[1:] for c in BAD_CASES], ids=[c[0] for c in BAD_CASES]
)
def test_bad_scene_file_is_rejected_naming_file_and_field(
    tmp_path: Path, mutate: Any, field_path: str, reason: str
) -> None:
    data = copy.deepcopy(minimal())
    mutate(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(SceneError) as info:
        load_scene(path)
    error = info.value
    assert (error.file, error.field_path) == (str(path), field_path)
    assert reason in error.reason
    assert str(error).startswith(f"{path}: {field_path}: ")


def test_bad_cases_are_valid_without_their_mutation() -> None:
    scene_from_dict(minimal())  # so every rejection above is caused by its mutation alone
    assert len(BAD_CASES) >= 12


def test_root_must_be_a_mapping() -> None:
    with pytest.raises(SceneError) as info:
        scene_from_dict([1, 2], source="list.yaml")
    assert (info.value.file, info.value.field_path) == ("list.yaml", "<root>")


def test_yaml_syntax_error_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("name: t\nkind: indoor\nbounds: [0, 0, 10, 8\nstart: [1, 1, 0]\n", encoding="utf-8")
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert (info.value.file, info.value.field_path) == (str(path), "<yaml>")
    assert "line 4" in info.value.reason


def test_duplicate_yaml_keys_are_rejected(tmp_path: Path) -> None:
    path = tmp_path / "dup.yaml"
    path.write_text("name: a\nkind: indoor\nname: b\n", encoding="utf-8")
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert info.value.field_path == "<yaml>"
    assert "duplicate key 'name'" in info.value.reason and "line 3" in info.value.reason


@settings(max_examples=40, deadline=None)
@given(st.tuples(*[st.floats(-0.5, 1.5, allow_nan=False)] * 3))
def test_rgb_colours_are_accepted_exactly_inside_the_unit_cube(rgb: tuple[float, float, float]) -> None:
    data = minimal()
    data["objects"][0]["color"] = list(rgb)
    if all(0.0 <= c <= 1.0 for c in rgb):
        assert scene_from_dict(data).objects[0].color == rgb
    else:
        with pytest.raises(SceneError, match=r"objects\[0\]\.color"):
            scene_from_dict(data)


@settings(max_examples=40, deadline=None)
@given(st.floats(-1.0, 11.0, allow_nan=False), st.floats(0.05, 2.0), st.floats(0.0, math.pi))
def test_objects_are_accepted_iff_their_rotated_footprint_is_inside(x: float, sx: float, yaw: float) -> None:
    data = minimal()
    data["objects"][0].update(position=[x, 5.0], size=[sx, 0.1, 0.1], yaw=yaw)
    half_x = 0.5 * (sx * abs(math.cos(yaw)) + 0.1 * abs(math.sin(yaw)))
    inside = x - half_x >= 0.0 and x + half_x <= 10.0
    if inside:
        assert scene_from_dict(data).objects[0].position == (x, 5.0)
    else:
        with pytest.raises(SceneError, match=r"objects\[0\]\.position"):
            scene_from_dict(data)
