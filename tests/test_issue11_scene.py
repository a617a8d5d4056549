"""Issue 11, a physically possible scene and collisions that mean contact, with the real robot:
an object the arm starts inside is a scenario error naming both and the overlap (the loader checks
only the robot's base, so this scene used to run and report collisions), and a link that touches an
object at all (1 µm, not 1 mm) counts as a collision, with its link and object in the report."""

import re

import pytest

from dgg_drake import cli, paths
from dgg_drake.diagram import MakeDiagram
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.scenario import LoadScenario, ScenarioError
from dgg_drake.simulation import RunScenario

# The ready start of the paper's Fig. 1 (the fingers point down over the front of the table),
# with no commands, the can moved aside and a green crate standing on the table under the hand.
FIG1 = (paths.SCENARIOS_DIR / "move_can_stop_dont_put_there.yaml").read_text()
TABLE_TOP = 0.72  # [m]
CRATE = "objects[2] ('crate')"


def crate_scene(height: float) -> str:
    crate = (
        f"  - {{name: crate, category: box, color: green, size: [0.16, 0.16, {height!r}], "
        f"pose: {{xyz: [0.62, -0.2, {TABLE_TOP + height / 2!r}]}}}}\n"
    )
    text = FIG1.replace("  - {name: book,", crate + "  - {name: book,")
    text = text.replace("pose: {xyz: [0.6, -0.5, 0.78]}", "pose: {xyz: [0.85, -0.35, 0.78]}")
    assert "[0.85, -0.35, 0.78]" in text  # the can was moved aside
    return (
        text[: text.index("language:")] + "language: []\nexpect: {collision_free: true, complete_before_end: false}\n"
    )


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_an_object_the_arm_starts_inside_is_an_error_naming_both_and_the_overlap(grounder, tmp_path, capsys):
    scenario = LoadScenario(data=crate_scene(0.26))  # the loader cannot see the arm
    message = (
        f"{CRATE} and the robot's gripper_link overlap by 53.5 mm at robot.initial_positions; "
        "move objects[2].pose or change robot.initial_positions"
    )
    with pytest.raises(ScenarioError, match=re.escape(message)):
        RunScenario(scenario, duration=0.05, grounder=grounder)
    path = tmp_path / "crate.yaml"
    path.write_text(crate_scene(0.26))
    assert cli.main(["simulate", str(path), "--duration", "0.05", "--report", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "overlap by 53.5 mm" in err[0], err
    assert not (tmp_path / "r.json").exists()


def _finger_clearance(height: float, grounder) -> float:
    """The smallest distance [m] of the robot to the crate at the start, from the monitor."""
    simulation = MakeDiagram(LoadScenario(data=crate_scene(height)), grounder=grounder)
    monitor = simulation.clearance_monitor
    context = monitor.GetMyContextFromRoot(simulation.create_simulator().get_context())
    pairs = monitor.measure(
        monitor.GetInputPort("query").Eval(context), monitor.GetInputPort("object_poses").Eval(context), None
    )
    return min(d for d, _, obj, _, counts in pairs if counts and obj == "crate")


def test_a_link_touching_an_object_by_a_micrometre_is_a_collision(grounder):
    gap = _finger_clearance(0.05, grounder)  # the crate's top is this far below the nearest finger
    assert 0.05 < gap < 0.15
    touching = 0.05 + gap + 1e-6  # the top 1 µm into the finger
    assert _finger_clearance(touching, grounder) == pytest.approx(-1e-6, abs=1e-9)
    report = RunScenario(LoadScenario(data=crate_scene(touching)), duration=0.05, grounder=grounder).report
    assert report["collisions"] == 1 and report["success"] is False
    first = report["contacts"][0]
    assert (first["time"], first["robot_part"], first["object"]) == (0.0, "r_gripper_finger_link", "crate")
    assert first["depth_m"] == pytest.approx(1e-6, abs=1e-9)
    per_link = report["min_clearance_per_link"]["r_gripper_finger_link"]
    assert per_link["object"] == "crate" and per_link["m"] == pytest.approx(-1e-6, abs=1e-9)
    # 5 mm below the finger the same scene has no collision.
    clear = RunScenario(LoadScenario(data=crate_scene(touching - 0.005)), duration=0.05, grounder=grounder).report
    assert clear["collisions"] == 0 and clear["min_clearance_m"] > 0.003


def test_a_run_with_no_command_is_not_a_success(grounder):
    # Nothing asked and nothing said: no check was exercised, so nothing passed (it used to report
    # success with events_handled "tested").
    text = crate_scene(0.05).replace("expect: {collision_free: true, complete_before_end: false}", "expect: {}")
    report = RunScenario(LoadScenario(data=text), duration=0.1, grounder=grounder).report
    assert report["checks"]["events_handled"] == {"ok": True, "tested": False, "unhandled": []}
    assert report["success"] is False
