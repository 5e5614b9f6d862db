"""Per-tick hot paths of a simulated episode: compiled kernels against the numpy code they replaced.

Each peer is the previous vectorised numpy implementation, kept here verbatim in behaviour; ours
must give bit-identical results (``extra["identical"]``), since benchmark episodes must not change.
Workloads are sized like one tick of the outdoor ``factory`` scene (0.1 m cells):

* ``follower``: :meth:`skills.following.PathFollower.command` on 6-waypoint paths (called once per
  physics sub-step) against the numpy projection and look-ahead point.
* ``clearance``: :meth:`sim.world.SimWorld.clearance` (each motion sub-step) against the minimum
  of :meth:`sim.world.Footprints.signed_distance`.
* ``path_clear``: :func:`trees.conditions.is_path_clear.blocked_points` for 200 path points
  against the gather-all-offsets numpy version.
* ``lidar``: :class:`sim.sensors.Lidar`'s analytic scan (720 beams in ``factory``) against the
  numpy slab test over every rectangle-beam pair.
* ``camera``: the post-processing of one rendered frame (depth, painted floor, object indices;
  ``sim.sensors._finish_frame``) against the numpy version, on frames rendered in ``factory``.
* ``tangent`` / ``crossing``: :meth:`skills.planning.visibility_graph.VisibilityGraph.tangent_at`
  and the candidate pairs crossing changed boxes (one map update) against their numpy forms.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from benchmarks.common import BenchRecord, median_ms
from memory.occupancy import FREE, OCCUPIED, OccupancyGrid
from memory.room_kernels import doorway_mask
from memory.types import LaserScan, Pose2D
from sim.sensors import _CORNER_SIGNS, FLOOR_RGB, Camera, Lidar, _finish_frame
from sim.simulation import Simulation
from sim.world import Footprints
from skills.following import PathFollower, _arc_lengths, _clean_path, _point_at, _project
from skills.planning.costmap import CellBox
from skills.planning.visibility_graph import TANGENT_SLACK, VisibilityGraph
from skills.scoring import world_to_cells, wrap_angle
from skills.view_coverage import ViewCoverage
from trees.conditions.is_path_clear import blocked_points

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


# ------------------------------------------------------------------------------ numpy peers
def _run_lengths(mask: BoolArray, axis: int) -> npt.NDArray[np.int64]:
    """Per True cell, the length of its run of True cells along ``axis`` (0 elsewhere)."""
    m = mask if axis == 1 else mask.T
    n = m.shape[1]
    idx = np.broadcast_to(np.arange(n, dtype=np.int64), m.shape)
    last_false = np.maximum.accumulate(np.where(~m, idx, -1), axis=1)
    next_false = np.flip(np.minimum.accumulate(np.flip(np.where(~m, idx, n), axis=1), axis=1), axis=1)
    runs = np.where(m, next_false - last_false - 1, 0)
    return runs if axis == 1 else runs.T


def _bridged_gaps(free: BoolArray, walls: BoolArray, max_gap: int) -> BoolArray:
    """Free cells of row runs at most ``max_gap`` long that end on both sides at a wall cell."""
    n = free.shape[1]
    idx = np.broadcast_to(np.arange(n, dtype=np.int64), free.shape)
    blocked = ~free
    prev = np.maximum.accumulate(np.where(blocked, idx, -1), axis=1)
    nxt = np.flip(np.minimum.accumulate(np.flip(np.where(blocked, idx, n), axis=1), axis=1), axis=1)
    inside = free & (prev >= 0) & (nxt < n) & (nxt - prev - 1 <= max_gap)
    prev_c = np.clip(prev, 0, n - 1)
    next_c = np.clip(nxt, 0, n - 1)
    jambs = np.take_along_axis(walls, prev_c, axis=1) & np.take_along_axis(walls, next_c, axis=1)
    result: BoolArray = inside & jambs
    return result


def doorway_cells_numpy(
    state: npt.NDArray[np.int8], min_len: float, max_thick: float, max_gap: int
) -> BoolArray:
    """Peer of ``memory.room_kernels.doorway_mask`` (cells; see ``memory.rooms.doorway_cells``)."""
    occupied = state == OCCUPIED
    free = state == FREE
    runs_x = _run_lengths(occupied, axis=1)
    runs_y = _run_lengths(occupied, axis=0)
    walls_x = occupied & (runs_x >= min_len - 1e-9) & (runs_y <= max_thick + 1e-9)
    walls_y = occupied & (runs_y >= min_len - 1e-9) & (runs_x <= max_thick + 1e-9)
    result: BoolArray = _bridged_gaps(free, walls_x, max_gap) | _bridged_gaps(free.T, walls_y.T, max_gap).T
    return result


def project_numpy(pts: FloatArray, cum: FloatArray, xy: FloatArray, s_min: float) -> tuple[float, float]:
    """Peer of ``skills.following._project`` (metres, map frame)."""
    if len(pts) == 1:
        return 0.0, float(np.hypot(*(pts[0] - xy)))
    a, b = pts[:-1], pts[1:]
    seg_len = np.diff(cum)
    d = b - a
    t = np.einsum("ij,ij->i", xy - a, d) / seg_len**2
    t_min = np.clip((s_min - cum[:-1]) / seg_len, 0.0, 1.0)
    t = np.clip(t, t_min, 1.0)
    closest = a + t[:, None] * d
    dist = np.hypot(*(closest - xy).T)
    dist[cum[1:] < s_min] = np.inf
    i = int(np.argmin(dist))
    return float(cum[i] + t[i] * seg_len[i]), float(dist[i])


def point_at_numpy(pts: FloatArray, cum: FloatArray, s: float) -> FloatArray:
    """Peer of ``skills.following._point_at`` (metres, map frame)."""
    if len(pts) == 1:
        return pts[0]
    i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(pts) - 2))
    frac = (s - cum[i]) / (cum[i + 1] - cum[i])
    return np.asarray(pts[i] + min(max(frac, 0.0), 1.0) * (pts[i + 1] - pts[i]), dtype=np.float64)


def clearance_numpy(fp: Footprints, x: float, y: float, body_top_m: float = math.inf) -> float:
    """Peer of ``SimWorld.clearance``: the minimum signed distance to the bodies below ``body_top_m``."""
    if len(fp) == 0:
        return math.inf
    distances = fp.signed_distance(x, y)
    if math.isfinite(body_top_m):
        distances = distances[fp.z_min < body_top_m]
    return float(distances.min()) if len(distances) else math.inf


def blocked_points_numpy(grid: OccupancyGrid, points_xy: FloatArray, clearance_m: float) -> BoolArray:
    """Peer of ``trees.conditions.is_path_clear.blocked_points``."""
    points_xy = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2)
    blocked = np.zeros(len(points_xy), dtype=bool)
    if len(points_xy) == 0:
        return blocked
    res = grid.resolution
    r = int(np.ceil(clearance_m / res)) + 1
    dr, dc = np.mgrid[-r : r + 1, -r : r + 1]
    offsets = np.stack([dr.ravel(), dc.ravel()], axis=1)
    offsets = offsets[np.hypot(offsets[:, 0], offsets[:, 1]) * res <= clearance_m + res * np.sqrt(2.0)]
    cells = grid.world_to_cell(points_xy)[:, None, :] + offsets[None, :, :]
    inside = grid.in_bounds(cells)
    rows = np.clip(cells[..., 0], 0, grid.shape[0] - 1)
    cols = np.clip(cells[..., 1], 0, grid.shape[1] - 1)
    point, offset = np.nonzero((grid.state[rows, cols] == OCCUPIED) & inside)
    if point.size == 0:
        return blocked
    centres = grid.cell_to_world(cells[point, offset])
    near = np.hypot(*(centres - points_xy[point]).T) <= clearance_m
    blocked[point[near]] = True
    return blocked


def tangent_numpy(
    graph: VisibilityGraph, nodes: IntArray, points: FloatArray, exact: bool | BoolArray = False
) -> BoolArray:
    """Peer of ``VisibilityGraph.tangent_at`` (grid coordinates)."""
    corner = graph._corner[nodes]
    d = points - corner
    scale_d = np.hypot(d[:, 0], d[:, 1])
    own = np.broadcast_to(np.asarray(exact, dtype=bool), (len(nodes),))[:, None]
    ea = np.where(own, graph._prev[nodes], graph._oprev[nodes]) - corner
    eb = np.where(own, graph._next[nodes], graph._onext[nodes]) - corner
    sa = (d[:, 0] * ea[:, 1] - d[:, 1] * ea[:, 0]) / (scale_d * np.hypot(ea[:, 0], ea[:, 1]) + 1e-12)
    sb = (d[:, 0] * eb[:, 1] - d[:, 1] * eb[:, 0]) / (scale_d * np.hypot(eb[:, 0], eb[:, 1]) + 1e-12)
    through = ((sa > TANGENT_SLACK) & (sb < -TANGENT_SLACK)) | ((sa < -TANGENT_SLACK) & (sb > TANGENT_SLACK))
    ok: BoolArray = graph._tip[nodes] | ~through
    return ok


def segments_touch_box_numpy(p0: FloatArray, p1: FloatArray, lo: FloatArray, hi: FloatArray) -> BoolArray:
    """Liang-Barsky: whether each segment ``p0[i] -> p1[i]`` meets the closed box ``[lo, hi]``."""
    t0 = np.zeros(len(p0))
    t1 = np.ones(len(p0))
    d = p1 - p0
    for axis in (0, 1):
        da = d[:, axis]
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = (lo[axis] - p0[:, axis]) / da
            tb = (hi[axis] - p0[:, axis]) / da
        parallel = da == 0.0
        inside = (p0[:, axis] >= lo[axis]) & (p0[:, axis] <= hi[axis])
        t_enter = np.where(parallel, np.where(inside, 0.0, 2.0), np.minimum(ta, tb))
        t_exit = np.where(parallel, np.where(inside, 1.0, -1.0), np.maximum(ta, tb))
        t0 = np.maximum(t0, t_enter)
        t1 = np.minimum(t1, t_exit)
    hit: BoolArray = t0 <= t1
    return hit


def crossing_numpy(graph: VisibilityGraph, boxes: list[CellBox]) -> tuple[IntArray, IntArray]:
    """Peer of ``VisibilityGraph._crossing``: candidate pairs whose segment may touch a box."""
    i, j = graph._cand_i, graph._cand_j
    if len(i) == 0 or not boxes:
        return i[:0], j[:0]
    lo = np.array([[b.r0 - 1.0, b.c0 - 1.0] for b in boxes])
    hi = np.array([[b.r1 + 1.0, b.c1 + 1.0] for b in boxes])
    pi, pj = graph.pos[i], graph.pos[j]
    seg_lo, seg_hi = np.minimum(pi, pj), np.maximum(pi, pj)
    overlap = np.zeros(len(i), dtype=bool)
    for k in range(len(boxes)):
        overlap |= (seg_lo <= hi[k]).all(axis=1) & (seg_hi >= lo[k]).all(axis=1)
    i, j, pi, pj = i[overlap], j[overlap], pi[overlap], pj[overlap]
    touch = np.zeros(len(i), dtype=bool)
    for k in range(len(boxes)):
        rest = np.flatnonzero(~touch)
        touch[rest] = segments_touch_box_numpy(pi[rest], pj[rest], lo[k], hi[k])
    return i[touch], j[touch]


def scan_analytic_numpy(lidar: Lidar, pose: Pose2D) -> FloatArray:
    """Peer of ``Lidar._scan_analytic``: ranges (metres) by a slab test per rectangle-beam pair."""
    fp = lidar.world.footprints
    n = len(lidar.angles)
    ranges = np.full(n, np.inf)
    sel = lidar._seen
    if len(sel) == 0:
        return ranges
    c, s, half = fp.cos[sel], fp.sin[sel], fp.half[sel]
    rel = np.array([pose.x, pose.y]) - fp.centre[sel]
    ox = c * rel[:, 0] + s * rel[:, 1]
    oy = -s * rel[:, 0] + c * rel[:, 1]
    cx = half[:, None, 0] * _CORNER_SIGNS[None, :, 0]
    cy = half[:, None, 1] * _CORNER_SIGNS[None, :, 1]
    wx = c[:, None] * cx - s[:, None] * cy - rel[:, None, 0]
    wy = s[:, None] * cx + c[:, None] * cy - rel[:, None, 1]
    corner_angle = np.arctan2(wy, wx) - pose.yaw
    spread = (corner_angle - corner_angle[:, :1] + math.pi) % (2.0 * math.pi) - math.pi
    lo = corner_angle[:, 0] + spread.min(axis=1)
    hi = corner_angle[:, 0] + spread.max(axis=1)
    step = 2.0 * math.pi / n
    first = np.ceil((lo + math.pi) / step).astype(np.int64) - 1
    last = np.floor((hi + math.pi) / step).astype(np.int64) + 1
    inside = (np.abs(ox) <= half[:, 0]) & (np.abs(oy) <= half[:, 1])
    count = np.where(inside, n, np.minimum(last - first + 1, n))
    first = np.where(inside, 0, first)
    rect = np.repeat(np.arange(len(sel)), count)
    offset = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    beam = (np.repeat(first, count) + offset) % n
    beam_angle = lidar.angles[beam] + pose.yaw
    ca, sa = np.cos(beam_angle), np.sin(beam_angle)
    dx = c[rect] * ca + s[rect] * sa
    dy = -s[rect] * ca + c[rect] * sa
    hx, hy, px, py = half[rect, 0], half[rect, 1], ox[rect], oy[rect]
    with np.errstate(divide="ignore", invalid="ignore"):
        tx1, tx2 = (-hx - px) / dx, (hx - px) / dx
        ty1, ty2 = (-hy - py) / dy, (hy - py) / dy
        t_near = np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2))
        t_far = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
        hit = (t_far >= t_near) & (t_far >= 0.0)
    t = np.where(hit, np.maximum(t_near, 0.0), np.inf)
    np.minimum.at(ranges, beam, t)
    ranges[ranges > lidar.spec.max_range_m] = np.inf
    return ranges


RawFrame = tuple[
    npt.NDArray[np.uint8], npt.NDArray[np.float32], npt.NDArray[np.int32], tuple[float, float], float
]
"""A renderer's output with its pose: ``(rgba, zbuf, seg, eye_xy, yaw)``."""


