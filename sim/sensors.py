"""Simulated sensors: a planar 360 degree LiDAR and RGB-D cameras with a segmentation buffer.

Frames: poses are in the map frame (metres, yaw CCW from +x); LiDAR angles are in the robot
frame (0 forward, CCW positive). Camera intrinsics follow the OpenCV pinhole convention: pixel
``(u, v)`` = (column, row) with row 0 at the top, integer ``(u, v)`` naming the pixel whose ray
is ``((u - cx) / fx, (v - cy) / fy, 1)`` in a camera frame with x right, y down, z along the
optical axis; ``depth`` is that z, metres (``inf`` where nothing is within the far plane).

The LiDAR casts its beams against the world's footprint rectangles analytically (every body is
a vertical prism, so a horizontal beam's first hit is exactly a 2-D ray/rectangle hit among the
bodies that reach into the obstacle band). That is 5-20x faster than ``pybullet.rayTestBatch`` in an
apartment (about 0.4 ms against 2-9 ms for 720 beams, dominated by Bullet's per-body narrow
phase); ``backend="bullet"`` keeps the ``rayTestBatch`` path and the tests hold the two to the
same answer (within 1 cm, Bullet's collision margin).

Cameras render walls, furniture and objects with the tiny renderer, but paint the floor
themselves: its two huge triangles cost a third of every frame in the renderer, while the
floor depth of each pixel is a constant of the camera's height and pitch. The painted floor
matches the rendered one (depth within 1e-3 m, same colour; see the tests).
"""

from __future__ import annotations

import math
from typing import Literal

import numba
import numpy as np
import numpy.typing as npt
import pybullet

from memory.types import CameraFrame, CameraIntrinsics, LaserScan, Pose2D
from sim.profiles import CameraSpec, LidarSpec
from sim.world import FLOOR_COLOR, GROUP_STATIC, SimWorld, footprint_signed_distance

# Corners of the unit square in a rectangle's own frame, scaled by its half-widths.
_CORNER_SIGNS = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, 1.0], [-1.0, -1.0]])
# How far past the robot's footprint a camera sits on its body, metres (keeps the body out of view).
CAMERA_STANDOFF_M = 0.02


