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
"""

from __future__ import annotations

import argparse
import json
import sys
import traceback
from pathlib import Path

from dgg_drake import paths

EPILOG_SIMULATE = f"""example:
  dgg-drake simulate scenarios/put_cube_dont_put_on_laptop.yaml --report report.json --html replay.html
  dgg-drake simulate scenarios/put_cup_upright.yaml --plots plots/
  dgg-drake simulate scenarios/pick_only_yellow.yaml --quiet --check && echo passed

With no SCENARIO, simulates the default scenario ({paths.DEFAULT_SCENARIO.name}).
It prints the story of the run: one line per language event (time, what was said, what it was
understood as, what became of it) and a table of the scenario's checks (on stdout; on stderr when
the JSON report goes to stdout). --check exits with status 1 when a check failed or was not
tested; --quiet prints nothing but errors; --meshcat serves a live Meshcat (its URL is printed)
and simulates at real-time rate.
The report is JSON: scenario, success, events, collisions, min_clearance_m, final_ee_position,
sim_time_s, wall_time_s. The replay is one self-contained HTML file (no network needed): open it
in a browser and press play in the Animation controls.
"""


def _subparser(subparsers, name: str, help: str, description: str, epilog: str):
    """A command's parser, with the options every command has (--verbose) and its example."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--verbose", action="store_true", help="print the traceback of an error")
    return subparsers.add_parser(
        name, parents=[common], help=help, description=description, epilog=epilog,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def _add_simulate(subparsers) -> None:
    parser = _subparser(
        subparsers, "simulate", "simulate a scenario file and write its report and replay",
        "Simulate a scenario in Drake: the Fetch, the scene and the timed language events.",
        EPILOG_SIMULATE,
    )
    parser.add_argument(
        "scenario", nargs="?", default=str(paths.DEFAULT_SCENARIO),
        help="scenario YAML file (default: %(default)s)",
    )
    parser.add_argument("--report", metavar="FILE", help="write the JSON report here (default: print it)")
    parser.add_argument("--html", metavar="FILE", help="write a self-contained HTML replay here")
    parser.add_argument("--plots", metavar="DIR", help="write PNG plots of the run into this folder")
    parser.add_argument(
        "--duration", type=_seconds, metavar="SECONDS",
        help="simulate this long instead of the scenario's duration",
    )
    parser.add_argument(
        "--planning-latency", type=_non_negative_float, metavar="SECONDS",
        help="each plan takes effect this long after its request (reproducible runs); "
        "default: the plan's measured wall time",
    )
    parser.add_argument(
        "--physics", action=argparse.BooleanOptionalAction, default=False,
        help="the objects are bodies of the plant and grasps weld constraints (--no-physics: "
        "kinematic objects); default: %(default)s",
    )
    _add_story_options(parser)
    parser.set_defaults(run=_run_simulate)


def _add_story_options(parser) -> None:
    """simulate's terminal output: --check, --quiet, --meshcat."""
    parser.add_argument("--check", action="store_true",
                        help="exit with status 1 when any check failed or was not tested")
    parser.add_argument("--quiet", action="store_true", help="print nothing but errors")
    parser.add_argument("--meshcat", action="store_true",
                        help="watch it live: serve a Meshcat, print its URL, simulate at real-time rate")


def _note(args, text: str) -> None:
    """A line on stderr unless --quiet."""
    if not getattr(args, "quiet", False):
        print(text, file=sys.stderr)


def _live_meshcat(args):
    """With --meshcat: a served Meshcat whose URL is printed; otherwise None."""
    if not getattr(args, "meshcat", False):
        return None
    import logging

    from pydrake.geometry import Meshcat

    if args.quiet:
        logging.getLogger("drake").setLevel(logging.WARNING)  # Meshcat's "listening at" line
    meshcat = Meshcat()
    _note(args, f"Meshcat is live at {meshcat.web_url()} (open it in a browser)")
    return meshcat


def _keep_serving(args, meshcat) -> None:
    """Keeps a live Meshcat up after the run until Enter, when a person is at the terminal."""
    if meshcat is not None and sys.stdin.isatty():
        _note(args, f"the run is over; {meshcat.web_url()} stays up until you press Enter")
        try:
            input()
        except EOFError:
            pass


def _tell_story(args, run, report_text: str) -> int:
    """Prints the run's story (narration.story_lines) and returns simulate's exit status.

    The story goes to stdout, or to stderr when the JSON report itself goes to stdout.
    """
    from dgg_drake import narration

    if not args.quiet:
        story = "\n".join(narration.story_lines(run.report))
        print(story, file=sys.stdout if args.report else sys.stderr)
        if not args.report:
            print(report_text)
    if args.check and not narration.checks_hold(run.report["checks"]):
        return 1
    return 0


def _run_simulate(args) -> int:
    from dgg_drake.output_files import StagedOutputs, check_output_dir, check_output_file
    from dgg_drake.scenario import LoadScenario, check_duration
    from dgg_drake.simulation import RunScenario

    outputs = [(args.report, "--report"), (args.html, "--html")]
    for path, flag in outputs:
        if path:
            check_output_file(path, flag, inputs=[args.scenario])
    if args.report and args.html and Path(args.report).resolve() == Path(args.html).resolve():
        raise ValueError(f"--report and --html name the same file {args.report}")
    if args.plots:
        check_output_dir(args.plots, "--plots", inputs=[args.scenario])
    if args.duration is not None:
        check_duration(args.duration, "--duration")
    scenario = LoadScenario(filename=args.scenario)
    meshcat = _live_meshcat(args)
    with StagedOutputs() as staged:  # nothing is replaced unless every output was written
        html = staged.file(args.html) if args.html else None
        run = RunScenario(scenario, html=html, duration=args.duration, planning_latency=args.planning_latency,
                          meshcat=meshcat, realtime=meshcat is not None, physics=args.physics)
        text = json.dumps(run.report, indent=2)
        if args.report:
            staged.file(args.report).write_text(text + "\n", encoding="utf-8")
        plots = run.write_plots(staged.directory(args.plots)) if args.plots else []
    if args.report:
        _note(args, f"wrote {args.report}")
    if args.html:
        _note(args, f"wrote {args.html}")
    for path in plots:
        _note(args, f"wrote {Path(args.plots) / Path(path).name}")
    status = _tell_story(args, run, text)
    _keep_serving(args, meshcat)
    return status


EPILOG_LIVE = f"""examples:
  dgg-drake live                                  # the default scenario; type commands at the prompt
  dgg-drake live scenarios/pick_only_yellow.yaml --record talk.html
  printf 'pick up the red block\\nmove left\\n' | dgg-drake live scenarios/pick_red_put_on_plate.yaml --rate 0

The scenario runs in real time in a live Meshcat (its URL is printed). Each line you type becomes a
language event at the current time; the prompt answers with what it was understood as, the question
when it is ambiguous, and what became of it. The scenario's own events happen too. Commands can
come from a pipe, one per line; at the end of the input it runs on to the scenario's duration and
exits 0. --record keeps a replay of the whole conversation. With no SCENARIO: {paths.DEFAULT_SCENARIO.name}.
"""


def _add_live(subparsers) -> None:
    parser = _subparser(
        subparsers, "live", "talk to the robot while it works (a live Meshcat and a prompt)",
        "Simulate a scenario in real time and say commands to the robot as it works.", EPILOG_LIVE,
    )
    parser.add_argument("scenario", nargs="?", default=str(paths.DEFAULT_SCENARIO),
                        help="scenario YAML file (default: %(default)s)")
    parser.add_argument("--record", metavar="FILE.html", help="write a replay of the whole conversation here")
    parser.add_argument("--report", metavar="FILE", help="write the run's JSON report here")
    parser.add_argument("--duration", type=_seconds, metavar="SECONDS",
                        help="run this long instead of the scenario's duration")
    parser.add_argument("--rate", type=float, default=1.0, metavar="R",
                        help="target real-time rate (default: %(default)s; 0: as fast as possible)")
    parser.add_argument("--no-meshcat", action="store_true", help="no live Meshcat (e.g. in a test)")
    parser.add_argument(
        "--planning-latency", type=_non_negative_float, metavar="SECONDS",
        help="each plan takes effect this long after its request (reproducible runs); "
        "default: the plan's measured wall time",
    )
    parser.set_defaults(run=_run_live)


def _run_live(args) -> int:
    from dgg_drake.live import LiveSession, run_conversation
    from dgg_drake.output_files import atomic_path, check_output_file, write_text_atomic
    from dgg_drake.scenario import LoadScenario, check_duration

    if not args.rate >= 0:
        raise ValueError(f"--rate must be >= 0, got {args.rate}")
    for path, flag in ((args.record, "--record"), (args.report, "--report")):
        if path:
            check_output_file(path, flag, inputs=[args.scenario])
    scenario = LoadScenario(filename=args.scenario)
    if args.duration is not None:
        scenario.duration = check_duration(args.duration, "--duration")
    meshcat = None
    if not args.no_meshcat or args.record:
        from pydrake.geometry import Meshcat

        meshcat = Meshcat()
        if not args.no_meshcat:
            print(f"Meshcat is live at {meshcat.web_url()} (open it in a browser)", flush=True)
    session = LiveSession(scenario, meshcat, rate=args.rate, record=bool(args.record),
                          planning_latency=args.planning_latency)
    report = run_conversation(session, sys.stdin, lambda line: print(line, flush=True),
                              prompt=sys.stdin.isatty())
    from dgg_drake import narration

    for line in narration.story_lines(report)[len(report["events"]) + 1:]:
        print(line)  # the checks
    if args.record:
        with atomic_path(args.record) as temporary:
            session.write_replay(temporary, report)
        print(f"wrote {args.record}", file=sys.stderr)
    if args.report:
        write_text_atomic(args.report, json.dumps(report, indent=2) + "\n")
        print(f"wrote {args.report}", file=sys.stderr)
    return 0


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
        subparsers, "plan", "solve one trajectory optimisation from a scenario's initial state",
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

    if args.html:
        check_output_file(args.html, "--html", inputs=[args.scenario])
    planned = {}
    result = plan_command(args.scenario, parse_xyz(args.target), args.avoid, args.solver,
                          on_result=lambda **parts: planned.update(parts) if args.html else None)
    if args.html:
        from dgg_drake.replay import write_plan_replay

        with atomic_path(args.html) as temporary:
            write_plan_replay(temporary, result=result, **planned)
        print(f"wrote {args.html}", file=sys.stderr)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        keys = ("success", "message", "solver", "start", "solve_time_ms", "duration_s",
                "cost_terms", "min_clearance_m", "terminal_position_error_m",
                "max_position_limit_violation_rad", "max_velocity_limit_violation_rad_per_s")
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
        subparsers, "ground", "ground commands in a scenario's scene with the Dynamic Grounding Graph",
        "Parse and ground language commands against a scenario's scene (the paper's Sec. III).",
        EPILOG_GROUND,
    )
    parser.add_argument("--scenario", required=True, metavar="FILE", help="scenario YAML file (the scene)")
    texts = parser.add_mutually_exclusive_group(required=True)
    texts.add_argument("--text", action="append", metavar="TEXT", help="a command (repeatable)")
    texts.add_argument("--texts-file", metavar="FILE",
                       help="a file with one command per line; a blank line starts a new conversation")
    parser.add_argument("--independent", action="store_true",
                        help="ground every command as its own conversation (no context from the one before)")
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
            print(f"dgg-drake ground: warning: {args.texts_file}: line {shown} is not UTF-8 (read with U+FFFD)",
                  file=sys.stderr)
    else:
        conversations = [args.text]
    if args.independent:
        conversations = [[text] for conversation in conversations for text in conversation]
    if args.graph:
        from dgg_drake.grounding.picture import PICTURE_SUFFIXES
        from dgg_drake.output_files import check_output_file

        check_output_file(args.graph, "--graph", inputs=[args.scenario] + ([args.texts_file] if args.texts_file else []))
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
        subparsers, "train", "train a grounding model on a synthetic corpus",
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
    from dgg_drake.grounding.model_io import check_model_output_dir

    check_model_output_dir(args.out, "--out")
    summary = train_model(args.samples, args.seed, args.out, progress=not args.quiet)
    print(json.dumps(summary, indent=2))
    return 0


