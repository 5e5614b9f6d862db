"""LiDAR ranges against geometry, the camera's segmentation/depth/intrinsics, and the rate logic."""

from __future__ import annotations

import math

import numpy as np
import pybullet
import pytest

from memory.types import Pose2D
from sim.profiles import CameraSpec, LidarSpec, get_profile
from sim.robot import SimRobot
from sim.scenes import Scene, SceneObject, Wall, load_scene
from sim.sensors import Camera, Lidar, RateSchedule
from sim.world import FLOOR_COLOR, SimWorld

T = 0.15  # wall thickness


def room(objects: tuple[SceneObject, ...] = ()) -> Scene:
    walls = (Wall(0, 0, 10, 0), Wall(10, 0, 10, 8), Wall(10, 8, 0, 8), Wall(0, 8, 0, 0))
    return Scene("room", "indoor", (0.0, 0.0, 10.0, 8.0), (1.0, 1.0, 0.0), walls=walls, objects=objects)


def analytic_room_ranges(x: float, y: float, world_angles: np.ndarray) -> np.ndarray:
    """Distance from (x, y) along each angle to the inner faces of the 10 x 8 room's walls."""
    dx, dy = np.cos(world_angles), np.sin(world_angles)
    with np.errstate(divide="ignore"):
        tx = np.where(dx > 0, (10 - T / 2 - x) / dx, (T / 2 - x) / dx)
        ty = np.where(dy > 0, (8 - T / 2 - y) / dy, (T / 2 - y) / dy)
    return np.minimum(np.abs(tx), np.abs(ty))


@pytest.mark.parametrize("backend", ["analytic", "bullet"])
def test_lidar_matches_room_geometry(backend: str) -> None:
    with SimWorld(room()) as world:
        lidar = Lidar(world, LidarSpec(beams=720, max_range_m=20.0, height_m=0.25), backend=backend)  # type: ignore[arg-type]
        pose = Pose2D(3.0, 4.5, 0.7)
        scan = lidar.scan(pose)
        assert scan.angles.shape == scan.ranges.shape == (720,)
        assert scan.angles[0] == pytest.approx(-math.pi)
        expected = analytic_room_ranges(pose.x, pose.y, scan.angles + pose.yaw)
        assert np.all(np.abs(scan.ranges - expected) <= 0.1)  # every beam within one 0.1 m cell
        # Forward (robot frame angle 0) beam, by hand: heading 0.7 rad from (3, 4.5) meets y = 7.925.
        forward = int(np.argmin(np.abs(scan.angles)))
        assert scan.ranges[forward] == pytest.approx(
            min((7.925 - 4.5) / math.sin(0.7), (9.925 - 3) / math.cos(0.7)), abs=0.01
        )


def test_lidar_out_of_range_is_inf() -> None:
    with SimWorld(room()) as world:
        scan = Lidar(world, LidarSpec(beams=360, max_range_m=4.0)).scan(Pose2D(5.0, 4.0, 0.0))
        expected = analytic_room_ranges(5.0, 4.0, scan.angles)
        assert np.array_equal(np.isinf(scan.ranges), expected > 4.0)
        assert scan.max_range == 4.0


def test_lidar_band_sees_low_floor_objects_not_hanging_ones() -> None:
    shoe = SceneObject("shoe_1", "sneakers", (5.0, 4.0), (0.3, 0.4, 0.1), (1.0, 0.0, 0.0))
    lamp = SceneObject("lamp_1", "lamp", (3.0, 4.0), (0.4, 0.4, 0.3), (1.0, 1.0, 0.0), z=1.5)
    with SimWorld(room((shoe, lamp))) as world:
        pose = Pose2D(4.0, 4.0, 0.0)
        ahead, behind = 360, 0  # beams at angle 0 and -pi
        scan = Lidar(world, LidarSpec(beams=720, height_m=0.25, obstacle_band_m=(0.02, 1.0))).scan(pose)
        assert scan.ranges[ahead] == pytest.approx(1.0 - 0.15)  # the 0.1 m high shoe, below the sensor
        assert scan.ranges[behind] == pytest.approx(4.0 - T / 2)  # under the lamp to the wall
        planar = Lidar(world, LidarSpec(beams=720, height_m=0.25, obstacle_band_m=(0.25, 0.25))).scan(pose)
        assert planar.ranges[ahead] == pytest.approx(10.0 - T / 2 - 4.0)  # over the shoe
        with pytest.raises(ValueError):
            Lidar(world, LidarSpec(obstacle_band_m=(1.0, 0.5)))


