"""Issue 17: "don't put it on the book" keeps the hand away from the book from every start. The
objects H's repulsion sources lie on are larger for the planner (planning.keep_away), a bound on
the hand's distance rather than only the soft repulsion term."""

import dataclasses

import numpy as np

from dgg_drake import paths
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.evaluation_starts import start_configuration, with_start
from dgg_drake.grounding.commands import initial_world
from dgg_drake.planning.keep_away import KEEP_AWAY_PADDING, kept_away_objects, with_kept_away_padded
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

# The mapper's H for the pick of move_can_dont_put_on_book ("move the can on the table, but don't
# put it on the book"): sources on the book's top and centre, and on the table around it.
BOOK_SOURCES = [
    [0.72, 0.1, 0.735],
    [0.72, 0.1, 0.735],
    [0.61, -0.04999999999999999, 0.75],
    [0.61, 0.25, 0.75],
    [0.83, -0.04999999999999999, 0.75],
    [0.83, 0.25, 0.75],
]


def _pick_H():
    return CostParameters(
        collision_weight=3.0,
        smoothness_weight=3.0,
        position_weight=10.0,
        target_position=[0.65, -0.25, 0.8140000000000001],  # as the mapper computed it (to the bit)
        orientation_weight=10.0,
        target_orientation=[0.5, 0.5, 0.5, -0.5],
        upvector_weight=100.0,
        repulsion_weight=30.0,
        repulsion_sources=np.array(BOOK_SOURCES),
    )


def _scenario():
    return LoadScenario(filename=paths.SCENARIOS_DIR / "move_can_dont_put_on_book.yaml")


def test_the_objects_the_sources_lie_on_are_kept_away_from_but_not_the_table_or_the_target():
    world = World.from_scenario(_scenario())
    H = _pick_H()
    assert kept_away_objects(world, H, None) == ("book",)
    assert kept_away_objects(world, dataclasses.replace(H, repulsion_weight=0.0), None) == ()
    # The target on the book (a place there): the book cannot be kept away from.
    on_book = dataclasses.replace(H, target_position=[0.72, 0.12, 0.8])
    assert kept_away_objects(world, on_book, None) == ()
    padded = with_kept_away_padded(world, ("book",))
    assert np.allclose(padded.object("book").size, world.object("book").size + 2 * KEEP_AWAY_PADDING)
    assert np.array_equal(padded.object("can").size, world.object("can").size)


def test_a_pick_from_a_random_start_keeps_its_hand_away_from_the_book():
    # From random_0 the pick's finger passed 1.1 cm from the book (the scenario checks 3 cm).
    scenario = _scenario()
    model = PlanningModel(World.from_scenario(scenario))
    q0 = start_configuration(scenario, "random_0", 0, model)
    world = initial_world(with_start(scenario, q0))
    planner = MotionPlanner(World.from_scenario(scenario))
    result = planner.plan(world, _pick_H(), q0, None, None)
    assert result.success, result.message
    # The distance of the arm from the book alone, along the plan.
    book_only = dataclasses.replace(world, objects=(world.object("book"),))
    book_model = PlanningModel(book_only)
    context = book_model.create_context()
    book_model.configure(context, book_only, q0, None, None, 0.0, self_collision=False)
    times = np.linspace(0.0, result.trajectory.end_time(), 300)
    clearances, _ = book_model.min_clearances(context, result.trajectory.value(times), 0.2)
    assert clearances.min() >= 0.03  # the scenario's avoid_distance_m
