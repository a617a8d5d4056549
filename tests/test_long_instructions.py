"""Long, chatty instructions (grounding/chatter.py and the clause roles of understanding.py): the
clauses that carry a field are kept, the chatter is left out and shown, and a clause that is only
chatter does not make the command "could not ground". Each test says the form in several wordings
of our own, in a scene where keeping the chatter would give another answer or a refusal."""

import pytest

from dgg_drake.grounding import chatter
from dgg_drake.grounding.commands import ground_conversation
from dgg_drake.grounding.dgg import Grounder

DESK = [
    ("cup", "cup", "white", (0.65, -0.25)),
    ("book", "book", "blue", (0.8, 0.25)),
    ("laptop", "laptop", "grey", (0.85, -0.05)),
    ("red_block", "block", "red", (0.6, 0.1)),
    ("green_block", "block", "green", (0.95, 0.3)),
]
ROW = [(f"g{k}", "block", "green", (0.75, 0.3 - 0.15 * k)) for k in range(5)] + [
    ("r0", "block", "red", (0.6, 0.3)),
    ("r1", "block", "red", (0.6, 0.0)),
    ("r2", "block", "red", (0.6, -0.3)),
    ("plate", "plate", "white", (0.95, 0.0)),
]


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def ground(make_world):
    def conversation_end(grounder, objects, *texts, holding=None):
        return ground_conversation(grounder, make_world(objects, holding=holding), list(texts))[-1]

    return conversation_end


@pytest.mark.parametrize(
    "text",
    [
        "pick up the cup, carry it over slowly, and set it down on the book",
        "grab the cup, move it over slowly and put it on the book",
        "take the cup, bring it across slowly, then place it on the book",
    ],
)
def test_a_clause_that_only_says_how_gives_the_task_its_speed(grounder, ground, make_world, text):
    result = ground(grounder, DESK, text)
    assert result.understood, result.reason
    assert result.object == "cup"
    places = [c for c in result.clauses if c.reference is not None]
    assert places and places[-1].reference == "book" and places[-1].relation == "on"
    assert result.speed == "slow"
    plain = grounder.ground("pick up the cup", make_world(DESK))
    assert result.cost_parameters.max_speed < plain.cost_parameters.max_speed


@pytest.mark.parametrize(
    "text",
    [
        "put the cup on the book, but please don't go anywhere near the laptop",
        "put the cup on the book and don't go near the laptop",
        "set the cup down on the book, and never go close to the laptop",
    ],
)
def test_a_negated_clause_with_a_landmark_keeps_the_task_away_from_it(grounder, ground, text):
    result = ground(grounder, DESK, text)
    assert result.understood, result.reason
    assert result.object == "cup" and result.reference == "book" and result.relation == "on"
    assert "laptop" in result.avoid
    assert all(c.reference != "laptop" for c in result.clauses)  # the laptop is no place to go


@pytest.mark.parametrize(
    "text, remark",
    [
        ("pick up the red block slowly, there isn't much room", "there is n't much room"),
        ("pick up the red block slowly. Be careful.", "be careful"),
        ("Be careful. Pick up the red block slowly.", "be careful"),
        ("pick up the red block slowly, it's a bit fragile", "it 's a bit fragile"),
    ],
)
def test_a_remark_after_or_before_the_command_is_context_not_a_clause(grounder, ground, text, remark):
    result = ground(grounder, DESK, text)
    assert result.understood, result.reason
    assert result.command == "pick_up" and result.object == "red_block" and result.speed == "slow"
    assert remark in result.context
    assert len(result.clauses) == 1


@pytest.mark.parametrize(
    "text",
    [
        "pick up the red block, because there's a lot of stuff around it",
        "pick up the red block while you're at it",
        "grab the red block since I need it",
        "pick up the red block as it is heavy",
    ],
)
def test_an_aside_of_reason_or_time_is_left_out(grounder, ground, text):
    result = ground(grounder, DESK, text)
    assert result.normalized_text.split()[-2:] == ["red", "block"]
    assert result.understood and result.object == "red_block", result.reason


def test_an_aside_that_says_how_is_kept():
    tokens = "put it down while moving slowly".split()
    assert chatter.drop_asides(tokens) == tokens


@pytest.mark.parametrize("gerund", ["tilting it", "spilling anything", "tipping it over"])
def test_without_tilting_is_keeping_it_upright(grounder, ground, gerund):
    result = ground(grounder, DESK, f"put it on the book without {gerund}", holding="cup")
    assert result.normalized_text == "put it on the book , keep it upright"
    assert result.understood, result.reason
    assert result.reference == "book" and result.orientation == "upright"