class Lidar:
    """A 360 degree LiDAR flattened to a planar scan (see :class:`sim.profiles.LidarSpec`).

    Args:
        world: the world to scan.
        spec: beams, range, height and obstacle band.
        backend: ``"analytic"`` (default: ray/rectangle intersection in numpy against the bodies
            that reach into ``spec.obstacle_band_m``) or ``"bullet"`` (``pybullet.rayTestBatch``
            in the single plane at ``spec.height_m``; the robot's body and the floor are
            filtered out by collision group). The two agree when the band is
            ``(height_m, height_m)``.
    """

    def __init__(
        self, world: SimWorld, spec: LidarSpec, backend: Literal["analytic", "bullet"] = "analytic"
    ) -> None:
        if spec.beams < 1 or not spec.max_range_m > 0:
            raise ValueError(f"LiDAR needs beams >= 1 and max_range_m > 0, got {spec}")
        if backend not in ("analytic", "bullet"):
            raise ValueError(f"unknown LiDAR backend {backend!r}")
        self.world = world
        self.spec = spec
        self.backend = backend
        n = spec.beams
        self.angles: npt.NDArray[np.float64] = -math.pi + 2.0 * math.pi * np.arange(n) / n
        low, high = spec.obstacle_band_m
        if low > high:
            raise ValueError(
                f"LiDAR obstacle band must be (low, high) with low <= high, got {spec.obstacle_band_m}"
            )
        fp = world.footprints
        # Only bodies that reach into the obstacle band can return a beam.
        self._seen = np.flatnonzero((fp.z_min <= high) & (fp.z_max >= low))

    def scan(self, pose: Pose2D) -> LaserScan:
        """The scan from the LiDAR at ``pose`` (ranges in metres, ``inf`` for no return)."""
        ranges = self._scan_bullet(pose) if self.backend == "bullet" else self._scan_analytic(pose)
        return LaserScan(angles=self.angles.copy(), ranges=ranges, max_range=self.spec.max_range_m)

    def _scan_bullet(self, pose: Pose2D) -> npt.NDArray[np.float64]:
        r = self.spec.max_range_m
        world_angles = pose.yaw + self.angles
        n = len(self.angles)
        origin = np.tile([pose.x, pose.y, self.spec.height_m], (n, 1))
        ends = origin.copy()
        ends[:, 0] += r * np.cos(world_angles)
        ends[:, 1] += r * np.sin(world_angles)
        hits = pybullet.rayTestBatch(
            origin.tolist(),
            ends.tolist(),
            numThreads=1,
            collisionFilterMask=GROUP_STATIC,
            physicsClientId=self.world.client,
        )
        ranges = np.full(n, np.inf)
        for k, hit in enumerate(hits):
            if hit[0] >= 0:
                ranges[k] = hit[2] * r
        return ranges

    def _scan_analytic(self, pose: Pose2D) -> npt.NDArray[np.float64]:
        fp = self.world.footprints
        n = len(self.angles)
        ranges = np.full(n, np.inf)
        sel = self._seen
        if len(sel) == 0:
            return ranges
        c, s, half = fp.cos[sel], fp.sin[sel], fp.half[sel]
        rel = np.array([pose.x, pose.y]) - fp.centre[sel]
        # Ray origin in each rectangle's frame.
        ox = c * rel[:, 0] + s * rel[:, 1]
        oy = -s * rel[:, 0] + c * rel[:, 1]
        # Each rectangle can only meet the beams inside the angular span of its corners.
        cx = half[:, None, 0] * _CORNER_SIGNS[None, :, 0]
        cy = half[:, None, 1] * _CORNER_SIGNS[None, :, 1]
        wx = c[:, None] * cx - s[:, None] * cy - rel[:, None, 0]
        wy = s[:, None] * cx + c[:, None] * cy - rel[:, None, 1]
        corner_angle = np.arctan2(wy, wx) - pose.yaw
        spread = (corner_angle - corner_angle[:, :1] + math.pi) % (2.0 * math.pi) - math.pi
        lo = corner_angle[:, 0] + spread.min(axis=1)
        hi = corner_angle[:, 0] + spread.max(axis=1)
        step = 2.0 * math.pi / n
        # One beam of slack each side so rounding never drops a grazing beam.
        first = np.ceil((lo + math.pi) / step).astype(np.int64) - 1
        last = np.floor((hi + math.pi) / step).astype(np.int64) + 1
        inside = (np.abs(ox) <= half[:, 0]) & (np.abs(oy) <= half[:, 1])
        count = np.where(inside, n, np.minimum(last - first + 1, n))
        first = np.where(inside, 0, first)
        # Beam directions in the map frame (the same values per beam as per rectangle-beam pair).
        beam_angle = self.angles + pose.yaw
        _slab_hits(
            ranges,
            np.ascontiguousarray(first, dtype=np.int64),
            np.ascontiguousarray(count, dtype=np.int64),
            np.ascontiguousarray(c),
            np.ascontiguousarray(s),
            np.ascontiguousarray(half[:, 0]),
            np.ascontiguousarray(half[:, 1]),
            np.ascontiguousarray(ox),
            np.ascontiguousarray(oy),
            np.cos(beam_angle),
            np.sin(beam_angle),
        )
        ranges[ranges > self.spec.max_range_m] = np.inf
        return ranges


@numba.njit(cache=True)
def _np_min(a: float, b: float) -> float:  # pragma: no cover - compiled
    """``np.minimum`` of two floats (NaN propagates)."""
    return a if (a <= b or a != a) else b


