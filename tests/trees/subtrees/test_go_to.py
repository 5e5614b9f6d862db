"""The go-to subtree, tick by tick over fakes: verify -> approach point -> path -> drive -> report.

Each table row is one tick: the statuses of VerifyTarget, SelectApproachGoal, ComputePathToGoal,
Approach, ReportTarget, then of the subtree (R running, S success, F failure, - not ticked).
"""

import math

import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.occupancy import OCCUPIED
from memory.scene_graph import ObjectStatus, SceneGraph
from memory.types import Pose2D
from skills.following import FollowerParams
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import TargetQuery, VerifierAnswer
from trees.actions.back_off_and_rotate import BackOffAndRotateParams
from trees.actions.follow_path import FollowPathParams
from trees.actions.verify_target import VerifyTargetParams
from trees.contract import check_blackboard_contract
from trees.fakes import StraightLinePlanner
from trees.semantic import SemanticMemory
from trees.subtrees.go_to import build_go_to
from trees.subtrees.recovery import RecoveryParams

UMBRELLA = TargetQuery("umbrella")
START = Pose2D(1.05, 1.05, 0.0)
OBJECT_XY = (4.0, 1.05)
# The approach point nearest the robot within the preferred 0.9 m: 0.85 m short of the object,
# 2.1 m of driving.
SPOT = (3.15, 1.05)
CODE = {Status.RUNNING: "R", Status.SUCCESS: "S", Status.FAILURE: "F", Status.INVALID: "-"}


def _setup(make_ctx, planner=None):
    ctx = make_ctx(pose=START, planner=planner, speed_mps=1.0)
    grid = ctx.grid
    graph = SceneGraph()
    det = Detection(
        "umbrella",
        0.9,
        (0, 0, 4, 4),
        16,
        (*OBJECT_XY, 0.5),
        2.9,
        DetectionRegion(0.0, 0.1, 0.9),
        "front",
        0.0,
        caption="navy umbrella",
    )
    graph.integrate([det], START)
    ctx.semantic = SemanticMemory(
        None, graph, InstancePool(), VLScoreBook(grid.shape, grid.resolution, grid.origin), ImageMemory(None)
    )
    return ctx


def _accept(target, views):
    return VerifierAnswer(views[0].node_id, {v.node_id: 0.9 for v in views}, "looks right")


def _reject(target, views):
    return VerifierAnswer(None, {v.node_id: 0.1 for v in views}, "not an umbrella")


def _row(root):
    return "".join(CODE[child.status] for child in root.children) + " " + CODE[root.status]


def _run(ctx, root, ticks, dt=0.5, before_tick=None):
    rows = []
    for k in range(ticks):
        if before_tick is not None:
            before_tick(k, ctx)
        ctx.observation = ctx.robot.observe()
        root.tick_once()
        rows.append(_row(root))
        if root.status != Status.RUNNING:
            break
        ctx.clock.sleep(dt)
    return rows


def test_verify_approach_and_report_tick_by_tick(make_ctx) -> None:
    ctx = _setup(make_ctx)
    root = build_go_to(ctx, UMBRELLA, _accept)
    assert root.name == "GoTo:umbrella"
    assert [c.name for c in root.children] == [
        "VerifyTarget:umbrella",
        "SelectApproachGoal",
        "ComputePathToGoal",
        "Approach",
        "ConfirmTarget:umbrella",
        "ReportTarget:umbrella",
    ]
    rows = _run(ctx, root, 10)
    # 1.9 m at 1 m/s in 0.5 s ticks: within the 0.2 m tolerance on the fifth tick (t = 2 s).
    assert rows == ["SSSR-- R"] * 4 + ["SSSSSS S"]
    assert ctx.robot.paths_sent[0].tolist() == [[START.x, START.y], pytest.approx(list(SPOT))]
    assert [(r.target, r.node_id) for r in ctx.semantic.reports] == [("umbrella", "obj_1")]
    assert ctx.semantic.graph.object("obj_1").status == ObjectStatus.REPORTED


def test_simulated_verifier_latency_delays_the_drive(make_ctx) -> None:
    ctx = _setup(make_ctx)
    root = build_go_to(ctx, UMBRELLA, _accept, VerifyTargetParams(sim_latency_s=1.0))
    rows = _run(ctx, root, 12)
    assert rows == ["R----- R"] * 2 + ["SSSR-- R"] * 4 + ["SSSSSS S"]


def test_a_rejected_candidate_fails_the_subtree_before_moving(make_ctx) -> None:
    ctx = _setup(make_ctx)
    root = build_go_to(ctx, UMBRELLA, _reject)
    assert _run(ctx, root, 5) == ["F----- F"]
    assert ctx.robot.paths_sent == [] and ctx.semantic.reports == []
    assert ctx.semantic.graph.object("obj_1").status == ObjectStatus.REJECTED


