"""Tests of skills.perception_backends: clear errors without the extras, the box/sector logic
with fake models, and the shared back-projection."""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.types import CameraFrame, CameraIntrinsics
from skills.perception import Detector
from skills.perception_backends import (
    OPEN_CLIP_PIP,
    ULTRALYTICS_PIP,
    BackendUnavailable,
    NoDepth,
    OpenClipParams,
    OpenClipScorer,
    YoloWorldDetector,
    back_project,
    mask_geometry,
)

INTR = CameraIntrinsics(width=40, height=30, fx=20.0, fy=20.0, cx=20.0, cy=15.0)


def frame_with(
    depth: np.ndarray, *, yaw: float = 0.0, pitch: float = 0.0, position: tuple[float, ...] = (0.0, 0.0, 1.0)
) -> CameraFrame:
    rgb = np.zeros((INTR.height, INTR.width, 3), dtype=np.uint8)
    seg = np.full((INTR.height, INTR.width), -1, dtype=np.int32)
    x, y, z = position
    return CameraFrame("front", 2.0, rgb, depth.astype(np.float32), seg, INTR, (x, y, z), yaw, pitch)


def project(frame: CameraFrame, point: np.ndarray) -> tuple[float, float, float]:
    """Map point -> (row, col, depth): the inverse of back_project, written out independently."""
    cy, sy, cp, sp = math.cos(frame.yaw), math.sin(frame.yaw), math.cos(frame.pitch), math.sin(frame.pitch)
    forward = np.array([cp * cy, cp * sy, -sp])
    right = np.array([sy, -cy, 0.0])
    down = np.cross(forward, right)
    rel = point - np.asarray(frame.position)
    z = rel @ forward
    return (rel @ down / z * INTR.fy + INTR.cy, rel @ right / z * INTR.fx + INTR.cx, z)


# ------------------------------------------------------------------------------- clear errors


@pytest.mark.parametrize(
    ("cls", "module", "pip_spec"),
    [(YoloWorldDetector, "ultralytics", ULTRALYTICS_PIP), (OpenClipScorer, "open_clip", OPEN_CLIP_PIP)],
)
def test_missing_weights_are_named(cls: Any, module: str, pip_spec: str, tmp_path: Path) -> None:
    missing = tmp_path / "weights" / "model.pt"
    with pytest.raises(BackendUnavailable) as caught:
        cls(missing)
    assert str(missing) in str(caught.value) and "does not exist" in str(caught.value)
    with pytest.raises(BackendUnavailable, match="is not a file"):
        cls(tmp_path)


