"""What a MotionPlanner.plan() call returns: the PlanResult and one StartReport per initial guess."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from dgg_drake.planning.model import SceneConfiguration
from dgg_drake.planning.trajectory import HermiteTrajectory


@dataclass(frozen=True)
class StartReport:
    """How one initial guess did: name, solver converged, checks passed, total cost, time [s] and
    the collision re-solve rounds it took."""

    name: str
    solver_success: bool
    passed: bool
    total_cost: float
    solve_time: float
    collision_rounds: int = 0


@dataclass(frozen=True)
class DenseCheck:
    """The cost breakdown and the dense checks of one solution (what decides whether it is usable).

    Attributes:
        feasible: Every check passed (no collision, the target reached, the limits held).
        feasible_but_target: Every check but the target's passed.
        feasible_but_tilt: Every check but the upright one (tilts) passed.
        solver_success: The solver reported convergence.
        message: "ok", or the problems found.
        terms, weighted: Unweighted and weighted cost terms, by name.
        total: Sum of the weighted terms.
        min_clearance, closest_pair: Smallest signed distance on the dense check [m] and its pair.
        terminal_error: Distance of the end from the target [m] (NaN without a target).
        position_violation, velocity_violation, acceleration_violation: Largest limit
            violations [rad, rad/s, rad/s^2].
        violation: Their sum with the collision depth and the target error beyond tolerance.
        collides: Some pair touches (signed distance <= 0).
        tilt_excess_deg: How far the held object kept upright leans beyond what planning.checks
            allows (UPRIGHT_TOLERANCE_DEG, or more while it is being righted) [deg]; 0 if never.
        tilts: tilt_excess_deg > 0.
        margin_dips: (time [s], pair) of each of the dense check's dips below the clearance
            margin that count (checks.margin_dips), to be sampled by a re-solve's constraints.
        margin_shortfall: How far the deepest of them is below the clearance margin [m]; 0 if none.
    """

    feasible: bool
    feasible_but_target: bool
    solver_success: bool
    message: str
    terms: dict
    weighted: dict
    total: float
    min_clearance: float
    closest_pair: str
    terminal_error: float
    position_violation: float
    velocity_violation: float
    acceleration_violation: float
    violation: float
    collides: bool
    tilt_excess_deg: float = 0.0
    feasible_but_tilt: bool = False
    tilts: bool = False
    margin_dips: tuple[tuple[float, str], ...] = ()
    margin_shortfall: float = 0.0


@dataclass(frozen=True)
class PlanResult:
    """The outcome of one MotionPlanner.plan() call. All numbers are measured, not assumed.

    Attributes:
        success: The trajectory passed every check, measured, not taken from the solver: no
            collision on the dense check, terminal error <= target_tolerance when there is a
            target, joint position, velocity (and acceleration) limits held.
        message: Why not, or "ok" (noting when the solver stopped early: a trajectory that passes
            every check is usable even if the solver did not certify optimality).
        solver: "snopt" or "ipopt".
        solver_success: Whether the solver reported convergence (kSolutionFound).
        start: Name of the winning initial guess.
        solve_time: Wall time of the whole plan() call [s].
        duration: The trajectory's duration T [s].
        cost_terms: Unweighted C_i of the final trajectory, by TERM_NAMES.
        weighted_cost_terms: w_i * TERM_SCALES[i] * C_i (what the optimiser minimised).
        min_clearance: Smallest robot-obstacle signed distance on the dense check [m] (capped at
            clearance_horizon; negative means collision).
        closest_pair: The geometries of min_clearance.
        terminal_position_error: |p_ee(T) - p_target| [m], NaN without a target.
        max_position_limit_violation: [rad], on the dense check.
        max_velocity_limit_violation: [rad/s], on the dense check.
        max_acceleration_limit_violation: [rad/s^2], exact (q'' is linear per segment); checked
            for success only with PlannerOptions.limit_accelerations.
        collision_rounds: Re-solves after dense collision checks.
        starts: One StartReport per initial guess tried.
        scene: What the planning scene filtered or lowered for this plan.
        target_reachable: Whether an IK solution reaches the target (False without a target).
        trajectory: The HermiteTrajectory (times from 0), or None if nothing was solved.
        start_phase_end: Until this time of `trajectory` [s] the dense check excused the pairs
            touching at the start, as long as they got no deeper.
        leans: A success that leans the object it keeps upright beyond planning.checks' bound
            (no plan kept it upright; DenseCheck.feasible_but_tilt).
    """

    success: bool
    message: str
    solver: str
    solver_success: bool
    start: str
    solve_time: float
    duration: float
    cost_terms: dict
    weighted_cost_terms: dict
    min_clearance: float
    closest_pair: str
    terminal_position_error: float
    max_position_limit_violation: float
    max_velocity_limit_violation: float
    max_acceleration_limit_violation: float
    collision_rounds: int
    starts: tuple[StartReport, ...]
    scene: SceneConfiguration = field(default_factory=SceneConfiguration)
    target_reachable: bool = False
    trajectory: HermiteTrajectory | None = None
    start_phase_end: float = 0.0
    leans: bool = False

    @property
    def total_cost(self) -> float:
        return float(sum(self.weighted_cost_terms.values()))

    def to_dict(self) -> dict:
        """JSON-ready numbers (the trajectory as its waypoint lists)."""
        out = {
            "success": self.success,
            "message": self.message,
            "solver": self.solver,
            "solver_success": self.solver_success,
            "start": self.start,
            "solve_time_ms": 1e3 * self.solve_time,
            "duration_s": self.duration,
            "total_cost": self.total_cost,
            "cost_terms": dict(self.cost_terms),
            "weighted_cost_terms": dict(self.weighted_cost_terms),
            "min_clearance_m": self.min_clearance,
            "closest_pair": self.closest_pair,
            "terminal_position_error_m": None
            if math.isnan(self.terminal_position_error)
            else self.terminal_position_error,
            "max_position_limit_violation_rad": self.max_position_limit_violation,
            "max_velocity_limit_violation_rad_per_s": self.max_velocity_limit_violation,
            "max_acceleration_limit_violation_rad_per_s2": self.max_acceleration_limit_violation,
            "collision_rounds": self.collision_rounds,
            "target_reachable": self.target_reachable,
            "starts": [vars(s) for s in self.starts],
            "scene": {
                "holding": self.scene.holding,
                "grasp_targets": list(self.scene.grasp_targets),
                "lowered_supports": list(self.scene.lowered_supports),
                "start_contacts": list(self.scene.start_contacts),
            },
        }
        if self.trajectory is not None:
            out["trajectory"] = {
                "times": self.trajectory.times.tolist(),
                "positions": self.trajectory.positions.tolist(),
                "velocities": self.trajectory.velocities.tolist(),
            }
        return out
