"""Drawing trees for people: text with statuses (live view, logs) and Graphviz dot."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

STATUS_MARKS: dict[Status, str] = {
    Status.SUCCESS: "✔",
    Status.FAILURE: "✘",
    Status.RUNNING: "⋯",
    Status.INVALID: "-",
}


def node_kind(node: py_trees.behaviour.Behaviour) -> str:
    """``sequence``, ``selector``, ``parallel``, ``decorator`` or ``leaf``."""
    if isinstance(node, py_trees.composites.Sequence):
        return "sequence"
    if isinstance(node, py_trees.composites.Selector):
        return "selector"
    if isinstance(node, py_trees.composites.Parallel):
        return "parallel"
    if isinstance(node, py_trees.decorators.Decorator):
        return "decorator"
    return "leaf"


_KIND_MARKS = {"sequence": "[→]", "selector": "[?]", "parallel": "[⇉]", "decorator": "[◇]", "leaf": ""}


def tree_text(root: py_trees.behaviour.Behaviour, show_status: bool = True) -> str:
    """The tree as indented text, one node a line, with its status mark and feedback message."""
    lines: list[str] = []

    def walk(node: py_trees.behaviour.Behaviour, depth: int) -> None:
        mark = STATUS_MARKS[node.status] if show_status else ""
        kind = _KIND_MARKS[node_kind(node)]
        text = f"{'    ' * depth}{kind + ' ' if kind else ''}{node.name}"
        if show_status:
            text += f" [{mark}]"
            if node.feedback_message:
                text += f" — {node.feedback_message}"
        lines.append(text.rstrip())
        for child in node.children:
            walk(child, depth + 1)

    walk(root, 0)
    return "\n".join(lines)


def tree_dot(root: py_trees.behaviour.Behaviour) -> str:
    """The tree as a Graphviz ``dot`` digraph (composites boxed, leaves as ellipses)."""
    shapes = {"sequence": "box", "selector": "octagon", "parallel": "parallelogram", "decorator": "diamond"}
    lines = [
        "digraph tree {",
        '  graph [rankdir=TB, fontname="Helvetica"];',
        '  node [fontname="Helvetica"];',
    ]
    for node in root.iterate():
        shape = shapes.get(node_kind(node), "ellipse")
        label = node.name.replace('"', r"\"")
        lines.append(f'  "{node.id}" [label="{label}", shape={shape}];')
        for child in node.children:
            lines.append(f'  "{node.id}" -> "{child.id}";')
    lines.append("}")
    return "\n".join(lines) + "\n"
