"""Dynamic Constraint Mapping (the paper's Sec. IV): groundings + task so far -> cost parameters H.

The grounding graph says what a sentence means in the scene (pick up *this*, put it *there*, *not*
there, *slowly*, ...) and the latent model proposes the weights of the cost terms. This module keeps
the task state that commands compose into (the current goal, what is held, the tasks queued after
it, the repulsion sources and the attributes in force) and turns it into the concrete CostParameters
the optimiser gets: target positions on the objects' surfaces, repulsion sources where the robot
must not go, the up-vector and speed terms.

Everything here is pure: `apply_instructions(state, instructions, world)` and
`advance_task(state, world)` return new, immutable TaskStates. The ConstraintMapper LeafSystem
(dgg_drake/systems/constraint_mapper.py) is the thin shell that calls them.

Grasping is kinematic (SceneObjects): the gripper's origin is brought to the object's grasp point,
from above (the gripper's x axis pointing down), and on arrival the object is attached to the
gripper; placing brings the held object's bottom just above a free spot of the support's top face
and releases it there.

Frames: W world, B the robot's base_link (+x forward, +y the robot's left), S the speaker (+x the
direction they face, +y their left), G gripper_link, O an object's box centre.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RotationMatrix

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.fetch import GRIPPER_FINGERTIP_REACH, GRIPPER_PALM_OFFSET
from dgg_drake.world import World, WorldObject

# --- constants of the mapping (SI units) ------------------------------------------------------

ARRIVAL_DISTANCE = 0.02  # the gripper has arrived within this of its goal [m] ...
ARRIVAL_SPEED = 0.03  # ... moving slower than this [m/s]
GRASP_CLEARANCE = 0.02  # fingertips stay this far above the support when grasping [m]
PALM_CLEARANCE = 0.006  # the palm stays this far above a grasped object's top [m]
GRASP_ORIENTATION_WEIGHT = 10.0  # aligns the fingers with the grasped box's faces
PLACE_HEIGHT = 0.006  # a placed object is released with its bottom this far above the support [m]
FOOTPRINT_MARGIN = 0.03  # free spots keep this much room around other objects [m]
HAND_CLEARANCE = 0.09  # ... and this much from the spot's centre, for the open fingers [m]
THERE_RADIUS = 0.15  # objects this close to a rejected spot are what "there" meant [m]
REPULSION_KEEP_OUT = 0.15  # a new goal keeps this far from every repulsion source [m]
DEFAULT_MOVE_DISTANCE = 0.10  # "move left" [m]
RETREAT_HEIGHT = 0.08
"""After a grasp or a release the hand rises this much [m]: enough for the fingertips (2 cm over
the support at a grasp) to clear a 5 cm object, and a held object the support, by the planner's
1.5 cm margin (at 6 cm they ended 1.4 cm and 0.3 cm away, and the goal IK took ~100 ms)."""
MAX_SPOT_RETRIES = 3  # a place whose plan fails tries this many other spots
MAX_PLAN_RETRIES = 2  # a pick whose plan fails pauses and tries again this many times
SPOT_GRID = 0.025  # spacing of candidate spots on a support [m]
# The arm reaches a table-top point comfortably when it is this far (horizontally) from the
# shoulder_lift joint; the numbers bracket the Fetch's reach with a top-down gripper.
REACH_MIN, REACH_MAX = 0.35, 0.82
# shoulder_lift_joint's origin in base_link at torso_lift = 0 (sum of the torso, shoulder_pan and
# shoulder_lift joint origins in shared/reference/fetch_kinematics.md) [m].
p_BShoulder_at_zero_lift = np.array([-0.086875 + 0.119525 + 0.117, 0.0, 0.37743 + 0.34858 + 0.06])
PREFERRED_REACH = 0.55  # placing prefers spots this far in front of the shoulder [m] ...
ROOM_BONUS = 0.5  # ... and with room around them: each metre of clearance (up to ROOM_CAP) is
ROOM_CAP = 0.2  # worth this many metres of distance from the preferred point

SPEED_OF = {"slow": 0.07, "normal": 0.25, "fast": 0.4}  # end-effector speeds [m/s]
SPEED_ZONE_RADIUS = 0.45  # "slowly when close to the person": zone radius around them [m]

DEFAULT_WEIGHTS = CostParameters(
    collision_weight=3.0,
    smoothness_weight=1.0,
    position_weight=10.0,
    upvector_weight=30.0,
)
"""Weights used when the grounding proposes none (the paper's appendix: collision 1-3,
smoothness 1-3, position 10, orientation/up-vector 30-100, repulsion 3 with constant 10)."""

REPULSION_WEIGHT, REPULSION_CONSTANT = 30.0, 10.0
UPRIGHT_WEIGHT = 100.0


# --- what a sentence asks for ------------------------------------------------------------------


@dataclass(frozen=True)
class Instruction:
    """One clause of a command, as the mapper needs it.

    Attributes:
        kind: "pick" (pick up / grab / a bare description), "place" (put, place, move X on Y),
            "move" (move the hand in a direction), "stop", or "modify" (only attributes: "slowly",
            "keep it upright").
        negated: "don't ...".
        object: The object picked or placed (a scene name), or None ("it" is resolved by the
            grounding to the held object).
        alternatives: Other objects that fit the description, best first (for "don't pick up that
            one").
        reference: The landmark of a place ("on the book", "left of the red block"), or None.
        relation: "on", "left_of", "right_of", "in_front_of", "behind", "near", "next_to",
            "away_from", "there", ... or None.
        direction: For "move": "left", "right", "up", "down", "forward", "back", "toward_speaker",
            "away_from_speaker"; None otherwise.
        perspective: "robot" or "speaker": whose left and right.
        distance_m: A metric distance from the command ("20 cm to the left"), or None.
        speed: "slow", "fast" or None; speed_zone: an object to slow down near, or None.
        orientation: "upright" or None.
        avoid: Objects to keep away from ("don't put it on the book").
        weights: The cost weights the latent model proposes (its positions are not used here).
    """

    kind: str
    negated: bool = False
    object: str | None = None
    alternatives: tuple[str, ...] = ()
    reference: str | None = None
    relation: str | None = None
    direction: str | None = None
    perspective: str = "robot"
    distance_m: float | None = None
    speed: str | None = None
    speed_zone: str | None = None
    orientation: str | None = None
    avoid: tuple[str, ...] = ()
    weights: CostParameters | None = None


AMOUNT_DISTANCE = {"little": 0.05, "lot": 0.20}  # "a little" / "a lot" to the left [m]
def instructions_from_grounding(result) -> list[Instruction] | None:
    """The Instructions of a grounding result (dgg_drake.grounding.dgg.GroundingResult), one per
    clause, or None if the command was not understood (then nothing changes).

    Whether a command fits the scene is the grounding's call ("put the cup on the table" with no
    cup, or a calibrated probability below one half, is `understood: false`); the raw product of
    a clause's factor probabilities is not a confidence and is not read here."""
    if result is None or not result.understood or not result.clauses:
        return None
    instructions = []
    for clause in result.clauses:
        if not clause.understood:
            return None
        instructions.append(_instruction_of_clause(clause))
    return instructions


