"""The front end's discourse rewrites (grounding/discourse.py): a noun phrase said before its
pronoun, fragments, corrections of the previous line, "don't" said first, set-up sentences.
Each test grounds the text in a scene where the reading without the rewrite gives another
answer (another object, no command, or not understood), and checks the rewrite is shown."""

import pytest

from dgg_drake.grounding import discourse
from dgg_drake.grounding.commands import ground_conversation
from dgg_drake.grounding.dgg import Grounder
from grounding_scenes import make_world

RED_GREEN = [("red_1", "block", "red", (0.7, 0.2)), ("green_1", "block", "green", (0.7, -0.2)),
             ("cup", "cup", "white", (0.6, 0.0)), ("plate", "plate", "blue", (0.9, 0.3))]
PLATE_AND_BOWL = [("block", "block", "red", (0.6, 0.0)), ("plate", "plate", "white", (0.8, 0.3)),
                  ("bowl", "bowl", "blue", (0.8, -0.3))]
GREEN_THINGS = [("green_block", "block", "green", (0.7, 0.2)), ("green_cup", "cup", "green", (0.7, -0.2)),
                ("red_block", "block", "red", (0.7, 0.35)), ("red_cup", "cup", "red", (0.7, -0.35))]
TWO_YELLOW = [("block_a", "block", "yellow", (0.65, 0.3)), ("block_b", "block", "yellow", (0.65, -0.3)),
              ("plate", "plate", "white", (0.9, -0.3)), ("cup", "cup", "white", (0.9, 0.3))]


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def ground(grounder, objects, *texts, holding=None):
    return ground_conversation(grounder, make_world(objects, holding=holding), list(texts))[-1]


@pytest.mark.parametrize("text, normalized", [
    ("the green block, yes that one, can you pick it up", "pick the green block up"),
    ("um the green one, grab that", "grab the green one"),
    ("the block, it's on my left, grab it", "grab the block on my left"),  # the speaker's left is the robot's right
    ("that one, the green block, grab it", "grab the green block"),
])
def test_a_noun_phrase_said_first_is_what_the_pronoun_takes(grounder, text, normalized):
    result = ground(grounder, RED_GREEN, text)
    assert result.normalized_text == normalized
    assert result.understood and not result.ambiguous
    assert result.command == "pick_up" and result.object == "green_1"


def test_a_hand_over_to_me_is_a_request_for_the_object(grounder):
    result = ground(grounder, RED_GREEN, "bring the green block over to me")
    assert result.normalized_text == "the green block"
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


@pytest.mark.parametrize("text, relation, reference", [
    ("on the plate", "on", "plate"),
    ("next to the cup", "next_to", "cup"),
])
def test_a_place_fragment_places_the_held_object(grounder, text, relation, reference):
    result = ground(grounder, RED_GREEN, text, holding="red_1")
    assert result.normalized_text == "put it " + text
    assert result.understood and result.command == "place" and result.object == "red_1"
    assert result.reference == reference and result.relation == relation and not result.negated


def test_a_negated_place_fragment_is_a_place_to_avoid(grounder):
    result = ground(grounder, RED_GREEN, "not on the plate", holding="red_1")
    assert result.normalized_text == "do n't put it on the plate"
    assert result.understood and result.negated and result.avoid == ("plate",)


@pytest.mark.parametrize("text, direction", [("up a little", "up"), ("down a bit", "down"),
                                             ("a bit to the left", "left")])
def test_a_direction_fragment_moves_the_hand(grounder, text, direction):
    result = ground(grounder, RED_GREEN, text, holding="red_1")
    assert result.normalized_text.startswith("move ")
    assert result.understood and result.command == "move" and result.direction == direction


def test_put_it_down_with_no_place_puts_it_on_the_table(grounder):
    result = ground(grounder, RED_GREEN, "set it down slowly", holding="red_1")
    assert result.normalized_text == "set it down on the table slowly"
    assert result.understood and result.command == "place" and result.object == "red_1"
    assert result.reference == "table" and result.relation == "on" and result.speed == "slow"


@pytest.mark.parametrize("first, correction, reference, relation", [
    ("put it on the plate", "no, not the plate, the bowl", "bowl", "in"),
    ("put it in the bowl", "the plate, not the bowl", "plate", "on"),
])
def test_a_correction_replaces_the_landmark_of_the_previous_line(grounder, first, correction, reference, relation):
    result = ground(grounder, PLATE_AND_BOWL, first, correction, holding="block")
    assert result.normalized_text == f"put it {relation} the {reference}"
    assert result.understood and result.command == "place" and result.object == "block"
    assert result.reference == reference and result.relation == relation


def test_a_correction_needs_the_previous_line():
    tags = discourse.tags_of(None, "not the plate , the bowl".split())
    sentence = "not the plate , the bowl".split()
    assert discourse.correct_previous(sentence, tags, []) is sentence
    assert discourse.correct_previous(sentence, tags, "pick up the cup".split()) is sentence


