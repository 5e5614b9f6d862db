"""Robot profiles: footprint, speed limits, LiDAR and cameras of the simulated robots.

``spot`` is the DARPA TIAMAT setup of the paper (section 4: a Boston Dynamics Spot with five
surround RGB-D cameras); ``rover`` is the paper's real-robot platform (a wheeled rover with a
Livox Mid-360 LiDAR and one forward Intel RealSense D455, 87 degree horizontal field of view,
tilted 7 degrees down).

Images are small and camera rates low on purpose: the benchmark runs hundreds of simulated
episodes on two cores, and the tiny renderer's cost grows with the pixels drawn (about 6 ms for a
160x120 indoor view, 3 ms at 112x84). With these defaults one simulated second (observing at
10 Hz) costs about 20 ms of CPU for ``spot`` and 12-20 ms for ``rover`` in the apartments
(``sim.simulation`` has the measuring script). All angles are radians; camera yaw offsets are
CCW from the robot's x (forward) axis; positive pitch looks down.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class LidarSpec:
    """A 360 degree LiDAR whose returns are flattened into one planar scan.

    The paper's robots carry a 3-D LiDAR (Livox Mid-360) and a terrain analysis that keeps the
    points between the ground and the robot's height as obstacles; the simulated scan does the
    same: a beam stops at the first body that reaches into ``obstacle_band_m``, so shoes lying
    on the floor are seen and a lamp hanging above the robot is not.

    Attributes:
        beams: number of beams, evenly spaced over a full turn starting at -pi (robot frame).
        max_range_m: farthest return, metres; beyond it a beam reports ``inf``.
        height_m: height of the sensor above the floor, metres; the ``bullet`` backend casts a
            single plane at this height.
        obstacle_band_m: ``(low, high)`` heights above the floor, metres: bodies reaching into
            this band return beams; ``(height_m, height_m)`` makes a strictly planar scanner.
    """

    beams: int = 720
    max_range_m: float = 20.0
    height_m: float = 0.25
    obstacle_band_m: tuple[float, float] = (0.02, 1.0)


@dataclass(frozen=True)
class CameraSpec:
    """One RGB-D camera on the robot's body.

    Attributes:
        name: camera name, unique in its profile (appears in ``CameraFrame.name``).
        yaw_offset_rad: heading of the optical axis relative to the robot's forward axis, radians, CCW.
        hfov_rad: horizontal field of view, radians.
        width_px: image width, pixels.
        height_px: image height, pixels.
        height_m: height of the optical centre above the floor, metres.
        pitch_rad: downward tilt of the optical axis, radians (positive looks down).
        rate_hz: frames per second of simulated time, Hz.
        phase_s: the camera fires at ``phase_s + k / rate_hz`` seconds; staggering the phases of
            several cameras spreads the rendering cost over ticks, seconds.
        near_m: near clipping plane, metres.
        far_m: far clipping plane (the depth range), metres.
    """

    name: str
    yaw_offset_rad: float = 0.0
    hfov_rad: float = math.radians(90.0)
    width_px: int = 160
    height_px: int = 120
    height_m: float = 0.6
    pitch_rad: float = 0.1
    rate_hz: float = 1.0
    phase_s: float = 0.0
    near_m: float = 0.05
    far_m: float = 20.0


@dataclass(frozen=True)
class RobotProfile:
    """A simulated robot: a disc footprint driven as a unicycle, with its sensors.

    Attributes:
        name: profile name (``spot``, ``rover``).
        radius_m: footprint radius, metres (collision checks and map inflation).
        max_speed_mps: largest forward speed, metres per second.
        max_turn_rate_rps: largest yaw rate, radians per second.
        lidar: the planar LiDAR.
        cameras: the cameras, in a fixed order.
        body_height_m: height of the drawn body cylinder, metres.
    """

    name: str
    radius_m: float
    max_speed_mps: float
    max_turn_rate_rps: float
    lidar: LidarSpec
    cameras: tuple[CameraSpec, ...]
    body_height_m: float = 0.6

    def without_cameras(self) -> RobotProfile:
        """The same robot with no camera (LiDAR-only runs and fast tests)."""
        return replace(self, cameras=())


def _spot_cameras() -> tuple[CameraSpec, ...]:
    # Five 90-degree views: front-left/front-right overlap ahead, left/right/back close the ring.
    layout = (("front_left", 30.0), ("front_right", -30.0), ("left", 90.0), ("right", -90.0), ("back", 180.0))
    rate_hz = 1.0
    return tuple(
        CameraSpec(
            name=name,
            yaw_offset_rad=math.radians(yaw_deg),
            hfov_rad=math.radians(90.0),
            width_px=112,
            height_px=84,
            height_m=0.6,
            pitch_rad=math.radians(5.0),
            rate_hz=rate_hz,
            phase_s=k / (len(layout) * rate_hz),
        )
        for k, (name, yaw_deg) in enumerate(layout)
    )


PROFILES: dict[str, RobotProfile] = {
    "spot": RobotProfile(
        name="spot",
        radius_m=0.35,
        max_speed_mps=1.0,
        max_turn_rate_rps=1.5,
        lidar=LidarSpec(beams=720, max_range_m=20.0, height_m=0.25, obstacle_band_m=(0.02, 0.8)),
        cameras=_spot_cameras(),
        body_height_m=0.7,
    ),
    "rover": RobotProfile(
        name="rover",
        radius_m=0.3,
        max_speed_mps=0.8,
        max_turn_rate_rps=1.2,
        lidar=LidarSpec(beams=720, max_range_m=15.0, height_m=0.25, obstacle_band_m=(0.02, 0.6)),
        cameras=(
            CameraSpec(
                name="front",
                yaw_offset_rad=0.0,
                hfov_rad=math.radians(87.0),
                width_px=160,
                height_px=120,
                height_m=0.5,
                pitch_rad=math.radians(7.0),
                rate_hz=2.0,
            ),
        ),
        body_height_m=0.5,
    ),
}


class UnknownProfileError(KeyError):
    """A robot profile name that is not in :data:`PROFILES`."""

    def __init__(self, name: str) -> None:
        super().__init__(f"unknown robot profile {name!r}; known profiles: {', '.join(sorted(PROFILES))}")
        self.name = name

    def __str__(self) -> str:
        return str(self.args[0])


def get_profile(name: str) -> RobotProfile:
    """The built-in profile called ``name``.

    Raises:
        UnknownProfileError: if there is no such profile (the message lists the known ones).
    """
    try:
        return PROFILES[name]
    except KeyError:
        raise UnknownProfileError(name) from None