def _instruction_of_clause(c) -> Instruction:
    distance = c.distance_m
    if distance is None and c.amount is not None:
        distance = AMOUNT_DISTANCE.get(c.amount)
    command = c.command
    if command == "pick_up":
        kind = "pick"
    elif command in ("place", "release"):
        kind = "place"
    elif command == "stop":
        kind = "stop"
    elif command == "move":
        if c.speed is not None and c.object is None and c.direction is None:
            # "move slowly (when you get close to the person)": an attribute, and maybe its zone.
            kind = "modify"
        elif c.direction is not None:
            kind = "move"  # "move left", "move a little to the right"
        elif c.reference is not None:
            kind = "place"  # "move the can on the table"
        elif c.object is not None:
            kind = "pick"
        else:
            kind = "modify"  # "move slowly"
    else:  # "keep" ("keep it upright") and anything else that only sets attributes
        kind = "modify"
    reference = c.reference if c.reference not in ("robot", "speaker") else None
    speed_zone = c.speed_zone
    if kind == "modify" and speed_zone is None and c.speed is not None and c.relation in ("at", "near", "next_to", "toward"):
        speed_zone = reference
    return Instruction(
        kind=kind,
        negated=bool(c.negated),
        object=c.object,
        alternatives=tuple(name for name, _ in c.alternatives),
        reference=reference,
        relation=c.relation,
        direction=c.direction,
        perspective=c.perspective or "robot",
        distance_m=distance,
        speed=c.speed,
        speed_zone=speed_zone,
        orientation=c.orientation,
        avoid=tuple(c.avoid),
        weights=c.cost_parameters,
    )


