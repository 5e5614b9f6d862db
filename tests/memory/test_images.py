"""Image memory: best view kept, crops, bounded pixels with status-ordered eviction, run-folder files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import numpy.typing as npt
import pytest

from memory.images import ImageMemory, ImageMemoryError, read_rgb
from memory.scene_graph import SceneGraph
from memory.types import CameraFrame, CameraIntrinsics, Pose2D
from skills.perception import Detection, DetectionRegion

POSE = Pose2D(1.0, 2.0, 0.5)


def frame_image(value: int, shape: tuple[int, int] = (40, 60)) -> npt.NDArray[np.uint8]:
    """A distinct image per ``value``: a colour ramp offset by it."""
    rows, cols = np.mgrid[0 : shape[0], 0 : shape[1]]
    image = np.stack([(rows + value) % 256, (cols + 2 * value) % 256, np.full(shape, value % 256)], axis=-1)
    return image.astype(np.uint8)


def camera_frame(value: int, name: str = "front", t: float = 0.0) -> CameraFrame:
    rgb = frame_image(value)
    return CameraFrame(
        name=name,
        t=t,
        rgb=rgb,
        depth=np.ones(rgb.shape[:2], dtype=np.float32),
        segmentation=np.full(rgb.shape[:2], -1, dtype=np.int32),
        intrinsics=CameraIntrinsics(60, 40, 50.0, 50.0, 30.0, 20.0),
        position=(1.0, 2.0, 0.5),
        yaw=0.5,
    )


def test_a_view_is_replaced_only_by_a_better_one() -> None:
    images = ImageMemory()
    assert (
        images.offer("obj_1", frame_image(1), (10, 10, 20, 30), POSE, 0.5, camera="front", t=1.0)
        == "obj_1_best"
    )
    assert images.offer("obj_1", frame_image(2), (10, 10, 20, 30), POSE, 0.5) == "obj_1_best"  # equal: kept
    assert images.offer("obj_1", frame_image(3), (10, 10, 20, 30), POSE, 0.4) == "obj_1_best"
    view = images.view("obj_1")
    assert view.score == 0.5 and view.camera == "front" and view.t == 1.0
    assert view.full is not None
    np.testing.assert_array_equal(view.full, frame_image(1))
    images.offer("obj_1", frame_image(4), (10, 10, 20, 30), Pose2D(0.0, 0.0, 0.0), 0.9)
    view = images.view("obj_1")
    assert view.score == 0.9 and view.pose == Pose2D(0.0, 0.0, 0.0)
    np.testing.assert_array_equal(view.full, frame_image(4))


def test_the_crop_is_the_box_with_a_margin_clipped_to_the_image() -> None:
    images = ImageMemory(crop_margin=0.1)
    full = frame_image(5)
    images.offer("obj_1", full, (10, 20, 30, 40), POSE, 0.5)
    crop = images.view("obj_1").crop
    assert crop is not None
    np.testing.assert_array_equal(crop, full[8:32, 18:42])  # 10 % of 20 px = 2 px each side
    images.offer("obj_2", full, (-5, 50, 10, 99), POSE, 0.5)  # clipped to the image
    assert images.view("obj_2").bbox == (0, 50, 10, 60)


def test_pixels_are_bounded_and_rejected_views_go_first() -> None:
    one = frame_image(0).nbytes
    images = ImageMemory(max_images=3, crop_margin=0.0)
    for i, score in enumerate([0.9, 0.3, 0.6]):
        images.offer(f"obj_{i}", frame_image(i), (0, 0, 40, 60), POSE, score)
    images.set_status("obj_0", "rejected")  # the best score, but rejected
    images.offer("obj_3", frame_image(3), (0, 0, 40, 60), POSE, 0.5)
    assert sorted(v.node_id for v in images) == ["obj_1", "obj_2", "obj_3"]
    images.offer("obj_4", frame_image(4), (0, 0, 40, 60), POSE, 0.7)  # now the lowest score goes
    assert sorted(v.node_id for v in images) == ["obj_2", "obj_3", "obj_4"]
    assert images.images_in_memory == 3
    # A byte budget of two full frames (+ their full-size crops) keeps two views.
    small = ImageMemory(max_images=10, max_bytes=4 * one, crop_margin=0.0)
    for i in range(4):
        small.offer(f"obj_{i}", frame_image(i), (0, 0, 40, 60), POSE, 0.1 * (i + 1))
    assert sorted(v.node_id for v in small) == ["obj_2", "obj_3"]
    assert small.bytes_in_memory == 4 * one
    small.set_status("obj_2", "verified")
    small.offer("obj_9", frame_image(9), (0, 0, 40, 60), POSE, 0.9)
    assert sorted(v.node_id for v in small) == ["obj_2", "obj_9"]  # verified outlives a better candidate


def test_views_are_written_to_the_run_folder_and_survive_eviction(tmp_path: Path) -> None:
    images = ImageMemory(tmp_path, max_images=1)
    images.offer("obj_1", camera_frame(1, t=2.0), (5, 5, 25, 35), POSE, 0.6)
    best, crop = tmp_path / "images" / "obj_1_best.png", tmp_path / "images" / "obj_1_crop.png"
    assert best.is_file() and crop.is_file()
    np.testing.assert_array_equal(read_rgb(best), frame_image(1))  # PNG keeps RGB exactly
    assert images.view("obj_1").camera == "front" and images.view("obj_1").t == 2.0
    assert images.image_path("obj_1") == str(best)
    images.offer("obj_2", camera_frame(2), (5, 5, 25, 35), POSE, 0.9)  # evicts obj_1's pixels
    assert images.view("obj_1").full is None and images.images_in_memory == 1
    loaded = images.load("obj_1")
    assert loaded.full is not None and loaded.crop is not None
    np.testing.assert_array_equal(loaded.full, frame_image(1))
    np.testing.assert_array_equal(loaded.crop, read_rgb(crop))
    # A better view overwrites the files; no temporary file is left behind.
    images.offer("obj_1", camera_frame(7), (5, 5, 25, 35), POSE, 0.95)
    np.testing.assert_array_equal(read_rgb(best), frame_image(7))
    assert sorted(p.name for p in (tmp_path / "images").iterdir()) == [
        "obj_1_best.png",
        "obj_1_crop.png",
        "obj_2_best.png",
        "obj_2_crop.png",
    ]


def test_without_a_folder_an_evicted_view_is_forgotten() -> None:
    images = ImageMemory(max_images=1)
    images.offer("obj_1", frame_image(1), (0, 0, 10, 10), POSE, 0.2)
    images.offer("obj_2", frame_image(2), (0, 0, 10, 10), POSE, 0.8)
    assert "obj_1" not in images and len(images) == 1
    assert images.image_path("obj_2") is None


def test_id_fn_feeds_the_scene_graph_best_views() -> None:
    images = ImageMemory()
    graph = SceneGraph()
    frames = {"front": camera_frame(1, t=0.0)}

    def detection(confidence: float, t: float) -> Detection:
        region = DetectionRegion(0.0, 0.1, confidence)
        return Detection("mug", confidence, (5, 5, 20, 20), 225, (2.0, 2.0, 0.8), 1.5, region, "front", t)

    graph.integrate([detection(0.4, 0.0)], POSE, images.id_fn(frames, POSE))
    frames = {"front": camera_frame(2, t=1.0)}
    graph.integrate([detection(0.7, 1.0)], Pose2D(3.0, 3.0, 1.0), images.id_fn(frames, Pose2D(3.0, 3.0, 1.0)))
    frames = {"front": camera_frame(3, t=2.0)}
    graph.integrate([detection(0.5, 2.0)], POSE, images.id_fn(frames, POSE))
    [node] = graph.objects()
    assert node.best_image_id == "obj_1_best"
    view = images.view("obj_1")
    assert view.score == 0.7 and view.pose == Pose2D(3.0, 3.0, 1.0) and view.t == 1.0
    assert view.full is not None
    np.testing.assert_array_equal(view.full, frame_image(2))
    # A detection from a camera without a frame in the batch stores nothing.
    assert images.id_fn({}, POSE)("obj_5", detection(0.9, 3.0)) is None


@pytest.mark.parametrize(
    ("image", "bbox", "message"),
    [
        (np.zeros((10, 10), dtype=np.uint8), (0, 0, 5, 5), "uint8 RGB"),
        (np.zeros((10, 10, 3), dtype=np.float32), (0, 0, 5, 5), "uint8 RGB"),
        (np.zeros((10, 10, 3), dtype=np.uint8), (5, 5, 5, 9), "empty"),
        (np.zeros((10, 10, 3), dtype=np.uint8), (20, 20, 30, 30), "empty"),
    ],
)
def test_bad_images_and_boxes_raise(
    image: npt.NDArray[np.generic], bbox: tuple[int, int, int, int], message: str
) -> None:
    with pytest.raises(ImageMemoryError, match=message):
        ImageMemory().offer("obj_1", image, bbox, POSE, 0.5)  # type: ignore[arg-type]


def test_bounds_and_statuses_are_validated() -> None:
    with pytest.raises(ValueError):
        ImageMemory(max_images=0)
    with pytest.raises(ValueError):
        ImageMemory().set_status("obj_1", "lost")
    with pytest.raises(KeyError):
        ImageMemory().view("obj_1")