@pytest.mark.parametrize(
    "text, expected",
    [
        ("in the row closest to the plate, pick up the second green block from my left", "g3"),
        ("next to the plate, grab the green block", "g2"),
        ("by the plate, take the green one", "g2"),
        ("on my left, pick up the red block", "r2"),
    ],
)
def test_a_place_said_before_the_command_narrows_its_object(grounder, ground, text, expected):
    result = ground(grounder, ROW, text)
    assert result.normalized_text.startswith(("pick up", "take", "grab"))
    assert result.understood, result.reason
    assert result.object == expected


@pytest.mark.parametrize(
    "text, chat",
    [
        ("pick up the red block and tell me when you are done", "tell me"),
        ("pick up the red block, then count them", "count them"),
    ],
)
def test_a_clause_that_is_only_chatter_is_listed_not_failed(grounder, ground, text, chat):
    result = ground(grounder, DESK, text)
    assert result.understood, result.reason
    assert result.object == "red_block"
    assert chat in result.ignored
    assert [c.command for c in result.clauses] == ["pick_up"]


@pytest.mark.parametrize("text", ["tell me when you are done", "pick up the purple block and tell me"])
def test_chatter_does_not_make_a_text_understood(grounder, ground, text):
    assert not ground(grounder, DESK, text).understood


@pytest.mark.parametrize(
    "typed, colour, expected",
    [("blu", "blue", "book"), ("orng", "orange", "box"), ("rd", "red", "red_block"), ("grene", "green", "green_block")],
)
def test_a_misspelt_colour_is_read_as_the_scene_colour_and_shown(grounder, ground, typed, colour, expected):
    scene = [*DESK, ("box", "box", "orange", (0.9, -0.35))]
    noun = {"book": "book", "box": "box"}.get(expected, "block")
    result = ground(grounder, scene, f"grab the {typed} {noun}")
    assert (typed, colour) in result.corrections
    assert result.understood and result.object == expected, result.reason


def test_a_general_word_that_is_no_slip_of_a_scene_word_is_left(grounder):
    reading = grounder.front_end.read("put the blu ray next to the cup", ["cup", "white", "cup"])
    assert reading.corrections == ()


@pytest.mark.parametrize(
    "text",
    [
        "yeah just, like, don't put it on the laptop",
        "don't put it on the laptop, okay?",
        "so, you know, don't put it on the laptop",
    ],
)
def test_parts_that_only_fill_a_pause_are_dropped(grounder, ground, text):
    result = ground(grounder, DESK, text, holding="cup")
    assert result.normalized_text == "do n't put it on the laptop"
    assert result.understood and result.negated and "laptop" in result.avoid, result.reason


@pytest.mark.parametrize(
    "text",
    ["the cup on your right-hand side", "the cup on your right hand side", "the cup on your right-handed side"],
)
def test_a_hand_side_is_a_side(grounder, text):
    assert grounder.front_end.read(text).normalized == "the cup on your right side"


def test_a_dash_between_spaces_is_still_a_pause_and_a_minus_still_a_minus(grounder):
    assert grounder.front_end.read("the red one - grab it").normalized.startswith("grab")
    assert grounder.front_end.read("move it -5 cm to the left").refusal


@pytest.mark.parametrize(
    "text",
    [
        "There are two blocks here, get me the red one",
        "there's a red block and a green block, grab the red one",
        "you see the blocks, pick up the red one",
    ],
)
def test_a_set_up_said_first_in_the_same_sentence_sets_the_scene(grounder, ground, text):
    result = ground(grounder, DESK, text)
    assert result.context and result.context[0].startswith(("there", "you see"))
    assert result.understood and result.object == "red_block", result.reason


@pytest.mark.parametrize("text", ["don't tip the cup over", "never tilt the cup", "do not spill it"])
def test_dont_tip_it_is_keeping_it_upright(grounder, ground, text):
    result = ground(grounder, DESK, text, holding="cup")
    assert "upright" in result.normalized_text.split()
    assert result.understood and result.orientation == "upright" and not result.negated, result.reason


@pytest.mark.parametrize(
    "first",
    [
        "I'm cleaning up after lunch.",
        "I've been tidying the desk all morning.",
        "We're setting up for a meeting.",
    ],
)
def test_a_sentence_about_the_speaker_is_a_remark(grounder, ground, first):
    result = ground(grounder, DESK, f"{first} Could you grab the red block?")
    assert result.normalized_text == "grab the red block"
    assert result.understood and result.object == "red_block", result.reason


