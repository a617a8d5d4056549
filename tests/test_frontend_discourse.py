"""The front end's discourse rewrites (grounding/discourse.py): a noun phrase said before its
pronoun, fragments, corrections of the previous line, "don't" said first, set-up sentences.
Each test grounds the text in a scene where the reading without the rewrite gives another
answer (another object, no command, or not understood), and checks the rewrite is shown."""

import pytest

from dgg_drake.grounding import discourse
from dgg_drake.grounding.commands import ground_conversation
from dgg_drake.grounding.dgg import Grounder

RED_GREEN = [
    ("red_1", "block", "red", (0.7, 0.2)),
    ("green_1", "block", "green", (0.7, -0.2)),
    ("cup", "cup", "white", (0.6, 0.0)),
    ("plate", "plate", "blue", (0.9, 0.3)),
]
PLATE_AND_BOWL = [
    ("block", "block", "red", (0.6, 0.0)),
    ("plate", "plate", "white", (0.8, 0.3)),
    ("bowl", "bowl", "blue", (0.8, -0.3)),
]
GREEN_THINGS = [
    ("green_block", "block", "green", (0.7, 0.2)),
    ("green_cup", "cup", "green", (0.7, -0.2)),
    ("red_block", "block", "red", (0.7, 0.35)),
    ("red_cup", "cup", "red", (0.7, -0.35)),
]
TWO_YELLOW = [
    ("block_a", "block", "yellow", (0.65, 0.3)),
    ("block_b", "block", "yellow", (0.65, -0.3)),
    ("plate", "plate", "white", (0.9, -0.3)),
    ("cup", "cup", "white", (0.9, 0.3)),
]


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def ground(make_world):
    """ground(grounder, objects, *texts, holding=None): the last result of a conversation in a scene."""

    def conversation_end(grounder, objects, *texts, holding=None):
        return ground_conversation(grounder, make_world(objects, holding=holding), list(texts))[-1]

    return conversation_end


@pytest.mark.parametrize(
    "text, normalized",
    [
        ("the green block, yes that one, can you pick it up", "pick the green block up"),
        ("um the green one, grab that", "grab the green one"),  # "grab" tagged a noun after a noun phrase
        ("the block, it's on my left, grab it", "grab the block on my left"),  # the speaker's left is the robot's right
        ("that one, the green block, grab it", "grab the green block"),
    ],
)
def test_a_noun_phrase_said_first_is_what_the_pronoun_takes(grounder, text, normalized, ground):
    result = ground(grounder, RED_GREEN, text)
    assert result.normalized_text == normalized
    assert result.understood and not result.ambiguous
    assert result.command == "pick_up" and result.object == "green_1"


def test_a_hand_over_to_me_is_a_request_for_the_object(grounder, ground):
    result = ground(grounder, RED_GREEN, "bring the green block over to me")
    assert result.normalized_text == "the green block"
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


@pytest.mark.parametrize(
    "text, relation, reference",
    [
        ("on the plate", "on", "plate"),
        ("next to the cup", "next_to", "cup"),
    ],
)
def test_a_place_fragment_places_the_held_object(grounder, text, relation, reference, ground):
    result = ground(grounder, RED_GREEN, text, holding="red_1")
    assert result.normalized_text == "put it " + text
    assert result.understood and result.command == "place" and result.object == "red_1"
    assert result.reference == reference and result.relation == relation and not result.negated


def test_a_negated_place_fragment_is_a_place_to_avoid(grounder, ground):
    result = ground(grounder, RED_GREEN, "not on the plate", holding="red_1")
    assert result.normalized_text == "do n't put it on the plate"
    assert result.understood and result.negated and result.avoid == ("plate",)


@pytest.mark.parametrize(
    "text, direction", [("up a little", "up"), ("down a bit", "down"), ("a bit to the left", "left")]
)
def test_a_direction_fragment_moves_the_hand(grounder, text, direction, ground):
    result = ground(grounder, RED_GREEN, text, holding="red_1")
    assert result.normalized_text.startswith("move ")
    assert result.understood and result.command == "move" and result.direction == direction


