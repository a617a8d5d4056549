"""Issue 14: a plan that only leans the object it keeps upright is preferred to one that collides.

From tucked holding a bottle (benchmark seed 14, episode 51), every start's first solution leaned
the bottle (the tilt excess, 39 deg, counted 0.68 in the violation) and its re-solve with a
heavier up-vector term put the bottle 10 cm into the torso (0.10): the smaller violation won, the
plan failed, and every plan of the episode did (the arm never moved). Violations of different kinds
are not compared (planning.optimizer.standing)."""

from dataclasses import replace

import numpy as np

from dgg_drake import paths
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.evaluation_starts import with_start
from dgg_drake.grounding.commands import initial_world
from dgg_drake.mapping.task_costs import UPRIGHT_WEIGHT
from dgg_drake.planning.optimizer import MotionPlanner, preference, standing
from dgg_drake.planning.results import DenseCheck
from dgg_drake.planning.waypoints import WaypointMap
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

_OK = DenseCheck(
    feasible=True,
    feasible_but_target=True,
    solver_success=True,
    message="ok",
    terms={},
    weighted={},
    total=1.0,
    min_clearance=0.02,
    closest_pair="",
    terminal_error=0.0,
    position_violation=0.0,
    velocity_violation=0.0,
    acceleration_violation=0.0,
    violation=0.0,
    collides=False,
)
LEANS = replace(
    _OK,
    feasible=False,
    feasible_but_target=False,
    feasible_but_tilt=True,
    message="the held object leans to 51.3 deg from upright",
    violation=np.radians(39.3),
    tilt_excess_deg=39.3,
    tilts=True,
)
COLLIDES = replace(
    _OK,
    feasible=False,
    feasible_but_target=False,
    message="collision at t=0.90 s (fetch::torso_lift_link_collision|fetch::planner_held_object, depth 0.1028 m)",
    violation=0.1028,
    min_clearance=-0.1028,
    collides=True,
)


def test_only_leaning_ranks_before_colliding_whatever_the_violations():
    assert standing(LEANS) < standing(COLLIDES)
    assert preference(LEANS) < preference(COLLIDES)
    assert preference(_OK) < preference(LEANS)
    assert preference(replace(COLLIDES, violation=0.01)) < preference(COLLIDES)


def test_a_plan_whose_upright_re_solve_collides_keeps_the_leaning_solution(monkeypatch):
    # The place of put_cup_upright from its random_2 start (tests/test_upright_carry.py), each
    # solve replaced: a start's first solution leans the cup, a re-solve with the up-vector weight
    # grown collides.
    q0 = np.array([-0.58035, -0.521507, 0.83167, -0.837208, -1.260891, 1.601936, 2.851315])
    scenario = with_start(LoadScenario(filename=paths.SCENARIOS_DIR / "put_cup_upright.yaml"), q0)
    world = initial_world(scenario)
    H = CostParameters(
        collision_weight=3.0,
        smoothness_weight=3.0,
        position_weight=10.0,
        target_position=np.array([0.70135945, 0.13079903, 0.81004239]),
        upvector_weight=UPRIGHT_WEIGHT,
        target_upvector=np.array([0.0, 0.0, 1.0]),
    )
    planner = MotionPlanner(World.from_scenario(scenario))

    def solve(problem, knot_times, q0, v0, seed):
        x = WaypointMap(knot_times, [0.0], q0, v0).decision_vector(seed)
        return x, (LEANS if problem.H.upvector_weight <= UPRIGHT_WEIGHT else COLLIDES)

    monkeypatch.setattr(planner, "_solve", solve)
    result = planner.plan_direct(world, H, q0, np.zeros(7), "cup", None)
    assert result.success and result.leans, result.message
    assert result.min_clearance > 0.0
