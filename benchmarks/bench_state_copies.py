"""CPU time of one benchmark episode with GroundingMessage shared (its `__deepcopy__`) and deep-copied, interleaved.

    python benchmarks/bench_state_copies.py [--seed 0] [--index 7] [--repeats 2]

Drake clones every `Value[object]` abstract state before each unrestricted update (by deep copy); the
message is frozen, so sharing it is safe. Prints each run's CPU time and result, then the ratio.
"""

import argparse
import time

from dgg_drake.benchmark import tasks
from dgg_drake.systems import messages


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--index", type=int, default=7)
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    shared = messages.GroundingMessage.__deepcopy__
    cpu: dict[str, list[float]] = {"deep-copied": [], "shared": []}
    for repeat in range(args.repeats):
        for mode in cpu:
            if mode == "deep-copied":
                del messages.GroundingMessage.__deepcopy__
            try:
                started = time.process_time()
                row = tasks.run_episode(args.seed, args.index)
                cpu[mode].append(time.process_time() - started)
            finally:
                messages.GroundingMessage.__deepcopy__ = shared
            print(
                f"{mode:12s} run {repeat}: {cpu[mode][-1]:.2f} s CPU, success {row['success']}, "
                f"min clearance {row.get('min_clearance_m')}",
                flush=True,
            )
    print(f"shared / deep-copied CPU: {sum(cpu['shared']) / sum(cpu['deep-copied']):.2f}")


if __name__ == "__main__":
    main()
