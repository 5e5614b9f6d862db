import numpy as np

from memory.types import LaserScan, Observation, Pose2D
from trees.protocols import Clock, Robot


class _Robot:
    def observe(self) -> Observation:
        return Observation(0.0, Pose2D(0, 0, 0), LaserScan(np.zeros(1), np.zeros(1), 1.0))

    def follow_path(self, path: np.ndarray) -> None:
        pass

    def back_off(self, distance_m: float) -> None:
        pass

    def rotate(self, angle_rad: float) -> None:
        pass

    def stop(self) -> None:
        pass


class _NotARobot:
    def observe(self) -> Observation:
        raise NotImplementedError


class _PathOnlyRobot:
    """A robot from before the stuck recovery: it cannot back off or turn on request."""

    def observe(self) -> Observation:
        raise NotImplementedError

    def follow_path(self, path: np.ndarray) -> None:
        pass

    def stop(self) -> None:
        pass


class _Clock:
    def now(self) -> float:
        return 0.0

    def sleep(self, dt: float) -> None:
        pass


def test_structural_protocols_accept_implementations_and_reject_partial_ones() -> None:
    assert isinstance(_Robot(), Robot)
    assert not isinstance(_NotARobot(), Robot)
    assert not isinstance(_PathOnlyRobot(), Robot)
    assert isinstance(_Clock(), Clock)
    assert not isinstance(_Robot(), Clock)


def test_the_simulator_implements_both() -> None:
    from sim.simulation import Simulation

    with Simulation.create("apartment_1", cameras=False) as sim:
        assert isinstance(sim.robot, Robot)
        assert isinstance(sim.clock, Clock)
