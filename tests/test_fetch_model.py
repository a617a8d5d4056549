"""Tests of models/fetch/fetch.sdf and dgg_drake.fetch against models/fetch/KINEMATICS.md.

The expected numbers below are literals copied from the reference tables, not read back from the
model, so a mistyped number in fetch.sdf fails a test.
"""

import logging
import math

import numpy as np
import pytest
from pydrake.geometry import Box, QueryObject, Role
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import DiagramBuilder

from dgg_drake import fetch, paths
from dgg_drake.world import ARM_JOINT_NAMES

# joint: (Drake type, lower, upper, URDF max velocity, effort). None = no position limit.
REFERENCE_JOINTS = {
    "torso_lift_joint": ("prismatic", 0.0, 0.38615, 0.1, 450.0),
    "shoulder_pan_joint": ("revolute", -1.6056, 1.6056, 1.256, 33.82),
    "shoulder_lift_joint": ("revolute", -1.221, 1.518, 1.454, 131.76),
    "upperarm_roll_joint": ("revolute", None, None, 1.571, 76.94),
    "elbow_flex_joint": ("revolute", -2.251, 2.251, 1.521, 66.18),
    "forearm_roll_joint": ("revolute", None, None, 1.571, 29.35),
    "wrist_flex_joint": ("revolute", -2.16, 2.16, 2.268, 25.7),
    "wrist_roll_joint": ("revolute", None, None, 2.268, 7.36),
    "r_gripper_finger_joint": ("prismatic", 0.0, 0.05, 0.05, 60.0),
    "l_gripper_finger_joint": ("prismatic", 0.0, 0.05, 0.05, 60.0),
}
# Wheels and head are fixed in our model; gripper_axis is fixed in the URDF too.
REFERENCE_FIXED_JOINTS = (
    "r_wheel_joint",
    "l_wheel_joint",
    "head_pan_joint",
    "head_tilt_joint",
    "gripper_axis",
)
# (joint, origin xyz in the parent link, axis in the child link): base_link to gripper_link.
REFERENCE_CHAIN = [
    ("torso_lift_joint", (-0.086875, 0.0, 0.37743), (0, 0, 1)),
    ("shoulder_pan_joint", (0.119525, 0.0, 0.34858), (0, 0, 1)),
    ("shoulder_lift_joint", (0.117, 0.0, 0.0599999999999999), (0, 1, 0)),
    ("upperarm_roll_joint", (0.219, 0.0, 0.0), (1, 0, 0)),
    ("elbow_flex_joint", (0.133, 0.0, 0.0), (0, 1, 0)),
    ("forearm_roll_joint", (0.197, 0.0, 0.0), (1, 0, 0)),
    ("wrist_flex_joint", (0.1245, 0.0, 0.0), (0, 1, 0)),
    ("wrist_roll_joint", (0.1385, 0.0, 0.0), (1, 0, 0)),
    ("gripper_axis", (0.16645, 0.0, 0.0), None),
]
ARM_ACCELERATION_LIMITS_MOVEIT = [1.5, 1.0, 1.5, 1.5, 1.5, 2.5, 2.5]
TUCKED_ARM = [1.32, 1.40, -0.2, 1.72, 0.0, 1.66, 0.0]
# link: (mass, com, (ixx, ixy, ixz, iyy, iyz, izz), box min, box max); finger inertia: see the test.
REFERENCE_LINKS = {
    "base_link": (
        70.1294,
        (-0.0036, 0.0, 0.0014),
        (1.225, 0.0099, 0.0062, 1.2853, -0.0034, 0.987),
        (-0.2869, -0.2641, 0.0000),
        (0.2864, 0.2641, 0.3589),
    ),
    "r_wheel_link": (
        4.3542,
        (0, 0, 0),
        (0.0045, 0, 0, 0.005, 0, 0.0045),
        (-0.0602, -0.0448, -0.0603),
        (0.0603, 0.0448, 0.0603),
    ),
    "l_wheel_link": (
        4.3542,
        (0, 0, 0),
        (0.0045, 0, 0, 0.005, 0, 0.0045),
        (-0.0602, -0.0448, -0.0603),
        (0.0603, 0.0448, 0.0603),
    ),
    "torso_lift_link": (
        10.7796,
        (-0.0013, -0.0009, 0.2935),
        (0.3354, 0.0, -0.0162, 0.3354, -0.0006, 0.0954),
        (-0.1852, -0.1708, 0.0285),
        (0.1716, 0.1708, 0.6030),
    ),
    "head_pan_link": (
        2.2556,
        (0.0321, 0.0161, 0.0390),
        (0.0129, 0.0002, 0.0007, 0.0095, -0.0, 0.0184),
        (-0.1249, -0.1430, -0.0030),
        (0.1975, 0.1430, 0.1130),
    ),
    "head_tilt_link": (
        0.9087,
        (0.0081, 0.0025, 0.0113),
        (0.0061, -0.0, 0.0002, 0.0014, -0.0001, 0.0061),
        (-0.0550, -0.1050, -0.0550),
        (0.0550, 0.1050, 0.0550),
    ),
    "shoulder_pan_link": (
        2.5587,
        (0.0927, -0.0056, 0.0564),
        (0.0043, -0.0001, 0.001, 0.0087, -0.0001, 0.0087),
        (-0.0520, -0.0745, -0.0480),
        (0.1775, 0.0520, 0.1205),
    ),
    "shoulder_lift_link": (
        2.6615,
        (0.1432, 0.0072, -0.0001),
        (0.0028, -0.0021, -0.0, 0.0111, -0.0, 0.0112),
        (-0.0600, -0.0520, -0.0597),
        (0.1720, 0.0705, 0.0597),
    ),
    "upperarm_roll_link": (
        2.3311,
        (0.1165, 0.0014, 0.0000),
        (0.0019, -0.0001, 0.0, 0.0045, 0.0, 0.0047),
        (-0.0480, -0.0705, -0.0520),
        (0.1850, 0.0520, 0.0520),
    ),
    "elbow_flex_link": (
        2.1299,
        (0.1279, 0.0073, 0.0000),
        (0.0024, -0.0016, 0.0, 0.0082, -0.0, 0.0084),
        (-0.0520, -0.0520, -0.0520),
        (0.1660, 0.0705, 0.0520),
    ),
    "forearm_roll_link": (
        1.6563,
        (0.1097, -0.0266, 0.0000),
        (0.0016, -0.0003, 0.0, 0.003, -0.0, 0.0035),
        (-0.0320, -0.0870, -0.0520),
        (0.1765, 0.0520, 0.0520),
    ),
    "wrist_flex_link": (
        1.725,
        (0.0882, 0.0009, -0.0001),
        (0.0018, -0.0001, -0.0, 0.0042, 0.0, 0.0042),
        (-0.0520, -0.0540, -0.0520),
        (0.1165, 0.0670, 0.0520),
    ),
    "wrist_roll_link": (
        0.1354,
        (0.0095, 0.0004, -0.0002),
        (0.0001, 0.0, 0.0, 0.0001, 0.0, 0.0001),
        (-0.0230, -0.0519, -0.0520),
        (0.0195, 0.0519, 0.0520),
    ),
    "gripper_link": (
        1.5175,
        (-0.0900, -0.0001, -0.0017),
        (0.0013, -0.0, 0.0, 0.0019, -0.0, 0.0024),
        (-0.1540, -0.0630, -0.0399),
        (-0.0320, 0.0630, 0.0396),
    ),
    # Finger boxes are in the finger mesh frame, which the URDF's collision origin puts at
    # y = +0.101425 (r) / -0.101425 (l) in the finger link frame.
    "r_gripper_finger_link": (
        0.0798,
        (-0.01, 0, 0),
        None,
        (-0.0290, -0.1172 + 0.101425, -0.0132),
        (0.0310, -0.1028 + 0.101425, 0.0132),
    ),
    "l_gripper_finger_link": (
        0.0798,
        (-0.01, 0, 0),
        None,
        (-0.0290, 0.1028 - 0.101425, -0.0132),
        (0.0310, 0.1172 - 0.101425, 0.0132),
    ),
}
ARM_LINKS_PAST_SHOULDER_PAN = (
    "shoulder_lift_link",
    "upperarm_roll_link",
    "elbow_flex_link",
    "forearm_roll_link",
    "wrist_flex_link",
    "wrist_roll_link",
    "gripper_link",
    "r_gripper_finger_link",
    "l_gripper_finger_link",
)