# --- the task state -------------------------------------------------------------------------


@dataclass(frozen=True)
class Task:
    """One thing to do.

    Attributes:
        kind: "pick", "place", "move", "stop" or "retreat" (the hand rising after a grasp or a
            release).
        object: pick: what to grasp; place: what is placed (the held object).
        support: place: what it is put on.
        goal: (3,) where gripper_link's origin must go [m], world frame.
        spot: place: (3,) where the placed object's centre goes [m].
    """

    kind: str
    object: str | None = None
    support: str | None = None
    goal: np.ndarray | None = None
    spot: np.ndarray | None = None


@dataclass(frozen=True)
class TaskState:
    """Everything earlier commands set, which later ones modify.

    Attributes:
        sequence: Increases with every change of the cost parameters.
        current: The task being executed, or None (idle).
        queue: Tasks to start after the current one (e.g. the place after a pick).
        suspended: A task interrupted by a "move" or "stop", resumed after a move.
        candidates: For a pick: objects that fit the description, best first.
        rejected: Objects the person said not to pick.
        repulsion_sources: (k, 3) places the end effector must keep away from [m].
        keep_away: Objects not to put anything on or go near.
        speed: "slow", "normal" or "fast"; speed_zone: object to slow down near (or None).
        upright: Keep the held object upright.
        weights: Cost weights in force (from the latest understood command).
        parameters: The cost parameters the planner has now (None: hold still).
        grasp_sequence, holding: What the gripper should hold (SceneObjects' grasp command).
        done: Number of tasks completed; last_event: a short description of the latest change.
        failed_spots: Place spots whose plans failed (not tried again).
        plan_retries: How often the current pick has paused to try again after a failed plan.
    """

    sequence: int = 0
    current: Task | None = None
    queue: tuple[Task, ...] = ()
    suspended: Task | None = None
    candidates: tuple[str, ...] = ()
    rejected: tuple[str, ...] = ()
    repulsion_sources: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    keep_away: tuple[str, ...] = ()
    speed: str = "normal"
    speed_zone: str | None = None
    upright: bool = False
    weights: CostParameters = DEFAULT_WEIGHTS
    parameters: CostParameters | None = None
    grasp_sequence: int = 0
    holding: str | None = None
    done: int = 0
    last_event: str = ""
    failed_spots: tuple = ()
    plan_retries: int = 0

    @staticmethod
    def initial(world: World) -> TaskState:
        return TaskState(holding=world.robot.holding)


class MappingError(ValueError):
    """A command that is understood but cannot be carried out here (nothing to pick, no free spot)."""


# --- applying a command ------------------------------------------------------------------------


def apply_instructions(state: TaskState, instructions, world: World) -> TaskState:
    """The task state after a command's clauses, in order.

    Raises:
        MappingError: A clause cannot be carried out (the state is then unchanged: the caller
            reports it and the motion goes on as it was).
    """
    new = state
    for instruction in instructions:
        new = _apply(new, instruction, world)
    if new is state:
        return state
    return _with_parameters(dataclasses.replace(new, plan_retries=0), world)


def _apply(state: TaskState, ins: Instruction, world: World) -> TaskState:
    state = _apply_attributes(state, ins)
    if ins.kind == "modify":
        return dataclasses.replace(state, last_event="attributes changed")
    if ins.kind == "stop":
        return _stop(state, world, negated=ins.negated)
    if ins.kind == "move":
        return _move(state, ins, world)
    if ins.kind == "pick":
        return _unpick(state, ins, world) if ins.negated else _pick(state, ins, world)
    if ins.kind == "place":
        return _unplace(state, ins, world) if ins.negated else _place(state, ins, world)
    raise MappingError(f"unknown instruction kind {ins.kind!r}")


def _apply_attributes(state: TaskState, ins: Instruction) -> TaskState:
    changes = {}
    if ins.weights is not None:
        changes["weights"] = ins.weights
    if ins.speed is not None:
        changes["speed"] = "normal" if ins.negated and ins.kind == "modify" else ins.speed
        changes["speed_zone"] = ins.speed_zone
    if ins.orientation == "upright":
        changes["upright"] = not (ins.negated and ins.kind == "modify")
    if ins.avoid:
        changes["keep_away"] = tuple(dict.fromkeys(state.keep_away + tuple(ins.avoid)))
    return dataclasses.replace(state, **changes) if changes else state


