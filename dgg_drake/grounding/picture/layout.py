"""Where everything of a picture goes: the text of each box, its size as Agg measures it [pt], and
the tree layout (parents above children, siblings side by side, one row per depth)."""

from __future__ import annotations

import textwrap
from dataclasses import dataclass

from matplotlib.backends.backend_agg import RendererAgg
from matplotlib.font_manager import FontProperties

from dgg_drake.grounding.picture.graph import (
    GraphPhrase,
    GroundingGraph,
)
from dgg_drake.grounding.picture.style import (
    _ARM,
    _FACTOR_SIDE,
    _FONT_FAMILY,
    _GAMMA_CLEARANCE,
    _LINE_SPACING,
    _MAIN_SIZE,
    _MAX_GROUNDING_LINES,
    _MAX_PHRASE_LINES,
    _MAX_TITLE_LINES,
    _MUTED,
    _PAD,
    _PHI_RADIUS,
    _PHI_WEAK_COLOURS,
    _ROW_GAP,
    _SIBLING_GAP,
    _SMALL_SIZE,
    _SUBSCRIPTS,
    _TITLE_SIZE,
    _WRAP_CHARS,
)


@dataclass(frozen=True)
class _Line:
    text: str
    size: float = _MAIN_SIZE
    colour: str = "black"
    bold: bool = False


class _TextMeasure:
    """Text extents [pt] as Agg draws them at 72 dpi."""

    def __init__(self):
        self._renderer = RendererAgg(1, 1, 72)
        self._cache = {}

    def width(self, line: _Line) -> float:
        key = (line.text, line.size, line.bold)
        if key not in self._cache:
            font = FontProperties(family=_FONT_FAMILY, size=line.size, weight="bold" if line.bold else "normal")
            width, _, _ = self._renderer.get_text_width_height_descent(line.text, font, ismath=False)
            self._cache[key] = float(width)
        return self._cache[key]

    def box(self, lines: list[_Line]) -> tuple[float, float]:
        """(width, height) of a box holding `lines` with padding [pt]."""
        width = max(self.width(line) for line in lines) + 2 * _PAD
        height = sum(_LINE_SPACING * line.size for line in lines) + 2 * _PAD
        return width, height


def _wrap(text: str, width: int = _WRAP_CHARS, max_lines: int | None = None) -> list[str]:
    lines = textwrap.wrap(text, width=width, break_on_hyphens=False) or [text]
    if max_lines is not None and len(lines) > max_lines:
        lines = lines[: max_lines - 1] + [lines[max_lines - 1][: width - 1] + "…"]
    return lines


def _probability_text(p: float) -> str:
    return "<0.001" if p < 0.0005 else f"{p:.3f}"


def _sub(i: int) -> str:
    return str(i).translate(_SUBSCRIPTS)


def _phrase_lines(phrase: GraphPhrase) -> list[_Line]:
    words = " ".join(phrase.words)
    quoted = f"“{words}”" if words else "(no words of its own)"
    return [_Line(f"λ{_sub(phrase.index)} {phrase.kind}", _SMALL_SIZE, _MUTED)] + [
        _Line(line) for line in _wrap(quoted, max_lines=_MAX_PHRASE_LINES)
    ]


def _grounding_lines(phrase: GraphPhrase) -> list[_Line]:
    label = _wrap(f"γ{_sub(phrase.index)} = {phrase.grounding}", max_lines=_MAX_GROUNDING_LINES)
    lines = [_Line(line, bold=(number == 0)) for number, line in enumerate(label)]
    lines.append(_Line(f"p = {phrase.probability:.3f}", _SMALL_SIZE))
    if phrase.alternatives:
        # A no-break space keeps each name with its probability when the line wraps.
        others = ", ".join(f"{name}\u00a0{_probability_text(p)}" for name, p in phrase.alternatives)
        head = "ambiguous; or: " if phrase.ambiguous else "or: "
        lines.extend(_Line(line, _SMALL_SIZE, _MUTED) for line in _wrap(head + others, width=34))
    return lines


def _h_lines(graph: GroundingGraph) -> list[_Line]:
    lines = [_Line("H cost parameters", bold=True)]
    keys = [f"{key} (γ{_sub(clause.index)})" for key, clause in zip(graph.latent_keys, graph.clauses) if key]
    if keys:
        text = "p(H | γ, E) of " + " + ".join(keys)
        lines.extend(_Line(line, _SMALL_SIZE) for line in _wrap(text, width=40))
    H = graph.cost_parameters
    if H is None:
        lines.append(_Line("none", _SMALL_SIZE, _MUTED))
        return lines
    if not graph.understood:
        lines.append(_Line("best guess (not understood)", _SMALL_SIZE, _PHI_WEAK_COLOURS[1]))
    lines.extend(_Line(line, _SMALL_SIZE) for line in _wrap("terms: " + ", ".join(H.active_terms()), width=40))
    if H.position_weight > 0:
        x, y, z = H.target_position
        lines.append(_Line(f"target ({x:.2f}, {y:.2f}, {z:.2f}) m", _SMALL_SIZE))
    if H.repulsion_weight > 0 and len(H.repulsion_sources):
        count = len(H.repulsion_sources)
        lines.append(_Line(f"repulsion from {count} source{'s' if count > 1 else ''}", _SMALL_SIZE))
    if H.upvector_weight > 0:
        x, y, z = H.target_upvector
        lines.append(_Line(f"up-vector ({x:.2f}, {y:.2f}, {z:.2f})", _SMALL_SIZE))
    if H.speed_weight > 0:
        lines.append(_Line(f"max speed {H.max_speed:.2f} m/s", _SMALL_SIZE))
    return lines


