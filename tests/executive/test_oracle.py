"""The oracle's ground truth: the shortest tour's instances become known scene-graph nodes."""

from typing import Any

import pytest

from executive.oracle import OracleSetupError, oracle_reasoner
from executive.plan import GoToTask, MemorySummary
from memory.scene_graph import SceneGraph
from sim.judge import JudgeParams
from sim.scenes import scene_from_dict


def _obj(oid: str, x: float, y: float) -> dict[str, Any]:
    return {"id": oid, "label": oid.rsplit("_", 1)[0], "position": [x, y], "size": [0.1] * 3, "color": "red"}


# An open field: the start at x = 1, crates at x = 3 and x = 9, a lamp at x = 5 (all on y = 5).
FIELD: dict[str, Any] = {
    "name": "oracle_field",
    "kind": "outdoor",
    "bounds": [0.0, 0.0, 20.0, 10.0],
    "start": [1.05, 4.95, 0.0],
    "objects": [_obj("crate_1", 9.05, 5.05), _obj("crate_2", 3.05, 5.05), _obj("lamp_1", 5.05, 5.05)],
}
POINT_ROBOT = JudgeParams(robot_radius_m=0.0)


def test_the_tour_instances_become_known_nodes_visited_in_order() -> None:
    scene = scene_from_dict(FIELD, source="field.yaml")
    graph = SceneGraph()
    oracle = oracle_reasoner(scene, ["lamp", "crate"], 1.5, graph, POINT_ROBOT)
    # The crate on the way (crate_2 at x = 3) first, then the lamp; crate_1 is not placed.
    assert [(stop.target, stop.label) for stop in oracle.stops] == [("crate", "crate"), ("lamp", "lamp")]
    nodes = {node.node_id: node for node in graph.objects()}
    assert len(nodes) == 2
    crate = nodes[oracle.stops[0].node_id]
    assert crate.xy == pytest.approx((3.05, 5.05)) and crate.confidence == 1.0
    assert "red" in crate.caption and "crate" in crate.caption
    memory = MemorySummary.model_validate(graph.summary(targets={"crate": ["crate"], "lamp": ["lamp"]}))
    plan = oracle.decompose("whatever the instruction says", memory)
    assert plan.subtasks == [
        GoToTask(target="crate", node_id=oracle.stops[0].node_id),
        GoToTask(target="lamp", node_id=oracle.stops[1].node_id),
    ]


@pytest.mark.parametrize(("targets", "message"), [([], "needs the episode's targets"), (["sofa"], "'sofa'")])
def test_targets_the_scene_does_not_have_are_a_clear_error(targets: list[str], message: str) -> None:
    scene = scene_from_dict(FIELD, source="field.yaml")
    with pytest.raises(OracleSetupError, match=message):
        oracle_reasoner(scene, targets, 1.5, SceneGraph(), POINT_ROBOT)
