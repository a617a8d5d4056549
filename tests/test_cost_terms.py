"""Each cost term against a direct numeric integral; every analytic gradient vs finite differences.

The "direct" integrals use Drake's MultibodyPlant and SceneGraph at 2001 times along a known
trajectory (independent of the planner's numpy kinematics and quadrature); the planner's values use
its own samples along the Hermite segments.
"""

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RollPitchYaw, RotationMatrix
from pydrake.multibody.tree import JacobianWrtVariable

from dgg_drake.costs import terms
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.cost_functions import CollisionPenaltyCost, TrajectoryCost
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.problem import TrajectoryProblem
from dgg_drake.planning.trajectory import HermiteTrajectory, gauss_samples, segment_samples
from dgg_drake.planning.waypoints import WaypointMap

GOAL = np.array([0.557, -0.441, -0.504, 0.78, -0.132, 1.151, 0.023])  # gripper near (0.8, 0.15, 0.8)
MARGIN = 0.015


@pytest.fixture(scope="module")
def scene(planning_world, ready_arm):
    world = planning_world()
    model = PlanningModel(world)
    context = model.create_context()
    model.configure(context, world, ready_arm, None, None, MARGIN)
    # A known motion: rest-to-rest in joint space from READY to GOAL, through the obstacle.
    knots = np.linspace(0.0, 2.0, 5)
    s = knots / 2.0
    trajectory = HermiteTrajectory(
        knots,
        ready_arm + (3 * s**2 - 2 * s**3)[:, None] * (GOAL - ready_arm),
        ((6 * s - 6 * s**2) / 2.0)[:, None] * (GOAL - ready_arm),
    )
    return model, context, trajectory


def all_terms(**changes) -> CostParameters:
    quaternion = RotationMatrix(RollPitchYaw(0.2, 0.6, -0.3)).ToQuaternion()
    base = {
        "position_weight": 1.0,
        "target_position": [0.8, 0.1, 0.85],
        "orientation_weight": 1.0,
        "target_orientation": [quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z()],
        "upvector_weight": 1.0,
        "target_upvector": [0.1, 0.2, 1.0],
        "speed_weight": 1.0,
        "target_velocity": [0.05, -0.1, 0.02],
        "repulsion_weight": 1.0,
        "repulsion_constant": 8.0,
        "repulsion_sources": [[0.6, -0.1, 1.0], [0.7, 0.3, 0.9]],
    }
    return CostParameters(**(base | changes))


def problem_for(H: CostParameters, up_axis_G=(0.0, 0.0, 1.0)) -> TrajectoryProblem:
    return TrajectoryProblem(
        H=H,
        target=np.asarray(H.target_position),
        R_target=RotationMatrix(Quaternion(H.target_orientation)).matrix(),
        up_axis_G=np.asarray(up_axis_G, dtype=float),
        samples_per_segment=8,
        collision_samples_per_segment=4,
        margin=MARGIN,
        collision_weight=1.0,
    )


def planner_terms(model, trajectory, H, per_segment=8):
    samples = segment_samples(trajectory.times, per_segment)
    wmap = WaypointMap(trajectory.times, samples.times, trajectory.positions[0], trajectory.velocities[0])
    cost = TrajectoryCost(model, wmap, samples.weights, problem_for(H))
    x = wmap.decision_vector(trajectory)
    values, _, _ = cost.terms_at(wmap.positions(x), wmap.velocities(x), samples.weights, gradients=False)
    return values


def direct_integrands(model, context, trajectory, H, times):
    """The paper's integrands from the plant itself, at each time."""
    plant, world_frame = model.plant, model.plant.world_frame()
    target_quaternion = Quaternion(H.target_orientation)
    rows = {name: [] for name in ("position", "orientation", "upvector", "speed", "repulsion", "smoothness")}
    for t in times:
        q, qdot = trajectory.value(t), trajectory.derivative(t)
        plant.SetPositions(context.plant_context, q)
        X_WG = plant.CalcRelativeTransform(context.plant_context, world_frame, model.gripper_frame)
        J = plant.CalcJacobianTranslationalVelocity(
            context.plant_context,
            JacobianWrtVariable.kQDot,
            model.gripper_frame,
            np.zeros(3),
            world_frame,
            world_frame,
        )
        p, v = X_WG.translation(), J @ qdot
        rows["position"].append(np.sum((p - H.target_position) ** 2))
        quaternion = X_WG.rotation().ToQuaternion()
        dot = abs(np.dot(quaternion.wxyz(), target_quaternion.wxyz()))
        rows["orientation"].append((2 * np.arccos(min(1.0, dot))) ** 2)
        n_up = X_WG.rotation().matrix()[:, 2]
        rows["upvector"].append(np.arccos(np.clip(n_up @ H.target_upvector, -1, 1)) ** 2)
        zone = 1.0
        if H.speed_zone_radius > 0:
            zone = 0.5 * (
                1 - np.tanh((np.linalg.norm(p - H.speed_zone_center) - H.speed_zone_radius) / terms.SPEED_ZONE_EDGE)
            )
        rows["speed"].append(zone * np.sum((v - H.target_velocity) ** 2))
        rows["repulsion"].append(
            sum(np.exp(-H.repulsion_constant * np.linalg.norm(p - source)) for source in H.repulsion_sources)
        )
        rows["smoothness"].append(np.sum(qdot**2))
    return {name: np.array(values) for name, values in rows.items()}


