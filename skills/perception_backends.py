"""Real open-vocabulary perception backends (optional extras) and the geometry they share.

- ``YoloWorldDetector``: YOLO-World boxes through ``ultralytics`` (``pip install 'ultralytics>=8.1,<9'``).
- ``OpenClipScorer``: CLIP similarity of image sectors through ``open_clip``
  (``pip install 'open_clip_torch>=2.24,<4'``), the per-observation score VLFM-style methods use.

Neither package nor any weights are installed with vlnav: both classes load weights from a
path the user gives and raise ``BackendUnavailable`` naming the missing package or path.
Both also accept already loaded models (``from_model`` / ``from_encoders``), which is how the
tests drive them without the packages.

``mask_geometry`` turns a set of pixels into the map-frame facts a ``Detection`` carries; the
simulated detector uses it too. Frames: map frame (metres, z up, yaw CCW from +x); pixel
``(u, v)`` = (col, row) has the ray ``((u - cx) / fx, (v - cy) / fy, 1)`` in a camera frame with
x right, y down, z along the optical axis (OpenCV convention; ``sim.sensors`` renders to it).
"""

from __future__ import annotations

import importlib
import importlib.util
import itertools
import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from memory.types import CameraFrame
from skills.perception import Detection, DetectionRegion

_log = logging.getLogger(__name__)

ULTRALYTICS_PIP = "ultralytics>=8.1,<9"
OPEN_CLIP_PIP = "open_clip_torch>=2.24,<4"


class BackendUnavailable(RuntimeError):  # noqa: N818 - reads as the condition it reports
    """An optional backend cannot be used.

    Attributes:
        backend: the backend's name ("YOLO-World", "OpenCLIP").
        problems: what is missing, one sentence each (a package, a weights path).
    """

    def __init__(self, backend: str, problems: Sequence[str]) -> None:
        super().__init__(f"{backend} backend unavailable: " + "; ".join(problems))
        self.backend = backend
        self.problems = tuple(problems)


def _require(backend: str, module: str, pip_spec: str, weights_path: str | Path) -> tuple[Any, Path]:
    """Import ``module`` and check ``weights_path`` is a file; report every problem at once."""
    path = Path(weights_path).expanduser()
    problems: list[str] = []
    if not path.is_file():
        problems.append(f"weights file {str(path)!r} does not exist" if not path.exists() else
                        f"weights path {str(path)!r} is not a file")
    loaded: Any = None
    try:
        loaded = importlib.import_module(module)
    except ImportError as error:
        problems.append(f"Python package {module!r} is not installed ({error}); pip install '{pip_spec}'")
    if problems:
        raise BackendUnavailable(backend, problems)
    return loaded, path


# ------------------------------------------------------------------------------- geometry


@dataclass(frozen=True)
class MaskGeometry:
    """Where a set of pixels lies, from the frame's depth and camera pose.

    Attributes:
        bbox: ``(row0, col0, row1, col1)``, end-exclusive, pixels.
        pixel_count: pixels with a valid depth.
        centre_xyz: the median pixel back-projected at the median depth, map frame, metres.
        distance_m: range from the optical centre to ``centre_xyz``, metres.
        bearing_rad: map-frame bearing of ``centre_xyz`` from the optical centre, radians.
        off_axis_rad: angle between the optical axis and the ray to ``centre_xyz``, radians.
    """

    bbox: tuple[int, int, int, int]
    pixel_count: int
    centre_xyz: tuple[float, float, float]
    distance_m: float
    bearing_rad: float
    off_axis_rad: float


class NoDepth(ValueError):  # noqa: N818 - reads as the condition it reports
    """None of the pixels has a finite, positive depth, so they cannot be placed in the map."""


