"""Goal configurations: IK for gripper_link at a target, clear of everything by the margin.

`goal_configuration` is the planner's goal: first the IK closest to q0 without the collision
constraint (~1 ms), kept if it is clear by the margin; else IK with the collision constraint,
seeded at that solution, at q0 and at seeded random perturbations of it (at the ready pose first
when the arm is folded). For a target farther than ORIENTED_GOAL_DISTANCE from the empty gripper
the IKs also carry H's orientation and up-vector terms as costs (the initial guesses then end the
way those terms want) and the slowest joint's share of the motion (a goal chosen for a fast
motion), and so do far moves carrying an object to keep upright (UPRIGHT_CARRY_WEIGHT); other
short moves and moves with a held object keep the goal closest to q0. If no IK reaches
the target, the collision-free configuration closest to it (least squares), reported unreachable.
docs/design.md ("Planner: goals and initial guesses") has the measurements behind each choice.

Every function takes the planner's PhaseContexts; the IKs run in the approach phase's context.
"""

from __future__ import annotations

import numpy as np
from pydrake.math import RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import SnoptSolver

from dgg_drake.fetch import READY_ARM_POSITIONS
from dgg_drake.planning.phases import PhaseContexts
from dgg_drake.planning.problem import (
    TERMINAL_BOX_FRACTION,
    TrajectoryProblem,
    keeps_upright,
    position_bounds,
    variable_bounds,
)
from dgg_drake.world import NUM_ARM_JOINTS

ORIENTED_GOAL_DISTANCE = 0.3
"""A target farther than this from the gripper [m] gets a goal configuration whose IK includes the
orientation and up-vector terms."""
FOLDED_REACH = 0.3
"""The arm counts as folded (tucked, say) when gripper_link is horizontally this close to the
base's vertical axis [m]: its IK goals are then seeded at the ready pose."""
GOAL_TIME_WEIGHT = 1.0
"""Weight of the goal IK's slowest-joint term tau [1/(rad/s^2)] next to its 0.1-weighted
closeness to the start (see solve_ik)."""


def goal_configuration(contexts: PhaseContexts, q0, problem: TrajectoryProblem) -> tuple[np.ndarray, bool]:
    """An arm configuration at the target: (q_goal, whether gripper_link reaches the target).

    For q0 and then two seeded perturbations of it: a feasibility IK (position and collision
    constraints, near q0). For a target farther than ORIENTED_GOAL_DISTANCE from the empty
    gripper the IK also has the orientation and up-vector terms as costs, so that the initial
    guesses end in the orientation the trajectory will want (carrying, only an object to keep
    upright); for a short move, or carrying another object (whose strong up-vector term tilted
    the hand over the placed object, and the retreat from it then failed its checks), the goal
    stays closest to q0 and the trajectory optimiser turns the wrist as far as the terms ask
    (docs/design.md: measured both ways).
    If no oriented IK reaches the target (strong terms that fight the geometry), the same
    without the terms. If none reaches it, the collision-free
    configuration closest to it (least squares), so an unreachable target still gives a
    sensible motion.
    """
    far = is_far(contexts, q0, problem.target)
    # Carrying something to keep upright, the goal must hold it upright too: closest to q0, from a
    # start whose gripper does not point down, the cup ended 79 degrees over (issue 17).
    upright = keeps_upright(problem)
    oriented = far and (problem.holding is None or upright)
    H = problem.H
    aligned = H.orientation_weight > 0 or H.upvector_weight > 0

    def fast(terms_in_ik: bool) -> bool:
        # A far goal for the empty gripper is chosen for a fast motion unless orientation
        # terms choose it (carrying, the goal stays closest to q0: see above).
        return far and problem.holding is None and not (terms_in_ik and aligned)

    folded = is_folded(contexts, q0)
    position_only = None
    if not folded:
        # The position-only IK closest to q0 (~1 ms) is the usual answer for a short move; it
        # is kept if it is clear by the margin, which is all the collision-constrained IK adds
        # (that one took ~100 ms for the lift off a just-grasped or released object, starting
        # inside the margin).
        q_goal, reached = solve_ik(
            contexts,
            q0,
            q0,
            problem.target,
            problem,
            collision=False,
            terms=oriented,
            fast=fast(oriented),
        )
        if reached and (problem.H.collision_weight <= 0 or is_clear_goal(contexts, q_goal)):
            return q_goal, True
        position_only = q_goal if reached else None
    rng = np.random.default_rng(contexts.options.random_seed)
    guesses = [q0] + [q0 + rng.normal(scale=1.0, size=NUM_ARM_JOINTS) for _ in range(2)]
    if position_only is not None:
        # The collision-constrained IK from the position-only solution, which is already at
        # the target (measured on one problem: 378 -> 36 ms against seeding at q0).
        guesses.insert(0, position_only)
    if folded:
        # From a folded arm IK seeded at q0 starts deep in the robot's own geometry (measured
        # here: 40-280 ms per solve from tucked, ~6 ms from the ready pose). Otherwise q0
        # stays first, for a goal close to the arm's configuration.
        guesses.insert(0, READY_ARM_POSITIONS)
    # Strong orientation terms can keep SNOPT from reaching the target at all: then without.
    variants = [(terms, fast(terms)) for terms in ((True, False) if oriented else (False,))]
    if fast(False):
        variants.append((False, False))  # the fast goal's IK found nothing: the closest
    for terms_in_ik, fast_goal in variants:
        for guess in guesses:
            q_goal, reached = solve_ik(contexts, q0, guess, problem.target, problem, terms=terms_in_ik, fast=fast_goal)
            if reached:
                return q_goal, True
    return solve_ik(contexts, q0, q0, problem.target, problem, least_squares=True, terms=False)[0], False


