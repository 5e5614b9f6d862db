"""Polygon extraction, obstacle-convex vertices and node placement per tile."""

from __future__ import annotations

import numpy as np

from skills.planning.costmap import CellBox
from skills.planning.polygons import extract_polygons, tile_nodes


def nodes_of(
    blocked: np.ndarray, unknown: np.ndarray | None = None, tile: CellBox | None = None, tol: float = 0.0
):
    unknown = np.zeros_like(blocked) if unknown is None else unknown
    h, w = blocked.shape
    return tile_nodes(blocked, unknown, tile or CellBox(0, h, 0, w), 8, tol, tol)


def cell_set(cells: np.ndarray) -> set[tuple[int, int]]:
    return {(int(r), int(c)) for r, c in cells}


def test_a_rectangle_has_four_convex_corners_and_diagonal_nodes() -> None:
    blocked = np.zeros((40, 40), dtype=bool)
    blocked[10:20, 12:30] = True
    (poly,) = extract_polygons(blocked, 0.0)
    assert not poly.is_hole and not poly.degenerate
    assert cell_set(poly.cells) == {(10, 12), (19, 12), (19, 29), (10, 29)}
    # Vertices sit a quarter cell inside the squares' outline.
    assert {tuple(p) for p in poly.points.tolist()} == {
        (10.25, 12.25),
        (19.75, 12.25),
        (19.75, 29.75),
        (10.25, 29.75),
    }
    assert poly.convex.all()
    nodes = nodes_of(blocked)
    assert cell_set(nodes.cells) == {(9, 11), (20, 11), (20, 30), (9, 30)}
    corner = {(int(r), int(c)): i for i, (r, c) in enumerate(nodes.cells)}[(9, 11)]
    assert nodes.corner_pts[corner].tolist() == [10.0, 12.0]  # the square corner it wraps
    # Its polygon neighbours are the corners along the two sides.
    assert {tuple(nodes.prev_pts[corner]), tuple(nodes.next_pts[corner])} == {(19.75, 12.25), (10.25, 29.75)}
    assert (
        not nodes.always_tangent.any() and not nodes.in_unknown.any() and not nodes.on_unknown_outline.any()
    )


def test_the_reflex_corner_of_an_l_shape_gets_no_node() -> None:
    blocked = np.zeros((30, 30), dtype=bool)
    blocked[5:20, 5:10] = True
    blocked[5:10, 5:20] = True
    (poly,) = extract_polygons(blocked, 0.0)
    # OpenCV traces the inner corner 8-connected, cutting it with one diagonal step.
    assert len(poly.points) == 7 and int(poly.convex.sum()) == 5
    assert cell_set(poly.cells[~poly.convex]) == {(10, 9), (9, 10)}
    assert cell_set(nodes_of(blocked).cells) == {(4, 4), (20, 4), (20, 10), (10, 20), (4, 20)}


def test_a_hole_has_no_convex_obstacle_corners() -> None:
    blocked = np.zeros((30, 30), dtype=bool)
    blocked[5:25, 5:25] = True
    blocked[10:20, 10:20] = False  # a free room inside a block
    polys = extract_polygons(blocked, 0.0)
    holes = [p for p in polys if p.is_hole]
    assert len(polys) == 2 and len(holes) == 1
    assert not holes[0].convex.any()
    assert cell_set(nodes_of(blocked).cells) == {(4, 4), (4, 25), (25, 4), (25, 25)}


def test_obstacles_touching_the_map_edge_get_no_false_corners() -> None:
    blocked = np.zeros((30, 30), dtype=bool)
    blocked[10:20, 0:10] = True
    assert cell_set(nodes_of(blocked).cells) == {(9, 10), (20, 10)}


def test_a_single_cell_has_four_convex_corners() -> None:
    blocked = np.zeros((10, 10), dtype=bool)
    blocked[5, 5] = True
    (poly,) = extract_polygons(blocked, 0.0)
    assert not poly.degenerate and poly.convex.all() and len(poly.points) == 4
    nodes = nodes_of(blocked)
    assert cell_set(nodes.cells) == {(4, 4), (4, 6), (6, 4), (6, 6)}


