"""Prompts, answer schemas and answer parsing shared by the model backends (OpenAI-compatible, llama.cpp).

A call to a model backend is one chat exchange: a system message that states the robot's task
and the answer format, a user message with the instruction, the memory summary (scene-graph
objects and rooms) and, on a re-ask, the previous answer and why it was rejected; for
``verify`` also the candidates' best-view images. The model answers one JSON object.

Each prompt carries the JSON schema of its answer, *tightened* for constrained decoding: every
string and list is length-bounded (so a small model cannot loop until ``max_tokens`` and
truncate its JSON), ``go_to`` may only name open object nodes of the memory (an enum; no
``go_to`` at all when there is none), and a verification must score exactly the candidates. An
answer valid against the tightened schema is valid against the plain answer model; the answer
model (``Plan``, ``Verification``, ``RoomLabel``) stays the authority: ``parse_answer`` validates
with it.

``parse_answer`` is tolerant of servers without structured output: it drops ``<think>`` blocks,
takes the JSON inside a code fence, skips leading and trailing prose.

Frames and units: positions and poses in the memory text are map frame, metres; yaw radians.
"""

from __future__ import annotations

import base64
import copy
import json
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import pydantic

from executive.plan import MemoryObject, MemorySummary, Plan, PlanModel, SubtaskEvent, Target
from executive.reasoners.protocol import Candidate, ReasonerError, RoomLabel

AnswerT = TypeVar("AnswerT", bound=PlanModel)

OPEN_STATUSES = ("candidate", "verified")
"""Object statuses a ``go_to`` may name (rejected and reported nodes are closed)."""

IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".webp": "image/webp"}
"""Best-view image file suffixes that can be sent, and their MIME types."""


@dataclass(frozen=True)
class PromptParams:
    """How much of the memory a prompt shows, and the bounds of the answer schema.

    Attributes:
        max_objects: object nodes listed in a prompt (count); open nodes first, then by confidence.
        max_targets: targets a plan may have (count).
        max_subtasks: subtasks a plan may have (count).
        max_list_items: items per list inside a target or subtask: prompts, attributes, look-alikes,
            ``for_targets`` (count).
        max_text_chars: length of names, prompts, attributes, needs, room hints (characters).
        max_reasoning_chars: length of ``reasoning`` / ``reason`` (characters).
        max_echo_chars: length of the previous answer quoted back on a re-ask (characters).
        include_json_schema: also paste the full answer JSON schema into the system message; the
            backends force it on when the server does not enforce the schema itself (bool).
    """

    max_objects: int = 40
    max_targets: int = 8
    max_subtasks: int = 8
    max_list_items: int = 4
    max_text_chars: int = 64
    max_reasoning_chars: int = 240
    max_echo_chars: int = 800
    include_json_schema: bool = False


@dataclass(frozen=True)
class PromptImage:
    """A best-view image to attach to a prompt: the candidate's node id and the image file."""

    node_id: str
    path: Path


@dataclass(frozen=True)
class ChatPrompt:
    """One chat exchange to send to a model.

    Attributes:
        task: decompose | replan | verify | label_room.
        system: the system message.
        user: the user message (text part).
        schema_name: name of the answer schema (``"plan"``, ``"verification"``, ``"room_label"``).
        schema: the tightened answer JSON schema (for ``response_format``).
        images: best-view images to attach after the text, in order.
    """

    task: str
    system: str
    user: str
    schema_name: str
    schema: dict[str, Any]
    images: tuple[PromptImage, ...] = ()


class AnswerParseError(ReasonerError):
    """A model answer is not JSON, or not valid against its answer model.

    Attributes:
        raw_answer: the model's text, as received.
    """

    def __init__(self, message: str, raw_answer: str) -> None:
        super().__init__(message)
        self.raw_answer = raw_answer


# --- system messages -----------------------------------------------------------------------------

_PLANNER_SYSTEM = """\
You are the task planner of a mobile robot that searches a building for objects and reports them.
Turn the operator's instruction into target objects and subtasks. Answer with ONE JSON object, no prose.
Answer format (a plan):
- "targets": list of {"name", "need", "prompts", "attributes", "avoid", "count"}. name: the concrete
  object to find ("rain jacket"); need: the context that implies it ("rain") or "requested";
  prompts: short detector phrases, most specific first; attributes: words that tell it from
  look-alikes ("waterproof"); avoid: look-alikes not to report ("sneakers"); count: how many (1).
- "subtasks": ordered list, the first runs now. Either {"kind": "explore", "prompts": [...],
  "for_targets": [target names], "room_hint": a room type or null}, or {"kind": "go_to", "target":
  a target name, "node_id": an open object node id from the memory, "pose": its view pose [x, y, yaw]
  or null}.
- "done": true only when every target is reported; then "subtasks" is empty.
- "reasoning": one short sentence.
Rules: infer what an abstract instruction implies (rain -> umbrella, rain jacket, rain boots);
go_to only candidate or verified nodes listed in the memory; every subtask names targets of the plan;
explore for targets that have no open node yet.
Example: {"targets": [{"name": "umbrella", "need": "rain", "prompts": ["umbrella"]}],
"subtasks": [{"kind": "explore", "prompts": ["umbrella"], "for_targets": ["umbrella"],
"room_hint": "hallway"}], "done": false, "reasoning": "rain calls for an umbrella"}"""

