"""The simulation Diagram: structure, exact language timing, holding still, the report."""

import copy
import json

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from dgg_drake import paths
from dgg_drake.diagram import MakeDiagram
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario
from dgg_drake.systems.language_event_source import LanguageEventSource
from dgg_drake.systems.messages import LanguageCommand
from dgg_drake.world import ARM_JOINT_NAMES


@pytest.fixture(scope="module")
def scenario():
    return LoadScenario(filename=paths.DEFAULT_SCENARIO)


def test_diagram_structure(scenario):
    sim = MakeDiagram(scenario)
    names = {s.get_name() for s in sim.diagram.GetSystems()}
    for expected in (
        "plant",
        "scene_graph",
        "scene_objects",
        "language_event_source",
        "grounding",
        "constraint_mapper",
        "trajectory_optimizer",
        "world_state",
        "trajectory_tracker",
        "inverse_dynamics_controller",
        "clearance_monitor",
    ):
        assert expected in names
    assert sim.plant.num_positions() == 10 and sim.plant.num_actuators() == 10
    assert sim.language_source.GetOutputPort("command") is not None


def test_language_source_emits_exactly_at_the_scheduled_times():
    source = LanguageEventSource([(0.0, "a"), (0.73, "b"), (0.73, "c"), (1.25, "d")])
    simulator = Simulator(source)
    context = simulator.get_mutable_context()
    seen = []
    for t in (0.0, 0.729999, 0.73, 1.249999, 1.25, 1.5):
        simulator.AdvanceTo(t)
        heard = source.GetOutputPort("command").Eval(context)
        seen.append((round(context.get_time(), 6), "".join(c.text for c in heard), heard[-1].sequence))
    # Both events at 0.73 s are heard, in file order (none is lost).
    assert seen == [
        (0.0, "a", 1),
        (0.729999, "a", 1),
        (0.73, "abc", 3),
        (1.249999, "abc", 3),
        (1.25, "abcd", 4),
        (1.5, "abcd", 4),
    ]
    assert source.command_at(-1.0) == LanguageCommand() and source.heard_at(-1.0) == ()


def test_language_source_rejects_unordered_events():
    with pytest.raises(ValueError, match="time order"):
        LanguageEventSource([(1.0, "a"), (0.5, "b")])


def test_one_second_without_commands_holds_the_initial_pose(scenario):
    quiet = copy.deepcopy(scenario)
    quiet.language = []
    # Kinematic objects: the held cube rides exactly in the hand and the rest stay exactly put. With
    # physics this tucked arm does not hold still: the cube in its hand starts 6 cm inside
    # torso_lift_link's box, contact pushes it out and forearm_roll drifts 0.2 rad in 1 s
    # (tests/test_still_without_a_command.py holds the ready arm still with physics).
    run = RunScenario(quiet, duration=1.0, physics=False)
    q0 = np.array([scenario.robot.initial_positions[n] for n in ARM_JOINT_NAMES])
    worlds = run.simulation.worlds()
    assert worlds[-1].time == pytest.approx(1.0)
    deviation = max(np.max(np.abs(w.robot.q - q0)) for w in worlds)
    assert deviation < 2e-3, f"the arm drifted {deviation} rad from its initial pose"
    # The held cube rides in the gripper; the others stay where the scenario put them.
    final = worlds[-1]
    np.testing.assert_allclose(final.object("cube").position, final.robot.gripper_position, atol=1e-9)
    np.testing.assert_allclose(final.object("laptop").position, [0.8, 0.2, 0.73], atol=1e-12)


def test_report_has_the_fields(scenario, tmp_path):
    run = RunScenario(scenario, duration=0.05)
    report = json.loads(json.dumps(run.report))  # JSON-ready
    for key in (
        "scenario",
        "success",
        "events",
        "collisions",
        "min_clearance_m",
        "final_ee_position",
        "sim_time_s",
        "wall_time_s",
    ):
        assert key in report
    assert report["scenario"] == "put_cube_dont_put_on_laptop"
    assert [(e["time"], e["text"]) for e in report["events"]] == [
        (0.0, "put the cube on the table"),
        (2.5, "don't put it there"),
    ]
    first = report["events"][0]  # grounded at once; the second is said after the run's end
    assert first["understood"] and first["command"] == "place" and first["object"] == "cube"
    assert first["reference"] == "table" and first["dgg_ms"] > 0
    for key in ("avoid", "planning_ms", "plan_success"):
        assert key in first
    assert report["events"][1]["understood"] is None
    assert report["collisions"] == 0
    assert report["sim_time_s"] == 0.05 and report["wall_time_s"] > 0
    # The tucked gripper is far above the table top (z = 0.72 m).
    assert report["final_ee_position"][2] > 0.9
    assert 0.0 < report["min_clearance_m"] < 1.0
