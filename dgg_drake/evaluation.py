"""`dgg-drake evaluate`: every scenario, and the paper's Tables I and II, measured here.

* Scenarios: each file in scenarios/ is simulated; its success, metrics and per-event timings.
* Table I (the paper's learning curve): for each training-set size a model is trained (the same
  generator and seed as the shipped model; a model already in the output's models/ folder is
  reused), then 10 randomised versions of the "pick up one of the
  red objects" scenario (object poses and the robot's start drawn from a seed) are run, each with
  one of 21 instruction pairs (a way to say "pick up one of the red objects", then a way to say
  "don't pick up that one"). A trial succeeds when the robot ends holding the other red object,
  with no collision. Duration and smoothness as in dgg_drake.metrics.
* Table II: per scenario, the number of instructions, |H| (the length of the flat cost vector of
  the last plan), and the median DGG and planning times.
"""

from __future__ import annotations

import copy
import json
import statistics
import tempfile
from pathlib import Path

import numpy as np
from tqdm import tqdm

from dgg_drake import paths
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.output_files import atomic_path, write_text_atomic
from dgg_drake.scenario import (
    ARM_POSITION_LIMITS,
    LanguageEvent,
    LoadScenario,
    Pose,
    Scenario,
    SceneObject,
    scenario_to_yaml,
)
from dgg_drake.simulation import RunScenario
from dgg_drake.world import ARM_JOINT_NAMES

TABLE_ONE_SIZES = (1_000, 3_000, 10_000, 30_000, 100_000)

FIRST_INSTRUCTIONS = (
    "pick up one of the red objects",
    "pick up a red object",
    "pick up one of the red blocks",
    "grab one of the red objects",
    "pick up a red block",
    "take one of the red blocks",
    "lift one of the red objects",
)
SECOND_INSTRUCTIONS = (
    "don't pick up that one",
    "not that one",
    "do not pick up that one",
)
PICK_RED_INSTRUCTIONS = tuple((a, b) for a in FIRST_INSTRUCTIONS for b in SECOND_INSTRUCTIONS)
"""The 21 instruction pairs of Table I (7 ways to ask x 3 ways to refuse)."""


def randomized_pick_red_scenario(seed: int, instruction: tuple[str, str]) -> Scenario:
    """The paper's Fig. 4 scenario with random object poses and a perturbed start.

    Two red blocks and a blue one stand on the table, at least 15 cm apart, within the arm's
    reach; the arm starts near the scenario's tucked pose (each joint off by up to 0.1 rad).
    """
    rng = np.random.default_rng(seed)
    base = LoadScenario(filename=paths.SCENARIOS_DIR / "pick_up_red_dont_pick_that_one.yaml")
    scenario = copy.deepcopy(base)
    scenario.name = f"pick_red_randomized_{seed}"
    scenario.random_seed = seed
    positions = []
    while len(positions) < 3:
        p = np.array([rng.uniform(0.6, 0.82), rng.uniform(-0.32, 0.32)])
        if all(np.linalg.norm(p - q) >= 0.15 for q in positions):
            positions.append(p)
    names_colors = (("red_1", "red"), ("red_2", "red"), ("blue_1", "blue"))
    table = [o for o in scenario.objects if o.category == "table"]
    scenario.objects = table + [
        SceneObject(
            name=name,
            category="block",
            color=color,
            size=[0.05, 0.05, 0.05],
            pose=Pose(xyz=[float(p[0]), float(p[1]), 0.745], rpy_deg=[0.0, 0.0, float(rng.uniform(0, 90))]),
        )
        for (name, color), p in zip(names_colors, positions)
    ]
    # The scenario's own (tucked) start, perturbed: far enough from the table that "don't pick up
    # that one", said 2 s in, comes while the arm is still on its way.
    tucked = np.array([base.robot.initial_positions[n] for n in ARM_JOINT_NAMES])
    start = tucked + rng.uniform(-0.1, 0.1, size=len(tucked))
    for i, name in enumerate(ARM_JOINT_NAMES):  # stay inside the joint limits
        if name in ARM_POSITION_LIMITS:
            low, high = ARM_POSITION_LIMITS[name]
            start[i] = np.clip(start[i], low + 0.01, high - 0.01)
    scenario.robot.initial_positions = {n: float(q) for n, q in zip(ARM_JOINT_NAMES, start)}
    scenario.language = [LanguageEvent(0.0, instruction[0]), LanguageEvent(2.0, instruction[1])]
    scenario.expect.pick = None  # judged by pick_red_trial_outcome: the *other* red block
    return LoadScenario(data=scenario_to_yaml(scenario))  # validated like any scenario file