_VERIFY_SYSTEM = """\
You verify which candidate object, if any, is the target the robot must report.
Judge each candidate's label, best-view caption, image and neighbours against the target's name,
attributes and look-alikes to avoid. Answer with ONE JSON object, no prose:
{"node_id": the matching candidate's node id or null, "scores": {node id: match score 0..1 for
every candidate}, "reason": one short sentence}."""

_ROOM_SYSTEM = """\
You name the type of a room from the objects seen inside it (kitchen, bedroom, bathroom, office,
living room, garage, hallway, ...). Answer with ONE JSON object, no prose: {"label": "<room type>"}."""


def planner_system_text() -> str:
    """The system message of ``decompose`` and ``replan`` (without the JSON schema)."""
    return _PLANNER_SYSTEM


# --- prompts -------------------------------------------------------------------------------------


def decompose_prompt(
    instruction: str,
    memory: MemorySummary,
    params: PromptParams,
    *,
    feedback: str | None = None,
    previous_answer: str | None = None,
) -> ChatPrompt:
    """The prompt that asks for a first plan.

    Args:
        instruction: the operator's instruction.
        memory: the memory summary.
        params: prompt sizes and schema bounds.
        feedback: why the previous answer was rejected (a re-ask), or None.
        previous_answer: the previous raw answer, quoted back on a re-ask.
    """
    schema = plan_schema(memory, params)
    parts = [f"Instruction: {instruction.strip()}", describe_memory(memory, params)]
    parts.extend(_reask_parts(feedback, previous_answer, params))
    parts.append("Answer with the plan as JSON.")
    system = _system(_PLANNER_SYSTEM, schema, params)
    return ChatPrompt("decompose", system, "\n\n".join(parts), "plan", schema)


def replan_prompt(
    instruction: str,
    plan: Plan,
    memory: MemorySummary,
    event: SubtaskEvent,
    params: PromptParams,
    *,
    feedback: str | None = None,
    previous_answer: str | None = None,
) -> ChatPrompt:
    """The prompt that asks for the next plan after ``event`` on the updated memory."""
    schema = plan_schema(memory, params)
    current = plan.model_dump(mode="json", exclude={"reasoning"})
    parts = [
        f"Instruction: {instruction.strip()}",
        f"Current plan: {json.dumps(current, separators=(',', ':'))}",
        f"Event: {describe_event(event)}",
        describe_memory(memory, params),
        "Make the next plan: keep every target that is not reported yet, drop reported ones, go_to open "
        "nodes of unsatisfied targets, explore again for targets whose nodes were rejected.",
    ]
    parts.extend(_reask_parts(feedback, previous_answer, params))
    parts.append("Answer with the plan as JSON.")
    system = _system(_PLANNER_SYSTEM, schema, params)
    return ChatPrompt("replan", system, "\n\n".join(parts), "plan", schema)


def verify_prompt(
    target: Target, candidates: Sequence[Candidate], params: PromptParams, *, with_images: bool = True
) -> ChatPrompt:
    """The prompt that asks which candidate is ``target``; images of candidates that have one.

    Args:
        target: the target to verify.
        candidates: the symbolic filter's top-k.
        params: prompt sizes and schema bounds.
        with_images: attach the candidates' best-view image files (text-only models: False).
    """
    schema = verification_schema(candidates, params)
    lines = [f"Target: {describe_target(target)}", "Candidates:"]
    lines.extend(f"- {describe_candidate(candidate)}" for candidate in candidates)
    images: tuple[PromptImage, ...] = ()
    if with_images:
        images = tuple(PromptImage(c.node_id, Path(c.image_path)) for c in candidates if c.image_path)
        if images:
            lines.append("Best-view images follow, each after its node id.")
    lines.append("Answer with the verification as JSON.")
    return ChatPrompt(
        "verify", _system(_VERIFY_SYSTEM, schema, params), "\n".join(lines), "verification", schema, images
    )


