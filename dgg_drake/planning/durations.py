"""How long a plan lasts before any retiming: the duration T the optimiser solves with.

`nominal_duration` estimates T from the straight line from the gripper to the target:
T = 1.5 * length / H.max_speed (1.5 = peak/average speed of a rest-to-rest cubic, so the gripper's
peak speed is about max_speed; outside a speed zone the motion is timed at NOMINAL_SPEED or more),
at least 1.5 * max_i |q_goal_i - q0_i| / (0.8 vmax_i) and sqrt(6 |q_goal_i - q0_i| / (0.8 amax_i))
for the rest-to-rest joint motion to the goal within the limits, within [min_duration,
max_duration], and at most the time to brake to rest at a near target the start already moves
towards (`braking_duration`). That T only shapes the path: with PlannerOptions.time_optimal the
checked path is then retimed to the limits (planning.timing). Without it, `slowed_for_speed_limit`
stretches a path that is faster than "slowly" asks.
"""

from __future__ import annotations

import math

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.phases import PhaseContexts
from dgg_drake.planning.trajectory import HermiteTrajectory

SLOWING_START_SPEED = 0.02
"""A plan is slowed down in time only if no joint moves faster than this at its start [rad/s]."""
BRAKING_START_SPEED = 0.05
"""A start whose gripper moves towards the target faster than this [m/s] may get a duration
shorter than min_duration: the time to brake to rest there (braking_duration)."""
NOMINAL_SPEED = 0.25
"""End-effector speed [m/s] that times a plan outside a speed zone."""


def nominal_duration(contexts: PhaseContexts, q0, goal, H: CostParameters, target, v0) -> float:
    """T [s] from H.max_speed and the joint velocity and acceleration limits (module docstring).

    Args:
        contexts: The planner's contexts (for the gripper pose and the limits).
        q0, goal: (7,) start and goal configurations [rad].
        H: The cost parameters (max_speed, the speed zone).
        target: (3,) gripper_link target in W [m], or None.
        v0: (7,) start velocity [rad/s].
    """
    options, model = contexts.options, contexts.model
    duration = options.min_duration
    if target is not None:
        p_start = model.gripper_pose(contexts.approach, q0).translation()
        # With a speed zone, max_speed holds inside it; the rest of the motion is timed at the
        # nominal speed and slowed afterwards if the zone needs it (slowed_for_speed_limit).
        speed = max(H.max_speed, NOMINAL_SPEED) if H.speed_zone_radius > 0 else H.max_speed
        duration = max(duration, 1.5 * float(np.linalg.norm(target - p_start)) / speed)
    distance = np.abs(goal - q0)
    duration = max(duration, 1.5 * float(np.max(distance / (0.8 * model.velocity_upper))))
    if options.limit_accelerations:
        # A rest-to-rest cubic over a distance d peaks at an acceleration of 6 d / T^2.
        duration = max(
            duration,
            float(np.max(np.sqrt(6 * distance / (0.8 * model.acceleration_upper)))),
        )
    duration = min(duration, options.max_duration)
    if target is not None:
        duration = min(duration, braking_duration(model, q0, v0, target))
    return float(duration)


def braking_duration(model, q0, v0, target) -> float:
    """How long a start moving towards a near target takes to come to rest there [s] (inf
    when it does not move towards it): 2 d / v at constant deceleration, and at least the
    time each joint needs to stop within 0.8 x its acceleration limit.

    The start velocity is fixed, so a longer duration stretches the path along it and
    carries the hand past the target and back (measured on Fig. 1's stop: 1.5 cm past it,
    then back at 0.06 m/s).
    """
    p_start, v_start = model.kinematics.gripper_motion(q0, v0)
    offset = target - p_start
    distance = float(np.linalg.norm(offset))
    toward = float(v_start @ offset) / max(distance, 1e-9)
    if toward < BRAKING_START_SPEED:
        return math.inf
    joints = float(np.max(np.abs(v0) / (0.8 * model.acceleration_upper)))
    return max(2.0 * distance / toward, joints)


def slowed_for_speed_limit(model, trajectory: HermiteTrajectory, H: CostParameters, v0):
    """Stretches the plan in time when "slowly" (a speed term) asks for an end-effector speed
    below H.max_speed (inside the speed zone, if one is set) and the optimised path is faster.

    The speed cost alone cannot slow a motion whose duration is fixed, and a long detour (the
    arm unfolding from its tucked pose) is faster than the straight-line estimate the duration
    came from. Slowing the same path keeps its clearance and lowers every joint velocity and
    acceleration. Only for plans that start (nearly) at rest: stretching scales the start
    velocity too, so the jump is at most SLOWING_START_SPEED.

    Returns:
        (trajectory, the factor its duration was multiplied by).
    """
    if H.speed_weight <= 0 or np.max(np.abs(v0)) > SLOWING_START_SPEED:
        return trajectory, 1.0
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), 120)
    kinematics = model.kinematics.forward(trajectory.value(times))
    velocities = kinematics.translational_velocity(trajectory.derivative(times))
    speeds = np.linalg.norm(velocities, axis=1)
    if H.speed_zone_radius > 0:
        distances = np.linalg.norm(kinematics.p_WG - H.speed_zone_center, axis=1)
        speeds = speeds[distances <= H.speed_zone_radius]
    peak = float(np.max(speeds, initial=0.0))
    limit = 0.95 * H.max_speed  # a little under, for the tracking controller's lag
    if peak <= limit:
        return trajectory, 1.0
    factor = peak / limit
    return trajectory.time_scaled(factor), factor
