"""A place said before its command: "right there, let it go", "there, put it down" said as the
command with the place at its end ("let it go right there"), where the parser reads it as the
command's place. Said first, "there" was a clause of its own with no verb (a placement at nothing)."""

from __future__ import annotations

from collections.abc import Sequence

FRONTED_PLACES = frozenset({("there",), ("right", "there"), ("just", "there"), ("here",), ("right", "here")})
"""Segments that only point at a place."""


def place_last(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """ "right there , let it go" -> "let it go right there"; other sentences are returned as they are.

    Args:
        tokens: One command sentence.
        tags: Its part-of-speech tags (the rest must start with a verb: "VB").
    """
    if "," not in tokens:
        return tokens
    comma = tokens.index(",")
    place, rest = tokens[:comma], tokens[comma + 1 :]
    if tuple(place) not in FRONTED_PLACES or not rest or len(tags) != len(tokens) or tags[comma + 1] != "VB":
        return tokens
    return [*rest, *place]
