"""The MathematicalProgram of one trajectory solve (the paper's Sec. IV), built as a pure step.

Decision variables x are the waypoints of the Hermite trajectory after the start: q_1..q_n and
q'_1..q'_{n-1} (n = num_segments). The start (q_0, q'_0) is fixed to the robot's reference state and
q'_n = 0, so a replan continues the motion without a velocity jump. Configurations, velocities and
accelerations at fixed times are linear in x (trajectory.hermite_sampling_matrices).

`build_program` adds:

* joint position, velocity (and acceleration) limits for every t, as one linear constraint on each
  segment's Bezier control points (trajectory.segment_hull_matrices: a Bezier curve stays in the
  hull of its control points; q'' is linear per segment);
* C_smoothness as an exact quadratic (3 Gauss points per segment), each joint weighed by its time
  weight (model.joint_time_weights, mean 1), so the motion moves the joints that accelerate fast;
* a quadratic pull of the end to the goal IK's configuration (a reachable, fast goal), or a box
  constraint on it (a waypoint, `fixed_goal`);
* the terminal position as Drake's PositionConstraint, gripper_link within +-TERMINAL_BOX_FRACTION x
  target_tolerance per axis of the goal point;
* the position, orientation, up-vector, speed and repulsion terms as ONE vectorised Python cost
  (cost_functions.TrajectoryCost, Simpson's rule on samples_per_segment steps per segment);
* collision: in "constraint" mode (the default) configurations at the collision samples are extra
  variables tied to x by linear equalities, each under Drake's C++
  MinimumDistanceLowerBoundConstraint with the round's margin, in the context of its phase; in
  "penalty" mode the paper's squared-hinge cost (cost_functions.CollisionPenaltyCost).

The weights are H's times problem.TERM_SCALES. docs/design.md ("Planner") says why each choice.
"""

from __future__ import annotations

import itertools

import numpy as np
from pydrake.multibody.inverse_kinematics import MinimumDistanceLowerBoundConstraint, PositionConstraint
from pydrake.solvers import MathematicalProgram

from dgg_drake.planning.cost_functions import CollisionPenaltyCost, TrajectoryCost
from dgg_drake.planning.phases import PhaseContexts
from dgg_drake.planning.problem import (
    TERM_SCALES,
    TERMINAL_BOX_FRACTION,
    TrajectoryProblem,
    position_bounds,
    variable_bounds,
)
from dgg_drake.planning.trajectory import (
    HermiteTrajectory,
    gauss_samples,
    hermite_sampling_matrices,
    segment_hull_matrices,
    segment_samples,
)
from dgg_drake.planning.waypoints import WaypointMap
from dgg_drake.world import NUM_ARM_JOINTS

DIP_MARGIN_EXTRA = 0.005
"""The collision samples at a dip below the clearance margin (problem.margin_times) hold this much
more than the round's margin [m]."""
GOAL_PULL_WEIGHT = 10.0
"""Weight of the quadratic pull of the trajectory's end to the goal IK's configuration [1/rad^2]."""


