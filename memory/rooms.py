"""Room segmentation of the occupancy grid by morphological operations (paper 3.1.1, room nodes).

The paper segments rooms "by morphological operations" and lets a language model name them from
the objects they contain. This module does the geometric half; the naming is a callable the
reasoner supplies (:func:`label_rooms`).

Method, on the ``(H, W)`` state (UNKNOWN -1 / FREE 0 / OCCUPIED 1; cell ``(row, col)`` with
``row`` along +y and ``col`` along +x):

1. **Cut doorways** with a directional closing of the thin straight walls. A *horizontal thin
   wall* cell is an occupied cell whose horizontal occupied run is at least ``min_wall_length_m``
   long and whose vertical run is at most ``max_wall_thickness_m`` thick (vertical walls alike).
   Closing those walls with a line structuring element of ``max_door_width_m`` along the wall
   marks every free run, in the wall's direction, that is at most a door wide, all free, and has
   a thin wall of that direction at both ends (the two jambs): the door leaves a virtual wall as
   thick as the real one. Unlike an erosion by a door-wide disc this cuts a 3 m opening without
   erasing a 2 m corridor, and it leaves passages between furniture alone (furniture is not a
   thin wall, and a thin free-standing shelf has no collinear wall to close against). A door
   right beside a perpendicular wall (one jamb only) is not cut.
2. **Seeds**: the free space minus the doorways, opened by a small disc
   (``seed_erosion_m``, it breaks one-cell leaks of a noisy map), split into connected
   components; components under ``min_seed_area_m2`` are dropped.
3. **Grow** the seeds back into the free space (doorways included) by geodesic dilation, so a
   room never spreads through a wall; regions under ``min_room_area_m2`` are dropped.
4. **Fill** (optional): grow the rooms on into the known cells left over (furniture, walls, free
   pockets cut off by furniture), so an object standing on a table lies inside its room's mask.
   Unknown cells stay unassigned.

Labels are ``1..N`` in the label image, ``0`` for no room; ids are ordered by the row-major
position of each room's first cell, so the same map gives the same ids.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy import ndimage

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from memory.room_kernels import doorway_mask

logger = logging.getLogger(__name__)

BoolArray = npt.NDArray[np.bool_]
LabelArray = npt.NDArray[np.int32]

RoomLabeller = Callable[[list[str]], str]
"""The reasoner's room namer: object labels inside a room -> a room type (``"kitchen"``)."""

UNLABELLED_ROOM = "room"
"""Label of a room that contains no object yet (the labeller is not asked about it)."""

_CROSS = ndimage.generate_binary_structure(2, 1)


class RoomSegmentationError(ValueError):
    """Input the segmentation cannot use (a state that is not 2-D, a bad resolution...)."""


@dataclass(frozen=True)
class RoomParams:
    """Parameters of the morphological room segmentation.

    Attributes:
        max_door_width_m: widest opening in a thin wall that separates two rooms, metres. Wider
            gaps (open-plan areas) leave the rooms joined.
        min_wall_length_m: shortest straight occupied run that counts as a wall (door jamb),
            metres; shorter obstacles never start a doorway.
        max_wall_thickness_m: thickest occupied run across a wall, metres; thicker obstacles
            (furniture) never start a doorway.
        seed_erosion_m: radius of the disc that opens the door-cut free space before the
            components are taken, metres; 0 disables it.
        min_seed_area_m2: smallest seed component kept, square metres.
        min_room_area_m2: smallest grown room kept, square metres (free cells only).
        fill_obstacles: grow the rooms into the known cells left over (occupied cells, cut-off
            pockets) so the masks cover furniture and walls.
    """

    max_door_width_m: float = 4.5
    min_wall_length_m: float = 0.5
    max_wall_thickness_m: float = 0.35
    seed_erosion_m: float = 0.1
    min_seed_area_m2: float = 0.5
    min_room_area_m2: float = 1.5
    fill_obstacles: bool = True

    def __post_init__(self) -> None:
        for name in ("max_door_width_m", "min_wall_length_m", "max_wall_thickness_m"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} must be > 0 m, got {getattr(self, name)}")
        if self.seed_erosion_m < 0.0:
            raise ValueError(f"seed_erosion_m must be >= 0 m, got {self.seed_erosion_m}")
        if self.min_seed_area_m2 < 0.0 or self.min_room_area_m2 < 0.0:
            raise ValueError(f"areas must be >= 0 m^2, got {self.min_seed_area_m2}, {self.min_room_area_m2}")


