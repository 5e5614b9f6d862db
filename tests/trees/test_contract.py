import py_trees
import pytest

from trees.base import MissionBehaviour
from trees.context import MissionContext
from trees.contract import BlackboardContractError, blackboard_contract, check_blackboard_contract


class _Reader(MissionBehaviour):
    def __init__(self, ctx: MissionContext, key: str) -> None:
        super().__init__("Reader", ctx, reads=(key,))

    def update(self) -> py_trees.common.Status:
        return py_trees.common.Status.SUCCESS


class _Writer(MissionBehaviour):
    def __init__(self, ctx: MissionContext, key: str) -> None:
        super().__init__("Writer", ctx, writes=(key,))

    def update(self) -> py_trees.common.Status:
        return py_trees.common.Status.SUCCESS


def test_a_read_with_a_writer_passes(make_ctx) -> None:
    ctx = make_ctx()
    root = py_trees.composites.Sequence(
        "root", memory=False, children=[_Writer(ctx, ctx.keys.goal), _Reader(ctx, ctx.keys.goal)]
    )
    readers, writers = blackboard_contract(root)
    assert readers[ctx.keys.goal] == {"Reader"}
    assert writers[ctx.keys.goal] == {"Writer"}
    check_blackboard_contract(root)


def test_a_read_without_a_writer_is_caught_at_build_time(make_ctx) -> None:
    ctx = make_ctx()
    root = py_trees.composites.Sequence("root", memory=False, children=[_Reader(ctx, ctx.keys.path)])
    with pytest.raises(BlackboardContractError, match=r"path.*Reader"):
        check_blackboard_contract(root)
    check_blackboard_contract(root, provided=[ctx.keys.path])
