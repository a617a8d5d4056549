"""Pictures of a command's Dynamic Grounding Graph, drawn like the paper's Fig. 3.

    result = Grounder.load().ground("put the cup on the table", world)
    render_grounding_graph(result, "dgg.svg")          # or .png / .pdf
    svg_text = grounding_graph_svg(result)             # e.g. for IPython.display.SVG
    tables = grounding_summary_html(result)            # phrases, clauses and H as HTML tables
    graph = grounding_graph(result)                    # the data drawn: phrase tree, labels, p

For every word phrase lambda_i of the parse tree the picture has its grounding node gamma_i (the
label of the grounding inference chose and p(phi_i = true), the probability the factor gives that
the phrase means it), its correspondence node phi_i, and the factor that joins lambda_i, gamma_i,
phi_i and the children's groundings gamma_ij. Above the clause roots sits the factor
p(H | gamma_1, E) with the cost parameters H it gives. The nodes are laid out as the parse tree,
parents above children; the object phrase of each clause also lists its next most probable objects.

Drawn with matplotlib only (no Graphviz binary), so it works on any machine pip can install the
project on. Lengths inside the layout are points (1/72 in): the axes span the figure exactly, so a
data unit is a point and the text sizes measured with the Agg renderer fit the boxes.

The Greek names follow the paper (lambda, gamma, phi, H, E).
"""

from __future__ import annotations

import html
import io
import textwrap
from dataclasses import dataclass
from pathlib import Path

from matplotlib import rc_context
from matplotlib.backends.backend_agg import RendererAgg
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding.dgg import MIN_PHRASE_PROBABILITY, ClauseResult, GroundingResult
from dgg_drake.grounding.inference import GROUNDED_KINDS
from dgg_drake.grounding.parsing import PhraseNode

PICTURE_SUFFIXES = (".svg", ".png", ".pdf")
"""File types render_grounding_graph writes (chosen by the path's suffix)."""
PNG_DPI = 160

# Sizes [pt].
_FONT_FAMILY = "DejaVu Sans"  # ships with matplotlib, so measured widths match the drawing
# What text asks for: DejaVu Sans (what Agg measured and draws), and in an SVG shown where it is
# not installed, the browser's sans-serif rather than its default serif.
_FONT_FAMILIES = [_FONT_FAMILY, "sans-serif"]
_MAIN_SIZE = 9.0
_SMALL_SIZE = 7.5
_TITLE_SIZE = 11.0
_LINE_SPACING = 1.3
_PAD = 4.5
_WRAP_CHARS = 26
_MAX_GROUNDING_LINES = 4
_MAX_PHRASE_LINES = 6  # a 60-word fragment still gives a box of sensible size
_MAX_TITLE_LINES = 3
_FACTOR_SIDE = 7.0
_PHI_RADIUS = 10.0
_E_RADIUS = 10.0
_ARM = 14.0  # factor centre to the lambda box and the phi circle (and the H box)
_GAMMA_CLEARANCE = 7.0  # gamma box above the taller of the lambda box and the phi circle
_LEGEND_MIN_WIDTH = 420.0
_SIBLING_GAP = 18.0
_ROW_GAP = 34.0
_MARGIN = 12.0

# Colours per node kind (fill, edge).
_PHRASE_COLOURS = ("#fff3c4", "#a07800")
_UNGROUNDED_COLOURS = ("#eeeeee", "#999999")
_GROUNDING_COLOURS = ("#dbe8ff", "#1f4fbf")
_PHI_TRUE_COLOURS = ("#d6f5d6", "#237a23")
_PHI_WEAK_COLOURS = ("#ffd6d6", "#b22222")
_H_COLOURS = ("#ffe2c2", "#c05a00")
_E_COLOURS = ("#e6e6e6", "#555555")
_EDGE_COLOUR = "#555555"
_MUTED = "#666666"
_WEAK_PROBABILITY = MIN_PHRASE_PROBABILITY  # phi is drawn red below this p(phi = true)

_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


