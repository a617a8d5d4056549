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

Modules, in the order the data flows: `instructions` (a grounding result's clauses as
Instructions), `task` (the TaskState and how commands, arrivals and failed plans change it),
`task_costs` (from the task to H), `goals` (grasp points, free spots, directions: the geometry).

The gripper's origin is brought to the object's grasp point, from above (the gripper's x axis
pointing down), and on arrival the object is attached to the gripper (kinematically by
SceneObjects, or with objects as bodies by PhysicalObjects' weld, which can find nothing between
the fingers: then `on_grasp_failed` tries again); placing brings the held object's bottom just
above a free spot of the support's top face and releases it there.

Frames: W world, B the robot's base_link (+x forward, +y the robot's left), S the speaker (+x the
direction they face, +y their left), G gripper_link, O an object's box centre.
"""

from dgg_drake.mapping.goals import (
    FINGERTIP_RELEASE_CLEARANCE,
    FOOTPRINT_MARGIN,
    GRASP_CLEARANCE,
    HAND_CLEARANCE,
    MAX_GRASP_WIDTH,
    PALM_CLEARANCE,
    PLACE_HEIGHT,
    PREFERRED_REACH,
    REACH_MAX,
    REACH_MIN,
    REPULSION_KEEP_OUT,
    ROOM_BONUS,
    ROOM_CAP,
    SPOT_GRID,
    MappingError,
    direction_vector,
    free_spot,
    grasp_orientation,
    grasp_position,
    gripper_goal_for,
    lowest_hand_height,
    p_BShoulder_at_zero_lift,
    reachable,
    relative_spot,
    release_height,
    repulsion_points,
    support_top_under,
    support_under,
)
from dgg_drake.mapping.instructions import (
    AMOUNT_DISTANCE,
    Instruction,
    instructions_from_grounding,
)
from dgg_drake.mapping.task import (
    ARRIVAL_DISTANCE,
    ARRIVAL_SPEED,
    DEFAULT_MOVE_DISTANCE,
    MAX_GRASP_RETRIES,
    MAX_PLAN_RETRIES,
    MAX_SPOT_RETRIES,
    RETREAT_HEIGHT,
    STOP_LOOKAHEAD,
    THERE_RADIUS,
    Task,
    TaskState,
    advance_task,
    apply_instructions,
    on_grasp_failed,
    on_plan_failed,
)
from dgg_drake.mapping.task_costs import (
    DEFAULT_WEIGHTS,
    GRASP_ORIENTATION_WEIGHT,
    REPULSION_CONSTANT,
    REPULSION_WEIGHT,
    SPEED_OF,
    SPEED_ZONE_RADIUS,
    UPRIGHT_WEIGHT,
    cost_parameters_for,
)

__all__ = [
    "AMOUNT_DISTANCE",
    "ARRIVAL_DISTANCE",
    "ARRIVAL_SPEED",
    "DEFAULT_MOVE_DISTANCE",
    "DEFAULT_WEIGHTS",
    "FOOTPRINT_MARGIN",
    "GRASP_CLEARANCE",
    "GRASP_ORIENTATION_WEIGHT",
    "HAND_CLEARANCE",
    "Instruction",
    "MAX_GRASP_RETRIES",
    "MAX_GRASP_WIDTH",
    "MAX_PLAN_RETRIES",
    "MAX_SPOT_RETRIES",
    "MappingError",
    "PALM_CLEARANCE",
    "FINGERTIP_RELEASE_CLEARANCE",
    "PLACE_HEIGHT",
    "PREFERRED_REACH",
    "REACH_MAX",
    "REACH_MIN",
    "REPULSION_CONSTANT",
    "REPULSION_KEEP_OUT",
    "REPULSION_WEIGHT",
    "RETREAT_HEIGHT",
    "STOP_LOOKAHEAD",
    "ROOM_BONUS",
    "ROOM_CAP",
    "SPEED_OF",
    "SPEED_ZONE_RADIUS",
    "SPOT_GRID",
    "THERE_RADIUS",
    "Task",
    "TaskState",
    "UPRIGHT_WEIGHT",
    "advance_task",
    "apply_instructions",
    "cost_parameters_for",
    "direction_vector",
    "free_spot",
    "grasp_orientation",
    "grasp_position",
    "gripper_goal_for",
    "instructions_from_grounding",
    "lowest_hand_height",
    "on_grasp_failed",
    "on_plan_failed",
    "p_BShoulder_at_zero_lift",
    "reachable",
    "relative_spot",
    "release_height",
    "repulsion_points",
    "support_top_under",
    "support_under",
]
