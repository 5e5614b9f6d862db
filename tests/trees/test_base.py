import py_trees
import pytest
from py_trees.common import Status

from trees.base import LeafError, MissionBehaviour, node_path
from trees.context import MissionContext


class _Boom(MissionBehaviour):
    def __init__(self, ctx: MissionContext) -> None:
        super().__init__("Boom", ctx)

    def update(self) -> Status:
        raise ZeroDivisionError("bad math")


class _Echo(MissionBehaviour):
    def __init__(self, ctx: MissionContext) -> None:
        super().__init__("Echo", ctx, reads=(ctx.keys.goal,), writes=(ctx.keys.path,))

    def update(self) -> Status:
        self.write(self.ctx.keys.path, self.read(self.ctx.keys.goal, default="none"))
        return Status.SUCCESS


def test_an_exception_in_a_leaf_carries_the_node_path(make_ctx) -> None:
    ctx = make_ctx()
    leaf = _Boom(ctx)
    root = py_trees.composites.Sequence(
        "Root", memory=False, children=[py_trees.composites.Sequence("Inner", memory=False, children=[leaf])]
    )
    with pytest.raises(LeafError) as info:
        root.tick_once()
    assert info.value.node_path == "Root/Inner/Boom"
    assert isinstance(info.value.original, ZeroDivisionError)
    assert node_path(leaf) == "Root/Inner/Boom"


def test_registered_keys_read_defaults_and_write(make_ctx) -> None:
    ctx = make_ctx()
    echo = _Echo(ctx)
    echo.tick_once()
    assert py_trees.blackboard.Blackboard.get(ctx.keys.path) == "none"


def test_writing_an_unregistered_key_fails_loudly(make_ctx) -> None:
    ctx = make_ctx()
    echo = _Echo(ctx)
    with pytest.raises(AttributeError):
        echo.bb.set(ctx.keys.frontier_targets, 1)
