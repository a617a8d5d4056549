"""DGG pictures (dgg_drake/grounding/picture/): structure, files, readability, errors."""

from __future__ import annotations

import json
from xml.etree import ElementTree

import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.patches import Patch

from dgg_drake.grounding import Grounder
from dgg_drake.grounding.picture import (
    GroundingGraph,
    grounding_graph,
    grounding_graph_figure,
    grounding_graph_svg,
    grounding_summary_html,
    render_grounding_graph,
)

SVG_NAMESPACE = "{http://www.w3.org/2000/svg}"
LONG_COMMAND = "pick up the second green block from your right and put it slowly on the plate next to the cup"


@pytest.fixture(scope="module")
def grounder() -> Grounder:
    return Grounder.load()


@pytest.fixture(scope="module")
def put_cup(grounder, kitchen):
    return grounder.ground("put the cup on the table", kitchen())


def _svg_text(svg: str) -> str:
    """All text of an SVG document, one space between its text elements, in document order."""
    root = ElementTree.fromstring(svg)
    return " ".join(element.text for element in root.iter(f"{SVG_NAMESPACE}text") if element.text)


# -- structure --------------------------------------------------------------------------------------


def test_graph_follows_the_parse_tree_and_the_chosen_groundings(put_cup):
    graph = grounding_graph(put_cup)
    assert isinstance(graph, GroundingGraph)
    (clause,) = graph.clauses
    # (VP put (NP the (NOUN cup)) (PP on (NP the (NOUN table)))), numbered parents first.
    assert (clause.kind, clause.words) == ("VP", ("put",))
    assert [c.kind for c in clause.children] == ["NP", "PP"]
    assert [c.kind for c in clause.children[1].children] == ["NP"]
    phrases = graph.phrases()
    assert [p.index for p in phrases] == list(range(1, len(put_cup.phrases) + 1))
    assert [p.grounding for p in phrases] == [entry["grounding"] for entry in put_cup.phrases]
    assert [p.probability for p in phrases] == [entry["probability"] for entry in put_cup.phrases]
    assert phrases[0].grounding == "Command(place)"
    assert clause.children[0].grounding == "Object(cup)"
    # One factor per phrase plus p(H | gamma_1, E).
    assert graph.num_factors == len(put_cup.phrases) + 1
    # The object phrase carries the clause's alternatives; no other phrase does.
    assert clause.children[0].alternatives == put_cup.alternatives
    assert all(not p.alternatives for p in phrases if p is not clause.children[0])
    assert graph.cost_parameters == put_cup.cost_parameters
    assert graph.latent_keys == (put_cup.clauses[0].latent_key,)


def test_every_clause_is_a_tree_under_the_root(grounder, kitchen):
    result = grounder.ground("move the can on the table, but don't put it on the book", kitchen())
    graph = grounding_graph(result)
    assert [c.kind for c in graph.clauses] == ["VP", "NEG"]
    assert graph.clauses[1].children[0].kind == "VP"
    assert len(graph.phrases()) == len(result.phrases)
    assert graph.latent_keys == tuple(c.latent_key for c in result.clauses)
    assert graph.num_factors == len(result.phrases) + 1


def test_a_dict_read_back_from_json_gives_the_same_graph(grounder, put_cup, cluttered_blocks):
    result = grounder.ground("pick up one of the blue objects", cluttered_blocks())
    for r in (put_cup, result):
        assert grounding_graph(json.loads(json.dumps(r.to_dict()))) == grounding_graph(r)


def test_a_clause_result_alone_can_be_drawn(grounder, kitchen):
    result = grounder.ground("pick up the red block and put it on the plate", kitchen())
    graph = grounding_graph(result.clauses[1])
    assert [p.grounding for p in graph.phrases()] == [e["grounding"] for e in result.clauses[1].phrases]
    assert "Object(plate)" in _svg_text(grounding_graph_svg(result.clauses[1]))


def test_the_parsed_tree_may_be_passed_and_must_be_the_chosen_one(grounder, put_cup):
    tree = grounder.parse("put the cup on the table").root
    assert tree.bracketed() == put_cup.parse
    assert grounding_graph(put_cup, phrase_tree=tree) == grounding_graph(put_cup)
    other = grounder.parse("pick up the cup").root
    with pytest.raises(ValueError, match="phrase_tree"):
        grounding_graph(put_cup, phrase_tree=other)


