"""The language front end (grounding/frontend.py): one test per phenomenon, each asserting the grounded
field in a scene where the wrong reading gives another answer, plus property tests on random text."""

import json
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dgg_drake.grounding import frontend
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.numbers import distance_metres

RED_GREEN = [
    ("red_1", "block", "red", (0.7, 0.2)),
    ("green_1", "block", "green", (0.7, -0.2)),
    ("cup", "cup", "white", (0.6, 0.0)),
    ("plate", "plate", "blue", (0.9, 0.3)),
]


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def two_blocks(make_world):
    """A red and a green block, a cup and a plate: "keep"/"stop" or the other block are wrong readings."""
    return make_world(RED_GREEN)


@pytest.fixture(scope="module")
def holding_red(make_world):
    return make_world(RED_GREEN, holding="red_1")


def test_fillers_and_politeness_do_not_flip_the_command(grounder, two_blocks):
    result = grounder.ground("could you please, um, pick up the red block", two_blocks)
    assert result.normalized_text == "pick up the red block"
    assert result.understood and result.command == "pick_up" and result.object == "red_1"


@pytest.mark.parametrize(
    "text",
    [
        "okay so, yeah, um, grab the green block for me, thanks",
        "I need you to pick up the green block",
        "I want you to pick up the green block",
        "pick up the green block when you get a chance",
        "if it's not too much trouble, pick up the green block",
        "lets pick up the green block",
    ],
)
def test_request_wrappers_are_dropped(grounder, two_blocks, text):
    result = grounder.ground(text, two_blocks)
    assert result.understood and result.command == "pick_up" and result.object == "green_1"
    assert result.normalized_text.endswith("the green block")


def test_would_you_mind_with_a_gerund_is_the_verb(grounder, two_blocks, holding_red):
    result = grounder.ground("would you mind putting the green block on the plate", two_blocks)
    assert result.normalized_text == "put the green block on the plate"
    assert result.command == "place" and result.object == "green_1" and result.reference == "plate"
    negated = grounder.ground("would you mind not putting it on the plate", holding_red)
    assert negated.negated and negated.avoid == ("plate",)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("can you hand me the cup?", "cup"),
        ("get me the green block", "green_1"),
        ("bring me the green block", "green_1"),
        ("give me the green block", "green_1"),
        ("I want the green block", "green_1"),
        ("I need the green block", "green_1"),
        ("its the green one", "green_1"),
        ("thats the green one", "green_1"),
    ],
)
def test_questions_and_want_frames_are_requests_for_the_object(grounder, two_blocks, text, expected):
    result = grounder.ground(text, two_blocks)
    assert result.understood and result.command == "pick_up" and result.object == expected


def test_contractions_without_apostrophes_keep_the_negation(grounder, holding_red):
    result = grounder.ground("dont put it on the plate", holding_red)
    assert result.normalized_text == "do n't put it on the plate"
    assert result.negated and result.command == "place" and result.avoid == ("plate",)
    reading = grounder.front_end.read("its not the cup, isnt it? doesnt matter")
    assert reading.normalized == "it 's not the cup , is n't it . does n't matter"


@pytest.mark.parametrize(
    "text, metres",
    [
        ("move twenty five cm to the left", 0.25),
        ("move ten cm up", 0.10),
        ("move a couple of inches up", 2 * 0.0254),
        ("move half a metre to the right", 0.5),
        ("move a quarter of a meter to the left", 0.25),
        ("move 1.5 inches up", 1.5 * 0.0254),
        ("move one and a half inches up", 1.5 * 0.0254),
        ("move 20cm to the left", 0.2),
    ],
)
def test_numbers_in_words_and_fractions_become_distances(grounder, holding_red, text, metres):
    result = grounder.ground(text, holding_red)
    assert result.understood and result.command == "move"
    assert result.distance_m == pytest.approx(metres)


def test_digit_ordinals_read_as_the_ordinal_words(grounder, make_world):
    row = make_world(
        [
            ("green_1", "block", "green", (0.75, 0.3)),
            ("green_2", "block", "green", (0.75, 0.15)),
            ("green_3", "block", "green", (0.75, 0.0)),
            ("red_1", "block", "red", (0.75, -0.15)),
            ("red_2", "block", "red", (0.75, -0.3)),
        ]
    )
    second = grounder.ground("pick up the 2nd green block from your left", row)
    assert second.normalized_text == "pick up the second green block from your left"
    assert second.object == "green_2"
    assert grounder.ground("pick up the 3rd block from your right", row).object == "green_3"


