"""What a Dask worker runs: one episode end to end, or the grounding of a batch of episodes.

Workers get seeds and indices, never pydrake objects (docs/design.md, "Lessons from Drake": Dask works here with
Drake in the workers when only plain data crosses processes). Each task regenerates its episode from
(seed, index), so a result depends on nothing but those numbers. The grounding model is loaded
once per worker process (`_grounder`) and reused by every episode it runs.

Every function returns plain rows (dicts of str/int/float/bool/None) for episodes.parquet.
"""

from __future__ import annotations

import json
import os
import socket
import time
import traceback

from dgg_drake.benchmark.episodes import CommandTruth, Episode, generate_episode
from dgg_drake.benchmark.tabletop import start_gripper_poses

CHECK_NAMES = ("pick", "place", "reach", "avoid", "upright", "speed_limit", "collision_free",
               "complete_before_end")  # fmt: skip
"""Every `expect` check metrics.evaluate_expectations can report; each is a column `check_<name>`."""
DISTANCE_TOLERANCE = 0.005  # a said distance is grounded right within this [m]

_GROUNDER = None


EPISODE_PLANNING_LATENCY = 0.3
"""Every plan of an episode takes effect this long after its request [s] (`--planning-latency`):
an episode's result must not depend on how loaded its worker is, so the same seed gives the same
rows whatever the number of workers. The planning time itself is still measured and reported."""


def _grounder():
    """The shipped grounding model, loaded once per process."""
    global _GROUNDER
    if _GROUNDER is None:
        from dgg_drake.grounding.dgg import Grounder  # noqa: PLC0415 -- heavy; only in workers

        _GROUNDER = Grounder.load()
    return _GROUNDER


# --- the ground truth --------------------------------------------------------------------------


def grounding_mismatch(truth: CommandTruth, result) -> str | None:
    """Why `result` (a GroundingResult) is not what `truth` means, or None when it is.

    The intended clause is the first clause with the truth's command and negation; its object,
    reference, relation, direction and distance are compared where the truth gives them, and a
    speed or orientation said anywhere in the command must be the truth's (none when it says none).
    """
    if not result.understood:
        return f"not understood ({result.reason})"
    clauses = [c for c in result.clauses if c.command == truth.command and c.negated == truth.negated]
    if not clauses:
        said = ", ".join(("not " if c.negated else "") + str(c.command) for c in result.clauses)
        return f"command {'not ' if truth.negated else ''}{truth.command} expected, got {said}"
    clause = clauses[0]
    if truth.objects and clause.object not in truth.objects:
        return f"object {clause.object} instead of {'/'.join(truth.objects)}"
    if truth.reference is not None and clause.reference != truth.reference:
        return f"reference {clause.reference} instead of {truth.reference}"
    if truth.relation is not None and clause.relation != truth.relation:
        return f"relation {clause.relation} instead of {truth.relation}"
    if truth.direction is not None and clause.direction != truth.direction:
        return f"direction {clause.direction} instead of {truth.direction}"
    if truth.command in ("move", "place") and (
        (truth.distance_m is None) != (clause.distance_m is None)
        or (truth.distance_m is not None and abs(clause.distance_m - truth.distance_m) > DISTANCE_TOLERANCE)
    ):
        return f"distance {clause.distance_m} m instead of {truth.distance_m} m"
    speeds = {c.speed for c in result.clauses if c.speed is not None}
    if speeds != ({truth.speed} if truth.speed else set()):
        return f"speed {sorted(speeds) or None} instead of {truth.speed}"
    orientations = {c.orientation for c in result.clauses if c.orientation is not None}
    if orientations != ({truth.orientation} if truth.orientation else set()):
        return f"orientation {sorted(orientations) or None} instead of {truth.orientation}"
    return None


def _grounding_columns(episode: Episode, results) -> dict:
    """The grounding columns of a row: per command whether it was grounded right, and why not."""
    mismatches = []
    for truth, result in zip(episode.commands, results):
        mismatches.append("never grounded" if result is None else grounding_mismatch(truth, result))
    wrong = [(t, m) for t, m in zip(episode.commands, mismatches) if m is not None]
    return {
        "grounding_correct": not wrong,
        "commands_grounded_right": len(episode.commands) - len(wrong),
        "grounding_error": "; ".join(f"{t.kind} {t.text!r}: {m}" for t, m in wrong) or None,
        "grounding_error_kind": wrong[0][0].kind if wrong else None,
        "grounding_error_field": _mismatch_field(wrong[0][1]) if wrong else None,
        "dgg_ms_max": max((r.dgg_ms for r in results if r is not None), default=None),
    }


def _mismatch_field(mismatch: str) -> str:
    """What a mismatch is about: "object", "distance", "command", "not understood", ..."""
    return "not understood" if mismatch.startswith("not understood") else mismatch.split(" ")[0]


def episode_columns(episode: Episode) -> dict:
    """The columns that describe an episode (its seed, scene and commands)."""
    return {
        "seed": episode.seed,
        "index": episode.index,
        "name": episode.name,
        "kind": episode.kind,
        "clutter": episode.clutter,
        "start": episode.start,
        "n_objects": episode.n_objects,
        "all_reachable": episode.all_reachable,
        "table_depth_m": episode.table_size[0],
        "table_width_m": episode.table_size[1],
        "table_height_m": episode.table_size[2],
        "table_yaw_deg": episode.table_yaw_deg,
        "n_commands": len(episode.commands),
        "command_kinds": ",".join(c.kind for c in episode.commands),
        "commands": json.dumps([{"time": c.time, "text": c.text, "kind": c.kind} for c in episode.commands]),
    }


