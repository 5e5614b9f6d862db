"""Save and load the unified memory, so a later mission starts from what an earlier one saw.

A memory folder (``vlnav run --memory DIR``) holds:

* ``manifest.json``: format name, version, and the SHA-256 and size of every other file;
  written last (via a temporary file and a rename), so a save cut short leaves a manifest whose
  checksums do not match rather than a half-valid folder;
* ``scene_graph.json``: :meth:`memory.scene_graph.SceneGraph.to_dict`;
* ``rooms.npz`` (optional): the room label image, its geometry and the region figures;
* ``grid.npz`` (optional): the occupancy state, log-odds, geometry and evidence parameters;
* ``images.json`` and ``images/<node>_best.png`` / ``images/<node>_crop.png`` (optional): the
  image memory's views, their metadata and the statuses that order eviction.

Loading only reads. Every file is checked against the manifest before it is parsed; a missing,
damaged, truncated or foreign file raises :class:`MemoryFormatError` naming the file and the
reason. Arrays are stored losslessly (``.npz`` without pickles, PNG for uint8 images) and JSON
floats round-trip exactly, so ``load_memory(save_memory(...))`` gives back equal memory.
"""

from __future__ import annotations

import hashlib
import io
import json
import logging
import os
import shutil
import zipfile
from collections.abc import Callable
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from memory.images import IMAGES_SUBDIR, ImageMemory, ImageView, write_rgb
from memory.occupancy import OccupancyGrid, OccupancyParams
from memory.rooms import RoomRegion, RoomSegmentation
from memory.scene_graph import LabelSimilarity, SceneGraph
from memory.types import Pose2D

logger = logging.getLogger(__name__)

FORMAT_NAME = "vlnav.memory"
FORMAT_VERSION = 1
MANIFEST = "manifest.json"
SCENE_GRAPH_FILE = "scene_graph.json"
ROOMS_FILE = "rooms.npz"
GRID_FILE = "grid.npz"
IMAGES_FILE = "images.json"


class MemoryFormatError(ValueError):
    """A memory folder that cannot be loaded: names the file and the reason."""

    def __init__(self, file: str | Path, reason: str) -> None:
        super().__init__(f"{file}: {reason}")
        self.file = str(file)
        self.reason = reason


@dataclass(frozen=True, eq=False)
class LoadedMemory:
    """What :func:`load_memory` gives back.

    Attributes:
        scene_graph: the scene graph (its room nodes refer to ``rooms``).
        rooms: the room segmentation, or None when none was saved.
        images: the image memory (views read lazily from the folder's files), or None.
        grid: the occupancy grid, or None when none was saved.
        manifest: the manifest as read.
    """

    scene_graph: SceneGraph
    rooms: RoomSegmentation | None
    images: ImageMemory | None
    grid: OccupancyGrid | None
    manifest: dict[str, Any]


def save_memory(
    directory: str | Path,
    scene_graph: SceneGraph,
    rooms: RoomSegmentation | None = None,
    image_memory: ImageMemory | None = None,
    grid: OccupancyGrid | None = None,
) -> Path:
    """Write the memory into ``directory`` (created if needed).

    Args:
        directory: the memory folder.
        scene_graph: the scene graph.
        rooms: the room segmentation its room nodes refer to (defaults to the graph's own).
        image_memory: the best views, or None.
        grid: the occupancy grid, or None.

    Returns:
        The manifest's path.

    Raises:
        OSError: a file could not be written.
        memory.images.ImageMemoryError: a view's pixels could not be read or written.
    """
    root = Path(directory)
    root.mkdir(parents=True, exist_ok=True)
    rooms = rooms if rooms is not None else scene_graph.segmentation
    written: list[str] = []
    _write_bytes(root / SCENE_GRAPH_FILE, scene_graph.to_json().encode("utf-8"))
    written.append(SCENE_GRAPH_FILE)
    if rooms is not None:
        _write_bytes(root / ROOMS_FILE, _rooms_npz(rooms))
        written.append(ROOMS_FILE)
    if grid is not None:
        _write_bytes(root / GRID_FILE, _grid_npz(grid))
        written.append(GRID_FILE)
    if image_memory is not None:
        written.extend(_save_images(root, image_memory))
    manifest = {
        "format": FORMAT_NAME,
        "version": FORMAT_VERSION,
        "files": {name: _file_record(root / name) for name in written},
    }
    _write_bytes(root / MANIFEST, json.dumps(manifest, indent=2, sort_keys=True).encode("utf-8"))
    logger.info("saved memory to %s (%d files)", root, len(written))
    return root / MANIFEST


