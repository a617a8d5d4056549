"""The paper's Fig. 1 happens: "stop" halts the arm while it carries the can, then "don't put it
there" puts the can somewhere else, at least 15 cm from the first spot."""

import numpy as np
import pytest

from dgg_drake import paths
from dgg_drake.mapping import ARRIVAL_SPEED
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import OUTCOME_APPLIED, RunScenario

PLANNING_LATENCY = 0.3  # a fixed time from a plan request to its effect [s], for a reproducible run
SETTLE_S = PLANNING_LATENCY + 0.7  # the arm is braked this long after "stop" is grounded [s]
MIN_MOVE_AWAY = 0.15  # the can ends at least this far from the first spot [m]


def _speed(world) -> float:
    return float(np.linalg.norm(world.robot.V_WG[3:]))


@pytest.fixture(scope="module")
def fig1():
    scenario = LoadScenario(filename=paths.SCENARIOS_DIR / "move_can_stop_dont_put_there.yaml")
    run = RunScenario(scenario, planning_latency=PLANNING_LATENCY)
    return scenario, run.report, run.simulation.worlds(), run.simulation.pipeline_log()


def test_every_command_of_fig1_is_acted_on_and_the_run_succeeds(fig1):
    _, report, _, _ = fig1
    assert [e["outcome"] for e in report["events"]] == [OUTCOME_APPLIED] * 3, report["events"]
    assert [e["command"] for e in report["events"]] == ["place", "stop", "place"]
    assert report["events"][2]["mapped"].startswith("not there")
    assert report["success"] and report["collisions"] == 0


def test_stop_halts_the_arm_mid_motion_with_the_can_in_the_gripper(fig1):
    _, report, worlds, log = fig1
    stop, there = report["events"][1]["grounded_at"], report["events"][2]["grounded_at"]
    first_spot = next(c.parameters.target_position[:2] for _, c in log.cost_parameters if c.holding == "can")
    at_stop = min(worlds, key=lambda w: abs(w.time - stop))
    assert at_stop.robot.holding == "can" and _speed(at_stop) > 0.1  # said while the can moves
    braked = [w for w in worlds if stop + SETTLE_S <= w.time < there]
    assert len(braked) > 10
    assert max(_speed(w) for w in braked) < ARRIVAL_SPEED
    assert all(w.robot.holding == "can" for w in braked)
    can_path = np.array([w.object("can").position for w in braked])
    assert np.max(np.linalg.norm(can_path - can_path[0], axis=1)) < 0.02  # it stays where it stopped
    # ... away from the spot it was being carried to: it did not just arrive there.
    assert np.linalg.norm(can_path[0][:2] - first_spot) > 0.05
    # Braking goes on ahead, along the motion, as a person's would (not back).
    v = at_stop.robot.V_WG[3:]
    assert (braked[0].robot.gripper_position - at_stop.robot.gripper_position) @ v > 0


def test_dont_put_it_there_puts_the_can_away_from_the_first_spot(fig1):
    _, report, worlds, log = fig1
    first_spot = next(c.parameters.target_position[:2] for _, c in log.cost_parameters if c.holding == "can")
    final = worlds[-1]
    assert final.robot.holding is None and report["checks"]["place"]["on"]
    assert np.linalg.norm(final.object("can").position[:2] - first_spot) >= MIN_MOVE_AWAY


def test_no_grasp_or_release_while_the_hand_moves(fig1):
    _, report, worlds, _ = fig1
    changes = [(a, b) for a, b in zip(worlds, worlds[1:]) if a.robot.holding != b.robot.holding]
    assert [(a.robot.holding, b.robot.holding) for a, b in changes] == [(None, "can"), ("can", None)]
    # The mapper decides (and asks for the next plan) just before the holding changes, between two
    # logged samples 0.02 s apart, while a braking hand slows by up to 0.04 m/s: the hand's speed at
    # the decision is interpolated between the samples around it.
    times = np.array([w.time for w in worlds])
    speeds = np.array([_speed(w) for w in worlds])
    for _, after in changes:
        decided = max(p["time"] for p in report["plans"] if p["time"] <= after.time)
        assert after.time - decided < 0.05  # the decision that changed the holding
        assert np.interp(decided, times, speeds) <= ARRIVAL_SPEED, decided
