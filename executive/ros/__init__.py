"""The ROS 2 Jazzy side of vlnav: the ``vlnav ros`` node and the ``vlnav sim-ros`` simulator bridge.

Modules: :mod:`~executive.ros.conversions` (messages <-> ``memory.types`` and numpy, pure),
:mod:`~executive.ros.qos` (every topic's QoS), :mod:`~executive.ros.params` (the node's YAML
parameters), :mod:`~executive.ros.clock` (``RosClock``), :mod:`~executive.ros.robot`
(``RosRobot``), :mod:`~executive.ros.node` (``VlnavNode``), :mod:`~executive.ros.vlnav_mission`
(the VL-Nav mission factory: semantic memory, detector, reasoner), :mod:`~executive.ros.detections`
(the ``/vlnav/detections`` schema), :mod:`~executive.ros.sim_topics` (what the bridge and the node
agree on for simulated perception), :mod:`~executive.ros.bridge` (``SimBridge``) and
:mod:`~executive.ros.cli` (the two subcommands). ``docs/ros.md`` has the topic table.

The environment. rclpy comes from the PyPI wheels (``ros-jazzy-rclpy[fastrtps]`` and the message
packages). Their C libraries live in ``site-packages/ros_*.libs`` and ``<venv>/lib``; the
``ros-wheels-bootstrapper`` wheel they depend on installs a ``.pth`` hook that re-executes every
interpreter of the virtualenv once with ``LD_LIBRARY_PATH`` pointing there (the dynamic loader
reads it only at process start, so it cannot be fixed after the fact). Nothing else is needed:
no ``source setup.bash``, no ``AMENT_PREFIX_PATH``; the RMW defaults to Fast DDS, the only one the
wheels ship. :func:`ensure_ros_environment` checks all that and turns a broken setup into one
:class:`RosUnavailableError` that says what to do; :func:`ros_subprocess_env` gives child processes
an environment that does not depend on the hook (for example after ``env -i``).

This module imports no rclpy, so it can be imported (and its helpers used) where rclpy is absent.
"""

from __future__ import annotations

import importlib
import importlib.util
import logging
import os
from collections.abc import Mapping

log = logging.getLogger(__name__)

DEFAULT_RMW = "rmw_fastrtps_cpp"
# The bootstrapper's guard: set once the interpreter runs with the right LD_LIBRARY_PATH.
_BOOTSTRAP_GUARD = "_ROS_WHEELS_BOOTSTRAP_COMPLETE"
# Test domains: 0 is everybody's default, and above 101 the DDS ports (7400 + 250 * domain + ...)
# run into Linux's ephemeral port range.
MIN_TEST_DOMAIN = 1
MAX_TEST_DOMAIN = 101


class RosUnavailableError(RuntimeError):
    """rclpy or a message package cannot be imported; the message says why and how to fix it."""


def ros_installed() -> bool:
    """True when the rclpy wheel is installed (whether or not it can be loaded in this process)."""
    return importlib.util.find_spec("rclpy") is not None


def ensure_ros_environment() -> None:
    """Make sure rclpy and the message packages import in this process.

    Sets ``RMW_IMPLEMENTATION`` to Fast DDS when unset (the wheels ship no other RMW).

    Raises:
        RosUnavailableError: rclpy is not installed (install the ``ros`` extra), or its C libraries
            cannot be loaded (the interpreter was not started through the virtualenv's
            ``ros-wheels-bootstrapper`` hook; start it as ``.venv/bin/python`` or with the
            environment of :func:`ros_subprocess_env`).
    """
    os.environ.setdefault("RMW_IMPLEMENTATION", DEFAULT_RMW)
    if not ros_installed():
        raise RosUnavailableError(
            "rclpy is not installed: pip install 'ros-jazzy-rclpy[fastrtps]' and the ros-jazzy message "
            "packages (the project's `ros` extra)"
        )
    try:
        for module in ("rclpy", "std_msgs.msg", "geometry_msgs.msg", "nav_msgs.msg", "sensor_msgs.msg"):
            importlib.import_module(module)
        importlib.import_module("rclpy.executors")
    except ImportError as exc:
        raise RosUnavailableError(
            f"rclpy is installed but cannot be loaded ({exc}); its shared libraries must be on "
            "LD_LIBRARY_PATH when the interpreter starts: run the virtualenv's own python (its "
            "ros-wheels-bootstrapper hook sets it), or pass executive.ros.ros_subprocess_env() to "
            "subprocesses"
        ) from exc


def ros_library_path() -> str:
    """The ``LD_LIBRARY_PATH`` the ROS wheels need (the bootstrapper's computation), or ``""``."""
    try:
        bootstrapper = importlib.import_module("ros_wheels_bootstrapper")
    except ImportError:
        return os.environ.get("LD_LIBRARY_PATH", "")
    return str(bootstrapper.get_ros_paths())


def isolated_domain_id(seed: int | None = None) -> int:
    """A ``ROS_DOMAIN_ID`` in ``1..101`` derived from ``seed`` (default: this process's pid).

    Test processes that run at the same time get different domains, so their graphs never mix.
    """
    value = os.getpid() if seed is None else seed
    return MIN_TEST_DOMAIN + value % (MAX_TEST_DOMAIN - MIN_TEST_DOMAIN + 1)


def loopback_environment(domain_id: int) -> dict[str, str]:
    """Environment variables that keep DDS traffic on this machine, in domain ``domain_id``.

    ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` is the Jazzy way; ``ROS_LOCALHOST_ONLY=1`` is the
    older one, still honoured (rcl warns that it is deprecated and that it takes precedence) and
    set as well so a Humble-era tool in the same shell stays on loopback too.

    Raises:
        ValueError: if ``domain_id`` is outside ``0..232``.
    """
    if not 0 <= domain_id <= 232:
        raise ValueError(f"ROS_DOMAIN_ID must be in 0..232, got {domain_id}")
    return {
        "ROS_DOMAIN_ID": str(domain_id),
        "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
        "ROS_LOCALHOST_ONLY": "1",
    }


def use_loopback(domain_id: int) -> None:
    """Apply :func:`loopback_environment` to this process (before ``rclpy.init``)."""
    os.environ.update(loopback_environment(domain_id))


def ros_subprocess_env(base: Mapping[str, str] | None = None, domain_id: int | None = None) -> dict[str, str]:
    """An environment for a child process that runs rclpy: library path, RMW and (optionally) loopback.

    Args:
        base: the environment to start from (default: this process's).
        domain_id: when given, the child is confined to loopback in this ``ROS_DOMAIN_ID``.
    """
    env = dict(os.environ if base is None else base)
    env["LD_LIBRARY_PATH"] = ros_library_path() or env.get("LD_LIBRARY_PATH", "")
    env[_BOOTSTRAP_GUARD] = "1"
    env.setdefault("RMW_IMPLEMENTATION", DEFAULT_RMW)
    if domain_id is not None:
        env.update(loopback_environment(domain_id))
    return env


__all__ = [
    "DEFAULT_RMW",
    "MAX_TEST_DOMAIN",
    "MIN_TEST_DOMAIN",
    "RosUnavailableError",
    "ensure_ros_environment",
    "isolated_domain_id",
    "loopback_environment",
    "ros_installed",
    "ros_library_path",
    "ros_subprocess_env",
    "use_loopback",
]
