"""The `dgg-drake` command.

    dgg-drake simulate [SCENARIO.yaml] [--report report.json] [--html replay.html] [--plots DIR]
                       [--check] [--quiet] [--meshcat]
    dgg-drake plan SCENARIO.yaml --target x,y,z [--avoid NAME ...] [--solver snopt|ipopt] [--json] [--html F]
    dgg-drake live [SCENARIO.yaml] [--record talk.html] [--rate 1.0]
    dgg-drake ground --scenario S.yaml (--text "..." | --texts-file F) [--independent] [--holding NAME] [--model DIR]
    dgg-drake train --samples N --seed S --out DIR
    dgg-drake evaluate [--out DIR]
    dgg-drake benchmark --episodes N --seed S --out DIR [--workers K | --scheduler ADDRESS] [--grounding-only]

Errors are reported as one line on stderr (exit status 2); `--verbose` adds the traceback.

simulate and live are in `cli/simulate.py`, what every command shares in `cli/arguments.py`.
"""

from __future__ import annotations

import argparse
import json
import sys
import traceback
from pathlib import Path

from dgg_drake import paths
from dgg_drake.cli.arguments import _seconds, _subparser
from dgg_drake.cli.simulate import _add_live, _add_simulate

EPILOG_PLAN = """example:
  dgg-drake plan scenarios/put_cube_dont_put_on_laptop.yaml --target 0.7,0.1,0.8 --avoid laptop --json
  dgg-drake plan scenarios/put_cube_dont_put_on_laptop.yaml --target 0.7,0.1,0.8 --html plan.html

Plans one motion from the scenario's initial state to the target (gripper_link's origin, world
frame, metres) and prints the result's numbers: success, solver and winning start, solve time, the
cost of each term, min clearance, terminal error and the worst joint-limit and velocity-limit
violation. The exit status is 0 when the plan succeeded, 1 when it did not.
"""


def _add_plan(subparsers) -> None:
    parser = _subparser(
        subparsers,
        "plan",
        "solve one trajectory optimisation from a scenario's initial state",
        "Solve one trajectory optimisation problem (the paper's Sec. IV) and print its numbers.",
        EPILOG_PLAN,
    )
    parser.add_argument("scenario", help="scenario YAML file (its scene and initial state)")
    parser.add_argument("--target", required=True, metavar="X,Y,Z", help="gripper target in the world [m]")
    parser.add_argument("--avoid", nargs="*", default=[], metavar="NAME", help="objects to keep away from")
    parser.add_argument("--solver", default="snopt", choices=("snopt", "ipopt"), help="default: %(default)s")
    parser.add_argument("--json", action="store_true", help="print the whole result as JSON (default: a summary)")
    parser.add_argument("--html", metavar="FILE", help="write a self-contained replay of the planned motion")
    parser.set_defaults(run=_run_plan)


def _run_plan(args) -> int:
    from dgg_drake.output_files import atomic_path, check_output_file
    from dgg_drake.planning.commands import parse_xyz, plan_command

    if args.html is not None:
        check_output_file(args.html, "--html", inputs=[args.scenario])
    planned = {}
    result = plan_command(
        args.scenario,
        parse_xyz(args.target),
        args.avoid,
        args.solver,
        on_result=lambda **parts: planned.update(parts) if args.html else None,
    )
    if args.html:
        from dgg_drake.replay import write_plan_replay

        with atomic_path(args.html) as temporary:
            write_plan_replay(temporary, result=result, **planned)
        print(f"wrote {args.html}", file=sys.stderr)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        keys = (
            "success",
            "message",
            "solver",
            "start",
            "solve_time_ms",
            "duration_s",
            "cost_terms",
            "min_clearance_m",
            "terminal_position_error_m",
            "max_position_limit_violation_rad",
            "max_velocity_limit_violation_rad_per_s",
        )
        print(json.dumps({k: result[k] for k in keys if k in result}, indent=2))
    return 0 if result["success"] else 1


