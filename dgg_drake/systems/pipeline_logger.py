"""PipelineLogger: records what the language pipeline did with each command, for the report."""

from __future__ import annotations

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.systems.messages import CostParametersCommand, GroundingMessage


class PipelineLogger(LeafSystem):
    """Keeps every new value of the pipeline's messages, in order, as (time, value) pairs.

    A measurement sink like WorldStateLogger: `groundings`, `mapping_reports`, `cost_parameters`
    and `plan_reports` are Python lists, filled once per new sequence number. Call reset() before
    simulating again.

    Input ports:
        grounding: GroundingMessage.
        mapping_report: ConstraintMapper's MappingReport.
        cost_parameters: CostParametersCommand.
        plan_report: TrajectoryOptimizer's PlanReport.
    """

    def __init__(self, period: float = 0.01, offset: float = 0.009):
        super().__init__()
        self._ports = {
            "groundings": self.DeclareAbstractInputPort("grounding", Value(GroundingMessage())),
            "mapping_reports": self.DeclareAbstractInputPort("mapping_report", Value(object())),
            "cost_parameters": self.DeclareAbstractInputPort("cost_parameters", Value(CostParametersCommand())),
            "plan_reports": self.DeclareAbstractInputPort("plan_report", Value(object())),
        }
        self.reset()
        self.DeclarePeriodicPublishEvent(period, offset, self._sample)
        self.set_name("pipeline_logger")

    def reset(self) -> None:
        self.groundings, self.mapping_reports, self.cost_parameters, self.plan_reports = [], [], [], []

    def _sample(self, context):
        for name, port in self._ports.items():
            value = port.Eval(context)
            log = getattr(self, name)
            # A report without a sequence number is logged when it changes.
            key = getattr(value, "sequence", None)
            last = getattr(log[-1][1], "sequence", None) if log else 0
            if key != last if key is not None else (not log or log[-1][1] != value):
                log.append((context.get_time(), value))