def make_fetch_diagram():
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
    model = fetch.AddFetch(plant)
    plant.Finalize()
    diagram = builder.Build()
    return diagram, plant, scene_graph, model


@pytest.fixture(scope="module")
def fetch_diagram():
    return make_fetch_diagram()


def set_pose_and_query(fetch_diagram, q_arm, torso_lift, finger_position):
    diagram, plant, scene_graph, model = fetch_diagram
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    fetch.set_fetch_positions(plant, plant_context, model, q_arm, torso_lift, finger_position)
    query: QueryObject = scene_graph.get_query_output_port().Eval(scene_graph.GetMyContextFromRoot(context))
    return plant_context, query


def body_name(plant, inspector, geometry_id):
    return plant.GetBodyFromFrameId(inspector.GetFrameId(geometry_id)).name()


# ---------------------------------------------------------------------------------------------
# Structure: joints, limits, actuators, inertias, boxes.


def test_api_constants():
    assert fetch.FETCH_ARM_JOINTS == ARM_JOINT_NAMES
    assert fetch.TORSO_JOINT == "torso_lift_joint"
    assert fetch.FINGER_JOINTS == ("r_gripper_finger_joint", "l_gripper_finger_joint")
    assert fetch.GRIPPER_FRAME == "gripper_link"
    np.testing.assert_array_equal(fetch.ARM_ACCELERATION_LIMITS, ARM_ACCELERATION_LIMITS_MOVEIT)
    np.testing.assert_array_equal(fetch.TUCKED_ARM_POSITIONS, TUCKED_ARM)
    assert fetch.TUCKED_TORSO_LIFT == 0.05


