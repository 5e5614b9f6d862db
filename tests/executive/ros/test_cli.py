"""The two ROS subcommands: argument handling, operator errors, and the whole mission across two
processes over real loopback DDS (``vlnav sim-ros`` + ``vlnav ros``)."""

from __future__ import annotations

import argparse
import json
import math
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import rclpy
import yaml
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions
from std_msgs.msg import String

from executive.ros import qos, ros_subprocess_env
from executive.ros.cli import add_ros_commands, main
from tests.executive.ros.conftest import reserve_domain, spin_until

TWO_ROOMS = {
    "name": "two_rooms",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],
    "rooms": [{"name": "west", "box": [0.0, 0.0, 4.0, 4.0]}, {"name": "east", "box": [4.0, 0.0, 8.0, 4.0]}],
    "furniture": [{"label": "table", "box": [6.0, 1.0, 7.0, 2.0], "height": 0.75, "color": "brown"}],
    "objects": [
        {"id": "mug_1", "label": "mug", "position": [6.5, 1.5], "size": [0.1, 0.1, 0.1], "color": "white"}
    ],
}


def test_add_ros_commands_registers_both_with_their_handlers() -> None:
    parser = argparse.ArgumentParser()
    handlers = add_ros_commands(parser.add_subparsers(dest="command"))
    assert set(handlers) == {"ros", "sim-ros"}
    args = parser.parse_args(
        ["sim-ros", "--scene", "apartment_1", "--real-time-factor", "2", "--duration", "5"]
    )
    assert (args.scene, args.real_time_factor, args.duration, args.robot) == ("apartment_1", 2.0, 5.0, "spot")
    assert args.no_ground_truth_perception is False
    args = parser.parse_args(["ros", "--params", "p.yaml", "--use-sim-time"])
    assert args.params == Path("p.yaml") and args.use_sim_time and args.instruction is None
    assert (args.reasoner, args.mission) == (None, None)
    args = parser.parse_args(["ros", "--reasoner", "openai", "--mission", "exploration"])
    assert (args.reasoner, args.mission) == ("openai", "exploration")
    args = parser.parse_args(["sim-ros", "--scene", "s", "--no-ground-truth-perception"])
    assert args.no_ground_truth_perception is True


def test_operator_errors_exit_2_with_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: {stale_pose_s: -1}\n")
    assert main(["ros", "--params", str(bad)]) == 2
    assert "robot.stale_pose_s: must be > 0" in capsys.readouterr().err
    assert main(["sim-ros", "--scene", "no_such_scene"]) == 2
    assert "no_such_scene" in capsys.readouterr().err
    assert main(["sim-ros", "--scene", "apartment_1", "--real-time-factor", "0"]) == 2
    assert "real_time_factor" in capsys.readouterr().err


