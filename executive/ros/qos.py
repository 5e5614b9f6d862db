"""The QoS of every topic vlnav reads or writes, chosen to match what the other side uses.

Matching rules that drive the choices: a BEST_EFFORT subscriber matches both reliable and
best-effort publishers (a RELIABLE one only reliable publishers); a VOLATILE subscriber matches
both durabilities (a TRANSIENT_LOCAL one only transient-local publishers).

- Sensor inputs (odometry, scans, clouds, images, camera_info): the REP 2003 sensor profile,
  BEST_EFFORT, VOLATILE, keep last 5. It matches drivers that publish best effort and stacks that
  publish reliable (the CMU autonomy stack's ``/state_estimation`` and ``/registered_scan``).
- ``/map`` input: RELIABLE, TRANSIENT_LOCAL, keep last 1, as map_server and slam_toolbox latch it.
- Commands out (``/way_point``, ``/goal_pose``): RELIABLE, VOLATILE, keep last 5, what FAR's
  local planner and Nav2's ``bt_navigator`` (``/goal_pose``) subscribe with.
- State out (``/vlnav/status``, ``/vlnav/occupancy``, ``/vlnav/path``, ``/vlnav/prompts``):
  RELIABLE, TRANSIENT_LOCAL, keep last 1: a late subscriber (RViz, a test, an operator's
  ``ros2 topic echo``) gets the latest one at once. The simulator's ``/sim/scene_objects`` too.
- ``/vlnav/report``: RELIABLE, TRANSIENT_LOCAL, keep last 20: one message per reported target
  and one per mission end, so a late subscriber still gets the recent ones.
- Displays out (``/vlnav/tree``, ``/vlnav/frontiers``, ``/vlnav/candidates``): RELIABLE,
  VOLATILE, keep last 1.
- Operator inputs (``/vlnav/instruction``, ``/vlnav/detections``): RELIABLE, VOLATILE, keep last
  10, so an instruction published once is not lost.
- ``/clock`` (bridge out): RELIABLE, VOLATILE, keep last 10; rclpy's time source subscribes best
  effort, which matches.
"""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy


def _profile(depth: int, reliable: bool, latched: bool) -> QoSProfile:
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )


def sensor_qos() -> QoSProfile:
    """Sensor inputs: best effort, volatile, keep last 5."""
    return _profile(5, reliable=False, latched=False)


def map_input_qos() -> QoSProfile:
    """A latched map input: reliable, transient local, keep last 1."""
    return _profile(1, reliable=True, latched=True)


def command_qos() -> QoSProfile:
    """Navigation commands out: reliable, volatile, keep last 5."""
    return _profile(5, reliable=True, latched=False)


def latched_state_qos() -> QoSProfile:
    """Latest-state outputs: reliable, transient local, keep last 1."""
    return _profile(1, reliable=True, latched=True)


def report_qos() -> QoSProfile:
    """``/vlnav/report``: reliable, transient local, keep last 20."""
    return _profile(20, reliable=True, latched=True)


def display_qos() -> QoSProfile:
    """Visual outputs: reliable, volatile, keep last 1."""
    return _profile(1, reliable=True, latched=False)


def operator_qos() -> QoSProfile:
    """Operator inputs: reliable, volatile, keep last 10."""
    return _profile(10, reliable=True, latched=False)


def bridge_sensor_qos() -> QoSProfile:
    """Sensors out of the simulator bridge: reliable (reliable subscribers match too), keep last 5."""
    return _profile(5, reliable=True, latched=False)


def clock_qos() -> QoSProfile:
    """``/clock`` from the bridge: reliable, volatile, keep last 10."""
    return _profile(10, reliable=True, latched=False)


def describe(profile: QoSProfile) -> str:
    """A one-line description for logs and docs, e.g. ``reliable, transient_local, keep_last(1)``."""
    return (
        f"{profile.reliability.name.lower()}, {profile.durability.name.lower()}, keep_last({profile.depth})"
    )
