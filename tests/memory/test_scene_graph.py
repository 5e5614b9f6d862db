"""Scene graph: data association, best views, rooms, relations, the filter order, export."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.plan import MemorySummary
from memory.rooms import RoomRegion, RoomSegmentation
from memory.scene_graph import (
    STATUS_COLOURS,
    ObjectStatus,
    Relation,
    SceneGraph,
    SceneGraphError,
    SceneGraphParams,
    substring_similarity,
)
from memory.types import Pose2D
from skills.perception import Detection, DetectionRegion


def det(
    prompt: str,
    confidence: float,
    xyz: tuple[float, float, float],
    t: float = 0.0,
    *,
    camera: str = "front",
    bbox: tuple[int, int, int, int] = (10, 10, 40, 40),
    caption: str = "",
    attributes: dict[str, str] | None = None,
) -> Detection:
    return Detection(
        prompt=prompt,
        confidence=confidence,
        bbox=bbox,
        pixel_count=900,
        centre_xyz=xyz,
        distance_m=2.0,
        region=DetectionRegion(bearing_rad=0.0, sigma_rad=0.1, alpha=confidence),
        camera=camera,
        t=t,
        caption=caption,
        attributes=attributes or {},
    )


def two_room_segmentation() -> RoomSegmentation:
    """A 10 x 20 cell grid at 0.5 m from (0, 0): columns 0-9 room 1 (x < 5 m), 10-19 room 2; row 9 none."""
    labels = np.zeros((10, 20), dtype=np.int32)
    labels[:9, :10] = 1
    labels[:9, 10:] = 2
    regions = tuple(
        RoomRegion(i, labels == i, float((labels == i).sum()) * 0.25, float((labels == i).sum()) * 0.25, c)
        for i, c in ((1, (2.5, 2.25)), (2, (7.5, 2.25)))
    )
    return RoomSegmentation(labels=labels, regions=regions, resolution=0.5, origin=(0.0, 0.0))


# ---------------------------------------------------------------------- association and best view


def test_one_object_seen_from_several_viewpoints_is_one_node_with_the_best_view() -> None:
    graph = SceneGraph()
    views = [
        (Pose2D(0.0, 0.0, 0.0), 0.4, (2.0, 1.0, 0.2)),
        (Pose2D(1.0, 0.0, 0.5), 0.8, (2.1, 1.0, 0.2)),
        (Pose2D(1.0, 2.0, -1.0), 0.6, (2.0, 1.1, 0.2)),
        (Pose2D(3.0, 2.0, -2.0), 0.7, (1.9, 0.9, 0.2)),
    ]
    calls: list[tuple[str, float]] = []

    def image_id(node_id: str, d: Detection) -> str:
        calls.append((node_id, d.confidence))
        return f"img_{d.t:g}"

    for t, (pose, conf, xyz) in enumerate(views):
        graph.integrate([det("rain boots", conf, xyz, float(t))], pose, image_id)
    [node] = graph.objects()
    assert node.observations == 4
    assert node.confidence == 0.8
    assert node.best_pose == Pose2D(1.0, 0.0, 0.5)
    assert node.best_image_id == "img_1"
    assert node.best_time == 1.0
    # The image memory is asked only when the best view improves: first view, then 0.8.
    assert calls == [("obj_1", 0.4), ("obj_1", 0.8)]
    # Confidence-weighted running mean: sum(w x) / sum(w) with w = confidences.
    w = np.array([0.4, 0.8, 0.6, 0.7])
    xs = np.array([2.0, 2.1, 2.0, 1.9])
    ys = np.array([1.0, 1.0, 1.1, 0.9])
    assert node.centroid[0] == pytest.approx(float((w * xs).sum() / w.sum()), abs=1e-12)
    assert node.centroid[1] == pytest.approx(float((w * ys).sum() / w.sum()), abs=1e-12)
    assert node.weight == pytest.approx(2.5)


def test_far_apart_or_unlike_detections_make_separate_nodes() -> None:
    graph = SceneGraph(SceneGraphParams(merge_radius_m=0.6))
    pose = Pose2D(0.0, 0.0, 0.0)
    graph.integrate([det("umbrella", 0.5, (1.0, 1.0, 0.5), 0.0)], pose)
    graph.integrate([det("umbrella", 0.5, (1.7, 1.0, 0.5), 1.0)], pose)  # 0.7 m away: another one
    graph.integrate([det("walking cane", 0.5, (1.0, 1.05, 0.5), 2.0)], pose)  # unlike label
    assert [n.label for n in graph.objects()] == ["umbrella", "umbrella", "walking cane"]


def test_two_masks_of_one_frame_never_join_one_node() -> None:
    graph = SceneGraph()
    pose = Pose2D(0.0, 0.0, 0.0)
    touched = graph.integrate(
        [
            det("mug", 0.7, (1.0, 1.0, 0.8), bbox=(0, 0, 10, 10)),
            det("mug", 0.6, (1.2, 1.0, 0.8), bbox=(0, 20, 10, 30)),
        ],
        pose,
    )
    assert touched == ["obj_1", "obj_2"]
    # The next frame's two mugs find their own nodes (nearest first, one each).
    touched = graph.integrate(
        [
            det("mug", 0.5, (1.19, 1.0, 0.8), 1.0, bbox=(0, 0, 10, 10)),
            det("mug", 0.5, (1.01, 1.0, 0.8), 1.0, bbox=(0, 20, 10, 30)),
        ],
        pose,
    )
    assert sorted(touched) == ["obj_1", "obj_2"]
    assert [n.observations for n in graph.objects()] == [2, 2]


def test_one_mask_answering_several_prompts_is_one_node_with_per_prompt_scores() -> None:
    graph = SceneGraph()
    pose = Pose2D(0.0, 0.0, 0.0)
    graph.integrate([det("rain boots", 0.55, (2.0, 1.0, 0.2)), det("sneakers", 0.7, (2.0, 1.0, 0.2))], pose)
    graph.integrate([det("rain boots", 0.6, (2.0, 1.0, 0.2), 1.0)], pose)
    [node] = graph.objects()
    assert node.prompt_scores == {"rain boots": 0.6, "sneakers": 0.7}
    assert node.label == "sneakers"  # the best-scoring prompt
    assert node.confidence == 0.7
    assert node.observations == 2


def test_similarity_is_pluggable() -> None:
    pose = Pose2D(0.0, 0.0, 0.0)
    detections = [det("raincoat", 0.5, (1.0, 1.0, 1.0)), det("rain jacket", 0.6, (1.1, 1.0, 1.0), 1.0)]
    default = SceneGraph()
    for d in detections:
        default.integrate([d], pose)
    assert len(default.objects()) == 2  # no shared word: unlike by default

    def synonyms(a: str, b: str) -> float:
        return 1.0 if {a, b} <= {"raincoat", "rain jacket"} else substring_similarity(a, b)

    embedded = SceneGraph(similarity=synonyms)
    for d in detections:
        embedded.integrate([d], pose)
    [node] = embedded.objects()
    assert node.label == "rain jacket"


@pytest.mark.parametrize(
    ("a", "b", "expected"),
    [
        ("rain boots", "Rain  Boots", 1.0),
        ("boots", "rain boots", 0.8),
        ("tall white trash bin", "short black trash bin", 2 / 6),
        ("umbrella", "walking cane", 0.0),
        ("", "x", 0.0),
    ],
)
def test_substring_similarity(a: str, b: str, expected: float) -> None:
    assert substring_similarity(a, b) == pytest.approx(expected)


def test_low_confidence_detections_are_ignored() -> None:
    graph = SceneGraph(SceneGraphParams(min_confidence=0.3))
    assert graph.integrate([det("mug", 0.2, (1.0, 1.0, 1.0))], Pose2D(0.0, 0.0, 0.0)) == []
    assert graph.objects() == []


def test_caption_comes_from_the_best_captioned_view() -> None:
    graph = SceneGraph()
    pose = Pose2D(0.0, 0.0, 0.0)
    graph.integrate([det("rain boots", 0.5, (2.0, 1.0, 0.2))], pose)
    assert graph.objects()[0].caption == ""
    graph.integrate([det("rain boots", 0.4, (2.0, 1.0, 0.2), 1.0, caption="yellow rubber rain boots")], pose)
    graph.integrate([det("rain boots", 0.3, (2.0, 1.0, 0.2), 2.0, caption="blurry boots")], pose)
    node = graph.objects()[0]
    assert node.caption == "yellow rubber rain boots"
    assert node.confidence == 0.5  # the caption does not change the best view


@settings(max_examples=25, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(0.05, 1.0),
            st.floats(-0.25, 0.25),
            st.floats(-0.25, 0.25),
        ),
        min_size=1,
        max_size=8,
    )
)
def test_property_one_object_one_node(views: list[tuple[float, float, float]]) -> None:
    graph = SceneGraph(SceneGraphParams(merge_radius_m=0.75))
    for t, (conf, dx, dy) in enumerate(views):
        graph.integrate([det("chair", conf, (3.0 + dx, 2.0 + dy, 0.5), float(t))], Pose2D(float(t), 0.0, 0.0))
    [node] = graph.objects()
    assert node.observations == len(views)
    assert node.confidence == max(v[0] for v in views)
    best_t = next(t for t, v in enumerate(views) if v[0] == node.confidence)
    assert node.best_pose.x == float(best_t)
    xs = [3.0 + v[1] for v in views]
    assert min(xs) - 1e-9 <= node.centroid[0] <= max(xs) + 1e-9


# ---------------------------------------------------------------------- rooms and relations


def test_inclusion_edges_follow_the_room_masks() -> None:
    graph = SceneGraph()
    pose = Pose2D(0.0, 0.0, 0.0)
    graph.integrate([det("sofa", 0.6, (2.0, 2.0, 0.4))], pose)  # room 1 (x < 5)
    graph.integrate([det("kettle", 0.6, (7.2, 1.0, 0.9))], pose)  # room 2
    graph.integrate([det("clock", 0.6, (7.2, 4.75, 2.0))], pose)  # row 9: no room
    room_ids = graph.set_rooms(two_room_segmentation())
    assert room_ids == ["room_1", "room_2"]
    room_of = {n.label: graph.room_of(n.node_id) for n in graph.objects()}
    assert room_of["sofa"] is not None and room_of["sofa"].mask_label == 1
    assert room_of["kettle"] is not None and room_of["kettle"].mask_label == 2
    assert room_of["clock"] is None
    # An object seen after the rooms exist gets its edge at once; one that lies on the room
    # boundary belongs to the room of its cell (x = 5.0 m is column 10, room 2).
    graph.integrate([det("lamp", 0.6, (5.0, 1.0, 1.0))], pose)
    lamp = next(n for n in graph.objects() if n.label == "lamp")
    assert graph.room_of(lamp.node_id) == graph.room("room_2")
    contains = [(u, v) for u, v, d in graph.graph.edges(data=True) if d["relation"] == Relation.CONTAINS]
    assert sorted(contains) == [("room_1", "obj_1"), ("room_2", "obj_2"), ("room_2", "obj_4")]


def test_rooms_keep_ids_and_labels_when_segmented_again() -> None:
    graph = SceneGraph()
    graph.integrate([det("bed", 0.7, (2.0, 2.0, 0.3))], Pose2D(0.0, 0.0, 0.0))
    graph.set_rooms(two_room_segmentation(), label_room=lambda labels: "bedroom" if "bed" in labels else "?")
    assert graph.room("room_1").label == "bedroom"
    assert graph.room("room_2").label == "room"  # empty rooms are not sent to the labeller
    again = two_room_segmentation()
    flipped_labels = np.where(again.labels == 1, 2, np.where(again.labels == 2, 1, 0)).astype(np.int32)
    flipped = RoomSegmentation(
        labels=flipped_labels,
        regions=tuple(
            RoomRegion(
                3 - r.room_id, flipped_labels == 3 - r.room_id, r.area_m2, r.free_area_m2, r.centroid_xy
            )
            for r in reversed(again.regions)
        ),
        resolution=0.5,
        origin=(0.0, 0.0),
    )
    graph.set_rooms(flipped)
    bedroom = graph.room_of("obj_1")
    assert bedroom is not None and bedroom.node_id == "room_1" and bedroom.label == "bedroom"
    assert bedroom.mask_label == 2


def test_label_rooms_passes_sorted_object_labels() -> None:
    graph = SceneGraph()
    pose = Pose2D(0.0, 0.0, 0.0)
    for label, x in (("toaster", 7.0), ("kettle", 8.0), ("fridge", 9.0)):
        graph.integrate([det(label, 0.6, (x, 1.0, 0.5))], pose)
    graph.set_rooms(two_room_segmentation())
    seen: list[list[str]] = []

    def labeller(labels: list[str]) -> str:
        seen.append(labels)
        return "kitchen"

    assert graph.label_rooms(labeller) == {"room_1": "room", "room_2": "kitchen"}
    assert seen == [["fridge", "kettle", "toaster"]]


def test_on_and_next_to_relations_ground_the_box_on_the_black_table() -> None:
    graph = SceneGraph(SceneGraphParams(next_to_m=1.0, on_footprint_m=0.5))
    pose = Pose2D(0.0, 0.0, 0.0)
    graph.integrate(
        [det("table", 0.8, (2.0, 2.0, 0.4), caption="black wooden table", bbox=(0, 0, 50, 50))], pose
    )
    graph.integrate([det("table", 0.8, (6.0, 2.0, 0.4), caption="white table", bbox=(0, 0, 50, 50))], pose)
    graph.integrate([det("box", 0.7, (2.1, 2.1, 0.9))], pose)  # on the black table
    graph.integrate([det("box", 0.7, (6.0, 1.9, 0.9))], pose)  # on the white table
    graph.integrate([det("chair", 0.6, (2.8, 2.0, 0.45))], pose)  # beside the black table, on the floor
    black_table, white_table, box_black, box_white, chair = (n.node_id for n in graph.objects())
    assert [n.node_id for n in graph.related(box_black, Relation.ON)] == [black_table]
    assert [n.node_id for n in graph.related(chair, Relation.NEXT_TO)] == [black_table, box_black]
    assert graph.related(chair, Relation.ON) == []
    assert [n.node_id for n in graph.ground("box", "on", "black table")] == [box_black]
    assert [n.node_id for n in graph.ground("box", "on", "white table")] == [box_white]
    assert graph.ground("chair", "on", "table") == []
    assert graph.neighbours(box_black) == ["next to chair", "on table"]
    assert graph.neighbours(black_table) == ["next to chair", "under box"]
    # Relations follow the nodes when they move: the chair is seen again far away.
    graph.integrate([det("chair", 0.9, (2.8, 2.0, 0.45), 1.0)], pose)
    assert graph.related(black_table, Relation.NEXT_TO)[0].node_id == chair
    assert white_table not in [n.node_id for n in graph.related(chair, Relation.NEXT_TO)]


def test_measured_width_sets_the_footprint_of_on() -> None:
    graph = SceneGraph(SceneGraphParams(on_footprint_m=0.2))
    pose = Pose2D(0.0, 0.0, 0.0)
    graph.integrate(
        [det("bench", 0.8, (1.0, 1.0, 0.3), attributes={"width_m": "2.0"}, caption="bench")], pose
    )
    graph.integrate([det("bag", 0.7, (1.8, 1.0, 0.6))], pose)  # 0.8 m off centre: on a 2 m bench
    assert [n.label for n in graph.related("obj_2", Relation.ON)] == ["bench"]


# ---------------------------------------------------------------------- filter order and status


def test_candidates_order_by_confidence_and_skip_rejected_and_reported() -> None:
    graph = SceneGraph()
    pose = Pose2D(0.0, 0.0, 0.0)
    for i, (prompt, conf) in enumerate(
        [("rain boots", 0.5), ("boots", 0.9), ("rain boots", 0.7), ("sneakers", 0.95)]
    ):
        graph.integrate([det(prompt, conf, (float(3 * i), 0.0, 0.2))], pose)
    order = graph.candidates(["rain boots"])
    # "boots" matches "rain boots" with similarity 0.8: 0.9 * 0.8 = 0.72 > 0.7.
    assert [n.node_id for n in order] == ["obj_2", "obj_3", "obj_1"]
    assert graph.relevance("obj_2", "rain boots") == pytest.approx(0.72)
    assert [n.node_id for n in graph.candidates("rain boots", k=2)] == ["obj_2", "obj_3"]
    graph.set_status("obj_2", ObjectStatus.REJECTED, target="rain boots")
    graph.set_status("obj_3", "reported")
    assert [n.node_id for n in graph.candidates("rain boots", target="rain boots")] == ["obj_1"]
    # Rejected for another target only: still a candidate for this one.
    assert [n.node_id for n in graph.candidates("boots", target="hiking boots")] == ["obj_2", "obj_1"]
    assert graph.object("obj_2").rejected_for == ("rain boots",)
    with pytest.raises(SceneGraphError):
        graph.set_status("obj_9", "verified")
    with pytest.raises(ValueError):
        graph.set_status("obj_1", "lost")


def test_the_detectors_answer_to_the_exact_prompt_outranks_similar_prompts() -> None:
    # With an embedding similarity "rain jacket" is close to "rain boots"; the node was asked
    # "rain boots" and scored 0.13, which is the evidence that counts, not 0.69 * 0.6.
    def embedding_like(a: str, b: str) -> float:
        return 1.0 if a == b else 0.6

    graph = SceneGraph(similarity=embedding_like)
    pose = Pose2D(0.0, 0.0, 0.0)
    graph.integrate(
        [det("rain jacket", 0.69, (1.0, 1.0, 1.0)), det("rain boots", 0.13, (1.0, 1.0, 1.0))], pose
    )
    graph.integrate([det("boots", 0.5, (4.0, 1.0, 0.2))], pose)
    assert graph.relevance("obj_1", "Rain Boots") == pytest.approx(0.13)
    assert graph.relevance("obj_2", "rain boots") == pytest.approx(0.3)
    assert [n.node_id for n in graph.candidates("rain boots")] == ["obj_2", "obj_1"]


def test_summary_is_a_valid_memory_summary() -> None:
    graph = SceneGraph()
    pose = Pose2D(1.0, 2.0, 0.5)
    graph.integrate(
        [det("rain boots", 0.6, (2.0, 1.0, 0.2), caption="yellow rubber boots")], pose, lambda n, d: "v1"
    )
    graph.integrate([det("kettle", 0.5, (8.0, 1.0, 0.9))], pose)
    graph.set_rooms(two_room_segmentation(), label_room=lambda labels: "kitchen")
    graph.set_status("obj_2", "verified")
    summary = graph.summary(
        targets={"rain boots": ["rain boots"], "kettle": ["kettle"]}, explored_fraction=0.25
    )
    json.dumps(summary)  # plain JSON types
    model = MemorySummary.model_validate(summary)
    boots = model.node("obj_1")
    assert (boots.label, boots.caption, boots.target, boots.room) == (
        "rain boots",
        "yellow rubber boots",
        "rain boots",
        "room_1",
    )
    assert boots.position == [2.0, 1.0]
    assert boots.best_view_pose == [1.0, 2.0, 0.5]
    assert boots.best_view_image == "v1"
    assert model.node("obj_2").status == "verified"
    assert [(r.room_id, r.label) for r in model.rooms] == [("room_1", "kitchen"), ("room_2", "kitchen")]
    assert model.explored_fraction == 0.25


# ---------------------------------------------------------------------- export


def build_graph() -> SceneGraph:
    graph = SceneGraph()
    pose = Pose2D(0.5, 0.25, 1.0)
    graph.integrate(
        [det("table", 0.8, (2.0, 2.0, 0.4), caption="black table", attributes={"color": "black"})], pose
    )
    graph.integrate([det("box", 0.1 + 0.2, (2.1, 2.1, 0.9), 1.0)], pose, lambda n, d: f"{n}_best")
    graph.integrate([det("kettle", 0.45, (7.0, 3.0, 0.9), 2.0)], pose)
    graph.set_rooms(two_room_segmentation(), label_room=lambda labels: "office")
    graph.set_status("obj_3", "rejected", target="kettle")
    return graph


def test_json_round_trip_is_exact() -> None:
    graph = build_graph()
    text = graph.to_json()
    again = SceneGraph.from_json(text, segmentation=graph.segmentation)
    assert again.to_json() == text
    assert again.objects() == graph.objects()
    assert again.rooms() == graph.rooms()
    assert sorted(again.graph.edges(data="relation")) == sorted(graph.graph.edges(data="relation"))
    # Counters survive: the next node gets a fresh id.
    again.integrate([det("lamp", 0.5, (9.0, 4.0, 1.0))], Pose2D(0.0, 0.0, 0.0))
    assert again.objects()[-1].node_id == "obj_4"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("{", "not JSON"),
        ('{"format": "something.else", "version": 1}', "not a vlnav.scene_graph"),
        ('{"format": "vlnav.scene_graph", "version": 99}', "unsupported"),
        ('{"format": "vlnav.scene_graph", "version": 1, "params": {}}', "malformed"),
    ],
)
def test_from_json_rejects_foreign_or_broken_text(text: str, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        SceneGraph.from_json(text)


def test_drawing_gives_positions_labels_status_colours_and_edges() -> None:
    graph = build_graph()
    drawing = graph.drawing()
    assert drawing.node_ids == ("obj_1", "obj_2", "obj_3", "room_1", "room_2")
    assert drawing.kinds == ("object", "object", "object", "room", "room")
    assert drawing.positions.shape == (5, 3)
    assert tuple(drawing.positions[0]) == (2.0, 2.0, 0.4)
    assert tuple(drawing.positions[3]) == (2.5, 2.25, 0.0)
    assert tuple(drawing.colors[2]) == STATUS_COLOURS[ObjectStatus.REJECTED]
    assert tuple(drawing.colors[0]) == STATUS_COLOURS[ObjectStatus.CANDIDATE]
    assert drawing.labels[0] == "table (0.80, candidate)"
    relations = sorted(zip(drawing.edge_relations, map(tuple, drawing.edges.tolist()), strict=True))
    # box on table, table and box next to nothing else; each room contains its objects.
    assert relations == [("contains", (3, 0)), ("contains", (3, 1)), ("contains", (4, 2)), ("on", (1, 0))]
    segments = drawing.segments()
    assert segments.shape == (4, 2, 3)
    on_index = drawing.edge_relations.index("on")
    assert math.dist(segments[on_index, 0], segments[on_index, 1]) == pytest.approx(
        math.dist((2.1, 2.1, 0.9), (2.0, 2.0, 0.4))
    )


def test_a_known_object_is_a_node_that_keeps_its_position_when_seen() -> None:
    graph = SceneGraph()
    node_id = graph.add_known_object("umbrella", (2.0, 1.0, 0.5), caption="a black umbrella")
    node = graph.object(node_id)
    assert (node.label, node.confidence, node.observations, node.caption) == (
        "umbrella", 1.0, 0, "a black umbrella"
    )
    assert (node.best_pose.x, node.best_pose.y) == (2.0, 1.0)  # not seen from anywhere yet
    assert graph.relevance(node_id, "umbrella") == pytest.approx(1.0)
    # A later detection joins the node, but the known position outweighs it.
    [touched] = graph.integrate([det("umbrella", 0.7, (2.3, 1.2, 0.5))], Pose2D(0.5, 0.2, 0.0))
    assert touched == node_id
    merged = graph.object(node_id)
    assert merged.observations == 1
    assert merged.centroid[0] == pytest.approx(2.0, abs=1e-5)
    assert merged.centroid[1] == pytest.approx(1.0, abs=1e-5)
    # The first sighting is where it was seen from; its confidence stays the known one.
    assert (merged.best_pose.x, merged.best_pose.y, merged.confidence) == (0.5, 0.2, 1.0)
    graph.integrate([det("umbrella", 0.6, (2.0, 1.0, 0.5))], Pose2D(3.0, 3.0, 0.0))
    assert graph.object(node_id).best_pose.x == 0.5


@pytest.mark.parametrize(("label", "confidence", "weight"), [(" ", 1.0, 1.0), ("cup", 1.5, 1.0), ("cup", 0.5, 0.0)])
def test_a_known_object_rejects_bad_arguments(label: str, confidence: float, weight: float) -> None:
    with pytest.raises(ValueError, match="add_known_object"):
        SceneGraph().add_known_object(label, (0.0, 0.0, 0.0), confidence=confidence, weight=weight)
