"""The ``/vlnav/detections`` schema and the TopicDetector that attaches detections to camera frames."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from executive.ros.detections import (
    DetectionMessageError,
    TopicDetector,
    detections_message,
    parse_detections,
)
from memory.types import CameraFrame, CameraIntrinsics
from skills.perception import Detection, DetectionRegion

INTR = CameraIntrinsics(width=8, height=6, fx=4.0, fy=4.0, cx=4.0, cy=3.0)


def _frame(
    t: float, name: str = "front", position: tuple[float, float, float] = (1.0, 1.0, 0.5)
) -> CameraFrame:
    return CameraFrame(
        name=name,
        t=t,
        rgb=np.zeros((6, 8, 3), dtype=np.uint8),
        depth=np.ones((6, 8), dtype=np.float32),
        segmentation=np.full((6, 8), -1, dtype=np.int32),
        intrinsics=INTR,
        position=position,
        yaw=0.0,
    )


def _single(**fields: object) -> str:
    base: dict[str, object] = {
        "camera": "front",
        "t": 10.0,
        "prompt": "umbrella",
        "confidence": 0.8,
        "centre_xyz": [4.0, 5.0, 0.5],
    }
    return json.dumps({**base, **fields})


def test_single_form_with_defaults_computed_on_the_frame() -> None:
    [item] = parse_detections(_single())
    assert (item.camera, item.t, item.prompt, item.confidence) == ("front", 10.0, "umbrella", 0.8)
    d = item.on_frame(_frame(10.0), "umbrella")
    # From the camera at (1, 1, 0.5) to (4, 5, 0.5): 3-4-5.
    assert d.distance_m == pytest.approx(5.0)
    assert d.region.bearing_rad == pytest.approx(math.atan2(4.0, 3.0))
    assert (d.region.sigma_rad, d.region.alpha) == (0.1, 0.8)
    assert d.bbox == (0, 0, 6, 8) and d.pixel_count == 48  # the whole image
    assert (d.camera, d.t, d.caption, d.attributes) == ("front", 10.0, "", {})


def test_batch_form_with_every_optional_field_and_per_detection_overrides() -> None:
    message = {
        "camera": "front",
        "t": 3.0,
        "detections": [
            {
                "label": "umbrella",
                "confidence": 0.6,
                "centre_xyz": [1.0, 2.0, 0.3],
                "bearing_rad": 0.5,
                "distance_m": 2.2,
                "sigma_rad": 0.2,
                "bbox": [1, 2, 4, 6],
                "pixel_count": 9,
                "caption": "navy umbrella",
                "attributes": {"color": "navy"},
            },
            {"camera": "left", "t": 3.5, "prompt": "cane", "confidence": 0.3, "centre_xyz": [0, 0, 0]},
        ],
    }
    first, second = parse_detections(json.dumps(message))
    assert first.prompt == first.label == "umbrella"  # the label stands in for the prompt
    d = first.on_frame(_frame(3.0), "Umbrella")
    assert d.prompt == "Umbrella" and (d.region.bearing_rad, d.distance_m, d.region.sigma_rad) == (
        0.5,
        2.2,
        0.2,
    )
    assert (d.bbox, d.pixel_count, d.caption, d.attributes) == (
        (1, 2, 4, 6),
        9,
        "navy umbrella",
        {"color": "navy"},
    )
    assert (second.camera, second.t) == ("left", 3.5)


@pytest.mark.parametrize(
    ("text", "error"),
    [
        ("not json", "not JSON"),
        ("[1, 2]", "expected a JSON object"),
        (_single(camera=None), "camera: required"),
        (_single(prompt=None), "prompt: required"),
        (_single(confidence=1.4), "confidence: must be in 0..1, got 1.4"),
        (_single(confidence="high"), "confidence: expected a finite number"),
        (_single(centre_xyz=[1, 2]), "centre_xyz: expected a list of 3 numbers"),
        (_single(t=True), "t: expected a finite number"),
        (_single(bbox=[3, 0, 1, 4]), "bbox: need row1 > row0"),
        (_single(attributes={"color": 3}), "attributes: expected an object of strings"),
        (_single(sigma_rad=0), "sigma_rad: must be > 0"),
        (
            json.dumps({"camera": "front", "t": 1, "detections": [{"prompt": "x"}]}),
            "detections[0].confidence",
        ),
        (json.dumps({"detections": {}}), "detections: expected a list"),
    ],
)
def test_malformed_messages_name_the_field(text: str, error: str) -> None:
    with pytest.raises(DetectionMessageError) as info:
        parse_detections(text)
    assert error in str(info.value)


def test_detections_land_on_the_next_frame_of_their_camera() -> None:
    detector = TopicDetector(max_age_s=2.0, match_tolerance_s=0.05)
    assert detector.receive(_single(t=10.0)) == 1
    detector.receive(_single(t=10.02, prompt="walking cane"))  # within the stamp tolerance of 10.0
    detector.receive(_single(t=10.5))  # belongs to a later frame
    detector.receive(_single(camera="left", t=10.0))
    assert detector.detect(_frame(9.0), ["umbrella", "walking cane"]) == []  # older frame: nothing yet
    found = detector.detect(_frame(10.0), ["umbrella", "walking cane"])
    assert sorted(d.prompt for d in found) == ["umbrella", "walking cane"]
    assert all(d.t == 10.0 and d.camera == "front" for d in found)
    [later] = detector.detect(_frame(10.5), ["umbrella"])
    assert later.t == 10.5
    [left] = detector.detect(_frame(11.0, name="left"), ["umbrella"])  # a lagging detector still lands
    assert left.camera == "left"
    assert (detector.received, detector.delivered, detector.dropped) == (4, 4, 0)


def test_old_detections_and_unknown_prompts_are_dropped() -> None:
    detector = TopicDetector(max_age_s=1.0)
    detector.receive(_single(t=5.0))  # 3 s before the frame: stale
    detector.receive(_single(t=7.5, prompt="UMBRELLA "))  # matches the prompt case-insensitively
    detector.receive(_single(t=7.6, prompt="sofa"))  # not asked for
    [d] = detector.detect(_frame(8.0), ["umbrella"])
    assert d.prompt == "umbrella"
    assert detector.dropped == 2
    detector.receive(_single(t=8.5))
    detector.clear()
    assert detector.detect(_frame(9.0), ["umbrella"]) == []


def test_detections_message_round_trips_through_the_schema() -> None:
    detection = Detection(
        prompt="umbrella",
        confidence=0.7,
        bbox=(1, 1, 3, 5),
        pixel_count=7,
        centre_xyz=(2.0, 3.0, 0.4),
        distance_m=1.9,
        region=DetectionRegion(bearing_rad=0.3, sigma_rad=0.1, alpha=0.7),
        camera="front",
        t=4.0,
        caption="navy umbrella",
        attributes={"color": "navy"},
    )
    [item] = parse_detections(detections_message("front", 4.0, [detection]))
    assert item.on_frame(_frame(4.0), "umbrella") == detection
