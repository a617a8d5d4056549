"""Issue 17: a cup carried with "keep it upright" from a start whose gripper does not point down
stays upright: the goal configuration's IK then has the up-vector term (planning.optimizer,
MotionPlanner._goal_configuration), not only closeness to the start."""

import numpy as np

from dgg_drake import paths
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.evaluation_starts import START_UPRIGHT_TILT_DEG, with_start
from dgg_drake.grounding.commands import initial_world
from dgg_drake.mapping.task_costs import UPRIGHT_WEIGHT
from dgg_drake.metrics import tilt_deg
from dgg_drake.planning.optimizer import MotionPlanner
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World


def _cup_scenario():
    return LoadScenario(filename=paths.SCENARIOS_DIR / "put_cup_upright.yaml")


def test_a_cup_carried_upright_from_a_leaning_start_stays_upright_all_the_way():
    # The place of put_cup_upright from its random_2 start (the mapper's H, written out): with the
    # goal configuration closest to the start, the plan ended with the cup 79 degrees over.
    q0 = np.array([-0.58035, -0.521507, 0.83167, -0.837208, -1.260891, 1.601936, 2.851315])
    scenario = with_start(_cup_scenario(), q0)
    world = initial_world(scenario)
    assert tilt_deg(world) <= START_UPRIGHT_TILT_DEG
    target = np.array([0.70135945, 0.13079903, 0.81004239])
    H = CostParameters(
        collision_weight=3.0,
        smoothness_weight=3.0,
        position_weight=10.0,
        target_position=target,
        upvector_weight=UPRIGHT_WEIGHT,
        target_upvector=np.array([0.0, 0.0, 1.0]),
    )
    planner = MotionPlanner(World.from_scenario(scenario))
    result = planner.plan(world, H, q0, None, "cup")
    assert result.success, result.message
    X_GO = world.robot.X_WG.inverse() @ world.object("cup").X_WO
    trajectory = result.trajectory
    tilts = []
    for t in np.linspace(0.0, trajectory.end_time(), 60):
        X_WO = planner.model.gripper_pose(planner.context, trajectory.value(t)) @ X_GO
        tilts.append(np.degrees(np.arccos(min(1.0, abs(X_WO.rotation().matrix()[2, 2])))))
    assert max(tilts) <= 15.0  # the scenario's tolerance
    end = planner.model.gripper_pose(planner.context, trajectory.value(trajectory.end_time())).translation()
    assert np.linalg.norm(end - target) <= 0.01  # PlannerOptions.target_tolerance


def test_a_plan_that_leans_the_cup_it_keeps_upright_fails_its_checks():
    # From tucked the soft up-vector term righted the cup, then let it lean 22.5 degrees on the
    # way: "keep it upright" is now also a bound (planning.checks.UPRIGHT_TOLERANCE_DEG).
    from pydrake.solvers import SolutionResult

    from dgg_drake.fetch import READY_ARM_POSITIONS
    from dgg_drake.planning.checks import UPRIGHT_TOLERANCE_DEG, check_solution
    from dgg_drake.planning.trajectory import HermiteTrajectory
    from dgg_drake.planning.waypoints import WaypointMap

    scenario = with_start(_cup_scenario(), READY_ARM_POSITIONS)
    world = initial_world(scenario)
    assert tilt_deg(world) <= START_UPRIGHT_TILT_DEG
    planner = MotionPlanner(World.from_scenario(scenario))
    H = CostParameters(
        collision_weight=3.0, smoothness_weight=3.0, upvector_weight=UPRIGHT_WEIGHT, target_upvector=[0.0, 0.0, 1.0]
    )
    q_end = np.array(READY_ARM_POSITIONS, dtype=float)
    wrist_flex = np.eye(7)[5]

    def check(*degrees):
        # A 6 s motion through 4 waypoints whose wrist flex is `degrees` from the ready pose's (the
        # cup tilts about as much), at rest at each.
        positions = np.array([q_end + wrist_flex * np.radians(d) for d in degrees])
        q0 = positions[0]
        scene = planner.contexts.configure(world, q0, "cup", None, planner.options.collision_margin)
        problem = planner._problem(H, None, np.eye(3), scene.X_GO.rotation().matrix()[:, 2], "cup")
        knot_times = np.linspace(0.0, 6.0, 4)
        trajectory = HermiteTrajectory(knot_times, positions, np.zeros((4, 7)))
        x = WaypointMap(knot_times, [0.0], q0, np.zeros(7)).decision_vector(trajectory)
        return check_solution(planner.contexts, problem, knot_times, q0, np.zeros(7), x, SolutionResult.kSolutionFound)

    leaning = check(0, 25, 12, 0)
    assert not leaning.feasible and leaning.tilts and leaning.feasible_but_tilt
    assert leaning.tilt_excess_deg > 25.0 - UPRIGHT_TOLERANCE_DEG - 3.0
    assert "leans" in leaning.message
    steady = check(0, 4, 2, 0)
    assert steady.feasible, steady.message
    assert steady.tilt_excess_deg == 0.0
    # Held tilted at the start (a grasp taken in another pose) and righted on the way.
    righted = check(40, 4, 2, 0)
    assert righted.feasible, righted.message
    # Righted part of the way, then leaning back over (from tucked: 12.6 degrees, then 22.5).
    leaning_back = check(40, 14, 25, 0)
    assert not leaning_back.feasible and leaning_back.tilts