EPILOG_GROUND = """examples:
  dgg-drake ground --scenario scenarios/pick_leftmost_green.yaml --text "pick up the second green block from your right"
  dgg-drake ground --scenario scenarios/put_cube_dont_put_on_laptop.yaml --text "put it on the table" --graph dgg.svg
  dgg-drake ground --scenario scenarios/move_can_stop_dont_put_there.yaml --texts-file commands.txt

Prints one JSON object per command (JSON Lines): text, normalized_text, corrections, context,
understood, reason, probability, parse, phrases, command, negated, object, reference, relation,
avoid, direction, distance_m, speed, orientation, alternatives, cost_parameters (H, typed and as the
flat vector) and dgg_ms. Several commands are grounded in order, as one conversation ("it", "that
one", "there" refer back).

--texts-file: one command per line, exactly one JSON line per non-blank line, in order (lines
are split on newlines only); a blank line starts a new conversation. --independent makes every
command its own conversation. The gripper is where the scenario's initial joint positions put it.
"""

EPILOG_TRAIN = """example:
  dgg-drake train --samples 30000 --seed 0 --out my_model

Generates a synthetic corpus (random table-top scenes, compositional commands, correspondence
flipping), trains the log-linear factors and the latent Gaussian mixtures, saves the model as
arrays + JSON (no pickles) and prints a summary with the held-out accuracy. Use the model with
`dgg-drake ground --model my_model`.
"""


def _add_ground(subparsers) -> None:
    parser = _subparser(
        subparsers,
        "ground",
        "ground commands in a scenario's scene with the Dynamic Grounding Graph",
        "Parse and ground language commands against a scenario's scene (the paper's Sec. III).",
        EPILOG_GROUND,
    )
    parser.add_argument("--scenario", required=True, metavar="FILE", help="scenario YAML file (the scene)")
    texts = parser.add_mutually_exclusive_group(required=True)
    texts.add_argument("--text", action="append", metavar="TEXT", help="a command (repeatable)")
    texts.add_argument(
        "--texts-file", metavar="FILE", help="a file with one command per line; a blank line starts a new conversation"
    )
    parser.add_argument(
        "--independent",
        action="store_true",
        help="ground every command as its own conversation (no context from the one before)",
    )
    parser.add_argument("--holding", metavar="NAME", help='the object in the gripper ("it")')
    parser.add_argument("--model", metavar="DIR", help="a trained model directory (default: the shipped one)")
    parser.add_argument("--graph", metavar="FILE.svg", help="draw the grounding graph of the (last) command")
    parser.set_defaults(run=_run_ground)


def _run_ground(args) -> int:
    from dgg_drake.grounding.commands import ground_texts, read_texts_file

    if args.texts_file:
        conversations, invalid_lines = read_texts_file(args.texts_file)
        if invalid_lines:
            shown = ", ".join(str(n) for n in invalid_lines[:10]) + (", ..." if len(invalid_lines) > 10 else "")
            print(
                f"dgg-drake ground: warning: {args.texts_file}: line {shown} is not UTF-8 (read with U+FFFD)",
                file=sys.stderr,
            )
    else:
        conversations = [args.text]
    if args.independent:
        conversations = [[text] for conversation in conversations for text in conversation]
    if args.graph is not None:
        from dgg_drake.grounding.picture import PICTURE_SUFFIXES
        from dgg_drake.output_files import check_output_file

        check_output_file(
            args.graph, "--graph", inputs=[args.scenario] + ([args.texts_file] if args.texts_file else [])
        )
        if Path(args.graph).suffix.lower() not in PICTURE_SUFFIXES:
            raise ValueError(f"--graph {args.graph}: expected a file ending in {', '.join(PICTURE_SUFFIXES)}")
    results = ground_texts(args.scenario, [], holding=args.holding, model_dir=args.model, conversations=conversations)
    for result in results:
        print(json.dumps(result))
    if args.graph and results:
        from dgg_drake.grounding.picture import render_grounding_graph
        from dgg_drake.output_files import atomic_path

        with atomic_path(args.graph) as temporary:
            render_grounding_graph(results[-1], temporary)
        print(f"wrote {args.graph}", file=sys.stderr)
    return 0


