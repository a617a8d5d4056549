"""Quantities and distances as people say them: "twenty five cm", "a couple of inches", "1.5 m".

`distance_metres` is the one place a said distance becomes metres (the parser's DIST nodes use
it); `read_quantity` reads the number words and fractions the language front end rewrites as
digits; `distance_problem` says why a distance cannot be meant (negative, zero, not finite, out of
range), which the front end reports as the reason a command is refused.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from dgg_drake.grounding import lexicon

MAX_DISTANCE_M = 10.0
"""A said distance above this [m] is refused as not meant (the arm reaches about 1 m)."""
MIN_DISTANCE_M = 0.001
"""A said distance below this [m] (1 mm) is refused as not meant."""
PUNCTUATION = frozenset({",", ".", "!", "?", ";", ":"})
"""Punctuation tokens (a unit "in" may be followed by one)."""

_ONES = {
    w: float(i)
    for i, w in enumerate(
        "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen "
        "seventeen eighteen nineteen".split()
    )
}
_TENS = {w: 10.0 * (i + 2) for i, w in enumerate("twenty thirty forty fifty sixty seventy eighty ninety".split())}
NUMBER_WORDS = {**_ONES, **_TENS, "hundred": 100.0, "dozen": 12.0}
_NOT_FINITE = frozenset({"nan", "inf", "infinity", "infinite"})
NEGATIVE_WORDS = frozenset({"minus", "negative"})


def number_value(token: str) -> float | None:
    """The value of a numeral token ("20", "1.5", "-5", "1e309", "nan"), else None."""
    if not token or not (token[0].isdigit() or token[0] in "-+." or token in _NOT_FINITE):
        return None
    try:
        return float(token)
    except (ValueError, OverflowError):
        return None


def distance_metres(words: Sequence[str]) -> float | None:
    """A said distance in metres: "20 cm" -> 0.2, "half a metre" -> 0.5, "10 inches" -> 0.254.

    The one place a distance becomes metres (the parser's DIST nodes use it). Returns None for an
    amount with no unit ("a little") and for a distance that cannot be meant: not finite, zero,
    negative, below MIN_DISTANCE_M or above MAX_DISTANCE_M (the front end refuses such text first,
    with the reason).
    """
    number, unit = None, None
    for w in words:
        if w in lexicon.UNIT_METRES:
            unit = lexicon.UNIT_METRES[w]
            continue
        value = lexicon.NUMBER_WORDS.get(w, NUMBER_WORDS.get(w))
        if value is None:
            value = number_value(w)
        if value is not None:
            number = value if number is None else number * value
    if unit is None:
        return None
    metres = (1.0 if number is None else number) * unit
    if not math.isfinite(metres) or not MIN_DISTANCE_M <= metres <= MAX_DISTANCE_M:
        return None
    return metres


def unit_at(tokens: list[str], i: int) -> bool:
    """Whether tokens[i] is a length unit ("in" only where it cannot be the preposition)."""
    if i >= len(tokens):
        return False
    word = tokens[i]
    if word == "in":
        following = tokens[i + 1] if i + 1 < len(tokens) else None
        return following is None or following in PUNCTUATION or following in _DIRECTION_WORDS
    return word in lexicon.UNIT_METRES


_DIRECTION_WORDS = frozenset(
    {
        "left",
        "right",
        "up",
        "down",
        "forward",
        "forwards",
        "back",
        "backward",
        "backwards",
        "to",
        "toward",
        "towards",
        "closer",
        "further",
        "farther",
        "away",
        "higher",
        "lower",
        "and",
        "then",
        "slowly",
        "quickly",
    }
)


def read_quantity(tokens: list[str], i: int) -> tuple[float, int] | None:
    """A quantity said in words or digits starting at tokens[i] ("twenty five", "a couple of",
    "one and a half", "a quarter of a", "3/4"): (value, index after it), else None."""
    n = len(tokens)

    def at(k):
        return tokens[k] if k < n else None

    # Fractions and couples said as words.
    if (at(i) in ("a", "an") and at(i + 1) in ("couple", "pair")) or at(i) == "couple":
        j = i + 2 if at(i) in ("a", "an") else i + 1
        return 2.0, j + 1 if at(j) == "of" else j
    if at(i) == "half" and at(i + 1) in ("a", "an"):
        return 0.5, i + 2
    if at(i) in ("a", "an") and at(i + 1) == "half":
        return 0.5, i + 2
    if at(i) in ("a", "one") and at(i + 1) == "quarter" or at(i) == "quarter":
        j = i + 2 if at(i) in ("a", "one") else i + 1
        if at(j) == "of" and at(j + 1) in ("a", "an"):
            j += 2
        return 0.25, j
    value, j = None, i
    number = number_value(at(i) or "")
    if number is not None:
        value, j = number, i + 1
    else:
        # Number words: [ones] hundred [and] [tens] [ones], or [tens] [ones].
        current, j = None, i
        while at(j) in NUMBER_WORDS or (
            at(j) == "and"
            and current is not None
            and at(j + 1) in NUMBER_WORDS
            and at(j + 1) not in ("zero",)
            and current >= 100
        ):
            word = at(j)
            if word == "and":
                j += 1
                continue
            v = NUMBER_WORDS[word]
            if word == "hundred":
                current = (current or 1.0) * 100.0
            elif current is not None and current % 100 == 0 and current >= 100:
                current += v
            elif current is not None and current >= 20 and current % 10 == 0 and v < 10:
                current += v
            elif current is None:
                current = v
            else:
                break
            j += 1
        if current is None:
            return None
        value = current
    # "3/4", "1 / 2"
    if at(j) == "/" and number_value(at(j + 1) or "") not in (None, 0.0):
        value, j = value / number_value(at(j + 1)), j + 2
    # "one and a half", "2 and a half"
    if at(j) == "and" and at(j + 1) in ("a", "an") and at(j + 2) == "half":
        value, j = value + 0.5, j + 3
    elif at(j) in ("quarters", "quarter") and at(j + 1) == "of" and at(j + 2) in ("a", "an"):
        value, j = value * 0.25, j + 3
    elif at(j) == "half" and at(j + 1) in ("a", "an"):  # "two and half a" is rare; "one half a metre"
        value, j = value * 0.5, j + 2
    return value, j


def format_number(value: float) -> str:
    return str(int(value)) if value.is_integer() and abs(value) < 1e15 else repr(value)


def distance_problem(value: float, unit: str) -> str:
    """Why a said distance cannot be meant ("" if it can)."""
    if math.isnan(value):
        return "is not a number"
    if math.isinf(value):
        return "is not finite"
    if value < 0:
        return "is negative: say which way instead (left, right, forward, back, up, down) and how far"
    metres = value * lexicon.UNIT_METRES[unit]
    if metres == 0:
        return "is zero"
    if metres < MIN_DISTANCE_M:
        return f"is below {MIN_DISTANCE_M * 1000:g} mm"
    if metres > MAX_DISTANCE_M:
        return f"is beyond {MAX_DISTANCE_M:g} m"
    return ""
