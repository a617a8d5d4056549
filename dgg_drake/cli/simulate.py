"""`dgg-drake simulate` and `dgg-drake live`: run a scenario, write its report and replay, tell its
story; or talk to the robot while it runs."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from dgg_drake import paths
from dgg_drake.cli.arguments import _non_negative_float, _seconds, _subparser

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
The scene's objects are bodies of the plant (grasps are weld constraints, a released object falls,
a bumped one moves); --kinematic simulates them kinematically instead, as before.
The report is JSON: scenario, success, events, collisions, min_clearance_m, final_ee_position,
sim_time_s, wall_time_s, and with physics objects, disturbed and grasps. The replay is one
self-contained HTML file (no network needed): open it in a browser and press play in the Animation
controls.
"""


def _add_planning_latency(parser) -> None:
    """--planning-latency SECONDS, which simulate and live share."""
    parser.add_argument(
        "--planning-latency",
        type=_non_negative_float,
        metavar="SECONDS",
        help="each plan takes effect this long after its request (reproducible runs); "
        "default: the plan's measured wall time",
    )


def _add_scenario_layers(parser) -> None:
    """--scenario-name and --scenario-text, which simulate and live share (LoadScenario's layers)."""
    parser.add_argument(
        "--scenario-name", metavar="NAME", help="the file holds several scenarios by name: run this one"
    )
    parser.add_argument(
        "--scenario-text",
        metavar="YAML",
        help='a YAML mapping laid over the scenario, e.g. "{duration: 5, robot: {torso_lift: 0.3}}"',
    )


def _load_scenario(args):
    from dgg_drake.scenario import LoadScenario

    return LoadScenario(filename=args.scenario, scenario_name=args.scenario_name, scenario_text=args.scenario_text)


def _add_simulate(subparsers) -> None:
    parser = _subparser(
        subparsers,
        "simulate",
        "simulate a scenario file and write its report and replay",
        "Simulate a scenario in Drake: the Fetch, the scene and the timed language events.",
        EPILOG_SIMULATE,
    )
    parser.add_argument(
        "scenario",
        nargs="?",
        default=str(paths.DEFAULT_SCENARIO),
        help="scenario YAML file (default: %(default)s)",
    )
    parser.add_argument("--report", metavar="FILE", help="write the JSON report here (default: print it)")
    parser.add_argument("--html", metavar="FILE", help="write a self-contained HTML replay here")
    parser.add_argument("--plots", metavar="DIR", help="write PNG plots of the run into this folder")
    parser.add_argument(
        "--duration",
        type=_seconds,
        metavar="SECONDS",
        help="simulate this long instead of the scenario's duration",
    )
    _add_planning_latency(parser)
    _add_scenario_layers(parser)
    modes = parser.add_mutually_exclusive_group()
    modes.add_argument(
        "--physics",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="the objects are bodies of the plant and grasps weld constraints (the default; "
        "--no-physics is --kinematic)",
    )
    modes.add_argument(
        "--kinematic",
        dest="physics",
        action="store_false",
        help="kinematic objects instead: a held object follows the hand, a released one is set upright on "
        "the support below it, and nothing the arm touches moves",
    )
    _add_story_options(parser)
    parser.set_defaults(run=_run_simulate)


def _add_story_options(parser) -> None:
    """simulate's terminal output: --check, --quiet, --meshcat."""
    parser.add_argument(
        "--check", action="store_true", help="exit with status 1 when any check failed or was not tested"
    )
    parser.add_argument("--quiet", action="store_true", help="print nothing but errors")
    parser.add_argument(
        "--meshcat",
        action="store_true",
        help="watch it live: serve a Meshcat, print its URL, simulate at real-time rate",
    )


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
    from dgg_drake.scenario import check_duration
    from dgg_drake.simulation import RunScenario

    outputs = [(args.report, "--report"), (args.html, "--html")]
    for path, flag in outputs:
        if path is not None:  # an empty name is refused, not taken for "no output"
            check_output_file(path, flag, inputs=[args.scenario])
    if args.report and args.html and Path(args.report).resolve() == Path(args.html).resolve():
        raise ValueError(f"--report and --html name the same file {args.report}")
    if args.plots is not None:
        check_output_dir(args.plots, "--plots", inputs=[args.scenario])
    if args.duration is not None:
        check_duration(args.duration, "--duration")
    scenario = _load_scenario(args)
    meshcat = _live_meshcat(args)
    with StagedOutputs() as staged:  # nothing is replaced unless every output was written
        html = staged.file(args.html) if args.html else None
        run = RunScenario(
            scenario,
            html=html,
            duration=args.duration,
            planning_latency=args.planning_latency,
            meshcat=meshcat,
            realtime=meshcat is not None,
            physics=args.physics,
        )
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
        subparsers,
        "live",
        "talk to the robot while it works (a live Meshcat and a prompt)",
        "Simulate a scenario in real time and say commands to the robot as it works.",
        EPILOG_LIVE,
    )
    parser.add_argument(
        "scenario", nargs="?", default=str(paths.DEFAULT_SCENARIO), help="scenario YAML file (default: %(default)s)"
    )
    parser.add_argument("--record", metavar="FILE.html", help="write a replay of the whole conversation here")
    parser.add_argument("--report", metavar="FILE", help="write the run's JSON report here")
    parser.add_argument(
        "--duration", type=_seconds, metavar="SECONDS", help="run this long instead of the scenario's duration"
    )
    parser.add_argument(
        "--rate",
        type=float,
        default=1.0,
        metavar="R",
        help="target real-time rate (default: %(default)s; 0: as fast as possible)",
    )
    parser.add_argument("--no-meshcat", action="store_true", help="no live Meshcat (e.g. in a test)")
    _add_planning_latency(parser)
    _add_scenario_layers(parser)
    parser.set_defaults(run=_run_live)


def _run_live(args) -> int:
    from dgg_drake.live import LiveSession, run_conversation
    from dgg_drake.output_files import StagedOutputs, check_output_file
    from dgg_drake.scenario import check_duration

    if not args.rate >= 0:
        raise ValueError(f"--rate must be >= 0, got {args.rate}")
    for path, flag in ((args.record, "--record"), (args.report, "--report")):
        if path is not None:  # an empty name is refused, not taken for "no output"
            check_output_file(path, flag, inputs=[args.scenario])
    scenario = _load_scenario(args)
    if args.duration is not None:
        scenario.duration = check_duration(args.duration, "--duration")
    meshcat = None
    if not args.no_meshcat or args.record:
        from pydrake.geometry import Meshcat

        meshcat = Meshcat()
        if not args.no_meshcat:
            print(f"Meshcat is live at {meshcat.web_url()} (open it in a browser)", flush=True)
    session = LiveSession(
        scenario, meshcat, rate=args.rate, record=bool(args.record), planning_latency=args.planning_latency
    )
    report = run_conversation(session, sys.stdin, lambda line: print(line, flush=True), prompt=sys.stdin.isatty())
    from dgg_drake import narration

    for line in narration.story_lines(report)[len(report["events"]) + 1 :]:
        print(line)  # the checks
    with StagedOutputs() as staged:  # both outputs are replaced, or neither
        if args.record:
            session.write_replay(staged.file(args.record), report)
        if args.report:
            staged.file(args.report).write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    for path in (args.record, args.report):
        if path:
            print(f"wrote {path}", file=sys.stderr)
    return 0
