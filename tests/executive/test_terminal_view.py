import io
import itertools

import py_trees
from py_trees.common import Status
from pydantic import ValidationError
from rich.console import Console

from executive.plan import ExploreTask, MemorySummary, Plan, SubtaskEvent, Target
from executive.planner import PlannerParams, TaskPlanner
from executive.reasoners.fake import ScriptedReasoner
from executive.terminal_view import ReasonerActivity, TerminalView
from memory.occupancy import FREE, OccupancyGrid
from memory.types import Pose2D
from trees.context import Goal, GoalSource, MissionContext
from trees.fakes import FakeRobot, ManualClock, ScriptedBehaviour, StraightLinePlanner
from trees.keys import BlackboardKeys


def test_off_a_tty_it_prints_snapshots_with_tree_goal_and_events() -> None:
    grid = OccupancyGrid((10, 10), 0.1)
    grid.state[:5] = FREE
    robot = FakeRobot(Pose2D(0.2, 0.3, 0.0))
    ctx = MissionContext(robot, ManualClock(), grid, StraightLinePlanner(), BlackboardKeys.for_mission("tv"))
    ctx.observation = robot.observe()
    py_trees.blackboard.Blackboard.set(
        ctx.keys.goal, Goal((1.0, 2.0), GoalSource.FRONTIER, 0.8, {"s_vl": 0.5})
    )
    root = py_trees.composites.Sequence(
        "Root", memory=False, children=[ScriptedBehaviour("Drive", [Status.RUNNING])]
    )
    root.tick_once()
    out = io.StringIO()
    view = TerminalView("test mission", stream=out)
    assert not view.live_mode
    view.note(0.0, "goal_selected", kind="frontier", xy=[1.0, 2.0])
    view.on_tick(1, ctx, root)
    ctx.clock.sleep(1.0)
    view.on_tick(2, ctx, root)  # within the refresh period: nothing new printed
    view.close()
    text = out.getvalue()
    assert text.count("test mission") == 1
    assert "Drive [⋯]" in text
    assert "explored=" in text and "0.5 m²" in text
    assert "goal frontier (1.00, 2.00) score=0.800 s_vl=0.500" in text
    assert "goal_selected kind=frontier" in text
    py_trees.blackboard.Blackboard.unset(ctx.keys.goal)


# ---------------------------------------------------------------------------- reasoner activity

INSTRUCTION = "It is raining. Find an umbrella."
UMBRELLA = Target(name="umbrella", prompts=["umbrella"])
EXPLORE = ExploreTask(prompts=["umbrella"], for_targets=["umbrella"])
PLAN = Plan(targets=[UMBRELLA], subtasks=[EXPLORE])
PLAN_EVENT = {
    "call": "first_plan",
    "targets": ["umbrella"],
    "subtasks": ["explore(umbrella for umbrella)"],
    "done": False,
    "reasoning": "look around",
}


class BackupReasoner(ScriptedReasoner):
    """The fallback backend (its own class name, as in the records)."""


def _schema_error() -> ValidationError:
    try:
        Plan.model_validate({"targets": [{"name": "", "prompts": ["x"]}], "subtasks": []})
    except ValidationError as error:
        return error
    raise AssertionError("expected a validation error")


def _ms_timer():
    counter = itertools.count()
    return lambda: next(counter) * 0.010  # every read advances 10 ms: each attempt takes 10 ms


def _plan_mission(mission_id: str):
    """A view over a context whose plan controller has started (it wrote the prompts key)."""
    grid = OccupancyGrid((10, 10), 0.1)
    robot = FakeRobot(Pose2D(0.2, 0.3, 0.0))
    ctx = MissionContext(
        robot, ManualClock(), grid, StraightLinePlanner(), BlackboardKeys.for_mission(mission_id)
    )
    ctx.observation = robot.observe()
    root = ScriptedBehaviour("Root", [Status.RUNNING])
    root.tick_once()
    return ctx, root, TerminalView("test mission", stream=io.StringIO())


def _clear(ctx) -> None:
    for key in ctx.keys.all():
        py_trees.blackboard.Blackboard.unset(key)


def test_the_first_plan_in_flight_then_answered_with_its_records() -> None:
    ctx, root, view = _plan_mission("tvplan")
    planner = TaskPlanner(ScriptedReasoner(decompose=[_schema_error(), PLAN]), timer=_ms_timer())
    view.watch_reasoner_calls(planner.calls)
    view.note(0.0, "mission_started", time_limit_s=600.0, tick_hz=10.0)
    view.on_tick(1, ctx, root)
    assert view.reasoner.lines(0.0) == []  # no plan controller (yet): nothing is being asked
    py_trees.blackboard.Blackboard.set(ctx.keys.prompts, [])
    try:
        view.on_tick(2, ctx, root)
        assert view.reasoner.lines(0.4) == ["⋯ decompose   0.4 s  the instruction"]
        planner.first_plan(INSTRUCTION, MemorySummary())  # what the worker does meanwhile
        assert view.reasoner.lines(0.6) == [
            "⋯ decompose   0.6 s  the instruction · answer ready (1 invalid, then valid, 20 ms)"
        ]
        view.note(1.0, "plan", **PLAN_EVENT)
        assert view.reasoner.lines(1.5) == [
            "✔ decompose   1.0 s  the instruction  ScriptedReasoner · 2 attempts · 20 ms  "
            "1 invalid, then valid  → targets umbrella; explore(umbrella for umbrella)"
        ]
        text = view.render(3, ctx, root)
        out = io.StringIO()
        Console(file=out, width=200).print(text)
        assert "reasoner" in out.getvalue() and "✔ decompose" in out.getvalue()
    finally:
        _clear(ctx)


