"""The `dgg-drake` command.

    dgg-drake simulate [SCENARIO.yaml] [--report report.json] [--html replay.html] [--plots DIR]
    dgg-drake plan SCENARIO.yaml --target x,y,z [--avoid NAME ...] [--solver snopt|ipopt] [--json]
    dgg-drake ground --scenario S.yaml (--text "..." | --texts-file F) [--holding NAME] [--model DIR]
    dgg-drake train --samples N --seed S --out DIR
    dgg-drake evaluate [--out DIR]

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

With no SCENARIO, simulates the default scenario ({paths.DEFAULT_SCENARIO.name}).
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
        "--duration", type=_positive_float, metavar="SECONDS",
        help="simulate this long instead of the scenario's duration",
    )
    parser.add_argument(
        "--planning-latency", type=_non_negative_float, metavar="SECONDS",
        help="each plan takes effect this long after its request (reproducible runs); "
        "default: the plan's measured wall time",
    )
    parser.set_defaults(run=_run_simulate)


def _run_simulate(args) -> int:
    from dgg_drake.scenario import LoadScenario
    from dgg_drake.simulation import RunScenario

    scenario = LoadScenario(filename=args.scenario)
    if args.html:
        _check_writable(args.html, "--html")
    if args.report:
        _check_writable(args.report, "--report")
    run = RunScenario(scenario, html=args.html, duration=args.duration,
                      planning_latency=args.planning_latency)
    text = json.dumps(run.report, indent=2)
    if args.report:
        Path(args.report).write_text(text + "\n", encoding="utf-8")
        print(f"wrote {args.report}", file=sys.stderr)
    else:
        print(text)
    if args.html:
        print(f"wrote {args.html}", file=sys.stderr)
    if args.plots:
        for path in run.write_plots(args.plots):
            print(f"wrote {path}", file=sys.stderr)
    return 0


EPILOG_PLAN = """example:
  dgg-drake plan scenarios/put_cube_dont_put_on_laptop.yaml --target 0.7,0.1,0.8 --avoid laptop --json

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
    parser.set_defaults(run=_run_plan)


def _run_plan(args) -> int:
    from dgg_drake.planning.commands import parse_xyz, plan_command

    result = plan_command(args.scenario, parse_xyz(args.target), args.avoid, args.solver)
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

Prints one JSON object per command (JSON Lines): text, understood, probability, parse, phrases,
command, negated, object, reference, relation, avoid, direction, distance_m, speed, orientation,
alternatives, cost_parameters (H, typed and as the flat vector) and dgg_ms. Several commands are
grounded in order, as one conversation ("it", "that one", "there" refer back).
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
    texts.add_argument("--texts-file", metavar="FILE", help="a file with one command per line")
    parser.add_argument("--holding", metavar="NAME", help='the object in the gripper ("it")')
    parser.add_argument("--model", metavar="DIR", help="a trained model directory (default: the shipped one)")
    parser.add_argument("--graph", metavar="FILE.svg", help="draw the grounding graph of the (last) command")
    parser.set_defaults(run=_run_ground)


def _run_ground(args) -> int:
    from dgg_drake.grounding.commands import ground_texts

    if args.texts_file:
        path = Path(args.texts_file)
        if not path.is_file():
            raise ValueError(f"--texts-file {path}: no such file")
        texts = [line.strip() for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
    else:
        texts = args.text
    if args.graph:
        from dgg_drake.grounding.picture import PICTURE_SUFFIXES

        _check_writable(args.graph, "--graph")
        if Path(args.graph).suffix.lower() not in PICTURE_SUFFIXES:
            raise ValueError(f"--graph {args.graph}: expected a file ending in {', '.join(PICTURE_SUFFIXES)}")
    results = ground_texts(args.scenario, texts, holding=args.holding, model_dir=args.model)
    for result in results:
        print(json.dumps(result))
    if args.graph:
        from dgg_drake.grounding.picture import render_grounding_graph

        render_grounding_graph(results[-1], args.graph)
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

    summary = train_model(args.samples, args.seed, args.out, progress=not args.quiet)
    print(json.dumps(summary, indent=2))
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
    rows = evaluate_scenario_files(files)
    write_evaluation(args.out, rows, None)  # the scenarios' results are kept even if Table I fails
    table = None if args.no_table_one else table_one(sizes, args.trials, args.seed, Path(args.out) / "models")
    for path in write_evaluation(args.out, rows, table):
        print(f"wrote {path}", file=sys.stderr)
    print((Path(args.out) / "evaluation.md").read_text(encoding="utf-8"))
    return 0


def _non_negative_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text}")
    return value


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def _check_writable(path: str, flag: str) -> None:
    parent = Path(path).resolve().parent
    if not parent.is_dir():
        raise ValueError(f"{flag} {path}: the folder {parent} does not exist")


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dgg-drake",
        description="Language-driven motion planning for a 7-DOF Fetch arm, in Drake.",
        epilog="run `dgg-drake COMMAND --help` for each command's options and an example",
    )
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    _add_simulate(subparsers)
    _add_plan(subparsers)
    _add_ground(subparsers)
    _add_train(subparsers)
    _add_evaluate(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = make_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return args.run(args)
    except (ValueError, KeyError, FileNotFoundError, RuntimeError) as error:
        if args.verbose:
            traceback.print_exc()
        message = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        print(f"dgg-drake {args.command}: error: {message}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
