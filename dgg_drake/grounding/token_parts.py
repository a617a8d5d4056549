"""Splitting a token list into parts at separators, and joining parts with commas (the front end's
sentences and clauses, discourse.py's comma segments)."""

from __future__ import annotations

from collections.abc import Sequence


def _split(tokens: Sequence[str], separators) -> list[list[str]]:
    out: list[list[str]] = [[]]
    for token in tokens:
        if token in separators:
            out.append([])
        else:
            out[-1].append(token)
    return out


def segments(tokens: Sequence[str]) -> list[list[str]]:
    """`tokens` split at commas (the commas dropped; an empty part where two commas meet)."""
    return _split(tokens, (",",))


def split_at(tokens: Sequence[str], separators) -> list[list[str]]:
    """`tokens` split at any of `separators` (dropped), without empty parts."""
    return [part for part in _split(tokens, separators) if part]


def join_parts(parts: Sequence[Sequence[str]]) -> list[str]:
    """The non-empty parts joined with commas."""
    out: list[str] = []
    for part in parts:
        if not part:
            continue
        if out:
            out.append(",")
        out.extend(part)
    return out
