import numpy as np
import pytest

from memory.occupancy import FREE, OccupancyGrid
from sim.metrics import exploration_coverage, reachable_area_m2, reachable_mask
from sim.scenes import scene_from_dict

SCENE = {
    "name": "box",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 4.0, 3.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [],
    "rooms": [],
    "furniture": [],
    "objects": [],
}


def test_coverage_counts_known_cells_of_the_reachable_space_only() -> None:
    scene = scene_from_dict(SCENE)
    grid = OccupancyGrid.from_bounds(scene.bounds, 0.1, margin_m=1.0)
    mask = reachable_mask(scene, grid, 0.3)
    assert mask.any() and not mask[0].any()  # the margin outside the outer walls is not reachable
    assert exploration_coverage(scene, grid, 0.3) == 0.0
    rows = np.flatnonzero(mask.any(axis=1))
    grid.state[rows[: len(rows) // 2]] = FREE
    half = exploration_coverage(scene, grid, 0.3)
    assert 0.4 < half < 0.6
    grid.state[:] = FREE
    assert exploration_coverage(scene, grid, 0.3) == 1.0
    # About (4 - 2*0.3 - wall) x (3 - 2*0.3 - wall) square metres.
    assert reachable_area_m2(scene, grid, 0.3) == pytest.approx(3.2 * 2.2, rel=0.15)