def _stop(state: TaskState, world: World, negated: bool) -> TaskState:
    if negated:  # "don't stop": go on with what was interrupted
        if state.suspended is None:
            return state
        return dataclasses.replace(state, current=state.suspended, suspended=None, last_event="resumed")
    p = world.robot.gripper_position
    v = world.robot.V_WG[3:]
    # Come to rest a little ahead, as a person braking would, rather than snapping back.
    stop_at = p + 0.25 * v
    suspended = state.current if state.current is not None and state.current.kind != "stop" else state.suspended
    return dataclasses.replace(
        state, current=Task("stop", goal=stop_at), suspended=suspended, last_event="stopping"
    )


def _move(state: TaskState, ins: Instruction, world: World) -> TaskState:
    if ins.direction is None:
        raise MappingError("a move needs a direction (left, right, up, down, forward, back)")
    distance = ins.distance_m if ins.distance_m is not None else DEFAULT_MOVE_DISTANCE
    direction = direction_vector(ins.direction, ins.perspective, world)
    if ins.negated:  # "don't move left": go the other way a little
        direction = -direction
    goal = world.robot.gripper_position + distance * direction
    goal[2] = max(goal[2], lowest_hand_height(goal, world))  # "move down" stops above the table
    suspended = state.current if state.current is not None and state.current.kind not in ("move", "stop") else state.suspended
    return dataclasses.replace(
        state, current=Task("move", goal=goal), suspended=suspended,
        last_event=f"moving {ins.direction} {distance:.2f} m",
    )


def _pick(state: TaskState, ins: Instruction, world: World) -> TaskState:
    if ins.object is None:
        raise MappingError("nothing to pick up: the command names no object of the scene")
    obj = world.object(ins.object)
    if obj.category in ("table", "person"):
        raise MappingError(f"cannot pick up {obj.name!r}: a {obj.category} is not graspable")
    if world.robot.holding == obj.name:
        return dataclasses.replace(state, last_event=f"already holding {obj.name}")
    candidates = tuple(dict.fromkeys((obj.name, *ins.alternatives)))
    task = Task("pick", object=obj.name, goal=grasp_position(obj))
    return dataclasses.replace(
        state, current=task, queue=(), suspended=None, candidates=candidates,
        last_event=f"picking up {obj.name}",
    )


def _unpick(state: TaskState, ins: Instruction, world: World) -> TaskState:
    """ "don't pick up that one": reject the current target and take the next candidate."""
    current = state.current if state.current is not None and state.current.kind == "pick" else None
    target = ins.object if ins.object is not None and current is None else None
    if current is not None:
        target = current.object
    if target is None:
        raise MappingError("there is no pick to cancel")
    rejected = tuple(dict.fromkeys(state.rejected + (target,)))
    remaining = [c for c in state.candidates if c not in rejected]
    if not remaining:  # fall back on objects like the rejected one
        like = world.object(target)
        remaining = [
            o.name for o in sorted(world.objects, key=lambda o: np.linalg.norm(o.position - like.position))
            if o.name not in rejected and o.color == like.color and o.category not in ("table", "person")
        ]
    if not remaining:
        return dataclasses.replace(
            state, current=Task("stop", goal=world.robot.gripper_position.copy()), queue=(),
            rejected=rejected, last_event=f"not picking {target}; no other candidate, stopping",
        )
    new_target = world.object(remaining[0])
    return dataclasses.replace(
        state, current=Task("pick", object=new_target.name, goal=grasp_position(new_target)),
        rejected=rejected, last_event=f"not picking {target}; picking {new_target.name} instead",
    )


def _place(state: TaskState, ins: Instruction, world: World) -> TaskState:
    held = world.robot.holding
    placed = ins.object if ins.object is not None else held
    if placed is None:
        raise MappingError("nothing to put down: the robot holds nothing and no object is named")
    if placed != held:
        # "put the cup on the plate" while not holding it: pick it first.
        obj = world.object(placed)
        pick = Task("pick", object=placed, goal=grasp_position(obj))
        place = Task("place", object=placed, support=_support_of(ins, world))
        return dataclasses.replace(
            state, current=pick, queue=(place,), suspended=None,
            candidates=(placed,), last_event=f"picking up {placed} to place it",
        )
    task = _place_task(state, ins, world, placed)
    return dataclasses.replace(state, current=task, suspended=None, last_event=f"placing {placed} on {task.support}")


