"""Check the room segmentation against the ground-truth rooms of the built-in indoor scenes.

Run ``python -m memory.rooms_eval`` (``--resolution 0.05``, ``--json FILE``, scene names to pick).
Each scene's walls, furniture and objects are rasterised into an occupancy state with every cell
inside the bounds known, as a fully explored map would be (the margin around it stays unknown);
:func:`memory.rooms.segment_rooms` segments it, and the predicted rooms are matched one to one to
the ground-truth room boxes by maximum total IoU (Hungarian assignment). A room is *recovered*
when its matched IoU is at least ``0.7``; the figure per scene is the recovered share of the
ground-truth rooms (the goal: at least 80 % on every scene).

This module is a check against simulator truth, so unlike the rest of ``memory/`` it imports
``sim``; nothing in ``memory/`` imports it.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
import numpy.typing as npt
from scipy.optimize import linear_sum_assignment

from memory.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from memory.rooms import RoomParams, RoomSegmentation, segment_rooms
from sim.geometry import rasterize_obstacles
from sim.scenes import Scene, builtin_scene_names, load_scene

logger = logging.getLogger(__name__)

IOU_THRESHOLD = 0.7
"""Matched IoU a ground-truth room needs to count as recovered."""
GOAL_FRACTION = 0.8
"""Share of recovered rooms every scene must reach."""
DEFAULT_RESOLUTION_M = 0.05
MARGIN_M = 0.5


@dataclass(frozen=True)
class RoomMatch:
    """One ground-truth room and the predicted room matched to it (``-1`` and IoU 0 when none)."""

    name: str
    predicted_id: int
    iou: float


@dataclass(frozen=True)
class SceneRoomsResult:
    """The segmentation figure of one scene.

    Attributes:
        scene: scene name.
        gt_rooms: number of ground-truth rooms.
        predicted_rooms: number of segmented rooms.
        recovered: ground-truth rooms with matched IoU >= :data:`IOU_THRESHOLD`.
        fraction: ``recovered / gt_rooms``.
        mean_iou: mean matched IoU over the ground-truth rooms.
        goal_met: ``fraction >= GOAL_FRACTION``.
        matches: one entry per ground-truth room, in file order.
    """

    scene: str
    gt_rooms: int
    predicted_rooms: int
    recovered: int
    fraction: float
    mean_iou: float
    goal_met: bool
    matches: tuple[RoomMatch, ...]


def indoor_scene_names() -> list[str]:
    """The built-in scenes whose kind is ``indoor``, sorted."""
    return [name for name in builtin_scene_names() if load_scene(name).kind == "indoor"]


def explored_state(scene: Scene, resolution: float) -> OccupancyGrid:
    """A grid of ``scene`` as a complete exploration would leave it.

    Cells whose centre lies inside the bounds are FREE or OCCUPIED (walls, furniture, objects);
    the :data:`MARGIN_M` margin around the bounds stays UNKNOWN.
    """
    grid = OccupancyGrid.from_bounds(scene.bounds, resolution, margin_m=MARGIN_M)
    occupied, _ = rasterize_obstacles(scene, resolution, grid.origin, grid.shape)
    inside = _box_mask(grid, scene.bounds)
    grid.state[...] = np.where(inside, np.where(occupied, OCCUPIED, FREE), UNKNOWN).astype(np.int8)
    return grid


def evaluate_scene(
    scene: Scene, resolution: float = DEFAULT_RESOLUTION_M, params: RoomParams | None = None
) -> SceneRoomsResult:
    """Segment the fully explored ``scene`` and match the rooms to its ground truth."""
    grid = explored_state(scene, resolution)
    segmentation = segment_rooms(grid, params=params)
    return score_segmentation(scene, grid, segmentation)


def score_segmentation(scene: Scene, grid: OccupancyGrid, segmentation: RoomSegmentation) -> SceneRoomsResult:
    """Match ``segmentation`` one to one to ``scene``'s ground-truth rooms by IoU."""
    truth = [_box_mask(grid, room.box) for room in scene.rooms]
    predicted = [region.mask for region in segmentation.regions]
    iou = np.zeros((len(truth), len(predicted)))
    for i, gt in enumerate(truth):
        for j, mask in enumerate(predicted):
            union = np.count_nonzero(gt | mask)
            iou[i, j] = np.count_nonzero(gt & mask) / union if union else 0.0
    matched = {i: (-1, 0.0) for i in range(len(truth))}
    if truth and predicted:
        rows, cols = linear_sum_assignment(-iou)
        for i, j in zip(rows.tolist(), cols.tolist(), strict=True):
            matched[i] = (segmentation.regions[j].room_id, float(iou[i, j]))
    matches = tuple(
        RoomMatch(name=room.name, predicted_id=matched[i][0], iou=round(matched[i][1], 4))
        for i, room in enumerate(scene.rooms)
    )
    recovered = sum(m.iou >= IOU_THRESHOLD for m in matches)
    fraction = recovered / len(matches) if matches else 1.0
    return SceneRoomsResult(
        scene=scene.name,
        gt_rooms=len(matches),
        predicted_rooms=len(predicted),
        recovered=recovered,
        fraction=round(fraction, 4),
        mean_iou=round(float(np.mean([m.iou for m in matches])) if matches else 1.0, 4),
        goal_met=fraction >= GOAL_FRACTION,
        matches=matches,
    )


