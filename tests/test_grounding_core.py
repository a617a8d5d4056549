"""Groundings on hand-made scenes (shipped default model): every grounding type, the people-written
probes, ambiguity, perspective, unseen synonyms, junk text, and exactness of the tree inference."""

import dataclasses
import json

import numpy as np
import pytest

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.features import FeatureContext
from dgg_drake.grounding.inference import brute_force, brute_force_marginals, infer_clause
from dgg_drake.grounding.scene import Scene


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


# -- the probes people wrote (issue "How well") ---------------------------------------------------
def test_orange_block_closest_to_me(grounder, cluttered_blocks):
    r = grounder.ground("the orange block closest to me", cluttered_blocks())
    # orange_1 at x = 0.9 is nearer the speaker (x = 1.6) than orange_2 at x = 0.58.
    assert r.understood and r.command == "pick_up" and r.object == "orange_1"


def test_second_green_block_from_your_right(grounder, cluttered_blocks):
    r = grounder.ground("the second green block from your right", cluttered_blocks())
    # From the robot's right (-y): green_4 (y=-0.28), then green_3 (y=-0.08).
    assert r.understood and r.object == "green_3"


def test_second_green_block_from_my_right_uses_the_speakers_frame(grounder, cluttered_blocks):
    r = grounder.ground("pick up the second green block from my right", cluttered_blocks())
    # The speaker faces the robot: their right is +y, so green_1 (y=0.3) first, green_2 second.
    assert r.object == "green_2"


def test_yellow_block_between_the_two_blue_ones(grounder, make_world):
    world = make_world(
        [
            ("blue_a", "block", "blue", (0.82, 0.25)),
            ("blue_b", "block", "blue", (0.82, -0.21)),
            ("yellow_mid", "block", "yellow", (0.82, 0.02)),
            ("yellow_side", "block", "yellow", (0.6, 0.35)),
            ("red_1", "block", "red", (0.65, -0.1)),
        ]
    )
    r = grounder.ground("the yellow block between the two blue ones", world)
    assert r.understood and r.object == "yellow_mid"


def test_only_yellow_block(grounder, make_world):
    world = make_world(
        [
            ("yellow_block", "block", "yellow", (0.7, 0.1)),
            ("yellow_cup", "cup", "yellow", (0.8, -0.2)),
            ("green_1", "block", "green", (0.6, -0.1)),
            ("green_2", "block", "green", (0.9, 0.25)),
        ]
    )
    r = grounder.ground("pick up the only yellow block", world)
    assert r.understood and r.object == "yellow_block"


def test_blue_block_just_in_front_of_you(grounder, make_world):
    world = make_world(
        [
            ("blue_front", "block", "blue", (0.55, 0.02)),
            ("blue_left", "block", "blue", (0.6, 0.4)),
            ("blue_far_right", "block", "blue", (0.95, -0.35)),
            ("red_1", "block", "red", (0.7, 0.1)),
        ]
    )
    r = grounder.ground("the blue block just in front of you", world)
    assert r.understood and r.object == "blue_front"


# -- perspective -------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "text, expected",
    [
        ("pick up the red block on your left", "red_robot_left"),
        ("pick up the red block on my left", "red_robot_right"),
        ("pick up the leftmost red block", "red_robot_left"),  # no perspective said: the robot's
    ],
)
def test_your_left_is_the_robots_and_my_left_the_speakers(grounder, text, expected, make_world):
    world = make_world(
        [("red_robot_left", "block", "red", (0.7, 0.25)), ("red_robot_right", "block", "red", (0.7, -0.25))]
    )
    assert grounder.ground(text, world).object == expected


def test_direction_vectors_follow_the_perspective(grounder, kitchen):
    world = kitchen()
    robot_left = grounder.ground("move left", world)
    speaker_left = grounder.ground("move to my left", world)
    assert robot_left.command == "move" and robot_left.direction == "left" and robot_left.perspective == "robot"
    assert np.allclose(robot_left.clauses[0].direction_vector_W, [0, 1, 0], atol=1e-9)
    assert speaker_left.perspective == "speaker"
    assert np.allclose(speaker_left.clauses[0].direction_vector_W, [0, -1, 0], atol=1e-9)
    up = grounder.ground("move up", world)
    assert up.direction == "up" and np.allclose(up.clauses[0].direction_vector_W, [0, 0, 1])


