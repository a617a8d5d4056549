"""Rows and lines said in other words, written as the corpus says them (front end, before the
view rewrites of view_phrases.py): an end of a row ("the blue one at the far end of the line,
away from me" -> "the blue one farthest from me in the line"), a row said by the edge it runs
along ("the row along my edge of the table" -> "the row closest to me"), a row named alone
beside the rest of the command ("2nd block from my left, front row" -> "2nd block from my left
in the front row"), "on the line" for standing in it, and words about a line's shape that the
geometry does not read ("the diagonal line": every line across the table is one,
lines.oblique_lines). Nothing here decides which object is meant: each rewrite says the same
thing in the words the learned factors were trained on."""

from __future__ import annotations

from dgg_drake.grounding import lexicon

_ROW_NOUNS = lexicon.ROW_NOUNS
_SHAPE_WORDS = frozenset({"diagonal", "slanted", "slanting", "straight", "sloping"})
"""Words for a line's shape; a line is found by its geometry, so they carry nothing more."""
_DETERMINERS = frozenset({"the", "that", "this", "my", "your"})
_ROW_SELECTORS = frozenset(
    {"front", "back", "middle", "far", "near", "rear", "first", "second", "third", "fourth", "fifth", "last"}
)
_BREAKS = frozenset({",", "and", "then", "but", ";"})
_AGENTS = {"me": "me", "you": "you", "myself": "me", "yourself": "you"}
_TOWARDS = ("nearest", "closest", "nearer", "closer")
_AWAY = ("farthest", "furthest", "farther", "further")


def rewrite(tokens: list[str]) -> list[str]:
    """Every rewrite of this module, in order."""
    tokens = _grid_corners(_counting_from(tokens))
    if _ROW_NOUNS.isdisjoint(tokens) and "diagonal" not in tokens:
        return tokens
    tokens = _line_as_row(_shape_words(tokens))
    tokens = _on_the_line(tokens)
    tokens = _row_along_an_edge(_owned_rows(tokens))
    tokens = _row_ends(tokens)
    return _row_said_alone(tokens)


_ORDINALS = frozenset({"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"})
_COUNTING = frozenset({"counting", "starting", "going"})


def _counting_from(tokens: list[str]) -> list[str]:
    """ "the third green block counting from your left" -> "the third green block from your
    left": the count's side, as the corpus says it (chatter.join_afterthoughts does so after a
    comma)."""
    if _COUNTING.isdisjoint(tokens):
        return tokens
    out = []
    for i, w in enumerate(tokens):
        if (
            w in _COUNTING
            and tokens[i + 1 : i + 2] == ["from"]
            and i > 0
            and tokens[i - 1] != ","
            and _ordinal_before(tokens, i)
        ):
            continue
        out.append(w)
    return out


def _ordinal_before(tokens: list[str], i: int) -> bool:
    """Whether an ordinal starts the noun phrase that ends before i ("the third green block")."""
    for j in range(i - 1, max(-1, i - 6), -1):
        if tokens[j] in _BREAKS:
            return False
        if tokens[j] in _ORDINALS:
            return True
    return False


_LAYOUT_NOUNS = frozenset({"grid", "arrangement", "layout", "rectangle", "blocks"})
_CORNER_SIDES = {"top": "back", "bottom": "front", "back": "back", "front": "front", "far": "back", "near": "front"}
"""A corner's side towards or away from the speaker, as the corpus says it (the table seen as a
map: "top" is the far side; view_phrases._two_sided_corners reads them so too)."""


def _grid_corners(tokens: list[str]) -> list[str]:
    """A corner of the layout the objects stand in, as the object nearest that corner of the
    table: "the block in the top left corner of the grid" / "at the bottom right of the grid" ->
    "the block closest to the back left corner" (a grid laid out on the table has its corners
    towards the table's)."""
    if "of" not in tokens or _LAYOUT_NOUNS.isdisjoint(tokens):
        return tokens
    for i in range(len(tokens) - 5):
        if tokens[i] not in ("in", "at", "on") or tokens[i + 1] != "the":
            continue
        near_far, side = tokens[i + 2], tokens[i + 3]
        if near_far not in _CORNER_SIDES or side not in ("left", "right"):
            continue
        k = i + 4 + (tokens[i + 4] in ("corner", "end"))
        if tokens[k : k + 2] != ["of", "the"] or k + 2 >= len(tokens) or tokens[k + 2] not in _LAYOUT_NOUNS:
            continue
        rest = tokens[k + 3 :]
        return [*tokens[:i], "closest", "to", "the", _CORNER_SIDES[near_far], side, "corner", *rest]
    return tokens


def _shape_words(tokens: list[str]) -> list[str]:
    """ "the diagonal line" -> "the line"; "along the diagonal" -> "along the line"."""
    out = []
    for i, w in enumerate(tokens):
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        if w in _SHAPE_WORDS and nxt in _ROW_NOUNS:
            continue
        if w == "diagonal" and i > 0 and tokens[i - 1] in _DETERMINERS and nxt not in _ROW_NOUNS:
            out.append("line")  # "counting along the diagonal"
            continue
        out.append(w)
    return out


