"""Object-centric image memory (paper 3.1.1): the best view of each object node.

For every object node the memory keeps one view: the full camera frame, a crop around the
detection box, the robot pose and the detection score. A view is replaced only by a better
(strictly higher-scoring) one. Pixels held in memory are bounded by a view count and a byte
budget; when either is exceeded, the lowest-value views give their pixels up first: views of
rejected or obsolete objects, then candidates, then verified and reported ones, each by
increasing score, oldest first.

When a run folder is given, every accepted view is written there at once as
``images/<node>_best.png`` (full frame) and ``images/<node>_crop.png`` (written to a temporary
file and renamed, so a reader never sees half a file). A view whose pixels are evicted then stays
available from its files; without a folder an evicted view is forgotten.

Images are ``(H, W, 3)`` uint8 RGB, row 0 at the top; boxes are pixel ``(row0, col0, row1, col1)``,
end-exclusive; poses are in the map frame (metres, radians).
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import numpy.typing as npt

from memory.scene_graph import ImageIdFn
from memory.types import CameraFrame, Pose2D
from skills.perception import Detection

logger = logging.getLogger(__name__)

RgbImage = npt.NDArray[np.uint8]

IMAGES_SUBDIR = "images"
# Rank of a view in the eviction order per object status: low ranks give their pixels up first.
_STATUS_RANK = {"rejected": 0, "obsolete": 0, "candidate": 1, "verified": 2, "reported": 2}


class ImageMemoryError(RuntimeError):
    """An image that cannot be stored or read back (bad array, unwritable or missing file)."""


@dataclass(frozen=True, eq=False)
class ImageView:
    """The best view of one object node.

    Attributes:
        node_id: the scene-graph object node.
        image_id: the id the scene graph stores (``<node>_best``).
        score: detection score of the view, 0..1.
        pose: robot pose when it was taken, map frame.
        camera: camera name.
        t: capture time, seconds.
        bbox: detection box in ``full``, pixels ``(row0, col0, row1, col1)``, end-exclusive.
        full: the full frame, or None when its pixels are not held in memory.
        crop: the crop around ``bbox``, or None when not held in memory.
        full_path: the written full-frame file, or None.
        crop_path: the written crop file, or None.
    """

    node_id: str
    image_id: str
    score: float
    pose: Pose2D
    camera: str
    t: float
    bbox: tuple[int, int, int, int]
    full: RgbImage | None = None
    crop: RgbImage | None = None
    full_path: str | None = None
    crop_path: str | None = None

    @property
    def nbytes(self) -> int:
        """Bytes of pixels held in memory."""
        return sum(a.nbytes for a in (self.full, self.crop) if a is not None)

    @property
    def in_memory(self) -> bool:
        """Whether the pixels are held in memory."""
        return self.full is not None

    def metadata(self) -> dict[str, Any]:
        """Everything but the pixels and the file paths, as plain JSON types."""
        return {
            "node_id": self.node_id,
            "image_id": self.image_id,
            "score": self.score,
            "pose": [self.pose.x, self.pose.y, self.pose.yaw],
            "camera": self.camera,
            "t": self.t,
            "bbox": list(self.bbox),
        }


class ImageMemory:
    """Best view per object node, bounded in memory, optionally mirrored into a run folder.

    Args:
        root_dir: run folder to write ``images/`` into, or None to keep views in memory only.
        max_images: most views whose pixels are held in memory (>= 1).
        max_bytes: most bytes of pixels held in memory (>= 1).
        crop_margin: the crop extends the box by this fraction of its size on every side.
    """

    def __init__(
        self,
        root_dir: str | Path | None = None,
        max_images: int = 64,
        max_bytes: int = 256 * 1024 * 1024,
        *,
        crop_margin: float = 0.15,
    ) -> None:
        if max_images < 1:
            raise ValueError(f"max_images must be >= 1, got {max_images}")
        if max_bytes < 1:
            raise ValueError(f"max_bytes must be >= 1, got {max_bytes}")
        if crop_margin < 0.0:
            raise ValueError(f"crop_margin must be >= 0, got {crop_margin}")
        self.root_dir = Path(root_dir) if root_dir is not None else None
        self.max_images = int(max_images)
        self.max_bytes = int(max_bytes)
        self.crop_margin = float(crop_margin)
        self._views: dict[str, ImageView] = {}
        self._status: dict[str, str] = {}

    # ------------------------------------------------------------------ queries

    def __contains__(self, node_id: object) -> bool:
        return node_id in self._views

    def __len__(self) -> int:
        return len(self._views)

    def __iter__(self) -> Iterator[ImageView]:
        return iter(list(self._views.values()))

    @property
    def bytes_in_memory(self) -> int:
        """Bytes of pixels currently held."""
        return sum(view.nbytes for view in self._views.values())

    @property
    def images_in_memory(self) -> int:
        """Number of views whose pixels are held."""
        return sum(view.in_memory for view in self._views.values())

    def view(self, node_id: str) -> ImageView:
        """The stored view of ``node_id`` (pixels may be None when evicted; see :meth:`load`).

        Raises:
            KeyError: no view for that node.
        """
        return self._views[node_id]

    def load(self, node_id: str) -> ImageView:
        """The view of ``node_id`` with its pixels, read back from its files when evicted.

        Raises:
            KeyError: no view for that node.
            ImageMemoryError: the pixels are neither in memory nor readable from a file.
        """
        view = self._views[node_id]
        if view.in_memory:
            return view
        if view.full_path is None or view.crop_path is None:
            raise ImageMemoryError(f"view of {node_id} has no pixels in memory and no files")
        return replace(view, full=read_rgb(Path(view.full_path)), crop=read_rgb(Path(view.crop_path)))

    def image_path(self, node_id: str) -> str | None:
        """The full-frame file of ``node_id``'s view, or None (no view, or not written)."""
        view = self._views.get(node_id)
        return view.full_path if view is not None else None

    # ------------------------------------------------------------------ updates

    def offer(
        self,
        node_id: str,
        image: RgbImage | CameraFrame,
        bbox: tuple[int, int, int, int],
        pose: Pose2D,
        score: float,
        *,
        camera: str | None = None,
        t: float | None = None,
    ) -> str | None:
        """Offer a view of ``node_id``; it is kept only if better than the stored one.

        Args:
            node_id: the object node.
            image: the full ``(H, W, 3)`` uint8 RGB frame, or a :class:`CameraFrame`.
            bbox: the detection box, pixels ``(row0, col0, row1, col1)``, end-exclusive.
            pose: robot pose when the frame was taken, map frame.
            score: detection score, 0..1.
            camera: camera name (taken from the frame when one is given).
            t: capture time, seconds (taken from the frame when one is given).

        Returns:
            The image id of the node's view after the offer (the old one when not better), or
            None when no view of the node is available.

        Raises:
            ImageMemoryError: the image is not an ``(H, W, 3)`` uint8 array, the box is empty or
                outside it, or a file cannot be written.
        """
        if isinstance(image, CameraFrame):
            camera = image.name if camera is None else camera
            t = image.t if t is None else t
            pixels = image.rgb
        else:
            pixels = image
        current = self._views.get(node_id)
        if current is not None and not score > current.score:
            return current.image_id
        full = _checked_rgb(pixels)
        box = _checked_box(bbox, full.shape[0], full.shape[1])
        crop = self._crop(full, box)
        view = ImageView(
            node_id=node_id,
            image_id=f"{node_id}_best",
            score=float(score),
            pose=pose,
            camera=camera or "",
            t=float(t) if t is not None else 0.0,
            bbox=box,
            full=full.copy(),
            crop=crop,
        )
        if self.root_dir is not None:
            view = self._write(view, self.root_dir / IMAGES_SUBDIR)
        self._views[node_id] = view
        self._status.setdefault(node_id, "candidate")
        self._enforce_bounds()
        return self._views[node_id].image_id if node_id in self._views else None

    def id_fn(self, frames: Mapping[str, CameraFrame], pose: Pose2D) -> ImageIdFn:
        """An ``image_id_fn`` for :meth:`memory.scene_graph.SceneGraph.integrate`.

        Args:
            frames: the frames of the batch by camera name (a detection names its camera).
            pose: the robot pose of the batch.

        Returns:
            ``(node_id, detection) -> image id | None``: offers the detection's frame and box.
        """

        def offer_detection(node_id: str, detection: Detection) -> str | None:
            frame = frames.get(detection.camera)
            if frame is None:
                return None
            return self.offer(node_id, frame, detection.bbox, pose, float(detection.confidence))

        return offer_detection

    def set_status(self, node_id: str, status: str) -> None:
        """Tell the memory an object's status (``candidate``, ``verified``, ``rejected``, ``reported``,
        or ``obsolete`` for a node merged away): it orders eviction."""
        if status not in _STATUS_RANK:
            raise ValueError(f"unknown status {status!r}; expected one of {sorted(_STATUS_RANK)}")
        self._status[node_id] = status
        self._enforce_bounds()

    def discard(self, node_id: str) -> None:
        """Forget ``node_id``'s view (its files, if any, stay in the run folder)."""
        self._views.pop(node_id, None)
        self._status.pop(node_id, None)

    def restore(self, view: ImageView, status: str = "candidate") -> None:
        """Put back a view read from saved memory (used by :mod:`memory.persistence`)."""
        if status not in _STATUS_RANK:
            raise ValueError(f"unknown status {status!r}")
        self._views[view.node_id] = view
        self._status[view.node_id] = status
        self._enforce_bounds()

    def status(self, node_id: str) -> str:
        """The status last told for ``node_id`` (``candidate`` by default)."""
        return self._status.get(node_id, "candidate")

    # ------------------------------------------------------------------ internals

    def _crop(self, full: RgbImage, box: tuple[int, int, int, int]) -> RgbImage:
        r0, c0, r1, c1 = box
        dr = round((r1 - r0) * self.crop_margin)
        dc = round((c1 - c0) * self.crop_margin)
        h, w = full.shape[:2]
        crop: RgbImage = full[max(r0 - dr, 0) : min(r1 + dr, h), max(c0 - dc, 0) : min(c1 + dc, w)].copy()
        return crop

    def _write(self, view: ImageView, folder: Path) -> ImageView:
        assert view.full is not None and view.crop is not None
        folder.mkdir(parents=True, exist_ok=True)
        full_path = folder / f"{view.node_id}_best.png"
        crop_path = folder / f"{view.node_id}_crop.png"
        write_rgb(full_path, view.full)
        write_rgb(crop_path, view.crop)
        return replace(view, full_path=str(full_path), crop_path=str(crop_path))

    def _eviction_key(self, view: ImageView) -> tuple[int, float, float, str]:
        return (_STATUS_RANK[self._status.get(view.node_id, "candidate")], view.score, view.t, view.node_id)

    def _enforce_bounds(self) -> None:
        while self.images_in_memory > self.max_images or self.bytes_in_memory > self.max_bytes:
            held = [view for view in self._views.values() if view.in_memory]
            victim = min(held, key=self._eviction_key)
            if victim.full_path is not None and victim.crop_path is not None:
                self._views[victim.node_id] = replace(victim, full=None, crop=None)
            else:
                del self._views[victim.node_id]
            logger.debug("evicted the pixels of %s (score %.2f)", victim.node_id, victim.score)


