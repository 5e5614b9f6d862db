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


def tree_layout(root: py_trees.behaviour.Behaviour) -> dict[str, tuple[float, float]]:
    """Positions for a top-down drawing of the tree: leaves spaced evenly, parents centred."""
    positions: dict[str, tuple[float, float]] = {}
    next_leaf = [0.0]

    def place(node: py_trees.behaviour.Behaviour, depth: int) -> float:
        children = list(node.children)
        if not children:
            x = next_leaf[0]
            next_leaf[0] += 1.0
        else:
            xs = [place(child, depth + 1) for child in children]
            x = (xs[0] + xs[-1]) / 2.0
        positions[str(node.id)] = (x * 160.0, depth * 90.0)
        return x

    place(root, 0)
    return positions


STATUS_FILL: dict[Status, str] = {
    Status.SUCCESS: "#9be7a5",
    Status.FAILURE: "#f4a3a3",
    Status.RUNNING: "#f7dd7c",
    Status.INVALID: "#e6e6e6",
}


def draw_tree(root: py_trees.behaviour.Behaviour, path: str, show_status: bool = False) -> None:
    """Draw the tree top-down into an image file (``.svg``, ``.png`` or ``.pdf``) with matplotlib.

    Composites are drawn with their kind mark (``[→]`` sequence, ``[?]`` selector, ``[⇉]`` parallel,
    ``[◇]`` decorator); with ``show_status`` nodes are filled by status.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    positions = tree_layout(root)
    nodes = list(root.iterate())
    xs = [positions[str(n.id)][0] for n in nodes]
    ys = [positions[str(n.id)][1] for n in nodes]
    width = max(6.0, (max(xs) - min(xs)) / 160.0 * 1.9 + 2.5)
    height = max(3.0, (max(ys) - min(ys)) / 90.0 * 1.1 + 1.5)
    fig, ax = plt.subplots(figsize=(width, height))
    for node in nodes:
        x0, y0 = positions[str(node.id)]
        for child in node.children:
            x1, y1 = positions[str(child.id)]
            ax.plot([x0, x1], [-y0, -y1], color="#555555", linewidth=1.0, zorder=1)
    for node in nodes:
        x, y = positions[str(node.id)]
        kind = _KIND_MARKS[node_kind(node)]
        label = f"{kind} {node.name}".strip()
        fill = STATUS_FILL[node.status] if show_status else ("#dbe9ff" if kind else "#ffffff")
        ax.text(
            x,
            -y,
            label,
            ha="center",
            va="center",
            fontsize=8,
            zorder=2,
            bbox={"boxstyle": "round,pad=0.35", "facecolor": fill, "edgecolor": "#333333"},
        )
    ax.set_axis_off()
    ax.margins(0.08, 0.15)
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
