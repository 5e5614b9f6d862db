"""A* over a hand-made graph: cheapest path, the direct edge, and an unreachable goal."""

from __future__ import annotations

import math

from skills.planning.graph_search import GOAL, START, astar

# Nodes on a line at x = 0..3 (the goal at x = 4); costs are lengths, so h = 4 - x is exact.
HEURISTIC = [4.0, 3.0, 2.0, 1.0]


def test_finds_the_cheapest_path_not_the_fewest_edges() -> None:
    adjacency = {0: {1: 1.0, 3: 10.0}, 1: {0: 1.0, 2: 1.0}, 2: {1: 1.0, 3: 1.0}, 3: {2: 1.0, 0: 10.0}}
    path = astar(adjacency, HEURISTIC, start_edges={0: 1.0}, goal_edges={3: 1.0})
    assert path.found
    assert path.nodes == [START, 0, 1, 2, 3, GOAL]
    assert path.cost == 5.0
    assert path.expanded >= 5


def test_the_direct_edge_wins_when_cheaper() -> None:
    adjacency: dict[int, dict[int, float]] = {0: {}}
    path = astar(adjacency, HEURISTIC, start_edges={0: 3.0}, goal_edges={0: 3.0}, direct_cost=5.0)
    assert path.nodes == [START, GOAL] and path.cost == 5.0
    detour = astar(adjacency, HEURISTIC, start_edges={0: 1.0}, goal_edges={0: 1.0}, direct_cost=5.0)
    assert detour.nodes == [START, 0, GOAL] and detour.cost == 2.0


def test_an_unreachable_goal_is_reported_not_raised() -> None:
    adjacency = {0: {1: 1.0}, 1: {0: 1.0}, 2: {3: 1.0}, 3: {2: 1.0}}
    path = astar(adjacency, HEURISTIC, start_edges={0: 1.0}, goal_edges={3: 1.0})
    assert not path.found and path.nodes == [] and math.isinf(path.cost)
    assert path.expanded == 3  # start, 0, 1


def test_no_start_edges_means_no_path() -> None:
    assert not astar({}, [], start_edges={}, goal_edges={}).found


def test_extra_edges_join_the_graph_for_one_query() -> None:
    adjacency: dict[int, dict[int, float]] = {0: {}, 1: {}}
    assert not astar(adjacency, [1.0, 1.0], start_edges={0: 1.0}, goal_edges={1: 1.0}).found
    path = astar(adjacency, [1.0, 1.0], start_edges={0: 1.0}, goal_edges={1: 1.0}, extra={0: {1: 2.0}})
    assert path.nodes == [START, 0, 1, GOAL] and path.cost == 4.0
    assert adjacency == {0: {}, 1: {}}  # the stored graph is untouched