@dataclass(frozen=True)
class GraphPhrase:
    """One word phrase lambda_i of a grounding graph with what inference chose for it.

    Attributes:
        index: i of lambda_i, gamma_i, phi_i: 1-based, parents before children, across clauses.
        kind: The phrase's node kind (VP, NP, PP, ...; see parsing.py).
        words: The phrase's own words (its children's are not included).
        grounding: Label of the chosen grounding gamma_i, or None if the phrase has no factor
            (a kind inference does not ground).
        probability: p(phi_i = true) of its factor at the chosen groundings, or None.
        children: Child phrases, in word order.
        alternatives: For the object phrase of a clause: other objects it may mean, best first,
            with their probabilities (ClauseResult.alternatives); empty otherwise.
        ambiguous: For the object phrase: the second-best object is nearly as probable.
    """

    index: int
    kind: str
    words: tuple[str, ...]
    grounding: str | None
    probability: float | None
    children: tuple[GraphPhrase, ...] = ()
    alternatives: tuple[tuple[str, float], ...] = ()
    ambiguous: bool = False

    def walk(self):
        """This phrase and all below it, parents before children."""
        yield self
        for child in self.children:
            yield from child.walk()


@dataclass(frozen=True)
class GroundingGraph:
    """What a picture shows: the clause trees, H and the command's summary.

    Attributes:
        text: The command.
        understood: Whether the Grounder understood it; reason: why not ("" if it did).
        probability: Product of the clauses' p(all phi = true).
        dgg_ms: Grounding time [ms], or None if unknown (a clause result alone).
        clauses: The root phrase of every clause, in the order said.
        latent_keys: Per clause, the root-grounding key H was drawn from ("" if none).
        cost_parameters: H of the command, or None.
    """

    text: str
    understood: bool
    reason: str
    probability: float
    dgg_ms: float | None
    clauses: tuple[GraphPhrase, ...]
    latent_keys: tuple[str, ...]
    cost_parameters: CostParameters | None

    def phrases(self) -> list[GraphPhrase]:
        """Every phrase, clause by clause, parents before children."""
        return [phrase for clause in self.clauses for phrase in clause.walk()]

    @property
    def num_factors(self) -> int:
        """Factors drawn: one per grounded phrase, plus p(H | gamma_1, E) if there is a clause."""
        grounded = sum(1 for phrase in self.phrases() if phrase.grounding is not None)
        return grounded + (1 if self.clauses else 0)


# -- from a result to a GroundingGraph -------------------------------------------------------------


def grounding_graph(result, phrase_tree: PhraseNode | None = None) -> GroundingGraph:
    """The grounding graph of a grounded command, ready to draw.

    Args:
        result: A GroundingResult or ClauseResult (Grounder.ground), or the dict their
            to_dict() gives (e.g. read back from `dgg-drake ground --json` output).
        phrase_tree: Optionally the phrase tree itself (a PhraseNode: the S root, or the clause for
            a single-clause command). Without it the tree is read from the result's bracketed
            parse, which holds the same information; with it, it must be that tree.

    Returns:
        The GroundingGraph.

    Raises:
        ValueError: `result` is none of the accepted types, its phrases do not match its parse,
            or `phrase_tree` is not the tree the result was grounded on.
    """
    summary = _result_summary(result)
    if phrase_tree is not None:
        _check_phrase_tree(phrase_tree, summary)
    counter = [0]
    clauses = []
    for number, clause in enumerate(summary["clauses"]):
        tree = _parse_bracketed(clause["parse"], f"clauses[{number}].parse")
        phrases = list(clause["phrases"])
        object_node = _object_phrase(tree)
        root = _graph_phrase(tree, True, phrases, counter, object_node, clause, number)
        if phrases:
            raise ValueError(
                f"clauses[{number}]: {len(phrases)} phrase(s) left over after matching the parse "
                f"{clause['parse']!r} (first: {phrases[0]})"
            )
        clauses.append(root)
    return GroundingGraph(
        text=summary["text"],
        understood=summary["understood"],
        reason=summary["reason"],
        probability=summary["probability"],
        dgg_ms=summary["dgg_ms"],
        clauses=tuple(clauses),
        latent_keys=tuple(c["latent_key"] for c in summary["clauses"]),
        cost_parameters=summary["cost_parameters"],
    )