def _support_of(ins: Instruction, world: World) -> str:
    if ins.reference is not None and ins.relation in (None, "on", "onto", "in", "into", "there"):
        return ins.reference
    if ins.reference is not None:  # "left of the red block": on whatever the block stands on
        return support_under(world.object(ins.reference), world).name
    tables = [o for o in world.objects if o.category == "table"]
    if not tables:
        raise MappingError("no place named and no table in the scene")
    return tables[0].name


def _place_task(state: TaskState, ins: Instruction, world: World, placed: str) -> Task:
    obj = world.object(placed)
    support = world.object(_support_of(ins, world))
    if ins.reference is not None and ins.relation not in (None, "on", "onto", "in", "into", "there"):
        reference = world.object(ins.reference)
        spot = relative_spot(reference, ins.relation, ins.distance_m, ins.perspective, world, obj)
        spot = np.array([spot[0], spot[1], support.top_z + 0.5 * obj.size[2] + PLACE_HEIGHT])
    else:
        spot = free_spot(support, obj, world, state.repulsion_sources, state.keep_away)
    return Task("place", object=placed, support=support.name, goal=gripper_goal_for(obj, spot, world), spot=spot)


def _unplace(state: TaskState, ins: Instruction, world: World) -> TaskState:
    """ "don't put it there" / "don't put it on the laptop": repel from there and choose again."""
    sources = list(state.repulsion_sources)
    keep_away = state.keep_away
    named = ins.reference if ins.relation not in (None, "there") else None
    if named is not None:
        sources.append(world.object(named).position)
        keep_away = tuple(dict.fromkeys(keep_away + (named,)))
    elif state.current is not None and state.current.kind == "place" and state.current.spot is not None:
        sources.append(state.current.spot)
        keep_away = _objects_near(state.current, world, keep_away)
    elif state.suspended is not None and state.suspended.kind == "place" and state.suspended.spot is not None:
        sources.append(state.suspended.spot)
        keep_away = _objects_near(state.suspended, world, keep_away)
    else:
        # Nothing was being placed: "there" is under the hand.
        p = world.robot.gripper_position
        sources.append(np.array([p[0], p[1], support_top_under(p, world)]))
    state = dataclasses.replace(state, repulsion_sources=np.array(sources).reshape(-1, 3), keep_away=keep_away)
    target = state.current if state.current is not None and state.current.kind == "place" else state.suspended
    queued = [t for t in state.queue if t.kind == "place"]
    if target is None or target.kind != "place":
        if queued:  # the place comes later: it will choose its spot with the new sources
            return dataclasses.replace(state, last_event="will not put it there")
        if world.robot.holding is None:
            return dataclasses.replace(state, last_event="will keep away from there")
        target = Task("place", object=world.robot.holding, support=_support_of(Instruction("place"), world))
    held = world.object(target.object)
    support = world.object(target.support)
    spot = free_spot(support, held, world, state.repulsion_sources, state.keep_away)
    task = Task("place", object=target.object, support=support.name, goal=gripper_goal_for(held, spot, world), spot=spot)
    return dataclasses.replace(state, current=task, suspended=None, last_event=f"not there: placing at {np.round(spot, 3).tolist()}")


def _objects_near(task: Task, world: World, keep_away: tuple[str, ...]) -> tuple[str, ...]:
    """`keep_away` plus the objects within THERE_RADIUS of a rejected spot: "there" is the place
    and what lies at it (the laptop the cube was about to land next to)."""
    near = [
        o.name for o in world.objects
        if o.name not in (task.object, task.support) and o.category != "table"
        and _xy_distance_to_box(task.spot, o) < THERE_RADIUS
    ]
    return tuple(dict.fromkeys(keep_away + tuple(near)))


# --- progress of the task ------------------------------------------------------------------------