def finish_frame_numpy(
    cam: Camera, raw: RawFrame
) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.float32], npt.NDArray[np.int32]]:
    """Peer of ``sim.sensors._finish_frame``: RGB, depth (metres) and object indices in numpy."""
    rgba, zbuf_raw, seg, eye, yaw = raw
    spec = cam.spec
    h, w = spec.height_px, spec.width_px
    rgb = np.ascontiguousarray(np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3])
    zbuf = np.asarray(zbuf_raw, dtype=np.float64).reshape(h, w)
    seg_ids = np.asarray(seg, dtype=np.int64).reshape(h, w)
    near, far = spec.near_m, spec.far_m
    depth = (far * near / (far - (far - near) * zbuf)).astype(np.float32)
    empty = seg_ids < 0
    depth[empty] = np.inf
    rays = cam._floor
    pix = empty & rays.hits
    if pix.any():
        c, s = math.cos(yaw), math.sin(yaw)
        fwd, left = rays.forward[pix], rays.left[pix]
        x = eye[0] + c * fwd - s * left
        y = eye[1] + s * fwd + c * left
        xmin, ymin, xmax, ymax = cam.world.floor_extent
        on_floor = (x >= xmin) & (x <= xmax) & (y >= ymin) & (y <= ymax)
        rows, cols = np.nonzero(pix)
        rows, cols = rows[on_floor], cols[on_floor]
        depth[rows, cols] = rays.depth[rows, cols]
        rgb[rows, cols] = FLOOR_RGB
    return rgb, depth, cam.world.segmentation_to_objects(seg_ids)


