"""put_can_in_open_box with the objects as bodies: why the held can touched the box's wall, and
the two planner hunks that fixed it (each test fails without its hunk).

- The box's floor was not lowered for the place's approach: a 12 cm can held 3.5 cm below
  gripper_link puts the gripper's target 10.1 cm above the floor, just past SUPPORT_REACH (10 cm),
  so the goal IK kept the can the full margin from the real floor, 6 mm below it, and only a hand
  leaning 53 deg lifted it clear: every plan leaned 48-60 deg and one swept the can over the wall
  0.08 mm above its rim (planning/model.py: the held object's centre at the target counts too).
- The second leg of an unfold took a grasp the world did not record yet relative to the gripper at
  the waypoint, putting the held can 0.42 m from the hand (planning/unfold.py, grasp_at_start).
"""

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.fetch import READY_ARM_POSITIONS
from dgg_drake.mapping.goals import container_spot, gripper_goal_for
from dgg_drake.planning.commands import initial_world
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner
from dgg_drake.planning.options import PlannerOptions
from dgg_drake.planning.unfold import grasp_at_start
from dgg_drake.scenario import LoadScenario
from dgg_drake.systems.scene_bodies import nominal_grasps
from dgg_drake.world import World

Q_AT_CAN = np.array([0.6149, -0.5899, -0.7896, 1.0009, 0.6365, 1.3813, -1.5938])
"""The arm at the can's grasp in the shipped scenario (measured at the grasp, t = 7.87 s)."""


@pytest.fixture(scope="module")
def scene():
    scenario = LoadScenario(filename="scenarios/put_can_in_open_box.yaml")
    world = World.from_scenario(scenario).as_obstacle_boxes("can")
    model = PlanningModel(world)
    X_WG = model.gripper_pose(model.create_context(), Q_AT_CAN)
    robot = initial_world(scenario, model).robot
    world = world.with_robot(type(robot)(**{**robot.__dict__, "q": Q_AT_CAN, "X_WG": X_WG, "holding": "can"}))
    # The can where the weld holds it: the nominal grasp nearest its pose.
    X_GO = nominal_grasps(world.object("can").size)[0]
    world = world.with_object_poses({"can": X_WG.multiply(X_GO)})
    return world, model, X_GO


def test_the_containers_floor_is_lowered_under_a_tall_held_object(scene):
    world, model, _ = scene
    box = World.from_scenario(LoadScenario(filename="scenarios/put_can_in_open_box.yaml")).object("box")
    can = world.object("can")
    goal = gripper_goal_for(can, container_spot(box, can, world), world)
    assert goal[2] - box.floor_top_z > 0.1  # the target is more than SUPPORT_REACH above the floor
    configuration = model.configure(
        model.create_context(),
        world,
        Q_AT_CAN,
        "can",
        goal,
        margin=0.015,
        phase="approach",
        support_allowance=0.015,
    )
    assert "box" in configuration.lowered_supports
    # The walls are not: they stand beside the target, not under it.
    assert not any(name.startswith("box/") for name in configuration.lowered_supports)


def test_a_grasp_the_world_does_not_record_yet_is_taken_at_the_start_not_at_the_waypoint(scene):
    world, model, X_GO = scene
    planner = MotionPlanner(world, PlannerOptions())
    not_yet = world.with_robot(type(world.robot)(**{**world.robot.__dict__, "holding": None}))
    recorded = grasp_at_start(planner, not_yet, Q_AT_CAN, "can")
    assert recorded.robot.holding == "can"
    # The second leg starts at the waypoint: the can is still where the grasp put it in the hand.
    leg = model.configure(model.create_context(), recorded, READY_ARM_POSITIONS, "can")
    assert np.allclose(leg.X_GO.GetAsMatrix4(), X_GO.GetAsMatrix4(), atol=1e-6)
    # Without it, the grasp was measured from the hand at the waypoint: the can 0.42 m away.
    old = model.configure(model.create_context(), not_yet, READY_ARM_POSITIONS, "can")
    assert np.linalg.norm(old.X_GO.translation()) > 0.3
    # A world that records the grasp, or an empty hand, is left as it is.
    assert grasp_at_start(planner, world, READY_ARM_POSITIONS, "can") is world
    assert grasp_at_start(planner, not_yet, Q_AT_CAN, None) is not_yet
    assert isinstance(recorded.robot.X_WG, RigidTransform)