@dataclass(frozen=True, eq=False)
class RoomRegion:
    """One segmented room.

    Attributes:
        room_id: its value in the label image (``>= 1``).
        mask: ``(H, W)`` bool, True on the room's cells.
        area_m2: area of the mask, square metres.
        free_area_m2: area of the mask's free cells, square metres.
        centroid_xy: mean map-frame position of the mask's cell centres, metres.
    """

    room_id: int
    mask: BoolArray
    area_m2: float
    free_area_m2: float
    centroid_xy: tuple[float, float]


@dataclass(frozen=True, eq=False)
class RoomSegmentation:
    """The rooms of one grid and the geometry that locates them.

    Attributes:
        labels: ``(H, W)`` int32 label image, ``0`` where no room, else the ``room_id``.
        regions: one :class:`RoomRegion` per label, by increasing id.
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
    """

    labels: LabelArray
    regions: tuple[RoomRegion, ...]
    resolution: float
    origin: tuple[float, float]

    def room_at(self, x: float, y: float) -> int:
        """The room id whose mask contains map-frame point ``(x, y)`` metres, ``0`` if none/off-grid."""
        col = int(np.floor((x - self.origin[0]) / self.resolution))
        row = int(np.floor((y - self.origin[1]) / self.resolution))
        h, w = self.labels.shape
        if not (0 <= row < h and 0 <= col < w):
            return 0
        return int(self.labels[row, col])

    def region(self, room_id: int) -> RoomRegion:
        """The region with ``room_id``.

        Raises:
            KeyError: no such room.
        """
        for region in self.regions:
            if region.room_id == room_id:
                return region
        raise KeyError(room_id)


def segment_rooms(
    grid: OccupancyGrid | npt.ArrayLike,
    resolution: float | None = None,
    params: RoomParams | None = None,
    origin: tuple[float, float] | None = None,
) -> RoomSegmentation:
    """Segment the free space of an occupancy grid (or a bare state array) into rooms.

    Args:
        grid: an :class:`OccupancyGrid`, or an ``(H, W)`` state array of UNKNOWN/FREE/OCCUPIED.
        resolution: metres per cell; required for a bare state, defaults to the grid's.
        params: segmentation parameters (defaults: :class:`RoomParams`).
        origin: map-frame lower-left corner of cell ``(0, 0)``, metres; defaults to the grid's
            origin, or ``(0, 0)`` for a bare state.

    Returns:
        The label image and one region per room.

    Raises:
        RoomSegmentationError: the state is not 2-D, holds values other than -1/0/1, or the
            resolution is missing or not positive.
    """
    params = params if params is not None else RoomParams()
    state, res, org = _inputs(grid, resolution, origin)
    free = state == FREE
    doors = doorway_cells(state, res, params)
    seeds = _seeds(free & ~doors, res, params)
    labels = _grow(seeds, free)
    labels = _drop_small(labels, free, params.min_room_area_m2 / (res * res))
    if params.fill_obstacles:
        labels = _grow(labels, state != UNKNOWN)
    labels = _renumber(labels)
    regions = _regions(labels, free, res, org)
    logger.debug("segmented %d rooms (%d doorway cells)", len(regions), int(doors.sum()))
    return RoomSegmentation(labels=labels, regions=regions, resolution=res, origin=org)


def doorway_cells(state: npt.NDArray[np.int8], resolution: float, params: RoomParams) -> BoolArray:
    """The free cells of the virtual walls drawn across doorways (step 1 of the module docstring).

    Args:
        state: ``(H, W)`` UNKNOWN/FREE/OCCUPIED.
        resolution: metres per cell.
        params: the door and wall dimensions.

    Returns:
        ``(H, W)`` bool, True on free cells that close a doorway.
    """
    min_len = params.min_wall_length_m / resolution
    max_thick = params.max_wall_thickness_m / resolution
    max_gap = int(np.floor(params.max_door_width_m / resolution + 1e-9))
    return doorway_mask(state, min_len, max_thick, max_gap)


