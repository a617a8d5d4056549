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
