"""Exact spots of dgg_drake.mapping.goals where mutmut found mutants alive (docs/evaluation.md, Mutation
testing): the arm's reach, free_spot's grid (to both edges of a support of its own size, past an
unreachable or repelled spot, over a tilted support's face), its reach (horizontal, for a spot on the
floor; none on a support beyond it), its distances for a large placed object, a flat one and a source
above the support, its room bonus and tie order, and the messages of what does not fit or cannot be
reached.

The robot's base is at the origin facing +x (level unless a test turns it), torso_lift 0: its
shoulder_lift joint is at (0.14965, 0, 0.78601) m (goals.p_BShoulder_at_zero_lift), so free_spot's
preferred point is 0.55 m ahead of it, at x = 0.69965 m, y = 0."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw

from dgg_drake.mapping import MappingError, free_spot, release_height
from dgg_drake.mapping.goals import SPOT_GRID, container_spot, reachable
from dgg_drake.world import RobotState, World, WorldObject

SHOULDER_X, SHOULDER_Z = 0.14965, 0.78601
PREFERRED_X = SHOULDER_X + 0.55
NONE = np.zeros((0, 3))


def _box(name, size, xyz, category="block", shape="box"):
    return WorldObject(name, category, "white", np.array(size, float), RigidTransform(list(xyz)), shape)


def _world(*objects, X_WB=None, torso_lift=0.0):
    robot = RobotState(
        q=np.zeros(7),
        v=np.zeros(7),
        X_WG=RigidTransform([0.5, 0.0, 1.0]),
        X_WB=X_WB or RigidTransform(),
        torso_lift=torso_lift,
    )
    return World(objects=tuple(objects), robot=robot)


BLOCK = _box("block", [0.06, 0.08, 0.05], [0.3, 0.6, 0.745])  # 10 cm across: its radius is 5 cm
CUBE = _box("cube", [0.05, 0.05, 0.05], [0.3, 0.6, 0.745])  # radius 3.54 cm


def _spot_xy(support, placed, world, sources=NONE, **kwargs):
    spot = free_spot(support, placed, world, sources, **kwargs)
    assert spot[2] == pytest.approx(support.top_z + release_height(placed, world), abs=1e-12)
    return spot[:2]


def test_the_arms_reach_is_a_ring_in_front_of_the_shoulder_measured_horizontally():
    world = _world(_box("table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36], "table"), torso_lift=0.2)
    cases = [
        ((0.349, 0.0), False),
        ((0.351, 0.0), True),
        ((0.8, 0.0), True),  # 0.834 m in 3-D from the shoulder 0.236 m above: the reach is horizontal
        ((0.819, 0.0), True),
        ((0.821, 0.0), False),
        ((0.9, 0.0), False),  # ahead, but too far
        ((0.1, 0.5), False),  # within the ring, but only 0.1 m ahead of the shoulder
        ((0.19, 0.5), False),
        ((0.21, 0.5), True),
        ((-0.3, 0.5), False),  # behind
    ]
    for (ahead, left), expected in cases:
        assert reachable(world, np.array([SHOULDER_X + ahead, left, 0.75])) is expected, (ahead, left)
    # The base turned 90 deg left at (1, -1): ahead is +y.
    turned = _world(X_WB=RigidTransform(RollPitchYaw(0, 0, np.pi / 2), [1.0, -1.0, 0.0]))
    assert reachable(turned, np.array([1.0, -1.0 + SHOULDER_X + 0.6, 0.75]))
    assert not reachable(turned, np.array([1.6, -1.0 + SHOULDER_X, 0.75]))


def test_the_shoulder_rises_with_the_torso_along_a_tilted_bases_z():
    # The base pitched 10 deg (nose down), the torso lifted 0.3 m: the shoulder at R_y(10 deg) (0.14965,
    # 0, 1.08601) = (0.33596, 0, 1.04352); a point 0.81 m ahead of it horizontally is in reach.
    pitch = np.radians(10.0)
    world = _world(X_WB=RigidTransform(RollPitchYaw(0, pitch, 0), [0, 0, 0]), torso_lift=0.3)
    shoulder_x = SHOULDER_X * np.cos(pitch) + (SHOULDER_Z + 0.3) * np.sin(pitch)
    assert shoulder_x == pytest.approx(0.33596, abs=1e-5)
    assert reachable(world, np.array([shoulder_x + 0.81, 0.0, 0.75]))
    assert not reachable(world, np.array([shoulder_x + 0.83, 0.0, 0.75]))
    # free_spot prefers the point 0.55 m along the base's x from that shoulder: x = 0.87761 m, nearest
    # the spot (0.885, 0.01) of a board whose spots run x = 0.66, 0.685, ... and y = -0.19, -0.165, ...
    board = _box("board", [0.5, 0.5, 0.02], [0.85, 0.0, 0.73], "board")
    np.testing.assert_allclose(
        _spot_xy(board, BLOCK, _world(board, BLOCK, X_WB=world.robot.X_WB, torso_lift=0.3)), [0.885, 0.01], atol=1e-9
    )


def test_a_placed_object_that_does_not_fit_is_refused_and_one_that_just_fits_goes_in_the_middle():
    book = _box("book", [0.2, 0.04, 0.12], [0.3, 0.6, 0.78])  # 20.4 cm across: its radius 10.198 cm
    small = _box("board", [0.2, 0.2, 0.02], [0.7, 0.0, 0.73], "board")
    with pytest.raises(MappingError) as error:
        free_spot(small, book, _world(small, book), NONE)
    assert str(error.value) == "'book' does not fit on 'board'"
    # On a 23 cm board the grid is the one point 1 cm + the radius in from two edges: 0.302 cm off the centre.
    board = _box("board", [0.23, 0.23, 0.02], [0.7, 0.0, 0.73], "board")
    offset = 0.115 - 0.5 * np.hypot(0.2, 0.04) - 0.01
    np.testing.assert_allclose(_spot_xy(board, book, _world(board, book)), [0.7 - offset, -offset], atol=1e-12)


def test_the_grid_spans_the_supports_own_length_and_width_to_both_edges():
    # A 32 x 52 cm board and the 10 cm block: spots from 6 cm inside each edge, i.e. +-0.1 m along x
    # and +-0.2 m along y about its centre, on a 2.5 cm grid (0.1 and 0.2 are grid points).
    assert SPOT_GRID == 0.025
    near = _box("board", [0.32, 0.52, 0.02], [0.55, -0.3, 0.73], "board")  # the preferred point is past its far corner
    np.testing.assert_allclose(_spot_xy(near, BLOCK, _world(near, BLOCK)), [0.65, -0.1], atol=1e-9)
    far = _box("board", [0.32, 0.52, 0.02], [0.83, 0.0, 0.73], "board")  # ... in front of its near edge
    np.testing.assert_allclose(_spot_xy(far, BLOCK, _world(far, BLOCK)), [0.73, 0.0], atol=1e-9)
    # 12 cm further out all of it is beyond a top-down hand's reach (torso_lift 0): no spot at all.
    farther = _box("board", [0.32, 0.52, 0.02], [0.95, 0.0, 0.73], "board")
    with pytest.raises(MappingError, match="no free spot on 'board' for 'block' within reach"):
        _spot_xy(farther, BLOCK, _world(farther, BLOCK))


def _grid(size, centre_xy, placed_radius):
    """free_spot's candidate coordinates along one axis of a support (SPOT_GRID apart from one edge)."""
    half = 0.5 * size - placed_radius - 0.01
    return centre_xy - half + SPOT_GRID * np.arange(int(2 * half / SPOT_GRID + 1e-6) + 1)


