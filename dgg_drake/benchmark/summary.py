"""The benchmark's summary: success with Wilson 95% intervals, broken down by episode kind, command
kind, clutter and start; latency percentiles; the failure modes ranked. Pure functions of rows."""

from __future__ import annotations

import math
from collections import Counter

import numpy as np

Z_95 = 1.959963984540054  # the standard normal's 97.5% quantile
LATENCY_COLUMNS = {
    "dgg_ms_max": "grounding, slowest command of an episode [ms]",
    "planning_ms_max": "planning, slowest plan of an episode [ms]",
    "reaction_s_max": "reaction, slowest of an episode [s]",
    "wall_time_s": "wall time per episode [s]",
}
PERCENTILES = (50, 90, 99)


def wilson_interval(successes: int, n: int, z: float = Z_95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (E. B. Wilson, JASA 22, 1927); (0, 1)
    when n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    denominator = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)


def _rate(rows: list[dict]) -> dict:
    n = len(rows)
    k = sum(bool(r.get("success")) for r in rows)
    low, high = wilson_interval(k, n)
    return {"n": n, "successes": k, "rate": k / n if n else None, "ci95": [low, high]}


def failure_mode(row: dict) -> str | None:
    """Why an episode failed, as a short label that groups alike failures (None if it succeeded)."""
    if row.get("error"):
        return "error: " + row["error"].split(":")[0]
    if row.get("success"):
        return None
    if row.get("grounding_correct") is False:
        return f"grounding wrong: {row.get('grounding_error_kind')} ({row.get('grounding_error_field')})"
    if row.get("collisions"):
        return "collision"
    if row.get("questions_asked"):  # grounded right, but found ambiguous: nothing was done
        return f"asked a question instead of acting: {row['questions_asked'].split(',')[0]}"
    if row.get("failed_checks"):
        after = ", after a failed plan" if row.get("plans_failed") else ""
        return f"{row['failed_checks']} check failed{after}"
    return "failed (no check named)"


def summarise(rows: list[dict], spec: dict) -> dict:
    """The summary of a run's rows (JSON-ready)."""
    finished = [r for r in rows if not r.get("error")]
    summary = {
        "run": spec,
        "episodes_in_run": len(rows),
        "errors": len(rows) - len(finished),
        "success": _rate(rows),
        "grounding": _grounding(rows),
        "by_kind": _by(rows, "kind"),
        "by_command_kind": _by_command_kind(rows),
        "by_clutter": _by(rows, "clutter"),
        "by_start": _by(rows, "start"),
        "by_objects": _by(rows, "n_objects_band"),
        "collisions": int(sum(r.get("collisions") or 0 for r in rows)),
        "episodes_with_collisions": sum(bool(r.get("collisions")) for r in rows),
        "min_clearance_m": min(
            (r["min_clearance_m"] for r in rows if r.get("min_clearance_m") is not None),
            default=None,
        ),
        "latency": _latency(finished),
        "failure_modes": [{"mode": m, "episodes": n, "example": ex} for m, n, ex in _failure_modes(rows)],
        "sim_time_s": float(sum(r.get("sim_time_s") or 0.0 for r in rows)),
        "wall_time_s": float(sum(r.get("wall_time_s") or 0.0 for r in rows)),
    }
    return summary


def _band(n) -> str | None:
    if n is None:
        return None
    return "3-5" if n <= 5 else "6-10" if n <= 10 else "11-15" if n <= 15 else "16-20"


def _by(rows, column: str) -> dict:
    groups: dict = {}
    for r in rows:
        value = _band(r.get("n_objects")) if column == "n_objects_band" else r.get(column)
        groups.setdefault(str(value), []).append(r)
    return {key: _rate(group) for key, group in sorted(groups.items())}


def _by_command_kind(rows) -> dict:
    """Episodes that contain a command of each kind (an episode counts under each of its kinds)."""
    groups: dict = {}
    for r in rows:
        for kind in sorted(set((r.get("command_kinds") or "").split(",")) - {""}):
            groups.setdefault(kind, []).append(r)
    return {key: _rate(group) for key, group in sorted(groups.items())}


