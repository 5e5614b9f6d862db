"""Camera view coverage and view target points: rooms the LiDAR mapped that no camera saw up close.

Beyond the paper. The planar LiDAR reaches 15-20 m and maps a building's inside through its open
door from outside, so the inside is known space, no LiDAR frontier draws the robot in, and the
small objects on its furniture are never in a camera image that could resolve them (the radio and
trail map inside camping_site's ranger cabin). This module keeps what the cameras have seen and
offers the unseen part of such rooms as extra target points.

* **Viewed cells.** For every camera frame, the LiDAR beams of the same observation that lie in the
  camera's horizontal field of view are followed from the robot out to ``view_range_m`` or their
  return, whichever is nearer; every cell they cross is *viewed*. The LiDAR gives the line of
  sight, the camera the field of view and the moment. ``view_range_m`` defaults to 3 m, halfway
  between the distance at which the simulated detector tells an object by its identity and the one
  at which it only sees its category (``sim.detector.DetectorParams``: 1 m and 5 m).
* **Closed rooms.** Every ``segment_every_s`` the grid is segmented into rooms
  (:func:`memory.rooms.segment_rooms`, doorways cut). A room is *closed* when the LiDAR has
  finished it: frontier cells are at most ``max_frontier_share`` of its free cells (a few always
  stay, at the edges of furniture and in pockets the robot cannot reach). Only closed rooms of at
  most ``max_room_area_m2`` free area count: open ground (a yard, a campground) is one huge region
  that a 3 m camera reach could never cover, and the LiDAR frontiers explore it.
* **View target points.** The unviewed free cells of each such room, split into connected
  components (8-connected); each component of at least ``min_unviewed_area_m2`` gives one point:
  its cell farthest from any non-free cell (clearance capped at ``clearance_cap_m``; ties go to
  the cell nearest the component's centroid), so the robot drives into the open middle of the
  unseen part rather than along a wall. Each point carries its room's unviewed share of free
  cells, which the NeSy policy uses as the camera's analogue of eq. 6's unknown ratio.

Between segmentations the points are recomputed from the kept rooms whenever new cells are viewed,
so a point disappears as soon as the cameras have seen it and the goal logic treats it like a
frontier that was explored.

Cells are ``(row, col)`` with row along +y and col along +x; positions are map-frame metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba
import numpy as np
import numpy.typing as npt
from scipy import ndimage

from memory.occupancy import FREE, OccupancyGrid
from memory.rooms import RoomParams, segment_rooms
from memory.types import LaserScan, Observation, Pose2D
from skills.frontiers import FrontierTargets
from skills.scoring import wrap_angle

BoolArray = npt.NDArray[np.bool_]
FloatArray = npt.NDArray[np.float64]

_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True)
class ViewCoverageParams:
    """Parameters of view coverage and view target points.

    Attributes:
        view_range_m: a camera views the cells its beams cross up to this distance, metres.
        segment_every_s: the rooms are re-segmented at most this often, seconds of mission time.
        max_room_area_m2: rooms with more free area are left to the LiDAR frontiers, square metres.
        max_frontier_share: a room whose frontier cells exceed this share of its free cells is
            still being mapped and offers no view target yet, dimensionless.
        min_unviewed_area_m2: unviewed components smaller than this offer no point, square metres.
        clearance_cap_m: clearances beyond this count as equal when a component's point is
            chosen, metres.
        rooms: the room segmentation's parameters.
    """

    view_range_m: float = 3.0
    segment_every_s: float = 15.0
    max_room_area_m2: float = 400.0
    max_frontier_share: float = 0.01
    min_unviewed_area_m2: float = 1.0
    clearance_cap_m: float = 1.0
    rooms: RoomParams = field(default_factory=RoomParams)

    def __post_init__(self) -> None:
        for name in ("view_range_m", "segment_every_s", "max_room_area_m2", "clearance_cap_m"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.min_unviewed_area_m2 < 0.0:
            raise ValueError(f"min_unviewed_area_m2 must be >= 0 m^2, got {self.min_unviewed_area_m2}")
        if not 0.0 <= self.max_frontier_share <= 1.0:
            raise ValueError(f"max_frontier_share must be in [0, 1], got {self.max_frontier_share}")


@dataclass(frozen=True)
class ViewTargets:
    """The current view target points.

    Attributes:
        points_xy: ``(K, 2)`` points, map frame, metres.
        unviewed_ratio: ``(K,)`` unviewed share of the free cells of each point's room, in ``[0, 1]``.
        sizes: ``(K,)`` int64 cells of each point's unviewed component.
    """

    points_xy: FloatArray
    unviewed_ratio: FloatArray
    sizes: npt.NDArray[np.int64]

    @staticmethod
    def none() -> ViewTargets:
        """No view target."""
        return ViewTargets(np.zeros((0, 2)), np.zeros(0), np.zeros(0, dtype=np.int64))


@dataclass(eq=False)
class _Room:
    """A closed room kept between segmentations: its bounding box, its mask within it, and its
    points as of ``stamp`` (viewed cells, free cells) of the room when they were computed."""

    rows: slice
    cols: slice
    mask: BoolArray
    stamp: tuple[int, int] = (-1, -1)
    points: list[tuple[float, float, float, int]] = field(default_factory=list)


class ViewCoverage:
    """The viewed cells of one mission's grid and the view target points they leave.

    Args:
        shape: ``(H, W)`` of the occupancy grid.
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
        params: coverage parameters.
    """

    def __init__(
        self,
        shape: tuple[int, int],
        resolution: float,
        origin: tuple[float, float],
        params: ViewCoverageParams | None = None,
    ) -> None:
        self.params = params if params is not None else ViewCoverageParams()
        self.resolution = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self._viewed = np.zeros(shape, dtype=bool)
        step = 0.5 * self.resolution
        self._steps = np.arange(0.0, self.params.view_range_m + step, step)
        self._rooms: list[_Room] = []
        self._segmented_at = -math.inf
        self._dirty = False
        self._targets = ViewTargets.none()
        self._version = 0

    @property
    def viewed(self) -> BoolArray:
        """``(H, W)`` True where a camera has viewed the cell (read-only view)."""
        view = self._viewed.view()
        view.flags.writeable = False
        return view

    @property
    def version(self) -> int:
        """Bumped each time the target points change."""
        return self._version

    @property
    def targets(self) -> ViewTargets:
        """The current view target points (as of the last :meth:`update`)."""
        return self._targets

    def observe(self, observation: Observation) -> bool:
        """Mark the cells each camera frame of ``observation`` views; True if any was new."""
        new = False
        for frame in observation.cameras:
            new |= self.mark_wedge(observation.pose, observation.scan, frame.yaw, frame.intrinsics.hfov)
        return new

    def mark_wedge(self, pose: Pose2D, scan: LaserScan, yaw: float, hfov: float) -> bool:
        """Mark the cells crossed by the beams of ``scan`` (taken at ``pose``) within ``hfov / 2``
        radians of map-frame heading ``yaw``, out to ``view_range_m`` or the return.

        Returns:
            True when a cell was viewed for the first time.
        """
        angles = pose.yaw + np.asarray(scan.angles, dtype=np.float64)
        keep = np.abs(wrap_angle(angles - yaw)) <= 0.5 * hfov
        if not keep.any():
            return False
        ranges = np.asarray(scan.ranges, dtype=np.float64)[keep]
        reach = np.where(np.isfinite(ranges) & (ranges > 0.0), ranges, np.inf)
        kept = angles[keep]
        new = _mark_beams(
            self._viewed,
            self._steps,
            np.minimum(reach, self.params.view_range_m),
            np.cos(kept),
            np.sin(kept),
            float(pose.x),
            float(pose.y),
            self.resolution,
            self.origin[0],
            self.origin[1],
        )
        self._dirty |= new
        return bool(new)

    def update(self, grid: OccupancyGrid, frontier_mask: BoolArray, now_s: float) -> bool:
        """Re-segment when due, recompute the points of the rooms that changed; True if the points
        changed.

        Args:
            grid: the mission's occupancy grid (same geometry).
            frontier_mask: ``(H, W)`` the LiDAR frontier cells (``skills.frontiers.FrontierMap.mask``).
            now_s: mission time, seconds.
        """
        if grid.shape != self._viewed.shape:
            raise ValueError(f"grid shape {grid.shape} != coverage shape {self._viewed.shape}")
        if now_s - self._segmented_at >= self.params.segment_every_s:
            self._rooms = self._closed_rooms(grid, frontier_mask)
            self._segmented_at = now_s
            self._dirty = True
        if not self._dirty:
            return False
        self._dirty = False
        for room in self._rooms:
            free = (grid.state[room.rows, room.cols] == FREE) & room.mask
            viewed = self._viewed[room.rows, room.cols] & free
            stamp = (int(np.count_nonzero(viewed)), int(np.count_nonzero(free)))
            if stamp != room.stamp:
                room.points = self._room_points(room, free, free & ~viewed)
                room.stamp = stamp
        points = [point for room in self._rooms for point in room.points]
        targets = ViewTargets(
            points_xy=np.asarray([p[:2] for p in points], dtype=np.float64).reshape(-1, 2),
            unviewed_ratio=np.asarray([p[2] for p in points], dtype=np.float64),
            sizes=np.asarray([p[3] for p in points], dtype=np.int64),
        )
        changed = not (
            np.array_equal(targets.points_xy, self._targets.points_xy)
            and np.array_equal(targets.unviewed_ratio, self._targets.unviewed_ratio)
        )
        self._targets = targets
        if changed:
            self._version += 1
        return changed

    def _closed_rooms(self, grid: OccupancyGrid, frontier_mask: BoolArray) -> list[_Room]:
        """The rooms of the current map that are closed and small enough (see module docstring)."""
        p = self.params
        segmentation = segment_rooms(grid, params=p.rooms)
        rooms: list[_Room] = []
        for region, box in zip(segmentation.regions, ndimage.find_objects(segmentation.labels), strict=False):
            if box is None or region.free_area_m2 > p.max_room_area_m2:
                continue
            mask = region.mask[box]
            n_free = np.count_nonzero(mask & (grid.state[box] == FREE))
            if np.count_nonzero(frontier_mask[box] & mask) > p.max_frontier_share * n_free:
                continue
            rooms.append(_Room(rows=box[0], cols=box[1], mask=mask))
        return rooms

    def _room_points(
        self, room: _Room, free: BoolArray, unviewed: BoolArray
    ) -> list[tuple[float, float, float, int]]:
        """``(x, y, unviewed ratio, cells)`` of one point per large enough unviewed component."""
        p = self.params
        min_cells = max(p.min_unviewed_area_m2 / (self.resolution * self.resolution), 1.0)
        n_free = int(np.count_nonzero(free))
        n_unviewed = int(np.count_nonzero(unviewed))
        if n_free == 0 or n_unviewed < min_cells:
            return []
        ratio = n_unviewed / n_free
        labels, count = ndimage.label(unviewed, structure=_EIGHT)
        clearance = ndimage.distance_transform_edt(np.pad(free, 1))[1:-1, 1:-1] * self.resolution
        clearance = np.minimum(clearance, p.clearance_cap_m)
        points: list[tuple[float, float, float, int]] = []
        for component in range(1, count + 1):
            rr, cc = np.nonzero(labels == component)
            if len(rr) < min_cells:
                continue
            d2 = (rr - rr.mean()) ** 2 + (cc - cc.mean()) ** 2
            best = int(np.lexsort((d2, -clearance[rr, cc]))[0])
            x = self.origin[0] + (room.cols.start + int(cc[best]) + 0.5) * self.resolution
            y = self.origin[1] + (room.rows.start + int(rr[best]) + 0.5) * self.resolution
            points.append((x, y, ratio, len(rr)))
        return points


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _mark_beams(
    viewed: BoolArray,
    steps: npt.NDArray[np.float64],
    limits: npt.NDArray[np.float64],
    cos: npt.NDArray[np.float64],
    sin: npt.NDArray[np.float64],
    x: float,
    y: float,
    resolution: float,
    ox: float,
    oy: float,
) -> bool:
    """Mark, per beam, the cells of the points ``x + s cos, y + s sin`` for the ``steps`` s up to its
    limit (metres, map frame); True when a cell was viewed for the first time. The arithmetic is
    that of ``skills.scoring.world_to_cells`` (floor of the offset over the resolution)."""
    h, w = viewed.shape
    new = False
    for beam in range(len(limits)):
        for k in range(len(steps)):
            step = steps[k]
            if step > limits[beam]:
                break
            col = math.floor(((x + step * cos[beam]) - ox) / resolution)
            row = math.floor(((y + step * sin[beam]) - oy) / resolution)
            if 0 <= row < h and 0 <= col < w and not viewed[row, col]:
                viewed[row, col] = True
                new = True
    return new


def with_view_targets(frontiers: FrontierTargets, views: ViewTargets) -> FrontierTargets:
    """``frontiers`` followed by the view target points (cluster index ``-1``), with the
    ``unviewed_ratio`` column that tells them apart; ``frontiers`` itself when there is no view point.
    """
    if len(views.points_xy) == 0:
        return frontiers
    n, k = len(frontiers.points_xy), len(views.points_xy)
    frontier_xy = np.asarray(frontiers.points_xy, dtype=np.float64).reshape(-1, 2)
    return FrontierTargets(
        points_xy=np.concatenate([frontier_xy, views.points_xy]),
        cluster_index=np.concatenate([frontiers.cluster_index, np.full(k, -1, dtype=np.int64)]),
        cluster_size=np.concatenate([frontiers.cluster_size, views.sizes]),
        unviewed_ratio=np.concatenate([np.full(n, np.nan), views.unviewed_ratio]),
    )
