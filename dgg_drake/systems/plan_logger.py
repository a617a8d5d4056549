"""PlanLogger: keeps every trajectory the optimiser adopted, for the replay's per-plan paths."""

from __future__ import annotations

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem


class PlanLogger(LeafSystem):
    """Keeps (time, PlanReport, trajectory) for each successful plan, in order, in `self.plans`.

    A measurement sink like WorldStateLogger: it samples `plan_report` periodically and, on a new
    report that succeeded, keeps the `trajectory` input at that moment (a PiecewisePolynomial over
    absolute simulation time, the arm's 7 joints). Call reset() before simulating again.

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
        self._plan_report_port = self.DeclareAbstractInputPort("plan_report", Value(object()))
        self._trajectory_port = self.DeclareAbstractInputPort("trajectory", Value(object()))
        self.reset()
        self.DeclarePeriodicPublishEvent(period, offset, self._sample)
        self.set_name("plan_logger")

    def reset(self) -> None:
        self.plans = []
        self._last_sequence = 0

    def _sample(self, context):
        report = self._plan_report_port.Eval(context)
        if report.sequence == self._last_sequence:
            return
        self._last_sequence = report.sequence
        if report.success:
            self.plans.append((report.time, report, self._trajectory_port.Eval(context)))
