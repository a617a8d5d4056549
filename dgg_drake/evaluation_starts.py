"""`dgg-drake evaluate --starts`: every scenario from every start.

A user does not choose where the robot is when they speak, so each scenario runs from the
tucked pose, the ready pose and seeded random starts inside the joint limits, holding the
scenario's object where it holds one, with a fixed planning latency so the rows are reproducible.
A row is one (scenario, start) run: success, the collisions, the checks that failed and why, and
the first plan (the unfold, from anywhere but the ready pose): its planning time, the initial
guess that won and the motion's duration.

A random start is drawn uniformly inside the limits (the continuous roll joints in [-pi, pi))
and kept only if the arm, and the object the scenario holds (in the simulation's grasp), is at
least START_CLEARANCE from everything, itself included: a pose the robot could really rest in
(and, where the scenario keeps the held object upright, one that holds it upright).
"""

from __future__ import annotations

import copy
import json
import statistics
import zlib
from pathlib import Path

import numpy as np
from tqdm import tqdm

from dgg_drake.fetch import READY_ARM_POSITIONS, TUCKED_ARM_POSITIONS
from dgg_drake.grounding.commands import initial_world
from dgg_drake.metrics import tilt_deg
from dgg_drake.output_files import write_text_atomic
from dgg_drake.planning.model import PlanningModel
from dgg_drake.scenario import LoadScenario, Scenario
from dgg_drake.simulation import RunScenario
from dgg_drake.world import ARM_JOINT_NAMES, World

STARTS_PLANNING_LATENCY = 0.3
"""The fixed planning latency of every run [s] (the measured one would make rows differ by load)."""
START_CLEARANCE = 0.03
"""A random start keeps every link and the held object this far from everything [m] (twice the
planner's 1.5 cm margin: a start inside the margin is a start contact, not a resting pose)."""
START_UPRIGHT_TILT_DEG = 5.0
"""A random start of a scenario that expects the held object upright holds it this upright [deg]
(in the simulation's grasp, systems.scene_objects.start_grasp): "keep it upright" is said of a cup
that is upright, and a cup held tilted in a random pose would have spilled before the command."""
MAX_DRAWS = 2000
"""Random configurations drawn per start before giving up."""
NAMED_STARTS = {"tucked": TUCKED_ARM_POSITIONS, "ready": READY_ARM_POSITIONS}


def start_names(random_starts: int = 3) -> tuple[str, ...]:
    """("tucked", "ready", "random_0", ..., "random_{random_starts-1}")."""
    return (*NAMED_STARTS, *(f"random_{k}" for k in range(random_starts)))


def with_start(scenario: Scenario, q) -> Scenario:
    """A copy of `scenario` whose arm starts at q (7,) [rad], named the same."""
    changed = copy.deepcopy(scenario)
    changed.robot.initial_positions = {
        name: float(value) for name, value in zip(ARM_JOINT_NAMES, np.asarray(q, dtype=float))
    }
    return changed


def start_configuration(scenario: Scenario, name: str, seed: int = 0, model: PlanningModel | None = None) -> np.ndarray:
    """The arm configuration (7,) of start `name` for `scenario` (see start_names).

    "random_k" is the k-th clear random start drawn with `seed` (the same seed and scene give the
    same starts).

    Raises:
        ValueError: An unknown name, or no clear random start in MAX_DRAWS draws.
    """
    if name in NAMED_STARTS:
        return np.array(NAMED_STARTS[name], dtype=float)
    if not name.startswith("random_") or not name[len("random_") :].isdigit():
        raise ValueError(f"unknown start {name!r}; expected tucked, ready or random_<k>")
    index = int(name[len("random_") :])
    return random_clear_starts(scenario, index + 1, seed, model)[index]


