"""The plan model: validation messages, JSON round trips, schema export, memory checks."""

from __future__ import annotations

import json
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from executive.plan import (
    ExploreTask,
    GoToTask,
    MemoryObject,
    MemorySummary,
    Plan,
    PlanCheckError,
    SubtaskEvent,
    Target,
    check_against_memory,
    is_satisfied,
    objects_for_target,
    reported_count,
)


def _target(name: str = "rain boots", **extra: Any) -> dict[str, Any]:
    return {"name": name, "prompts": [name], **extra}


def _plan(**overrides: Any) -> dict[str, Any]:
    raw: dict[str, Any] = {
        "targets": [_target("umbrella"), _target("rain boots")],
        "subtasks": [
            {"kind": "go_to", "target": "rain boots", "node_id": "boots_1", "pose": [1.0, 2.0, 0.5]},
            {"kind": "explore", "prompts": ["umbrella"], "for_targets": ["umbrella"], "room_hint": "hallway"},
        ],
        "done": False,
        "reasoning": "rain",
    }
    raw.update(overrides)
    return raw


def _obj(
    node_id: str, label: str, status: str = "candidate", confidence: float = 0.5, **extra: Any
) -> MemoryObject:
    return MemoryObject.model_validate(
        {
            "node_id": node_id,
            "label": label,
            "status": status,
            "confidence": confidence,
            "position": [0.0, 0.0],
            **extra,
        }
    )


def _errors(raw: dict[str, Any]) -> str:
    with pytest.raises(ValidationError) as caught:
        Plan.model_validate(raw)
    return str(caught.value)


def test_a_valid_plan_parses_into_typed_subtasks() -> None:
    plan = Plan.model_validate(_plan())
    assert isinstance(plan.subtasks[0], GoToTask)
    assert isinstance(plan.subtasks[1], ExploreTask)
    assert plan.subtasks[0].pose == [1.0, 2.0, 0.5]
    assert plan.target("Rain  Boots").name == "rain boots"


def test_json_round_trip_is_identity() -> None:
    plan = Plan.model_validate(_plan())
    assert Plan.model_validate_json(plan.model_dump_json()) == plan


def test_empty_target_name_is_rejected_with_the_reason() -> None:
    message = _errors(_plan(targets=[_target("  "), _target("rain boots")]))
    assert "targets.0.name" in message
    assert "target name must be a non-empty string" in message


def test_duplicate_targets_are_rejected_case_insensitively() -> None:
    message = _errors(_plan(targets=[_target("umbrella"), _target("Umbrella"), _target("rain boots")]))
    assert "duplicate targets: ['umbrella']" in message


def test_go_to_for_an_unknown_target_names_it_and_the_known_ones() -> None:
    raw = _plan(subtasks=[{"kind": "go_to", "target": "sneakers", "node_id": "n1"}])
    message = _errors(raw)
    assert "subtasks[0] (go_to) names unknown target(s) ['sneakers']" in message
    assert "known targets: ['rain boots', 'umbrella']" in message


def test_explore_for_an_unknown_target_is_rejected() -> None:
    raw = _plan(subtasks=[{"kind": "explore", "prompts": ["x"], "for_targets": ["umbrella", "kite"]}])
    assert "names unknown target(s) ['kite']" in _errors(raw)


def test_an_empty_plan_that_is_not_done_is_rejected() -> None:
    assert "empty plan" in _errors(_plan(subtasks=[]))
    assert "empty plan" in _errors(_plan(targets=[], subtasks=[]))


def test_a_done_plan_cannot_have_subtasks() -> None:
    assert "a plan that is done must have no subtasks" in _errors(_plan(done=True))
    assert Plan.model_validate(_plan(subtasks=[], done=True)).done


def test_unknown_kind_and_unknown_keys_are_rejected() -> None:
    assert "kind" in _errors(_plan(subtasks=[{"kind": "teleport", "target": "umbrella", "node_id": "n"}]))
    assert "extra" in _errors(_plan(confidence=0.9)).lower()
    assert (
        "extra" in _errors(_plan(targets=[_target("umbrella", colour="red"), _target("rain boots")])).lower()
    )


def test_strict_types_and_shapes() -> None:
    assert "count" in _errors(_plan(targets=[_target("umbrella", count="2"), _target("rain boots")]))
    bad_pose = _plan(subtasks=[{"kind": "go_to", "target": "umbrella", "node_id": "n", "pose": [1.0, 2.0]}])
    assert "pose" in _errors(bad_pose)
    assert "prompts" in _errors(_plan(targets=[{"name": "umbrella", "prompts": []}, _target("rain boots")]))


def test_plans_are_immutable() -> None:
    plan = Plan.model_validate(_plan())
    with pytest.raises(ValidationError):
        plan.done = True  # type: ignore[misc]


def test_target_description_joins_attributes_and_name() -> None:
    target = Target(name="trash bin", prompts=["trash bin"], attributes=["tall", "white"])
    assert target.description == "tall white trash bin"


