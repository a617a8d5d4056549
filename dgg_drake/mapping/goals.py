"""Where the hand goes: grasp points and orientations, free spots on a support, the spot inside a
container, spoken directions and spots beside a landmark (pure geometry on the World; SI units, world
frame W)."""

from __future__ import annotations

import numpy as np
from pydrake.math import RotationMatrix

from dgg_drake.fetch import GRIPPER_FINGERTIP_REACH, GRIPPER_PALM_OFFSET, finger_pad_gap
from dgg_drake.world import World, WorldObject

GRASP_CLEARANCE = 0.02  # fingertips stay this far above the support when grasping [m]
PALM_CLEARANCE = 0.006  # the palm stays this far above a grasped object's top [m]
PLACE_HEIGHT = 0.006  # a placed object is released with its bottom this far above the support [m]
FINGERTIP_RELEASE_CLEARANCE = 0.01
"""... and the fingertips of the hand that holds it at least this far above the support [m]: a block
held centred in the hand has its bottom only 6 mm above the fingertips, so PLACE_HEIGHT alone brought
them to the table's top (by micrometres into it with objects as bodies); at 4 mm a hand tilted 12 deg
at a far spot (x = 0.87 m) still dragged a finger's corner over the table as it rose."""
FOOTPRINT_MARGIN = 0.03  # free spots keep this much room around other objects [m]
HAND_CLEARANCE = 0.09  # ... and this much from the spot's centre, for the open fingers [m]
REPULSION_KEEP_OUT = 0.15  # a new goal keeps this far from every repulsion source [m]
SPOT_GRID = 0.025  # spacing of candidate spots on a support [m]
# The arm reaches a table-top point comfortably when it is this far (horizontally) from the
# shoulder_lift joint; the numbers bracket the Fetch's reach with a top-down gripper.
REACH_MIN, REACH_MAX = 0.35, 0.82
# shoulder_pan_joint's and shoulder_lift_joint's origins in base_link at torso_lift = 0 (sums of the
# torso, shoulder_pan and shoulder_lift joint origins in models/fetch/KINEMATICS.md) [m]; the pan
# turns the lift's origin SHOULDER_PAN_TO_LIFT (horizontal, vertical) out from its axis.
p_BShoulderPan_at_zero_lift = np.array([-0.086875 + 0.119525, 0.0, 0.37743 + 0.34858])
SHOULDER_PAN_TO_LIFT = np.array([0.117, 0.06])
p_BShoulder_at_zero_lift = p_BShoulderPan_at_zero_lift + [SHOULDER_PAN_TO_LIFT[0], 0.0, SHOULDER_PAN_TO_LIFT[1]]
# A top-down hand: gripper_link's origin WRIST_TO_GRIPPER below wrist_flex_joint, at most
# SHOULDER_TO_WRIST (the straight arm) from shoulder_lift_joint (the joint origins) [m].
SHOULDER_TO_WRIST = 0.219 + 0.133 + 0.197 + 0.1245
WRIST_TO_GRIPPER = 0.1385 + 0.16645
TOP_DOWN_REACH_MARGIN = 0.02
"""A grasp point within this [m] of the top-down hand's reach counts as beyond it (lean_direction): the
planner's hand leans a few degrees before the arm is straight."""
MAX_RELEASE_REACH_EXCESS = 0.04
"""When no free spot lets the releasing hand point down, free_spot takes one at most this far [m]
beyond a top-down hand's reach (about 8 deg of lean at ~2 deg per cm: top_down_reach_excess) rather
than none: after "stop" and "don't put it there" a held bottle's only reachable spots around the
refused one were 3.8 cm beyond it (seed 2026, episode 141), and the robot refused the command."""
PREFERRED_REACH = 0.55  # placing prefers spots this far in front of the shoulder [m] ...
ROOM_BONUS = 0.5  # ... and with room around them: each metre of clearance (up to ROOM_CAP) is
ROOM_CAP = 0.2  # worth this many metres of distance from the preferred point