def build_program(
    contexts: PhaseContexts, problem: TrajectoryProblem, knot_times, q0, v0, seed: HermiteTrajectory
) -> tuple[MathematicalProgram, np.ndarray]:
    """The MathematicalProgram of one solve, `seed` its initial guess; returns (prog, x).

    Args:
        contexts: The planner's contexts, configured for this plan (the constraints' contexts).
        problem: What to solve.
        knot_times: (n + 1,) waypoint times [s].
        q0, v0: (7,) the fixed start state [rad, rad/s].
        seed: The initial guess, a trajectory on knot_times from (q0, v0).
    """
    options, model = contexts.options, contexts.model
    samples = segment_samples(knot_times, problem.samples_per_segment)
    sample_times, sample_weights = samples.times, samples.weights
    collision_times = _collision_times(knot_times, problem.collision_samples_per_segment, problem.margin_times)
    uniform_samples = len(collision_times) - len(problem.margin_times)
    wmap = WaypointMap(knot_times, sample_times, q0, v0)
    prog = MathematicalProgram()
    x = prog.NewContinuousVariables(wmap.num_variables, "x")
    P, V = wmap.split(x)
    lower, upper = position_bounds(model, q0)
    box_lower, box_upper = variable_bounds(model, q0)
    vmax = np.maximum(model.velocity_upper, np.abs(v0))

    # Box bounds on the waypoints themselves, then limits at every sample (linear in x).
    prog.AddBoundingBoxConstraint(np.tile(box_lower, len(P)), np.tile(box_upper, len(P)), P.reshape(-1))
    prog.AddBoundingBoxConstraint(np.tile(-vmax, len(V)), np.tile(vmax, len(V)), V.reshape(-1))
    # Limits for every t, not only at samples: each segment is a Bezier curve inside the hull
    # of its control points (trajectory.segment_hull_matrices), so bounding the waypoints
    # (above) and the inner control points bounds q and q'; q'' is linear per segment, so its
    # values at the segment ends bound it.
    hull = segment_hull_matrices(knot_times)
    amax = np.maximum(model.acceleration_upper, 0.0)
    bounds = [("position_1", lower, upper), ("position_2", lower, upper)]
    bounds.append(("velocity_1", -vmax, vmax))
    if options.limit_accelerations:
        bounds += [("acceleration_start", -amax, amax), ("acceleration_end", -amax, amax)]
    # One linear constraint for all of them (one call into Drake instead of five).
    A_rows, low_rows, high_rows = [], [], []
    for name, low, high in bounds:
        A, b = wmap.combination_map(*hull[name])
        rows = np.tile(np.isfinite(low) & np.isfinite(high), wmap.n)
        A_rows.append(A[rows])
        low_rows.append(np.tile(low, wmap.n)[rows] - b[rows])
        high_rows.append(np.tile(high, wmap.n)[rows] - b[rows])
    prog.AddLinearConstraint(np.vstack(A_rows), np.concatenate(low_rows), np.concatenate(high_rows), x)
    use_sample_variables = problem.H.collision_weight > 0 and options.collision_mode == "constraint"

    # C_smoothness: the exact integral of q'^T M q' (3 Gauss points per segment) as a
    # quadratic, M the joints' time metric (mean 1): the motion the paths are retimed to
    # takes ~2 sqrt(d / a_max) per joint, so the optimiser moves the joints that accelerate
    # fast rather than the slow ones (the reported term stays |q'|^2).
    if problem.H.smoothness_weight > 0:
        w = problem.H.smoothness_weight * TERM_SCALES["smoothness"]
        _add_joint_energy(prog, x, model, knot_times, q0, v0, 1, w)
    # A path that is retimed to the acceleration limits is as fast as its bends allow: the
    # integral of q''^T M q'' spreads them out (docs/design.md, "the path's accelerations").
    if problem.path_acceleration_weight > 0:
        _add_joint_energy(prog, x, model, knot_times, q0, v0, 2, problem.path_acceleration_weight)

    # The end stays near the goal IK's configuration, which was chosen for a fast motion
    # (_solve_ik): the smoothness term alone would pull it back towards the start.
    if problem.goal is not None and problem.target_reachable:
        metric = model.joint_time_weights / model.joint_time_weights.mean()
        prog.AddQuadraticErrorCost(GOAL_PULL_WEIGHT * np.diag(metric), problem.goal, P[-1])

    if problem.fixed_goal:
        prog.AddBoundingBoxConstraint(problem.goal, problem.goal, P[-1])

    # The terminal position: a hard constraint at the IK goal point (the target if reachable).
    if problem.goal_position is not None:
        tolerance = TERMINAL_BOX_FRACTION * options.target_tolerance
        prog.AddConstraint(
            PositionConstraint(
                model.plant,
                model.plant.world_frame(),
                problem.goal_position - tolerance,
                problem.goal_position + tolerance,
                model.gripper_frame,
                np.zeros(3),
                contexts.constraint["transit"].plant_context,
            ),
            P[-1],
        )

    cost = TrajectoryCost(model, wmap, sample_weights, problem)
    if cost.active:
        prog.AddCost(cost, x, description="trajectory_terms")

    if problem.H.collision_weight > 0 and use_sample_variables:
        # Configurations at the collision samples as variables tied to x by linear equalities,
        # each under Drake's C++ minimum-distance constraint; the joint limits are their bounds.
        A_c, b_c = WaypointMap(knot_times, collision_times, q0, v0).linear_map(0)
        Y = prog.NewContinuousVariables(len(collision_times), NUM_ARM_JOINTS, "y")
        prog.AddLinearEqualityConstraint(np.hstack([np.eye(len(b_c)), -A_c]), b_c, np.concatenate([Y.reshape(-1), x]))
        prog.AddBoundingBoxConstraint(
            np.tile(np.maximum(lower, box_lower), len(collision_times)),
            np.tile(np.minimum(upper, box_upper), len(collision_times)),
            Y.reshape(-1),
        )
        # The samples at dips below the clearance margin hold DIP_MARGIN_EXTRA more than the round's
        # margin against every object in full (the transit context), also in the approach, where
        # the hand is still on its way: a re-solve moves the dip along the path a little.
        sample_contexts = [
            (c, problem.margin) for c in contexts.contexts_at(collision_times[:uniform_samples], problem)
        ]
        sample_contexts += [
            (
                contexts.constraint["start" if t <= problem.start_phase_end else "transit"],
                problem.margin + DIP_MARGIN_EXTRA,
            )
            for t in collision_times[uniform_samples:]
        ]
        collision = {}
        for row, (context, margin) in zip(Y, sample_contexts):
            key = (id(context), margin)
            if key not in collision:
                collision[key] = MinimumDistanceLowerBoundConstraint(
                    model.plant, margin, context.plant_context, None, options.influence_distance_offset
                )
            prog.AddConstraint(collision[key], row)
        prog.SetInitialGuess(
            Y,
            (A_c @ wmap.decision_vector(seed) + b_c).reshape(len(collision_times), NUM_ARM_JOINTS),
        )
    elif problem.H.collision_weight > 0:
        prog.AddCost(
            CollisionPenaltyCost(
                model,
                contexts.contexts_at(sample_times, problem),
                wmap,
                sample_weights,
                problem.margin,
                problem.collision_weight,
            ),
            x,
            description="collision",
        )
    prog.SetInitialGuess(x, np.clip(wmap.decision_vector(seed), *_flat_bounds(wmap, box_lower, box_upper, vmax)))
    return prog, x


