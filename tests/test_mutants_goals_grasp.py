"""Exact values of the grasp geometry of dgg_drake.mapping.goals where mutmut found mutants alive
(docs/evaluation.md, Mutation testing): the room the open fingers need on each of their four sides, the
yaw nearest the gripper's for an object turned past 90 deg, where the hand goes to place a held object
(tilted, turned, not held yet) and the surface under a hand that is inside an open box."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis_budget import examples
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from dgg_drake.fetch import GRIPPER_FINGERTIP_REACH, finger_pad_gap
from dgg_drake.mapping import gripper_goal_for, support_top_under
from dgg_drake.mapping.goals import (
    FINGER_HALF_WIDTH,
    FINGER_ROOM,
    FINGER_THICKNESS,
    OPEN_FINGER_POSITION,
    _rectangle_to_box_distance,
    finger_room,
    grasp_orientation,
    grasp_position,
)
from dgg_drake.world import RobotState, World, WorldObject

TABLE = WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), RigidTransform([0.95, 0.0, 0.36]))
YAW = np.radians(30.0)  # the block's yaw: its x axis (and the closing axis tested) 30 deg left of the world's x
R_YAW = RotationMatrix(RollPitchYaw(0.0, 0.0, YAW))
BLOCK = WorldObject("block", "block", "red", np.array([0.05, 0.05, 0.05]), RigidTransform(R_YAW, [0.7, 0.1, 0.745]))


def _robot(gripper=(0.5, 0.0, 1.0), holding=None):
    return RobotState(q=np.zeros(7), v=np.zeros(7), X_WG=RigidTransform(list(gripper)), holding=holding)


def _beside_block(u, v, size_u, size_v):
    """A 5 cm high box on the table, turned with the block, its centre at (u, v) in the block's frame."""
    centre = BLOCK.X_WO.multiply(np.array([u, v, 0.0]))
    return WorldObject("obstacle", "block", "blue", np.array([size_u, size_v, 0.05]), RigidTransform(R_YAW, centre))


# The open fingers, in the block's frame (u across, along the closing axis; v along the pads): each spans
# u in +-[INNER, OUTER] and v in [-FINGER_HALF_WIDTH, FINGER_HALF_WIDTH].
INNER = 0.5 * finger_pad_gap(OPEN_FINGER_POSITION)  # 39.65 mm
OUTER = INNER + FINGER_THICKNESS  # 54.05 mm
THICK = 0.01  # the obstacles' thickness [m]


def _obstacle(side, gap):
    """A 1 cm thick wall `gap` [m] outside one side of the finger on the block's +u side (or, for
    "outer-", outside the other finger's outer face)."""
    if side == "outer+":
        return _beside_block(OUTER + gap + THICK / 2, 0.0, THICK, 0.06)
    if side == "outer-":
        return _beside_block(-(OUTER + gap + THICK / 2), 0.0, THICK, 0.06)
    middle, width = 0.5 * (INNER + OUTER), 0.01  # beyond an end of the pads, within the finger's u
    v = FINGER_HALF_WIDTH + gap + THICK / 2
    return _beside_block(middle, v if side == "end+" else -v, width, THICK)


@pytest.mark.parametrize("side", ["outer+", "outer-", "end+", "end-"])
def test_the_fingers_need_their_room_on_every_side_of_their_footprint(side):
    assert (INNER, OUTER) == pytest.approx((0.03965, 0.05405), abs=1e-12)
    # 14.5 mm from a finger is too close (FINGER_ROOM = 15 mm); 15.5 mm is room enough.
    for gap, roomy in ((FINGER_ROOM - 0.0005, False), (FINGER_ROOM + 0.0005, True)):
        world = World(objects=(TABLE, BLOCK, _obstacle(side, gap)), robot=_robot())
        assert finger_room(BLOCK, YAW, world) is roomy, (side, gap)
        assert finger_room(BLOCK, YAW + np.pi, world) is roomy, (side, gap)  # the same two fingers
    # A mat all round, its top 1 mm under the fingertips' level less FINGER_ROOM, is no obstacle.
    tips = grasp_position(BLOCK)[2] - GRIPPER_FINGERTIP_REACH
    low = WorldObject(
        "mat",
        "book",
        "brown",
        np.array([0.3, 0.3, 0.01]),
        RigidTransform(R_YAW, [0.7, 0.1, tips - FINGER_ROOM - 0.006]),
    )
    assert finger_room(BLOCK, YAW, World(objects=(TABLE, BLOCK, low), robot=_robot()))


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_an_obstacles_corner_pointing_at_a_fingers_side_counts_at_its_exact_distance(side):
    # A 2 cm square post turned 45 deg, its corner pointing at one finger's outer face, half way between
    # the face's middle and its end. Its sides then pass (gap + FINGER_HALF_WIDTH / 2) / sqrt(2) from
    # the face's middle and end, so only the corner is within FINGER_ROOM when the gap is 14.8 mm:
    # points sampled along the face (its middle and ends) are all more than FINGER_ROOM away.
    post = 0.02
    for gap, roomy in ((FINGER_ROOM - 0.0002, False), (FINGER_ROOM + 0.0002, True)):
        centre = BLOCK.X_WO.multiply(
            np.array([side * (OUTER + gap + post / np.sqrt(2.0)), 0.5 * FINGER_HALF_WIDTH, 0.0])
        )
        turned = RotationMatrix(RollPitchYaw(0.0, 0.0, YAW + np.pi / 4))
        obstacle = WorldObject("post", "block", "blue", np.array([post, post, 0.05]), RigidTransform(turned, centre))
        world = World(objects=(TABLE, BLOCK, obstacle), robot=_robot())
        assert finger_room(BLOCK, YAW, world) is roomy, gap
        assert finger_room(BLOCK, YAW + np.pi, world) is roomy, gap


