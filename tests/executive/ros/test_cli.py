"""The two ROS subcommands: argument handling, operator errors, and the whole mission across two
processes over real loopback DDS (``vlnav sim-ros`` + ``vlnav ros``)."""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import rclpy
import yaml
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions
from std_msgs.msg import String

from executive.ros import isolated_domain_id, qos, ros_subprocess_env
from executive.ros.cli import add_ros_commands, main
from tests.executive.ros.conftest import spin_until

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
    args = parser.parse_args(["ros", "--params", "p.yaml", "--use-sim-time"])
    assert args.params == Path("p.yaml") and args.use_sim_time and args.instruction is None


def test_operator_errors_exit_2_with_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: {stale_pose_s: -1}\n")
    assert main(["ros", "--params", str(bad)]) == 2
    assert "robot.stale_pose_s: must be > 0" in capsys.readouterr().err
    assert main(["sim-ros", "--scene", "no_such_scene"]) == 2
    assert "no_such_scene" in capsys.readouterr().err
    assert main(["sim-ros", "--scene", "apartment_1", "--real-time-factor", "0"]) == 2
    assert "real_time_factor" in capsys.readouterr().err


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=10)


@pytest.mark.slow
def test_sim_ros_and_ros_run_a_mission_to_success_over_dds(tmp_path: Path) -> None:
    scene = tmp_path / "two_rooms.yaml"
    scene.write_text(yaml.safe_dump(TWO_ROOMS))
    params = tmp_path / "vlnav.yaml"
    params.write_text(
        yaml.safe_dump(
            {
                "vlnav": {
                    "ros__parameters": {
                        "use_sim_time": True,
                        "mission": {"bounds": [0, 0, 8, 4], "time_limit_s": 120},
                    }
                }
            }
        )
    )
    # A domain of its own: not the in-process tests' domain of this worker.
    domain = isolated_domain_id(os.getpid() + 50)
    env = ros_subprocess_env(domain_id=domain)
    env["OMP_NUM_THREADS"] = "1"
    cli = [sys.executable, "-m", "executive.ros.cli"]
    logs = {name: (tmp_path / f"{name}.log").open("wb") for name in ("bridge", "node")}
    procs = [
        subprocess.Popen(
            [*cli, "sim-ros", "--scene", str(scene), "--real-time-factor", "2"],
            env=env,
            stdout=logs["bridge"],
            stderr=subprocess.STDOUT,
        ),
        subprocess.Popen(
            [*cli, "ros", "--params", str(params)], env=env, stdout=logs["node"], stderr=subprocess.STDOUT
        ),
    ]
    context = Context()
    rclpy.init(context=context, domain_id=domain, signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node("e2e_operator", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    statuses: list[dict[str, object]] = []
    reports: list[dict[str, object]] = []
    node.create_subscription(
        String, "/vlnav/status", lambda m: statuses.append(json.loads(m.data)), qos.latched_state_qos()
    )
    node.create_subscription(
        String, "/vlnav/report", lambda m: reports.append(json.loads(m.data)), qos.latched_state_qos()
    )
    instruction = node.create_publisher(String, "/vlnav/instruction", qos.operator_qos())
    wall0 = time.monotonic()

    def logs_tail() -> str:
        return "\n".join(f"--- {n}\n{(tmp_path / f'{n}.log').read_text()[-3000:]}" for n in logs)

    try:
        # The node is up (its latched idle status arrives) and the bridge publishes the clock.
        assert spin_until(
            executor, lambda: bool(statuses) and instruction.get_subscription_count() > 0, 60.0
        ), logs_tail()
        assert spin_until(executor, lambda: node.count_publishers("/clock") > 0, 30.0), logs_tail()
        instruction.publish(String(data="Explore both rooms."))
        assert spin_until(executor, lambda: statuses[-1]["state"] == "running", 30.0), logs_tail()
        done = spin_until(executor, lambda: statuses[-1]["state"] not in ("starting", "running"), 90.0)
        assert done, logs_tail()
        final = statuses[-1]
        assert final["state"] == "succeeded" and final["instruction"] == "Explore both rooms.", (
            final,
            logs_tail(),
        )
        assert final["targets_found"] == []
        assert spin_until(executor, lambda: bool(reports), 10.0)
        report = reports[-1]
        assert report["success"] and report["waypoints_sent"] > 0
        assert report["explored_area_m2"] > 20.0  # most of the 32 m² of both rooms
        assert time.monotonic() - wall0 < 100.0
    finally:
        for proc in procs:
            _stop(proc)
        for log in logs.values():
            log.close()
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown(context=context)
    assert [proc.returncode for proc in procs] == [0, 0], logs_tail()