def _result_summary(result) -> dict:
    """The fields a picture needs, from any accepted form of a result."""
    if isinstance(result, GroundingResult):
        return {
            "text": result.text,
            "understood": result.understood,
            "reason": result.reason,
            "probability": result.probability,
            "dgg_ms": result.dgg_ms,
            "parse": result.parse,
            "cost_parameters": result.cost_parameters,
            "clauses": [_clause_summary(c) for c in result.clauses],
        }
    if isinstance(result, ClauseResult):
        return {
            "text": result.text,
            "understood": result.understood,
            "reason": "",
            "probability": result.probability,
            "dgg_ms": None,
            "parse": result.parse,
            "cost_parameters": result.cost_parameters,
            "clauses": [_clause_summary(result)],
        }
    if isinstance(result, dict):
        try:
            if "clauses" in result:
                return {
                    "text": str(result["text"]),
                    "understood": bool(result["understood"]),
                    "reason": str(result.get("reason", "")),
                    "probability": float(result["probability"]),
                    "dgg_ms": result.get("dgg_ms"),
                    "parse": str(result["parse"]),
                    "cost_parameters": _cost_parameters_from_dict(result.get("cost_parameters")),
                    "clauses": [_clause_summary_from_dict(c) for c in result["clauses"]],
                }
            return {
                "text": str(result["text"]),
                "understood": bool(result["understood"]),
                "reason": "",
                "probability": float(result["probability"]),
                "dgg_ms": None,
                "parse": str(result["parse"]),
                "cost_parameters": _cost_parameters_from_dict(result.get("cost_parameters")),
                "clauses": [_clause_summary_from_dict(result)],
            }
        except KeyError as error:
            raise ValueError(
                f"grounding result dict lacks the key {error}; expected the dict of "
                "GroundingResult.to_dict() or ClauseResult.to_dict()"
            ) from error
    raise ValueError(
        f"cannot draw a grounding graph of a {type(result).__name__}; expected a GroundingResult, "
        "a ClauseResult or the dict of their to_dict()"
    )


def _clause_summary(clause: ClauseResult) -> dict:
    return {
        "parse": clause.parse,
        "phrases": clause.phrases,
        "alternatives": clause.alternatives,
        "ambiguous": clause.ambiguous,
        "latent_key": clause.latent_key,
    }


def _clause_summary_from_dict(clause: dict) -> dict:
    alternatives = tuple(
        (str(a["object"]), float(a["probability"])) for a in clause.get("alternatives", ())
    )
    return {
        "parse": str(clause["parse"]),
        "phrases": tuple(clause["phrases"]),
        "alternatives": alternatives,
        "ambiguous": bool(clause.get("ambiguous", False)),
        "latent_key": str(clause.get("latent_key", "")),
    }


def _cost_parameters_from_dict(value) -> CostParameters | None:
    if value is None:
        return None
    if not isinstance(value, dict) or "vector" not in value:
        raise ValueError("cost_parameters of a result dict must be null or have a 'vector' entry")
    return CostParameters.from_vector(value["vector"])


def _check_phrase_tree(phrase_tree, summary: dict) -> None:
    if not isinstance(phrase_tree, PhraseNode):
        raise ValueError(f"phrase_tree must be a PhraseNode, got {type(phrase_tree).__name__}")
    given = phrase_tree.bracketed()
    accepted = [summary["parse"]]
    if len(summary["clauses"]) == 1:
        accepted.append(summary["clauses"][0]["parse"])
    if given not in accepted:
        raise ValueError(
            f"phrase_tree {given} is not the tree the result was grounded on ({summary['parse']}); "
            "pass the tree of the chosen parse, or none"
        )


def _parse_bracketed(text: str, field: str) -> PhraseNode:
    """PhraseNode.bracketed() read back: "(KIND word ... (CHILD ...) ...)" -> PhraseNode.

    Kinds, own words and children are what a picture needs; tags and token indices are not
    kept in the bracketing and are left empty.
    """
    tokens = text.replace("(", " ( ").replace(")", " ) ").split()
    position = 0

    def node() -> PhraseNode:
        nonlocal position
        if position + 1 >= len(tokens) or tokens[position] != "(" or tokens[position + 1] in "()":
            raise ValueError(
                f"{field} {text!r} is not a bracketed phrase tree like '(VP put (NP it))'"
            )
        kind = tokens[position + 1]
        position += 2
        words, children = [], []
        while position < len(tokens) and tokens[position] != ")":
            if tokens[position] == "(":
                children.append(node())
            elif children:
                raise ValueError(f"{field} {text!r}: a word after a child phrase in {kind}")
            else:
                words.append(tokens[position])
                position += 1
        if position >= len(tokens):
            raise ValueError(f"{field} {text!r}: unbalanced parentheses")
        position += 1
        return PhraseNode(kind, tuple(words), children=tuple(children))

    root = node()
    if position != len(tokens):
        raise ValueError(f"{field} {text!r}: text after the tree")
    return root