class MappingError(ValueError):
    """A command that is understood but cannot be carried out here (nothing to pick, no free spot)."""


def repulsion_points(obj: WorldObject) -> list[np.ndarray]:
    """Repulsion sources that cover an object to keep away from: its centre and the four corners
    of its top face (one source at the centre of a 30 cm book would let the hand skim its edge)."""
    points = [obj.position.copy()]
    half = 0.5 * np.asarray(obj.size)
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            points.append(obj.X_WO.multiply(np.array([sx * half[0], sy * half[1], half[2]])))
    return points


def grasp_position(obj: WorldObject) -> np.ndarray:
    """Where gripper_link's origin goes to grasp `obj` from above [m]: over its centre, as low as
    its centre, but high enough for the fingertips to clear the support and the palm to clear the
    object's top (a tall can is held by its upper part)."""
    p = obj.position.copy()
    bottom = float(np.min(obj.corners()[:, 2]))
    p[2] = max(
        p[2], bottom + GRIPPER_FINGERTIP_REACH + GRASP_CLEARANCE, obj.top_z - GRIPPER_PALM_OFFSET + PALM_CLEARANCE
    )
    return p


OPEN_FINGER_POSITION = 0.04  # each finger joint's opening as the robot approaches a grasp [m]
GRASP_SIDE_ROOM = 0.005
"""The room beside a pick's target on each side of the open fingers [m]: at least what the planner
keeps between the hand and the target (planning.model.GRASP_TARGET_CLEARANCE; a test holds them equal)."""
MAX_GRASP_WIDTH = finger_pad_gap(OPEN_FINGER_POSITION) - 2 * GRASP_SIDE_ROOM
"""The widest object the open fingers take [m] (69.3 mm). Measured on 134 benchmark episodes: every
pick of an object 70-82 mm across failed to plan but one, every one up to 69 mm that was grounded
right succeeded but two."""
FINGER_THICKNESS = 0.0144  # a finger box's extent along the closing axis [m] (models/fetch/KINEMATICS.md)
FINGER_HALF_WIDTH = 0.0132  # ... and half its extent along the pads [m]
FINGER_ROOM = 0.015
"""A grasp's fingers need this much room [m] beside and under them, from every other object whose
top is higher than this below their tips (the planner's collision margin): a finger over a plate
next to the block made the planner tilt the hand 21 deg to keep it off the plate."""


def grasp_orientation(obj: WorldObject, R_WG_now, world: World | None = None) -> np.ndarray:
    """Top-down gripper orientation (quaternion w, x, y, z) whose fingers close across one pair of
    `obj`'s vertical faces: of the four yaws, one whose fingers have FINGER_ROOM from the other
    objects of `world` (finger_room; all count as roomy without a world), the nearest to the
    gripper's current yaw among them (among all four when none has room). Beyond the top-down
    hand's reach (lean_direction), where the hand must lean back towards the robot, the yaws whose
    closing axis lies most nearly across the direction of that lean come first, so that the hand
    leans along its finger pads and both fingertips stay level (closing along the lean, the lower
    finger came down on the block's top edge and tipped it: pick_orange_closest_to_me with objects
    as bodies)."""
    R_WO = obj.X_WO.rotation().matrix()
    yaw_object = float(np.arctan2(R_WO[1, 0], R_WO[0, 0]))
    y_now = np.asarray(R_WG_now)[:, 1]
    yaw_now = float(np.arctan2(y_now[1], y_now[0]))
    quarter = np.pi / 2
    nearest = round((yaw_now - yaw_object) / quarter)
    # The four quarter turns, nearest to the current yaw first (ties: the lower turn first).
    turns = sorted(range(nearest - 2, nearest + 2), key=lambda k: (abs(yaw_object + k * quarter - yaw_now), k))
    yaws = [yaw_object + quarter * k for k in turns]
    lean = None if world is None else lean_direction(grasp_position(obj), world)
    if lean is not None:
        # Stable: among closing axes equally across the lean (opposite yaws), the nearest first.
        yaws.sort(key=lambda yaw: round(abs(np.cos(yaw) * lean[0] + np.sin(yaw) * lean[1]), 6))
    if world is not None:
        roomy = [yaw for yaw in yaws if finger_room(obj, yaw, world)]
        yaws = roomy or yaws
    yaw = yaws[0]
    # x_G points down; y_G (the fingers' closing axis) lies along the chosen face normal.
    y_G = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    x_G = np.array([0.0, 0.0, -1.0])
    R = np.column_stack([x_G, y_G, np.cross(x_G, y_G)])
    q = RotationMatrix(R).ToQuaternion()
    return np.array([q.w(), q.x(), q.y(), q.z()])