@pytest.mark.parametrize(
    "text, why",
    [
        ("move left -5 cm", "negative"),
        ("move minus 5 cm to the left", "negative"),
        ("move 0 cm to the left", "zero"),
        ("move nan cm to the left", "not a number"),
        ("move inf cm to the left", "not finite"),
        ("move 1e309 cm to the left", "not finite"),
        ("move 0.01 mm to the left", "below"),
        ("move 500 metres to the left", "beyond"),
    ],
)
def test_distances_that_cannot_be_meant_are_refused_with_a_reason(grounder, holding_red, text, why):
    result = grounder.ground(text, holding_red)
    assert not result.understood and result.cost_parameters is None
    assert result.reason.startswith("distance '") and why in result.reason


def test_distance_metres_is_the_one_conversion_and_rejects_what_cannot_be_meant():
    assert distance_metres(["20", "cm"]) == pytest.approx(0.2)
    assert distance_metres(["half", "a", "metre"]) == pytest.approx(0.5)
    assert distance_metres(["a", "little"]) is None
    for words in (["-5", "cm"], ["0", "cm"], ["nan", "cm"], ["inf", "cm"], ["1e309", "cm"]):
        assert distance_metres(words) is None


def test_a_typo_is_corrected_to_the_scene_colour_and_reported(grounder, make_world):
    world = make_world(
        [
            ("yellow_1", "block", "yellow", (0.7, 0.25)),
            ("green_1", "block", "green", (0.62, 0.0)),
            ("green_2", "block", "green", (0.75, -0.25)),
        ]
    )
    result = grounder.ground("pick up the yelow block", world)
    assert result.understood and result.object == "yellow_1"
    assert result.to_dict()["corrections"] == [{"from": "yelow", "to": "yellow"}]
    assert result.normalized_text == "pick up the yellow block"


def test_typos_of_verb_colour_and_noun_are_corrected(grounder, two_blocks):
    result = grounder.ground("pik up the rde blok", two_blocks)
    assert result.corrections == (("pik", "pick"), ("rde", "red"), ("blok", "block"))
    assert result.understood and result.command == "pick_up" and result.object == "red_1"


def test_an_equally_close_word_of_the_wrong_part_of_speech_loses(grounder, make_world):
    # "pik" is one edit from "pick" and from "pink", a colour of this scene: the verb slot wins.
    world = make_world([("red_1", "block", "red", (0.7, 0.2)), ("pink_1", "block", "pink", (0.7, -0.2))])
    result = grounder.ground("pik up the red block", world)
    assert result.corrections == (("pik", "pick"),) and result.object == "red_1"


@pytest.mark.xfail(
    strict=True,
    reason="refexp's retrained model (ce97f3e) reads the corrected 'pick up the stapler' "
    "(a box named by an unseen noun) as the red block; the correction itself is right",
)
def test_a_typo_of_a_scene_name_is_corrected_to_the_name(grounder, make_world):
    world = make_world([("stapler", "box", "black", (0.7, 0.2)), ("red_1", "block", "red", (0.7, -0.2))])
    result = grounder.ground("pick up the staplr", world)
    assert result.corrections == (("staplr", "stapler"),) and result.object == "stapler"


@pytest.mark.parametrize(
    "text",
    [
        "grab the crimson cuboid",
        "fetch the teacup",
        "pick up the green block slowly",
        "put it to the left of the laptop",
        "move it upside down",
    ],
)
def test_known_words_are_never_corrected(grounder, two_blocks, text):
    assert grounder.ground(text, two_blocks).corrections == ()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.sampled_from(sorted(frontend._project_words())))
def test_no_vocabulary_word_is_ever_corrected(grounder, word):
    assert grounder.front_end.correction(word) is None


def test_a_set_up_sentence_is_context_for_the_command(grounder, make_world):
    row = make_world(
        [
            ("green_1", "block", "green", (0.75, 0.3)),
            ("green_2", "block", "green", (0.75, 0.15)),
            ("green_3", "block", "green", (0.75, 0.0)),
            ("red_1", "block", "red", (0.75, -0.15)),
            ("red_2", "block", "red", (0.75, -0.3)),
        ]
    )
    alone = grounder.ground("take the middle one", row)
    result = grounder.ground("There are three green blocks near you. Take the middle one.", row)
    assert result.context == ("there are three green blocks near you",)
    assert result.normalized_text == "take the middle green block"
    assert result.understood and result.object == "green_2" and alone.object != "green_2"


