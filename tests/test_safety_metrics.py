"""Honest success and exact metric values, on hand-made runs whose numbers are worked out by hand."""

import dataclasses

import numpy as np
import pytest

from dgg_drake.metrics import (
    evaluate_expectations,
    point_to_box_distance,
    speeds_in_zone,
)
from dgg_drake.scenario import SpeedLimitExpectation

DT = 0.1  # time step of the hand-made runs [s]
FIELDS = """
name: t
duration: 3.0
language: [{time: 0.5, text: "put the cube on the table"}]
"""
OBJECTS = (
    "{name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}",
    "{name: laptop, category: laptop, color: gray, size: [0.3, 0.2, 0.02], pose: {xyz: [0.8, 0.3, 0.73]}}",
)


@pytest.fixture
def run(scene_yaml, hand_made_run):
    """run(expect, gripper_path, speeds, holding) -> (scenario, worlds): a scenario with `expect` and
    worlds at DT steps: the gripper along `gripper_path`, moving along +x at `speeds`, holding what
    `holding` says (a held cube hangs 3 cm below the gripper)."""

    def worlds_along(expect: str, gripper_path, speeds, holding):
        text = scene_yaml(FIELDS + "expect: " + expect + "\n", *OBJECTS)
        cubes = [
            {"cube": np.asarray(p, dtype=float) - [0, 0, 0.03]} if held == "cube" else None
            for p, held in zip(gripper_path, holding)
        ]
        return hand_made_run(text, gripper_path, speeds, holding, cubes, dt=DT)

    return worlds_along


FAR = [0.4, -0.4, 1.0]  # 0.4 m from the laptop's nearest face, at least
NEAR_LAPTOP = [0.8, 0.3, 0.8]  # 6 cm above the laptop


def test_a_speed_zone_the_hand_never_entered_is_not_tested_and_not_passed(run):
    expect = (
        "{speed_limit: {max_mps: 0.1, near: laptop, within_m: 0.1}, collision_free: false, complete_before_end: false}"
    )
    scenario, worlds = run(expect, [FAR] * 10, [0.5] * 10, [None] * 10)
    result = evaluate_expectations(scenario, worlds, {}, collisions=0)
    check = result["checks"]["speed_limit"]
    assert check == {"ok": False, "tested": False, "max_speed_mps": None, "samples_in_zone": 0}
    assert result["success"] is False


def test_the_zone_filter_keeps_the_samples_inside_only(run):
    # Fast (0.5 m/s) outside the zone, slow (0.08 m/s) in it: the check sees 0.08 only.
    expect = (
        "{speed_limit: {max_mps: 0.1, near: laptop, within_m: 0.1}, collision_free: false, complete_before_end: false}"
    )
    path = [FAR] * 5 + [NEAR_LAPTOP] * 3 + [FAR] * 2
    scenario, worlds = run(expect, path, [0.5] * 5 + [0.08] * 3 + [0.5] * 2, [None] * 10)
    result = evaluate_expectations(scenario, worlds, {}, collisions=0)
    check = result["checks"]["speed_limit"]
    assert check == {"ok": True, "tested": True, "max_speed_mps": 0.08, "samples_in_zone": 3}
    assert result["success"] is True
    # At exactly within_m from the laptop's box (6 cm above it) the hand is inside the zone.
    gap = point_to_box_distance(NEAR_LAPTOP, worlds[0].object("laptop"))
    assert gap == pytest.approx(0.06)
    zone = SpeedLimitExpectation(max_mps=0.1, near="laptop", within_m=gap)
    assert speeds_in_zone(worlds, zone) == [0.08, 0.08, 0.08]
    assert speeds_in_zone(worlds, dataclasses.replace(zone, within_m=gap - 1e-6)) == []


def test_upright_is_not_tested_when_nothing_was_held(run):
    expect = "{upright: {tolerance_deg: 10}, collision_free: false, complete_before_end: false}"
    scenario, worlds = run(expect, [FAR] * 4, [0.0] * 4, [None] * 4)
    result = evaluate_expectations(scenario, worlds, {}, collisions=0)
    assert result["checks"]["upright"] == {"ok": False, "tested": False, "worst_tilt_deg": None, "upright_from_s": None}
    assert not result["success"]


def test_success_needs_every_asked_check_tested_and_passed(run):
    expect = "{upright: {tolerance_deg: 10}, collision_free: true, complete_before_end: true}"
    scenario, worlds = run(expect, [FAR] * 6, [0.0] * 6, ["cube"] * 6)
    result = evaluate_expectations(scenario, worlds, {}, collisions=0)
    assert {name: (c["ok"], c["tested"]) for name, c in result["checks"].items()} == {
        "upright": (True, True),
        "collision_free": (True, True),
        "complete_before_end": (True, True),
    }
    assert result["checks"]["upright"]["worst_tilt_deg"] == pytest.approx(0.0, abs=1e-9)
    assert result["success"] is True
    assert evaluate_expectations(scenario, worlds, {}, collisions=1)["success"] is False
