"""The visibility graph: its edges on a hand-made map, tangency, and local updates equal to rebuilds."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from skills.planning.costmap import CellBox, Costmap
from skills.planning.visibility_graph import VisibilityGraph


def grid_of(state: np.ndarray) -> OccupancyGrid:
    grid = OccupancyGrid(state.shape, 0.1)
    grid.state[...] = state
    return grid


def new_graph(tile: int = 16, max_edge: float = 40.0) -> VisibilityGraph:
    return VisibilityGraph(tile, 0.0, max_edge, unknown_cost_factor=3.0, unknown_tolerance_cells=1.0)


def node_at(graph: VisibilityGraph, cell: tuple[int, int]) -> int:
    hits = [int(i) for i in np.flatnonzero(graph.alive) if tuple(graph.pos[i] - 0.5) == cell]
    assert len(hits) == 1, f"no single node at {cell}"
    return hits[0]


def two_boxes() -> np.ndarray:
    state = np.full((40, 40), FREE, dtype=np.int8)
    state[10:20, 10:20] = OCCUPIED
    state[25:30, 22:35] = OCCUPIED
    return state


def test_edges_join_visible_corners_and_skip_blocked_pairs() -> None:
    costmap = Costmap(grid_of(two_boxes()), robot_radius_m=0.0)
    graph = new_graph()
    graph.build(costmap)
    assert graph.node_count == 8
    bottom_left, bottom_right = node_at(graph, (9, 9)), node_at(graph, (9, 20))
    top_right = node_at(graph, (20, 20))
    # Along the box's bottom side: visible and tangent at both ends.
    assert graph.known_adj[bottom_left][bottom_right] == 11.0
    assert graph.attempt_adj[bottom_left][bottom_right] == 11.0
    # Diagonally across the box: blocked.
    assert top_right not in graph.known_adj[bottom_left]
    # Up along the first box's right side and past the second box's left side: tangent at both.
    far = node_at(graph, (30, 21))
    assert math.isclose(graph.known_adj[bottom_right][far], math.hypot(21, 1))
    # To its bottom-right corner: visible, but the line cuts through both corners.
    assert costmap.checker.clear(graph.pos[[top_right]], graph.pos[[node_at(graph, (24, 35))]], False)[0]
    assert node_at(graph, (24, 35)) not in graph.known_adj[top_right]
    assert graph.edge_count == sum(len(v) for v in graph.known_adj.values()) // 2


def test_tangency_at_a_rectangle_corner() -> None:
    costmap = Costmap(grid_of(two_boxes()), robot_radius_m=0.0)
    graph = new_graph()
    graph.build(costmap)
    corner = node_at(graph, (20, 20))  # outside the box's top-right corner, centre (20.5, 20.5)
    nodes = np.array([corner] * 4)
    points = np.array([[20.5, 35.5], [35.5, 20.5], [30.5, 30.5], [30.5, 5.5]])
    # Along either side, or leaving over the corner: tangent. Straight away from it: not.
    assert graph.tangent_at(nodes, points).tolist() == [True, True, False, True]


def test_outline_wedges_prune_more_than_exact_ones() -> None:
    state = np.full((20, 20), FREE, dtype=np.int8)
    for k in range(6):
        state[5 + k, 5 + k] = OCCUPIED  # a diagonal staircase of single cells
    graph = new_graph()
    graph.build(Costmap(grid_of(state), robot_radius_m=0.0))
    node = node_at(graph, (8, 6))  # off the top-left corner (8, 7) of cell (7, 7)
    nodes = np.full(4, node)
    # Into the notch, along the staircase either way, and off to the right past the step.
    points = np.array([[7.5, 6.5], [3.5, 1.5], [12.5, 11.5], [8.5, 15.5]])
    assert graph.tangent_at(nodes, points).tolist() == [True, True, True, False]
    assert graph.tangent_at(nodes, points, exact=True).tolist() == [True] * 4


def test_nodes_in_and_around_unknown_space() -> None:
    state = np.full((40, 40), FREE, dtype=np.int8)
    state[10:14, 10:14] = OCCUPIED
    state[20:40, 0:30] = UNKNOWN
    state[28:32, 10:14] = OCCUPIED  # an obstacle seen inside unexplored space
    costmap = Costmap(grid_of(state), robot_radius_m=0.0)
    graph = new_graph()
    graph.build(costmap)
    low, high = node_at(graph, (14, 9)), node_at(graph, (27, 9))
    assert graph.in_unknown[high] and not graph.in_unknown[low]
    # Through unknown space: an attempt edge only, costlier than its length.
    assert high in graph.attempt_adj[low] and high not in graph.known_adj[low]
    assert graph.attempt_adj[low][high] > 13.0
    outline = [int(i) for i in np.flatnonzero(graph.alive & graph.on_outline)]
    assert outline and all(not graph.in_unknown[i] for i in outline)
    for i in outline:  # outline nodes never get edges through unknown space
        assert graph.attempt_adj[i].keys() == graph.known_adj[i].keys()
    assert set(graph.usable(False).tolist()) == set(np.flatnonzero(graph.alive & ~graph.in_unknown).tolist())


change = st.tuples(
    st.integers(0, 55),
    st.integers(0, 55),
    st.integers(1, 14),
    st.integers(1, 14),
    st.sampled_from([FREE, OCCUPIED, UNKNOWN]),
)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), changes=st.lists(change, min_size=1, max_size=4))
def test_a_local_update_gives_the_graph_a_rebuild_gives(
    seed: int, changes: list[tuple[int, int, int, int, int]]
) -> None:
    rng = np.random.default_rng(seed)
    state = np.full((60, 60), FREE, dtype=np.int8)
    if seed % 2:
        state[rng.random((60, 60)) < 0.3] = UNKNOWN  # specks and patches
        state[:, 40:] = UNKNOWN
    for _ in range(6):
        r, c = rng.integers(0, 55, size=2)
        h, w = rng.integers(2, 14, size=2)
        state[r : r + h, c : c + w] = OCCUPIED
    grid = grid_of(state)
    costmap = Costmap(grid, robot_radius_m=0.1)
    graph = new_graph(tile=16, max_edge=30.0)
    graph.build(costmap)
    for r, c, h, w, value in changes:
        grid.state[r : r + h, c : c + w] = value
        changed = costmap.refresh(grid, CellBox(r, min(r + h, 60), c, min(c + w, 60)))
        if len(changed):
            graph.update(costmap, changed)
        rebuilt = new_graph(tile=16, max_edge=30.0)
        rebuilt.build(Costmap(grid, robot_radius_m=0.1))
        assert graph.snapshot() == rebuilt.snapshot()


def test_unchanged_nodes_keep_their_ids_and_ids_are_reused() -> None:
    state = two_boxes()
    grid = grid_of(state)
    costmap = Costmap(grid, robot_radius_m=0.0)
    graph = new_graph()
    graph.build(costmap)
    kept = node_at(graph, (9, 9))
    grid.state[35, 5] = OCCUPIED  # far from the first box, in another tile
    stats = graph.update(costmap, costmap.refresh(grid, CellBox(35, 36, 5, 6)))
    assert stats.added_nodes == 4 and stats.removed_nodes == 0
    assert node_at(graph, (9, 9)) == kept
    capacity = graph.capacity
    for value in (FREE, OCCUPIED) * 10:  # the speck comes and goes
        grid.state[35, 5] = value
        graph.update(costmap, costmap.refresh(grid, CellBox(35, 36, 5, 6)))
    assert graph.capacity == capacity
