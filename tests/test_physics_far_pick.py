"""A pick beyond the top-down hand's reach leans along the finger pads, so neither finger tips the block.

pick_orange_closest_to_me's orange_1 (x = 0.9 m) is beyond the reach of a hand pointing straight
down: the hand must lean ~18 deg back towards the robot. The grasp's yaw used to be the one nearest
the hand's yaw at the start, which closed the fingers along that lean: the lower finger came down on
the block's top edge and tipped it (61 deg) before the fingers closed, and the grasp failed with the
objects as bodies. The grasp's closing axis now lies across the lean (mapping.goals.lean_direction).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from pydrake.math import RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import SnoptSolver
from test_physics_grasp_approach import closing_axis

from dgg_drake.mapping import grasp_orientation, grasp_position
from dgg_drake.mapping.goals import lean_direction
from dgg_drake.paths import SCENARIOS_DIR
from dgg_drake.planning.model import PlanningModel
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario
from dgg_drake.world import World

FAR_PICK = SCENARIOS_DIR / "pick_orange_closest_to_me.yaml"
LEVEL_PADS_DEG = 5.0  # the closing axis within this of horizontal: the fingertips level to ~4 mm
CLOSING_ALONG_X = np.column_stack([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
"""A top-down hand closing along the world's x: the hand's yaw at the scenario's tucked start."""


@pytest.fixture(scope="module")
def world():
    return World.from_scenario(LoadScenario(filename=FAR_PICK))


def test_beyond_the_top_down_reach_the_fingers_close_across_the_lean(world):
    far, near = world.object("orange_1"), world.object("orange_2")  # x = 0.9 m and 0.58 m
    lean = lean_direction(grasp_position(far), world)
    assert lean is not None and lean_direction(grasp_position(near), world) is None
    # Far: across the lean, whatever the hand's yaw now; near: the yaw nearest to the hand's now.
    assert abs(closing_axis(grasp_orientation(far, CLOSING_ALONG_X, world))[:2] @ lean) < 0.2
    assert abs(closing_axis(grasp_orientation(near, CLOSING_ALONG_X, world))[0]) > 0.99
    # Without a world there is no robot to lean from: the nearest yaw, as before.
    assert abs(closing_axis(grasp_orientation(far, CLOSING_ALONG_X))[0]) > 0.99


def test_the_top_down_reach_is_where_inverse_kinematics_finds_it(world):
    """Along the direction to orange_1, at its grasp height: a top-down hand 1 cm inside the bound
    (TOP_DOWN_REACH_MARGIN less) is reachable, 2 cm beyond the bound it is not."""
    empty = dataclasses.replace(world, objects=())
    model = PlanningModel(empty)
    context = model.create_context()
    p_far = grasp_position(world.object("orange_1"))
    lean = lean_direction(p_far, world)
    # The bound along `lean`: bisect the distance at which lean_direction starts to answer.
    start = p_far - 0.5 * np.append(lean, 0.0)
    low, high = 0.0, 0.5
    for _ in range(40):
        middle = 0.5 * (low + high)
        inside = lean_direction(start + middle * np.append(lean, 0.0), world) is None
        low, high = (middle, high) if inside else (low, middle)
    bound = start + (low + 0.02) * np.append(lean, 0.0)  # + TOP_DOWN_REACH_MARGIN: the arm's own bound

    def top_down_reachable(p) -> bool:
        x_G = np.array([0.0, 0.0, -1.0])
        y_G = np.array([-lean[1], lean[0], 0.0])
        R_WG = RotationMatrix(np.column_stack([x_G, y_G, np.cross(x_G, y_G)]))
        for seed in range(4):
            ik = InverseKinematics(model.plant, context.plant_context, with_joint_limits=True)
            world_frame = model.plant.world_frame()
            ik.AddPositionConstraint(model.gripper_frame, np.zeros(3), world_frame, p - 1e-3, p + 1e-3)
            ik.AddOrientationConstraint(world_frame, R_WG, model.gripper_frame, RotationMatrix(), np.radians(1.0))
            guess = np.random.default_rng(seed).uniform(-1.5, 1.5, 7)
            if SnoptSolver().Solve(ik.prog(), guess, None).is_success():
                return True
        return False

    assert top_down_reachable(bound - 0.01 * np.append(lean, 0.0))
    assert not top_down_reachable(bound + 0.02 * np.append(lean, 0.0))


def test_the_far_pick_leans_along_the_pads_and_holds_the_block_at_the_first_grasp():
    run = RunScenario(LoadScenario(filename=FAR_PICK), physics=True)  # a plan takes effect 0.3 s after (conftest)
    report = run.report
    assert "grasps" not in report["checks"], report["checks"]["grasps"]  # the check appears when one fails
    assert report["checks"]["undisturbed"] == {"ok": True, "tested": True, "disturbed": [], "may_disturb": []}
    assert report["success"], report["checks"]
    worlds = run.simulation.worlds()
    grasped = [b for a, b in zip(worlds, worlds[1:]) if a.robot.holding is None and b.robot.holding == "orange_1"]
    assert len(grasped) == 1  # held at the first grasp, never let go
    R_WG = grasped[0].robot.X_WG.rotation().matrix()
    lean_deg = np.degrees(np.arccos(-R_WG[2, 0]))
    pads_tilt_deg = np.degrees(np.arcsin(abs(R_WG[2, 1])))
    assert lean_deg > 10.0, lean_deg  # the far grasp it is about: the hand leans
    assert pads_tilt_deg < LEVEL_PADS_DEG, pads_tilt_deg  # ... along its pads (before: 18 deg across)
