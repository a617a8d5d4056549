"""Writes docs/table_two.json: the paper's Table II (running time per scenario) measured on the
shipped scenarios that stand for the paper's five.

    python docs/make_table_two.py

Each scenario is simulated once with the shipped model, every plan taking effect a fixed 0.3 s
after its request (so that the outcome does not depend on how busy the machine is); per scenario: the language
events, |H|
(the length of the flat cost-parameter vector of the last task), the median DGG and planning times
of its commands and plans, and the machine's load average before and after (the times are wall
times, so a busy machine inflates them: compare ratios, or runs made at a low load).
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import time
from pathlib import Path

import dgg_drake
from dgg_drake import paths
from dgg_drake.output_files import write_text_atomic
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario

DOCS = Path(__file__).resolve().parent
PLANNING_LATENCY = 0.3  # [s]
PAPER = (  # Park et al., Table II: scenario, instructions, |H|, DGG ms, planning ms
    ("Pick up an object (Fig. 4)", 10, 12, 32, 93, "pick_up_red_dont_pick_that_one"),
    ("Don't put on the laptop (Fig. 5)", 20, 13, 16, 98, "put_cube_dont_put_on_laptop"),
    ("Move around obstacle", 45, 9, 16, 95, "move_around_obstacle_guided"),
    ("Static Instructions (video)", 20, 18, 73, 482, "move_can_dont_put_on_book"),
    ("Dynamic Instructions (Fig. 1)", 21, 18, 58, 427, "move_can_stop_dont_put_there"),
)
"""(the paper's row, its instructions, |H|, DGG ms, planning ms, our scenario standing for it)."""


def main() -> int:
    commit = (
        subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=Path(dgg_drake.__file__).parent,
            capture_output=True,
            text=True,
            check=False,
        ).stdout.strip()
        or None
    )
    rows = []
    for paper_name, instructions, h_size, dgg_ms, planning_ms, name in PAPER:
        load_before = os.getloadavg()[0]
        started, cpu = time.perf_counter(), time.process_time()
        scenario = LoadScenario(filename=paths.SCENARIOS_DIR / f"{name}.yaml")
        report = RunScenario(scenario, planning_latency=PLANNING_LATENCY).report
        dgg = [e["dgg_ms"] for e in report["events"] if e.get("dgg_ms") is not None]
        planning = [p["planning_ms"] for p in report["plans"] if p.get("planning_ms") is not None]
        rows.append(
            {
                "paper": {
                    "scenario": paper_name,
                    "instructions": instructions,
                    "h_size": h_size,
                    "dgg_ms": dgg_ms,
                    "planning_ms": planning_ms,
                },
                "scenario": name,
                "success": report["success"],
                "language_events": len(report["events"]),
                "h_size": report.get("h_size"),
                "median_dgg_ms": statistics.median(dgg) if dgg else None,
                "median_planning_ms": statistics.median(planning) if planning else None,
                "plans": len(planning),
                "wall_s": round(time.perf_counter() - started, 1),
                "cpu_s": round(time.process_time() - cpu, 1),
                "load_before": round(load_before, 1),
                "load_after": round(os.getloadavg()[0], 1),
            }
        )
        print(json.dumps({k: v for k, v in rows[-1].items() if k != "paper"}), flush=True)
    write_text_atomic(
        DOCS / "table_two.json",
        json.dumps({"commit": commit, "command": "python docs/make_table_two.py", "rows": rows}, indent=2) + "\n",
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
