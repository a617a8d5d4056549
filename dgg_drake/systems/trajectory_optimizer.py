"""TrajectoryOptimizer: replans the arm's trajectory whenever the cost parameters H change.

A thin shell over dgg_drake.planning.optimizer.MotionPlanner. A periodic unrestricted update (every
`period` seconds, offset from the other systems' updates and the language events, since events at
one instant see the state from before that instant) compares the sequence number of the
`cost_parameters` input with the last one it planned for.

Planning takes time, and a real arm keeps moving meanwhile: a plan requested at time t takes effect
at t + L, where L is the planning latency (`planning_latency` if given, for reproducible runs;
otherwise the measured wall time of the plan). The plan starts from the PREDICTED state at t + L,
the running trajectory evaluated there (q and q'), so the arm follows the old plan until t + L and
the new one from then on, continuous in position and velocity. A "stop" plans to where the hand
comes to rest ahead along its motion, or, when no plan reaches that point, to rest without a target
(plan_with_brake). With a measured latency the state at t + L must be predicted before the plan's
wall time is known: the prediction is 1.25 x the previous plan's wall time (at least
`initial_latency_estimate`); a plan that took longer than predicted is made again from the state at
1.25 x the time spent so far, until it is in time (at most MAX_PLAN_ATTEMPTS, after which the last
plan takes effect at its predicted time; the total wall time is what is reported). When the arm
stands still from the predicted time until the plan is ready (at rest before a first plan, or after
the running plan's end), the late plan starts from where the arm stands and takes effect when it is
ready: planning again would solve the same problem. A replan is warm-started from the remainder of
the running plan.
When the plan from the predicted state fails, or leans the held object beyond its bound, a plan
from the running plan's next rest (a waypoint it passes at rest) is tried too, and kept if it is
better (`_plan_from_next_rest`); it then takes effect at that rest, if it is ready by then.

Abstract state: one small frozen _OptimizerState (the spliced HermiteTrajectory over absolute time:
the old plan up to the switch, the new one after; the last report; the latency estimate), replaced
with set_value on every change, never mutated.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import EventStatus, LeafSystem
from pydrake.trajectories import PiecewisePolynomial

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.planning.results import PlanResult
from dgg_drake.planning.trajectory import HermiteTrajectory, next_rest, remainder, splice, stands_still
from dgg_drake.systems.messages import CostParametersCommand
from dgg_drake.world import NUM_ARM_JOINTS, World


@dataclass(frozen=True)
class PlanReport:
    """The outcome of the latest planning request (the `plan_report` port).

    Attributes:
        sequence: The cost-parameter sequence number it answered (0: nothing planned yet).
        time: Simulation time of the request [s].
        success: Whether the new trajectory was adopted.
        planning_ms: Wall time of the plan [ms] (all its attempts, see the module docstring).
        attempts: How many times it was planned (more than once when a plan came too late for the
            state it started from, see the module docstring).
        effective_time: Simulation time from which the arm follows the new trajectory [s]
            (time + the planning latency; NaN when the plan failed and nothing changed).
        message: "ok", or why the old trajectory was kept.
        solver: "snopt" or "ipopt".
        solver_success: Whether the solver certified convergence (success is decided by the
            plan's measured numbers, see PlanResult).
        start: The winning initial guess.
        duration: Duration of the planned trajectory [s] (0 if none).
        min_clearance: Smallest robot-obstacle distance of the plan [m] (capped; see PlanResult).
        terminal_position_error: Distance of the plan's end from the target [m] (NaN: no target).
        cost_terms: Unweighted cost terms of the plan, by name.
    """

    sequence: int = 0
    time: float = 0.0
    success: bool = False
    planning_ms: float = 0.0
    attempts: int = 0
    effective_time: float = float("nan")
    message: str = "no plan yet"
    solver: str = ""
    solver_success: bool = False
    start: str = ""
    duration: float = 0.0
    min_clearance: float = float("nan")
    terminal_position_error: float = float("nan")
    cost_terms: tuple = ()


REPORTED_PLAN_FIELDS = (
    "success",
    "solver",
    "solver_success",
    "start",
    "duration",
    "min_clearance",
    "terminal_position_error",
)
"""The PlanResult fields a PlanReport carries as they are."""

INITIAL_LATENCY_ESTIMATE = 0.3
"""First guess of a plan's wall time [s] when the latency is measured, and the least prediction."""
LATE_PLAN_GROWTH = 1.25
"""A plan that finished after its predicted switch is made again from the state at this many
times the wall time spent so far."""
MAX_PLAN_ATTEMPTS = 3


@dataclass(frozen=True)
class _OptimizerState:
    sequence: int  # last cost-parameter sequence number answered
    trajectory: HermiteTrajectory | None  # over ABSOLUTE time; None: hold `hold_position`
    hold_position: np.ndarray  # (7,) where the arm rests before the first plan
    report: PlanReport
    latency_estimate: float  # [s], the prediction horizon of the next plan (measured mode)

    def __deepcopy__(self, memo: dict) -> _OptimizerState:
        """The state itself: it is frozen and replaced (set_value), never changed in place, so the copy
        Drake makes of abstract state before every update may share it (docs/benchmark.md)."""
        return self


class TrajectoryOptimizer(LeafSystem):
    """Plans 7-joint arm trajectories from cost parameters; keeps the previous one on failure.

    Input ports:
        cost_parameters: CostParametersCommand (a new `sequence` triggers a replan; `parameters`
            None means "no task": the arm comes smoothly to rest).
        world_state: World (object poses for collision checking; the robot state in it is not
            used for the start, which is the reference state).
    Output ports:
        trajectory: PiecewisePolynomial over ABSOLUTE simulation time, 7 rows (ARM_JOINT_NAMES
            order); before the first plan it holds the initial arm configuration.
        plan_report: PlanReport of the latest request.
    """

    def __init__(
        self,
        initial_world: World,
        options: PlannerOptions | None = None,
        period: float = 0.01,
        offset: float = 0.006,
        planning_latency: float | None = None,
        initial_latency_estimate: float = INITIAL_LATENCY_ESTIMATE,
    ):
        """
        Args:
            initial_world: The scene at the start; its robot.q is the initial hold configuration.
            options: Planner settings (PlannerOptions() if None).
            period: How often the sequence number is checked [s].
            offset: Offset of that periodic update [s]; keep it off the language-event times and
                after the ConstraintMapper's update (offset 0.002 s, period 0.01 s).
            planning_latency: Fixed time from a request to the moment its plan takes effect [s]
                (reproducible runs, tests); None: the measured wall time of each plan.
            initial_latency_estimate: The first prediction horizon when the latency is measured [s].
        """
        super().__init__()
        if period <= 0 or offset < 0:
            raise ValueError(f"period must be > 0 and offset >= 0 s, got period={period}, offset={offset}")
        if planning_latency is not None and not planning_latency >= 0:
            raise ValueError(f"planning_latency must be >= 0 s or None, got {planning_latency}")
        if not initial_latency_estimate > 0:
            raise ValueError(f"initial_latency_estimate must be > 0 s, got {initial_latency_estimate}")
        self._planning_latency = planning_latency
        self._initial_latency_estimate = initial_latency_estimate
        # The planner sees every object as one box: an open container as its floor and walls.
        self._planner = MotionPlanner(
            initial_world.as_obstacle_boxes(initial_world.robot.holding), options or PlannerOptions()
        )
        hold = np.array(initial_world.robot.q, dtype=float).reshape(NUM_ARM_JOINTS)
        hold.setflags(write=False)
        initial = _OptimizerState(0, None, hold, PlanReport(), initial_latency_estimate)
        self._state_index = self.DeclareAbstractState(Value(initial))
        self._cost_parameters_port = self.DeclareAbstractInputPort("cost_parameters", Value(CostParametersCommand()))
        self._world_port = self.DeclareAbstractInputPort("world_state", Value(initial_world))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, offset, self._update)
        state_ticket = {self.abstract_state_ticket(self._state_index)}
        self._trajectory_port = self.DeclareAbstractOutputPort(
            "trajectory",
            lambda: Value(PiecewisePolynomial(hold.reshape(-1, 1))),
            self._calc_trajectory,
            prerequisites_of_calc=state_ticket,
        )
        self._report_port = self.DeclareAbstractOutputPort(
            "plan_report",
            lambda: Value(PlanReport()),
            self._calc_report,
            prerequisites_of_calc=state_ticket,
        )
        self.set_name("trajectory_optimizer")

    @property
    def planner(self) -> MotionPlanner:
        return self._planner

    def _get(self, context) -> _OptimizerState:
        return context.get_abstract_state(self._state_index).get_value()

    @staticmethod
    def reference_state(state: _OptimizerState, time: float) -> tuple[np.ndarray, np.ndarray]:
        """(q, q') of the current trajectory at absolute `time` (the hold before the first plan)."""
        if state.trajectory is None:
            return np.array(state.hold_position), np.zeros(NUM_ARM_JOINTS)
        return state.trajectory.value(time), state.trajectory.derivative(time)

    def _update(self, context, state):
        current = self._get(context)
        command = self._cost_parameters_port.Eval(context)
        if command.sequence == current.sequence or command.sequence == 0:
            # The state is as it was: Drake then keeps it (no copy back), so the trajectory output
            # and what depends on it stay cached (rebuilt 100 times a second otherwise).
            return EventStatus.DidNothing()
        now = context.get_time()
        world = self._world_port.Eval(context).as_obstacle_boxes(keep_whole=command.holding)
        # No task: come smoothly to rest where the arm is (smoothness and collision only).
        H = command.parameters if command.parameters is not None else CostParameters()
        fixed = self._planning_latency
        latency = fixed if fixed is not None else current.latency_estimate
        started = time.perf_counter()
        late_plan = None
        attempts = 0
        for _ in range(MAX_PLAN_ATTEMPTS):
            attempts += 1
            switch = now + latency
            q_ref, v_ref = self.reference_state(current, switch)
            # Warm start: the plan that came too late (it starts a little earlier on the same
            # running motion), else the rest of the running plan.
            warm_start = late_plan
            if warm_start is None and current.trajectory is not None:
                warm_start = remainder(current.trajectory, switch)
            attempt_started = time.perf_counter()
            result = plan_with_brake(
                self._planner, world, H, q_ref, v_ref, command.holding, warm_start, command.brake_lookahead
            )
            last_attempt_s = time.perf_counter() - attempt_started
            elapsed = time.perf_counter() - started
            if fixed is not None or elapsed <= latency:
                break
            if stands_still(current.trajectory, switch, now + elapsed):
                # The arm has not moved since the predicted switch: the plan starts from where it
                # stands when the plan is ready (the same problem again would take as long).
                switch = now + elapsed
                break
            # Too late for the predicted switch: plan again from further ahead.
            latency = LATE_PLAN_GROWTH * elapsed
            late_plan = result.trajectory if result.success else None
        if (not result.success or result.leans) and command.brake_lookahead is None:
            from_rest = self._plan_from_next_rest(current.trajectory, switch, world, H, command.holding, result)
            elapsed = time.perf_counter() - started
            if from_rest is not None and (fixed is not None or now + elapsed <= from_rest[1]):
                result, switch = from_rest
        estimate = current.latency_estimate
        if fixed is None:
            estimate = max(self._initial_latency_estimate, LATE_PLAN_GROWTH * last_attempt_s)
        report = PlanReport(
            sequence=command.sequence,
            time=now,
            planning_ms=1e3 * elapsed,
            attempts=attempts,
            effective_time=switch if result.success else float("nan"),
            message=result.message if result.success else f"kept the previous trajectory: {result.message}",
            cost_terms=tuple(sorted(result.cost_terms.items())),
            **{name: getattr(result, name) for name in REPORTED_PLAN_FIELDS},
        )
        trajectory = current.trajectory
        if result.success:
            trajectory = splice(current.trajectory, 0.0, current.hold_position, result.trajectory, switch, now)
        new = _OptimizerState(command.sequence, trajectory, current.hold_position, report, estimate)
        state.get_mutable_abstract_state(self._state_index).set_value(new)

    def _plan_from_next_rest(self, running, switch, world, H, holding, first: PlanResult):
        """(a plan from where the running plan next comes to rest after `switch`, that rest's time)
        when it does better than `first`, the plan from the state at `switch`, which failed or
        leaned the held object; None if there is no such rest or it does no better.

        A rest is a waypoint the running plan passes at rest. Near it the arm moves slowly, and a
        replan from a state just short of it can find nothing, or only a roundabout path (measured:
        the default scenario with a planning latency of 1.75 s, the replan's hand dropped to 0.35 m,
        below the table's top, and swung back up: 1.9 m of hand path for 0.55 m between its ends).
        From the rest the planner plans as it planned the running plan's second leg (0.94 m there).
        Better means: it succeeds and `first` failed, or it does not lean, or its hand path is
        shorter (neither kept the object upright, so the more direct motion wins).

        When `first` failed, the running plan's end counts as a rest too: a place's "don't put it
        there" said as the held can came down beside a bowl found no plan from the moving state, four
        times 10 ms apart, and the can stayed in the hand at the rejected spot (seed 2026, episode 37);
        from that spot at rest the hand can carry it on. (Not for a lean: the end may be what the
        person just refused.)"""
        rest = None if running is None else next_rest(running, switch, include_end=not first.success)
        if rest is None:
            return None
        result = self._planner.plan(
            world, H, running.value(rest), np.zeros(NUM_ARM_JOINTS), holding, warm_start=remainder(running, rest)
        )
        better = result.success and (
            not first.success
            or not result.leans
            or self._hand_path_length(result.trajectory) < self._hand_path_length(first.trajectory)
        )
        if not better:
            return None
        message = f"{result.message} (planned from the running plan's rest at {rest:.2f} s; "
        message += f"from {switch:.2f} s: {first.message})"
        return replace(result, message=message), rest

    def _hand_path_length(self, trajectory: HermiteTrajectory, samples: int = 200) -> float:
        """Length of the path gripper_link's origin follows along `trajectory` [m] (sampled)."""
        q = trajectory.value(np.linspace(trajectory.start_time(), trajectory.end_time(), samples))
        p_WG = self._planner.model.kinematics.forward(q).p_WG
        return float(np.sum(np.linalg.norm(np.diff(p_WG, axis=0), axis=1)))

    def _calc_trajectory(self, context, output):
        state = self._get(context)
        if state.trajectory is None:
            output.set_value(PiecewisePolynomial(np.asarray(state.hold_position).reshape(-1, 1)))
        else:
            output.set_value(state.trajectory.to_piecewise_polynomial(state.trajectory.start_time()))

    def _calc_report(self, context, output):
        output.set_value(self._get(context).report)