def finish_frame_compiled(
    cam: Camera, raw: RawFrame
) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.float32], npt.NDArray[np.int32]]:
    """Ours: :func:`sim.sensors._finish_frame` called as :meth:`sim.sensors.Camera.render` does."""
    rgba, zbuf, seg, eye, yaw = raw
    rays = cam._floor
    xmin, ymin, xmax, ymax = cam.world.floor_extent
    return _finish_frame(  # type: ignore[no-any-return]
        rgba,
        zbuf,
        seg,
        float(cam.spec.near_m),
        float(cam.spec.far_m),
        rays.hits,
        rays.forward,
        rays.left,
        rays.depth,
        float(eye[0]),
        float(eye[1]),
        math.cos(yaw),
        math.sin(yaw),
        (float(xmin), float(ymin), float(xmax), float(ymax)),
        FLOOR_RGB,
        cam.world.segmentation_lut,
    )


def render_raw(cam: Camera, pose: Pose2D) -> RawFrame:
    """Render the view of ``cam`` from ``pose`` with the tiny renderer, as ``Camera.render`` does."""
    import pybullet

    spec = cam.spec
    yaw = pose.yaw + spec.yaw_offset_rad
    eye = cam.optical_centre(pose)
    cp, sp = math.cos(spec.pitch_rad), math.sin(spec.pitch_rad)
    target = [eye[0] + cp * math.cos(yaw), eye[1] + cp * math.sin(yaw), eye[2] - sp]
    client = cam.world.client
    view = pybullet.computeViewMatrix(list(eye), target, [0.0, 0.0, 1.0], physicsClientId=client)
    _, _, rgba, zbuf, seg = pybullet.getCameraImage(
        spec.width_px,
        spec.height_px,
        view,
        cam._projection,
        shadow=0,
        renderer=pybullet.ER_TINY_RENDERER,
        physicsClientId=client,
    )
    h, w = spec.height_px, spec.width_px
    return (
        np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4),
        np.asarray(zbuf, dtype=np.float32).reshape(h, w),
        np.asarray(seg, dtype=np.int32).reshape(h, w),
        (eye[0], eye[1]),
        yaw,
    )


