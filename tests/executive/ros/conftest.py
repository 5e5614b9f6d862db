"""ROS test fixtures: an isolated loopback DDS domain per test process and a fresh rclpy context per test.

The domain id is derived from the pid (1..101) and discovery is limited to localhost, so parallel
test workers and other engineers' processes never see each other's topics. Every test that needs
rclpy takes the ``ros_context`` fixture; where the ROS wheels are absent the tests are not collected.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterator

import pytest

from executive.ros import isolated_domain_id, ros_installed, use_loopback

DOMAIN_ID = isolated_domain_id()
use_loopback(DOMAIN_ID)
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")

if not ros_installed():  # pragma: no cover - the `ros` extra is part of the dev install
    # Without the ROS wheels these tests cannot even be imported: leave them out of collection.
    collect_ignore_glob = ["test_*.py"]
else:
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions


@pytest.fixture
def ros_context() -> Iterator[Context]:
    """An initialised rclpy context on this process's test domain; shut down after the test."""
    context = Context()
    rclpy.init(context=context, domain_id=DOMAIN_ID, signal_handler_options=SignalHandlerOptions.NO)
    try:
        yield context
    finally:
        rclpy.try_shutdown(context=context)


def spin_until(
    executor: SingleThreadedExecutor, condition: Callable[[], bool], timeout_s: float = 5.0
) -> bool:
    """Spin ``executor`` until ``condition()`` holds or ``timeout_s`` (wall) passes; returns the condition."""

    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() >= deadline:
            return False
        executor.spin_once(timeout_sec=0.02)
    return True


def wait_until(condition: Callable[[], bool], timeout_s: float = 5.0) -> bool:
    """Poll ``condition()`` (something else spins) until it holds or ``timeout_s`` passes."""

    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() >= deadline:
            return False
        time.sleep(0.01)
    return True


def pytest_configure(config: pytest.Config) -> None:
    # rosidl's parser imports lark, which imports modules Python 3.11 deprecates; not ours to fix.
    config.addinivalue_line("filterwarnings", "ignore:module 'sre_:DeprecationWarning")
