"""The plan controller over fakes, tick by tick: plans applied after the simulated latency,
subtrees swapped on subtask ends, replans counted, the ways a mission ends, the memory summary."""

import itertools
import threading
import time
from concurrent.futures import Executor, Future, ThreadPoolExecutor

import numpy as np
import py_trees
import pytest

from executive.controller import ControllerParams, PlanController, PlannerVerifier
from executive.methods import get_method
from executive.mission import MissionExecutive, MissionLimits, MissionOutcome
from executive.plan import ExploreTask, GoToTask, Plan, SubtaskEvent, Target
from executive.planner import TaskPlanner
from executive.reasoners.fake import ScriptedReasoner
from executive.reasoners.protocol import ReasonerError, Verification
from memory.images import ImageMemory
from memory.occupancy import FREE, UNKNOWN, GridUpdate, OccupancyGrid
from memory.scene_graph import ObjectStatus, SceneGraph
from memory.types import Pose2D
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import CandidateView, TargetQuery
from trees.context import MissionContext
from trees.fakes import FakeRobot, ManualClock, StraightLinePlanner
from trees.keys import BlackboardKeys
from trees.policies import ClosestFrontierPolicy
from trees.semantic import SemanticMemory, TargetReport
from trees.subtrees.exploration import build_search
from trees.subtrees.mission import build_mission_root

INSTRUCTION = "It is raining. Find me an umbrella."
UMBRELLA = Target(name="umbrella", need="rain", prompts=["umbrella"])
EXPLORE = Plan(targets=[UMBRELLA], subtasks=[ExploreTask(prompts=["umbrella"], for_targets=["umbrella"])])
GO_TO = Plan(targets=[UMBRELLA], subtasks=[GoToTask(target="umbrella", node_id="obj_1")])
PICK_OBJ_1 = Verification(node_id="obj_1", scores={"obj_1": 0.9}, reason="navy umbrella")


_ids = itertools.count()


@pytest.fixture
def make_ctx():
    """A mission context over fakes (robot, manual clock, straight-line planner) on ``grid``."""
    created = []

    def make(grid, pose):
        robot = FakeRobot(pose, speed_mps=1.0)
        clock = ManualClock()
        clock.attach(robot.advance)
        keys = BlackboardKeys.for_mission(f"controller{next(_ids)}")
        ctx = MissionContext(robot=robot, clock=clock, grid=grid, planner=StraightLinePlanner(), keys=keys)
        ctx.observation = robot.observe()
        created.append(ctx)
        return ctx

    yield make
    for ctx in created:
        for key in ctx.keys.all():
            py_trees.blackboard.Blackboard.unset(key)


class InlineExecutor(Executor):
    """Runs every call at once, on the caller's thread."""

    def submit(self, fn, /, *args, **kwargs):
        future = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as exc:
            future.set_exception(exc)
        return future


class NeverExecutor(Executor):
    """Accepts calls and never runs them."""

    def __init__(self):
        self.futures = []

    def submit(self, fn, /, *args, **kwargs):
        self.futures.append(Future())
        return self.futures[-1]