def frames_equal(a: tuple[npt.NDArray[np.generic], ...], b: tuple[npt.NDArray[np.generic], ...]) -> bool:
    """Whether two tuples of arrays have the same dtypes, shapes and bytes."""
    return all(
        x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes()
        for x, y in zip(a, b, strict=True)
    )


def random_poses(rng: np.random.Generator, sim: Simulation, count: int) -> list[Pose2D]:
    """``count`` poses spread over the scene's bounds (and a metre beyond)."""
    x0, y0, x1, y1 = sim.scene.bounds
    return [
        Pose2D(*(float(v) for v in rng.uniform([x0 - 1, y0 - 1, -4.0], [x1 + 1, y1 + 1, 4.0])))
        for _ in range(count)
    ]


# ------------------------------------------------------------------------------ workloads
def random_footprints(rng: np.random.Generator, count: int, extent_m: float) -> Footprints:
    """``count`` rotated rectangles (0.1-5 m sides, 0-2 m high bottoms) in an ``extent_m`` square."""
    yaw = rng.uniform(-math.pi, math.pi, count)
    z_min = np.where(rng.random(count) < 0.2, rng.uniform(0.0, 2.0, count), 0.0)
    return Footprints(
        centre=rng.uniform(0.0, extent_m, (count, 2)),
        half=rng.uniform(0.05, 2.5, (count, 2)),
        cos=np.cos(yaw),
        sin=np.sin(yaw),
        z_min=z_min,
        z_max=z_min + rng.uniform(0.1, 2.0, count),
        kind=np.zeros(count, dtype=np.int64),
        index=np.arange(count, dtype=np.int64),
    )