def test_a_pronoun_after_a_set_up_sentence_is_what_it_introduced(grounder, holding_red):
    result = grounder.ground("There is a green block on the right. Pick it up.", holding_red)
    assert result.object == "green_1"  # not the held red block, which "it" means without the set-up


def test_two_command_sentences_are_two_clauses(grounder, two_blocks):
    result = grounder.ground("Pick up the red block. Put it on the plate.", two_blocks)
    assert [(c.command, c.object, c.reference) for c in result.clauses] == [
        ("pick_up", "red_1", None),
        ("place", "red_1", "plate"),
    ]


def test_an_eighty_word_instruction_is_read(grounder, two_blocks):
    clause = "pick up the red block and put it on the plate, then"
    words = (" " + clause) * 7 + " pick up the green block and put it on the plate slowly"
    assert len(words.split()) >= 80
    result = grounder.ground(words.strip(), two_blocks)
    assert "too long" not in result.reason
    assert result.clauses[0].object == "red_1" and result.clauses[-1].object == "green_1"
    too_long = grounder.ground(" ".join(["block"] * (frontend.MAX_WORDS + 1)), two_blocks)
    assert not too_long.understood and "too long" in too_long.reason


@pytest.mark.parametrize(
    "text",
    [
        "\x00\x01pick\x7f up\u200b the red block\u2028",
        "x" * 10_000,
        "\ufffd\ufffd",
        "   ",
        "?!?!",
        "- - -",
        "1e999999 cm",
        "'",
        "n't",
        "a couple of",
        "half a",
    ],
)
def test_junk_text_gives_a_result(grounder, two_blocks, text):
    result = grounder.ground(text, two_blocks)
    json.dumps(result.to_dict())
    assert isinstance(result.understood, bool)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    st.text(max_size=300)
    | st.lists(
        st.sampled_from(
            [
                "pick",
                "up",
                "the",
                "red",
                "block",
                "-5",
                "cm",
                "nan",
                "half",
                "a",
                "couple",
                "of",
                "please",
                "could",
                "you",
                "would",
                "mind",
                "putting",
                "it",
                "on",
                "plate",
                ".",
                ",",
                "?",
                "there",
                "are",
                "one",
                "ones",
                "its",
                "dont",
                "twenty",
                "five",
                "and",
                "inches",
                "1e309",
                "yelow",
                "me",
                "give",
                "i",
                "want",
                "0",
                "2nd",
                "\n",
                "\u2028",
            ]
        ),
        max_size=40,
    ).map(" ".join)
)
def test_random_text_never_raises(grounder, two_blocks, text):
    result = grounder.ground(text, two_blocks)
    data = result.to_dict()
    json.dumps(data)
    if result.distance_m is not None:
        assert math.isfinite(result.distance_m) and result.distance_m > 0


@pytest.mark.parametrize(
    "text",
    [
        "Place it about 10 cm to the left of the cup, my left.",
        "place it about 10 cm to the left of the cup from my point of view",
        "Put it roughly ten centimetres to the left of the cup. My left.",
    ],
)
def test_whose_side_said_afterwards_and_hedged_distances(grounder, holding_red, text):
    result = grounder.ground(text, holding_red)
    assert result.understood and (result.command, result.reference, result.relation) == ("place", "cup", "left_of")
    assert result.perspective == "speaker" and result.distance_m == pytest.approx(0.1)
    plain = grounder.ground("put it to the left of the cup", holding_red)
    assert plain.perspective == "robot"  # without the afterthought the side is the robot's


@pytest.mark.parametrize(
    "text",
    [
        "Sorry to bother you, but could you pass me the green block?",
        "Hey, so there's a green block on the right, I think. Could you grab it for me?",
    ],
)
def test_apologies_hedges_and_existential_set_ups(grounder, holding_red, text):
    result = grounder.ground(text, holding_red)
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


def test_a_dropped_letter_is_restored_rather_than_a_letter_changed(grounder, holding_red):
    result = grounder.ground("drop it nxt to the plate", holding_red)
    assert result.corrections == (("nxt", "next"),) and result.relation == "next_to" and not result.negated


def test_a_word_spelt_as_it_sounds_is_the_word_it_sounds_like(grounder, holding_red):
    # "uprite" is two letters from "upside" and three from "upright"; it sounds like the second.
    result = grounder.ground("keep it uprite", holding_red)
    assert result.corrections == (("uprite", "upright"),)
    assert result.understood and result.command == "keep" and result.orientation == "upright"
