"""WorldStateLogger: keeps a time series of World snapshots for the run's report and plots."""

from __future__ import annotations

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem


class WorldStateLogger(LeafSystem):
    """Samples its `world_state` input periodically into `self.worlds` (a Python list).

    Like Drake's VectorLogSink this is a measurement sink; World values are immutable, so keeping
    references is cheap. Call reset() before simulating again.

    Input ports:
        world_state: World.
    """

    def __init__(self, period: float = 0.02):
        """
        Args:
            period: Sampling period [s].
        """
        super().__init__()
        self.worlds = []
        self._world_state_port = self.DeclareAbstractInputPort("world_state", Value(object()))
        self.DeclarePeriodicPublishEvent(period, 0.0, self._sample)
        self.DeclareForcedPublishEvent(self._sample)
        self.set_name("world_state_logger")

    def reset(self) -> None:
        self.worlds = []

    def _sample(self, context):
        world = self._world_state_port.Eval(context)
        if not self.worlds or self.worlds[-1].time < world.time:
            self.worlds.append(world)
