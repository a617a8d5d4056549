"""CPU time of benchmark episodes with the simulator's integrator as built (explicit Euler, one step per
plant step) and with Drake's default (error-controlled RK3), interleaved in one process.

    python benchmarks/bench_integrator.py [--seed 0] [--indices 7 1] [--repeats 2]

The diagram's only continuous state is the controller's PID integral, which ki = 0 leaves unused, so
the integrator cannot change a result: the rows must be the same in both modes (printed). RK3 takes
its stages between the plant's 1 ms steps and evaluates the tracker and the controller there.
"""

import contextlib

from episode_ab import compare
from pydrake.systems.analysis import ApplySimulatorConfig, SimulatorConfig

from dgg_drake import diagram


@contextlib.contextmanager
def rk3():
    """Drake's default integrator (RK3, error control) instead of the diagram's explicit Euler."""
    built = diagram.SimulationDiagram.create_simulator

    def with_rk3(self):
        simulator = built(self)
        ApplySimulatorConfig(SimulatorConfig(), simulator)
        simulator.Initialize()
        return simulator

    diagram.SimulationDiagram.create_simulator = with_rk3
    try:
        yield
    finally:
        diagram.SimulationDiagram.create_simulator = built


if __name__ == "__main__":
    compare(__doc__, {"rk3": rk3, "euler": contextlib.nullcontext}, new="euler", old="rk3")
