import py_trees
from py_trees.common import Status

from trees.display import node_kind, tree_dot, tree_text
from trees.fakes import ScriptedBehaviour


def _tree() -> py_trees.behaviour.Behaviour:
    a = ScriptedBehaviour("A", [Status.SUCCESS])
    b = ScriptedBehaviour("B", [Status.RUNNING])
    inv = py_trees.decorators.Inverter("Not", ScriptedBehaviour("C", [Status.FAILURE]))
    return py_trees.composites.Sequence(
        "Root",
        memory=False,
        children=[a, py_trees.composites.Selector("Pick", memory=False, children=[inv, b])],
    )


def test_tree_text_shows_structure_and_statuses() -> None:
    root = _tree()
    root.tick_once()
    lines = tree_text(root).splitlines()
    assert lines == [
        "[→] Root [✔]",
        "    A [✔]",
        "    [?] Pick [✔]",
        "        [◇] Not [✔] — failure -> success",
        "            C [✘]",
        "        B [-]",
    ]


def test_tree_text_without_status() -> None:
    assert "[" not in tree_text(ScriptedBehaviour("Leaf", [Status.SUCCESS]), show_status=False)


def test_node_kinds_and_dot_export() -> None:
    root = _tree()
    assert node_kind(root) == "sequence"
    dot = tree_dot(root)
    assert dot.startswith("digraph tree {")
    assert dot.count("->") == 5
    assert 'label="Pick", shape=octagon' in dot