class Mission:
    """A mission over fakes, stepped tick by tick as ``MissionExecutive.run`` does."""

    def __init__(
        self, make_ctx, reasoner, params=None, worker=None, frontiers=True, method="vlnav", start=True
    ):
        grid = OccupancyGrid((100, 100), 0.1)
        grid.state[:] = FREE
        if frontiers:  # the east half unknown: a frontier along x = 5 m keeps the robot exploring
            grid.state[:, 50:] = UNKNOWN
        self.ctx = ctx = make_ctx(grid=grid, pose=Pose2D(1.0, 1.0, 0.0))
        self.events = []
        ctx.emit = lambda event, /, **data: self.events.append((event, data))
        ctx.semantic = SemanticMemory(
            None, SceneGraph(), InstancePool(), VLScoreBook(grid.shape, 0.1, grid.origin), ImageMemory(None)
        )
        self.reasoner = reasoner
        self.planner = TaskPlanner(reasoner, fallback=ScriptedReasoner())  # the fallback has no answer
        policy = ClosestFrontierPolicy()
        root, self.slot = build_mission_root(ctx, build_search(ctx, policy, [], name="ExploreWhilePlanning"))
        self.tree = py_trees.trees.BehaviourTree(root)
        # The whole known map as one update, once the frontier map has subscribed to updates.
        ctx.map_updates.push(
            GridUpdate(slice(0, 100), slice(0, 100), np.argwhere(grid.state == FREE)), ctx.pose
        )
        self.controller = PlanController(
            INSTRUCTION,
            self.planner,
            get_method(method),
            ctx,
            self.slot,
            policy,
            worker or InlineExecutor(),
            params or ControllerParams(sim_latency_s=1.0),
        )
        if start:
            self.controller.start(self.tree, ctx)

    @property
    def subtree(self):
        return self.slot.children[0].name

    def step(self, dt=0.25):
        self.ctx.observation = self.ctx.robot.observe()
        self.tree.tick()
        verdict = self.controller.after_tick(self.tree, self.ctx)
        self.ctx.clock.sleep(dt)
        return verdict

    def run(self, max_ticks=200, dt=0.25):
        for _ in range(max_ticks):
            verdict = self.step(dt)
            if verdict is not None:
                return verdict
        return None

    def named(self, *names):
        return [(event, data) for event, data in self.events if event in names]

    def add_node(self, prompt, confidence, xy, caption=""):
        """One scene-graph node (ids obj_1, obj_2, ... in call order)."""
        det = Detection(
            prompt, confidence, (0, 0, 4, 4), 16, (xy[0], xy[1], 0.5), 2.0,
            DetectionRegion(0.0, 0.1, confidence), "front", self.ctx.clock.now(), caption=caption,
        )  # fmt: skip
        return self.ctx.semantic.graph.integrate([det], self.ctx.pose)[0]


def _prompts(mission):
    return py_trees.blackboard.Blackboard.get(mission.ctx.keys.prompts)


def test_the_first_plan_is_applied_after_the_simulated_latency(make_ctx) -> None:
    mission = Mission(make_ctx, ScriptedReasoner(decompose=[EXPLORE]))
    assert _prompts(mission) == []
    subtrees = []
    for _ in range(6):
        assert mission.step() is None
        subtrees.append(mission.subtree)
    # Ticks at t = 0 .. 0.75 explore while planning; the tick at t = 1.0 applies the plan.
    assert subtrees == ["ExploreWhilePlanning:anything"] * 4 + ["Explore:umbrella"] * 2
    assert mission.ctx.robot.paths_sent, "the robot explores while the planner thinks"
    assert _prompts(mission) == ["umbrella"]
    controller = mission.controller
    assert controller.plan == EXPLORE and controller.subtask == EXPLORE.subtasks[0]
    assert py_trees.blackboard.Blackboard.get(mission.ctx.keys.subtask) == EXPLORE.subtasks[0]
    assert (controller.swaps, controller.replans) == (1, 0)
    plan_event = {
        "call": "first_plan",
        "targets": ["umbrella"],
        "subtasks": ["explore(umbrella for umbrella)"],
        "done": False,
        "reasoning": "",
    }
    assert mission.named("plan", "subtree_swapped") == [
        ("plan", plan_event),
        ("subtree_swapped", {"old": "ExploreWhilePlanning:anything", "new": "Explore:umbrella"}),
    ]
    [call] = mission.reasoner.received
    assert call.method == "decompose" and call.arguments["instruction"] == INSTRUCTION


def test_latency_counts_whole_tick_periods_despite_float_sums(make_ctx) -> None:
    # Ten sleeps of 0.1 s sum to 0.9999999999999999 s: the plan is still due on the eleventh tick.
    mission = Mission(make_ctx, ScriptedReasoner(decompose=[EXPLORE]))
    subtrees = []
    for _ in range(12):
        mission.step(dt=0.1)
        subtrees.append(mission.subtree)
    assert subtrees.index("Explore:umbrella") == 10