def random_grid(rng: np.random.Generator, shape: tuple[int, int], occupied: float) -> OccupancyGrid:
    """A 0.1 m grid whose cells are OCCUPIED with probability ``occupied``, else FREE or UNKNOWN."""
    res = 0.1
    grid = OccupancyGrid.from_bounds((0.0, 0.0, shape[1] * res, shape[0] * res), res, margin_m=0.0)
    p = [0.3 * (1.0 - occupied), 0.7 * (1.0 - occupied), occupied]
    grid.state[:] = rng.choice(np.array([-1, 0, 1], dtype=np.int8), size=grid.state.shape, p=p)
    return grid


def random_graph(rng: np.random.Generator, nodes: int, extent: float) -> VisibilityGraph:
    """A graph whose node arrays hold ``nodes`` random positions, corners and sides (grid coordinates)."""
    graph = VisibilityGraph(16, 1.0, 60.0, 2.0)
    graph.alive = np.ones(nodes, dtype=bool)
    for name in ("pos", "_corner", "_prev", "_next", "_oprev", "_onext"):
        setattr(graph, name, rng.uniform(0.0, extent, (nodes, 2)))
    graph._tip = rng.random(nodes) < 0.05
    return graph


def mark_wedge_numpy(
    viewed: BoolArray,
    steps: FloatArray,
    resolution: float,
    origin: tuple[float, float],
    view_range_m: float,
    pose: Pose2D,
    scan: LaserScan,
    yaw: float,
    hfov: float,
) -> bool:
    """Peer of ``skills.view_coverage.ViewCoverage.mark_wedge`` (marks ``viewed`` in place)."""
    angles = pose.yaw + np.asarray(scan.angles, dtype=np.float64)
    keep = np.abs(wrap_angle(angles - yaw)) <= 0.5 * hfov
    if not keep.any():
        return False
    ranges = np.asarray(scan.ranges, dtype=np.float64)[keep]
    reach = np.where(np.isfinite(ranges) & (ranges > 0.0), ranges, np.inf)
    along = steps[None, :] <= np.minimum(reach, view_range_m)[:, None]
    beams, idx = np.nonzero(along)
    s = steps[idx]
    kept = angles[keep][beams]
    xy = np.stack([pose.x + s * np.cos(kept), pose.y + s * np.sin(kept)], axis=-1)
    rows, cols = world_to_cells(xy, resolution, origin).T
    h, w = viewed.shape
    inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
    rows, cols = rows[inside], cols[inside]
    if viewed[rows, cols].all():
        return False
    viewed[rows, cols] = True
    return True