def test_no_path_to_the_spot_fails_and_blacklists_it(make_ctx) -> None:
    ctx = _setup(make_ctx, planner=StraightLinePlanner(unreachable=[SPOT]))
    root = build_go_to(ctx, UMBRELLA, _accept)
    assert _run(ctx, root, 5) == ["SSF--- F"]
    assert ctx.blacklist.blocked([SPOT]).tolist() == [True]


def test_an_obstacle_on_the_way_fails_the_approach_and_stops_the_robot(make_ctx) -> None:
    ctx = _setup(make_ctx)
    root = build_go_to(ctx, UMBRELLA, _accept)

    def drop_a_box(k, ctx):
        if k == 2:  # after two ticks of driving, a box appears at x = 2.5 m on the path
            ctx.grid.state[10, 25] = OCCUPIED

    rows = _run(ctx, root, 10, before_tick=drop_a_box)
    assert rows == ["SSSR-- R"] * 2 + ["SSSF-- F"]
    assert ctx.robot.stops == 1 and ctx.robot.path is None
    assert ctx.semantic.reports == []
    assert ctx.robot.motions == []  # a blocked path is no stuck robot: no recovery


def test_the_subtree_honours_its_blackboard_contract(make_ctx) -> None:
    ctx = _setup(make_ctx)
    check_blackboard_contract(build_go_to(ctx, UMBRELLA, _accept))
    assert not py_trees.blackboard.Blackboard.exists(ctx.keys.verified)


# ---------------------------------------------------------------------------- the stuck recovery

QUICK_STUCK = FollowPathParams(follower=FollowerParams(stuck_window_s=2.0))


def _stuck_behind_glass(make_ctx, recoveries):
    """Glass at x = 2 m between the robot and the spot: the map never shows it."""
    ctx = _setup(make_ctx)
    glass = {"up": True}
    ctx.robot.obstacle = lambda x, y: glass["up"] and x > 2.0
    recovery = RecoveryParams(recoveries, BackOffAndRotateParams(stall_window_s=1.0))
    root = build_go_to(ctx, UMBRELLA, _accept, follow_params=QUICK_STUCK, recovery=recovery)
    return ctx, glass, root


@pytest.mark.parametrize("recoveries", [1, 2])
def test_a_stuck_approach_recovers_and_retries_a_bounded_number_of_times(make_ctx, recoveries) -> None:
    ctx, _, root = _stuck_behind_glass(make_ctx, recoveries)
    rows = _run(ctx, root, 60)
    # Stuck 2 s after the last progress (tick 7, t = 3 s); each recovery (0.5 m back, 90 degrees)
    # and re-plan take 5 ticks, each retry is stuck again 5 ticks later; then the subtree fails.
    assert rows == ["SSSR-- R"] * (6 + 10 * recoveries) + ["SSSF-- F"]
    robot = ctx.robot
    assert robot.motions == [("back_off", 0.5), ("rotate", pytest.approx(math.pi / 2))] * recoveries
    # Every retry is re-planned from where the recovery left the robot, 0.5 m back from the glass.
    assert len(robot.paths_sent) == 1 + recoveries
    assert all(path[0].tolist() == [1.5, 1.05] for path in robot.paths_sent[1:])
    assert ctx.semantic.reports == [] and robot.path is None
    # The failure the controller sees is the drive's, not the recovery's.
    approach = root.children[3]
    assert approach.name == "Approach" and approach.recovery.status == Status.INVALID
    follow = approach.body.children[1]
    assert follow.status == Status.FAILURE and follow.feedback_message == "no progress for 2 s"


def test_a_recovered_approach_goes_on_to_report(make_ctx) -> None:
    ctx, glass, root = _stuck_behind_glass(make_ctx, 1)

    def open_once_backed_off(k, ctx):
        if ctx.robot.motions:
            glass["up"] = False  # someone opened the glass door meanwhile

    rows = _run(ctx, root, 60, before_tick=open_once_backed_off)
    # Recovery on ticks 7-11, the retry from 1.5 m drives the last 1.45 m on ticks 12-14.
    assert rows == ["SSSR-- R"] * 14 + ["SSSSSS S"]
    assert [(r.target, r.node_id) for r in ctx.semantic.reports] == [("umbrella", "obj_1")]


def test_no_recovery_when_turned_off(make_ctx) -> None:
    ctx, _, root = _stuck_behind_glass(make_ctx, 0)
    assert _run(ctx, root, 60) == ["SSSR-- R"] * 6 + ["SSSF-- F"]
    assert ctx.robot.motions == [] and len(ctx.robot.paths_sent) == 1