def test_a_spot_is_found_past_unreachable_and_repelled_spots_of_its_column():
    r = 0.5 * np.hypot(0.05, 0.05)
    # A 2 m long strip: each column starts (at y = -0.95) out of reach; the spot nearest the
    # preferred point is in the middle.
    strip = _box("strip", [0.3, 2.0, 0.02], [0.7, 0.0, 0.73], "board")
    xs, ys = _grid(0.3, 0.7, r), _grid(2.0, 0.0, r)
    expected = [xs[np.argmin(abs(xs - PREFERRED_X))], ys[np.argmin(abs(ys))]]
    np.testing.assert_allclose(expected, [0.6953553, -0.0046447], atol=1e-7)
    np.testing.assert_allclose(_spot_xy(strip, CUBE, _world(strip, CUBE)), expected, atol=1e-12)
    # A 1 m strip, a repulsion source at y = -0.3 that repels the spots of every column between
    # y = -0.45 and -0.15 (within 15 cm + the radius): the spot past them is the same.
    strip = _box("strip", [0.3, 1.0, 0.02], [0.7, 0.0, 0.73], "board")
    spot = _spot_xy(strip, CUBE, _world(strip, CUBE), np.array([[0.7, -0.3, 0.75]]))
    np.testing.assert_allclose(spot, expected, atol=1e-12)


# A 13 x 34.5 cm strip: for the 10 cm block its spots form one column at the preferred x, at
# y = +-0.0125, +-0.0375, ... +-0.1125 (symmetric about the preferred point).
STRIP = _box("strip", [0.13, 0.345, 0.02], [PREFERRED_X + 0.005, 0.0, 0.73], "board")


