"""From the task to H: the cost parameters of the current task and the attributes in force."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.mapping.goals import grasp_orientation, repulsion_points
from dgg_drake.world import World

if TYPE_CHECKING:
    from dgg_drake.mapping.task import TaskState

GRASP_ORIENTATION_WEIGHT = 10.0  # aligns the fingers with the grasped box's faces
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
        upvector_weight=max(
            w.upvector_weight, DEFAULT_WEIGHTS.upvector_weight, UPRIGHT_WEIGHT if state.upright else 0.0
        ),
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
            max_speed=SPEED_OF["slow"],
            speed_weight=max(w.speed_weight, 10.0),
            target_velocity=np.zeros(3),
            speed_zone_center=zone.position,
            speed_zone_radius=SPEED_ZONE_RADIUS + 0.5 * float(np.max(zone.size[:2])),
        )
    elif state.speed == "slow":
        changes.update(speed_weight=max(w.speed_weight, 10.0), target_velocity=np.zeros(3))
    if task.kind == "retreat" and state.holding is None:
        # Lifting off a just-released object: the hand keeps its orientation; turning it now would
        # sweep the fingers through the object (docs/design.md, Mapping).
        changes.update(upvector_weight=0.0)
    if task.kind == "stop":
        changes.update(
            smoothness_weight=3.0 * changes["smoothness_weight"],
            upvector_weight=0.0 if not state.upright else UPRIGHT_WEIGHT,
        )
    if task.kind == "pick":
        # A pick comes in top-down (the up-vector as for "upright"): at 30 the planner let the hand
        # lean 35 deg along the pads over blue_3 (pick_blue_next_to_plate_in_clutter), and the weld
        # then turned the block upright in the hand, into the plate beside it (objects as bodies).
        changes.update(
            upvector_weight=max(changes["upvector_weight"], UPRIGHT_WEIGHT),
            orientation_weight=max(w.orientation_weight, GRASP_ORIENTATION_WEIGHT),
            target_orientation=grasp_orientation(
                world.object(task.object), world.robot.X_WG.rotation().matrix(), world
            ),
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
