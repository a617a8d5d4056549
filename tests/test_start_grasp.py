"""Issue 17: an object held from the start sits in the hand as the start's gripper pose allows
(systems.scene_objects.start_grasp), not in a top-down grasp whatever way the gripper points."""

import copy

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from dgg_drake import paths
from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.evaluation_starts import START_UPRIGHT_TILT_DEG, is_clear_start, random_clear_starts, with_start
from dgg_drake.fetch import GRIPPER_PALM_OFFSET, TUCKED_ARM_POSITIONS
from dgg_drake.grounding.commands import initial_world
from dgg_drake.mapping import PALM_CLEARANCE
from dgg_drake.metrics import tilt_deg
from dgg_drake.planning.model import PlanningModel
from dgg_drake.scenario import LoadScenario
from dgg_drake.systems.scene_objects import start_grasp, top_down_grasp
from dgg_drake.world import World, WorldObject

CUP = WorldObject("cup", "cup", "white", np.array([0.07, 0.07, 0.09]), RigidTransform())
CAN = WorldObject("can", "can", "red", np.array([0.066, 0.066, 0.12]), RigidTransform())
# A clear start of put_cup_upright from which the top-down grasp tilts the cup 29 degrees (drawn once
# by random_clear_starts; written out so the test does not draw).
LEANING_START = np.array([0.01, 0.95, 2.13, -1.66, -0.01, 1.25, -1.4])


def _cup_scenario():
    return LoadScenario(filename=paths.SCENARIOS_DIR / "put_cup_upright.yaml")


def test_the_grasp_of_a_gripper_pointing_down_is_the_top_down_grasp():
    X_WG = RigidTransform(RotationMatrix.MakeYRotation(np.pi / 2), [0.6, 0.0, 0.9])  # x_G along -z_W
    for obj in (CUP, CAN):
        X = start_grasp(obj, X_WG)
        np.testing.assert_allclose(X.GetAsMatrix4(), top_down_grasp(obj).GetAsMatrix4(), atol=1e-12)


def test_a_box_held_from_the_start_keeps_the_top_down_grasp_whatever_way_the_gripper_points():
    cube = WorldObject("cube", "cube", "red", np.array([0.05, 0.05, 0.05]), RigidTransform())
    rng = np.random.default_rng(4)
    for _ in range(20):
        X_WG = RigidTransform(RotationMatrix(RollPitchYaw(rng.uniform(-np.pi, np.pi, 3))), np.zeros(3))
        np.testing.assert_allclose(start_grasp(cube, X_WG).GetAsMatrix4(), top_down_grasp(cube).GetAsMatrix4())


def test_the_held_object_is_as_upright_as_the_pads_allow_and_never_over_the_palm():
    rng = np.random.default_rng(3)
    for _ in range(200):
        R_WG = RotationMatrix(RollPitchYaw(rng.uniform(-np.pi, np.pi, 3)))
        X_GO = start_grasp(CAN, RigidTransform(R_WG, np.zeros(3)))
        R_GO = X_GO.rotation().matrix()
        up_G = R_WG.inverse().multiply(np.array([0.0, 0.0, 1.0]))
        np.testing.assert_allclose(R_GO[:, 1], [0.0, 1.0, 0.0], atol=1e-12)  # y across the pads
        assert R_GO[0, 2] <= 1e-12  # its top never towards the palm (+z_O along -x_G or sideways)
        # The tilt is the pads' own lean when world up points to the fingers' side, else a side grasp's.
        best = up_G[1] ** 2 if up_G[0] <= 0 else up_G[1] ** 2 + up_G[0] ** 2
        tilt = np.arccos(np.clip(R_GO[:, 2] @ up_G, -1.0, 1.0))
        np.testing.assert_allclose(np.sin(tilt) ** 2, best, atol=1e-9)
        # Its end on the palm's side stays PALM_CLEARANCE under the palm.
        reach = np.abs(R_GO[0]) @ (0.5 * CAN.size)
        assert X_GO.translation()[0] - reach >= -GRIPPER_PALM_OFFSET + PALM_CLEARANCE - 1e-12


def test_the_cup_held_from_a_leaning_start_is_upright_in_the_simulation_and_for_the_planner():
    scenario = with_start(_cup_scenario(), LEANING_START)
    world = initial_world(scenario)
    assert tilt_deg(world) <= START_UPRIGHT_TILT_DEG
    X_WG = world.robot.X_WG
    old = X_WG @ top_down_grasp(world.object("cup"))
    assert np.degrees(np.arccos(abs(old.rotation().matrix()[2, 2]))) > 20.0  # the fixed grasp tilted it
    for physics in (False, True):  # kinematic objects, and objects as plant bodies welded in the hand
        simulation = MakeDiagram(scenario, config=DiagramConfig(physics=physics))
        simulator = simulation.create_simulator()
        objects = simulation.physical_objects if physics else simulation.scene_objects
        context = objects.GetMyContextFromRoot(simulator.get_context())
        X_WO = objects.GetOutputPort("object_poses").Eval(context)["cup"]
        np.testing.assert_allclose(X_WO.GetAsMatrix4(), world.object("cup").X_WO.GetAsMatrix4(), atol=1e-6)


def test_a_random_start_of_an_upright_task_holds_the_cup_upright():
    scenario = _cup_scenario()
    model = PlanningModel(World.from_scenario(scenario))
    (q,) = random_clear_starts(scenario, 1, seed=0, model=model)
    assert tilt_deg(initial_world(with_start(scenario, q))) <= START_UPRIGHT_TILT_DEG
    free = copy.deepcopy(scenario)
    free.expect.upright = None  # without "keep it upright" a start may hold the cup any way
    (tilted,) = random_clear_starts(free, 1, seed=0, model=model)
    assert tilt_deg(initial_world(with_start(scenario, tilted))) > START_UPRIGHT_TILT_DEG
    assert not is_clear_start(scenario, tilted, model)
    # Tucked, the gripper points up: the cup lies in a side grasp (86 degrees), not a start of it.
    assert tilt_deg(initial_world(with_start(scenario, TUCKED_ARM_POSITIONS))) > 80.0
