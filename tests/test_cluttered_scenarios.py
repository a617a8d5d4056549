"""The cluttered scenarios (8-20 similar blocks in few colours) run end to end to success.

On each table colour alone never picks out the target: the command needs a relative clause, an
ordinal counted in the speaker's frame, or a negated relation, and the wrong reading of it would
pick another block of the same colour.
"""

import pytest

from dgg_drake import paths
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario

CLUTTERED = {
    "pick_blue_next_to_plate_in_clutter": "blue_3",
    "pick_second_green_from_my_right": "green_2",
    "pick_red_not_near_cup_in_clutter": "red_2",
}


@pytest.mark.parametrize("name, target", sorted(CLUTTERED.items()))
def test_a_cluttered_scenario_picks_the_block_the_words_single_out(name, target):
    scenario = LoadScenario(filename=paths.SCENARIOS_DIR / f"{name}.yaml")
    colour = target.split("_")[0]
    same_colour = [o.name for o in scenario.objects if o.color == colour]
    assert len(same_colour) >= 3, "colour alone must not identify the target"
    assert len(scenario.objects) - 1 >= 8, "a cluttered table has at least 8 objects"
    report = RunScenario(scenario).report
    failed = {k: v for k, v in report["checks"].items() if not v["ok"]}
    assert report["success"], f"{name}: failed checks {failed}; events {report['events']}"
    assert report["collisions"] == 0
    event = report["events"][0]
    assert event["understood"] and event["command"] == "pick_up" and event["object"] == target, event
    assert report["holding"] == target