def test_two_spots_equally_good_go_by_grid_order_and_more_room_wins():
    np.testing.assert_allclose(_spot_xy(STRIP, BLOCK, _world(STRIP, BLOCK)), [PREFERRED_X, -0.0125], atol=1e-12)
    # A cup 18.75 cm to the right of the first spot: the spot on the left has more room (18.75 cm
    # against 16.25 cm, both under ROOM_CAP), the same distance from the preferred point.
    cup = _box("cup", [0.05, 0.05, 0.1], [PREFERRED_X, -0.2, 0.79], "cup")
    np.testing.assert_allclose(_spot_xy(STRIP, BLOCK, _world(STRIP, BLOCK, cup)), [PREFERRED_X, 0.0125], atol=1e-12)
    # The same on a low stool (its top at 0.41 m, the preferred point at the shoulder's 0.786 m): the distance is still
    # measured horizontally, so moving 2.5 cm further for 1.25 cm more room does not pay.
    stool = _box("stool", [0.13, 0.345, 0.02], [PREFERRED_X + 0.005, 0.0, 0.4], "board")
    low_cup = _box("cup", [0.05, 0.05, 0.1], [PREFERRED_X, -0.2, 0.46], "cup")
    np.testing.assert_allclose(_spot_xy(stool, BLOCK, _world(stool, BLOCK, low_cup)), [PREFERRED_X, 0.0125], atol=1e-12)


def test_a_large_object_keeps_its_radius_and_the_margin_from_others():
    # 20 cm across (radius 0.1): it keeps 0.1 + FOOTPRINT_MARGIN = 13 cm from a block standing on a
    # 23 cm strip (more than HAND_CLEARANCE, 9 cm). The block's near face is at y = 0.075: the last
    # spot 13 cm from it is y = -0.065 (the spots run -0.39, -0.365, ...).
    wide = _box("tray", [0.16, 0.12, 0.05], [0.3, 0.6, 0.745])
    strip = _box("strip", [0.23, 1.0, 0.02], [0.7, 0.0, 0.73], "board")
    block = _box("block", [0.05, 0.05, 0.05], [0.695, 0.1, 0.765])
    np.testing.assert_allclose(_spot_xy(strip, wide, _world(strip, wide, block)), [0.695, -0.065], atol=1e-9)


def test_a_flat_object_on_the_support_still_takes_its_room():
    # A sheet of paper 4 mm thick over the whole strip's middle: no spot keeps 9 cm from it.
    paper = _box("paper", [0.1, 0.1, 0.004], [PREFERRED_X, 0.0, 0.742], "book")
    with pytest.raises(MappingError) as error:
        free_spot(STRIP, BLOCK, _world(STRIP, BLOCK, paper), NONE)
    assert str(error.value) == "no free spot on 'strip' for 'block' within reach"


def test_a_repulsion_source_above_the_support_repels_by_its_horizontal_distance():
    # A source 0.45 m above the preferred point (where the hand was) on a 64.5 cm strip (spots at
    # +-0.0125 ... +-0.2625): spots within 15 cm + 5 cm of it horizontally are refused.
    strip = _box("strip", [0.13, 0.645, 0.02], [PREFERRED_X + 0.005, 0.0, 0.73], "board")
    source = np.array([[PREFERRED_X, 0.0, 1.2]])
    np.testing.assert_allclose(_spot_xy(strip, BLOCK, _world(strip, BLOCK), source), [PREFERRED_X, -0.2125], atol=1e-9)


def test_what_does_not_fit_in_a_container_or_is_out_of_reach_says_so_with_its_numbers():
    block = _box("block", [0.05, 0.05, 0.05], [0.5, 0.0, 0.9])
    book = _box("book", [0.22, 0.16, 0.03], [0.5, 0.0, 0.9])
    bin_ = _box("bin", [0.30, 0.20, 0.12], [0.7, 0.0, 0.78], "box", shape="container")  # walls 1 cm thick
    with pytest.raises(MappingError) as error:
        container_spot(bin_, book, _world(bin_, book))
    assert (
        str(error.value)
        == "'book' (27.2 cm across) does not fit in 'bin' (inside 28.0 x 18.0 cm, 1 cm kept to its walls)"
    )
    far = _box("bin", [0.30, 0.20, 0.12], [1.3, 0.0, 0.78], "box", shape="container")
    with pytest.raises(MappingError) as error:
        container_spot(far, block, _world(far, block))
    assert str(error.value) == "'bin' is out of the arm's reach: cannot put 'block' in it"