def test_joint_types_limits_and_actuators_match_reference(fetch_diagram):
    _, plant, _, model = fetch_diagram
    for joint_name, (type_name, lower, upper, velocity, effort) in REFERENCE_JOINTS.items():
        joint = plant.GetJointByName(joint_name, model)
        assert joint.type_name() == type_name, joint_name
        expected_lower = -math.inf if lower is None else lower
        expected_upper = math.inf if upper is None else upper
        assert joint.position_lower_limits()[0] == expected_lower, joint_name
        assert joint.position_upper_limits()[0] == expected_upper, joint_name
        assert joint.velocity_lower_limits()[0] == -velocity, joint_name
        assert joint.velocity_upper_limits()[0] == velocity, joint_name
        actuator = plant.GetJointActuatorByName(joint_name, model)
        assert actuator.joint().name() == joint_name
        assert actuator.effort_limit() == effort, joint_name
    for joint_name in REFERENCE_FIXED_JOINTS:
        assert plant.GetJointByName(joint_name, model).type_name() == "weld", joint_name

    arm_joints = [plant.GetJointByName(name, model) for name in ARM_JOINT_NAMES]
    np.testing.assert_array_equal(
        [joint.acceleration_upper_limits()[0] for joint in arm_joints],
        ARM_ACCELERATION_LIMITS_MOVEIT,
    )
    assert plant.GetJointByName("torso_lift_joint", model).acceleration_upper_limits()[0] == 0.5


def test_welded_plant_is_fully_actuated(fetch_diagram):
    _, plant, _, model = fetch_diagram
    assert plant.num_positions() == 10
    assert plant.num_velocities() == 10
    assert plant.num_actuators() == 10
    assert plant.num_actuated_dofs() == 10
    # The base is welded to the world by AddFetch, not by the file.
    assert plant.GetBodyByName("base_link", model).is_floating_base_body() is False
    assert plant.IsAnchored(plant.GetBodyByName("base_link", model))


def test_inverse_dynamics_controller_holds_the_robot_against_gravity():
    # No SceneGraph: the plant's dynamics are evaluated directly on its own context.
    plant = MultibodyPlant(time_step=0.0)
    model = fetch.AddFetch(plant)
    plant.Finalize()
    kp = np.full(10, 100.0)
    controller = InverseDynamicsController(plant, kp, np.zeros(10), 2 * np.sqrt(kp), False)
    controller_context = controller.CreateDefaultContext()
    plant_context = plant.CreateDefaultContext()
    fetch.set_fetch_positions(plant, plant_context, model, TUCKED_ARM, 0.2, 0.02)
    state = plant.GetPositionsAndVelocities(plant_context)
    controller.get_input_port_estimated_state().FixValue(controller_context, state)
    controller.get_input_port_desired_state().FixValue(controller_context, state)
    torque = controller.get_output_port_control().Eval(controller_context)
    assert torque.shape == (10,)
    # The torso carries itself, the head and the arm: about 29 kg, so about 280 N.
    assert abs(torque[fetch.torso_joint_index(plant, model)]) > 200.0
    plant.get_actuation_input_port().FixValue(plant_context, torque)
    accelerations = plant.get_generalized_acceleration_output_port().Eval(plant_context)
    np.testing.assert_allclose(accelerations, 0.0, atol=1e-8)