# -- every grounding type ------------------------------------------------------------------------------
def test_commands_objects_relations_and_negation(grounder, kitchen):
    world = kitchen()
    r = grounder.ground("put it on the book", world)
    assert (r.command, r.object, r.reference, r.relation, r.negated) == ("place", "can", "book", "on", False)
    r = grounder.ground("Don't put it there", world, previous=r)
    assert r.negated and r.command == "place" and r.relation == "there" and r.reference == "book"
    assert r.avoid == ("book",)
    r = grounder.ground("stop", world)
    assert r.understood and r.command == "stop"
    r = grounder.ground("keep it upright", world)
    assert r.command == "keep" and r.object == "can" and r.orientation == "upright"
    r = grounder.ground("move slowly", world)
    assert r.command == "move" and r.speed == "slow"


@pytest.mark.parametrize(
    "text, relation, reference",
    [
        ("put it next to the cup", "next_to", "cup"),
        ("put it to the left of the red block", "left_of", "red_block"),
        ("put it behind the book", "behind", "book"),
        ("put it in front of the laptop", "in_front_of", "laptop"),
        ("put it near the plate", "near", "plate"),
        ("put it on the table", "on", "table"),
        ("put it away from the book", "away_from", "book"),
    ],
)
def test_relations(grounder, text, relation, reference, kitchen):
    r = grounder.ground(text, kitchen())
    assert (r.command, r.relation, r.reference) == ("place", relation, reference)


def test_distances_and_amounts(grounder, kitchen):
    world = kitchen()
    r = grounder.ground("put it 20 cm to the left of the red block", world)
    assert r.distance_m == pytest.approx(0.2) and r.relation == "left_of"
    assert r.cost_parameters is not None
    # The target is 0.2 m to the robot's left (+y) of the red block.
    red = world.object("red_block").position
    assert r.cost_parameters.target_position[1] == pytest.approx(red[1] + 0.2, abs=1e-6)
    r = grounder.ground("move a little to the left", world)
    assert r.clauses[0].amount == "little" and r.direction == "left"


def test_colour_category_and_bare_description_mean_pick_up(grounder, kitchen):
    world = kitchen()
    r = grounder.ground("the green block next to the cup", world)
    assert r.understood and r.command == "pick_up" and r.object == "green_block"
    r = grounder.ground("pick up the red block", world)
    assert r.object == "red_block"
    r = grounder.ground("pick up the cup", world)
    assert r.object == "cup"


def test_one_of_a_set(grounder, make_world):
    world = make_world(
        [
            ("blue_near", "block", "blue", (0.55, 0.05)),
            ("blue_far", "block", "blue", (0.95, -0.3)),
            ("red_1", "block", "red", (0.6, -0.2)),
        ],
        gripper=(0.5, 0.0, 0.9),
    )
    r = grounder.ground("pick up one of the blue objects", world)
    # The paper's Select(nearest): the member nearest the gripper.
    assert r.understood and r.object == "blue_near"
    sets = [p for p in r.phrases if p["grounding"].startswith("{")]
    assert sets and "blue_far" in sets[0]["grounding"]


def test_that_one_is_the_object_approached(grounder, make_world):
    world = make_world(
        [("red_a", "block", "red", (0.7, 0.25)), ("red_b", "block", "red", (0.7, -0.25))],
        gripper=(0.65, -0.2, 0.85),
        gripper_velocity=(0.05, -0.05, -0.1),
    )
    first = grounder.ground("pick up one of the red objects", world)
    r = grounder.ground("don't pick up that one", world, previous=first)
    assert r.negated and r.command == "pick_up" and r.object == "red_b" and r.avoid == ("red_b",)


