"""The ROS environment helpers: isolated domains, loopback-only discovery, child-process environments."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.ros import (
    ensure_ros_environment,
    isolated_domain_id,
    loopback_environment,
    ros_installed,
    ros_subprocess_env,
)


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(min_value=0, max_value=2**31))
def test_isolated_domain_ids_stay_in_the_safe_range(seed: int) -> None:
    assert 1 <= isolated_domain_id(seed) <= 101


def test_consecutive_pids_get_different_domains() -> None:
    assert isolated_domain_id(4000) != isolated_domain_id(4001)
    assert isolated_domain_id() == isolated_domain_id(os.getpid())


def test_loopback_environment() -> None:
    env = loopback_environment(42)
    assert env == {
        "ROS_DOMAIN_ID": "42",
        "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
        "ROS_LOCALHOST_ONLY": "1",
    }
    with pytest.raises(ValueError, match=r"0\.\.232"):
        loopback_environment(300)


def test_ros_is_usable_here() -> None:
    assert ros_installed()
    ensure_ros_environment()
    assert os.environ["RMW_IMPLEMENTATION"] == "rmw_fastrtps_cpp"


def test_a_child_with_a_bare_environment_can_load_rclpy() -> None:
    """Without the bootstrapper's re-exec (its guard is set), the computed library path is enough."""
    bare = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp")}
    env = ros_subprocess_env(bare, domain_id=7)
    assert "ros_rclpy.libs" in env["LD_LIBRARY_PATH"] and env["_ROS_WHEELS_BOOTSTRAP_COMPLETE"] == "1"
    assert env["ROS_DOMAIN_ID"] == "7" and env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST"
    code = "import rclpy, os; rclpy.init(); print(os.environ['ROS_DOMAIN_ID']); rclpy.shutdown()"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "7"
