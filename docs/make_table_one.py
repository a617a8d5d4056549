"""Writes docs/table_one.json and docs/table_one.png: the paper's Table I as a learning curve.

    python docs/make_table_one.py                      # sizes 100 .. 100,000, 10 trials each
    python docs/make_table_one.py --sizes 100,300 --models /tmp/t1_models

For each training-set size a model is trained (`dgg-drake train --samples N --seed 0`; a model
already in --models is reused) and the 10 randomised trials of `dgg-drake evaluate`'s Table I are
run with it (dgg_drake.evaluation: the "pick up one of the red objects" ... "don't pick up that one"
scenario, object poses and start drawn from the trial's seed, the instruction pairs in the same
order). One difference from `dgg-drake evaluate`: every plan takes effect a fixed 0.3 s after its
request (as in `dgg-drake benchmark`), so that the outcome does not depend on how busy the machine
is. table_one.json is rewritten after each trial, so a stopped run keeps the trials it finished and
goes on from there when run again at the same commit.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
from pathlib import Path

import numpy as np

import dgg_drake
from dgg_drake.evaluation import (
    PICK_RED_INSTRUCTIONS,
    pick_red_trial_outcome,
    randomized_pick_red_scenario,
)
from dgg_drake.grounding.commands import train_model
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.output_files import atomic_path, write_text_atomic
from dgg_drake.simulation import RunScenario

DOCS = Path(__file__).resolve().parent
SIZES = (100, 300, 1_000, 3_000, 10_000, 30_000, 100_000)
PLANNING_LATENCY = 0.3  # [s]
PAPER = {  # Park et al., Table I ("Planning performances with varying sizes of training data")
    1_000: (5, 23.46, 5.86, 8.72, 5.56),
    3_000: (9, 16.02, 3.28, 2.56, 0.64),
    10_000: (10, 13.16, 1.24, 1.21, 0.32),
    30_000: (10, 12.81, 0.99, 0.78, 0.12),
    100_000: (10, 12.57, 0.97, 0.72, 0.10),
}
"""size: (successes of 10, duration mean [s], std, smoothness cost mean, std)."""
EARLIER = {  # ours, `dgg-drake evaluate` on 2026-12-12 (commit 63e5699, docs/evaluation.md)
    1_000: (10, 6.60, 1.10, 0.955),
    3_000: (10, 6.61, 1.11, 0.968),
    10_000: (10, 6.68, 1.15, 0.968),
    30_000: (10, 6.60, 1.11, 0.969),
    100_000: (10, 6.61, 1.11, 0.964),
}
"""size: (successes of 10, duration mean [s], std, held-out accuracy); drawn where this script
has not measured the size (each plan then took effect after its measured wall time)."""


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """The 95% Wilson interval of k successes in n trials."""
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def run_size(size: int, trials: int, seed: int, models: Path, done: list[dict], save) -> dict:
    """Trains (or reuses) the model of `size` samples and runs the trials not in `done` with it;
    `save(row)` is called after each trial with the row so far (a stopped run keeps its trials)."""
    model_dir = models / f"model_{size}"
    if (model_dir / "model.json").is_file():
        summary = dict(Grounder.load(model_dir).metadata or {})
    else:
        summary = train_model(size, seed, str(model_dir), progress=False)
    grounder = Grounder.load(model_dir)
    outcomes = list(done)
    row = _row(size, trials, summary, outcomes)
    for trial in range(len(outcomes), trials):
        instruction = PICK_RED_INSTRUCTIONS[(2 * trial) % len(PICK_RED_INSTRUCTIONS)]
        scenario = randomized_pick_red_scenario(seed + trial, instruction)
        report = RunScenario(scenario, grounder=grounder, planning_latency=PLANNING_LATENCY).report
        outcomes.append({"instruction": list(instruction), **pick_red_trial_outcome(report)})
        print(
            f"  {size}: trial {trial}: {outcomes[-1]['success']} ({outcomes[-1]['first']} -> "
            f"{outcomes[-1]['holding']})",
            flush=True,
        )
        row = _row(size, trials, summary, outcomes)
        save(row)
    return row


def _row(size: int, trials: int, summary: dict, outcomes: list[dict]) -> dict:
    """A Table I row from the trials run so far (`trials_run` of `trials`)."""
    good = [o for o in outcomes if o["success"]]
    durations = [o["duration_s"] for o in good if o["duration_s"] is not None]
    smoothness = [o["smoothness"] for o in good if o["smoothness"] is not None]
    return {
        "training_samples": size,
        "train_s": summary.get("train_total_s"),
        "held_out_accuracy": summary.get("test", {}).get("accuracy"),
        "success": len(good),
        "trials": trials,
        "trials_run": len(outcomes),
        "duration_mean_s": float(np.mean(durations)) if durations else None,
        "duration_std_s": float(np.std(durations)) if durations else None,
        "smoothness_mean": float(np.mean(smoothness)) if smoothness else None,
        "smoothness_std": float(np.std(smoothness)) if smoothness else None,
        "outcomes": outcomes,
    }


def plot(rows: list[dict], path: Path) -> None:
    """Success and held-out accuracy (left) and duration (right) against training samples, ours
    beside the paper's."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = sorted((r for r in rows if r.get("trials_run", r["trials"])), key=lambda r: r["training_samples"])
    sizes = np.array([r["training_samples"] for r in rows])
    earlier = sorted(set(EARLIER) - set(sizes))
    paper_sizes = np.array(sorted(PAPER))
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    runs = [r.get("trials_run", r["trials"]) for r in rows]  # a stopped run: the trials it finished
    rate = np.array([r["success"] / n for r, n in zip(rows, runs)])
    bounds = np.array([wilson(r["success"], n) for r, n in zip(rows, runs)]).reshape(-1, 2)
    left.errorbar(
        sizes,
        rate,
        yerr=[rate - bounds[:, 0], bounds[:, 1] - rate],
        fmt="o-",
        capsize=3,
        color="tab:blue",
        label="success, ours (95% Wilson interval)",
    )
    left.plot(
        sizes,
        [r["held_out_accuracy"] for r in rows],
        "s--",
        color="tab:orange",
        label="held-out grounding accuracy, ours",
    )
    if earlier:
        left.plot(
            earlier,
            [EARLIER[s][0] / 10 for s in earlier],
            "o",
            mfc="none",
            color="tab:blue",
            label="success, ours, 2026-12-12 run",
        )
        left.plot(
            earlier,
            [EARLIER[s][3] for s in earlier],
            "s",
            mfc="none",
            color="tab:orange",
            label="held-out accuracy, ours, 2026-12-12 run",
        )
    left.plot(
        paper_sizes, [PAPER[s][0] / 10 for s in paper_sizes], "^:", color="black", label="success, paper (Table I)"
    )
    left.set_xscale("log")
    left.set_ylim(0, 1.05)
    left.set_xlabel("training samples (log scale)")
    left.set_ylabel("share of the 10 trials\n(accuracy: of 1,000 held-out commands)")
    left.set_title("Table I: success")
    left.legend(fontsize=7, loc="lower right")
    measured = [r for r in rows if r["duration_mean_s"] is not None]
    right.errorbar(
        [r["training_samples"] for r in measured],
        [r["duration_mean_s"] for r in measured],
        yerr=[r["duration_std_s"] for r in measured],
        fmt="o-",
        capsize=3,
        color="tab:blue",
        label="ours (successful trials, mean and std)",
    )
    if earlier:
        right.errorbar(
            earlier,
            [EARLIER[s][1] for s in earlier],
            yerr=[EARLIER[s][2] for s in earlier],
            fmt="o",
            mfc="none",
            capsize=3,
            color="tab:blue",
            label="ours, 2026-12-12 run",
        )
    right.errorbar(
        paper_sizes,
        [PAPER[s][1] for s in paper_sizes],
        yerr=[PAPER[s][2] for s in paper_sizes],
        fmt="^:",
        color="black",
        capsize=3,
        label="paper (Table I)",
    )
    right.set_xscale("log")
    right.set_ylim(0, None)
    right.set_xlabel("training samples (log scale)")
    right.set_ylabel("trajectory duration [s]")
    right.set_title("Table I: duration, first command to task done")
    right.legend(fontsize=7)
    fig.tight_layout()
    with atomic_path(path) as temporary:
        fig.savefig(temporary, dpi=100, format="png")
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)), help="training-set sizes, comma-separated")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--models",
        type=Path,
        default=Path("/tmp/table_one_models"),
        help="where the trained models are kept (and reused)",
    )
    parser.add_argument("--out", type=Path, default=DOCS / "table_one.json")
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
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
    previous = json.loads(args.out.read_text()) if args.out.is_file() else {}
    rows = {
        r["training_samples"]: r
        for r in previous.get("rows", [])
        if previous.get("commit") == commit and r["trials"] == args.trials
    }

    def save(row: dict) -> None:
        rows[row["training_samples"]] = row
        document = {
            "commit": commit,
            "planning_latency_s": PLANNING_LATENCY,
            "command": f"python docs/make_table_one.py --sizes {args.sizes} --trials {args.trials} --seed {args.seed}",
            "rows": sorted(rows.values(), key=lambda r: r["training_samples"]),
        }
        write_text_atomic(args.out, json.dumps(document, indent=2) + "\n")

    for size in sizes:
        done = rows[size]["outcomes"] if size in rows else []
        if len(done) >= args.trials:
            continue
        row = run_size(size, args.trials, args.seed, args.models, done, save)
        plot(list(rows.values()), args.out.with_suffix(".png"))
        print(f"{size}: {row['success']}/{row['trials_run']}, held-out {row['held_out_accuracy']}", flush=True)
    if rows:
        plot(list(rows.values()), args.out.with_suffix(".png"))  # also when every size was done before
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
