"""RosClock: sim time from /clock (sleep spins the executor), wall time, stalls and interrupts."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from executive.ros import conversions as conv
from executive.ros import qos
from executive.ros.clock import ClockStalledError, RosClock
from executive.ros.params import RosClockParams
from trees.protocols import Clock as ClockProtocol


class _ClockSource:
    """Publishes /clock from a wall timer: ``sim_step_s`` simulated seconds every 10 ms."""

    def __init__(self, node: Node, sim_step_s: float = 0.05) -> None:
        self.t = 0.0
        self.running = True
        self.step = sim_step_s
        self.pub = node.create_publisher(Clock, "/clock", qos.clock_qos())
        node.create_timer(0.01, self._tick)

    def _tick(self) -> None:
        if self.running:
            self.t += self.step
            self.pub.publish(Clock(clock=conv.time_to_msg(self.t)))


@pytest.fixture
def sim_setup(ros_context: Context) -> Iterator[tuple[Node, _ClockSource, SingleThreadedExecutor]]:
    node = rclpy.create_node(
        "clock_user",
        context=ros_context,
        parameter_overrides=[Parameter("use_sim_time", Parameter.Type.BOOL, True)],
    )
    source_node = rclpy.create_node("clock_source", context=ros_context)
    source = _ClockSource(source_node)
    executor = SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    executor.add_node(source_node)
    yield node, source, executor
    executor.shutdown()
    node.destroy_node()
    source_node.destroy_node()


def test_sim_time_sleep_spins_the_executor_and_follows_clock(sim_setup) -> None:
    node, source, executor = sim_setup
    clock = RosClock(node, RosClockParams(poll_s=0.005, stall_timeout_s=2.0), executor=executor)
    assert isinstance(clock, ClockProtocol)
    assert clock.uses_sim_time
    assert clock.wait_until_started(5.0)
    t0, wall0 = clock.now(), time.monotonic()
    clock.sleep(1.0)  # 1 s of sim time at 5x real time
    assert clock.now() - t0 >= 1.0 - 1e-9
    assert clock.now() == pytest.approx(source.t, abs=0.06)  # follows /clock, not the wall
    assert time.monotonic() - wall0 < 0.9


def test_stalled_clock_raises_instead_of_hanging(sim_setup) -> None:
    node, source, executor = sim_setup
    clock = RosClock(node, RosClockParams(poll_s=0.005, stall_timeout_s=0.3), executor=executor)
    assert clock.wait_until_started(5.0)
    source.running = False
    wall0 = time.monotonic()
    with pytest.raises(ClockStalledError, match="/clock"):
        clock.sleep(10.0)
    assert 0.25 < time.monotonic() - wall0 < 2.0


def test_no_clock_yet_means_time_zero(ros_context: Context) -> None:
    node = rclpy.create_node(
        "lonely",
        context=ros_context,
        parameter_overrides=[Parameter("use_sim_time", Parameter.Type.BOOL, True)],
    )
    clock = RosClock(node, RosClockParams(poll_s=0.01))
    assert clock.now() == 0.0
    assert not clock.wait_until_started(0.1)
    node.destroy_node()


def test_wall_time_sleep_and_interrupt(ros_context: Context) -> None:
    node = rclpy.create_node("wall_user", context=ros_context)
    clock = RosClock(node)
    assert not clock.uses_sim_time
    assert clock.now() == pytest.approx(time.time(), abs=0.5)
    wall0 = time.monotonic()
    clock.sleep(0.05)
    assert 0.045 <= time.monotonic() - wall0 < 0.5
    with pytest.raises(ValueError, match="negative"):
        clock.sleep(-1.0)
    threading.Timer(0.1, clock.interrupt).start()
    wall0 = time.monotonic()
    clock.sleep(30.0)
    assert time.monotonic() - wall0 < 2.0 and clock.interrupted
    node.destroy_node()
