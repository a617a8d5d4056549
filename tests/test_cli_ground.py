"""`dgg-drake ground`: every input line accounted for, conversations, junk input, the initial gripper pose."""

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis_budget import examples

from dgg_drake import cli
from dgg_drake.grounding.commands import initial_world, read_texts_file
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.paths import SCENARIOS_DIR
from dgg_drake.scenario import LoadScenario

SCENARIO = str(SCENARIOS_DIR / "pick_red_put_on_plate.yaml")


@pytest.fixture(scope="module", autouse=True)
def shared_grounder():
    """Every CLI call in this module uses one loaded model (loading it is what costs time)."""
    grounder = Grounder.load()
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(Grounder, "load", staticmethod(lambda model_dir=None, similarity=None: grounder))
        yield grounder


def ground_file(tmp_path, capsys, data: bytes, *flags):
    path = tmp_path / "commands.txt"
    path.write_bytes(data)
    capsys.readouterr()
    status = cli.main(["ground", "--scenario", SCENARIO, "--texts-file", str(path), *flags])
    captured = capsys.readouterr()
    assert status == 0, captured.err
    return [json.loads(line) for line in captured.out.splitlines()], captured.err


def test_one_line_per_non_blank_line_with_form_feeds_separators_and_crlf(tmp_path, capsys):
    data = (
        "pick up the red block\r\n\r\nput it on\x0cthe plate\n  \nmove left\u2028slowly\n\u2029\n"
        "stop\x1c\x1d\x1e\x85now\n"
    ).encode("utf-8")
    out, _ = ground_file(tmp_path, capsys, data)
    assert [r["text"] for r in out] == [
        "pick up the red block",
        "put it on\x0cthe plate",
        "move left\u2028slowly",
        "stop\x1c\x1d\x1e\x85now",
    ]
    assert out[0]["object"] == "red_block"


def test_a_blank_line_starts_a_new_conversation(tmp_path, capsys):
    together, _ = ground_file(tmp_path, capsys, b"pick up the red block\nput it on the plate\n")
    assert together[1]["command"] == "place" and together[1]["object"] == "red_block"
    apart, _ = ground_file(tmp_path, capsys, b"pick up the red block\n\nput it on the plate\n")
    assert len(apart) == 2 and apart[1]["object"] is None
    independent, _ = ground_file(tmp_path, capsys, b"pick up the red block\nput it on the plate\n", "--independent")
    assert independent[1]["object"] is None


def test_help_says_what_a_blank_line_does(capsys):
    with pytest.raises(SystemExit):
        cli.main(["ground", "--help"])
    assert "a blank line starts a new conversation" in " ".join(capsys.readouterr().out.split())


def test_junk_lines_each_give_a_result_line(tmp_path, capsys):
    data = b"\x00\x01\x02\n" + b"x" * 10_000 + b"\npick up the \xff\xfe red block\n\x1b[31mred\x1b[0m\n"
    out, err = ground_file(tmp_path, capsys, data)
    assert len(out) == 4 and not out[1]["understood"] and "too long" in out[1]["reason"]
    assert "line 3 is not UTF-8" in err and out[2]["object"] == "red_block"


def test_a_missing_texts_file_is_one_error_line(tmp_path, capsys):
    assert cli.main(["ground", "--scenario", SCENARIO, "--texts-file", str(tmp_path / "none.txt")]) == 2
    assert capsys.readouterr().err.strip().count("\n") == 0
    assert cli.main(["ground", "--scenario", SCENARIO, "--texts-file", str(tmp_path)]) == 2
    assert "not a regular file" in capsys.readouterr().err


def test_read_texts_file_splits_on_newlines_only(tmp_path):
    path = tmp_path / "t.txt"
    path.write_bytes("a\x0cb\r\nc\u2028d\n\n\ne\n".encode())
    assert read_texts_file(path) == ([["a\x0cb", "c\u2028d"], ["e"]], [])


def test_the_gripper_is_where_the_initial_joint_positions_put_it():
    from dgg_drake.planning.commands import initial_world as planning_initial_world

    scenario = LoadScenario(filename=str(SCENARIOS_DIR / "put_cube_dont_put_on_laptop.yaml"))
    world = initial_world(scenario)
    expected = planning_initial_world(scenario).robot.X_WG  # the planner's own forward kinematics
    assert np.allclose(world.robot.X_WG.GetAsMatrix4(), expected.GetAsMatrix4(), atol=1e-9)
    assert np.linalg.norm(world.robot.X_WG.translation()) > 0.3  # not the identity pose
    # The held cube is in the gripper, not where the file put it.
    cube = world.object("cube")
    assert np.linalg.norm(cube.position - world.robot.X_WG.translation()) < 0.06
    assert np.linalg.norm(cube.position - np.array([0.7, -0.3, 0.745])) > 0.1


@settings(max_examples=examples(25), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    st.lists(
        st.one_of(
            st.text(max_size=40),
            st.sampled_from(["", " ", "\r", "\x0c", "\u2028", "\t", "pick up the red block", "put it on the plate"]),
        ),
        max_size=12,
    )
)
def test_random_files_give_one_line_per_non_blank_line(tmp_path, capsys, lines):
    data = "\n".join(lines).encode("utf-8", errors="surrogatepass")
    expected = [line for line in data.decode("utf-8", errors="replace").split("\n") if line.removesuffix("\r").strip()]
    if not expected:
        return
    out, _ = ground_file(tmp_path, capsys, data)
    assert [r["text"] for r in out] == [line.removesuffix("\r").strip() for line in expected]
