"""Strict scenario files and physically possible scenes: each mistake is one ScenarioError naming it."""

import os
import textwrap

import pytest

from dgg_drake import paths
from dgg_drake.scenario import MAX_FILE_BYTES, LoadScenario, ScenarioError

TABLE = "{name: table, category: table, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}"
CUBE_Z = 0.745  # a 5 cm cube's centre when it stands on the 0.72 m table


def scene(*objects: str, extra: str = "") -> str:
    lines = ["objects:", f"  - {TABLE}"] + [f"  - {o}" for o in objects]
    return "\n".join(lines) + "\n" + textwrap.dedent(extra)


def cube(name="cube", x=0.7, y=-0.3, z=CUBE_Z, size=0.05, yaw=0.0):
    return (
        f"{{name: {name}, category: cube, color: blue, size: [{size}, {size}, {size}], "
        f"pose: {{xyz: [{x}, {y}, {z}], rpy_deg: [0, 0, {yaw}]}}}}"
    )


@pytest.mark.parametrize("path", sorted(paths.SCENARIOS_DIR.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_shipped_scenario_loads(path):
    assert LoadScenario(filename=path).name == path.stem


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n  # and another\n", "---\n"])
def test_an_empty_or_comment_only_file_is_an_error(text):
    with pytest.raises(ScenarioError, match=r"is empty \(or holds only comments\)"):
        LoadScenario(data=text)


def test_a_duplicate_key_is_an_error_naming_the_key():
    with pytest.raises(ScenarioError, match=r"duplicate key 'duration' on line 3 \(first given on line 1\)"):
        LoadScenario(data="duration: 5\nname: x\nduration: 6\n" + scene())
    with pytest.raises(ScenarioError, match="duplicate key 'size'"):
        LoadScenario(data=scene("{name: a, size: [0.1, 0.1, 0.1], size: [0.2, 0.2, 0.2]}"))


@pytest.mark.parametrize("text, value", [("1e1", 10.0), ("2.5E+0", 2.5), ("+3e0", 3.0), ("1_0.0", 10.0), ("7", 7.0)])
def test_yaml_1_2_numbers_are_numbers(text, value):
    assert LoadScenario(data=f"duration: {text}\n" + scene()).duration == value


def test_a_long_bad_value_is_quoted_to_80_characters():
    with pytest.raises(ScenarioError) as error:
        LoadScenario(data=f"duration: {'x' * 5000}\n" + scene())
    message = str(error.value)
    assert message.startswith("duration: expected a finite number, got str 'xxx")
    assert "(5002 characters)" in message and len(message) < 200


@pytest.mark.parametrize(
    "text, message",
    [
        ("duration: " + "9" * 400, r"duration: expected a finite number, got an integer of 400 digits"),
        (
            "random_seed: " + "9" * 400,
            r"random_seed: expected an integer in \[0, 2\*\*32\), got an integer of 400 digits",
        ),
        ("duration: 1e400", "duration: expected a finite number, got float inf"),
        (
            "speaker: {xyz: [1, 2, .nan]}",
            r"speaker\.xyz\[2\]: expected a finite number|speaker\.xyz: expected a finite number",
        ),
    ],
)
def test_overflow_and_non_finite_numbers_are_field_errors(text, message):
    with pytest.raises(ScenarioError, match=message):
        LoadScenario(data=text + "\n" + scene())


def test_a_directory_or_a_fifo_says_so(tmp_path):
    with pytest.raises(ScenarioError, match="is a directory"):
        LoadScenario(filename=tmp_path)
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    with pytest.raises(ScenarioError, match="is a FIFO"):  # and does not hang reading it
        LoadScenario(filename=fifo)


def test_size_and_nesting_limits_give_clear_errors(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_text("description: '" + "a" * MAX_FILE_BYTES + "'\n")
    with pytest.raises(ScenarioError, match="is larger than 1,000,000 bytes"):
        LoadScenario(filename=big)
    with pytest.raises(ScenarioError, match="nests mappings or lists"):
        LoadScenario(data="description: " + "[" * 5000 + "]" * 5000)
    laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join([f'*{chr(97 + i)}'] * 10)}]\n" for i in range(8)
    )
    with pytest.raises(ScenarioError, match="holds more than 100,000 values"):
        LoadScenario(data=laughs)
    with pytest.raises(ScenarioError, match="holds more than|nests"):
        LoadScenario(data="description: &a [*a]\n")  # a cycle


