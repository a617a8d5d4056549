"""What one trajectory solve is about: H, the targets, the sampling and this round's margin.

`TrajectoryProblem` is the part of a solve that depends on H, the scene and the collision round,
not on the initial guess; the program (planning.program), the cost functions
(planning.cost_functions), the goal IK (planning.goal_ik) and the checks (planning.checks) all read
it. TERM_SCALES turn H's weights into the effective weights the optimiser uses.

Frames: W world, G gripper_link.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dgg_drake.costs.parameters import CostParameters

TERM_SCALES = {
    "collision": 1e4,  # [1/(m^2 s)]: a 5 mm margin violation held for 0.1 s then costs ~0.025
    "smoothness": 1.0,
    "position": 1.0,
    "orientation": 1.0,
    "upvector": 1.0,
    "speed": 1.0,
    "repulsion": 1.0,
}
"""Effective weight of term i = H's weight_i * TERM_SCALES[i] (docs/design.md: the collision
term's natural size is ~1e-5 m^2 s, the others' ~1)."""

TERMINAL_BOX_FRACTION = 0.1
"""The terminal constraint's box (and the goal IK's) is +-(this x target_tolerance) per axis
around the goal point."""


UPRIGHT_CARRY_WEIGHT = 100.0
"""An up-vector weight this strong with an object in the hand is "keep it upright" (the mapper's
mapping.UPRIGHT_WEIGHT): a far goal's IK then has the terms although the hand is carrying, and the
plan's tilt is checked (planning.checks.UPRIGHT_TOLERANCE_DEG)."""


@dataclass(frozen=True)
class TrajectoryProblem:
    """What one solve needs that depends on H, the scene and the round, not on the start."""

    H: CostParameters
    target: np.ndarray | None  # (3,) target of gripper_link, None without a position term
    R_target: np.ndarray  # (3, 3) target orientation of gripper_link in W
    up_axis_G: np.ndarray  # (3,) the up axis of the gripper, or of the held object, in G
    samples_per_segment: int  # quadrature steps per segment (even)
    collision_samples_per_segment: int  # collision-constraint samples per segment (per start)
    margin: float  # collision margin of this round [m]
    collision_weight: float  # effective weight of the collision penalty of this round
    holding: str | None = None  # the held object
    goal_position: np.ndarray | None = None  # (3,) where the terminal constraint puts gripper_link
    goal: np.ndarray | None = None  # (7,) the goal IK's configuration (the end is pulled to it)
    target_reachable: bool = False  # an IK solution reaches the target within tolerance
    start_phase_end: float = 0.0  # constraint samples up to this time [s] are in the "start" phase
    checked_start_phase_end: float = 0.0  # the same for the dense checks: the first segment [s]
    approach_phase_start: float = math.inf  # samples from this time [s] are in the "approach" phase
    fixed_goal: bool = False  # the trajectory ends exactly at `goal` (a waypoint, no target)
    path_acceleration_weight: float = 0.0  # weight of the integral of q''^T M q'' (program.py)
    margin_times: tuple[float, ...] = ()  # collision samples added where a check found the margin short [s]


def position_bounds(model, q0) -> tuple[np.ndarray, np.ndarray]:
    """The model's joint limits (7,), widened to include q0 (a start a hair outside a limit after
    tracking error must not make the program infeasible). Continuous joints get -inf/inf."""
    return np.minimum(model.position_lower, q0), np.maximum(model.position_upper, q0)


def variable_bounds(model, q0) -> tuple[np.ndarray, np.ndarray]:
    """Finite box bounds (7,) for configurations: position_bounds, and q0 +- 2 pi for continuous
    joints (IPOPT, an interior-point method, does badly with unbounded variables)."""
    lower, upper = position_bounds(model, q0)
    return np.where(np.isfinite(lower), lower, q0 - 2 * np.pi), np.where(np.isfinite(upper), upper, q0 + 2 * np.pi)


def keeps_upright(problem: TrajectoryProblem) -> bool:
    """Whether the problem carries an object to keep upright (UPRIGHT_CARRY_WEIGHT)."""
    return problem.holding is not None and problem.H.upvector_weight >= UPRIGHT_CARRY_WEIGHT