# -- files ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, scene",
    [
        ("put the cup on the table", "kitchen"),
        ("don't put it there", "kitchen"),
        ("pick up one of the blue objects", "cluttered_blocks"),
    ],
)
def test_svg_file_is_xml_with_every_phrase_and_grounding(grounder, tmp_path, text, scene, request):
    result = grounder.ground(text, request.getfixturevalue(scene)())
    path = tmp_path / "dgg.svg"
    render_grounding_graph(result, str(path))
    svg = path.read_text(encoding="utf-8")
    words = _svg_text(svg)  # raises if the file is not well-formed XML
    assert ElementTree.fromstring(svg).tag == f"{SVG_NAMESPACE}svg"
    assert result.phrases
    for entry in result.phrases:
        assert f"“{entry['words']}”" in words
        assert f"= {entry['grounding']}" in words
        assert f"p = {entry['probability']:.3f}" in words
    assert "H cost parameters" in words
    assert text in words  # the title


def test_png_and_pdf_are_written(put_cup, tmp_path):
    png = tmp_path / "sub" / "dgg.png"
    render_grounding_graph(put_cup, png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    pdf = tmp_path / "dgg.pdf"
    render_grounding_graph(put_cup, pdf)
    assert pdf.read_bytes()[:5] == b"%PDF-"


def test_not_understood_text_is_drawn_with_its_reason(grounder, tmp_path, kitchen):
    for text in ("", "asdf qwer zxcv", "banana " * 70):
        result = grounder.ground(text, kitchen())
        assert not result.understood
        words = _svg_text(grounding_graph_svg(result))
        assert "not understood" in words
        assert result.reason in " ".join(words.split())


def test_summary_tables_list_groundings_alternatives_and_h(grounder, cluttered_blocks, kitchen):
    result = grounder.ground("pick up one of the blue objects", cluttered_blocks())
    page = grounding_summary_html(result)
    root = ElementTree.fromstring(f"<div>{page}</div>")  # well-formed, so it displays as written
    cells = [" ".join(cell.itertext()) for cell in root.iter("td")]
    for entry in result.phrases:
        assert entry["grounding"] in cells
        assert f"{entry['probability']:.3f}" in cells
    assert result.alternatives
    assert any(all(f"{name} ({p:.3f})" in cell for name, p in result.alternatives) for cell in cells)
    assert "target_position" in cells and "repulsion_sources" in cells
    x, y, z = result.cost_parameters.target_position
    assert f"({x:.3f}, {y:.3f}, {z:.3f}) [m]" in cells
    junk = grounder.ground("asdf qwer zxcv", kitchen())
    page = grounding_summary_html(junk)
    assert "not understood" in page
    assert ("H: none" in page) if junk.cost_parameters is None else ("best guess; not understood" in page)


# -- readability ------------------------------------------------------------------------------------


def _boxes_overlap(a, b, tolerance=0.5) -> bool:
    return a.x0 + tolerance < b.x1 and b.x0 + tolerance < a.x1 and a.y0 + tolerance < b.y1 and b.y0 + tolerance < a.y1


@pytest.mark.parametrize("text", ["put the cup on the table", LONG_COMMAND])
def test_no_two_labels_or_nodes_overlap(grounder, text, kitchen):
    """Every text's drawn extent and every node shape are disjoint, and all lie inside the figure."""
    result = grounder.ground(text, kitchen())
    assert len(text.split()) <= 20
    figure = grounding_graph_figure(result)
    renderer = FigureCanvasAgg(figure).get_renderer()
    axes = figure.axes[0]
    texts = [t.get_window_extent(renderer) for t in axes.texts]
    shapes = [p.get_window_extent(renderer) for p in axes.patches if isinstance(p, Patch)]
    assert len(texts) > 3 * len(result.phrases)
    for group in (texts, shapes):
        for i in range(len(group)):
            for j in range(i + 1, len(group)):
                assert not _boxes_overlap(group[i], group[j]), (i, j, group[i], group[j])
    width, height = figure.canvas.get_width_height()
    for box in texts + shapes:
        assert box.x0 >= 0 and box.y0 >= 0 and box.x1 <= width and box.y1 <= height


# -- errors ---------------------------------------------------------------------------------------------


def test_bad_inputs_are_value_errors(put_cup, tmp_path):
    with pytest.raises(ValueError, match=r"'\.gif'.*\.svg, \.png, \.pdf"):
        render_grounding_graph(put_cup, tmp_path / "dgg.gif")
    with pytest.raises(ValueError, match="expected a GroundingResult"):
        grounding_graph("put the cup on the table")
    with pytest.raises(ValueError, match="lacks the key"):
        grounding_graph({"clauses": []})
    broken = put_cup.to_dict()
    broken["clauses"][0]["parse"] = "(VP put (NP the"
    with pytest.raises(ValueError, match=r"clauses\[0\]\.parse"):
        grounding_graph(broken)
    mismatched = put_cup.to_dict()
    mismatched["clauses"][0]["phrases"] = mismatched["clauses"][0]["phrases"][:-1]
    with pytest.raises(ValueError, match="no phrase entry"):
        grounding_graph(mismatched)
    with pytest.raises(ValueError, match="phrase_tree must be a PhraseNode"):
        grounding_graph(put_cup, phrase_tree="(S)")