def _flat_bounds(wmap: WaypointMap, box_lower, box_upper, vmax) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of x (positions in the box, velocities within +-vmax)."""
    lower = wmap.join(np.tile(box_lower, (wmap.n, 1)), np.tile(-vmax, (wmap.n - 1, 1)))
    upper = wmap.join(np.tile(box_upper, (wmap.n, 1)), np.tile(vmax, (wmap.n - 1, 1)))
    return lower, upper


def _add_joint_energy(prog, x, model, knot_times, q0, v0, derivative_order: int, weight: float) -> None:
    """Adds weight x the integral of q^(k)^T M q^(k) (k = derivative_order, 1 or 2; M the joints'
    time metric, mean 1) as an exact quadratic in x: 3 Gauss points per segment."""
    gauss_times, gauss_weights = gauss_samples(knot_times)
    wmap = WaypointMap(knot_times, gauss_times, q0, v0)
    D, d = wmap.combination_map(*hermite_sampling_matrices(knot_times, gauss_times, derivative_order))
    metric = model.joint_time_weights / model.joint_time_weights.mean()
    W = np.repeat(gauss_weights, NUM_ARM_JOINTS) * np.tile(metric, len(gauss_weights))
    DW = D.T * W
    prog.AddQuadraticCost(2 * weight * DW @ D, 2 * weight * DW @ d, weight * float(d @ (W * d)), x, is_convex=True)


def _collision_times(knot_times, per_segment: int, extra=()) -> np.ndarray:
    """per_segment equally spaced times in each segment, its end included, t_0 excluded (fixed),
    then the `extra` times."""
    uniform = [np.linspace(start, end, per_segment + 1)[1:] for start, end in itertools.pairwise(knot_times)]
    return np.concatenate([*uniform, np.asarray(extra, dtype=float)])
