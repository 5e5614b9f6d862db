"""The simulated open-vocabulary detector: segmentation buffer + text embeddings, seeded noise.

It stands in for YOLO-World + FastSAM (no vision weights can be installed here) and is the same
for every method. Per camera frame it finds the scene objects the segmentation buffer shows and
scores each against each prompt:

1. **Fine similarity** ``s_fine``: cosine similarity between the prompt and the object's label,
   or its description (colour name, label, attributes) when that is closer.
2. **Category similarity** ``s_cat``: far away only the coarse shape category is discernible.
   The prompt is mapped to the category of ``DetectorParams.categories`` whose prototype (the
   mean embedding of a few common members) is nearest; an object then scores by how *typical* a
   member of that category it looks: ``s_cat = far_similarity + cos(proto, label) -
   cos(proto, prompt)``. The prompt's own referent thus scores ``far_similarity`` far away, and
   a more typical member (sneakers for "rain boots": footwear) scores higher.
3. The two are blended by distance, ``s = (1 - w) s_fine + w s_cat`` with ``w`` rising linearly
   from 0 at ``fine_range_m`` to 1 at ``category_range_m``, and calibrated by a logistic
   (the exact label scores about 0.9, an unrelated object about 0), with seeded Gaussian noise
   added to the logit.
4. The calibrated score is degraded by distance, by the angle off the optical axis and by the
   mask's pixel area. Detections under ``min_confidence`` are not reported.

``centre_xyz`` back-projects the mask's median pixel at the mask's median depth
(``skills.perception_backends.mask_geometry``); the detection region is the bearing of that
centre with sigma 0.1 and alpha = confidence (eq. 3). Close up (within ``caption_range_m`` and
with enough pixels) a caption is filled: the colour measured from the rendered pixels, the
label, the attributes and the height measured from depth. ``docs/perception.md`` documents the
model, its parameters and the measured crossovers.

Frames: map frame (metres, z up, yaw CCW from +x); image pixels ``(row, col)`` with row 0 at the
top; the camera convention of ``sim.sensors`` (pixel ``(u, v)`` = (col, row) has the ray
``((u - cx) / fx, (v - cy) / fy, 1)`` with x right, y down, z along the optical axis).
"""

from __future__ import annotations

import hashlib
import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from memory.types import CameraFrame
from sim.scenes import RGB, SceneObject, css_color
from skills.embeddings import Embedder
from skills.perception import Detection, DetectionRegion
from skills.perception_backends import NoDepth, back_project, mask_geometry

_log = logging.getLogger(__name__)

Category = tuple[str, tuple[str, ...]]

DEFAULT_CATEGORIES: tuple[Category, ...] = (
    ("footwear", ("shoes", "sneakers", "boots", "sandals")),
    ("outerwear", ("jacket", "coat", "hoodie", "parka")),
    ("clothing", ("shirt", "dress", "trousers", "sweater")),
    ("neckwear", ("scarf", "tie", "necktie")),
    ("headwear", ("hat", "cap", "helmet")),
    ("stick", ("stick", "cane", "pole", "broom")),
    ("hand tool", ("hammer", "screwdriver", "wrench", "pliers")),
    ("measuring tool", ("ruler", "tape measure", "level")),
    ("box", ("box", "case", "crate")),
    ("bottle", ("bottle", "flask", "can", "canister")),
    ("bin", ("trash can", "bin", "bucket", "basket")),
    ("tableware", ("cup", "mug", "bowl", "plate")),
    ("electronics", ("phone", "remote control", "laptop", "television")),
    ("book", ("book", "magazine", "notebook")),
    ("plant", ("plant", "flower", "vase")),
    ("toy", ("toy", "teddy bear", "ball")),
    ("bag", ("bag", "backpack", "suitcase")),
    ("kitchen appliance", ("kettle", "toaster", "microwave")),
    ("cable", ("cable", "cord", "rope")),
    ("linen", ("towel", "blanket", "pillow")),
)
"""Coarse shape categories with a few common members each (the members' mean embedding is the
category prototype). Chosen once as generic, frequent object classes, not per scene."""

COLOR_PALETTE: dict[str, RGB] = {
    name: css_color(name)
    for name in (
        "black", "gray", "white", "red", "maroon", "orange", "yellow", "olive", "green", "lime",
        "teal", "cyan", "navy", "purple", "magenta", "pink", "brown", "tan", "silver",
    )
} | {"blue": (0.2, 0.35, 0.9)}
"""Colour names a caption may use, with their RGB in 0..1 (a few well-separated CSS names; "blue"
sits between CSS blue and royalblue so that both read as blue). "silver" is the light neutral
between gray and white: without it a light or mid grey (silver, darkgray, 0.66-0.75) was nearer
tan than either neutral and a silver bottle was captioned tan. No gold: under the renderer's
shading it is indistinguishable from yellow."""