def test_masses_coms_and_inertias_match_reference(fetch_diagram):
    _, plant, _, model = fetch_diagram
    for link_name, (mass, com, inertia, _, _) in REFERENCE_LINKS.items():
        body = plant.GetBodyByName(link_name, model)
        assert body.default_mass() == pytest.approx(mass), link_name
        np.testing.assert_allclose(body.default_com(), com, atol=1e-12, err_msg=link_name)
        M_BBo_B = body.default_spatial_inertia()
        assert M_BBo_B.IsPhysicallyValid(), link_name
        I_BBcm_B = M_BBo_B.Shift(np.asarray(com, dtype=float)).CalcRotationalInertia()
        if inertia is None:
            # Fingers: the URDF tensor is not physically valid; ours must be small and valid.
            moments = I_BBcm_B.get_moments()
            assert np.all(moments > 0) and np.all(moments < 1e-4), link_name
            continue
        ixx, ixy, ixz, iyy, iyz, izz = inertia
        expected = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        np.testing.assert_allclose(I_BBcm_B.CopyToFullMatrix3(), expected, atol=1e-9, err_msg=link_name)


def test_each_link_has_one_collision_box_equal_to_the_reference_bounding_box(fetch_diagram):
    _, plant, scene_graph, model = fetch_diagram
    inspector = scene_graph.model_inspector()
    for link_name, (_, _, _, box_min, box_max) in REFERENCE_LINKS.items():
        frame_id = plant.GetBodyFrameIdOrThrow(plant.GetBodyByName(link_name, model).index())
        for role in (Role.kProximity,):  # the visuals are rounder (tests/test_replay_fetch_visuals.py)
            geometry_ids = inspector.GetGeometries(frame_id, role)
            assert len(geometry_ids) == 1, (link_name, role)
            shape = inspector.GetShape(geometry_ids[0])
            assert isinstance(shape, Box), link_name
            np.testing.assert_allclose(shape.size(), np.subtract(box_max, box_min), atol=1e-9, err_msg=link_name)
            X_LG = inspector.GetPoseInFrame(geometry_ids[0])
            np.testing.assert_allclose(X_LG.translation(), np.add(box_min, box_max) / 2, atol=1e-9, err_msg=link_name)
            np.testing.assert_allclose(X_LG.rotation().matrix(), np.eye(3), atol=1e-12)


def test_arm_limit_helpers_match_reference():
    lower, upper = fetch.arm_position_limits()
    inf = math.inf
    np.testing.assert_array_equal(lower, [-1.6056, -1.221, -inf, -2.251, -inf, -2.16, -inf])
    np.testing.assert_array_equal(upper, [1.6056, 1.518, inf, 2.251, inf, 2.16, inf])
    np.testing.assert_array_equal(fetch.arm_velocity_limits(), [1.256, 1.454, 1.571, 1.521, 1.571, 2.268, 2.268])
    # Callers get copies, so the cached limits cannot be changed by accident.
    lower[0] = 0.0
    assert fetch.arm_position_limits()[0][0] == -1.6056


# ---------------------------------------------------------------------------------------------
# Kinematics.


def rotation_about(axis, angle):
    """Rodrigues' formula: rotation matrix of `angle` [rad] about the unit vector `axis`."""
    k = np.asarray(axis, dtype=float)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def chain_gripper_position(q_arm, torso_lift):
    """p_BG from REFERENCE_CHAIN with plain numpy: origin shifts, then each joint's motion."""
    positions = {"torso_lift_joint": torso_lift, **dict(zip(ARM_JOINT_NAMES, q_arm))}
    R_BL, p_BL = np.eye(3), np.zeros(3)
    for joint_name, origin, axis in REFERENCE_CHAIN:
        p_BL = p_BL + R_BL @ np.asarray(origin)
        if joint_name == "torso_lift_joint":
            p_BL = p_BL + R_BL @ (np.asarray(axis) * positions[joint_name])
        elif axis is not None:
            R_BL = R_BL @ rotation_about(axis, positions[joint_name])
    return p_BL