@numba.njit(cache=True)
def _np_max(a: float, b: float) -> float:  # pragma: no cover - compiled
    """``np.maximum`` of two floats (NaN propagates)."""
    return a if (a >= b or a != a) else b


@numba.njit(cache=True, error_model="numpy")  # a beam parallel to a side divides by zero (inf)
def _slab_hits(
    ranges: npt.NDArray[np.float64],
    first: npt.NDArray[np.int64],
    count: npt.NDArray[np.int64],
    c: npt.NDArray[np.float64],
    s: npt.NDArray[np.float64],
    hx: npt.NDArray[np.float64],
    hy: npt.NDArray[np.float64],
    ox: npt.NDArray[np.float64],
    oy: npt.NDArray[np.float64],
    cos_beam: npt.NDArray[np.float64],
    sin_beam: npt.NDArray[np.float64],
) -> None:  # pragma: no cover - compiled
    """Lower ``ranges[b]`` (metres) to the first hit of beam ``b`` with each rectangle ``k`` it may meet.

    Rectangle ``k`` (half-widths ``hx, hy``, rotation ``c, s``, ray origin ``ox, oy`` in its own
    frame) is tested against the ``count[k]`` beams from ``first[k]`` on (modulo the beam count),
    with the slab test in the rectangle's frame; the float arithmetic of the vectorised numpy form.
    """
    n = ranges.shape[0]
    for k in range(first.shape[0]):
        ck, sk, hxk, hyk, px, py = c[k], s[k], hx[k], hy[k], ox[k], oy[k]
        for o in range(count[k]):
            b = (first[k] + o) % n
            ca, sa = cos_beam[b], sin_beam[b]
            dx = ck * ca + sk * sa
            dy = -sk * ca + ck * sa
            tx1, tx2 = (-hxk - px) / dx, (hxk - px) / dx
            ty1, ty2 = (-hyk - py) / dy, (hyk - py) / dy
            t_near = _np_max(_np_min(tx1, tx2), _np_min(ty1, ty2))
            t_far = _np_min(_np_max(tx1, tx2), _np_max(ty1, ty2))
            if t_far >= t_near and t_far >= 0.0:
                ranges[b] = _np_min(ranges[b], _np_max(t_near, 0.0))


class RateSchedule:
    """When a periodic sensor fires: at ``phase_s + k / rate_hz`` seconds, ``k = 0, 1, ...``.

    A poll at or after a firing time captures once, however many firing times it missed, and the
    next firing time is the first one after the poll.

    Args:
        rate_hz: firing rate, Hz (> 0).
        phase_s: time of the first firing, seconds (>= 0).
    """

    # Sim time is a sum of float steps; this much early still counts as on time, seconds.
    TOLERANCE_S = 1e-6

    def __init__(self, rate_hz: float, phase_s: float = 0.0) -> None:
        if not rate_hz > 0 or phase_s < 0:
            raise ValueError(f"RateSchedule needs rate_hz > 0 and phase_s >= 0, got {rate_hz}, {phase_s}")
        self.period_s = 1.0 / rate_hz
        self.phase_s = phase_s
        self.next_s = phase_s

    def poll(self, t: float) -> bool:
        """Whether the sensor fires at time ``t`` seconds; if so, schedule the next firing."""
        if t < self.next_s - self.TOLERANCE_S:
            return False
        k = math.floor((t + self.TOLERANCE_S - self.phase_s) / self.period_s) + 1
        self.next_s = self.phase_s + k * self.period_s
        return True