def _object_phrase(clause: PhraseNode) -> PhraseNode | None:
    """The clause's object noun phrase: the first NP under its verb phrase (as dgg.py reads it)."""
    verb_phrase = next((n for n in clause.walk() if n.kind == "VP"), None)
    if verb_phrase is None:
        return None
    return next((c for c in verb_phrase.children if c.kind == "NP"), None)


def _graph_phrase(
    node: PhraseNode,
    grounded: bool,
    phrases: list,
    counter: list,
    object_node,
    clause: dict,
    number: int,
) -> GraphPhrase:
    """Pairs the clause's phrases (inference's order: grounded nodes, parents first) with the tree."""
    counter[0] += 1
    index = counter[0]
    grounding = probability = None
    if grounded:
        if not phrases:
            raise ValueError(
                f"clauses[{number}]: no phrase entry for {node.kind} {' '.join(node.words)!r}"
            )
        entry = phrases.pop(0)
        if entry.get("kind") != node.kind or entry.get("words") != " ".join(node.words):
            raise ValueError(
                f"clauses[{number}]: phrase entry {entry} does not match the parse's "
                f"{node.kind} {' '.join(node.words)!r}"
            )
        grounding = str(entry["grounding"])
        probability = float(entry["probability"])
    children = tuple(
        _graph_phrase(
            child,
            grounded and child.kind in GROUNDED_KINDS,
            phrases,
            counter,
            object_node,
            clause,
            number,
        )
        for child in node.children
    )
    is_object = node is object_node
    return GraphPhrase(
        index=index,
        kind=node.kind,
        words=node.words,
        grounding=grounding,
        probability=probability,
        children=children,
        alternatives=tuple(clause["alternatives"]) if is_object else (),
        ambiguous=bool(clause["ambiguous"]) if is_object else False,
    )


# -- drawing --------------------------------------------------------------------------------------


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
            font = FontProperties(
                family=_FONT_FAMILY, size=line.size, weight="bold" if line.bold else "normal"
            )
            width, _, _ = self._renderer.get_text_width_height_descent(
                line.text, font, ismath=False
            )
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
    keys = [
        f"{key} (γ{_sub(clause.index)})"
        for key, clause in zip(graph.latent_keys, graph.clauses)
        if key
    ]
    if keys:
        text = "p(H | γ, E) of " + " + ".join(keys)
        lines.extend(_Line(line, _SMALL_SIZE) for line in _wrap(text, width=40))
    H = graph.cost_parameters
    if H is None:
        lines.append(_Line("none", _SMALL_SIZE, _MUTED))
        return lines
    if not graph.understood:
        lines.append(_Line("best guess (not understood)", _SMALL_SIZE, _PHI_WEAK_COLOURS[1]))
    lines.extend(
        _Line(line, _SMALL_SIZE)
        for line in _wrap("terms: " + ", ".join(H.active_terms()), width=40)
    )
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
        self.axes.add_patch(
            Circle(
                (x, y), radius, facecolor=colours[0], edgecolor=colours[1], linewidth=1.1, zorder=2
            )
        )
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
    _legend(
        canvas, canvas.left, canvas.bottom - 16, max(canvas.right - canvas.left, _LEGEND_MIN_WIDTH)
    )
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
            colours = {"phrase": _PHRASE_COLOURS, "grounding": _GROUNDING_COLOURS, "h": _H_COLOURS}[
                kind
            ]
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
    return rc_context(
        {"svg.fonttype": "none", "font.family": _FONT_FAMILIES, "svg.hashsalt": "dgg-drake"}
    )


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


# -- tables ---------------------------------------------------------------------------------------------


