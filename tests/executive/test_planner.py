"""TaskPlanner: validation, re-asking with feedback, fallback, replan rules tick by tick, records."""

from __future__ import annotations

import itertools
import json
from pathlib import Path
from typing import Any

import pytest
from pydantic import ValidationError

from executive.plan import ExploreTask, GoToTask, MemoryObject, MemorySummary, Plan, SubtaskEvent, Target
from executive.planner import PlannerError, PlannerErrorCode, PlannerParams, TaskPlanner
from executive.reasoners.embedded import EmbeddedReasoner
from executive.reasoners.fake import ScriptedReasoner
from executive.reasoners.protocol import Candidate, Verification
from skills.embeddings import HashingEmbedder

INSTRUCTION = "It is raining. Find an umbrella and shoes."
UMBRELLA = Target(name="umbrella", prompts=["umbrella"])
BOOTS = Target(name="rain boots", prompts=["rain boots"], need="rain")


def _plan(*subtasks: Any, targets: tuple[Target, ...] = (UMBRELLA, BOOTS), done: bool = False) -> Plan:
    return Plan(targets=list(targets), subtasks=list(subtasks), done=done)


EXPLORE_ALL = ExploreTask(prompts=["umbrella", "rain boots"], for_targets=["umbrella", "rain boots"])
GOOD = _plan(EXPLORE_ALL)


def _schema_error() -> ValidationError:
    """What a model backend raises when its JSON misses the plan schema."""
    try:
        Plan.model_validate({"targets": [{"name": "", "prompts": ["x"]}], "subtasks": []})
    except ValidationError as error:
        return error
    raise AssertionError("expected a validation error")


def _obj(node_id: str, label: str, status: str = "candidate", confidence: float = 0.5) -> MemoryObject:
    return MemoryObject.model_validate(
        {
            "node_id": node_id,
            "label": label,
            "status": status,
            "confidence": confidence,
            "position": [0.0, 0.0],
        }
    )


def _ticks() -> Any:
    counter = itertools.count()
    return lambda: next(counter) * 0.010  # every timer read advances 10 ms


@pytest.fixture(scope="module")
def embedded() -> EmbeddedReasoner:
    # The symbolic paths only: cue words, refinement and replanning need no MiniLM.
    return EmbeddedReasoner(embedder=HashingEmbedder())


def test_a_valid_first_plan_is_accepted_and_recorded() -> None:
    fake = ScriptedReasoner(decompose=[GOOD])
    planner = TaskPlanner(fake, fallback=ScriptedReasoner(), timer=_ticks())
    assert planner.first_plan(INSTRUCTION, MemorySummary()) == GOOD
    assert planner.plan == GOOD
    (call,) = planner.calls
    assert call["call"] == "decompose"
    assert call["valid"] and not call["fallback"]
    assert call["backend"] == "ScriptedReasoner"
    assert call["inputs"]["instruction"] == INSTRUCTION
    assert call["answer"]["targets"][0]["name"] == "umbrella"
    assert call["latency_ms"] == pytest.approx(10.0)


def test_an_invalid_answer_is_re_asked_with_the_validation_error() -> None:
    fake = ScriptedReasoner(decompose=[_schema_error(), GOOD])
    planner = TaskPlanner(fake, fallback=ScriptedReasoner())
    assert planner.first_plan(INSTRUCTION, MemorySummary()) == GOOD
    assert [call["valid"] for call in planner.calls] == [False, True]
    assert "targets.0.name" in planner.calls[0]["error"]
    assert fake.received[1].feedback == planner.calls[0]["error"]
    assert planner.fallback_count == 0


def test_after_k_invalid_answers_the_embedded_reasoner_answers_and_it_is_counted() -> None:
    unknown_node = _plan(GoToTask(target="umbrella", node_id="ghost"))
    fake = ScriptedReasoner(decompose=[unknown_node, unknown_node, unknown_node])
    fallback = ScriptedReasoner(decompose=[GOOD])
    planner = TaskPlanner(fake, fallback=fallback, params=PlannerParams(max_retries=2))
    assert planner.first_plan(INSTRUCTION, MemorySummary()) == GOOD
    assert planner.fallback_count == 1
    assert fake.remaining("decompose") == 0  # 1 ask + K=2 re-asks
    assert [(call["valid"], call["fallback"]) for call in planner.calls] == [
        (False, False),
        (False, False),
        (False, False),
        (True, True),
    ]
    assert "unknown node_id 'ghost'" in (fake.received[1].feedback or "")