def _box_mask(grid: OccupancyGrid, box: tuple[float, float, float, float]) -> npt.NDArray[np.bool_]:
    """Cells of ``grid`` whose centre lies in the half-open box ``[xmin, xmax) x [ymin, ymax)``."""
    h, w = grid.shape
    xs = grid.origin[0] + (np.arange(w) + 0.5) * grid.resolution
    ys = grid.origin[1] + (np.arange(h) + 0.5) * grid.resolution
    in_x = (xs >= box[0]) & (xs < box[2])
    in_y = (ys >= box[1]) & (ys < box[3])
    result: npt.NDArray[np.bool_] = in_y[:, None] & in_x[None, :]
    return result


def main(argv: Sequence[str] | None = None) -> int:
    """Print the room-segmentation figure per scene; exit status 1 when a scene misses the goal."""
    parser = argparse.ArgumentParser(
        prog="python -m memory.rooms_eval", description="Room-segmentation figure per built-in indoor scene."
    )
    parser.add_argument(
        "scenes", nargs="*", help="scene names or files (default: every built-in indoor scene)"
    )
    parser.add_argument("--resolution", type=float, default=DEFAULT_RESOLUTION_M, help="cell size, metres")
    parser.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    args = parser.parse_args(argv)
    names = args.scenes or indoor_scene_names()
    results = [evaluate_scene(load_scene(name), args.resolution) for name in names]
    out = sys.stdout
    out.write(f"room segmentation at {args.resolution} m cells (recovered: matched IoU >= {IOU_THRESHOLD})\n")
    out.write(f"{'scene':<14}{'gt':>4}{'pred':>6}{'recovered':>11}{'fraction':>10}{'mean IoU':>10}  goal\n")
    for res in results:
        out.write(
            f"{res.scene:<14}{res.gt_rooms:>4}{res.predicted_rooms:>6}{res.recovered:>11}"
            f"{res.fraction:>10.2f}{res.mean_iou:>10.3f}  {'met' if res.goal_met else 'MISSED'}\n"
        )
        low = [f"{m.name} {m.iou:.2f}" for m in res.matches if m.iou < IOU_THRESHOLD]
        if low:
            out.write(f"{'':<14}below threshold: {', '.join(low)}\n")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump([asdict(res) for res in results], handle, indent=2)
    return 0 if all(res.goal_met for res in results) else 1


if __name__ == "__main__":
    sys.exit(main())