def random_wedges(rng: np.random.Generator, count: int) -> list[tuple[Pose2D, LaserScan, float]]:
    """``count`` (pose, 720-beam scan, camera yaw) on a 60 m square: random ranges 0.2-25 m or none."""
    angles = np.linspace(-math.pi, math.pi, 720, endpoint=False)
    wedges = []
    for _ in range(count):
        pose = Pose2D(float(rng.uniform(0, 60)), float(rng.uniform(0, 60)), float(rng.uniform(-4, 4)))
        ranges = rng.uniform(0.2, 25.0, 720)
        ranges[rng.random(720) < 0.2] = math.inf
        wedges.append((pose, LaserScan(angles, ranges, 20.0), float(pose.yaw + rng.uniform(-3.2, 3.2))))
    return wedges


def building_state(rng: np.random.Generator, shape: tuple[int, int]) -> npt.NDArray[np.int8]:
    """A ``shape`` state of 5 x 7 m rooms (0.1 m cells) with 0.9 m doors, 1 % clutter, unknown border."""
    state = np.full(shape, -1, dtype=np.int8)
    h, w = shape
    state[10 : h - 10, 10 : w - 10] = FREE
    for r in range(10, h - 9, 50):
        state[r, 10 : w - 9] = OCCUPIED
        for c in range(20, w - 10, 70):
            state[r, c : c + 9] = FREE
    for c in range(10, w - 9, 70):
        state[10 : h - 9, c] = OCCUPIED
        for r in range(20, h - 10, 50):
            state[r : r + 9, c] = FREE
    clutter = (rng.random(shape) < 0.01) & (state == FREE)
    state[clutter] = OCCUPIED
    return state