class Camera:
    """An RGB-D camera with a segmentation buffer, rendered by pybullet's tiny (CPU) renderer.

    The optical centre sits ``mount_radius_m`` (the robot's radius plus a small stand-off) from
    the robot's centre along the camera's heading, at ``spec.height_m`` above the floor.

    Args:
        world: the world to render.
        spec: the camera's placement, image size, field of view and rate.
        mount_radius_m: distance from the robot's centre to the optical centre, metres.
    """

    def __init__(self, world: SimWorld, spec: CameraSpec, mount_radius_m: float = 0.0) -> None:
        if spec.width_px < 1 or spec.height_px < 1 or not 0 < spec.hfov_rad < math.pi:
            raise ValueError(f"camera {spec.name!r}: bad image size or field of view")
        if not 0 < spec.near_m < spec.far_m:
            raise ValueError(f"camera {spec.name!r}: needs 0 < near_m < far_m")
        self.world = world
        self.spec = spec
        self.mount_radius_m = mount_radius_m
        self.schedule = RateSchedule(spec.rate_hz, spec.phase_s)
        w, h = spec.width_px, spec.height_px
        f = (w / 2.0) / math.tan(spec.hfov_rad / 2.0)
        # Measured, not assumed: the tiny renderer's column w/2 and row h/2 - 1 look along the
        # optical axis (tests/sim/test_sensors.py sweeps an edge across them to hold this).
        self.intrinsics = CameraIntrinsics(
            width=w, height=h, fx=f, fy=f, cx=w / 2.0, cy=h / 2.0 - 1.0, near=spec.near_m, far=spec.far_m
        )
        vfov_deg = math.degrees(2.0 * math.atan((h / 2.0) / f))
        self._projection = pybullet.computeProjectionMatrixFOV(vfov_deg, w / h, spec.near_m, spec.far_m)
        self._floor = _FloorRays(self.intrinsics, spec)

    def due(self, t: float) -> bool:
        """Whether a frame is due at ``t`` seconds (and, if so, schedule the next one)."""
        return self.schedule.poll(t)

    def optical_centre(self, pose: Pose2D) -> tuple[float, float, float]:
        """Map-frame position of the optical centre for the robot at ``pose``, metres."""
        yaw = pose.yaw + self.spec.yaw_offset_rad
        return (
            pose.x + self.mount_radius_m * math.cos(yaw),
            pose.y + self.mount_radius_m * math.sin(yaw),
            self.spec.height_m,
        )

    def lens_clearance(self, eye: tuple[float, float, float]) -> float:
        """Distance from the optical centre ``eye`` (map frame) to the nearest static body, metres.

        Bodies are the world's footprints extruded over their height range (walls, furniture,
        objects; the robot's own body is not among them); negative inside one.
        """
        prints = self.world.footprints
        if len(prints) == 0:
            return math.inf
        return float(
            _nearest_prism(
                prints.centre,
                prints.half,
                prints.cos,
                prints.sin,
                prints.z_min,
                prints.z_max,
                float(eye[0]),
                float(eye[1]),
                float(eye[2]),
            )
        )

    def render(self, pose: Pose2D, t: float) -> CameraFrame:
        """Render the view from the robot at ``pose``, stamped with time ``t`` seconds.

        A lens closer to a body than the near clipping plane (the robot pressed against a wall
        with this camera) sees that body only: the frame is blank (no floor, no object) at that
        distance, since the renderer would clip the body away and show what lies behind it.
        """
        spec = self.spec
        yaw = pose.yaw + spec.yaw_offset_rad
        eye = self.optical_centre(pose)
        clearance = self.lens_clearance(eye)
        if clearance < spec.near_m:
            return self._blocked_frame(eye, yaw, t, max(clearance, 0.0))
        forward = (
            math.cos(spec.pitch_rad) * math.cos(yaw),
            math.cos(spec.pitch_rad) * math.sin(yaw),
            -math.sin(spec.pitch_rad),
        )
        target = [eye[k] + forward[k] for k in range(3)]
        view = pybullet.computeViewMatrix(
            list(eye), target, [0.0, 0.0, 1.0], physicsClientId=self.world.client
        )
        w, h = spec.width_px, spec.height_px
        _, _, rgba, zbuf, seg = pybullet.getCameraImage(
            w,
            h,
            view,
            self._projection,
            shadow=0,
            renderer=pybullet.ER_TINY_RENDERER,
            physicsClientId=self.world.client,
        )
        rays = self._floor
        c, s = math.cos(yaw), math.sin(yaw)
        xmin, ymin, xmax, ymax = self.world.floor_extent
        rgb, depth, objects = _finish_frame(
            np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4),
            np.asarray(zbuf, dtype=np.float32).reshape(h, w),
            np.asarray(seg, dtype=np.int32).reshape(h, w),
            float(spec.near_m),
            float(spec.far_m),
            rays.hits,
            rays.forward,
            rays.left,
            rays.depth,
            float(eye[0]),
            float(eye[1]),
            c,
            s,
            (float(xmin), float(ymin), float(xmax), float(ymax)),
            FLOOR_RGB,
            self.world.segmentation_lut,
        )
        return CameraFrame(
            name=spec.name,
            t=t,
            rgb=rgb,
            depth=depth,
            segmentation=objects,
            intrinsics=self.intrinsics,
            position=eye,
            yaw=math.atan2(math.sin(yaw), math.cos(yaw)),
            pitch=spec.pitch_rad,
        )

    def _blocked_frame(
        self, eye: tuple[float, float, float], yaw: float, t: float, distance_m: float
    ) -> CameraFrame:
        """The frame of a lens against a body: that body's grey at ``distance_m`` everywhere."""
        h, w = self.spec.height_px, self.spec.width_px
        return CameraFrame(
            name=self.spec.name,
            t=t,
            rgb=np.full((h, w, 3), BLOCKED_RGB, dtype=np.uint8),
            depth=np.full((h, w), distance_m, dtype=np.float32),
            segmentation=np.full((h, w), -1, dtype=np.int32),
            intrinsics=self.intrinsics,
            position=eye,
            yaw=math.atan2(math.sin(yaw), math.cos(yaw)),
            pitch=self.spec.pitch_rad,
        )