def label_room_prompt(object_labels: Sequence[str], params: PromptParams) -> ChatPrompt:
    """The prompt that asks for a room type given the labels of the objects inside the room."""
    schema = room_label_schema(params)
    labels = ", ".join(label.strip() for label in object_labels if label.strip()) or "(none)"
    user = f"Objects in the room: {labels}\n\nAnswer with the room label as JSON."
    return ChatPrompt("label_room", _system(_ROOM_SYSTEM, schema, params), user, "room_label", schema)


def _system(text: str, schema: dict[str, Any], params: PromptParams) -> str:
    return with_json_schema(text, schema) if params.include_json_schema else text


SCHEMA_MARKER = "The answer must validate against this JSON schema:"
"""Starts the schema paragraph ``with_json_schema`` appends to a system message."""


def with_json_schema(system: str, schema: dict[str, Any]) -> str:
    """``system`` followed by the compact answer schema (for servers that do not enforce it)."""
    if SCHEMA_MARKER in system:
        return system
    compact = json.dumps(strip_annotations(schema), separators=(",", ":"))
    return f"{system}\n{SCHEMA_MARKER}\n{compact}"


def _reask_parts(feedback: str | None, previous_answer: str | None, params: PromptParams) -> list[str]:
    if feedback is None:
        return []
    parts = []
    if previous_answer is not None:
        echo = previous_answer.strip()
        if len(echo) > params.max_echo_chars:
            echo = echo[: params.max_echo_chars] + " ...(cut)"
        parts.append(f"Your previous answer was:\n{echo}")
    parts.append(f"It was rejected: {feedback}\nFix exactly these problems.")
    return parts


# --- memory and argument descriptions --------------------------------------------------------------


def describe_memory(memory: MemorySummary, params: PromptParams) -> str:
    """The memory summary as compact text: rooms, then object nodes (open ones first).

    One line per object: ``- id: "label" (conf 0.82, candidate for rain boots, room r1 kitchen,
    at (2.0, 3.5), view (1.0, 3.0, 0.50), caption "...")``.
    """
    rooms = {room.room_id: room.label for room in memory.rooms}
    lines = [f"Memory: {memory.explored_fraction:.0%} of the map explored."]
    if rooms:
        lines.append("Rooms: " + ", ".join(f"{room_id} ({label})" for room_id, label in rooms.items()))
    objects = sorted(memory.objects, key=lambda obj: (obj.status not in OPEN_STATUSES, -obj.confidence))
    if not objects:
        lines.append("Objects: none seen yet.")
        return "\n".join(lines)
    lines.append("Objects (node id: label, details):")
    shown = objects[: params.max_objects]
    lines.extend(f"- {_describe_object(obj, rooms)}" for obj in shown)
    if len(objects) > len(shown):
        lines.append(f"({len(objects) - len(shown)} more low-confidence or closed nodes not shown)")
    return "\n".join(lines)


def _describe_object(obj: MemoryObject, rooms: Mapping[str, str]) -> str:
    details = [f"conf {obj.confidence:.2f}", obj.status + (f" for {obj.target}" if obj.target else "")]
    if obj.room is not None:
        details.append(f"room {obj.room} {rooms.get(obj.room, '')}".rstrip())
    details.append(f"at ({obj.position[0]:.1f}, {obj.position[1]:.1f})")
    if obj.best_view_pose is not None:
        x, y, yaw = obj.best_view_pose
        details.append(f"view ({x:.1f}, {y:.1f}, {yaw:.2f})")
    if obj.caption:
        details.append(f"caption {obj.caption!r}")
    return f"{obj.node_id}: {obj.label!r} ({', '.join(details)})"


def describe_event(event: SubtaskEvent) -> str:
    """``go_to boots_1 for rain boots failed: no path`` / ``explore for umbrella succeeded``."""
    subtask = event.subtask
    if subtask.kind == "go_to":
        what = f"go_to {subtask.node_id} for {subtask.target}"
    else:
        what = f"explore for {', '.join(subtask.for_targets)}"
    return f"{what} {event.outcome}" + (f": {event.reason}" if event.reason else "")


def describe_target(target: Target) -> str:
    """``"tall white trash bin" (need: requested; count 1; not: ...)``."""
    details = [f"need: {target.need}", f"count {target.count}"]
    if target.avoid:
        details.append("not: " + ", ".join(target.avoid))
    return f"{target.description!r} ({'; '.join(details)})"