def test_a_slow_planner_is_waited_for_so_the_run_stays_deterministic(make_ctx) -> None:
    def slow_decompose(instruction, memory):
        time.sleep(0.2)
        return EXPLORE

    with ThreadPoolExecutor(max_workers=1) as worker:
        params = ControllerParams(sim_latency_s=0.5)
        mission = Mission(make_ctx, ScriptedReasoner(decompose=[slow_decompose]), params, worker)
        subtrees = []
        for _ in range(3):
            mission.step()
            subtrees.append(mission.subtree)
    assert subtrees == ["ExploreWhilePlanning:anything"] * 2 + ["Explore:umbrella"]


def test_a_planner_that_never_answers_fails_the_mission(make_ctx) -> None:
    release = threading.Event()

    def stuck_decompose(instruction, memory):
        release.wait(5.0)
        return EXPLORE

    with ThreadPoolExecutor(max_workers=1) as worker:
        params = ControllerParams(sim_latency_s=0.5, wait_timeout_s=0.05)
        mission = Mission(make_ctx, ScriptedReasoner(decompose=[stuck_decompose]), params, worker)
        verdicts = [mission.step() for _ in range(3)]
        release.set()
    assert verdicts[:2] == [None, None]
    assert (verdicts[2].outcome, verdicts[2].failure_cause) == (MissionOutcome.FAILED, "reasoner_failure")
    assert mission.named("planner_timeout") == [("planner_timeout", {"call": "first_plan"})]


def test_a_candidate_ends_the_explore_subtask_and_the_replan_goes_to_it(make_ctx) -> None:
    reasoner = ScriptedReasoner(decompose=[EXPLORE], replan=[GO_TO], verify=[PICK_OBJ_1])
    mission = Mission(make_ctx, reasoner)
    mission.add_node("umbrella", 0.9, (4.0, 1.05), caption="navy umbrella")
    verdict = mission.run()
    assert verdict is not None and verdict.outcome == MissionOutcome.SUCCEEDED
    controller = mission.controller
    assert controller.replans == 1 and controller.swaps == 3
    timeline = [
        (event, data.get("new") or data.get("call") or data.get("outcome") or data.get("node"))
        for event, data in mission.named("plan", "subtree_swapped", "subtask_ended", "target_reported")
    ]
    assert timeline == [
        ("plan", "first_plan"),
        ("subtree_swapped", "Explore:umbrella"),
        ("subtask_ended", "succeeded"),
        ("subtree_swapped", "ExploreWhilePlanning:anything"),
        ("plan", "replan"),
        ("subtree_swapped", "GoTo:umbrella"),
        ("target_reported", "obj_1"),
    ]
    [replan] = [c for c in reasoner.received if c.method == "replan"]
    event = replan.arguments["event"]
    assert event == SubtaskEvent(
        subtask=EXPLORE.subtasks[0],
        outcome="succeeded",
        reason="IsCandidateFound: umbrella: umbrella (obj_1, 0.90)",
    )
    assert [obj.node_id for obj in replan.arguments["memory"].objects] == ["obj_1"]
    assert [c.method for c in reasoner.received] == ["decompose", "replan", "verify"]
    assert mission.ctx.semantic.graph.object("obj_1").status == ObjectStatus.REPORTED


def test_the_mission_executive_runs_the_controller_to_success(make_ctx) -> None:
    reasoner = ScriptedReasoner(decompose=[EXPLORE], replan=[GO_TO], verify=[PICK_OBJ_1])
    mission = Mission(make_ctx, reasoner, start=False)  # the executive starts the controller
    mission.add_node("umbrella", 0.9, (4.0, 1.05), caption="navy umbrella")
    executive = MissionExecutive(MissionLimits(time_limit_s=60.0, tick_hz=4.0))
    ctx = mission.ctx
    executive.setup(ctx, mission.tree.root, controller=mission.controller, provided_keys=(ctx.keys.prompts,))
    result = executive.run()
    assert result.outcome == MissionOutcome.SUCCEEDED and result.failure_cause is None
    assert [r.target for r in mission.ctx.semantic.reports] == ["umbrella"]


