"""Memory folders: exact round trip, and clear errors on damaged, truncated or foreign files."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

from memory.images import ImageMemory
from memory.occupancy import FREE, OCCUPIED, OccupancyGrid
from memory.persistence import MemoryFormatError, load_memory, save_memory
from memory.rooms import segment_rooms
from memory.scene_graph import SceneGraph
from memory.types import Pose2D
from skills.perception import Detection, DetectionRegion


def detection(prompt: str, confidence: float, xyz: tuple[float, float, float], t: float) -> Detection:
    return Detection(
        prompt=prompt,
        confidence=confidence,
        bbox=(4, 6, 20, 30),
        pixel_count=300,
        centre_xyz=xyz,
        distance_m=1.7,
        region=DetectionRegion(0.3, 0.1, confidence),
        camera="front",
        t=t,
        caption=f"a {prompt}" if confidence > 0.5 else "",
        attributes={"color": "yellow"},
    )


def image(value: int) -> np.ndarray:
    rng = np.random.default_rng(value)
    return rng.integers(0, 256, size=(32, 48, 3), dtype=np.uint8)


def build_memory(run_dir: Path | None) -> tuple[SceneGraph, OccupancyGrid, ImageMemory]:
    grid = OccupancyGrid((50, 100), 0.1, origin=(-0.5, -0.25))
    grid.state[...] = FREE
    grid.state[0, :] = grid.state[-1, :] = grid.state[:, 0] = grid.state[:, -1] = OCCUPIED
    grid.state[:, 49:51] = OCCUPIED
    grid.state[20:30, 49:51] = FREE
    grid.log_odds[...] = np.linspace(-2.0, 3.5, grid.state.size, dtype=np.float32).reshape(grid.shape)
    images = ImageMemory(run_dir, max_images=2, crop_margin=0.2)
    graph = SceneGraph()
    frames = iter(range(100))
    for t, (prompt, conf, xyz) in enumerate(
        [
            ("rain boots", 0.45, (1.1, 1.3, 0.2)),
            ("rain boots", 0.61, (1.15, 1.28, 0.21)),
            ("kettle", 0.7, (7.3, 3.1, 0.9)),
            ("mug", 0.33, (7.6, 3.0, 0.95)),
        ]
    ):
        pose = Pose2D(0.1 * t, 0.2, 0.3 * t)

        def offer(node_id: str, d: Detection, pose: Pose2D = pose) -> str | None:
            return images.offer(
                node_id, image(next(frames)), d.bbox, pose, d.confidence, camera=d.camera, t=d.t
            )

        graph.integrate([detection(prompt, conf, xyz, float(t))], pose, offer)
    graph.set_rooms(
        segment_rooms(grid), label_room=lambda labels: "kitchen" if "kettle" in labels else "hall"
    )
    graph.set_status("obj_1", "verified")
    graph.set_status("obj_3", "rejected", target="coffee mug")
    images.set_status("obj_3", "rejected")
    return graph, grid, images


def digest(folder: Path) -> dict[str, str]:
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in folder.rglob("*")
        if p.is_file()
    }


@pytest.mark.parametrize("with_run_dir", [False, True])
def test_save_and_load_round_trip_exactly(tmp_path: Path, with_run_dir: bool) -> None:
    graph, grid, images = build_memory(tmp_path / "run" if with_run_dir else None)
    folder = tmp_path / "memory"
    manifest = save_memory(folder, graph, image_memory=images, grid=grid)
    assert manifest == folder / "manifest.json"
    loaded = load_memory(folder)
    assert loaded.scene_graph.to_json() == graph.to_json()
    assert loaded.scene_graph.objects() == graph.objects()
    assert loaded.scene_graph.rooms() == graph.rooms()
    assert loaded.rooms is not None and graph.segmentation is not None
    np.testing.assert_array_equal(loaded.rooms.labels, graph.segmentation.labels)
    assert [(r.room_id, r.area_m2, r.free_area_m2, r.centroid_xy) for r in loaded.rooms.regions] == [
        (r.room_id, r.area_m2, r.free_area_m2, r.centroid_xy) for r in graph.segmentation.regions
    ]
    assert loaded.grid is not None
    np.testing.assert_array_equal(loaded.grid.state, grid.state)
    np.testing.assert_array_equal(loaded.grid.log_odds, grid.log_odds)
    assert (loaded.grid.resolution, loaded.grid.origin, loaded.grid.params) == (
        grid.resolution,
        grid.origin,
        grid.params,
    )
    assert loaded.images is not None
    assert sorted(v.node_id for v in loaded.images) == sorted(v.node_id for v in images)
    for view in images:
        original = images.load(view.node_id)
        again = loaded.images.load(view.node_id)
        assert again.metadata() == original.metadata()
        np.testing.assert_array_equal(again.full, original.full)
        np.testing.assert_array_equal(again.crop, original.crop)
        assert loaded.images.status(view.node_id) == images.status(view.node_id)
    # The loaded memory keeps working: inclusion edges use the loaded rooms.
    loaded.scene_graph.integrate([detection("lamp", 0.5, (8.0, 1.0, 1.0), 9.0)], Pose2D(0.0, 0.0, 0.0))
    lamp_room = loaded.scene_graph.room_of("obj_4")
    assert lamp_room is not None and lamp_room.label == "kitchen"
    # Saving the loaded memory again gives the same files.
    save_memory(tmp_path / "again", graph, image_memory=loaded.images, grid=loaded.grid)
    assert digest(tmp_path / "again") == digest(folder)


def test_optional_parts_may_be_left_out(tmp_path: Path) -> None:
    graph = SceneGraph()
    graph.integrate([detection("mug", 0.4, (1.0, 1.0, 1.0), 0.0)], Pose2D(0.0, 0.0, 0.0))
    save_memory(tmp_path, graph)
    loaded = load_memory(tmp_path)
    assert loaded.rooms is None and loaded.grid is None and loaded.images is None
    assert loaded.scene_graph.to_json() == graph.to_json()


@pytest.fixture
def saved(tmp_path: Path) -> Path:
    graph, grid, images = build_memory(None)
    save_memory(tmp_path, graph, image_memory=images, grid=grid)
    return tmp_path


def damage(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))


def truncate(path: Path) -> None:
    path.write_bytes(path.read_bytes()[:-7])


@pytest.mark.parametrize(
    ("name", "spoil", "reason"),
    [
        ("scene_graph.json", damage, "checksum"),
        ("rooms.npz", truncate, "truncated"),
        ("grid.npz", damage, "checksum"),
        ("images/obj_1_best.png", truncate, "truncated"),
        ("images.json", lambda p: p.unlink(), "missing"),
        ("manifest.json", lambda p: p.write_text('{"format": "other.tool", "version": 1}'), "foreign"),
        (
            "manifest.json",
            lambda p: p.write_text('{"format": "vlnav.memory", "version": 7, "files": {}}'),
            "version",
        ),
        ("manifest.json", truncate, "JSON"),
        ("manifest.json", lambda p: p.unlink(), "not a memory folder"),
    ],
)
def test_bad_files_fail_clearly_and_stay_untouched(
    saved: Path, name: str, spoil: object, reason: str
) -> None:
    assert callable(spoil)
    spoil(saved / name)
    before = digest(saved)
    with pytest.raises(MemoryFormatError) as info:
        load_memory(saved)
    assert info.value.file.endswith(name)
    assert reason in info.value.reason
    assert digest(saved) == before


@pytest.mark.parametrize("bad", [b'{"format": "vlnav.scene_graph", "version": 1, "nodes": []}', b"\xff\xfe{"])
def test_content_that_passes_the_checksum_but_is_malformed_is_named(saved: Path, bad: bytes) -> None:
    # Rewrite a file *and* its manifest entry: the checksums pass, the parser must still object.
    (saved / "scene_graph.json").write_bytes(bad)
    manifest = json.loads((saved / "manifest.json").read_text())
    manifest["files"]["scene_graph.json"] = {"sha256": hashlib.sha256(bad).hexdigest(), "bytes": len(bad)}
    (saved / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(MemoryFormatError) as info:
        load_memory(saved)
    assert info.value.file.endswith("scene_graph.json") and "malformed" in info.value.reason


def test_a_manifest_cannot_point_outside_the_folder(saved: Path) -> None:
    manifest = json.loads((saved / "manifest.json").read_text())
    manifest["files"]["../secret"] = {"sha256": "0" * 64, "bytes": 1}
    (saved / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(MemoryFormatError, match="leaves the memory folder"):
        load_memory(saved)
