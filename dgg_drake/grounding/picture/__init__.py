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

Modules: `graph` (the data drawn, read from a result), `layout` (box texts, sizes, tree layout),
`style` (fonts, sizes, colours), `drawing` (matplotlib: figure, SVG, files), `tables` (HTML).
"""

from dgg_drake.grounding.picture.drawing import (
    PICTURE_SUFFIXES,
    PNG_DPI,
    grounding_graph_figure,
    grounding_graph_svg,
    render_grounding_graph,
)
from dgg_drake.grounding.picture.graph import GraphPhrase, GroundingGraph, grounding_graph
from dgg_drake.grounding.picture.tables import grounding_summary_html

__all__ = [
    "PICTURE_SUFFIXES",
    "PNG_DPI",
    "GraphPhrase",
    "GroundingGraph",
    "grounding_graph",
    "grounding_graph_figure",
    "grounding_graph_svg",
    "grounding_summary_html",
    "render_grounding_graph",
]