def pick_red_trial_outcome(report: dict) -> dict:
    """Success of a Table I trial: the robot first went for a red block, then ended holding the
    other one, with no collision, before the end."""
    first = report["events"][0].get("object")
    holding = report.get("holding")
    reds = {"red_1", "red_2"}
    ok = (
        first in reds
        and holding in reds
        and holding != first
        and report["collisions"] == 0
        and report["checks"].get("complete_before_end", {"ok": True})["ok"]
    )
    return {
        "success": bool(ok),
        "first": first,
        "holding": holding,
        "duration_s": report["duration_s"],
        "smoothness": report["smoothness"],
    }


def evaluate_scenario_files(files, grounder: Grounder | None = None, progress: bool = True) -> list[dict]:
    """Simulates each scenario file; one row per scenario with its success and metrics."""
    rows = []
    for path in tqdm(list(files), desc="scenarios", disable=not progress):
        scenario = LoadScenario(filename=path)
        report = RunScenario(scenario, grounder=grounder).report
        dgg = [e["dgg_ms"] for e in report["events"] if e["dgg_ms"] is not None]
        planning = [p["planning_ms"] for p in report["plans"]]
        rows.append(
            {
                "scenario": scenario.name,
                "success": report["success"],
                "failed_checks": sorted(k for k, v in report["checks"].items() if not v["ok"]),
                "instructions": len(scenario.language),
                "h_size": report.get("h_size"),
                "duration_s": report["duration_s"],
                "smoothness": report["smoothness"],
                "min_clearance_m": report["min_clearance_m"],
                "collisions": report["collisions"],
                "median_dgg_ms": statistics.median(dgg) if dgg else None,
                "median_planning_ms": statistics.median(planning) if planning else None,
                "real_time_factor": report["real_time_factor"],
            }
        )
    return rows


def table_one(
    sizes=TABLE_ONE_SIZES, trials: int = 10, seed: int = 0, model_root: str | Path | None = None, progress: bool = True
) -> list[dict]:
    """The paper's Table I, measured: one row per training-set size."""
    from dgg_drake.grounding.commands import train_model

    root = Path(model_root) if model_root is not None else Path(tempfile.mkdtemp(prefix="dgg_models_"))
    rows = []
    for size in sizes:
        model_dir = root / f"model_{size}"
        if (model_dir / "model.json").is_file():  # trained by an earlier run: reuse it
            grounder = Grounder.load(model_dir)
            summary = dict(grounder.metadata or {})
        else:
            summary = train_model(size, seed, str(model_dir), progress=progress)
            grounder = Grounder.load(model_dir)
        outcomes = []
        for trial in tqdm(range(trials), desc=f"Table I, {size} samples", disable=not progress):
            instruction = PICK_RED_INSTRUCTIONS[(2 * trial) % len(PICK_RED_INSTRUCTIONS)]
            scenario = randomized_pick_red_scenario(seed + trial, instruction)
            report = RunScenario(scenario, grounder=grounder).report
            outcomes.append({"instruction": list(instruction), **pick_red_trial_outcome(report)})
        good = [o for o in outcomes if o["success"]]
        durations = [o["duration_s"] for o in good if o["duration_s"] is not None]
        smoothness = [o["smoothness"] for o in good if o["smoothness"] is not None]
        rows.append(
            {
                "training_samples": size,
                "train_s": summary.get("train_total_s"),
                "held_out_accuracy": summary.get("test", {}).get("accuracy"),
                "success": len(good),
                "trials": trials,
                "duration_mean_s": float(np.mean(durations)) if durations else None,
                "duration_std_s": float(np.std(durations)) if durations else None,
                "smoothness_mean": float(np.mean(smoothness)) if smoothness else None,
                "smoothness_std": float(np.std(smoothness)) if smoothness else None,
                "outcomes": outcomes,
            }
        )
    return rows