def test_a_first_plan_whose_targets_are_all_reported_succeeds_at_once(make_ctx) -> None:
    mission = Mission(make_ctx, ScriptedReasoner(decompose=[EXPLORE]))
    report = TargetReport("umbrella", "obj_9", "umbrella", (2.0, 2.0), (1.0, 1.0, 0.0), 0.0)
    mission.ctx.semantic.reports.append(report)
    verdicts = [mission.step() for _ in range(5)]
    assert verdicts[:4] == [None] * 4 and verdicts[4].outcome == MissionOutcome.SUCCEEDED


@pytest.mark.parametrize(
    "answers",
    [
        [RuntimeError("model crashed")],  # an unexpected exception in the planner call
        [ReasonerError("server down")] * 3,  # every retry fails and the fallback has no answer
    ],
)
def test_a_failing_planner_fails_the_mission_as_reasoner_failure(make_ctx, answers) -> None:
    mission = Mission(make_ctx, ScriptedReasoner(decompose=answers))
    verdicts = [mission.step() for _ in range(5)]
    assert verdicts[:4] == [None] * 4
    assert (verdicts[4].outcome, verdicts[4].failure_cause) == (MissionOutcome.FAILED, "reasoner_failure")
    [(_, failed)] = mission.named("planner_failed")
    assert failed["call"] == "first_plan"


def test_exhausted_exploration_and_nothing_else_to_do_fails(make_ctx) -> None:
    params = ControllerParams(sim_latency_s=1.0, exhausted_holds=0)
    mission = Mission(
        make_ctx, ScriptedReasoner(decompose=[EXPLORE], replan=[EXPLORE]), params=params, frontiers=False
    )
    verdict = mission.run(max_ticks=20)
    assert verdict is not None and verdict.outcome == MissionOutcome.FAILED and verdict.failure_cause is None
    [(_, ended)] = mission.named("subtask_ended")
    assert ended["outcome"] == "failed" and ended["kind"] == "explore"
    assert mission.named("exploration_exhausted") == [("exploration_exhausted", {"targets": ["umbrella"]})]
    assert mission.controller.replans == 1


def test_exhausted_exploration_goes_on_when_the_replan_has_a_go_to(make_ctx) -> None:
    # A ready node the explore subtree does not count as a candidate for the umbrella's prompts.
    go_to_brolly = Plan(targets=[UMBRELLA], subtasks=[GoToTask(target="umbrella", node_id="obj_1")])
    reasoner = ScriptedReasoner(decompose=[EXPLORE], replan=[go_to_brolly])
    mission = Mission(make_ctx, reasoner, frontiers=False)
    mission.add_node("brolly", 0.9, (3.0, 3.0), caption="navy brolly")
    verdicts = [mission.step() for _ in range(10)]
    assert verdicts == [None] * 10
    assert mission.subtree == "GoTo:umbrella"


def test_too_many_replans_fail_the_mission(make_ctx) -> None:
    reasoner = ScriptedReasoner(decompose=[EXPLORE], replan=[EXPLORE, EXPLORE])
    mission = Mission(make_ctx, reasoner, ControllerParams(sim_latency_s=1.0, max_replans=1))
    mission.add_node("umbrella", 0.9, (4.0, 1.05), caption="navy umbrella")  # every explore ends at once
    verdict = mission.run(max_ticks=40)
    assert verdict is not None and (verdict.outcome, verdict.failure_cause) == (
        MissionOutcome.FAILED,
        "reasoner_failure",
    )
    assert mission.named("replan_limit") == [("replan_limit", {"replans": 1})]
    assert reasoner.remaining("replan") == 1


def test_shutdown_cancels_the_pending_call(make_ctx) -> None:
    worker = NeverExecutor()
    mission = Mission(make_ctx, ScriptedReasoner(decompose=[EXPLORE]), worker=worker)
    mission.controller.shutdown()
    assert worker.futures[0].cancelled()
    assert mission.step() is None  # nothing pending any more: the mission just explores on