def _worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


# --- grounding only ----------------------------------------------------------------------------


def _initial_world(episode: Episode):
    from dgg_drake.world import World  # noqa: PLC0415

    return World.from_scenario(episode.scenario, X_WG=start_gripper_poses()[episode.arm_pose])


def ground_episodes(
    seed: int,
    indices: list[int],
    max_duration: float | None = None,
    kinds: tuple[str, ...] | None = None,
) -> list[dict]:
    """Grounds every command of the episodes `indices` of run `seed`, without simulating.

    Each episode's commands are grounded in order, as one conversation, in its initial world (the
    commands come while the robot still holds what it held at the start): each gets the previous
    result as context ("that one", "there").
    """
    grounder = _grounder()
    rows = []
    for index in indices:
        started = time.perf_counter()
        row = {"error": None}
        try:
            episode = generate_episode(seed, index, max_duration, kinds)
            row.update(episode_columns(episode))
            world = _initial_world(episode)
            results, previous = [], None
            for truth in episode.commands:
                previous = grounder.ground(truth.text, world, previous=previous)
                results.append(previous)
            row.update(_grounding_columns(episode, results))
            row["success"] = row["grounding_correct"]
            if not row["grounding_correct"]:
                row["failure_yaml"] = episode.scenario_yaml
        except Exception as error:  # noqa: BLE001 -- one bad episode is a recorded error, not a crash
            row.update(seed=seed, index=index, error=error_text(error))
        row["wall_time_s"] = time.perf_counter() - started
        row["worker"] = _worker_name()
        rows.append(row)
    return rows


# --- end to end ---------------------------------------------------------------------------------


def run_episode(seed: int, index: int, max_duration: float | None = None, kinds: tuple[str, ...] | None = None) -> dict:
    """Simulates episode `index` of run `seed` end to end and returns its row.

    The row has the episode's columns, the grounding columns (from what the simulated grounding
    system produced), `success`, one `check_<name>` per check (None if the episode does not
    check it), collisions, min_clearance_m, plan numbers, sim and wall time, and `error` (None, or
    the exception's one-line text). A failed episode's row carries its scenario in `failure_yaml`.
    """
    started = time.perf_counter()
    row: dict = {"seed": seed, "index": index, "error": None}
    try:
        from dgg_drake.simulation import RunScenario  # noqa: PLC0415 -- heavy; only in workers

        episode = generate_episode(seed, index, max_duration, kinds)
        row.update(episode_columns(episode))
        run = RunScenario(episode.scenario, grounder=_grounder(), planning_latency=EPISODE_PLANNING_LATENCY)
        report = run.report
        by_sequence = {m.sequence: m.result for _, m in run.simulation.pipeline_log().groundings}
        results = [by_sequence.get(i + 1) for i in range(len(episode.commands))]
        row.update(_grounding_columns(episode, results))
        row.update(_report_columns(report))
        row["questions_asked"] = _questions_asked(episode, report)
        if not row["success"]:
            row["failure_yaml"] = episode.scenario_yaml
    except Exception as error:  # noqa: BLE001 -- recorded, the run goes on
        row["error"] = error_text(error)
        row["success"] = False
    row["wall_time_s"] = time.perf_counter() - started
    row["worker"] = _worker_name()
    return row


def _questions_asked(episode: Episode, report: dict) -> str | None:
    """The kinds of the commands the robot answered with a question (found them ambiguous) instead of
    acting, comma-separated, or None."""
    from dgg_drake.simulation import OUTCOME_AMBIGUOUS  # noqa: PLC0415 -- heavy; only in workers

    asked = [episode.commands[e["index"]].kind for e in report["events"] if e["outcome"] == OUTCOME_AMBIGUOUS]
    return ",".join(asked) or None


def _report_columns(report: dict) -> dict:
    checks = report["checks"]
    plans = report["plans"]
    planning = [p["planning_ms"] for p in plans if p.get("planning_ms") is not None]
    reactions = [e["reaction_s"] for e in report["events"] if e.get("reaction_s") is not None]
    failed = [name for name in CHECK_NAMES if name in checks and not checks[name]["ok"]]
    return {
        "success": bool(report["success"]),
        **{f"check_{name}": (bool(checks[name]["ok"]) if name in checks else None) for name in CHECK_NAMES},
        "failed_checks": ",".join(failed) or None,
        "collisions": int(report["collisions"]),
        "min_clearance_m": report["min_clearance_m"],
        "n_plans": len(plans),
        "plans_failed": sum(not p["success"] for p in plans),
        "planning_ms_max": max(planning, default=None),
        "planning_ms_total": sum(planning) if planning else None,
        "reaction_s_max": max(reactions, default=None),
        "duration_s": report["duration_s"],
        "sim_time_s": report["sim_time_s"],
        "sim_wall_time_s": report["wall_time_s"],
        "real_time_factor": report["real_time_factor"],
    }


def error_text(error: BaseException) -> str:
    where = traceback.extract_tb(error.__traceback__)[-1] if error.__traceback__ else None
    place = f" (at {os.path.basename(where.filename)}:{where.lineno})" if where else ""
    text = " ".join(str(error).split()) or type(error).__name__
    return f"{type(error).__name__}: {text}{place}"[:500]
