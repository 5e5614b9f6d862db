"""The episode judge: which reports found which targets, success, the failure cause and SPL.

Ground truth only (the agent never sees any of it). A report *counts* for a target when the robot
centre is within the episode's success radius of an object matching the target (its id, or its
label) - of the object's footprint, its nearest point, as object-goal benchmarks measure (a 2 m
fishing rod is reached from beside either end, not only from its middle) - and that object is in
line of sight from the robot on the ground-truth raster (walls and
furniture block sight; the object's own footprint and the furniture it stands on do not). A report
that counts for no still-unfound target is a false report. An episode succeeds when every target
is reported before the time limit with no false report (DESIGN.md).

All positions are map-frame metres, yaw radians, times simulated seconds.
"""

from __future__ import annotations

import functools
import itertools
import logging
import math
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import numpy.typing as npt
from scipy import sparse
from scipy.sparse import csgraph

from executive.episode import FailureCause, max_time_usage_ratio, success_weighted_path_length
from sim.geometry import (
    GeometryError,
    cell_of,
    distance_to_footprint,
    rasterize_obstacles,
    reachable_free,
    rotated_extent,
)
from sim.scenes import Box, Scene, SceneObject
from sim.tasks import EpisodeSpec, normalize_name, objects_matching

_log = logging.getLogger(__name__)

JUDGE_CAUSES = frozenset({
    FailureCause.TIMEOUT.value,
    FailureCause.FALSE_REPORT.value,
    FailureCause.NEVER_SAW_TARGET.value,
    FailureCause.SAW_BUT_NOT_REPORTED.value,
})
"""The causes the judge decides itself; any other cause the executive passes (stuck, planner_failure,
reasoner_failure, cancelled, exception:<path>) wins over them."""

# Slack (metres / seconds) for values that sit exactly on the radius or the deadline.
_EPS = 1e-9


@dataclass(frozen=True)
class Report:
    """One "found it" report of the agent.

    Attributes:
        target: what the agent says it found, in its own words (the plan's noun); only breaks ties
            between targets the report could count for.
        node_id: the agent's scene-graph node it reported, or ``None``.
        robot_pose: the robot's map-frame pose ``(x, y, yaw)`` when it reported, metres and radians.
        t: when it reported, simulated seconds since the episode start.
        object_xy: where the agent believes the object is, map-frame metres, or ``None``; breaks
            ties between objects the report could count for.
    """

    target: str
    node_id: str | None
    robot_pose: tuple[float, float, float]
    t: float
    object_xy: tuple[float, float] | None = None


@dataclass(frozen=True)
class JudgeParams:
    """Parameters of the judge (the same for every method).

    Attributes:
        sight_resolution_m: cell size of the line-of-sight raster, metres.
        grid_resolution_m: cell size of the reachable grid the shortest tour is measured on, metres.
        robot_radius_m: the robot's footprint radius, metres (the clearance of the shortest tour).
    """

    sight_resolution_m: float = 0.05
    grid_resolution_m: float = 0.1
    robot_radius_m: float = 0.35


@dataclass(frozen=True)
class Judgement:
    """The judge's verdict on one episode.

    Attributes:
        success: every target reported before the limit, and no false report.
        targets_total: number of targets of the episode.
        targets_found: number of targets a report counted for (before the limit).
        false_reports: reports that counted for no unfound target (before the limit).
        late_reports: reports made after the limit (ignored otherwise).
        matched: target -> id of the object its report was matched to.
        failure_cause: ``None`` on success, else a DESIGN.md failure cause.
        shortest_path_m: the shortest collision-free tour from the start through one instance of
            each target, metres, or ``None`` if some target cannot be reached.
        spl: success weighted by path length, ``S * l / max(l, p)``.
        mtur: time used over the limit, 1.0 on failure.
    """

    success: bool
    targets_total: int
    targets_found: int
    false_reports: int
    late_reports: int
    matched: Mapping[str, str]
    failure_cause: str | None
    shortest_path_m: float | None
    spl: float
    mtur: float
    details: Mapping[str, object] = field(default_factory=dict)

    def record_fields(self) -> dict[str, object]:
        """The EPISODE record fields (DESIGN.md) the judge decides, ready to merge into a record."""
        return {
            "success": self.success,
            "targets_total": self.targets_total,
            "targets_found": self.targets_found,
            "false_reports": self.false_reports,
            "shortest_path_m": None if self.shortest_path_m is None else round(self.shortest_path_m, 3),
            "spl": round(self.spl, 4),
            "mtur": round(self.mtur, 4),
            "failure_cause": self.failure_cause,
        }