def label_rooms(
    segmentation: RoomSegmentation,
    objects: Sequence[tuple[str, float, float]],
    label_room: RoomLabeller,
) -> dict[int, str]:
    """Name each room from the labels of the objects whose centroid lies in its mask.

    Args:
        segmentation: the rooms.
        objects: ``(label, x, y)`` per object, map frame, metres.
        label_room: the reasoner's namer, called once per room that holds an object, with that
            room's object labels sorted.

    Returns:
        ``room_id -> label``; rooms without objects get :data:`UNLABELLED_ROOM`.
    """
    inside: dict[int, list[str]] = {region.room_id: [] for region in segmentation.regions}
    for label, x, y in objects:
        room = segmentation.room_at(x, y)
        if room in inside:
            inside[room].append(label)
    return {
        room: (label_room(sorted(labels)) if labels else UNLABELLED_ROOM) for room, labels in inside.items()
    }


def match_rooms(
    previous: RoomSegmentation, current: RoomSegmentation, min_iou: float = 0.5
) -> dict[int, int]:
    """Pair each current room with the previous room it overlaps most, when their IoU reaches ``min_iou``.

    Used to keep room ids (and their names) stable when the map is segmented again. Both
    segmentations must share the grid geometry.

    Returns:
        ``current room_id -> previous room_id`` for the matched rooms (each previous room at most once).
    """
    if previous.labels.shape != current.labels.shape:
        return {}
    pairs = _overlap_counts(previous.labels, current.labels)
    prev_area = {r.room_id: int(r.mask.sum()) for r in previous.regions}
    cur_area = {r.room_id: int(r.mask.sum()) for r in current.regions}
    scored = []
    for (p, c), inter in pairs.items():
        iou = inter / float(prev_area[p] + cur_area[c] - inter)
        if iou >= min_iou:
            scored.append((iou, c, p))
    result: dict[int, int] = {}
    used: set[int] = set()
    for _, c, p in sorted(scored, key=lambda item: (-item[0], item[1], item[2])):
        if c not in result and p not in used:
            result[c] = p
            used.add(p)
    return result


# --------------------------------------------------------------------------- internals


def _inputs(
    grid: OccupancyGrid | npt.ArrayLike, resolution: float | None, origin: tuple[float, float] | None
) -> tuple[npt.NDArray[np.int8], float, tuple[float, float]]:
    if isinstance(grid, OccupancyGrid):
        state = grid.state
        res = grid.resolution if resolution is None else float(resolution)
        org = grid.origin if origin is None else (float(origin[0]), float(origin[1]))
    else:
        state = np.asarray(grid)
        if resolution is None:
            raise RoomSegmentationError("a bare state array needs a resolution (metres per cell)")
        res = float(resolution)
        org = (0.0, 0.0) if origin is None else (float(origin[0]), float(origin[1]))
    if state.ndim != 2:
        raise RoomSegmentationError(f"the state must be 2-D (H, W), got shape {state.shape}")
    if not np.isin(state, (UNKNOWN, FREE, OCCUPIED)).all():
        raise RoomSegmentationError("the state may only hold UNKNOWN (-1), FREE (0) and OCCUPIED (1)")
    if not (np.isfinite(res) and res > 0.0):
        raise RoomSegmentationError(f"resolution must be > 0 m, got {res}")
    return state.astype(np.int8, copy=False), res, org


def _seeds(space: BoolArray, resolution: float, params: RoomParams) -> LabelArray:
    """Connected components of ``space`` after an opening by the seed disc, small ones dropped."""
    radius = int(np.floor(params.seed_erosion_m / resolution + 1e-9))
    opened = space
    if radius > 0:
        yy, xx = np.mgrid[-radius : radius + 1, -radius : radius + 1]
        disc = (yy * yy + xx * xx) <= radius * radius
        opened = ndimage.binary_opening(space, structure=disc)
    labels, count = ndimage.label(opened, structure=_CROSS)
    if count == 0:
        return labels.astype(np.int32)
    sizes = np.bincount(labels.ravel(), minlength=count + 1)
    keep = sizes >= params.min_seed_area_m2 / (resolution * resolution)
    keep[0] = False
    seeds: LabelArray = np.where(keep[labels], labels, 0).astype(np.int32)
    return seeds