def load_memory(
    directory: str | Path,
    *,
    similarity: LabelSimilarity | None = None,
    image_root: str | Path | None = None,
    max_images: int | None = None,
    max_bytes: int | None = None,
) -> LoadedMemory:
    """Read a memory folder written by :func:`save_memory`; nothing in it is changed.

    Args:
        directory: the memory folder.
        similarity: label similarity for the scene graph (functions are not saved).
        image_root: run folder the loaded image memory writes new views into (None: memory only).
        max_images: override the saved in-memory view bound.
        max_bytes: override the saved in-memory byte bound.

    Raises:
        MemoryFormatError: the manifest or a file is missing, damaged, truncated, foreign, of
            an unknown version, or inconsistent with the others.
    """
    root = Path(directory)
    manifest = _read_manifest(root)
    files: dict[str, Any] = manifest["files"]
    for name, record in files.items():
        _verify(root, name, record)
    if SCENE_GRAPH_FILE not in files:
        raise MemoryFormatError(root / MANIFEST, f"lists no {SCENE_GRAPH_FILE}")
    rooms = _parse(root / ROOMS_FILE, _rooms_from_npz) if ROOMS_FILE in files else None
    graph: SceneGraph = _parse(
        root / SCENE_GRAPH_FILE,
        lambda path: SceneGraph.from_json(path.read_bytes().decode("utf-8"), similarity, rooms),
    )
    _check_rooms(root, graph, rooms)
    grid = _parse(root / GRID_FILE, _grid_from_npz) if GRID_FILE in files else None
    images = None
    if IMAGES_FILE in files:
        images = _load_images(root, files, graph, image_root, max_images, max_bytes)
    return LoadedMemory(scene_graph=graph, rooms=rooms, images=images, grid=grid, manifest=manifest)


# --------------------------------------------------------------------------- files


