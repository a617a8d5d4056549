"""Drawing a grounding graph with matplotlib: the canvas, the phrases, the legend, the files."""

from __future__ import annotations

import io
from pathlib import Path

from matplotlib import rc_context
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle

from dgg_drake.grounding.parsing import PhraseNode
from dgg_drake.grounding.picture.graph import (
    GraphPhrase,
    GroundingGraph,
    grounding_graph,
)
from dgg_drake.grounding.picture.layout import (
    _h_lines,
    _Layout,
    _layout,
    _Line,
    _sub,
    _TextMeasure,
    _title_lines,
    _unit,
)
from dgg_drake.grounding.picture.style import (
    _ARM,
    _E_COLOURS,
    _E_RADIUS,
    _EDGE_COLOUR,
    _FACTOR_SIDE,
    _FONT_FAMILIES,
    _GROUNDING_COLOURS,
    _H_COLOURS,
    _LEGEND_MIN_WIDTH,
    _LINE_SPACING,
    _MARGIN,
    _PAD,
    _PHI_RADIUS,
    _PHI_TRUE_COLOURS,
    _PHI_WEAK_COLOURS,
    _PHRASE_COLOURS,
    _ROW_GAP,
    _SMALL_SIZE,
    _UNGROUNDED_COLOURS,
    _WEAK_PROBABILITY,
)

PICTURE_SUFFIXES = (".svg", ".png", ".pdf")
"""File types render_grounding_graph writes (chosen by the path's suffix)."""
PNG_DPI = 160


class _Canvas:
    """Draws into one Axes whose data units are points, and keeps the extent of what it drew."""

    def __init__(self, measure: _TextMeasure):
        self.measure = measure
        self.figure = Figure()
        self.axes = self.figure.add_axes((0, 0, 1, 1))
        self.axes.set_axis_off()
        self.left = self.bottom = float("inf")
        self.right = self.top = float("-inf")

    def _grow(self, x0, y0, x1, y1) -> None:
        self.left, self.bottom = min(self.left, x0), min(self.bottom, y0)
        self.right, self.top = max(self.right, x1), max(self.top, y1)

    def edge(self, points) -> None:
        xs, ys = zip(*points)
        self.axes.plot(xs, ys, color=_EDGE_COLOUR, linewidth=1.0, zorder=1)

    def elbow(self, x0, y0, x1, y1, bus_y) -> None:
        """From a factor at (x0, y0) down to a child's top at (x1, y1), across at bus_y."""
        self.edge([(x0, y0), (x0, bus_y), (x1, bus_y), (x1, y1)])

    def lines(self, lines: list[_Line], x, y_top, align: str = "center") -> None:
        """Text lines from y_top down, centred on x (or starting at x for align="left")."""
        cursor = y_top
        for line in lines:
            step = _LINE_SPACING * line.size
            weight = "bold" if line.bold else "normal"
            self.axes.text(
                x,
                cursor - step / 2,
                line.text,
                fontsize=line.size,
                color=line.colour,
                fontweight=weight,
                ha=align,
                va="center",
                family=_FONT_FAMILIES,
                parse_math=False,
                zorder=3,
            )
            width = self.measure.width(line)
            x0 = x - width / 2 if align == "center" else x
            self._grow(x0, cursor - step, x0 + width, cursor)
            cursor -= step

    def box(self, lines, x_centre, y_top, size, colours, rounded: bool) -> None:
        width, height = size
        x0, y0 = x_centre - width / 2, y_top - height
        style = "round,pad=0,rounding_size=6" if rounded else "square,pad=0"
        self.axes.add_patch(
            FancyBboxPatch(
                (x0, y0),
                width,
                height,
                boxstyle=style,
                facecolor=colours[0],
                edgecolor=colours[1],
                linewidth=1.1,
                zorder=2,
            )
        )
        self.lines(lines, x_centre, y_top - _PAD)
        self._grow(x0, y0, x0 + width, y_top)

    def factor(self, x, y, side: float = _FACTOR_SIDE) -> None:
        self.axes.add_patch(
            Rectangle(
                (x - side / 2, y - side / 2),
                side,
                side,
                facecolor="black",
                edgecolor="black",
                zorder=3,
            )
        )
        self._grow(x - side / 2, y - side / 2, x + side / 2, y + side / 2)

    def circle(self, x, y, radius, label: str, colours) -> None:
        self.axes.add_patch(Circle((x, y), radius, facecolor=colours[0], edgecolor=colours[1], linewidth=1.1, zorder=2))
        if label:
            self.axes.text(
                x,
                y,
                label,
                fontsize=_SMALL_SIZE,
                ha="center",
                va="center",
                family=_FONT_FAMILIES,
                parse_math=False,
                zorder=3,
            )
        self._grow(x - radius, y - radius, x + radius, y + radius)

    def finish(self) -> Figure:
        """Fits the figure to what was drawn, plus a margin; 1 data unit = 1 pt = 1/72 in."""
        left, bottom = self.left - _MARGIN, self.bottom - _MARGIN
        right, top = self.right + _MARGIN, self.top + _MARGIN
        self.axes.set_xlim(left, right)
        self.axes.set_ylim(bottom, top)
        self.figure.set_size_inches((right - left) / 72.0, (top - bottom) / 72.0)
        return self.figure


