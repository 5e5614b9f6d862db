"""Sensor records shared by every layer: poses, scans, camera frames and observations.

Frames: the *map frame* is a right-handed, z-up world frame in metres; yaw is measured from the
map x axis, counter-clockwise, in radians. The *robot frame* has x forward, y left. Scan angles are
in the robot frame. Images are row-major with row 0 at the top.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt


@dataclass(frozen=True)
class Pose2D:
    """A planar pose in the map frame: position in metres, heading in radians (CCW from +x)."""

    x: float
    y: float
    yaw: float

    @property
    def xy(self) -> npt.NDArray[np.float64]:
        """The position as a ``(2,)`` array, metres."""
        return np.array([self.x, self.y], dtype=np.float64)


@dataclass(frozen=True)
class LaserScan:
    """One planar range scan.

    Attributes:
        angles: ``(N,)`` beam angles in the robot frame, radians (0 = forward, CCW positive).
        ranges: ``(N,)`` measured ranges in metres; ``inf`` (or anything ``>= max_range``) means
            the beam returned nothing within range.
        max_range: the sensor's maximum range, metres.
    """

    angles: npt.NDArray[np.float64]
    ranges: npt.NDArray[np.float64]
    max_range: float


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole intrinsics in pixels, with the depth clipping planes in metres."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    near: float = 0.05
    far: float = 20.0

    @property
    def hfov(self) -> float:
        """Horizontal field of view, radians."""
        return float(2.0 * np.arctan2(self.width / 2.0, self.fx))


@dataclass(frozen=True)
class CameraFrame:
    """One rendered (or received) camera image set.

    Attributes:
        name: the camera's name in its robot profile (``front``, ``left``, ...).
        t: capture time, seconds on the mission clock.
        rgb: ``(H, W, 3)`` uint8 colour image.
        depth: ``(H, W)`` float32 depth along the optical axis, metres.
        segmentation: ``(H, W)`` int32 instance index per pixel, ``-1`` where no searchable object
            is seen. The index refers to the world's object table (the simulator's scene objects);
            real cameras leave it all ``-1``.
        intrinsics: the pinhole model of this image.
        position: camera optical centre in the map frame, metres ``(x, y, z)``.
        yaw: camera heading in the map frame, radians.
        pitch: camera pitch, radians, positive looking down.
    """

    name: str
    t: float
    rgb: npt.NDArray[np.uint8]
    depth: npt.NDArray[np.float32]
    segmentation: npt.NDArray[np.int32]
    intrinsics: CameraIntrinsics
    position: tuple[float, float, float]
    yaw: float
    pitch: float = 0.0


@dataclass(frozen=True)
class Observation:
    """Everything the robot sensed at one instant.

    Attributes:
        t: time of the observation, seconds on the mission clock.
        pose: robot pose in the map frame.
        scan: the planar LiDAR scan taken at ``pose``.
        cameras: camera frames captured at this instant (empty when no camera was due).
    """

    t: float
    pose: Pose2D
    scan: LaserScan
    cameras: tuple[CameraFrame, ...] = field(default_factory=tuple)
