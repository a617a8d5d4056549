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

A held object that starts inside the robot's own geometry (a tucked arm's side grasp holds a 20 cm
bottle level, 9 cm into the torso's box) is first carried out of it by an escape leg: straight
forward, the gripper's orientation kept, so that the object leaves the way it can (no waypoint's
first leg did: each turned it inside the torso). The rest of the motion starts from there.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.fetch import GRIPPER_UP_AXIS_G, READY_ARM_POSITIONS
from dgg_drake.planning.checks import UPRIGHT_TOLERANCE_DEG
from dgg_drake.planning.goal_ik import solve_ik
from dgg_drake.planning.problem import TrajectoryProblem
from dgg_drake.planning.results import PlanResult
from dgg_drake.planning.trajectory import HermiteTrajectory

UNFOLD_WAYPOINT_DISTANCE = 0.5
"""A failed direct plan is retried through a waypoint when some joint of the start is farther
than this from it [rad] (a start near the waypoint gains nothing from it)."""
RAISED_WAYPOINT_OFFSETS = (0.0, -0.25, -0.5)
"""The waypoints tried, in order: the ready pose with its shoulder lift changed by these [rad]
(negative lifts the arm)."""
ESCAPE_DISTANCE = 0.3
"""How far the escape leg carries the gripper straight forward (the base's +x) [m]. The leg's
start contacts are excused only in its first of three segments, where a rest-to-rest move has gone
26% of its way: 0.3 m gives 7.8 cm, what a tucked gripper's held object needs to leave the front of
the torso's box (the gripper is 3.5 cm inside it, a bottle's radius 3.4 cm)."""
ESCAPE_ORIENTATION_WEIGHT = 100.0
"""The escape pose's IK cost on turning the gripper from its start orientation (the held object
must leave by translation, not turn inside the torso)."""


def may_unfold(direct: PlanResult, q0, v0) -> bool:
    """Whether a failed direct plan is worth retrying through a waypoint: the arm starts at rest
    far from the ready pose and the target is reachable (an unreachable one stays unreachable)."""
    return (
        not direct.success
        and direct.target_reachable
        and float(np.max(np.abs(v0))) < 1e-3
        and float(np.max(np.abs(np.asarray(q0) - READY_ARM_POSITIONS))) > UNFOLD_WAYPOINT_DISTANCE
    )


def plan_through_waypoint(
    planner, world, H, q0, holding, direct: PlanResult | None, may_escape: bool = True
) -> PlanResult:
    """The two-leg plan of the module docstring (after the escape leg if `may_escape` and the held
    object starts against the robot), or `direct` (the failed direct plan, its message extended;
    without one, the failed leg) when no waypoint gives one."""
    started = time.perf_counter()
    world = grasp_at_start(planner, world, q0, holding)
    escape = escape_leg(planner, world, H, q0, holding) if may_escape else None
    if escape is not None:
        rest = _from_escape(planner, world, H, escape.trajectory.positions[-1], holding)
        if rest.success:
            earlier = 0.0 if direct is None else direct.solve_time
            return joined(escape, rest, time.perf_counter() - started + earlier)
    failed = None
    tried = [] if escape is None else [f"after the escape leg: {rest.message}"]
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
        if failed is None:
            # No waypoint to try (none holds the object upright, no escape): the direct plan says why.
            # (Seed 2026, episode 85: a tucked arm's held object, "put it on the table"; a TypeError.)
            failed = planner.plan_direct(world, H, q0, np.zeros(len(q0)), holding, None)
            tried.append(f"no waypoint holds the object upright; directly: {failed.message}")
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


def held_against_robot(planner, world, q0, holding) -> bool:
    """Whether the held object touches the robot's own links at q0 (within the margin)."""
    if holding is None:
        return False
    scene = planner.contexts.configure(world, q0, holding, None, planner.options.collision_margin)
    return any(
        "planner_held_object" in pair and all(name.startswith("fetch::") for name in pair.split("|"))
        for pair in scene.start_contacts
    )


def escape_configuration(planner, world, H, q0, holding) -> np.ndarray | None:
    """The arm with gripper_link ESCAPE_DISTANCE straight forward of q0's, its orientation kept
    (an IK cost), clear by the margin; None if IK finds none."""
    contexts, options = planner.contexts, planner.options
    contexts.configure(world, q0, holding, None, options.collision_margin)
    X_WG0 = planner.model.gripper_pose(contexts.approach, q0)
    forward = planner.model.X_WB.rotation().matrix()[:, 0]
    H = CostParameters(
        collision_weight=H.collision_weight,
        position_weight=0.0,
        orientation_weight=ESCAPE_ORIENTATION_WEIGHT,
        upvector_weight=0.0,
    )
    problem = TrajectoryProblem(
        H=H,
        target=None,
        R_target=X_WG0.rotation().matrix(),
        up_axis_G=GRIPPER_UP_AXIS_G,
        samples_per_segment=options.samples_per_segment,
        collision_samples_per_segment=2,
        margin=options.collision_margin,
        collision_weight=H.collision_weight,
        holding=holding,
    )
    q, reached = solve_ik(contexts, q0, q0, X_WG0.translation() + ESCAPE_DISTANCE * forward, problem)
    return q if reached else None


def escape_leg(planner, world, H, q0, holding) -> PlanResult | None:
    """The escape leg of the module docstring when the held object starts against the robot, or
    None (nothing held against it, no escape pose, or no plan to it). It keeps H's terms but the
    target, as a waypoint's first leg does (without the up-vector term the only start, "straight",
    dragged the tucked bottle 2 mm into the shoulder). Ending at the start's tilt, it cannot keep an
    object upright that starts on its side, so its `leans` is False: whether the motion leans is the
    rest's to say."""
    if not held_against_robot(planner, world, q0, holding):
        return None
    goal = escape_configuration(planner, world, H, q0, holding)
    if goal is None:
        return None
    leg = planner.plan_to_configuration(world, H, q0, goal, holding)
    return replace(leg, leans=False) if leg.success else None


def _from_escape(planner, world, H, q1, holding) -> PlanResult:
    """The rest of the motion from the escape pose q1 (at rest): the direct plan, or, when it fails
    or leans, through the waypoints (a leaning direct plan is kept if they give nothing better)."""
    rest = planner.plan_direct(world, H, q1, np.zeros(len(q1)), holding, None)
    if rest.success and not rest.leans:
        return rest
    through = plan_through_waypoint(planner, world, H, q1, holding, None if rest.success else rest, may_escape=False)
    return through if through.success and not (through.leans and rest.success) else rest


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
