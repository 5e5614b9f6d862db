"""The symbolic replanning rules, state by state."""

from __future__ import annotations

from typing import Any

from executive.plan import ExploreTask, GoToTask, MemoryObject, MemorySummary, Plan, Target
from executive.reasoners.symbolic import advance, describe_progress, next_subtasks, room_hints_of

UMBRELLA = Target(name="umbrella", prompts=["umbrella"])
BOOTS = Target(name="rain boots", prompts=["rain boots", "wellies"])
CHAIRS = Target(name="folding chair", prompts=["folding chair"], count=2)


def _obj(
    node_id: str, label: str, status: str = "candidate", confidence: float = 0.5, **extra: Any
) -> MemoryObject:
    return MemoryObject.model_validate(
        {
            "node_id": node_id,
            "label": label,
            "status": status,
            "confidence": confidence,
            "position": [1.0, 2.0],
            **extra,
        }
    )


def _kinds(subtasks: list[Any]) -> list[tuple[str, ...]]:
    return [
        ("go_to", task.target, task.node_id) if isinstance(task, GoToTask) else ("explore", *task.for_targets)
        for task in subtasks
    ]


def test_nothing_known_means_one_explore_for_all_with_the_room_hint() -> None:
    subtasks = next_subtasks([UMBRELLA, BOOTS], MemorySummary(), {"umbrella": "hallway"})
    assert _kinds(subtasks) == [("explore", "umbrella", "rain boots")]
    explore = subtasks[0]
    assert isinstance(explore, ExploreTask)
    assert explore.prompts == ["umbrella", "rain boots", "wellies"]
    assert explore.room_hint == "hallway"


def test_a_candidate_becomes_go_to_the_best_one_with_its_view_pose() -> None:
    memory = MemorySummary(
        objects=[
            _obj("boots_1", "rain boots", confidence=0.4),
            _obj("boots_2", "wellies", confidence=0.7, best_view_pose=[3.0, 4.0, 1.5]),
        ]
    )
    subtasks = next_subtasks([UMBRELLA, BOOTS], memory)
    assert _kinds(subtasks) == [("go_to", "rain boots", "boots_2"), ("explore", "umbrella")]
    assert isinstance(subtasks[0], GoToTask)
    assert subtasks[0].pose == [3.0, 4.0, 1.5]


def test_a_verified_node_goes_first_even_at_lower_confidence() -> None:
    memory = MemorySummary(
        objects=[_obj("a", "umbrella", confidence=0.9), _obj("b", "umbrella", "verified", 0.3)]
    )
    assert _kinds(next_subtasks([UMBRELLA], memory)) == [("go_to", "umbrella", "b")]


def test_rejected_nodes_send_the_target_back_to_explore() -> None:
    memory = MemorySummary(objects=[_obj("sneakers_1", "rain boots", "rejected", 0.9)])
    assert _kinds(next_subtasks([BOOTS], memory)) == [("explore", "rain boots")]


def test_excluded_nodes_are_skipped() -> None:
    memory = MemorySummary(
        objects=[_obj("a", "umbrella", confidence=0.9), _obj("b", "umbrella", confidence=0.2)]
    )
    assert _kinds(next_subtasks([UMBRELLA], memory, excluded_nodes={"a"})) == [("go_to", "umbrella", "b")]


def test_counts_keep_exploring_until_enough_instances_are_known() -> None:
    memory = MemorySummary(objects=[_obj("c1", "folding chair", "reported"), _obj("c2", "folding chair")])
    assert _kinds(next_subtasks([CHAIRS], memory)) == [("go_to", "folding chair", "c2")]
    fewer = MemorySummary(objects=[_obj("c1", "folding chair", "reported")])
    assert _kinds(next_subtasks([CHAIRS], fewer)) == [("explore", "folding chair")]


def test_reported_targets_are_dropped_and_the_plan_ends_when_all_are() -> None:
    plan = Plan(
        targets=[UMBRELLA, BOOTS],
        subtasks=[ExploreTask(prompts=["x"], for_targets=["umbrella", "rain boots"], room_hint="hallway")],
    )
    half = MemorySummary(objects=[_obj("u", "umbrella", "reported")])
    after = advance(plan, half)
    assert _kinds(after.subtasks) == [("explore", "rain boots")]
    assert isinstance(after.subtasks[0], ExploreTask)
    assert after.subtasks[0].room_hint == "hallway"  # carried over from the previous explore
    assert after.targets == plan.targets  # found targets stay listed
    done = advance(
        plan, MemorySummary(objects=[_obj("u", "umbrella", "reported"), _obj("b", "wellies", "reported")])
    )
    assert done.done and done.subtasks == []


def test_progress_description_and_room_hints() -> None:
    memory = MemorySummary(
        objects=[
            _obj("u", "umbrella", "reported"),
            _obj("s", "rain boots", "rejected"),
            _obj("b", "rain boots"),
        ]
    )
    assert (
        describe_progress([UMBRELLA, BOOTS], memory)
        == "umbrella: reported 1/1; rain boots: 1 open candidate(s), 1 rejected"
    )
    plan = Plan(
        targets=[UMBRELLA], subtasks=[ExploreTask(prompts=["u"], for_targets=["Umbrella"], room_hint="hall")]
    )
    assert room_hints_of(plan) == {"umbrella": "hall"}
