"""The ``vlnav`` command line (DESIGN.md): ``run``, ``tree`` and the commands added as they land.

Errors in what the operator gave (an unknown scene, a bad file) are printed as one clear line and
exit with status 2; a mission that ran but failed exits with status 1.
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from executive.api import add_mission_command
from executive.episodes import run_episode
from executive.methods import METHODS, get_method
from executive.reasoners.backends import KINDS as REASONER_KINDS
from executive.replay import add_replay_command
from executive.ros.cli import add_ros_commands
from executive.runner import VIZ_MODES, SimRunConfig, SimRunOutput, run_in_simulation
from sim.bench import add_bench_command
from sim.profiles import UnknownProfileError
from sim.scenes import SceneError

log = logging.getLogger("vlnav")


def _add_run(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    run = sub.add_parser("run", help="run one mission in the built-in simulator")
    run.add_argument("--scene", required=True, help="built-in scene name or scene file path")
    run.add_argument("--instruction", default="", help="the operator's instruction (exploration if empty)")
    run.add_argument("--targets", default="", help="comma-separated ground-truth targets, for scoring")
    run.add_argument("--robot", default="spot", choices=["spot", "rover"])
    run.add_argument(
        "--method",
        default=None,
        choices=list(METHODS),
        help="default: vlnav with an instruction, else frontier",
    )
    run.add_argument(
        "--reasoner",
        default="embedded",
        choices=list(REASONER_KINDS),
        help="task-planner backend; openai/llamacpp read their options from VLNAV_* variables",
    )
    run.add_argument("--viz", default="terminal", choices=list(VIZ_MODES))
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--time-limit", type=float, default=600.0, help="mission deadline, simulated seconds")
    run.add_argument("--success-radius", type=float, default=1.5, help="report radius for --targets, metres")
    run.add_argument("--out", type=Path, default=None, help="run folder (default runs/<timestamp>/)")
    run.add_argument(
        "--no-cameras", action="store_true", help="LiDAR only (faster; exploration needs no camera)"
    )


def _cmd_run(args: argparse.Namespace) -> int:
    targets = tuple(t.strip() for t in args.targets.split(",") if t.strip())
    config = SimRunConfig(
        scene=args.scene,
        instruction=args.instruction.strip(),
        targets=targets,
        success_radius_m=args.success_radius,
        reasoner=args.reasoner,
        method=args.method or ("vlnav" if args.instruction.strip() else "frontier"),
        robot=args.robot,
        seed=args.seed,
        time_limit_s=args.time_limit,
        viz=args.viz,
        out=args.out,
        cameras=not args.no_cameras,
    )
    output = run_in_simulation(config)
    rec = output.record
    if config.instruction:
        print(_mission_summary(output))
        print(f"run folder: {output.run_dir}")
        return 0 if rec.success or not targets else 1
    print(
        f"\n{rec.scene}: {output.result.outcome.value} in {rec.time_s:.1f} s simulated "
        f"({rec.wall_s:.1f} s wall) · explored {output.explored_area_m2:.1f} m² · "
        f"coverage {100 * output.coverage:.1f} % of the reachable free space · path {rec.path_length_m:.1f} m"
    )
    print(f"run folder: {output.run_dir}")
    return 0 if rec.success else 1


def _mission_summary(output: SimRunOutput) -> str:
    rec = output.record
    extra = rec.extra
    lines = [
        "",
        f"{rec.scene} · {rec.method} · {output.result.outcome.value} in {rec.time_s:.1f} s simulated "
        f"({rec.wall_s:.1f} s wall) · path {rec.path_length_m:.1f} m",
        f"targets inferred: {', '.join(extra.get('targets', [])) or '-'}",
    ]
    for report in extra.get("reports", []):
        lines.append(
            f"  reported {report['target']!r}: {report['label']} ({report['node']}) at t={report['t']:.1f} s"
        )
    if rec.targets_total:
        lines.append(
            f"judged against the ground truth: {rec.targets_found}/{rec.targets_total} found, "
            f"{rec.false_reports} false reports, success={rec.success}, "
            f"SPL={rec.spl:.3f}, MTUR={rec.mtur:.3f}"
            + (f", failure cause: {rec.failure_cause}" if rec.failure_cause else "")
        )
    lines.append(
        f"replans {extra.get('replans', 0)}, subtree swaps {extra.get('subtree_swaps', 0)}, "
        f"reasoner calls {rec.reasoner_calls}"
    )
    return "\n".join(lines)


def _add_plan(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    plan = sub.add_parser("plan", help="print the task planner's first plan for an instruction")
    plan.add_argument("--instruction", required=True)
    plan.add_argument("--reasoner", default="embedded", choices=list(REASONER_KINDS))
    plan.add_argument("--method", default="vlnav", choices=list(METHODS), help="vlfm/frontier: literal nouns")
    plan.add_argument("--json", action="store_true", help="print the plan as JSON (the plan model's schema)")


def _cmd_plan(args: argparse.Namespace) -> int:
    from executive.plan import MemorySummary
    from executive.planner import TaskPlanner
    from executive.reasoners.backends import make_reasoner
    from executive.reasoners.literal import LiteralReasoner

    if get_method(args.method).literal_targets:
        literal = LiteralReasoner()
        planner = TaskPlanner(literal, fallback=literal)
    else:
        planner = TaskPlanner(make_reasoner(args.reasoner))
    plan = planner.first_plan(args.instruction, MemorySummary())
    if args.json:
        print(plan.model_dump_json(indent=2))
    else:
        for target in plan.targets:
            print(f"target {target.name!r} ({target.need}): prompts {', '.join(target.prompts)}")
        for subtask in plan.subtasks:
            print(f"subtask {subtask.model_dump(mode='json')}")
    return 0


def _add_tree(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    tree = sub.add_parser("tree", help="draw the compiled mission tree")
    tree.add_argument("--instruction", default="", help="the instruction (exploration tree if empty)")
    tree.add_argument("--scene", default="apartment_1")
    tree.add_argument("--out", type=Path, required=True, help="FILE.txt, FILE.dot, FILE.svg or FILE.png")


def _cmd_tree(args: argparse.Namespace) -> int:
    from executive.tree_drawing import draw_tree_file

    draw_tree_file(args.scene, args.instruction, args.out)
    print(f"wrote {args.out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``vlnav``."""
    parser = argparse.ArgumentParser(
        prog="vlnav", description="behaviour-tree mission executive for VL navigation"
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = parser.add_subparsers(dest="command", required=True)
    _add_run(sub)
    _add_plan(sub)
    _add_tree(sub)
    COMMANDS["bench"] = add_bench_command(sub, run_episode=run_episode)
    COMMANDS.update(add_ros_commands(sub))
    COMMANDS["mission"] = add_mission_command(sub)
    COMMANDS["replay"] = add_replay_command(sub)
    return parser


COMMANDS: dict[str, Callable[[argparse.Namespace], int]] = {
    "run": _cmd_run,
    "plan": _cmd_plan,
    "tree": _cmd_tree,
}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``vlnav`` console script."""
    args = build_parser().parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.WARNING,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
    try:
        return COMMANDS[args.command](args)
    except (SceneError, UnknownProfileError, ValueError, FileNotFoundError) as exc:
        print(f"vlnav {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())


__all__ = ["build_parser", "main"]
