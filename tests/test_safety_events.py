"""Every language event is handled: same-time events in file order, bounds, one report entry each."""

import copy

import pytest

from dgg_drake import paths
from dgg_drake.scenario import LoadScenario, ScenarioError
from dgg_drake.simulation import (
    OUTCOME_AFTER_END,
    OUTCOME_APPLIED,
    OUTCOME_NOT_GROUNDED,
    OUTCOME_NOT_UNDERSTOOD,
    RunScenario,
)

PLACE_SCENARIO = paths.SCENARIOS_DIR / "put_cube_dont_put_on_laptop.yaml"


@pytest.fixture(scope="module")
def place_scenario():
    return LoadScenario(filename=PLACE_SCENARIO)


def test_events_at_the_same_time_are_all_grounded_in_file_order(place_scenario):
    s = copy.deepcopy(place_scenario)
    s.language[1].time = 0.0  # "don't put it there" said at the same instant as "put the cube on the table"
    s.language.append(copy.deepcopy(s.language[1]))
    s.language[2].text = "zorp the flibber"  # a third one, at the same instant, not understood
    report = RunScenario(s, duration=0.2).report
    events = report["events"]
    assert [e["index"] for e in events] == [0, 1, 2] and [e["sequence"] for e in events] == [1, 2, 3]
    assert [e["text"] for e in events] == ["put the cube on the table", "don't put it there", "zorp the flibber"]
    assert [e["outcome"] for e in events] == [OUTCOME_APPLIED, OUTCOME_APPLIED, OUTCOME_NOT_UNDERSTOOD]
    grounded = [e["grounded_at"] for e in events]
    assert grounded[0] < grounded[1] < grounded[2] < 0.05
    # The second was mapped after the first: "there" is the place the first one chose.
    assert events[0]["mapped"] == "placing cube on table" and events[1]["mapped"].startswith("not there: placing at")
    assert report["checks"]["events_handled"] == {"ok": True, "tested": True, "unhandled": []}


def test_an_event_after_a_shorter_run_is_reported_and_the_run_is_no_success(place_scenario):
    report = RunScenario(place_scenario, duration=0.1).report
    first, second = report["events"]
    assert first["outcome"] == OUTCOME_APPLIED
    assert second["outcome"] == OUTCOME_AFTER_END and second["understood"] is None
    assert report["checks"]["events_handled"] == {"ok": False, "tested": True, "unhandled": [1]}
    assert report["success"] is False


def test_an_event_the_run_ends_before_grounding_is_reported(place_scenario):
    s = copy.deepcopy(place_scenario)
    s.language = s.language[:1]
    s.language[0].time = 0.0995  # the grounding's first update after it is at 0.101 s
    report = RunScenario(s, duration=0.1).report
    assert report["events"][0]["outcome"] == OUTCOME_NOT_GROUNDED
    assert report["success"] is False


@pytest.mark.parametrize(
    "time, message",
    [
        (12.0, r"language\[1\].time: 12 s is not before the scenario's end \(12 s\)"),
        (13.0, r"language\[1\].time: 13 s is not before"),
        (-0.5, r"language\[1\].time: must be >= 0"),
    ],
)
def test_events_must_be_inside_the_run(time, message):
    text = PLACE_SCENARIO.read_text().replace("time: 2.5", f"time: {time}")
    with pytest.raises(ScenarioError, match=message):
        LoadScenario(data=text)


@pytest.mark.parametrize(
    "duration, message",
    [
        ("1000000", r"duration: must be in \(0, 3600\] seconds, got 1e\+06"),
        (".inf", "duration: expected a finite number"),
        (".nan", "duration: expected a finite number"),
        ("0", r"duration: must be in \(0, 3600\]"),
        ("1" + "0" * 400, "duration: expected a finite number"),
    ],
)
def test_durations_are_bounded(duration, message):
    text = PLACE_SCENARIO.read_text().replace("duration: 12.0", f"duration: {duration}")
    with pytest.raises(ScenarioError, match=message):
        LoadScenario(data=text)


def test_a_shorter_duration_flag_is_checked_too(place_scenario):
    with pytest.raises(ScenarioError, match="--duration: must be in"):
        RunScenario(place_scenario, duration=4000.0)
    with pytest.raises(ScenarioError, match="--duration: expected a finite number"):
        RunScenario(place_scenario, duration=float("inf"))