def _title_lines(graph: GroundingGraph) -> list[_Line]:
    lines = [
        _Line(line, _TITLE_SIZE, bold=True)
        for line in _wrap(f"DGG of “{graph.text}”", width=70, max_lines=_MAX_TITLE_LINES)
    ]
    if graph.understood:
        status = f"understood · p(all φ = true) = {graph.probability:.3f}"
    else:
        status = f"not understood ({graph.reason}) · p(all φ = true) = {graph.probability:.3f}"
    if graph.dgg_ms is not None:
        status += f" · {graph.dgg_ms:.1f} ms"
    lines.extend(_Line(line, _MAIN_SIZE, _MUTED) for line in _wrap(status, width=90))
    return lines


@dataclass
class _Unit:
    """Sizes of one phrase's drawing around its factor (the anchor, at (0, 0)) [pt]."""

    phrase_lines: list[_Line]
    phrase_size: tuple[float, float]
    grounding_lines: list[_Line] | None
    grounding_size: tuple[float, float] | None
    gamma_offset: float = 0.0  # factor centre to the gamma box's bottom
    left: float = 0.0
    right: float = 0.0
    up: float = 0.0
    down: float = 0.0


def _unit(phrase: GraphPhrase, measure: _TextMeasure) -> _Unit:
    phrase_lines = _phrase_lines(phrase)
    phrase_w, phrase_h = measure.box(phrase_lines)
    if phrase.grounding is None:
        # No factor: the lambda box alone, centred on the anchor.
        return _Unit(
            phrase_lines,
            (phrase_w, phrase_h),
            None,
            None,
            left=phrase_w / 2,
            right=phrase_w / 2,
            up=phrase_h / 2,
            down=phrase_h / 2,
        )
    grounding_lines = _grounding_lines(phrase)
    grounding_w, grounding_h = measure.box(grounding_lines)
    gamma_offset = max(phrase_h / 2, _PHI_RADIUS) + _GAMMA_CLEARANCE
    return _Unit(
        phrase_lines,
        (phrase_w, phrase_h),
        grounding_lines,
        (grounding_w, grounding_h),
        gamma_offset,
        left=max(grounding_w / 2, _ARM + phrase_w),
        right=max(grounding_w / 2, _ARM + 2 * _PHI_RADIUS),
        up=gamma_offset + grounding_h,
        down=max(phrase_h / 2, _PHI_RADIUS, _FACTOR_SIDE / 2),
    )


def _place(phrase: GraphPhrase, units: dict, left: float, right: float, xs: dict) -> float:
    """Lays out a subtree in x; returns its width [pt] and fills xs[index] relative to its left edge.

    Sibling subtrees get disjoint x ranges, so nothing overlaps within a row; a parent sits over
    the middle of its children and the subtree widens when the parent's own drawing is wider.
    """
    if not phrase.children:
        xs[phrase.index] = left
        return left + right
    child_xs: dict = {}
    cursor = 0.0
    anchors = []
    for child in phrase.children:
        unit = units[child.index]
        sub: dict = {}
        width = _place(child, units, unit.left, unit.right, sub)
        for index, x in sub.items():
            child_xs[index] = x + cursor
        anchors.append(child_xs[child.index])
        cursor += width + _SIBLING_GAP
    span = cursor - _SIBLING_GAP
    anchor = 0.5 * (anchors[0] + anchors[-1])
    low = min(0.0, anchor - left)
    high = max(span, anchor + right)
    for index, x in child_xs.items():
        xs[index] = x - low
    xs[phrase.index] = anchor - low
    return high - low


@dataclass
class _Layout:
    """Where every phrase's factor is [pt]: x by phrase index (0: the H factor), y by tree depth."""

    units: dict
    x: dict
    depth: dict
    row_y: list
    row_down: list  # per row, how far its drawings reach below the factors

    def top_of(self, phrase: GraphPhrase) -> float:
        """Top of the phrase's highest drawing (where the edge from its parent ends)."""
        unit = self.units[phrase.index]
        y = self.row_y[self.depth[phrase.index]]
        if unit.grounding_size is None:
            return y + unit.phrase_size[1] / 2
        return y + unit.gamma_offset + unit.grounding_size[1]


def _layout(graph: GroundingGraph, units: dict, root_left: float, root_right: float) -> _Layout:
    depth = {}

    def visit(phrase, d):
        depth[phrase.index] = d
        for child in phrase.children:
            visit(child, d + 1)

    for clause in graph.clauses:
        visit(clause, 0)
    x: dict = {}
    root = GraphPhrase(0, "ROOT", (), None, None, children=graph.clauses)
    _place(root, units, root_left, root_right, x)
    # Every phrase of one depth has its factor on one line; a row is as tall as its tallest
    # member, so it never reaches into the next one.
    num_rows = max(depth.values()) + 1 if depth else 0
    ups, downs = [0.0] * num_rows, [0.0] * num_rows
    for index, d in depth.items():
        ups[d] = max(ups[d], units[index].up)
        downs[d] = max(downs[d], units[index].down)
    row_y, y = [], 0.0
    for d in range(num_rows):
        y -= ups[d] if d == 0 else downs[d - 1] + _ROW_GAP + ups[d]
        row_y.append(y)
    return _Layout(units, x, depth, row_y, downs)
