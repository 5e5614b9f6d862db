"""The detector protocol and its result types: open-vocabulary detection on one camera frame.

A detector answers, for each prompt, which things in the image may be it. Frames: image pixels
(row 0 at the top, column 0 at the left); ``centre_xyz`` and ``bearing_rad`` in the map frame.
Implementations: ``sim.detector.SimulatedDetector`` (segmentation + text embeddings), and real
backends that load weights from a user-given path.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

from memory.types import CameraFrame


@dataclass(frozen=True)
class DetectionRegion:
    """One detection region of eq. (3): a direction within the robot's field of view.

    Attributes:
        bearing_rad: map-frame bearing of the region's centre as seen from the camera, radians.
            Eq. (3)'s mu_k is this bearing minus the robot heading at selection time.
        sigma_rad: angular uncertainty sigma_k, radians (the paper fixes 0.1).
        alpha: confidence weight alpha_k in 0..1.
    """

    bearing_rad: float
    sigma_rad: float
    alpha: float


@dataclass(frozen=True)
class Detection:
    """One thing in one frame that may answer one prompt.

    Attributes:
        prompt: the prompt text this detection answers.
        confidence: 0..1, how well it matches the prompt.
        bbox: pixel box ``(row0, col0, row1, col1)``, end-exclusive.
        pixel_count: number of pixels of its mask.
        centre_xyz: estimated 3-D centre in the map frame from depth, metres.
        distance_m: range from the camera to ``centre_xyz``, metres.
        region: the detection region for the VL score.
        camera: name of the camera that saw it.
        t: capture time, seconds.
        caption: a short description of the close-up view when the detector can give one
            ("yellow rubber rain boots, about 0.4 m tall"); empty otherwise.
        attributes: measured attributes, e.g. ``{"color": "yellow", "height_m": "0.41"}``.
    """

    prompt: str
    confidence: float
    bbox: tuple[int, int, int, int]
    pixel_count: int
    centre_xyz: tuple[float, float, float]
    distance_m: float
    region: DetectionRegion
    camera: str
    t: float
    caption: str = ""
    attributes: dict[str, str] = field(default_factory=dict)


@runtime_checkable
class Detector(Protocol):
    """Open-vocabulary detection over one camera frame."""

    def detect(self, frame: CameraFrame, prompts: Sequence[str]) -> list[Detection]:
        """Every detection in ``frame`` for any of ``prompts`` (may be empty)."""
        ...
