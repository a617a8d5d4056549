"""What the robot understood and what became of it, in words a person reads.

One place for the wording that the terminal (`dgg-drake simulate`), the HTML replay and the live
prompt (`dgg-drake live`) show, so the three never tell the same event differently:

    understood_as(result)  -> "place the cube on the table, away from the laptop"
    question(result)       -> "which one do you mean: the red near or the red far?" (or None)
    outcome(event)         -> "planned in 53 ms" / "refused: ..." / "ambiguous: ..." / "plan failed: ..."

`result` is a dgg_drake.grounding.dgg.GroundingResult (or its `to_dict()`); `event` is one entry of
a run's report (dgg_drake.simulation.event_reports). Scene objects are named by their scenario
names with underscores read as spaces ("blue_block" -> "the blue block").
"""

from __future__ import annotations

from collections.abc import Mapping

_RELATION_WORDS = {
    "on": "on",
    "in": "in",
    "above": "above",
    "under": "under",
    "near": "near",
    "next_to": "next to",
    "left_of": "left of",
    "right_of": "right of",
    "in_front_of": "in front of",
    "behind": "behind",
    "between": "between",
    "away_from": "away from",
    "toward": "toward",
    "at": "at",
}
_DIRECTION_WORDS = {
    "left": "left",
    "right": "right",
    "forward": "forward",
    "back": "back",
    "up": "up",
    "down": "down",
    "toward_speaker": "toward you",
    "away_from_speaker": "away from you",
    "toward_robot": "toward me",
    "away_from_robot": "away from me",
}
_SIDED = ("left", "right", "left_of", "right_of", "in_front_of", "behind")
_ORIENTATION_WORDS = {"upright": "upright", "sideways": "on its side", "upside_down": "upside down"}
_SPEED_WORDS = {"slow": "slowly", "fast": "fast"}


def _get(item, key, default=None):
    """A field of a GroundingResult/ClauseResult or of its to_dict()."""
    if isinstance(item, Mapping):
        return item.get(key, default)
    return getattr(item, key, default)


def object_words(name: str | None) -> str:
    """'blue_block' -> 'the blue block'; 'robot' -> 'me'; 'speaker' -> 'you'."""
    if name is None:
        return "it"
    if name == "robot":
        return "me"
    if name == "speaker":
        return "you"
    return "the " + name.replace("_", " ")


def _perspective(clause, word: str | None) -> str:
    """' (your left)' when a sided word is meant from the speaker's side; '' otherwise."""
    if word in _SIDED and _get(clause, "perspective") == "speaker":
        side = {"left_of": "left", "right_of": "right", "in_front_of": "front", "behind": "back"}.get(word, word)
        return f" (your {side})"
    return ""


def _where(clause) -> str:
    """' on the table', ' 20 cm left of the red block', ' there', or ''."""
    relation, reference = _get(clause, "relation"), _get(clause, "reference")
    if relation == "there":
        return " there"
    if relation is None and reference is None:
        return ""
    words = _RELATION_WORDS.get(relation or "on", (relation or "").replace("_", " "))
    distance = _get(clause, "distance_m")
    amount = f"{100 * distance:.0f} cm " if distance else ""
    return f" {amount}{words} {object_words(reference)}{_perspective(clause, relation)}"


def _manner(clause) -> str:
    """' slowly (near the person)' and the like, for a clause's speed."""
    speed = _get(clause, "speed")
    if not speed:
        return ""
    zone = _get(clause, "speed_zone")
    return f" {_SPEED_WORDS.get(speed, speed)}" + (f" near {object_words(zone)}" if zone else "")