def grounding_summary_html(result) -> str:
    """HTML tables of a grounded command, to show next to its picture (e.g. in a notebook).

    Three tables: every phrase lambda_i with its chosen grounding gamma_i and p(phi_i = true); every
    clause with what it was understood to say (command, object and the other objects the object
    phrase may mean with their probabilities, reference, relation, avoid, ...); and the cost
    parameters H, one row per field with its unit.

    Args:
        result: A GroundingResult, ClauseResult or the dict of their to_dict().

    Returns:
        An HTML fragment (escaped; no scripts, no styles beyond inline ones).
    """
    graph = grounding_graph(result)
    summary = _result_summary(result)
    parts = [
        f"<p><b>{_escape(graph.text)}</b>: "
        + ("understood" if graph.understood else f"not understood ({_escape(graph.reason)})")
        + f", p(all φ = true) = {graph.probability:.3f}"
        + (f", {graph.dgg_ms:.1f} ms" if graph.dgg_ms is not None else "")
        + "</p>"
    ]
    rows = []
    for phrase in graph.phrases():
        rows.append(
            [
                f"λ{_sub(phrase.index)}",
                phrase.kind,
                " ".join(phrase.words),
                "" if phrase.grounding is None else phrase.grounding,
                "" if phrase.probability is None else f"{phrase.probability:.3f}",
            ]
        )
    parts.append(
        _html_table(
            "Phrases and their groundings",
            ["λ", "kind", "words", "grounding γ", "p(φ = true)"],
            rows,
        )
    )
    clause_rows = []
    for number, clause in enumerate(_clause_fields(result)):
        alternatives = ", ".join(f"{name} ({p:.3f})" for name, p in clause.get("alternatives", ()))
        clause_rows.append(
            [
                str(number + 1),
                clause.get("text", ""),
                ("not " if clause.get("negated") else "") + str(clause.get("command")),
                str(clause.get("object")),
                alternatives + (" — ambiguous" if clause.get("ambiguous") else ""),
                str(clause.get("relation")),
                str(clause.get("reference")),
                ", ".join(clause.get("avoid", ())),
                "yes" if clause.get("understood") else "no",
            ]
        )
    parts.append(
        _html_table(
            "Clauses",
            [
                "#",
                "text",
                "command",
                "object",
                "other objects it may mean",
                "relation",
                "reference",
                "avoid",
                "understood",
            ],
            clause_rows,
        )
    )
    H = summary["cost_parameters"]
    if H is None:
        parts.append("<p>H: none</p>")
    else:
        caption = (
            "Cost parameters H"
            if graph.understood
            else "Cost parameters H (best guess; not understood)"
        )
        parts.append(_html_table(caption, ["field", "value"], _cost_rows(H)))
    return "\n".join(parts)


def _clause_fields(result) -> list[dict]:
    if isinstance(result, GroundingResult):
        return [_clause_dict(c) for c in result.clauses]
    if isinstance(result, ClauseResult):
        return [_clause_dict(result)]
    if isinstance(result, dict):
        clauses = result.get("clauses", [result])
        return [
            dict(
                c, alternatives=[(a["object"], a["probability"]) for a in c.get("alternatives", ())]
            )
            for c in clauses
        ]
    raise ValueError(f"cannot tabulate a {type(result).__name__}")


def _clause_dict(clause: ClauseResult) -> dict:
    return {
        "text": clause.text,
        "negated": clause.negated,
        "command": clause.command,
        "object": clause.object,
        "alternatives": clause.alternatives,
        "ambiguous": clause.ambiguous,
        "relation": clause.relation,
        "reference": clause.reference,
        "avoid": clause.avoid,
        "understood": clause.understood,
    }


_COST_UNITS = {
    "target_position": "m",
    "target_orientation": "quaternion wxyz",
    "target_upvector": "unit vector",
    "target_velocity": "m/s",
    "max_speed": "m/s",
    "speed_zone_center": "m",
    "speed_zone_radius": "m",
    "repulsion_constant": "1/m",
    "repulsion_sources": "m",
}


def _cost_rows(H: CostParameters) -> list[list[str]]:
    rows = []
    for name, value in H.to_dict().items():
        if isinstance(value, list) and not value:
            text = "none"
        elif isinstance(value, list):
            if isinstance(value[0], list):
                text = "; ".join("(" + ", ".join(f"{v:.3f}" for v in row) + ")" for row in value)
            else:
                text = "(" + ", ".join(f"{v:.3f}" for v in value) + ")"
        else:
            text = f"{value:.3f}"
        unit = _COST_UNITS.get(name)
        rows.append([name, text + (f" [{unit}]" if unit else "")])
    return rows


def _escape(value) -> str:
    return html.escape(str(value), quote=True)


def _html_table(caption: str, header: list[str], rows: list[list[str]]) -> str:
    lines = [
        f'<table><caption style="text-align:left"><b>{_escape(caption)}</b></caption>',
        "<tr>" + "".join(f"<th>{_escape(h)}</th>" for h in header) + "</tr>",
    ]
    for row in rows:
        lines.append("<tr>" + "".join(f"<td>{_escape(v)}</td>" for v in row) + "</tr>")
    lines.append("</table>")
    return "\n".join(lines)