def advance_task(state: TaskState, world: World) -> TaskState:
    """Grasps, releases and moves on to the next task when the gripper has arrived at its goal.

    Returns `state` itself when nothing changes.
    """
    task = state.current
    if task is None or task.goal is None:
        return state
    if task.kind == "place" and world.robot.holding != task.object:
        return state  # waiting for the grasp to take effect
    p = world.robot.gripper_position
    speed = float(np.linalg.norm(world.robot.V_WG[3:]))
    if np.linalg.norm(p - task.goal) > ARRIVAL_DISTANCE or speed > ARRIVAL_SPEED:
        return state
    if task.kind == "stop":
        return state  # stays stopped until the next command
    changes = dict(current=None, done=state.done + 1)
    retreat = None if state.queue else Task("retreat", goal=p + [0.0, 0.0, RETREAT_HEIGHT])
    if task.kind == "pick":
        changes.update(holding=task.object, grasp_sequence=state.grasp_sequence + 1,
                       last_event=f"grasped {task.object}", current=retreat)
    elif task.kind == "place":
        changes.update(holding=None, grasp_sequence=state.grasp_sequence + 1,
                       last_event=f"released {task.object} on {task.support}", current=retreat,
                       failed_spots=())
    elif task.kind == "retreat":
        changes.update(done=state.done, last_event=state.last_event)
    else:
        changes.update(last_event="moved")
        if state.suspended is not None:  # a guiding move: go back to what was being done
            changes.update(current=state.suspended, suspended=None, done=state.done)
    new = dataclasses.replace(state, **changes)
    if new.current is None and new.queue:
        new = dataclasses.replace(new, current=None, queue=new.queue[1:])
        new = _start_queued(new, state.queue[0], world, just_grasped=changes.get("holding"))
    return _with_parameters(new, world)


def on_plan_failed(state: TaskState, world: World) -> TaskState:
    """The task state after the planner could not plan the current task.

    A move (or a retreat) is dropped and what it interrupted resumes; a place tries another free
    spot (at most MAX_SPOT_RETRIES); a pick pauses (brakes where it is, rather than carry on along
    the old plan, which may lead to an object the person just refused) and tries again from rest
    (at most MAX_PLAN_RETRIES); a stop stays as it is.
    """
    task = state.current
    if task is None:
        return state
    if task.kind in ("move", "retreat"):
        new = dataclasses.replace(state, current=state.suspended, suspended=None,
                                  last_event=f"could not {task.kind}; going on")
        return _with_parameters(new, world)
    if task.kind == "pick" and state.plan_retries < MAX_PLAN_RETRIES:
        pause = Task("move", goal=world.robot.gripper_position + 0.25 * world.robot.V_WG[3:])
        new = dataclasses.replace(
            state, current=pause, suspended=task, plan_retries=state.plan_retries + 1,
            last_event=f"could not plan the pick of {task.object} from here; pausing to try again",
        )
        return _with_parameters(new, world)
    if task.kind == "place" and task.spot is not None and len(state.failed_spots) < MAX_SPOT_RETRIES:
        failed = state.failed_spots + (task.spot,)
        held, support = world.object(task.object), world.object(task.support)
        try:
            spot = free_spot(support, held, world, state.repulsion_sources, state.keep_away, avoid_spots=failed)
        except MappingError:
            return dataclasses.replace(state, failed_spots=failed, last_event="no reachable free spot")
        retry = Task("place", object=task.object, support=task.support, goal=gripper_goal_for(held, spot, world), spot=spot)
        new = dataclasses.replace(state, current=retry, failed_spots=failed,
                                  last_event=f"could not reach that spot; placing at {np.round(spot, 3).tolist()}")
        return _with_parameters(new, world)
    return state


def _start_queued(state: TaskState, task: Task, world: World, just_grasped: str | None) -> TaskState:
    if task.kind != "place":
        return dataclasses.replace(state, current=task)
    # The held object was attached this instant: the world does not show it yet, so place from
    # the grasp that was just made (object centre under the gripper by its grasp offset).
    world = world.with_robot(dataclasses.replace(world.robot, holding=just_grasped or world.robot.holding))
    instruction = Instruction("place", object=task.object, reference=task.support, relation="on")
    return dataclasses.replace(state, current=_place_task(state, instruction, world, task.object))


# --- from the task to H ----------------------------------------------------------------------


def _with_parameters(state: TaskState, world: World) -> TaskState:
    parameters = cost_parameters_for(state, world)
    if parameters == state.parameters:
        return state
    return dataclasses.replace(state, parameters=parameters, sequence=state.sequence + 1)


