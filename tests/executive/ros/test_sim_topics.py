"""What the bridge and the node agree on: camera topics and mounts, and the scene's object table."""

from __future__ import annotations

import json
import math

import pytest

from executive.ros.params import CameraParams, FieldError, RosRobotParams
from executive.ros.robot import camera_position, camera_yaw
from executive.ros.sim_topics import (
    SceneObjectsError,
    camera_topics,
    profile_camera_params,
    robot_cameras,
    scene_objects_from_json,
    scene_objects_to_json,
)
from memory.types import Pose2D
from sim.scenes import load_scene
from sim.simulation import Simulation


def test_camera_topics() -> None:
    assert camera_topics("front") == {
        "color": "/camera/front/color/image_raw",
        "depth": "/camera/front/depth/image_raw",
        "info": "/camera/front/color/camera_info",
        "segmentation": "/camera/front/segmentation",
    }


@pytest.mark.parametrize("profile", ["spot", "rover"])
def test_profile_cameras_sit_where_the_simulator_renders_them(profile: str) -> None:
    pose = Pose2D(2.0, 1.5, 2.5)
    params = {c.name: c for c in profile_camera_params(profile)}
    with Simulation.create("apartment_1", profile) as sim:
        cameras = sim.robot.cameras
        assert [c.spec.name for c in cameras] == list(params)
        for cam in cameras:
            p = params[cam.spec.name]
            assert camera_position(p, pose) == pytest.approx(cam.optical_centre(pose), abs=1e-9)
            expected_yaw = pose.yaw + cam.spec.yaw_offset_rad
            assert camera_yaw(p, pose) == pytest.approx(
                math.atan2(math.sin(expected_yaw), math.cos(expected_yaw))
            )
            assert (
                p.pitch_rad == cam.spec.pitch_rad
                and p.segmentation_topic == camera_topics(p.name)["segmentation"]
            )


def test_robot_cameras_add_the_profile_to_the_configured_ones() -> None:
    own = CameraParams("arm", "/arm/color", "/arm/depth", "/arm/info")
    assert robot_cameras(RosRobotParams(cameras=(own,))) == (own,)
    both = robot_cameras(RosRobotParams(cameras=(own,), sim_camera_profile="rover"))
    assert [c.name for c in both] == ["arm", "front"]
    clash = CameraParams("front", "/f/color", "/f/depth", "/f/info")
    with pytest.raises(FieldError, match="also cameras of profile 'rover'"):
        robot_cameras(RosRobotParams(cameras=(clash,), sim_camera_profile="rover"))


def test_the_object_table_round_trips_in_segmentation_order() -> None:
    scene = load_scene("apartment_1")
    name, objects = scene_objects_from_json(scene_objects_to_json(scene.name, scene.objects))
    assert name == "apartment_1" and objects == scene.objects


@pytest.mark.parametrize(
    ("data", "error"),
    [
        ("{", "not JSON"),
        ({"objects": 3}, "expected {'scene'"),
        ({"objects": [{"id": "a", "label": "", "position": [0, 0]}]}, "objects[0].label"),
        ({"objects": [{"id": "a", "label": "b", "position": [0], "size": [1, 1, 1]}]}, "objects[0].position"),
        (
            {"objects": [{"id": "a", "label": "b", "position": [0, 0], "size": [1, 1, 1], "color": "red"}]},
            "objects[0].color",
        ),
    ],
)
def test_a_bad_object_table_names_the_field(data: object, error: str) -> None:
    text = data if isinstance(data, str) else json.dumps(data)
    with pytest.raises(SceneObjectsError) as info:
        scene_objects_from_json(text)
    assert error in str(info.value)
