"""Held-out check: target-set accuracy of the embedded reasoner's first plan on the benchmark suites.

``python -m executive.reasoners.eval.suites_check [--suite NAME ...] [--json FILE]``

The suites (``sim/tasks/*.yaml``) were written for the simulator, not for the reasoner; nothing in
the knowledge base, the vocabulary or the thresholds is tuned on them, and no test asserts this
number. It is reported only, next to ``python -m executive.reasoner_eval``.

Scoring (per episode, first plan on an empty memory):

- each ground-truth target (an object id or a label) is turned into the label of the scene
  object it names (``laptop_3`` -> ``laptop``);
- a predicted target *matches* a label when their canonical names (vocabulary synonyms,
  plurals) are equal, or when the label ends with the predicted name and the label's leading
  words only describe the instance, colour or size (``thermos`` matches ``red thermos``); a
  leading word that names a kind does not (``jacket`` does not match ``rain jacket``: the scene's
  leather jacket is a jacket too, and the robot reports it); a predicted colour or size word the
  label does not contain rules the match out (``short black trash bin`` does not match
  ``tall white trash bin``);
- an episode is **correct** when every label is matched by a different predicted target and no
  predicted target is left over. Accuracy = correct episodes / episodes.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

from executive.plan import MemorySummary, Target
from executive.reasoners.instruction import COLOURS
from executive.reasoners.knowledge import Vocabulary, default_knowledge
from executive.reasoners.protocol import Reasoner
from executive.reasoners.text import tokenize

_LOG = logging.getLogger(__name__)

SUITES = ("tiamat-indoor", "tiamat-outdoor", "real-world")
# Words that tell instances of one object class apart; a prediction may not contradict them.
_DISTINGUISHING = COLOURS | {"tall", "short", "small", "large", "big", "huge", "tiny", "thin", "long"}


@dataclass(frozen=True)
class EpisodeCheck:
    """One episode's outcome: expected labels, predicted names, correctness."""

    suite: str
    episode: str
    instruction: str
    expected: list[str]
    predicted: list[str]
    correct: bool


def _words(text: str, vocabulary: Vocabulary) -> list[str]:
    return vocabulary.canonical(text).split() if text.strip() else []


def matches(target: Target, label: str, vocabulary: Vocabulary) -> bool:
    """True when ``target`` names the scene label ``label`` (see the module docstring)."""
    name = vocabulary.canonical(target.name)
    wanted = vocabulary.canonical(label)
    if name == wanted:
        return True
    name_words, label_words = name.split(), wanted.split()
    tail = label_words[len(label_words) - len(name_words) :] if len(name_words) < len(label_words) else []
    if tail != name_words:
        return False
    if set(label_words[: len(label_words) - len(name_words)]) - _DISTINGUISHING:
        return False  # the label's extra words name a kind (rain jacket), not an instance
    stated = {word for attribute in target.attributes for word in tokenize(attribute)}
    return not ((stated & _DISTINGUISHING) - set(label_words))


def episode_correct(targets: list[Target], labels: list[str], vocabulary: Vocabulary) -> bool:
    """Every label matched by a distinct target, and no target left over (greedy, labels in order)."""
    if len(targets) != len(labels):
        return False
    free = list(targets)
    for label in labels:
        found = next((target for target in free if matches(target, label, vocabulary)), None)
        if found is None:
            return False
        free.remove(found)
    return True


def check_suite(suite_name: str, reasoner: Reasoner, vocabulary: Vocabulary) -> list[EpisodeCheck]:
    """Decompose every episode's instruction of ``suite_name`` and score it."""
    from sim.tasks import episode_scene, load_suite, objects_matching

    results = []
    for spec in load_suite(suite_name).episodes:
        scene = episode_scene(spec)
        labels = [objects_matching(scene, target)[0].label for target in spec.targets]
        try:
            targets = list(reasoner.decompose(spec.instruction, MemorySummary()).targets)
        except Exception as error:  # a failing decomposition is scored, not fatal
            _LOG.warning("decompose failed on %r: %s", spec.instruction, error)
            targets = []
        predicted = [" ".join([*target.attributes, target.name]) for target in targets]
        results.append(
            EpisodeCheck(
                suite_name,
                spec.episode_id,
                spec.instruction,
                labels,
                predicted,
                episode_correct(targets, labels, vocabulary),
            )
        )
    return results


def main(argv: list[str] | None = None) -> int:
    """Command line entry point; prints per-suite accuracy and the failures, returns 0."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    parser = argparse.ArgumentParser(prog="python -m executive.reasoners.eval.suites_check")
    parser.add_argument("--suite", action="append", choices=SUITES, help="suite(s) to check (default all)")
    parser.add_argument("--json", type=Path, help="also write every episode's result to this file")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.WARNING)
    from executive.reasoners.embedded import EmbeddedReasoner

    reasoner = EmbeddedReasoner()
    vocabulary = default_knowledge().vocabulary
    lines: list[str] = []
    everything: list[EpisodeCheck] = []
    for name in args.suite or SUITES:
        results = check_suite(name, reasoner, vocabulary)
        everything += results
        correct = sum(result.correct for result in results)
        lines.append(f"[{name}] target-set accuracy {correct / len(results):.3f} ({correct}/{len(results)})")
        for result in results:
            if not result.correct:
                lines.append(f"    - {result.episode}: expected {result.expected}, got {result.predicted}")
    total = sum(result.correct for result in everything)
    lines.append(f"[all] {total}/{len(everything)}")
    sys.stdout.write("\n".join(lines) + "\n")
    if args.json:
        args.json.write_text(json.dumps([asdict(result) for result in everything], indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