def clause_words(clause) -> str:
    """One clause in words: 'pick up the red block', "don't put the cube on the laptop", ..."""
    command = _get(clause, "command")
    negated = bool(_get(clause, "negated"))
    obj = object_words(_get(clause, "object"))
    if command == "pick_up":
        words = f"pick up {obj}"
    elif command == "place":
        words = f"put {obj}{_where(clause) or ' down'}"
    elif command == "move":
        direction = _get(clause, "direction")
        if direction:
            distance = _get(clause, "distance_m")
            amount = (
                f" {100 * distance:.0f} cm"
                if distance
                else ({"little": " a little", "lot": " a lot"}.get(_get(clause, "amount"), ""))
            )
            words = f"move{amount} {_DIRECTION_WORDS.get(direction, direction)}{_perspective(clause, direction)}"
        elif _get(clause, "speed") and _get(clause, "speed_zone"):
            words = "move"
        else:
            words = f"move{_where(clause)}" if _where(clause) else "move"
    elif command == "keep":
        orientation = _get(clause, "orientation")
        words = f"keep {obj} {_ORIENTATION_WORDS.get(orientation, orientation or 'as it is')}"
    elif command == "stop":
        words = "stop"
    elif command == "release":
        words = f"let go of {obj}"
    else:
        words = (command or "do something").replace("_", " ")
    if command != "keep" and _get(clause, "orientation"):
        words += f", keeping it {_ORIENTATION_WORDS.get(_get(clause, 'orientation'), _get(clause, 'orientation'))}"
    words += _manner(clause)
    return ("don't " + words) if negated else words


def understood_as(result) -> str:
    """The whole command in words, clause by clause.

    A negated place folds into the place before it ("put the can on the table, but don't put it
    on the book" reads "put the can on the table, away from the book"). A command that was not
    understood reads "not understood" (its best guesses are in `result`'s fields).
    """
    if result is None:
        return "not grounded"
    if not _get(result, "understood"):
        return "not understood"
    parts: list[str] = []
    previous = None
    for clause in _get(result, "clauses", ()) or ():
        negated_place = _get(clause, "command") == "place" and _get(clause, "negated")
        if (
            negated_place
            and previous is not None
            and _get(previous, "command") == "place"
            and not _get(previous, "negated")
            and _get(clause, "reference")
        ):
            parts[-1] += f", away from {object_words(_get(clause, 'reference'))}"
        else:
            parts.append(clause_words(clause))
        previous = clause
    return "; then ".join(parts) if parts else "nothing to do"


def question(result) -> str | None:
    """The question to ask when the object meant is ambiguous, else None."""
    if result is None or not _get(result, "ambiguous"):
        return None
    if _get(result, "question"):  # the grounder's own question, by where the objects are
        return _get(result, "question")
    chosen = _get(result, "object")
    others = []
    for alternative in _get(result, "alternatives", ()) or ():
        name = alternative["object"] if isinstance(alternative, Mapping) else alternative[0]
        if name != chosen and name not in others:
            others.append(name)
    if chosen is None or not others:
        return "which one do you mean?"
    return f"do you mean {object_words(chosen)} or {object_words(others[0])}?"


def outcome(event: Mapping) -> str:
    """What became of one language event of a run's report, in a few words.

    Reads the event's `understood`, `reason`, `question`, `mapped` (what the mapper did: applied or
    why not), `applied`, `planning_ms`, `plan_success` and `plan_message`.
    """
    if event.get("understood") is None:
        return "not grounded (the run ended first)"
    if not event["understood"]:
        reason = event.get("reason") or "the words do not fit this scene"
        return f"not understood: {reason}; the motion goes on as it was"
    if event.get("question"):
        prefix = f"ambiguous: {event['question']} "
    else:
        prefix = ""
    if event.get("applied") is False:
        why = event.get("mapped") or "cannot be carried out"
        if why.startswith("ambiguous:"):  # the mapper does not act on an ambiguous command
            return why
        if why.startswith("not understood"):  # grounded, but it maps to nothing the robot can do
            why = "nothing the robot can do with it" + why.removeprefix("not understood")
        return prefix + f"refused: {why.removeprefix('cannot do that: ')}"
    if event.get("plan_success") is False:
        return prefix + f"plan failed: {plan_failure(event.get('plan_message'))}"
    if event.get("planning_ms") is not None:
        done = f"planned in {event['planning_ms']:.0f} ms"
        mapped = event.get("mapped")
        return prefix + (f"{mapped}; {done}" if mapped else done)
    return prefix + (event.get("mapped") or "nothing to plan")