def test_put_it_down_with_no_place_puts_it_on_the_table(grounder, ground):
    result = ground(grounder, RED_GREEN, "set it down slowly", holding="red_1")
    assert result.normalized_text == "set it down on the table slowly"
    assert result.understood and result.command == "place" and result.object == "red_1"
    assert result.reference == "table" and result.relation == "on" and result.speed == "slow"


@pytest.mark.parametrize(
    "text, reference, relation",
    [("actually, put it back down", "table", "on"), ("set it back on the plate", "plate", "on")],
)
def test_put_it_back_is_put_it_down_again(grounder, ground, text, reference, relation):
    # Before: "back" was a move backwards ("put it back down" a move, with no place).
    result = ground(grounder, RED_GREEN, text, holding="red_1")
    assert result.understood and result.command == "place" and result.object == "red_1", result.parse
    assert (result.reference, result.relation, result.direction) == (reference, relation, None)


@pytest.mark.parametrize(
    "first, correction, reference, relation",
    [
        ("put it on the plate", "no, not the plate, the bowl", "bowl", "in"),
        ("put it in the bowl", "the plate, not the bowl", "plate", "on"),
    ],
)
def test_a_correction_replaces_the_landmark_of_the_previous_line(
    grounder, first, correction, reference, relation, ground
):
    result = ground(grounder, PLATE_AND_BOWL, first, correction, holding="block")
    assert result.normalized_text == f"put it {relation} the {reference}"
    assert result.understood and result.command == "place" and result.object == "block"
    assert result.reference == reference and result.relation == relation


def test_a_correction_needs_the_previous_line():
    tags = discourse.tags_of(None, "not the plate , the bowl".split())
    sentence = "not the plate , the bowl".split()
    assert discourse.correct_previous(sentence, tags, []) is sentence
    assert discourse.correct_previous(sentence, tags, "pick up the cup".split()) is sentence


@pytest.mark.parametrize(
    "text, reference, avoided",
    [
        ("do not put it on the plate, put it in the bowl", "bowl", "plate"),
        ("never put it in the bowl, put it on the plate", "plate", "bowl"),
    ],
)
def test_dont_said_first_is_the_place_to_avoid_not_the_place(grounder, text, reference, avoided, ground):
    result = ground(grounder, PLATE_AND_BOWL, text, holding="block")
    assert result.understood and result.command == "place" and not result.negated
    assert result.reference == reference and avoided in result.avoid


@pytest.mark.parametrize(
    "objects, plain_text, plain_object, text, normalized, wanted",
    [
        # one colour named: "the one" is a green thing (the leftmost thing without the set-up)
        (
            GREEN_THINGS,
            "Take the one on your left.",
            "red_block",
            "There is a green block and a green cup. Take the one on your left.",
            "take the green one on your left",
            "green_block",
        ),
        # one category named, a place after it: "the one" is a cup
        (
            GREEN_THINGS,
            "Grab the one on my right.",
            "red_block",
            "There are two cups on the table. Grab the one on my right.",
            "grab the cup on my right",
            "green_cup",
        ),
        # "that block" is the block the set-up put next to the plate
        (
            TWO_YELLOW,
            "pick up that block",
            "block_a",
            "there's a plate on your right and next to it there's a block. pick up that block",
            "pick up the block next to the plate",
            "block_b",
        ),
    ],
)
def test_a_set_up_sentence_restricts_what_the_command_points_at(
    grounder, ground, objects, plain_text, plain_object, text, normalized, wanted
):
    assert ground(grounder, objects, plain_text).object == plain_object
    result = ground(grounder, objects, text)
    assert result.normalized_text == normalized
    assert result.understood and result.object == wanted


def test_it_in_the_command_is_what_a_you_see_question_named(grounder, ground):
    result = ground(grounder, TWO_YELLOW, "you see the cup? grab the block right next to it")
    assert result.context == ("you see the cup",)
    assert result.normalized_text == "grab the block right next to the cup"
    assert result.understood and result.object == "block_a"


def test_a_bare_side_after_a_noun_phrase_is_where_the_object_is(grounder, ground):
    near_and_far = [("near_block", "block", "red", (0.65, 0.0)), ("far_block", "block", "red", (1.15, 0.0))]
    result = ground(grounder, near_and_far, "red block, my side")
    assert result.normalized_text == "red block on my side"
    assert result.understood and result.object == "far_block"  # the speaker stands across the table


