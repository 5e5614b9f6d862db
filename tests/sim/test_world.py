"""SimWorld: bodies, the object table, footprints against pybullet's own geometry, isolation."""

from __future__ import annotations

import math

import numpy as np
import pybullet
import pytest

from sim.scenes import Furniture, Scene, SceneObject, Wall, builtin_scene_names, load_scene
from sim.world import GROUP_ROBOT, BodyKind, SimWorld


def outer_walls(x0: float, y0: float, x1: float, y1: float) -> tuple[Wall, ...]:
    return (Wall(x0, y0, x1, y0), Wall(x1, y0, x1, y1), Wall(x1, y1, x0, y1), Wall(x0, y1, x0, y0))


def room_scene(objects: tuple[SceneObject, ...] = ()) -> Scene:
    return Scene(
        name="room",
        kind="indoor",
        bounds=(0.0, 0.0, 10.0, 8.0),
        start=(1.0, 1.0, 0.0),
        walls=(*outer_walls(0.0, 0.0, 10.0, 8.0), Wall(5.0, 5.0, 5.0, 8.0, thickness=0.1)),
        furniture=(Furniture("table", (6.0, 3.0, 7.0, 5.0), 0.75, (0.5, 0.3, 0.1)),),
        objects=objects,
    )


BOOT = SceneObject("boot_1", "rain boots", (2.0, 6.0), (1.0, 0.2, 0.4), (1.0, 1.0, 0.0), yaw=math.pi / 4)
MUG = SceneObject("mug_1", "mug", (6.5, 4.0), (0.1, 0.1, 0.12), (1.0, 1.0, 1.0), z=0.75)


def test_bodies_and_object_table() -> None:
    with SimWorld(room_scene((BOOT, MUG))) as world:
        assert len(world.wall_bodies) == 5
        assert len(world.furniture_bodies) == 1
        assert len(world.object_bodies) == 2
        assert pybullet.getNumBodies(physicsClientId=world.client) == 1 + 5 + 1 + 2
        assert [world.object_index(b) for b in world.object_bodies] == [0, 1]
        for body in [world.floor_body, *world.wall_bodies, *world.furniture_bodies]:
            assert world.object_index(body) == -1
        seg = np.array([[-1, world.object_bodies[1]], [world.wall_bodies[0], 999]])
        assert world.segmentation_to_objects(seg).tolist() == [[-1, 1], [-1, -1]]
        assert world.segmentation_to_objects(seg).dtype == np.int32
        # The mug stands on the table: its body's base is at the table top.
        pos, _ = pybullet.getBasePositionAndOrientation(world.object_bodies[1], physicsClientId=world.client)
        assert pos[2] == pytest.approx(0.75 + 0.06)


def test_footprints_hand_computed_clearance() -> None:
    with SimWorld(room_scene((BOOT,))) as world:
        fp = world.footprints
        assert len(fp) == 7
        assert fp.kind.tolist() == [BodyKind.WALL] * 5 + [BodyKind.FURNITURE, BodyKind.OBJECT]
        # From (5.5, 4): table face at x = 6 is 0.5 m away; walls are farther.
        assert world.clearance(5.5, 4.0) == pytest.approx(0.5)
        # Inside the table, 0.3 m from its nearest face: negative.
        assert world.clearance(6.3, 4.0) == pytest.approx(-0.3)
        # Along the boot's rotated long axis: 0.3 m beyond its 0.5 m half-length.
        d = 0.8 / math.sqrt(2.0)
        assert world.clearance(2.0 + d, 6.0 + d) == pytest.approx(0.3)
        # Near the thin interior wall (half thickness 0.05) below its lower end (no end cap).
        assert world.clearance(5.0, 4.6) == pytest.approx(0.4)
        assert world.disc_collides(5.3, 6.0, 0.3) and not world.disc_collides(5.4, 6.0, 0.3)


def test_footprints_match_pybullet_closest_points() -> None:
    """The rectangles used for collisions and the LiDAR are the bodies pybullet holds."""
    radius = 0.2
    with SimWorld(room_scene((BOOT, MUG))) as world:
        probe = world.add_cylinder(radius, 3.0, (0.0, 0.0, 0.0), GROUP_ROBOT)
        rng = np.random.default_rng(3)
        for x, y in rng.uniform([0.3, 0.3], [9.7, 7.7], size=(40, 2)):
            if world.clearance(x, y) < radius + 0.05:
                continue  # penetration depths are not distances; skip overlaps
            world.place_body(probe, float(x), float(y), 1.5, 0.0)
            gaps = [
                pt[8]
                for body in world.wall_bodies + world.furniture_bodies + world.object_bodies
                for pt in pybullet.getClosestPoints(probe, body, 20.0, physicsClientId=world.client)
            ]
            assert min(gaps) == pytest.approx(world.clearance(x, y) - radius, abs=2e-3)


def test_worlds_are_isolated_and_close() -> None:
    a = SimWorld(room_scene((BOOT,)))
    b = SimWorld(room_scene((BOOT, MUG)))
    try:
        assert a.client != b.client
        assert pybullet.getNumBodies(physicsClientId=a.client) == 8
        assert pybullet.getNumBodies(physicsClientId=b.client) == 9
        a.close()
        a.close()  # idempotent
        assert a.closed and not pybullet.isConnected(physicsClientId=a.client)
        assert pybullet.isConnected(physicsClientId=b.client)
        assert pybullet.getNumBodies(physicsClientId=b.client) == 9
    finally:
        a.close()
        b.close()


def test_context_manager_closes_on_error() -> None:
    with pytest.raises(RuntimeError), SimWorld(room_scene()) as world:
        client = world.client
        raise RuntimeError("boom")
    assert not pybullet.isConnected(physicsClientId=client)


def test_time_only_moves_forward() -> None:
    with SimWorld(room_scene()) as world:
        world.advance(0.25)
        world.advance(0.5)
        assert world.time_s == pytest.approx(0.75)
        with pytest.raises(ValueError):
            world.advance(-0.1)


@pytest.mark.parametrize("name", builtin_scene_names())
def test_every_builtin_scene_builds(name: str) -> None:
    scene = load_scene(name)
    with SimWorld(scene) as world:
        assert len(world.footprints) == len(scene.walls) + len(scene.furniture) + len(scene.objects)
        assert len(world.object_bodies) == len(scene.objects)
        assert world.clearance(scene.start[0], scene.start[1]) > 0.3