def random_clear_starts(
    scenario: Scenario, count: int, seed: int = 0, model: PlanningModel | None = None
) -> list[np.ndarray]:
    """`count` random arm configurations inside the limits, clear of everything (module docstring).

    Raises:
        ValueError: Fewer than `count` clear configurations in MAX_DRAWS draws.
    """
    model = model or PlanningModel(World.from_scenario(scenario))
    context = model.create_context()
    lower = np.where(np.isfinite(model.position_lower), model.position_lower, -np.pi)
    upper = np.where(np.isfinite(model.position_upper), model.position_upper, np.pi)
    # Each scene its own stream (the same seed and scene give the same starts).
    rng = np.random.default_rng([seed, zlib.crc32(scenario.name.encode())])
    starts = []
    for _ in range(MAX_DRAWS):
        q = rng.uniform(lower, upper)
        if is_clear_start(scenario, q, model, context):
            starts.append(q)
            if len(starts) == count:
                return starts
    raise ValueError(
        f"scenario {scenario.name!r}: only {len(starts)} of {count} random starts are "
        f"{START_CLEARANCE} m clear in {MAX_DRAWS} draws (seed {seed})"
    )


def is_clear_start(scenario: Scenario, q, model: PlanningModel, context=None) -> bool:
    """Whether the arm at q, holding the scenario's held object, is START_CLEARANCE from all, and
    the held object of a scenario that keeps it upright is within START_UPRIGHT_TILT_DEG of it."""
    context = context or model.create_context()
    world = initial_world(with_start(scenario, q))  # the held object in the simulation's grasp
    if world.robot.holding is not None and scenario.expect.upright is not None:
        if tilt_deg(world) > START_UPRIGHT_TILT_DEG:
            return False
    model.configure(context, world, q, world.robot.holding)
    clearance, _ = model.min_clearances(context, np.asarray(q)[None], START_CLEARANCE)
    return bool(clearance[0] >= START_CLEARANCE)


def evaluate_starts(
    files,
    *,
    random_starts: int = 3,
    seed: int = 0,
    grounder=None,
    progress: bool = True,
    planning_latency: float = STARTS_PLANNING_LATENCY,
    on_row=None,
    done: list[dict] | None = None,
) -> list[dict]:
    """Simulates every scenario file from every start; one row per (scenario, start).

    The runs go start by start (every scenario from tucked, then from random_0, ..., the ready
    pose last), so an evaluation stopped early has whole columns. `on_row(rows so far)` is called
    after each run (the CLI writes the files each time, so a long evaluation stopped early keeps
    what it measured); `done` holds rows of an earlier run of the same evaluation, kept as they
    are and not run again (a row counts as done for the same scenario, start and configuration)."""
    if grounder is None:
        from dgg_drake.grounding.dgg import Grounder

        grounder = Grounder.load()
    rows = list(done or [])
    finished = {(r["scenario"], r["start"], tuple(r["q"])) for r in rows}
    names = [n for n in start_names(random_starts) if n != "ready"] + ["ready"]
    configurations = {}
    for path in files:
        scenario = LoadScenario(filename=path)
        model = PlanningModel(World.from_scenario(scenario))
        for name in names:
            configurations[(path, name)] = (scenario, start_configuration(scenario, name, seed, model))
    jobs = []
    for name in names:
        for path in files:
            scenario, q = configurations[(path, name)]
            if (scenario.name, name, tuple(round(float(x), 4) for x in q)) not in finished:
                jobs.append((scenario, name, q))
    for scenario, name, q in tqdm(jobs, desc="scenario starts", disable=not progress):
        run = RunScenario(with_start(scenario, q), grounder=grounder, planning_latency=planning_latency)
        rows.append(start_row(scenario.name, name, q, run))
        if on_row is not None:
            on_row(rows)
    return rows