def test_not_those_after_a_set_up_is_context_not_a_negated_command(grounder, ground):
    result = ground(grounder, TWO_YELLOW, "You see the yellow blocks? Not those. I want the cup.")
    assert result.context == ("you see the yellow blocks", "not those")
    assert result.understood and result.command == "pick_up" and result.object == "cup" and not result.negated


def test_a_swapped_function_word_that_glove_knows_is_still_a_typo(grounder, ground):
    result = ground(grounder, RED_GREEN, "hand me teh green block")
    assert ("teh", "the") in result.corrections
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


@pytest.mark.parametrize(
    "text, normalized",
    [
        ("I want the green one. Could you pick it up?", "pick the green one up"),
        ("The green block. Grab it, please.", "grab the green block"),
    ],
)
def test_a_noun_phrase_sentence_before_its_pronoun_is_one_command(grounder, text, normalized, ground):
    result = ground(grounder, RED_GREEN, text, holding=None)
    assert result.normalized_text == normalized
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


def test_on_my_left_said_after_a_left_of_is_whose_left(grounder, ground):
    result = ground(grounder, RED_GREEN, "put it down just to the left of the cup, on my left", holding="red_1")
    assert result.normalized_text == "put it down just to my left of the cup"
    assert result.understood and result.command == "place" and result.reference == "cup"
    assert result.relation == "left_of" and result.perspective == "speaker"


@pytest.mark.parametrize("correction", ["no, on the plate", "not there, on the plate"])
def test_a_place_fragment_after_no_is_the_new_place(grounder, correction, ground):
    result = ground(grounder, RED_GREEN, "put it next to the cup", correction, holding="red_1")
    assert result.normalized_text == "put it on the plate"
    assert result.understood and result.command == "place" and result.object == "red_1"
    assert result.reference == "plate" and result.relation == "on" and "plate" not in result.avoid


@pytest.mark.parametrize(
    "first, correction, reference, relation",
    [
        ("put it on the plate", "no wait, the bowl", "bowl", "in"),
        ("put it in the bowl", "no sorry, the plate", "plate", "on"),
    ],
)
def test_no_and_a_new_landmark_corrects_the_place(grounder, first, correction, reference, relation, ground):
    result = ground(grounder, PLATE_AND_BOWL, first, correction, holding="block")
    assert result.understood and result.command == "place" and result.object == "block"
    assert result.reference == reference and result.relation == relation


def test_no_and_a_new_object_after_a_pick_is_the_object(grounder, ground):
    result = ground(grounder, RED_GREEN, "pick up the red block", "no, the green block")
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


def test_a_bit_more_is_a_bit(grounder, ground):
    result = ground(grounder, RED_GREEN, "a bit more to the right", holding="red_1")
    assert result.normalized_text == "move a bit to the right"
    assert result.understood and result.command == "move" and result.direction == "right"


@pytest.mark.parametrize(
    "text, normalized",
    [
        ("pick up the block, the green one", "pick up the green block"),
        ("the block - could you pick it up", "pick the block up"),
    ],
)
def test_an_apposition_narrows_the_noun_phrase_before_it(grounder, ground, text, normalized):
    near_plate = [
        ("red_1", "block", "red", (0.7, 0.2)),
        ("green_1", "block", "green", (0.7, -0.2)),
        ("plate", "plate", "blue", (0.9, -0.3)),
    ]
    plain = ground(grounder, near_plate, "pick up the block")
    result = ground(grounder, near_plate, text)
    assert result.normalized_text == normalized
    if "green" in text:
        assert plain.object == "red_1"  # "the block" alone: the red one, the nearer to the gripper
        assert result.understood and not result.ambiguous and result.object == "green_1"
    else:  # a dash is a pause, as a comma is: the pronoun takes the noun phrase
        assert result.command == "pick_up" and result.object == plain.object


def test_an_apposition_with_a_place_narrows_the_noun_phrase(grounder, ground):
    result = ground(grounder, RED_GREEN, "the block, the one by the plate, pick that up")
    assert result.normalized_text == "pick the block by the plate up"
    assert result.understood and result.object == "red_1"  # the plate is on the robot's left, by red_1


