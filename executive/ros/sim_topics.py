"""What ``vlnav sim-ros`` and ``vlnav ros`` agree on for simulated perception (no rclpy here).

- Camera topics: ``/camera/<name>/color/image_raw``, ``/camera/<name>/depth/image_raw``,
  ``/camera/<name>/color/camera_info`` and, **simulation only**, ``/camera/<name>/segmentation``
  (``32SC1``: per pixel, the index of the scene object it shows in the object table, ``-1`` for
  none). A real camera has no segmentation; the simulated detector needs it.
- The object table, **simulation only**: the scene's searchable objects as JSON on the latched
  ``/sim/scene_objects`` (``std_msgs/String``), in the order the segmentation indexes them, so the
  node's in-process simulated detector scores exactly the objects the bridge renders.
- Camera mounts: :func:`profile_camera_params` turns a robot profile's cameras into the node's
  ``CameraParams`` with the simulator's own mount geometry (optical centre ``radius + standoff``
  from the robot's centre along the camera's heading).

Object table JSON: ``{"scene": NAME, "objects": [{"id", "label", "position": [x, y], "size":
[sx, sy, sz], "color": [r, g, b], "attributes": [...], "z", "yaw", "color_name"}, ...]}`` (metres,
radians, map frame; colours 0..1).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import Any

from executive.ros.params import CameraParams, FieldError, RosRobotParams
from sim.profiles import get_profile
from sim.scenes import SceneObject
from sim.sensors import CAMERA_STANDOFF_M

SCENE_OBJECTS_TOPIC = "/sim/scene_objects"


class SceneObjectsError(ValueError):
    """An object table message that does not parse; the message says which field and why."""


def camera_topics(name: str) -> dict[str, str]:
    """The bridge's topics of camera ``name``: ``color``, ``depth``, ``info`` and ``segmentation``."""
    base = f"/camera/{name}"
    return {
        "color": f"{base}/color/image_raw",
        "depth": f"{base}/depth/image_raw",
        "info": f"{base}/color/camera_info",
        "segmentation": f"{base}/segmentation",
    }


def profile_camera_params(profile_name: str, max_skew_s: float = 0.1) -> tuple[CameraParams, ...]:
    """The node's ``CameraParams`` for every camera of a simulated robot profile (mounts and topics).

    Raises:
        sim.profiles.UnknownProfileError: for an unknown profile.
    """
    profile = get_profile(profile_name)
    mount_m = profile.radius_m + CAMERA_STANDOFF_M
    cameras = []
    for spec in profile.cameras:
        topics = camera_topics(spec.name)
        cameras.append(
            CameraParams(
                name=spec.name,
                color_topic=topics["color"],
                depth_topic=topics["depth"],
                info_topic=topics["info"],
                forward_m=mount_m * math.cos(spec.yaw_offset_rad),
                left_m=mount_m * math.sin(spec.yaw_offset_rad),
                height_m=spec.height_m,
                yaw_offset_rad=spec.yaw_offset_rad,
                pitch_rad=spec.pitch_rad,
                max_skew_s=max_skew_s,
                segmentation_topic=topics["segmentation"],
            )
        )
    return tuple(cameras)


def robot_cameras(params: RosRobotParams) -> tuple[CameraParams, ...]:
    """The cameras a robot listens to: ``params.cameras`` plus those of ``sim_camera_profile``.

    Raises:
        FieldError: when a profile camera has the name of an explicitly configured one.
    """
    cameras = tuple(params.cameras)
    if params.sim_camera_profile is None:
        return cameras
    names = {c.name for c in cameras}
    extra = profile_camera_params(params.sim_camera_profile)
    clash = sorted(names & {c.name for c in extra})
    if clash:
        raise FieldError(
            "cameras", f"names {clash} are also cameras of profile {params.sim_camera_profile!r}"
        )
    return cameras + extra


def scene_objects_to_json(scene_name: str, objects: Sequence[SceneObject]) -> str:
    """The object table message (see the module docstring)."""
    return json.dumps(
        {
            "scene": scene_name,
            "objects": [
                {
                    "id": o.id,
                    "label": o.label,
                    "position": list(o.position),
                    "size": list(o.size),
                    "color": list(o.color),
                    "attributes": list(o.attributes),
                    "z": o.z,
                    "yaw": o.yaw,
                    "color_name": o.color_name,
                }
                for o in objects
            ],
        }
    )


def scene_objects_from_json(text: str) -> tuple[str, tuple[SceneObject, ...]]:
    """Parse an object table message into ``(scene name, objects)`` in segmentation-index order.

    Raises:
        SceneObjectsError: not JSON, or a field missing or of the wrong type (named).
    """
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise SceneObjectsError(f"not JSON: {exc}") from exc
    if not isinstance(data, dict) or not isinstance(data.get("objects"), list):
        raise SceneObjectsError("expected {'scene': ..., 'objects': [...]}")
    objects = tuple(_scene_object(item, f"objects[{i}]") for i, item in enumerate(data["objects"]))
    return str(data.get("scene", "")), objects


def _numbers(item: dict[str, Any], key: str, count: int, path: str) -> tuple[float, ...]:
    value = item.get(key)
    if (
        not isinstance(value, list)
        or len(value) != count
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
    ):
        raise SceneObjectsError(f"{path}.{key}: expected {count} numbers, got {value!r}")
    return tuple(float(v) for v in value)


def _scene_object(item: object, path: str) -> SceneObject:
    if not isinstance(item, dict):
        raise SceneObjectsError(f"{path}: expected an object")
    for key in ("id", "label"):
        if not isinstance(item.get(key), str) or not item[key]:
            raise SceneObjectsError(f"{path}.{key}: expected a non-empty string")
    attributes = item.get("attributes", [])
    if not isinstance(attributes, list) or not all(isinstance(a, str) for a in attributes):
        raise SceneObjectsError(f"{path}.attributes: expected a list of strings")
    x, y = _numbers(item, "position", 2, path)
    sx, sy, sz = _numbers(item, "size", 3, path)
    r, g, b = _numbers(item, "color", 3, path)
    color_name = item.get("color_name")
    return SceneObject(
        id=item["id"],
        label=item["label"],
        position=(x, y),
        size=(sx, sy, sz),
        color=(r, g, b),
        attributes=tuple(attributes),
        z=float(item.get("z", 0.0)),
        yaw=float(item.get("yaw", 0.0)),
        color_name=color_name if isinstance(color_name, str) else None,
    )


__all__ = [
    "SCENE_OBJECTS_TOPIC",
    "SceneObjectsError",
    "camera_topics",
    "profile_camera_params",
    "robot_cameras",
    "scene_objects_from_json",
    "scene_objects_to_json",
]
