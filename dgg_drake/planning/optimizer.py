"""The trajectory optimiser of the paper's Sec. IV: min_Q sum_i w_i C_i(Q) s.t. joint limits, fast.

The program (one MathematicalProgram per solve):

* Decision variables x are the waypoints of the Hermite trajectory Q after the start: q_1..q_n and
  q'_1..q'_{n-1} (n = num_segments, 3 by default). The start (q_0, q'_0) is fixed to the robot's
  current reference state and q'_n = 0, so a replan continues the motion without a velocity jump.
* Configurations, velocities and accelerations at any fixed times are LINEAR in x
  (trajectory.hermite_sampling_matrices). Joint position, velocity and acceleration limits hold for
  EVERY t, not only at samples, as linear constraints on each segment's Bezier control points
  (trajectory.segment_hull_matrices: a Bezier curve stays in the hull of its control points; q'' is
  linear per segment). C_smoothness = int |q'|^2 dt is an exact quadratic cost (3-point
  Gauss-Legendre per segment).
* Position, orientation, up-vector, speed and repulsion terms are ONE vectorised Python cost over
  the whole trajectory: numpy forward kinematics of all quadrature samples at once
  (model.ArmKinematics), the terms of dgg_drake.costs.terms, and the analytic chain rule back to x.
  The integrals use Simpson's rule on `samples_per_segment` steps inside every segment.
  Measured alternative: Drake's C++ PositionCost / OrientationCost / AngleBetweenVectorsCost on the
  sampled-configuration variables solved ~30% faster, but from the same start converged to
  trajectories 2.3x costlier on the paper's terms (a cost on the samples reaches x only through
  the equality constraints' multipliers), and speed and repulsion have no C++ evaluator anyway.
* The terminal version of the position term is a hard constraint (an infinite weight next to the
  integral's position_weight): Drake's PositionConstraint puts gripper_link at the end within
  +-target_tolerance/10 per axis of the goal point, which is the target when an IK solution reaches
  it and otherwise the closest collision-free point (an unreachable target still gives a sensible
  motion, reported as a failure). Measured here: as a stiff terminal COST (W = 1000 s x
  position_weight) SNOPT needed ~240 evaluations and ~340 ms on the benchmark; as a constraint ~40
  evaluations and ~50 ms, with the same trajectory. The integral keeps the paper's weight and shapes
  how the arm approaches.
* Collision keeps Drake's C++ evaluator ("constraint" mode, the default): configurations at
  collision samples (spaced by the gripper's travel, see collision_sample_spacing) are extra
  decision variables tied to x by linear equalities, each under a
  MinimumDistanceLowerBoundConstraint with the safety margin as its bound; the joint position
  limits are their box bounds. The paper's penalty form,
  w_c * sum_s w_s sum_pairs max(0, margin - d)^2 with SceneGraph signed distances and
  gradients n.(J_A - J_B) (terms.collision_cost), is "penalty" mode; it is what the cost breakdown
  reports in both modes. Measured on the benchmark, penalty mode needs several times more SNOPT
  evaluations (the squared hinge is a poorly scaled cost) and is ~3x slower (120 vs 40 ms).
  Each sample is checked in the context of its phase of the motion (model.PHASES): "start" in the
  first segment (longer for the constraints while a retreat leaves the object the hand straddles,
  see _phase_times), "approach" in the last approach_fraction of the duration, "transit" between.

The weights of H are multiplied by TERM_SCALES (the collision term's natural size is ~1e-5 m^2 s,
the others' ~1), so that H's default weights of 1 are meaningful.

Timing (duration T): the end-effector path is estimated as the straight line from the gripper to the
target; T = 1.5 * length / H.max_speed (1.5 = peak/average speed of a rest-to-rest cubic, so the
gripper's peak speed is about max_speed), at least 1.5 * max_i |q_goal_i - q0_i| / (0.8 vmax_i) and
sqrt(6 |q_goal_i - q0_i| / (0.8 amax_i)) for the rest-to-rest joint-space motion to the IK goal
within the velocity and acceleration limits, at least min_duration, at most max_duration. That T
only shapes the path: with PlannerOptions.time_optimal (default) the checked path is then retimed
as fast as 0.9 x the joint velocity and acceleration limits allow, "slowly" a cap on the gripper's
speed (planning.timing, Drake's Toppra). So that the retimed motion is short, the smoothness term
weighs each joint by 1 / its acceleration limit, and a far goal's IK also minimises the slowest
joint's share max_i |q_i - q0_i| / a_max_i, the trajectory's end pulled to it.

Robot-robot pairs are not in the start and transit collision constraints (the dense check keeps
them; when it fails on one, the plan re-solves with them), and a pair excused at the start may not
get deeper than it was there.

The goal configuration is an IK solution at the target: first the IK closest to q0 without the
collision constraint (~1 ms), kept if it is clear of everything by the margin; else IK with it,
seeded at q0, then at random perturbations of it (at the ready pose first when the arm is folded).
For a target more than ORIENTED_GOAL_DISTANCE from the empty gripper these IKs also carry the
orientation and up-vector terms as costs, so the initial guesses end the way those terms want.
Measured: on the benchmark 51 -> 27 ms, total cost 3.08 -> 2.50; on the scenarios' 68 plans
(replayed) mean 106 -> 92 ms, summed cost -8%, the same successes. For short moves it made plans
slower and costlier (the goal turned away from q0), so they keep the goal closest to q0.

Solver settings: SNOPT with major optimality tolerance 1e-2 and feasibility tolerance 1e-4
(PlannerOptions). Measured on the plans of all scenarios (replayed one by one): optimality 1e-3
-> 1e-2 took the mean plan time from 443 to 265 ms (70 plans), feasibility 1e-6 -> 1e-4 from 164
to 107 ms (68 plans), with the same successes and the same costs to ~1%. The tighter settings
spent their time after the trajectory had stopped changing (e.g. 30 major iterations at a merit
function constant to 8 digits, infeasibility stuck at 1.5e-4, unfolding from tucked with a cube).

Initial guesses ("starts", in the default order): `ready` (only when the arm must unfold, some
joint moving more than UNFOLD_DISTANCE: rest-to-rest through fetch.READY_ARM_POSITIONS, over the
table, instead of sweeping the hand low in front of the robot; measured on three of the
scenarios' unfolds from tucked: 135-280 ms against 400-3800 ms with `straight` first), `straight`
(rest-to-rest line in joint space from q0 to an IK solution at the target), `lifted` (through an
IK solution 15 cm above the middle of the gripper's straight path), `ik_variant` (to a second IK
solution from a random seed); `hold` (stay at q0) on request.
A folded arm at rest plans through an unfold waypoint instead (planning.unfold), the direct
problem being the fallback (and the other way round from any start far from the ready pose).
Each solution is checked densely (every check_spacing of gripper travel, at most check_time_step
apart, refined around the closest approaches); if it collides, the margin is raised by 5 mm, the
collision sampling doubled (at most 16 per segment) and the collision weight multiplied by 10, and
it is re-solved from itself, at most max_collision_rounds times (the paper's loop). With
stop_at_first_success (default) the first start whose result passes every check wins, else the
best (feasible, converged, cheapest).
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse  # noqa: F401  (pydrake imports it lazily in the first solve: ~0.3 s here)
from pydrake.autodiffutils import AutoDiffXd, ExtractGradient, ExtractValue
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RotationMatrix
from pydrake.multibody.inverse_kinematics import (
    InverseKinematics,
    MinimumDistanceLowerBoundConstraint,
    PositionConstraint,
)
from pydrake.solvers import (
    IpoptSolver,
    MathematicalProgram,
    SnoptSolver,
    SolutionResult,
    SolverOptions,
)

from dgg_drake.costs import terms
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.fetch import GRIPPER_UP_AXIS_G, READY_ARM_POSITIONS
from dgg_drake.planning.model import (
    PHASES,
    PlanningContext,
    PlanningModel,
    SceneConfiguration,
    box_contains,
)
from dgg_drake.planning.options import (  # noqa: F401  (re-exported: SOLVERS, START_NAMES)
    COLLISION_MODES,
    SOLVERS,
    START_NAMES,
    PlannerOptions,
)
from dgg_drake.planning.results import DenseCheck, PlanResult, StartReport
from dgg_drake.planning.timing import retime_to_limits
from dgg_drake.planning.trajectory import (
    HermiteTrajectory,
    segment_hull_matrices,
    segment_samples,
)
from dgg_drake.planning.unfold import may_unfold, plan_through_waypoint
from dgg_drake.planning.waypoints import WaypointMap
from dgg_drake.world import NUM_ARM_JOINTS, World

SLOWING_START_SPEED = 0.02
"""A plan is slowed down in time only if no joint moves faster than this at its start [rad/s]."""

BRAKING_START_SPEED = 0.05
"""A start whose gripper moves towards the target faster than this [m/s] may get a duration
shorter than min_duration: the time to brake to rest there (MotionPlanner._braking_duration)."""

NOMINAL_SPEED = 0.25
"""End-effector speed [m/s] that times a plan outside a speed zone."""

TERM_SCALES = {
    "collision": 1e4,  # [1/(m^2 s)]: a 5 mm margin violation held for 0.1 s then costs ~0.025
    "smoothness": 1.0,
    "position": 1.0,
    "orientation": 1.0,
    "upvector": 1.0,
    "speed": 1.0,
    "repulsion": 1.0,
}
"""Effective weight of term i = H's weight_i * TERM_SCALES[i]."""

