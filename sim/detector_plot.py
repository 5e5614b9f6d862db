"""The detector's confidence against distance for targets and their look-alikes, as a plot.

For each pair (prompt, target, look-alike) both objects are shown alone, face on, straight ahead
of a level camera with the intrinsics of the spot profile's cameras, at distances 1..12 m; the
simulated detector scores them for the prompt with several noise seeds, and the plot shows the
mean confidence with the crossover (the nearest distance at which the look-alike's mean overtakes
the target's) marked.

Frames are drawn by :func:`render_faces`, a tiny exact renderer of objects' front faces (depth,
segmentation and shaded colour), so the plot needs neither pybullet nor a scene file beyond the
objects. Run ``python -m sim.detector_plot --out docs/img/detector_confidence.png``.
"""

from __future__ import annotations

import argparse
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from memory.types import CameraFrame, CameraIntrinsics
from sim.detector import DetectorParams, SimulatedDetector
from sim.scenes import SceneObject, load_scene, lookalike_pairs
from skills.embeddings import Embedder, shared_embedder

_log = logging.getLogger(__name__)

SPOT_INTRINSICS = CameraIntrinsics(width=112, height=84, fx=56.0, fy=56.0, cx=56.0, cy=41.0)
"""The spot profile's cameras: 112 x 84 pixels, 90 degree horizontal field of view."""
CAMERA_HEIGHT_M = 0.6
FACE_SHADING = 0.75
"""Fraction of its colour a face turned to the camera is drawn with (the tiny renderer's front faces)."""

PAIRS: tuple[tuple[str, str, str], ...] = (
    ("rain boots", "rain boots", "sneakers"),
    ("rain jacket", "rain jacket", "leather jacket"),
    ("umbrella", "umbrella", "walking cane"),
)
"""(prompt, target label, look-alike label); the objects come from the apartment_1 scene."""
PLOTTED_PAIRS = 2  # the first two pairs are drawn; all are measured


@dataclass(frozen=True)
class FacePlacement:
    """One object placed in front of the camera, for :func:`render_faces`.

    Attributes:
        index: the object's index in the detector's object table (written to the segmentation).
        obj: the object (its ``size[0]`` is the face's width, ``size[2]`` its height, ``z`` its base).
        forward_m: distance from the camera to the object's centre along the heading, metres.
        left_m: offset of the object's centre to the left of the heading, metres.
    """

    index: int
    obj: SceneObject
    forward_m: float
    left_m: float = 0.0


def render_faces(
    placements: Sequence[FacePlacement],
    intrinsics: CameraIntrinsics = SPOT_INTRINSICS,
    *,
    position: tuple[float, float, float] = (0.0, 0.0, CAMERA_HEIGHT_M),
    yaw: float = 0.0,
    t: float = 0.0,
    name: str = "front",
) -> CameraFrame:
    """A level (pitch 0) camera frame showing each object's front face as an upright rectangle.

    The front face lies ``size[1] / 2`` nearer than the centre; a pixel shows a face when its
    ray meets the rectangle; nearer faces hide farther ones. Colours are ``obj.color *
    FACE_SHADING``; nothing else is drawn (depth ``inf``, segmentation -1, black).

    Args:
        placements: the objects and where they stand relative to the camera.
        intrinsics: the pinhole model.
        position: camera optical centre in the map frame, metres.
        yaw: camera heading in the map frame, radians.
        t: frame time, seconds.
        name: camera name.
    """
    h, w = intrinsics.height, intrinsics.width
    rgb = np.zeros((h, w, 3), dtype=np.uint8)
    depth = np.full((h, w), np.inf, dtype=np.float32)
    seg = np.full((h, w), -1, dtype=np.int32)
    # Image-plane coordinates at unit depth of every pixel centre (x right, y down).
    x = (np.arange(w) - intrinsics.cx) / intrinsics.fx
    y = (np.arange(h) - intrinsics.cy) / intrinsics.fy
    for place in sorted(placements, key=lambda item: -item.forward_m):
        sx, sy, sz = place.obj.size
        d = place.forward_m - 0.5 * sy
        if d <= intrinsics.near:
            continue
        right = -place.left_m
        cols = (x * d >= right - 0.5 * sx) & (x * d <= right + 0.5 * sx)
        z = position[2] - y * d  # height of each row's ray where it meets the face
        rows = (z >= place.obj.z) & (z <= place.obj.z + sz)
        mask = rows[:, None] & cols[None, :]
        depth[mask] = d
        seg[mask] = place.index
        rgb[mask] = np.round(np.asarray(place.obj.color) * FACE_SHADING * 255.0).astype(np.uint8)
    return CameraFrame(
        name=name, t=t, rgb=rgb, depth=depth, segmentation=seg, intrinsics=intrinsics,
        position=position, yaw=yaw, pitch=0.0,
    )


@dataclass(frozen=True)
class PairCurves:
    """Mean confidence against distance for one (prompt, target, look-alike).

    Attributes:
        prompt: the prompt.
        target: the target's label.
        lookalike: the look-alike's label.
        distances_m: ``(D,)`` distances, metres.
        target_mean: ``(D,)`` the target's mean confidence over the seeds (0 when not reported).
        lookalike_mean: ``(D,)`` the look-alike's.
        lookalike_wins: ``(D,)`` fraction of seeds in which the look-alike scored higher.
        crossover_m: the nearest distance at which the look-alike's mean overtakes the target's
            (linearly interpolated), metres; None when it never does.
    """

    prompt: str
    target: str
    lookalike: str
    distances_m: npt.NDArray[np.float64]
    target_mean: npt.NDArray[np.float64]
    lookalike_mean: npt.NDArray[np.float64]
    lookalike_wins: npt.NDArray[np.float64]
    crossover_m: float | None