EPILOG_CALIBRATE = """example:
  dgg-drake calibrate --items benchmarks/language_eval/dev.yaml --model dgg_drake/grounding/default_model

Grounds every item of an evaluation file (benchmarks/language_eval/README.md gives the format) and
fits the map from each result's evidence to the probability that its reading is right; writes it
as calibration.json into the model directory (replacing the one there). Fit it on the dev half only.
"""


def _add_calibrate(subparsers) -> None:
    parser = _subparser(
        subparsers, "calibrate", "fit a grounding model's confidence on hand-written commands",
        "Calibrate the probability a grounding model reports (calibration.py).",
        EPILOG_CALIBRATE,
    )
    parser.add_argument("--items", required=True, metavar="FILE", help="evaluation items (YAML)")
    parser.add_argument("--model", default=str(paths.DEFAULT_GROUNDING_MODEL_DIR), metavar="DIR",
                        help="model directory to calibrate (default: the shipped one)")
    parser.set_defaults(run=_run_calibrate)


def _run_calibrate(args) -> int:
    from dgg_drake.grounding.calibration import fit_calibration
    from dgg_drake.grounding.dgg import Grounder
    from dgg_drake.grounding.language_eval import load_items

    if Path(args.items).resolve().name == "test.yaml":
        raise ValueError(f"--items {args.items}: the test half is only scored, never fitted on; use dev.yaml")
    grounder = Grounder.load(args.model, calibrated=False)
    grounder.calibrator = fit_calibration(grounder, load_items(args.items))
    grounder.save_calibration(args.model)
    print(json.dumps(grounder.calibrator.to_json()))
    return 0


