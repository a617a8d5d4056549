"""The checks that decide whether a solved trajectory is usable, and its cost breakdown.

`check_solution` measures a solution by its numbers, not by the solver's status: the cost
breakdown on REPORT_SAMPLES_PER_SEGMENT samples per segment (smoothness exactly; collision as the
paper's squared penetration of the margin), a dense clearance check along the Hermite segments
(every check_spacing of gripper travel, at most check_time_step apart, refined around the closest
approaches down to the bottom of each dip, each sample in its phase's check context), the start
contacts that may not get deeper, the joint position, velocity and acceleration limits, the
distance of the end from the target and, carrying an object to keep upright, its tilt
(UPRIGHT_TOLERANCE_DEG). Any touch (signed distance <= 0) is a collision, as the simulation's
ClearanceMonitor counts it.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.solvers import SolutionResult
from scipy.optimize import minimize_scalar

from dgg_drake.costs import terms
from dgg_drake.planning.cost_functions import CollisionPenaltyCost, TrajectoryCost
from dgg_drake.planning.phases import PhaseContexts
from dgg_drake.planning.problem import TrajectoryProblem, keeps_upright, position_bounds
from dgg_drake.planning.results import DenseCheck
from dgg_drake.planning.trajectory import gauss_samples, segment_hull_matrices, segment_samples
from dgg_drake.planning.waypoints import WaypointMap

REFINED_MINIMA = 4
"""The dense check re-samples 8 times finer around this many of its closest clearance minima."""
DIP_TIME_TOLERANCE = 1e-5
"""The dense check finds the bottom of each refined clearance dip to this [s] of path time."""
MARGIN_TOLERANCE = 1e-4
"""A dip counts as below the clearance margin when it is more than this below it [m]."""
HAND_ARRIVAL = 0.1
"""Within this distance of the gripper's start or end point [m] the hand's own pairs are not held
to the clearance margin (it closes in on what it grasps or where it places, or leaves it)."""
REPORT_SAMPLES_PER_SEGMENT = 4
"""Samples per segment of the reported cost breakdown (the optimiser uses samples_per_segment)."""
UPRIGHT_TOLERANCE_DEG = 12.0
"""A plan carrying an object to keep upright (problem.keeps_upright) tilts it at most this far from
the up-vector target [deg], except while it rights it (a grasp taken in a tucked arm's hand holds a
cup on its side at first), and then the tilt may not rise more than UPRIGHT_SLACK_DEG above its
least so far: the up-vector term is soft, and from tucked the cup was righted to 12.6 degrees and
then leaned to 22.5 on the way (issue 17). The goal's IK, whose up-vector term is a cost too, left
the cup 10 degrees over there; the scenarios check 15-20."""
UPRIGHT_SLACK_DEG = 2.0
"""While an object kept upright is being righted, its tilt may rise this much above its least so
far [deg] (the sampled motion wobbles)."""


def check_solution(
    contexts: PhaseContexts, problem: TrajectoryProblem, knot_times, q0, v0, x, solution_result
) -> DenseCheck:
    """The cost breakdown and the numbers that decide whether the solution x is usable.

    Args:
        contexts: The planner's contexts, configured for this plan.
        problem: The solved problem.
        knot_times: (n + 1,) waypoint times [s].
        q0, v0: (7,) the fixed start state [rad, rad/s].
        x: The solution's decision vector (WaypointMap layout).
        solution_result: The solver's SolutionResult.
    """
    options, model = contexts.options, contexts.model
    # The cost breakdown on REPORT_SAMPLES_PER_SEGMENT samples per segment, finer than the
    # optimiser's (smoothness exactly; collision as the paper's squared penetration of the
    # margin-inflated boxes).
    samples = segment_samples(knot_times, max(REPORT_SAMPLES_PER_SEGMENT, problem.samples_per_segment))
    sample_times, sample_weights = samples.times, samples.weights
    wmap = WaypointMap(knot_times, sample_times, q0, v0)
    trajectory = wmap.trajectory(x)
    cost = TrajectoryCost(model, wmap, sample_weights, problem)
    values, _, _ = cost.terms_at(wmap.positions(x), wmap.velocities(x), sample_weights, gradients=False)
    gauss_times, gauss_weights = gauss_samples(knot_times)
    values["smoothness"] = terms.smoothness_cost(gauss_weights, trajectory.derivative(gauss_times))[0]
    penalty = CollisionPenaltyCost(
        model,
        contexts.contexts_at(sample_times, problem),
        wmap,
        sample_weights,
        problem.margin,
        1.0,
    )
    values["collision"] = penalty.value(wmap.positions(x))
    cost_terms = {name: float(values.get(name, 0.0)) for name in terms.TERM_NAMES}
    weighted = {name: float(cost.effective[name] * cost_terms[name]) for name in terms.TERM_NAMES}
    weighted["collision"] = float(problem.collision_weight * cost_terms["collision"])

    # Dense checks along the Hermite segments.
    # As many checks as the time step or the gripper's travel (check_spacing apart) asks for.
    coarse = model.kinematics.forward(trajectory.value(np.linspace(0.0, trajectory.duration(), 65))).p_WG
    travel = float(np.sum(np.linalg.norm(np.diff(coarse, axis=0), axis=1)))
    num_checks = max(
        math.ceil(trajectory.duration() / options.check_time_step),
        math.ceil(travel / options.check_spacing),
        2,
    )
    check_times = np.linspace(0.0, trajectory.duration(), num_checks + 1)
    q_dense, qdot_dense = trajectory.value(check_times), trajectory.derivative(check_times)
    clearances, closest = contexts.min_clearances(q_dense, check_times, problem, options.clearance_horizon)
    # Clearance dips can fall between checks: refine around the closest local minima.
    is_minimum = np.r_[True, clearances[1:] <= clearances[:-1]] & np.r_[clearances[:-1] <= clearances[1:], True]
    candidates = np.flatnonzero(is_minimum & (clearances < options.collision_margin))
    candidates = candidates[np.argsort(clearances[candidates])][:REFINED_MINIMA]
    bottoms = []
    if len(candidates):
        fine = np.stack(
            [np.linspace(check_times[max(i - 1, 0)], check_times[min(i + 1, num_checks)], 10) for i in candidates]
        )
        fine_clearances, fine_closest = contexts.min_clearances(
            trajectory.value(fine[:, 1:-1].ravel()), fine[:, 1:-1].ravel(), problem, options.clearance_horizon
        )
        # Then to the bottom of each dip, between the fine samples around its least one.
        least = np.argmin(fine_clearances.reshape(len(candidates), 8), axis=1) + 1
        bottoms = [
            _bottom_of_dip(contexts, trajectory, problem, row[k - 1], row[k + 1], options.clearance_horizon)
            for row, k in zip(fine, least)
        ]
        check_times = np.concatenate([check_times, fine[:, 1:-1].ravel(), [t for t, _, _ in bottoms]])
        clearances = np.concatenate([clearances, fine_clearances, [c for _, c, _ in bottoms]])
        closest = closest + fine_closest + [name for _, _, name in bottoms]
    dips = []
    if problem.H.collision_weight > 0:
        order = np.argsort(check_times, kind="stable")
        times = check_times[order]
        p_WG = model.kinematics.forward(trajectory.value(np.r_[0.0, trajectory.duration(), times])).p_WG
        from_ends = np.minimum(*(np.linalg.norm(p_WG[2:] - p, axis=1) for p in p_WG[:2]))
        samples = zip(times, clearances[order], [closest[i] for i in order], from_ends)
        dips = margin_dips(contexts, problem, options.clearance_margin, samples)
    # A pair excused at the start (touching at q0) may only leave: at no check of the start
    # phase may it be deeper than at q0 (measured: a held cube went 20 cm into the torso).
    in_start = check_times <= problem.checked_start_phase_end
    deepening = contexts.start_contact_deepening(q0, trajectory.value(check_times[in_start]))
    if deepening is not None:
        rows = np.flatnonzero(in_start)
        for row, (depth, pair) in zip(rows, deepening):
            if depth > 0 and -depth < clearances[row]:
                clearances[row], closest[row] = -depth, pair
    worst = int(np.argmin(clearances))
    lower, upper = position_bounds(model, q0)
    position_violation = float(np.max(np.maximum(0.0, np.maximum(lower - q_dense, q_dense - upper))))
    vmax = np.maximum(model.velocity_upper, np.abs(v0))
    velocity_violation = float(np.max(np.maximum(0.0, np.abs(qdot_dense) - vmax)))
    # q'' is linear in each segment: its extremes are at the segment ends (exact, no sampling).
    hull = segment_hull_matrices(knot_times)
    accelerations = np.vstack(
        [
            Cq @ trajectory.positions + Cv @ trajectory.velocities
            for Cq, Cv in (hull["acceleration_start"], hull["acceleration_end"])
        ]
    )
    acceleration_violation = float(np.max(np.maximum(0.0, np.abs(accelerations) - model.acceleration_upper)))
    tilts_deg = held_tilts_deg(model, problem, q_dense)
    worst_tilt, excess = 0.0, 0.0
    if tilts_deg is not None:
        # Beyond the tolerance the object may only be righted: never more than UPRIGHT_SLACK_DEG
        # above the least tilt so far.
        bound = np.maximum(UPRIGHT_TOLERANCE_DEG, np.minimum.accumulate(tilts_deg) + UPRIGHT_SLACK_DEG)
        excess = float(np.max(tilts_deg - bound))
        worst_tilt = float(tilts_deg[int(np.argmax(tilts_deg - bound))])
    tilts = tilts_deg is not None and excess > 0.0
    terminal_error = float("nan")
    if problem.target is not None:
        p_end = model.kinematics.forward(q_dense[-1:]).p_WG[0]
        terminal_error = float(np.linalg.norm(p_end - problem.target))
    # Any touch is a collision, as the simulation's ClearanceMonitor counts it.
    collides = problem.H.collision_weight > 0 and clearances[worst] <= 0

    solver_success = solution_result == SolutionResult.kSolutionFound
    problems = []
    if collides:
        problems.append(
            f"collision at t={check_times[worst]:.2f} s ({closest[worst]}, depth {-clearances[worst]:.4f} m)"
        )
    tilt_problem = (
        f"the held object leans to {worst_tilt:.1f} deg from upright (tolerance {UPRIGHT_TOLERANCE_DEG:g} deg, "
        "or no more than it was while being righted)"
    )
    if tilts:
        problems.append(tilt_problem)
    other_problems = list(problems)
    if problem.target is not None and not terminal_error <= options.target_tolerance:
        problems.append(
            f"target not reached: ends {terminal_error:.3f} m from it (tolerance {options.target_tolerance} m)"
        )
    limit_problems = []
    if position_violation > options.limit_tolerance:
        limit_problems.append(f"joint limit exceeded by {position_violation:.2e} rad")
    if velocity_violation > options.limit_tolerance:
        limit_problems.append(f"velocity limit exceeded by {velocity_violation:.2e} rad/s")
    if options.limit_accelerations and acceleration_violation > options.limit_tolerance:
        limit_problems.append(f"acceleration limit exceeded by {acceleration_violation:.2e} rad/s^2")
    problems += limit_problems
    other_problems += limit_problems
    violation = max(0.0, -float(clearances[worst])) if collides else 0.0
    if problem.target is not None:
        violation += max(0.0, terminal_error - options.target_tolerance)
    violation += position_violation + velocity_violation
    violation += math.radians(excess)
    if options.limit_accelerations:
        violation += acceleration_violation
    status = f"{options.solver} stopped early ({solution_result.name})"
    if not problems:
        message = "ok" if solver_success else f"ok: {status}, but every check passes"
    else:
        message = "; ".join(problems + ([] if solver_success else [status]))
    return DenseCheck(
        feasible=not problems,
        feasible_but_target=not other_problems,
        feasible_but_tilt=bool(tilts) and problems == [tilt_problem],
        solver_success=solver_success,
        message=message,
        terms=cost_terms,
        weighted=weighted,
        total=float(sum(weighted.values())),
        min_clearance=float(clearances[worst]),
        closest_pair=closest[worst],
        terminal_error=terminal_error,
        position_violation=position_violation,
        velocity_violation=velocity_violation,
        acceleration_violation=acceleration_violation,
        violation=violation,
        collides=bool(collides),
        tilt_excess_deg=max(excess, 0.0),
        tilts=bool(tilts),
        margin_dips=tuple((t, pair) for t, _, pair in dips),
        margin_shortfall=max((short for _, short, _ in dips), default=0.0),
    )


def margin_dips(
    contexts: PhaseContexts, problem: TrajectoryProblem, margin: float, samples
) -> list[tuple[float, float, str]]:
    """(time [s], shortfall [m], pair) of the closest sample of each run of the dense check's
    samples (time, clearance, closest pair, the gripper's distance from its nearer end point [m]; in
    time order) closer than `margin` by more than MARGIN_TOLERANCE where the margin holds: for
    every link, except the hand's pairs (and the held object's) within HAND_ARRIVAL of the
    gripper's start or end point, where it grasps, places or releases, and, in the start phase, the
    pairs closer than the collision margin at the start (the constraints' start contacts), which
    the constraints leave out there."""
    dips, run = [], None
    for t, clearance, pair, from_end in samples:
        excused = (from_end <= HAND_ARRIVAL and contexts.model.is_hand_pair(pair)) or (
            t <= problem.checked_start_phase_end and frozenset(pair.split("|")) in contexts.start_contacts
        )
        if excused or clearance >= margin - MARGIN_TOLERANCE:
            run = None
            continue
        if run is None:
            run = len(dips)
            dips.append((float(t), float(margin - clearance), pair))
        elif margin - clearance > dips[run][1]:
            dips[run] = (float(t), float(margin - clearance), pair)
    return dips


def _bottom_of_dip(contexts: PhaseContexts, trajectory, problem, t_low, t_high, horizon) -> tuple[float, float, str]:
    """(time [s], clearance [m], closest pair) at the least clearance between t_low and t_high,
    by Brent's bounded search to DIP_TIME_TOLERANCE: a touch between the samples is found (a place
    from tucked measured +2.9e-9 m at its samples and went 4.5 um into the table between two)."""
    found = {}

    def clearance(t: float) -> float:
        values, names = contexts.min_clearances(trajectory.value([t]), np.array([t]), problem, horizon)
        found[t] = (float(values[0]), names[0])
        return float(values[0])

    result = minimize_scalar(clearance, bounds=(t_low, t_high), method="bounded", options={"xatol": DIP_TIME_TOLERANCE})
    t = min(found, key=lambda time: found[time][0]) if found else float(result.x)
    return float(t), *found[t]


def held_tilts_deg(model, problem: TrajectoryProblem, q) -> np.ndarray | None:
    """The angle [deg] of the held object's up axis from H's target up-vector at each row of q
    (m, 7), or None unless the problem keeps it upright."""
    if not keeps_upright(problem):
        return None
    n_up = model.kinematics.forward(q).R_WG @ problem.up_axis_G
    target = np.asarray(problem.H.target_upvector, dtype=float)
    cosines = n_up @ (target / np.linalg.norm(target)) / np.linalg.norm(n_up, axis=1)
    return np.degrees(np.arccos(np.clip(cosines, -1.0, 1.0)))
