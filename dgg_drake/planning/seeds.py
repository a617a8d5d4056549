"""Initial guesses ("starts") of the trajectory optimiser, as trajectories on the knot times.

`start_trajectories` yields them in PlannerOptions.starts order: `ready` (only when the arm must
unfold, some joint moving more than UNFOLD_DISTANCE: rest-to-rest through
fetch.READY_ARM_POSITIONS, over the table, instead of sweeping the hand low in front of the robot),
`straight` (rest-to-rest line in joint space from q0 to the goal), `lifted` (through an IK solution
15 cm above the middle of the gripper's straight path), `ik_variant` (to a second IK solution from
a random seed), `hold` (stay at q0). `bent_to` turns the rest of a running plan into a guess that
ends at a new goal (a replan's warm start). `collision_samples_per_segment` sizes a guess's
collision sampling by its gripper path.
"""

from __future__ import annotations

import math

import numpy as np

from dgg_drake.fetch import READY_ARM_POSITIONS
from dgg_drake.planning.goal_ik import solve_ik
from dgg_drake.planning.phases import PhaseContexts
from dgg_drake.planning.problem import TrajectoryProblem
from dgg_drake.planning.trajectory import HermiteTrajectory
from dgg_drake.world import NUM_ARM_JOINTS

UNFOLD_DISTANCE = 1.5
"""A start whose largest joint motion to the goal exceeds this [rad] is an unfolding (from tucked,
say): the "ready" initial guess then goes through fetch.READY_ARM_POSITIONS."""


def start_trajectories(
    contexts: PhaseContexts, knot_times, q0, v0, goal, problem: TrajectoryProblem, unfolding: bool = False
):
    """Yields the initial guesses (name, trajectory on the knot times) in options.starts order.

    A generator: the IK solves a start needs are only made if that start is tried. With
    `unfolding` the "ready" guess applies whatever the joints' distance to the goal (a folded arm).
    """
    duration = knot_times[-1]

    def rest_to_rest(via):
        # Piecewise rest-to-rest cubics through the via configurations, sampled at the knots.
        points = [q0, *via]
        phase = knot_times / duration * (len(points) - 1)
        index = np.minimum(phase.astype(int), len(points) - 2)
        s = phase - index
        blend = 3 * s**2 - 2 * s**3
        dblend = (6 * s - 6 * s**2) * (len(points) - 1) / duration
        a, b = np.array([points[i] for i in index]), np.array([points[i + 1] for i in index])
        velocities = dblend[:, None] * (b - a)
        velocities[0], velocities[-1] = v0, 0.0
        return HermiteTrajectory(knot_times, a + blend[:, None] * (b - a), velocities)

    yielded = False
    for name in contexts.options.starts:
        if name == "straight":
            yielded = True
            yield name, rest_to_rest([goal])
        elif name == "hold":
            yielded = True
            yield name, rest_to_rest([q0])
        elif (
            name == "ready"
            and (unfolding or np.max(np.abs(goal - q0)) > UNFOLD_DISTANCE)
            and np.max(np.abs(goal - READY_ARM_POSITIONS)) > 1e-6
        ):
            # Unfold through a ready pose over the table rather than sweep the hand low in
            # front of the robot (what a straight line in joint space from tucked does).
            yielded = True
            yield name, rest_to_rest([READY_ARM_POSITIONS, goal])
        elif name == "ik_variant" and problem.target is not None:
            rng = np.random.default_rng(contexts.options.random_seed + 1)
            guess = q0 + rng.normal(scale=1.0, size=NUM_ARM_JOINTS)
            variant, _ = solve_ik(contexts, q0, guess, problem.goal_position, problem)
            if np.max(np.abs(variant - goal)) > 1e-2:
                yielded = True
                yield name, rest_to_rest([variant])
        elif name == "lifted" and problem.target is not None:
            # Through a configuration 15 cm above the middle of the gripper's straight path.
            p_start = contexts.model.gripper_pose(contexts.approach, q0).translation()
            midpoint = 0.5 * (p_start + problem.goal_position) + np.array([0.0, 0.0, 0.15])
            q_mid, reached = solve_ik(contexts, q0, 0.5 * (q0 + goal), midpoint, None)
            if reached:
                yielded = True
                yield name, rest_to_rest([q_mid, goal])
    if not yielded:  # none of the requested starts applies (e.g. only "lifted", no target)
        yield "straight", rest_to_rest([goal])


def collision_samples_per_segment(contexts: PhaseContexts, seed: HermiteTrajectory) -> int:
    """Enough collision samples that the gripper moves <= collision_sample_spacing between two.

    The gripper's path is taken as 1.2 x that of the initial guess (a straight line in joint
    space can sweep the gripper along a long curve); the dense final check covers the rest.
    """
    options = contexts.options
    times = np.linspace(0.0, seed.duration(), 33)
    path = contexts.model.kinematics.forward(seed.value(times)).p_WG
    length = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
    count = math.ceil(1.2 * length / options.collision_sample_spacing / options.num_segments)
    return int(np.clip(count, 2, 16))


def bent_to(path: HermiteTrajectory, knot_times, v0, goal) -> HermiteTrajectory:
    """`path` (which starts at the plan's start state) stretched onto knot_times and bent to end
    at rest at `goal`: the correction goal - path's end is blended in with a rest-to-rest cubic."""
    duration = knot_times[-1]
    s = knot_times / duration
    along = s * path.duration()
    blend, dblend = 3 * s**2 - 2 * s**3, (6 * s - 6 * s**2) / duration
    correction = np.asarray(goal) - path.value(path.end_time())
    positions = path.value(along) + blend[:, None] * correction
    velocities = path.derivative(along) * (path.duration() / duration)
    velocities += dblend[:, None] * correction
    velocities[0], velocities[-1] = v0, 0.0
    return HermiteTrajectory(knot_times, positions, velocities)
