"""Tokenising, singularising and count words."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.reasoners.text import key_of, parse_count, singular, tokenize


def test_tokenize_keeps_inner_apostrophes_and_hyphens() -> None:
    assert tokenize("Rob's black-tie party, the chef's KNIFE!") == [
        "rob's",
        "black-tie",
        "party",
        "the",
        "chef's",
        "knife",
    ]


@pytest.mark.parametrize(
    ("plural", "expected"),
    [
        ("boots", "boot"),
        ("batteries", "battery"),
        ("boxes", "box"),
        ("brushes", "brush"),
        ("matches", "match"),
        ("glasses", "glass"),
        ("knives", "knife"),
        ("children", "child"),
        ("mice", "mouse"),
        ("dress", "dress"),
        ("tennis", "tennis"),
        ("bus", "bus"),
        ("gas", "gas"),
        ("mug", "mug"),
    ],
)
def test_singular(plural: str, expected: str) -> None:
    assert singular(plural) == expected


def test_key_of_singularises_only_the_last_word() -> None:
    assert key_of(["rain", "boots"]) == ("rain", "boot")
    assert key_of(["boots", "rack"]) == ("boots", "rack")
    assert key_of([]) == ()


def test_count_words() -> None:
    assert parse_count("three") == 3
    assert parse_count("12") == 12
    assert parse_count("couple") == 2
    assert parse_count("umbrella") is None


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet="abcdefghijklmnopqrstuvwxyz", min_size=1, max_size=10))
def test_keys_are_stable(word: str) -> None:
    # Matching relies on key_of(key) == key: a singular never singularises further.
    once = key_of(["x", word])
    assert key_of(list(once)) == once