UNFOLD_DISTANCE = 1.5
"""A start whose largest joint motion to the goal exceeds this [rad] is an unfolding (from tucked,
say): the "ready" initial guess then goes through fetch.READY_ARM_POSITIONS."""
ORIENTED_GOAL_DISTANCE = 0.3
"""A target farther than this from the gripper [m] gets a goal configuration whose IK includes the
orientation and up-vector terms (see MotionPlanner._goal_configuration)."""
FOLDED_REACH = 0.3
"""The arm counts as folded (tucked, say) when gripper_link is horizontally this close to the
base's vertical axis [m]: its IK goals are then seeded at the ready pose."""
CHECKED_START_CONTACT_DISTANCE = 0.002
"""Pairs closer than this at the start [m] are start contacts for the dense checks (for the
constraints, pairs closer than the collision margin are)."""
CONTACT_DEEPENING_TOLERANCE = 0.002
"""An excused start contact may get this much deeper than at the start [m] (the hand leaving a
support it rests on rotates its corner a little into it)."""
REFINED_MINIMA = 4
"""The dense check re-samples 8 times finer around this many of its closest clearance minima."""
REPORT_SAMPLES_PER_SEGMENT = 4
"""Samples per segment of the reported cost breakdown (the optimiser uses samples_per_segment)."""
TERMINAL_BOX_FRACTION = 0.1
"""The terminal constraint's box is +-(this x target_tolerance) per axis around the goal point."""
GOAL_TIME_WEIGHT = 1.0
"""Weight of the goal IK's slowest-joint term tau [1/(rad/s^2)] next to its 0.1-weighted
closeness to the start (see MotionPlanner._solve_ik)."""
GOAL_PULL_WEIGHT = 10.0
"""Weight of the quadratic pull of the trajectory's end to the goal IK's configuration [1/rad^2]."""
_KINEMATIC_TERMS = ("position", "orientation", "upvector", "speed", "repulsion")
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(3)


@dataclass(frozen=True)
class _Problem:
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


class TrajectoryCost:
    """The vectorised non-collision cost terms of one trajectory, as a function of x.

    One call evaluates every sample: numpy forward kinematics of all sampled configurations, the
    terms of dgg_drake.costs.terms, and the chain rule back to x through the Jacobians.

    Args:
        model: The planning model (for its kinematics).
        waypoint_map: Sampling of the trajectory (quadrature samples).
        sample_weights: (m,) quadrature weights [s].
        problem: The problem's H and targets.
    """

    def __init__(self, model: PlanningModel, waypoint_map: WaypointMap, sample_weights, problem: _Problem):
        self.model = model
        self.map = waypoint_map
        self.weights = np.asarray(sample_weights, dtype=float)
        self.problem = problem
        H = problem.H
        self.effective = {name: getattr(H, f"{name}_weight") * TERM_SCALES[name] for name in terms.TERM_NAMES}
        if problem.target is None:
            self.effective["position"] = 0.0
        if len(H.repulsion_sources) == 0:
            self.effective["repulsion"] = 0.0
        self.active = any(self.effective[name] > 0 for name in _KINEMATIC_TERMS)

    def terms_at(self, q, qdot, weights, gradients: bool = True):
        """Unweighted C_i at samples, and (optionally) the weighted total's gradients.

        Args:
            q, qdot: (m, 7) sampled configurations and velocities.
            weights: (m,) quadrature weights [s].
            gradients: Whether to compute the gradients.

        Returns:
            (dict name -> unweighted C_i of the active terms, d total / d q (m, 7) or None,
            d total / d q' (m, 7) or None).
        """
        H, problem, effective = self.problem.H, self.problem, self.effective
        kin = self.model.kinematics.forward(q)
        values = {}
        g_p = np.zeros((len(q), 3))  # d total / d p_ee
        g_w = np.zeros((len(q), 3))  # d total / d (world-frame rotation of the end effector)
        g_v = np.zeros((len(q), 3))  # d total / d v_ee
        if effective["position"] > 0:
            values["position"], grad = terms.position_cost(weights, kin.p_WG, problem.target)
            g_p += effective["position"] * grad
        if effective["orientation"] > 0:
            values["orientation"], grad = terms.orientation_cost(weights, kin.R_WG, problem.R_target)
            g_w += effective["orientation"] * grad
        if effective["upvector"] > 0:
            n_up = kin.R_WG @ problem.up_axis_G
            values["upvector"], grad = terms.upvector_cost(weights, n_up, H.target_upvector)
            g_w += effective["upvector"] * grad
        if effective["speed"] > 0:
            v = kin.translational_velocity(qdot)
            values["speed"], grad_v, grad_p = terms.speed_cost(
                weights, v, H.target_velocity, kin.p_WG, H.speed_zone_center, H.speed_zone_radius
            )
            g_v += effective["speed"] * grad_v
            g_p += effective["speed"] * grad_p
        if effective["repulsion"] > 0:
            values["repulsion"], grad = terms.repulsion_cost(
                weights, kin.p_WG, H.repulsion_sources, H.repulsion_constant
            )
            g_p += effective["repulsion"] * grad
        if not gradients:
            return values, None, None
        grad_q = (g_p[:, None, :] @ kin.Jv)[:, 0] + (g_w[:, None, :] @ kin.Jw)[:, 0]
        grad_qdot = (g_v[:, None, :] @ kin.Jv)[:, 0]
        if effective["speed"] > 0:
            grad_q += kin.translational_velocity_gradient(qdot, g_v)
        return values, grad_q, grad_qdot

    def value_and_gradient(self, x) -> tuple[float, np.ndarray]:
        """The weighted sum of the terms and its gradient (num_variables,) with respect to x."""
        q, qdot = self.map.positions(x), self.map.velocities(x)
        values, grad_q, grad_qdot = self.terms_at(q, qdot, self.weights)
        total = sum(self.effective[name] * value for name, value in values.items())
        return float(total), self.map.pull_back(grad_q, grad_qdot)

    def __call__(self, x):
        return _as_drake_cost(self.value_and_gradient, x)


