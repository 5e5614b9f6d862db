"""How far to stand to get a close-up caption of an object above the cameras: a calibration on
synthetic supports, not on the benchmark's scenes.

An object on a support above the cameras is hidden by the support's front edge from close by and
shrinks from far away; in between the simulated detector (``sim.detector``) sees enough of it
for a caption (``DetectorParams.caption_min_pixels``). Where that window lies depends on how far
the object's centre rises above the cameras. This module measures it: random small objects
(0.08-0.35 m by 0.06-0.3 m by 0.04-0.3 m) on a box support 0.7-1.3 m high and 0.4-0.8 m deep,
set back from its front edge by up to 60 % of the room left, are rendered by a robot camera
facing them from in front of the support at horizontal distances of 0.8-2.8 m (and up to 45
degrees off the support's normal). Per band of rise, it reports the share of the objects a
caption can be had of from somewhere that show enough pixels from each distance.

``python -m sim.view_calibration [--objects N] [--seed S] [--profile spot]`` prints the table that
``skills.approach.VIEW_BAND_SLOPE`` was read from.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from memory.types import Pose2D
from sim.detector import DetectorParams
from sim.profiles import get_profile
from sim.scenes import Furniture, Scene, SceneObject
from sim.sensors import Camera
from sim.world import SimWorld

DISTANCES_M = tuple(round(0.8 + 0.2 * k, 1) for k in range(11))
"""Horizontal distances from the camera to the object's centre that are tried, metres."""
RISE_BANDS_M = ((0.1, 0.2), (0.2, 0.3), (0.3, 0.4), (0.4, 0.5), (0.5, 0.6), (0.6, 0.7), (0.7, 0.9))
"""Bands of the object centre's height above the cameras, metres."""


@dataclass(frozen=True)
class Sample:
    """One synthetic object: its centre's rise above the cameras (metres) and its mask pixels
    from each of ``DISTANCES_M`` (the most over the viewing angles tried)."""

    rise_m: float
    pixels: tuple[int, ...]


def pixels_by_distance(
    support_height_m: float,
    support_depth_m: float,
    size_m: tuple[float, float, float],
    inset_m: float,
    lateral_m: float = 0.0,
    colour: tuple[float, float, float] = (0.8, 0.3, 0.2),
    profile: str = "spot",
) -> tuple[int, ...]:
    """Mask pixels of an object of ``size_m`` (x across the support's depth, y along it, z up)
    standing ``inset_m`` behind the front edge of a support (``support_depth_m`` deep, 1.2 m
    wide) and ``lateral_m`` off its middle, from each of ``DISTANCES_M``: the most over camera
    positions in front of the support up to 45 degrees off its normal, facing the object (the
    profile's first camera, turned to face forward)."""
    spec = replace(get_profile(profile).cameras[0], yaw_offset_rad=0.0)
    robot_radius = get_profile(profile).radius_m
    ox, oy = inset_m + size_m[0] / 2.0, lateral_m
    scene = Scene(
        name="view-calibration",
        kind="outdoor",
        bounds=(-5.0, -5.0, 5.0, 5.0),
        start=(-3.0, 0.0, 0.0),
        furniture=(
            Furniture("support", (0.0, -0.6, support_depth_m, 0.6), support_height_m, (0.5, 0.5, 0.5)),
        ),
        objects=(SceneObject("o", "thing", (ox, oy), size_m, colour, z=support_height_m),),
    )
    world = SimWorld(scene)
    try:
        camera = Camera(world, spec)
        pixels = []
        for distance in DISTANCES_M:
            best = 0
            for angle in np.linspace(math.radians(135.0), math.radians(225.0), 13):
                x, y = ox + distance * math.cos(angle), oy + distance * math.sin(angle)
                if x > -robot_radius:  # the robot stands in front of the support
                    continue
                frame = camera.render(Pose2D(x, y, float(angle) + math.pi), 0.0)
                best = max(best, int((frame.segmentation == 0).sum()))
            pixels.append(best)
    finally:
        world.close()
    return tuple(pixels)


def sample_objects(count: int, seed: int = 11, profile: str = "spot") -> list[Sample]:
    """Render ``count`` random objects on random supports (module docstring)."""
    rng = np.random.default_rng(seed)
    eye = get_profile(profile).cameras[0].height_m
    samples = []
    for _ in range(count):
        height = float(rng.uniform(0.7, 1.3))
        depth = float(rng.uniform(0.4, 0.8))
        sx, sy, sz = (float(rng.uniform(lo, hi)) for lo, hi in ((0.08, 0.35), (0.06, 0.3), (0.04, 0.3)))
        inset = float(rng.uniform(0.0, max(0.0, depth - sx) * 0.6))
        lateral = float(rng.uniform(-0.3, 0.3))
        colour = (float(rng.uniform(0.1, 0.9)), float(rng.uniform(0.1, 0.9)), float(rng.uniform(0.1, 0.9)))
        pixels = pixels_by_distance(height, depth, (sx, sy, sz), inset, lateral, colour, profile)
        samples.append(Sample(height + sz / 2.0 - eye, pixels))
    return samples


def captionable_share(
    samples: Sequence[Sample], band_m: tuple[float, float], min_pixels: int
) -> tuple[int, list[float]] | None:
    """For the samples whose rise is in ``band_m``: how many can be captioned from some distance,
    and the share of those that can from each of ``DISTANCES_M``; None when there are none."""
    chosen = [s for s in samples if band_m[0] <= s.rise_m < band_m[1] and max(s.pixels) >= min_pixels]
    if not chosen:
        return None
    shares = np.mean([[p >= min_pixels for p in s.pixels] for s in chosen], axis=0)
    return len(chosen), [float(v) for v in shares]


def main(argv: Sequence[str] | None = None) -> int:
    summary = (__doc__ or "").splitlines()[0]
    parser = argparse.ArgumentParser(prog="python -m sim.view_calibration", description=summary)
    parser.add_argument("--objects", type=int, default=600, help="synthetic objects to render (default 600)")
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--profile", default="spot")
    args = parser.parse_args(argv)
    min_pixels = DetectorParams().caption_min_pixels
    samples = sample_objects(args.objects, args.seed, args.profile)
    print(f"share of captionable objects with >= {min_pixels} px, by distance (m): "
          + " ".join(f"{d:4.1f}" for d in DISTANCES_M))  # fmt: skip
    for band in RISE_BANDS_M:
        result = captionable_share(samples, band, min_pixels)
        label = f"rise {band[0]:.1f}-{band[1]:.1f} m"
        if result is None:
            print(f"{label}: none")
            continue
        n, shares = result
        print(f"{label} (n={n:3d}): " + " ".join(f"{v:4.2f}" for v in shares))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