@pytest.mark.parametrize("text", ["slower", "slower please", "move slower"])
def test_slower_is_a_slow_motion_not_a_stop_or_a_direction(grounder, ground, text):
    result = ground(grounder, RED_GREEN, text, holding="red_1")
    assert result.understood and result.command == "move" and result.speed == "slow" and result.direction is None


def test_a_see_question_is_a_set_up(grounder, ground):
    result = ground(grounder, TWO_YELLOW, "see the plate? grab the block closest to it")
    assert result.context == ("see the plate",)
    assert result.understood and result.object == "block_b"  # the plate is at y = -0.3, by block_b


@pytest.mark.parametrize(
    "text, normalized",
    [
        ("the green block is heavy, pick it up slowly", "pick the green block up slowly"),
        (
            "this one is fragile, the green block has a crack in it, could you pick it up gently",
            "pick the green block up gently",
        ),
        ("the green block is next to the cup, grab it", "grab the green block next to the cup"),
    ],
)
def test_a_remark_before_the_command_names_what_its_pronoun_takes(grounder, ground, text, normalized):
    result = ground(grounder, RED_GREEN, text)
    assert result.normalized_text == normalized
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


def test_a_relative_clause_is_no_remark():
    sentence = "the block that is on the plate , put it next to the cup".split()
    assert discourse.drop_remarks(sentence, discourse.tags_of(None, sentence)) is sentence


BEHIND_THE_CUP = [
    ("red_near", "block", "red", (0.6, 0.25)),
    ("red_far", "block", "red", (0.9, 0.0)),
    ("cup", "cup", "white", (0.7, 0.0)),
    ("plate", "plate", "blue", (0.7, -0.3)),
]


def test_it_of_the_first_verb_is_the_object_the_set_up_placed(grounder, ground):
    result = ground(grounder, BEHIND_THE_CUP, "There's a red block behind the cup. Pick it up and put it on the plate.")
    assert result.normalized_text == "pick the red block behind the cup up and put it on the plate"
    assert result.understood and result.object == "red_far"
    assert result.clauses[1].object == "red_far" and result.clauses[1].reference == "plate"


def test_a_place_said_after_the_topic_belongs_to_it(grounder, ground):
    cups = [
        ("cup_a", "cup", "blue", (0.7, 0.3)),
        ("cup_b", "cup", "blue", (0.7, -0.3)),
        ("book", "book", "red", (0.75, -0.1)),
    ]
    plain = ground(grounder, cups, "bring me the blue cup")
    result = ground(grounder, cups, "The blue cup, over by the book, could you bring it here?")
    assert plain.ambiguous
    assert result.normalized_text == "the blue cup by the book"  # "over" before "by" is a particle
    assert result.understood and not result.ambiguous and result.command == "pick_up" and result.object == "cup_b"


def test_not_this_one_said_first_is_the_one_to_avoid(grounder, ground):
    result = ground(grounder, RED_GREEN, "not the red one, the green one")
    assert result.normalized_text == "the green one , not the red one"
    assert result.understood and result.object == "green_1" and "red_1" in result.avoid


def test_filler_sentences_between_sentences_are_dropped(grounder, ground):
    result = ground(grounder, RED_GREEN, "okay the green block. yeah. pick it up.")
    assert result.normalized_text == "pick the green block up"
    assert result.understood and result.object == "green_1"


def test_a_set_up_of_several_objects_gives_no_it(grounder):
    reading = grounder.front_end.read("There are two red blocks behind the cup. Pick it up.", ["block", "cup"])
    assert "behind the cup" not in reading.normalized  # "it" is not "the two red blocks"


@pytest.mark.parametrize("correction", ["actually, the bowl", "sorry, I meant the bowl", "oh wait, in the bowl"])
def test_a_correction_word_the_wrappers_drop_still_makes_a_correction(grounder, ground, correction):
    result = ground(grounder, PLATE_AND_BOWL, "put it on the plate", correction, holding="block")
    assert result.normalized_text == "put it in the bowl"
    assert result.understood and result.command == "place" and result.reference == "bowl" and result.relation == "in"


def test_a_bare_noun_phrase_without_a_correction_word_is_a_new_request(grounder, ground):
    result = ground(grounder, PLATE_AND_BOWL, "put it on the plate", "the bowl", holding="block")
    assert result.normalized_text == "the bowl"
