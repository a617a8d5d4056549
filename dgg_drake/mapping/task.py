"""The task state that commands compose into, and how it changes: a command applied
(apply_instructions), the gripper arriving (advance_task), a plan failing (on_plan_failed), a grasp
closing on nothing (on_grasp_failed).
Every function returns a new, immutable TaskState."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.mapping.goals import (
    MAX_GRASP_WIDTH,
    MappingError,
    _xy_distance_to_box,
    along_line,
    container_spot,
    direction_vector,
    free_spot,
    grasp_position,
    gripper_goal_for,
    lowest_hand_height,
    relative_spot,
    release_height,
    support_top_under,
    support_under,
)
from dgg_drake.mapping.instructions import Instruction
from dgg_drake.mapping.task_costs import DEFAULT_WEIGHTS, cost_parameters_for
from dgg_drake.vocabulary import SUPPORT_CATEGORIES
from dgg_drake.world import World

ARRIVAL_DISTANCE = 0.02  # the gripper has arrived within this of its goal [m] ...
ARRIVAL_SPEED = 0.03  # ... moving slower than this [m/s]
STOP_LOOKAHEAD = 0.25  # "stop": the hand comes to rest at its position + this [s] x its velocity
THERE_RADIUS = 0.15  # objects this close to a rejected spot are what "there" meant [m]
DEFAULT_MOVE_DISTANCE = 0.10  # "move left" [m]
RETREAT_HEIGHT = 0.08
"""After a grasp or a release the hand rises this much [m]: enough for the fingertips to clear a
5 cm object, and a held object its support, by the planner's margin (docs/design.md, Mapping)."""
MAX_SPOT_RETRIES = 3  # a place whose plan fails tries this many other spots
MAX_PLAN_RETRIES = 2  # a pick whose plan fails pauses and tries again this many times
MAX_GRASP_RETRIES = 2  # a grasp that closes on nothing is tried again this many times


