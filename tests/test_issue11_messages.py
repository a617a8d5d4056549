"""Issue 11, strict scenario files: an error quotes at most 80 characters of a bad value, whatever
field holds it (a 5,000-character colour, object name, joint name or reference used to be quoted
whole), and still names the field."""

import re

import pytest

from dgg_drake.scenario import QUOTE_LIMIT, LoadScenario, ScenarioError

LONG = "x" * 5000
LONG_KEY = "x" * 1000  # PyYAML reads an implicit key of at most 1024 characters
TABLE = "{name: table, category: table, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}"


def cube(name="cube", color="blue", category="cube", x=0.7, extra=""):
    return (
        f"{{name: {name}, category: {category}, color: {color}, size: [0.05, 0.05, 0.05], "
        f"pose: {{xyz: [{x}, -0.3, 0.745]}}{extra}}}"
    )


def scene(*objects: str, extra: str = "") -> str:
    return "\n".join(["objects:", f"  - {TABLE}"] + [f"  - {o}" for o in objects]) + "\n" + extra


CASES = {
    "colour": (scene(cube(color=LONG)), r"unknown object colour .* in objects\[1\]\.color"),
    "category": (scene(cube(category=LONG)), r"unknown object category .* in objects\[1\]\.category"),
    "shape": (scene(cube(extra=f", shape: {LONG}")), r"unknown shape .* in objects\[1\]\.shape"),
    "a repeated name": (scene(cube(name=LONG), cube(name=LONG, x=0.9)), r"objects\[2\]\.name: .* is already"),
    "overlapping names": (scene(cube(name=LONG), cube(name=LONG + "y", x=0.71)), r"objects\[1\] .* overlap by"),
    "robot.holding": (scene(cube(), extra=f"robot: {{holding: {LONG}}}\n"), r"robot\.holding: .* names no object"),
    "a joint name": (
        scene(cube(), extra=f"robot: {{initial_positions: {{{LONG_KEY}: 0.1}}}}\n"),
        r"unknown joint .* in robot\.initial_positions",
    ),
    "a joint's bad value": (
        scene(cube(), extra=f"robot: {{initial_positions: {{{LONG_KEY}: [1]}}}}\n"),
        r"robot\.initial_positions\.x+\.\.\.: expected a finite number",
    ),
    "expect.place.object": (
        scene(cube(), extra=f"expect: {{place: {{object: {LONG}, on: table}}}}\n"),
        r"expect\.place\.object: .* names no object",
    ),
    "expect.avoid": (scene(cube(), extra=f"expect: {{avoid: [{LONG}]}}\n"), r"expect\.avoid\[0\]: .* names no object"),
    "the object list": (
        scene(*(cube(name=f"{i}{LONG}", x=0.6 + 0.06 * i) for i in range(5)), extra="expect: {avoid: [cup]}\n"),
        r"expect\.avoid\[0\]: 'cup' names no object; objects are: table, 0x+\.\.\.",
    ),
}


@pytest.mark.parametrize("text, field", CASES.values(), ids=CASES.keys())
def test_a_long_bad_value_is_quoted_to_80_characters_and_the_field_named(text, field):
    with pytest.raises(ScenarioError, match=field) as error:
        LoadScenario(data=text)
    message = str(error.value)
    longest_run = max(len(run) for run in re.findall("x+", message))
    assert longest_run <= QUOTE_LIMIT and len(message) < 600 and "\n" not in message, message


def test_a_long_scenario_name_is_quoted_to_80_characters():
    with pytest.raises(ScenarioError, match="holds no scenario named") as error:
        LoadScenario(data="first: {duration: 5}\nsecond: {duration: 6}\n", scenario_name=LONG)
    assert max(len(run) for run in re.findall("x+", str(error.value))) <= QUOTE_LIMIT


@pytest.mark.parametrize(
    "value, message",
    [
        (".", r"^duration: expected a finite number, got str '\.'$"),  # was: float('.') ValueError
        ("-.", r"^duration: expected a finite number, got str '-\.'$"),
        ("2026-13-45", r"^duration: expected a finite number, got str '2026-13-45'$"),  # was: a date's ValueError
        ("2001-12-14 25:00:00", r"^duration: expected a finite number, got str"),
        ("0b_", r"^scenario: line 1: '0b_' is not a valid int \("),  # was: int('', 2) ValueError
        ("!!int x", r"^scenario: line 1: 'x' is not a valid int \("),
        ("!!float x", r"^scenario: line 1: 'x' is not a valid float \("),
        ("!!timestamp x", r"^scenario: line 1: 'x' is not a valid timestamp \("),  # was: AttributeError
    ],
)
def test_values_yaml_cannot_construct_are_scenario_errors(value, message):
    with pytest.raises(ScenarioError, match=message):
        LoadScenario(data=f"duration: {value}\n" + scene(cube()))


def test_an_attribute_error_of_yaml_is_one_cli_line_not_a_traceback(tmp_path, capsys):
    from dgg_drake import cli

    path = tmp_path / "s.yaml"
    path.write_text("duration: !!timestamp x\n" + scene(cube()))
    assert cli.main(["simulate", str(path), "--duration", "0.05"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(
        f"dgg-drake simulate: error: {path}: line 1: 'x' is not a valid timestamp"
    )