def test_a_reasoner_that_cannot_be_built_is_an_operator_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("VLNAV_OPENAI_BASE_URL", raising=False)
    monkeypatch.delenv("VLNAV_OPENAI_MODEL", raising=False)
    params = tmp_path / "p.yaml"
    params.write_text("reasoner: {kind: openai, model: qwen}\n")
    assert main(["ros", "--params", str(params)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("vlnav ros: reasoner: ") and "needs base_url (or $VLNAV_OPENAI_BASE_URL)" in err
    # The same through the command-line override of an embedded parameter file.
    params.write_text("mission: {method: vlnav}\n")
    assert main(["ros", "--params", str(params), "--reasoner", "openai"]) == 2
    assert "needs base_url" in capsys.readouterr().err


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=10)


class TwoProcesses:
    """``vlnav sim-ros`` and ``vlnav ros`` as subprocesses on a loopback domain of their own, and
    the operator's side (status and report listeners, instruction publisher) in this process."""

    def __init__(
        self, tmp_path: Path, bridge_args: list[str], node_args: list[str], domain_seed: int
    ) -> None:
        self.tmp_path = tmp_path
        # A domain of its own: not the in-process tests' domain of this worker, nor another worker's.
        self.domain = reserve_domain(os.getpid() + domain_seed)
        env = ros_subprocess_env(domain_id=self.domain)
        env["OMP_NUM_THREADS"] = "1"
        env["HF_HUB_OFFLINE"] = "1"
        cli = [sys.executable, "-m", "executive.ros.cli"]
        self.logs = {name: (tmp_path / f"{name}.log").open("wb") for name in ("bridge", "node")}
        self.procs = [
            subprocess.Popen(
                [*cli, "sim-ros", *bridge_args], env=env, stdout=self.logs["bridge"], stderr=subprocess.STDOUT
            ),
            subprocess.Popen(
                [*cli, "ros", *node_args], env=env, stdout=self.logs["node"], stderr=subprocess.STDOUT
            ),
        ]
        self.context = Context()
        rclpy.init(
            context=self.context, domain_id=self.domain, signal_handler_options=SignalHandlerOptions.NO
        )
        self.node = rclpy.create_node("e2e_operator", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.statuses: list[dict[str, Any]] = []
        self.reports: list[dict[str, Any]] = []
        self.node.create_subscription(
            String,
            "/vlnav/status",
            lambda m: self.statuses.append(json.loads(m.data)),
            qos.latched_state_qos(),
        )
        self.node.create_subscription(
            String, "/vlnav/report", lambda m: self.reports.append(json.loads(m.data)), qos.report_qos()
        )
        self.instruction = self.node.create_publisher(String, "/vlnav/instruction", qos.operator_qos())

    def logs_tail(self) -> str:
        return "\n".join(
            f"--- {n}\n{(self.tmp_path / f'{n}.log').read_text(errors='replace')[-4000:]}" for n in self.logs
        )

    def spin_until(self, condition: Callable[[], bool], timeout_s: float) -> bool:
        return spin_until(self.executor, condition, timeout_s)

    def instruct(self, text: str) -> dict[str, Any]:
        """Wait for the node and the bridge, send ``text``, wait for the mission's end; the final status."""
        # A bound on start-up (imports, MiniLM and the reasoner's banks), not a speed check: a
        # loaded 2-core machine took over 60 s.
        ready = self.spin_until(
            lambda: bool(self.statuses) and self.instruction.get_subscription_count() > 0, 180.0
        )
        assert ready, self.logs_tail()
        assert self.spin_until(lambda: self.node.count_publishers("/clock") > 0, 90.0), self.logs_tail()
        self.instruction.publish(String(data=text))
        assert self.spin_until(lambda: self.statuses[-1]["state"] == "running", 30.0), self.logs_tail()
        done = self.spin_until(lambda: self.statuses[-1]["state"] not in ("starting", "running"), 90.0)
        assert done, self.logs_tail()
        assert self.spin_until(lambda: any(r["type"] == "mission" for r in self.reports), 10.0), (
            self.logs_tail()
        )
        return self.statuses[-1]

    def close(self) -> list[int | None]:
        """Stop both processes (SIGINT) and the operator; their exit statuses."""
        for proc in self.procs:
            _stop(proc)
        for log in self.logs.values():
            log.close()
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)
        return [proc.returncode for proc in self.procs]


def _params_file(tmp_path: Path, params: dict[str, Any]) -> Path:
    path = tmp_path / "vlnav.yaml"
    path.write_text(yaml.safe_dump({"vlnav": {"ros__parameters": params}}))
    return path


@pytest.mark.slow
def test_sim_ros_and_ros_run_an_exploration_mission_to_success_over_dds(tmp_path: Path) -> None:
    scene = tmp_path / "two_rooms.yaml"
    scene.write_text(yaml.safe_dump(TWO_ROOMS))
    params = _params_file(
        tmp_path,
        {
            "use_sim_time": True,
            "mission": {"kind": "exploration", "bounds": [0, 0, 8, 4], "time_limit_s": 120},
        },
    )
    wall0 = time.monotonic()
    world = TwoProcesses(
        tmp_path, ["--scene", str(scene), "--real-time-factor", "2"], ["--params", str(params)], 50
    )
    try:
        final = world.instruct("Explore both rooms.")
        assert final["state"] == "succeeded" and final["instruction"] == "Explore both rooms.", (
            final,
            world.logs_tail(),
        )
        assert final["targets_found"] == []
        report = world.reports[-1]
        assert report["type"] == "mission" and report["success"] and report["waypoints_sent"] > 0
        assert report["explored_area_m2"] > 20.0  # most of the 32 m² of both rooms
        assert time.monotonic() - wall0 < 100.0
    finally:
        codes = world.close()
    assert codes == [0, 0], world.logs_tail()


RAIN_SCENE = {
    "name": "hall_and_study",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 8.0, 4.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[4.0, 0.0, 4.0, 1.5], [4.0, 2.7, 4.0, 4.0]],
    "rooms": [{"name": "hall", "box": [0.0, 0.0, 4.0, 4.0]}, {"name": "study", "box": [4.0, 0.0, 8.0, 4.0]}],
    "objects": [
        # The look-alike: seen first, in the hall; the umbrella is in the study behind the door.
        {
            "id": "cane_1",
            "label": "walking cane",
            "position": [2.5, 3.2],
            "size": [0.05, 0.05, 0.9],
            "color": "brown",
        },
        {
            "id": "umbrella_1",
            "label": "umbrella",
            "position": [6.5, 1.5],
            "size": [0.15, 0.15, 0.9],
            "color": "navy",
            "attributes": ["folding"],
        },
    ],
}
RAIN = "It's raining, find me an umbrella."


