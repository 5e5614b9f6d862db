"""Ground-truth measures of a run in the simulator (the agent never sees these).

All from the scene file, which the simulator knows and the robot does not: how much of the
reachable free space the robot's map covers.
"""

from __future__ import annotations

import numpy as np

from memory.occupancy import UNKNOWN, OccupancyGrid
from sim.geometry import reachable_free
from sim.scenes import Scene


def reachable_mask(scene: Scene, grid: OccupancyGrid, robot_radius_m: float) -> np.ndarray:
    """The cells of ``grid`` a disc robot of ``robot_radius_m`` can reach from the scene's start."""
    return reachable_free(scene, grid.resolution, robot_radius_m, origin=grid.origin, shape=grid.shape)


def exploration_coverage(scene: Scene, grid: OccupancyGrid, robot_radius_m: float) -> float:
    """Fraction (0..1) of the reachable free space that the map knows (free or occupied)."""
    mask = reachable_mask(scene, grid, robot_radius_m)
    total = int(mask.sum())
    if total == 0:
        return 0.0
    return float((grid.state[mask] != UNKNOWN).sum()) / total


def reachable_area_m2(scene: Scene, grid: OccupancyGrid, robot_radius_m: float) -> float:
    """Area of the reachable free space, square metres."""
    return float(reachable_mask(scene, grid, robot_radius_m).sum()) * grid.resolution**2


__all__ = ["exploration_coverage", "reachable_area_m2", "reachable_mask"]
