"""Detections from an external detector node: the ``/vlnav/detections`` JSON schema and the
``TopicDetector`` that hands them to the mission's Perceive leaf (no rclpy here).

A detector node (YOLO-World + FastSAM on a GPU machine, say) subscribes to the robot's cameras and
to the latched ``/vlnav/prompts`` (``std_msgs/String``, a JSON list of prompt texts), and for each
image publishes on ``/vlnav/detections`` (``std_msgs/String``) either one detection::

    {"camera": "front", "t": 12.35, "prompt": "umbrella", "confidence": 0.82,
     "centre_xyz": [6.48, 1.52, 0.45], "bearing_rad": 0.21,
     "caption": "navy umbrella (folding), about 0.90 m tall", "attributes": {"color": "navy"}}

or every detection of one image::

    {"camera": "front", "t": 12.35, "detections": [{"prompt": "umbrella", ...}, ...]}

Fields (units: metres, radians, seconds; map frame):

=================  ========  ===================================================================
field              required  meaning
=================  ========  ===================================================================
``camera``         yes       ``CameraParams.name`` of the image (``robot.cameras[i].name``)
``t``              yes       the image's ``header.stamp``, seconds of ROS time
``prompt``         yes [1]_  the prompt (one of ``/vlnav/prompts``) the detection answers
``label``          no        the detector's own class name (stands in for a missing ``prompt``)
``confidence``     yes       0..1
``centre_xyz``     yes       the object's 3-D centre in the map frame, metres
``bearing_rad``    no        map-frame bearing of the centre seen from the camera, radians
                             (default: computed from the camera's position at ``t``)
``distance_m``     no        camera-to-centre range, metres (default: computed likewise)
``sigma_rad``      no        angular uncertainty of the detection region, radians (default 0.1)
``bbox``           no        ``[row0, col0, row1, col1]`` pixel box, end-exclusive (default: the
                             whole image); the best-view crop
``pixel_count``    no        mask pixels (default: the box's area)
``caption``        no        a close-up description for the verifier
``attributes``     no        measured attributes, string to string (``{"color": "navy"}``)
=================  ========  ===================================================================

.. [1] ``prompt`` or ``label``. In the batch form ``camera`` and ``t`` may also sit on each
   detection (they override the batch's).

Matching. A detection is handed to Perceive with the next frame of its camera whose stamp is at
least its own ``t`` (minus ``match_tolerance_s``), so a detector that lags the cameras still lands
on a frame of the right camera; a detection older than ``max_age_s`` relative to that frame is
dropped, as is one whose prompt is not among the mission's current prompts (case-insensitive).
"""

from __future__ import annotations

import json
import logging
import math
import threading
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from memory.types import CameraFrame
from skills.perception import Detection, DetectionRegion

log = logging.getLogger(__name__)

DEFAULT_SIGMA_RAD = 0.1
# Queued detections kept at most (a detector far ahead of the mission cannot grow memory).
MAX_QUEUED = 2000


class DetectionMessageError(ValueError):
    """A ``/vlnav/detections`` message that does not follow the schema; says which field and why."""


@dataclass(frozen=True)
class ExternalDetection:
    """One detection as received, before it is attached to a camera frame.

    Attributes:
        camera: the camera's name.
        t: the image's stamp, seconds.
        prompt: the prompt it answers.
        confidence: 0..1.
        centre_xyz: map-frame centre, metres.
        label: the detector's class name (``""`` if none).
        bearing_rad: map-frame bearing from the camera, radians; ``None``: computed from the frame.
        distance_m: camera range, metres; ``None``: computed from the frame.
        sigma_rad: detection-region uncertainty, radians.
        bbox: pixel box ``(row0, col0, row1, col1)``, end-exclusive; ``None``: the whole image.
        pixel_count: mask pixels; ``None``: the box's area.
        caption: close-up description.
        attributes: measured attributes.
    """

    camera: str
    t: float
    prompt: str
    confidence: float
    centre_xyz: tuple[float, float, float]
    label: str = ""
    bearing_rad: float | None = None
    distance_m: float | None = None
    sigma_rad: float = DEFAULT_SIGMA_RAD
    bbox: tuple[int, int, int, int] | None = None
    pixel_count: int | None = None
    caption: str = ""
    attributes: dict[str, str] = field(default_factory=dict)

    def on_frame(self, frame: CameraFrame, prompt: str) -> Detection:
        """The ``skills.perception.Detection`` of this detection on ``frame``, answering ``prompt``."""
        cx, cy, cz = self.centre_xyz
        px, py, pz = frame.position
        bearing = self.bearing_rad if self.bearing_rad is not None else math.atan2(cy - py, cx - px)
        distance = (
            self.distance_m
            if self.distance_m is not None
            else math.sqrt((cx - px) ** 2 + (cy - py) ** 2 + (cz - pz) ** 2)
        )
        h, w = frame.rgb.shape[:2]
        bbox = self.bbox if self.bbox is not None else (0, 0, h, w)
        pixels = (
            self.pixel_count
            if self.pixel_count is not None
            else max(1, (bbox[2] - bbox[0]) * (bbox[3] - bbox[1]))
        )
        return Detection(
            prompt=prompt,
            confidence=self.confidence,
            bbox=bbox,
            pixel_count=pixels,
            centre_xyz=self.centre_xyz,
            distance_m=distance,
            region=DetectionRegion(bearing_rad=bearing, sigma_rad=self.sigma_rad, alpha=self.confidence),
            camera=frame.name,
            t=frame.t,
            caption=self.caption,
            attributes=dict(self.attributes),
        )


