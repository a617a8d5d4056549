"""The MotionPlanner: program structure, reaching (SNOPT, IPOPT), the terms' effects, failures.

Every solver result is checked by its numbers on an independent dense check (a fresh planning
context, 400 samples): terminal error, clearance, joint position and velocity limits.
"""

from dataclasses import replace

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.inverse_kinematics import (
    MinimumDistanceLowerBoundConstraint,
    PositionConstraint,
)
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from dgg_drake.costs import terms
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.fetch import (
    GRIPPER_UP_AXIS_G,
    TORSO_JOINT,
    AddFetch,
    arm_position_limits,
    fetch_plant_positions,
)
from dgg_drake.mapping.goals import grasp_position
from dgg_drake.planning import goal_ik
from dgg_drake.planning.model import NEVER_COLLIDING_LINK_PAIRS, PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.planning.problem import TrajectoryProblem
from dgg_drake.planning.program import build_program
from dgg_drake.planning.waypoints import WaypointMap
from dgg_drake.world import RobotState, World, WorldObject

READY = np.array([0.22, -0.75, -0.89, 1.22, -0.31, 1.68, 0.04])  # gripper at ~(0.46, -0.26, 0.99)
UPRIGHT = np.array([-0.346, -1.208, -0.028, 1.574, 0.009, 1.184, 0.0])  # gripper down at (0.55, -0.2, 0.9)
TARGET = np.array([0.80, 0.15, 0.80])  # 8 cm above the table top, behind the obstacle
OBSTACLE_CENTER = np.array([0.65, -0.05, 0.85])


def box(name, size, xyz, category="box"):
    return WorldObject(name, category, "white", np.array(size, float), RigidTransform(xyz))


