from collections.abc import Sequence

import numpy as np

from memory.types import CameraFrame, CameraIntrinsics
from skills.perception import Detection, DetectionRegion, Detector


class _OneBox:
    """A minimal detector: one detection for the first prompt, always."""

    def detect(self, frame: CameraFrame, prompts: Sequence[str]) -> list[Detection]:
        region = DetectionRegion(bearing_rad=frame.yaw, sigma_rad=0.1, alpha=0.8)
        return [Detection(prompts[0], 0.8, (0, 0, 2, 2), 4, (1.0, 0.0, 0.2), 1.0, region, frame.name, frame.t)]


def test_a_class_with_detect_satisfies_the_protocol_and_results_are_plain_data() -> None:
    intr = CameraIntrinsics(width=4, height=4, fx=2.0, fy=2.0, cx=2.0, cy=2.0)
    frame = CameraFrame(
        "front", 1.5, np.zeros((4, 4, 3), np.uint8), np.ones((4, 4), np.float32), -np.ones((4, 4), np.int32),
        intr, (0.0, 0.0, 0.5), 0.3,
    )  # fmt: skip
    detector = _OneBox()
    assert isinstance(detector, Detector)
    (det,) = detector.detect(frame, ["umbrella"])
    assert det.prompt == "umbrella" and det.region.bearing_rad == 0.3 and det.caption == ""
    assert det.attributes == {}
    assert intr.hfov == np.pi / 2
