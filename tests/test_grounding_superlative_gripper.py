"""A superlative along a named side does not depend on where the gripper is (issue 17's cell
pick_leftmost_green from random_2), with the shipped model.

"The leftmost green block" is the robot's leftmost (largest y) of the four greens of
scenarios/pick_leftmost_green.yaml wherever the gripper happens to be: above each green block in
turn (so each is the object the gripper "approaches"), far off to either side, and where the
random_2 start of `dgg-drake evaluate --starts` puts it. Before, "leftmost" was read almost
equally as the robot's left, front or back (the shipped model met the word rarely), the front and
back readings fit as well as the left one though they hold by 2 cm, and the gripper's nearness
tipped the reading to green_4 (the backmost, p = 0.47, not acted on). A rank now fits fully only
with the margin the corpus writer keeps (scene_geometry.CLEAR_MARGIN_M).
"""

from __future__ import annotations

import pytest

from dgg_drake import paths
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.groundings import Select
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import select_satisfaction
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World, pose_from_xyz_rpy_deg

SCENARIO = paths.SCENARIOS_DIR / "pick_leftmost_green.yaml"
GRIPPER_PLACES = {
    "above green_1": (0.62, 0.30, 0.85),
    "above green_2": (0.68, 0.12, 0.85),
    "above green_3": (0.64, -0.08, 0.85),
    "above green_4": (0.70, -0.28, 0.85),
    "random_2 start": (0.638, 0.624, 1.018),
    "far right": (0.45, -0.70, 1.00),
    "tucked": (0.05, -0.13, 0.94),
}


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def scenario():
    return LoadScenario(filename=SCENARIO)


@pytest.mark.parametrize(
    ("text", "expected"),
    [("pick up the leftmost green block", "green_1"), ("pick up the rightmost green block", "green_4")],
)
def test_the_leftmost_is_the_same_block_wherever_the_gripper_is(grounder, scenario, text, expected):
    probabilities = {}
    for place, xyz in GRIPPER_PLACES.items():
        world = World.from_scenario(scenario, X_WG=pose_from_xyz_rpy_deg(xyz, [180, 0, 0]))
        result = grounder.ground(text, world)
        assert (result.command, result.object) == ("pick_up", expected), (place, result.object, result.parse)
        assert result.understood and not result.ambiguous, (place, result.probability, result.reason)
        probabilities[place] = result.probability
    # Where the gripper is moves the confidence by little: the words decide, not the hand.
    assert max(probabilities.values()) - min(probabilities.values()) < 0.1, probabilities


def test_a_rank_that_holds_by_two_centimetres_fits_less_than_a_clear_one(scenario):
    # The greens stand 18 cm apart from left to right but only 2 cm apart front to back.
    scene = Scene.from_world(World.from_scenario(scenario))
    greens = scene.comparison_sets(True, True)
    fits = {}
    for side in ("left", "front", "back"):
        satisfied, graded = select_satisfaction(scene, Select("rank", 1, side, "robot"), greens)
        (first,) = [scene.names[i] for i in range(scene.count) if satisfied[i] and greens[i].sum() == 4]
        fits[side] = (first, float(graded[scene.names.index(first)]))
    assert fits["left"] == ("green_1", 1.0)
    assert fits["front"][0] == "green_1" and fits["back"][0] == "green_4"
    assert fits["front"][1] == pytest.approx(2 / 3) and fits["back"][1] == pytest.approx(2 / 3)