def _grow(labels: LabelArray, allowed: BoolArray) -> LabelArray:
    """Geodesic dilation (4-connected) of the labelled cells into the unlabelled ``allowed`` cells.

    A breadth-first wavefront: each step labels the unlabelled allowed neighbours of the cells
    labelled in the previous step. Where two rooms reach a cell in the same step the larger label
    takes it, so the result is deterministic.
    """
    h, w = labels.shape
    out = labels.ravel().copy()
    todo = allowed.ravel() & (out == 0)
    frontier = np.flatnonzero(out > 0)
    while frontier.size and todo.any():
        rows, cols = np.divmod(frontier, w)
        sources = []
        targets = []
        for ok, offset in ((rows < h - 1, w), (rows > 0, -w), (cols < w - 1, 1), (cols > 0, -1)):
            src = frontier[ok]
            dst = src + offset
            reach = todo[dst]
            sources.append(src[reach])
            targets.append(dst[reach])
        src = np.concatenate(sources)
        dst = np.concatenate(targets)
        if dst.size == 0:
            break
        # Larger label first within each target cell, then keep the first entry per target.
        order = np.lexsort((-out[src], dst))
        dst, src = dst[order], src[order]
        first = np.ones(dst.size, dtype=bool)
        first[1:] = dst[1:] != dst[:-1]
        dst, src = dst[first], src[first]
        out[dst] = out[src]
        todo[dst] = False
        frontier = dst
    result: LabelArray = out.reshape(h, w)
    return result


def _drop_small(labels: LabelArray, free: BoolArray, min_cells: float) -> LabelArray:
    """Clear the labels whose free-cell count is below ``min_cells``."""
    if labels.max() == 0:
        return labels
    counts = np.bincount(labels[free].ravel(), minlength=int(labels.max()) + 1)
    small = counts < min_cells
    small[0] = False
    result: LabelArray = np.where(small[labels], 0, labels).astype(np.int32)
    return result


def _renumber(labels: LabelArray) -> LabelArray:
    """Relabel to ``1..N`` in the row-major order of each label's first cell."""
    flat = labels.ravel()
    present, first = np.unique(flat, return_index=True)
    order = [int(v) for _, v in sorted(zip(first.tolist(), present.tolist(), strict=True)) if v != 0]
    lut = np.zeros(int(flat.max()) + 1 if flat.size else 1, dtype=np.int32)
    for new, old in enumerate(order, start=1):
        lut[old] = new
    result: LabelArray = lut[labels]
    return result


def _regions(
    labels: LabelArray, free: BoolArray, resolution: float, origin: tuple[float, float]
) -> tuple[RoomRegion, ...]:
    cell_area = resolution * resolution
    regions = []
    for room_id in range(1, int(labels.max()) + 1):
        mask = labels == room_id
        rows, cols = np.nonzero(mask)
        if rows.size == 0:
            continue
        centroid = (
            float(origin[0] + (cols.mean() + 0.5) * resolution),
            float(origin[1] + (rows.mean() + 0.5) * resolution),
        )
        regions.append(
            RoomRegion(
                room_id=room_id,
                mask=mask,
                area_m2=float(rows.size) * cell_area,
                free_area_m2=float(np.count_nonzero(mask & free)) * cell_area,
                centroid_xy=centroid,
            )
        )
    return tuple(regions)


def _overlap_counts(a: LabelArray, b: LabelArray) -> Mapping[tuple[int, int], int]:
    both = (a > 0) & (b > 0)
    if not both.any():
        return {}
    key = a[both].astype(np.int64) * (int(b.max()) + 1) + b[both]
    values, counts = np.unique(key, return_counts=True)
    base = int(b.max()) + 1
    return {(int(v // base), int(v % base)): int(c) for v, c in zip(values, counts, strict=True)}
