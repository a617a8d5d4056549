"""'Slowly' and speed zones in simulation: the plan is stretched in time and the hand keeps to the
speed limit where the scenario asks (a zone it enters, so the check is really tested)."""

import numpy as np
import pytest

from dgg_drake import paths
from dgg_drake.mapping import SPEED_OF
from dgg_drake.metrics import point_to_box_distance
from dgg_drake.planning import optimizer
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario


@pytest.fixture
def time_scalings(monkeypatch):
    """Records the speed cap of every retiming under a speed term (planning.timing.retime_to_limits)."""
    caps = []
    original = optimizer.retime_to_limits

    def recording(model, trajectory, H, v0, *args, **kwargs):
        retimed = original(model, trajectory, H, v0, *args, **kwargs)
        if H.speed_weight > 0 and retimed is not None:
            caps.append(H.max_speed)
        return retimed

    monkeypatch.setattr(optimizer, "retime_to_limits", recording)
    return caps


PLANNING_LATENCY = 0.3  # a fixed time from a plan request to its effect [s], for a reproducible run


def _run(name):
    run = RunScenario(LoadScenario(filename=paths.SCENARIOS_DIR / f"{name}.yaml"), planning_latency=PLANNING_LATENCY)
    return run.report, run.simulation.worlds()


def test_slowly_stretches_the_plan_and_keeps_the_hand_slow(time_scalings):
    report, worlds = _run("put_cube_slowly")
    assert report["success"], report["checks"]
    assert time_scalings and set(time_scalings) == {SPEED_OF["slow"]}  # retimed under the slow cap
    check = report["checks"]["speed_limit"]
    # The check covers the hand within 0.2 m of the table, which from this (ready) start is all the way.
    table = worlds[0].object("table")
    near = [w for w in worlds if point_to_box_distance(w.robot.gripper_position, table) <= 0.2]
    assert check["tested"] and check["samples_in_zone"] == len(near) == len(worlds)
    speeds = [float(np.linalg.norm(w.robot.V_WG[3:])) for w in worlds]
    assert max(speeds) == pytest.approx(check["max_speed_mps"]) and max(speeds) <= 0.12
    assert max(speeds) > 0.5 * SPEED_OF["slow"]  # it did move


def test_a_speed_zone_near_the_person_is_entered_and_kept(time_scalings):
    report, worlds = _run("put_cube_slowly_near_person")
    assert report["success"], report["checks"]
    check = report["checks"]["speed_limit"]
    person = worlds[0].object("person")
    inside = [w for w in worlds if point_to_box_distance(w.robot.gripper_position, person) <= 0.4]
    assert check["tested"] and check["samples_in_zone"] == len(inside) > 100
    moving_inside = [float(np.linalg.norm(w.robot.V_WG[3:])) for w in inside]
    assert 0.05 < max(moving_inside) <= 0.12  # the hand moves in the zone, and slowly
    assert report["checks"]["place"]["on"] and report["collisions"] == 0
