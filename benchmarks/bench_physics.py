"""Real-time factor of the scenarios with kinematic objects and with objects as plant bodies.

Both runs of a scenario happen one after the other in this one process (the same grounding model,
the same machine load), so their ratio means something on a shared machine where the absolute
numbers do not:

    python benchmarks/bench_physics.py                       # every scenario in scenarios/
    python benchmarks/bench_physics.py scenarios/pick_red_put_on_plate.yaml --repeat 2

Prints one line per scenario and mode (success, collisions, disturbed, sim, wall and CPU time,
the real-time factor by wall time and by CPU time: sim / CPU is what the run would reach with a
core to itself), then per scenario the ratio of the physics run's CPU time to the kinematic run's.
`--halves 2 --half 0` runs every other scenario (two processes share the list); `--modes physics`
runs only the physics runs.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dgg_drake import paths  # noqa: E402
from dgg_drake.grounding.dgg import Grounder  # noqa: E402
from dgg_drake.scenario import LoadScenario  # noqa: E402
from dgg_drake.simulation import RunScenario  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", help="scenario files (default: scenarios/*.yaml)")
    parser.add_argument("--repeat", type=int, default=1, help="runs per scenario and mode")
    parser.add_argument("--planning-latency", type=float, default=0.3)
    parser.add_argument("--halves", type=int, default=1, help="split the scenarios into this many parts")
    parser.add_argument("--half", type=int, default=0, help="run this part (0-based)")
    parser.add_argument(
        "--modes", nargs="+", choices=("kinematic", "physics"), default=["kinematic", "physics"], help="modes to run"
    )
    args = parser.parse_args(argv)
    files = [Path(f) for f in args.scenarios] or sorted((ROOT / "scenarios").glob("*.yaml"))
    files = files[args.half :: args.halves]
    grounder = Grounder.load(paths.DEFAULT_GROUNDING_MODEL_DIR)
    ratios = []
    print(f"{'scenario':40s} {'mode':10s} ok  coll disturbed  sim_s  wall_s   rtf   cpu_s cpu_rtf")
    for path in files:
        scenario = LoadScenario(filename=path)
        cpus = {}
        for _ in range(args.repeat):
            for physics in [mode == "physics" for mode in args.modes]:
                started = time.process_time()
                run = RunScenario(scenario, grounder=grounder, planning_latency=args.planning_latency, physics=physics)
                cpu = time.process_time() - started
                r = run.report
                mode = "physics" if physics else "kinematic"
                cpus.setdefault(mode, []).append(cpu)
                failed = [name for name, check in r["checks"].items() if not check.get("ok")]
                print(
                    f"{scenario.name:40s} {mode:10s} {'yes' if r['success'] else 'NO ':3s} "
                    f"{r['collisions']:4d} {','.join(r['disturbed'] or []) or '-':10s} {r['sim_time_s']:6.1f} "
                    f"{r['wall_time_s']:7.2f} {r['real_time_factor']:5.2f} {cpu:7.2f} {r['sim_time_s'] / cpu:7.2f}"
                    + (f"  failed: {', '.join(failed)}" if failed else ""),
                    flush=True,
                )
        if len(cpus) == 2:
            ratio = sum(cpus["physics"]) / sum(cpus["kinematic"])
            ratios.append(ratio)
            print(f"{scenario.name:40s} CPU time physics / kinematic: {ratio:.2f}", flush=True)
    if ratios:
        print(f"median CPU ratio over {len(ratios)} scenarios: {statistics.median(ratios):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