def random_paths(rng: np.random.Generator, count: int, waypoints: int) -> list[FloatArray]:
    """``count`` random walks of ``waypoints`` points, 0.01-3 m steps (metres)."""
    return [np.cumsum(rng.normal(size=(waypoints, 2)) * rng.uniform(0.01, 3.0), axis=0) for _ in range(count)]


def _record(
    name: str, workload: str, ours: Callable[[], object], peer: Callable[[], object], repeats: int, same: bool
) -> BenchRecord:
    ours_ms, _ = median_ms(ours, repeats)
    peer_ms, _ = median_ms(peer, repeats)
    return BenchRecord(
        "hotpaths", f"{name}: {workload}", ours_ms, "numpy (previous)", peer_ms, {"identical": same}
    )


def run(quick: bool = False) -> list[BenchRecord]:
    """All hot-path records (``quick``: fewer inputs and repeats)."""
    rng = np.random.default_rng(0)
    repeats = 3 if quick else 15
    records = []

    # Path follower: one projection + look-ahead point per sub-step.
    paths = random_paths(rng, 50 if quick else 400, 6)
    poses = [Pose2D(float(p[0, 0] + rng.normal()), float(p[0, 1] + rng.normal()), 0.0) for p in paths]
    prepared = [(pts, _arc_lengths(pts)) for pts in (_clean_path(p) for p in paths)]

    def ours_follow() -> list[object]:
        return [
            (_project(pts, cum, np.array([q.x, q.y]), 0.3), _point_at(pts, cum, 0.9).tolist())
            for (pts, cum), q in zip(prepared, poses, strict=True)
        ]

    def peer_follow() -> list[object]:
        return [
            (project_numpy(pts, cum, np.array([q.x, q.y]), 0.3), point_at_numpy(pts, cum, 0.9).tolist())
            for (pts, cum), q in zip(prepared, poses, strict=True)
        ]

    follower = PathFollower()
    for path, pose in zip(paths, poses, strict=True):
        follower.command(pose, path)  # compiles the kernels before timing
    records.append(
        _record(
            "follower",
            f"{len(paths)} projections",
            ours_follow,
            peer_follow,
            repeats,
            ours_follow() == peer_follow(),
        )
    )

    # World clearance: each robot sub-step.
    fp = random_footprints(rng, 81, 60.0)
    pts = rng.uniform(-5.0, 65.0, (200 if quick else 2000, 2)).tolist()
    from sim.world import _nearest_signed_distance

    def ours_clear() -> list[float]:
        return [
            float(_nearest_signed_distance(fp.centre, fp.half, fp.cos, fp.sin, fp.z_min, x, y, 0.7))
            for x, y in pts
        ]

    def peer_clear() -> list[float]:
        return [clearance_numpy(fp, x, y, 0.7) for x, y in pts]

    records.append(
        _record(
            "clearance",
            f"{len(pts)} points, 81 bodies",
            ours_clear,
            peer_clear,
            repeats,
            ours_clear() == peer_clear(),
        )
    )

    # IsPathClear: a path of 200 points on a 0.1 m grid.
    grid = random_grid(rng, (400, 400), 0.01)
    path_pts = rng.uniform(5.0, 35.0, (200, 2))
    same = bool(
        np.array_equal(blocked_points(grid, path_pts, 0.2), blocked_points_numpy(grid, path_pts, 0.2))
    )
    records.append(
        _record(
            "path_clear",
            "200 points, 0.2 m clearance",
            lambda: blocked_points(grid, path_pts, 0.2),
            lambda: blocked_points_numpy(grid, path_pts, 0.2),
            repeats,
            same,
        )
    )

    # Sensors in the outdoor factory: one LiDAR scan, one camera frame's post-processing.
    with Simulation.create("factory", "spot") as sim:
        lidar, cam = sim.robot.lidar, sim.robot.cameras[0]
        poses = random_poses(rng, sim, 20 if quick else 200)
        same = all(np.array_equal(lidar._scan_analytic(q), scan_analytic_numpy(lidar, q)) for q in poses)
        records.append(
            _record(
                "lidar",
                f"{len(poses)} scans of 720 beams, factory",
                lambda: [lidar._scan_analytic(q) for q in poses],
                lambda: [scan_analytic_numpy(lidar, q) for q in poses],
                repeats,
                same,
            )
        )
        raws = [render_raw(cam, q) for q in poses]
        same = all(frames_equal(finish_frame_compiled(cam, r), finish_frame_numpy(cam, r)) for r in raws)
        records.append(
            _record(
                "camera",
                f"{len(raws)} frames of 112x84 px, factory",
                lambda: [finish_frame_compiled(cam, r) for r in raws],
                lambda: [finish_frame_numpy(cam, r) for r in raws],
                repeats,
                same,
            )
        )

    # Visibility graph: tangency of candidate pairs, pairs crossing an update's boxes.
    graph = random_graph(rng, 3000, 500.0)
    m = 5000 if quick else 50000
    nodes = rng.integers(0, 3000, m)
    points = rng.uniform(0.0, 500.0, (m, 2))
    same = bool(np.array_equal(graph.tangent_at(nodes, points), tangent_numpy(graph, nodes, points)))
    records.append(
        _record(
            "tangent",
            f"{m} node/point pairs",
            lambda: graph.tangent_at(nodes, points),
            lambda: tangent_numpy(graph, nodes, points),
            repeats,
            same,
        )
    )
    graph._cand_i, graph._cand_j = rng.integers(0, 3000, m), rng.integers(0, 3000, m)
    boxes = [CellBox(int(r), int(r + 10), int(c), int(c + 10)) for r, c in rng.integers(0, 490, (15, 2))]
    ours_c, peer_c = graph._crossing(boxes), crossing_numpy(graph, boxes)
    same = all(np.array_equal(a, b) for a, b in zip(ours_c, peer_c, strict=True))
    records.append(
        _record(
            "crossing",
            f"{m} candidate pairs, 15 boxes",
            lambda: graph._crossing(boxes),
            lambda: crossing_numpy(graph, boxes),
            repeats,
            same,
        )
    )
    # View coverage: one camera's wedge marked per frame (five 90-degree cameras at 1 Hz).
    wedges = random_wedges(rng, 40 if quick else 300)
    coverage = ViewCoverage((600, 600), 0.1, (0.0, 0.0))
    steps, view_range = coverage._steps, coverage.params.view_range_m
    hfov = math.radians(90.0)
    peer_viewed = np.zeros((600, 600), dtype=bool)
    flags = [coverage.mark_wedge(q, scan, yaw, hfov) for q, scan, yaw in wedges]
    peer_flags = [
        mark_wedge_numpy(peer_viewed, steps, 0.1, (0.0, 0.0), view_range, q, scan, yaw, hfov)
        for q, scan, yaw in wedges
    ]
    same = flags == peer_flags and bool(np.array_equal(coverage.viewed, peer_viewed))
    records.append(
        _record(
            "wedge",
            f"{len(wedges)} wedges of 720-beam scans, 0.1 m cells",
            lambda: [coverage.mark_wedge(q, scan, yaw, hfov) for q, scan, yaw in wedges],
            lambda: [
                mark_wedge_numpy(peer_viewed, steps, 0.1, (0.0, 0.0), view_range, q, scan, yaw, hfov)
                for q, scan, yaw in wedges
            ],
            repeats,
            same,
        )
    )

    # Room segmentation's doorway step (every 15 s of view coverage) on a walled 0.1 m map.
    state = building_state(rng, (500, 700))
    args = (10.0, 3.0, 12)  # 1 m walls, 0.3 m thick, 1.2 m doors at 0.1 m
    same = bool(np.array_equal(doorway_mask(state, *args), doorway_cells_numpy(state, *args)))
    records.append(
        _record(
            "doorways",
            f"{state.shape[0]}x{state.shape[1]} cells, walled rooms",
            lambda: doorway_mask(state, *args),
            lambda: doorway_cells_numpy(state, *args),
            repeats,
            same,
        )
    )
    return records
