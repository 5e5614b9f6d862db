"""The node's parameter file: defaults, the ROS 2 layout, and errors that name the field."""

from __future__ import annotations

from pathlib import Path

import pytest

from executive.ros.params import CameraParams, NodeParams, ParamsError, load_params, params_from_dict


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "vlnav.yaml"
    path.write_text(text)
    return path


def test_empty_file_gives_the_defaults(tmp_path: Path) -> None:
    params = load_params(_write(tmp_path, ""))
    assert params == NodeParams()
    assert params.robot.odometry_topic == "/state_estimation" and params.robot.command == "way_point"


def test_ros2_layout_and_nested_values(tmp_path: Path) -> None:
    text = """
vlnav:
  ros__parameters:
    use_sim_time: true
    robot:
      scan_source: cloud
      command: goal_pose
      stale_pose_s: 2
      cloud: {beams: 360, z_min_m: -0.3, z_max_m: 0.8}
      cameras:
        - {name: front, color_topic: /c, depth_topic: /d, info_topic: /i, yaw_offset_rad: 0.5}
    mission: {bounds: [0, 0, 16, 12], time_limit_s: 900}
"""
    params = load_params(_write(tmp_path, text))
    assert params.use_sim_time is True
    assert params.robot.scan_source == "cloud" and params.robot.command == "goal_pose"
    assert params.robot.stale_pose_s == 2.0 and isinstance(params.robot.stale_pose_s, float)
    assert params.robot.cloud.beams == 360 and params.robot.cloud.z_max_m == 0.8
    assert params.robot.cameras == (CameraParams("front", "/c", "/d", "/i", yaw_offset_rad=0.5),)
    assert params.mission.bounds == (0.0, 0.0, 16.0, 12.0) and params.mission.time_limit_s == 900.0


@pytest.mark.parametrize(
    ("data", "field", "reason"),
    [
        ({"robot": {"stale_pose_s": -1}}, "robot.stale_pose_s", "must be > 0"),
        ({"robot": {"stale_pose": 1}}, "robot.stale_pose", "unknown key"),
        ({"use_sim_time": "yes"}, "use_sim_time", "expected true or false"),
        ({"robot": {"command": "cmd_vel"}}, "robot.command", "must be one of way_point, goal_pose"),
        (
            {"robot": {"waypoint_mode": "next"}},
            "robot.waypoint_mode",
            "must be one of vertex, lookahead, final",
        ),
        ({"robot": {"cloud": {"beams": 1.5}}}, "robot.cloud.beams", "expected an integer"),
        ({"robot": {"cloud": {"z_min_m": 1, "z_max_m": 0}}}, "robot.cloud.z_max_m", "need z_min_m < z_max_m"),
        ({"mission": {"bounds": [0, 0, 1]}}, "mission.bounds", "expected a list of 4 values"),
        ({"mission": {"bounds": [0, 0, -1, 1]}}, "mission.bounds", "max > min"),
        ({"mission": {"tick_hz": True}}, "mission.tick_hz", "expected a number"),
        ({"robot": {"cameras": [{"name": "a"}]}}, "robot.cameras[0].color_topic", "is required"),
        ({"robot": {"odometry_topic": ""}}, "robot.odometry_topic", "non-empty string"),
        ({"publish": []}, "publish", "expected a mapping"),
        ({"mission": {"kind": "patrol"}}, "mission.kind", "must be one of vlnav, exploration"),
        ({"mission": {"method": "vlmaps"}}, "mission.method", "must be one of vlnav, vlnav-no-ibtp"),
        (
            {"robot": {"sim_camera_profile": "drone"}},
            "robot.sim_camera_profile",
            "must be one of rover, spot",
        ),
        (
            {"perception": {"detector": "yolo"}},
            "perception.detector",
            "must be one of auto, simulated, topic",
        ),
        ({"perception": {"max_images": 0}}, "perception.max_images", "must be >= 1"),
        ({"perception": {"scene_wait_s": -1}}, "perception.scene_wait_s", "must be >= 0"),
        ({"reasoner": {"kind": "gpt"}}, "reasoner.kind", "must be one of embedded, openai, llamacpp"),
        ({"reasoner": {"timeout_s": 0}}, "reasoner.timeout_s", "must be > 0"),
        ({"reasoner": {"api_key": "sk-"}}, "reasoner.api_key", "unknown key"),
    ],
)
def test_bad_values_name_the_field(data: dict[str, object], field: str, reason: str) -> None:
    with pytest.raises(ParamsError) as info:
        params_from_dict(data, "params.yaml")
    assert info.value.field_path == field
    assert reason in info.value.reason
    assert str(info.value).startswith(f"params.yaml: {field}: ")


def test_duplicate_camera_names_are_rejected() -> None:
    cam = {"name": "front", "color_topic": "/c", "depth_topic": "/d", "info_topic": "/i"}
    with pytest.raises(ParamsError, match=r"robot\.cameras: camera names must be unique"):
        params_from_dict({"robot": {"cameras": [cam, cam]}})


def test_missing_and_malformed_files(tmp_path: Path) -> None:
    with pytest.raises(ParamsError, match="cannot read"):
        load_params(tmp_path / "nope.yaml")
    with pytest.raises(ParamsError, match="not valid YAML"):
        load_params(_write(tmp_path, "robot: [unclosed"))


def test_vlnav_mission_perception_and_reasoner_sections(tmp_path: Path) -> None:
    text = """
mission: {kind: vlnav, method: vlnav-no-ibtp}
robot:
  sim_camera_profile: spot
  cameras:
    - {name: arm, color_topic: /c, depth_topic: /d, info_topic: /i, left_m: 0.2, segmentation_topic: /s}
perception: {detector: topic, detections_topic: /detector/out, images_dir: /tmp/views, seed: 3}
reasoner: {kind: openai, base_url: "http://gpu:8000/v1", model: qwen3-vl-8b, timeout_s: 30, latency_s: null}
"""
    params = load_params(_write(tmp_path, text))
    assert (params.mission.kind, params.mission.method) == ("vlnav", "vlnav-no-ibtp")
    assert params.robot.sim_camera_profile == "spot"
    assert params.robot.cameras[0].left_m == 0.2 and params.robot.cameras[0].segmentation_topic == "/s"
    p = params.perception
    assert (p.detector, p.detections_topic, p.images_dir, p.seed) == (
        "topic",
        "/detector/out",
        "/tmp/views",
        3,
    )
    r = params.reasoner
    assert r.backend_options() == {
        "base_url": "http://gpu:8000/v1",
        "model": "qwen3-vl-8b",
        "timeout_s": 30.0,
    }
    assert r.latency_s is None
    defaults = NodeParams()
    assert (defaults.mission.kind, defaults.perception.detector, defaults.reasoner.kind) == (
        "vlnav",
        "auto",
        "embedded",
    )
    assert defaults.reasoner.backend_options() == {}
    llama = params_from_dict(
        {"reasoner": {"kind": "llamacpp", "model_path": "/m.gguf", "base_url": "ignored"}}
    )
    assert llama.reasoner.backend_options() == {"model_path": "/m.gguf"}
