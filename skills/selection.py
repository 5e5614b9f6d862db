"""Goal selection of VL-Nav (paper section 3.3), with hysteresis and a blacklist on top.

Section 3.3: among the instance-based target points farther than ``delta_reached`` from the robot,
take the one with the highest ``S_VL``; if there is none, take the frontier-based target point with
the highest ``S_NeSy`` that is farther than ``delta_reached``; if no candidate qualifies, hold.

Beyond the paper:

* hysteresis: the current goal is kept while a candidate of the same kind is still near where it
  was, unless the best candidate beats it by ``hysteresis_ratio`` (relative) and
  ``hysteresis_margin`` (absolute); without it, near-equal scores make the robot dither between
  goals. Instance-over-frontier priority is never overridden by hysteresis.
* a blacklist of goals that failed or proved unreachable: candidates within
  ``blacklist_radius_m`` of an entry are skipped, optionally until the entry expires.

All positions are map-frame metres; times are seconds on the mission clock.
"""

from __future__ import annotations

import enum
import logging
import math
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from memory.types import Pose2D

logger = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]


class GoalKind(enum.Enum):
    """What a :class:`GoalDecision` asks the robot to do."""

    INSTANCE = "instance"
    FRONTIER = "frontier"
    HOLD = "hold"


@dataclass(frozen=True)
class SelectionParams:
    """Parameters of goal selection.

    Attributes:
        delta_reached_m: candidates closer than this to the robot are not eligible (already
            reached), metres.
        use_instances: consider instance-based target points at all; ``False`` is the
            ``vlnav-no-ibtp`` ablation.
        hysteresis_ratio: a new goal replaces the current one only if its score exceeds the current
            goal's by this fraction of the current score, dimensionless (0 disables the relative
            part).
        hysteresis_margin: ...and by at least this absolute score difference, score units.
        goal_match_radius_m: the current goal still counts as a candidate when a candidate of the
            same kind lies within this distance of where it was, metres.
        blacklist_radius_m: candidates within this distance of a blacklisted goal are skipped,
            metres.
        blacklist_ttl_s: how long a blacklist entry lasts, seconds (``inf`` = for the whole
            mission; entries only expire when ``select`` is given the current time).
    """

    delta_reached_m: float = 1.0
    use_instances: bool = True
    hysteresis_ratio: float = 0.1
    hysteresis_margin: float = 0.0
    goal_match_radius_m: float = 1.0
    blacklist_radius_m: float = 1.0
    blacklist_ttl_s: float = math.inf

    def __post_init__(self) -> None:
        for name in (
            "delta_reached_m",
            "hysteresis_ratio",
            "hysteresis_margin",
            "goal_match_radius_m",
            "blacklist_radius_m",
        ):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)}")
        if self.blacklist_ttl_s <= 0:
            raise ValueError(f"blacklist_ttl_s must be > 0 s, got {self.blacklist_ttl_s}")


def _points(xy: npt.ArrayLike) -> FloatArray:
    pts = np.asarray(xy, dtype=np.float64)
    if pts.size == 0:
        return np.zeros((0, 2), dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"points must have shape (N, 2), got {pts.shape}")
    return pts


def _scores(values: npt.ArrayLike, count: int, what: str) -> FloatArray:
    arr = np.asarray(values, dtype=np.float64).reshape(-1)
    if len(arr) != count:
        raise ValueError(f"{what} has {len(arr)} entries for {count} points")
    return arr


