"""The scenario loader's layers: defaults, several scenarios in one file by name, and a YAML text laid
over the file (LoadScenario's scenario_text, the CLI's --scenario-text), all with field-path errors."""

import pytest

from dgg_drake.cli import main
from dgg_drake.scenario import LoadScenario, Scenario, ScenarioError

# A cube standing on the floor (a scene with no table needs nothing else).
CUBE = "{name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.025]}}"
SCENE = f"""
name: layered
duration: 4.0
robot: {{torso_lift: 0.2, holding: cube}}
objects:
  - {CUBE}
"""
TWO_SCENARIOS = f"""
short:
  name: short
  duration: 2.0
  objects: [{CUBE}]
long:
  name: long
  duration: 9.0
  objects: [{CUBE}]
"""


def test_a_scenario_text_overrides_one_nested_field_and_keeps_its_siblings():
    scenario = LoadScenario(data=SCENE, scenario_text="{robot: {torso_lift: 0.3}, duration: 5}")
    assert scenario.robot.torso_lift == 0.3
    assert scenario.robot.holding == "cube"  # the rest of robot: stays as the file says
    assert scenario.duration == 5.0
    assert [o.name for o in scenario.objects] == ["cube"]


def test_a_list_in_the_scenario_text_replaces_the_files_list():
    ball = CUBE.replace("name: cube", "name: other")
    scenario = LoadScenario(
        data=SCENE.replace("holding: cube", "holding: null"), scenario_text=f"{{objects: [{ball}]}}"
    )
    assert [o.name for o in scenario.objects] == ["other"]


def test_defaults_stand_where_the_file_says_nothing():
    defaults = LoadScenario(data=SCENE, scenario_text="{duration: 7.5, robot: {torso_lift: 0.1}}")
    scenario = LoadScenario(data="{name: mine, robot: {torso_lift: 0.25}}", defaults=defaults)
    assert scenario.name == "mine"
    assert scenario.duration == 7.5
    assert scenario.robot.torso_lift == 0.25  # the file's
    assert scenario.robot.holding == "cube"  # the default's, beside the file's torso_lift
    assert [o.name for o in scenario.objects] == ["cube"]


def test_one_file_holds_several_scenarios_by_name():
    assert LoadScenario(data=TWO_SCENARIOS, scenario_name="short").duration == 2.0
    assert LoadScenario(data=TWO_SCENARIOS, scenario_name="long").duration == 9.0
    with pytest.raises(ScenarioError, match="no scenario named 'medium'; it holds: long, short"):
        LoadScenario(data=TWO_SCENARIOS, scenario_name="medium")
    with pytest.raises(ScenarioError, match="not a mapping of named scenarios"):
        LoadScenario(data=SCENE, scenario_name="layered")


def test_layer_errors_name_the_field_path_or_the_layer():
    with pytest.raises(ScenarioError, match=r"robot\.torso_lift"):
        LoadScenario(data=SCENE, scenario_text="{robot: {torso_lift: 5.0}}")
    with pytest.raises(ScenarioError, match="scenario_text must be a YAML mapping"):
        LoadScenario(data=SCENE, scenario_text="[1, 2]")
    with pytest.raises(ScenarioError, match="defaults must be a Scenario"):
        LoadScenario(data=SCENE, defaults={"duration": 3.0})
    assert isinstance(LoadScenario(data=SCENE, defaults=Scenario()), Scenario)


def test_the_cli_reads_scenario_text_and_reports_a_bad_field_in_one_line(tmp_path, capsys):
    path = tmp_path / "two.yaml"
    path.write_text(TWO_SCENARIOS)
    code = main(["simulate", str(path), "--scenario-name", "short", "--scenario-text", "{robot: {torso_lift: 5}}"])
    error = capsys.readouterr().err.strip()
    assert code != 0
    assert "robot.torso_lift" in error and len(error.splitlines()) == 1
    code = main(["simulate", str(path), "--scenario-name", "medium"])
    assert code != 0
    assert "no scenario named 'medium'" in capsys.readouterr().err
