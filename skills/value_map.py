"""The VLFM-style value map used by the ``vlfm`` baseline (Yokoyama et al., 2024).

Each observation yields one scalar VL score (image-prompt similarity). VLFM spreads it over every
cell of the camera's view cone, each cell weighted by a view confidence that is 1 on the optical
axis and falls to 0 at the edge of the field of view, ``cos^2(theta / (hfov/2) * pi/2)``, and fuses
it with what the cell held:

    v = (c_old v_old + c_new v_new) / (c_old + c_new)
    c = (c_old^2 + c_new^2) / (c_old + c_new)

so a confident view overrides a glancing one and a glancing view barely moves a confident cell.
Frontier points are then ranked by the value of the cell they lie in.

Cells are ``(row, col)`` with row along +y, col along +x; positions are map-frame metres.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from memory.types import Pose2D

logger = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class ValueMapParams:
    """Parameters of the VLFM value map.

    Attributes:
        hfov_rad: horizontal field of view of the camera, radians.
        max_range_m: cells farther than this from the camera are outside the cone, metres.
        confidence_power: exponent ``p`` of the view confidence ``cos^p(theta / (hfov/2) * pi/2)``,
            dimensionless (VLFM: 2).
        decision_threshold: VLFM's guard: a new confidence below this that is also below the
            cell's current confidence leaves the cell untouched, dimensionless in ``[0, 1]``
            (VLFM: 0.35; 0 fuses every view).
        use_max_confidence: instead of averaging, a cell takes the new value and confidence
            only when the new confidence is higher (VLFM's alternative fusion).
    """

    hfov_rad: float = math.radians(90.0)
    max_range_m: float = 5.0
    confidence_power: float = 2.0
    decision_threshold: float = 0.35
    use_max_confidence: bool = False

    def __post_init__(self) -> None:
        if not 0 < self.hfov_rad < 2 * math.pi:
            raise ValueError(f"hfov_rad must be in (0, 2 pi) rad, got {self.hfov_rad}")
        if self.max_range_m <= 0:
            raise ValueError(f"max_range_m must be > 0 m, got {self.max_range_m}")
        if self.confidence_power <= 0:
            raise ValueError(f"confidence_power must be > 0, got {self.confidence_power}")


class ValueMap:
    """Per-cell fused VL value and confidence over an occupancy grid's geometry.

    Args:
        shape: ``(H, W)`` cells.
        resolution: metres per cell.
        origin: map-frame ``(x, y)`` of the lower-left corner of cell ``(0, 0)``, metres.
        params: value-map parameters.

    Attributes:
        values: ``(H, W)`` float64 fused VL value per cell (0 where never seen).
        confidence: ``(H, W)`` float64 fused confidence per cell, in ``[0, 1]`` (0 = never seen).
    """

    def __init__(
        self,
        shape: tuple[int, int],
        resolution: float,
        origin: tuple[float, float] = (0.0, 0.0),
        params: ValueMapParams | None = None,
    ) -> None:
        if resolution <= 0:
            raise ValueError(f"resolution must be > 0 m, got {resolution}")
        self.shape = (int(shape[0]), int(shape[1]))
        self.resolution = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self.params = params or ValueMapParams()
        self.values: FloatArray = np.zeros(self.shape, dtype=np.float64)
        self.confidence: FloatArray = np.zeros(self.shape, dtype=np.float64)

    def _cone_box(self, pose: Pose2D) -> tuple[slice, slice]:
        """Row and column slices of the cells the view cone can touch (clipped to the grid)."""
        p = self.params
        half = p.hfov_rad / 2.0
        # The cone's extent: its apex, both edge rays, and any axis direction inside the FoV.
        angles = [pose.yaw - half, pose.yaw + half]
        angles += [
            a
            for a in (0.0, math.pi / 2, math.pi, -math.pi / 2)
            if abs(math.remainder(a - pose.yaw, 2 * math.pi)) <= half
        ]
        xs = [pose.x] + [pose.x + p.max_range_m * math.cos(a) for a in angles]
        ys = [pose.y] + [pose.y + p.max_range_m * math.sin(a) for a in angles]
        res, (x0, y0) = self.resolution, self.origin
        c_lo = max(0, math.floor((min(xs) - x0) / res))
        c_hi = min(self.shape[1], math.floor((max(xs) - x0) / res) + 1)
        r_lo = max(0, math.floor((min(ys) - y0) / res))
        r_hi = min(self.shape[0], math.floor((max(ys) - y0) / res) + 1)
        return slice(r_lo, max(r_lo, r_hi)), slice(c_lo, max(c_lo, c_hi))

    def cone_confidence(self, pose: Pose2D) -> tuple[tuple[slice, slice], FloatArray]:
        """The view confidence of one observation over its bounding box.

        Returns:
            The ``(rows, cols)`` box and the ``(h, w)`` confidence of each box cell: the cosine
            falloff for cell centres within ``max_range_m`` and strictly inside the FoV, else 0.
        """
        p = self.params
        rows, cols = self._cone_box(pose)
        r = np.arange(rows.start, rows.stop)
        c = np.arange(cols.start, cols.stop)
        dy = (self.origin[1] + (r + 0.5) * self.resolution - pose.y)[:, None]
        dx = (self.origin[0] + (c + 0.5) * self.resolution - pose.x)[None, :]
        theta = np.pi - np.mod(np.pi - (np.arctan2(dy, dx) - pose.yaw), 2.0 * np.pi)
        half = p.hfov_rad / 2.0
        inside = (np.abs(theta) < half) & (dx * dx + dy * dy <= p.max_range_m**2)
        conf = np.where(inside, np.abs(np.cos(theta / half * (np.pi / 2.0))) ** p.confidence_power, 0.0)
        return (rows, cols), conf

    def update(self, pose: Pose2D, value: float, visible_mask: npt.NDArray[np.bool_] | None = None) -> None:
        """Fuse one observation's VL score into the cells of the camera's view cone.

        Args:
            pose: camera pose of the observation, map frame (the camera sits at the pose).
            value: the observation's VL score (e.g. prompt-image similarity), any real.
            visible_mask: ``(H, W)`` cells the camera could see (e.g. known cells, or cells hit
                or passed by this scan); cells outside it are left alone. None: the whole cone.

        Raises:
            ValueError: ``visible_mask`` does not match the map's shape.
        """
        if visible_mask is not None and visible_mask.shape != self.shape:
            raise ValueError(f"visible_mask has shape {visible_mask.shape}, map is {self.shape}")
        (rows, cols), new_conf = self.cone_confidence(pose)
        if new_conf.size == 0:
            return
        if visible_mask is not None:
            new_conf = np.where(visible_mask[rows, cols], new_conf, 0.0)
        old_conf = self.confidence[rows, cols]
        old_val = self.values[rows, cols]
        p = self.params
        # VLFM's guard: a weak glance must not dilute a cell that was seen better before.
        fuse = (new_conf > 0.0) & ~((new_conf < p.decision_threshold) & (new_conf < old_conf))
        if p.use_max_confidence:
            take = fuse & (new_conf > old_conf)
            old_val[take] = value
            old_conf[take] = new_conf[take]
            return
        total = old_conf[fuse] + new_conf[fuse]
        old_val[fuse] = (old_conf[fuse] * old_val[fuse] + new_conf[fuse] * value) / total
        old_conf[fuse] = (old_conf[fuse] ** 2 + new_conf[fuse] ** 2) / total

    def value_at(self, points_xy: npt.ArrayLike) -> FloatArray:
        """``(N,)`` fused value of the cell each map-frame point (metres) lies in; 0 off the grid."""
        pts = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2)
        col = np.floor((pts[:, 0] - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((pts[:, 1] - self.origin[1]) / self.resolution).astype(np.int64)
        inside = (row >= 0) & (row < self.shape[0]) & (col >= 0) & (col < self.shape[1])
        out = np.zeros(len(pts), dtype=np.float64)
        out[inside] = self.values[row[inside], col[inside]]
        return out

    def rank_frontiers(self, points_xy: npt.ArrayLike) -> npt.NDArray[np.int64]:
        """Indices of the points from highest to lowest value; ties keep the given order."""
        return np.argsort(-self.value_at(points_xy), kind="stable").astype(np.int64)

    def reset(self) -> None:
        """Forget every observation (a new prompt needs a new map)."""
        self.values.fill(0.0)
        self.confidence.fill(0.0)