@dataclass(frozen=True)
class InstanceCandidates:
    """Instance-based target points (IBTP, sec. 3.2.2) offered to selection.

    Attributes:
        xy: ``(M, 2)`` instance centres, map frame, metres.
        s_vl: ``(M,)`` their ``S_VL`` (eq. 3, assigned at detection; the detection confidence
            may stand in), in ``[0, 1]``.
        ids: ``(M,)`` int64 caller ids (e.g. scene-graph node ids); :meth:`of` defaults them to
            ``0..M-1``.
    """

    xy: FloatArray
    s_vl: FloatArray
    ids: npt.NDArray[np.int64]

    @staticmethod
    def of(xy: npt.ArrayLike, s_vl: npt.ArrayLike, ids: npt.ArrayLike | None = None) -> InstanceCandidates:
        """Validated candidates from plain arrays."""
        pts = _points(xy)
        scores = _scores(s_vl, len(pts), "s_vl")
        id_arr = np.arange(len(pts), dtype=np.int64) if ids is None else np.asarray(ids, dtype=np.int64)
        _scores(id_arr, len(pts), "ids")
        return InstanceCandidates(pts, scores, id_arr.reshape(-1))

    @staticmethod
    def none() -> InstanceCandidates:
        """No instance candidates."""
        return InstanceCandidates.of(np.zeros((0, 2)), np.zeros(0))


@dataclass(frozen=True)
class FrontierCandidates:
    """Frontier-based target points (sec. 3.2.1) with their scores.

    Attributes:
        xy: ``(N, 2)`` frontier points, map frame, metres.
        s_nesy: ``(N,)`` their ``S_NeSy`` (eq. 8) at selection time.
        terms: per-point score terms shown with the decision (name -> ``(N,)``), e.g. ``s_vl``,
            ``s_dist``, ``s_unknown`` from :class:`skills.scoring.FrontierScores`.
    """

    xy: FloatArray
    s_nesy: FloatArray
    terms: dict[str, FloatArray] = field(default_factory=dict)

    @staticmethod
    def of(
        xy: npt.ArrayLike, s_nesy: npt.ArrayLike, terms: dict[str, npt.ArrayLike] | None = None
    ) -> FrontierCandidates:
        """Validated candidates from plain arrays."""
        pts = _points(xy)
        scores = _scores(s_nesy, len(pts), "s_nesy")
        checked = {name: _scores(v, len(pts), name) for name, v in (terms or {}).items()}
        return FrontierCandidates(pts, scores, checked)

    @staticmethod
    def none() -> FrontierCandidates:
        """No frontier candidates."""
        return FrontierCandidates.of(np.zeros((0, 2)), np.zeros(0))


@dataclass(frozen=True)
class GoalDecision:
    """The outcome of one selection.

    Attributes:
        kind: INSTANCE, FRONTIER or HOLD.
        xy: ``(2,)`` goal position, map frame, metres; the robot's own position for HOLD.
        index: index of the chosen candidate in the arrays given to ``select``; -1 for HOLD.
        candidate_id: the instance's caller id for INSTANCE, otherwise -1.
        score: ``S_VL`` (INSTANCE) or ``S_NeSy`` (FRONTIER) of the choice; 0 for HOLD.
        terms: the chosen candidate's score terms (name -> value).
        reason: why this goal was chosen, for logs and the tree view.
    """

    kind: GoalKind
    xy: FloatArray
    index: int
    candidate_id: int
    score: float
    terms: dict[str, float]
    reason: str

    @property
    def is_hold(self) -> bool:
        """True when no goal qualified."""
        return self.kind is GoalKind.HOLD


@dataclass(frozen=True)
class BlacklistEntry:
    """A goal not to choose again: where (map frame, metres), when (s) and why."""

    xy: tuple[float, float]
    t: float
    reason: str


