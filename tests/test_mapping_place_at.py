"""A place "at" an object ("bring it to the plate", "take it to the bowl", "take it to the cup"):
on or in what things go on or in, else next to it. Before, the mapper refused every one of them
("cannot place something 'at' an object"), so the command was not carried out."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.mapping import Instruction, TaskState, apply_instructions
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

SCENE = """
name: place_at_test
robot: {torso_lift: 0.2, holding: cube}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: plate, category: plate, color: white, size: [0.22, 0.22, 0.02], pose: {xyz: [0.8, 0.25, 0.73]}}
  - {name: bowl, category: bowl, color: blue, size: [0.16, 0.16, 0.07], pose: {xyz: [0.75, -0.25, 0.755]}}
  - {name: cup, category: cup, color: red, size: [0.07, 0.07, 0.09], pose: {xyz: [0.9, 0.0, 0.765]}}
  - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, 0.0, 0.745]}}
"""


@pytest.fixture(scope="module")
def world():
    world = World.from_scenario(LoadScenario(data=SCENE))
    p_WG = np.array([0.45, 0.0, 0.95])
    world = world.with_robot(dataclasses.replace(world.robot, holding="cube", X_WG=RigidTransform(p_WG)))
    return world.with_object_poses({"cube": RigidTransform(p_WG)})


def _place_at(world, reference):
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", reference=reference, relation="at")], world
    )
    return state.current


def test_at_a_plate_is_on_it(world):
    task = _place_at(world, "plate")
    plate = world.object("plate")
    assert task.kind == "place" and task.support == "plate"
    assert np.all(np.abs(task.spot[:2] - plate.position[:2]) <= plate.size[:2] / 2)


def test_at_a_bowl_is_in_it(world):
    task = _place_at(world, "bowl")
    bowl = world.object("bowl")
    assert task.support == "bowl" and np.linalg.norm(task.spot[:2] - bowl.position[:2]) < 0.03


def test_at_a_cup_is_next_to_it_on_the_table(world):
    task = _place_at(world, "cup")
    cup = world.object("cup")
    gap = np.linalg.norm(task.spot[:2] - cup.position[:2])
    assert task.support == "table" and 0.05 < gap < 0.15
