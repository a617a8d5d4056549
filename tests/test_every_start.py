"""Issue 17: every task from every start. A small representative subset of
`dgg-drake evaluate --starts` (the whole table is in docs/evaluation.md, "Every start")."""

import copy
from types import SimpleNamespace

import numpy as np
import pytest

from dgg_drake import paths
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.evaluation_starts import (
    START_CLEARANCE,
    is_clear_start,
    random_clear_starts,
    start_configuration,
    start_names,
    with_start,
)
from dgg_drake.fetch import TUCKED_ARM_POSITIONS
from dgg_drake.grounding.commands import initial_world
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario, _explain_late_completion
from dgg_drake.world import World

TARGET_TOLERANCE = 0.01  # PlannerOptions.target_tolerance [m]


def _scenario(name):
    return LoadScenario(filename=paths.SCENARIOS_DIR / f"{name}.yaml")


def test_random_starts_are_seeded_inside_the_limits_and_clear():
    scenario = _scenario("put_cube_slowly")
    model = PlanningModel(World.from_scenario(scenario))
    first = random_clear_starts(scenario, 3, seed=0, model=model)
    again = random_clear_starts(scenario, 3, seed=0, model=model)
    other = random_clear_starts(scenario, 3, seed=1, model=model)
    assert all(np.array_equal(a, b) for a, b in zip(first, again))
    assert not any(np.allclose(a, b) for a, b in zip(first, other))
    for q in first:
        finite = np.isfinite(model.position_lower)
        assert np.all(q[finite] >= model.position_lower[finite])
        assert np.all(q[finite] <= model.position_upper[finite])
        assert is_clear_start(scenario, q, model)  # with the cube in the hand
    assert start_names(3) == ("tucked", "ready", "random_0", "random_1", "random_2")
    assert np.array_equal(start_configuration(scenario, "random_2", 0, model), first[2])
    with pytest.raises(ValueError, match="unknown start 'sideways'"):
        start_configuration(scenario, "sideways")


def test_a_start_in_collision_is_not_a_clear_start():
    scenario = _scenario("put_cube_slowly")
    model = PlanningModel(World.from_scenario(scenario))
    # Tucked with the cube in the hand: the cube lies against the torso, closer than START_CLEARANCE.
    world = initial_world(with_start(scenario, TUCKED_ARM_POSITIONS))
    context = model.create_context()
    model.configure(context, world, TUCKED_ARM_POSITIONS, "cube")
    clearance = model.min_clearances(context, TUCKED_ARM_POSITIONS[None], START_CLEARANCE)[0][0]
    assert is_clear_start(scenario, TUCKED_ARM_POSITIONS, model) == (clearance >= START_CLEARANCE)


def test_from_tucked_holding_the_largest_object_a_place_gets_a_plan():
    # The 12 cm can (the tallest object our scenes hold), from the tucked pose, onto the table
    # beside the book: the plan issue 17 found none for (958 ms, plan_success false).
    scenario = copy.deepcopy(_scenario("move_can_dont_put_on_book"))
    scenario.robot.holding = "can"
    scenario = with_start(scenario, TUCKED_ARM_POSITIONS)
    planner = MotionPlanner(World.from_scenario(scenario))
    world = initial_world(scenario)
    target = np.array([0.7, -0.25, 0.72 + 0.06 + 0.02])
    H = CostParameters(position_weight=1.0, target_position=target)
    result = planner.plan(world, H, world.robot.q, None, "can")
    assert result.success, result.message
    assert result.terminal_position_error <= TARGET_TOLERANCE
    assert result.min_clearance > 0.0
    end = result.trajectory.value(result.trajectory.end_time())
    assert np.linalg.norm(planner.model.gripper_pose(planner.context, end).translation() - target) <= TARGET_TOLERANCE
    assert np.allclose(result.trajectory.value(0.0), TUCKED_ARM_POSITIONS)
    assert np.allclose(result.trajectory.derivative(0.0), 0.0)