def cost_parameters_for(state: TaskState, world: World) -> CostParameters | None:
    """The cost parameters H of the current task and the attributes in force (None: idle)."""
    task = state.current
    if task is None or task.goal is None:
        return None
    w = state.weights
    speed = SPEED_OF[state.speed]
    changes = dict(
        collision_weight=max(w.collision_weight, DEFAULT_WEIGHTS.collision_weight),
        smoothness_weight=w.smoothness_weight if w.smoothness_weight > 0 else DEFAULT_WEIGHTS.smoothness_weight,
        position_weight=w.position_weight if w.position_weight > 0 else DEFAULT_WEIGHTS.position_weight,
        target_position=task.goal,
        # Top-down grasps and places: the gripper's up axis (-x of gripper_link) points up.
        upvector_weight=max(w.upvector_weight, DEFAULT_WEIGHTS.upvector_weight, UPRIGHT_WEIGHT if state.upright else 0.0),
        target_upvector=np.array([0.0, 0.0, 1.0]),
        max_speed=speed,
        speed_weight=0.0,
        repulsion_weight=0.0,
        repulsion_constant=w.repulsion_constant if w.repulsion_weight > 0 else REPULSION_CONSTANT,
        repulsion_sources=np.zeros((0, 3)),
    )
    if state.speed_zone is not None:
        zone = world.object(state.speed_zone)
        changes.update(
            max_speed=SPEED_OF["slow"], speed_weight=max(w.speed_weight, 10.0),
            target_velocity=np.zeros(3), speed_zone_center=zone.position,
            speed_zone_radius=SPEED_ZONE_RADIUS + 0.5 * float(np.max(zone.size[:2])),
        )
    elif state.speed == "slow":
        changes.update(speed_weight=max(w.speed_weight, 10.0), target_velocity=np.zeros(3))
    if task.kind == "retreat" and state.holding is None:
        # Lifting off a just-released object: the hand keeps its orientation. Turning it now (to
        # point straight down) would sweep the fingers through the object (measured here: 3 cm
        # deep, and ~1-4 s of solving for the rise).
        changes.update(upvector_weight=0.0)
    if task.kind == "stop":
        changes.update(smoothness_weight=3.0 * changes["smoothness_weight"], upvector_weight=0.0 if not state.upright else UPRIGHT_WEIGHT)
    if task.kind == "pick":
        changes.update(
            orientation_weight=max(w.orientation_weight, GRASP_ORIENTATION_WEIGHT),
            target_orientation=grasp_orientation(world.object(task.object), world.robot.X_WG.rotation().matrix()),
        )
    sources = [s for s in state.repulsion_sources if np.linalg.norm(s - task.goal) > 1e-6]
    for name in state.keep_away:
        sources += repulsion_points(world.object(name))
    if sources:
        changes.update(
            repulsion_weight=max(w.repulsion_weight, REPULSION_WEIGHT),
            repulsion_sources=np.array(sources).reshape(-1, 3),
        )
    return CostParameters(**changes)


# --- geometry of goals --------------------------------------------------------------------------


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
    p[2] = max(p[2], bottom + GRIPPER_FINGERTIP_REACH + GRASP_CLEARANCE, obj.top_z - GRIPPER_PALM_OFFSET + PALM_CLEARANCE)
    return p


def grasp_orientation(obj: WorldObject, R_WG_now) -> np.ndarray:
    """Top-down gripper orientation (quaternion w, x, y, z) whose fingers close across one pair of
    `obj`'s vertical faces: the one of the four yaws nearest to the gripper's current yaw."""
    R_WO = obj.X_WO.rotation().matrix()
    yaw_object = float(np.arctan2(R_WO[1, 0], R_WO[0, 0]))
    y_now = np.asarray(R_WG_now)[:, 1]
    yaw_now = float(np.arctan2(y_now[1], y_now[0]))
    quarter = np.pi / 2
    yaw = yaw_object + quarter * round((yaw_now - yaw_object) / quarter)
    # x_G points down; y_G (the fingers' closing axis) lies along the chosen face normal.
    y_G = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    x_G = np.array([0.0, 0.0, -1.0])
    R = np.column_stack([x_G, y_G, np.cross(x_G, y_G)])
    q = RotationMatrix(R).ToQuaternion()
    return np.array([q.w(), q.x(), q.y(), q.z()])


def gripper_goal_for(held: WorldObject, spot: np.ndarray, world: World) -> np.ndarray:
    """Where gripper_link's origin goes so that the held object's centre ends at `spot` [m]."""
    p_GO_W = held.position - world.robot.gripper_position
    if world.robot.holding != held.name or np.linalg.norm(p_GO_W) > 0.3:
        # Not attached yet (a queued place): it will be held at its grasp point.
        p_GO_W = held.position - grasp_position(held)
    return np.asarray(spot, dtype=float) - p_GO_W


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
        "left": left, "right": -left, "forward": forward, "back": -forward, "backward": -forward,
        "up": np.array([0.0, 0.0, 1.0]), "down": np.array([0.0, 0.0, -1.0]),
        "toward_speaker": to_speaker, "away_from_speaker": -to_speaker,
    }
    if direction not in table:
        raise MappingError(f"unknown direction {direction!r}; expected one of: {', '.join(table)}")
    return table[direction]