def crossover_distance(
    distances: npt.NDArray[np.float64], target: npt.NDArray[np.float64], lookalike: npt.NDArray[np.float64]
) -> float | None:
    """The nearest distance at which ``lookalike`` overtakes ``target`` (linearly interpolated), or None."""
    above = np.flatnonzero(lookalike > target)
    if above.size == 0:
        return None
    first = int(above[0])
    if first == 0:
        return float(distances[0])
    gap0 = target[first - 1] - lookalike[first - 1]
    gap1 = target[first] - lookalike[first]
    share = gap0 / (gap0 - gap1)  # gap0 >= 0 > gap1, so this lies in [0, 1)
    return float(distances[first - 1] + share * (distances[first] - distances[first - 1]))


def pair_curves(
    objects: Sequence[SceneObject],
    prompt: str,
    target: str,
    lookalike: str,
    embedder: Embedder,
    distances_m: npt.NDArray[np.float64],
    seeds: int,
    params: DetectorParams | None = None,
) -> PairCurves:
    """Score ``target`` and ``lookalike`` (labels in ``objects``) for ``prompt`` at each distance."""
    by_label = {obj.label: i for i, obj in enumerate(objects)}
    scores = np.zeros((2, seeds, len(distances_m)))
    detectors = [SimulatedDetector(objects, embedder, params, seed=seed) for seed in range(seeds)]
    for k, label in enumerate((target, lookalike)):
        index = by_label[label]
        for j, distance in enumerate(distances_m):
            # A new frame time per distance, so each distance draws fresh noise.
            frame = render_faces([FacePlacement(index, objects[index], float(distance))], t=float(j))
            for seed, detector in enumerate(detectors):
                found = [d.confidence for d in detector.detect(frame, [prompt])]
                scores[k, seed, j] = max(found, default=0.0)
    target_mean, lookalike_mean = scores.mean(axis=1)
    return PairCurves(
        prompt=prompt,
        target=target,
        lookalike=lookalike,
        distances_m=distances_m,
        target_mean=target_mean,
        lookalike_mean=lookalike_mean,
        lookalike_wins=(scores[1] > scores[0]).mean(axis=0),
        crossover_m=crossover_distance(distances_m, target_mean, lookalike_mean),
    )


def all_pair_curves(
    embedder: Embedder,
    *,
    quick: bool = False,
    params: DetectorParams | None = None,
    scene: str = "apartment_1",
    pairs: Sequence[tuple[str, str, str]] | None = None,
) -> list[PairCurves]:
    """The curves of ``pairs`` (default :data:`PAIRS`) among ``scene``'s objects.

    ``quick`` uses 1 m steps and 4 seeds instead of 0.25 m steps and 64 seeds.
    """
    objects = load_scene(scene).objects
    step, seeds = (1.0, 4) if quick else (0.25, 64)
    distances = np.arange(1.0, 12.0 + 1e-9, step)
    chosen = PAIRS if pairs is None else pairs
    return [pair_curves(objects, *pair, embedder, distances, seeds, params) for pair in chosen]


def declared_pairs(scene: str = "apartment_1") -> list[tuple[str, str, str]]:
    """The scene file's ``lookalikes`` as (prompt, target, look-alike), the first label as the prompt."""
    return [(first, first, second) for first, second in lookalike_pairs(load_scene(scene))]


def plot_curves(curves: Sequence[PairCurves], out: Path) -> Path:
    """Draw the curves, one panel per pair, with the crossover marked; returns ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(curves), figsize=(5.2 * len(curves), 3.8), squeeze=False)
    for ax, c in zip(axes[0], curves, strict=True):
        ax.plot(c.distances_m, c.target_mean, color="tab:green", lw=2, label=f"target: {c.target}")
        ax.plot(c.distances_m, c.lookalike_mean, color="tab:red", lw=2, label=f"look-alike: {c.lookalike}")
        ax.plot(c.distances_m, c.lookalike_wins, color="tab:gray", lw=1, ls=":",
                label="share of seeds the look-alike wins")
        if c.crossover_m is not None:
            ax.axvline(c.crossover_m, color="black", ls="--", lw=1)
            ax.annotate(f"crossover {c.crossover_m:.1f} m", (c.crossover_m, 0.02), xytext=(4, 0),
                        textcoords="offset points", fontsize=9, va="bottom")
        ax.set_title(f'prompt "{c.prompt}"')
        ax.set_xlabel("distance to the object (m)")
        ax.set_ylabel("detector confidence")
        ax.set_ylim(0.0, 1.0)
        ax.set_xlim(float(c.distances_m[0]), float(c.distances_m[-1]))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``python -m sim.detector_plot [--out FILE] [--quick]``; logs the crossovers."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("docs/img/detector_confidence.png"))
    parser.add_argument("--quick", action="store_true", help="coarse distances and few seeds")
    parser.add_argument("--all-pairs", action="store_true", help="also log apartment_1's look-alike pairs")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    embedder = shared_embedder()
    curves = all_pair_curves(embedder, quick=args.quick)
    plot_curves(curves[:PLOTTED_PAIRS], args.out)
    if args.all_pairs:
        curves += all_pair_curves(embedder, quick=args.quick, pairs=declared_pairs())
    for c in curves:
        where = "none" if c.crossover_m is None else f"{c.crossover_m:.2f} m"
        _log.info("%-12s %s vs %s: crossover %s", c.prompt, c.target, c.lookalike, where)
    _log.info("wrote %s", args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

