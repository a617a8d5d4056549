"""Unfolding through a waypoint: when the direct plan from far away fails, go through the ready pose.

From the tucked pose (or any start far from the workspace) one optimised trajectory of a few
cubic segments must both unfold the arm out of the robot's own geometry and come down onto a
table among objects, often with an object in the hand; when it finds no collision-free solution,
the motion is planned in two legs instead: to a waypoint (fetch.READY_ARM_POSITIONS, the arm clear
of the robot over the front of the table; if the scene blocks it, with a held object that should
stay upright, a pose found by IK at the same gripper point that holds it so, then the ready pose
raised by the shoulder), then from there to the target, and joined into one trajectory, continuous in
position and velocity (it passes the waypoint at rest). The first leg keeps H's terms except the
target (an upright cup stays upright, "slowly" stays slow where it applies).
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from dgg_drake.fetch import READY_ARM_POSITIONS
from dgg_drake.planning.checks import UPRIGHT_TOLERANCE_DEG
from dgg_drake.planning.results import PlanResult
from dgg_drake.planning.trajectory import HermiteTrajectory

UNFOLD_WAYPOINT_DISTANCE = 0.5
"""A failed direct plan is retried through a waypoint when some joint of the start is farther
than this from it [rad] (a start near the waypoint gains nothing from it)."""
RAISED_WAYPOINT_OFFSETS = (0.0, -0.25, -0.5)
"""The waypoints tried, in order: the ready pose with its shoulder lift changed by these [rad]
(negative lifts the arm)."""


def may_unfold(direct: PlanResult, q0, v0) -> bool:
    """Whether a failed direct plan is worth retrying through a waypoint: the arm starts at rest
    far from the ready pose and the target is reachable (an unreachable one stays unreachable)."""
    return (
        not direct.success
        and direct.target_reachable
        and float(np.max(np.abs(v0))) < 1e-3
        and float(np.max(np.abs(np.asarray(q0) - READY_ARM_POSITIONS))) > UNFOLD_WAYPOINT_DISTANCE
    )


def plan_through_waypoint(planner, world, H, q0, holding, direct: PlanResult | None) -> PlanResult:
    """The two-leg plan of the module docstring, or `direct` (the failed direct plan, its
    message extended; without one, the failed leg) when no waypoint gives one."""
    started = time.perf_counter()
    failed = None
    tried = []
    world = grasp_at_start(planner, world, q0, holding)
    for waypoint in _waypoints(planner, world, H, q0, holding):
        first = planner.plan_to_configuration(world, H, q0, waypoint, holding)
        if not first.success:
            tried.append(f"to the waypoint: {first.message}")
            failed = failed or first
            continue
        second = planner.plan_direct(world, H, waypoint, np.zeros(len(waypoint)), holding, None)
        earlier = 0.0 if direct is None else direct.solve_time
        if second.success:
            return joined(first, second, time.perf_counter() - started + earlier)
        tried.append(f"from the waypoint: {second.message}")
        failed = second
    if direct is None:
        return replace(
            failed,
            message=f"through the unfold waypoint: {'; '.join(tried)}",
            solve_time=time.perf_counter() - started,
        )
    return replace(
        direct,
        message=f"{direct.message}; through the unfold waypoint: {'; '.join(tried)}",
        solve_time=direct.solve_time + time.perf_counter() - started,
    )


def grasp_at_start(planner, world, q0, holding):
    """`world` recording the grasp of `holding` where the gripper is at q0 when it does not record
    it yet (a place planned the instant the fingers close). The planner takes a grasp the world does
    not record relative to the gripper at the start of the plan: for the second leg, the waypoint,
    where it put the held can 0.42 m from the hand (put_can_in_open_box, measured)."""
    if holding is None or world.robot.holding == holding:
        return world
    X_WG = planner.model.gripper_pose(planner.contexts.approach, q0)
    return world.with_robot(replace(world.robot, holding=holding, X_WG=X_WG))


def _waypoints(planner, world, H, q0, holding):
    """The waypoints to try, in order (module docstring); the IK-found one only if reached. An
    object kept upright goes only through waypoints that hold it upright (in a grasp taken in a
    tucked arm's hand, the ready pose holds a cup on its side: its first leg cannot pass the checks)."""
    raised = [READY_ARM_POSITIONS + np.array([0.0, offset, 0, 0, 0, 0, 0]) for offset in RAISED_WAYPOINT_OFFSETS]
    tilts = planner.held_tilts_deg(world, H, q0, holding, np.array(raised))
    upright = np.ones(len(raised), dtype=bool) if tilts is None else tilts <= UPRIGHT_TOLERANCE_DEG
    if upright[0]:
        yield raised[0]
    if holding is not None and H.upvector_weight > 0:
        # After the ready pose: its first leg failed on 4 of 4 held-cube unfolds from tucked
        # where the ready pose worked (2-7 s each, measured under load).
        found = planner.upright_waypoint(world, H, q0, holding)
        if found is not None:
            yield found
    yield from (q for q, ok in zip(raised[1:], upright[1:]) if ok)


def joined(first: PlanResult, second: PlanResult, solve_time: float) -> PlanResult:
    """One PlanResult whose trajectory is `first`'s followed by `second`'s (both at rest at the
    junction), its numbers the worse of the two (clearance, limits) or the sum (costs)."""
    a, b = first.trajectory, second.trajectory
    times = np.concatenate([a.times, b.times[1:] + a.duration()])
    positions = np.vstack([a.positions, b.positions[1:]])
    velocities = np.vstack([a.velocities[:-1], b.velocities])
    trajectory = HermiteTrajectory(times - times[0], positions, velocities)
    worst = first if first.min_clearance < second.min_clearance else second
    return replace(
        second,
        message=second.message if second.message == "ok" else f"unfold waypoint: {second.message}",
        start=f"waypoint+{second.start}",
        solve_time=solve_time,
        duration=trajectory.duration(),
        cost_terms={k: first.cost_terms.get(k, 0.0) + v for k, v in second.cost_terms.items()},
        weighted_cost_terms={
            k: first.weighted_cost_terms.get(k, 0.0) + v for k, v in second.weighted_cost_terms.items()
        },
        min_clearance=worst.min_clearance,
        closest_pair=worst.closest_pair,
        max_position_limit_violation=max(first.max_position_limit_violation, second.max_position_limit_violation),
        max_velocity_limit_violation=max(first.max_velocity_limit_violation, second.max_velocity_limit_violation),
        max_acceleration_limit_violation=max(
            first.max_acceleration_limit_violation, second.max_acceleration_limit_violation
        ),
        collision_rounds=first.collision_rounds + second.collision_rounds,
        starts=first.starts + second.starts,
        trajectory=trajectory,
        start_phase_end=first.start_phase_end,
        leans=first.leans or second.leans,
        # The plan's start is the first leg's: its start contacts; the supports either lowered.
        scene=replace(
            second.scene,
            start_contacts=first.scene.start_contacts,
            lowered_supports=tuple(sorted(set(first.scene.lowered_supports) | set(second.scene.lowered_supports))),
        ),
    )