def lean_direction(p: np.ndarray, world: World) -> np.ndarray | None:
    """The horizontal unit direction (x, y) in W from the shoulder pan's axis to the point p if a
    top-down hand with gripper_link's origin at p is beyond the arm's reach (within
    TOP_DOWN_REACH_MARGIN of it counts: top_down_reach_excess): the hand then has to lean, its palm
    tipped back towards the shoulder in the vertical plane along this direction. None if it can
    come top-down."""
    excess, radial = _top_down_reach(np.asarray(p, dtype=float)[None], world)
    distance = float(np.linalg.norm(radial[0]))
    if distance < 1e-9 or excess[0] <= -TOP_DOWN_REACH_MARGIN:
        return None
    return radial[0] / distance


def top_down_reach_excess(points: np.ndarray, world: World) -> np.ndarray:
    """(n,) how far [m] beyond the reach of a top-down hand gripper_link's origin at each of
    `points` (n, 3) would be (negative: within it).

    The bound is the straight arm's: wrist_flex_joint (WRIST_TO_GRIPPER above the point) at most
    SHOULDER_TO_WRIST from shoulder_lift_joint, which the pan turns towards the point. Measured with
    IK (no obstacles, torso lift 0.2 m, points 0.75-0.85 m high): the least lean of the hand is 0 up
    to this bound and grows ~2 deg per cm beyond it (18 deg at pick_orange_closest_to_me's orange_1,
    21.5 deg at the spot where Fig. 1's second place released the can)."""
    return _top_down_reach(np.asarray(points, dtype=float).reshape(-1, 3), world)[0]


def _top_down_reach(points: np.ndarray, world: World) -> tuple[np.ndarray, np.ndarray]:
    """(n,) top_down_reach_excess of `points` (n, 3), and (n, 2) their horizontal offsets from the
    shoulder pan's axis [m]."""
    p_WPan = world.robot.X_WB.multiply(p_BShoulderPan_at_zero_lift + [0.0, 0.0, world.robot.torso_lift])
    radial = points[:, :2] - p_WPan[:2]
    wrist_above_shoulder = points[:, 2] + WRIST_TO_GRIPPER - (p_WPan[2] + SHOULDER_PAN_TO_LIFT[1])
    arm = np.hypot(np.linalg.norm(radial, axis=1) - SHOULDER_PAN_TO_LIFT[0], wrist_above_shoulder)
    return arm - SHOULDER_TO_WRIST, radial


def finger_room(obj: WorldObject, yaw: float, world: World) -> bool:
    """Whether the open fingers of a top-down grasp of `obj` at `yaw` (of the closing axis y_G, in
    the world's xy plane) have FINGER_ROOM from every other object that reaches higher than
    FINGER_ROOM below their tips at the grasp (grasp_position): the exact horizontal distance
    between each finger's footprint (the finger boxes, models/fetch/KINEMATICS.md) and each
    object's footprint."""
    p = grasp_position(obj)
    tips = p[2] - GRIPPER_FINGERTIP_REACH
    across = np.array([np.cos(yaw), np.sin(yaw)])
    along = np.array([-np.sin(yaw), np.cos(yaw)])
    half = np.array([0.5 * FINGER_THICKNESS, FINGER_HALF_WIDTH])
    middle = 0.5 * finger_pad_gap(OPEN_FINGER_POSITION) + half[0]
    others = [o for o in world.objects if o.name != obj.name and o.top_z > tips - FINGER_ROOM]
    for side in (-1.0, 1.0):
        centre = p[:2] + side * middle * across
        if any(_rectangle_to_box_distance(centre, np.array([across, along]), half, o) < FINGER_ROOM for o in others):
            return False
    return True