def _add_train(subparsers) -> None:
    parser = _subparser(
        subparsers,
        "train",
        "train a grounding model on a synthetic corpus",
        "Train the Dynamic Grounding Graph's factors and latent H model.",
        EPILOG_TRAIN,
    )
    parser.add_argument("--samples", type=int, default=30000, help="training commands (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default: %(default)s)")
    parser.add_argument("--out", required=True, metavar="DIR", help="where to write the model")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")
    parser.set_defaults(run=_run_train)


def _run_train(args) -> int:
    from dgg_drake.grounding.commands import train_model
    from dgg_drake.grounding.model_io import CALIBRATION_JSON, check_model_output_dir

    out = check_model_output_dir(args.out, "--out")
    calibrated = (out / CALIBRATION_JSON).exists()
    summary = train_model(args.samples, args.seed, args.out, progress=not args.quiet)
    if calibrated:
        print(
            f"warning: --out {out}: its calibration.json was fitted to the old model and is not kept; "
            "run `dgg-drake calibrate --model` on the new one",
            file=sys.stderr,
        )
    print(json.dumps(summary, indent=2))
    return 0


EPILOG_CALIBRATE = """example:
  dgg-drake calibrate --items benchmarks/language_eval/calibration.yaml benchmarks/language_eval/dev2.yaml \\
      benchmarks/language_eval/dev3.yaml --model dgg_drake/grounding/default_model

Grounds every item of the evaluation files (benchmarks/language_eval/README.md gives the format)
and fits the map from each result's evidence to the probability that its reading is right; writes
it as calibration.json into the model directory (replacing the one there). Fit it on commands the
grounding is not tuned on: the shipped model is fitted on calibration.yaml (written for that
alone), dev2.yaml and dev3.yaml (written apart, as hard as the test half: fixes have looked at
their failures, but they score far below the dev half); a fit on the tuned dev half is overconfident on new
commands. The test half is refused.
"""


def _add_calibrate(subparsers) -> None:
    parser = _subparser(
        subparsers,
        "calibrate",
        "fit a grounding model's confidence on hand-written commands",
        "Calibrate the probability a grounding model reports (calibration.py).",
        EPILOG_CALIBRATE,
    )
    parser.add_argument("--items", required=True, nargs="+", metavar="FILE", help="evaluation item files (YAML)")
    parser.add_argument(
        "--model",
        default=str(paths.DEFAULT_GROUNDING_MODEL_DIR),
        metavar="DIR",
        help="model directory to calibrate (default: the shipped one)",
    )
    parser.set_defaults(run=_run_calibrate)


def _run_calibrate(args) -> int:
    from dgg_drake.grounding.calibration import (
        CALIBRATION_JSON,
        ConfidenceCalibrator,
        calibration_data,
        cross_validate,
    )
    from dgg_drake.grounding.dgg import Grounder
    from dgg_drake.grounding.language_eval import calibrated_ece, expected_calibration_error, load_items
    from dgg_drake.output_files import check_output_file

    for path in args.items:
        if Path(path).resolve().name == "test.yaml":
            raise ValueError(f"--items {path}: the test half is only scored, never fitted on; use calibration.yaml")
    grounder = Grounder.load(args.model, calibrated=False)
    # Where the fit goes is checked before the items are grounded (which takes minutes).
    check_output_file(Path(args.model) / CALIBRATION_JSON, "--model", inputs=list(args.items))
    per_file = [load_items(path) for path in args.items]
    X, y = calibration_data(grounder, [item for items in per_file for item in items])
    grounder.calibrator = ConfidenceCalibrator().fit(X, y)
    grounder.save_calibration(args.model)
    print(json.dumps(grounder.calibrator.to_json()))
    held = cross_validate(X, y, C=grounder.calibrator.C)
    print(
        f"{held['folds']}-fold cross-validated on {len(y)} items: ECE {held['ece']:.3f} (a perfectly calibrated "
        f"model would show {held['calibrated_ece']:.3f}); wrong readings refused {held['wrong_refused']:.2f}, "
        f"right ones acted on {held['right_acted_on']:.2f}"
    )
    if len(per_file) > 1:
        start = 0
        for path, items in zip(args.items, per_file):
            part = slice(start, start + len(items))
            start += len(items)
            print(
                f"  {path}: {len(items)} items, out-of-fold ECE "
                f"{expected_calibration_error(held['probability'][part], y[part]):.3f} (a perfectly calibrated "
                f"model would show {calibrated_ece(held['probability'][part])[0]:.3f})"
            )
    return 0


