"""The base of every mission behaviour: a py_trees behaviour with a declared blackboard contract.

Lifecycle (py_trees): ``__init__`` configures (no middleware, no I/O); ``setup()`` makes one-off
connections; ``initialise()`` runs when the node starts running; ``update()`` runs every tick;
``terminate(new_status)`` cleans up on completion *and* on preemption — a leaf that started
something (a path, a reasoner call) cancels it there.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import py_trees
from py_trees.common import Access

from trees.context import MissionContext


class MissionBehaviour(py_trees.behaviour.Behaviour):
    """A behaviour bound to one mission's context, reading and writing registered keys only.

    Subclasses pass the blackboard keys they read and write; reading a key that is not registered
    fails loudly (py_trees raises), and ``trees.contract`` checks at build time that every key read
    has a writer somewhere in the tree.
    """

    def __init__(
        self,
        name: str,
        ctx: MissionContext,
        reads: tuple[str, ...] = (),
        writes: tuple[str, ...] = (),
    ) -> None:
        super().__init__(name=name)
        self.ctx = ctx
        self.bb = self.attach_blackboard_client(name=name)
        for key in reads:
            self.bb.register_key(key=key, access=Access.READ)
        for key in writes:
            self.bb.register_key(key=key, access=Access.WRITE)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        """py_trees' tick, with any exception from this leaf re-raised as a :class:`LeafError`."""
        try:
            yield from super().tick()
        except LeafError:
            raise
        except Exception as exc:
            raise LeafError(node_path(self), exc) from exc

    def read(self, key: str, default: Any = None) -> Any:
        """The value at ``key``, or ``default`` when it was never written."""
        return self.bb.get(key) if self.bb.exists(key) else default

    def write(self, key: str, value: Any) -> None:
        """Set ``key`` to ``value``."""
        self.bb.set(key, value, overwrite=True)

    def clear(self, key: str) -> None:
        """Remove ``key`` (a later read gets the default)."""
        if self.bb.exists(key):
            self.bb.unset(key)


class LeafError(RuntimeError):
    """An exception raised inside a behaviour, tagged with the node's path in the tree.

    Attributes:
        node_path: names from the root to the failing node, joined by ``/``.
        original: the exception the behaviour raised.
    """

    def __init__(self, node_path: str, original: BaseException) -> None:
        super().__init__(f"{node_path}: {type(original).__name__}: {original}")
        self.node_path = node_path
        self.original = original


def node_path(node: py_trees.behaviour.Behaviour) -> str:
    """``Root/Child/.../node`` — the names from the root down to ``node``."""
    names = []
    current: py_trees.behaviour.Behaviour | None = node
    while current is not None:
        names.append(current.name)
        current = current.parent
    return "/".join(reversed(names))
