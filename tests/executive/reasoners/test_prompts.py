"""Prompt text, tightened answer schemas, image data URLs and the tolerant answer parser."""

from __future__ import annotations

import base64
import json
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.plan import (
    ExploreTask,
    GoToTask,
    MemoryObject,
    MemoryRoom,
    MemorySummary,
    Plan,
    SubtaskEvent,
    Target,
)
from executive.reasoners import prompts
from executive.reasoners.prompts import AnswerParseError, PromptParams
from executive.reasoners.protocol import Candidate, ReasonerError, RoomLabel, Verification

PARAMS = PromptParams()
BOOTS = MemoryObject(
    node_id="boots_1",
    label="rain boots",
    caption="yellow rubber boots",
    confidence=0.82,
    target="rain boots",
    room="r1",
    position=[2.0, 3.5],
    best_view_pose=[1.0, 3.0, 0.5],
)
SNEAKERS = MemoryObject(
    node_id="shoe_2", label="sneakers", confidence=0.95, status="rejected", position=[5.0, 1.0]
)
UMBRELLA = MemoryObject(
    node_id="umb_3", label="umbrella", confidence=0.4, status="verified", position=[0.0, 0.0]
)
MEMORY = MemorySummary(
    objects=[SNEAKERS, BOOTS, UMBRELLA],
    rooms=[MemoryRoom(room_id="r1", label="hallway")],
    explored_fraction=0.25,
)
PLAN_JSON = {
    "targets": [{"name": "rain boots", "need": "rain", "prompts": ["rain boots"]}],
    "subtasks": [{"kind": "go_to", "target": "rain boots", "node_id": "boots_1", "pose": [1.0, 3.0, 0.5]}],
    "done": False,
    "reasoning": "boots seen",
}


def _schema_nodes(node: Any) -> list[dict[str, Any]]:
    found: list[dict[str, Any]] = []
    if isinstance(node, dict):
        found.append(node)
        for value in node.values():
            found.extend(_schema_nodes(value))
    elif isinstance(node, list):
        for value in node:
            found.extend(_schema_nodes(value))
    return found


# --- memory and prompt text -----------------------------------------------------------------------


def test_memory_lists_rooms_then_open_nodes_first_with_their_details() -> None:
    text = prompts.describe_memory(MEMORY, PARAMS)
    lines = text.splitlines()
    assert lines[0] == "Memory: 25% of the map explored."
    assert lines[1] == "Rooms: r1 (hallway)"
    assert lines[3] == (
        "- boots_1: 'rain boots' (conf 0.82, candidate for rain boots, room r1 hallway, at (2.0, 3.5), "
        "view (1.0, 3.0, 0.50), caption 'yellow rubber boots')"
    )
    # Open nodes by confidence, then the rejected one although it is the most confident.
    assert [line.split(":")[0] for line in lines[3:]] == ["- boots_1", "- umb_3", "- shoe_2"]


def test_memory_text_is_cut_at_max_objects_and_says_so() -> None:
    text = prompts.describe_memory(MEMORY, PromptParams(max_objects=1))
    assert "umb_3" not in text and "shoe_2" not in text
    assert text.endswith("(2 more low-confidence or closed nodes not shown)")
    assert prompts.describe_memory(MemorySummary(), PARAMS).endswith("Objects: none seen yet.")


def test_planner_system_message_names_every_field_of_the_plan_model() -> None:
    system = prompts.planner_system_text()
    for model in (Plan, Target, ExploreTask, GoToTask):
        for name in model.model_fields:
            assert f'"{name}"' in system, f"{model.__name__}.{name} is not described"


def test_decompose_prompt_holds_instruction_and_memory_and_reask_quotes_answer_and_error() -> None:
    first = prompts.decompose_prompt("Find my boots.", MEMORY, PARAMS)
    assert first.task == "decompose" and first.schema_name == "plan"
    assert first.user.startswith("Instruction: Find my boots.")
    assert "boots_1: 'rain boots'" in first.user
    assert "rejected" not in first.user.split("Objects")[0]
    again = prompts.decompose_prompt(
        "Find my boots.",
        MEMORY,
        PromptParams(max_echo_chars=10),
        feedback="targets: Field required",
        previous_answer='{"subtasks": []} and more text',
    )
    assert 'Your previous answer was:\n{"subtasks ...(cut)' in again.user
    assert "It was rejected: targets: Field required" in again.user
    assert prompts.SCHEMA_MARKER not in again.system