@pytest.mark.parametrize(
    ("cls", "module", "pip_spec"),
    [(YoloWorldDetector, "ultralytics", ULTRALYTICS_PIP), (OpenClipScorer, "open_clip", OPEN_CLIP_PIP)],
)
def test_missing_package_is_named_with_its_pip_spec(
    cls: Any, module: str, pip_spec: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    weights = tmp_path / "model.pt"
    weights.write_bytes(b"not really weights")
    monkeypatch.setitem(sys.modules, module, None)  # the import fails as if not installed
    with pytest.raises(BackendUnavailable) as caught:
        cls(weights)
    message = str(caught.value)
    assert f"{module!r} is not installed" in message and pip_spec in message
    assert str(weights) not in message  # the weights are fine, so they are not blamed
    assert caught.value.problems and caught.value.backend in message


def test_both_problems_are_reported_at_once(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ultralytics", None)
    with pytest.raises(BackendUnavailable) as caught:
        YoloWorldDetector(tmp_path / "nope.pt")
    assert len(caught.value.problems) == 2


# ------------------------------------------------------------------------------- YOLO-World with a fake model


class FakeBoxes:
    def __init__(self, xyxy: list[list[float]], conf: list[float], cls: list[int]) -> None:
        self.xyxy, self.conf, self.cls = np.array(xyxy), np.array(conf), np.array(cls)


class FakeYolo:
    def __init__(self, boxes: FakeBoxes) -> None:
        self.boxes = boxes
        self.classes: list[list[str]] = []
        self.images: list[np.ndarray] = []

    def set_classes(self, classes: list[str]) -> None:
        self.classes.append(classes)

    def predict(self, image: np.ndarray, **kwargs: Any) -> list[Any]:
        self.images.append(image)
        return [type("Result", (), {"boxes": self.boxes})()]


def test_yolo_boxes_become_detections() -> None:
    depth = np.full((30, 40), 5.0)
    depth[10:20, 30:40] = 2.0  # the object
    frame = frame_with(depth)
    frame.rgb[..., 0] = 200  # red, so the BGR flip is visible
    boxes = FakeBoxes([[30.0, 10.0, 45.0, 20.0], [0.0, 0.0, 4.0, 4.0]], [0.8, 0.01], [1, 0])
    model = FakeYolo(boxes)
    detector = YoloWorldDetector.from_model(model)
    assert isinstance(detector, Detector)
    found = detector.detect(frame, ["sofa", "umbrella"])
    assert len(found) == 1  # the second box is under min_confidence
    det = found[0]
    assert det.prompt == "umbrella" and det.confidence == 0.8
    assert det.bbox == (10, 30, 20, 40)  # clipped to the 40 px width
    assert det.pixel_count == 100
    # Central half of the box: rows 12..17, cols 32..37; median pixel (14.5, 34.5) at 2 m.
    assert det.centre_xyz == pytest.approx((2.0, -(34.5 - 20) / 20 * 2.0, 1.0 - (14.5 - 15) / 20 * 2.0))
    assert det.region.alpha == 0.8 and det.region.sigma_rad == 0.1
    assert model.images[0][0, 0, 2] == 200  # handed over as BGR
    detector.detect(frame, ["sofa", "umbrella"])
    assert model.classes == [["sofa", "umbrella"]]  # the vocabulary is set once while it is unchanged
    assert detector.detect(frame, []) == []


# ------------------------------------------------------------------------------- OpenCLIP with fake encoders


def test_clip_sectors_become_detections() -> None:
    depth = np.full((30, 40), 3.0)
    frame = frame_with(depth)
    frame.rgb[:, 32:40, 1] = 255  # the right-most sector is green

    def encode_images(crops: list[np.ndarray]) -> np.ndarray:
        green = np.array([float(crop[..., 1].mean() > 100) for crop in crops])
        vectors = np.stack([green, 1.0 - green], axis=1)
        return vectors

    def encode_texts(prompts: list[str]) -> np.ndarray:
        return np.array([[1.0, 0.0] if "green" in p else [0.0, 1.0] for p in prompts])

    scorer = OpenClipScorer.from_encoders(encode_images, encode_texts, OpenClipParams(sectors=5))
    found = [d for d in scorer.detect(frame, ["a green plant", "a sofa"]) if d.confidence > 0.5]
    green = [d for d in found if d.prompt == "a green plant"]
    assert [d.bbox for d in green] == [(0, 32, 30, 40)]
    # Its bearing: the median column of the sector's central half (34..37 -> 35.5), right of the axis.
    assert green[0].region.bearing_rad == pytest.approx(-math.atan2((35.5 - 20) / 20, 1.0), abs=1e-6)
    assert {d.bbox for d in found if d.prompt == "a sofa"} == {(0, a, 30, b) for a, b in
                                                             ((0, 8), (8, 16), (16, 24), (24, 32))}


# ------------------------------------------------------------------------------- back-projection


@settings(max_examples=40, deadline=None)
@given(
    st.floats(-3.0, 3.0), st.floats(0.0, 0.4), st.floats(1.0, 10.0), st.floats(-0.6, 0.6),
    st.floats(-0.4, 0.4),
)
def test_back_project_inverts_the_pinhole_projection(
    yaw: float, pitch: float, forward: float, right: float, down: float
) -> None:
    frame = frame_with(np.full((30, 40), np.inf), yaw=yaw, pitch=pitch, position=(1.0, -2.0, 0.6))
    cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)
    axis = np.array([cp * cy, cp * sy, -sp])
    point = np.asarray(frame.position) + forward * (axis + right * np.array([sy, -cy, 0.0])
                                                    + down * np.cross(axis, [sy, -cy, 0.0]))
    row, col, depth = project(frame, point)
    assert depth == pytest.approx(forward)
    np.testing.assert_allclose(back_project(frame, [row], [col], [depth])[0], point, atol=1e-9)


def test_mask_geometry_of_a_pitched_camera() -> None:
    # Camera 1 m up, pitched 0.3 rad down, yaw 90 deg: the optical axis meets the floor ahead.
    pitch = 0.3
    depth = np.full((30, 40), np.inf)
    frame = frame_with(depth, yaw=math.pi / 2, pitch=pitch)
    frame.depth[15, 20] = 1.0 / math.sin(pitch)
    geometry = mask_geometry(frame, [15, 0], [20, 0])  # the second pixel has no depth
    assert geometry.pixel_count == 1 and geometry.bbox == (15, 20, 16, 21)
    assert geometry.centre_xyz == pytest.approx((0.0, 1.0 / math.tan(pitch), 0.0), abs=1e-6)  # float32 depth
    assert geometry.distance_m == pytest.approx(1.0 / math.sin(pitch))
    assert geometry.bearing_rad == pytest.approx(math.pi / 2)
    assert geometry.off_axis_rad == pytest.approx(0.0, abs=1e-6)
    with pytest.raises(NoDepth):
        mask_geometry(frame, [0, 1], [0, 1])