def describe_candidate(candidate: Candidate) -> str:
    """One candidate line: id, label, confidence, caption, neighbours."""
    details = [f"conf {candidate.confidence:.2f}"]
    if candidate.caption:
        details.append(f"caption {candidate.caption!r}")
    if candidate.neighbours:
        details.append("near " + ", ".join(candidate.neighbours))
    return f"{candidate.node_id}: {candidate.label!r} ({', '.join(details)})"


# --- answer schemas --------------------------------------------------------------------------------


def open_node_ids(memory: MemorySummary) -> list[str]:
    """Node ids a ``go_to`` may name: candidate or verified nodes, in memory order."""
    return [obj.node_id for obj in memory.objects if obj.status in OPEN_STATUSES]


def plan_schema(memory: MemorySummary, params: PromptParams) -> dict[str, Any]:
    """``Plan``'s JSON schema tightened for constrained decoding over ``memory``.

    Bounds every string and list (``params``), makes the ``kind`` tag required, restricts
    ``go_to.node_id`` to the open nodes and drops ``go_to`` when there is none; subtask variants
    are an ``anyOf`` (grammar engines support it more widely than ``oneOf``).
    """
    schema = Plan.model_json_schema()
    defs = schema["$defs"]
    _bound(schema, params)
    schema["properties"]["targets"]["maxItems"] = params.max_targets
    schema["properties"]["subtasks"]["maxItems"] = params.max_subtasks
    schema["properties"]["reasoning"]["maxLength"] = params.max_reasoning_chars
    for name in ("ExploreTask", "GoToTask"):
        defs[name]["required"] = ["kind", *defs[name]["required"]]
    node_ids = open_node_ids(memory)
    items = schema["properties"]["subtasks"]["items"]
    if node_ids:
        node_id = defs["GoToTask"]["properties"]["node_id"]
        node_id.pop("maxLength", None)
        node_id["enum"] = node_ids
        # ``discriminator`` is an OpenAPI keyword, not JSON Schema; grammar compilers may reject it.
        items.pop("discriminator", None)
        # The ``kind`` constants make the variants disjoint, so anyOf means oneOf here, and
        # LLGuidance compiles anyOf but not oneOf (a grammar that fails to compile is ignored).
        items["anyOf"] = items.pop("oneOf")
    else:
        del defs["GoToTask"]
        schema["properties"]["subtasks"]["items"] = {"$ref": "#/$defs/ExploreTask"}
    return schema


def verification_schema(candidates: Sequence[Candidate], params: PromptParams) -> dict[str, Any]:
    """``Verification``'s JSON schema: ``node_id`` one of the candidates or null, a score for each."""
    ids = [candidate.node_id for candidate in candidates]
    score = {"type": "number", "minimum": 0.0, "maximum": 1.0}
    node_id: dict[str, Any] = {"anyOf": [{"enum": ids}, {"type": "null"}]} if ids else {"type": "null"}
    return {
        "title": "Verification",
        "type": "object",
        "properties": {
            "node_id": node_id,
            "scores": {
                "type": "object",
                "properties": {node: dict(score) for node in ids},
                "required": ids,
                "additionalProperties": False,
            },
            "reason": {"type": "string", "maxLength": params.max_reasoning_chars},
        },
        "required": ["node_id", "scores", "reason"],
        "additionalProperties": False,
    }


def room_label_schema(params: PromptParams) -> dict[str, Any]:
    """``RoomLabel``'s JSON schema with a bounded label."""
    schema = RoomLabel.model_json_schema()
    schema["properties"]["label"]["maxLength"] = params.max_text_chars
    return schema


def _bound(node: Any, params: PromptParams) -> None:
    """Bound every string and array of a schema in place (existing bounds are kept)."""
    for sub in _schema_nodes(node):
        if sub.get("type") == "string" and "const" not in sub:
            sub.setdefault("maxLength", params.max_text_chars)
        elif sub.get("type") == "array":
            sub.setdefault("maxItems", params.max_list_items)


def _schema_nodes(node: Any) -> Iterator[dict[str, Any]]:
    if isinstance(node, dict):
        yield node
        for value in node.values():
            yield from _schema_nodes(value)
    elif isinstance(node, list):
        for value in node:
            yield from _schema_nodes(value)


def strip_annotations(schema: dict[str, Any]) -> dict[str, Any]:
    """A copy of ``schema`` without ``title`` / ``description`` (they cost prompt tokens, not validity)."""
    stripped = copy.deepcopy(schema)
    for node in _schema_nodes(stripped):
        for key in ("title", "description"):
            # A property may itself be called "title"/"description"; only drop string annotations.
            if isinstance(node.get(key), str):
                del node[key]
    return stripped