def is_far(contexts: PhaseContexts, q0, target) -> bool:
    """Whether `target` is more than ORIENTED_GOAL_DISTANCE from gripper_link at q0."""
    p_start = contexts.model.gripper_pose(contexts.approach, q0).translation()
    return bool(np.linalg.norm(target - p_start) > ORIENTED_GOAL_DISTANCE)


def is_folded(contexts: PhaseContexts, q) -> bool:
    """Whether gripper_link at q is within FOLDED_REACH of the base's vertical axis."""
    p_WG = contexts.model.gripper_pose(contexts.approach, q).translation()
    p_BG = contexts.model.X_WB.inverse() @ p_WG
    return bool(np.linalg.norm(p_BG[:2]) < FOLDED_REACH)


def solve_ik(
    contexts: PhaseContexts,
    q0,
    guess,
    point,
    problem: TrajectoryProblem | None,
    least_squares: bool = False,
    collision: bool = True,
    terms: bool = True,
    fast: bool = False,
):
    """IK for gripper_link at `point`; returns (q, whether it is feasible and within tolerance).

    With `problem` None it is a plain position IK (no collision, no orientation terms). With
    `collision` False collisions are ignored; with `terms` False the problem's orientation and
    up-vector terms are left out (only closeness to q0 is a cost). With `fast` the slowest
    joint's share of the motion is a cost too (GOAL_TIME_WEIGHT).
    """
    options, model, context = contexts.options, contexts.model, contexts.approach
    ik = InverseKinematics(model.plant, context.plant_context, with_joint_limits=True)
    q, prog = ik.q(), ik.get_mutable_prog()
    world_frame = model.plant.world_frame()
    tolerance = TERMINAL_BOX_FRACTION * options.target_tolerance
    if least_squares:
        ik.AddPositionCost(model.gripper_frame, np.zeros(3), world_frame, point, 100.0 * np.eye(3))
    else:
        ik.AddPositionConstraint(model.gripper_frame, np.zeros(3), world_frame, point - tolerance, point + tolerance)
    if problem is not None:
        H = problem.H
        if H.collision_weight > 0 and collision:
            ik.AddMinimumDistanceLowerBoundConstraint(options.collision_margin, options.influence_distance_offset)
        if H.orientation_weight > 0 and terms:
            ik.AddOrientationCost(
                world_frame,
                RotationMatrix(problem.R_target),
                model.gripper_frame,
                RotationMatrix(),
                H.orientation_weight,
            )
        if H.upvector_weight > 0 and terms:
            ik.AddAngleBetweenVectorsCost(
                world_frame,
                H.target_upvector,
                model.gripper_frame,
                problem.up_axis_G,
                H.upvector_weight,
            )
    lower, upper = variable_bounds(model, q0)
    initial = np.clip(guess, lower, upper)
    if not fast:
        prog.AddQuadraticErrorCost(0.1 * np.eye(NUM_ARM_JOINTS), q0, q)
    else:
        # Closeness to q0 in time rather than in radians: a rest-to-rest move of d takes
        # ~2 sqrt(d / a_max) per joint, so joints with low acceleration limits weigh more.
        prog.AddQuadraticErrorCost(0.1 * np.diag(model.joint_time_weights), q0, q)
        # The slowest joint's share: min tau with |q_i - q0_i| <= tau a_max_i (the motion to
        # the goal then takes ~2 sqrt(tau) at best, as fast as a freely chosen goal).
        tau = prog.NewContinuousVariables(1, "tau")[0]
        acceleration = np.asarray(model.acceleration_upper, dtype=float)
        for i in range(NUM_ARM_JOINTS):
            prog.AddLinearConstraint(q[i] - q0[i] - acceleration[i] * tau <= 0)
            prog.AddLinearConstraint(q0[i] - q[i] - acceleration[i] * tau <= 0)
        prog.AddLinearCost(GOAL_TIME_WEIGHT * tau)
        initial = np.append(initial, np.max(np.abs(initial - q0) / acceleration))
    # Continuous joints within q0 +- 2 pi, or IK lets them wander by many turns.
    prog.AddBoundingBoxConstraint(lower, upper, q)
    result = SnoptSolver().Solve(prog, initial, None)
    q_goal = result.GetSolution(q)
    # Judged by the numbers, not the solver's status: a solution that is not certified
    # optimal (the orientation costs fighting the geometry) can still be a feasible goal.
    error = np.linalg.norm(model.gripper_pose(context, q_goal).translation() - point)
    feasible = error <= options.target_tolerance
    low, high = position_bounds(model, q0)
    feasible &= bool(np.all(q_goal >= low - 1e-6) and np.all(q_goal <= high + 1e-6))
    if feasible and collision and problem is not None and problem.H.collision_weight > 0:
        feasible &= is_clear_goal(contexts, q_goal)
    return q_goal, bool(feasible)


def is_clear_goal(contexts: PhaseContexts, q) -> bool:
    """Whether the arm at q is at least the collision margin from everything (as the goal's
    "approach" context counts it)."""
    margin = contexts.options.collision_margin
    clearance = contexts.model.min_clearances(contexts.approach, q[None], margin)[0]
    return bool(clearance[0] >= margin - 1e-4)


def upright_configuration(contexts: PhaseContexts, problem: TrajectoryProblem) -> np.ndarray | None:
    """A configuration with gripper_link at the ready pose's gripper point and the problem's
    orientation and up-vector terms as IK costs, clear by the margin; None if IK finds none.

    Seeded at fetch.READY_ARM_POSITIONS, then at two seeded random perturbations of it."""
    point = contexts.model.gripper_pose(contexts.approach, READY_ARM_POSITIONS).translation()
    rng = np.random.default_rng(contexts.options.random_seed)
    guesses = [READY_ARM_POSITIONS] + [
        READY_ARM_POSITIONS + rng.normal(scale=0.5, size=NUM_ARM_JOINTS) for _ in range(2)
    ]
    for guess in guesses:
        q, reached = solve_ik(contexts, READY_ARM_POSITIONS, guess, point, problem, terms=True)
        if reached:
            return q
    return None
