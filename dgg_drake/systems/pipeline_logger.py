"""PipelineLogger: records what the language pipeline did with each command, for the report."""

from __future__ import annotations

from dataclasses import dataclass, field

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.systems.constraint_mapper import MappingReport
from dgg_drake.systems.context_log import declare_log, log_of
from dgg_drake.systems.messages import CostParametersCommand, GroundingMessage
from dgg_drake.systems.trajectory_optimizer import PlanReport


@dataclass
class PipelineLog:
    """Every new value of the pipeline's messages in one simulation, in order, as (time, value)."""

    groundings: list = field(default_factory=list)
    mapping_reports: list = field(default_factory=list)
    cost_parameters: list = field(default_factory=list)
    plan_reports: list = field(default_factory=list)


class PipelineLogger(LeafSystem):
    """Keeps every new value of the pipeline's messages, once per new sequence number, in a
    PipelineLog kept in the context (`GetLog(context)`; systems.context_log).

    Input ports:
        grounding: GroundingMessage.
        mapping_report: ConstraintMapper's MappingReport.
        cost_parameters: CostParametersCommand.
        plan_report: TrajectoryOptimizer's PlanReport.
    """

    def __init__(self, period: float = 0.01, offset: float = 0.009):
        super().__init__()
        self._log = declare_log(self, "pipeline", PipelineLog)
        self._ports = {
            "groundings": self.DeclareAbstractInputPort("grounding", Value(GroundingMessage())),
            "mapping_reports": self.DeclareAbstractInputPort("mapping_report", Value(MappingReport())),
            "cost_parameters": self.DeclareAbstractInputPort("cost_parameters", Value(CostParametersCommand())),
            "plan_reports": self.DeclareAbstractInputPort("plan_report", Value(PlanReport())),
        }
        self.DeclarePeriodicPublishEvent(period, offset, self._sample)
        self.set_name("pipeline_logger")

    def GetLog(self, context) -> PipelineLog:
        """The PipelineLog of the simulation of `context` (this system's context)."""
        return log_of(self._log, context)

    def _sample(self, context):
        logged = self.GetLog(context)
        for name, port in self._ports.items():
            value = port.Eval(context)
            log = getattr(logged, name)
            # A report without a sequence number is logged when it changes.
            key = getattr(value, "sequence", None)
            last = getattr(log[-1][1], "sequence", None) if log else 0
            if key != last if key is not None else (not log or log[-1][1] != value):
                log.append((context.get_time(), value))