EPILOG_EVALUATE = """examples:
  dgg-drake evaluate --out evaluation/                      # scenarios and Table I (about 25 min)
  dgg-drake evaluate --out evaluation/ --sizes 1000,3000    # a quicker Table I
  dgg-drake evaluate --out evaluation/ --no-table-one       # only the scenarios (Table II)
  dgg-drake evaluate --out evaluation/ --starts             # every scenario from 5 starts (about 2 h)
  dgg-drake evaluate --out evaluation/ --starts --resume    # go on with a --starts run stopped early

Writes evaluation.md (the tables), evaluation.json (every number) and table_one.png.
"""


def _add_evaluate(subparsers) -> None:
    parser = _subparser(
        subparsers,
        "evaluate",
        "run every scenario and the paper's Tables I and II",
        "Evaluate the whole system as the paper does (its Tables I and II).",
        EPILOG_EVALUATE,
    )
    parser.add_argument("--out", default="evaluation", metavar="DIR", help="output folder (default: %(default)s)")
    parser.add_argument("--scenarios", nargs="*", metavar="FILE", help="scenario files (default: all in scenarios/)")
    parser.add_argument(
        "--sizes",
        default="1000,3000,10000,30000,100000",
        metavar="N,N,...",
        help="Table I training-set sizes (default: %(default)s)",
    )
    parser.add_argument("--trials", type=int, default=10, help="Table I trials per size (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default: %(default)s)")
    parser.add_argument("--no-table-one", action="store_true", help="skip Table I (no training)")
    parser.add_argument(
        "--starts",
        action="store_true",
        help="instead: every scenario from tucked, ready and --random-starts seeded random starts "
        "(starts.md, starts.json)",
    )
    parser.add_argument(
        "--random-starts",
        type=int,
        default=3,
        metavar="N",
        help="random starts per scenario with --starts (default: %(default)s)",
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="with --starts: keep the rows already in DIR/starts.json (an earlier run of the same "
        "--seed and --random-starts) and run only the others",
    )
    parser.set_defaults(run=_run_evaluate)


def _run_evaluate(args) -> int:
    from dgg_drake.evaluation import evaluate_scenario_files, table_one, write_evaluation

    try:
        sizes = [int(x) for x in args.sizes.split(",") if x.strip()]
    except ValueError:
        raise ValueError(f"--sizes {args.sizes!r}: expected comma-separated integers, e.g. 1000,3000") from None
    if any(n < 10 for n in sizes) or args.trials < 1:
        raise ValueError("--sizes must be >= 10 samples each and --trials >= 1")
    files = args.scenarios or sorted(str(p) for p in paths.SCENARIOS_DIR.glob("*.yaml"))
    from dgg_drake.output_files import check_output_dir

    check_output_dir(args.out, "--out", inputs=files)
    if args.resume and not args.starts:
        raise ValueError("--resume goes with --starts")
    if args.starts:
        return _run_evaluate_starts(args, files)
    rows = evaluate_scenario_files(files)
    write_evaluation(args.out, rows, None)  # the scenarios' results are kept even if Table I fails
    table = None if args.no_table_one else table_one(sizes, args.trials, args.seed, Path(args.out) / "models")
    for path in write_evaluation(args.out, rows, table):
        print(f"wrote {path}", file=sys.stderr)
    print((Path(args.out) / "evaluation.md").read_text(encoding="utf-8"))
    return 0


def _run_evaluate_starts(args, files) -> int:
    from dgg_drake.evaluation_starts import evaluate_starts, read_done_rows, write_starts

    if args.random_starts < 0:
        raise ValueError(f"--random-starts {args.random_starts}: expected a number >= 0")
    command = (
        "dgg-drake evaluate --starts"
        + (f" --random-starts {args.random_starts}" if args.random_starts != 3 else "")
        + (f" --seed {args.seed}" if args.seed else "")
        + (f" --scenarios {' '.join(args.scenarios)}" if args.scenarios else "")
    )
    done = read_done_rows(Path(args.out) / "starts.json", args.seed, args.random_starts) if args.resume else None
    rows = evaluate_starts(
        files,
        random_starts=args.random_starts,
        seed=args.seed,
        on_row=lambda rows: write_starts(args.out, rows, command, args.seed, args.random_starts),
        done=done,
    )
    for path in write_starts(args.out, rows, command, args.seed, args.random_starts):
        print(f"wrote {path}", file=sys.stderr)
    print((Path(args.out) / "starts.md").read_text(encoding="utf-8"))
    return 0