def test_schema_export_is_what_a_model_backend_must_produce() -> None:
    schema = Plan.model_json_schema()
    json.dumps(schema)  # serialisable
    subtasks = schema["properties"]["subtasks"]["items"]
    assert set(subtasks["discriminator"]["mapping"]) == {"explore", "go_to"}
    target = schema["$defs"]["Target"]
    assert set(target["required"]) == {"name", "prompts"}
    assert target["additionalProperties"] is False
    assert schema["$defs"]["GoToTask"]["properties"]["pose"]["anyOf"][0]["maxItems"] == 3
    memory = MemorySummary.model_json_schema()
    assert memory["$defs"]["MemoryObject"]["properties"]["status"]["enum"] == [
        "candidate",
        "verified",
        "rejected",
        "reported",
    ]


def test_memory_summary_rejects_duplicates_and_bad_confidence() -> None:
    with pytest.raises(ValidationError, match="duplicate object node ids"):
        MemorySummary(objects=[_obj("a", "mug"), _obj("a", "cup")])
    with pytest.raises(ValidationError, match="confidence"):
        _obj("a", "mug", confidence=1.5)
    with pytest.raises(ValidationError, match="explored_fraction"):
        MemorySummary(explored_fraction=1.2)


def test_objects_for_target_by_assignment_or_label_best_first() -> None:
    boots = Target(name="rain boots", prompts=["rain boots", "wellies"])
    memory = MemorySummary(
        objects=[
            _obj("a", "wellies", confidence=0.3),
            _obj("b", "sneakers", confidence=0.9, target="rain boots"),
            _obj("c", "sneakers", confidence=0.8),
            _obj("d", "rain boots", confidence=0.6),
        ]
    )
    assert [obj.node_id for obj in objects_for_target(boots, memory)] == ["b", "d", "a"]


def test_satisfaction_needs_count_reported_nodes() -> None:
    chairs = Target(name="chair", prompts=["chair"], count=2)
    one = MemorySummary(objects=[_obj("a", "chair", "reported"), _obj("b", "chair", "verified")])
    two = MemorySummary(objects=[_obj("a", "chair", "reported"), _obj("b", "chair", "reported")])
    assert reported_count(chairs, one) == 1
    assert not is_satisfied(chairs, one)
    assert is_satisfied(chairs, two)


def test_check_against_memory_lists_every_violation() -> None:
    plan = Plan.model_validate(
        _plan(
            subtasks=[
                {"kind": "go_to", "target": "rain boots", "node_id": "ghost"},
                {"kind": "go_to", "target": "rain boots", "node_id": "sneakers_1"},
                {"kind": "go_to", "target": "umbrella", "node_id": "umbrella_2"},
            ]
        )
    )
    memory = MemorySummary(
        objects=[
            _obj("sneakers_1", "rain boots", "rejected"),
            _obj("umbrella_1", "umbrella", "reported"),
            _obj("umbrella_2", "umbrella", "candidate"),
        ]
    )
    with pytest.raises(PlanCheckError) as caught:
        check_against_memory(plan, memory)
    problems = caught.value.problems
    assert any("unknown node_id 'ghost'" in problem for problem in problems)
    assert any("'sneakers_1' which is rejected" in problem for problem in problems)
    assert any("target 'umbrella' already reported" in problem for problem in problems)
    assert len(problems) == 3


def test_check_against_memory_refuses_done_before_everything_is_reported() -> None:
    plan = Plan.model_validate(_plan(subtasks=[], done=True))
    memory = MemorySummary(objects=[_obj("u", "umbrella", "reported")])
    with pytest.raises(PlanCheckError, match=r"targets \['rain boots'\] are not reported"):
        check_against_memory(plan, memory)


def test_subtask_event_parses_either_subtask_kind() -> None:
    event = SubtaskEvent.model_validate(
        {
            "subtask": {"kind": "go_to", "target": "umbrella", "node_id": "u1"},
            "outcome": "failed",
            "reason": "no path",
        }
    )
    assert isinstance(event.subtask, GoToTask)
    with pytest.raises(ValidationError):
        SubtaskEvent.model_validate(
            {"subtask": {"kind": "explore", "prompts": ["x"], "for_targets": ["x"]}, "outcome": "ok"}
        )


_names = st.lists(
    st.text(alphabet="abcdefghij ", min_size=1, max_size=12).filter(lambda s: s.strip()),
    min_size=1,
    max_size=4,
    unique_by=lambda s: " ".join(s.lower().split()),
)


@settings(max_examples=25, deadline=None)
@given(names=_names, data=st.data())
def test_any_valid_plan_round_trips_through_json(names: list[str], data: st.DataObject) -> None:
    targets = [Target(name=name, prompts=[name], count=data.draw(st.integers(1, 3))) for name in names]
    go_to_names = data.draw(st.lists(st.sampled_from(names), max_size=3))
    subtasks: list[GoToTask | ExploreTask] = [
        GoToTask(target=name, node_id=f"n{index}") for index, name in enumerate(go_to_names)
    ]
    subtasks.append(ExploreTask(prompts=[names[0]], for_targets=names))
    plan = Plan(targets=targets, subtasks=subtasks)
    assert Plan.model_validate_json(plan.model_dump_json()) == plan