# What a lens pressed against a body shows (a dark grey; the body's own colour does not matter).
BLOCKED_RGB = np.array([40, 40, 40], dtype=np.uint8)
# The renderer's light dims a horizontal face to 0.934 of its colour (measured).
FLOOR_RGB = np.array([round(0.934 * 255 * v) for v in FLOOR_COLOR], dtype=np.uint8)


@numba.njit(cache=True)
def _nearest_prism(
    centre: npt.NDArray[np.float64],
    half: npt.NDArray[np.float64],
    cos: npt.NDArray[np.float64],
    sin: npt.NDArray[np.float64],
    z_min: npt.NDArray[np.float64],
    z_max: npt.NDArray[np.float64],
    x: float,
    y: float,
    z: float,
) -> float:  # pragma: no cover - compiled
    """Smallest distance (metres, map frame) from ``(x, y, z)`` to the footprints extruded over
    ``[z_min, z_max]``, negative inside one: :meth:`sim.world.Footprints.signed_distance` in the
    floor plane combined with the height gap, the same float arithmetic per body."""
    best = np.inf
    for k in range(centre.shape[0]):
        flat = footprint_signed_distance(centre, half, cos, sin, k, x, y)
        gap = max(max(z_min[k] - z, z - z_max[k]), 0.0)
        d = flat if (flat < 0.0 and gap == 0.0) else np.hypot(max(flat, 0.0), gap)
        if d < best:
            best = d
    return best