class CollisionPenaltyCost:
    """The paper's collision term w_c sum_s w_s sum_pairs max(0, margin - d)^2 as a function of x.

    Args:
        model: The planning model.
        contexts: One configured PlanningContext per sample (the start segment's tolerates the
            start contacts).
        waypoint_map, sample_weights: The sampling.
        margin: Safety margin [m].
        weight: Effective weight.
    """

    def __init__(
        self,
        model: PlanningModel,
        contexts,
        waypoint_map: WaypointMap,
        sample_weights,
        margin,
        weight,
    ):
        self.model, self.contexts, self.map = model, list(contexts), waypoint_map
        self.weights = np.asarray(sample_weights, dtype=float)
        self.margin, self.weight = float(margin), float(weight)

    def penetrations(self, q, with_gradients: bool = True):
        """(sample index (N,), distances (N,), gradients (N, 7)) of the pairs within the margin."""
        indices, distances, gradients = [], [], []
        for context in {id(c): c for c in self.contexts}.values():
            rows = np.array([i for i, c in enumerate(self.contexts) if c is context])
            pairs = self.model.signed_distances(context, q[rows], self.margin, with_gradients)
            indices.append(rows[pairs.sample_index])
            distances.append(pairs.distances)
            gradients.append(pairs.gradients)
        return np.concatenate(indices), np.concatenate(distances), np.concatenate(gradients)

    def value(self, q) -> float:
        sample_index, distances, _ = self.penetrations(q, with_gradients=False)
        return terms.collision_cost(self.weights, sample_index, distances, self.margin)[0]

    def value_and_gradient(self, x) -> tuple[float, np.ndarray]:
        q = self.map.positions(x)
        sample_index, distances, gradients = self.penetrations(q)
        value, d_distance = terms.collision_cost(self.weights, sample_index, distances, self.margin)
        grad_q = np.zeros_like(q)
        np.add.at(grad_q, sample_index, d_distance[:, None] * gradients)
        return self.weight * value, self.weight * self.map.pull_back(grad_q)

    def __call__(self, x):
        return _as_drake_cost(self.value_and_gradient, x)


def _as_drake_cost(value_and_gradient, x):
    """Adapts a numpy (value, gradient) function to MathematicalProgram's float/AutoDiffXd calls."""
    if x.dtype != object:
        return value_and_gradient(x)[0]
    value, gradient = value_and_gradient(ExtractValue(x).reshape(-1))
    return AutoDiffXd(value, ExtractGradient(x).T @ gradient)


