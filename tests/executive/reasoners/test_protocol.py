"""Answer models of the Reasoner protocol and the protocol check."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from executive.plan import MemorySummary
from executive.reasoners.fake import ScriptedReasoner
from executive.reasoners.protocol import Candidate, Reasoner, RoomLabel, Verification


def test_verification_requires_scores_in_range_and_a_scored_choice() -> None:
    assert Verification(node_id="a", scores={"a": 0.9, "b": 0.1}).node_id == "a"
    assert Verification(node_id=None, scores={"a": 0.2}).node_id is None
    with pytest.raises(ValidationError, match=r"scores must lie in \[0, 1\]"):
        Verification(node_id="a", scores={"a": 1.5})
    with pytest.raises(ValidationError, match="chosen node_id 'c' has no score"):
        Verification(node_id="c", scores={"a": 0.5})


def test_verification_json_from_a_model_backend() -> None:
    answer = Verification.model_validate_json(
        '{"node_id": "b", "scores": {"a": 0.1, "b": 0.8}, "reason": "yellow"}'
    )
    assert answer.scores["b"] == 0.8
    with pytest.raises(ValidationError):
        Verification.model_validate_json('{"node_id": "b", "scores": {"b": "high"}}')


def test_candidate_and_room_label_are_strict() -> None:
    candidate = Candidate(node_id="n1", label="rain boots", caption="yellow rubber boots", confidence=0.7)
    assert candidate.neighbours == [] and candidate.image_path is None
    with pytest.raises(ValidationError):
        Candidate(node_id="n1", label="x", confidence=0.7, colour="red")  # type: ignore[call-arg]
    with pytest.raises(ValidationError):
        RoomLabel(label="")


def test_schemas_export() -> None:
    verification = Verification.model_json_schema()
    assert set(verification["required"]) == {"node_id", "scores"}
    assert RoomLabel.model_json_schema()["properties"]["label"]["minLength"] == 1


def test_protocol_is_runtime_checkable() -> None:
    assert isinstance(ScriptedReasoner(), Reasoner)

    class HalfReasoner:
        def decompose(self, instruction: str, memory: MemorySummary) -> None: ...

    assert not isinstance(HalfReasoner(), Reasoner)
