"""IsPathClear: is the rest of the current path still free of newly mapped obstacles?"""

from __future__ import annotations

import functools
import math

import numba
import numpy as np
import numpy.typing as npt
from py_trees.common import Status

from memory.occupancy import OCCUPIED, OccupancyGrid
from trees.base import MissionBehaviour
from trees.context import Goal, MissionContext


def resample_polyline(path: npt.NDArray[np.float64], step_m: float) -> npt.NDArray[np.float64]:
    """Points along ``path`` ``(N, 2)`` every ``step_m`` metres, both ends included."""
    if len(path) < 2:
        return np.asarray(path, dtype=np.float64).reshape(-1, 2)
    seg = np.diff(path, axis=0)
    seg_len = np.linalg.norm(seg, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    s = np.append(np.arange(0.0, cum[-1], step_m), cum[-1])
    x = np.interp(s, cum, path[:, 0])
    y = np.interp(s, cum, path[:, 1])
    return np.stack([x, y], axis=1)


def blocked_points(
    grid: OccupancyGrid, points_xy: npt.NDArray[np.float64], clearance_m: float
) -> npt.NDArray[np.bool_]:
    """``(N,)`` True where the centre of an OCCUPIED cell lies within ``clearance_m`` of the point.

    ``points_xy`` are map-frame ``(x, y)`` metres. Only cells whose centre can lie that close are
    looked at (a point is at most half a cell diagonal from its own cell's centre): the offsets of
    :func:`_near_offsets` around the point's cell.
    """
    points_xy = np.ascontiguousarray(points_xy, dtype=np.float64).reshape(-1, 2)
    if len(points_xy) == 0:
        return np.zeros(0, dtype=bool)
    offsets = _near_offsets(float(grid.resolution), float(clearance_m))
    ox, oy = grid.origin
    return _blocked_kernel(
        grid.state, points_xy, offsets, float(ox), float(oy), float(grid.resolution), float(clearance_m)
    )


@functools.lru_cache(maxsize=16)
def _near_offsets(res: float, clearance_m: float) -> npt.NDArray[np.int64]:
    """``(K, 2)`` ``(row, col)`` offsets of the cells whose centre may lie within ``clearance_m``
    metres of a point in the centre cell (cells of ``res`` metres)."""
    r = int(np.ceil(clearance_m / res)) + 1
    dr, dc = np.mgrid[-r : r + 1, -r : r + 1]
    offsets = np.stack([dr.ravel(), dc.ravel()], axis=1).astype(np.int64)
    near = np.hypot(offsets[:, 0], offsets[:, 1]) * res <= clearance_m + res * np.sqrt(2.0)
    out: npt.NDArray[np.int64] = np.ascontiguousarray(offsets[near])
    out.flags.writeable = False
    return out


@numba.njit(cache=True)
def _blocked_kernel(
    state: npt.NDArray[np.int8],
    points: npt.NDArray[np.float64],
    offsets: npt.NDArray[np.int64],
    ox: float,
    oy: float,
    res: float,
    clearance_m: float,
) -> npt.NDArray[np.bool_]:  # pragma: no cover - compiled
    """Per point (map-frame metres): an OCCUPIED cell among ``offsets`` around its cell whose centre
    is within ``clearance_m`` (the arithmetic of ``OccupancyGrid.world_to_cell`` / ``cell_to_world``)."""
    h, w = state.shape
    out = np.zeros(points.shape[0], dtype=np.bool_)
    for p in range(points.shape[0]):
        px, py = points[p, 0], points[p, 1]
        col = np.int64(math.floor((px - ox) / res))
        row = np.int64(math.floor((py - oy) / res))
        for k in range(offsets.shape[0]):
            r, c = row + offsets[k, 0], col + offsets[k, 1]
            if r < 0 or r >= h or c < 0 or c >= w or state[r, c] != OCCUPIED:
                continue
            cx = ox + (float(c) + 0.5) * res
            cy = oy + (float(r) + 0.5) * res
            if np.hypot(cx - px, cy - py) <= clearance_m:
                out[p] = True
                break
    return out


class IsPathClear(MissionBehaviour):
    """SUCCESS while no obstacle mapped since planning lies on the path ahead; else FAILURE.

    A failure counts against the goal (``MissionContext.report_goal_failure``): a goal whose
    fresh path is blocked again and again gets blacklisted instead of being re-planned forever.

    Args:
        ctx: the mission context.
        clearance_m: the free margin the path needs, metres (a little under the robot radius,
            since the planner already kept the full radius when the path was made).
        ignore_near_m: the part of the path within this distance of the robot is not checked
            (the robot may stand inside the inflated margin it is leaving), metres.
    """

    def __init__(
        self,
        ctx: MissionContext,
        clearance_m: float | None = None,
        ignore_near_m: float = 0.5,
        name: str = "IsPathClear",
    ) -> None:
        super().__init__(name, ctx, reads=(ctx.keys.path, ctx.keys.goal))
        self.clearance_m = clearance_m if clearance_m is not None else max(0.0, ctx.robot_radius_m - 0.1)
        self.ignore_near_m = ignore_near_m

    def update(self) -> Status:
        """Check the path ahead of the robot against the current grid."""
        path = self.read(self.ctx.keys.path)
        if path is None or len(path) == 0:
            self.feedback_message = "no path"
            return Status.FAILURE
        points = resample_polyline(np.asarray(path, dtype=np.float64), self.ctx.grid.resolution)
        far = np.linalg.norm(points - self.ctx.pose.xy, axis=1) > self.ignore_near_m
        blocked = blocked_points(self.ctx.grid, points[far], self.clearance_m)
        if blocked.any():
            where = points[far][np.argmax(blocked)]
            self.feedback_message = f"blocked at ({where[0]:.2f}, {where[1]:.2f})"
            self.ctx.emit("path_blocked", at=[float(where[0]), float(where[1])])
            goal: Goal | None = self.read(self.ctx.keys.goal)
            if goal is not None:
                self.ctx.report_goal_failure(goal.xy, "path blocked")
            return Status.FAILURE
        self.feedback_message = "clear"
        return Status.SUCCESS
