"""Every benchmark target can be seen by the robot's camera from some free pose near it."""

from __future__ import annotations

import pytest

from sim.scenes import Scene, load_scene, scene_from_dict
from sim.simulation import Simulation
from sim.tasks import builtin_suite_names, load_suite, objects_matching
from sim.visibility import best_view

MIN_PIXELS = 20
"""A target must cover at least this many pixels of the best view (the detector fires from 2
pixels and captions from 30; below ~20 a target is a speck every method misses alike)."""

BENCHMARK_SUITES = ("tiamat-indoor", "tiamat-outdoor", "real-world")


def _targets_by_scene() -> dict[str, list[str]]:
    found: dict[str, set[str]] = {}
    for name in BENCHMARK_SUITES:
        assert name in builtin_suite_names()
        for episode in load_suite(name).episodes:
            found.setdefault(episode.scene, set()).update(episode.targets)
    return {scene: sorted(targets) for scene, targets in sorted(found.items())}


@pytest.mark.parametrize(("scene", "targets"), sorted(_targets_by_scene().items()))
def test_every_suite_target_is_visible_from_some_pose(scene: str, targets: list[str]) -> None:
    hidden = []
    with Simulation.create(scene, "spot") as sim:
        for target in targets:
            for obj in objects_matching(sim.scene, target):
                view = best_view(sim, obj)
                assert view.poses_tried > 0, f"{scene}/{obj.id}: no collision-free pose around it"
                if view.pixels < MIN_PIXELS:
                    hidden.append(f"{obj.id} ({view.pixels} px, z={obj.z:.2f} m)")
    assert not hidden, f"{scene}: targets no camera view shows: {', '.join(hidden)}"


def _bench_scene(bench_height_m: float) -> Scene:
    """A 10 x 8 m room with a 2 m bench and a flat wrench lying on its top."""
    return scene_from_dict(
        {
            "name": "bench",
            "kind": "indoor",
            "bounds": [0.0, 0.0, 10.0, 8.0],
            "start": [1.0, 1.0, 0.0],
            "walls": [],
            "rooms": [{"name": "workshop", "box": [0.0, 0.0, 10.0, 8.0]}],
            "furniture": [
                {"label": "bench", "box": [4.0, 3.8, 6.0, 4.6], "height": bench_height_m, "color": "brown"}
            ],
            "objects": [
                {"label": "wrench", "position": [5.0, 4.2], "size": [0.3, 0.06, 0.015], "color": "silver"}
            ],
        }
    )


def test_a_flat_tool_on_a_bench_above_the_cameras_is_invisible_and_on_a_low_one_visible() -> None:
    for height, visible in ((0.9, False), (0.3, True)):
        sim = Simulation.create(_bench_scene(height), "spot")
        try:
            view = best_view(sim, sim.scene.objects[0])
        finally:
            sim.close()
        assert view.poses_tried > 0
        assert (view.pixels >= MIN_PIXELS) == visible, (height, view.pixels)
        assert (view.pose is not None) == (view.pixels > 0)


def test_best_view_rejects_a_foreign_object_and_no_headings() -> None:
    sim = Simulation.create(_bench_scene(0.3), "spot")
    try:
        other = load_scene("apartment_1").objects[0]
        with pytest.raises(ValueError, match="not in scene"):
            best_view(sim, other)
        with pytest.raises(ValueError, match="headings"):
            best_view(sim, sim.scene.objects[0], headings=0)
    finally:
        sim.close()