@pytest.mark.slow
def test_sim_ros_and_ros_run_the_vlnav_mission_and_report_the_umbrella(tmp_path: Path) -> None:
    """The full VL-Nav mission across two processes: planner, simulated detector over the bridged
    cameras and segmentation, verification, report."""
    scene = tmp_path / "hall_and_study.yaml"
    scene.write_text(yaml.safe_dump(RAIN_SCENE))
    params = _params_file(
        tmp_path,
        {
            "use_sim_time": True,
            "robot": {"sim_camera_profile": "rover"},
            "mission": {"kind": "vlnav", "bounds": [0, 0, 8, 4], "time_limit_s": 120},
            "perception": {"detector": "simulated"},
            "reasoner": {"kind": "embedded"},
        },
    )
    wall0 = time.monotonic()
    bridge = ["--scene", str(scene), "--robot", "rover", "--cameras", "--real-time-factor", "2"]
    world = TwoProcesses(tmp_path, bridge, ["--params", str(params)], 25)
    try:
        final = world.instruct(RAIN)
        assert final["state"] == "succeeded" and final["failure_cause"] is None, (final, world.logs_tail())
        assert final["instruction"] == RAIN and final["targets_found"] == ["umbrella"]
        targets = [r for r in world.reports if r["type"] == "target"]
        assert [(r["target"], r["label"]) for r in targets] == [("umbrella", "umbrella")], world.reports
        [umbrella] = targets
        assert math.dist(umbrella["object_xy"], (6.5, 1.5)) < 0.5  # where the umbrella stands, not the cane
        assert math.dist(umbrella["robot_pose"][:2], (6.5, 1.5)) < 1.5  # reported from close by
        assert umbrella["mission_id"] == final["mission_id"] and umbrella["instruction"] == RAIN
        mission = world.reports[-1]
        assert mission["type"] == "mission" and mission["success"] and mission["targets"] == ["umbrella"]
        assert mission["reasoner_calls"] >= 3 and mission["subtree_swaps"] >= 2  # plan, replan, verify
        assert any(
            status.get("subtask") == f"go_to umbrella ({umbrella['node_id']})" for status in world.statuses
        )
        assert time.monotonic() - wall0 < 60.0
    finally:
        codes = world.close()
    assert codes == [0, 0], world.logs_tail()