def test_a_replan_that_needed_the_fallback() -> None:
    planner = TaskPlanner(
        ScriptedReasoner(decompose=[PLAN], replan=[_schema_error()] * 3),
        fallback=BackupReasoner(replan=[PLAN]),
        params=PlannerParams(max_retries=2),
        timer=_ms_timer(),
    )
    activity = ReasonerActivity()
    activity.watch(planner.calls)
    planner.first_plan(INSTRUCTION, MemorySummary())
    activity.note(1.0, "plan", PLAN_EVENT)
    activity.note(5.0, "subtask_ended", {"kind": "explore", "outcome": "failed", "reason": "exhausted"})
    planner.replan(SubtaskEvent(subtask=EXPLORE, outcome="failed", reason="exhausted"), MemorySummary())
    assert activity.lines(5.5) == [
        "⋯ replan      0.5 s  after explore failed · answer ready (3 invalid, then valid, 40 ms)",
        "✔ decompose          ScriptedReasoner · 1 attempt · 10 ms  valid  → targets umbrella; "
        "explore(umbrella for umbrella)",
    ]
    activity.note(6.0, "plan", {**PLAN_EVENT, "call": "replan"})  # a replan's targets are not news
    assert activity.lines(6.0)[-1] == (
        "✔ replan      1.0 s  after explore failed  ScriptedReasoner→BackupReasoner · 4 attempts · 40 ms  "
        "3 invalid, then valid · fallback  → explore(umbrella for umbrella)"
    )


def test_verify_calls_answered_timed_out_and_abandoned() -> None:
    activity = ReasonerActivity()
    activity.note(2.0, "verify_started", {"target": "umbrella", "candidates": ["obj_1", "obj_2"]})
    assert activity.lines(2.5) == ["⋯ verify      0.5 s  umbrella (2 candidates)"]
    activity.note(
        3.0, "verified", {"target": "umbrella", "outcome": "verified", "node": "obj_2", "reason": "navy"}
    )
    activity.note(4.0, "verify_started", {"target": "boots", "candidates": ["obj_3"]})
    activity.note(9.0, "verify_timeout", {"target": "boots"})
    activity.note(10.0, "verify_started", {"target": "boots", "candidates": ["obj_3"]})
    activity.note(10.5, "subtree_swapped", {"old": "GoTo:boots", "new": "ExploreWhilePlanning"})
    assert activity.lines(11.0) == [
        "✔ verify      1.0 s  umbrella (2 candidates)  no planner record  → verified obj_2: navy",
        "✘ verify      5.0 s  boots (1 candidate)  → timed out",
        "✘ verify      0.5 s  boots (1 candidate)  → abandoned: its subtree was swapped out",
    ]


def test_planner_failures_and_the_replan_limit() -> None:
    activity = ReasonerActivity()
    activity.note(1.0, "subtask_ended", {"kind": "go_to", "outcome": "succeeded"})
    activity.note(2.0, "planner_failed", {"call": "replan", "error": "PlannerError('fallback_failed')"})
    activity.note(3.0, "subtask_ended", {"kind": "explore", "outcome": "failed"})
    activity.note(3.0, "replan_limit", {"replans": 200})  # the replan was never asked
    activity.note(4.0, "planner_timeout", {"call": "first_plan"})
    assert activity.in_flight() == []
    assert activity.lines(5.0) == [
        "✘ replan      1.0 s  after go_to succeeded  → failed: PlannerError('fallback_failed')",
        "✘ decompose          → timed out",
    ]


def test_records_no_event_claims_get_their_own_rows_and_recent_is_bounded() -> None:
    records = [
        {
            "call": "label_room",
            "backend": "EmbeddedReasoner",
            "answer": "kitchen",
            "latency_ms": 3.0,
            "valid": True,
        },
        {
            "call": "label_room",
            "backend": "EmbeddedReasoner",
            "error": "empty",
            "latency_ms": 1.0,
            "valid": False,
        },
    ]
    activity = ReasonerActivity(recent=3)
    activity.watch(records)
    assert activity.lines(0.0) == [
        "✔ label_room          EmbeddedReasoner · 1 attempt · 3 ms  valid  → kitchen",
        "✘ label_room          EmbeddedReasoner · 1 attempt · 1 ms  invalid  → invalid: empty",
    ]
    for k in range(4):
        activity.note(float(k), "verify_started", {"target": f"t{k}", "candidates": []})
        activity.note(float(k), "verify_error", {"target": f"t{k}", "error": "boom"})
    lines = activity.lines(5.0)
    assert len(lines) == 3 and lines[-1].startswith("✘ verify") and "t3" in lines[-1]


def test_an_exploration_run_shows_no_reasoner_panel() -> None:
    ctx, root, view = _plan_mission("tvexplore")
    try:
        view.note(0.0, "mission_started", time_limit_s=600.0, tick_hz=10.0)
        view.on_tick(1, ctx, root)
        out = io.StringIO()
        Console(file=out, width=200).print(view.render(1, ctx, root))
        assert "reasoner" not in out.getvalue()
    finally:
        _clear(ctx)