def make_world() -> World:
    objects = (
        box("table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36], "table"),
        box("obstacle", [0.08, 0.08, 0.26], OBSTACLE_CENTER),
    )
    return World(
        objects=objects,
        robot=RobotState(q=READY, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2),
    )


@pytest.fixture(scope="module")
def world():
    return make_world()


@pytest.fixture(scope="module")
def planner(world):
    return MotionPlanner(world, PlannerOptions())


def dense_numbers(world, result, q0, holding=None, target=TARGET):
    """(min clearance, terminal error, joint-limit and velocity-limit violation) on 400 samples.

    In a fresh model and contexts, one per phase as the planner uses them: "start" in the first
    segment, "approach" in the last 20% of the duration, "transit" in between.
    """
    model = PlanningModel(world)
    trajectory = result.trajectory
    times = np.linspace(0.0, trajectory.duration(), 400)
    q, qdot = trajectory.value(times), trajectory.derivative(times)
    phases = np.where(
        times <= result.start_phase_end,
        "start",
        np.where(times >= 0.8 * trajectory.duration(), "approach", "transit"),
    )
    clearance = np.inf
    for phase in ("start", "transit", "approach"):
        context = model.create_context()
        model.configure(context, world, q0, holding, target, 0.015, phase=phase)
        if np.any(phases == phase):
            clearance = min(clearance, model.min_clearances(context, q[phases == phase], 0.05)[0].min())
    error = np.linalg.norm(model.kinematics.forward(q[-1:]).p_WG[0] - target) if target is not None else 0.0
    lower, upper = arm_position_limits()
    position_violation = np.max(np.maximum(0, np.maximum(lower - q, q - upper)))
    velocity_violation = np.max(np.maximum(0, np.abs(qdot) - model.velocity_upper))
    return clearance, error, position_violation, velocity_violation


def test_program_structure(planner, world):
    H = CostParameters(
        position_weight=1.0,
        target_position=TARGET,
        repulsion_weight=1.0,
        repulsion_sources=[OBSTACLE_CENTER],
    )
    planner.plan(world, H, READY)  # configures the planner's contexts
    knot_times = np.linspace(0.0, 2.0, 5)
    problem = TrajectoryProblem(
        H=H,
        target=TARGET,
        R_target=np.eye(3),
        up_axis_G=np.array([0, 0, 1.0]),
        samples_per_segment=4,
        collision_samples_per_segment=5,
        margin=0.015,
        collision_weight=1e4,
        goal_position=TARGET,
        target_reachable=True,
    )
    seed = WaypointMap(knot_times, [0.0], READY, np.zeros(7)).trajectory(np.tile(READY, 7))
    prog, x = build_program(planner.contexts, problem, knot_times, READY, np.zeros(7), seed)
    assert x.size == (2 * 4 - 1) * 7
    # One exact quadratic smoothness cost and one vectorised Python cost for everything kinematic.
    assert len(prog.quadratic_costs()) == 1
    assert [b.evaluator().get_description() for b in prog.generic_costs()] == ["trajectory_terms"]
    constraints = [type(b.evaluator()) for b in prog.generic_constraints()]
    # A C++ minimum-distance constraint at each of the 4 x 5 collision samples after t=0, and one
    # terminal position constraint.
    assert constraints.count(MinimumDistanceLowerBoundConstraint) == 4 * 5
    assert constraints.count(PositionConstraint) == 1
    assert len(prog.linear_equality_constraints()) == 1  # collision samples tied to the waypoints
    assert prog.num_vars() == x.size + 4 * 5 * 7


@pytest.mark.parametrize("solver", ["snopt", "ipopt"])
def test_reach_around_an_obstacle(world, solver):
    planner = MotionPlanner(world, PlannerOptions(solver=solver))
    H = CostParameters(position_weight=1.0, target_position=TARGET)
    result = planner.plan(world, H, READY, np.zeros(7))
    assert result.success, result.message
    assert result.solver == solver
    clearance, error, position_violation, velocity_violation = dense_numbers(world, result, READY)
    assert error <= 0.01
    assert clearance >= 0.0
    assert position_violation <= 1e-6 and velocity_violation <= 1e-6
    times = np.linspace(0.0, result.duration, 2000)
    accelerations = np.abs(result.trajectory.second_derivative(times))
    assert np.all(accelerations <= planner.model.acceleration_upper + 1e-6)
    # The straight joint-space line collides (depth ~7 cm), so the obstacle really was avoided.
    assert result.starts[0].name == "straight"
    # The reported numbers agree with the independent check.
    assert result.terminal_position_error == pytest.approx(error, abs=1e-6)
    np.testing.assert_allclose(result.trajectory.value(0.0), READY, atol=1e-12)
    np.testing.assert_allclose(result.trajectory.derivative(result.duration), np.zeros(7), atol=1e-12)


def test_raising_repulsion_moves_the_path_away_from_the_source(world):
    source = np.array([0.75, 0.0, 0.95])
    # The same program but for the repulsion term: the path acceleration term, which only a
    # plain reach gets (no repulsion), is left out of all three.
    planner = MotionPlanner(world, PlannerOptions(path_acceleration_weight=0.0))

    def closest_approach(weight):
        H = CostParameters(
            position_weight=1.0,
            target_position=TARGET,
            repulsion_weight=weight,
            repulsion_sources=[source],
        )
        result = planner.plan(world, H, READY)
        assert result.success, result.message
        times = np.linspace(0.0, result.duration, 300)
        path = planner.model.kinematics.forward(result.trajectory.value(times)).p_WG
        return np.linalg.norm(path - source, axis=1).min()

    without, weak, strong = closest_approach(0.0), closest_approach(1.0), closest_approach(10.0)
    assert without < weak < strong
    assert strong > without + 0.1


def test_raising_smoothness_shortens_the_joint_path(planner, world):
    def joint_path_length(weight):
        H = CostParameters(smoothness_weight=weight, position_weight=3.0, target_position=TARGET)
        result = planner.plan(world, H, READY)
        assert result.success, result.message
        times = np.linspace(0.0, result.duration, 600)
        return np.trapezoid(np.linalg.norm(result.trajectory.derivative(times), axis=1), times)

    assert joint_path_length(10.0) < joint_path_length(1.0) < joint_path_length(0.1)


def test_upvector_cost_keeps_the_gripper_upright_along_the_whole_trajectory(planner, world):
    # The orientation term pulls the gripper to pitch 1 rad at the target; the up-vector term
    # resists.
    quaternion = RotationMatrix(RollPitchYaw(0.0, 1.0, 0.0)).ToQuaternion()
    target = np.array([0.7, -0.3, 0.8])

    def max_tilt_degrees(weight):
        H = CostParameters(
            position_weight=1.0,
            target_position=target,
            orientation_weight=1.0,
            target_orientation=[quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z()],
            upvector_weight=weight,
            target_upvector=[0.0, 0.0, 1.0],
        )
        result = planner.plan(world, H, UPRIGHT)
        assert result.success, result.message
        times = np.linspace(0.0, result.duration, 400)
        R_WG = planner.model.kinematics.forward(result.trajectory.value(times)).R_WG
        up_axes = R_WG @ GRIPPER_UP_AXIS_G  # the gripper's up axis in W, per sample
        return np.degrees(np.arccos(np.clip(up_axes[:, 2], -1.0, 1.0))).max()

    assert max_tilt_degrees(0.0) > 15.0  # without the term the gripper does tilt
    assert max_tilt_degrees(100.0) <= 10.0  # the start points straight down


def test_unreachable_target_is_a_result_not_an_exception(planner, world):
    far = np.array([1.6, 0.0, 0.9])  # 1.5 m from the shoulder; the arm reaches ~1 m
    result = planner.plan(world, CostParameters(position_weight=1.0, target_position=far), READY)
    assert not result.success
    assert not result.target_reachable
    assert "out of reach" in result.message
    clearance, error, position_violation, velocity_violation = dense_numbers(world, result, READY, target=far)
    assert error > 0.3  # it says so because it is so
    assert clearance >= 0.0 and position_violation <= 1e-6 and velocity_violation <= 1e-6
    # It still moves towards the target as far as it can.
    start = planner.model.kinematics.forward(READY[None]).p_WG[0]
    assert error < np.linalg.norm(start - far) - 0.2
    assert result.to_dict()["success"] is False
    # One start and no re-solve rounds: nothing better can come of them.
    assert len(result.starts) == 1 and result.collision_rounds == 0


def test_without_a_target_a_moving_arm_comes_smoothly_to_rest(planner, world):
    v0 = np.array([0.3, -0.2, 0.1, 0.2, 0.0, -0.1, 0.2])
    result = planner.plan(world, CostParameters(), READY, v0)
    assert result.success, result.message
    np.testing.assert_allclose(result.trajectory.derivative(0.0), v0, atol=1e-12)
    np.testing.assert_allclose(result.trajectory.derivative(result.duration), np.zeros(7), atol=1e-12)
    assert np.isnan(result.terminal_position_error)
    assert np.abs(result.trajectory.positions[-1] - READY).max() < 0.3


def test_holding_an_object_attaches_its_box_to_the_gripper(world):
    # A cube held 6 cm in front of the gripper: the held box counts as robot, its world copy not.
    planner = MotionPlanner(
        World(
            objects=world.objects + (box("cube", [0.05, 0.05, 0.05], [0.0, 0.0, 0.0], "cube"),),
            robot=world.robot,
        ),
        PlannerOptions(),
    )
    X_WG = planner.model.gripper_pose(planner.context, READY)
    X_WO = X_WG @ RigidTransform([0.06, 0.0, 0.0])
    holding_world = World(
        objects=world.objects + (WorldObject("cube", "cube", "blue", np.full(3, 0.05), X_WO),),
        robot=RobotState(q=READY, v=np.zeros(7), X_WG=X_WG, torso_lift=0.2, holding="cube"),
    )
    result = planner.plan(
        holding_world,
        CostParameters(position_weight=1.0, target_position=TARGET),
        READY,
        None,
        "cube",
    )
    assert result.success, result.message
    assert result.scene.holding == "cube"
    np.testing.assert_allclose(result.scene.X_GO.translation(), [0.06, 0.0, 0.0], atol=1e-9)
    # The held box, moved along the plan, stays clear of the obstacle and the table top.
    times = np.linspace(0.0, result.duration, 300)
    held_centres = [
        (planner.model.gripper_pose(planner.context, q) @ result.scene.X_GO).translation()
        for q in result.trajectory.value(times)
    ]
    obstacle_half = np.array([0.04, 0.04, 0.13]) + 0.025
    inside = [np.all(np.abs(c - OBSTACLE_CENTER) < obstacle_half) for c in held_centres]
    assert not any(inside)
    with pytest.raises(ValueError, match="holding='mug' names no object"):
        planner.plan(holding_world, CostParameters(), READY, None, "mug")


def test_grasp_target_and_support_are_configured_for_the_final_approach(world):
    cube = box("cube", [0.05, 0.05, 0.05], [0.8, 0.15, 0.745], "cube")
    scene_world = World(objects=world.objects + (cube,), robot=world.robot)
    model = PlanningModel(scene_world)
    context = model.create_context()
    scene = model.configure(context, scene_world, READY, None, cube.position, 0.015, phase="approach")
    assert scene.grasp_targets == ("cube",)
    assert scene.lowered_supports == ("table",)  # the table under the target
    # On the way there both count in full.
    scene = model.configure(context, scene_world, READY, None, cube.position, 0.015)
    assert scene.grasp_targets == () and scene.lowered_supports == ()
    # The mapper's grasp point: the hand comes down over the cube, its fingertips clear of the table
    # (the arm keeps the margin from the table; only the hand sees it lowered).
    planner = MotionPlanner(scene_world, PlannerOptions())
    target = grasp_position(cube)
    result = planner.plan(scene_world, CostParameters(position_weight=1.0, target_position=target), READY)
    assert result.success, result.message
    assert result.terminal_position_error <= 0.01


def test_invalid_inputs_raise_value_errors_naming_them(planner, world):
    with pytest.raises(ValueError, match="q0 must be 7 finite numbers"):
        planner.plan(world, CostParameters(), np.zeros(6))
    with pytest.raises(ValueError, match="v0 must be 7 finite numbers"):
        planner.plan(world, CostParameters(), READY, np.full(7, np.nan))
    with pytest.raises(ValueError, match="solver='cplex'"):
        PlannerOptions(solver="cplex")
    with pytest.raises(ValueError, match="starts="):
        PlannerOptions(starts=("teleport",))


def test_never_colliding_pairs_do_not_touch_in_random_configurations():
    # The filtered self-collision pairs, checked in a plain plant (no filters beyond Drake's own).
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    model = AddFetch(plant)
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    inspector = scene_graph.model_inspector()
    pairs = {frozenset((a, b)) for a, b in NEVER_COLLIDING_LINK_PAIRS}
    lower, upper = arm_position_limits()
    lower, upper = (
        np.where(np.isfinite(lower), lower, -np.pi),
        np.where(np.isfinite(upper), upper, np.pi),
    )
    rng = np.random.default_rng(123)
    assert plant.HasJointNamed(TORSO_JOINT)
    for _ in range(300):
        q = fetch_plant_positions(plant, model, rng.uniform(lower, upper), 0.2, 0.04)
        plant.SetPositions(plant_context, q)
        query = plant.get_geometry_query_input_port().Eval(plant_context)
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(0.0):
            names = frozenset(plant.GetBodyFromFrameId(inspector.GetFrameId(g)).name() for g in (pair.id_A, pair.id_B))
            assert not (names in pairs and pair.distance < 0), names


def test_plan_command_solves_from_a_scenario_and_reports_json_numbers():
    import json

    from dgg_drake.paths import DEFAULT_SCENARIO
    from dgg_drake.planning.commands import parse_xyz, plan_command

    out = plan_command(str(DEFAULT_SCENARIO), [0.75, -0.2, 0.80], ["laptop"], "snopt")
    assert out["success"], out["message"]
    assert out["terminal_position_error_m"] <= 0.01 and out["min_clearance_m"] >= 0.0
    assert out["scene"]["holding"] == "cube"  # the scenario starts holding the cube
    assert set(out["cost_terms"]) == set(terms.TERM_NAMES)
    assert out["cost_terms"]["repulsion"] > 0  # --avoid laptop became a repulsion source
    json.dumps(out)  # plain JSON types only
    assert parse_xyz("0.8, 0.1,0.8") == [0.8, 0.1, 0.8]
    with pytest.raises(ValueError, match="--target '0.8,0.1'"):
        parse_xyz("0.8,0.1")
    with pytest.raises(ValueError, match="--avoid sofa: no such object; the scenario has: table, laptop, cube"):
        plan_command(str(DEFAULT_SCENARIO), [0.75, -0.2, 0.80], ["sofa"], "snopt")
    with pytest.raises(ValueError, match="--solver 'gurobi'"):
        plan_command(str(DEFAULT_SCENARIO), [0.75, -0.2, 0.80], [], "gurobi")


def test_placing_the_held_cube_from_the_tucked_start_of_the_shipped_scenario():
    # What the ConstraintMapper asks for "put the cube on the table" in the paper's scenario: the
    # arm starts tucked with the cube in the gripper (pressed against the torso), the cube should
    # stay upright (up-vector weight 100) and end just above the table top. The scenario's grasp
    # makes the cube's up axis the gripper's palm axis, so an upright cube would put the hand under
    # it, inside the table: the up-vector term is a cost and gives way; reaching is a constraint.
    from dgg_drake.paths import DEFAULT_SCENARIO
    from dgg_drake.planning.commands import initial_world
    from dgg_drake.scenario import LoadScenario

    world = initial_world(LoadScenario(filename=DEFAULT_SCENARIO))
    target = np.array([0.695, -0.030, 0.751])
    H = CostParameters(
        collision_weight=3.0,
        position_weight=10.0,
        target_position=target,
        upvector_weight=100.0,
        target_upvector=[0.0, 0.0, 1.0],
    )
    planner = MotionPlanner(world, PlannerOptions())
    result = planner.plan(world, H, world.robot.q, None, "cube")
    assert result.success, result.message
    assert any("planner_held_object" in pair for pair in result.scene.start_contacts)
    clearance, error, position_violation, velocity_violation = dense_numbers(
        world, result, world.robot.q, holding="cube", target=target
    )
    assert error <= 0.01 and clearance >= 0.0
    assert position_violation <= 1e-6 and velocity_violation <= 1e-6
    assert result.cost_terms["upvector"] > 0


def test_the_start_phase_lasts_until_a_retreat_leaves_the_released_cube(world):
    # The fingers straddle a just-released cube (start contacts with it); a 6 cm retreat keeps
    # them within the margin of it for longer than the first segment, and a constraint at the
    # margin there would make the program infeasible. The start phase (contacts not checked) lasts
    # until the straight retreat leaves the cube; the hand still never goes into it.
    from dgg_drake.mapping import grasp_position

    cube = box("cube", [0.05, 0.05, 0.05], [0.72, -0.3, 0.745], "cube")
    scene_world = World(objects=world.objects + (cube,), robot=world.robot)
    planner = MotionPlanner(scene_world, PlannerOptions())
    grasp = grasp_position(cube)
    down = dict(upvector_weight=30.0, target_upvector=[0.0, 0.0, 1.0], collision_weight=3.0)
    reach = planner.plan(scene_world, CostParameters(position_weight=10.0, target_position=grasp, **down), READY)
    assert reach.success, reach.message
    q_release = reach.trajectory.positions[-1]
    up = grasp + np.array([0.0, 0.0, 0.06])
    retreat = planner.plan(scene_world, CostParameters(position_weight=10.0, target_position=up, **down), q_release)
    contacts = retreat.scene.start_contacts
    assert any("object_cube" in pair for pair in contacts)
    knot_times = retreat.trajectory.times
    goal = retreat.trajectory.positions[-1]
    phase_times = planner.contexts.phase_times
    start_end, approach_start = phase_times(scene_world, knot_times, q_release, goal, contacts)
    assert knot_times[1] < start_end <= approach_start
    # Other start contacts (a held object against the torso, the table under the fingertips) must
    # be left within the first segment.
    for pair in (
        "fetch::planner_held_object|fetch::torso_lift_link_collision",
        "fetch::l_gripper_finger_link_collision|object_table",
    ):
        assert phase_times(scene_world, knot_times, q_release, goal, (pair,))[0] == knot_times[1]

    # The dense checks excuse only pairs touching at the start (2 mm), except for the object
    # between the fingers, which is excused within the margin as for the constraints.
    model = PlanningModel(scene_world)
    context = model.create_context()
    strict = model.configure(context, scene_world, q_release, None, None, 0.002, phase="start")
    assert not strict.start_contacts
    loose = model.configure(
        context,
        scene_world,
        q_release,
        None,
        None,
        0.002,
        phase="start",
        straddled=planner.contexts.straddled_objects(scene_world, q_release),
        straddled_margin=0.015,
    )
    assert set(loose.start_contacts) == {p for p in contacts if "object_cube" in p}

    assert retreat.success and retreat.solver_success, retreat.message
    context = model.create_context()
    model.configure(context, scene_world, q_release, None)
    times = np.linspace(0.0, retreat.duration, 200)
    clearances, names = model.min_clearances(context, retreat.trajectory.value(times), 0.05)
    assert clearances.min() >= 0.0, names[int(np.argmin(clearances))]
    assert clearances[-1] >= 0.015  # clear of it by the margin at the end
    assert retreat.terminal_position_error <= 0.01


def test_the_ready_pose_points_the_gripper_down_clear_of_the_robot():
    # The planner unfolds the arm through it: it must be clear of the robot's own links.
    from dgg_drake.fetch import READY_ARM_POSITIONS

    empty = World(
        objects=(),
        robot=RobotState(q=READY, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2),
    )
    model = PlanningModel(empty)
    context = model.create_context()
    model.configure(context, empty, READY_ARM_POSITIONS, None)
    clearance, _ = model.min_clearances(context, READY_ARM_POSITIONS[None], 0.1)
    assert clearance[0] >= 0.05
    X_WG = model.gripper_pose(context, READY_ARM_POSITIONS)
    up = X_WG.rotation().matrix() @ GRIPPER_UP_AXIS_G
    assert up[2] > np.cos(np.radians(2.0))
    np.testing.assert_allclose(X_WG.translation(), [0.555, -0.205, 0.895], atol=0.01)


def test_a_far_goal_is_chosen_with_the_orientation_terms_a_near_one_closest_to_the_start(planner, world):
    # For a far reach the IK goal already points the gripper the way the orientation term asks
    # (the initial guesses then end there); a short move keeps the configuration closest to q0.
    R_target = RotationMatrix(RollPitchYaw(0.0, np.pi / 2, 0.0))  # gripper x axis pointing down
    quaternion = R_target.ToQuaternion()
    H = CostParameters(
        collision_weight=1.0,
        position_weight=1.0,
        target_position=TARGET,
        orientation_weight=1.0,
        target_orientation=[quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z()],
    )
    planner.plan(world, H, READY)  # configures the contexts
    problem = TrajectoryProblem(
        H=H,
        target=TARGET,
        R_target=R_target.matrix(),
        up_axis_G=GRIPPER_UP_AXIS_G,
        samples_per_segment=2,
        collision_samples_per_segment=2,
        margin=0.015,
        collision_weight=1e4,
    )
    context = planner.context

    def angle_to_target(q):
        R = planner.model.gripper_pose(context, q).rotation()
        return R.InvertAndCompose(R_target).ToAngleAxis().angle()

    oriented, reached = goal_ik.goal_configuration(planner.contexts, READY, problem)
    plain, plain_reached = goal_ik.solve_ik(planner.contexts, READY, READY, TARGET, problem, terms=False)
    assert reached and plain_reached
    assert angle_to_target(oriented) < angle_to_target(plain) - 0.1
    near = planner.model.gripper_pose(context, READY).translation() + [0.0, 0.0, 0.05]
    q_near, _ = goal_ik.goal_configuration(planner.contexts, READY, replace(problem, target=near))
    q_plain, _ = goal_ik.solve_ik(planner.contexts, READY, READY, near, problem, collision=False, terms=False)
    np.testing.assert_allclose(q_near, q_plain, atol=1e-6)
