"""From the tucked pose an empty hand unfolds in one motion that does not stop at the unfold
waypoint (PlannerOptions.direct_first_for_empty_hand); with the option off, or holding an
object, the plan goes through the waypoint and rests there."""

import dataclasses

import numpy as np
import pytest

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.fetch import TUCKED_ARM_POSITIONS
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions

TARGET = np.array([0.70, 0.30, 0.85])  # gripper_link target [m], 13 cm over the table, left of the box


def interior_rests(trajectory) -> int:
    """How many interior knots of a Hermite trajectory have the arm at rest."""
    speeds = np.max(np.abs(trajectory.velocities[1:-1]), axis=1)
    return int(np.sum(speeds < 1e-6))


@pytest.fixture(scope="module")
def world(planning_world):
    return planning_world()


def test_an_empty_hand_unfolds_from_tucked_in_one_motion_faster_than_through_the_waypoint(world):
    H = CostParameters(collision_weight=1.0, position_weight=1.0, target_position=TARGET)
    direct = MotionPlanner(world).plan(world, H, TUCKED_ARM_POSITIONS)
    through = MotionPlanner(world, dataclasses.replace(PlannerOptions(), direct_first_for_empty_hand=False)).plan(
        world, H, TUCKED_ARM_POSITIONS
    )
    assert direct.success and through.success, (direct.message, through.message)
    assert not direct.start.startswith("waypoint") and through.start.startswith("waypoint")
    assert interior_rests(direct.trajectory) == 0
    assert interior_rests(through.trajectory) >= 1  # it stops at the waypoint
    assert direct.terminal_position_error <= PlannerOptions().target_tolerance
    assert direct.min_clearance > 0
    assert direct.duration < through.duration
