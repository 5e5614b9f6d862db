"""A* over the visibility graph with a Euclidean heuristic, start and goal attached for one query."""

from __future__ import annotations

import heapq
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

START = -1
"""Id of the query's start in a :class:`GraphPath` (graph node ids are >= 0)."""
GOAL = -2
"""Id of the query's goal in a :class:`GraphPath`."""

_NONE: Mapping[int, float] = {}


@dataclass(frozen=True)
class GraphPath:
    """The result of one graph search.

    Attributes:
        found: whether the goal was reached.
        nodes: ids from :data:`START` to :data:`GOAL` inclusive (empty when not found).
        cost: total edge cost of the path (``inf`` when not found), in the edges' units.
        expanded: number of nodes taken off the open list (search effort).
    """

    found: bool
    nodes: list[int] = field(default_factory=list)
    cost: float = math.inf
    expanded: int = 0


def astar(
    adjacency: Mapping[int, Mapping[int, float]],
    heuristic: Sequence[float],
    start_edges: Mapping[int, float],
    goal_edges: Mapping[int, float],
    direct_cost: float = math.inf,
    extra: Mapping[int, Mapping[int, float]] | None = None,
) -> GraphPath:
    """Cheapest path from the start to the goal through graph nodes.

    Args:
        adjacency: node id -> {neighbour id: edge cost}; costs are >= the Euclidean edge length.
        heuristic: per node id, the straight-line distance to the goal (admissible lower bound).
        start_edges: node id -> cost of the edge from the start to that node.
        goal_edges: node id -> cost of the edge from that node to the goal.
        direct_cost: cost of the direct start-to-goal edge, ``inf`` when the goal is not visible.
        extra: more node-to-node edges for this query only (node id -> {neighbour: cost}).

    Returns:
        The path, or ``found=False`` when the goal cannot be reached.
    """
    g: dict[int, float] = {START: 0.0}
    parent: dict[int, int] = {}
    open_list: list[tuple[float, float, int]] = [(0.0, 0.0, START)]
    closed: set[int] = set()
    if math.isfinite(direct_cost):
        g[GOAL] = direct_cost
        parent[GOAL] = START
        heapq.heappush(open_list, (direct_cost, direct_cost, GOAL))
    expanded = 0
    # Local names: this loop is the hot path of a query.
    push, pop, g_get, inf = heapq.heappush, heapq.heappop, g.get, math.inf
    while open_list:
        _, cost, node = pop(open_list)
        if node in closed or cost > g[node]:
            continue
        if node == GOAL:
            return GraphPath(True, _unwind(parent), cost, expanded)
        closed.add(node)
        expanded += 1
        edges = start_edges if node == START else adjacency.get(node, _NONE)
        more = _NONE if extra is None or node == START else extra.get(node, _NONE)
        for group in (edges, more):
            for nbr, w in group.items():
                new_cost = cost + w
                if new_cost < g_get(nbr, inf):
                    g[nbr] = new_cost
                    parent[nbr] = node
                    push(open_list, (new_cost + heuristic[nbr], new_cost, nbr))
        to_goal = goal_edges.get(node)
        if to_goal is not None:
            new_cost = cost + to_goal
            if new_cost < g_get(GOAL, inf):
                g[GOAL] = new_cost
                parent[GOAL] = node
                push(open_list, (new_cost, new_cost, GOAL))
    return GraphPath(False, expanded=expanded)


def _unwind(parent: Mapping[int, int]) -> list[int]:
    nodes = [GOAL]
    while nodes[-1] != START:
        nodes.append(parent[nodes[-1]])
    nodes.reverse()
    return nodes
