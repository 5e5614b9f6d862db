"""The ``vlnav ros`` and ``vlnav sim-ros`` subcommands.

``add_ros_commands(subparsers)`` adds both to the ``vlnav`` parser and returns their handlers;
this module is also runnable on its own (``python -m executive.ros.cli ros ...``). Nothing here
imports rclpy until a command runs, so ``vlnav --help`` works without the ROS wheels.

Both commands run until interrupted (Ctrl-C or SIGTERM: a clean shutdown, exit status 0),
``vlnav sim-ros --duration S`` until ``S`` simulated seconds have passed; a process that served
ends with ``os._exit`` once everything is closed and flushed (see ``_exit_now``). Errors in
what the operator gave (a bad parameter file, an unknown scene, rclpy missing) print one line and
exit with status 2.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NoReturn

log = logging.getLogger(__name__)

Handler = Callable[[argparse.Namespace], int]


def add_ros_commands(subparsers: argparse._SubParsersAction) -> dict[str, Handler]:  # type: ignore[type-arg]
    """Add ``ros`` and ``sim-ros`` to ``subparsers``; returns ``{command name: handler}``."""
    ros = subparsers.add_parser("ros", help="run the vlnav ROS 2 node (instructions on /vlnav/instruction)")
    ros.add_argument(
        "--params", type=Path, default=None, help="node parameter file (YAML); defaults otherwise"
    )
    ros.add_argument(
        "--use-sim-time", action="store_true", help="follow /clock (overrides the parameter file)"
    )
    ros.add_argument(
        "--instruction", default=None, help="start this mission as soon as the robot's inputs arrive"
    )
    ros.add_argument(
        "--exit-after-mission", action="store_true", help="exit once that mission ends (0 on success)"
    )
    ros.add_argument(
        "--reasoner",
        default=None,
        choices=["embedded", "openai", "llamacpp"],
        help="the task planner's reasoner (overrides reasoner.kind of the parameter file)",
    )
    ros.add_argument(
        "--mission",
        default=None,
        choices=["vlnav", "exploration"],
        help="what an instruction starts (overrides mission.kind of the parameter file)",
    )

    sim = subparsers.add_parser("sim-ros", help="run the simulator and bridge it to ROS 2 topics")
    sim.add_argument("--scene", required=True, help="built-in scene name or scene file path")
    sim.add_argument("--robot", default="spot", choices=["spot", "rover"])
    sim.add_argument("--seed", type=int, default=0)
    sim.add_argument("--cameras", action="store_true", help="render and publish the robot's cameras")
    sim.add_argument("--real-time-factor", type=float, default=1.0, help="simulated seconds per wall second")
    sim.add_argument("--duration", type=float, default=None, help="stop after this many simulated seconds")
    sim.add_argument(
        "--no-ground-truth-perception",
        action="store_true",
        help="publish neither the segmentation images nor the scene's object table (simulation-only "
        "topics of the node's simulated detector): an external detector node does the perception",
    )
    return dict(COMMANDS)


def _exit_now(code: int) -> NoReturn:
    """End a process that served ROS: flush what it wrote, then exit without interpreter teardown.

    By here the node (or bridge) is closed: its mission stopped, its run folder written and
    closed, rclpy shut down. What teardown would still do is finalise native extensions with their
    threads (DDS, the executor's) possibly alive; a clean shutdown was seen to end in a
    segmentation fault (exit -11) there once in CI. Only the serving paths come here; errors in
    the operator's input return their status to ``main`` as usual.
    """
    logging.shutdown()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def _init_rclpy() -> None:
    from executive.ros import ensure_ros_environment

    ensure_ros_environment()
    import rclpy

    rclpy.init()


def cmd_ros(args: argparse.Namespace) -> int:
    """``vlnav ros``: load the parameters, start the node, serve until shut down."""
    import dataclasses

    from executive.reasoners.protocol import ReasonerError
    from executive.ros import RosUnavailableError
    from executive.ros.params import NodeParams, ParamsError, load_params

    try:
        params = load_params(args.params) if args.params is not None else NodeParams()
        if args.use_sim_time:
            params = dataclasses.replace(params, use_sim_time=True)
        if args.reasoner is not None:
            params = dataclasses.replace(
                params, reasoner=dataclasses.replace(params.reasoner, kind=args.reasoner)
            )
        if args.mission is not None:
            params = dataclasses.replace(
                params, mission=dataclasses.replace(params.mission, kind=args.mission)
            )
        _init_rclpy()
    except (ParamsError, RosUnavailableError) as exc:
        print(f"vlnav ros: {exc}", file=sys.stderr)
        return 2
    import rclpy

    from executive.ros.node import VlnavNode

    try:
        node = VlnavNode(params)
    except ReasonerError as exc:  # a reasoner that cannot be built: an operator error
        print(f"vlnav ros: reasoner: {exc}", file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    code = 0
    try:
        node.start()
        if args.instruction is not None:
            node.start_mission(args.instruction)
        while rclpy.ok():
            if args.exit_after_mission and args.instruction is not None and node.wait(0.2):
                code = 0 if node.status().get("outcome") == "succeeded" else 1
                break
            time.sleep(0.2)
    except KeyboardInterrupt:  # Ctrl-C is how an operator stops it: a clean exit
        code = 0
    finally:
        node.close()
        rclpy.try_shutdown()
    _exit_now(code)


def cmd_sim_ros(args: argparse.Namespace) -> int:
    """``vlnav sim-ros``: run the simulation bridged to ROS 2 until shut down or ``--duration``."""
    from executive.ros import RosUnavailableError
    from executive.ros.bridge import BridgeParams
    from sim.profiles import UnknownProfileError, get_profile
    from sim.scenes import SceneError, load_scene

    try:
        params = BridgeParams(
            scene=args.scene,
            robot=args.robot,
            seed=args.seed,
            cameras=args.cameras,
            real_time_factor=args.real_time_factor,
            duration_s=args.duration,
            ground_truth_perception=not args.no_ground_truth_perception,
        )
        load_scene(params.scene)  # operator errors before any DDS traffic
        get_profile(params.robot)
        _init_rclpy()
    except (SceneError, UnknownProfileError, ValueError, FileNotFoundError, RosUnavailableError) as exc:
        print(f"vlnav sim-ros: {exc}", file=sys.stderr)
        return 2
    import rclpy

    from executive.ros.bridge import SimBridge

    bridge = SimBridge(params)
    try:
        bridge.run()
    except KeyboardInterrupt:  # Ctrl-C is how an operator stops it: a clean exit
        pass
    finally:
        bridge.close()
        rclpy.try_shutdown()
    _exit_now(0)


COMMANDS: dict[str, Handler] = {"ros": cmd_ros, "sim-ros": cmd_sim_ros}


def build_parser() -> argparse.ArgumentParser:
    """A parser with just the two ROS commands (for ``python -m executive.ros.cli``)."""
    parser = argparse.ArgumentParser(prog="vlnav", description="vlnav ROS 2 commands")
    parser.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = parser.add_subparsers(dest="command", required=True)
    add_ros_commands(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m executive.ros.cli``."""
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.INFO,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
    return COMMANDS[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