def _outline(centre, axes, half, n=120):
    """n points on each side of a rectangle (`axes` as rows)."""
    t = np.linspace(-1.0, 1.0, n)[:, None]
    u, v = half[0] * axes[0], half[1] * axes[1]
    return centre + np.vstack([u + t * v, -u + t * v, v + t * u, -v + t * u])


_lengths = st.floats(0.002, 0.1)
_angles = st.floats(-np.pi, np.pi)
_coordinates = st.floats(-0.15, 0.15)


@settings(max_examples=examples(100), deadline=None)
@given(_coordinates, _coordinates, _angles, _lengths, _lengths, _coordinates, _coordinates, _angles, _lengths, _lengths)
def test_the_distance_between_a_rectangle_and_a_box_footprint_is_the_nearest_of_their_outlines(
    x, y, a, w, h, bx, by, b, bw, bh
):
    axes = np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])
    half = np.array([w, h])
    box = WorldObject(
        "box", "block", "blue", np.array([2 * bw, 2 * bh, 0.05]), RigidTransform(RollPitchYaw(0, 0, b), [bx, by, 0.1])
    )
    box_axes = np.array([[np.cos(b), np.sin(b)], [-np.sin(b), np.cos(b)]])
    exact = _rectangle_to_box_distance(np.array([x, y]), axes, half, box)
    mine, theirs = _outline(np.array([x, y]), axes, half), _outline(np.array([bx, by]), box_axes, np.array([bw, bh]))
    gaps = np.linalg.norm(mine[:, None, :] - theirs[None, :, :], axis=2).min()
    # Inside each other (a point of one within the other) or crossing: distance 0.
    inside = (
        np.all(np.abs((mine - [bx, by]) @ box_axes.T) <= [bw, bh], axis=1).any()
        or np.all(np.abs((theirs - [x, y]) @ axes.T) <= half, axis=1).any()
    )
    spacing = 2.0 * max(w, h, bw, bh) / 119
    if inside:
        assert exact == 0.0
    else:
        assert gaps - spacing <= exact <= gaps + 1e-12


def test_rectangles_crossing_with_no_corner_inside_each_other_overlap():
    # A plus sign: a 10 x 1 cm rectangle across a 1 x 10 cm box, centred together. No corner of one
    # lies inside the other; the nearest corners are 6.4 mm apart, but the two overlap.
    box = WorldObject("box", "block", "blue", np.array([0.01, 0.1, 0.05]), RigidTransform([0.3, 0.2, 0.1]))
    assert _rectangle_to_box_distance(np.array([0.3, 0.2]), np.eye(2), np.array([0.05, 0.005]), box) == 0.0


def test_a_far_object_leaves_the_fingers_their_room_and_only_other_objects_count():
    # 25 cm beyond the fingers along the closing axis; the grasped block itself (14.7 mm from the
    # fingers' inner faces) does not count.
    far = _beside_block(0.3, 0.0, 0.05, 0.05)
    assert finger_room(BLOCK, YAW, World(objects=(TABLE, BLOCK, far), robot=_robot()))


