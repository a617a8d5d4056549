"""Scenario files: a complete example, as a user writes one, loads; every mistake names its field path."""

import textwrap

import pytest

from dgg_drake import paths
from dgg_drake.scenario import CATEGORIES, COLORS, LoadScenario, ScenarioError, scenario_to_yaml

EXAMPLE = textwrap.dedent(
    """\
    name: put_cube_dont_put_on_laptop
    random_seed: 0
    duration: 12.0                  # simulated seconds
    robot:
      base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}   # Fetch base on the floor, facing +x
      torso_lift: 0.2
      initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                          elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                          wrist_roll_joint: 0.0}
      holding: cube                 # optional: this object starts in the gripper (its pose is then ignored)
    speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}  # where the person giving commands stands
    objects:
      - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
      - {name: laptop, category: laptop, color: gray, size: [0.33, 0.23, 0.02],
          pose: {xyz: [0.8, 0.2, 0.73], rpy_deg: [0, 0, 15]}}
      - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
    language:
      - {time: 0.0, text: "put the cube on the table"}
      - {time: 2.5, text: "don't put it there"}
    expect:                          # what a successful run must show (used for metrics)
      place: {object: cube, on: table}
      avoid: [laptop]
      collision_free: true
    """
)

TABLE = "{name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}"


def test_example_loads_as_written():
    s = LoadScenario(data=EXAMPLE)
    assert s.name == "put_cube_dont_put_on_laptop"
    assert s.duration == 12.0
    assert s.robot.holding == "cube"
    assert s.robot.initial_positions["elbow_flex_joint"] == 1.72
    assert [o.name for o in s.objects] == ["table", "laptop", "cube"]
    assert s.objects[1].pose.rpy_deg == [0, 0, 15]
    assert s.objects[0].pose.rpy_deg == [0, 0, 0]  # optional, defaults to zero
    assert [(e.time, e.text) for e in s.language] == [(0.0, "put the cube on the table"), (2.5, "don't put it there")]
    assert s.expect.place.object == "cube" and s.expect.place.on == "table"
    assert s.expect.avoid == ["laptop"] and s.expect.collision_free is True
    # The speaker stands across the table, facing the robot.
    assert s.speaker.xyz == [1.6, 0.0, 1.6] and s.speaker.rpy_deg == [0, 0, 180]


def test_example_file_in_scenarios_matches_the_issue():
    from_file = LoadScenario(filename=paths.DEFAULT_SCENARIO)
    assert scenario_to_yaml(from_file) == scenario_to_yaml(LoadScenario(data=EXAMPLE))


def test_round_trip_through_yaml():
    s = LoadScenario(data=EXAMPLE)
    assert scenario_to_yaml(LoadScenario(data=scenario_to_yaml(s))) == scenario_to_yaml(s)


def test_accepted_colours_and_categories():
    for colour in (
        "red",
        "green",
        "blue",
        "yellow",
        "orange",
        "purple",
        "pink",
        "brown",
        "black",
        "white",
        "gray",
        "silver",
    ):
        assert colour in COLORS
    for category in (
        "block",
        "cube",
        "cup",
        "mug",
        "can",
        "bottle",
        "bowl",
        "box",
        "book",
        "laptop",
        "plate",
        "table",
        "person",
    ):
        assert category in CATEGORIES
    s = LoadScenario(
        data=f"objects: [{TABLE}, {{name: b, color: grey, size: [.05, .05, .05], pose: {{xyz: [0.7, 0, 0.745]}}}}]"
    )
    assert s.objects[1].color == "gray"


def _objects(*extra):
    return "objects:\n" + "".join(f"  - {o}\n" for o in (TABLE, *extra))


CUBE = "{{name: {name}, category: {category}, color: {color}, size: {size}, pose: {{xyz: {xyz}}}}}"