def _grounding(rows) -> dict:
    scored = [r for r in rows if r.get("grounding_correct") is not None]
    episodes_right = sum(bool(r["grounding_correct"]) for r in scored)
    commands = sum(r.get("n_commands") or 0 for r in scored)
    commands_right = sum(r.get("commands_grounded_right") or 0 for r in scored)
    return {
        "episodes": len(scored),
        "episodes_all_right": episodes_right,
        "episode_rate_ci95": list(wilson_interval(episodes_right, len(scored))),
        "commands": commands,
        "commands_right": commands_right,
        "command_rate": commands_right / commands if commands else None,
        "command_rate_ci95": list(wilson_interval(commands_right, commands)),
    }


def _latency(rows) -> dict:
    out = {}
    for column, label in LATENCY_COLUMNS.items():
        values = np.array([r[column] for r in rows if r.get(column) is not None], dtype=float)
        if values.size:
            out[column] = {
                "label": label,
                "n": int(values.size),
                "max": float(values.max()),
                **{f"p{p}": float(np.percentile(values, p)) for p in PERCENTILES},
            }
    return out


def _failure_modes(rows):
    modes = Counter()
    example = {}
    for r in rows:
        mode = r.get("failure_mode") or failure_mode(r)
        if mode is not None:
            modes[mode] += 1
            example.setdefault(mode, r.get("name") or f"index {r.get('index')}")
    return [(m, n, example[m]) for m, n in sorted(modes.items(), key=lambda kv: (-kv[1], kv[0]))]


def _percent(rate: dict) -> str:
    if not rate["n"]:
        return "n/a"
    low, high = rate["ci95"]
    return f"{100 * rate['rate']:.1f}% [{100 * low:.1f}, {100 * high:.1f}] ({rate['successes']}/{rate['n']})"


def summary_markdown(summary: dict) -> str:
    """summary.md: the summary as Markdown tables."""
    run = summary["run"]
    mode = "grounding only (no simulation)" if run["grounding_only"] else "end to end (simulated)"
    cap = f", each capped at {run['max_duration']} s" if run.get("max_duration") else ""
    lines = [
        f"# Benchmark: seed {run['seed']}, {summary['episodes_in_run']} of {run['episodes']} episodes, {mode}{cap}",
        "",
        "Success with its 95% Wilson interval (successes/episodes). "
        + (
            "In grounding-only mode an episode succeeds when every command is grounded right."
            if run["grounding_only"]
            else "An episode succeeds when every `expect` check holds."
        ),
        "",
        f"- **success: {_percent(summary['success'])}**",
        f"- errors: {summary['errors']}",
    ]
    if not run["grounding_only"]:
        clearance = summary["min_clearance_m"]
        lines += [
            f"- collisions: {summary['collisions']} (in {summary['episodes_with_collisions']} episodes)",
            f"- smallest clearance: {'n/a' if clearance is None else f'{1000 * clearance:.1f} mm'}",
        ]
    g = summary["grounding"]
    if g["episodes"]:
        low, high = g["command_rate_ci95"]
        lines.append(
            f"- commands grounded right: {100 * g['command_rate']:.1f}% [{100 * low:.1f}, "
            f"{100 * high:.1f}] ({g['commands_right']}/{g['commands']})"
        )
    lines.append(f"- simulated {summary['sim_time_s']:.0f} s in {summary['wall_time_s']:.0f} s of worker time")
    for title, key in (
        ("episode kind", "by_kind"),
        ("command kind (episodes containing it)", "by_command_kind"),
        ("clutter", "by_clutter"),
        ("start", "by_start"),
        ("objects on the table", "by_objects"),
    ):
        lines += ["", f"## By {title}", "", "| | success [95% CI] (k/n) |", "|---|---|"]
        lines += [f"| {name} | {_percent(rate)} |" for name, rate in summary[key].items()]
    if summary["latency"]:
        lines += [
            "",
            "## Latency",
            "",
            "| | p50 | p90 | p99 | max | n |",
            "|---|---|---|---|---|---|",
        ]
        for value in summary["latency"].values():
            lines.append(
                f"| {value['label']} | {value['p50']:.3g} | {value['p90']:.3g} | {value['p99']:.3g} | "
                f"{value['max']:.3g} | {value['n']} |"
            )
    lines += ["", "## Failure modes, most frequent first", ""]
    if summary["failure_modes"]:
        lines += ["| mode | episodes | example (failures/NAME.yaml) |", "|---|---|---|"]
        lines += [f"| {f['mode']} | {f['episodes']} | {f['example']} |" for f in summary["failure_modes"]]
    else:
        lines.append("none")
    return "\n".join(lines) + "\n"
