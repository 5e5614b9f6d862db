"""ScriptedReasoner: answers, raised errors and callables from queues; calls are logged."""

from __future__ import annotations

import pytest

from executive.plan import ExploreTask, MemorySummary, Plan, SubtaskEvent, Target
from executive.reasoners.fake import ScriptedReasoner
from executive.reasoners.protocol import ReasonerError

PLAN = Plan(
    targets=[Target(name="umbrella", prompts=["umbrella"])],
    subtasks=[ExploreTask(prompts=["umbrella"], for_targets=["umbrella"])],
)


def test_answers_in_order_then_runs_dry() -> None:
    fake = ScriptedReasoner(
        decompose=[PLAN, ReasonerError("server down")], label_room=[lambda object_labels: "garage"]
    )
    assert fake.decompose("find an umbrella", MemorySummary()) == PLAN
    with pytest.raises(ReasonerError, match="server down"):
        fake.decompose("again", MemorySummary(), feedback="fix it")
    with pytest.raises(ReasonerError, match="no scripted answer left for decompose"):
        fake.decompose("and again", MemorySummary())
    assert fake.label_room(["car"]) == "garage"
    assert [(call.method, call.feedback) for call in fake.received] == [
        ("decompose", None),
        ("decompose", "fix it"),
        ("decompose", None),
        ("label_room", None),
    ]
    assert fake.remaining("label_room") == 0


def test_replan_receives_the_event() -> None:
    event = SubtaskEvent(subtask=PLAN.subtasks[0], outcome="succeeded")
    fake = ScriptedReasoner(replan=[lambda instruction, plan, memory, event: plan])
    assert fake.replan("x", PLAN, MemorySummary(), event) == PLAN
    assert fake.received[0].arguments["event"] == event
