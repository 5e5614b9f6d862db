"""The built-in robot profiles and their lookup."""

from __future__ import annotations

import math

import pytest

from sim.profiles import PROFILES, UnknownProfileError, get_profile


def test_spot_has_five_surround_cameras_covering_the_full_turn() -> None:
    spot = get_profile("spot")
    assert spot.max_speed_mps == pytest.approx(1.0)
    names = [cam.name for cam in spot.cameras]
    assert names == ["front_left", "front_right", "left", "right", "back"]
    # Every bearing around the robot lies inside at least one camera's field of view.
    for deg in range(-180, 180):
        bearing = math.radians(deg)
        assert any(
            abs(math.remainder(bearing - cam.yaw_offset_rad, 2 * math.pi)) <= cam.hfov_rad / 2
            for cam in spot.cameras
        ), deg


def test_rover_has_one_forward_d455() -> None:
    rover = get_profile("rover")
    assert rover.max_speed_mps == pytest.approx(0.8)
    (cam,) = rover.cameras
    assert cam.yaw_offset_rad == 0.0
    assert math.degrees(cam.hfov_rad) == pytest.approx(87.0)
    assert math.degrees(cam.pitch_rad) == pytest.approx(7.0)


@pytest.mark.parametrize("name", sorted(PROFILES))
def test_profiles_are_small_slow_and_see_the_floor_objects(name: str) -> None:
    profile = get_profile(name)
    assert profile.name == name
    assert 720 <= profile.lidar.beams <= 1440
    assert 15.0 <= profile.lidar.max_range_m <= 20.0
    assert 0.1 <= profile.lidar.height_m <= 0.35
    low, high = profile.lidar.obstacle_band_m
    assert low <= 0.05  # shoes on the floor are obstacles
    assert profile.body_height_m <= high <= profile.body_height_m + 0.3  # the body's height, not a lamp above
    for cam in profile.cameras:
        assert cam.width_px * cam.height_px <= 160 * 120
        assert 1.0 <= cam.rate_hz <= 2.0
        assert 0 <= cam.phase_s < 1.0 / cam.rate_hz
    assert len({cam.name for cam in profile.cameras}) == len(profile.cameras)
    assert profile.without_cameras().cameras == ()
    assert profile.without_cameras().radius_m == profile.radius_m


def test_spot_camera_phases_are_staggered() -> None:
    phases = [cam.phase_s for cam in get_profile("spot").cameras]
    assert len(set(phases)) == len(phases)


def test_unknown_profile_names_the_known_ones() -> None:
    with pytest.raises(UnknownProfileError) as info:
        get_profile("hovercraft")
    assert "hovercraft" in str(info.value)
    assert "rover" in str(info.value) and "spot" in str(info.value)
    assert isinstance(info.value, KeyError)
