"""Build-time check of a tree's blackboard contract: every key read has a writer."""

from __future__ import annotations

from collections.abc import Iterable

import py_trees


class BlackboardContractError(ValueError):
    """A tree reads a key that nothing in the tree (or the executive's inputs) writes."""


def blackboard_contract(
    root: py_trees.behaviour.Behaviour,
) -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """``(readers, writers)``: for each key, the names of the behaviours reading / writing it."""
    readers: dict[str, set[str]] = {}
    writers: dict[str, set[str]] = {}
    for node in root.iterate():
        for client in node.blackboards:
            for key in client.read:
                readers.setdefault(key, set()).add(node.name)
            for key in client.write:
                writers.setdefault(key, set()).add(node.name)
            for key in client.exclusive:
                writers.setdefault(key, set()).add(node.name)
    return readers, writers


def check_blackboard_contract(root: py_trees.behaviour.Behaviour, provided: Iterable[str] = ()) -> None:
    """Raise :class:`BlackboardContractError` naming every key read with no writer.

    Args:
        root: the tree to check.
        provided: keys written from outside the tree (by the executive before ticking).
    """
    readers, writers = blackboard_contract(root)
    external = set(provided)
    missing = {key: names for key, names in readers.items() if key not in writers and key not in external}
    if missing:
        lines = [f"{key} (read by {', '.join(sorted(names))})" for key, names in sorted(missing.items())]
        raise BlackboardContractError("blackboard keys read but never written: " + "; ".join(lines))