def test_that_one_is_what_the_arm_reaches_for_whichever_way_the_hand_moves(grounder, make_world):
    # "One of the red objects" chose red_a; later the unfolding hand swings towards red_b and a
    # cup. Going by the hand's velocity alone, "that one" was red_b (p = 0.67); the arm reaching for
    # red_a (the pick being carried out) settles it.
    objects = [
        ("red_a", "block", "red", (0.7, 0.25)),
        ("red_b", "block", "red", (0.7, -0.25)),
        ("cup", "cup", "green", (0.6, -0.1)),
    ]
    first = grounder.ground(
        "pick up one of the red objects",
        make_world(objects, gripper=(0.5, 0.1, 1.0), gripper_velocity=(0.2, 0.15, -0.2)),
    )
    assert first.object == "red_a"
    swinging = make_world(objects, gripper=(0.45, 0.0, 1.0), gripper_velocity=(0.1, -0.3, -0.1))
    reaching = dataclasses.replace(swinging, robot=dataclasses.replace(swinging.robot, reaching_for="red_a"))
    r = grounder.ground("don't pick up that one", reaching, previous=first)
    assert r.understood and not r.ambiguous
    assert r.negated and r.object == "red_a" and r.avoid == ("red_a",)


def test_ambiguous_description_reports_both_candidates(grounder, make_world):
    world = make_world(
        [
            ("red_a", "block", "red", (0.7, 0.25)),
            ("red_b", "block", "red", (0.72, -0.25)),
            ("green_1", "block", "green", (0.8, 0.0)),
        ]
    )
    r = grounder.ground("pick up the red block", world)
    assert r.object in ("red_a", "red_b")
    assert r.ambiguous
    assert {a[0] for a in r.alternatives} >= ({"red_a", "red_b"} - {r.object})


def test_compound_commands_keep_their_clauses_in_order(grounder, kitchen):
    world = kitchen()
    world = world.with_robot(world.robot.__class__(**{**world.robot.__dict__, "holding": None}))
    r = grounder.ground("pick up the cup and put it on the plate", world)
    assert [c.command for c in r.clauses] == ["pick_up", "place"]
    assert r.clauses[0].object == "cup" and r.clauses[1].object == "cup" and r.clauses[1].reference == "plate"
    r = grounder.ground("move the can on the table, but don't put it on the book", kitchen())
    # Moving an object onto a destination is placing it (the command grounding is the task).
    assert (r.command, r.object, r.reference, r.relation) == ("place", "can", "table", "on")
    assert r.clauses[1].negated and r.avoid == ("book",)
    assert len(r.cost_parameters.repulsion_sources) == 1


def test_result_is_json_ready_with_cost_parameters(grounder, kitchen):
    r = grounder.ground("put it on the book", kitchen())
    d = json.loads(json.dumps(r.to_dict()))
    for key in (
        "text",
        "understood",
        "probability",
        "parse",
        "phrases",
        "command",
        "negated",
        "object",
        "reference",
        "relation",
        "avoid",
        "direction",
        "distance_m",
        "speed",
        "orientation",
        "alternatives",
        "cost_parameters",
        "dgg_ms",
        "clauses",
    ):
        assert key in d
    H = CostParameters.from_vector(d["cost_parameters"]["vector"])
    book = kitchen().object("book")
    # The place target is above the book's top face.
    assert H.position_weight > 0 and H.target_position[2] > book.top_z
    assert np.allclose(H.target_position[:2], book.position[:2], atol=1e-6)


# -- unseen synonyms (never in training, nor seeds) -------------------------------------------------------
@pytest.mark.parametrize(
    "unseen, seen",
    [
        ("grab the red block", "pick up the red block"),
        ("halt", "stop"),
        ("grab the crimson block", "pick up the red block"),
    ],
)
def test_unseen_synonyms_ground_like_their_seed_words(grounder, unseen, seen, make_world):
    world = make_world(
        [
            ("red_block", "block", "red", (0.7, 0.2)),
            ("green_block", "block", "green", (0.7, -0.2)),
            ("white_cup", "cup", "white", (0.85, 0.0)),
        ]
    )
    a, b = grounder.ground(unseen, world), grounder.ground(seen, world)
    assert a.understood and (a.command, a.object) == (b.command, b.object)