def judge_episode(
    scene: Scene,
    spec: EpisodeSpec,
    reports: Sequence[Report],
    seen_object_ids: Collection[str],
    trajectory_length_m: float,
    time_s: float,
    *,
    executive_cause: str | None = None,
    params: JudgeParams | None = None,
) -> Judgement:
    """Judge one episode from the agent's reports and what its cameras saw.

    Args:
        scene: the episode's scene, with the episode's start pose (see :func:`sim.tasks.episode_scene`).
        spec: the episode (targets, time limit, success radius).
        reports: the agent's reports, in any order (they are judged in time order).
        seen_object_ids: ids of the scene objects that appeared in any camera's segmentation.
        trajectory_length_m: the path the robot drove, metres.
        time_s: the episode's duration, simulated seconds.
        executive_cause: the failure cause the executive recorded, if any. ``stuck``,
            ``planner_failure``, ``reasoner_failure``, ``cancelled`` and ``exception:<path>`` win
            over the judge's own causes; ``timeout`` only tells the judge that time ran out.
        params: judge parameters (defaults: :class:`JudgeParams`).

    Returns:
        The :class:`Judgement`. Failure causes, first that applies: the executive's cause (above);
        ``false_report``; ``never_saw_target`` (an unfound target none of whose objects was ever
        seen); ``timeout`` (time ran out, or a report came after the limit); otherwise
        ``saw_but_not_reported`` (the agent stopped before the limit without reporting a target it
        had seen).
    """
    params = params or JudgeParams()
    sight = sight_raster(scene, params.sight_resolution_m)
    matched: dict[str, str] = {}
    false_reports = late_reports = 0
    for report in sorted(reports, key=lambda r: r.t):
        if report.t > spec.time_limit_s + _EPS:
            late_reports += 1
            continue
        choice = _match_report(scene, spec, report, matched, sight)
        if choice is None:
            false_reports += 1
            _log.debug("%s: false report %r at %s", spec.episode_id, report.target, report.robot_pose)
        else:
            matched[choice[0]] = choice[1]
    success = len(matched) == len(spec.targets) and false_reports == 0
    timed_out = (
        time_s >= spec.time_limit_s - _EPS
        or late_reports > 0
        or executive_cause == FailureCause.TIMEOUT.value
    )
    cause = None if success else _failure_cause(
        scene, spec, matched, false_reports, set(seen_object_ids), timed_out, executive_cause
    )
    shortest = episode_shortest_path_m(scene, spec, params)
    return Judgement(
        success=success,
        targets_total=len(spec.targets),
        targets_found=len(matched),
        false_reports=false_reports,
        late_reports=late_reports,
        matched=matched,
        failure_cause=cause,
        shortest_path_m=shortest,
        spl=success_weighted_path_length(success, shortest, trajectory_length_m),
        mtur=max_time_usage_ratio(success, time_s, spec.time_limit_s),
    )


def episode_shortest_path_m(
    scene: Scene, spec: EpisodeSpec, params: JudgeParams | None = None
) -> float | None:
    """The SPL reference length of an episode (:func:`shortest_tour_m`), ``None`` if unreachable."""
    params = params or JudgeParams()
    return shortest_tour_m(scene, spec.targets, spec.success_radius_m, params)