def test_replan_prompt_describes_plan_and_event() -> None:
    plan = Plan.model_validate(PLAN_JSON)
    event = SubtaskEvent(subtask=plan.subtasks[0], outcome="failed", reason="no path")
    prompt = prompts.replan_prompt("Find my boots.", plan, MEMORY, event, PARAMS)
    assert "Event: go_to boots_1 for rain boots failed: no path" in prompt.user
    current = prompt.user.split("Current plan: ", 1)[1].split("\n", 1)[0]
    assert json.loads(current)["subtasks"][0]["node_id"] == "boots_1"
    assert "reasoning" not in json.loads(current)
    explore = SubtaskEvent(
        subtask=ExploreTask(prompts=["u"], for_targets=["umbrella", "boots"]), outcome="succeeded"
    )
    assert prompts.describe_event(explore) == "explore for umbrella, boots succeeded"


def test_full_schema_goes_into_the_system_message_only_when_asked() -> None:
    prompt = prompts.label_room_prompt(["bed", " ", "wardrobe"], PromptParams(include_json_schema=True))
    assert "Objects in the room: bed, wardrobe" in prompt.user
    pasted = json.loads(prompt.system.split(prompts.SCHEMA_MARKER + "\n", 1)[1])
    assert pasted["required"] == ["label"] and "title" not in pasted
    assert prompts.with_json_schema(prompt.system, prompt.schema) == prompt.system  # idempotent


# --- tightened schemas ----------------------------------------------------------------------------


def test_plan_schema_bounds_every_string_and_list() -> None:
    params = PromptParams(max_targets=3, max_subtasks=5, max_list_items=2, max_text_chars=30)
    schema = prompts.plan_schema(MEMORY, params)
    assert schema["properties"]["targets"]["maxItems"] == 3
    assert schema["properties"]["subtasks"]["maxItems"] == 5
    for node in _schema_nodes(schema):
        if node.get("type") == "string" and "const" not in node:
            assert "maxLength" in node or "enum" in node, node
        if node.get("type") == "array":
            assert node["maxItems"] <= 5, node
    assert schema["$defs"]["Target"]["properties"]["prompts"]["maxItems"] == 2
    assert schema["$defs"]["GoToTask"]["properties"]["pose"]["anyOf"][0]["maxItems"] == 3
    assert schema["$defs"]["ExploreTask"]["required"] == ["kind", "prompts", "for_targets"]


def test_go_to_may_only_name_open_nodes_and_vanishes_without_them() -> None:
    schema = prompts.plan_schema(MEMORY, PARAMS)
    assert schema["$defs"]["GoToTask"]["properties"]["node_id"]["enum"] == ["boots_1", "umb_3"]
    items = schema["properties"]["subtasks"]["items"]
    assert items == {"anyOf": [{"$ref": "#/$defs/ExploreTask"}, {"$ref": "#/$defs/GoToTask"}]}
    closed = MemorySummary(objects=[SNEAKERS])
    explore_only = prompts.plan_schema(closed, PARAMS)
    assert explore_only["properties"]["subtasks"]["items"] == {"$ref": "#/$defs/ExploreTask"}
    assert "GoToTask" not in explore_only["$defs"]
    # The source model's schema is not mutated by tightening.
    assert "maxLength" not in Plan.model_json_schema()["$defs"]["Target"]["properties"]["name"]


def test_verification_schema_scores_exactly_the_candidates() -> None:
    candidates = [
        Candidate(node_id="a", label="boot", confidence=0.5),
        Candidate(node_id="b", label="shoe", confidence=0.4),
    ]
    schema = prompts.verification_schema(candidates, PARAMS)
    assert schema["properties"]["node_id"]["anyOf"] == [{"enum": ["a", "b"]}, {"type": "null"}]
    scores = schema["properties"]["scores"]
    assert scores["required"] == ["a", "b"] and scores["additionalProperties"] is False
    assert scores["properties"]["a"] == {"type": "number", "minimum": 0.0, "maximum": 1.0}
    assert prompts.verification_schema([], PARAMS)["properties"]["node_id"] == {"type": "null"}


def test_llguidance_grammar_wraps_the_stripped_schema_with_a_compact_layout() -> None:
    schema = prompts.room_label_schema(PromptParams(max_text_chars=12))
    grammar = prompts.llguidance_grammar(schema)
    header, body = grammar.split("\nstart: %json ", 1)
    assert header == "%llguidance {}"
    embedded = json.loads(body)
    assert embedded["x-guidance"] == {
        "whitespace_flexible": False,
        "item_separator": ", ",
        "key_separator": ": ",
    }
    assert embedded["properties"]["label"] == {"minLength": 1, "maxLength": 12, "type": "string"}


# --- images ----------------------------------------------------------------------------------------


def test_image_data_url_round_trips_and_rejects_bad_files(tmp_path: Path) -> None:
    image = tmp_path / "view.PNG"
    image.write_bytes(b"\x89PNG fake pixels")
    url = prompts.image_data_url(image, max_bytes=100)
    assert url.startswith("data:image/png;base64,")
    assert base64.b64decode(url.split(",", 1)[1]) == b"\x89PNG fake pixels"
    with pytest.raises(ReasonerError, match="bytes > limit 4"):
        prompts.image_data_url(image, max_bytes=4)
    with pytest.raises(ReasonerError, match=r"view\.gif: unsupported type"):
        prompts.image_data_url(tmp_path / "view.gif", max_bytes=100)
    with pytest.raises(ReasonerError, match=r"missing\.jpg"):
        prompts.image_data_url(tmp_path / "missing.jpg", max_bytes=100)


