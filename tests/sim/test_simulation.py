"""Simulation.create: the executive's one-liner, for scene objects, names, profiles and options."""

from __future__ import annotations

import numpy as np
import pybullet
import pytest

from memory.types import Pose2D
from sim.profiles import UnknownProfileError, get_profile
from sim.scenes import Scene, SceneError, Wall, builtin_scene_names, load_scene
from sim.simulation import Simulation

ROOM = Scene(
    "room",
    "indoor",
    (0.0, 0.0, 10.0, 8.0),
    (2.0, 3.0, 0.5),
    walls=(Wall(0, 0, 10, 0), Wall(10, 0, 10, 8), Wall(10, 8, 0, 8), Wall(0, 8, 0, 0)),
)


def test_create_from_a_scene_object() -> None:
    with Simulation.create(ROOM, "rover", seed=7) as sim:
        assert sim.scene is ROOM and sim.world.scene is ROOM
        assert sim.profile.name == "rover" and sim.robot.profile is sim.profile
        assert sim.robot.pose == Pose2D(2.0, 3.0, 0.5)
        assert sim.clock.now() == 0.0 and sim.seed == 7
        assert sim.rng.integers(1000) == np.random.default_rng(7).integers(1000)
        client = sim.world.client
    assert not pybullet.isConnected(physicsClientId=client)


def test_options_start_cameras_profile_object() -> None:
    with Simulation.create(ROOM, get_profile("spot"), start=Pose2D(5.0, 4.0, 0.0), cameras=False) as sim:
        assert sim.robot.pose == Pose2D(5.0, 4.0, 0.0)
        assert sim.robot.cameras == () and sim.robot.observe().cameras == ()
        sim.robot.follow_path(np.array([[5.0, 4.0], [7.0, 4.0]]))
        sim.clock.sleep(1.0)
        assert sim.robot.pose.x == pytest.approx(6.0, abs=1e-6)


def test_errors_are_typed() -> None:
    with pytest.raises(UnknownProfileError):
        Simulation.create(ROOM, "hovercraft")
    with pytest.raises(SceneError):
        Simulation.create("no_such_scene")


@pytest.mark.parametrize("name", builtin_scene_names())
def test_every_builtin_scene_runs_both_profiles(name: str) -> None:
    scene = load_scene(name)
    for profile in ("spot", "rover"):
        with Simulation.create(name, profile) as sim:
            assert sim.scene == scene
            obs = sim.robot.observe()
            assert len(obs.cameras) >= 1  # every profile has a camera firing at t = 0
            assert np.isfinite(obs.scan.ranges).any()
            # The robot fits at the scene's start.
            assert sim.world.clearance(obs.pose.x, obs.pose.y) >= sim.profile.radius_m
