"""Issue 11: every shipped scenario runs as a test. Those no other test simulates run here, each to
success: every command acted on, no contact at all (a clearance > 0, the collision rule's), every
check tested, and the per-link minima adding up to the overall one. A new scenario file is run
here unless a test that simulates it is named in SIMULATED_ELSEWHERE."""

import pytest

from dgg_drake import paths
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import OUTCOME_APPLIED, RunScenario

TESTS = paths.SCENARIOS_DIR.parent / "tests"
SIMULATED_ELSEWHERE = {
    "move_around_obstacle_guided": "test_paper_scenarios.py",
    "move_can_dont_put_on_book": "test_paper_scenarios.py",
    "move_can_stop_dont_put_there": "test_safety_fig1.py",
    "pick_blue_next_to_plate_in_clutter": "test_cluttered_scenarios.py",
    "pick_red_not_near_cup_in_clutter": "test_cluttered_scenarios.py",
    "pick_second_green_from_my_right": "test_cluttered_scenarios.py",
    "pick_up_red_dont_pick_that_one": "test_paper_scenarios.py",
    "put_block_in_bowl": "test_containers.py",
    "put_cube_dont_put_on_laptop": "test_paper_scenarios.py",
    "put_cube_slowly": "test_safety_speed.py",
    "put_cube_slowly_near_person": "test_safety_speed.py",
    "put_cube_slowly_near_person_from_tucked": "test_every_start.py",
}
"""Shipped scenarios that another test simulates whole and checks, and that test's file."""
RUN_HERE = sorted(p.stem for p in paths.SCENARIOS_DIR.glob("*.yaml") if p.stem not in SIMULATED_ELSEWHERE)


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_the_scenarios_simulated_elsewhere_are_named_in_their_tests():
    shipped = {p.stem for p in paths.SCENARIOS_DIR.glob("*.yaml")}
    for name, test_file in SIMULATED_ELSEWHERE.items():
        assert name in shipped, name
        assert name in (TESTS / test_file).read_text(encoding="utf-8"), (name, test_file)
    assert len(RUN_HERE) + len(SIMULATED_ELSEWHERE) == len(shipped)


@pytest.mark.parametrize("name", RUN_HERE)
def test_the_shipped_scenario_succeeds_without_touching_anything(grounder, name):
    scenario = LoadScenario(filename=paths.SCENARIOS_DIR / f"{name}.yaml")
    report = RunScenario(scenario, grounder=grounder).report  # a plan takes effect 0.3 s after (conftest)
    failed = {k: v for k, v in report["checks"].items() if not (v["ok"] and v["tested"])}
    assert report["success"] and not failed, failed
    assert [e["outcome"] for e in report["events"]] == [OUTCOME_APPLIED] * len(scenario.language), report["events"]
    assert report["collisions"] == 0 and report["min_clearance_m"] > 0, report["contacts"]
    per_link = report["min_clearance_per_link"]
    assert min(v["m"] for v in per_link.values()) == pytest.approx(report["min_clearance_m"])
