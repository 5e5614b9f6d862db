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
    "dozen": 12,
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


# Endings, longest first; what is left must keep >= 3 letters. After an inflection ("hammering"),
# one derivational "er" may follow ("hammer" -> "ham", as "hammers" -> "ham").
_STEM_SUFFIXES = ("ings", "ing", "ers", "er", "ed", "ly", "es", "s", "y")
_INFLECTIONS = ("ings", "ing", "ed", "es", "s")
_NO_UNDOUBLE = ("ll", "ss", "zz")


def _strip_suffix(word: str, suffixes: tuple[str, ...]) -> tuple[str, str]:
    """``word`` without its first matching ending, and that ending (``""`` when none applies)."""
    for suffix in suffixes:
        if not word.endswith(suffix) or len(word) - len(suffix) < 3:
            continue
        if suffix in ("s", "es") and word.endswith(_KEEP):
            return word, ""  # "glass", "bus", "tennis" keep their s
        if suffix == "es" and not word.endswith(("ches", "shes", "xes", "sses", "zes")):
            continue  # "shoes", "tubes": only the final s is an ending
        return word[: -len(suffix)], suffix
    return word, ""


def stem(word: str) -> str:
    """A small, deterministic English stemmer that joins a verb to its nouns and adjectives.

    ``"blend"``, ``"blender"``, ``"blending"`` -> ``"blend"``; ``"knit"``, ``"knitting"``,
    ``"knitted"`` -> ``"knit"``; ``"windy"`` -> ``"wind"``; ``"ladle"``, ``"ladling"`` -> ``"ladl"``;
    ``"flies"`` -> ``"fly"``. Like :func:`singular` only consistency matters: instruction words and
    vocabulary words go through the same function, so stems need not be English words.
    """
    word = word.lower().removesuffix("'s")
    if word in _IRREGULAR:
        word = _IRREGULAR[word]
    elif word.endswith("ies") and len(word) > 4:
        word = word[:-3] + "y"
    word, ending = _strip_suffix(word, _STEM_SUFFIXES)
    if ending in _INFLECTIONS and not word.endswith(_NO_UNDOUBLE):
        word = word[:-1] if len(word) > 3 and word[-1] == word[-2] and word[-1] not in "aeiou" else word
        word, _ = _strip_suffix(word, ("er",))
    if len(word) > 3 and word[-1] == word[-2] and word[-1] not in "aeiou" and not word.endswith(_NO_UNDOUBLE):
        word = word[:-1]  # "knitt" -> "knit", "cutt" -> "cut"
    if len(word) > 4 and word.endswith("e"):
        word = word[:-1]  # "ladle" -> "ladl", "inflate" -> "inflat"; "kite" stays
    if len(word) > 4 and word.endswith("i"):
        word = word[:-1]  # "smoothie" -> "smooth", as "smoothies" -> "smoothy" -> "smooth"
    return word


# Function words and request words that carry no clue to an object.
STOP_WORDS = frozenset(
    {
        "a", "an", "the", "some", "any", "my", "his", "her", "their", "our", "your", "its", "this",
        "that", "these", "those", "me", "him", "us", "them", "you", "it", "i", "we", "he", "she",
        "they", "and", "or", "but", "of", "for", "to", "in", "on", "at", "by", "with", "from", "into",
        "onto", "up", "down", "out", "off", "over", "under", "is", "are", "was", "were", "be", "been",
        "am", "do", "does", "did", "have", "has", "had", "will", "would", "can", "could", "should",
        "may", "might", "must", "shall", "not", "no", "so", "if", "then", "than", "as", "too", "very",
        "just", "also", "please", "there", "here", "where", "what", "which", "who", "when", "how",
        "find", "bring", "get", "fetch", "grab", "locate", "look", "search", "need", "needs", "want",
        "wants", "like", "something", "anything", "thing", "things", "stuff", "one", "ones", "today",
        "tonight", "tomorrow", "now", "soon", "let's", "i'd", "i'm", "it's", "can't", "don't", "still",
        "back", "keep", "keeps", "make", "makes", "help", "use", "used", "using", "while", "all",
        "each", "every", "again", "go", "going", "come", "away", "way", "well", "about", "around",
    }
)  # fmt: skip


def content_stems(words: list[str] | tuple[str, ...]) -> list[str]:
    """Stems of the content words of ``words`` (function and request words dropped), in order."""
    return [stem(word) for word in words if word not in STOP_WORDS and not word.isdigit() and len(word) > 1]


# Idioms whose meaning MiniLM misses, in plain words: (pattern, replacement), applied in order.
_IDIOMS: tuple[tuple[re.Pattern[str], str], ...] = tuple(
    (re.compile(pattern), replacement)
    for pattern, replacement in (
        # "easy for drivers to see", "easier to spot": high visibility.
        (r"\beas(?:y|ier|ily) for ((?:[a-z']+ )?[a-z']+) to (?:see|spot|notice)\b", r"highly visible to \1"),
        (r"\beas(?:y|ier|ily) to (?:see|spot|notice)\b", "highly visible"),
        (r"\b(?:stand out|be seen) (?:to|by) ", "be highly visible to "),
        # Everyday idioms of a state or a need, spelled out so MiniLM reads the need, not the words.
        (r"\bunder the weather\b", "feeling ill"),
        (r"\bfeeling (?:blue|down|low)\b", "feeling sad"),
        (r"\b(?:dead tired|worn out|knackered|exhausted)\b", "very tired"),
        (r"\b(?:parched|dying of thirst|gasping for a drink)\b", "very thirsty"),
        (r"\b(?:starving|famished|peckish)\b", "hungry"),
        (r"\b(?:soaked to the skin|drenched|sopping wet)\b", "soaking wet"),
        (
            r"\b(it's|it is|started|start|still|keeps) (?:pouring|bucketing)(?: down)?\b",
            r"\1 raining heavily",
        ),
        (r"\braining cats and dogs\b|\bcoming down in buckets\b", "raining heavily"),
        (r"\bpitch[- ](?:black|dark)\b", "completely dark"),
        (r"\bfeels? the cold\b", "feels cold and needs warmth"),
        (
            r"\b(?:nose keeps running|nose is running|running nose|runny nose|sniffles|sniffly)\b",
            "a runny nose that needs wiping",
        ),
        (r"\b(?:can't|cannot|can barely|barely|hardly) make out\b", "can hardly read"),
        (r"\b(?:creased|crumpled|crinkled)\b", "wrinkled"),
        (r"\bempty[- ]handed\b", "without a gift"),
        (r"\b(?:tie the knot|tying the knot|getting hitched)\b", "getting married"),
        (r"\bpay (?:my |our |his |her |their )?(?:last )?respects\b", "attend the funeral"),
        (r"\bhit the (?:hay|sack)\b", "go to bed"),
        (r"\b(?:out of juice|about to die|nearly dead|almost dead)\b", "running out of battery"),
        (r"\bcatch (?:some )?(?:sun|rays)\b", "sunbathe"),
    )
)


def plain_words(text: str) -> str:
    """``text`` with idioms spelled out (``"easy for drivers to see"`` -> ``"highly visible"``), for
    embedding; lower case expected, anything else is left as it is."""
    for pattern, replacement in _IDIOMS:
        text = pattern.sub(replacement, text)
    return text
