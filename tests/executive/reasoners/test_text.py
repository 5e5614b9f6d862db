"""Tokenising, singularising and count words."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.reasoners.text import content_stems, key_of, parse_count, plain_words, singular, stem, tokenize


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


@pytest.mark.parametrize(
    ("words", "shared"),
    [
        (("blend", "blender", "blending", "blenders"), "blend"),
        (("knit", "knitting", "knitted"), "knit"),
        (("sew", "sewing"), "sew"),
        (("ladle", "ladling", "ladles"), "ladl"),
        (("wind", "windy"), "wind"),
        (("fly", "flies"), "fly"),
        (("inflate", "inflated", "inflating"), "inflat"),
        (("cut", "cutter", "cutters"), "cut"),
        (("hammer", "hammers", "hammering"), "ham"),
        (("shoe", "shoes"), "shoe"),
        (("smoothie", "smoothies"), "smooth"),
    ],
)
def test_stem_joins_a_verb_to_its_derived_nouns(words: tuple[str, ...], shared: str) -> None:
    assert {stem(word) for word in words} == {shared}


@pytest.mark.parametrize(("left", "right"), [("kite", "kit"), ("glass", "gas"), ("bus", "bu"), ("bed", "b")])
def test_stem_keeps_short_and_s_final_words_apart(left: str, right: str) -> None:
    assert stem(left) != stem(right)
    assert stem("tennis") == "tennis"
    assert stem("glasses") == "glass"


def test_content_stems_drop_function_and_request_words() -> None:
    assert content_stems(tokenize("Find something to blend the fruit into a smoothie")) == [
        "blend",
        "fruit",
        "smooth",
    ]


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet="abcdefghijklmnopqrstuvwxyz", min_size=1, max_size=12))
def test_stem_is_deterministic_and_never_longer(word: str) -> None:
    assert stem(word) == stem(word)
    assert len(stem(word)) <= len(word)


def test_a_dozen_is_a_count() -> None:
    assert parse_count("dozen") == 12


@pytest.mark.parametrize(
    ("text", "plain"),
    [
        (
            "something that makes him easy for drivers to see",
            "something that makes him highly visible to drivers",
        ),
        ("a jacket that is easier to spot at night", "a jacket that is highly visible at night"),
        ("so she can be seen by cyclists", "so she can be highly visible to cyclists"),
        ("something to see the stars with", "something to see the stars with"),
        ("grandpa is a bit under the weather", "grandpa is a bit feeling ill"),
        ("it's pouring and i have to go out", "it's raining heavily and i have to go out"),
        ("the toddler's nose keeps running", "the toddler's a runny nose that needs wiping"),
        ("i don't want to arrive empty-handed", "i don't want to arrive without a gift"),
        ("the hall is pitch black", "the hall is completely dark"),
        ("i can barely make out the small print", "i can hardly read the small print"),
        ("my shirt is all creased", "my shirt is all wrinkled"),
        ("they are going to tie the knot", "they are going to getting married"),
        ("keep running until the timer beeps", "keep running until the timer beeps"),
    ],
)
def test_plain_words_spells_out_idioms(text: str, plain: str) -> None:
    assert plain_words(text) == plain
