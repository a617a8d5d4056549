"""The scenario check `expect: place: {inside: ...}` (dgg_drake.metrics.evaluate_expectations) on hand-made
runs, where mutmut found mutants alive (docs/evaluation.md, Mutation testing): a block released on the
bowl's floor passes, one released on the table beside the bowl or still held fails, with the detail said;
the tilt of a held object turned upside down."""

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform, RotationMatrix

from dgg_drake.metrics import evaluate_expectations, tilt_deg
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

FIELDS = "name: t\nduration: 3.0\nlanguage: [{time: 0.5, text: put the block in the bowl}]\n"
BLOCK = "{name: block, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, -0.2, 0.745]}}"
BOWL = "{name: bowl, category: bowl, color: blue, size: [0.24, 0.24, 0.08], pose: {xyz: [0.72, 0.2, 0.76]}}"
EXPECT = "expect: {place: {object: block, inside: bowl}, collision_free: false, complete_before_end: false}\n"


def _place_check(scene_yaml, hand_made_run, final_block_xyz, held_at_end=None):
    text = scene_yaml(FIELDS + EXPECT, BLOCK, BOWL)
    hand = [0.5, 0.0, 1.0]
    scenario, worlds = hand_made_run(
        text, [hand, hand], [0.0, 0.0], [None, held_at_end], object_positions=[None, {"block": final_block_xyz}]
    )
    return evaluate_expectations(scenario, worlds, {}, collisions=0)["checks"]["place"]


def test_a_block_on_the_bowls_floor_is_inside_it(scene_yaml, hand_made_run):
    text = scene_yaml(FIELDS + EXPECT, BLOCK, BOWL)
    floor = World.from_scenario(LoadScenario(data=text)).object("bowl").floor_top_z
    check = _place_check(scene_yaml, hand_made_run, [0.75, 0.22, floor + 0.025])
    assert check["ok"] is True and check["inside"] is True and check["released"] is True
    assert check["position"] == pytest.approx([0.75, 0.22, floor + 0.025])


def test_a_block_beside_the_bowl_or_still_held_is_not_inside_it(scene_yaml, hand_made_run):
    beside = _place_check(scene_yaml, hand_made_run, [0.72, -0.05, 0.745])
    assert beside["ok"] is False and beside["inside"] is False and beside["released"] is True
    held = _place_check(scene_yaml, hand_made_run, [0.5, 0.0, 0.945], held_at_end="block")
    assert held["ok"] is False and held["released"] is False


def test_a_held_object_turned_upside_down_is_tilted_180_degrees_even_past_rounding(make_world):
    # This quaternion's rotation matrix has R[2, 2] = -1.0000000000000002: unclipped, arccos gives NaN,
    # and a NaN tilt is never above the tolerance (a spilled cup would count as upright).
    angle = 0.10384619671527331
    R = RotationMatrix(Quaternion(0.0, np.cos(angle), np.sin(angle), 0.0))
    assert R.matrix()[2, 2] < -1.0
    world = make_world([("cup", "cup", "white", (0.7, 0.2))], holding="cup")
    flipped = world.with_object_poses({"cup": RigidTransform(R, world.object("cup").position)})
    assert tilt_deg(flipped) == 180.0