def test_the_default_fallback_is_the_embedded_reasoner(embedded: EmbeddedReasoner) -> None:
    scripted = ScriptedReasoner(decompose=[_schema_error()])
    planner = TaskPlanner(scripted, fallback=lambda: embedded, params=PlannerParams(max_retries=0))
    plan = planner.first_plan(
        "Today's weather report indicates rain. Find an umbrella and shoes.", MemorySummary()
    )
    assert {target.name for target in plan.targets} == {"umbrella", "rain boots"}
    assert planner.calls[-1]["backend"] == "EmbeddedReasoner"
    assert planner.fallback_count == 1


def test_an_invalid_fallback_answer_is_a_typed_error() -> None:
    no_targets = Plan(targets=[], subtasks=[], done=True)
    planner = TaskPlanner(
        ScriptedReasoner(decompose=[no_targets]),
        fallback=ScriptedReasoner(decompose=[no_targets]),
        params=PlannerParams(max_retries=0),
    )
    with pytest.raises(PlannerError) as caught:
        planner.first_plan(INSTRUCTION, MemorySummary())
    assert caught.value.code is PlannerErrorCode.FALLBACK_FAILED
    assert "names no target" in str(caught.value)


def test_replan_before_first_plan_is_a_typed_error() -> None:
    planner = TaskPlanner(ScriptedReasoner())
    with pytest.raises(PlannerError) as caught:
        planner.replan(SubtaskEvent(subtask=EXPLORE_ALL, outcome="succeeded"), MemorySummary())
    assert caught.value.code is PlannerErrorCode.NO_PLAN
    with pytest.raises(PlannerError):
        planner.is_complete(MemorySummary())


def test_a_replan_that_drops_an_unreported_target_is_re_asked() -> None:
    only_umbrella = _plan(ExploreTask(prompts=["umbrella"], for_targets=["umbrella"]), targets=(UMBRELLA,))
    fake = ScriptedReasoner(decompose=[GOOD], replan=[only_umbrella, GOOD])
    planner = TaskPlanner(fake, fallback=ScriptedReasoner())
    planner.first_plan(INSTRUCTION, MemorySummary())
    assert planner.replan(SubtaskEvent(subtask=EXPLORE_ALL, outcome="succeeded"), MemorySummary()) == GOOD
    assert "targets ['rain boots'] were dropped before being reported" in (fake.received[-1].feedback or "")


# Tick-by-tick replanning with the embedded reasoner: (memory objects, event, expected subtasks, complete).
_TICKS: list[tuple[list[MemoryObject], SubtaskEvent | None, list[tuple[str, ...]], bool]] = [
    ([], None, [("explore", "umbrella", "rain boots")], False),
    (
        [_obj("boots_1", "rain boots", confidence=0.8)],
        SubtaskEvent(subtask=EXPLORE_ALL, outcome="succeeded", reason="candidate found"),
        [("go_to", "rain boots", "boots_1"), ("explore", "umbrella")],
        False,
    ),
    (
        [_obj("boots_1", "rain boots", "rejected", 0.8)],
        SubtaskEvent(subtask=GoToTask(target="rain boots", node_id="boots_1"), outcome="failed", reason="no"),
        [("explore", "umbrella", "rain boots")],
        False,
    ),
    (
        [_obj("boots_1", "rain boots", "rejected", 0.8), _obj("boots_2", "rain boots", confidence=0.4),
         _obj("umb_1", "umbrella", confidence=0.9)],
        SubtaskEvent(subtask=EXPLORE_ALL, outcome="succeeded"),
        [("go_to", "umbrella", "umb_1"), ("go_to", "rain boots", "boots_2")],
        False,
    ),
    (
        [_obj("boots_1", "rain boots", "rejected", 0.8), _obj("boots_2", "rain boots", "reported", 0.4),
         _obj("umb_1", "umbrella", confidence=0.9)],
        SubtaskEvent(subtask=GoToTask(target="rain boots", node_id="boots_2"), outcome="succeeded"),
        [("go_to", "umbrella", "umb_1")],
        False,
    ),
    (
        [_obj("boots_1", "rain boots", "rejected", 0.8), _obj("boots_2", "rain boots", "reported", 0.4),
         _obj("umb_1", "umbrella", "reported", 0.9)],
        SubtaskEvent(subtask=GoToTask(target="umbrella", node_id="umb_1"), outcome="succeeded"),
        [],
        True,
    ),
]  # fmt: skip


