"""The MotionPlanner's settings (not part of H: they do not change with language).

docs/design.md ("Decisions and measurements", Planner) gives the measurements behind the defaults.
"""

from __future__ import annotations

from dataclasses import dataclass

from dgg_drake.planning.timing import APPROACH_SPEED

SOLVERS = ("snopt", "ipopt")
START_NAMES = ("ready", "straight", "lifted", "ik_variant", "hold")
COLLISION_MODES = ("constraint", "penalty")


@dataclass(frozen=True)
class PlannerOptions:
    """Settings of the MotionPlanner (not part of H: they do not change with language).

    Attributes:
        solver: "snopt" (default) or "ipopt".
        num_segments: Hermite segments n of a trajectory (>= 2).
        samples_per_segment: Even number of quadrature steps per segment for the integrals
            (Simpson's rule); the reported breakdown uses checks.REPORT_SAMPLES_PER_SEGMENT.
        collision_margin: Safety margin [m]: robot boxes must stay this far from obstacles at the
            collision samples (supports under the hand or the target are lowered by it, grasped
            objects are filtered, so the final approach still works).
        clearance_margin: The clearance [m] the dense check asks of every pair along the whole
            path but the hand's (and what it holds) near the gripper's start and end points, where
            it grasps, places or releases (checks.margin_dips): a plan closer than this is
            re-solved with collision samples at its dips, at most max_collision_rounds times; one
            that stays closer still succeeds, but loses to a converged plan that is not. Less than
            collision_margin, since the path cuts corners between the collision samples.
        collision_sample_spacing: Gripper travel between collision samples [m]; their number per
            segment is chosen from the initial guess's gripper path (2 to 16).
        collision_mode: "constraint" (Drake's MinimumDistanceLowerBoundConstraint in C++) or
            "penalty" (the paper's squared-penetration cost in one Python call).
        influence_distance_offset: How far beyond the margin the constraint looks [m].
        target_tolerance: A plan with a target succeeds only if it ends this close to it [m].
        starts: Initial guesses to try, in order (names from START_NAMES).
        stop_at_first_success: Stop trying starts once one passes every check (faster replans);
            False solves them all and keeps the best (feasible, converged, cheapest).
        max_collision_rounds: Re-solves of a start after a failed dense collision check.
        check_time_step: Largest time step of the dense final checks [s].
        check_spacing: Largest gripper travel between two dense checks [m].
        clearance_horizon: Clearances are measured up to this distance [m] (reported capped).
        min_duration, max_duration: Bounds of the plan's duration T [s].
        max_iterations: Solver iteration limit per solve.
        optimality_tolerance: The solver's (relative) optimality tolerance: SNOPT's "Major
            optimality tolerance", IPOPT's "acceptable_tol".
        feasibility_tolerance: SNOPT's "Major feasibility tolerance" (constraint violation, in
            the constraints' units; every result is checked by its numbers anyway).
        limit_tolerance: Allowed joint-limit / velocity-limit violation [rad, rad/s].
        approach_fraction: The last fraction of a motion's duration that is checked in the
            "approach" phase (supports under the target lowered, a grasped object not checked
            against the hand; see model.PHASES). 0.2 of a rest-to-rest motion is its last ~10% of
            path.
        limit_accelerations: Also bound q'' by the joints' acceleration limits (the Fetch's MoveIt
            values, from the model). Not in the paper; it keeps the waypoint velocities from
            swinging the cubics between samples and gives the controller a trackable reference.
        finger_position: Each finger's welded opening in the planning model [m] (0.04, as the
            simulation holds them).
        random_seed: Seed of the random IK guesses (goal retries, the `ik_variant` start).
        time_optimal: Retime the optimised path as fast as the joint velocity and acceleration
            limits allow, "slowly" a cap on the gripper's speed (planning.timing, Drake's
            Toppra); False keeps the optimiser's duration (stretched for "slowly").
        path_duration_factor: With time_optimal, a plan from rest (not folded) is optimised over
            this fraction of its nominal duration (planning.durations) before it is retimed: in
            (0, 1] (docs/design.md, "the optimiser's duration shapes the path").
        path_acceleration_weight: With time_optimal, the weight [s^3/rad^2] of the integral of
            q''^T M q'' (M the joints' time metric) added to the paper's terms: it spreads the
            path's bends, which the retiming to the acceleration limits takes slowly; 0: none
            (docs/design.md, "the path's accelerations").
        direct_first_for_empty_hand: A folded arm at rest with an empty hand tries one quick
            direct plan before the unfold waypoint (where the arm stops); False: the waypoint
            first, as with an object in the hand.
        approach_speed: With time_optimal, the gripper's speed limit over the last 10 cm of a
            motion [m/s] (a grasp or a placement comes in at a speed a person can still
            correct: "put the cube on the table" ... "don't put it there"); None: no limit.
    """

    solver: str = "snopt"
    num_segments: int = 3
    samples_per_segment: int = 2
    collision_margin: float = 0.015
    clearance_margin: float = 0.010
    collision_sample_spacing: float = 0.05
    collision_mode: str = "constraint"
    influence_distance_offset: float = 0.03
    target_tolerance: float = 0.01
    starts: tuple[str, ...] = ("ready", "straight", "lifted", "ik_variant")
    stop_at_first_success: bool = True
    max_collision_rounds: int = 2
    check_time_step: float = 0.05
    check_spacing: float = 0.01
    clearance_horizon: float = 0.05
    min_duration: float = 1.0
    max_duration: float = 10.0
    max_iterations: int = 300
    optimality_tolerance: float = 1e-2
    feasibility_tolerance: float = 1e-4
    limit_tolerance: float = 1e-4
    limit_accelerations: bool = True
    approach_fraction: float = 0.2
    finger_position: float = 0.04
    random_seed: int = 0
    time_optimal: bool = True
    approach_speed: float | None = APPROACH_SPEED
    direct_first_for_empty_hand: bool = True
    path_duration_factor: float = 0.6
    path_acceleration_weight: float = 3.0

    def __post_init__(self):
        for name, choices in _CHOICES.items():
            if getattr(self, name) not in choices:
                raise ValueError(f"PlannerOptions.{name}={getattr(self, name)!r}; expected one of {choices}")
        unknown = [s for s in self.starts if s not in START_NAMES]
        if unknown or not self.starts:
            raise ValueError(f"PlannerOptions.starts={self.starts!r}; expected a non-empty tuple of {START_NAMES}")
        for name, (holds, rule) in _BOUNDS.items():
            if not holds(getattr(self, name)):
                raise ValueError(f"PlannerOptions.{name} must be {rule}, got {getattr(self, name)!r}")
        if not self.min_duration <= self.max_duration:
            raise ValueError(
                f"PlannerOptions needs min_duration <= max_duration, got {self.min_duration} > {self.max_duration}"
            )


_CHOICES = {"solver": SOLVERS, "collision_mode": COLLISION_MODES}
"""The options that name one of a few choices, and the choices."""
_BOUNDS = {
    "num_segments": (lambda v: v >= 2, ">= 2"),
    "samples_per_segment": (lambda v: v >= 2 and v % 2 == 0, "even and >= 2"),
    "collision_margin": (lambda v: v >= 0, ">= 0"),
    "clearance_margin": (lambda v: v >= 0, ">= 0"),
    "target_tolerance": (lambda v: v > 0, "> 0"),
    "collision_sample_spacing": (lambda v: v > 0, "> 0"),
    "check_time_step": (lambda v: v > 0, "> 0"),
    "check_spacing": (lambda v: v > 0, "> 0"),
    "path_duration_factor": (lambda v: 0 < v <= 1, "in (0, 1]"),
    "path_acceleration_weight": (lambda v: v >= 0, ">= 0"),
    "min_duration": (lambda v: v > 0, "> 0"),
}
"""The numeric options' constraints: name -> (test, the rule as the error states it)."""
