"""Interleaved A/B timing of benchmark episodes in one process, shared by bench_integrator.py and
bench_state_copies.py: each mode is a context manager that patches the code for its runs."""

import argparse
import contextlib
import time
from collections.abc import Callable

from dgg_drake.benchmark import tasks


def parse_args(doc: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--indices", type=int, nargs="+", default=[7, 1])
    parser.add_argument("--repeats", type=int, default=2)
    return parser.parse_args()


def compare(doc: str, modes: dict[str, Callable[[], contextlib.AbstractContextManager]], new: str, old: str) -> None:
    """Runs the episodes under each mode in turn, `--repeats` times; prints each run's CPU time and
    results, then new / old CPU and whether every run gave the same results."""
    args = parse_args(doc)
    tasks._grounder()
    cpu: dict[str, list[float]] = {mode: [] for mode in modes}
    results: dict[str, list] = {mode: [] for mode in modes}
    width = max(map(len, modes))
    for repeat in range(args.repeats):
        for mode, patched in modes.items():
            with patched():
                started = time.process_time()
                rows = [tasks.run_episode(args.seed, index) for index in args.indices]
                cpu[mode].append(time.process_time() - started)
            results[mode].append([(r["success"], r["failed_checks"], r["min_clearance_m"], r["n_plans"]) for r in rows])
            print(f"{mode:{width}s} run {repeat}: {cpu[mode][-1]:.2f} s CPU, {results[mode][-1]}", flush=True)
    same = all(r == results[new][0] for runs in results.values() for r in runs)
    print(
        f"episodes {args.indices} of seed {args.seed}: {new} / {old} CPU: "
        f"{sum(cpu[new]) / sum(cpu[old]):.2f}; same results: {same}"
    )
