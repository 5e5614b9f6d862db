import math

import numpy as np
import pytest

from memory.types import CameraFrame, CameraIntrinsics, LaserScan, Observation, Pose2D


def test_pose_xy_and_immutability() -> None:
    pose = Pose2D(1.5, -2.0, 0.3)
    np.testing.assert_array_equal(pose.xy, [1.5, -2.0])
    with pytest.raises(AttributeError):
        pose.x = 0.0  # type: ignore[misc]


def test_intrinsics_hfov_from_focal_length() -> None:
    assert CameraIntrinsics(width=160, height=120, fx=80.0, fy=80.0, cx=80.0, cy=60.0).hfov == pytest.approx(
        math.pi / 2
    )
    assert CameraIntrinsics(
        width=100, height=100, fx=50.0 / math.tan(math.radians(30)), fy=1, cx=50, cy=50
    ).hfov == pytest.approx(math.radians(60))


def test_observation_defaults_to_no_cameras() -> None:
    scan = LaserScan(angles=np.zeros(3), ranges=np.full(3, np.inf), max_range=10.0)
    obs = Observation(t=2.0, pose=Pose2D(0, 0, 0), scan=scan)
    assert obs.cameras == ()
    frame = CameraFrame(
        "front", 2.0, np.zeros((2, 2, 3), np.uint8), np.ones((2, 2), np.float32), -np.ones((2, 2), np.int32),
        CameraIntrinsics(2, 2, 1.0, 1.0, 1.0, 1.0), (0.0, 0.0, 0.5), 0.0,
    )  # fmt: skip
    assert Observation(2.0, Pose2D(0, 0, 0), scan, (frame,)).cameras[0].pitch == 0.0