_BEFORE_A_ROW_NOUN = _DETERMINERS | _ROW_SELECTORS | _ORDINALS | {"a", "long", "short", "other", "same", "whole", "one"}


def _line_as_row(tokens: list[str]) -> list[str]:
    """ "the line" -> "the row": the word the corpus says for a line of objects (the learned noun
    factor reads "line" as a row less surely, p = 0.94 against 0.998, and loses it to the table
    beside a superlative). Only as a noun after its determiner or adjective."""
    return [
        {"line": "row", "lines": "rows"}.get(w, w) if i > 0 and tokens[i - 1] in _BEFORE_A_ROW_NOUN else w
        for i, w in enumerate(tokens)
    ]


def _row_np_end(tokens: list[str], k: int) -> int:
    """Index one past a row noun phrase starting at k ("the line", "the back row", "that long
    row"), or -1 if none starts there."""
    if k >= len(tokens) or tokens[k] not in _DETERMINERS:
        return -1
    for j in range(k + 1, min(k + 4, len(tokens))):
        if tokens[j] in _ROW_NOUNS:
            return j + 1
        if tokens[j] in _BREAKS:
            return -1
    return -1


def _on_the_line(tokens: list[str]) -> list[str]:
    """ "the blue blocks on the line" -> "... in the line": standing in it, as "in the row" says."""
    return [
        "in" if w == "on" and _row_np_end(tokens, i + 1) > 0 and tokens[i + 1 : i + 2] != ["my"] else w
        for i, w in enumerate(tokens)
    ]


_OWNERS = {"my": "me", "your": "you"}
_NEAR_WORDS = (("near",), ("nearer",), ("by",), ("next", "to"))
"""(The parser reads "the row closer to you" itself, as the comparative selector it is.)"""


def _owned_rows(tokens: list[str]) -> list[str]:
    """ "my row" / "your row" and "the row near me" / "the row nearer you" / "the row by me" ->
    "the row closest to me" (to you): the row of the two nearest the one who owns it, as the
    corpus names a row by an agent. ("my row" alone grounded like any row; "near me" after a row
    became a place of the object.)"""
    out: list[str] = []
    i = 0
    while i < len(tokens):
        word = tokens[i]
        following = tokens[i + 1] if i + 1 < len(tokens) else None
        if word in _OWNERS and following in _ROW_NOUNS and following not in ("rows", "lines"):
            out.extend(("the", following, "closest", "to", _OWNERS[word]))
            i += 2
            continue
        if word in _ROW_NOUNS and out[-1:] == ["the"]:
            near = next((p for p in _NEAR_WORDS if tuple(tokens[i + 1 : i + 1 + len(p)]) == p), None)
            agent = tokens[i + 1 + len(near)] if near is not None and i + 1 + len(near) < len(tokens) else None
            if agent in _AGENTS:
                out.extend((word, "closest", "to", _AGENTS[agent]))
                i += 2 + len(near)
                continue
        out.append(word)
        i += 1
    return out


def _row_along_an_edge(tokens: list[str]) -> list[str]:
    """ "the row along my edge (of the table)" / "the row along my side" -> "the row closest to
    me": the row nearest the edge the speaker stands at."""
    out = list(tokens)
    for i in range(len(out) - 3):
        if out[i] in _ROW_NOUNS and out[i + 1] in ("along", "by") and out[i + 2] in ("my", "your"):
            if out[i + 3] not in ("edge", "side", "end"):
                continue
            stop = i + 4
            if out[stop : stop + 3] == ["of", "the", "table"]:
                stop += 3
            agent = "me" if out[i + 2] == "my" else "you"
            return [*out[: i + 1], "closest", "to", agent, *out[stop:]]
    return out


def _row_ends(tokens: list[str]) -> list[str]:
    """An end of a row or line, as the superlative the corpus says: "at the far end of the
    line, away from me" -> "farthest from me in the line"; "at my end of the line" -> "closest
    to me in the line"; "at the end of the line that 's farthest from me" -> "farthest from me
    in the line"; "at the end of the back row on my right" -> "at my right end of the back row"
    (the parser's own form). An end said with nothing to tell which stays as it is."""
    for i in range(len(tokens) - 3):
        if tokens[i] not in ("at", "on", "from") or "end" not in tokens[i + 1 : i + 5]:
            continue
        end = tokens.index("end", i + 1)
        said = tokens[i + 1 : end]
        if tokens[end + 1 : end + 2] != ["of"] or any(
            w not in ("the", "far", "very", "my", "your", "other", "near") for w in said
        ):
            continue
        row_end = _row_np_end(tokens, end + 2)
        if row_end < 0:
            continue
        row_end = _row_selector_after(tokens, row_end)
        row = tokens[end + 2 : row_end]
        after, rest = _end_qualifier(tokens, row_end)
        if after is None:
            if "my" in said or "near" in said:
                after = ["closest", "to", "me"]
            elif "your" in said:
                after = ["closest", "to", "you"]
            elif "far" in said:
                after = ["farthest", "from", "me"]  # the far end: away from the speaker, as "the far row"
            else:
                continue
        if after[0] in ("left", "right"):
            phrase = ["at", after[1], after[0], "end", "of", *row]
        else:
            phrase = [*after, "in", *row]
        return _row_ends([*tokens[:i], *phrase, *tokens[rest:]])
    return tokens