def _write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename (never half a file)."""
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "wb") as handle:
        handle.write(data)
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(tmp, path)


def _file_record(path: Path) -> dict[str, Any]:
    data = path.read_bytes()
    return {"sha256": hashlib.sha256(data).hexdigest(), "bytes": len(data)}


def _read_manifest(root: Path) -> dict[str, Any]:
    path = root / MANIFEST
    try:
        manifest = json.loads(path.read_bytes().decode("utf-8"))
    except FileNotFoundError as exc:
        raise MemoryFormatError(path, "missing: not a memory folder") from exc
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise MemoryFormatError(path, f"not a readable JSON manifest ({exc})") from exc
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT_NAME:
        found = manifest.get("format") if isinstance(manifest, dict) else type(manifest).__name__
        raise MemoryFormatError(path, f"foreign file: format {found!r}, expected {FORMAT_NAME!r}")
    if manifest.get("version") != FORMAT_VERSION:
        raise MemoryFormatError(
            path, f"unsupported version {manifest.get('version')!r} (this build reads {FORMAT_VERSION})"
        )
    files = manifest.get("files")
    if not isinstance(files, dict) or not all(
        isinstance(r, dict) and isinstance(r.get("sha256"), str) and isinstance(r.get("bytes"), int)
        for r in files.values()
    ):
        raise MemoryFormatError(path, "malformed 'files' table (name -> {sha256, bytes})")
    for name in files:
        if Path(name).is_absolute() or ".." in Path(name).parts:
            raise MemoryFormatError(path, f"file name {name!r} leaves the memory folder")
    return manifest


def _verify(root: Path, name: str, record: dict[str, Any]) -> None:
    path = root / name
    try:
        data = path.read_bytes()
    except FileNotFoundError as exc:
        raise MemoryFormatError(path, "missing (listed in the manifest)") from exc
    except OSError as exc:
        raise MemoryFormatError(path, f"unreadable ({exc})") from exc
    if len(data) != record["bytes"]:
        raise MemoryFormatError(
            path, f"truncated or changed: {len(data)} bytes, manifest says {record['bytes']}"
        )
    if hashlib.sha256(data).hexdigest() != record["sha256"]:
        raise MemoryFormatError(path, "damaged: checksum does not match the manifest")


def _parse(path: Path, parse: Callable[[Path], Any]) -> Any:
    try:
        return parse(path)
    except MemoryFormatError:
        raise
    except (ValueError, KeyError, TypeError, OSError, zipfile.BadZipFile, UnicodeDecodeError) as exc:
        raise MemoryFormatError(path, f"malformed content ({exc})") from exc


def _load_npz(path: Path) -> dict[str, npt.NDArray[Any]]:
    with np.load(path, allow_pickle=False) as data:
        return {key: data[key] for key in data.files}


def _npz_bytes(arrays: dict[str, npt.NDArray[Any]]) -> bytes:
    buffer = io.BytesIO()
    # numpy's stub types **kwds as if it could also fill allow_pickle.
    np.savez(buffer, **arrays)  # type: ignore[arg-type]
    return buffer.getvalue()


# --------------------------------------------------------------------------- rooms and grid


def _rooms_npz(rooms: RoomSegmentation) -> bytes:
    regions = rooms.regions
    return _npz_bytes(
        {
            "labels": rooms.labels.astype(np.int32),
            "resolution": np.array(rooms.resolution, dtype=np.float64),
            "origin": np.array(rooms.origin, dtype=np.float64),
            "region_ids": np.array([r.room_id for r in regions], dtype=np.int64),
            "area_m2": np.array([r.area_m2 for r in regions], dtype=np.float64),
            "free_area_m2": np.array([r.free_area_m2 for r in regions], dtype=np.float64),
            "centroid_xy": np.array([r.centroid_xy for r in regions], dtype=np.float64).reshape(-1, 2),
        }
    )


def _rooms_from_npz(path: Path) -> RoomSegmentation:
    data = _load_npz(path)
    labels = data["labels"]
    if labels.ndim != 2 or labels.dtype != np.int32:
        raise ValueError(f"labels must be a 2-D int32 image, got {labels.dtype} {labels.shape}")
    ids = data["region_ids"]
    if set(ids.tolist()) != set(np.unique(labels[labels > 0]).tolist()):
        raise ValueError("region ids do not match the label image")
    regions = tuple(
        RoomRegion(
            room_id=int(room_id),
            mask=labels == room_id,
            area_m2=float(data["area_m2"][i]),
            free_area_m2=float(data["free_area_m2"][i]),
            centroid_xy=(float(data["centroid_xy"][i, 0]), float(data["centroid_xy"][i, 1])),
        )
        for i, room_id in enumerate(ids.tolist())
    )
    origin = data["origin"]
    return RoomSegmentation(
        labels=labels,
        regions=regions,
        resolution=float(data["resolution"]),
        origin=(float(origin[0]), float(origin[1])),
    )


def _check_rooms(root: Path, graph: SceneGraph, rooms: RoomSegmentation | None) -> None:
    known = {r.room_id for r in rooms.regions} if rooms is not None else set()
    for room in graph.rooms():
        if room.mask_label not in known:
            raise MemoryFormatError(
                root / SCENE_GRAPH_FILE,
                f"room node {room.node_id} refers to mask {room.mask_label}, not saved",
            )


_GRID_PARAMS = [f.name for f in fields(OccupancyParams)]


def _grid_npz(grid: OccupancyGrid) -> bytes:
    return _npz_bytes(
        {
            "state": grid.state.astype(np.int8),
            "log_odds": grid.log_odds.astype(np.float32),
            "resolution": np.array(grid.resolution, dtype=np.float64),
            "origin": np.array(grid.origin, dtype=np.float64),
            "params": np.array([getattr(grid.params, name) for name in _GRID_PARAMS], dtype=np.float64),
        }
    )


def _grid_from_npz(path: Path) -> OccupancyGrid:
    data = _load_npz(path)
    state, log_odds = data["state"], data["log_odds"]
    if (
        state.ndim != 2
        or state.dtype != np.int8
        or log_odds.shape != state.shape
        or log_odds.dtype != np.float32
    ):
        raise ValueError("state must be 2-D int8 and log_odds float32 of the same shape")
    values = data["params"].tolist()
    if len(values) != len(_GRID_PARAMS):
        raise ValueError(f"expected {len(_GRID_PARAMS)} occupancy parameters, got {len(values)}")
    params = OccupancyParams(**dict(zip(_GRID_PARAMS, values, strict=True)))
    origin = data["origin"]
    grid = OccupancyGrid(
        (int(state.shape[0]), int(state.shape[1])),
        float(data["resolution"]),
        (float(origin[0]), float(origin[1])),
        params,
    )
    grid.state[...] = state
    grid.log_odds[...] = log_odds
    return grid


# --------------------------------------------------------------------------- images


def _save_images(root: Path, images: ImageMemory) -> list[str]:
    folder = root / IMAGES_SUBDIR
    folder.mkdir(exist_ok=True)
    entries = []
    written = []
    for view in images:
        names = {
            "full": f"{IMAGES_SUBDIR}/{view.node_id}_best.png",
            "crop": f"{IMAGES_SUBDIR}/{view.node_id}_crop.png",
        }
        for part, name in names.items():
            pixels = view.full if part == "full" else view.crop
            source = view.full_path if part == "full" else view.crop_path
            target = root / name
            if pixels is not None:
                write_rgb(target, pixels)
            elif source is not None and Path(source).resolve() != target.resolve():
                shutil.copyfile(source, target)
            elif source is None:
                raise OSError(f"view of {view.node_id} has neither pixels nor a file")
            written.append(name)
        entries.append({**view.metadata(), "status": images.status(view.node_id), "files": names})
    document = {
        "format": "vlnav.image_memory",
        "version": 1,
        "max_images": images.max_images,
        "max_bytes": images.max_bytes,
        "crop_margin": images.crop_margin,
        "views": entries,
    }
    _write_bytes(root / IMAGES_FILE, json.dumps(document, indent=2, sort_keys=True).encode("utf-8"))
    return [IMAGES_FILE, *written]


def _load_images(
    root: Path,
    files: dict[str, Any],
    graph: SceneGraph,
    image_root: str | Path | None,
    max_images: int | None,
    max_bytes: int | None,
) -> ImageMemory:
    path = root / IMAGES_FILE

    def parse(_: Path) -> ImageMemory:
        document = json.loads(path.read_bytes().decode("utf-8"))
        if document.get("format") != "vlnav.image_memory" or document.get("version") != 1:
            raise ValueError("not a version-1 vlnav.image_memory document")
        images = ImageMemory(
            image_root,
            max_images if max_images is not None else int(document["max_images"]),
            max_bytes if max_bytes is not None else int(document["max_bytes"]),
            crop_margin=float(document["crop_margin"]),
        )
        object_ids = {node.node_id for node in graph.objects()}
        for entry in document["views"]:
            if entry["node_id"] not in object_ids:
                raise ValueError(f"a view of {entry['node_id']!r}, which is no object node")
            for name in entry["files"].values():
                if name not in files:
                    raise ValueError(f"view file {name!r} is not listed in the manifest")
            px, py, pyaw = (float(v) for v in entry["pose"])
            r0, c0, r1, c1 = (int(v) for v in entry["bbox"])
            view = ImageView(
                node_id=str(entry["node_id"]),
                image_id=str(entry["image_id"]),
                score=float(entry["score"]),
                pose=Pose2D(px, py, pyaw),
                camera=str(entry["camera"]),
                t=float(entry["t"]),
                bbox=(r0, c0, r1, c1),
                full_path=str(root / entry["files"]["full"]),
                crop_path=str(root / entry["files"]["crop"]),
            )
            images.restore(view, str(entry["status"]))
        return images

    result: ImageMemory = _parse(path, parse)
    return result