def test_the_yaw_nearest_the_grippers_for_an_object_turned_past_ninety_degrees():
    # The can is turned 3.0 rad (172 deg); its faces' normals are at 3.0 + k * 90 deg.
    can = WorldObject(
        "can", "can", "red", np.array([0.066, 0.066, 0.12]), RigidTransform(RollPitchYaw(0, 0, 3.0), [0.7, 0, 0.78])
    )
    # (the gripper's closing-axis yaw now, the closing-axis yaw chosen): the same yaw, a quarter turn
    # back (1.8 is 0.37 rad from 3.0 - 90 deg), and 3.7 (read as -2.58 rad) back to 3.0.
    for yaw_now, expected in ((3.0, 3.0), (1.8, 3.0 - np.pi / 2), (3.7, 3.0)):
        y_G = np.array([np.cos(yaw_now), np.sin(yaw_now), 0.0])
        R_WG_now = np.column_stack([[0.0, 0.0, -1.0], y_G, np.cross([0.0, 0.0, -1.0], y_G)])
        R_WG = RotationMatrix(Quaternion(grasp_orientation(can, R_WG_now))).matrix()
        np.testing.assert_allclose(R_WG[:, 1], [np.cos(expected), np.sin(expected), 0.0], atol=1e-12)
        np.testing.assert_allclose(R_WG[:, 0], [0.0, 0.0, -1.0], atol=1e-12)


# --- where the hand goes to place ------------------------------------------------------------------

CUP = WorldObject("cup", "cup", "white", np.array([0.08, 0.08, 0.1]), RigidTransform([0.7, 0.1, 0.77]))
SPOT = np.array([0.6, -0.2, 0.78])
P_O = np.array([0.01, -0.02, -0.03])
"""The held object's centre from gripper_link's origin, in the object's own frame [m]."""


def test_an_object_not_held_yet_is_placed_from_its_grasp_point():
    # The cup's grasp point is 2.4 cm above its centre (its top 0.82 less 3.2 cm plus 6 mm).
    np.testing.assert_allclose(grasp_position(CUP), [0.7, 0.1, 0.794], atol=1e-12)
    expected = SPOT + [0.0, 0.0, 0.024]
    # Not held, the hand 13 cm above it: still the grasp point, not where the hand is now.
    world = World(objects=(TABLE, CUP), robot=_robot(gripper=(0.7, 0.1, 0.9)))
    np.testing.assert_allclose(gripper_goal_for(CUP, SPOT, world), expected, atol=1e-12)
    # "Held" but 50 cm from the hand (not attached yet): the same.
    world = World(objects=(TABLE, CUP), robot=_robot(gripper=(0.7, 0.6, 0.77), holding="cup"))
    np.testing.assert_allclose(gripper_goal_for(CUP, SPOT, world), expected, atol=1e-12)


def _held(rpy):
    """The cup held at P_O from the hand at (0.5, 0, 1.0), its frame turned by `rpy` [rad]."""
    R_WO = RotationMatrix(RollPitchYaw(*rpy))
    hand = np.array([0.5, 0.0, 1.0])
    cup = WorldObject("cup", "cup", "white", CUP.size, RigidTransform(R_WO, hand + R_WO.matrix() @ P_O))
    return cup, World(objects=(TABLE, cup), robot=_robot(gripper=hand, holding="cup"))


def test_a_tilted_and_turned_held_object_is_placed_standing_with_its_yaw_kept():
    # Pitched 40 deg and turned 30 deg: it stands at the spot turned 30 deg, so the hand is the
    # grasp offset turned 30 deg about z away from the spot.
    cup, world = _held((0.0, np.radians(40.0), YAW))
    np.testing.assert_allclose(gripper_goal_for(cup, SPOT, world), SPOT - R_YAW.matrix() @ P_O, atol=1e-12)
    # Rolled 90 deg (its y axis up) and turned 30 deg: its x axis is level, the yaw is still 30 deg.
    cup, world = _held((np.pi / 2, 0.0, YAW))
    np.testing.assert_allclose(gripper_goal_for(cup, SPOT, world), SPOT - R_YAW.matrix() @ P_O, atol=1e-12)


def test_a_held_object_whose_x_axis_points_down_is_placed_at_yaw_zero():
    # Pitched 90 deg its x axis is vertical and has no yaw: the place takes yaw 0.
    cup, world = _held((0.0, np.pi / 2, YAW))
    np.testing.assert_allclose(gripper_goal_for(cup, SPOT, world), SPOT - P_O, atol=1e-12)


def test_the_surface_under_a_hand_inside_an_open_box_is_below_the_box_not_its_rim():
    box = WorldObject(
        "box", "box", "brown", np.array([0.3, 0.3, 0.12]), RigidTransform([0.7, 0.0, 0.78]), shape="container"
    )
    world = World(objects=(TABLE, box), robot=_robot())
    assert box.top_z == pytest.approx(0.84)
    assert support_top_under(np.array([0.7, 0.0, 0.8]), world) == pytest.approx(0.72)  # the rim is above
    assert support_top_under(np.array([0.7, 0.0, 0.85]), world) == pytest.approx(0.84)
