"""TrajectoryOptimizer: replans the arm's trajectory whenever the cost parameters H change.

A thin shell over dgg_drake.planning.optimizer.MotionPlanner. A periodic unrestricted update (every
`period` seconds, offset from the other systems' updates and the language events, since events at
one instant see the state from before that instant) compares the sequence number of the
`cost_parameters` input with the last one it planned for. On a new number it plans from the
REFERENCE state, its own current trajectory evaluated now (q and q'), so the new motion continues
the old one without a velocity jump, in the scene of the `world_state` input. A successful plan
replaces the trajectory; a failed one keeps the old trajectory and says why on `plan_report`.

Abstract state: one small frozen _OptimizerState (the HermiteTrajectory, its absolute start time,
the last report), replaced with set_value on every change, never mutated.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem
from pydrake.trajectories import PiecewisePolynomial

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.planning.trajectory import HermiteTrajectory
from dgg_drake.systems.messages import CostParametersCommand
from dgg_drake.world import NUM_ARM_JOINTS, World


@dataclass(frozen=True)
class PlanReport:
    """The outcome of the latest planning request (the `plan_report` port).

    Attributes:
        sequence: The cost-parameter sequence number it answered (0: nothing planned yet).
        time: Simulation time of the request [s].
        success: Whether the new trajectory was adopted.
        planning_ms: Wall time of the plan [ms].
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
    message: str = "no plan yet"
    solver: str = ""
    solver_success: bool = False
    start: str = ""
    duration: float = 0.0
    min_clearance: float = float("nan")
    terminal_position_error: float = float("nan")
    cost_terms: tuple = ()


@dataclass(frozen=True)
class _OptimizerState:
    sequence: int  # last cost-parameter sequence number answered
    trajectory: HermiteTrajectory | None  # None: hold `hold_position`
    start_time: float  # absolute time of the trajectory's t = 0 [s]
    hold_position: np.ndarray  # (7,) where the arm rests before the first plan
    report: PlanReport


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
    ):
        """
        Args:
            initial_world: The scene at the start; its robot.q is the initial hold configuration.
            options: Planner settings (PlannerOptions() if None).
            period: How often the sequence number is checked [s].
            offset: Offset of that periodic update [s]; keep it off the language-event times and
                after the ConstraintMapper's update (offset 0.002 s, period 0.01 s).
        """
        super().__init__()
        if period <= 0 or offset < 0:
            raise ValueError(
                f"period must be > 0 and offset >= 0 s, got period={period}, offset={offset}"
            )
        self._planner = MotionPlanner(initial_world, options or PlannerOptions())
        hold = np.array(initial_world.robot.q, dtype=float).reshape(NUM_ARM_JOINTS)
        hold.setflags(write=False)
        initial = _OptimizerState(0, None, 0.0, hold, PlanReport())
        self._state_index = self.DeclareAbstractState(Value(initial))
        self._cost_parameters_port = self.DeclareAbstractInputPort(
            "cost_parameters", Value(CostParametersCommand())
        )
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
        local = time - state.start_time
        return state.trajectory.value(local), state.trajectory.derivative(local)

    def _update(self, context, state):
        current = self._get(context)
        command = self._cost_parameters_port.Eval(context)
        if command.sequence == current.sequence or command.sequence == 0:
            return
        now = context.get_time()
        world = self._world_port.Eval(context)
        q_ref, v_ref = self.reference_state(current, now)
        # No task: come smoothly to rest where the arm is (smoothness and collision only).
        H = command.parameters if command.parameters is not None else CostParameters()
        result = self._planner.plan(world, H, q_ref, v_ref, command.holding)
        report = PlanReport(
            sequence=command.sequence,
            time=now,
            success=result.success,
            planning_ms=1e3 * result.solve_time,
            message=result.message
            if result.success
            else f"kept the previous trajectory: {result.message}",
            solver=result.solver,
            solver_success=result.solver_success,
            start=result.start,
            duration=result.duration,
            min_clearance=result.min_clearance,
            terminal_position_error=result.terminal_position_error,
            cost_terms=tuple(sorted(result.cost_terms.items())),
        )
        if result.success:
            new = _OptimizerState(
                command.sequence, result.trajectory, now, current.hold_position, report
            )
        else:
            new = _OptimizerState(
                command.sequence,
                current.trajectory,
                current.start_time,
                current.hold_position,
                report,
            )
        state.get_mutable_abstract_state(self._state_index).set_value(new)

    def _calc_trajectory(self, context, output):
        state = self._get(context)
        if state.trajectory is None:
            output.set_value(PiecewisePolynomial(np.asarray(state.hold_position).reshape(-1, 1)))
        else:
            output.set_value(state.trajectory.to_piecewise_polynomial(state.start_time))

    def _calc_report(self, context, output):
        output.set_value(self._get(context).report)
