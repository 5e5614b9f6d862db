"""The held-out suites check's scoring rules (pure; no embedder, no scenes)."""

from __future__ import annotations

from executive.plan import Target
from executive.reasoners.eval.suites_check import episode_correct, matches
from executive.reasoners.knowledge import default_knowledge


def _target(name: str, *attributes: str) -> Target:
    return Target(name=name, need="test", prompts=[name], attributes=list(attributes))


def test_matching_a_scene_label() -> None:
    vocabulary = default_knowledge().vocabulary
    assert matches(_target("raincoat"), "rain jacket", vocabulary)  # synonyms canonicalise
    assert matches(_target("thermos"), "red thermos", vocabulary)  # the label adds a scene modifier
    assert matches(_target("trash bin", "tall", "white"), "tall white trash bin", vocabulary)
    assert not matches(_target("trash bin", "short", "black"), "tall white trash bin", vocabulary)
    assert not matches(_target("jacket"), "rain boots", vocabulary)
    assert not matches(_target("jacket"), "rain jacket", vocabulary)  # a kind, not an instance


def test_an_episode_needs_every_label_and_nothing_else() -> None:
    vocabulary = default_knowledge().vocabulary
    labels = ["hammer", "measuring tape"]
    assert episode_correct([_target("tape measure"), _target("hammer")], labels, vocabulary)
    assert not episode_correct([_target("hammer")], labels, vocabulary)
    assert not episode_correct(
        [_target("hammer"), _target("measuring tape"), _target("wrench")], labels, vocabulary
    )