@pytest.mark.parametrize("torso_lift", [0.2, 0.05])
def test_tucked_gripper_position_matches_reference_and_independent_chain(fetch_diagram, torso_lift):
    _, plant, _, model = fetch_diagram
    plant_context, _ = set_pose_and_query(fetch_diagram, TUCKED_ARM, torso_lift, 0.0)
    X_BG = plant.CalcRelativeTransform(
        plant_context,
        plant.GetFrameByName("base_link", model),
        plant.GetFrameByName(fetch.GRIPPER_FRAME, model),
    )
    p_BG_chain = chain_gripper_position(TUCKED_ARM, torso_lift)
    np.testing.assert_allclose(X_BG.translation(), p_BG_chain, atol=1e-12)
    # The reference's check value (given at torso 0.2); the torso moves the gripper along base z.
    expected = np.array([0.0504, -0.1276, 0.9373 + (torso_lift - 0.2)])
    np.testing.assert_allclose(X_BG.translation(), expected, atol=1e-3)


def test_drake_and_chain_agree_at_random_configurations(fetch_diagram):
    _, plant, _, model = fetch_diagram
    rng = np.random.default_rng(7)
    lower, upper = fetch.arm_position_limits()
    lower, upper = np.where(np.isinf(lower), -np.pi, lower), np.where(np.isinf(upper), np.pi, upper)
    for _ in range(5):
        q_arm = rng.uniform(lower, upper)
        torso_lift = rng.uniform(0.0, 0.38615)
        plant_context, _ = set_pose_and_query(fetch_diagram, q_arm, torso_lift, 0.0)
        p_BG = plant.CalcRelativeTransform(
            plant_context,
            plant.GetFrameByName("base_link", model),
            plant.GetFrameByName(fetch.GRIPPER_FRAME, model),
        ).translation()
        np.testing.assert_allclose(p_BG, chain_gripper_position(q_arm, torso_lift), atol=1e-12)


def test_add_fetch_places_base_at_X_WB_and_renames():
    plant = MultibodyPlant(time_step=0.0)
    X_WB = RigidTransform(RollPitchYaw(0.0, 0.0, 0.5), [1.0, -2.0, 0.1])
    model = fetch.AddFetch(plant, X_WB, name="robot")
    plant.Finalize()
    assert plant.GetModelInstanceName(model) == "robot"
    context = plant.CreateDefaultContext()
    fetch.set_fetch_positions(plant, context, model, TUCKED_ARM, 0.2)
    X_WG = plant.CalcRelativeTransform(context, plant.world_frame(), plant.GetFrameByName(fetch.GRIPPER_FRAME, model))
    np.testing.assert_allclose(X_WG.translation(), X_WB @ chain_gripper_position(TUCKED_ARM, 0.2), atol=1e-12)


# ---------------------------------------------------------------------------------------------
# Self-collision and collision filters.


@pytest.mark.parametrize("torso_lift", [0.05, 0.2])
@pytest.mark.parametrize("finger_position", [0.0, 0.05])
def test_tucked_pose_is_free_of_self_collision(fetch_diagram, torso_lift, finger_position):
    _, plant, _, _ = fetch_diagram
    _, query = set_pose_and_query(fetch_diagram, TUCKED_ARM, torso_lift, finger_position)
    inspector = query.inspector()
    penetrations = [
        (body_name(plant, inspector, p.id_A), body_name(plant, inspector, p.id_B), p.depth)
        for p in query.ComputePointPairPenetration()
    ]
    assert penetrations == []
    distances = [d.distance for d in query.ComputeSignedDistancePairwiseClosestPoints()]
    assert len(distances) == len(inspector.GetCollisionCandidates())
    # Measured closest unfiltered pair: shoulder_pan_link vs gripper_link, 23 mm.
    assert min(distances) > 0.02


