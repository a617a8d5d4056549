"""A grounded command as HTML tables (phrases, clauses, H), to show beside its picture."""

from __future__ import annotations

import html

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding.picture.graph import (
    _result_summary,
    grounding_graph,
    result_dict,
)
from dgg_drake.grounding.picture.layout import (
    _sub,
)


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
        caption = "Cost parameters H" if graph.understood else "Cost parameters H (best guess; not understood)"
        parts.append(_html_table(caption, ["field", "value"], _cost_rows(H)))
    return "\n".join(parts)


def _clause_fields(result) -> list[dict]:
    """The dict of every clause of `result` (any form result_dict accepts), alternatives as (name, p)."""
    result = result_dict(result)
    return [
        dict(c, alternatives=[(a["object"], a["probability"]) for a in c.get("alternatives", ())])
        for c in result.get("clauses", [result])
    ]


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