def _rectangle_to_box_distance(centre: np.ndarray, axes: np.ndarray, half: np.ndarray, box: WorldObject) -> float:
    """Horizontal distance [m] between a rectangle (`centre`, unit `axes` as rows, `half` its half
    sides) and `box`'s footprint; 0 if they overlap. Two disjoint convex polygons are nearest at a
    corner of one of them; they overlap when no side's normal separates them."""
    signs = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 1.0]])
    box_axes = box.X_WO.rotation().matrix()[:2, :2].T
    box_half = 0.5 * np.asarray(box.size[:2], dtype=float)
    corners = centre + (signs * half) @ axes
    box_corners = box.position[:2] + (signs * box_half) @ box_axes
    separated = False
    for axis in (*axes, *box_axes):
        a, b = corners @ axis, box_corners @ axis
        separated |= a.max() < b.min() or b.max() < a.min()
    if not separated:
        return 0.0
    to_rectangle = np.linalg.norm(np.maximum(np.abs((box_corners - centre) @ axes.T) - half, 0.0), axis=1)
    return float(min(_xy_distances_to_box(corners, box).min(), to_rectangle.min()))


def gripper_goal_for(held: WorldObject, spot: np.ndarray, world: World) -> np.ndarray:
    """Where gripper_link's origin goes so that the held object's centre ends at `spot` [m]."""
    p_GO_W = held.position - world.robot.gripper_position
    if world.robot.holding != held.name or np.linalg.norm(p_GO_W) > 0.3:
        # Not attached yet (a queued place): it will be held at its grasp point.
        p_GO_W = held.position - grasp_position(held)
    else:
        # Placed upright: the grasp offset turns with the object, from its frame now to the
        # object standing on its base (its yaw kept). Held in a tilted pose (from the tucked
        # arm, say) the offset in the world differs from the one at the place (measured: a cup
        # held from tucked got a goal 3.8 cm too low, inside the plate, and no plan).
        R_WO = held.X_WO.rotation().matrix()
        yaw = np.arctan2(R_WO[1, 0], R_WO[0, 0]) if abs(R_WO[2, 0]) < 0.99 else 0.0
        R_upright = np.array([[np.cos(yaw), -np.sin(yaw), 0.0], [np.sin(yaw), np.cos(yaw), 0.0], [0.0, 0.0, 1.0]])
        p_GO_W = R_upright @ (R_WO.T @ p_GO_W)
    return np.asarray(spot, dtype=float) - p_GO_W


def release_height(placed: WorldObject, world: World) -> float:
    """How far [m] above its support's top the centre of `placed` is when it is released: its bottom
    PLACE_HEIGHT above the support, and the fingertips of a hand pointing down (at its grasp, see
    gripper_goal_for) at least FINGERTIP_RELEASE_CLEARANCE above it."""
    hand_above_centre = float(gripper_goal_for(placed, np.zeros(3), world)[2])
    fingertips = GRIPPER_FINGERTIP_REACH - hand_above_centre + FINGERTIP_RELEASE_CLEARANCE
    return max(0.5 * float(placed.size[2]) + PLACE_HEIGHT, fingertips)


def direction_vector(direction: str, perspective: str, world: World) -> np.ndarray:
    """Unit vector in the world for a spoken direction, from the robot's or the speaker's view."""
    if perspective == "speaker":
        R = world.X_WS.rotation().matrix()
    else:
        R = world.robot.X_WB.rotation().matrix()
    forward = _horizontal(R[:, 0])
    left = _horizontal(R[:, 1])
    to_speaker = _horizontal(world.speaker_position - world.robot.gripper_position)
    table = {
        "left": left,
        "right": -left,
        "forward": forward,
        "back": -forward,
        "backward": -forward,
        "up": np.array([0.0, 0.0, 1.0]),
        "down": np.array([0.0, 0.0, -1.0]),
        "toward_speaker": to_speaker,
        "away_from_speaker": -to_speaker,
        "toward_robot": -forward,  # "towards yourself": back to the robot's body, whatever the hand's side
        "away_from_robot": forward,
    }
    if direction not in table:
        raise MappingError(f"unknown direction {direction!r}; expected one of: {', '.join(table)}")
    return table[direction]


