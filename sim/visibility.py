"""Can a target be seen at all? The best view of a scene object from the robot's cameras.

A benchmark target that no camera can show (a flat tool on a bench top above the cameras, a
paper lying on a high shelf) fails every method the same way and measures nothing; the suites
are checked against this (``tests/sim/test_visibility.py``).

The check teleports the robot (use a simulation of its own) onto rings around the object,
facing it, skips poses where the robot's disc would collide, renders the profile's first camera
and counts the object's pixels in the segmentation buffer. Frames: map frame, metres, yaw CCW from +x.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from memory.types import Pose2D
from sim.scenes import SceneObject
from sim.simulation import Simulation

DEFAULT_RADII_M = (0.8, 1.2, 1.8, 2.5)
"""Distances from the object's centre at which the robot is placed, metres."""
DEFAULT_HEADINGS = 16
"""Robot positions per ring (evenly spaced bearings around the object)."""


@dataclass(frozen=True)
class BestView:
    """The largest segmentation mask of one object over the tried poses.

    Attributes:
        object_id: the scene object's id.
        pixels: its pixel count in that frame (0 when no pose showed it).
        pose: the robot pose of that frame (map frame), None when no pose showed it.
        poses_tried: collision-free poses rendered.
    """

    object_id: str
    pixels: int
    pose: Pose2D | None
    poses_tried: int


def best_view(
    sim: Simulation,
    obj: SceneObject,
    radii_m: Sequence[float] = DEFAULT_RADII_M,
    headings: int = DEFAULT_HEADINGS,
) -> BestView:
    """The robot pose facing ``obj`` whose first camera shows most of it (see the module docstring).

    Raises:
        ValueError: the profile has no camera, ``obj`` is not in the simulated scene, or
            ``headings < 1``.
    """
    if not sim.robot.cameras:
        raise ValueError(f"profile {sim.profile.name!r} has no camera: nothing can be seen")
    if headings < 1:
        raise ValueError(f"headings must be >= 1, got {headings}")
    ids = [o.id for o in sim.scene.objects]
    if obj.id not in ids:
        raise ValueError(f"object {obj.id!r} is not in scene {sim.scene.name!r}")
    index = ids.index(obj.id)
    camera = sim.robot.cameras[0]
    ox, oy = float(obj.position[0]), float(obj.position[1])
    best, best_pose, tried = 0, None, 0
    for radius in radii_m:
        for k in range(headings):
            bearing = 2.0 * math.pi * k / headings
            x, y = ox + radius * math.cos(bearing), oy + radius * math.sin(bearing)
            if sim.world.disc_collides(x, y, sim.profile.radius_m, sim.profile.body_height_m):
                continue
            pose = Pose2D(x, y, math.atan2(oy - y, ox - x))
            sim.robot.set_pose(pose)  # the robot's own body must not stand in the view
            frame = camera.render(pose, 0.0)
            tried += 1
            pixels = int((frame.segmentation == index).sum())
            if pixels > best:
                best, best_pose = pixels, pose
    return BestView(obj.id, best, best_pose, tried)