def test_slowly_near_the_person_from_tucked_holding_the_cube_succeeds():
    run = RunScenario(_scenario("put_cube_slowly_near_person_from_tucked"), planning_latency=0.3)
    report = run.report
    assert report["success"], report["checks"]
    assert report["collisions"] == 0
    assert report["checks"]["speed_limit"]["tested"]


def test_a_run_too_short_for_the_motion_says_what_it_needed():
    plan = SimpleNamespace(success=True, time=1.0, effective_time=1.3, duration=25.0)
    log = SimpleNamespace(plan_reports=[(1.0, plan)])
    scenario = SimpleNamespace(language=[SimpleNamespace(time=0.5)])
    checks = {"complete_before_end": {"ok": False, "completion_time_s": None}}
    _explain_late_completion(checks, scenario, log, sim_time=20.0)
    check = checks["complete_before_end"]
    assert check["needs_s"] == pytest.approx(1.3 + 25.0 - 0.5)
    assert "needs at least 25.8 s" in check["reason"]
    done = {"complete_before_end": {"ok": True, "completion_time_s": 5.0}}
    _explain_late_completion(done, scenario, log, sim_time=20.0)
    assert "reason" not in done["complete_before_end"]


def test_a_speed_zone_around_the_person_holds_around_their_whole_box():
    # From this random start the hand passes 0.55 m under the person's centre, inside 0.4 m of
    # them, outside the sphere of the zone's radius at their centre (measured: 0.73 m/s there).
    from dgg_drake.planning.timing import _distance_to_boxes

    scenario = _scenario("put_cube_slowly_near_person")
    world = initial_world(with_start(scenario, start_configuration(scenario, "random_1")))
    person, plate = world.object("person"), world.object("plate")
    slow = 0.07  # [m/s] "slowly"
    H = CostParameters(
        position_weight=1.0,
        target_position=plate.position + np.array([0.0, 0.0, 0.05]),
        speed_weight=10.0,
        max_speed=slow,
        target_velocity=np.zeros(3),
        speed_zone_center=person.position,
        speed_zone_radius=0.45 + 0.5 * float(np.max(person.size[:2])),
        upvector_weight=100.0,
    )
    planner = MotionPlanner(world)
    result = planner.plan(world, H, world.robot.q, None, "cube")
    assert result.success, result.message
    t = np.linspace(0.0, result.trajectory.duration(), 2000)
    samples = planner.model.kinematics.forward(result.trajectory.value(t))
    speeds = np.linalg.norm(samples.translational_velocity(result.trajectory.derivative(t)), axis=1)
    near = _distance_to_boxes(samples.p_WG, [person]) <= 0.4  # the scenario's speed_limit.within_m
    assert near.sum() > 100
    assert speeds[near].max() <= slow


def test_the_place_goal_of_a_held_object_follows_the_grasp_it_is_held_in():
    # Placed upright, the cup's centre lands on the spot whatever grasp holds it: from its own
    # start (top-down) the gripper ends straight above it; from tucked (the side grasp of
    # start_grasp) beside it at its height. Before the grasp offset turned upright the goal of a
    # tilted cup was 3.8 cm low: inside the plate, and no plan.
    from dgg_drake.mapping import gripper_goal_for

    scenario = _scenario("put_cup_upright")
    own = np.array(list(scenario.robot.initial_positions.values()))
    spot = np.array([0.75, 0.15, 0.785])
    for q, vertical in ((own, True), (TUCKED_ARM_POSITIONS, False)):
        world = initial_world(with_start(scenario, q))
        cup = world.object("cup")
        p_GO = (world.robot.X_WG.inverse() @ cup.X_WO).translation()
        goal = gripper_goal_for(cup, spot, world)
        offset = goal - spot
        assert np.linalg.norm(offset) == pytest.approx(np.linalg.norm(p_GO), abs=1e-6)
        if vertical:
            assert np.linalg.norm(offset[:2]) < 1e-3 and offset[2] > 0.0  # above the cup's centre
        else:
            assert abs(offset[2]) < 1e-3  # beside it
