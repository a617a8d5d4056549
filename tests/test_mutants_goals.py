"""Exact values of the mapper's geometry (dgg_drake.mapping.goals) where mutmut found mutants alive
(docs/evaluation.md, Mutation testing): every spoken direction from both perspectives, the fallback of
a direction with no horizontal part, and the sources that cover an object to keep away from."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw

from dgg_drake.mapping import MappingError, direction_vector, repulsion_points
from dgg_drake.world import WorldObject, pose_from_xyz_rpy_deg


def _turned_world(make_world):
    """The robot's base turned 30 deg left, the speaker across the table 0.6 m to the robot's left,
    turned to face it (so the speaker's forward is the robot's back, turned)."""
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], speaker_xyz=(1.6, 0.6, 1.6), speaker_yaw_deg=200.0)
    return world.with_robot(dataclasses.replace(world.robot, X_WB=pose_from_xyz_rpy_deg([0, 0, 0], [0, 0, 30])))


def _unit(yaw_deg):
    yaw = np.radians(yaw_deg)
    return np.array([np.cos(yaw), np.sin(yaw), 0.0])


@pytest.mark.parametrize("perspective, forward_yaw_deg", [("robot", 30.0), ("speaker", 200.0)])
def test_every_direction_is_the_unit_vector_it_names_from_either_perspective(make_world, perspective, forward_yaw_deg):
    world = _turned_world(make_world)
    forward, left = _unit(forward_yaw_deg), _unit(forward_yaw_deg + 90.0)
    hand = world.robot.gripper_position  # (0.5, 0, 1.0); the speaker stands at (1.6, 0.6)
    to_speaker = np.array([1.1, 0.6, 0.0]) / np.hypot(1.1, 0.6)
    expected = {
        "left": left,
        "right": -left,
        "forward": forward,
        "back": -forward,
        "backward": -forward,
        "up": [0.0, 0.0, 1.0],
        "down": [0.0, 0.0, -1.0],
        "toward_speaker": to_speaker,  # from the hand, whichever perspective
        "away_from_speaker": -to_speaker,
    }
    np.testing.assert_allclose(hand, [0.5, 0.0, 1.0])
    for direction, vector in expected.items():
        np.testing.assert_allclose(
            direction_vector(direction, perspective, world), vector, atol=1e-12, err_msg=direction
        )


def test_an_unknown_direction_is_refused_with_the_accepted_ones(make_world):
    world = _turned_world(make_world)
    accepted = (
        "left, right, forward, back, backward, up, down, toward_speaker, away_from_speaker, "
        "toward_robot, away_from_robot"
    )
    with pytest.raises(MappingError) as error:
        direction_vector("sideways", "robot", world)
    assert str(error.value) == f"unknown direction 'sideways'; expected one of: {accepted}"


def test_toward_a_speaker_right_above_the_hand_is_a_unit_vector_not_nan(make_world):
    # No horizontal part: the direction falls back on the world's +x (a goal must stay finite).
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], speaker_xyz=(0.5, 0.0, 1.7))
    np.testing.assert_array_equal(direction_vector("toward_speaker", "robot", world), [1.0, 0.0, 0.0])
    np.testing.assert_array_equal(direction_vector("away_from_speaker", "robot", world), [-1.0, 0.0, 0.0])


def test_a_kept_away_object_repels_from_its_centre_and_the_four_corners_of_its_top():
    # A 20 x 10 x 4 cm book turned 90 deg: its long side runs along the world's y.
    book = WorldObject(
        "book",
        "book",
        "brown",
        np.array([0.2, 0.1, 0.04]),
        RigidTransform(RollPitchYaw(0, 0, np.pi / 2), [0.7, 0.1, 0.74]),
    )
    points = np.array(repulsion_points(book))
    expected = [[0.7, 0.1, 0.74]] + [
        [0.7 - sy * 0.05, 0.1 + sx * 0.1, 0.76] for sx in (-1.0, 1.0) for sy in (-1.0, 1.0)
    ]  # the object's (x, y) is the world's (y, -x)
    np.testing.assert_allclose(points, expected, atol=1e-12)