@pytest.mark.parametrize("zone_radius", [0.0, 0.15])
def test_kinematic_terms_match_the_direct_integral(scene, zone_radius):
    model, context, trajectory = scene
    H = all_terms(speed_zone_center=[0.55, 0.0, 0.95], speed_zone_radius=zone_radius)
    ours = planner_terms(model, trajectory, H)
    times = np.linspace(0.0, trajectory.end_time(), 2001)
    integrands = direct_integrands(model, context, trajectory, H, times)
    for name in ("position", "orientation", "upvector", "speed", "repulsion"):
        direct = np.trapezoid(integrands[name], times)
        assert direct > 1e-3, name  # the term is not trivially zero on this trajectory
        assert ours[name] == pytest.approx(direct, rel=2e-4), name


def test_smoothness_is_exact_and_matches_the_direct_integral(scene):
    _, _, trajectory = scene

    times = np.linspace(0.0, trajectory.end_time(), 4001)
    direct = np.trapezoid(np.sum(trajectory.derivative(times) ** 2, axis=1), times)
    gauss_times, gauss_weights = gauss_samples(trajectory.times)
    exact, _ = terms.smoothness_cost(gauss_weights, trajectory.derivative(gauss_times))
    assert exact == pytest.approx(direct, rel=1e-6)


def test_collision_term_matches_the_direct_integral_of_squared_penetration(scene):
    model, context, trajectory = scene
    samples = segment_samples(trajectory.times, 16)
    wmap = WaypointMap(trajectory.times, samples.times, trajectory.positions[0], trajectory.velocities[0])
    penalty = CollisionPenaltyCost(model, [context] * len(samples.times), wmap, samples.weights, MARGIN, 1.0)
    ours = penalty.value(trajectory.value(samples.times))
    # Direct: SceneGraph's signed distances at 2001 times, every pair within the margin.
    times = np.linspace(0.0, trajectory.end_time(), 2001)
    integrand = []
    for t in times:
        model.plant.SetPositions(context.plant_context, trajectory.value(t))
        query = model.plant.get_geometry_query_input_port().Eval(context.plant_context)
        pairs = query.ComputeSignedDistancePairwiseClosestPoints(MARGIN)
        integrand.append(sum((MARGIN - pair.distance) ** 2 for pair in pairs if pair.distance < MARGIN))
    direct = np.trapezoid(integrand, times)
    assert direct > 1e-4  # the trajectory does pass through the obstacle
    assert ours == pytest.approx(direct, rel=0.02)


def finite_difference(function, x, step=1e-6):
    gradient = np.zeros_like(x)
    for i in range(len(x)):
        dx = np.zeros_like(x)
        dx[i] = step
        gradient[i] = (function(x + dx) - function(x - dx)) / (2 * step)
    return gradient


def test_trajectory_cost_gradient_matches_finite_differences(scene):
    model, _, trajectory = scene
    H = all_terms(speed_zone_center=[0.55, 0.0, 0.95], speed_zone_radius=0.2)
    samples = segment_samples(trajectory.times, 4)
    rng = np.random.default_rng(0)
    v0 = rng.normal(scale=0.1, size=7)
    wmap = WaypointMap(trajectory.times, samples.times, trajectory.positions[0], v0)
    cost = TrajectoryCost(model, wmap, samples.weights, problem_for(H))
    x = wmap.decision_vector(trajectory) + rng.normal(scale=0.05, size=wmap.num_variables)
    value, gradient = cost.value_and_gradient(x)
    numeric = finite_difference(lambda y: cost.value_and_gradient(y)[0], x)
    assert value > 0
    np.testing.assert_allclose(gradient, numeric, rtol=1e-5, atol=1e-6 * np.abs(numeric).max())


def test_collision_penalty_gradient_matches_finite_differences(scene):
    model, context, trajectory = scene
    samples = segment_samples(trajectory.times, 4)
    wmap = WaypointMap(trajectory.times, samples.times, trajectory.positions[0], trajectory.velocities[0])
    penalty = CollisionPenaltyCost(model, [context] * len(samples.times), wmap, samples.weights, MARGIN, 1.0)
    x = wmap.decision_vector(trajectory)
    value, gradient = penalty.value_and_gradient(x)
    numeric = finite_difference(lambda y: penalty.value_and_gradient(y)[0], x, step=1e-7)
    assert value > 0 and np.abs(gradient).max() > 0
    np.testing.assert_allclose(gradient, numeric, rtol=1e-3, atol=1e-4 * np.abs(numeric).max())