@pytest.mark.parametrize("text, reference, avoided", [
    ("do not put it on the plate, put it in the bowl", "bowl", "plate"),
    ("never put it in the bowl, put it on the plate", "plate", "bowl"),
])
def test_dont_said_first_is_the_place_to_avoid_not_the_place(grounder, text, reference, avoided):
    result = ground(grounder, PLATE_AND_BOWL, text, holding="block")
    assert result.understood and result.command == "place" and not result.negated
    assert result.reference == reference and avoided in result.avoid


def test_a_set_up_naming_one_colour_restricts_the_one(grounder):
    plain = ground(grounder, GREEN_THINGS, "Take the one on your left.")
    result = ground(grounder, GREEN_THINGS, "There is a green block and a green cup. Take the one on your left.")
    assert plain.object == "red_block"  # the leftmost thing, without the set-up
    assert result.normalized_text == "take the green one on your left"
    assert result.understood and result.object == "green_block"


def test_a_set_up_category_is_the_head_even_with_a_place_after_it(grounder):
    plain = ground(grounder, GREEN_THINGS, "Grab the one on my right.")
    result = ground(grounder, GREEN_THINGS, "There are two cups on the table. Grab the one on my right.")
    assert plain.object == "red_block"
    assert result.normalized_text == "grab the cup on my right"
    assert result.understood and result.object == "green_cup"


def test_that_block_is_the_block_the_set_up_placed(grounder):
    plain = ground(grounder, TWO_YELLOW, "pick up that block")
    result = ground(grounder, TWO_YELLOW, "there's a plate on your right and next to it there's a block. pick up that block")
    assert plain.object == "block_a"
    assert result.normalized_text == "pick up the block next to the plate"
    assert result.understood and result.object == "block_b"


def test_it_in_the_command_is_what_a_you_see_question_named(grounder):
    result = ground(grounder, TWO_YELLOW, "you see the cup? grab the block right next to it")
    assert result.context == ("you see the cup",)
    assert result.normalized_text == "grab the block right next to the cup"
    assert result.understood and result.object == "block_a"


def test_a_bare_side_after_a_noun_phrase_is_where_the_object_is(grounder):
    near_and_far = [("near_block", "block", "red", (0.65, 0.0)), ("far_block", "block", "red", (1.15, 0.0))]
    result = ground(grounder, near_and_far, "red block, my side")
    assert result.normalized_text == "red block on my side"
    assert result.understood and result.object == "far_block"  # the speaker stands across the table


def test_not_those_after_a_set_up_is_context_not_a_negated_command(grounder):
    result = ground(grounder, TWO_YELLOW, "You see the yellow blocks? Not those. I want the cup.")
    assert result.context == ("you see the yellow blocks", "not those")
    assert result.understood and result.command == "pick_up" and result.object == "cup" and not result.negated


def test_a_swapped_function_word_that_glove_knows_is_still_a_typo(grounder):
    result = ground(grounder, RED_GREEN, "hand me teh green block")
    assert ("teh", "the") in result.corrections
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


@pytest.mark.parametrize("text, normalized", [
    ("I want the green one. Could you pick it up?", "pick the green one up"),
    ("The green block. Grab it, please.", "grab the green block"),
])
def test_a_noun_phrase_sentence_before_its_pronoun_is_one_command(grounder, text, normalized):
    result = ground(grounder, RED_GREEN, text, holding=None)
    assert result.normalized_text == normalized
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


def test_on_my_left_said_after_a_left_of_is_whose_left(grounder):
    result = ground(grounder, RED_GREEN, "put it down just to the left of the cup, on my left", holding="red_1")
    assert result.normalized_text == "put it down just to my left of the cup"
    assert result.understood and result.command == "place" and result.reference == "cup"
    assert result.relation == "left_of" and result.perspective == "speaker"


@pytest.mark.parametrize("correction", ["no, on the plate", "not there, on the plate"])
def test_a_place_fragment_after_no_is_the_new_place(grounder, correction):
    result = ground(grounder, RED_GREEN, "put it next to the cup", correction, holding="red_1")
    assert result.normalized_text == "put it on the plate"
    assert result.understood and result.command == "place" and result.object == "red_1"
    assert result.reference == "plate" and result.relation == "on" and "plate" not in result.avoid


@pytest.mark.parametrize("first, correction, reference, relation", [
    ("put it on the plate", "no wait, the bowl", "bowl", "in"),
    ("put it in the bowl", "no sorry, the plate", "plate", "on"),
])
def test_no_and_a_new_landmark_corrects_the_place(grounder, first, correction, reference, relation):
    result = ground(grounder, PLATE_AND_BOWL, first, correction, holding="block")
    assert result.understood and result.command == "place" and result.object == "block"
    assert result.reference == reference and result.relation == relation


def test_no_and_a_new_object_after_a_pick_is_the_object(grounder):
    result = ground(grounder, RED_GREEN, "pick up the red block", "no, the green block")
    assert result.understood and result.command == "pick_up" and result.object == "green_1"


def test_a_bit_more_is_a_bit(grounder):
    result = ground(grounder, RED_GREEN, "a bit more to the right", holding="red_1")
    assert result.normalized_text == "move a bit to the right"
    assert result.understood and result.command == "move" and result.direction == "right"