def test_only_the_documented_pairs_are_filtered(fetch_diagram):
    _, plant, scene_graph, model = fetch_diagram
    inspector = scene_graph.model_inspector()

    def geometry(link_name):
        frame_id = plant.GetBodyFrameIdOrThrow(plant.GetBodyByName(link_name, model).index())
        return inspector.GetGeometries(frame_id, Role.kProximity)[0]

    def filtered(link_a, link_b):
        return inspector.CollisionFiltered(geometry(link_a), geometry(link_b))

    # Our SDF filters: torso box vs the arm past shoulder_pan, and finger vs finger.
    for link_name in ARM_LINKS_PAST_SHOULDER_PAN:
        assert filtered("torso_lift_link", link_name), link_name
    assert filtered("r_gripper_finger_link", "l_gripper_finger_link")
    # The planner needs the arm against the base, the wheels, the head and itself.
    for link_name in ARM_LINKS_PAST_SHOULDER_PAN:
        for body in ("base_link", "r_wheel_link", "l_wheel_link", "head_pan_link", "head_tilt_link"):
            assert not filtered(body, link_name), (body, link_name)
    for link_a, link_b in [
        ("shoulder_pan_link", "gripper_link"),
        ("shoulder_lift_link", "forearm_roll_link"),
        ("upperarm_roll_link", "wrist_flex_link"),
        ("forearm_roll_link", "wrist_roll_link"),
        ("wrist_flex_link", "gripper_link"),
        ("wrist_flex_link", "r_gripper_finger_link"),
    ]:
        assert not filtered(link_a, link_b), (link_a, link_b)
    # 16 boxes give 120 pairs. Drake removes the 15 joint-adjacent pairs and 2 inside welded groups
    # (r_wheel-l_wheel, torso_lift-head_tilt); our SDF removes the 9 torso pairs and the fingers'.
    assert len(inspector.GetCollisionCandidates()) == 93


def test_arm_folded_onto_the_base_is_reported_in_collision(fetch_diagram):
    # Shoulder lifted fully down with a straight arm: the forearm and wrist reach into the base box.
    _, plant, _, _ = fetch_diagram
    q_arm = [0.0, 1.518, 0.0, 0.0, 0.0, 0.0, 0.0]
    _, query = set_pose_and_query(fetch_diagram, q_arm, 0.05, 0.0)
    inspector = query.inspector()
    pairs = {
        frozenset((body_name(plant, inspector, p.id_A), body_name(plant, inspector, p.id_B)))
        for p in query.ComputePointPairPenetration()
    }
    assert frozenset(("base_link", "wrist_flex_link")) in pairs


# ---------------------------------------------------------------------------------------------
# Loading: no warnings, clear errors.


def test_loading_emits_no_drake_warnings(caplog):
    # pydrake forwards Drake's C++ log to the Python logger "drake".
    with caplog.at_level(logging.WARNING, logger="drake"):
        make_fetch_diagram()
    assert [record.getMessage() for record in caplog.records] == []
    # Strict parsing turns any parser warning into an error.
    plant = MultibodyPlant(time_step=0.0)
    parser = Parser(plant)
    parser.SetStrictParsing()
    parser.AddModels(str(paths.FETCH_SDF))


def test_the_warning_capture_sees_the_urdf_finger_inertia(caplog, tmp_path):
    # The URDF's finger tensor (ixx = 0.002, all else 0) must warn; this shows the capture works.
    text = paths.FETCH_SDF.read_text()
    finger_inertia = ("<ixx>6.01373e-06</ixx>", "<iyy>2.85748e-05</iyy>", "<izz>2.53189e-05</izz>")
    for old, new in zip(finger_inertia, ("<ixx>0.002</ixx>", "<iyy>0</iyy>", "<izz>0</izz>")):
        assert text.count(old) == 2
        text = text.replace(old, new)
    bad_file = tmp_path / "fetch_urdf_finger_inertia.sdf"
    bad_file.write_text(text)
    with caplog.at_level(logging.WARNING, logger="drake"):
        fetch.AddFetch(MultibodyPlant(time_step=0.0), sdf_path=bad_file)
    messages = [record.getMessage() for record in caplog.records]
    assert any("gripper_finger_link" in message for message in messages), messages


def test_missing_model_file_names_the_file(tmp_path):
    missing = tmp_path / "no_such_fetch.sdf"
    with pytest.raises(FileNotFoundError, match="no_such_fetch.sdf"):
        fetch.AddFetch(MultibodyPlant(time_step=0.0), sdf_path=missing)


