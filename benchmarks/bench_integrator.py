"""CPU time of benchmark episodes with the simulator's integrator as built (explicit Euler, one step per
plant step) and with Drake's default (error-controlled RK3), interleaved in one process.

    python benchmarks/bench_integrator.py [--seed 0] [--indices 7 1] [--repeats 2]

The diagram's only continuous state is the controller's PID integral, which ki = 0 leaves unused, so
the integrator cannot change a result: the rows must be the same in both modes (printed). RK3 takes
its stages between the plant's 1 ms steps and evaluates the tracker and the controller there.
"""

import argparse
import time

from pydrake.systems.analysis import ApplySimulatorConfig, SimulatorConfig

from dgg_drake import diagram
from dgg_drake.benchmark import tasks


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--indices", type=int, nargs="+", default=[7, 1])
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    built = diagram.SimulationDiagram.create_simulator

    def with_rk3(self):
        simulator = built(self)
        ApplySimulatorConfig(SimulatorConfig(), simulator)  # Drake's default: RK3, error control
        simulator.Initialize()
        return simulator

    tasks._grounder()
    cpu: dict[str, list[float]] = {"rk3": [], "euler": []}
    results: dict[str, list] = {"rk3": [], "euler": []}
    for repeat in range(args.repeats):
        for mode in cpu:
            if mode == "rk3":
                diagram.SimulationDiagram.create_simulator = with_rk3
            try:
                started = time.process_time()
                rows = [tasks.run_episode(args.seed, index) for index in args.indices]
                cpu[mode].append(time.process_time() - started)
            finally:
                diagram.SimulationDiagram.create_simulator = built
            results[mode].append([(r["success"], r["failed_checks"], r["min_clearance_m"], r["n_plans"]) for r in rows])
            print(f"{mode:6s} run {repeat}: {cpu[mode][-1]:.2f} s CPU, {results[mode][-1]}", flush=True)
    same = all(r == results["euler"][0] for mode in results for r in results[mode])
    print(
        f"episodes {args.indices} of seed {args.seed}: euler / rk3 CPU: "
        f"{sum(cpu['euler']) / sum(cpu['rk3']):.2f}; same results: {same}"
    )


if __name__ == "__main__":
    main()