def test_a_tilted_supports_spots_lie_over_its_face():
    # A 30 cm board rolled 20 deg about x: its grid runs along its own axes, so in the world its
    # spots are 2.5 cm apart along x and 2.5 cos(20 deg) cm along y, over the board: the one nearest
    # the preferred point is x = 0.69536, y = -0.0046447 cos(20 deg) (the cube's grid, as on the strip).
    roll = np.radians(20.0)
    board = _box("board", [0.3, 0.3, 0.02], [0.7, 0.0, 0.73], "board")
    board = board.with_pose(RigidTransform(RollPitchYaw(roll, 0, 0), [0.7, 0.0, 0.73]))
    r = 0.5 * np.hypot(0.05, 0.05)
    xs, ys = _grid(0.3, 0.7, r), _grid(0.3, 0.0, r) * np.cos(roll)
    expected = [xs[np.argmin(abs(xs - PREFERRED_X))], ys[np.argmin(abs(ys))]]
    np.testing.assert_allclose(expected, [0.6953553, -0.0043646], atol=1e-7)
    np.testing.assert_allclose(_spot_xy(board, CUBE, _world(board, CUBE)), expected, atol=1e-12)


def test_a_spot_on_the_floor_is_in_reach_by_its_horizontal_distance_but_not_of_a_top_down_hand():
    # The strip's column on the floor (its top at 2 cm): the preferred point's spots are 0.55 m ahead
    # of the shoulder and 0.74 m below it, 0.92 m away in 3-D, in reach horizontally; but a hand
    # pointing down cannot get there (its wrist 0.3 m above the hand, 0.70 m from the shoulder): the
    # spot found needs the hand to lean (9 mm beyond a top-down hand's reach).
    from dgg_drake.mapping.goals import gripper_goal_for, top_down_reach_excess

    mat = _box("mat", [0.13, 0.345, 0.02], [PREFERRED_X + 0.005, 0.0, 0.01], "board")
    world = _world(mat, BLOCK)
    spot = free_spot(mat, BLOCK, world, NONE)
    assert top_down_reach_excess((spot + gripper_goal_for(BLOCK, np.zeros(3), world))[None], world)[0] > 0.0
    # On the table's top (0.73 m) the same spot is the one found, within a top-down hand's reach.
    mat = _box("mat", [0.13, 0.345, 0.02], [PREFERRED_X + 0.005, 0.0, 0.73], "board")
    np.testing.assert_allclose(_spot_xy(mat, BLOCK, _world(mat, BLOCK)), [PREFERRED_X, -0.0125], atol=1e-12)


def test_a_support_beyond_the_reach_has_no_spot_though_it_is_ahead_and_mostly_clear():
    # A board 1.05 to 1.45 m ahead (more than REACH_MAX, 0.82 m, from the shoulder), a block on its far corner.
    far = _box("board", [0.4, 0.4, 0.02], [1.25, 0.0, 0.73], "board")
    block = _box("block", [0.05, 0.05, 0.05], [1.4, 0.15, 0.765])
    with pytest.raises(MappingError) as error:
        free_spot(far, CUBE, _world(far, CUBE, block), NONE)
    assert str(error.value) == "no free spot on 'board' for 'cube' within reach"


def test_with_no_spot_for_a_top_down_hand_the_least_lean_within_the_bound_wins():
    from dgg_drake.mapping.goals import MAX_RELEASE_REACH_EXCESS, gripper_goal_for, top_down_reach_excess

    # A strip of table 0.785-0.885 m ahead of the base: a top-down hand reaches none of it (the
    # bound is near x = 0.755 m here); its nearest spots are 2.7 cm beyond it.
    strip = _box("table", [0.21, 0.3, 0.72], [0.845, 0.0, 0.36], "table")
    world = _world(strip, CUBE)
    spot = free_spot(strip, CUBE, world, NONE)
    excess = float(top_down_reach_excess((spot + gripper_goal_for(CUBE, np.zeros(3), world))[None], world)[0])
    assert 0.0 < excess <= MAX_RELEASE_REACH_EXCESS
    assert spot[0] == pytest.approx(0.845 - 0.105 + 0.5 * np.hypot(0.05, 0.05) + 0.01, abs=1e-9)  # the nearest row
    # Farther, where every spot needs more lean than the bound allows: none.
    far = _box("table", [0.1, 0.3, 0.72], [0.9, 0.0, 0.36], "table")
    with pytest.raises(MappingError, match="no free spot"):
        free_spot(far, CUBE, _world(far, CUBE), NONE)
