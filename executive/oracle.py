"""Ground truth for the ``oracle`` method: the shortest tour's instances as known scene-graph nodes.

Simulation only (it reads the scene); the agent side is ``executive.reasoners.oracle``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from executive.reasoners.oracle import OracleReasoner, OracleStop
from memory.scene_graph import SceneGraph
from sim.judge import JudgeParams, TourStop, shortest_tour
from sim.scenes import Scene, SceneObject
from sim.tasks import objects_matching


class OracleSetupError(ValueError):
    """The oracle cannot know a target: the episode names nothing in the scene, or no targets."""


def oracle_reasoner(
    scene: Scene,
    targets: Sequence[str],
    success_radius_m: float,
    graph: SceneGraph,
    params: JudgeParams | None = None,
) -> OracleReasoner:
    """Put one known node per target into ``graph`` and return the reasoner that tours them.

    The instances and their order are the judge's shortest tour (the SPL reference), so the oracle
    drives the path SPL is measured against. When no tour exists (an instance no reachable cell
    sees), each target's nearest instance to the start is used, nearest first.

    Raises:
        OracleSetupError: no targets, or a target that names no object of the scene.
    """
    if not targets:
        raise OracleSetupError("the oracle method needs the episode's targets (--targets)")
    tour = shortest_tour(scene, targets, success_radius_m, params)
    stops = list(tour.stops) if tour is not None else _nearest_stops(scene, targets)
    by_id = {obj.id: obj for obj in scene.objects}
    known: list[OracleStop] = []
    for stop in stops:
        obj = by_id[stop.object_id]
        node_id = graph.add_known_object(
            obj.label, (obj.position[0], obj.position[1], obj.z + obj.size[2] / 2.0), caption=_caption(obj)
        )
        known.append(OracleStop(target=stop.target, label=obj.label, node_id=node_id))
    return OracleReasoner(known)


def _nearest_stops(scene: Scene, targets: Sequence[str]) -> list[TourStop]:
    stops = []
    sx, sy = scene.start[0], scene.start[1]
    for target in targets:
        matches = objects_matching(scene, target)
        if not matches:
            raise OracleSetupError(f"target {target!r} names no object of scene {scene.name!r}")
        obj = min(matches, key=lambda o: math.hypot(o.position[0] - sx, o.position[1] - sy))
        stops.append(TourStop(target, obj.id, obj.position, obj.position))
    return sorted(stops, key=lambda s: math.hypot(s.object_xy[0] - sx, s.object_xy[1] - sy))


def _caption(obj: SceneObject) -> str:
    words = [obj.color_name or "", *obj.attributes, obj.label]
    return " ".join(word for word in words if word)
