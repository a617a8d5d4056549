"""`dgg-drake evaluate --starts`: every scenario from every start.

Each scenario runs from the tucked pose, the ready pose and seeded random starts inside the joint
limits (dgg_drake.planning.starts), holding the scenario's object where it holds one, with a fixed
planning latency so the rows are reproducible. A row is one (scenario, start) run: success, the
collisions, the checks that failed and why, and the first plan (the unfold, from anywhere but the
ready pose): its planning time, the initial guess that won and the motion's duration.
"""

from __future__ import annotations

import json
import statistics
from pathlib import Path

from tqdm import tqdm

from dgg_drake.output_files import write_text_atomic
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.starts import start_configuration, start_names, with_start
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario
from dgg_drake.world import World

STARTS_PLANNING_LATENCY = 0.3
"""The fixed planning latency of every run [s] (the measured one would make rows differ by load)."""


def evaluate_starts(
    files, *, random_starts: int = 3, seed: int = 0, grounder=None, progress: bool = True,
    planning_latency: float = STARTS_PLANNING_LATENCY,
) -> list[dict]:
    """Simulates every scenario file from every start; one row per (scenario, start)."""
    if grounder is None:
        from dgg_drake.grounding.dgg import Grounder

        grounder = Grounder.load()
    jobs = []
    for path in files:
        scenario = LoadScenario(filename=path)
        model = PlanningModel(World.from_scenario(scenario))
        for name in start_names(random_starts):
            jobs.append((scenario, name, start_configuration(scenario, name, seed, model)))
    rows = []
    for scenario, name, q in tqdm(jobs, desc="scenario starts", disable=not progress):
        run = RunScenario(with_start(scenario, q), grounder=grounder,
                          planning_latency=planning_latency)
        rows.append(start_row(scenario.name, name, q, run))
    return rows


def start_row(scenario_name: str, start: str, q, run) -> dict:
    """The row of one run (see the module docstring)."""
    report = run.report
    plans = [p for _, p in run.simulation.pipeline_logger.plan_reports]
    first = plans[0] if plans else None
    failed = {k: _why(v) for k, v in report["checks"].items() if not v["ok"]}
    return {
        "scenario": scenario_name,
        "start": start,
        "q": [round(float(x), 4) for x in q],
        "success": report["success"],
        "collisions": report["collisions"],
        "min_clearance_m": report["min_clearance_m"],
        "failed_checks": failed,
        "first_plan_ms": first.planning_ms if first else None,
        "first_plan_success": first.success if first else None,
        "first_plan_start": first.start if first else None,
        "first_plan_duration_s": first.duration if first else None,
        "failed_plans": sum(not p.success for p in plans),
        "completion_s": report["checks"].get("complete_before_end", {}).get("completion_time_s"),
    }


def _why(check: dict) -> str:
    """A check's own reason, or its numbers."""
    if check.get("reason"):
        return str(check["reason"])
    if not check.get("tested", True):
        return "not tested"
    numbers = {k: v for k, v in check.items() if k not in ("ok", "tested")}
    return json.dumps(numbers, default=str)[:160]


def starts_markdown(rows: list[dict], command: str) -> str:
    """The "Every start" section: one line per scenario, a cell per start, then unfold times."""
    starts = list(dict.fromkeys(r["start"] for r in rows))
    by_scenario: dict[str, dict[str, dict]] = {}
    for r in rows:
        by_scenario.setdefault(r["scenario"], {})[r["start"]] = r
    lines = ["## Every start", "",
             f"Command: `{command}`. Each cell: success, collisions, planning time of the first "
             "plan [ms] (the unfold, except from the ready pose).", "",
             "| scenario | " + " | ".join(starts) + " |",
             "|---|" + "---|" * len(starts)]
    for scenario, cells in by_scenario.items():
        lines.append(f"| {scenario} | " + " | ".join(_cell(cells.get(s)) for s in starts) + " |")
    passed = sum(r["success"] and r["collisions"] == 0 for r in rows)
    lines += ["", f"{passed}/{len(rows)} runs succeed with 0 collisions."]
    failures = [r for r in rows if not (r["success"] and r["collisions"] == 0)]
    for r in failures:
        lines.append(f"- {r['scenario']} from {r['start']}: {r['collisions']} collisions; "
                     + "; ".join(f"{k}: {v}" for k, v in r["failed_checks"].items()))
    unfolds = [r["first_plan_ms"] for r in rows if r["start"] != "ready" and r["first_plan_ms"]]
    if unfolds:
        lines += ["", f"Unfold planning time (first plan, every start but ready, {len(unfolds)} "
                  f"plans): median {statistics.median(unfolds):.0f} ms, max {max(unfolds):.0f} ms."]
    return "\n".join(lines) + "\n"


def _cell(row: dict | None) -> str:
    if row is None:
        return "-"
    ok = "ok" if row["success"] and row["collisions"] == 0 else "FAIL"
    ms = "-" if row["first_plan_ms"] is None else f"{row['first_plan_ms']:.0f}"
    return f"{ok}, {row['collisions']}, {ms}"


def write_starts(out_dir: str | Path, rows: list[dict], command: str) -> list[Path]:
    """Writes starts.json and starts.md into out_dir."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "starts.json", out / "starts.md"]
    write_text_atomic(written[0], json.dumps({"command": command, "rows": rows}, indent=2) + "\n")
    write_text_atomic(written[1], starts_markdown(rows, command))
    return written