def cube(name="c", category="cube", color="red", size="[0.05, 0.05, 0.05]", xyz="[0.7, 0, 0.745]"):
    return CUBE.format(name=name, category=category, color=color, size=size, xyz=xyz)


@pytest.mark.parametrize(
    "data, path, accepted",
    [
        ("colour: red", r"unknown key 'colour' in the scenario", "accepted keys: name"),
        (_objects(cube(), "{name: d, colour: red}"), r"objects\[2\]", "accepted keys: name, category, color"),
        ("duration: twelve", r"duration", "expected a finite number"),
        (_objects(cube(size="[0.05, 0.05]")), r"objects\[1\]\.size", "expected 3 numbers"),
        (_objects(cube(size="abc")), r"objects\[1\]\.size", "expected a list"),
        (_objects(cube(color="purpel")), r"objects\[1\]\.color", "expected one of: red, green"),
        (_objects(cube(category="spoon")), r"objects\[1\]\.category", "expected one of: block, cube"),
        (_objects(cube(size="[0.05, 0, 0.05]")), r"objects\[1\]\.size", "must be > 0"),
        (_objects(cube(xyz="[0.1, 0.0, 0.2]")), r"objects\[1\]", "overlaps the robot's base"),
        (_objects(cube(), cube()), r"objects\[2\]\.name", "already the name of objects[1]"),
        ("language: [{time: 3, text: a}, {time: 1, text: b}]", r"language\[1\]\.time", "time order"),
        ("language: [{time: -1, text: a}]", r"language\[0\]\.time", ">= 0"),
        ("duration: 5\nlanguage: [{time: 6, text: a}]", r"language\[0\]\.time", "not before the scenario's end"),
        ("robot: {holding: mug}\n" + _objects(), r"robot\.holding", "names no object; objects are: table"),
        (
            "robot: {initial_positions: {elbow: 1.0}}",
            r"robot\.initial_positions\.elbow",
            "accepted: shoulder_pan_joint",
        ),
        (
            "robot: {initial_positions: {elbow_flex_joint: 3.0}}",
            r"robot\.initial_positions\.elbow_flex_joint",
            "outside the joint limits",
        ),
        ("robot: {torso_lift: 0.5}", r"robot\.torso_lift", "must be in"),
        ("duration: 0", r"duration", "must be in (0, 3600]"),
        ("expect: {avoid: [sofa]}\n" + _objects(), r"expect\.avoid\[0\]", "names no object"),
        ("expect: {place: {object: table}}\n" + _objects(), r"expect\.place", "give `on`"),
        ("speaker: {xyz: [1, 2]}", r"speaker\.xyz", "expected 3 numbers"),
        ("collision_free: yes", r"unknown key 'collision_free'", "accepted keys"),
        ("expect: {collision_free: maybe}", r"expect\.collision_free", "expected true or false"),
        ("name: [", r"not valid YAML", ""),
    ],
)
def test_each_mistake_names_its_field(data, path, accepted):
    with pytest.raises(ScenarioError, match=path) as error:
        LoadScenario(data=data)
    assert accepted in str(error.value)
    assert isinstance(error.value, ValueError)
    assert "\n" not in str(error.value)


def test_missing_file(tmp_path):
    with pytest.raises(ScenarioError, match="scenario file not found: .*nope.yaml"):
        LoadScenario(filename=tmp_path / "nope.yaml")


def test_on_is_a_key_not_a_boolean():
    # YAML 1.1 would read `on` as true; the scenario reader uses YAML 1.2 booleans.
    s = LoadScenario(data="expect: {place: {object: table, on: table}}\n" + _objects())
    assert s.expect.place.on == "table"


def test_every_checked_in_scenario_loads():
    files = sorted(paths.SCENARIOS_DIR.glob("*.yaml"))
    assert files, "scenarios/ holds no scenario"
    for path in files:
        s = LoadScenario(filename=path)
        assert s.name == path.stem, f"{path.name}: name should match the file name"