def _match_report(
    scene: Scene, spec: EpisodeSpec, report: Report, matched: Mapping[str, str], sight: SightRaster
) -> tuple[str, str] | None:
    """The (target, object id) the report counts for, or ``None`` for a false report.

    Among several candidates: a target or object the report's words name first, then the object
    nearest the agent's claimed position (or the robot), then the target listed first.
    """
    x, y = report.robot_pose[0], report.robot_pose[1]
    used = set(matched.values())
    words = normalize_name(report.target)
    best: tuple[tuple[int, float, int], str, str] | None = None
    for index, target in enumerate(spec.targets):
        if target in matched:
            continue
        for obj in objects_matching(scene, target):
            if obj.id in used:
                continue
            distance = float(distance_to_footprint(x, y, obj.position, (obj.size[0], obj.size[1]), obj.yaw))
            if distance > spec.success_radius_m + _EPS or not sight.in_sight(x, y, obj):
                continue
            named = words in (normalize_name(target), normalize_name(obj.label), normalize_name(obj.id))
            ref = report.object_xy or (x, y)
            key = (0 if named else 1, math.hypot(obj.position[0] - ref[0], obj.position[1] - ref[1]), index)
            if best is None or key < best[0]:
                best = (key, target, obj.id)
    return None if best is None else (best[1], best[2])


def _failure_cause(
    scene: Scene,
    spec: EpisodeSpec,
    matched: Mapping[str, str],
    false_reports: int,
    seen: set[str],
    timed_out: bool,
    executive_cause: str | None,
) -> str:
    if executive_cause is not None and executive_cause not in JUDGE_CAUSES:
        return executive_cause
    if false_reports > 0:
        return FailureCause.FALSE_REPORT.value
    missing = [target for target in spec.targets if target not in matched]
    if any(not any(obj.id in seen for obj in objects_matching(scene, t)) for t in missing):
        return FailureCause.NEVER_SAW_TARGET.value
    if timed_out:
        return FailureCause.TIMEOUT.value
    return FailureCause.SAW_BUT_NOT_REPORTED.value


class SightRaster:
    """Line of sight on the ground-truth raster: walls and furniture block it, objects do not.

    The object looked at is visible through its own footprint and through the furniture it stands
    on (the furniture whose box contains its centre), so an object on a table or hung on a wall is
    not hidden by what holds it.

    Args:
        scene: the scene.
        resolution_m: cell size, metres.
    """

    def __init__(self, scene: Scene, resolution_m: float) -> None:
        self.resolution = resolution_m
        self.walls, self.origin = rasterize_obstacles(
            replace(scene, furniture=()), resolution_m, include_objects=False
        )
        self.furniture, _ = rasterize_obstacles(replace(scene, walls=()), resolution_m, include_objects=False)
        self.blocked = self.walls | self.furniture
        self._supports: dict[str, tuple[Box, ...]] = {}
        for obj in scene.objects:
            px, py = obj.position
            self._supports[obj.id] = tuple(
                item.box for item in scene.furniture
                if item.box[0] <= px <= item.box[2] and item.box[1] <= py <= item.box[3]
            )

    def in_sight(self, x: float, y: float, obj: SceneObject) -> bool:
        """Whether ``obj``'s centre is visible from map-frame point ``(x, y)`` metres."""
        rows, cols = self._segment_cells(x, y, obj.position[0], obj.position[1])
        hit = self.blocked[rows, cols]
        if not hit.any():
            return True
        rows, cols = rows[hit], cols[hit]
        ex, ey = rotated_extent(obj.size[0], obj.size[1], obj.yaw)
        px, py = obj.position
        cleared = self._cells_overlap(rows, cols, (px - ex, py - ey, px + ex, py + ey))
        on_support = np.zeros_like(cleared)
        for box in self._supports.get(obj.id, ()):
            on_support |= self._cells_overlap(rows, cols, box)
        # Support furniture clears only its own cells: a wall cell there still blocks.
        cleared |= on_support & ~self.walls[rows, cols]
        return bool(cleared.all())

    def _segment_cells(self, x0: float, y0: float, x1: float, y1: float) -> tuple[npt.NDArray[np.int64], ...]:
        # Samples every quarter cell: a wall at least one cell thick cannot slip between two.
        n = max(2, math.ceil(math.hypot(x1 - x0, y1 - y0) / (0.25 * self.resolution)) + 1)
        t = np.linspace(0.0, 1.0, n)
        cols = np.floor((x0 + t * (x1 - x0) - self.origin[0]) / self.resolution).astype(np.int64)
        rows = np.floor((y0 + t * (y1 - y0) - self.origin[1]) / self.resolution).astype(np.int64)
        h, w = self.blocked.shape
        inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        return rows[inside], cols[inside]

    def _cells_overlap(
        self, rows: npt.NDArray[np.int64], cols: npt.NDArray[np.int64], box: Box
    ) -> npt.NDArray[np.bool_]:
        x_lo = self.origin[0] + cols * self.resolution
        y_lo = self.origin[1] + rows * self.resolution
        slack = 1e-9
        overlap: npt.NDArray[np.bool_] = (
            (x_lo < box[2] + slack) & (x_lo + self.resolution > box[0] - slack)
            & (y_lo < box[3] + slack) & (y_lo + self.resolution > box[1] - slack)
        )
        return overlap


