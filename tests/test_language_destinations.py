"""A place phrase after the destination describes the destination's landmark, and a negated place said
after a comma is one to avoid.

"put it on the plate beside the blue block": the plate is the one beside the blue block, not a second
place of the verb (read so, the last phrase won: the block was put beside the blue block). The parser
offers both readings (`clause_parser.landmark_attachment`) and the grounder keeps the better grounded
one, so the learned factors decide. "put it down somewhere, just not in the bowl": the stressed
"just not" starts a negated clause (it was dropped, and the bowl became the destination).
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.clause_parser import landmark_attachment
from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def two_plates(make_world):
    # Two plates, one beside the blue block and one beside the orange block; the held block goes on one.
    return make_world(
        [
            ("held", "block", "red", (0.6, 0.0)),
            ("plate_a", "plate", "white", (0.85, 0.3)),
            ("blue_block", "block", "blue", (0.85, 0.48)),
            ("plate_b", "plate", "white", (0.85, -0.3)),
            ("orange_block", "block", "orange", (0.85, -0.48)),
            ("bowl", "bowl", "white", (0.7, 0.0)),
        ],
        holding="held",
    )


@pytest.mark.parametrize(
    ("text", "plate"),
    [
        ("put it on the plate beside the blue block", "plate_a"),
        ("put it on the plate next to the orange block", "plate_b"),
    ],
)
def test_a_place_phrase_after_the_destination_says_which_landmark(grounder, two_plates, text, plate):
    result = grounder.ground(text, two_plates)
    assert result.understood and not result.ambiguous
    assert (result.command, result.reference, result.relation) == ("place", plate, "on")


def test_the_landmark_reading_is_an_alternative_the_grounder_chooses_between(grounder):
    parse = grounder.parse("put it on the plate beside the blue block")
    assert parse.root.children[0].bracketed() == (
        "(VP put (NP it) (PP on (NP the (NOUN plate))) (PP beside (NP the (ADJ blue) (NOUN block))))"
    )
    assert [a.children[0].bracketed() for a in parse.alternatives] == [
        "(VP put (NP it) (PP on (NP the (NOUN plate) (PP beside (NP the (ADJ blue) (NOUN block))))))"
    ]


def test_a_place_phrase_after_the_objects_one_may_describe_the_destination(grounder):
    parse = grounder.parse("put the small blue block on the plate near me")
    assert [a.children[0].bracketed() for a in parse.alternatives] == [
        "(VP put (NP the (SEL small) (ADJ blue) (NOUN block)) (PP on (NP the (NOUN plate) (PP near (NP me)))))"
    ]


def test_no_landmark_reading_for_a_pronoun_or_a_single_place(grounder):
    for text in ("put it on the plate", "put it near me beside the bowl", "pick up the block on the plate"):
        clause = grounder.parse(text).root.children[0]
        assert landmark_attachment(clause) is None, text


def test_a_stressed_negated_place_after_a_comma_is_avoided(grounder, two_plates):
    result = grounder.ground("hmm, put it down somewhere, just not in the bowl okay?", two_plates)
    assert result.understood
    assert result.command == "place" and result.reference != "bowl"
    assert "bowl" in result.avoid