def _rotation_vector_matrix(w):
    angle = np.linalg.norm(w)
    return np.eye(3) if angle == 0 else _axis_angle(w / angle, angle)


def _axis_angle(axis, angle):
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def test_per_sample_term_gradients_match_finite_differences():
    rng = np.random.default_rng(1)
    m = 6
    weights = rng.uniform(0.1, 0.3, m)
    p = rng.normal(scale=0.3, size=(m, 3))
    v = rng.normal(scale=0.2, size=(m, 3))
    R = np.array([_rotation_vector_matrix(a) for a in rng.normal(size=(m, 3))])
    R_target = _axis_angle(np.array([0.0, 0.6, 0.8]), 0.9)
    target = np.array([0.2, -0.1, 0.3])
    sources = np.array([[0.1, 0.1, 0.1], [-0.2, 0.3, 0.0]])

    def check(function, value_at, gradient):
        flat = value_at.reshape(-1)
        numeric = finite_difference(lambda y: function(y.reshape(value_at.shape)), flat)
        np.testing.assert_allclose(gradient.reshape(-1), numeric, rtol=1e-5, atol=1e-8)

    check(
        lambda y: terms.position_cost(weights, y, target)[0],
        p,
        terms.position_cost(weights, p, target)[1],
    )
    check(
        lambda y: terms.repulsion_cost(weights, y, sources, 7.0)[0],
        p,
        terms.repulsion_cost(weights, p, sources, 7.0)[1],
    )
    _, grad_v, grad_p = terms.speed_cost(weights, v, [0.1, 0, 0], p, [0.0, 0.0, 0.0], 0.3)
    check(lambda y: terms.speed_cost(weights, y, [0.1, 0, 0], p, [0.0, 0.0, 0.0], 0.3)[0], v, grad_v)
    check(lambda y: terms.speed_cost(weights, v, [0.1, 0, 0], y, [0.0, 0.0, 0.0], 0.3)[0], p, grad_p)

    # Rotation gradients are with respect to a small world-frame rotation w of each sample.
    def rotated(w_flat):
        w = w_flat.reshape(m, 3)
        return np.array([_rotation_vector_matrix(wi) @ Ri for wi, Ri in zip(w, R)])

    zero = np.zeros((m, 3))
    check(
        lambda w: terms.orientation_cost(weights, rotated(w), R_target)[0],
        zero,
        terms.orientation_cost(weights, R, R_target)[1],
    )
    up = np.array([0.0, 0.0, 1.0])
    n_target = np.array([0.3, 0.1, 1.0])
    check(
        lambda w: terms.upvector_cost(weights, rotated(w) @ up, n_target)[0],
        zero,
        terms.upvector_cost(weights, R @ up, n_target)[1],
    )


def test_rotation_angle_helpers_are_accurate_near_zero_and_pi():
    axis = np.array([0.0, 0.6, 0.8])
    for angle in (0.0, 1e-9, 0.3, np.pi - 1e-9, np.pi):
        R = _axis_angle(axis, angle)[None]
        assert terms.rotation_angles(R)[0] == pytest.approx(angle, abs=1e-8)
        r = terms.rotation_vectors(R)[0]
        assert np.linalg.norm(r) == pytest.approx(angle, abs=1e-8)
        if angle > 1e-6:
            assert abs(abs(r @ axis) - angle) < 1e-6


def test_kinematics_match_the_plant(scene):
    model, context, _ = scene
    rng = np.random.default_rng(2)
    q = rng.uniform(-1.5, 1.5, size=(8, 7))
    qdot = rng.normal(size=(8, 7))
    kin = model.kinematics.forward(q)
    plant, world_frame = model.plant, model.plant.world_frame()
    for s in range(len(q)):
        plant.SetPositions(context.plant_context, q[s])
        X_WG = plant.CalcRelativeTransform(context.plant_context, world_frame, model.gripper_frame)
        J = plant.CalcJacobianSpatialVelocity(
            context.plant_context,
            JacobianWrtVariable.kQDot,
            model.gripper_frame,
            np.zeros(3),
            world_frame,
            world_frame,
        )
        np.testing.assert_allclose(kin.p_WG[s], X_WG.translation(), atol=1e-12)
        np.testing.assert_allclose(kin.R_WG[s], X_WG.rotation().matrix(), atol=1e-12)
        np.testing.assert_allclose(kin.Jw[s], J[:3], atol=1e-12)
        np.testing.assert_allclose(kin.Jv[s], J[3:], atol=1e-12)
    # d/dq of e . (J(q) q'), the speed term's second-order piece.
    e = rng.normal(size=(8, 3))
    numeric = np.zeros((8, 7))
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = 1e-6
        plus = model.kinematics.forward(q + dq).translational_velocity(qdot)
        minus = model.kinematics.forward(q - dq).translational_velocity(qdot)
        numeric[:, j] = np.sum((plus - minus) * e, axis=1) / 2e-6
    np.testing.assert_allclose(kin.translational_velocity_gradient(qdot, e), numeric, atol=1e-7)