class Blacklist:
    """Goals that failed or proved unreachable; candidates near an active entry are skipped.

    Args:
        radius_m: candidates within this distance of an entry are blocked, metres.
        ttl_s: lifetime of an entry, seconds (``inf`` = never expires).
    """

    def __init__(self, radius_m: float, ttl_s: float = math.inf) -> None:
        self.radius_m = float(radius_m)
        self.ttl_s = float(ttl_s)
        self.entries: list[BlacklistEntry] = []

    def add(self, xy: npt.ArrayLike, t: float, reason: str) -> None:
        """Blacklist the goal at ``xy`` (map frame, metres) from time ``t`` (s)."""
        point = np.asarray(xy, dtype=np.float64).reshape(2)
        self.entries.append(BlacklistEntry((float(point[0]), float(point[1])), float(t), reason))
        logger.info("blacklisted goal (%.2f, %.2f) at t=%.1f s: %s", point[0], point[1], t, reason)

    def active(self, now_s: float | None = None) -> list[BlacklistEntry]:
        """Entries still in force at ``now_s`` (all of them when ``now_s`` is None)."""
        if now_s is None:
            return list(self.entries)
        return [e for e in self.entries if now_s - e.t < self.ttl_s]

    def prune(self, now_s: float) -> None:
        """Drop the entries that have expired at ``now_s``."""
        self.entries = self.active(now_s)

    def blocked(self, points_xy: npt.ArrayLike, now_s: float | None = None) -> npt.NDArray[np.bool_]:
        """``(N,)`` whether each point lies within the radius of an active entry."""
        pts = _points(points_xy)
        entries = self.active(now_s)
        if not entries or len(pts) == 0:
            return np.zeros(len(pts), dtype=bool)
        centres = np.array([e.xy for e in entries], dtype=np.float64)
        d2 = ((pts[:, None, :] - centres[None, :, :]) ** 2).sum(axis=-1)
        return np.asarray((d2 <= self.radius_m**2).any(axis=1))

    def clear(self) -> None:
        """Forget every entry."""
        self.entries.clear()


def _hold(pose: Pose2D, reason: str) -> GoalDecision:
    return GoalDecision(GoalKind.HOLD, pose.xy, -1, -1, 0.0, {}, reason)


def _eligible(
    points: FloatArray, pose: Pose2D, delta_reached_m: float, blacklist: Blacklist | None, now_s: float | None
) -> npt.NDArray[np.bool_]:
    far = np.hypot(points[:, 0] - pose.x, points[:, 1] - pose.y) > delta_reached_m
    if blacklist is not None:
        far &= ~blacklist.blocked(points, now_s)
    return np.asarray(far)


def closest_frontier(
    pose: Pose2D,
    frontiers_xy: npt.ArrayLike,
    delta_reached_m: float = 1.0,
    blacklist: Blacklist | None = None,
    now_s: float | None = None,
) -> GoalDecision:
    """The ``frontier`` baseline: the nearest frontier point (Euclidean) beyond ``delta_reached_m``.

    Args:
        pose: robot pose, map frame.
        frontiers_xy: ``(N, 2)`` frontier points, map frame, metres.
        delta_reached_m: nearer points count as reached, metres.
        blacklist: points it blocks are skipped.
        now_s: current time for blacklist expiry, seconds (None: no entry expires).

    Returns:
        A FRONTIER decision (score = distance in metres, ties to the lower index), or HOLD.
    """
    pts = _points(frontiers_xy)
    ok = _eligible(pts, pose, delta_reached_m, blacklist, now_s)
    if not ok.any():
        return _hold(pose, "no frontier beyond delta_reached")
    dist = np.where(ok, np.hypot(pts[:, 0] - pose.x, pts[:, 1] - pose.y), np.inf)
    best = int(np.argmin(dist))
    return GoalDecision(
        GoalKind.FRONTIER,
        pts[best].copy(),
        best,
        -1,
        float(dist[best]),
        {"distance_m": float(dist[best])},
        "closest frontier",
    )