def _kinds(plan: Plan) -> list[tuple[str, ...]]:
    return [
        ("go_to", task.target, task.node_id) if isinstance(task, GoToTask) else ("explore", *task.for_targets)
        for task in plan.subtasks
    ]


def test_replan_rules_tick_by_tick(embedded: EmbeddedReasoner) -> None:
    planner = TaskPlanner(embedded)
    for tick, (objects, event, expected, complete) in enumerate(_TICKS):
        memory = MemorySummary(objects=objects)
        plan = planner.first_plan(INSTRUCTION, memory) if event is None else planner.replan(event, memory)
        assert _kinds(plan) == expected, f"tick {tick}"
        assert plan.done is complete, f"tick {tick}"
        assert planner.is_complete(memory) is complete, f"tick {tick}"
    assert planner.fallback_count == 0
    assert all(call["valid"] for call in planner.calls)


def test_a_failed_candidate_is_skipped_once_and_dropping_it_is_left_to_the_memory(
    embedded: EmbeddedReasoner,
) -> None:
    planner = TaskPlanner(embedded)
    memory = MemorySummary(
        objects=[_obj("umb_1", "umbrella", confidence=0.9), _obj("umb_2", "umbrella", confidence=0.3)]
    )
    first = planner.first_plan("Find an umbrella.", memory)
    assert _kinds(first) == [("go_to", "umbrella", "umb_1")]
    failed = SubtaskEvent(subtask=first.subtasks[0], outcome="failed", reason="no path")
    assert _kinds(planner.replan(failed, memory)) == [("go_to", "umbrella", "umb_2")]
    # The planner keeps no list of its own: while the memory still shows umb_1 as a candidate it
    # is the best one again (the controller rejects it in the memory once it keeps failing).
    explored = SubtaskEvent(
        subtask=ExploreTask(prompts=["umbrella"], for_targets=["umbrella"]), outcome="succeeded"
    )
    assert _kinds(planner.replan(explored, memory)) == [("go_to", "umbrella", "umb_1")]
    dropped = MemorySummary(
        objects=[
            _obj("umb_1", "umbrella", confidence=0.9, status="rejected"),
            _obj("umb_2", "umbrella", confidence=0.3),
        ]
    )
    assert _kinds(planner.replan(explored, dropped)) == [("go_to", "umbrella", "umb_2")]


def test_verify_answers_are_checked_against_the_candidates() -> None:
    candidates = [
        Candidate(node_id="a", label="rain boots", confidence=0.9),
        Candidate(node_id="b", label="rain boots", confidence=0.5),
    ]
    wrong_id = Verification(node_id="z", scores={"z": 0.9})
    partial = Verification(node_id="a", scores={"a": 0.9})
    right = Verification(node_id="b", scores={"a": 0.2, "b": 0.8})
    scripted = ScriptedReasoner(verify=[wrong_id, partial])
    planner = TaskPlanner(
        scripted, fallback=ScriptedReasoner(verify=[right]), params=PlannerParams(max_retries=1)
    )
    assert planner.verify(BOOTS, candidates) == right
    assert "not one of the candidates ['a', 'b']" in planner.calls[0]["error"]
    assert "scores must cover exactly the candidates" in planner.calls[1]["error"]
    assert planner.fallback_count == 1


def test_label_room_rejects_an_empty_label() -> None:
    fallback = ScriptedReasoner(label_room=["garage"])
    planner = TaskPlanner(
        ScriptedReasoner(label_room=["  "]), fallback=fallback, params=PlannerParams(max_retries=0)
    )
    assert planner.label_room(["car", "workbench"]) == "garage"
    assert planner.calls[0]["inputs"] == {"object_labels": ["car", "workbench"], "feedback": None}


def test_calls_are_written_as_json_lines(tmp_path: Path) -> None:
    planner = TaskPlanner(ScriptedReasoner(decompose=[_schema_error(), GOOD]), fallback=ScriptedReasoner())
    planner.first_plan(INSTRUCTION, MemorySummary())
    path = tmp_path / "reasoner_calls.jsonl"
    planner.write_calls(path)
    records = [json.loads(line) for line in path.read_text().splitlines()]
    assert [record["valid"] for record in records] == [False, True]
    assert set(records[0]) == {
        "call",
        "backend",
        "attempt",
        "inputs",
        "answer",
        "latency_ms",
        "valid",
        "error",
        "fallback",
    }
    assert records[0]["answer"] is None and records[1]["answer"] == GOOD.model_dump(mode="json")
