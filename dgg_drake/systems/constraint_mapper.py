"""ConstraintMapper: groundings in, cost parameters (and grasp commands) out, composing over time."""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.mapping import (
    STOP_LOOKAHEAD,
    MappingError,
    TaskState,
    advance_task,
    apply_instructions,
    on_grasp_failed,
    on_plan_failed,
)
from dgg_drake.systems.messages import CostParametersCommand, GroundingMessage, ObjectName
from dgg_drake.systems.scene_objects import GraspCommand
from dgg_drake.systems.trajectory_optimizer import PlanReport
from dgg_drake.world import World


@dataclass(frozen=True)
class MappingReport:
    """What the mapper did with the latest command (the `mapping_report` port).

    Attributes:
        sequence: The grounding's sequence number (0: none yet).
        time: When it was mapped [s].
        applied: Whether the command changed the task.
        message: What happened ("placing cube on table", "not understood: ...", ...).
    """

    sequence: int = 0
    time: float = 0.0
    applied: bool = False
    message: str = ""


@dataclass(frozen=True)
class _MapperState:
    task: TaskState
    grounding_sequence: int
    report: MappingReport
    parameters_time: float = 0.0  # when task.parameters last changed [s]
    failure_handled: int = 0  # the cost-parameter sequence whose failed plan was last handled
    grasps_seen: int = 0  # how many of the grasp attempts on `grasp_attempts` have been looked at

    def __deepcopy__(self, memo: dict) -> _MapperState:
        """The state itself: it is frozen and replaced (set_value), never changed in place, so the copy
        Drake makes of abstract state before every update may share it (docs/benchmark.md)."""
        return self


