"""Grounding accuracy against training-set size (as the paper's Table I does for success rate), the
training time of each size, and DGG inference time (parse + features + inference + H).

    python benchmarks/bench_grounding.py                 # sizes 1k 3k 10k 30k 100k
    python benchmarks/bench_grounding.py --sizes 1000 3000 --test 500
    python benchmarks/bench_grounding.py --human         # the shipped model on the hand-written set

`--human` scores the shipped model (or `--model DIR`) on benchmarks/language_eval/ (commands
written by someone who never saw the corpus generator, split once into a dev half that may be
looked at and a test half that is only scored): fully right, flagged among the wrong ones,
expected calibration error with its reliability table, the breakdown by voice and tag, and the
DGG latency over those commands.
    python benchmarks/bench_grounding.py --front-end --test 100    # the language front end's share

Accuracy is measured on a held-out generated test set (new scenes, held-out synonyms and sentence
forms): a command is correct when the command, object and reference of every clause are right.
Timings are on this machine, single process; nothing is asserted.
"""

from __future__ import annotations

import argparse
import time
import warnings
from pathlib import Path

import numpy as np

from dgg_drake.grounding.commands import TEST_SEED_OFFSET
from dgg_drake.grounding.corpus import CorpusGenerator
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.language_eval import ground_item, load_items, scene_world, score_items
from dgg_drake.grounding.scene import clear_shared_geometry
from dgg_drake.grounding.training import evaluate, train_grounder

TIMING_COMMANDS = [
    "pick up the red block",
    "the orange block closest to me",
    "the second green block from your right",
    "the yellow block between the two blue ones",
    "put it 20 cm to the left of the red block",
    "move the can on the table, but don't put it on the book",
    "pick up one of the blue objects and put it on the plate",
    "don't put it there",
    "move a little to the left",
    "please grab the only yellow block just in front of you slowly",
]


def timing(grounder: Grounder, samples, repeats: int = 3) -> tuple[float, float, int]:
    """Median and p90 of dgg_ms over TIMING_COMMANDS in the test scenes with <= 15 objects."""
    worlds = [s.world for s in samples if len(s.world.objects) <= 16][:20]
    times = []
    for world in worlds:
        for text in TIMING_COMMANDS:
            for _ in range(repeats):
                times.append(grounder.ground(text, world).dgg_ms)
    return float(np.median(times)), float(np.percentile(times, 90)), len(times)


EVAL_DIR = Path(__file__).resolve().parent / "language_eval"


def human(model_dir: str | None, halves: list[str], show_failures: bool) -> None:
    """Scores a model on the hand-written evaluation set, one half at a time."""
    grounder = Grounder.load(model_dir)
    for half in halves:
        scores = score_items(grounder, load_items(EVAL_DIR / f"{half}.yaml"))
        s = scores.summary()
        print(
            f"{half}: {s['count']} commands: fully right {s['fully_right']:.3f}; "
            f"wrong {s['wrong']}, of which flagged (understood false or ambiguous) {s['flagged_among_wrong']:.3f}; "
            f"expected calibration error {s['expected_calibration_error']:.3f} "
            f"(a perfectly calibrated model would show {s['calibrated_ece'][0]:.3f}, "
            f"p90 {s['calibrated_ece'][1]:.3f}); "
            f"dgg_ms median {s['median_ms']:.2f}, p99 {s['p99_ms']:.2f}"
        )
        print(
            "  reliability (probability bin: readings right / count):",
            ", ".join(f"[{lo:.1f},{hi:.1f}) {acc:.2f}/{n}" for lo, hi, acc, n in scores.reliability()),
        )
        for title, key in (("voice", lambda item: [item.voice]), ("tag", lambda item: item.tags)):
            print(f"  by {title}:", ", ".join(f"{name} {acc:.2f} ({n})" for name, (n, acc) in scores.by(key).items()))
        if half == halves[0]:
            cold = cold_latency(grounder, load_items(EVAL_DIR / f"{half}.yaml"))
            print(
                f"  dgg_ms of the first command about a scene (its geometry not yet kept): median "
                f"{np.median(cold):.2f}, p99 {np.percentile(cold, 99):.2f}; median of the above / this "
                f"{s['median_ms'] / np.median(cold):.2f}"
            )
        if show_failures and half in ("dev", "dev2", "dev3", "dev4"):
            for item_score in scores.items:
                if not item_score.fully_right:
                    r = item_score.result
                    print(
                        f"    {item_score.item.id}: {item_score.item.text!r} -> {r.command} {r.object} "
                        f"{r.reference} {r.relation} understood={r.understood} ambiguous={r.ambiguous} "
                        f"p={r.probability:.2f} {r.reason!r}; wrong: {', '.join(item_score.mismatches)}; "
                        f"expected {item_score.item.expect}"
                    )


