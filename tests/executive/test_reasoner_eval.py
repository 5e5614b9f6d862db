"""The reasoner evaluation: set files, scoring rules, and the accuracy thresholds on both sets."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from executive import reasoner_eval
from executive.plan import ExploreTask, Plan, Target
from executive.reasoner_eval import (
    SETS,
    EvalCase,
    EvalSetError,
    ExpectedTarget,
    SetReport,
    evaluate,
    format_report,
    load_cases,
    score_case,
)
from executive.reasoners.embedded import EmbeddedReasoner
from executive.reasoners.knowledge import default_knowledge
from skills.embeddings import shared_embedder

# Measured with `python -m executive.reasoner_eval`: seen 49/49 = 1.000, unseen 13/21 = 0.619.
UNSEEN_MEASURED = 13 / 21
MARGIN = 0.05


def _plan(*targets: Target, room_hint: str | None = None) -> Plan:
    names = [target.name for target in targets]
    return Plan(
        targets=list(targets), subtasks=[ExploreTask(prompts=names, for_targets=names, room_hint=room_hint)]
    )


def test_the_sets_are_big_enough_and_well_formed() -> None:
    seen, unseen = load_cases(SETS["seen"]), load_cases(SETS["unseen"])
    assert len(seen) >= 40
    assert len(unseen) >= 15
    assert {case.kind for case in seen} == set(reasoner_eval.KINDS)
    assert not {case.instruction for case in seen} & {case.instruction for case in unseen}


@pytest.mark.parametrize("name", ["dev2", "dev3", "dev4", "dev5", "blind2"])
def test_the_later_sets_load_and_name_vocabulary_objects(name: str) -> None:
    cases = load_cases(SETS[name])
    assert len(cases) >= 30
    kinds = {case.kind for case in cases}
    assert kinds <= set(reasoner_eval.KINDS) and len(kinds) >= 5  # dev5 leaves implicit needs out
    vocabulary = default_knowledge().vocabulary
    rooms = {room.name for room in default_knowledge().rooms}
    for case in cases:
        for target in case.targets:
            assert vocabulary.lookup(target.name) == target.name, f"{case.instruction}: {target.name}"
            assert target.count >= 1
        assert case.room_hint is None or case.room_hint in rooms
    assert len({case.instruction for case in cases}) == len(cases)


def test_a_malformed_set_names_the_entry(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("instructions:\n  - {instruction: find it, kind: magic, targets: [x]}\n")
    with pytest.raises(EvalSetError, match=r"bad.yaml: instructions\[0\].kind"):
        load_cases(path)
    path.write_text("instructions:\n  - {instruction: find it, kind: implicit, targets: [{label: x}]}\n")
    with pytest.raises(EvalSetError, match="a target is a name or"):
        load_cases(path)


def test_scoring_canonicalises_synonyms_and_checks_attributes_and_counts() -> None:
    vocabulary = default_knowledge().vocabulary
    case = EvalCase(
        "x",
        "description",
        (
            ExpectedTarget("rain jacket"),
            ExpectedTarget("trash bin", ("tall", "white")),
            ExpectedTarget("mug", (), 2),
        ),
        "kitchen",
    )
    good = _plan(
        Target(name="raincoat", prompts=["raincoat"]),
        Target(name="garbage can", prompts=["garbage can"], attributes=["Tall", "white", "metal"]),
        Target(name="mugs", prompts=["mug"], count=2),
        room_hint="kitchen",
    )
    result = score_case(case, good, vocabulary, 3.0)
    assert result.correct and result.true_positives == 3
    assert result.room_hint_predicted == "kitchen"
    bad = _plan(
        Target(name="rain jacket", prompts=["x"]),
        Target(name="trash bin", prompts=["x"], attributes=["white"]),
        Target(name="mug", prompts=["x"]),
        Target(name="umbrella", prompts=["x"]),
    )
    problems = score_case(case, bad, vocabulary, 3.0).problems
    assert problems == [
        "extra ['umbrella']",
        "trash bin: attributes ['tall'] lost (have ['white'])",
        "mug: count 1 != 2",
    ]


def test_report_metrics_by_hand() -> None:
    vocabulary = default_knowledge().vocabulary
    cases = [
        EvalCase("a", "implicit", (ExpectedTarget("umbrella"),)),
        EvalCase("b", "count", (ExpectedTarget("mug"),)),
    ]
    report = SetReport("hand")
    report.results.append(
        score_case(cases[0], _plan(Target(name="umbrella", prompts=["u"])), vocabulary, 10.0)
    )
    wrong = _plan(Target(name="cup", prompts=["c"]), Target(name="mug", prompts=["m"]))
    report.results.append(score_case(cases[1], wrong, vocabulary, 30.0))
    assert report.accuracy == 0.5
    assert report.f1() == pytest.approx({"precision": 2 / 3, "recall": 1.0, "f1": 0.8})
    assert report.per_kind() == {"implicit": {"n": 1, "accuracy": 1.0}, "count": {"n": 1, "accuracy": 0.0}}
    assert report.latency_ms()["median"] == 20.0
    assert "extra ['cup']" in format_report(report)
    hidden = format_report(report, show_failures=False)
    assert "extra ['cup']" not in hidden and "failures: 1 (held-out set: not printed)" in hidden


@pytest.fixture(scope="module")
def reports() -> dict[str, SetReport]:
    return reasoner_eval.run(["seen", "unseen"], EmbeddedReasoner(embedder=shared_embedder()))


def test_seen_accuracy_is_at_least_90_percent(reports: dict[str, SetReport]) -> None:
    assert reports["seen"].accuracy >= 0.9, format_report(reports["seen"])


def test_unseen_accuracy_holds_what_was_measured(reports: dict[str, SetReport]) -> None:
    assert reports["unseen"].accuracy >= UNSEEN_MEASURED - MARGIN, format_report(reports["unseen"])


def test_room_hints_are_found(reports: dict[str, SetReport]) -> None:
    assert reports["seen"].room_hint_accuracy() == 1.0


def test_the_command_prints_both_sets_and_writes_json(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "eval.json"
    assert reasoner_eval.main(["--set", "seen", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "[seen] target-set accuracy" in printed and "decomposition latency" in printed
    data = json.loads(out.read_text())
    assert data["seen"]["n"] >= 40 and 0.0 <= data["seen"]["accuracy"] <= 1.0


class _FailingReasoner:
    """Raises on every instruction, naming it in the error (as the embedded reasoner does)."""

    def decompose(self, instruction: str, memory: object, *, feedback: str | None = None) -> Plan:
        raise ValueError(f"no target found in instruction {instruction!r}")


@pytest.mark.parametrize(("set_name", "shown"), [("dev2", True), ("blind2", False)])
def test_a_failing_reasoner_is_scored_and_a_held_out_instruction_never_logged(
    caplog: pytest.LogCaptureFixture, set_name: str, shown: bool
) -> None:
    case = EvalCase("bring the secret thing", "implicit", (ExpectedTarget("umbrella"),))
    with caplog.at_level("WARNING"):
        report = evaluate(_FailingReasoner(), [case], set_name, default_knowledge().vocabulary)  # type: ignore[arg-type]
    assert report.accuracy == 0.0 and not report.results[0].correct
    assert ("secret thing" in caplog.text) is shown
    assert "decompose failed" in caplog.text


class _ScriptedClock:
    """``time.perf_counter`` stand-in that a fake reasoner advances by scripted durations."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