def plan_failure(message: str | None) -> str:
    """The first reason of a failed plan's message, without "kept the previous trajectory"."""
    if not message:
        return "no usable trajectory"
    reasons = message.removeprefix("kept the previous trajectory: ")
    return reasons.split("; ")[0]


def check_status(check: Mapping) -> str:
    """'passed', 'FAILED' or 'not tested' (a check with `tested: false` was not exercised)."""
    if check.get("tested") is False:
        return "not tested"
    return "passed" if check.get("ok") else "FAILED"


def _detail(value) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.3g}"
    if isinstance(value, Mapping):
        return ", ".join(f"{k} {_detail(v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_detail(v) for v in value) + "]"
    return "none" if value is None else str(value)


def check_details(check: Mapping) -> str:
    """A check's numbers in a few words: 'closest_m laptop 0.0701'."""
    return "; ".join(f"{k} {_detail(v)}" for k, v in check.items() if k not in ("ok", "tested"))


def event_line(event: Mapping) -> str:
    """One line per language event: time, what was said, understood as, outcome, reaction."""
    understood = event.get("understood_as") or ("not understood" if event.get("understood") is False else "-")
    reaction = event.get("reaction_s")
    tail = f" (reacted in {reaction:.2f} s)" if isinstance(reaction, (int, float)) else ""
    return f'{event["time"]:6.2f} s  "{event["text"]}"  ->  {understood}  ->  {outcome(event)}{tail}'


def story_lines(report: Mapping) -> list[str]:
    """The terminal's story of a run: a header, one line per event, the plans that failed outside
    any event, and a table of the checks with a verdict."""
    lines = [f"{report['scenario']}: {len(report['events'])} command(s), {report['sim_time_s']:.1f} s simulated"]
    for event in report["events"]:
        lines.append(event_line(event))
    caused = {e.get("plan_sequence") for e in report["events"]}
    told = {plan_failure(e.get("plan_message")) for e in report["events"] if e.get("plan_success") is False}
    for plan in report.get("plans", ()):
        reason = plan_failure(plan["message"])
        if not plan["success"] and plan["sequence"] not in caused and reason not in told:
            told.add(reason)
            lines.append(f"{plan['time']:6.2f} s  (a replan of the task)  ->  plan failed: {reason}")
    checks = report.get("checks", {})
    if not checks:
        lines.append("no checks: the scenario's `expect` is empty")
        return lines
    width = max(len("check"), *(len(name) for name in checks))
    lines.append(f"{'check':<{width}}  {'result':<10}  details")
    for name, check in checks.items():
        lines.append(f"{name:<{width}}  {check_status(check):<10}  {check_details(check)}")
    lines.append(verdict(checks))
    return lines


def verdict(checks: Mapping) -> str:
    """'all 4 checks passed' or '1 of 4 checks FAILED, 1 not tested: place, speed_limit'."""
    statuses = {name: check_status(c) for name, c in checks.items()}
    failed = [n for n, s in statuses.items() if s == "FAILED"]
    untested = [n for n, s in statuses.items() if s == "not tested"]
    if not checks:
        return "nothing was checked"
    if not failed and not untested:
        return f"all {len(checks)} checks passed"
    parts = []
    if failed:
        parts.append(f"{len(failed)} of {len(checks)} checks FAILED ({', '.join(failed)})")
    if untested:
        parts.append(f"{len(untested)} not tested ({', '.join(untested)})")
    return "; ".join(parts)


def checks_hold(checks: Mapping) -> bool:
    """True when there is at least one check and every check was tested and passed."""
    return bool(checks) and all(check_status(c) == "passed" for c in checks.values())