@functools.lru_cache(maxsize=16)
def _sight_raster(scene: Scene, resolution_m: float) -> SightRaster:
    return SightRaster(scene, resolution_m)


def sight_raster(scene: Scene, resolution_m: float) -> SightRaster:
    """The scene's :class:`SightRaster`, built once per scene geometry and resolution, per process."""
    # The start pose does not matter to sight: episodes with their own starts share one raster.
    return _sight_raster(replace(scene, start=(0.0, 0.0, 0.0)), resolution_m)


# ---------------------------------------------------------------------------------------------
# SPL: the shortest tour from the start through one instance of each target
# ---------------------------------------------------------------------------------------------

# 16-connected moves (row, col, intermediate cells that must be reachable too). Knight moves cut
# the 8-connected grid's worst-case overestimate of a straight line from 8.2 % to 2.7 %.
_MOVES: tuple[tuple[int, int, tuple[tuple[int, int], ...]], ...] = (
    (0, 1, ()),
    (1, 0, ()),
    (1, 1, ((0, 1), (1, 0))),
    (1, -1, ((0, -1), (1, 0))),
    (1, 2, ((0, 1), (1, 1))),
    (2, 1, ((1, 0), (1, 1))),
    (1, -2, ((0, -1), (1, -1))),
    (2, -1, ((1, 0), (1, -1))),
)


@dataclass(frozen=True)
class _ReachGraph:
    """The reachable cells of a scene (from its start) as an undirected, metre-weighted graph."""

    mask: npt.NDArray[np.bool_]
    origin: tuple[float, float]
    resolution: float
    index: npt.NDArray[np.int64]  # (H, W) node number of each reachable cell, -1 elsewhere
    graph: sparse.csr_matrix

    def node(self, row: int, col: int) -> int:
        return int(self.index[row, col])


@functools.lru_cache(maxsize=8)
def _reach_graph(scene: Scene, resolution_m: float, robot_radius_m: float) -> _ReachGraph:
    mask = reachable_free(scene, resolution_m, robot_radius_m)
    origin = (scene.bounds[0], scene.bounds[1])
    h, w = mask.shape
    index = np.full(mask.shape, -1, dtype=np.int64)
    index[mask] = np.arange(int(mask.sum()))
    padded = np.zeros((h + 4, w + 4), dtype=np.bool_)  # two cells of margin for knight moves
    padded[2:-2, 2:-2] = mask
    rows_all, cols_all = np.nonzero(mask)
    sources: list[npt.NDArray[np.int64]] = []
    targets: list[npt.NDArray[np.int64]] = []
    weights: list[npt.NDArray[np.float64]] = []
    for dr, dc, via in _MOVES:
        ok = padded[rows_all + 2 + dr, cols_all + 2 + dc]
        for vr, vc in via:
            ok &= padded[rows_all + 2 + vr, cols_all + 2 + vc]
        r, c = rows_all[ok], cols_all[ok]
        sources.append(index[r, c])
        targets.append(index[r + dr, c + dc])
        weights.append(np.full(r.shape, math.hypot(dr, dc) * resolution_m))
    n = int(mask.sum())
    graph = sparse.csr_matrix(
        (np.concatenate(weights), (np.concatenate(sources), np.concatenate(targets))), shape=(n, n)
    )
    return _ReachGraph(mask, origin, resolution_m, index, graph)