@pytest.mark.parametrize("scene_name", ["apartment_1", "camping_site"])
def test_analytic_and_bullet_backends_agree_on_a_planar_scan(scene_name: str) -> None:
    scene = load_scene(scene_name)
    with SimWorld(scene) as world:
        h = 0.25
        spec = LidarSpec(beams=720, max_range_m=20.0, height_m=h, obstacle_band_m=(h, h))
        fast, ref = Lidar(world, spec), Lidar(world, spec, backend="bullet")
        rng = np.random.default_rng(1)
        for x, y, yaw in [
            scene.start,
            *rng.uniform((*scene.bounds[:2], -3.0), (*scene.bounds[2:], 3.0), (3, 3)),
        ]:
            pose = Pose2D(float(x), float(y), float(yaw))
            if world.clearance(pose.x, pose.y) <= 0.0:
                continue  # inside a body the backends legitimately differ (0 against no hit)
            a, b = fast.scan(pose).ranges, ref.scan(pose).ranges
            assert np.array_equal(np.isfinite(a), np.isfinite(b))
            finite = np.isfinite(a)
            assert np.max(np.abs(a[finite] - b[finite])) < 0.01


def test_bullet_lidar_ignores_the_robot_body() -> None:
    with SimWorld(room()) as world:
        robot = SimRobot(world, get_profile("rover").without_cameras(), Pose2D(5.0, 4.0, 0.0))
        ranges = Lidar(world, robot.profile.lidar, backend="bullet").scan(robot.pose).ranges
        assert np.all(ranges > 3.0)


def test_rate_schedule() -> None:
    rate = RateSchedule(2.0)
    assert [rate.poll(t) for t in (0.0, 0.25, 0.5, 0.55, 0.9999999)] == [True, False, True, False, True]
    assert rate.poll(1.7)  # late poll: one frame, next one back on the 0.5 s grid
    assert rate.next_s == pytest.approx(2.0)
    assert not rate.poll(1.9) and rate.poll(2.0)
    phased = RateSchedule(1.0, phase_s=0.3)
    assert [phased.poll(t) for t in (0.0, 0.2, 0.3, 1.0, 1.3)] == [False, False, True, False, True]
    with pytest.raises(ValueError):
        RateSchedule(0.0)


FLAT = CameraSpec(
    "front", hfov_rad=math.radians(90.0), width_px=160, height_px=120, height_m=0.5, pitch_rad=0.0
)
RED_BOX = SceneObject("box_1", "box", (5.0, 4.0), (0.4, 0.6, 1.0), (1.0, 0.0, 0.0))


def test_camera_sees_object_ahead_and_not_behind() -> None:
    with SimWorld(room((RED_BOX,))) as world:
        cam = Camera(world, FLAT)
        frame = cam.render(Pose2D(3.0, 4.0, 0.0), t=2.5)
        seen = frame.segmentation == 0
        assert seen.sum() > 100
        # Depth along the optical axis to the box's near face at x = 4.8 from x = 3.
        assert np.allclose(frame.depth[seen], 1.8, atol=0.02)
        assert frame.rgb[seen].mean(axis=0)[0] > 150 and frame.rgb[seen].mean(axis=0)[1] < 60
        # The box centre projects, through the intrinsics, onto a box pixel.
        k = frame.intrinsics
        assert frame.segmentation[round(k.cy), round(k.cx)] == 0
        away = cam.render(Pose2D(3.0, 4.0, math.pi), t=2.5)
        assert not (away.segmentation == 0).any()
        assert (frame.name, frame.t, frame.position, frame.yaw) == ("front", 2.5, (3.0, 4.0, 0.5), 0.0)
        assert frame.rgb.shape == (120, 160, 3) and frame.rgb.dtype == np.uint8
        assert frame.depth.dtype == np.float32 and frame.segmentation.dtype == np.int32


def test_mounted_camera_offsets_and_object_off_axis() -> None:
    with SimWorld(room((RED_BOX,))) as world:
        cam = Camera(world, CameraSpec("left", yaw_offset_rad=math.pi / 2, pitch_rad=0.0, height_m=0.5), 0.3)
        frame = cam.render(Pose2D(5.0, 2.0, 0.0), 0.0)  # box is 2 m to the robot's left
        assert frame.position == pytest.approx((5.0, 2.3, 0.5))
        assert frame.yaw == pytest.approx(math.pi / 2)
        seen = frame.segmentation == 0
        assert seen.any() and np.allclose(frame.depth[seen], 4.0 - 0.3 - 2.3, atol=0.02)


def _blue(rgb: np.ndarray) -> np.ndarray:
    return (rgb[:, :, 2] > 150) & (rgb[:, :, 0] < 80)