def test_damaged_model_file_names_the_file(tmp_path):
    damaged = tmp_path / "damaged_fetch.sdf"
    damaged.write_text(paths.FETCH_SDF.read_text()[:2000])
    with pytest.raises(RuntimeError, match="damaged_fetch.sdf"):
        fetch.AddFetch(MultibodyPlant(time_step=0.0), sdf_path=damaged)


def test_model_file_without_the_arm_is_rejected(tmp_path):
    text = paths.FETCH_SDF.read_text().replace('"wrist_roll_joint"', '"renamed_joint"')
    renamed = tmp_path / "renamed_fetch.sdf"
    renamed.write_text(text)
    with pytest.raises(RuntimeError, match="renamed_fetch.sdf.*wrist_roll_joint"):
        fetch.AddFetch(MultibodyPlant(time_step=0.0), sdf_path=renamed)


def test_add_fetch_rejects_bad_names():
    plant = MultibodyPlant(time_step=0.0)
    fetch.AddFetch(plant, name="robot")
    with pytest.raises(ValueError, match="'robot' is already"):
        fetch.AddFetch(plant, name="robot")
    with pytest.raises(ValueError, match="non-empty"):
        fetch.AddFetch(plant, name="")


# ---------------------------------------------------------------------------------------------
# Position helpers.


def test_position_helpers_place_values_and_keep_other_models():
    plant = MultibodyPlant(time_step=0.0)
    first = fetch.AddFetch(plant, name="first")
    second = fetch.AddFetch(plant, name="second")
    plant.Finalize()
    assert plant.num_positions() == 20
    q_start = np.arange(20, dtype=float) / 100.0
    q = fetch.fetch_plant_positions(plant, second, TUCKED_ARM, 0.3, 0.01, q_start=q_start)
    np.testing.assert_array_equal(q[fetch.arm_joint_indices(plant, second)], TUCKED_ARM)
    assert q[fetch.torso_joint_index(plant, second)] == 0.3
    np.testing.assert_array_equal(q[fetch.finger_joint_indices(plant, second)], [0.01, 0.01])
    first_indices = np.concatenate(
        [
            fetch.arm_joint_indices(plant, first),
            [fetch.torso_joint_index(plant, first)],
            fetch.finger_joint_indices(plant, first),
        ]
    )
    np.testing.assert_array_equal(q[first_indices], q_start[first_indices])
    second_indices = np.concatenate(
        [
            fetch.arm_joint_indices(plant, second),
            [fetch.torso_joint_index(plant, second)],
            fetch.finger_joint_indices(plant, second),
        ]
    )
    assert sorted(np.concatenate([first_indices, second_indices])) == list(range(20))
    # Joint names map to the same plant joints as the indices.
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    assert plant.GetJointByName("elbow_flex_joint", second).get_angle(context) == 1.72


@pytest.mark.parametrize(
    "q_arm, torso_lift, finger_position, message",
    [
        ([0.0] * 6, 0.1, 0.0, r"q_arm must have shape \(7,\)"),
        ([2.0, 0, 0, 0, 0, 0, 0], 0.1, 0.0, r"q_arm\[shoulder_pan_joint\] = 2.0"),
        ([0.0] * 7, 0.5, 0.0, r"torso_lift = 0.5 .*\[0.0, 0.38615\]"),
        ([0.0] * 7, 0.1, -0.01, r"finger_position = -0.01"),
        ([0.0] * 7, math.nan, 0.0, r"torso_lift = nan"),
    ],
)
def test_position_helpers_reject_bad_input(fetch_diagram, q_arm, torso_lift, finger_position, message):
    _, plant, _, model = fetch_diagram
    with pytest.raises(ValueError, match=message):
        fetch.fetch_plant_positions(plant, model, q_arm, torso_lift, finger_position)


def test_continuous_roll_joints_accept_any_angle(fetch_diagram):
    _, plant, _, model = fetch_diagram
    q_arm = [0.0, 0.0, 10.0, 0.0, -10.0, 0.0, 25.0]
    q = fetch.fetch_plant_positions(plant, model, q_arm, 0.1)
    np.testing.assert_array_equal(q[fetch.arm_joint_indices(plant, model)], q_arm)