@dataclass(frozen=True)
class DetectorParams:
    """Parameters of the simulated detector (one set for every method).

    Attributes:
        logistic_slope: slope of the calibration logistic, per unit of cosine similarity.
        logistic_midpoint: cosine similarity that calibrates to confidence 0.5 (unitless); with
            the slope, 1.0 (the exact label) maps to about 0.9.
        fine_range_m: up to this distance the object is fully resolved (blend weight 0), metres.
        category_range_m: from this distance on only its category is discernible (weight 1), metres.
        far_similarity: category similarity of the prompt's own referent (unitless cosine).
        min_category_fit: a prompt less similar than this to every category prototype is its own
            prototype (unitless cosine).
        categories: ``(name, members)`` coarse shape categories; see ``DEFAULT_CATEGORIES``.
        noise_sigma: standard deviation of the Gaussian noise added to the calibrated logit (logits).
        range_decay_m: confidence falls as ``exp(-distance / range_decay_m)``, metres.
        max_range_m: nothing farther than this from the camera is detected, metres.
        off_axis_loss: fraction of the confidence lost at the edge of the horizontal field of
            view, falling off quadratically with the angle off the optical axis (unitless).
        area_scale_px: confidence grows as ``1 - exp(-pixels / area_scale_px)``, pixels.
        min_pixels: masks smaller than this are not detected, pixels.
        min_confidence: detections under this confidence are not reported (0..1).
        region_sigma_rad: angular uncertainty of every detection region (eq. 3's sigma_k), radians.
        caption_range_m: captions are given only this close, metres.
        caption_min_pixels: ... and only for masks at least this large, pixels.
        face_shading: the fraction of its colour the renderer draws an object's sides with
            (ambient plus diffuse light; the tiny renderer gives 0.6 to 0.93), unitless.
    """

    logistic_slope: float = 10.0
    logistic_midpoint: float = 0.78
    fine_range_m: float = 1.0
    category_range_m: float = 5.0
    far_similarity: float = 0.76
    min_category_fit: float = 0.3
    categories: tuple[Category, ...] = DEFAULT_CATEGORIES
    noise_sigma: float = 0.4
    range_decay_m: float = 30.0
    max_range_m: float = 15.0
    off_axis_loss: float = 0.3
    area_scale_px: float = 2.0
    min_pixels: int = 2
    min_confidence: float = 0.05
    region_sigma_rad: float = 0.1
    caption_range_m: float = 2.5
    caption_min_pixels: int = 30
    face_shading: float = 0.7

    def __post_init__(self) -> None:
        if not 0.0 <= self.fine_range_m < self.category_range_m:
            raise ValueError("need 0 <= fine_range_m < category_range_m")
        if self.logistic_slope <= 0 or self.range_decay_m <= 0 or self.area_scale_px <= 0:
            raise ValueError("logistic_slope, range_decay_m and area_scale_px must be > 0")
        if not 0.0 <= self.off_axis_loss <= 1.0 or not 0.0 <= self.min_confidence <= 1.0:
            raise ValueError("off_axis_loss and min_confidence must be in 0..1")
        if self.noise_sigma < 0 or self.min_pixels < 1 or not 0.0 < self.face_shading <= 1.0:
            raise ValueError("need noise_sigma >= 0, min_pixels >= 1 and 0 < face_shading <= 1")
        if not self.categories or any(not members for _, members in self.categories):
            raise ValueError("every category needs at least one member")


@dataclass(frozen=True)
class PromptTerms:
    """The similarity terms of one prompt against every object (arrays indexed like ``objects``).

    Attributes:
        prompt: the prompt text.
        category: the category the prompt was mapped to, or ``""`` when it is its own prototype.
        fine: ``(N,)`` fine similarity per object (unitless cosine).
        category_similarity: ``(N,)`` far-away category similarity per object (unitless).
    """

    prompt: str
    category: str
    fine: npt.NDArray[np.float64]
    category_similarity: npt.NDArray[np.float64]


def object_description(obj: SceneObject) -> str:
    """The text an object is described by: colour name, label, attributes ("yellow rain boots, rubber")."""
    color = obj.color_name or nearest_color_name(obj.color)
    return ", ".join([f"{color} {obj.label}", *obj.attributes])


def nearest_color_name(rgb: RGB | npt.NDArray[np.float64]) -> str:
    """The ``COLOR_PALETTE`` name nearest (Euclidean, RGB 0..1) to ``rgb``."""
    colour = np.asarray(rgb, dtype=np.float64)
    return min(COLOR_PALETTE, key=lambda name: float(np.sum((np.asarray(COLOR_PALETTE[name]) - colour) ** 2)))