def _draw_phrase(canvas: _Canvas, layout: _Layout, phrase: GraphPhrase) -> None:
    """One phrase (lambda, and with a factor also gamma and phi), its edges down, its subtree."""
    unit = layout.units[phrase.index]
    d = layout.depth[phrase.index]
    x, y = layout.x[phrase.index], layout.row_y[d]
    phrase_w, phrase_h = unit.phrase_size
    if unit.grounding_size is None:
        canvas.box(
            unit.phrase_lines,
            x,
            y + phrase_h / 2,
            unit.phrase_size,
            _UNGROUNDED_COLOURS,
            rounded=False,
        )
        start_y = y - phrase_h / 2
    else:
        canvas.factor(x, y)
        canvas.edge([(x - _ARM, y), (x + _ARM, y)])
        canvas.box(
            unit.phrase_lines,
            x - _ARM - phrase_w / 2,
            y + phrase_h / 2,
            unit.phrase_size,
            _PHRASE_COLOURS,
            rounded=False,
        )
        gamma_bottom = y + unit.gamma_offset
        canvas.edge([(x, y), (x, gamma_bottom)])
        canvas.box(
            unit.grounding_lines,
            x,
            gamma_bottom + unit.grounding_size[1],
            unit.grounding_size,
            _GROUNDING_COLOURS,
            rounded=True,
        )
        weak = phrase.probability < _WEAK_PROBABILITY
        canvas.circle(
            x + _ARM + _PHI_RADIUS,
            y,
            _PHI_RADIUS,
            f"φ{_sub(phrase.index)}",
            _PHI_WEAK_COLOURS if weak else _PHI_TRUE_COLOURS,
        )
        start_y = y - _FACTOR_SIDE / 2
    bus_y = y - layout.row_down[d] - _ROW_GAP / 2
    for child in phrase.children:
        child_x = layout.x[child.index]
        canvas.elbow(x, start_y, child_x, layout.top_of(child), bus_y)
        _draw_phrase(canvas, layout, child)


def grounding_graph_figure(result, phrase_tree: PhraseNode | None = None) -> Figure:
    """A matplotlib Figure of the grounding graph (see the module docstring).

    Args:
        result: A GroundingResult, ClauseResult, their to_dict(), or a GroundingGraph.
        phrase_tree: Optionally the parsed tree (see grounding_graph).

    Returns:
        The Figure; its size in inches fits the graph (a point of the layout is 1/72 in).
    """
    graph = result if isinstance(result, GroundingGraph) else grounding_graph(result, phrase_tree)
    measure = _TextMeasure()
    units = {phrase.index: _unit(phrase, measure) for phrase in graph.phrases()}
    # The p(H | gamma_1, E) factor is the root of the layout: H above it, E to its right.
    h_lines = _h_lines(graph)
    h_w, h_h = measure.box(h_lines)
    layout = _layout(graph, units, max(h_w / 2, _FACTOR_SIDE), max(h_w / 2, _ARM + 2 * _E_RADIUS))
    canvas = _Canvas(measure)
    root_x, root_y = layout.x[0], _ROW_GAP + _FACTOR_SIDE / 2
    h_top = h_h
    if graph.clauses:
        canvas.factor(root_x, root_y)
        canvas.edge([(root_x, root_y), (root_x + _ARM, root_y)])
        canvas.circle(root_x + _ARM + _E_RADIUS, root_y, _E_RADIUS, "E", _E_COLOURS)
        canvas.edge([(root_x, root_y), (root_x, root_y + _ARM)])
        h_top = root_y + _ARM + h_h
        for clause in graph.clauses:
            canvas.elbow(
                root_x,
                root_y - _FACTOR_SIDE / 2,
                layout.x[clause.index],
                layout.top_of(clause),
                _ROW_GAP / 2,
            )
            _draw_phrase(canvas, layout, clause)
    canvas.box(h_lines, root_x, h_top, (h_w, h_h), _H_COLOURS, rounded=True)
    # The title above everything, the legend below.
    title = _title_lines(graph)
    title_height = sum(_LINE_SPACING * line.size for line in title)
    canvas.lines(title, canvas.left, canvas.top + 10 + title_height, align="left")
    _legend(canvas, canvas.left, canvas.bottom - 16, max(canvas.right - canvas.left, _LEGEND_MIN_WIDTH))
    return canvas.finish()


