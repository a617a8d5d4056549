"""Issue 17: "stop" from every start. A stop's target is where the hand comes to rest ahead along
its motion (systems.trajectory_optimizer._braking_target); when no plan reaches that point, the
arm still comes to rest (plan_with_brake), instead of the old motion going on."""

import numpy as np

from dgg_drake import paths
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.optimizer import MotionPlanner
from dgg_drake.scenario import LoadScenario
from dgg_drake.systems.trajectory_optimizer import _braking_target, plan_with_brake
from dgg_drake.world import World

STOP_LOOKAHEAD = 0.25  # mapping.STOP_LOOKAHEAD [s]


def test_a_stop_whose_braking_point_is_unreachable_still_comes_to_rest():
    # move_can_stop_dont_put_there as it was until the eighth session (the can at (0.65, -0.25)),
    # from its random_2 start: "stop" at 2.8 s, the state predicted for 3.1 s, the empty hand coming
    # down onto the can at 0.2 m/s; its braking point lies 5 cm above the can's top, where the fingers
    # cannot be clear of the can, and the stop found no plan (the pick went on and the run ended with
    # 4 contacts).
    fig1 = (paths.SCENARIOS_DIR / "move_can_stop_dont_put_there.yaml").read_text()
    assert "pose: {xyz: [0.6, -0.5, 0.78]}" in fig1
    scenario = LoadScenario(data=fig1.replace("pose: {xyz: [0.6, -0.5, 0.78]}", "pose: {xyz: [0.65, -0.25, 0.78]}"))
    world = World.from_scenario(scenario)
    q = np.array([-0.659379, -0.355585, 1.628264, 0.657002, -1.364658, 1.879288, 0.023187])
    v = np.array([-0.248307, 0.241595, -0.063605, 0.650846, 0.16791, -0.15592, 0.451202])
    H = CostParameters(
        collision_weight=3.0, smoothness_weight=9.0, position_weight=10.0, target_position=[0.674, -0.248, 0.857]
    )
    planner = MotionPlanner(world)
    direct = planner.plan(world, _braking_target(planner, H, q, v, STOP_LOOKAHEAD), q, v, None)
    assert not direct.success  # the case this test is about
    result = plan_with_brake(planner, world, H, q, v, None, None, STOP_LOOKAHEAD)
    assert result.success, result.message
    assert "braking point" in result.message
    trajectory = result.trajectory
    end = trajectory.end_time()
    assert np.allclose(trajectory.derivative(end), 0.0, atol=1e-6)  # at rest
    p_start, v_start = planner.model.kinematics.gripper_motion(q, v)
    p_end = planner.model.kinematics.forward(trajectory.value(np.array([end]))).p_WG[0]
    assert np.linalg.norm(p_end - p_start) < 0.05  # stopped close to where the stop found it
    assert result.min_clearance > 0.0
    # A stop whose braking point a plan reaches is planned there (the fallback changes nothing).
    reachable = plan_with_brake(planner, world, H, q, 0.0 * v, None, None, STOP_LOOKAHEAD)
    assert reachable.success and reachable.message.startswith("ok") and "braking point" not in reachable.message