class _CachedReasoner:
    """Decomposes into an umbrella; each call takes the next scripted duration and fills its cache."""

    def __init__(self, clock: _ScriptedClock, durations_s: list[float]) -> None:
        self.clock = clock
        self.durations_s = durations_s
        self.cache: dict[str, str] = {}
        self.restored: list[dict[str, str]] = []
        self.cache_seen: list[dict[str, str]] = []

    def decompose(self, instruction: str, memory: object, *, feedback: str | None = None) -> Plan:
        self.cache_seen.append(dict(self.cache))
        self.clock.now += self.durations_s.pop(0)
        self.cache[instruction] = "vector"
        return _plan(Target(name="umbrella", need="rain", prompts=["umbrella"]))

    def text_cache_state(self) -> dict[str, str]:
        return dict(self.cache)

    def restore_text_cache(self, state: dict[str, str]) -> None:
        self.restored.append(state)
        self.cache = dict(state)


def test_repeated_timing_starts_each_run_from_the_same_cache_and_keeps_the_fastest(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    clock = _ScriptedClock()
    monkeypatch.setattr(reasoner_eval.time, "perf_counter", clock)
    reasoner = _CachedReasoner(clock, [0.030, 0.010, 0.020])
    case = EvalCase("find an umbrella", "implicit", (ExpectedTarget("umbrella"),))
    report = evaluate(reasoner, [case], "dev2", default_knowledge().vocabulary, 3, reasoner)  # type: ignore[arg-type]
    assert report.results[0].correct
    assert report.results[0].latency_ms == pytest.approx(10.0)
    # Every run saw the cache as it was before the first: the same work three times.
    assert reasoner.cache_seen == [{}, {}, {}] and reasoner.restored == [{}, {}]
    with pytest.raises(ValueError, match="repeat"):
        evaluate(reasoner, [case], "dev2", default_knowledge().vocabulary, 0, reasoner)  # type: ignore[arg-type]


def test_an_embedder_cache_copy_puts_the_texts_back() -> None:
    embedder = shared_embedder()
    state = embedder.text_cache_state()
    embedder.embed(["a text embedded after the copy was taken"])
    assert "a text embedded after the copy was taken" in embedder.text_cache_state()
    embedder.restore_text_cache(state)
    assert "a text embedded after the copy was taken" not in embedder.text_cache_state()