_LEGEND = (
    ("phrase", "λ word phrase (its own words)"),
    ("grounding", "γ chosen grounding, p = p(φ = true)"),
    ("phi", f"φ correspondence (red: p < {_WEAK_PROBABILITY:g})"),
    ("factor", "factor"),
    ("h", "H cost parameters"),
    ("e", "E environment (every factor reads it)"),
)


def _legend(canvas: _Canvas, x: float, y: float, width: float) -> None:
    """A sample of each node kind with what it means, in rows at most `width` wide from (x, y)."""
    cursor = x
    for kind, label in _LEGEND:
        line = _Line(label, _SMALL_SIZE)
        sample_width = 10 if kind in ("phi", "e") else 14
        if cursor > x and cursor + sample_width + 4 + canvas.measure.width(line) > x + width:
            cursor, y = x, y - 16
        if kind in ("phrase", "grounding", "h"):
            colours = {"phrase": _PHRASE_COLOURS, "grounding": _GROUNDING_COLOURS, "h": _H_COLOURS}[kind]
            canvas.box([], cursor + 7, y + 5, (14, 10), colours, rounded=kind != "phrase")
        elif kind in ("phi", "e"):
            canvas.circle(cursor + 5, y, 5, "", _PHI_TRUE_COLOURS if kind == "phi" else _E_COLOURS)
        else:
            canvas.factor(cursor + 7, y)
        cursor += sample_width + 4
        canvas.lines([line], cursor, y + _LINE_SPACING * line.size / 2, align="left")
        cursor += canvas.measure.width(line) + 14


def _rc():
    # Text stays text in the SVG (searchable, selectable, small) rather than glyph outlines.
    return rc_context({"svg.fonttype": "none", "font.family": _FONT_FAMILIES, "svg.hashsalt": "dgg-drake"})


def grounding_graph_svg(result, phrase_tree: PhraseNode | None = None) -> str:
    """The grounding graph as SVG text (e.g. for IPython.display.SVG).

    Args:
        result: A GroundingResult, ClauseResult, their to_dict(), or a GroundingGraph.
        phrase_tree: Optionally the parsed tree (see grounding_graph).
    """
    with _rc():
        figure = grounding_graph_figure(result, phrase_tree)
        buffer = io.StringIO()
        figure.savefig(buffer, format="svg", metadata={"Date": None})
    return buffer.getvalue()


def render_grounding_graph(result, path: str | Path, phrase_tree: PhraseNode | None = None) -> None:
    """Draws the grounding graph of a grounded command into a file.

    Args:
        result: A GroundingResult or ClauseResult from Grounder.ground (or their to_dict()).
        path: Output file; its suffix picks the format: .svg, .png (PNG_DPI = 160 dpi) or .pdf.
            Missing parent folders are created.
        phrase_tree: Optionally the parsed tree (see grounding_graph).

    Raises:
        ValueError: An unsupported suffix, or a result that cannot be drawn (see grounding_graph).
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in PICTURE_SUFFIXES:
        raise ValueError(
            f"grounding graph file {str(path)!r}: unsupported type {suffix or '(no suffix)'!r}; "
            f"expected one of {', '.join(PICTURE_SUFFIXES)}"
        )
    with _rc():
        figure = grounding_graph_figure(result, phrase_tree)
        path.parent.mkdir(parents=True, exist_ok=True)
        options = {"metadata": {"Date": None}} if suffix in (".svg", ".pdf") else {"dpi": PNG_DPI}
        figure.savefig(path, format=suffix[1:], **options)