def target_cell(
    graph: _ReachGraph, obj: SceneObject, success_radius_m: float, sight: SightRaster
) -> tuple[int, int] | None:
    """The reachable cell that stands for reaching ``obj``: the one nearest the object's centre
    among those within the success radius of its footprint from which it is in sight; ``None`` if
    there is none, i.e. the object cannot be reported from anywhere the robot can go."""
    px, py = obj.position
    res = graph.resolution
    span = math.ceil((success_radius_m + 0.5 * math.hypot(obj.size[0], obj.size[1])) / res) + 1
    r0, c0 = cell_of(px, py, graph.origin, res)
    h, w = graph.mask.shape
    rows = np.arange(max(r0 - span, 0), min(r0 + span + 1, h))
    cols = np.arange(max(c0 - span, 0), min(c0 + span + 1, w))
    if not (rows.size and cols.size):
        return None
    rr, cc = np.meshgrid(rows, cols, indexing="ij")
    xs = graph.origin[0] + (cc + 0.5) * res
    ys = graph.origin[1] + (rr + 0.5) * res
    dist = np.hypot(xs - px, ys - py)
    reach = distance_to_footprint(xs, ys, obj.position, (obj.size[0], obj.size[1]), obj.yaw)
    near = graph.mask[rr, cc] & (reach <= success_radius_m)
    for k in np.argsort(dist[near], kind="stable"):
        if sight.in_sight(float(xs[near][k]), float(ys[near][k]), obj):
            return int(rr[near][k]), int(cc[near][k])
    _log.debug("no reachable cell within %.2f m sees %s", success_radius_m, obj.id)
    return None


@dataclass(frozen=True)
class TourStop:
    """One stop of the shortest tour: the target, the instance chosen for it, where it is reached.

    Attributes:
        target: the target name as the episode gives it.
        object_id: the scene object visited for it.
        object_xy: that object's position, map frame, metres.
        reach_xy: the reachable cell centre the tour reaches it at (within the success radius, in
            sight of the object), map frame, metres.
    """

    target: str
    object_id: str
    object_xy: tuple[float, float]
    reach_xy: tuple[float, float]


@dataclass(frozen=True)
class Tour:
    """The shortest tour from the start through one instance of each target.

    Attributes:
        length_m: its length, metres.
        stops: the stops in visiting order.
    """

    length_m: float
    stops: tuple[TourStop, ...]


def shortest_tour_m(
    scene: Scene, targets: Sequence[str], success_radius_m: float, params: JudgeParams | None = None
) -> float | None:
    """The shortest collision-free tour from ``scene.start`` through one instance of each target, metres.

    Approximation (documented in docs/benchmark.md): the robot is a disc of
    ``params.robot_radius_m`` on a grid of ``params.grid_resolution_m`` cells; each object is
    "reached" at one fixed cell, the nearest reachable cell within the success radius that sees
    it (instances that no such cell sees are skipped); distances are 16-connected grid geodesics between those
    cells (one multi-source Dijkstra), and every visiting order and instance choice is tried
    (Held-Karp over the targets). The tour ends at the last target; it does not return.

    Returns:
        The length in metres, or ``None`` when a target has no instance that can be reported from a
        reachable cell, or the start is not free (logged).
    """
    tour = shortest_tour(scene, targets, success_radius_m, params)
    return None if tour is None else tour.length_m


