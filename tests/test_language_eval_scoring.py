"""The scorer of the hand-written evaluation set compares fields the way the set defines them."""

import textwrap
from types import SimpleNamespace

import numpy as np
import pytest

from dgg_drake.grounding.language_eval import (
    EvalItem,
    expected_calibration_error,
    load_items,
    score_result,
)
from dgg_drake.world import World, pose_from_xyz_rpy_deg


def _world(speaker_yaw_deg: float) -> World:
    return SimpleNamespace(
        X_WS=pose_from_xyz_rpy_deg([1.6, 0, 1.6], [0, 0, speaker_yaw_deg]),
        robot=SimpleNamespace(X_WB=pose_from_xyz_rpy_deg([0, 0, 0])),
    )


def _result(**fields):
    base = dict(
        understood=True,
        ambiguous=False,
        probability=0.9,
        command="move",
        object=None,
        reference=None,
        relation=None,
        perspective="robot",
        negated=False,
        direction=None,
        distance_m=None,
        speed=None,
        orientation=None,
        avoid=(),
        dgg_ms=1.0,
    )
    base.update(fields)
    return SimpleNamespace(**base)


def _item(**expect):
    return EvalItem(id="x", scene=None, text="", expect=expect)


def test_a_direction_in_the_speakers_frame_is_compared_in_the_robots():
    facing_the_robot = _world(180.0)
    said_my_left = _result(direction="left", perspective="speaker")
    assert score_result(_item(direction="right"), said_my_left, facing_the_robot).fully_right
    assert not score_result(_item(direction="left"), said_my_left, facing_the_robot).fully_right
    beside_the_robot = _world(0.0)
    assert score_result(_item(direction="left"), said_my_left, beside_the_robot).fully_right


def test_a_move_toward_an_agent_is_named_by_the_robot_frame_axis_of_its_line():
    # The set's frame: the speaker faces the robot from +x ("forward = towards the speaker").
    world = SimpleNamespace(
        X_WS=pose_from_xyz_rpy_deg([1.6, 0, 1.6], [0, 0, 180.0]),
        speaker_position=np.array([1.6, 0.0, 1.6]),
        robot=SimpleNamespace(X_WB=pose_from_xyz_rpy_deg([0, 0, 0]), gripper_position=np.array([0.05, -0.15, 1.0])),
    )
    for direction, axis in [
        ("toward_speaker", "forward"),
        ("away_from_speaker", "back"),
        ("toward_robot", "back"),
        ("away_from_robot", "forward"),
    ]:
        result = _result(direction=direction)
        assert score_result(_item(direction=axis), result, world).fully_right, direction
        assert not score_result(_item(direction="left"), result, world).fully_right, direction


def test_a_relation_in_the_speakers_frame_matches_its_mirror_in_the_robots():
    world = _world(180.0)
    result = _result(command="place", relation="right_of", perspective="robot")
    assert score_result(_item(relation="left_of", perspective="speaker"), result, world).fully_right
    assert not score_result(_item(relation="left_of"), result, world).fully_right


def test_distances_match_within_tolerance_and_avoid_is_a_subset():
    world = _world(180.0)
    assert score_result(_item(distance_m=0.254), _result(distance_m=0.25), world).fully_right
    assert not score_result(_item(distance_m=0.10), _result(distance_m=0.05), world).fully_right
    assert score_result(_item(avoid=["cup"]), _result(avoid=("cup", "book")), world).fully_right
    assert not score_result(_item(avoid=["cup"]), _result(avoid=("book",)), world).fully_right


def test_refusals_and_ambiguity_count_as_right_only_when_not_acted_on():
    world = _world(180.0)
    refusal = _item(understood=False)
    assert score_result(refusal, _result(understood=False), world).fully_right
    assert score_result(refusal, _result(ambiguous=True), world).fully_right
    assert not score_result(refusal, _result(), world).fully_right
    ambiguous = _item(ambiguous=True)
    assert score_result(ambiguous, _result(ambiguous=True), world).fully_right
    assert not score_result(ambiguous, _result(understood=False), world).fully_right
    # A right reading that is not acted on is not fully right, but its reading is.
    score = score_result(_item(command="move"), _result(understood=False), world)
    assert score.reading_right and not score.fully_right and score.flagged


def test_expected_calibration_error_on_hand_computed_bins():
    assert expected_calibration_error(np.array([0.9, 0.9, 0.1, 0.1]), np.array([1, 1, 0, 0])) == pytest.approx(0.1)
    # One bin at 0.75 with half right: |0.75 - 0.5| = 0.25.
    assert expected_calibration_error(np.array([0.75, 0.75]), np.array([1, 0])) == pytest.approx(0.25)


def test_items_load_with_scene_paths_relative_to_their_file(tmp_path):
    (tmp_path / "items.yaml").write_text(
        textwrap.dedent("""
        items:
          - {id: a, scene: scenes/s.yaml, text: "pick it up", context: ["hi"], expect: {command: pick_up}}
    """)
    )
    (item,) = load_items(tmp_path / "items.yaml")
    assert item.scene == (tmp_path / "scenes" / "s.yaml").resolve()
    assert item.context == ("hi",) and item.expect == {"command": "pick_up"}
    (tmp_path / "bad.yaml").write_text("items: [{id: a}]")
    with pytest.raises(ValueError, match=r"items\[0\]"):
        load_items(tmp_path / "bad.yaml")


def test_a_pick_and_place_in_one_command_is_scored_as_one_task():
    world = _world(180.0)
    pick = _result(command="pick_up", object="cup")
    place = _result(command="place", object="cup", reference="book", relation="on")
    result = _result(command="pick_up", object="cup", clauses=(pick, place))
    assert score_result(_item(object="cup", reference="book", relation="on"), result, world).fully_right
    assert not score_result(_item(reference="plate"), result, world).fully_right
    # A main clause that names its own place keeps it.
    own = _result(command="place", object="cup", reference="plate", relation="on", clauses=(place,))
    assert score_result(_item(reference="plate"), own, world).fully_right


def test_a_negation_in_any_clause_of_the_task_is_the_negation_the_person_said():
    # "put it on the plate, not in the bowl": the task is a place with a negated place beside it.
    place = SimpleNamespace(command="place", negated=False, reference="plate", relation="on")
    not_in = SimpleNamespace(command="place", negated=True, reference="bowl", relation="in")
    both = _result(command="place", reference="plate", relation="on", avoid=("bowl",), clauses=(place, not_in))
    expect = dict(command="place", reference="plate", negated=True, avoid=["bowl"])
    assert score_result(_item(**expect), both, _world(180)).fully_right
    only_place = _result(command="place", reference="plate", relation="on", clauses=(place,))
    assert score_result(_item(**expect), only_place, _world(180)).mismatches == ("negated", "avoid")
    assert not score_result(_item(command="place", negated=False), both, _world(180)).fully_right
