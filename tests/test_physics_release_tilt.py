"""A place releases the held object upright: its spot is within a top-down hand's reach.

The spot chosen for a place (mapping.goals.free_spot) used to be anywhere within REACH_MAX
(0.82 m) of the shoulder; at Fig. 1's second place ("don't put it there") that was x = 0.9 m, where
the hand cannot point down (its least lean there is 21.5 deg), and the can was released 27 deg over.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.paths import SCENARIOS_DIR
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario

MAX_RELEASE_TILT_DEG = 10.0  # the held object's up axis from vertical at the moment it is let go


def release_tilts_deg(run) -> list[tuple[str, float]]:
    """(object, tilt [deg]) at each release of a run: the last logged pose while it was held."""
    worlds = run.simulation.worlds()
    tilts = []
    for before, after in zip(worlds, worlds[1:]):
        if before.robot.holding and after.robot.holding is None:
            R_WO = before.object(before.robot.holding).X_WO.rotation().matrix()
            tilts.append((before.robot.holding, float(np.degrees(np.arccos(np.clip(R_WO[2, 2], -1.0, 1.0))))))
    return tilts


def test_fig1_second_place_releases_the_can_upright_with_objects_as_bodies():
    scenario = LoadScenario(filename=SCENARIOS_DIR / "move_can_stop_dont_put_there.yaml")
    run = RunScenario(scenario, physics=True)  # a plan takes effect 0.3 s after (conftest)
    assert run.report["success"], {k: v for k, v in run.report["checks"].items() if not v["ok"]}
    tilts = release_tilts_deg(run)
    assert [name for name, _ in tilts] == ["can"]  # one release: the second place's
    assert tilts[0][1] < MAX_RELEASE_TILT_DEG, tilts  # before: 27.2 deg