def _summary_fixture(make_ctx):
    boots = Target(name="rain boots", prompts=["rain boots"])
    shoes = Target(name="shoes", prompts=["shoes", "sneakers"])
    mission = Mission(make_ctx, ScriptedReasoner())
    add, graph = mission.add_node, mission.ctx.semantic.graph
    add("rain boots", 0.5, (1.0, 1.0))  # obj_1: seen from afar, weak: not ready
    add("rain boots", 0.5, (3.0, 3.0), caption="yellow rubber rain boots")  # obj_2: close up: ready
    add("rain boots", 0.8, (5.0, 5.0))  # obj_3: from afar but strong: ready
    add("sneakers", 0.8, (7.0, 7.0), caption="white sneakers")  # obj_4
    add("sneakers", 0.4, (9.0, 9.0))  # obj_5
    add("sneakers", 0.9, (1.0, 9.0), caption="black sneakers")  # obj_6
    graph.set_status("obj_4", ObjectStatus.REJECTED, target="rain boots")  # a look-alike of the boots only
    graph.set_status("obj_5", ObjectStatus.REJECTED, target="shoes")
    graph.set_status("obj_6", ObjectStatus.REJECTED, target="rain boots")
    graph.set_status("obj_6", ObjectStatus.REJECTED, target="shoes")
    explore = ExploreTask(prompts=["rain boots", "shoes"], for_targets=["rain boots", "shoes"])
    return mission, Plan(targets=[boots, shoes], subtasks=[explore])


def test_memory_summary_hides_unready_candidates_and_keeps_look_alikes_for_their_own_target(make_ctx) -> None:
    mission, plan = _summary_fixture(make_ctx)
    mission.controller.plan = plan
    summary = mission.controller.memory_summary()
    assert [(o.node_id, o.status, o.target) for o in summary.objects] == [
        ("obj_2", "candidate", "rain boots"),
        ("obj_3", "candidate", "rain boots"),
        ("obj_4", "candidate", "shoes"),  # rejected as rain boots only: still a candidate for shoes
        ("obj_5", "rejected", "shoes"),  # rejected for its own target, shown even though it is weak
        ("obj_6", "rejected", "shoes"),
    ]
    assert summary.explored_fraction == pytest.approx(0.5)


def test_memory_summary_before_a_plan_keeps_every_rejection(make_ctx) -> None:
    mission, _ = _summary_fixture(make_ctx)
    summary = mission.controller.memory_summary()
    statuses = {o.node_id: o.status for o in summary.objects}
    assert statuses == {"obj_2": "candidate", "obj_3": "candidate", "obj_4": "rejected", "obj_5": "rejected",
                        "obj_6": "rejected"}  # fmt: skip


def test_candidate_for_answers_from_the_planners_view(make_ctx) -> None:
    mission, plan = _summary_fixture(make_ctx)
    controller = mission.controller
    controller.plan = plan
    boots, shoes = plan.targets
    assert controller.candidate_for([boots]) == "rain boots: rain boots (obj_3, 0.80)"  # the most confident
    assert controller.candidate_for([shoes]) == "shoes: sneakers (obj_4, 0.80)"  # the boots' look-alike
    assert controller.candidate_for([TargetQuery("rain boots")]) is None  # not a plan target
    assert controller.candidate_for([UMBRELLA]) is None


def test_candidate_for_follows_every_change_of_the_graph_and_the_plan(make_ctx) -> None:
    # The planner's view is kept between ticks; each kind of change must show at once, exactly as
    # a view built afresh shows it.
    mission, plan = _summary_fixture(make_ctx)
    controller, graph = mission.controller, mission.ctx.semantic.graph
    controller.plan = plan
    boots, shoes = plan.targets

    def answers() -> tuple[str | None, str | None, str | None]:
        kept = (controller.candidate_for([boots]), controller.candidate_for([shoes]), controller.candidate_for([UMBRELLA]))
        controller._view = None  # built afresh
        fresh = (controller.candidate_for([boots]), controller.candidate_for([shoes]), controller.candidate_for([UMBRELLA]))
        assert kept == fresh
        return kept

    assert answers() == ("rain boots: rain boots (obj_3, 0.80)", "shoes: sneakers (obj_4, 0.80)", None)
    graph.set_status("obj_4", ObjectStatus.REJECTED, target="shoes")  # a status
    assert answers()[1] is None
    mission.add_node("sneakers", 0.9, (8.0, 1.0), caption="red sneakers")  # a new node
    assert answers()[1] == "shoes: sneakers (obj_7, 0.90)"
    graph.set_status("obj_3", ObjectStatus.REJECTED, target="rain boots")
    assert answers()[0] == "rain boots: rain boots (obj_2, 0.50)"
    umbrella_plan = Plan(targets=[UMBRELLA], subtasks=[ExploreTask(prompts=["umbrella"], for_targets=["umbrella"])])
    controller.plan = umbrella_plan  # a new plan
    answers()
    mission.add_node("umbrella", 0.9, (2.0, 6.0), caption="black umbrella")
    assert answers()[2] == "umbrella: umbrella (obj_8, 0.90)"


