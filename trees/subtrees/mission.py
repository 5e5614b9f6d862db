"""The root of a mission with a plan: shared upkeep every tick, then the current subtask's slot.

::

    [→] Mission (no memory)
        UpdateFrontiers      frontier map <- every grid update (and the view target points)
        Perceive             detector -> scene graph, instance points, VL scores, value map
        [→] Subtask          holds exactly one child: the current subtask's subtree, swapped
                             in place by the mission controller on every (re)plan
"""

from __future__ import annotations

import py_trees

from skills.frontiers import FrontierParams
from skills.view_coverage import ViewCoverage
from trees.actions.perceive import Perceive, PerceiveParams
from trees.actions.update_frontiers import UpdateFrontiers
from trees.context import MissionContext

SLOT_NAME = "Subtask"


def build_mission_root(
    ctx: MissionContext,
    first: py_trees.behaviour.Behaviour,
    frontier_params: FrontierParams | None = None,
    perceive_params: PerceiveParams | None = None,
    views: ViewCoverage | None = None,
) -> tuple[py_trees.behaviour.Behaviour, py_trees.composites.Sequence]:
    """The mission root and its subtask slot (a one-child sequence) holding ``first``.

    ``views``: camera view coverage whose view target points join the frontier targets (the
    vlnav methods, ``skills.view_coverage``); None publishes the LiDAR frontiers alone.
    """
    slot = py_trees.composites.Sequence(SLOT_NAME, memory=False, children=[first])
    root = py_trees.composites.Sequence(
        "Mission",
        memory=False,
        children=[UpdateFrontiers(ctx, frontier_params, views=views), Perceive(ctx, perceive_params), slot],
    )
    return root, slot


def swap_subtask(slot: py_trees.composites.Sequence, subtree: py_trees.behaviour.Behaviour) -> None:
    """Replace the slot's child by ``subtree``, terminating the old one first (it may be running)."""
    old = slot.children[0]
    old.stop(py_trees.common.Status.INVALID)
    slot.replace_child(old, subtree)