@numba.njit(cache=True)
def _finish_frame(
    rgba: npt.NDArray[np.uint8],
    zbuf: npt.NDArray[np.float32],
    seg: npt.NDArray[np.int32],
    near: float,
    far: float,
    floor_hits: npt.NDArray[np.bool_],
    floor_forward: npt.NDArray[np.float64],
    floor_left: npt.NDArray[np.float64],
    floor_depth: npt.NDArray[np.float32],
    eye_x: float,
    eye_y: float,
    c: float,
    s: float,
    floor_extent: tuple[float, float, float, float],
    floor_rgb: npt.NDArray[np.uint8],
    lut: npt.NDArray[np.int32],
) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.float32], npt.NDArray[np.int32]]:  # pragma: no cover
    """RGB, metric depth (metres, ``inf`` for nothing) and object indices of one rendered frame.

    Per pixel: the OpenGL depth ``zbuf`` becomes depth along the optical axis,
    ``far * near / (far - (far - near) * z)`` in float64, stored as float32; a pixel nothing was
    drawn on (``seg < 0``) gets ``inf``, or the floor where its ray meets the floor inside
    ``floor_extent`` (map-frame ``(xmin, ymin, xmax, ymax)``, the heading's cosine and sine
    ``c, s``, the optical centre at ``(eye_x, eye_y)``): the floor's depth and colour. Body ids
    become object indices through ``lut[id + 1]`` (-1 for ids outside it).
    """
    h, w = seg.shape
    rgb = np.empty((h, w, 3), dtype=np.uint8)
    depth = np.empty((h, w), dtype=np.float32)
    objects = np.empty((h, w), dtype=np.int32)
    xmin, ymin, xmax, ymax = floor_extent
    depth_scale, depth_span = far * near, far - near
    n_lut = lut.shape[0]
    for r in range(h):
        for col in range(w):
            rgb[r, col, 0] = rgba[r, col, 0]
            rgb[r, col, 1] = rgba[r, col, 1]
            rgb[r, col, 2] = rgba[r, col, 2]
            body = seg[r, col]
            objects[r, col] = lut[body + 1] if -1 <= body < n_lut - 1 else lut[0]
            if body >= 0:
                depth[r, col] = np.float32(depth_scale / (far - depth_span * np.float64(zbuf[r, col])))
                continue
            depth[r, col] = np.inf
            if floor_hits[r, col]:
                fwd, left = floor_forward[r, col], floor_left[r, col]
                x = eye_x + c * fwd - s * left
                y = eye_y + s * fwd + c * left
                if xmin <= x <= xmax and ymin <= y <= ymax:
                    depth[r, col] = floor_depth[r, col]
                    rgb[r, col, 0] = floor_rgb[0]
                    rgb[r, col, 1] = floor_rgb[1]
                    rgb[r, col, 2] = floor_rgb[2]
    return rgb, depth, objects


class _FloorRays:
    """Where each pixel's ray meets the floor (z = 0), for a camera at fixed height and pitch.

    Attributes:
        hits: ``(H, W)`` True where the ray meets the floor between the clipping planes.
        depth: ``(H, W)`` depth along the optical axis of that meeting point, metres.
        forward: ``(H, W)`` its offset from the optical centre along the camera's heading, metres.
        left: ``(H, W)`` its offset to the left of the heading, metres.
    """

    def __init__(self, intr: CameraIntrinsics, spec: CameraSpec) -> None:
        u = (np.arange(intr.width) - intr.cx) / intr.fx
        v = (np.arange(intr.height) - intr.cy) / intr.fy
        uu, vv = np.meshgrid(u, v)
        cp, sp = math.cos(spec.pitch_rad), math.sin(spec.pitch_rad)
        # Ray through pixel (u, v) scaled to unit depth, in (forward, left, up) of the heading:
        # optical axis (cp, 0, -sp), image right (0, -1, 0), image down (-sp, 0, -cp).
        ray_fwd = cp - sp * vv
        ray_left = -uu
        ray_up = -sp - cp * vv
        with np.errstate(divide="ignore"):
            t = np.where(ray_up < 0.0, spec.height_m / -ray_up, np.inf)
        self.hits = (t >= spec.near_m) & (t <= spec.far_m)
        self.depth = np.where(self.hits, t, np.inf).astype(np.float32)
        t_hit = np.where(self.hits, t, 0.0)
        self.forward = t_hit * ray_fwd
        self.left = t_hit * ray_left