def along_line(start: np.ndarray, reference: WorldObject, relation: str, distance_m: float) -> np.ndarray:
    """Where a point at `start` goes when moved `distance_m` [m] "toward" / "away_from" `reference`
    on the horizontal line between them ("move it 15 cm towards the plate"); toward stops at the
    reference's side rather than go through it."""
    u = _horizontal(reference.position - start)
    if relation == "toward":
        gap = float(np.linalg.norm((reference.position - start)[:2])) - _extent_along(reference, u)
        return start + min(distance_m, max(gap, 0.0)) * u
    if relation == "away_from":
        return start - distance_m * u
    raise MappingError(f"cannot move something {relation!r} an object; expected toward or away_from")


def _horizontal(v: np.ndarray) -> np.ndarray:
    v = np.array([v[0], v[1], 0.0])
    n = np.linalg.norm(v)
    return v / n if n > 1e-9 else np.array([1.0, 0.0, 0.0])


def relative_spot(
    reference: WorldObject, relation: str, distance_m: float | None, perspective: str, world: World, placed: WorldObject
) -> np.ndarray:
    """A point next to `reference`: "20 cm to the left of the red block" [m].

    Without a metric distance, the spot is beside the reference with a gap of FOOTPRINT_MARGIN.
    """
    directions = {
        "left_of": "left",
        "right_of": "right",
        "in_front_of": "back",
        "behind": "forward",
    }
    if relation in directions:
        u = direction_vector(directions[relation], perspective, world)
    elif relation in ("near", "next_to", "beside"):
        u = _horizontal(world.robot.gripper_position - reference.position)
    elif relation == "away_from":
        u = _horizontal(reference.position - world.robot.X_WB.translation())
        distance_m = distance_m or 0.25
    else:
        raise MappingError(f"cannot place something {relation!r} an object")
    if distance_m is None:
        distance_m = _extent_along(reference, u) + _extent_along(placed, u) + FOOTPRINT_MARGIN
    return reference.position + distance_m * u


def _extent_along(obj: WorldObject, u: np.ndarray) -> float:
    """Half the width of `obj`'s box along the horizontal direction u [m]."""
    R = obj.X_WO.rotation().matrix()
    return float(0.5 * np.sum(np.abs(R.T @ u) * obj.size))


def support_under(obj: WorldObject, world: World) -> WorldObject:
    """The object whose top face is right under `obj` (the table under a block)."""
    best = None
    bottom = float(np.min(obj.corners()[:, 2]))
    for other in world.objects:
        if other.name == obj.name or not _covers(other, obj.position[:2]):
            continue
        if other.top_z <= bottom + 0.02 and (best is None or other.top_z > best.top_z):
            best = other
    if best is None:
        raise MappingError(f"nothing is under {obj.name!r} to put things on")
    return best


def lowest_hand_height(p: np.ndarray, world: World) -> float:
    """The lowest height [m] gripper_link's origin may take over the horizontal point p: the
    fingertips (or the bottom of what the hand holds) stay GRASP_CLEARANCE above the surface under
    it."""
    reach = GRIPPER_FINGERTIP_REACH
    if world.robot.holding is not None:
        held = world.object(world.robot.holding)
        reach = max(reach, world.robot.gripper_position[2] - float(np.min(held.corners()[:, 2])))
    surface = support_top_under(np.array([p[0], p[1], np.inf]), world)
    return surface + reach + GRASP_CLEARANCE


