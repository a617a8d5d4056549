"""The evaluation's pieces: randomised Table I scenarios, the trial verdict, the written report."""

import json

from dgg_drake.evaluation import (
    PICK_RED_INSTRUCTIONS,
    pick_red_trial_outcome,
    randomized_pick_red_scenario,
    write_evaluation,
)
from dgg_drake.scenario import scenario_to_yaml


def test_randomised_scenarios_are_valid_distinct_and_reproducible():
    assert len(PICK_RED_INSTRUCTIONS) == 21 and len(set(PICK_RED_INSTRUCTIONS)) == 21
    a = randomized_pick_red_scenario(3, PICK_RED_INSTRUCTIONS[0])
    assert scenario_to_yaml(a) == scenario_to_yaml(randomized_pick_red_scenario(3, PICK_RED_INSTRUCTIONS[0]))
    assert scenario_to_yaml(a) != scenario_to_yaml(randomized_pick_red_scenario(4, PICK_RED_INSTRUCTIONS[0]))
    assert sorted(o.color for o in a.objects if o.category == "block") == ["blue", "red", "red"]
    assert [e.text for e in a.language] == list(PICK_RED_INSTRUCTIONS[0])


def _report(first, holding, collisions=0):
    return {
        "events": [{"object": first}],
        "holding": holding,
        "collisions": collisions,
        "checks": {"complete_before_end": {"ok": True}},
        "duration_s": 5.0,
        "smoothness": 1.0,
    }


def test_a_trial_succeeds_only_with_the_other_red_block():
    assert pick_red_trial_outcome(_report("red_1", "red_2"))["success"]
    assert not pick_red_trial_outcome(_report("red_1", "red_1"))["success"]  # ignored the refusal
    assert not pick_red_trial_outcome(_report("blue_1", "red_2"))["success"]  # wrong first grounding
    assert not pick_red_trial_outcome(_report("red_1", "red_2", collisions=1))["success"]


def test_the_report_has_both_tables(tmp_path):
    rows = [
        {
            "scenario": "s",
            "success": True,
            "failed_checks": [],
            "instructions": 2,
            "h_size": 30,
            "duration_s": 4.0,
            "smoothness": 2.0,
            "min_clearance_m": 0.01,
            "collisions": 0,
            "median_dgg_ms": 2.0,
            "median_planning_ms": 50.0,
            "real_time_factor": 2.0,
        }
    ]
    table = [
        {
            "training_samples": 1000,
            "train_s": 4.0,
            "held_out_accuracy": 0.93,
            "success": 9,
            "trials": 10,
            "duration_mean_s": 5.0,
            "duration_std_s": 0.5,
            "smoothness_mean": 3.0,
            "smoothness_std": 1.0,
            "outcomes": [],
        }
    ]
    written = write_evaluation(tmp_path, rows, table)
    text = (tmp_path / "evaluation.md").read_text()
    assert "1/1 scenarios succeed" in text and "| 1,000 |" in text and "9/10" in text
    assert json.loads((tmp_path / "evaluation.json").read_text())["table_one"][0]["success"] == 9
    assert (tmp_path / "table_one.png") in written and (tmp_path / "table_one.png").stat().st_size > 1000
