"""ROS test fixtures: an isolated loopback DDS domain per test process and a fresh rclpy context per test.

Domain ids (1..101) are reserved with an advisory file lock held for the life of the test process
(:func:`reserve_domain`, starting from one derived from the pid), and discovery is limited to
localhost, so parallel test workers and other engineers' test runs never share a domain. Every
test that needs rclpy takes the ``ros_context`` fixture; where the ROS wheels are absent the tests
are not collected.
"""

from __future__ import annotations

import fcntl
import os
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO

import pytest

from executive.ros import MAX_TEST_DOMAIN, MIN_TEST_DOMAIN, isolated_domain_id, ros_installed, use_loopback

_LOCK_DIR = Path(tempfile.gettempdir()) / "vlnav-ros-test-domains"
_held: list[IO[bytes]] = []  # the locks of this process, released when it exits


def reserve_domain(seed: int | None = None) -> int:
    """A ``ROS_DOMAIN_ID`` no other test process holds, reserved until this process exits.

    Starts at ``isolated_domain_id(seed)`` and takes the next free one.

    Raises:
        RuntimeError: every test domain is taken.
    """
    _LOCK_DIR.mkdir(exist_ok=True)
    first = isolated_domain_id(seed)
    span = MAX_TEST_DOMAIN - MIN_TEST_DOMAIN + 1
    for k in range(span):
        domain = MIN_TEST_DOMAIN + (first - MIN_TEST_DOMAIN + k) % span
        handle = (_LOCK_DIR / f"{domain}.lock").open("ab")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            handle.close()
            continue
        _held.append(handle)
        return domain
    raise RuntimeError(f"all ROS test domains {MIN_TEST_DOMAIN}..{MAX_TEST_DOMAIN} are in use")


DOMAIN_ID = reserve_domain()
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