# -- junk ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "text",
    [
        "",
        "   ",
        "!!!",
        "asdf qwer zxcv",
        "Nimm den roten Block und leg ihn hin",
        "これは日本語です",
        "the the the",
        "blorp snerf the glimbo",
        " ".join(["lorem ipsum dolor sit amet"] * 100),
    ],
)
def test_junk_is_not_understood_and_never_raises(grounder, text, kitchen):
    r = grounder.ground(text, kitchen())
    assert r.understood is False and r.reason
    json.dumps(r.to_dict())


def test_bad_arguments_raise_value_errors(grounder, kitchen):
    with pytest.raises(ValueError, match="holding"):
        grounder.ground("put it down", kitchen(), holding="no_such_thing")
    with pytest.raises(ValueError, match="str"):
        grounder.ground(42, kitchen())


# -- exactness of the tree inference -----------------------------------------------------------------------
@pytest.mark.parametrize(
    "text",
    [
        "put it on the book",
        "don't pick up the red block",
        "move a little to the left",
        "pick up the green block",
        "put it next to the cup",
        "move slowly",
    ],
)
def test_dynamic_program_equals_brute_force(grounder, text, make_world):
    world = make_world(
        [
            ("cup", "cup", "white", (0.7, 0.2)),
            ("red_block", "block", "red", (0.6, -0.05)),
            ("green_block", "block", "green", (0.72, 0.3)),
        ],
        holding=None,
    )
    scene = Scene.from_world(world, holding="cup" if "it" in text.split() else None)
    clause = grounder.parse(text).clauses[0]
    ctx = FeatureContext(scene, grounder.seeds, grounder.space)
    root = infer_clause(clause, ctx, grounder.factors, landmark_beam=None, keep=None)
    dp_labels = [n.candidates[n.best].label() for n in root.walk()]
    dp_score = sum(n.local_score(n.best) for n in root.walk())
    bf_score, bf_labels = brute_force(clause, FeatureContext(scene, grounder.seeds, grounder.space), grounder.factors)
    assert dp_score == pytest.approx(bf_score, abs=1e-9)
    assert dp_labels == bf_labels
    assert float(root.max_marginal.max()) == pytest.approx(bf_score, abs=1e-9)


@pytest.mark.parametrize("temperature", [1.0, 4.0])
@pytest.mark.parametrize("text", ["put it on the book", "don't pick up the red block", "put it next to the cup"])
def test_every_nodes_marginal_equals_enumeration(grounder, text, temperature, make_world):
    world = make_world(
        [
            ("cup", "cup", "white", (0.7, 0.2)),
            ("red_block", "block", "red", (0.6, -0.05)),
            ("book", "book", "blue", (0.72, 0.3)),
        ],
        holding=None,
    )
    scene = Scene.from_world(world, holding="cup" if "it" in text.split() else None)
    clause = grounder.parse(text).clauses[0]
    ctx = FeatureContext(scene, grounder.seeds, grounder.space)
    root = infer_clause(clause, ctx, grounder.factors, landmark_beam=None, keep=None, temperature=temperature)
    expected = brute_force_marginals(clause, ctx, grounder.factors, temperature)
    nodes = list(root.walk())
    assert len(nodes) == len(expected) and len(nodes) >= 3
    for node, marginal in zip(nodes, expected):
        np.testing.assert_allclose(node.marginal, marginal, atol=1e-9)
        assert node.marginal.sum() == pytest.approx(1.0)


def test_logsumexp_agrees_with_scipy_including_infinities():
    from scipy.special import logsumexp as scipy_logsumexp

    from dgg_drake.grounding.inference import logsumexp

    x = np.random.default_rng(0).normal(size=(5, 7)) * 30
    x[0, :] = -np.inf
    x[1, 3] = -np.inf
    for axis in (0, 1):
        np.testing.assert_allclose(logsumexp(x, axis=axis), scipy_logsumexp(x, axis=axis))
    assert logsumexp(x[2]) == pytest.approx(scipy_logsumexp(x[2]))
    assert logsumexp(np.array([])) == -np.inf