def _braking_target(planner: MotionPlanner, H: CostParameters, q, v, lookahead: float | None):
    """H with a stop's target where the hand comes to rest from (q, v), the state predicted for
    the moment the plan takes effect: the gripper's position + lookahead x its velocity (as a
    person braking would, ahead along the motion); H itself when `lookahead` is None.

    The mapper chose its stop point when "stop" was grounded; by the time the plan takes effect
    the hand has passed it, and a plan to it would bring the hand back.
    """
    if lookahead is None or H.position_weight <= 0:
        return H
    p_WG, v_WG = planner.model.kinematics.gripper_motion(q, v)
    return replace(H, target_position=p_WG + lookahead * v_WG)


def plan_with_brake(planner: MotionPlanner, world, H: CostParameters, q, v, holding, warm_start, lookahead):
    """planner.plan from (q, v) for H, a stop's target at its braking point (_braking_target).

    A stop whose braking point no plan reaches (measured: 5 cm above the can the hand was coming
    down to grasp, where the fingers cannot be clear of it) comes to rest where the smoothness and
    collision terms bring it, H without its target; if that fails too, the braking plan's result."""
    braked = _braking_target(planner, H, q, v, lookahead)
    result = planner.plan(world, braked, q, v, holding, warm_start=warm_start)
    if result.success or braked is H:
        return result
    rest = planner.plan(world, replace(braked, position_weight=0.0), q, v, holding)
    if not rest.success:
        return result
    return replace(
        rest,
        message=f"ok: came to rest short of the braking point, which no plan reached ({result.message})",
        solve_time=result.solve_time + rest.solve_time,
    )
