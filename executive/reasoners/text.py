"""Small, dependency-free text utilities shared by the knowledge base and the instruction parser.

Words are lower-case tokens; a *key* is a tuple of tokens whose last word is singularised, so
``"Rain Boots"`` and ``"rain boot"`` share the key ``("rain", "boot")``.
"""

from __future__ import annotations

import re

_TOKEN = re.compile(r"[a-z0-9]+(?:['\-][a-z0-9]+)*")

_IRREGULAR = {
    "men": "man",
    "women": "woman",
    "children": "child",
    "people": "person",
    "feet": "foot",
    "teeth": "tooth",
    "mice": "mouse",
    "geese": "goose",
    "knives": "knife",
    "leaves": "leaf",
    "shelves": "shelf",
    "loaves": "loaf",
    "scarves": "scarf",
    "halves": "half",
    "wolves": "wolf",
    "potatoes": "potato",
    "tomatoes": "tomato",
    "dice": "dice",
}
_KEEP = ("ss", "us", "is", "ics")

NUMBER_WORDS = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "eleven": 11,
    "twelve": 12,
    "couple": 2,
    "both": 2,
    "few": 3,
    "several": 3,
}


def tokenize(text: str) -> list[str]:
    """Lower-case word tokens; apostrophes and hyphens inside a word are kept (``"chef's"``)."""
    return _TOKEN.findall(text.lower())


def singular(word: str) -> str:
    """A crude, deterministic singular of an English noun (``"batteries"`` -> ``"battery"``).

    Only consistency matters: both vocabulary entries and instruction words go through it.
    """
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if len(word) <= 3 or word.endswith(_KEEP) or not word.endswith("s"):
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "sses", "zes")):
        return word[:-2]
    return word[:-1]


def key_of(tokens: list[str] | tuple[str, ...]) -> tuple[str, ...]:
    """The matching key of a token sequence: the last token singularised."""
    if not tokens:
        return ()
    return (*tokens[:-1], singular(tokens[-1]))


def parse_count(word: str) -> int | None:
    """The number a count word or digit string stands for (``"three"`` -> 3), or None."""
    if word.isdigit():
        return int(word)
    return NUMBER_WORDS.get(word)
