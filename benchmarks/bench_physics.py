"""Real-time factor of the scenarios with kinematic objects and with objects as plant bodies.

Both runs of a scenario happen one after the other in this one process (the same grounding model,
the same machine load), so their ratio means something on a shared machine where the absolute
numbers do not:

    python benchmarks/bench_physics.py                       # every scenario in scenarios/
    python benchmarks/bench_physics.py scenarios/pick_red_put_on_plate.yaml --repeat 2

Prints one line per scenario and mode (success, collisions, disturbed, sim and wall time, real-time
factor), then per scenario the ratio of the physics run's wall time to the kinematic run's.
"""

from __future__ import annotations

import argparse
import sys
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
    args = parser.parse_args(argv)
    files = [Path(f) for f in args.scenarios] or sorted((ROOT / "scenarios").glob("*.yaml"))
    grounder = Grounder.load(paths.DEFAULT_GROUNDING_MODEL_DIR)
    ratios = []
    print(f"{'scenario':40s} {'mode':10s} ok  coll disturbed  sim_s  wall_s   rtf")
    for path in files:
        scenario = LoadScenario(filename=path)
        walls = {}
        for _ in range(args.repeat):
            for physics in (False, True):
                run = RunScenario(scenario, grounder=grounder, planning_latency=args.planning_latency, physics=physics)
                r = run.report
                mode = "physics" if physics else "kinematic"
                walls.setdefault(mode, []).append(r["wall_time_s"])
                failed = [name for name, check in r["checks"].items() if not check.get("ok")]
                print(
                    f"{scenario.name:40s} {mode:10s} {'yes' if r['success'] else 'NO ':3s} "
                    f"{r['collisions']:4d} {','.join(r['disturbed'] or []) or '-':10s} {r['sim_time_s']:6.1f} "
                    f"{r['wall_time_s']:7.2f} {r['real_time_factor']:5.2f}"
                    + (f"  failed: {', '.join(failed)}" if failed else ""),
                    flush=True,
                )
        ratio = sum(walls["physics"]) / sum(walls["kinematic"])
        ratios.append(ratio)
        print(f"{scenario.name:40s} wall time physics / kinematic: {ratio:.2f}", flush=True)
    if ratios:
        print(f"mean ratio over {len(ratios)} scenarios: {sum(ratios) / len(ratios):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