def pixel_rays(frame: CameraFrame, rows: npt.ArrayLike, cols: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """Map-frame rays of pixels ``(rows, cols)``, scaled to unit depth along the optical axis: ``(N, 3)``."""
    intr = frame.intrinsics
    x = (np.atleast_1d(np.asarray(cols, dtype=np.float64)) - intr.cx) / intr.fx
    y = (np.atleast_1d(np.asarray(rows, dtype=np.float64)) - intr.cy) / intr.fy
    cy, sy = math.cos(frame.yaw), math.sin(frame.yaw)
    cp, sp = math.cos(frame.pitch), math.sin(frame.pitch)
    forward = np.array([cp * cy, cp * sy, -sp])
    right = np.array([sy, -cy, 0.0])
    down = np.array([-sp * cy, -sp * sy, -cp])  # positive pitch tilts the image's "down" backwards
    rays: npt.NDArray[np.float64] = forward + x[:, None] * right + y[:, None] * down
    return rays


def back_project(
    frame: CameraFrame, rows: npt.ArrayLike, cols: npt.ArrayLike, depth: npt.ArrayLike
) -> npt.NDArray[np.float64]:
    """Map-frame points ``(N, 3)``, metres, of pixels ``(rows, cols)`` at optical-axis ``depth`` metres."""
    rays = pixel_rays(frame, rows, cols)
    depths = np.atleast_1d(np.asarray(depth, dtype=np.float64))
    points: npt.NDArray[np.float64] = np.asarray(frame.position, dtype=np.float64) + depths[:, None] * rays
    return points


def mask_geometry(frame: CameraFrame, rows: npt.ArrayLike, cols: npt.ArrayLike) -> MaskGeometry:
    """The bbox, size and map-frame centre of the pixels ``(rows, cols)`` (those with valid depth).

    Raises:
        NoDepth: no pixel has a finite, positive depth.
    """
    r = np.atleast_1d(np.asarray(rows, dtype=np.int64))
    c = np.atleast_1d(np.asarray(cols, dtype=np.int64))
    depth = frame.depth[r, c].astype(np.float64)
    valid = np.isfinite(depth) & (depth > 0.0)
    if not valid.any():
        raise NoDepth(f"none of {r.size} pixels of camera {frame.name!r} has a valid depth")
    r, c, depth = r[valid], c[valid], depth[valid]
    centre = back_project(frame, [np.median(r)], [np.median(c)], [np.median(depth)])[0]
    offset = centre - np.asarray(frame.position, dtype=np.float64)
    distance = float(np.linalg.norm(offset))
    axis = pixel_rays(frame, [frame.intrinsics.cy], [frame.intrinsics.cx])[0]  # unit: the optical axis
    cosine = float(offset @ axis) / max(distance, 1e-12)
    return MaskGeometry(
        bbox=(int(r.min()), int(c.min()), int(r.max()) + 1, int(c.max()) + 1),
        pixel_count=int(r.size),
        centre_xyz=(float(centre[0]), float(centre[1]), float(centre[2])),
        distance_m=distance,
        bearing_rad=math.atan2(float(offset[1]), float(offset[0])),
        off_axis_rad=math.acos(min(1.0, max(-1.0, cosine))),
    )


def _box_detection(
    frame: CameraFrame,
    prompt: str,
    confidence: float,
    box: tuple[int, int, int, int],
    sigma_rad: float,
) -> Detection | None:
    """A detection for a pixel box, placed by the depth of the box's central half (None: no depth)."""
    r0, c0, r1, c1 = box
    # The box includes background; its central half is mostly the object.
    qr, qc = (r1 - r0) // 4, (c1 - c0) // 4
    rr, cc = np.mgrid[r0 + qr : max(r1 - qr, r0 + qr + 1), c0 + qc : max(c1 - qc, c0 + qc + 1)]
    try:
        geometry = mask_geometry(frame, rr.ravel(), cc.ravel())
    except NoDepth:
        return None
    return Detection(
        prompt=prompt,
        confidence=confidence,
        bbox=box,
        pixel_count=(r1 - r0) * (c1 - c0),
        centre_xyz=geometry.centre_xyz,
        distance_m=geometry.distance_m,
        region=DetectionRegion(bearing_rad=geometry.bearing_rad, sigma_rad=sigma_rad, alpha=confidence),
        camera=frame.name,
        t=frame.t,
    )


def _as_array(value: Any) -> npt.NDArray[np.float64]:
    """A torch tensor or array-like as a float numpy array."""
    if hasattr(value, "detach"):
        value = value.detach().cpu().numpy()
    return np.asarray(value, dtype=np.float64)


# ------------------------------------------------------------------------------- YOLO-World


@dataclass(frozen=True)
class YoloWorldParams:
    """Parameters of ``YoloWorldDetector``.

    Attributes:
        min_confidence: boxes under this confidence are dropped (0..1).
        image_size_px: the network's input size, pixels (ultralytics ``imgsz``).
        device: torch device (``"cpu"``, ``"cuda:0"``; a name, no unit).
        region_sigma_rad: angular uncertainty of each detection region (eq. 3's sigma_k), radians.
    """

    min_confidence: float = 0.05
    image_size_px: int = 640
    device: str = "cpu"
    region_sigma_rad: float = 0.1


class YoloWorldDetector:
    """YOLO-World open-vocabulary boxes as ``Detection`` records (``skills.perception.Detector``).

    Boxes carry no mask, so ``pixel_count`` is the box area and the centre uses the median depth
    of the box's central half. No caption: a verifier needs a VLM for that.

    Args:
        weights_path: a YOLO-World checkpoint (e.g. ``yolov8s-worldv2.pt``) on disk.
        params: thresholds and device.

    Raises:
        BackendUnavailable: ``ultralytics`` is not installed or ``weights_path`` is not a file.
    """

    def __init__(self, weights_path: str | Path, params: YoloWorldParams | None = None) -> None:
        ultralytics, path = _require("YOLO-World", "ultralytics", ULTRALYTICS_PIP, weights_path)
        self._init(ultralytics.YOLOWorld(str(path)), params)
        _log.info("loaded YOLO-World from %s", path)

    @classmethod
    def from_model(cls, model: Any, params: YoloWorldParams | None = None) -> YoloWorldDetector:
        """Wrap an already loaded model (anything with ultralytics' ``set_classes`` and ``predict``)."""
        detector = cls.__new__(cls)
        detector._init(model, params)
        return detector

    def _init(self, model: Any, params: YoloWorldParams | None) -> None:
        self._model = model
        self.params = params or YoloWorldParams()
        self._classes: tuple[str, ...] = ()

    def detect(self, frame: CameraFrame, prompts: Sequence[str]) -> list[Detection]:
        """Every box in ``frame`` for any of ``prompts`` (may be empty)."""
        if not prompts:
            return []
        p = self.params
        if tuple(prompts) != self._classes:  # re-embedding the vocabulary costs a text forward pass
            self._model.set_classes(list(prompts))
            self._classes = tuple(prompts)
        bgr = np.ascontiguousarray(frame.rgb[:, :, ::-1])  # ultralytics reads numpy images as OpenCV BGR
        results = self._model.predict(
            bgr, conf=p.min_confidence, imgsz=p.image_size_px, device=p.device, verbose=False
        )
        h, w = frame.rgb.shape[:2]
        found: list[Detection] = []
        for result in results:
            boxes = result.boxes
            columns = (_as_array(boxes.xyxy), _as_array(boxes.conf), _as_array(boxes.cls))
            for xyxy, conf, cls in zip(*columns, strict=True):
                x0, y0, x1, y1 = (float(v) for v in xyxy)
                r0, c0 = max(0, math.floor(y0)), max(0, math.floor(x0))
                box = (r0, c0, min(h, math.ceil(y1)), min(w, math.ceil(x1)))
                if box[2] <= box[0] or box[3] <= box[1] or float(conf) < p.min_confidence:
                    continue
                detection = _box_detection(frame, prompts[int(cls)], float(conf), box, p.region_sigma_rad)
                if detection is not None:
                    found.append(detection)
        return found


# ------------------------------------------------------------------------------- OpenCLIP

ImageEncoder = Callable[[list[npt.NDArray[np.uint8]]], npt.NDArray[np.float64]]
"""RGB crops -> ``(N, D)`` unit image embeddings."""
TextEncoder = Callable[[list[str]], npt.NDArray[np.float64]]
"""Prompts -> ``(M, D)`` unit text embeddings."""


@dataclass(frozen=True)
class OpenClipParams:
    """Parameters of ``OpenClipScorer``.

    Attributes:
        model_name: the open_clip architecture the weights belong to (e.g. ``ViT-B-32``).
        sectors: the image is cut into this many equal vertical strips, each scored (count).
        logistic_slope: calibration slope, per unit of CLIP cosine similarity.
        logistic_midpoint: CLIP cosine that calibrates to confidence 0.5 (matching crops score
            about 0.3 and unrelated ones about 0.2 with CLIP ViT models), unitless.
        min_confidence: sector scores under this are not reported (0..1).
        device: torch device (a name, no unit).
        region_sigma_rad: angular uncertainty of each detection region, radians.
    """

    model_name: str = "ViT-B-32"
    sectors: int = 5
    logistic_slope: float = 40.0
    logistic_midpoint: float = 0.26
    min_confidence: float = 0.05
    device: str = "cpu"
    region_sigma_rad: float = 0.1


class OpenClipScorer:
    """CLIP similarity between prompts and vertical sectors of the image, as ``Detection`` records.

    Each sector whose calibrated similarity reaches ``min_confidence`` is one detection whose box
    is the sector; its centre is the sector's centre pixel column at the median depth of its
    middle rows. This is image-level evidence in a direction, not an object box.

    Args:
        weights_path: an open_clip checkpoint (``open_clip_pytorch_model.bin`` or ``.safetensors``).
        params: architecture, sectors, calibration and device.

    Raises:
        BackendUnavailable: ``open_clip`` is not installed or ``weights_path`` is not a file.
    """

    def __init__(self, weights_path: str | Path, params: OpenClipParams | None = None) -> None:
        params = params or OpenClipParams()
        open_clip, path = _require("OpenCLIP", "open_clip", OPEN_CLIP_PIP, weights_path)
        import torch
        from PIL import Image

        model, _, preprocess = open_clip.create_model_and_transforms(
            params.model_name, pretrained=str(path), device=params.device
        )
        model.eval()
        tokenizer = open_clip.get_tokenizer(params.model_name)

        def unit(features: Any) -> npt.NDArray[np.float64]:
            array = _as_array(features)
            return array / np.maximum(np.linalg.norm(array, axis=1, keepdims=True), 1e-12)

        def encode_images(crops: list[npt.NDArray[np.uint8]]) -> npt.NDArray[np.float64]:
            batch = torch.stack([preprocess(Image.fromarray(crop)) for crop in crops]).to(params.device)
            with torch.no_grad():
                return unit(model.encode_image(batch))

        def encode_texts(prompts: list[str]) -> npt.NDArray[np.float64]:
            with torch.no_grad():
                return unit(model.encode_text(tokenizer(prompts).to(params.device)))

        self._init(encode_images, encode_texts, params)
        _log.info("loaded OpenCLIP %s from %s", params.model_name, path)

    @classmethod
    def from_encoders(
        cls, encode_images: ImageEncoder, encode_texts: TextEncoder, params: OpenClipParams | None = None
    ) -> OpenClipScorer:
        """Wrap image and text encoders that return unit embeddings (another CLIP, or a fake)."""
        scorer = cls.__new__(cls)
        scorer._init(encode_images, encode_texts, params or OpenClipParams())
        return scorer

    def _init(self, encode_images: ImageEncoder, encode_texts: TextEncoder, params: OpenClipParams) -> None:
        if params.sectors < 1:
            raise ValueError(f"sectors must be >= 1, got {params.sectors}")
        self._encode_images = encode_images
        self._encode_texts = encode_texts
        self.params = params
        self._text_cache: dict[str, npt.NDArray[np.float64]] = {}

    def _texts(self, prompts: Sequence[str]) -> npt.NDArray[np.float64]:
        missing = [prompt for prompt in dict.fromkeys(prompts) if prompt not in self._text_cache]
        if missing:
            for prompt, vector in zip(missing, self._encode_texts(missing), strict=True):
                self._text_cache[prompt] = np.asarray(vector, dtype=np.float64)
        return np.stack([self._text_cache[prompt] for prompt in prompts])

    def detect(self, frame: CameraFrame, prompts: Sequence[str]) -> list[Detection]:
        """One detection per (sector, prompt) whose calibrated CLIP similarity is high enough."""
        if not prompts:
            return []
        p = self.params
        h, w = frame.rgb.shape[:2]
        edges = np.linspace(0, w, p.sectors + 1).round().astype(int)
        spans = [(int(a), int(b)) for a, b in itertools.pairwise(edges) if b > a]
        crops = [np.ascontiguousarray(frame.rgb[:, a:b]) for a, b in spans]
        similarity = np.asarray(self._encode_images(crops), dtype=np.float64) @ self._texts(prompts).T
        confidence = 1.0 / (1.0 + np.exp(-p.logistic_slope * (similarity - p.logistic_midpoint)))
        found: list[Detection] = []
        for s, (a, b) in enumerate(spans):
            for k, prompt in enumerate(prompts):
                score = float(confidence[s, k])
                if score < p.min_confidence:
                    continue
                detection = _box_detection(frame, prompt, score, (0, a, h, b), p.region_sigma_rad)
                if detection is not None:
                    found.append(detection)
        return found


def backend_available(module: str) -> bool:
    """Whether the optional package ``module`` ("ultralytics", "open_clip") can be imported."""
    return importlib.util.find_spec(module) is not None