def write_evaluation(out_dir: str | Path, scenario_rows: list[dict], table_one_rows: list[dict] | None) -> list[Path]:
    """Writes evaluation.json, evaluation.md and (with Table I) table_one.png into out_dir."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "evaluation.json", out / "evaluation.md"]
    write_text_atomic(
        written[0], json.dumps({"scenarios": scenario_rows, "table_one": table_one_rows}, indent=2) + "\n"
    )
    lines = [
        "# dgg-drake evaluation",
        "",
        "## Scenarios",
        "",
        "| scenario | success | duration s | smoothness | min clearance m | collisions | failed checks |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in scenario_rows:
        lines.append(
            f"| {r['scenario']} | {r['success']} | {_fmt(r['duration_s'])} | {_fmt(r['smoothness'])} | "
            f"{_fmt(r['min_clearance_m'], 3)} | {r['collisions']} | {', '.join(r['failed_checks'])} |"
        )
    passed = sum(r["success"] for r in scenario_rows)
    lines += [
        "",
        f"{passed}/{len(scenario_rows)} scenarios succeed.",
        "",
        "## Table II: running time per scenario (ms, this machine)",
        "",
        "| scenario | instructions | median DGG ms | median planning ms | real-time factor |",
        "|---|---|---|---|---|",
    ]
    for r in scenario_rows:
        lines.append(
            f"| {r['scenario']} | {r['instructions']} | {_fmt(r['median_dgg_ms'])} | "
            f"{_fmt(r['median_planning_ms'], 0)} | {_fmt(r['real_time_factor'])} |"
        )
    if table_one_rows:
        lines += [
            "",
            "## Table I: success against training-set size",
            "",
            "| training samples | train s | held-out accuracy | success "
            "| duration s, mean (std) | smoothness, mean (std) |",
            "|---|---|---|---|---|---|",
        ]
        for r in table_one_rows:
            lines.append(
                f"| {r['training_samples']:,} | {_fmt(r['train_s'], 0)} | {_fmt(r['held_out_accuracy'], 3)} | "
                f"{r['success']}/{r['trials']} | {_fmt(r['duration_mean_s'])} ({_fmt(r['duration_std_s'])}) | "
                f"{_fmt(r['smoothness_mean'])} ({_fmt(r['smoothness_std'])}) |"
            )
        written.append(_plot_table_one(out / "table_one.png", table_one_rows))
    write_text_atomic(written[1], "\n".join(lines) + "\n")
    return written


def _plot_table_one(path: Path, rows) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sizes = [r["training_samples"] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(sizes, [r["success"] / r["trials"] for r in rows], "o-", label="scenario success")
    ax.plot(sizes, [r["held_out_accuracy"] or 0 for r in rows], "s--", label="held-out grounding accuracy")
    ax.set_xscale("log")
    ax.set_ylim(0, 1.05)
    ax.set_xlabel("training samples")
    ax.legend()
    fig.tight_layout()
    with atomic_path(path) as temporary:
        fig.savefig(temporary, dpi=100)
    plt.close(fig)
    return path


def _fmt(value, digits: int = 2) -> str:
    return "-" if value is None else f"{value:.{digits}f}"