def start_row(scenario_name: str, start: str, q, run) -> dict:
    """The row of one run (see the module docstring)."""
    report = run.report
    plans = [p for _, p in run.simulation.pipeline_log().plan_reports]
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
    starts = sorted({r["start"] for r in rows}, key=_start_order)
    by_scenario: dict[str, dict[str, dict]] = {}
    for r in rows:
        by_scenario.setdefault(r["scenario"], {})[r["start"]] = r
    lines = [
        "## Every start",
        "",
        f"Command: `{command}`. Each cell: success, collisions, planning time of the first "
        "plan [ms] (the unfold, except from the ready pose).",
        "",
        "| scenario | " + " | ".join(starts) + " |",
        "|---|" + "---|" * len(starts),
    ]
    for scenario, cells in by_scenario.items():
        lines.append(f"| {scenario} | " + " | ".join(_cell(cells.get(s)) for s in starts) + " |")
    passed = sum(r["success"] and r["collisions"] == 0 for r in rows)
    lines += ["", f"{passed}/{len(rows)} runs succeed with 0 collisions."]
    failures = [r for r in rows if not (r["success"] and r["collisions"] == 0)]
    for r in failures:
        lines.append(
            f"- {r['scenario']} from {r['start']}: {r['collisions']} collisions; "
            + "; ".join(f"{k}: {v}" for k, v in r["failed_checks"].items())
        )
    firsts = [r for r in rows if r["start"] != "ready" and r["first_plan_ms"]]
    through = [r for r in firsts if str(r["first_plan_start"]).startswith("waypoint+")]
    if firsts:
        lines.append("")
    for label, chosen in (
        ("first plan from every start but ready", firsts),
        ("of those, the unfolds through the waypoint (start waypoint+...)", through),
        ("from tucked", [r for r in firsts if r["start"] == "tucked"]),
    ):
        if chosen:
            times = [r["first_plan_ms"] for r in chosen]
            lines.append(
                f"Planning time, {label} ({len(times)} plans): "
                f"median {statistics.median(times):.0f} ms, max {max(times):.0f} ms."
            )
    return "\n".join(lines) + "\n"


def _start_order(name: str) -> tuple[int, int]:
    """tucked, ready, random_0, random_1, ... (the columns' order)."""
    named = list(NAMED_STARTS)
    return (named.index(name), 0) if name in named else (len(named), int(name[len("random_") :]))


def _cell(row: dict | None) -> str:
    if row is None:
        return "-"
    ok = "ok" if row["success"] and row["collisions"] == 0 else "FAIL"
    ms = "-" if row["first_plan_ms"] is None else f"{row['first_plan_ms']:.0f}"
    return f"{ok}, {row['collisions']}, {ms}"


def write_starts(
    out_dir: str | Path, rows: list[dict], command: str, seed: int = 0, random_starts: int = 3
) -> list[Path]:
    """Writes starts.json (with the seed and number of random starts, for read_done_rows) and
    starts.md into out_dir."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "starts.json", out / "starts.md"]
    record = {"command": command, "seed": seed, "random_starts": random_starts, "rows": rows}
    write_text_atomic(written[0], json.dumps(record, indent=2) + "\n")
    write_text_atomic(written[1], starts_markdown(rows, command))
    return written


def read_done_rows(path: str | Path, seed: int, random_starts: int) -> list[dict]:
    """The rows of an earlier evaluation in starts.json at `path` to resume (none if no file).

    Raises:
        ValueError: The file is not a starts.json, or its run had another seed or number of
            random starts (its random starts are other configurations).
    """
    path = Path(path)
    if not path.exists():
        return []
    try:
        record = json.loads(path.read_text(encoding="utf-8"))
        rows, earlier = record["rows"], (record["seed"], record["random_starts"])
    except (json.JSONDecodeError, KeyError, TypeError) as error:
        raise ValueError(f"--resume: {path} is not the starts.json of an evaluation ({error})") from None
    if earlier != (seed, random_starts):
        raise ValueError(
            f"--resume: {path} was run with --seed {earlier[0]} --random-starts {earlier[1]}, "
            f"not --seed {seed} --random-starts {random_starts}"
        )
    return rows
