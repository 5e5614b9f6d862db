"""Frontier policies: how each method turns frontier targets into a goal.

A policy is ``policy(pose, targets, blacklist, t) -> Goal | None`` (see
``trees.actions.select_frontier_goal``); the methods differ by policy and parameters, never by
copies of the behaviours.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from memory.occupancy import OccupancyGrid
from memory.types import Pose2D
from skills.frontiers import FrontierTargets
from skills.scoring import ScoringParams, nesy_score, score_frontiers, unknown_score
from skills.selection import (
    Blacklist,
    FrontierCandidates,
    GoalDecision,
    GoalKind,
    GoalSelector,
    InstanceCandidates,
    SelectionParams,
    closest_frontier,
)
from trees.context import Goal, GoalSource
from trees.semantic import SemanticMemory


def goal_from_decision(decision: GoalDecision, t: float) -> Goal | None:
    """The tree's goal for a selection decision; ``None`` for HOLD."""
    if decision.kind == GoalKind.HOLD:
        return None
    kind = GoalSource.INSTANCE if decision.kind == GoalKind.INSTANCE else GoalSource.FRONTIER
    xy = (float(decision.xy[0]), float(decision.xy[1]))
    return Goal(xy=xy, kind=kind, score=float(decision.score), terms=dict(decision.terms), selected_t=t)


class ClosestFrontierPolicy:
    """The classic baseline: the nearest frontier point (Euclidean) beyond ``delta_reached_m``.

    Args:
        delta_reached_m: frontier points nearer than this count as reached, metres.
    """

    selects_instances = False

    def __init__(self, delta_reached_m: float = 1.0) -> None:
        self.delta_reached_m = delta_reached_m

    def __call__(self, pose: Pose2D, targets: FrontierTargets, blacklist: Blacklist, t: float) -> Goal | None:
        """Pick the nearest selectable frontier target."""
        decision = closest_frontier(pose, targets.points_xy, self.delta_reached_m, blacklist, t)
        return goal_from_decision(decision, t)


class NeSyPolicy:
    """VL-Nav's goal selection (section 3.3): instance points first (highest S_VL), else the
    frontier point with the highest S_NeSy (eqs. 3–8), with hysteresis and the mission blacklist.

    The ablations are parameter settings: ``SelectionParams.use_instances=False`` is
    ``vlnav-no-ibtp``; ``ScoringParams(use_distance=False, use_unknown=False)`` is
    ``vlnav-no-curiosity``.

    Args:
        grid: the mission's occupancy grid (read at selection time for the unknown ratio).
        semantic: instance points and the frontier VL scores.
        blacklist: the mission blacklist (shared with the selector).
        scoring: eq. 3–8 parameters.
        selection: section 3.3 parameters.
    """

    def __init__(
        self,
        grid: OccupancyGrid,
        semantic: SemanticMemory,
        blacklist: Blacklist,
        scoring: ScoringParams | None = None,
        selection: SelectionParams | None = None,
    ) -> None:
        self.grid = grid
        self.semantic = semantic
        self.scoring = scoring or ScoringParams()
        self.selector = GoalSelector(selection)
        self.selector.blacklist_store = blacklist
        # vlnav-no-ibtp never chooses an instance point, so none may keep its exploration going.
        self.selects_instances = self.selector.params.use_instances

    def __call__(self, pose: Pose2D, targets: FrontierTargets, blacklist: Blacklist, t: float) -> Goal | None:
        """Select among the active instance points and the frontier targets."""
        active = self.semantic.instances.arrays()
        instances = InstanceCandidates.of(active.xy, active.confidence, active.ids)
        points = targets.points_xy
        if len(points):
            s_vl = self.semantic.vl_book.lookup(points)
            g = self.grid
            scores = score_frontiers(points, s_vl, pose, g.state, g.resolution, g.origin, self.scoring)
            s_unknown, s_nesy = scores.s_unknown, scores.s_nesy
            terms: dict[str, npt.ArrayLike] = {"s_vl": scores.s_vl, "s_dist": scores.s_dist}
            if targets.unviewed_ratio is not None:
                if self.scoring.use_unknown:
                    s_unknown, s_nesy = self._view_scores(targets, scores.s_dist, scores.s_vl, s_unknown)
                terms["view"] = targets.is_view.astype(np.float64)
            terms["s_unknown"] = s_unknown
            frontiers = FrontierCandidates.of(points, s_nesy, terms)
        else:
            frontiers = FrontierCandidates.none()
        return goal_from_decision(self.selector.select(pose, instances, frontiers, now_s=t), t)

    def _view_scores(
        self,
        targets: FrontierTargets,
        s_dist: npt.NDArray[np.float64],
        s_vl: npt.NDArray[np.float64],
        s_unknown: npt.NDArray[np.float64],
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """``S_unknown`` and ``S_NeSy`` with the view target points' unknown term replaced.

        A view point lies in space the LiDAR has mapped, so eq. 6 finds almost nothing unknown
        around it; what is unknown there is what no camera has seen. Its ``S_unknown`` is eq. 7
        applied to its room's unviewed share (``skills.view_coverage``), and eq. 8 is unchanged.
        Only called with ``use_unknown`` on: without it ``S_unknown`` is 1 for every point.
        """
        view = targets.is_view
        ratio = np.nan_to_num(np.asarray(targets.unviewed_ratio, dtype=np.float64), nan=0.0)
        s_unknown = np.where(view, unknown_score(ratio, self.scoring.k), s_unknown)
        return s_unknown, nesy_score(s_dist, s_vl, s_unknown, self.scoring)


class ValueMapPolicy:
    """The ``vlfm`` baseline: the frontier point with the highest value-map value (ties to the
    nearest), beyond ``delta_reached_m`` and outside the blacklist.

    Args:
        semantic: holds the value map.
        delta_reached_m: nearer frontier points count as reached, metres.
    """

    selects_instances = False

    def __init__(self, semantic: SemanticMemory, delta_reached_m: float = 1.0) -> None:
        if semantic.value_map is None:
            raise ValueError("the vlfm policy needs a value map in the semantic memory")
        self.value_map = semantic.value_map
        self.delta_reached_m = delta_reached_m

    def __call__(self, pose: Pose2D, targets: FrontierTargets, blacklist: Blacklist, t: float) -> Goal | None:
        """Rank the frontier targets by value."""
        points = np.asarray(targets.points_xy, dtype=np.float64).reshape(-1, 2)
        dist = np.hypot(points[:, 0] - pose.x, points[:, 1] - pose.y)
        ok = (dist > self.delta_reached_m) & ~blacklist.blocked(points, t)
        if not ok.any():
            return None
        values = self.value_map.value_at(points)
        # Highest value first; among equal values (e.g. nothing seen yet) the nearest point.
        order = np.lexsort((dist, -values))
        best = int(next(i for i in order if ok[i]))
        xy = (float(points[best, 0]), float(points[best, 1]))
        terms = {"value": float(values[best]), "distance_m": float(dist[best])}
        return Goal(xy=xy, kind=GoalSource.FRONTIER, score=float(values[best]), terms=terms, selected_t=t)