def shortest_tour(
    scene: Scene, targets: Sequence[str], success_radius_m: float, params: JudgeParams | None = None
) -> Tour | None:
    """The tour of :func:`shortest_tour_m` with its stops (the ``oracle`` method drives it).

    Returns:
        The tour, or ``None`` when it does not exist (see :func:`shortest_tour_m`).
    """
    params = params or JudgeParams()
    try:
        return _shortest_tour_cached(scene, tuple(targets), float(success_radius_m), params)
    except GeometryError as exc:
        _log.warning("no shortest tour in %s: %s", scene.name, exc)
        return None


@functools.lru_cache(maxsize=256)
def _shortest_tour_cached(
    scene: Scene, targets: tuple[str, ...], success_radius_m: float, params: JudgeParams
) -> Tour | None:
    graph = _reach_graph(scene, params.grid_resolution_m, params.robot_radius_m)
    sight = sight_raster(scene, params.sight_resolution_m)
    start_rc = cell_of(scene.start[0], scene.start[1], graph.origin, graph.resolution)
    nodes = [graph.node(*start_rc)]
    stops: list[TourStop | None] = [None]  # per position in `nodes`: the stop it stands for
    groups: list[list[int]] = []  # per target: positions in `nodes` of its instances
    res = graph.resolution
    for target in targets:
        group = []
        for obj in objects_matching(scene, target):
            rc = target_cell(graph, obj, success_radius_m, sight)
            if rc is not None:
                group.append(len(nodes))
                nodes.append(graph.node(*rc))
                reach = (graph.origin[0] + (rc[1] + 0.5) * res, graph.origin[1] + (rc[0] + 0.5) * res)
                stops.append(TourStop(target, obj.id, (obj.position[0], obj.position[1]), reach))
        if not group:
            return None
        groups.append(group)
    dist = csgraph.dijkstra(graph.graph, directed=False, indices=nodes)[:, nodes]
    best, order = _held_karp(dist, groups)
    if not math.isfinite(best):
        return None
    chosen = [stops[node] for node in order]
    return Tour(best, tuple(stop for stop in chosen if stop is not None))


def _held_karp(dist: npt.NDArray[np.float64], groups: Sequence[Sequence[int]]) -> tuple[float, list[int]]:
    """Shortest open path from node 0 visiting one node of every group (exact, exponential in groups).

    Returns:
        Its length (``inf`` when there is none) and the visited nodes in order (node 0 excluded).
    """
    k = len(groups)
    # cost[(mask, node)]: shortest path from 0 that covers the groups in `mask` and ends at `node`;
    # parent[(mask, node)]: the node before it on that path (-1: it follows node 0).
    cost: dict[tuple[int, int], float] = {}
    parent: dict[tuple[int, int], int] = {}
    for g, group in enumerate(groups):
        for node in group:
            cost[(1 << g, node)] = float(dist[0, node])
            parent[(1 << g, node)] = -1
    for size in range(2, k + 1):
        for combo in itertools.combinations(range(k), size):
            mask = sum(1 << g for g in combo)
            for g in combo:
                rest = mask & ~(1 << g)
                for node in groups[g]:
                    best, before = math.inf, -1
                    for h in combo:
                        if h == g:
                            continue
                        for prev in groups[h]:
                            if (rest, prev) in cost:
                                value = cost[(rest, prev)] + float(dist[prev, node])
                                if value < best:
                                    best, before = value, prev
                    cost[(mask, node)] = best
                    parent[(mask, node)] = before
    full = (1 << k) - 1
    ends = [(value, node) for (mask, node), value in cost.items() if mask == full]
    if not ends:
        return math.inf, []
    length, node = min(ends)
    if not math.isfinite(length):
        return math.inf, []
    order: list[int] = []
    mask = full
    group_of = {n: g for g, group in enumerate(groups) for n in group}
    while node != -1:
        order.append(node)
        before = parent[(mask, node)]
        mask &= ~(1 << group_of[node])
        node = before
    return length, order[::-1]


__all__ = [
    "JUDGE_CAUSES",
    "JudgeParams",
    "Judgement",
    "Report",
    "SightRaster",
    "Tour",
    "TourStop",
    "episode_shortest_path_m",
    "judge_episode",
    "shortest_tour",
    "shortest_tour_m",
    "sight_raster",
]