def test_verify_prompt_attaches_images_after_their_node_ids(tmp_path: Path) -> None:
    target = Target(name="rain boots", prompts=["rain boots"], attributes=["yellow"], avoid=["sneakers"])
    candidates = [
        Candidate(
            node_id="a",
            label="boots",
            caption="yellow boots",
            confidence=0.7,
            neighbours=["door"],
            image_path=str(tmp_path / "a.png"),
        ),
        Candidate(node_id="b", label="sneakers", confidence=0.6),
    ]
    prompt = prompts.verify_prompt(target, candidates, PARAMS)
    assert "Target: 'yellow rain boots' (need: requested; count 1; not: sneakers)" in prompt.user
    assert "- a: 'boots' (conf 0.70, caption 'yellow boots', near door)" in prompt.user
    assert [image.node_id for image in prompt.images] == ["a"]
    messages = prompts.chat_messages(prompt, {"a": "data:image/png;base64,AAAA"})
    parts = messages[1]["content"]
    assert [part["type"] for part in parts] == ["text", "text", "image_url"]
    assert parts[1]["text"] == "Best view of a:" and parts[2]["image_url"]["url"].endswith("AAAA")
    assert prompts.chat_messages(prompt, {})[1]["content"] == prompt.user  # image not loadable: text only
    assert prompts.verify_prompt(target, candidates, PARAMS, with_images=False).images == ()


# --- answer parsing --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ('{"label": "kitchen"}', {"label": "kitchen"}),
        ('Sure! Here is the JSON:\n```json\n{"label": "kitchen"}\n```\nHope it helps.', {"label": "kitchen"}),
        ('<think>maybe {"label": "bath"}? no</think>\n{"label": "kitchen"}', {"label": "kitchen"}),
        ('Use {curly braces}. Answer: {"label": "a } in a string"}', {"label": "a } in a string"}),
        ('```\n{"label": "garage"}', {"label": "garage"}),  # fence never closed
    ],
)
def test_extract_json_finds_the_object_in_fences_prose_and_think_blocks(text: str, expected: Any) -> None:
    assert json.loads(prompts.extract_json(text)) == expected


def test_extract_json_explains_prose_and_truncation() -> None:
    with pytest.raises(ValueError, match=r"the answer is not JSON: 'You should look in the hallway\.'"):
        prompts.extract_json("You should look in the hallway.")
    with pytest.raises(ValueError, match="no complete JSON object"):
        prompts.extract_json('{"targets": [{"name": "umbrella", "prom')


@settings(max_examples=30, deadline=None)
@given(
    payload=st.dictionaries(
        st.text(max_size=8),
        st.recursive(
            st.none() | st.booleans() | st.integers() | st.text(max_size=10),
            lambda inner: (
                st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=5), inner, max_size=3)
            ),
            max_leaves=6,
        ),
        max_size=4,
    ),
    prose=st.sampled_from(["", "Here you go: ", "Answer (JSON):\n"]),
    fenced=st.booleans(),
)
def test_extract_json_recovers_any_object_wrapped_in_prose_or_a_fence(
    payload: dict[str, Any], prose: str, fenced: bool
) -> None:
    body = json.dumps(payload, indent=1)
    text = prose + (f"```json\n{body}\n```" if fenced else body) + "\nDone."
    assert json.loads(prompts.extract_json(text)) == payload


def test_parse_answer_validates_against_the_answer_model_with_field_paths() -> None:
    plan = prompts.parse_answer("```json\n" + json.dumps(PLAN_JSON) + "\n```", Plan)
    assert isinstance(plan.subtasks[0], GoToTask) and plan.subtasks[0].node_id == "boots_1"
    assert prompts.parse_answer('{"label": "attic"}', RoomLabel).label == "attic"
    wrong = '{"targets": [{"name": "umbrella", "prompts": "umbrella", "count": "two"}], "subtasks": []}'
    with pytest.raises(AnswerParseError) as caught:
        prompts.parse_answer(wrong, Plan)
    message = str(caught.value)
    assert message.startswith("the answer does not match the Plan schema: ")
    assert "targets.0.prompts: Input should be a valid array" in message
    assert "targets.0.count: Input should be a valid integer" in message
    assert caught.value.raw_answer == wrong
    with pytest.raises(AnswerParseError, match="not JSON"):
        prompts.parse_answer("kitchen", RoomLabel)
    with pytest.raises(AnswerParseError, match="Verification schema"):
        prompts.parse_answer('{"node_id": "x", "scores": {}}', Verification)
