"""WorldStateLogger: keeps a time series of World snapshots for the run's report and plots."""

from __future__ import annotations

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.systems.context_log import declare_log, log_of
from dgg_drake.world import World


class WorldStateLogger(LeafSystem):
    """Samples its `world_state` input periodically into a list of Worlds kept in the context.

    Like Drake's VectorLogSink this is a measurement sink whose log lives in the context
    (`GetLog(context)`; systems.context_log): each simulation has its own. World values are
    immutable, so keeping references is cheap.

    Input ports:
        world_state: World.
    """

    def __init__(self, initial_world: World, period: float = 0.02):
        """
        Args:
            initial_world: A World for the input's model value.
            period: Sampling period [s].
        """
        super().__init__()
        self._log = declare_log(self, "worlds", list)
        self._world_state_port = self.DeclareAbstractInputPort("world_state", Value(initial_world))
        self.DeclarePeriodicPublishEvent(period, 0.0, self._sample)
        self.DeclareForcedPublishEvent(self._sample)
        self.set_name("world_state_logger")

    def GetLog(self, context) -> list[World]:
        """The Worlds sampled in the simulation of `context` (this system's context), in time order."""
        return log_of(self._log, context)

    def _sample(self, context):
        worlds = self.GetLog(context)
        world = self._world_state_port.Eval(context)
        if not worlds or worlds[-1].time < world.time:
            worlds.append(world)