@pytest.mark.parametrize(
    "previous, answer, expected",
    [
        ("pick up the green block", "the one closer to me", "g2"),
        ("pick up the green block", "sorry, I mean the one on my left", "g4"),
        ("grab the red block", "no, the one closest to the plate", "r1"),
    ],
)
def test_a_bare_one_takes_what_the_previous_line_named(grounder, ground, previous, answer, expected):
    result = ground(grounder, ROW, previous, answer)
    assert "one" not in result.normalized_text.split()
    assert result.understood and result.object == expected, result.reason


@pytest.mark.parametrize(
    "text", ["the red block, grab that", "um, the red block, grab it", "hmm, the red block, could you grab the block"]
)
def test_a_noun_phrase_said_first_then_a_command(grounder, ground, text):
    result = ground(grounder, DESK, text)
    assert result.normalized_text in ("grab the red block", "grab the block")
    assert result.understood and result.object == "red_block", result.reason


@pytest.mark.parametrize("text", ["carry the cup really slowly, it's full", "move it slowly", "carry it slowly"])
def test_a_manner_alone_said_of_the_held_object_is_understood(grounder, ground, text):
    result = ground(grounder, DESK, text, holding="cup")
    assert result.understood and result.speed == "slow", result.reason
    assert result.reference is None


def test_a_manner_alone_with_nothing_held_is_not_a_task(grounder, ground):
    result = ground(grounder, DESK, "carry the cup really slowly")
    assert not (result.understood and result.command == "move" and result.object is None)


@pytest.mark.parametrize(
    "text, normalized",
    [
        ("pick up the second green block, counting from my left", "pick up the second green block from my left"),
        ("take the second green block, starting from my left", "take the second green block from my left"),
        ("grab the second green block, going from my left", "grab the second green block from my left"),
    ],
)
def test_counting_from_a_side_said_afterwards_is_the_ordinals_side(grounder, ground, text, normalized):
    result = ground(grounder, ROW, text)
    assert result.normalized_text == normalized
    assert result.understood and result.object == "g3", result.reason


@pytest.mark.parametrize(
    "text, metres",
    [("move it up a bit, like five centimeters", 0.05), ("move it left a little, say 10 cm", 0.1)],
)
def test_a_distance_said_after_an_amount_replaces_it(grounder, ground, text, metres):
    result = ground(grounder, DESK, text, holding="cup")
    assert "bit" not in result.normalized_text.split() and "little" not in result.normalized_text.split()
    assert result.understood and result.distance_m == pytest.approx(metres), result.reason


@pytest.mark.parametrize(
    "text",
    ["slowly, put it on the book", "carefully and slowly, put it on the book", "very slowly, place it on the book"],
)
def test_a_manner_said_first_is_the_commands(grounder, ground, text):
    result = ground(grounder, DESK, text, holding="cup")
    assert result.normalized_text.startswith(("put it on the book", "place it on the book"))
    assert result.understood and result.reference == "book" and result.speed == "slow", result.reason


@pytest.mark.parametrize(
    "previous, text",
    [
        ("pick up the green block", "not that one, the red one next to the plate"),
        ("pick up the green block", "the red one next to the plate, not that one"),
    ],
)
def test_not_that_one_beside_the_one_meant_is_left_out(grounder, ground, previous, text):
    result = ground(grounder, ROW, previous, text)
    assert "not" not in result.normalized_text.split()
    assert result.understood and result.object == "r1", result.reason


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Of the red blocks, pick up the one on my left.", "r2"),
        ("Of the green blocks, take the one closest to the plate.", "g2"),
        ("Of the blocks that are red, grab the one on your left.", "r0"),
    ],
)
def test_a_group_said_first_is_what_the_one_is_picked_from(grounder, ground, text, expected):
    result = ground(grounder, ROW, text)
    assert result.normalized_text.split()[0] in ("pick", "take", "grab") and "one" not in result.normalized_text.split()
    assert result.understood and result.object == expected, result.reason


def test_a_side_said_of_a_side_of_an_object(grounder, ground):
    result = ground(grounder, DESK, "set it down on the left side of the book, my left", holding="cup")
    assert result.normalized_text == "set it down to my left of the book"
    assert result.understood and result.reference == "book" and result.perspective == "speaker", result.reason
