"""The trajectory optimiser of the paper's Sec. IV: min_Q sum_i w_i C_i(Q) s.t. the robot's limits.

`MotionPlanner.plan(world, H, q0, v0, holding)` returns a PlanResult whose trajectory starts at the
reference state (q0, v0), is checked by its numbers (planning.checks: no contact on the dense check,
the target within target_tolerance, the joint limits held) and is retimed to the joint velocity and
acceleration limits (planning.timing), "slowly" a cap on the gripper's speed. A failure is a result
with success False and a message, never an exception.

How one plan is made, and where each part lives:

1. The scene is put into the planner's contexts, one per phase of the motion (planning.phases).
2. The goal configuration is an IK solution at the target (planning.goal_ik); the duration T the
   optimiser solves with is estimated from it (planning.durations).
3. For each initial guess (planning.seeds, in PlannerOptions.starts order; a replan's running plan
   first) one MathematicalProgram (planning.program: Hermite waypoints as decision variables, the
   cost terms of H times problem.TERM_SCALES, Drake's C++ collision and terminal constraints) is
   solved with SNOPT (or IPOPT) and checked densely. If it collides, the margin grows by 5 mm, the
   collision sampling doubles (at most 16 per segment) and the collision weight is multiplied by
   10, and it is re-solved from itself, at most max_collision_rounds times (the paper's loop); a
   collision of the robot with itself instead adds the robot's own pairs to the constraints. An
   object kept upright that leans too far (checks.UPRIGHT_TOLERANCE_DEG) makes the round's
   up-vector weight UPRIGHT_GROWTH times larger, and such a plan wins only if no start keeps it
   upright (a plan then still passes: the bound chooses among plans, it never leaves the arm still). With
   stop_at_first_success the first guess that passes every check wins, else the best (feasible,
   then only leaning, converged, least violation, cheapest; `preference`).
4. A folded arm at rest (tucked, say) plans through an unfold waypoint (planning.unfold), the
   direct problem being the fallback, after one quick direct try with an empty hand; the other
   way round from any other start far from the ready pose.
5. Throughout, the objects H's repulsion sources lie on ("don't put it on the book") are grown by
   planning.keep_away.KEEP_AWAY_PADDING for the whole plan: keeping away is a bound, not only the
   soft repulsion term.

docs/design.md ("Decisions and measurements", Planner) records why each number is what it is.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import replace

import numpy as np
import scipy.sparse  # noqa: F401  (pydrake imports it lazily in the first solve: ~0.3 s here)
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RotationMatrix
from pydrake.solvers import IpoptSolver, SnoptSolver, SolverOptions

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.fetch import GRIPPER_UP_AXIS_G
from dgg_drake.planning import goal_ik, seeds
from dgg_drake.planning.checks import check_solution, held_tilts_deg
from dgg_drake.planning.durations import nominal_duration, slowed_for_speed_limit
from dgg_drake.planning.keep_away import kept_away_objects, with_kept_away_padded
from dgg_drake.planning.model import PlanningContext, PlanningModel, SceneConfiguration
from dgg_drake.planning.options import (  # noqa: F401  (re-exported: SOLVERS, START_NAMES)
    SOLVERS,
    START_NAMES,
    PlannerOptions,
)
from dgg_drake.planning.phases import PhaseContexts
from dgg_drake.planning.problem import TERM_SCALES, TrajectoryProblem
from dgg_drake.planning.program import build_program
from dgg_drake.planning.results import DenseCheck, PlanResult, StartReport
from dgg_drake.planning.timing import retime_to_limits
from dgg_drake.planning.trajectory import HermiteTrajectory
from dgg_drake.planning.unfold import may_unfold, plan_through_waypoint
from dgg_drake.planning.waypoints import WaypointMap
from dgg_drake.world import NUM_ARM_JOINTS, World

MARGIN_GROWTH = 0.005
"""A collision re-solve round raises the collision margin by this much [m]."""
DIRECT_UNFOLD_CLEARANCE = 0.001
"""A quick direct unfold of an empty hand is kept only if its dense check's clearance is at least
this [m]; else the unfold waypoint (a direct unfold from tucked can end with the wrist grazing
the table, whose top the approach lowers for every link)."""
MAX_COLLISION_SAMPLES_PER_SEGMENT = 16
"""A collision re-solve round doubles the collision sampling up to this many per segment."""
DIP_SAMPLE_FRACTION = 0.3
"""A re-solve for a dip below the margin samples the collision constraints at the dip and this
fraction of the sample spacing either side of it."""
UPRIGHT_GROWTH = 10.0
"""A re-solve round of a plan that tilts the object it keeps upright beyond
checks.UPRIGHT_TOLERANCE_DEG multiplies the up-vector weight by this."""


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
        self.contexts = PhaseContexts(self.model, self.options)

    @property
    def solver_options(self) -> SolverOptions:
        """The SolverOptions every trajectory solve uses."""
        return self._solver_options

    @property
    def context(self) -> PlanningContext:
        """The context the optimiser's constraints and checks evaluate in (configured by plan())."""
        return self.contexts.constraint["transit"]

    # ------------------------------------------------------------------ the public calls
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

        A folded arm at rest (tucked, say) unfolds through a waypoint (planning.unfold: two legs
        joined into one trajectory, at rest at the waypoint), the direct plan its fallback; with an
        empty hand (PlannerOptions.direct_first_for_empty_hand) a quick direct plan comes first and
        is kept if it passes clear by DIRECT_UNFOLD_CLEARANCE. Whenever a direct plan from far from
        the ready pose fails, the waypoint is tried.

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
        world = with_kept_away_padded(world, kept_away_objects(world, H, holding))
        folded_at_rest = (
            H.position_weight > 0 and float(np.max(np.abs(v0))) < 1e-3 and goal_ik.is_folded(self.contexts, q0)
        )
        spent = 0.0
        if folded_at_rest and holding is None and self.options.direct_first_for_empty_hand:
            # An empty hand's direct motion does not stop at the waypoint: one quick try first
            # (through the ready pose, re-solved only at its dips), kept only if
            # clear of everything by DIRECT_UNFOLD_CLEARANCE (docs/design.md, "direct first for
            # an empty hand").
            quick = self.plan_direct(world, H, q0, v0, holding, warm_start, quick=True)
            if quick.success and quick.min_clearance >= DIRECT_UNFOLD_CLEARANCE:
                return quick
            spent = quick.solve_time
        unfolded = None
        if folded_at_rest:
            unfolded = plan_through_waypoint(self, world, H, q0, holding, None)
            unfolded = replace(unfolded, solve_time=unfolded.solve_time + spent)
            if unfolded.success and not unfolded.leans:
                return unfolded
        direct = self.plan_direct(world, H, q0, v0, holding, warm_start)
        if unfolded is not None and unfolded.success and (direct.leans or not direct.success):
            return replace(unfolded, solve_time=unfolded.solve_time + direct.solve_time)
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
        scene = self.contexts.configure(world, q0, holding, None, self.options.collision_margin)
        problem = self._problem(H, None, np.eye(3), scene.X_GO.rotation().matrix()[:, 2], holding)
        return goal_ik.upright_configuration(self.contexts, problem)

    def held_tilts_deg(self, world: World, H: CostParameters, q0, holding: str | None, q) -> np.ndarray | None:
        """The held object's tilt from H's up-vector [deg] at each row of q (m, 7), in the grasp it
        has at q0; None unless H keeps it upright (planning.checks.held_tilts_deg)."""
        scene = self.contexts.configure(world, q0, holding, None, self.options.collision_margin)
        problem = self._problem(H, None, np.eye(3), scene.X_GO.rotation().matrix()[:, 2], holding)
        return held_tilts_deg(self.model, problem, np.atleast_2d(q))

    def plan_direct(
        self, world, H, q0, v0, holding, warm_start, goal_configuration=None, quick: bool = False
    ) -> PlanResult:
        """plan() without the unfold waypoint (q0, v0 checked); with `goal_configuration`, to that q;
        `quick` (a folded arm's quick try): only the first initial guess, "ready" if it is in
        options.starts, re-solved only at its dips below the clearance margin (a contact is one),
        never with a grown margin or up-vector weight. A plan over the shortened duration
        (`_shortens`) that fails is made again over the whole nominal duration."""
        result = self._plan_direct(world, H, q0, v0, holding, warm_start, goal_configuration, quick, True)
        if result.success or not self._shortens(H, q0, v0, holding, result.scene):
            return result
        full = self._plan_direct(world, H, q0, v0, holding, warm_start, goal_configuration, quick, False)
        return replace(full, solve_time=full.solve_time + result.solve_time)

    def _shortens(self, H, q0, v0, holding, scene: SceneConfiguration) -> bool:
        """Whether a plan from (q0, v0) is optimised over options.path_duration_factor x its
        nominal duration: from rest, with an empty hand, not to a grasp, the arm not folded
        (docs/design.md, "the optimiser's duration shapes the path": from a folded arm the unfold
        needed re-solve rounds; a held cube's first plan, "slowly", failed from the ready pose; a
        pick in clutter came down onto a neighbour with objects as bodies)."""
        return (
            self.options.time_optimal
            and self.options.path_duration_factor < 1.0
            and holding is None
            and not scene.grasp_targets
            and float(np.max(np.abs(v0))) < 1e-3
            and not goal_ik.is_folded(self.contexts, q0)
        )

    def _plan_direct(self, world, H, q0, v0, holding, warm_start, goal_configuration, quick, shorten) -> PlanResult:
        started = time.perf_counter()
        if not self.model.is_compatible(world):
            self._build_model(world)
        problem, knot_times, goal, scene = self._prepare(world, H, q0, v0, holding, goal_configuration, shorten)
        name, x, evaluation, rounds, reports = self._solve_from_starts(
            world, problem, knot_times, q0, v0, goal, warm_start, quick
        )
        trajectory = WaypointMap(knot_times, [0.0], q0, v0).trajectory(x)
        trajectory, start_phase_end = self._timed(world, trajectory, problem, v0)
        message = evaluation.message
        if evaluation.feasible_but_tilt:
            # No start kept it upright: the least leaning plan that passes every other check (the
            # planner before the bound would have taken one too).
            message = f"ok, but no plan kept the held object upright: {message}"
        if problem.target is not None and not problem.target_reachable and not evaluation.feasible:
            message = f"target {problem.target.tolist()} is out of reach (no collision-free IK solution); " + message
        return PlanResult(
            success=evaluation.feasible or evaluation.feasible_but_tilt,
            message=message,
            solver=self.options.solver,
            solver_success=evaluation.solver_success,
            start=name,
            solve_time=time.perf_counter() - started,
            duration=trajectory.duration(),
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
            leans=evaluation.feasible_but_tilt,
        )

    # ------------------------------------------------------------------ the steps of plan_direct
    def _problem(self, H: CostParameters, target, R_target, up_axis_G, holding) -> TrajectoryProblem:
        """The first round's problem, before its goal and phase times are known."""
        return TrajectoryProblem(
            H=H,
            target=target,
            R_target=R_target,
            up_axis_G=up_axis_G,
            samples_per_segment=self.options.samples_per_segment,
            collision_samples_per_segment=2,
            margin=self.options.collision_margin,
            collision_weight=H.collision_weight * TERM_SCALES["collision"],
            holding=holding,
        )

    def _prepare(self, world, H, q0, v0, holding, goal_configuration, shorten: bool = False):
        """Configures the contexts and finds the goal, the knot times and the phase times.

        Returns:
            (the TrajectoryProblem, knot_times (n + 1,) [s], the goal configuration (7,) [rad],
            the SceneConfiguration).
        """
        target = np.array(H.target_position, dtype=float) if H.position_weight > 0 else None
        scene = self.contexts.configure(world, q0, holding, target, self.options.collision_margin)
        up_axis_G = GRIPPER_UP_AXIS_G if holding is None else scene.X_GO.rotation().matrix()[:, 2]
        R_target = RotationMatrix(Quaternion(H.target_orientation)).matrix()
        problem = self._problem(H, target, R_target, up_axis_G, holding)
        goal = q0.copy()
        if target is not None:
            goal, reachable = goal_ik.goal_configuration(self.contexts, q0, problem)
            goal_position = target if reachable else self.model.gripper_pose(self.contexts.approach, goal).translation()
            far_and_empty = holding is None and goal_ik.is_far(self.contexts, q0, target)
            problem = replace(
                problem, goal_position=goal_position, target_reachable=reachable, goal=goal if far_and_empty else None
            )
        elif goal_configuration is not None:
            goal = np.array(goal_configuration, dtype=float)
            problem = replace(problem, goal=goal, fixed_goal=True)
        duration = nominal_duration(self.contexts, q0, goal, H, target, v0)
        if shorten and self._shortens(H, q0, v0, holding, scene):
            # Only the path's shape comes from T here (it is retimed to the limits afterwards).
            duration *= self.options.path_duration_factor
        knot_times = np.linspace(0.0, duration, self.options.num_segments + 1)
        start_end, approach_start = self.contexts.phase_times(world, knot_times, q0, goal, scene.start_contacts)
        problem = replace(
            problem,
            start_phase_end=start_end,
            checked_start_phase_end=knot_times[1],
            approach_phase_start=approach_start,
            path_acceleration_weight=self._path_acceleration_weight(H, target, holding),
        )
        return problem, knot_times, goal, scene

    def _path_acceleration_weight(self, H, target, holding) -> float:
        """PlannerOptions.path_acceleration_weight for a plain reach retimed to the limits: an empty
        hand to a target, H asking nothing else of the motion (no orientation, up-vector, speed or
        repulsion term: a grasp, "slowly", "don't"); else 0. The term then trades against nothing
        a person asked for (docs/design.md, "the path's accelerations")."""
        plain = (
            self.options.time_optimal
            and holding is None
            and target is not None
            and H.orientation_weight <= 0
            and H.upvector_weight <= 0
            and H.speed_weight <= 0
            and H.repulsion_weight <= 0
        )
        return self.options.path_acceleration_weight if plain else 0.0

    def _solve_from_starts(self, world, problem: TrajectoryProblem, knot_times, q0, v0, goal, warm_start, quick):
        """Solves from each initial guess in turn (module docstring, step 3).

        Returns:
            (the winning start's name, its x, its DenseCheck, its re-solve rounds, the
            StartReports of every start tried).
        """
        options = self.options
        # A target no collision-free IK solution reaches cannot be planned to: one start and no
        # re-solve rounds give the closest sensible motion for the report, in a fraction of the time.
        unreachable = problem.target is not None and not problem.target_reachable
        max_rounds = 0 if unreachable else options.max_collision_rounds
        reports, best, best_key = [], None, None
        self_collision = False
        starts = seeds.start_trajectories(self.contexts, knot_times, q0, v0, goal, problem, unfolding=quick)
        if warm_start is not None and warm_start.duration() > 0:
            starts = itertools.chain([("running", seeds.bent_to(warm_start, knot_times, v0, goal))], starts)
        for name, seed in starts:
            solve_started = time.perf_counter()
            per_segment = seeds.collision_samples_per_segment(self.contexts, seed)
            start_problem = replace(problem, collision_samples_per_segment=per_segment)
            x, evaluation = self._solve(start_problem, knot_times, q0, v0, seed)
            # The paper's loop: if the dense check finds a collision, make collisions costlier and
            # re-solve from this solution, a warm start much cheaper than the next initial guess.
            # A dip below the clearance margin between the collision samples gets samples of its
            # own, also in a quick try: the dips of the last solve (`latest`), kept or not, while
            # the kept one has some. A contact is such a dip too, so a quick try that collides is
            # re-solved at its dips (with the robot's own pairs if one of them is): a quick unfold
            # from tucked grazing the base was kept so (pick_blue_next_to_plate_in_clutter, which
            # fails on the unfold waypoint's plans with objects as bodies), at 1.4 s instead of
            # 0.13 s where it still failed (pick_up_red_dont_pick_that_one).
            rounds, latest = 0, evaluation
            while rounds < max_rounds and (
                (evaluation.margin_dips and latest.margin_dips)
                or not quick
                and (evaluation.collides or evaluation.tilts)
            ):
                rounds += 1
                if evaluation.tilts:  # the held object leans: keeping it upright weighs more
                    H = start_problem.H
                    start_problem = replace(
                        start_problem, H=replace(H, upvector_weight=UPRIGHT_GROWTH * H.upvector_weight)
                    )
                if evaluation.collides and not self_collision and self.model.is_self_pair(evaluation.closest_pair):
                    self_collision = True  # the robot against itself: the constraints take those pairs
                elif evaluation.collides:
                    start_problem = replace(
                        start_problem,
                        collision_samples_per_segment=min(
                            2 * start_problem.collision_samples_per_segment, MAX_COLLISION_SAMPLES_PER_SEGMENT
                        ),
                        margin=start_problem.margin + MARGIN_GROWTH,
                        collision_weight=10.0 * start_problem.collision_weight,
                    )
                elif latest.margin_dips:
                    if any(self.model.is_self_pair(pair) for _, pair in latest.margin_dips):
                        self_collision = True
                    start_problem = replace(
                        start_problem,
                        collision_samples_per_segment=min(
                            2 * start_problem.collision_samples_per_segment, MAX_COLLISION_SAMPLES_PER_SEGMENT
                        ),
                        margin_times=start_problem.margin_times
                        + _around_dips(latest.margin_dips, knot_times, start_problem.collision_samples_per_segment),
                    )
                # The supports' allowance follows the margin (SUPPORT_CLEARANCE of them stays).
                self.contexts.configure(
                    world, q0, problem.holding, problem.target, start_problem.margin, self_collision
                )
                previous = WaypointMap(knot_times, [0.0], q0, v0).trajectory(x)
                x_new, evaluation_new = self._solve(start_problem, knot_times, q0, v0, previous)
                latest = evaluation_new
                if standing(evaluation_new) <= standing(evaluation):
                    x, evaluation = x_new, evaluation_new
                elif evaluation.feasible and not evaluation_new.solver_success:
                    break  # the samples at its dips made the program infeasible: keep the plan
            if rounds:
                self.contexts.configure(
                    world, q0, problem.holding, problem.target, options.collision_margin, self_collision
                )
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
            key = preference(evaluation)
            if best_key is None or key < best_key:
                best, best_key = (name, x, evaluation, rounds), key
            # A feasible plan ends the search (a replan must be quick; the solver status only
            # says whether it certified optimality). With an unreachable target no start can pass;
            # one that passes everything else will do.
            good_enough = evaluation.feasible or (not problem.target_reachable and evaluation.feasible_but_target)
            if (good_enough and options.stop_at_first_success) or unreachable or quick:
                break
        return (*best, reports)

    def _solve(self, problem: TrajectoryProblem, knot_times, q0, v0, seed: HermiteTrajectory):
        """One solve from `seed`, checked; returns (x, its DenseCheck)."""
        prog, x = build_program(self.contexts, problem, knot_times, q0, v0, seed)
        result = self._solver.Solve(prog, None, self._solver_options)
        x = result.GetSolution(x)
        return x, check_solution(self.contexts, problem, knot_times, q0, v0, x, result.get_solution_result())

    def _timed(self, world, trajectory: HermiteTrajectory, problem: TrajectoryProblem, v0):
        """The checked path retimed to the limits (planning.timing), or, without time_optimal or
        when Toppra finds no parameterisation, stretched for "slowly" (planning.durations).

        Returns:
            (the trajectory, the end of its start phase [s]).
        """
        options, H = self.options, problem.H
        start_phase_end = problem.checked_start_phase_end
        retimed = None
        if options.time_optimal:
            retimed = retime_to_limits(
                self.model,
                trajectory,
                H,
                v0,
                approach_speed=options.approach_speed,
                slow_near=[obj for obj in world.objects if obj.name != problem.holding],
            )
        if retimed is None:
            return slowed_for_speed_limit(self.model, trajectory, H, v0)[0], start_phase_end
        return retimed.trajectory, float(np.interp(start_phase_end, *retimed.path_times))