def test_every_step_of_a_diagonal_staircase_is_a_corner() -> None:
    blocked = np.zeros((20, 20), dtype=bool)
    for k in range(6):
        blocked[5 + k, 5 + k] = True  # single cells touching at their corners
    (poly,) = extract_polygons(blocked, 0.0)
    assert int(poly.convex.sum()) == 14  # two exposed corners per cell, one more at each end
    # A node off each cell's exposed corners; through cell centres this would be a straight line
    # with nodes at its two ends only.
    above = {(6 + k, 4 + k) for k in range(6)}
    below = {(4 + k, 6 + k) for k in range(6)}
    assert above | below <= cell_set(nodes_of(blocked).cells)


def test_outline_sides_look_past_one_cell_steps() -> None:
    blocked = np.zeros((20, 20), dtype=bool)
    for k in range(6):
        blocked[5 + k, 5 + k] = True
    nodes = nodes_of(blocked)
    row = {(int(r), int(c)): i for i, (r, c) in enumerate(nodes.cells)}[(8, 6)]  # off cell (7, 7)
    corner = nodes.corner_pts[row]
    assert corner.tolist() == [8.0, 7.0]
    exact = {tuple(nodes.prev_pts[row] - corner), tuple(nodes.next_pts[row] - corner)}
    outline = {tuple(nodes.outline_prev_pts[row] - corner), tuple(nodes.outline_next_pts[row] - corner)}
    # The corner's own sides are a quarter cell long; the outline's run to the next steps' corners.
    assert max(np.hypot(*np.array(sorted(exact)).T)) < 0.8
    assert min(np.hypot(*np.array(sorted(outline)).T)) > 0.9


def test_degenerate_polygons_are_flagged() -> None:
    from skills.planning.polygons import _classify

    line = _classify(np.array([[1.25, 1.25], [1.25, 4.75]]), np.array([[1, 1], [1, 4]]), is_hole=False)
    assert line.degenerate and line.convex.all()


def test_tiles_own_the_vertices_inside_them() -> None:
    blocked = np.zeros((40, 40), dtype=bool)
    blocked[10:20, 12:30] = True
    tiles = [CellBox(r, r + 20, c, c + 20) for r in (0, 20) for c in (0, 20)]
    per_tile = [cell_set(nodes_of(blocked, tile=t).cells) for t in tiles]
    assert per_tile == [{(9, 11), (20, 11)}, {(9, 30), (20, 30)}, set(), set()]


def test_simplification_drops_staircase_corners() -> None:
    blocked = np.zeros((40, 40), dtype=bool)
    for k in range(10):  # a staircase edge, two columns per row: every step is a corner
        blocked[10 + k, 10 : 12 + 2 * k] = True
    exact = extract_polygons(blocked, 0.0)[0]
    simplified = extract_polygons(blocked, 2.0)[0]
    assert len(simplified.points) < len(exact.points)
    assert len(nodes_of(blocked, tol=2.0)) < len(nodes_of(blocked))


def test_unknown_outlines_give_known_space_nodes() -> None:
    blocked = np.zeros((20, 20), dtype=bool)
    unknown = np.zeros_like(blocked)
    unknown[5:10, 5:10] = True
    nodes = nodes_of(blocked, unknown)
    assert cell_set(nodes.cells) == {(4, 4), (4, 10), (10, 4), (10, 10)}
    assert nodes.on_unknown_outline.all() and not nodes.in_unknown.any()


def test_obstacle_corners_inside_unknown_space_are_flagged() -> None:
    blocked = np.zeros((20, 20), dtype=bool)
    blocked[8:12, 8:12] = True
    unknown = np.zeros_like(blocked)
    unknown[0:20, 0:10] = True
    nodes = nodes_of(blocked, unknown)
    obstacle = {
        (int(r), int(c)): bool(u)
        for (r, c), u, o in zip(nodes.cells, nodes.in_unknown, nodes.on_unknown_outline, strict=True)
        if not o
    }
    assert obstacle == {(7, 7): True, (12, 7): True, (7, 12): False, (12, 12): False}