def test_an_unready_detection_does_not_end_the_explore_subtask(make_ctx) -> None:
    mission = Mission(make_ctx, ScriptedReasoner(decompose=[EXPLORE]))
    mission.add_node("umbrella", 0.6, (4.0, 1.05))  # seen from afar, under strong_confidence
    verdicts = [mission.step() for _ in range(15)]
    assert verdicts == [None] * 15
    assert mission.subtree == "Explore:umbrella" and mission.named("subtask_ended") == []


def test_the_explore_subtask_ends_only_on_what_the_planner_would_act_on(make_ctx) -> None:
    cane = Target(name="walking cane", prompts=["walking cane"])
    explore_umbrella = ExploreTask(prompts=["umbrella"], for_targets=["umbrella"])
    plan = Plan(targets=[UMBRELLA, cane], subtasks=[explore_umbrella])
    mission = Mission(make_ctx, ScriptedReasoner(decompose=[plan]))
    # One mask, both prompts asked: umbrella-ish enough for the graph rule (0.5, close up), but the
    # planner files it under the walking cane, so the umbrella search goes on.
    dets = [
        Detection(p, c, (0, 0, 4, 4), 16, (4.0, 1.05, 0.5), 1.0, DetectionRegion(0.0, 0.1, c), "front", 0.0,
                  caption="brown walking cane")
        for p, c in (("umbrella", 0.5), ("walking cane", 0.9))
    ]  # fmt: skip
    mission.ctx.semantic.graph.integrate(dets, mission.ctx.pose)
    verdicts = [mission.step() for _ in range(10)]
    assert verdicts == [None] * 10
    assert mission.subtree == "Explore:umbrella" and mission.named("subtask_ended") == []


def test_ready_follows_the_methods_candidate_thresholds(make_ctx) -> None:
    mission = Mission(make_ctx, ScriptedReasoner(), method="frontier")  # reports on detection at 0.5
    weak = mission.ctx.semantic.graph.object(mission.add_node("umbrella", 0.45, (3.0, 3.0)))
    fair = mission.ctx.semantic.graph.object(mission.add_node("umbrella", 0.55, (6.0, 6.0)))
    assert not mission.controller.ready(weak) and mission.controller.ready(fair)


def test_planner_verifier_passes_clamped_candidates_and_needs_a_plan_target(make_ctx) -> None:
    seen = []

    def verify(target, candidates):
        seen.append((target, candidates))
        return Verification(node_id="obj_1", scores={"obj_1": 1.0})

    planner = TaskPlanner(ScriptedReasoner(verify=[verify]), fallback=ScriptedReasoner())
    verifier = PlannerVerifier(planner)
    view = CandidateView("obj_1", "umbrella", "navy umbrella", 1.2, ("in hall",), "/tmp/obj_1.png")
    assert verifier(UMBRELLA, [view]).node_id == "obj_1"
    [(target, [candidate])] = seen
    assert target == UMBRELLA
    assert (candidate.node_id, candidate.confidence, candidate.neighbours) == ("obj_1", 1.0, ["in hall"])
    assert candidate.image_path == "/tmp/obj_1.png" and candidate.caption == "navy umbrella"
    with pytest.raises(TypeError, match="plan targets"):
        verifier(TargetQuery("umbrella"), [view])


