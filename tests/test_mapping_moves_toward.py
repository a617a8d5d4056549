"""A move "toward" or "away from" a landmark goes along the line to it, by the distance said.

"move it 15 cm towards the plate" moves the hand (and what it holds) 15 cm along the horizontal line
to the plate, stopping at the plate's side rather than passing through it; "move the cube away from the
plate" while not holding the cube picks it up and puts it down further along the line from the person
through it; "move it closer to me / to yourself" goes along the line to the speaker / the robot. (Read
as a place, such a move was refused: the mapper cannot place something "toward" an object.)
"""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.mapping import Instruction, TaskState, advance_task, apply_instructions, instructions_from_grounding
from dgg_drake.mapping.goals import direction_vector
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

SCENE = """
name: moves_toward
robot: {torso_lift: 0.2, holding: cube}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: plate, category: plate, color: white, size: [0.22, 0.22, 0.02], pose: {xyz: [0.8, 0.4, 0.73]}}
  - {name: bowl, category: bowl, color: blue, size: [0.15, 0.15, 0.07], pose: {xyz: [0.8, -0.2, 0.755]}}
  - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
"""
GRIPPER = (0.6, 0.0, 0.95)


def world_holding(holding):
    world = World.from_scenario(LoadScenario(data=SCENE))
    world = world.with_robot(dataclasses.replace(world.robot, holding=holding, X_WG=RigidTransform(np.array(GRIPPER))))
    if holding is not None:
        world = world.with_object_poses({holding: RigidTransform(np.array(GRIPPER))})
    return world


def _instruction(**fields):
    clause = dict(
        command="move", negated=False, object=None, alternatives=(), reference=None, relation=None, direction=None,
        perspective="robot", distance_m=None, amount=None, speed=None, speed_zone=None, orientation=None, avoid=(),
        cost_parameters=None, understood=True,
    )  # fmt: skip
    clause.update(fields)
    (instruction,) = instructions_from_grounding(SimpleNamespace(understood=True, clauses=(SimpleNamespace(**clause),)))
    return instruction


def test_a_move_toward_a_landmark_is_a_move_along_the_line_to_it():
    world = world_holding("cube")
    ins = _instruction(object="cube", reference="plate", relation="toward", distance_m=0.15)
    assert (ins.kind, ins.reference, ins.relation) == ("move", "plate", "toward")
    state = apply_instructions(TaskState.initial(world), [ins], world)
    assert state.current.kind == "move"
    to_plate = world.object("plate").position[:2] - np.array(GRIPPER[:2])
    np.testing.assert_allclose(state.current.goal[:2], GRIPPER[:2] + 0.15 * to_plate / np.linalg.norm(to_plate))


def test_a_move_toward_a_landmark_stops_at_its_side():
    world = world_holding("cube")
    ins = _instruction(object="cube", reference="plate", relation="toward", distance_m=2.0)
    goal = apply_instructions(TaskState.initial(world), [ins], world).current.goal
    plate = world.object("plate")
    assert np.linalg.norm(goal[:2] - plate.position[:2]) >= 0.5 * plate.size[0] - 1e-9


def test_moving_an_object_away_from_a_landmark_picks_it_and_puts_it_down_further_away():
    world = world_holding(None)
    ins = _instruction(object="cube", reference="plate", relation="away_from", distance_m=0.1)
    state = apply_instructions(TaskState.initial(world), [ins], world)
    assert state.current.kind == "pick" and [t.kind for t in state.queue] == ["place"]
    cube, plate = world.object("cube").position, world.object("plate").position
    spot = state.queue[0].spot
    assert np.linalg.norm(spot[:2] - plate[:2]) == pytest.approx(np.linalg.norm(cube[:2] - plate[:2]) + 0.1)
    grasped = advance_task(state, world.with_robot(
        dataclasses.replace(world.robot, X_WG=RigidTransform(state.current.goal), V_WG=np.zeros(6))
    ))  # fmt: skip
    assert grasped.current.kind == "place"
    np.testing.assert_allclose(grasped.current.spot, spot)


def test_a_move_toward_the_speaker_goes_along_the_line_to_them():
    world = world_holding("cube")
    ins = Instruction("move", object="cube", direction="toward_speaker", distance_m=0.2)
    goal = apply_instructions(TaskState.initial(world), [ins], world).current.goal
    line = world.speaker_position[:2] - np.array(GRIPPER[:2])
    np.testing.assert_allclose(goal[:2], GRIPPER[:2] + 0.2 * line / np.linalg.norm(line))
    np.testing.assert_allclose(direction_vector("away_from_speaker", "robot", world)[:2], -line / np.linalg.norm(line))


def test_a_move_toward_the_robot_is_back_to_its_body_wherever_the_hand_is():
    # The hand beside the base: the line to the base's origin would be sideways.
    world = world_holding("cube")
    world = world.with_robot(dataclasses.replace(world.robot, X_WG=RigidTransform(np.array([0.05, -0.15, 0.95]))))
    ins = Instruction("move", object="cube", direction="toward_robot", distance_m=0.2)
    goal = apply_instructions(TaskState.initial(world), [ins], world).current.goal
    np.testing.assert_allclose(goal[:2], [0.05 - 0.2, -0.15], atol=1e-9)
    np.testing.assert_allclose(direction_vector("away_from_robot", "robot", world), [1.0, 0.0, 0.0], atol=1e-12)


def test_the_grounded_target_of_a_move_toward_an_agent_is_the_distance_said():
    from dgg_drake.grounding import latent
    from dgg_drake.grounding.scene import Scene

    world = world_holding("cube")
    scene = Scene.from_world(world)
    relative = np.zeros(latent.NUM_RELATIVE)
    relative[latent.RELATIVE_FIELDS.index("offset")] = 0.15  # the mixture's default move
    clause = dict(command="move", object="cube", reference="speaker", relation="toward", distance_m=0.05)
    H = latent.to_cost_parameters(relative, clause, scene)
    assert np.linalg.norm(H.target_position - scene.p_WG) == pytest.approx(0.05)