def cold_latency(grounder: Grounder, items) -> list[float]:
    """dgg_ms of each item's last line with every scene's geometry forgotten before its conversation
    starts, as for the first command about a scene (score_items keeps it between the commands about
    one; an item's earlier lines still leave it for its last)."""
    worlds: dict = {}
    times = []
    for item in items:
        world = scene_world(item.scene, worlds)
        clear_shared_geometry()
        times.append(ground_item(grounder, item, world).dgg_ms)
    return times


FRONT_END_COMMANDS = [
    "could you please, um, pick up the red block",
    "would you mind putting the yelow blok on the plate when you get a chance",
    "There are three green blocks near you. Take the middle one.",
    "can you hand me the cup?",
    "move twenty five cm to the left",
]


def front_end_timing(grounder: Grounder, samples, repeats: int = 3) -> None:
    """Prints the front end's median time beside the whole DGG's (which includes it), same commands
    and scenes, in this process: the shipped model, TIMING_COMMANDS + FRONT_END_COMMANDS."""
    worlds = [s.world for s in samples if len(s.world.objects) <= 16][:20]
    front, whole = [], []
    for world in worlds:
        words = [w for o in world.objects for w in (o.name, o.color, o.category)]
        for text in TIMING_COMMANDS + FRONT_END_COMMANDS:
            for _ in range(repeats):
                t0 = time.perf_counter()
                grounder.front_end.read(text, words)
                front.append(1000.0 * (time.perf_counter() - t0))
                whole.append(grounder.ground(text, world).dgg_ms)
    print(
        f"front end: median {np.median(front):.3f} ms, p99 {np.percentile(front, 99):.3f} ms; "
        f"whole DGG: median {np.median(whole):.2f} ms, p99 {np.percentile(whole, 99):.2f} ms "
        f"({len(front)} commands; front end {np.median(front) / np.median(whole):.0%} of the median)"
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 3000, 10000, 30000, 100000])
    parser.add_argument("--test", type=int, default=1000, help="held-out test commands")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--human", action="store_true", help="score the hand-written evaluation set instead")
    parser.add_argument(
        "--halves",
        nargs="+",
        default=["dev", "test"],
        choices=["dev", "dev2", "dev3", "dev4", "dev5", "test", "calibration"],
        help="which sets to score: the dev half, a second to a fifth fresh dev set (dev2.yaml ... dev5.yaml, "
        "written later and apart; dev5 is kept unseen, see benchmarks/language_eval/README.md), the "
        "test half, and/or the calibration set (calibration.yaml, written apart from all); the calibration is "
        "fitted on calibration, dev2 and dev3, so their ECE here is not a held-out one",
    )
    parser.add_argument("--model", help="model directory for --human (default: the shipped one)")
    parser.add_argument(
        "--failures", action="store_true", help="with --human: list the failures of dev, dev2, dev3 and dev4"
    )
    parser.add_argument("--front-end", action="store_true", help="only time the shipped model's front end")
    args = parser.parse_args()
    warnings.filterwarnings("ignore", category=UserWarning)
    warnings.filterwarnings("ignore", module="sklearn")
    if args.human:
        human(args.model, args.halves, args.failures)
        return
    test = CorpusGenerator(seed=args.seed + TEST_SEED_OFFSET, held_out=True).samples(args.test)
    if args.front_end:
        front_end_timing(Grounder.load(), test)
        return
    print(
        f"held-out test set: {len(test)} commands, "
        f"{sum(s.synonym_held_out for s in test)} with held-out synonyms, "
        f"{sum('+' in s.form for s in test)} with held-out forms"
    )
    print(
        f"{'samples':>8} {'generate_s':>10} {'train_s':>8} {'accuracy':>8} {'synonyms':>8} {'forms':>8} "
        f"{'median_ms':>9} {'p90_ms':>7}"
    )
    for size in args.sizes:
        t0 = time.perf_counter()
        train = CorpusGenerator(seed=args.seed).samples(size)
        generate_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        grounder, _ = train_grounder(train, seed=args.seed)
        train_s = time.perf_counter() - t0
        result = evaluate(grounder, test)
        median_ms, p90_ms, _ = timing(grounder, test)
        print(
            f"{size:>8} {generate_s:>10.1f} {train_s:>8.1f} {result['accuracy']:>8.3f} "
            f"{result['held_out_synonym_accuracy']:>8.3f} {result['held_out_form_accuracy']:>8.3f} "
            f"{median_ms:>9.2f} {p90_ms:>7.2f}",
            flush=True,
        )
    print(
        "accuracy: command, object and reference of every clause right; synonyms/forms: the commands "
        "using a held-out synonym / sentence form; *_ms: dgg_ms over",
        len(TIMING_COMMANDS),
        "commands x 20 scenes (<= 15 objects) x 3",
    )


if __name__ == "__main__":
    main()
