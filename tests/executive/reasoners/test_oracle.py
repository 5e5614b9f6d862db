"""The oracle's reasoner: go_to along the known stops, verification of the known node only."""

import pytest

from executive.plan import GoToTask, MemoryObject, MemorySummary, SubtaskEvent
from executive.reasoners.oracle import OracleReasoner, OracleStop
from executive.reasoners.protocol import Candidate

STOPS = [OracleStop("rain boots", "rain boots", "obj_2"), OracleStop("umbrella", "umbrella", "obj_1")]


def _memory(**status: str) -> MemorySummary:
    labels = {"obj_1": "umbrella", "obj_2": "rain boots", "obj_3": "umbrella"}
    objects = [
        MemoryObject(
            node_id=node_id, label=labels[node_id], confidence=1.0, status=state, target=labels[node_id],
            position=[0.0, 0.0],
        )
        for node_id, state in status.items()
    ]
    return MemorySummary(objects=objects)


def test_the_first_plan_visits_the_known_nodes_in_tour_order() -> None:
    plan = OracleReasoner(STOPS).decompose("anything", _memory(obj_1="candidate", obj_2="candidate"))
    assert [t.name for t in plan.targets] == ["rain boots", "umbrella"]
    assert plan.subtasks == [
        GoToTask(target="rain boots", node_id="obj_2"),
        GoToTask(target="umbrella", node_id="obj_1"),
    ]
    assert not plan.done


def test_a_replan_drops_reported_targets_and_ends_when_all_are() -> None:
    oracle = OracleReasoner(STOPS)
    first = oracle.decompose("anything", _memory(obj_1="candidate", obj_2="candidate"))
    event = SubtaskEvent(subtask=first.subtasks[0], outcome="succeeded", reason="reported")
    after_one = oracle.replan("anything", first, _memory(obj_1="candidate", obj_2="reported"), event)
    assert after_one.subtasks == [GoToTask(target="umbrella", node_id="obj_1")]
    done = oracle.replan("anything", after_one, _memory(obj_1="reported", obj_2="reported"), event)
    assert done.done and done.subtasks == []


def test_a_known_node_that_left_the_candidates_sends_its_target_exploring() -> None:
    plan = OracleReasoner(STOPS).decompose("anything", _memory(obj_1="rejected", obj_2="candidate"))
    assert [task.kind for task in plan.subtasks] == ["go_to", "explore"]
    assert plan.subtasks[1].for_targets == ["umbrella"]


def test_a_target_whose_known_node_was_dropped_goes_to_another_candidate() -> None:
    # obj_3 is a second umbrella the detector found; with obj_1 dropped it is the one to check.
    plan = OracleReasoner(STOPS).decompose(
        "anything", _memory(obj_1="rejected", obj_2="candidate", obj_3="candidate")
    )
    assert plan.subtasks == [
        GoToTask(target="rain boots", node_id="obj_2"),
        GoToTask(target="umbrella", node_id="obj_3"),
    ]
    assert not plan.done


def test_verification_picks_the_known_node_and_nothing_else() -> None:
    oracle = OracleReasoner(STOPS)
    umbrella = oracle.targets()[1]
    look_alike = Candidate(node_id="obj_3", label="umbrella", confidence=0.9)
    known = Candidate(node_id="obj_1", label="umbrella", confidence=0.6)
    chosen = oracle.verify(umbrella, [look_alike, known])
    assert chosen.node_id == "obj_1" and chosen.scores == {"obj_3": 0.0, "obj_1": 1.0}
    assert oracle.verify(umbrella, [look_alike]).node_id is None


@pytest.mark.parametrize("stops", [[], [STOPS[0], STOPS[0]]])
def test_no_stops_or_a_target_twice_is_refused(stops: list[OracleStop]) -> None:
    with pytest.raises(ValueError, match="OracleReasoner"):
        OracleReasoner(stops)