@dataclass(frozen=True)
class Task:
    """One thing to do.

    Attributes:
        kind: "pick", "place", "move", "stop" or "retreat" (the hand rising after a grasp or a
            release).
        object: pick: what to grasp; place: what is placed (the held object); retreat: the object
            whose grasp failed, when rising off it (on_grasp_failed), else None.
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
        grasp_retries: How often the current pick has been tried again after its grasp failed.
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
    grasp_retries: int = 0

    @staticmethod
    def initial(world: World) -> TaskState:
        return TaskState(holding=world.robot.holding)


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
    return _with_parameters(dataclasses.replace(new, plan_retries=0, grasp_retries=0), world)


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
    stop_at = p + STOP_LOOKAHEAD * v
    suspended = state.current if state.current is not None and state.current.kind != "stop" else state.suspended
    return dataclasses.replace(state, current=Task("stop", goal=stop_at), suspended=suspended, last_event="stopping")


def _move(state: TaskState, ins: Instruction, world: World) -> TaskState:
    distance = ins.distance_m if ins.distance_m is not None else DEFAULT_MOVE_DISTANCE
    if ins.direction is None and ins.reference is not None and ins.relation in ("toward", "away_from"):
        if ins.object is not None and ins.object != world.robot.holding:
            return _move_object_along(state, ins, world, distance)
        goal = along_line(world.robot.gripper_position, world.object(ins.reference), ins.relation, distance)
        return _move_to(state, goal, world, f"moving {ins.relation} {ins.reference}")
    if ins.direction is None:
        raise MappingError("a move needs a direction (left, right, up, down, forward, back)")
    direction = direction_vector(ins.direction, ins.perspective, world)
    if ins.negated:  # "don't move left": go the other way a little
        direction = -direction
    return _move_to(state, world.robot.gripper_position + distance * direction, world, f"moving {ins.direction}")


def _move_object_along(state: TaskState, ins: Instruction, world: World, distance: float) -> TaskState:
    """ "move the bowl away from the person" while not holding the bowl: pick it up, then put it
    down `distance` [m] further along the line from the person through it."""
    obj = world.object(ins.object)
    reason = why_not_graspable(obj)
    if reason is not None:
        raise MappingError(f"cannot move {obj.name!r}: {reason}")
    support = support_under(obj, world)
    spot = along_line(obj.position, world.object(ins.reference), ins.relation, distance)
    spot = np.array([spot[0], spot[1], support.top_z + release_height(obj, world)])
    return dataclasses.replace(
        state,
        current=Task("pick", object=obj.name, goal=grasp_position(obj)),
        queue=(Task("place", object=obj.name, support=support.name, spot=spot),),
        suspended=None,
        candidates=(obj.name,),
        last_event=f"picking up {obj.name} to move it {ins.relation} {ins.reference}",
    )


def _move_to(state: TaskState, goal: np.ndarray, world: World, event: str) -> TaskState:
    distance = float(np.linalg.norm(goal - world.robot.gripper_position))
    goal[2] = max(goal[2], lowest_hand_height(goal, world))  # "move down" stops above the table
    suspended = (
        state.current if state.current is not None and state.current.kind not in ("move", "stop") else state.suspended
    )
    return dataclasses.replace(
        state,
        current=Task("move", goal=goal),
        suspended=suspended,
        last_event=f"{event} {distance:.2f} m",
    )


def _pick(state: TaskState, ins: Instruction, world: World) -> TaskState:
    if ins.object is None:
        raise MappingError("nothing to pick up: the command names no object of the scene")
    obj = world.object(ins.object)
    if world.robot.holding == obj.name:
        return dataclasses.replace(state, last_event=f"already holding {obj.name}")
    reason = why_not_graspable(obj)
    if reason is not None:
        raise MappingError(f"cannot pick up {obj.name!r}: {reason}")
    candidates = tuple(dict.fromkeys((obj.name, *ins.alternatives)))
    task = Task("pick", object=obj.name, goal=grasp_position(obj))
    return dataclasses.replace(
        state,
        current=task,
        queue=(),
        suspended=None,
        candidates=candidates,
        last_event=f"picking up {obj.name}",
    )


def why_not_graspable(obj) -> str | None:
    """Why the robot cannot pick `obj` up (a table or a person; wider than the open fingers take,
    MAX_GRASP_WIDTH, across its narrower side), or None if it can."""
    if obj.category in ("table", "person"):
        return f"a {obj.category} is not graspable"
    width = float(min(obj.size[0], obj.size[1]))
    if width > MAX_GRASP_WIDTH:
        return f"it is {width * 1000:.0f} mm across, wider than the open fingers take ({MAX_GRASP_WIDTH * 1000:.0f} mm)"
    return None


def _unpick(state: TaskState, ins: Instruction, world: World) -> TaskState:
    """ "don't pick up that one": reject the current target and take the next candidate."""
    current = state.current if state.current is not None and state.current.kind == "pick" else None
    target = ins.object if ins.object is not None and current is None else None
    if current is not None:
        target = current.object
    if target is None:
        raise MappingError("there is no pick to cancel")
    rejected = tuple(dict.fromkeys(state.rejected + (target,)))
    remaining = [c for c in state.candidates if c not in rejected and why_not_graspable(world.object(c)) is None]
    if not remaining:  # fall back on objects like the rejected one that the robot can pick up
        like = world.object(target)
        remaining = [
            o.name
            for o in sorted(world.objects, key=lambda o: np.linalg.norm(o.position - like.position))
            if o.name not in rejected and o.color == like.color and why_not_graspable(o) is None
        ]
    if not remaining:
        return dataclasses.replace(
            state,
            current=Task("stop", goal=world.robot.gripper_position.copy()),
            queue=(),
            rejected=rejected,
            last_event=f"not picking {target}; no other candidate, stopping",
        )
    new_target = world.object(remaining[0])
    return dataclasses.replace(
        state,
        current=Task("pick", object=new_target.name, goal=grasp_position(new_target)),
        rejected=rejected,
        last_event=f"not picking {target}; picking {new_target.name} instead",
    )


def _place(state: TaskState, ins: Instruction, world: World) -> TaskState:
    ins = _place_at(ins, world)
    held = world.robot.holding
    placed = ins.object if ins.object is not None else held
    if placed is None:
        raise MappingError("nothing to put down: the robot holds nothing and no object is named")
    if placed != held:
        # "put the cup on the plate" while not holding it: pick it first.
        obj = world.object(placed)
        pick = Task("pick", object=placed, goal=grasp_position(obj))
        place = Task("place", object=placed, support=_support_of(ins, world))
        if _into_container(ins, world.object(place.support)):
            container_spot(world.object(place.support), obj, world)  # refused now if it does not fit
        return dataclasses.replace(
            state,
            current=pick,
            queue=(place,),
            suspended=None,
            candidates=(placed,),
            last_event=f"picking up {placed} to place it",
        )
    task = _place_task(state, ins, world, placed)
    return dataclasses.replace(
        state, current=task, suspended=None, last_event=f"placing {placed} {_on_or_in(task, world)} {task.support}"
    )


def _on_or_in(task: Task, world: World) -> str:
    """ "in" for a place into an open container, else "on"."""
    return "in" if world.object(task.support).is_container else "on"


def _place_at(ins: Instruction, world: World) -> Instruction:
    """A place "at" an object ("bring it to the plate", "take it to the bowl") as a place on or in
    it when things go on or in it (vocabulary.SUPPORT_CATEGORIES), else next to it ("take it to the
    cup"): "at" names no side of its own to put the object on."""
    if ins.relation != "at" or ins.reference is None:
        return ins
    holds = world.object(ins.reference).category in SUPPORT_CATEGORIES
    return dataclasses.replace(ins, relation=None if holds else "next_to")


def _support_of(ins: Instruction, world: World) -> str:
    if ins.reference is not None and ins.relation in (None, "on", "onto", "in", "into", "there"):
        return ins.reference
    if ins.reference is not None:  # "left of the red block": on whatever the block stands on
        return support_under(world.object(ins.reference), world).name
    tables = [o for o in world.objects if o.category == "table"]
    if not tables:
        raise MappingError("no place named and no table in the scene")
    return tables[0].name


def _into_container(ins: Instruction, support) -> bool:
    """Whether a place goes into `support`: it is an open container ("on" the bowl too: its rim is
    no top face), or the command says "in" (container_spot refuses what is not a container)."""
    relative = ins.reference is not None and ins.relation not in (None, "on", "onto", "in", "into", "there")
    return not relative and (support.is_container or ins.relation in ("in", "into"))


def _place_task(state: TaskState, ins: Instruction, world: World, placed: str) -> Task:
    obj = world.object(placed)
    support = world.object(_support_of(ins, world))
    if ins.reference is not None and ins.relation not in (None, "on", "onto", "in", "into", "there"):
        reference = world.object(ins.reference)
        spot = relative_spot(reference, ins.relation, ins.distance_m, ins.perspective, world, obj)
        spot = np.array([spot[0], spot[1], support.top_z + release_height(obj, world)])
    elif _into_container(ins, support):
        spot = container_spot(support, obj, world)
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
    if support.is_container:  # not in the container: on what it stands on
        support = support_under(support, world)
    spot = free_spot(support, held, world, state.repulsion_sources, state.keep_away)
    task = Task(
        "place", object=target.object, support=support.name, goal=gripper_goal_for(held, spot, world), spot=spot
    )
    return dataclasses.replace(
        state, current=task, suspended=None, last_event=f"not there: placing at {np.round(spot, 3).tolist()}"
    )


def _objects_near(task: Task, world: World, keep_away: tuple[str, ...]) -> tuple[str, ...]:
    """`keep_away` plus the objects within THERE_RADIUS of a rejected spot: "there" is the place
    and what lies at it (the laptop the cube was about to land next to)."""
    near = [
        o.name
        for o in world.objects
        if o.name not in (task.object, task.support)
        and o.category != "table"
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
        changes.update(
            holding=task.object,
            grasp_sequence=state.grasp_sequence + 1,
            last_event=f"grasped {task.object}",
            current=retreat,
        )
    elif task.kind == "place":
        changes.update(
            holding=None,
            grasp_sequence=state.grasp_sequence + 1,
            last_event=f"released {task.object} {_on_or_in(task, world)} {task.support}",
            current=retreat,
            failed_spots=(),
        )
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

    A move (or a retreat) is dropped and what it interrupted resumes, except the hand rising off a
    grasp that failed, after which the robot holds still; a place tries another free
    spot (at most MAX_SPOT_RETRIES); a pick pauses (brakes where it is, rather than carry on along
    the old plan, which may lead to an object the person just refused) and tries again from rest
    (at most MAX_PLAN_RETRIES); a stop stays as it is.
    """
    task = state.current
    if task is None:
        return state
    if task.kind == "retreat" and task.object is not None:  # rising off a grasp that failed
        new = dataclasses.replace(
            state,
            current=None,
            queue=(),
            last_event=f"could not grasp {task.object}, nor rise away from it; holding still",
        )
        return _with_parameters(new, world)
    if task.kind in ("move", "retreat"):
        new = dataclasses.replace(
            state, current=state.suspended, suspended=None, last_event=f"could not {task.kind}; going on"
        )
        return _with_parameters(new, world)
    if task.kind == "pick" and state.plan_retries < MAX_PLAN_RETRIES:
        pause = Task("move", goal=world.robot.gripper_position + 0.25 * world.robot.V_WG[3:])
        new = dataclasses.replace(
            state,
            current=pause,
            suspended=task,
            plan_retries=state.plan_retries + 1,
            last_event=f"could not plan the pick of {task.object} from here; pausing to try again",
        )
        return _with_parameters(new, world)
    if task.kind == "place" and world.object(task.support).is_container:
        # A container has one spot, its middle: there is no other to try.
        return dataclasses.replace(state, last_event=f"could not plan putting {task.object} in {task.support}")
    if task.kind == "place" and task.spot is not None and len(state.failed_spots) < MAX_SPOT_RETRIES:
        failed = state.failed_spots + (task.spot,)
        held, support = world.object(task.object), world.object(task.support)
        try:
            spot = free_spot(support, held, world, state.repulsion_sources, state.keep_away, avoid_spots=failed)
        except MappingError:
            return dataclasses.replace(state, failed_spots=failed, last_event="no reachable free spot")
        retry = Task(
            "place", object=task.object, support=task.support, goal=gripper_goal_for(held, spot, world), spot=spot
        )
        new = dataclasses.replace(
            state,
            current=retry,
            failed_spots=failed,
            last_event=f"could not reach that spot; placing at {np.round(spot, 3).tolist()}",
        )
        return _with_parameters(new, world)
    return state


def on_grasp_failed(state: TaskState, world: World, obj: str, reason: str) -> TaskState:
    """The task state after the fingers closed on nothing when grasping `obj` (objects as bodies:
    the object was not between the pads, e.g. the hand pushed it on the way down).

    Nothing is held. The hand rises by RETREAT_HEIGHT off the object (a retreat naming it) and then
    picks `obj` again where it now is, with the place that was to follow still queued (at most
    MAX_GRASP_RETRIES times); after that, or when the hand cannot rise from it (on_plan_failed), the
    robot holds still and says why. A failure of an earlier grasp than the one in force is ignored.
    """
    if state.holding != obj:
        return state
    not_held = dict(holding=None, done=state.done - 1)  # the pick counted as done on arrival is not
    if state.grasp_retries >= MAX_GRASP_RETRIES:
        new = dataclasses.replace(
            state,
            current=None,
            queue=(),
            suspended=None,
            last_event=f"could not grasp {obj} ({reason}) in {state.grasp_retries + 1} tries; holding still",
            **not_held,
        )
        return _with_parameters(new, world)
    queue = state.queue
    task = state.current
    if task is not None and task.kind == "place" and task.object == obj:  # the place had started: again later
        queue = (Task("place", object=obj, support=task.support), *queue)
    lift = Task("retreat", object=obj, goal=world.robot.gripper_position + [0.0, 0.0, RETREAT_HEIGHT])
    new = dataclasses.replace(
        state,
        current=lift,
        suspended=None,
        queue=(Task("pick", object=obj, goal=grasp_position(world.object(obj))), *queue),
        grasp_retries=state.grasp_retries + 1,
        last_event=f"the grasp of {obj} failed ({reason}); trying again",
        **not_held,
    )
    return _with_parameters(new, world)


def _start_queued(state: TaskState, task: Task, world: World, just_grasped: str | None) -> TaskState:
    if task.kind != "place":
        return dataclasses.replace(state, current=task)
    # The held object was attached this instant: the world does not show it yet, so place from
    # the grasp that was just made (object centre under the gripper by its grasp offset).
    world = world.with_robot(dataclasses.replace(world.robot, holding=just_grasped or world.robot.holding))
    if task.spot is not None:  # a spot chosen with the command ("move the bowl away from the person")
        goal = gripper_goal_for(world.object(task.object), task.spot, world)
        return dataclasses.replace(state, current=dataclasses.replace(task, goal=goal))
    instruction = Instruction("place", object=task.object, reference=task.support, relation="on")
    return dataclasses.replace(state, current=_place_task(state, instruction, world, task.object))


def _with_parameters(state: TaskState, world: World) -> TaskState:
    """`state` with the cost parameters of its task (and a new sequence number if they changed)."""
    parameters = cost_parameters_for(state, world)
    if parameters == state.parameters:
        return state
    return dataclasses.replace(state, parameters=parameters, sequence=state.sequence + 1)