class ConstraintMapper(LeafSystem):
    """Keeps the task state and turns each new grounding into cost parameters.

    A grounding that was not understood, or that cannot be carried out, changes nothing (the
    motion goes on as it was) and is reported on `mapping_report`. Between commands the mapper
    watches the gripper: on arrival it grasps or releases and starts the next queued task.

    Input ports:
        grounding: GroundingMessage.
        world_state: World.
        plan_report: the TrajectoryOptimizer's PlanReport (optional): when the plan of the current
            parameters fails, the mapper adapts (mapping.on_plan_failed) -- the paper's feedback from
            the executed plan to the language side.
        grasp_attempts: PhysicalObjects' `grasps` (optional; objects as bodies): when a grasp closed
            on nothing, the mapper tries again or holds still and says why (mapping.on_grasp_failed).
    Output ports:
        cost_parameters: CostParametersCommand (its sequence increases when H changes).
        grasp: GraspCommand for SceneObjects.
        mapping_report: MappingReport.
        task_state: TaskState (for logs and tests).
        grasp_target: ObjectName: the object the gripper is reaching to grasp.
    """

    def __init__(self, initial_world: World, to_instructions, period: float = 0.01, offset: float = 0.002):
        """
        Args:
            initial_world: The world at the start (what is held).
            to_instructions: Callable(grounding result) -> list of mapping.Instruction, or None
                when the result was not understood.
            period: How often the mapper looks at its inputs [s].
            offset: Offset of its periodic update [s]; keep it after the GroundingSystem's (events
                at one instant see the state from before that instant's updates).
        """
        super().__init__()
        self._to_instructions = to_instructions
        initial = _MapperState(TaskState.initial(initial_world), 0, MappingReport())
        self._state_index = self.DeclareAbstractState(Value(initial))
        self._grounding_port = self.DeclareAbstractInputPort("grounding", Value(GroundingMessage()))
        self._world_port = self.DeclareAbstractInputPort("world_state", Value(initial_world))
        self._plan_report_port = self.DeclareAbstractInputPort("plan_report", Value(PlanReport()))
        self._grasp_attempts_port = self.DeclareAbstractInputPort("grasp_attempts", Value(()))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, offset, self._update)
        # Outputs are read from the state only (no direct feedthrough from the inputs).
        from_state = {self.abstract_state_ticket(self._state_index)}
        self._cost_parameters_port = self.DeclareAbstractOutputPort(
            "cost_parameters",
            lambda: Value(CostParametersCommand()),
            self._calc_cost_parameters,
            prerequisites_of_calc=from_state,
        )
        self._grasp_port = self.DeclareAbstractOutputPort(
            "grasp", lambda: Value(GraspCommand()), self._calc_grasp, prerequisites_of_calc=from_state
        )
        self._report_port = self.DeclareAbstractOutputPort(
            "mapping_report",
            lambda: Value(MappingReport()),
            self._calc_report,
            prerequisites_of_calc=from_state,
        )
        self._task_port = self.DeclareAbstractOutputPort(
            "task_state", lambda: Value(initial.task), self._calc_task, prerequisites_of_calc=from_state
        )
        self._grasp_target_port = self.DeclareAbstractOutputPort(
            "grasp_target",
            lambda: Value(ObjectName()),
            self._calc_grasp_target,
            prerequisites_of_calc=from_state,
        )
        self.set_name("constraint_mapper")

    def _get(self, context) -> _MapperState:
        return context.get_abstract_state(self._state_index).get_value()

    def _update(self, context, state):
        current = self._get(context)
        world = self._world_port.Eval(context)
        task, report, sequence = current.task, current.report, current.grounding_sequence
        message = self._grounding_port.Eval(context)
        if message.sequence != sequence:
            sequence = message.sequence
            task, report = self._apply(task, message, world, context.get_time())
        failure_handled = current.failure_handled
        if self._plan_report_port.HasValue(context):
            plan = self._plan_report_port.Eval(context)
            failed = plan.sequence == task.sequence and plan.sequence > 0 and not plan.success
            if failed and plan.sequence != failure_handled:
                failure_handled = plan.sequence
                task = on_plan_failed(task, world)
        grasps_seen = current.grasps_seen
        if self._grasp_attempts_port.HasValue(context):
            attempts = self._grasp_attempts_port.Eval(context)
            for attempt in attempts[grasps_seen:]:
                if not attempt.held:
                    task = on_grasp_failed(task, world, attempt.object, attempt.message)
            grasps_seen = len(attempts)
        task = advance_task(task, world)
        if (
            task is not current.task
            or sequence != current.grounding_sequence
            or failure_handled != current.failure_handled
            or grasps_seen != current.grasps_seen
        ):
            changed = task.sequence != current.task.sequence
            parameters_time = context.get_time() if changed else current.parameters_time
            state.get_mutable_abstract_state(self._state_index).set_value(
                _MapperState(task, sequence, report, parameters_time, failure_handled, grasps_seen)
            )

    def _apply(self, task: TaskState, message: GroundingMessage, world: World, time: float):
        result = message.result
        if getattr(result, "understood", False) and getattr(result, "ambiguous", False):
            return task, MappingReport(
                message.sequence, time, False, f"ambiguous: {result.question}; the motion goes on as it was"
            )
        instructions = None if result is None else self._to_instructions(result)
        if not instructions:
            why = f" ({result.reason})" if getattr(result, "reason", "") else ""
            return task, MappingReport(
                message.sequence, time, False, f"not understood{why}; the motion goes on as it was"
            )
        try:
            new = apply_instructions(task, instructions, world)
        except MappingError as error:
            return task, MappingReport(message.sequence, time, False, f"cannot do that: {error}")
        return new, MappingReport(message.sequence, time, True, new.last_event)

    def _calc_cost_parameters(self, context, output):
        current = self._get(context)
        task = current.task
        # A stop's rest point is chosen by the planner, from the state when its plan takes effect.
        stopping = task.current is not None and task.current.kind == "stop"
        output.set_value(
            CostParametersCommand(
                task.sequence,
                current.parameters_time,
                task.parameters,
                task.holding,
                STOP_LOOKAHEAD if stopping else None,
            )
        )

    def _calc_grasp(self, context, output):
        task = self._get(context).task
        output.set_value(GraspCommand(task.grasp_sequence, task.holding))

    def _calc_report(self, context, output):
        output.set_value(self._get(context).report)

    def _calc_task(self, context, output):
        output.set_value(self._get(context).task)

    def _calc_grasp_target(self, context, output):
        current = self._get(context).task.current
        output.set_value(ObjectName(current.object if current is not None and current.kind == "pick" else None))
