"""A replan that fails or leans from the predicted state is planned again from the running plan's
next rest (TrajectoryOptimizer._plan_from_next_rest), and next_rest finds that rest."""

import numpy as np
import pytest

from dgg_drake import paths
from dgg_drake.planning.trajectory import HermiteTrajectory, next_rest
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario

LATENCY = 1.75
"""The default scenario's "don't put it there" (said at 2.5 s) is then planned from 4.26 s, 0.17 s
before the unfold waypoint's rest: with the plan from there the hand dropped to 0.35 m (below the
table's top at 0.72 m) and swung back up."""


def test_next_rest_is_the_first_inner_knot_at_rest_after_the_time():
    times = [0.0, 1.0, 2.0, 3.0, 4.0]
    positions = np.arange(10.0).reshape(5, 2)
    velocities = np.array([[0, 0], [1, 0], [0, 0], [0, 2e-6], [0, 0]], dtype=float)
    trajectory = HermiteTrajectory(times, positions, velocities)
    assert next_rest(trajectory, 0.0) == 2.0  # the start is not after 0; the knot at 1 s moves
    assert next_rest(trajectory, 1.5) == 2.0
    # 2e-6 is moving; the end is not a rest to plan from (the running plan is done by then).
    assert next_rest(trajectory, 2.0) is None


@pytest.fixture(scope="module")
def run():
    return RunScenario(LoadScenario(filename=paths.DEFAULT_SCENARIO), planning_latency=LATENCY)


def test_the_correction_is_planned_from_the_unfold_waypoints_rest(run):
    report = run.report
    correction = report["events"][1]
    assert correction["text"] == "don't put it there" and correction["plan_success"]
    assert "running plan's rest" in correction["plan_message"], correction["plan_message"]
    # It takes effect at the rest, after the latency.
    assert correction["reaction_s"] > LATENCY + 0.011


def test_the_run_succeeds_and_the_hand_stays_above_the_table_on_the_way(run):
    report = run.report
    failed = {k: v for k, v in report["checks"].items() if not v["ok"]}
    assert report["success"], failed
    assert report["checks"]["avoid"]["closest_m"]["laptop"] >= 0.05
    table_top = 0.72
    switch = report["plans"][1]["effective_time"]
    lowest = min(w.robot.gripper_position[2] for w in run.simulation.world_logger.worlds if w.time >= switch)
    assert lowest > table_top, lowest
