"""The go-to subtree, tick by tick over fakes: verify -> approach point -> path -> drive -> report.

Each table row is one tick: the statuses of VerifyTarget, SelectApproachGoal, ComputePathToGoal,
Approach, ReportTarget, then of the subtree (R running, S success, F failure, - not ticked).
"""

import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.occupancy import OCCUPIED
from memory.scene_graph import ObjectStatus, SceneGraph
from memory.types import Pose2D
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import TargetQuery, VerifierAnswer
from trees.actions.verify_target import VerifyTargetParams
from trees.contract import check_blackboard_contract
from trees.fakes import StraightLinePlanner
from trees.semantic import SemanticMemory
from trees.subtrees.go_to import build_go_to

UMBRELLA = TargetQuery("umbrella")
START = Pose2D(1.05, 1.05, 0.0)
OBJECT_XY = (4.0, 1.05)
# The approach point nearest the robot, 1.05 m short of the object: 1.9 m of driving.
SPOT = (2.95, 1.05)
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
        "ReportTarget:umbrella",
    ]
    rows = _run(ctx, root, 10)
    # 1.9 m at 1 m/s in 0.5 s ticks: within the 0.2 m tolerance on the fifth tick (t = 2 s).
    assert rows == ["SSSR- R"] * 4 + ["SSSSS S"]
    assert ctx.robot.paths_sent[0].tolist() == [[START.x, START.y], pytest.approx(list(SPOT))]
    assert [(r.target, r.node_id) for r in ctx.semantic.reports] == [("umbrella", "obj_1")]
    assert ctx.semantic.graph.object("obj_1").status == ObjectStatus.REPORTED


def test_simulated_verifier_latency_delays_the_drive(make_ctx) -> None:
    ctx = _setup(make_ctx)
    root = build_go_to(ctx, UMBRELLA, _accept, VerifyTargetParams(sim_latency_s=1.0))
    rows = _run(ctx, root, 12)
    assert rows == ["R---- R"] * 2 + ["SSSR- R"] * 4 + ["SSSSS S"]


def test_a_rejected_candidate_fails_the_subtree_before_moving(make_ctx) -> None:
    ctx = _setup(make_ctx)
    root = build_go_to(ctx, UMBRELLA, _reject)
    assert _run(ctx, root, 5) == ["F---- F"]
    assert ctx.robot.paths_sent == [] and ctx.semantic.reports == []
    assert ctx.semantic.graph.object("obj_1").status == ObjectStatus.REJECTED


def test_no_path_to_the_spot_fails_and_blacklists_it(make_ctx) -> None:
    ctx = _setup(make_ctx, planner=StraightLinePlanner(unreachable=[SPOT]))
    root = build_go_to(ctx, UMBRELLA, _accept)
    assert _run(ctx, root, 5) == ["SSF-- F"]
    assert ctx.blacklist.blocked([SPOT]).tolist() == [True]


def test_an_obstacle_on_the_way_fails_the_approach_and_stops_the_robot(make_ctx) -> None:
    ctx = _setup(make_ctx)
    root = build_go_to(ctx, UMBRELLA, _accept)

    def drop_a_box(k, ctx):
        if k == 2:  # after two ticks of driving, a box appears at x = 2.5 m on the path
            ctx.grid.state[10, 25] = OCCUPIED

    rows = _run(ctx, root, 10, before_tick=drop_a_box)
    assert rows == ["SSSR- R"] * 2 + ["SSSF- F"]
    assert ctx.robot.stops == 1 and ctx.robot.path is None
    assert ctx.semantic.reports == []


def test_the_subtree_honours_its_blackboard_contract(make_ctx) -> None:
    ctx = _setup(make_ctx)
    check_blackboard_contract(build_go_to(ctx, UMBRELLA, _accept))
    assert not py_trees.blackboard.Blackboard.exists(ctx.keys.verified)