def support_top_under(p: np.ndarray, world: World) -> float:
    """The highest top face [m] under the point p (of objects covering its x, y, at or below its
    height), not counting the object in the hand; 0 (the floor) if none."""
    tops = [
        o.top_z for o in world.objects if o.name != world.robot.holding and _covers(o, p[:2]) and o.top_z <= p[2] + 1e-9
    ]
    return max(tops, default=0.0)


def _covers(obj: WorldObject, xy, inset: float = 0.0) -> bool:
    p_O = obj.X_WO.inverse().multiply(np.array([xy[0], xy[1], obj.position[2]]))
    return bool(np.all(np.abs(p_O[:2]) <= 0.5 * np.asarray(obj.size[:2]) - inset))


def reachable(world: World, p: np.ndarray) -> bool:
    """Whether a table-top point is within the arm's comfortable top-down reach."""
    p_WShoulder = world.robot.X_WB.multiply(p_BShoulder_at_zero_lift + [0, 0, world.robot.torso_lift])
    horizontal = np.linalg.norm((p - p_WShoulder)[:2])
    forward = world.robot.X_WB.rotation().matrix()[:, 0] @ (p - p_WShoulder)
    return bool(REACH_MIN <= horizontal <= REACH_MAX and forward > 0.2)


def free_spot(
    support: WorldObject, placed: WorldObject, world: World, repulsion_sources, keep_away=(), avoid_spots=()
) -> np.ndarray:
    """A free, reachable point on `support`'s top face for `placed`'s centre [m].

    Reachable: REACH_MIN to REACH_MAX in front of the shoulder, with the hand that holds `placed`
    (gripper_goal_for) within the reach of a top-down hand there (top_down_reach_excess), so the
    object is released upright (beyond, the hand and what it holds lean: Fig. 1's second place
    released the can 27 deg over at x = 0.9 m, where the least lean is 21.5 deg).
    Free: the placed object's footprint (plus FOOTPRINT_MARGIN, and at least HAND_CLEARANCE for
    the fingers) overlaps no other object standing on the support, and keeps REPULSION_KEEP_OUT from
    every repulsion source, spot to avoid (one whose plan failed) and kept-away object.
    Among the free spots, the one nearest to a comfortable point in front of the robot wins, with
    a bonus for room around it (a spot that hugs another object makes the hand pass close to it);
    ties break by grid order. When no free spot is within a top-down hand's reach, the one that
    needs the least lean wins, up to MAX_RELEASE_REACH_EXCESS beyond it.

    Raises:
        MappingError: no spot is free.
    """
    radius = 0.5 * float(np.hypot(placed.size[0], placed.size[1]))
    half = 0.5 * np.asarray(support.size[:2]) - radius - 0.01
    if np.any(half < 0):
        raise MappingError(f"{placed.name!r} does not fit on {support.name!r}")
    xs = np.arange(-half[0], half[0] + 1e-9, SPOT_GRID)
    ys = np.arange(-half[1], half[1] + 1e-9, SPOT_GRID)
    z = support.top_z + release_height(placed, world)
    others = [o for o in world.objects if o.name not in (support.name, placed.name)]
    avoid_points = [np.asarray(s, dtype=float) for s in np.asarray(repulsion_sources).reshape(-1, 3)]
    avoid_points += [np.asarray(s, dtype=float) for s in avoid_spots]
    avoid_boxes = [world.object(n) for n in keep_away if n != support.name]
    p_WShoulder = world.robot.X_WB.multiply(p_BShoulder_at_zero_lift + [0, 0, world.robot.torso_lift])
    preferred = p_WShoulder + PREFERRED_REACH * world.robot.X_WB.rotation().matrix()[:, 0]
    # Every grid point at once (x-major, the grid order), then the checks as masks.
    grid = np.array([[x, y, 0.0] for x in xs for y in ys]).reshape(-1, 3)
    points = support.X_WO.multiply(grid.T).T
    points[:, 2] = z
    to_shoulder = points - p_WShoulder
    horizontal = np.linalg.norm(to_shoulder[:, :2], axis=1)
    forward = to_shoulder @ world.robot.X_WB.rotation().matrix()[:, 0]
    free = (REACH_MIN <= horizontal) & (horizontal <= REACH_MAX) & (forward > 0.2)
    clearance = max(radius + FOOTPRINT_MARGIN, HAND_CLEARANCE)
    for o in others:
        if o.top_z > support.top_z - 0.01:
            free &= _xy_distances_to_box(points, o) >= clearance
    for source in avoid_points:
        free &= np.linalg.norm((points - source)[:, :2], axis=1) >= REPULSION_KEEP_OUT + radius
    for o in avoid_boxes:
        free &= _xy_distances_to_box(points, o) >= REPULSION_KEEP_OUT
    room = np.full(len(points), ROOM_CAP)
    for o in others:
        room = np.minimum(room, _xy_distances_to_box(points, o))
    scores = np.linalg.norm((points - preferred)[:, :2], axis=1) - ROOM_BONUS * room
    # ... and the hand that releases it there can point down (beyond, the held object leans with it);
    # if none can, the least lean up to MAX_RELEASE_REACH_EXCESS.
    excess = top_down_reach_excess(points + gripper_goal_for(placed, np.zeros(3), world), world)
    least = float(np.min(excess, where=free, initial=np.inf))
    free &= excess <= (0.0 if least <= 0.0 else min(MAX_RELEASE_REACH_EXCESS, least))
    best, best_score = None, np.inf
    for i in np.flatnonzero(free):  # the first of the best in grid order
        if scores[i] < best_score - 1e-12:
            best, best_score = points[i], scores[i]
    if best is None:
        raise MappingError(f"no free spot on {support.name!r} for {placed.name!r} within reach")
    return best