def _horizontal(v: np.ndarray) -> np.ndarray:
    v = np.array([v[0], v[1], 0.0])
    n = np.linalg.norm(v)
    return v / n if n > 1e-9 else np.array([1.0, 0.0, 0.0])


def relative_spot(reference: WorldObject, relation: str, distance_m: float | None, perspective: str,
                  world: World, placed: WorldObject) -> np.ndarray:
    """A point next to `reference`: "20 cm to the left of the red block" [m].

    Without a metric distance, the spot is beside the reference with a gap of FOOTPRINT_MARGIN.
    """
    directions = {
        "left_of": "left", "right_of": "right", "in_front_of": "back", "behind": "forward",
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
    tops = [o.top_z for o in world.objects if _covers(o, p[:2]) and o.top_z <= p[2] + 1e-9]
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


def free_spot(support: WorldObject, placed: WorldObject, world: World, repulsion_sources,
              keep_away=(), avoid_spots=()) -> np.ndarray:
    """A free, reachable point on `support`'s top face for `placed`'s centre [m].

    Free: the placed object's footprint (plus FOOTPRINT_MARGIN, and at least HAND_CLEARANCE for
    the fingers) overlaps no other object standing on the support, and keeps REPULSION_KEEP_OUT from
    every repulsion source, spot to avoid (one whose plan failed) and kept-away object.
    Among the free spots, the one nearest to a comfortable point in front of the robot wins, with
    a bonus for room around it (a spot that hugs another object makes the hand pass close to it);
    ties break by grid order.

    Raises:
        MappingError: no spot is free.
    """
    radius = 0.5 * float(np.hypot(placed.size[0], placed.size[1]))
    half = 0.5 * np.asarray(support.size[:2]) - radius - 0.01
    if np.any(half < 0):
        raise MappingError(f"{placed.name!r} does not fit on {support.name!r}")
    xs = np.arange(-half[0], half[0] + 1e-9, SPOT_GRID)
    ys = np.arange(-half[1], half[1] + 1e-9, SPOT_GRID)
    z = support.top_z + 0.5 * placed.size[2] + PLACE_HEIGHT
    others = [o for o in world.objects if o.name not in (support.name, placed.name)]
    avoid_points = [np.asarray(s, dtype=float) for s in np.asarray(repulsion_sources).reshape(-1, 3)]
    avoid_points += [np.asarray(s, dtype=float) for s in avoid_spots]
    avoid_boxes = [world.object(n) for n in keep_away if n != support.name]
    p_WShoulder = world.robot.X_WB.multiply(p_BShoulder_at_zero_lift + [0, 0, world.robot.torso_lift])
    preferred = p_WShoulder + PREFERRED_REACH * world.robot.X_WB.rotation().matrix()[:, 0]
    best, best_score = None, np.inf
    for x in xs:
        for y in ys:
            p = support.X_WO.multiply(np.array([x, y, 0.0]))
            p[2] = z
            if not reachable(world, p):
                continue
            clearance = max(radius + FOOTPRINT_MARGIN, HAND_CLEARANCE)
            if any(_xy_distance_to_box(p, o) < clearance for o in others if o.top_z > support.top_z - 0.01):
                continue
            if any(np.linalg.norm((p - s)[:2]) < REPULSION_KEEP_OUT + radius for s in avoid_points):
                continue
            if any(_xy_distance_to_box(p, o) < REPULSION_KEEP_OUT for o in avoid_boxes):
                continue
            room = min([_xy_distance_to_box(p, o) for o in others] + [ROOM_CAP])
            score = np.linalg.norm((p - preferred)[:2]) - ROOM_BONUS * room
            if score < best_score - 1e-12:
                best, best_score = p, score
    if best is None:
        raise MappingError(f"no free spot on {support.name!r} for {placed.name!r} within reach")
    return best


def _xy_distance_to_box(p: np.ndarray, box: WorldObject) -> float:
    p_O = box.X_WO.inverse().multiply(np.array([p[0], p[1], box.position[2]]))
    excess = np.maximum(np.abs(p_O[:2]) - 0.5 * np.asarray(box.size[:2]), 0.0)
    return float(np.linalg.norm(excess))
