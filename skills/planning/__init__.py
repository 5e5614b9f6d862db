"""Path planning on the occupancy grid: a FAR-style visibility-graph planner and grid A*.

How the grid is interpreted (both planners share it, see :mod:`skills.planning.costmap`):

* **Inflation.** A cell is *blocked* when its centre lies within ``robot_radius_m`` of the centre
  of an OCCUPIED cell (the occupied cells dilated by a disc). Paths are for the robot's centre.
* **Unknown space.** UNKNOWN cells are never inflated. By default they are obstacles, so paths stay
  in known free space and frontier goals next to unknown space remain reachable. Unknown specks
  thinner than 3 cells (gaps between far LiDAR rays) count as free (``fill_unknown_specks``). With
  ``attempt_unknown`` they are traversable and the length of every segment through them is
  multiplied by ``unknown_cost_factor`` (FAR's *attemptable* planning); after each map update,
  :meth:`VisibilityGraphPlanner.path_blocked` tells whether such an attempt has been blocked by what
  the robot has since seen, and :meth:`VisibilityGraphPlanner.plan` re-plans around it.
* **Collision rule.** A straight segment is valid when it touches no blocked (or, unless attempted,
  unknown) cell, where touching means meeting the cell's closed square; cells beyond the map edge
  are blocked. Every returned path satisfies this for every segment (the visibility-graph path is
  re-checked against the grid before it is returned), except the escape segment from a start that
  was snapped out of the inflation margin.
* **Reference.** :class:`GridAStarPlanner` is 8-connected A* over cell centres with step costs 1
  and sqrt(2) and no corner cutting, which is the same collision rule, so it is both the yardstick
  for path length and the fallback when the graph misses a narrow passage.

The visibility graph (:mod:`skills.planning.visibility_graph`) has nodes at the convex vertices of
simplified obstacle polygons (:mod:`skills.planning.polygons`) and edges between mutually visible
nodes that pass each other's corners tangentially, within ``max_edge_length_m``. A query connects
the start and goal to the nodes they see in that range (any range in open space, where none is),
runs A* with a Euclidean heuristic (:mod:`skills.planning.graph_search`) and string-pulls the
result, which undoes most of the detours the range limit causes in open space (measured: at most
2 % longer than unlimited edges on the built-in scenes and 100 m random maps). Map updates
rebuild only the tiles a change touches and the edges that cross it (FAR's dynamic visibility
update). Results are :class:`PlanResult`: a path in the map frame (metres) or a
:class:`PlanErrorCode` with a message, never None or an exception for a bad goal.

Modules: ``params`` (:class:`PlannerParams`), ``results`` (:class:`PlanResult`,
:class:`PlanErrorCode`), ``costmap`` (cell classes), ``line_of_sight`` (segment checks),
``polygons`` (outlines and nodes), ``visibility_graph`` (edges and local updates),
``graph_search`` (A*), ``endpoints`` (query validation and start snapping), ``grid_astar`` (the
reference) and ``planner`` (the facade).
"""

from skills.planning.grid_astar import GridAStarPlanner
from skills.planning.params import PlannerParams
from skills.planning.planner import VisibilityGraphPlanner
from skills.planning.results import PlanErrorCode, PlannerNotReadyError, PlanResult

__all__ = [
    "GridAStarPlanner",
    "PlanErrorCode",
    "PlanResult",
    "PlannerNotReadyError",
    "PlannerParams",
    "VisibilityGraphPlanner",
]
