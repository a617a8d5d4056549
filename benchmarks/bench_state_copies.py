"""CPU time of benchmark episodes with the frozen abstract states shared (`__deepcopy__`) and deep-copied.

    python benchmarks/bench_state_copies.py [--seed 0] [--indices 7 1] [--repeats 2]

Drake clones every `Value[object]` abstract state before each unrestricted update (by deep copy):
four systems at 100 ticks a second. The states are frozen dataclasses that are replaced, never
changed in place (GroundingMessage, the mapper's, the optimiser's and the scene objects' state), so
sharing them is safe. Prints each run's CPU time and result, then the ratio; the results must be
the same in both modes.
"""

import argparse
import time

from dgg_drake.benchmark import tasks
from dgg_drake.systems import constraint_mapper, messages, scene_objects, trajectory_optimizer

SHARED_STATES = (
    messages.GroundingMessage,
    constraint_mapper._MapperState,
    trajectory_optimizer._OptimizerState,
    scene_objects._ObjectsState,
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--indices", type=int, nargs="+", default=[7, 1])
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    shared = {cls: cls.__deepcopy__ for cls in SHARED_STATES}
    tasks._grounder()
    cpu: dict[str, list[float]] = {"deep-copied": [], "shared": []}
    results: dict[str, list] = {"deep-copied": [], "shared": []}
    for repeat in range(args.repeats):
        for mode in cpu:
            if mode == "deep-copied":
                for cls in SHARED_STATES:
                    del cls.__deepcopy__
            try:
                started = time.process_time()
                rows = [tasks.run_episode(args.seed, index) for index in args.indices]
                cpu[mode].append(time.process_time() - started)
            finally:
                for cls, method in shared.items():
                    cls.__deepcopy__ = method
            results[mode].append([(r["success"], r["failed_checks"], r["min_clearance_m"], r["n_plans"]) for r in rows])
            print(f"{mode:12s} run {repeat}: {cpu[mode][-1]:.2f} s CPU, {results[mode][-1]}", flush=True)
    same = all(r == results["shared"][0] for mode in results for r in results[mode])
    print(
        f"episodes {args.indices} of seed {args.seed}: shared / deep-copied CPU: "
        f"{sum(cpu['shared']) / sum(cpu['deep-copied']):.2f}; same results: {same}"
    )


if __name__ == "__main__":
    main()