# ---------------------------------------------------------------------------- parsing


def parse_detections(text: str) -> list[ExternalDetection]:
    """Parse one ``/vlnav/detections`` message (single or batch form).

    Raises:
        DetectionMessageError: not JSON, or a field missing, of the wrong type or out of range
            (the message names it, e.g. ``detections[2].confidence: must be in 0..1, got 1.4``).
    """
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise DetectionMessageError(f"not JSON: {exc}") from exc
    if not isinstance(data, dict):
        raise DetectionMessageError(f"expected a JSON object, got {type(data).__name__}")
    if "detections" not in data:
        return [_detection(data, {}, "")]
    items = data["detections"]
    if not isinstance(items, list):
        raise DetectionMessageError("detections: expected a list")
    defaults = {k: data[k] for k in ("camera", "t") if k in data}
    return [_detection(item, defaults, f"detections[{i}].") for i, item in enumerate(items)]


def _detection(item: object, defaults: Mapping[str, Any], path: str) -> ExternalDetection:
    if not isinstance(item, dict):
        raise DetectionMessageError(f"{path or '<message>'}: expected a JSON object")
    data = {**defaults, **item}
    camera = _string(data, "camera", path, required=True)
    label = _string(data, "label", path)
    prompt = _string(data, "prompt", path) or label
    if not prompt:
        raise DetectionMessageError(f"{path}prompt: required (or label)")
    confidence = _number(data, "confidence", path)
    if not 0.0 <= confidence <= 1.0:
        raise DetectionMessageError(f"{path}confidence: must be in 0..1, got {confidence}")
    centre = _numbers(data, "centre_xyz", 3, path)
    bbox = None
    if data.get("bbox") is not None:
        r0, c0, r1, c1 = (int(v) for v in _numbers(data, "bbox", 4, path))
        if not (r1 > r0 and c1 > c0):
            raise DetectionMessageError(f"{path}bbox: need row1 > row0 and col1 > col0, got {data['bbox']}")
        bbox = (r0, c0, r1, c1)
    attributes = data.get("attributes", {})
    if not isinstance(attributes, dict) or not all(
        isinstance(k, str) and isinstance(v, str) for k, v in attributes.items()
    ):
        raise DetectionMessageError(f"{path}attributes: expected an object of strings")
    sigma = _number(data, "sigma_rad", path) if data.get("sigma_rad") is not None else DEFAULT_SIGMA_RAD
    if not sigma > 0:
        raise DetectionMessageError(f"{path}sigma_rad: must be > 0, got {sigma}")
    return ExternalDetection(
        camera=camera,
        t=_number(data, "t", path),
        prompt=prompt,
        confidence=confidence,
        centre_xyz=(centre[0], centre[1], centre[2]),
        label=label,
        bearing_rad=_number(data, "bearing_rad", path) if data.get("bearing_rad") is not None else None,
        distance_m=_number(data, "distance_m", path) if data.get("distance_m") is not None else None,
        sigma_rad=sigma,
        bbox=bbox,
        pixel_count=int(_number(data, "pixel_count", path)) if data.get("pixel_count") is not None else None,
        caption=_string(data, "caption", path),
        attributes=dict(attributes),
    )