def _around_dips(dips, knot_times, per_segment: int) -> tuple[float, ...]:
    """Collision sample times at each dip below the margin and DIP_SAMPLE_FRACTION of the sample
    spacing either side of it (a re-solve moves the dip a little), within (0, T]."""
    spacing = (knot_times[-1] - knot_times[0]) / ((len(knot_times) - 1) * per_segment)
    offsets = DIP_SAMPLE_FRACTION * spacing * np.array([-1.0, 0.0, 1.0])
    times = [t + d for t, _ in dips for d in offsets if knot_times[0] < t + d <= knot_times[-1]]
    return tuple(float(t) for t in times)


def standing(evaluation: DenseCheck) -> tuple:
    """How good a checked solution is, best first: feasible, then one that only leans (it may
    still win: the upright bound chooses among plans), then the least violation. Violations of
    different kinds are not compared: a lean of 39 deg (0.68 rad) must not lose to a held object
    10 cm in the torso (0.10 m), as it did from tucked holding a bottle (benchmark seed 14,
    episode 51: every plan failed and the arm never moved). Among feasible ones, whose violations
    are within the tolerances: converged first (a margin re-solve that SNOPT found infeasible
    kept the margin with the gripper tilted 44 degrees against an up-vector term), then the least
    margin shortfall."""
    if evaluation.feasible:
        return (False, not evaluation.feasible_but_tilt, not evaluation.solver_success, evaluation.margin_shortfall)
    return (True, not evaluation.feasible_but_tilt, evaluation.violation)


def preference(evaluation: DenseCheck) -> tuple:
    """The sort key of the starts' solutions, best first: by `standing`, then converged, then least
    violation, then cost."""
    if evaluation.feasible:
        return (*standing(evaluation), evaluation.violation, evaluation.total)
    return (*standing(evaluation)[:2], not evaluation.solver_success, evaluation.violation, evaluation.total)


def _checked_vector(value, name: str) -> np.ndarray:
    array = np.asarray(value, dtype=float).reshape(-1)
    if array.shape != (NUM_ARM_JOINTS,) or not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be {NUM_ARM_JOINTS} finite numbers (arm joints), got {value!r}")
    return array
