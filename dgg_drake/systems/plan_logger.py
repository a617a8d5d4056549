"""PlanLogger: keeps every trajectory the optimiser adopted, for the replay's per-plan paths."""

from __future__ import annotations

from dataclasses import dataclass, field

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem
from pydrake.trajectories import PiecewisePolynomial

from dgg_drake.systems.context_log import declare_log, log_of
from dgg_drake.systems.trajectory_optimizer import PlanReport


@dataclass
class PlanLog:
    """The adopted plans of one simulation: (time, PlanReport, trajectory) in order, and the last
    report's sequence number seen."""

    plans: list = field(default_factory=list)
    last_sequence: int = 0


class PlanLogger(LeafSystem):
    """Keeps (time, PlanReport, trajectory) for each successful plan, in order, in a PlanLog kept
    in the context (`GetLog(context)`; systems.context_log).

    A measurement sink like WorldStateLogger: it samples `plan_report` periodically and, on a new
    report that succeeded, keeps the `trajectory` input at that moment (a PiecewisePolynomial over
    absolute simulation time, the arm's 7 joints).

    Input ports:
        plan_report: TrajectoryOptimizer's PlanReport.
        trajectory: TrajectoryOptimizer's trajectory.
    """

    def __init__(self, period: float = 0.01, offset: float = 0.009):
        """
        Args:
            period: How often the report is sampled [s].
            offset: Offset of the sampling [s]; after the optimiser's update (offset 0.006 s).
        """
        super().__init__()
        self._log = declare_log(self, "plans", PlanLog)
        self._plan_report_port = self.DeclareAbstractInputPort("plan_report", Value(PlanReport()))
        self._trajectory_port = self.DeclareAbstractInputPort("trajectory", Value(PiecewisePolynomial()))
        self.DeclarePeriodicPublishEvent(period, offset, self._sample)
        self.set_name("plan_logger")

    def GetLog(self, context) -> PlanLog:
        """The PlanLog of the simulation of `context` (this system's context)."""
        return log_of(self._log, context)

    def _sample(self, context):
        log = self.GetLog(context)
        report = self._plan_report_port.Eval(context)
        if report.sequence == log.last_sequence:
            return
        log.last_sequence = report.sequence
        if report.success:
            log.plans.append((report.time, report, self._trajectory_port.Eval(context)))
