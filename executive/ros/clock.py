"""ROS time as the mission clock: ``RosClock`` implements ``trees.protocols.Clock`` over a node's clock.

With ``use_sim_time`` the node's clock follows ``/clock`` (rclpy's time source subscribes to it),
so one tick period is a period of simulated time however fast the simulator runs; without it,
it is the system clock.

Who spins. Passing an executor makes :meth:`RosClock.sleep` spin it while it waits (a script or
test with one thread and nothing else spinning the node). Without one, another thread must spin
the node (``VlnavNode`` runs its executor in a background thread) and ``sleep`` only waits on
ROS time. Either way a sleep in which ROS time stops moving for ``stall_timeout_s`` of wall time
raises :class:`ClockStalledError` instead of hanging (the simulator died, ``/clock`` stopped),
and :meth:`RosClock.interrupt` wakes every sleeper at once (a cancelled mission).
"""

from __future__ import annotations

import threading
import time

from rclpy.executors import Executor
from rclpy.node import Node

from executive.ros.params import RosClockParams

# A target closer than this is reached (ROS time has nanosecond resolution), seconds.
_EPS_S = 1e-9


class ClockStalledError(RuntimeError):
    """ROS time did not advance for ``stall_timeout_s`` seconds of wall time during a sleep."""


class RosClock:
    """Mission time in seconds of ROS time.

    Args:
        node: the node whose clock is read (its ``use_sim_time`` parameter decides the source).
        params: polling and stall detection.
        executor: an executor that ``sleep`` spins while waiting; ``None`` when another thread spins.
    """

    def __init__(
        self, node: Node, params: RosClockParams | None = None, executor: Executor | None = None
    ) -> None:
        self.node = node
        self.params = params or RosClockParams()
        self.executor = executor
        self._interrupted = threading.Event()

    @property
    def uses_sim_time(self) -> bool:
        """True when the node follows ``/clock``."""
        return bool(self.node.get_parameter("use_sim_time").value)

    def now(self) -> float:
        """Current ROS time, seconds (0 under sim time until the first ``/clock`` message)."""
        return self.node.get_clock().now().nanoseconds * 1e-9

    def sleep(self, dt: float) -> None:
        """Wait until ROS time has advanced by ``dt`` seconds (or :meth:`interrupt` is called).

        Raises:
            ValueError: if ``dt`` is negative.
            ClockStalledError: if ROS time stands still for ``stall_timeout_s`` of wall time.
        """
        if dt < 0:
            raise ValueError(f"cannot sleep a negative time, got {dt} s")
        target = self.now() + dt
        last = self.now()
        last_change = time.monotonic()
        while not self._interrupted.is_set():
            now = self.now()
            if now >= target - _EPS_S:
                return
            if now != last:
                last, last_change = now, time.monotonic()
            elif time.monotonic() - last_change > self.params.stall_timeout_s:
                hint = " (is /clock still published?)" if self.uses_sim_time else ""
                limit = self.params.stall_timeout_s
                raise ClockStalledError(
                    f"ROS time stood still at {now:.3f} s for {limit:.1f} s of wall time{hint}"
                )
            self._wait(self.params.poll_s)

    def wait_until_started(self, timeout_s: float) -> bool:
        """Under sim time, wait (wall clock) for the first ``/clock`` message; True once time is non-zero."""
        deadline = time.monotonic() + timeout_s
        while self.now() <= 0.0:
            if time.monotonic() >= deadline or self._interrupted.is_set():
                return False
            self._wait(self.params.poll_s)
        return True

    def interrupt(self) -> None:
        """Make the current and every later sleep return at once (thread-safe)."""
        self._interrupted.set()

    @property
    def interrupted(self) -> bool:
        """True after :meth:`interrupt`."""
        return self._interrupted.is_set()

    def _wait(self, wall_s: float) -> None:
        if self.executor is not None:
            self.executor.spin_once(timeout_sec=wall_s)
        else:
            self._interrupted.wait(wall_s)