def test_exhausted_exploration_first_holds_so_the_cameras_can_look(make_ctx) -> None:
    params = ControllerParams(sim_latency_s=1.0, exhausted_holds=1, hold_s=2.0)
    mission = Mission(
        make_ctx, ScriptedReasoner(decompose=[EXPLORE], replan=[EXPLORE] * 4), params=params, frontiers=False
    )
    verdict = mission.run(max_ticks=80)
    assert verdict is not None and verdict.outcome == MissionOutcome.FAILED
    swaps = [data["new"] for _, data in mission.named("subtree_swapped")]
    assert "LookAround" in swaps
    assert len(mission.named("exploration_exhausted")) == 1


class NoPathNear(StraightLinePlanner):
    """Every goal within ``radius_m`` of ``xy`` fails with NO_PATH."""

    def __init__(self, xy, radius_m):
        super().__init__()
        self.xy, self.radius_m = xy, radius_m

    def plan(self, start_xy, goal_xy, attempt_unknown=None):
        if np.hypot(goal_xy[0] - self.xy[0], goal_xy[1] - self.xy[1]) <= self.radius_m:
            self.unreachable.add((round(float(goal_xy[0]), 3), round(float(goal_xy[1]), 3)))
        return super().plan(start_xy, goal_xy, attempt_unknown)


def test_a_candidate_that_keeps_failing_its_go_to_is_dropped_for_that_target(make_ctx) -> None:
    reasoner = ScriptedReasoner(
        decompose=[GO_TO], replan=[GO_TO, GO_TO, EXPLORE, EXPLORE], verify=[PICK_OBJ_1] * 3
    )
    params = ControllerParams(sim_latency_s=1.0, max_go_to_failures=3)
    mission = Mission(make_ctx, reasoner, params, start=False)
    mission.ctx.planner = NoPathNear((4.0, 1.05), 1.5)
    node = mission.add_node("umbrella", 0.9, (4.0, 1.05), caption="navy umbrella")
    mission.controller.start(mission.tree, mission.ctx)
    mission.run(max_ticks=60)
    failed = [d for e, d in mission.named("subtask_ended") if d["kind"] == "go_to" and d["outcome"] == "failed"]
    assert len(failed) == 3
    [(_, dropped)] = mission.named("candidate_dropped")
    assert (dropped["target"], dropped["node"], dropped["failures"]) == ("umbrella", node, 3)
    assert "NO_PATH" in dropped["reason"]
    graph_node = mission.ctx.semantic.graph.object(node)
    assert graph_node.status == ObjectStatus.REJECTED and graph_node.rejected_for == ("umbrella",)
    # The planner no longer sees it as the umbrella's candidate, so it explores on.
    assert mission.controller.candidate_for([UMBRELLA]) is None
    assert mission.controller.go_to_failures == {("umbrella", node): 3}


@pytest.mark.parametrize(
    ("reason", "counted"),
    [
        ("ComputePathToGoal: NO_PATH: scripted", True),
        ("ReportTarget:umbrella: umbrella is not in line of sight on the map: not reported", True),
        ("SelectApproachGoal: nothing verified", True),
        ("IsPathClear: blocked at (5.99, 9.46)", False),  # the map changed, not the node
        ("FollowPath: no progress for 6 s", False),  # stuck: the recovery's business
    ],
)
def test_failures_about_the_node_drop_it_sooner_than_blocked_paths(make_ctx, reason, counted) -> None:
    params = ControllerParams(max_go_to_failures=2, max_go_to_attempts=4)
    mission = Mission(make_ctx, ScriptedReasoner(), params, start=False)
    node = mission.add_node("umbrella", 0.9, (4.0, 1.05), caption="navy umbrella")
    go_to = GoToTask(target="umbrella", node_id=node)
    statuses = []
    for _ in range(4):
        mission.controller._count_go_to_failure(go_to, reason)
        statuses.append(mission.ctx.semantic.graph.object(node).status == ObjectStatus.REJECTED)
    # Dropped at the 2nd failure about the node, or at the 4th failure of any kind.
    assert statuses == ([False, True, True, True] if counted else [False, False, False, True])
    [(_, dropped)] = mission.named("candidate_dropped")
    assert dropped["attempts"] == (2 if counted else 4)