@pytest.mark.parametrize("size", [(160, 120), (112, 84), (64, 48)])
def test_intrinsics_principal_point_by_edge_sweep(size: tuple[int, int]) -> None:
    w, h = size
    with SimWorld(room()) as world:
        cam = Camera(world, CameraSpec("c", width_px=w, height_px=h, pitch_rad=0.0, height_m=1.0))
        k, pose, dist = cam.intrinsics, Pose2D(2.0, 4.0, 0.0), 2.0
        shape = pybullet.createVisualShape(
            pybullet.GEOM_BOX,
            halfExtents=[0.01, 2.0, 2.0],
            rgbaColor=[0, 0, 1, 1],
            physicsClientId=world.client,
        )
        board = pybullet.createMultiBody(0, -1, shape, [0, 0, -10], physicsClientId=world.client)
        for offset_px, first_col in ((-0.3, round(k.cx)), (0.3, round(k.cx) + 1)):
            # Left edge of the board at image offset (u - cx) = offset_px; the board lies to its right.
            y_edge = pose.y - offset_px * dist / k.fx
            world.place_body(board, pose.x + dist, y_edge - 2.0, 1.0, 0.0)
            blue = _blue(cam.render(pose, 0.0).rgb).any(axis=0)
            assert int(np.argmax(blue)) == first_col
        for offset_px, first_row in ((-0.3, round(k.cy)), (0.3, round(k.cy) + 1)):
            # Top edge of the board at image offset (v - cy) = offset_px; the board lies below it.
            z_edge = 1.0 - offset_px * dist / k.fy
            world.place_body(board, pose.x + dist, pose.y, z_edge - 2.0, 0.0)
            blue = _blue(cam.render(pose, 0.0).rgb).any(axis=1)
            assert int(np.argmax(blue)) == first_row


def test_painted_floor_equals_the_rendered_floor() -> None:
    with SimWorld(room((RED_BOX,))) as world:
        for spec in (get_profile("rover").cameras[0], get_profile("spot").cameras[0]):
            cam = Camera(world, spec, 0.3)
            pose = Pose2D(2.0, 3.0, 0.2)
            painted = cam.render(pose, 0.0)
            floor_rgba = [*FLOOR_COLOR, 1.0]
            pybullet.changeVisualShape(
                world.floor_body, -1, rgbaColor=floor_rgba, physicsClientId=world.client
            )
            rendered = cam.render(pose, 0.0)
            pybullet.changeVisualShape(
                world.floor_body, -1, rgbaColor=[0, 0, 0, 0], physicsClientId=world.client
            )
            floor = rendered.depth < 1.5  # the near floor: lower image rows
            assert floor.sum() > 0.1 * floor.size
            assert np.array_equal(painted.rgb, rendered.rgb)
            finite = np.isfinite(painted.depth)
            assert np.array_equal(finite, np.isfinite(rendered.depth))
            assert np.max(np.abs(painted.depth[finite] - rendered.depth[finite])) < 1e-3


def test_rendering_is_deterministic_across_worlds() -> None:
    frames = []
    for _ in range(2):
        with SimWorld(room((RED_BOX,))) as world:
            frames.append(Camera(world, FLAT).render(Pose2D(3.0, 4.5, 0.1), 0.0))
    assert np.array_equal(frames[0].rgb, frames[1].rgb)
    assert np.array_equal(frames[0].depth, frames[1].depth)


def test_a_lens_against_a_wall_sees_the_wall_not_what_lies_behind_it(monkeypatch: pytest.MonkeyPatch) -> None:
    # An inner wall x = 4.9..5.1 and the red box behind it at x = 6; the lens 0.03 m before the
    # wall is inside the near clipping plane (0.05 m), which would cut the wall away.
    walls = (*room().walls, Wall(5.0, 0.5, 5.0, 7.5))
    box = SceneObject("box_1", "box", (6.0, 4.0), (0.4, 0.4, 0.8), (0.9, 0.1, 0.1))
    scene = Scene("split room", "indoor", (0.0, 0.0, 10.0, 8.0), (1.0, 1.0, 0.0), walls=walls, objects=(box,))
    with SimWorld(scene) as world:
        cam = Camera(world, FLAT)
        face = 5.0 - T / 2
        pressed = cam.render(Pose2D(face - 0.03, 4.0, 0.0), t=0.0)
        assert cam.lens_clearance(pressed.position) == pytest.approx(0.03)
        assert not (pressed.segmentation >= 0).any()
        assert np.allclose(pressed.depth, 0.03) and (pressed.rgb == 40).all()
        near = cam.render(Pose2D(face - 0.3, 4.0, 0.0), t=0.0)  # a normal view of the wall
        assert not (near.segmentation >= 0).any()
        assert np.isfinite(near.depth).all() and np.allclose(near.depth[60, 80], 0.3, atol=0.02)
        # Why the check exists: rendered as is, the clipped wall shows the box behind it.
        monkeypatch.setattr(cam, "lens_clearance", lambda eye: math.inf)
        assert (cam.render(Pose2D(face - 0.03, 4.0, 0.0), t=0.0).segmentation == 0).sum() > 100
        monkeypatch.undo()
        away = cam.render(Pose2D(2.0, 4.0, 0.0), t=0.0)  # clear of every wall: rendered
        assert away.rgb.std() > 0 and np.allclose(away.depth[60, 80], face - 2.0, atol=0.02)
