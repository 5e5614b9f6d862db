"""The mission loop tick by tick over fakes: success, deadline, cancel, leaf exceptions."""

import dataclasses
import threading

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from executive.mission import MissionExecutive, MissionLimits, MissionOutcome
from memory.occupancy import UNKNOWN, OccupancyGrid
from memory.types import CameraFrame, CameraIntrinsics, Observation, Pose2D
from trees.base import MissionBehaviour
from trees.context import MissionContext
from trees.fakes import FakeRobot, GridLidar, ManualClock, ScriptedBehaviour, StraightLinePlanner
from trees.keys import BlackboardKeys
from trees.policies import ClosestFrontierPolicy
from trees.subtrees.exploration import build_exploration


def _world() -> np.ndarray:
    """A 6 m x 4 m box room (0.1 m cells) with solid outer walls."""
    truth = np.zeros((40, 60), dtype=bool)
    truth[0, :] = truth[-1, :] = truth[:, 0] = truth[:, -1] = True
    return truth


def _ctx(mission_id: str, speed: float = 1.0, lidar_range_m: float = 2.0) -> MissionContext:
    truth = _world()
    lidar = GridLidar(truth, 0.1, max_range=lidar_range_m)
    robot = FakeRobot(Pose2D(1.0, 1.0, 0.0), speed_mps=speed, scan_fn=lidar)
    clock = ManualClock()
    clock.attach(robot.advance)
    return MissionContext(
        robot=robot,
        clock=clock,
        grid=OccupancyGrid(truth.shape, 0.1),
        planner=StraightLinePlanner(),
        keys=BlackboardKeys.for_mission(mission_id),
    )


class _Boom(MissionBehaviour):
    def __init__(self, ctx: MissionContext) -> None:
        super().__init__("Boom", ctx)

    def update(self) -> Status:
        raise RuntimeError("sensor driver crashed")


def test_exploration_mission_succeeds_and_maps_the_room() -> None:
    ctx = _ctx("mission_ok")
    events = []
    ctx.emit = lambda event, **data: events.append(event)
    executive = MissionExecutive(MissionLimits(time_limit_s=300.0, tick_hz=10.0))
    executive.setup(ctx, build_exploration(ctx, ClosestFrontierPolicy(0.5)))
    result = executive.run()
    assert result.outcome == MissionOutcome.SUCCEEDED
    assert result.failure_cause is None
    assert 0 < result.time_s < 300.0
    assert result.ticks == pytest.approx(result.time_s * 10.0, abs=1.5)
    interior = np.zeros((40, 60), dtype=bool)
    interior[1:-1, 1:-1] = True
    assert (ctx.grid.state[interior] != UNKNOWN).mean() > 0.97
    assert events[0] == "mission_started" and events[-1] == "mission_ended"
    assert all(node.status != Status.RUNNING for node in executive.root.iterate())
    assert ctx.robot.stops >= 1


def test_deadline_times_out_terminates_every_node_and_stops_the_robot() -> None:
    ctx = _ctx("mission_deadline", speed=0.05)
    executive = MissionExecutive(MissionLimits(time_limit_s=3.0, tick_hz=10.0))
    executive.setup(ctx, build_exploration(ctx, ClosestFrontierPolicy(0.5)))
    result = executive.run()
    assert result.outcome == MissionOutcome.TIMED_OUT
    assert result.failure_cause == "timeout"
    assert result.time_s == pytest.approx(3.0, abs=0.11)
    assert all(node.status == Status.INVALID for node in executive.root.iterate())
    assert ctx.robot.path is None and ctx.robot.stops >= 1


def test_cancel_mid_path_stops_everything() -> None:
    ctx = _ctx("mission_cancel", speed=0.2)
    executive = MissionExecutive(MissionLimits(time_limit_s=300.0))

    class CancelAfter:
        def on_tick(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> None:
            if tick == 20:
                assert ctx.robot.path is not None  # cancelled while driving
                threading.Thread(target=executive.cancel).start()

        def close(self) -> None:
            pass

    executive.setup(ctx, build_exploration(ctx, ClosestFrontierPolicy(0.5)), observers=[CancelAfter()])
    result = executive.run()
    assert result.outcome == MissionOutcome.CANCELLED
    assert result.failure_cause == "cancelled"
    assert all(node.status != Status.RUNNING for node in executive.root.iterate())
    assert ctx.robot.path is None


def test_exception_in_a_leaf_fails_the_mission_with_the_node_path_and_next_mission_is_clean() -> None:
    ctx = _ctx("mission_boom")
    running = ScriptedBehaviour("Busy", [Status.RUNNING])
    root = py_trees.composites.Parallel(
        "Root", policy=py_trees.common.ParallelPolicy.SuccessOnAll(), children=[running, _Boom(ctx)]
    )
    executive = MissionExecutive(MissionLimits(time_limit_s=10.0))
    executive.setup(ctx, root)
    result = executive.run()
    assert result.outcome == MissionOutcome.FAILED
    assert result.failure_cause == "exception:Root/Boom"
    assert "sensor driver crashed" in (result.error or "")
    assert running.terminated[-1] == Status.INVALID
    assert ctx.robot.stops == 1
    # The next mission in the same process starts from a clean blackboard.
    ctx2 = _ctx("mission_after")
    executive2 = MissionExecutive(MissionLimits(time_limit_s=300.0))
    executive2.setup(ctx2, build_exploration(ctx2, ClosestFrontierPolicy(0.5)))
    assert executive2.run().outcome == MissionOutcome.SUCCEEDED


def test_limits_are_validated() -> None:
    with pytest.raises(ValueError, match="time_limit_s"):
        MissionLimits(time_limit_s=0.0)
    with pytest.raises(ValueError, match="tick_hz"):
        MissionLimits(tick_hz=-1.0)


def test_run_before_setup_is_an_error() -> None:
    with pytest.raises(RuntimeError, match="setup"):
        MissionExecutive(MissionLimits()).run()


class _RobotWithACamera(FakeRobot):
    """Every other observation carries one frame from a camera 0.6 m above the floor."""

    def observe(self) -> Observation:
        obs = super().observe()
        self.observations = getattr(self, "observations", 0) + 1
        if self.observations % 2:
            return obs
        frame = CameraFrame(
            name="front",
            t=obs.t,
            rgb=np.zeros((2, 2, 3), dtype=np.uint8),
            depth=np.ones((2, 2), dtype=np.float32),
            segmentation=np.full((2, 2), -1, dtype=np.int32),
            intrinsics=CameraIntrinsics(2, 2, 1.0, 1.0, 1.0, 1.0),
            position=(obs.pose.x, obs.pose.y, 0.6),
            yaw=obs.pose.yaw,
        )
        return dataclasses.replace(obs, cameras=(frame,))


def test_the_cameras_height_is_kept_from_the_latest_frame() -> None:
    ctx = _ctx("mission_eyes")
    ctx.robot = _RobotWithACamera(Pose2D(1.0, 1.0, 0.0), scan_fn=GridLidar(_world(), 0.1, max_range=2.0))
    assert ctx.eye_height_m is None
    executive = MissionExecutive(MissionLimits(time_limit_s=0.5, tick_hz=10.0))
    executive.setup(ctx, ScriptedBehaviour("Wait", [Status.RUNNING]))
    executive.run()
    assert ctx.eye_height_m == pytest.approx(0.6)  # also after the frameless observations