def _string(data: Mapping[str, Any], key: str, path: str, required: bool = False) -> str:
    value = data.get(key)
    if value is None:
        if required:
            raise DetectionMessageError(f"{path}{key}: required")
        return ""
    if not isinstance(value, str) or (required and not value):
        raise DetectionMessageError(f"{path}{key}: expected a non-empty string, got {value!r}")
    return value


def _number(data: Mapping[str, Any], key: str, path: str) -> float:
    value = data.get(key)
    if value is None:
        raise DetectionMessageError(f"{path}{key}: required")
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise DetectionMessageError(f"{path}{key}: expected a finite number, got {value!r}")
    return float(value)


def _numbers(data: Mapping[str, Any], key: str, count: int, path: str) -> tuple[float, ...]:
    value = data.get(key)
    if value is None:
        raise DetectionMessageError(f"{path}{key}: required")
    if not isinstance(value, list) or len(value) != count:
        raise DetectionMessageError(f"{path}{key}: expected a list of {count} numbers, got {value!r}")
    return tuple(_number({key: v}, key, path) for v in value)


def detections_message(camera: str, t: float, detections: Sequence[Detection]) -> str:
    """The batch-form message for ``detections`` of one image (what a detector node publishes).

    ``skills.perception.Detection`` maps field for field; the prompt is each detection's prompt.
    """
    return json.dumps(
        {
            "camera": camera,
            "t": t,
            "detections": [
                {
                    "prompt": d.prompt,
                    "confidence": d.confidence,
                    "centre_xyz": list(d.centre_xyz),
                    "bearing_rad": d.region.bearing_rad,
                    "distance_m": d.distance_m,
                    "sigma_rad": d.region.sigma_rad,
                    "bbox": list(d.bbox),
                    "pixel_count": d.pixel_count,
                    "caption": d.caption,
                    "attributes": dict(d.attributes),
                }
                for d in detections
            ],
        }
    )


# ---------------------------------------------------------------------------- the detector


class TopicDetector:
    """A ``skills.perception.Detector`` fed by an external detector's messages (thread-safe).

    :meth:`receive` runs on the ROS executor thread, :meth:`detect` on the mission thread.

    Args:
        max_age_s: detections older than this relative to the frame they land on are dropped, seconds.
        match_tolerance_s: a detection stamped up to this much after a frame still lands on it, seconds.

    Attributes:
        received: detections received so far.
        delivered: detections handed to Perceive so far.
        dropped: detections dropped (too old, unknown prompt, queue full).
    """

    def __init__(self, max_age_s: float = 2.0, match_tolerance_s: float = 0.05) -> None:
        self.max_age_s = max_age_s
        self.match_tolerance_s = match_tolerance_s
        self._lock = threading.Lock()
        self._queue: deque[ExternalDetection] = deque()
        self.received = 0
        self.delivered = 0
        self.dropped = 0

    def receive(self, text: str) -> int:
        """Queue the detections of one message; returns how many.

        Raises:
            DetectionMessageError: the message does not follow the schema (nothing is queued).
        """
        items = parse_detections(text)
        with self._lock:
            for item in items:
                if len(self._queue) >= MAX_QUEUED:
                    self._queue.popleft()
                    self.dropped += 1
                self._queue.append(item)
            self.received += len(items)
        return len(items)

    def clear(self) -> None:
        """Forget every queued detection (a new mission starts)."""
        with self._lock:
            self._queue.clear()

    def detect(self, frame: CameraFrame, prompts: Sequence[str]) -> list[Detection]:
        """The queued detections of ``frame``'s camera up to its stamp, for any of ``prompts``."""
        wanted = {p.strip().lower(): p for p in prompts}
        due: list[ExternalDetection] = []
        with self._lock:
            kept: deque[ExternalDetection] = deque()
            for item in self._queue:
                if item.camera == frame.name and item.t <= frame.t + self.match_tolerance_s:
                    due.append(item)
                else:
                    kept.append(item)
            self._queue = kept
        found: list[Detection] = []
        dropped = 0
        for item in due:
            prompt = wanted.get(item.prompt.strip().lower())
            if prompt is None or frame.t - item.t > self.max_age_s:
                log.debug("dropping detection %r at t=%.2f (frame %.2f)", item.prompt, item.t, frame.t)
                dropped += 1
                continue
            found.append(item.on_frame(frame, prompt))
        with self._lock:
            self.delivered += len(found)
            self.dropped += dropped
        return found


__all__ = [
    "DetectionMessageError",
    "ExternalDetection",
    "TopicDetector",
    "detections_message",
    "parse_detections",
]