class MotionPlanner:
    """Plans arm trajectories in a World with the paper's cost terms.

    Build one per robot placement; `plan()` reuses its planning model while the World's objects keep
    their names (their poses may change) and rebuilds it otherwise.

    Args:
        world: The scene (objects, robot base pose and torso height).
        options: PlannerOptions (defaults if None).
    """

    def __init__(self, world: World, options: PlannerOptions | None = None):
        options = options or PlannerOptions()
        self.options = options
        self._build_model(world)
        self._solver = SnoptSolver() if options.solver == "snopt" else IpoptSolver()
        self._solver_options = SolverOptions()
        if options.solver == "snopt":
            snopt = SnoptSolver.id()
            self._solver_options.SetOption(snopt, "Major iterations limit", options.max_iterations)
            self._solver_options.SetOption(snopt, "Major optimality tolerance", options.optimality_tolerance)
            self._solver_options.SetOption(snopt, "Major feasibility tolerance", options.feasibility_tolerance)
        else:
            ipopt = IpoptSolver.id()
            self._solver_options.SetOption(ipopt, "max_iter", options.max_iterations)
            self._solver_options.SetOption(ipopt, "tol", 1e-5)
            self._solver_options.SetOption(ipopt, "acceptable_tol", options.optimality_tolerance)
            self._solver_options.SetOption(ipopt, "acceptable_iter", 5)
            self._solver_options.SetOption(ipopt, "print_level", 0)

    def _build_model(self, world: World) -> None:
        self.model = PlanningModel(world, self.options.finger_position)
        acceleration = np.asarray(self.model.acceleration_upper, dtype=float)
        self._joint_time_weights = acceleration.max() / acceleration
        # One context per phase of a motion (model.PHASES) for the constraints, where supports are
        # lowered by the margin (the margin to them becomes "touching, not penetrating"), and one
        # for the final checks, with the real geometry (transit has no lowering: one context).
        # The constraints of the start and transit phases leave the robot's links against each
        # other to the dense check (re-solving with them only when it fails: measured 1.8x
        # faster plans); the approach context, which the goal IK uses too, keeps them.
        self._contexts = {phase: self.model.create_context() for phase in PHASES}
        self._check_contexts = {phase: self.model.create_context() for phase in PHASES}

    def _configure(self, world, q0, holding, target, margin: float, self_collision: bool = False) -> SceneConfiguration:
        """Configures every context for this plan; returns the scene's summary."""
        straddled = self._straddled_objects(world, q0)
        configured = {}
        for phase in PHASES:
            configured[phase] = self.model.configure(
                self._contexts[phase],
                world,
                q0,
                holding,
                target,
                margin,
                phase=phase,
                support_allowance=margin,
                self_collision=self_collision or phase == "approach",
            )
            if phase == "transit":
                self.model.configure(self._check_contexts[phase], world, q0, holding, target, margin)
            else:
                # The checks excuse only the pairs already touching at the start, not every pair
                # within the margin: a finger 1 cm above the table at a replan must not be carried
                # into it by the arm's momentum unseen (measured: 3 mm, between two samples). The
                # object between the fingers at a release is excused within the margin, as the
                # constraints excuse it.
                self.model.configure(
                    self._check_contexts[phase],
                    world,
                    q0,
                    holding,
                    target,
                    CHECKED_START_CONTACT_DISTANCE,
                    phase=phase,
                    straddled=straddled,
                    straddled_margin=margin,
                )
        lowered = set(configured["start"].lowered_supports) | set(configured["approach"].lowered_supports)
        return replace(
            configured["approach"],
            start_contacts=configured["start"].start_contacts,
            lowered_supports=tuple(sorted(lowered)),
        )

    @property
    def solver_options(self) -> SolverOptions:
        """The SolverOptions every trajectory solve uses."""
        return self._solver_options

    @property
    def context(self) -> PlanningContext:
        """The context the optimiser's constraints and checks evaluate in (configured by plan())."""
        return self._contexts["transit"]

    def _contexts_at(self, times, problem: _Problem, check: bool = False) -> list[PlanningContext]:
        """The collision context of each time: "start" up to problem.start_phase_end (the first
        segment for the checks), "approach" from problem.approach_phase_start, "transit" in between
        (the check contexts, with the real geometry, if `check`)."""
        contexts = self._check_contexts if check else self._contexts
        start_end = problem.checked_start_phase_end if check else problem.start_phase_end
        chosen = []
        for t in times:
            if t <= start_end:
                chosen.append(contexts["start"])
            elif t >= problem.approach_phase_start:
                chosen.append(contexts["approach"])
            else:
                chosen.append(contexts["transit"])
        return chosen

    def _phase_times(self, world, knot_times, q0, goal, start_contacts) -> tuple[float, float]:
        """(start_phase_end, approach_phase_start) of a plan [s].

        The start phase of the constraints is the first segment, longer if the straight
        rest-to-rest motion to the goal needs longer to leave the start contacts with an object the
        hand straddles (gripper_link's origin inside its box, as after a release: the fingers
        around it during a short retreat): it lasts until that motion has those pairs at the
        margin again, at most until the approach. Without it the margin constraints there make
        the program infeasible (SNOPT ran to its iteration limit, ~1 s). Other start contacts (a
        support under the fingertips, a held object against the torso in a tucked start) do not
        extend it: the arm must leave them within the first segment. The dense checks count every
        pair from the end of the first segment on, with the real geometry. The approach is the
        last approach_fraction.
        """
        options = self.options
        approach_start = knot_times[-1] * (1.0 - options.approach_fraction)
        start_end = knot_times[1]
        straddled = {f"object_{name}" for name in self._straddled_objects(world, q0)}
        start_contacts = [
            pair for pair in start_contacts if any(name.split("::")[-1] in straddled for name in pair.split("|"))
        ]
        if start_contacts:
            s = np.linspace(0.0, 1.0, 21)
            straight = q0 + (3 * s**2 - 2 * s**3)[:, None] * (goal - q0)
            pairs = self.model.signed_distances(
                self._contexts["transit"], straight, options.collision_margin, with_gradients=False
            )
            touching = [i for i, name in zip(pairs.sample_index, pairs.names) if name in start_contacts]
            if touching:
                last = min(max(touching) + 1, len(s) - 1)
                start_end = max(start_end, s[last] * knot_times[-1])
        return min(start_end, approach_start), approach_start

    def _straddled_objects(self, world, q0) -> tuple[str, ...]:
        """The objects whose box holds gripper_link's origin at q0 (+1 cm): what the fingers are
        around (a just-released object, one about to be grasped)."""
        p_WG0 = self.model.gripper_pose(self._contexts["transit"], q0).translation()
        return tuple(obj.name for obj in world.objects if box_contains(obj, p_WG0, inflate=0.01))

    def _start_contact_deepening(self, q0, q) -> list[tuple[float, str]] | None:
        """Per row of q, (how much deeper than at q0 the deepest excused start contact is [m],
        its pair), or None when no pair touches at q0. Measured in the transit check context,
        where nothing is excused."""
        context = self._check_contexts["transit"]
        horizon = CHECKED_START_CONTACT_DISTANCE
        at_start = self.model.signed_distances(context, q0[None], horizon, with_gradients=False)
        start = dict(zip(at_start.names, at_start.distances))
        if not start or len(q) == 0:
            return None if not start else []
        pairs = self.model.signed_distances(context, q, horizon, with_gradients=False)
        worst = [(0.0, "")] * len(q)
        for row, name, distance in zip(pairs.sample_index, pairs.names, pairs.distances):
            # The hand may close on what it grasps and brush what it lets go of or lifts off.
            if name in start and not self.model.involves_hand(name):
                deeper = min(start[name], 0.0) - distance - CONTACT_DEEPENING_TOLERANCE
                if deeper > worst[row][0]:
                    worst[row] = (float(deeper), name)
        return worst

    def _min_clearances(self, q, times, problem: _Problem, horizon) -> tuple[np.ndarray, list[str]]:
        """model.min_clearances at each (q, time), each in its check context (real geometry)."""
        contexts = self._contexts_at(times, problem, check=True)
        clearances, closest = np.empty(len(q)), [""] * len(q)
        for context in self._check_contexts.values():
            rows = [i for i, c in enumerate(contexts) if c is context]
            if rows:
                values, names = self.model.min_clearances(context, q[rows], horizon)
                clearances[rows] = values
                for row, name in zip(rows, names):
                    closest[row] = name
        return clearances, closest

    # ------------------------------------------------------------------ the public call
    def plan(
        self,
        world: World,
        H: CostParameters,
        q0,
        v0=None,
        holding: str | None = None,
        warm_start: HermiteTrajectory | None = None,
    ) -> PlanResult:
        """Optimises a trajectory from (q0, v0) for the cost parameters H.

        A folded arm at rest (tucked, say) unfolds through a waypoint first (planning.unfold:
        two legs joined into one trajectory); when that fails, and whenever a direct plan from far
        from the ready pose fails, the other is tried.

        Args:
            world: The scene now (object poses; if its objects, base pose or torso height differ
                from the planner's, the planning model is rebuilt).
            H: The cost parameters; a position_weight of 0 means "no target".
            q0: (7,) start configuration [rad] (the reference state, for continuity).
            v0: (7,) start velocity [rad/s]; zeros if None.
            holding: Name of the held object (it moves with the gripper in collision checks and its
                up axis is the up-vector), or None.
            warm_start: The rest of the running plan from (q0, v0) on (local times from 0), or
                None: the first initial guess is then that path, bent to end at the new goal.

        Returns:
            A PlanResult. A failure (unreachable target, no collision-free solution) is a result
            with success False and a message, never an exception.

        Raises:
            ValueError: q0/v0 of the wrong shape or not finite, or `holding` names no object.
        """
        q0 = _checked_vector(q0, "q0")
        v0 = np.zeros(NUM_ARM_JOINTS) if v0 is None else _checked_vector(v0, "v0")
        if not self.model.is_compatible(world):
            self._build_model(world)
        folded_at_rest = H.position_weight > 0 and float(np.max(np.abs(v0))) < 1e-3 and self._is_folded(q0)
        if folded_at_rest:
            # Unfolding from a folded arm: through the waypoint first (measured from tucked: 0.9 s
            # for both legs against 6-25 s for one direct plan, which failed on a held cube).
            unfolded = plan_through_waypoint(self, world, H, q0, holding, None)
            if unfolded.success:
                return unfolded
        direct = self.plan_direct(world, H, q0, v0, holding, warm_start)
        if direct.success or folded_at_rest or not may_unfold(direct, q0, v0):
            return direct
        return plan_through_waypoint(self, world, H, q0, holding, direct)

    def plan_to_configuration(
        self, world: World, H: CostParameters, q0, goal, holding: str | None = None
    ) -> PlanResult:
        """A rest-to-rest trajectory from q0 that ends exactly at the configuration `goal` (7,)
        [rad], H's target ignored (its other terms, e.g. upright and slowly, kept)."""
        q0, goal = _checked_vector(q0, "q0"), _checked_vector(goal, "goal")
        H = replace(H, position_weight=0.0, orientation_weight=0.0)
        return self.plan_direct(world, H, q0, np.zeros(NUM_ARM_JOINTS), holding, None, goal_configuration=goal)

    def upright_waypoint(self, world: World, H: CostParameters, q0, holding: str) -> np.ndarray | None:
        """A waypoint near the ready pose with the held object as H's up-vector term wants it
        (its gripper point the ready pose's), clear by the margin; None if IK finds none.

        A held object whose grasp was taken in another pose (tucked, say) is not upright at the
        ready pose; the motion on from there would have to turn the wrist a long way."""
        q0 = _checked_vector(q0, "q0")
        scene = self._configure(world, q0, holding, None, self.options.collision_margin)
        problem = _Problem(
            H=H,
            target=None,
            R_target=np.eye(3),
            up_axis_G=scene.X_GO.rotation().matrix()[:, 2],
            samples_per_segment=self.options.samples_per_segment,
            collision_samples_per_segment=2,
            margin=self.options.collision_margin,
            collision_weight=H.collision_weight * TERM_SCALES["collision"],
            holding=holding,
        )
        point = self.model.gripper_pose(self._contexts["approach"], READY_ARM_POSITIONS).translation()
        rng = np.random.default_rng(self.options.random_seed)
        guesses = [READY_ARM_POSITIONS] + [
            READY_ARM_POSITIONS + rng.normal(scale=0.5, size=NUM_ARM_JOINTS) for _ in range(2)
        ]
        for guess in guesses:
            q, reached = self._solve_ik(READY_ARM_POSITIONS, guess, point, problem, terms=True)
            if reached:
                return q
        return None

    def plan_direct(self, world, H, q0, v0, holding, warm_start, goal_configuration=None) -> PlanResult:
        """plan() without the unfold waypoint (q0, v0 checked); with `goal_configuration`, to that q."""
        started = time.perf_counter()
        options = self.options
        if not self.model.is_compatible(world):
            self._build_model(world)
        target = np.array(H.target_position, dtype=float) if H.position_weight > 0 else None
        scene = self._configure(world, q0, holding, target, options.collision_margin)
        up_axis_G = GRIPPER_UP_AXIS_G
        if holding is not None:
            up_axis_G = scene.X_GO.rotation().matrix()[:, 2]
        problem = _Problem(
            H=H,
            target=target,
            R_target=RotationMatrix(Quaternion(H.target_orientation)).matrix(),
            up_axis_G=up_axis_G,
            samples_per_segment=options.samples_per_segment,
            collision_samples_per_segment=2,
            margin=options.collision_margin,
            collision_weight=H.collision_weight * TERM_SCALES["collision"],
            holding=holding,
        )
        goal = q0.copy()
        if target is not None:
            goal, reachable = self._goal_configuration(q0, problem)
            goal_position = (
                target if reachable else self.model.gripper_pose(self._contexts["approach"], goal).translation()
            )
            problem = replace(
                problem,
                goal_position=goal_position,
                target_reachable=reachable,
                goal=goal if holding is None and self._is_far(q0, target) else None,
            )
        elif goal_configuration is not None:
            goal = np.array(goal_configuration, dtype=float)
            problem = replace(problem, goal=goal, fixed_goal=True)
        duration = self._duration(q0, goal, H, target, v0)
        knot_times = np.linspace(0.0, duration, options.num_segments + 1)
        start_end, approach_start = self._phase_times(world, knot_times, q0, goal, scene.start_contacts)
        problem = replace(
            problem,
            start_phase_end=start_end,
            checked_start_phase_end=knot_times[1],
            approach_phase_start=approach_start,
        )

        # A target no collision-free IK solution reaches cannot be planned to: one start and no
        # re-solve rounds give the closest sensible motion for the report, in a fraction of the
        # time (measured here: 9 s for every start and round on move_around_obstacle_guided).
        unreachable = target is not None and not problem.target_reachable
        max_rounds = 0 if unreachable else options.max_collision_rounds
        reports, best, best_key = [], None, None
        self_collision = False
        seeds = self._start_trajectories(knot_times, q0, v0, goal, problem)
        if warm_start is not None and warm_start.duration() > 0:
            seeds = itertools.chain([("running", _bent_to(warm_start, knot_times, v0, goal))], seeds)
        for name, seed in seeds:
            solve_started = time.perf_counter()
            start_problem = replace(problem, collision_samples_per_segment=self._collision_samples_per_segment(seed))
            x, solution_result = self._solve(start_problem, knot_times, q0, v0, seed)
            evaluation = self._evaluate(start_problem, knot_times, q0, v0, x, solution_result)
            # The paper's loop: if the dense check finds a collision, make collisions costlier
            # (larger margin, denser collision samples, higher penalty weight) and re-solve from
            # this solution, a warm start that is much cheaper than the next initial guess.
            rounds = 0
            while evaluation.collides and rounds < max_rounds:
                rounds += 1
                if not self_collision and self.model.is_self_pair(evaluation.closest_pair):
                    # The robot against itself: the constraints take those pairs from now on.
                    self_collision = True
                else:
                    start_problem = replace(
                        start_problem,
                        collision_samples_per_segment=min(2 * start_problem.collision_samples_per_segment, 16),
                        margin=start_problem.margin + 0.005,
                        collision_weight=10.0 * start_problem.collision_weight,
                    )
                # The supports' allowance follows the margin (touching stays legal).
                self._configure(world, q0, holding, target, start_problem.margin, self_collision)
                previous = WaypointMap(knot_times, [0.0], q0, v0).trajectory(x)
                x_new, result_new = self._solve(start_problem, knot_times, q0, v0, previous)
                evaluation_new = self._evaluate(start_problem, knot_times, q0, v0, x_new, result_new)
                if evaluation_new.violation <= evaluation.violation:
                    x, evaluation = x_new, evaluation_new
            if rounds:
                self._configure(world, q0, holding, target, options.collision_margin, self_collision)
            reports.append(
                StartReport(
                    name,
                    evaluation.solver_success,
                    evaluation.feasible,
                    evaluation.total,
                    time.perf_counter() - solve_started,
                    rounds,
                )
            )
            # Feasible (by the numbers) first, then converged, then least violation, then cost.
            key = (
                not evaluation.feasible,
                not evaluation.solver_success,
                evaluation.violation,
                evaluation.total,
            )
            if best_key is None or key < best_key:
                best, best_key = (name, x, evaluation, rounds), key
            # A feasible plan ends the search (a replan must be quick; the solver status only
            # says whether it certified optimality). With an unreachable target no start can pass;
            # one that passes everything else will do.
            good_enough = evaluation.feasible or (not problem.target_reachable and evaluation.feasible_but_target)
            if (good_enough and options.stop_at_first_success) or unreachable:
                break
        name, x, evaluation, rounds = best
        trajectory = WaypointMap(knot_times, [0.0], q0, v0).trajectory(x)
        start_phase_end = problem.checked_start_phase_end
        retimed = None
        if options.time_optimal:
            retimed = retime_to_limits(
                self.model,
                trajectory,
                H,
                v0,
                approach_speed=options.approach_speed,
                slow_near=[obj for obj in world.objects if obj.name != holding],
            )
        if retimed is not None:
            start_phase_end = float(np.interp(start_phase_end, *retimed.path_times))
            trajectory, duration = retimed.trajectory, retimed.trajectory.duration()
        else:
            trajectory, slowed = self._slowed_for_speed_limit(trajectory, H, v0)
            duration *= slowed

        message = evaluation.message
        if problem.target is not None and not problem.target_reachable and not evaluation.feasible:
            message = f"target {problem.target.tolist()} is out of reach (no collision-free IK solution); " + message
        return PlanResult(
            success=evaluation.feasible,
            message=message,
            solver=options.solver,
            solver_success=evaluation.solver_success,
            start=name,
            solve_time=time.perf_counter() - started,
            duration=duration,
            cost_terms=evaluation.terms,
            weighted_cost_terms=evaluation.weighted,
            min_clearance=evaluation.min_clearance,
            closest_pair=evaluation.closest_pair,
            terminal_position_error=evaluation.terminal_error,
            max_position_limit_violation=evaluation.position_violation,
            max_velocity_limit_violation=evaluation.velocity_violation,
            max_acceleration_limit_violation=evaluation.acceleration_violation,
            collision_rounds=rounds,
            starts=tuple(reports),
            scene=scene,
            target_reachable=problem.target_reachable,
            trajectory=trajectory,
            start_phase_end=start_phase_end,
        )

    def _slowed_for_speed_limit(self, trajectory: HermiteTrajectory, H: CostParameters, v0):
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
        kinematics = self.model.kinematics.forward(trajectory.value(times))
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

    # ------------------------------------------------------------------ pieces
    def _position_bounds(self, q0) -> tuple[np.ndarray, np.ndarray]:
        """Joint limits, widened to include q0 (a start a hair outside a limit after tracking error
        must not make the program infeasible). Continuous joints get -inf/inf."""
        return np.minimum(self.model.position_lower, q0), np.maximum(self.model.position_upper, q0)

    def _variable_bounds(self, q0) -> tuple[np.ndarray, np.ndarray]:
        """Finite box bounds for configurations: the limits, and q0 +- 2 pi for continuous joints
        (IPOPT, an interior-point method, does badly with unbounded variables)."""
        lower, upper = self._position_bounds(q0)
        return np.where(np.isfinite(lower), lower, q0 - 2 * np.pi), np.where(np.isfinite(upper), upper, q0 + 2 * np.pi)

    def _goal_configuration(self, q0, problem: _Problem) -> tuple[np.ndarray, bool]:
        """An arm configuration at the target: (q_goal, whether gripper_link reaches the target).

        For q0 and then two seeded perturbations of it: a feasibility IK (position and collision
        constraints, near q0). For a target farther than ORIENTED_GOAL_DISTANCE from the empty
        gripper the IK also has the orientation and up-vector terms as costs, so that the initial
        guesses end in the orientation the trajectory will want; for a short move, or carrying an
        object (whose strong up-vector term tilted the hand over the placed object, and the
        retreat from it then failed its checks), the goal stays closest to q0 and the trajectory
        optimiser turns the wrist as far as the terms ask (module docstring: measured both ways).
        If no oriented IK reaches the target (strong terms that fight the geometry), the same
        without the terms. If none reaches it, the collision-free
        configuration closest to it (least squares), so an unreachable target still gives a
        sensible motion.
        """
        far = self._is_far(q0, problem.target)
        oriented = problem.holding is None and far
        H = problem.H
        aligned = H.orientation_weight > 0 or H.upvector_weight > 0

        def fast(terms_in_ik: bool) -> bool:
            # A far goal for the empty gripper is chosen for a fast motion unless orientation
            # terms choose it (carrying, the goal stays closest to q0: see above).
            return far and problem.holding is None and not (terms_in_ik and aligned)

        folded = self._is_folded(q0)
        position_only = None
        if not folded:
            # The position-only IK closest to q0 (~1 ms) is the usual answer for a short move; it
            # is kept if it is clear by the margin, which is all the collision-constrained IK adds
            # (that one took ~100 ms for the lift off a just-grasped or released object, starting
            # inside the margin).
            q_goal, reached = self._solve_ik(
                q0,
                q0,
                problem.target,
                problem,
                collision=False,
                terms=oriented,
                fast=fast(oriented),
            )
            if reached and (problem.H.collision_weight <= 0 or self._is_clear_goal(q_goal)):
                return q_goal, True
            position_only = q_goal if reached else None
        rng = np.random.default_rng(self.options.random_seed)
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
                q_goal, reached = self._solve_ik(q0, guess, problem.target, problem, terms=terms_in_ik, fast=fast_goal)
                if reached:
                    return q_goal, True
        return self._solve_ik(q0, q0, problem.target, problem, least_squares=True, terms=False)[0], False

    def _is_far(self, q0, target) -> bool:
        """Whether `target` is more than ORIENTED_GOAL_DISTANCE from gripper_link at q0."""
        p_start = self.model.gripper_pose(self._contexts["approach"], q0).translation()
        return bool(np.linalg.norm(target - p_start) > ORIENTED_GOAL_DISTANCE)

    def _is_folded(self, q) -> bool:
        """Whether gripper_link at q is within FOLDED_REACH of the base's vertical axis."""
        p_WG = self.model.gripper_pose(self._contexts["approach"], q).translation()
        p_BG = self.model.X_WB.inverse() @ p_WG
        return bool(np.linalg.norm(p_BG[:2]) < FOLDED_REACH)

    def _solve_ik(
        self,
        q0,
        guess,
        point,
        problem: _Problem | None,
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
        options, model, context = self.options, self.model, self._contexts["approach"]
        ik = InverseKinematics(model.plant, context.plant_context, with_joint_limits=True)
        q, prog = ik.q(), ik.get_mutable_prog()
        world_frame = model.plant.world_frame()
        tolerance = TERMINAL_BOX_FRACTION * options.target_tolerance
        if least_squares:
            ik.AddPositionCost(model.gripper_frame, np.zeros(3), world_frame, point, 100.0 * np.eye(3))
        else:
            ik.AddPositionConstraint(
                model.gripper_frame, np.zeros(3), world_frame, point - tolerance, point + tolerance
            )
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
        lower, upper = self._variable_bounds(q0)
        initial = np.clip(guess, lower, upper)
        if not fast:
            prog.AddQuadraticErrorCost(0.1 * np.eye(NUM_ARM_JOINTS), q0, q)
        else:
            # Closeness to q0 in time rather than in radians: a rest-to-rest move of d takes
            # ~2 sqrt(d / a_max) per joint, so joints with low acceleration limits weigh more.
            prog.AddQuadraticErrorCost(0.1 * np.diag(self._joint_time_weights), q0, q)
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
        low, high = self._position_bounds(q0)
        feasible &= bool(np.all(q_goal >= low - 1e-6) and np.all(q_goal <= high + 1e-6))
        if feasible and collision and problem is not None and problem.H.collision_weight > 0:
            feasible &= self._is_clear_goal(q_goal)
        return q_goal, bool(feasible)

    def _is_clear_goal(self, q) -> bool:
        """Whether the arm at q is at least the collision margin from everything (as the goal's
        "approach" context counts it)."""
        margin = self.options.collision_margin
        clearance = self.model.min_clearances(self._contexts["approach"], q[None], margin)[0]
        return bool(clearance[0] >= margin - 1e-4)

    def _duration(self, q0, goal, H: CostParameters, target, v0) -> float:
        """T from H.max_speed and the joint velocity and acceleration limits (module docstring)."""
        options = self.options
        duration = options.min_duration
        if target is not None:
            p_start = self.model.gripper_pose(self._contexts["approach"], q0).translation()
            # With a speed zone, max_speed holds inside it; the rest of the motion is timed at the
            # nominal speed and slowed afterwards if the zone needs it (_slowed_for_speed_limit).
            speed = max(H.max_speed, NOMINAL_SPEED) if H.speed_zone_radius > 0 else H.max_speed
            duration = max(duration, 1.5 * float(np.linalg.norm(target - p_start)) / speed)
        distance = np.abs(goal - q0)
        duration = max(duration, 1.5 * float(np.max(distance / (0.8 * self.model.velocity_upper))))
        if options.limit_accelerations:
            # A rest-to-rest cubic over a distance d peaks at an acceleration of 6 d / T^2.
            duration = max(
                duration,
                float(np.max(np.sqrt(6 * distance / (0.8 * self.model.acceleration_upper)))),
            )
        duration = min(duration, options.max_duration)
        if target is not None:
            duration = min(duration, self._braking_duration(q0, v0, target))
        return float(duration)

    def _braking_duration(self, q0, v0, target) -> float:
        """How long a start moving towards a near target takes to come to rest there [s] (inf
        when it does not move towards it): 2 d / v at constant deceleration, and at least the
        time each joint needs to stop within 0.8 x its acceleration limit.

        The start velocity is fixed, so a longer duration stretches the path along it and
        carries the hand past the target and back (measured on Fig. 1's stop: 1.5 cm past it,
        then back at 0.06 m/s).
        """
        kinematics = self.model.kinematics.forward(q0[None])
        p_start = kinematics.p_WG[0]
        v_start = kinematics.translational_velocity(v0[None])[0]
        offset = target - p_start
        distance = float(np.linalg.norm(offset))
        toward = float(v_start @ offset) / max(distance, 1e-9)
        if toward < BRAKING_START_SPEED:
            return math.inf
        joints = float(np.max(np.abs(v0) / (0.8 * self.model.acceleration_upper)))
        return max(2.0 * distance / toward, joints)

    def _start_trajectories(self, knot_times, q0, v0, goal, problem: _Problem):
        """Yields the initial guesses (name, trajectory on the knot times) in options.starts order.

        A generator: the IK solves a start needs are only made if that start is tried.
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
        for name in self.options.starts:
            if name == "straight":
                yielded = True
                yield name, rest_to_rest([goal])
            elif name == "hold":
                yielded = True
                yield name, rest_to_rest([q0])
            elif (
                name == "ready"
                and np.max(np.abs(goal - q0)) > UNFOLD_DISTANCE
                and np.max(np.abs(goal - READY_ARM_POSITIONS)) > 1e-6
            ):
                # Unfold through a ready pose over the table rather than sweep the hand low in
                # front of the robot (what a straight line in joint space from tucked does).
                yielded = True
                yield name, rest_to_rest([READY_ARM_POSITIONS, goal])
            elif name == "ik_variant" and problem.target is not None:
                rng = np.random.default_rng(self.options.random_seed + 1)
                guess = q0 + rng.normal(scale=1.0, size=NUM_ARM_JOINTS)
                variant, _ = self._solve_ik(q0, guess, problem.goal_position, problem)
                if np.max(np.abs(variant - goal)) > 1e-2:
                    yielded = True
                    yield name, rest_to_rest([variant])
            elif name == "lifted" and problem.target is not None:
                # Through a configuration 15 cm above the middle of the gripper's straight path.
                p_start = self.model.gripper_pose(self._contexts["approach"], q0).translation()
                midpoint = 0.5 * (p_start + problem.goal_position) + np.array([0.0, 0.0, 0.15])
                q_mid, reached = self._solve_ik(q0, 0.5 * (q0 + goal), midpoint, None)
                if reached:
                    yielded = True
                    yield name, rest_to_rest([q_mid, goal])
        if not yielded:  # none of the requested starts applies (e.g. only "lifted", no target)
            yield "straight", rest_to_rest([goal])

    def _collision_samples_per_segment(self, seed: HermiteTrajectory) -> int:
        """Enough collision samples that the gripper moves <= collision_sample_spacing between two.

        The gripper's path is taken as 1.2 x that of the initial guess (a straight line in joint
        space can sweep the gripper along a long curve); the dense final check covers the rest.
        """
        options = self.options
        times = np.linspace(0.0, seed.duration(), 33)
        path = self.model.kinematics.forward(seed.value(times)).p_WG
        length = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
        count = math.ceil(1.2 * length / options.collision_sample_spacing / options.num_segments)
        return int(np.clip(count, 2, 16))

    def _sampling(self, problem: _Problem, knot_times):
        samples = segment_samples(knot_times, problem.samples_per_segment)
        return samples.times, samples.weights

    def _solve(self, problem: _Problem, knot_times, q0, v0, seed: HermiteTrajectory):
        """One solve from `seed`; returns (x, the solver's SolutionResult)."""
        prog, x = self._build_program(problem, knot_times, q0, v0, seed)
        result = self._solver.Solve(prog, None, self._solver_options)
        return result.GetSolution(x), result.get_solution_result()

    def _build_program(self, problem: _Problem, knot_times, q0, v0, seed: HermiteTrajectory):
        """The MathematicalProgram of one solve, `seed` its initial guess; returns (prog, x)."""
        options, model = self.options, self.model
        sample_times, sample_weights = self._sampling(problem, knot_times)
        collision_times = _collision_times(knot_times, problem.collision_samples_per_segment)
        wmap = WaypointMap(knot_times, sample_times, q0, v0)
        prog = MathematicalProgram()
        x = prog.NewContinuousVariables(wmap.num_variables, "x")
        P, V = wmap.split(x)
        lower, upper = self._position_bounds(q0)
        box_lower, box_upper = self._variable_bounds(q0)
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
            gauss_times, gauss_weights = _gauss_samples(knot_times)
            D, d = WaypointMap(knot_times, gauss_times, q0, v0).linear_map(1)
            metric = self._joint_time_weights / self._joint_time_weights.mean()
            W = np.repeat(gauss_weights, NUM_ARM_JOINTS) * np.tile(metric, len(gauss_weights))
            w = problem.H.smoothness_weight * TERM_SCALES["smoothness"]
            DW = D.T * W
            prog.AddQuadraticCost(2 * w * DW @ D, 2 * w * DW @ d, w * float(d @ (W * d)), x, is_convex=True)

        # The end stays near the goal IK's configuration, which was chosen for a fast motion
        # (_solve_ik): the smoothness term alone would pull it back towards the start.
        if problem.goal is not None and problem.target_reachable:
            metric = self._joint_time_weights / self._joint_time_weights.mean()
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
                    self.context.plant_context,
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
            prog.AddLinearEqualityConstraint(
                np.hstack([np.eye(len(b_c)), -A_c]), b_c, np.concatenate([Y.reshape(-1), x])
            )
            prog.AddBoundingBoxConstraint(
                np.tile(np.maximum(lower, box_lower), len(collision_times)),
                np.tile(np.minimum(upper, box_upper), len(collision_times)),
                Y.reshape(-1),
            )
            sample_contexts = self._contexts_at(collision_times, problem)
            collision = {
                id(context): MinimumDistanceLowerBoundConstraint(
                    model.plant,
                    problem.margin,
                    context.plant_context,
                    None,
                    options.influence_distance_offset,
                )
                for context in {id(c): c for c in sample_contexts}.values()
            }
            for row, context in zip(Y, sample_contexts):
                prog.AddConstraint(collision[id(context)], row)
            prog.SetInitialGuess(
                Y,
                (A_c @ wmap.decision_vector(seed) + b_c).reshape(len(collision_times), NUM_ARM_JOINTS),
            )
        elif problem.H.collision_weight > 0:
            prog.AddCost(
                CollisionPenaltyCost(
                    model,
                    self._contexts_at(sample_times, problem),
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

    def _evaluate(self, problem: _Problem, knot_times, q0, v0, x, solution_result) -> DenseCheck:
        """The cost breakdown and the numbers that decide whether a solution is usable."""
        options, model = self.options, self.model
        # The cost breakdown on REPORT_SAMPLES_PER_SEGMENT samples per segment, finer than the
        # optimiser's (smoothness exactly; collision as the paper's squared penetration of the
        # margin-inflated boxes).
        samples = segment_samples(knot_times, max(REPORT_SAMPLES_PER_SEGMENT, problem.samples_per_segment))
        sample_times, sample_weights = samples.times, samples.weights
        wmap = WaypointMap(knot_times, sample_times, q0, v0)
        trajectory = wmap.trajectory(x)
        cost = TrajectoryCost(model, wmap, sample_weights, problem)
        values, _, _ = cost.terms_at(wmap.positions(x), wmap.velocities(x), sample_weights, gradients=False)
        gauss_times, gauss_weights = _gauss_samples(knot_times)
        values["smoothness"] = terms.smoothness_cost(gauss_weights, trajectory.derivative(gauss_times))[0]
        penalty = CollisionPenaltyCost(
            model,
            self._contexts_at(sample_times, problem),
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
        clearances, closest = self._min_clearances(q_dense, check_times, problem, options.clearance_horizon)
        # Clearance dips can fall between checks: refine around the closest local minima.
        is_minimum = np.r_[True, clearances[1:] <= clearances[:-1]] & np.r_[clearances[:-1] <= clearances[1:], True]
        candidates = np.flatnonzero(is_minimum & (clearances < options.collision_margin))
        candidates = candidates[np.argsort(clearances[candidates])][:REFINED_MINIMA]
        if len(candidates):
            fine = np.concatenate(
                [
                    np.linspace(check_times[max(i - 1, 0)], check_times[min(i + 1, num_checks)], 10)[1:-1]
                    for i in candidates
                ]
            )
            fine_clearances, fine_closest = self._min_clearances(
                trajectory.value(fine), fine, problem, options.clearance_horizon
            )
            check_times = np.concatenate([check_times, fine])
            clearances = np.concatenate([clearances, fine_clearances])
            closest = closest + fine_closest
        # A pair excused at the start (touching at q0) may only leave: at no check of the start
        # phase may it be deeper than at q0 (measured: a held cube went 20 cm into the torso).
        in_start = check_times <= problem.checked_start_phase_end
        deepening = self._start_contact_deepening(q0, trajectory.value(check_times[in_start]))
        if deepening is not None:
            rows = np.flatnonzero(in_start)
            for row, (depth, pair) in zip(rows, deepening):
                if depth > 0 and -depth < clearances[row]:
                    clearances[row], closest[row] = -depth, pair
        worst = int(np.argmin(clearances))
        lower, upper = self._position_bounds(q0)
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
        )


def _bent_to(path: HermiteTrajectory, knot_times, v0, goal) -> HermiteTrajectory:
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


def _flat_bounds(wmap: WaypointMap, box_lower, box_upper, vmax) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of x (positions in the box, velocities within +-vmax)."""
    lower = wmap.join(np.tile(box_lower, (wmap.n, 1)), np.tile(-vmax, (wmap.n - 1, 1)))
    upper = wmap.join(np.tile(box_upper, (wmap.n, 1)), np.tile(vmax, (wmap.n - 1, 1)))
    return lower, upper


def _collision_times(knot_times, per_segment: int) -> np.ndarray:
    """per_segment equally spaced times in each segment, its end included, t_0 excluded (fixed)."""
    return np.concatenate(
        [np.linspace(start, end, per_segment + 1)[1:] for start, end in itertools.pairwise(knot_times)]
    )


def _gauss_samples(knot_times) -> tuple[np.ndarray, np.ndarray]:
    """3-point Gauss-Legendre nodes and weights per segment: exact for |q'|^2 of cubic segments."""
    starts, ends = knot_times[:-1], knot_times[1:]
    half = 0.5 * (ends - starts)
    times = (0.5 * (starts + ends))[:, None] + half[:, None] * _GAUSS_NODES[None, :]
    weights = half[:, None] * _GAUSS_WEIGHTS[None, :]
    return times.reshape(-1), weights.reshape(-1)


def _checked_vector(value, name: str) -> np.ndarray:
    array = np.asarray(value, dtype=float).reshape(-1)
    if array.shape != (NUM_ARM_JOINTS,) or not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be {NUM_ARM_JOINTS} finite numbers (arm joints), got {value!r}")
    return array
