"""The paper's five scenarios run end to end, from their YAML files, to success.

Each test simulates the whole Diagram (language -> DGG -> constraint mapping -> optimiser ->
controller -> plant) and checks the numbers of the run, not only its `success` flag.
"""

import pytest

from dgg_drake import paths
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario

PLANNING_LATENCY = 0.3
"""Each plan takes effect this long after its request [s] (fixed, so that runs are reproducible)."""


def run(name):
    report = RunScenario(
        LoadScenario(filename=paths.SCENARIOS_DIR / f"{name}.yaml"), planning_latency=PLANNING_LATENCY
    ).report
    failed = {k: v for k, v in report["checks"].items() if not v["ok"]}
    assert report["success"], f"{name}: failed checks {failed}; events {report['events']}"
    assert report["collisions"] == 0
    assert all(e["understood"] for e in report["events"]), report["events"]
    # The per-link minima are the parts of the overall minimum.
    per_link = report["min_clearance_per_link"]
    assert min(v["m"] for v in per_link.values()) == pytest.approx(report["min_clearance_m"])
    # Every plan an event caused took effect its latency after the optimiser's next tick, or, planned
    # from the running plan's next rest, at that rest, later.
    for event in report["events"]:
        if event["plan_success"] and "running plan's rest" not in event["plan_message"]:
            assert PLANNING_LATENCY <= event["reaction_s"] <= PLANNING_LATENCY + 0.011, event
        elif event["plan_success"]:
            assert event["reaction_s"] > PLANNING_LATENCY + 0.011, event
    return report


def test_pick_up_one_of_the_red_objects_then_not_that_one():
    report = run("pick_up_red_dont_pick_that_one")
    first, second = report["events"]
    assert first["command"] == "pick_up" and first["object"] == "red_near"
    assert "red_far" in second["mapped"]
    assert report["holding"] == "red_far"


def test_put_the_cube_on_the_table_but_not_there():
    report = run("put_cube_dont_put_on_laptop")
    assert report["checks"]["avoid"]["closest_m"]["laptop"] >= 0.05
    assert report["checks"]["place"]["on"] and report["holding"] is None


def test_move_around_an_obstacle_guided_by_moves():
    report = run("move_around_obstacle_guided")
    assert [e["command"] for e in report["events"]] == ["pick_up", "move", "move", "move", "move"]
    assert report["holding"] == "green_block"


def test_move_the_can_but_not_on_the_book_in_one_sentence():
    report = run("move_can_dont_put_on_book")
    assert report["events"][0]["avoid"] == ["book"]
    assert report["checks"]["avoid"]["closest_m"]["book"] >= 0.03


def test_move_the_can_stop_then_not_there():
    report = run("move_can_stop_dont_put_there")
    # "move the can on the table" is a place ("move" is kept for hand motions: "move left").
    assert [e["command"] for e in report["events"]] == ["place", "stop", "place"]
    assert report["checks"]["place"]["on"]


def test_a_command_not_understood_mid_motion_leaves_the_motion_as_it_was():
    scenario = LoadScenario(filename=paths.DEFAULT_SCENARIO)
    scenario.language[1].time = 1.0
    scenario.language[1].text = "zorp the flibber quickly sideways"
    run = RunScenario(scenario, duration=2.0, planning_latency=PLANNING_LATENCY)
    report, log = run.report, run.simulation.pipeline_log()
    assert report["events"][1]["understood"] is False
    assert "not understood" in report["events"][1]["mapped"]
    # Only the first command changed the cost parameters, and only it caused a plan.
    assert [c.sequence for _, c in log.cost_parameters] == [1]
    assert [p.sequence for _, p in log.plan_reports] == [1]
    # The arm kept moving along that plan (towards the table, away from its tucked start).
    speeds = [float((w.robot.V_WG[3:] ** 2).sum() ** 0.5) for w in run.simulation.worlds() if w.time > 1.0]
    assert max(speeds) > 0.05