def llguidance_grammar(schema: dict[str, Any]) -> str:
    """An LLGuidance grammar for ``schema`` that also fixes the JSON layout (llama.cpp's ``grammar``).

    The answer is the same JSON, written on one line with ``", "`` / ``": "`` separators: small
    models otherwise spend about half their tokens on indentation.
    """
    layout = {"whitespace_flexible": False, "item_separator": ", ", "key_separator": ": "}
    compact = json.dumps({**strip_annotations(schema), "x-guidance": layout}, separators=(",", ":"))
    return "%llguidance {}\nstart: %json " + compact


# --- images ----------------------------------------------------------------------------------------


def image_data_url(path: Path, max_bytes: int) -> str:
    """The image file as a base64 ``data:`` URL (what OpenAI-compatible vision servers accept).

    Raises:
        ReasonerError: the file is missing, unreadable, of an unknown type or over ``max_bytes``.
    """
    mime = IMAGE_TYPES.get(path.suffix.lower())
    if mime is None:
        expected = ", ".join(sorted(IMAGE_TYPES))
        raise ReasonerError(f"best-view image {path}: unsupported type (expected {expected})")
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ReasonerError(f"best-view image {path}: {error.strerror or error}") from error
    if len(data) > max_bytes:
        raise ReasonerError(f"best-view image {path}: {len(data)} bytes > limit {max_bytes}")
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def chat_messages(prompt: ChatPrompt, image_urls: Mapping[str, str]) -> list[dict[str, Any]]:
    """OpenAI chat ``messages`` for ``prompt``; ``image_urls`` maps node ids to data URLs to attach."""
    user: str | list[dict[str, Any]] = prompt.user
    attached = [image for image in prompt.images if image.node_id in image_urls]
    if attached:
        parts: list[dict[str, Any]] = [{"type": "text", "text": prompt.user}]
        for image in attached:
            parts.append({"type": "text", "text": f"Best view of {image.node_id}:"})
            parts.append({"type": "image_url", "image_url": {"url": image_urls[image.node_id]}})
        user = parts
    return [{"role": "system", "content": prompt.system}, {"role": "user", "content": user}]


# --- answer parsing ----------------------------------------------------------------------------------

_THINK = re.compile(r"<think>.*?(</think>|\Z)", re.DOTALL | re.IGNORECASE)
_FENCE = re.compile(r"```[a-zA-Z0-9_-]*\s*\n?(.*?)(```|\Z)", re.DOTALL)


def extract_json(text: str) -> str:
    """The JSON object inside a model answer: fenced or bare, after any prose or ``<think>`` block.

    Raises:
        ValueError: no JSON object could be found (the message says what the text looked like).
    """
    cleaned = _THINK.sub("", text).strip()
    candidates = [match.group(1) for match in _FENCE.finditer(cleaned)] + [cleaned]
    for candidate in candidates:
        start = candidate.find("{")
        while start != -1:
            end = _matching_brace(candidate, start)
            if end is None:
                break  # unbalanced from here on: truncated
            chunk = candidate[start : end + 1]
            try:
                json.loads(chunk)
            except json.JSONDecodeError:
                start = candidate.find("{", start + 1)
                continue
            return chunk
    excerpt = cleaned[:120] + ("..." if len(cleaned) > 120 else "")
    if "{" in cleaned:
        raise ValueError(f"the answer holds no complete JSON object (truncated or malformed?): {excerpt!r}")
    raise ValueError(f"the answer is not JSON: {excerpt!r}")


def _matching_brace(text: str, start: int) -> int | None:
    """Index of the ``}`` closing the ``{`` at ``start`` (strings respected), or None."""
    depth = 0
    in_string = False
    escaped = False
    for index in range(start, len(text)):
        char = text[index]
        if in_string:
            if escaped:
                escaped = False
            elif char == "\\":
                escaped = True
            elif char == '"':
                in_string = False
        elif char == '"':
            in_string = True
        elif char == "{":
            depth += 1
        elif char == "}":
            depth -= 1
            if depth == 0:
                return index
    return None


def parse_answer(text: str, model: type[AnswerT]) -> AnswerT:
    """Validate a model's answer text against ``model``.

    Raises:
        AnswerParseError: not JSON, or JSON that does not validate (the message lists each field
            error, so the planner can feed it back).
    """
    try:
        payload = extract_json(text)
    except ValueError as error:
        raise AnswerParseError(str(error), text) from error
    try:
        return model.model_validate_json(payload)
    except pydantic.ValidationError as error:
        problems = "; ".join(
            f"{'.'.join(str(part) for part in item['loc']) or '<root>'}: {item['msg']}"
            for item in error.errors()
        )
        message = f"the answer does not match the {model.__name__} schema: {problems}"
        raise AnswerParseError(message, text) from error