class GoalSelector:
    """Section 3.3 goal selection with hysteresis and a blacklist; one per mission (not shared).

    Args:
        params: selection parameters.
    """

    def __init__(self, params: SelectionParams | None = None) -> None:
        self.params = params or SelectionParams()
        self.blacklist_store = Blacklist(self.params.blacklist_radius_m, self.params.blacklist_ttl_s)
        self.current: GoalDecision | None = None

    def blacklist(self, xy: npt.ArrayLike, t: float, reason: str) -> None:
        """Never choose goals near ``xy`` (map frame, metres) again (until expiry); ``t`` in seconds.

        If the current goal is near ``xy`` it is dropped, so the next selection starts afresh.
        """
        self.blacklist_store.add(xy, t, reason)
        if self.current is not None and self.blacklist_store.blocked(self.current.xy[None, :]).any():
            self.current = None

    def reset(self) -> None:
        """Forget the current goal (e.g. a new subtask); the blacklist stays."""
        self.current = None

    def select(
        self,
        pose: Pose2D,
        instances: InstanceCandidates,
        frontiers: FrontierCandidates,
        now_s: float | None = None,
    ) -> GoalDecision:
        """Choose the next goal (paper section 3.3) and remember it as the current goal.

        Args:
            pose: robot pose, map frame.
            instances: instance-based target points with their ``S_VL``.
            frontiers: frontier-based target points with their ``S_NeSy``.
            now_s: current time for blacklist expiry, seconds (None: no entry expires).

        Returns:
            The decision; HOLD (at the robot's position) when no candidate qualifies.
        """
        p = self.params
        if now_s is not None:
            self.blacklist_store.prune(now_s)
        decision: GoalDecision | None = None
        if p.use_instances:
            ok = _eligible(instances.xy, pose, p.delta_reached_m, self.blacklist_store, now_s)
            if ok.any():
                decision = self._choose(
                    GoalKind.INSTANCE, instances.xy, instances.s_vl, ok, {}, instances.ids
                )
        if decision is None:
            ok = _eligible(frontiers.xy, pose, p.delta_reached_m, self.blacklist_store, now_s)
            if ok.any():
                decision = self._choose(
                    GoalKind.FRONTIER, frontiers.xy, frontiers.s_nesy, ok, frontiers.terms, None
                )
        if decision is None:
            decision = _hold(pose, "no candidate beyond delta_reached")
        self.current = None if decision.is_hold else decision
        return decision

    def _choose(
        self,
        kind: GoalKind,
        xy: FloatArray,
        scores: FloatArray,
        ok: npt.NDArray[np.bool_],
        terms: dict[str, FloatArray],
        ids: npt.NDArray[np.int64] | None,
    ) -> GoalDecision:
        masked = np.where(ok, scores, -np.inf)
        best = int(np.argmax(masked))  # ties go to the lower index
        index, reason = best, f"highest {'S_VL' if kind is GoalKind.INSTANCE else 'S_NeSy'}"
        kept = self._still_current(kind, xy, ok)
        if kept is not None and kept != best:
            p = self.params
            bar = masked[kept] + p.hysteresis_ratio * abs(masked[kept]) + p.hysteresis_margin
            if masked[best] <= bar:
                index, reason = kept, "kept current goal (hysteresis)"
        elif kept is not None:
            reason += ", same as current goal"
        name = "s_vl" if kind is GoalKind.INSTANCE else "s_nesy"
        chosen_terms = {name: float(scores[index])}
        chosen_terms.update({k: float(v[index]) for k, v in terms.items()})
        return GoalDecision(
            kind,
            xy[index].copy(),
            index,
            -1 if ids is None else int(ids[index]),
            float(scores[index]),
            chosen_terms,
            reason,
        )

    def _still_current(self, kind: GoalKind, xy: FloatArray, ok: npt.NDArray[np.bool_]) -> int | None:
        """Index of the eligible candidate of ``kind`` nearest the current goal, if close enough."""
        cur = self.current
        if cur is None or cur.kind is not kind:
            return None
        d = np.where(ok, np.hypot(xy[:, 0] - cur.xy[0], xy[:, 1] - cur.xy[1]), np.inf)
        nearest = int(np.argmin(d))
        return nearest if d[nearest] <= self.params.goal_match_radius_m else None
