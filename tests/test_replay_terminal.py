"""The terminal tells the story: one line per event, the checks, and --check / --quiet."""

import contextlib
import io
import json

import pytest

from dgg_drake import cli, narration, paths
from dgg_drake.grounding.commands import ground_conversation, scenario_world
from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load(paths.DEFAULT_GROUNDING_MODEL_DIR)


def run_cli(argv):
    """cli.main's exit status, stdout and stderr (the exit-0 run is tests/test_replay_readme.py)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(argv)
    return status, out.getvalue(), err.getvalue()


def test_a_negated_place_reads_as_away_from_its_landmark(grounder):
    world = scenario_world(paths.SCENARIOS_DIR / "move_can_dont_put_on_book.yaml")
    [result] = ground_conversation(grounder, world, ["move the can on the table, but don't put it on the book"])
    assert narration.understood_as(result) == "put the can on the table, away from the book"
    # The same words from the result's JSON form (what `ground` prints and the report keeps).
    assert narration.understood_as(result.to_dict()) == "put the can on the table, away from the book"


def test_moves_sides_and_manners_read_as_a_person_says_them(grounder):
    world = scenario_world(paths.SCENARIOS_DIR / "put_cube_slowly_near_person.yaml")
    texts = ["put the cube on the table and move slowly when you get close to the person"]
    [result] = ground_conversation(grounder, world, texts)
    assert narration.understood_as(result) == "put the cube on the table; then move slowly near the person"
    world = scenario_world(paths.SCENARIOS_DIR / "put_block_20cm_left_of_red.yaml")
    [result] = ground_conversation(grounder, world, ["put it 20 cm to the left of the red block"])
    assert narration.understood_as(result) == "put the blue block 20 cm left of the red block"
    assert narration.clause_words({"command": "move", "direction": "left", "perspective": "speaker"}) == (
        "move left (your left)"
    )


def test_an_ambiguous_object_asks_which_one():
    result = {
        "understood": True,
        "ambiguous": True,
        "object": "red_near",
        "alternatives": [{"object": "red_far", "probability": 0.4}],
    }
    assert narration.question(result) == "do you mean the red near or the red far?"
    assert narration.question(dict(result, ambiguous=False)) is None


def test_each_outcome_says_what_became_of_the_command():
    planned = {
        "understood": True,
        "applied": True,
        "mapped": "picking up cube",
        "planning_ms": 53.4,
        "plan_success": True,
    }
    assert narration.outcome(planned) == "picking up cube; planned in 53 ms"
    failed = dict(
        planned,
        plan_success=False,
        plan_message=("kept the previous trajectory: target [1.3, 0.75, 0.77] is out of reach; collision at t=1 s"),
    )
    assert narration.outcome(failed) == "plan failed: target [1.3, 0.75, 0.77] is out of reach"
    refused = {"understood": True, "applied": False, "mapped": "cannot do that: cannot pick up 'table'"}
    assert narration.outcome(refused) == "refused: cannot pick up 'table'"
    assert narration.outcome({"understood": False, "reason": "unknown word 'zorp'"}).startswith(
        "not understood: unknown word 'zorp'"
    )
    asked = dict(planned, question="do you mean the red near or the red far?")
    assert narration.outcome(asked).startswith("ambiguous: do you mean the red near or the red far? picking")


def test_a_check_that_was_not_tested_does_not_hold():
    passed = {"ok": True}
    assert narration.checks_hold({"place": passed})
    assert not narration.checks_hold({"place": passed, "avoid": {"ok": True, "tested": False}})
    assert not narration.checks_hold({"place": {"ok": False}})
    assert not narration.checks_hold({})  # nothing checked is not a pass
    assert narration.check_status({"ok": True, "tested": False}) == "not tested"


def test_check_exits_1_when_a_check_fails_and_quiet_prints_nothing(tmp_path):
    # Half a second in, the cube is still in the hand: the place check fails.
    status, out, err = run_cli(
        ["simulate", "--duration", "0.5", "--quiet", "--check", "--report", str(tmp_path / "r.json")]
    )
    assert (status, out, err) == (1, "", "")
    status, out, err = run_cli(
        ["simulate", "--duration", "0.5", "--report", str(tmp_path / "r.json"), "--planning-latency", "0.3"]
    )
    checks = json.loads((tmp_path / "r.json").read_text())["checks"]
    failed = [name for name, check in checks.items() if not check["ok"]]
    assert status == 0 and "place" in failed
    assert next(line for line in out.splitlines() if line.startswith("place ")).split()[1] == "FAILED"
    assert out.splitlines()[-1].startswith(f"{len(failed)} of {len(checks)} checks FAILED ({', '.join(failed)})")
    status, _, err = run_cli(["simulate", "--duration", "0.5", "--quiet", "--check", str(tmp_path / "none.yaml")])
    assert status == 2 and "scenario file not found" in err  # --quiet keeps the errors