def write_rgb(path: Path, image: RgbImage) -> None:
    """Write an RGB image as PNG atomically (temporary file, then rename).

    Raises:
        ImageMemoryError: OpenCV could not write the file.
    """
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    bgr = cv2.cvtColor(np.ascontiguousarray(image), cv2.COLOR_RGB2BGR)
    if not cv2.imwrite(str(tmp), bgr):
        raise ImageMemoryError(f"could not write {tmp}")
    os.replace(tmp, path)


def read_rgb(path: Path) -> RgbImage:
    """Read a PNG written by :func:`write_rgb` back as ``(H, W, 3)`` uint8 RGB.

    Raises:
        ImageMemoryError: missing or unreadable file.
    """
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise ImageMemoryError(f"could not read an image from {path}")
    rgb = np.ascontiguousarray(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), dtype=np.uint8)
    return rgb


def _checked_rgb(image: npt.ArrayLike) -> RgbImage:
    array = np.asarray(image)
    if array.ndim != 3 or array.shape[2] != 3 or array.dtype != np.uint8:
        raise ImageMemoryError(f"expected an (H, W, 3) uint8 RGB image, got {array.dtype} {array.shape}")
    if array.shape[0] == 0 or array.shape[1] == 0:
        raise ImageMemoryError("the image is empty")
    return array


def _checked_box(bbox: tuple[int, ...], height: int, width: int) -> tuple[int, int, int, int]:
    if len(bbox) != 4:
        raise ImageMemoryError(f"a box is (row0, col0, row1, col1), got {bbox}")
    r0, c0, r1, c1 = (int(v) for v in bbox)
    r0, c0 = max(r0, 0), max(c0, 0)
    r1, c1 = min(r1, height), min(c1, width)
    if r1 <= r0 or c1 <= c0:
        raise ImageMemoryError(f"box {bbox} is empty inside a {height}x{width} image")
    return (r0, c0, r1, c1)