def measure_color_name(pixels: npt.NDArray[np.uint8], face_shading: float) -> str:
    """The colour name of rendered pixels: their median, undone of shading, nearest in the palette.

    Args:
        pixels: ``(N, 3)`` uint8 RGB of one object's mask.
        face_shading: the fraction of an object's colour its sides are drawn with (0..1].
    """
    median = np.median(pixels.reshape(-1, 3).astype(np.float64), axis=0) / 255.0
    return nearest_color_name(np.clip(median / face_shading, 0.0, 1.0))


class SimulatedDetector:
    """Open-vocabulary detection over simulator camera frames (``skills.perception.Detector``).

    Args:
        objects: the scene's objects, indexed as the frames' segmentation buffers index them.
        embedder: text embeddings (``skills.embeddings.shared_embedder()`` in runs; a
            ``HashingEmbedder`` in fast tests).
        params: the model's parameters.
        seed: seeds the noise; a detection's noise depends only on (seed, object id, camera,
            frame time, prompt), so a run is deterministic.
    """

    def __init__(
        self,
        objects: Sequence[SceneObject],
        embedder: Embedder,
        params: DetectorParams | None = None,
        seed: int = 0,
    ) -> None:
        self.objects = tuple(objects)
        self.embedder = embedder
        self.params = params or DetectorParams()
        self.seed = seed
        self.descriptions = tuple(object_description(obj) for obj in self.objects)
        self._labels = embedder.embed([obj.label for obj in self.objects])
        self._descriptions = embedder.embed(list(self.descriptions))
        self._category_names = tuple(name for name, _ in self.params.categories)
        prototypes = [embedder.embed(list(members)).mean(axis=0) for _, members in self.params.categories]
        stacked = np.stack(prototypes) if prototypes else np.zeros((0, embedder.dim), dtype=np.float32)
        self._prototypes = stacked / np.maximum(np.linalg.norm(stacked, axis=1, keepdims=True), 1e-12)
        self._terms: dict[str, PromptTerms] = {}

    # ------------------------------------------------------------------ the score model
    def prompt_terms(self, prompt: str) -> PromptTerms:
        """The fine and category similarities of ``prompt`` against every object (cached)."""
        cached = self._terms.get(prompt)
        if cached is not None:
            return cached
        p = self.params
        query = self.embedder.embed([prompt])[0].astype(np.float64)
        if len(self.objects):
            fine = np.maximum(self._labels @ query, self._descriptions @ query).astype(np.float64)
        else:
            fine = np.zeros(0)
        fits = self._prototypes @ query
        best = int(np.argmax(fits)) if len(fits) else -1
        if best >= 0 and fits[best] >= p.min_category_fit:
            prototype, category = self._prototypes[best].astype(np.float64), self._category_names[best]
        else:
            prototype, category = query, ""  # no category fits: far away it just fades
        typicality = (self._labels @ prototype).astype(np.float64)
        category_similarity = p.far_similarity + typicality - float(prototype @ query)
        terms = PromptTerms(prompt, category, fine, category_similarity)
        self._terms[prompt] = terms
        return terms

    def blend_weight(self, distance_m: float) -> float:
        """Weight of the category similarity at ``distance_m`` metres: 0 close up, 1 far away."""
        p = self.params
        return float(np.clip((distance_m - p.fine_range_m) / (p.category_range_m - p.fine_range_m), 0.0, 1.0))

    def confidence(
        self,
        prompt: str,
        index: int,
        distance_m: float,
        off_axis_rad: float,
        pixel_count: int,
        hfov_rad: float,
        noise: float = 0.0,
    ) -> float:
        """The model's confidence (0..1) that object ``index`` answers ``prompt``.

        Args:
            prompt: the prompt text.
            index: the object's index in ``objects``.
            distance_m: camera-to-object range, metres.
            off_axis_rad: angle between the optical axis and the ray to the object, radians.
            pixel_count: pixels of the object's mask.
            hfov_rad: the camera's horizontal field of view, radians.
            noise: a standard-normal draw; scaled by ``noise_sigma`` and added to the logit.
        """
        p = self.params
        if distance_m > p.max_range_m or pixel_count < p.min_pixels:
            return 0.0
        terms = self.prompt_terms(prompt)
        w = self.blend_weight(distance_m)
        similarity = (1.0 - w) * terms.fine[index] + w * terms.category_similarity[index]
        logit = p.logistic_slope * (similarity - p.logistic_midpoint) + p.noise_sigma * noise
        calibrated = 1.0 / (1.0 + math.exp(-logit))
        edge = min(abs(off_axis_rad) / max(0.5 * hfov_rad, 1e-9), 1.0)
        view = 1.0 - p.off_axis_loss * edge**2
        area = 1.0 - math.exp(-pixel_count / p.area_scale_px)
        reach = math.exp(-distance_m / p.range_decay_m)
        return float(np.clip(calibrated * view * area * reach, 0.0, 1.0))

    def noise(self, obj: SceneObject, camera: str, t: float, prompt: str) -> float:
        """The standard-normal noise draw of one detection, a pure function of its key."""
        key = f"{self.seed}|{obj.id}|{camera}|{t!r}|{prompt}".encode()
        digest = hashlib.blake2b(key, digest_size=16).digest()
        u1 = (int.from_bytes(digest[:8], "little") + 1) / 2.0**64  # in (0, 1]: log stays finite
        u2 = int.from_bytes(digest[8:], "little") / 2.0**64
        return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)  # Box-Muller

    # ------------------------------------------------------------------ the Detector protocol
    def detect(self, frame: CameraFrame, prompts: Sequence[str]) -> list[Detection]:
        """Every detection in ``frame`` for any of ``prompts``, object by object (may be empty).

        Raises:
            ValueError: the segmentation buffer names an object index outside ``objects``.
        """
        if not prompts:
            return []
        seg = frame.segmentation
        flat = np.flatnonzero(seg.ravel() >= 0)
        if flat.size == 0:
            return []
        ids = seg.ravel()[flat]
        if int(ids.max()) >= len(self.objects):
            known = len(self.objects)
            raise ValueError(f"segmentation names object {int(ids.max())}, but only {known} are known")
        order = np.argsort(ids, kind="stable")
        flat, ids = flat[order], ids[order]
        starts = np.flatnonzero(np.r_[True, ids[1:] != ids[:-1]])
        detections: list[Detection] = []
        for start, stop in zip(starts, [*starts[1:], len(ids)], strict=True):
            index = int(ids[start])
            rows, cols = np.divmod(flat[start:stop], seg.shape[1])
            detections.extend(self._detect_object(frame, index, rows, cols, prompts))
        return detections

    def _detect_object(
        self,
        frame: CameraFrame,
        index: int,
        rows: npt.NDArray[np.int64],
        cols: npt.NDArray[np.int64],
        prompts: Sequence[str],
    ) -> list[Detection]:
        p = self.params
        try:
            geometry = mask_geometry(frame, rows, cols)
        except NoDepth:
            return []
        if geometry.pixel_count < p.min_pixels or geometry.distance_m > p.max_range_m:
            return []
        valid = np.isfinite(frame.depth[rows, cols]) & (frame.depth[rows, cols] > 0)
        rows, cols = rows[valid], cols[valid]
        caption, attributes = self._caption(frame, index, rows, cols, geometry.distance_m)
        obj = self.objects[index]
        found: list[Detection] = []
        for prompt in prompts:
            confidence = self.confidence(
                prompt, index, geometry.distance_m, geometry.off_axis_rad, geometry.pixel_count,
                frame.intrinsics.hfov, noise=self.noise(obj, frame.name, frame.t, prompt),
            )
            if confidence < p.min_confidence:
                continue
            found.append(
                Detection(
                    prompt=prompt,
                    confidence=confidence,
                    bbox=geometry.bbox,
                    pixel_count=geometry.pixel_count,
                    centre_xyz=geometry.centre_xyz,
                    distance_m=geometry.distance_m,
                    region=DetectionRegion(
                        bearing_rad=geometry.bearing_rad, sigma_rad=p.region_sigma_rad, alpha=confidence
                    ),
                    camera=frame.name,
                    t=frame.t,
                    caption=caption,
                    attributes=dict(attributes),
                )
            )
        return found

    def _caption(
        self,
        frame: CameraFrame,
        index: int,
        rows: npt.NDArray[np.int64],
        cols: npt.NDArray[np.int64],
        distance: float,
    ) -> tuple[str, dict[str, str]]:
        """The close-up caption and measured attributes, or ``("", {})`` when too far or too small."""
        p = self.params
        if distance > p.caption_range_m or len(rows) < p.caption_min_pixels:
            return "", {}
        obj = self.objects[index]
        color = measure_color_name(frame.rgb[rows, cols], p.face_shading)
        depth = frame.depth[rows, cols].astype(np.float64)
        z = back_project(frame, rows, cols, depth)[:, 2]
        # Pixel centres stop half a pixel short of the silhouette at either end.
        height = float(z.max() - z.min()) + float(np.median(depth)) / frame.intrinsics.fy
        described = f"{color} {obj.label}"
        if obj.attributes:
            described += f" ({', '.join(obj.attributes)})"
        caption = f"{described}, about {height:.2f} m tall"
        attributes = {"color": color, "height_m": f"{height:.2f}", "label": obj.label}
        if obj.attributes:
            attributes["attributes"] = ", ".join(obj.attributes)
        return caption, attributes