EPILOG_BENCHMARK = """examples:
  dgg-drake benchmark --episodes 200 --seed 0 --out bench/ --workers 2
  dgg-drake benchmark --episodes 100000 --seed 0 --out bench_language/ --grounding-only
  dgg-drake benchmark --episodes 1000 --seed 0 --out bench/ --scheduler tcp://host:8786

Runs randomised episodes (a random table top, a robot start, 1-4 timed commands with their
ground truth and success checks) on Dask: an embedded LocalCluster of K worker processes, or the
cluster whose scheduler is at ADDRESS. Writes DIR/episodes.parquet (one row per episode),
DIR/summary.json and DIR/summary.md, and each failed episode's scenario to DIR/failures/NAME.yaml
(`dgg-drake simulate DIR/failures/NAME.yaml` reproduces it). Running again with the same --out
skips the episodes it holds. The exit status is 0, or 1 if an episode ended in an error.
See docs/benchmark.md.
"""


def _add_benchmark(subparsers) -> None:
    parser = _subparser(
        subparsers,
        "benchmark",
        "run randomised episodes end to end on Dask and summarise them",
        "A randomised end-to-end benchmark: seeded episodes run on Dask, locally or on a cluster.",
        EPILOG_BENCHMARK,
    )
    parser.add_argument("--episodes", type=int, required=True, help="episodes in the run")
    parser.add_argument("--seed", type=int, default=0, help="the run's seed (default: %(default)s)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (resumed if it holds the run)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="K", help="LocalCluster worker processes (default: the cores)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--grounding-only", action="store_true", help="ground every command, do not simulate")
    parser.add_argument(
        "--max-duration",
        type=_seconds,
        metavar="SECONDS",
        help="cap each episode's simulated time (quick checks; not the benchmark's episodes)",
    )
    parser.add_argument(
        "--kinds",
        metavar="KIND,KIND",
        help="only episodes of these kinds (default: all): "
        "pick, pick_negation, pick_correction, pick_and_place, place, place_distance, "
        "place_negation, place_correction, stop, move, speed, orientation",
    )
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(run=_run_benchmark)


def _run_benchmark(args) -> int:
    from dgg_drake.benchmark.runner import run_benchmark
    from dgg_drake.scenario import check_duration

    if args.max_duration is not None:
        check_duration(args.max_duration, "--max-duration")  # finite, as every duration

    summary = run_benchmark(
        args.out,
        args.episodes,
        args.seed,
        workers=args.workers,
        scheduler=args.scheduler,
        grounding_only=args.grounding_only,
        max_duration=args.max_duration,
        kinds=args.kinds.split(",") if args.kinds else None,
        progress=not args.quiet,
    )
    print((Path(args.out) / "summary.md").read_text(encoding="utf-8"))
    return 0 if summary["errors"] == 0 else 1


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dgg-drake",
        description="Language-driven motion planning for a 7-DOF Fetch arm, in Drake.",
        epilog="run `dgg-drake COMMAND --help` for each command's options and an example",
    )
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    _add_simulate(subparsers)
    _add_plan(subparsers)
    _add_live(subparsers)
    _add_ground(subparsers)
    _add_train(subparsers)
    _add_calibrate(subparsers)
    _add_evaluate(subparsers)
    _add_benchmark(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = make_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return args.run(args)
    except (ValueError, KeyError, OSError, RuntimeError) as error:
        if args.verbose:
            traceback.print_exc()
        message = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        if isinstance(error, OSError) and error.filename is not None:
            message = f"cannot write or read {error.filename}: {error.strerror or message}"
        print(f"dgg-drake {args.command}: error: {message}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
