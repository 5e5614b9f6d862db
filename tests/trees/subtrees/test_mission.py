"""The mission root: upkeep every tick, then the subtask slot; swapping a (running) subtask."""

from concurrent.futures import Executor, Future

import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.scene_graph import SceneGraph
from memory.types import Pose2D
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import TargetQuery, VerifierAnswer
from trees.contract import BlackboardContractError, check_blackboard_contract
from trees.fakes import ScriptedBehaviour
from trees.policies import ClosestFrontierPolicy
from trees.semantic import SemanticMemory
from trees.subtrees.exploration import build_search
from trees.subtrees.go_to import build_go_to
from trees.subtrees.mission import SLOT_NAME, build_mission_root, swap_subtask

R, S, F = Status.RUNNING, Status.SUCCESS, Status.FAILURE


class NeverExecutor(Executor):
    """A worker that accepts calls and never runs them."""

    def __init__(self):
        self.futures = []

    def submit(self, fn, /, *args, **kwargs):
        self.futures.append(Future())
        return self.futures[-1]


def _with_semantic(ctx):
    grid = ctx.grid
    graph = SceneGraph()
    det = Detection(
        "umbrella",
        0.9,
        (0, 0, 4, 4),
        16,
        (4.0, 1.0, 0.5),
        3.0,
        DetectionRegion(0.0, 0.1, 0.9),
        "front",
        0.0,
        caption="navy umbrella",
    )
    graph.integrate([det], Pose2D(1.0, 1.0, 0.0))
    ctx.semantic = SemanticMemory(
        None, graph, InstancePool(), VLScoreBook(grid.shape, grid.resolution, grid.origin), ImageMemory(None)
    )
    return ctx


def _tick(ctx, root):
    ctx.observation = ctx.robot.observe()
    root.tick_once()
    ctx.clock.sleep(0.1)
    return root.status


def test_upkeep_runs_first_and_the_slot_holds_the_subtask(make_ctx) -> None:
    ctx = make_ctx()
    first = ScriptedBehaviour("First", [R, R, S])
    root, slot = build_mission_root(ctx, first)
    assert [c.name for c in root.children] == ["UpdateFrontiers", "Perceive", SLOT_NAME]
    assert slot is root.children[2] and slot.children == [first]
    assert [_tick(ctx, root) for _ in range(3)] == [R, R, S]
    assert first.updates == 3
    # UpdateFrontiers published the frontier targets on the first tick.
    assert py_trees.blackboard.Blackboard.exists(ctx.keys.frontier_targets)


def test_a_failing_subtask_fails_the_root(make_ctx) -> None:
    ctx = make_ctx()
    root, _ = build_mission_root(ctx, ScriptedBehaviour("First", [R, F]))
    assert [_tick(ctx, root) for _ in range(2)] == [R, F]


def test_swap_terminates_the_running_child_and_ticks_the_new_one(make_ctx) -> None:
    ctx = make_ctx()
    first = ScriptedBehaviour("First", [R])
    second = ScriptedBehaviour("Second", [R, S])
    root, slot = build_mission_root(ctx, first)
    assert _tick(ctx, root) == R
    swap_subtask(slot, second)
    assert first.terminated == [Status.INVALID] and first.status == Status.INVALID
    assert slot.children == [second] and second.parent is slot and first.parent is None
    assert [_tick(ctx, root) for _ in range(2)] == [R, S]
    assert first.updates == 1 and second.updates == 2


def test_swapping_out_a_verifying_go_to_cancels_its_call(make_ctx) -> None:
    ctx = _with_semantic(make_ctx())
    ctx.worker = NeverExecutor()
    target = TargetQuery("umbrella")
    go_to = build_go_to(ctx, target, lambda t, views: VerifierAnswer(views[0].node_id, {}, ""))
    root, slot = build_mission_root(ctx, go_to)
    assert _tick(ctx, root) == R
    assert go_to.children[0].status == R
    swap_subtask(slot, build_search(ctx, ClosestFrontierPolicy(), [target]))
    assert ctx.worker.futures[0].cancelled()
    assert all(node.status == Status.INVALID for node in go_to.iterate())


def test_the_contract_holds_after_every_swap_given_the_prompts(make_ctx) -> None:
    ctx = _with_semantic(make_ctx())
    target = TargetQuery("umbrella")
    root, slot = build_mission_root(
        ctx, build_search(ctx, ClosestFrontierPolicy(), [], name="ExploreWhilePlanning")
    )
    # The controller writes the prompts; without saying so, Perceive's read has no writer.
    with pytest.raises(BlackboardContractError, match="prompts"):
        check_blackboard_contract(root)
    check_blackboard_contract(root, provided=(ctx.keys.prompts,))
    for subtree in (
        build_go_to(ctx, target, lambda t, views: VerifierAnswer(None, {}, "")),
        build_search(ctx, ClosestFrontierPolicy(), [target]),
    ):
        swap_subtask(slot, subtree)
        check_blackboard_contract(root, provided=(ctx.keys.prompts,))
        assert slot.children == [subtree]