@pytest.mark.parametrize(
    "event, message",
    [
        ("{time: 1.0}", r"language\[0\]: the key 'text' is required"),
        ("{text: stop}", r"language\[0\]: the key 'time' is required"),
        ("{time: 1.0, text: '  '}", r"language\[0\]\.text: must not be empty"),
    ],
)
def test_a_language_event_needs_its_text_and_time(event, message):
    with pytest.raises(ScenarioError, match=message):
        LoadScenario(data=scene(extra=f"language: [{event}]\n"))


@pytest.mark.parametrize(
    "expect, path",
    [
        ("{avoid: [table], avoid_distance_m: -0.1}", "expect.avoid_distance_m"),
        ("{place: {object: cube, on: table, within_m: 0}}", "expect.place.within_m"),
        ("{reach: {point: [0.5, 0, 1], within_m: -1}}", "expect.reach.within_m"),
        ("{upright: {tolerance_deg: -5}}", "expect.upright.tolerance_deg"),
        ("{speed_limit: {max_mps: 0}}", "expect.speed_limit.max_mps"),
        ("{speed_limit: {near: cube, within_m: -0.4}}", "expect.speed_limit.within_m"),
    ],
)
def test_tolerances_and_zones_must_be_positive(expect, path):
    with pytest.raises(ScenarioError, match=rf"{path}: must be > 0 \(a check that can never pass\)"):
        LoadScenario(data=scene(cube(), extra=f"expect: {expect}\n"))


def test_overlapping_objects_are_an_error_naming_both_and_the_overlap():
    with pytest.raises(ScenarioError, match=r"objects\[1\] \('a'\) and objects\[2\] \('b'\) overlap by 20\.0 mm"):
        LoadScenario(data=scene(cube("a", x=0.7), cube("b", x=0.73)))
    # b turned 45 degrees reaches 35.4 mm from its centre: 60.6 mm apart they are clear, 50.5 mm apart
    # its corner is 9.9 mm into a (25 + 35.4 - 50.5).
    LoadScenario(data=scene(cube("a", x=0.7), cube("b", x=0.7 + 0.0605 + 1e-4, yaw=45)))
    with pytest.raises(ScenarioError, match=r"overlap by 9\.9 mm"):
        LoadScenario(data=scene(cube("a", x=0.7), cube("b", x=0.7 + 0.0505, yaw=45)))
    LoadScenario(data=scene(cube("a", x=0.7), cube("b", x=0.75)))  # touching is fine


def test_an_object_overlapping_the_robot_is_an_error_with_the_overlap():
    with pytest.raises(ScenarioError, match=r"objects\[1\] \('box'\) overlaps the robot's base by 50\.0 mm"):
        LoadScenario(data=scene("{name: box, category: box, size: [0.2, 0.2, 0.2], pose: {xyz: [0.3364, 0, 0.1]}}"))


def test_a_sunk_object_is_an_overlap_with_its_support():
    with pytest.raises(
        ScenarioError, match=r"objects\[0\] \('table'\) and objects\[1\] \('cube'\) overlap by 15\.0 mm"
    ):
        LoadScenario(data=scene(cube(z=CUBE_Z - 0.015)))


def test_a_floating_object_is_an_error_saying_what_z_rests_it():
    with pytest.raises(
        ScenarioError,
        match=(
            r"objects\[1\] \('cube'\) does not rest on anything: its bottom is at "
            r"0\.7500 m, 30\.0 mm above table; objects\[1\]\.pose\.xyz\[2\] = 0\.7450 rests it on table"
        ),
    ):
        LoadScenario(data=scene(cube(z=CUBE_Z + 0.03)))
    with pytest.raises(
        ScenarioError, match=r"40\.0 mm above the floor; objects\[1\]\.pose\.xyz\[2\] = 0\.0250 rests it on the floor"
    ):
        LoadScenario(data=scene(cube(x=1.6, z=0.065)))
    # On another object: a cube on a book on the table.
    book = "{name: book, category: book, color: red, size: [0.2, 0.3, 0.03], pose: {xyz: [0.7, 0, 0.735]}}"
    LoadScenario(data=scene(book, cube(x=0.7, y=0.0, z=0.75 + 0.025)))


def test_a_held_object_may_be_anywhere():
    text = scene(cube(z=1.5), extra="robot: {holding: cube}\n")
    assert LoadScenario(data=text).robot.holding == "cube"