EPILOG_EVALUATE = """examples:
  dgg-drake evaluate --out evaluation/                      # scenarios and Table I (about 25 min)
  dgg-drake evaluate --out evaluation/ --sizes 1000,3000    # a quicker Table I
  dgg-drake evaluate --out evaluation/ --no-table-one       # only the scenarios (Table II)

Writes evaluation.md (the tables), evaluation.json (every number) and table_one.png.
"""


def _add_evaluate(subparsers) -> None:
    parser = _subparser(
        subparsers, "evaluate", "run every scenario and the paper's Tables I and II",
        "Evaluate the whole system as the paper does (its Tables I and II).",
        EPILOG_EVALUATE,
    )
    parser.add_argument("--out", default="evaluation", metavar="DIR", help="output folder (default: %(default)s)")
    parser.add_argument("--scenarios", nargs="*", metavar="FILE", help="scenario files (default: all in scenarios/)")
    parser.add_argument("--sizes", default="1000,3000,10000,30000,100000", metavar="N,N,...",
                        help="Table I training-set sizes (default: %(default)s)")
    parser.add_argument("--trials", type=int, default=10, help="Table I trials per size (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default: %(default)s)")
    parser.add_argument("--no-table-one", action="store_true", help="skip Table I (no training)")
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
    rows = evaluate_scenario_files(files)
    write_evaluation(args.out, rows, None)  # the scenarios' results are kept even if Table I fails
    table = None if args.no_table_one else table_one(sizes, args.trials, args.seed, Path(args.out) / "models")
    for path in write_evaluation(args.out, rows, table):
        print(f"wrote {path}", file=sys.stderr)
    print((Path(args.out) / "evaluation.md").read_text(encoding="utf-8"))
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
        subparsers, "benchmark", "run randomised episodes end to end on Dask and summarise them",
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
    parser.add_argument("--max-duration", type=_seconds, metavar="SECONDS",
                        help="cap each episode's simulated time (quick checks; not the benchmark's episodes)")
    parser.add_argument("--kinds", metavar="KIND,KIND", help="only episodes of these kinds (default: all): "
                        "pick, pick_negation, pick_correction, pick_and_place, place, place_distance, "
                        "place_negation, place_correction, stop, move, speed, orientation")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(run=_run_benchmark)


def _run_benchmark(args) -> int:
    from dgg_drake.benchmark.runner import run_benchmark

    summary = run_benchmark(args.out, args.episodes, args.seed, workers=args.workers, scheduler=args.scheduler,
                            grounding_only=args.grounding_only, max_duration=args.max_duration,
                            kinds=args.kinds.split(",") if args.kinds else None, progress=not args.quiet)
    print((Path(args.out) / "summary.md").read_text(encoding="utf-8"))
    return 0 if summary["errors"] == 0 else 1


def _non_negative_float(text: str) -> float:
    """A number of seconds >= 0 (a flag's value)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not (value >= 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0, got {text}")
    return value


def _seconds(text: str) -> float:
    """A number of seconds (its range is checked with the scenario's rule, scenario.check_duration)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None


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


if __name__ == "__main__":
    sys.exit(main())
