"""Parameters of the planners (one frozen dataclass shared by the visibility-graph and grid planners)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class PlannerParams:
    """Parameters of :class:`~skills.planning.planner.VisibilityGraphPlanner` and the grid reference.

    Attributes:
        robot_radius_m: obstacle inflation radius, metres. A cell is blocked when its centre lies
            within this distance of the centre of an OCCUPIED cell.
        simplify_tolerance_m: Douglas-Peucker tolerance for the obstacle polygons, metres. Below
            half a cell every corner of the cell staircase is kept, which gives grid-optimal paths;
            larger values give fewer nodes (faster builds) but longer paths around rounded corners
            and more grid fallbacks in narrow passages.
        unknown_simplify_tolerance_m: the same for the outlines of unknown space, metres (nodes
            there only let known-space paths wrap around unexplored regions; ragged frontiers
            would otherwise give many nodes).
        unknown_cost_factor: attemptable planning; the length of a path segment through UNKNOWN
            space is multiplied by this factor (>= 1, dimensionless).
        attempt_unknown: default of ``plan(..., attempt_unknown=None)``: whether UNKNOWN space is
            traversable (at ``unknown_cost_factor``) or treated as an obstacle.
        tile_size_m: side of the square tiles the map is split into for local polygon updates,
            metres; a map change rebuilds only the tiles it touches.
        max_edge_length_m: longest visibility edge, metres (FAR connects nodes inside a local
            range); a query's start and goal connect within it too, unless nothing is in range.
            Longer straight stretches are chained through intermediate corners and then
            string-pulled. Cost: build, update and query time grow with it; in large open halls
            (the factory scene) a few paths come out up to ~10 % longer than at 40 m.
        start_snap_radius_m: a start inside the inflation margin is moved to the nearest
            traversable cell within this radius, metres, before START_OCCUPIED is declared.
        goal_snap_radius_m: the same for the goal, metres; 0 disables goal snapping.
        fill_unknown_specks: unknown patches thinner than 3 cells (gaps between LiDAR rays) count
            as free.
        fallback_to_grid: run grid A* when the visibility graph finds no path although start and
            goal are connected on the grid (rare: narrow passages lost by simplification).
    """

    robot_radius_m: float = 0.3
    simplify_tolerance_m: float = 0.0
    unknown_simplify_tolerance_m: float = 0.15
    unknown_cost_factor: float = 2.0
    attempt_unknown: bool = False
    tile_size_m: float = 6.4
    max_edge_length_m: float = 20.0
    start_snap_radius_m: float = 0.5
    goal_snap_radius_m: float = 0.0
    fill_unknown_specks: bool = True
    fallback_to_grid: bool = True

    def __post_init__(self) -> None:
        checks = {
            "robot_radius_m": self.robot_radius_m >= 0.0,
            "simplify_tolerance_m": self.simplify_tolerance_m >= 0.0,
            "unknown_simplify_tolerance_m": self.unknown_simplify_tolerance_m >= 0.0,
            "unknown_cost_factor": self.unknown_cost_factor >= 1.0,
            "tile_size_m": self.tile_size_m > 0.0,
            "max_edge_length_m": self.max_edge_length_m > 0.0,
            "start_snap_radius_m": self.start_snap_radius_m >= 0.0,
            "goal_snap_radius_m": self.goal_snap_radius_m >= 0.0,
        }
        for name, ok in checks.items():
            value = getattr(self, name)
            if not ok or not math.isfinite(value):
                raise ValueError(f"PlannerParams.{name}: invalid value {value!r}")