def _row_selector_after(tokens: list[str], k: int) -> int:
    """Index one past a superlative said right after a row noun ("the row closest to you"): the
    row's own selector, not which end ("at the end of the row closest to you , on my left")."""
    if k < len(tokens) and (tokens[k] in _TOWARDS or tokens[k] in _AWAY):
        m = k + 1 + (tokens[k + 1 : k + 2] in (["to"], ["from"]))
        if m < len(tokens) and tokens[m] in _AGENTS:
            return m + 1
    return k


def _end_qualifier(tokens: list[str], k: int) -> tuple[list[str] | None, int]:
    """What tells which end, said after "... end of the line" at k, and where the rest starts:
    (["farthest", "from", "me"], k'), (["right", "my"], k') for a side; (None, k) if nothing."""
    j = k
    if tokens[j : j + 1] == [","]:
        j += 1
    if tokens[j : j + 2] == ["the", "end"]:
        j += 2  # ", the end nearest you"
    elif tokens[j : j + 2] == ["the", "very"]:
        j += 1
    if tokens[j : j + 2] in (["that", "'s"], ["that", "is"], ["which", "is"]):
        j += 2
    if tokens[j - 2 : j + 2] == [",", "the", "very", "end"] or tokens[j - 1 : j + 2] == [",", "very", "end"]:
        return None, j + 2  # ", the very end": says only that it is the end
    word = tokens[j] if j < len(tokens) else None
    if word in ("away",) and tokens[j + 1 : j + 2] == ["from"] and tokens[j + 2 : j + 3] and tokens[j + 2] in _AGENTS:
        return ["farthest", "from", _AGENTS[tokens[j + 2]]], j + 3
    if word in _TOWARDS or word in _AWAY:
        m = j + 1
        if tokens[m : m + 1] == ["away"]:
            m += 1
        if tokens[m : m + 1] in (["to"], ["from"]):
            m += 1
        if m < len(tokens) and tokens[m] in _AGENTS:
            kind = ["closest", "to"] if word in _TOWARDS else ["farthest", "from"]
            return [*kind, _AGENTS[tokens[m]]], m + 1
    if word in ("on", "to") and tokens[j + 1 : j + 2] and tokens[j + 1] in ("my", "your"):
        if tokens[j + 2 : j + 3] and tokens[j + 2] in ("left", "right"):
            return [tokens[j + 2], tokens[j + 1]], j + 3
    return None, k


def _row_said_alone(tokens: list[str]) -> list[str]:
    """A row named alone, before or after the rest of a command, as the place of the object:
    "2nd block from my left , front row" -> "2nd block from my left in the front row"; "middle
    row , 3rd from your right" -> "3rd from your right in the middle row"."""
    parts, current = [], []
    for w in tokens:
        if w == ",":
            parts.append(current)
            current = []
        else:
            current.append(w)
    parts.append(current)
    if len(parts) != 2 or not all(parts):
        return tokens
    first, second = parts
    if first[:1] == ["in"] and _is_bare_row(first[1:]) and not _is_bare_row(second):
        first = first[1:]  # "in the row nearer you , the second green from my right"
    if _is_bare_row(first) and not _is_bare_row(second):
        row, rest = first, second
    elif _is_bare_row(second) and not _is_bare_row(first):
        row, rest = second, first
    else:
        return tokens
    row = row if row[0] in _DETERMINERS else ["the", *row]
    if rest[0] in _ORDINALS and rest[1:2] == ["from"]:
        rest = ["the", rest[0], "one", *rest[1:]]  # "3rd from your right": the third one
    return [*rest, "in", *row]


def _is_bare_row(part: list[str]) -> bool:
    """ "front row", "the back row", "middle row", "2nd row from me": a row and its selector alone."""
    words = part[1:] if part and part[0] in _DETERMINERS else part
    if (
        part[:1] == ["the"]
        and len(words) == 4
        and words[0] in _ROW_NOUNS
        and words[1] in _TOWARDS + _AWAY
        and words[2] in ("to", "from")
        and words[3] in _AGENTS
    ):
        return True  # "the row closest to you" (what _owned_rows makes of "the row nearer you")
    if len(words) < 2 or words[1] not in _ROW_NOUNS or words[1] in ("rows", "lines"):
        return False
    head = words[0]
    ordinal = head[:-2].isdigit() and head[-2:] in ("st", "nd", "rd", "th")
    if head not in _ROW_SELECTORS and not ordinal:
        return False
    tail = words[2:]
    return not tail or tail[0] in ("from", "closest", "nearest", "farthest", "furthest") and len(tail) <= 3