FIT_MARGIN = 0.01
"""An object put in a container keeps at least this much room to its walls all round [m]."""


def container_spot(container: WorldObject, placed: WorldObject, world: World) -> np.ndarray:
    """Where `placed`'s centre goes to rest inside an open `container` [m]: centred over its floor,
    released at release_height above the floor (it drops onto it).

    It fits when its footprint at any yaw (a circle of its box's horizontal diagonal) with FIT_MARGIN
    all round lies within the container's inside (for a bowl, the circle its walls are drawn on); it
    may stand taller than the rim.

    Raises:
        MappingError: `container` is not a container, `placed` does not fit in it, or it is out of
            the arm's reach.
    """
    if not container.is_container:
        raise MappingError(
            f"cannot put something in {container.name!r}: it is not an open container (its shape is "
            f"{container.shape}; a scenario entry with `shape: container` makes it one)"
        )
    inner = container.inner_size
    across = float(np.hypot(placed.size[0], placed.size[1]))
    if across + 2 * FIT_MARGIN > float(min(inner[:2])):
        raise MappingError(
            f"{placed.name!r} ({across * 100:.1f} cm across) does not fit in {container.name!r} (inside "
            f"{inner[0] * 100:.1f} x {inner[1] * 100:.1f} cm, {FIT_MARGIN * 100:.0f} cm kept to its walls)"
        )
    spot = container.position.copy()
    spot[2] = container.floor_top_z + release_height(placed, world)
    if not reachable(world, spot):
        raise MappingError(f"{container.name!r} is out of the arm's reach: cannot put {placed.name!r} in it")
    return spot


def _xy_distances_to_box(points: np.ndarray, box: WorldObject) -> np.ndarray:
    """(n,) horizontal distance [m] of each of `points` (n, 3) from `box`'s footprint (0 over it)."""
    p_O = (points[:, :2] - box.position[:2]) @ box.X_WO.rotation().matrix()[:2, :2]
    excess = np.maximum(np.abs(p_O) - 0.5 * np.asarray(box.size[:2]), 0.0)
    return np.linalg.norm(excess, axis=1)


def _xy_distance_to_box(p: np.ndarray, box: WorldObject) -> float:
    p_O = box.X_WO.inverse().multiply(np.array([p[0], p[1], box.position[2]]))
    excess = np.maximum(np.abs(p_O[:2]) - 0.5 * np.asarray(box.size[:2]), 0.0)
    return float(np.linalg.norm(excess))
