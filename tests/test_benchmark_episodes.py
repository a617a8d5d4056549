"""The benchmark's episode generator, ground-truth comparison and summary statistics (no Dask)."""

import dataclasses
import re
from types import SimpleNamespace

import numpy as np
import pytest

from dgg_drake.benchmark.episodes import KINDS, CommandTruth, _held_clears_table, generate_episode
from dgg_drake.benchmark.summary import failure_mode, summarise, wilson_interval
from dgg_drake.benchmark.tabletop import GRASPABLE, Table, TableObject, called_alike, scene_object
from dgg_drake.benchmark.tasks import grounding_mismatch
from dgg_drake.mapping import MAX_GRASP_WIDTH
from dgg_drake.mapping.goals import grasp_position, top_down_reach_excess
from dgg_drake.scenario import Expectation, LoadScenario, Pose, ScenarioError, box_overlap_depth
from dgg_drake.simulation import RunScenario
from dgg_drake.world import World, pose_from_xyz_rpy_deg

SEED = 7
EPISODES = 60


@pytest.fixture(scope="module")
def episodes():
    return [generate_episode(SEED, i) for i in range(EPISODES)]


def test_an_episode_depends_only_on_its_seed_and_index(episodes):
    again = [generate_episode(SEED, i) for i in reversed(range(10))][::-1]
    assert [e.scenario_yaml for e in again] == [e.scenario_yaml for e in episodes[:10]]
    assert generate_episode(SEED + 1, 3).scenario_yaml != episodes[3].scenario_yaml


def test_every_episode_is_a_valid_scenario_that_loads_back_to_itself(episodes):
    for episode in episodes[:40]:
        loaded = LoadScenario(data=episode.scenario_yaml)
        assert loaded == episode.scenario
        assert [e.text for e in loaded.language] == [c.text for c in episode.commands]


def test_episodes_cover_every_kind_with_one_to_four_commands(episodes):
    assert {e.kind for e in episodes} == set(KINDS)
    assert {len(e.commands) for e in episodes} <= {1, 2, 3, 4}
    assert {e.clutter for e in episodes} == {"cluttered", "sparse"}
    assert {e.start for e in episodes} == {"tucked", "ready", "holding"}
    assert all(3 <= e.n_objects <= 20 for e in episodes)


def _box(obj):
    X = pose_from_xyz_rpy_deg(obj.pose.xyz, obj.pose.rpy_deg)
    return X.translation(), 0.5 * np.asarray(obj.size), X.rotation().matrix()


def test_objects_rest_on_the_table_without_overlapping(episodes):
    for episode in episodes:
        s = episode.scenario
        table = s.object("table")
        top = table.pose.xyz[2] + table.size[2] / 2
        on_table = [o for o in s.objects if o.name not in ("table", s.robot.holding)]
        for obj in on_table:
            assert obj.pose.xyz[2] == pytest.approx(top + obj.size[2] / 2, abs=1e-3), (
                episode.name,
                obj.name,
            )
        for i, a in enumerate(on_table):
            for b in on_table[i + 1 :]:
                (ca, ha, ra), (cb, hb, rb) = _box(a), _box(b)
                assert box_overlap_depth((ca, cb), (ha, hb), (ra, rb)) <= 1e-9, (
                    episode.name,
                    a.name,
                    b.name,
                )


def test_every_graspable_object_fits_between_the_open_fingers(episodes):
    graspable = [o for e in episodes for o in e.scenario.objects if o.category in GRASPABLE]
    assert len(graspable) > 100
    widths = np.array([min(o.size[0], o.size[1]) for o in graspable])
    assert np.all(widths <= MAX_GRASP_WIDTH), widths.max()
    # The ranges are used up to the limit, not far inside it.
    assert widths.max() > MAX_GRASP_WIDTH - 0.003


def test_a_named_object_has_no_look_alike_but_its_pair_and_the_pair_says_whose_side(episodes):
    checked = 0
    for episode in episodes:
        objects = {o.name: o for o in episode.scenario.objects}
        for command in episode.commands:
            if command.kind not in ("pick", "correct_pick") or "one of the" in command.text:
                continue
            for name in command.objects:
                target = objects[name]
                alike = [
                    o for o in objects.values() if o.color == target.color and called_alike(o.category, target.category)
                ]
                assert len(alike) <= 2, (episode.name, command.text, [o.name for o in alike])
                if len(alike) == 2:
                    assert re.search(r"\bon your (left|right)\b", command.text), (episode.name, command.text)
                checked += 1
    assert checked > 10


def test_a_top_down_hand_reaches_every_object_to_pick(episodes):
    excess = []
    for episode in episodes:
        world = World.from_scenario(episode.scenario)
        for command in episode.commands:
            if command.kind in ("pick", "correct_pick"):
                for name in command.objects:
                    excess.append(top_down_reach_excess(grasp_position(world.object(name))[None], world)[0])
    assert len(excess) > 10 and max(excess) < 0.0, max(excess)


def test_the_ground_truth_and_the_checks_name_objects_of_the_scene(episodes):
    for episode in episodes:
        names = {o.name for o in episode.scenario.objects}
        for truth in episode.commands:
            assert set(truth.objects) <= names
            assert truth.reference is None or truth.reference in names
        e = episode.scenario.expect
        checked = [x for x in (e.pick, e.place, e.reach) if x is not None]
        assert checked, episode.name  # every episode checks an outcome, not only the absence of collisions
        assert e.collision_free


def test_a_capped_episode_drops_the_commands_said_after_its_end():
    full = next(generate_episode(SEED, i) for i in range(200) if generate_episode(SEED, i).kind == "stop")
    capped = generate_episode(SEED, full.index, max_duration=2.0)
    assert capped.scenario.duration == 2.0
    assert all(c.time <= 2.0 for c in capped.commands) and len(capped.commands) < len(full.commands)
    LoadScenario(data=capped.scenario_yaml)


def _clause(**fields):
    base = dict(
        command="pick_up",
        negated=False,
        object="red_cup_1",
        reference=None,
        relation=None,
        direction=None,
        distance_m=None,
        speed=None,
        orientation=None,
    )
    return SimpleNamespace(**(base | fields))


def _result(*clauses, understood=True):
    return SimpleNamespace(understood=understood, reason="" if understood else "unknown words", clauses=clauses)


def test_grounding_is_right_only_when_every_given_field_matches():
    truth = CommandTruth(0.0, "pick up the red cup", "pick", "pick_up", objects=("red_cup_1",))
    assert grounding_mismatch(truth, _result(_clause())) is None
    assert "object" in grounding_mismatch(truth, _result(_clause(object="red_cup_2")))
    assert "speed" in grounding_mismatch(truth, _result(_clause(speed="slow")))
    assert "not understood" in grounding_mismatch(truth, _result(_clause(), understood=False))
    assert "command" in grounding_mismatch(truth, _result(_clause(command="keep")))
    # A leading "no," read as a clause of its own does not hide the pick that follows it.
    assert grounding_mismatch(truth, _result(_clause(command="stop", negated=True, object=None), _clause())) is None
    place = CommandTruth(
        0.0,
        "put it 25 cm to the left of the cup",
        "place_distance",
        "place",
        objects=("cube",),
        reference="cup",
        relation="left_of",
        distance_m=0.25,
    )
    right = _clause(command="place", object="cube", reference="cup", relation="left_of", distance_m=0.25)
    assert grounding_mismatch(place, _result(right)) is None
    assert "distance" in grounding_mismatch(place, _result(_clause(**{**vars(right), "distance_m": 0.01})))


def test_wilson_interval_matches_its_formula_at_known_points():
    low, high = wilson_interval(5, 10)
    assert (low, high) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    assert wilson_interval(10, 10)[0] == pytest.approx(0.7225, abs=1e-4)
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_the_summary_ranks_failure_modes_and_breaks_success_down():
    rows = [
        {
            "index": 0,
            "name": "a",
            "success": True,
            "kind": "pick",
            "clutter": "sparse",
            "start": "tucked",
            "command_kinds": "pick",
            "n_objects": 4,
        },
        {
            "index": 1,
            "name": "b",
            "success": False,
            "kind": "pick",
            "clutter": "sparse",
            "start": "tucked",
            "command_kinds": "pick",
            "n_objects": 4,
            "grounding_correct": True,
            "collisions": 2,
        },
        {
            "index": 2,
            "name": "c",
            "success": False,
            "error": "RuntimeError: boom",
            "kind": "move",
            "command_kinds": "move",
            "n_objects": 12,
        },
        {
            "index": 3,
            "name": "d",
            "success": False,
            "kind": "move",
            "clutter": "cluttered",
            "start": "ready",
            "command_kinds": "move",
            "n_objects": 12,
            "collisions": 1,
        },
    ]
    summary = summarise(rows, {"seed": 0, "grounding_only": False, "max_duration": None, "episodes": 4})
    assert summary["success"]["successes"] == 1 and summary["errors"] == 1
    assert summary["by_kind"]["pick"]["rate"] == 0.5
    assert summary["failure_modes"][0] == {"mode": "collision", "episodes": 2, "example": "b"}
    assert failure_mode(rows[2]) == "error: RuntimeError"
    assert failure_mode(rows[0]) is None


def test_a_slowly_episode_checks_the_speed_only_where_the_planner_slows_the_hand(episodes):
    """The speed check holds the hand to "slowly" only where planning.timing caps its speed
    (within SLOW_NEAR_DISTANCE of an object other than the held one), and does hold it there
    over the table; a check everywhere failed episodes whose tucked arm unfolded above the robot."""
    from dgg_drake.benchmark.tabletop import start_gripper_poses
    from dgg_drake.metrics import point_to_box_distance
    from dgg_drake.planning.timing import SLOW_NEAR_DISTANCE
    from dgg_drake.world import World

    speed = [e for e in episodes if e.kind == "speed"]
    assert speed
    rng = np.random.default_rng(0)
    for episode in speed:
        limit = episode.scenario.expect.speed_limit
        world = World.from_scenario(episode.scenario, X_WG=start_gripper_poses()[episode.arm_pose])
        others = [o for o in world.objects if o.name != world.robot.holding]
        table = world.object("table")
        counted = 0
        for p in rng.uniform([-0.2, -0.8, 0.3], [1.6, 0.8, 1.6], size=(400, 3)):
            checked = limit.near is None or point_to_box_distance(p, world.object(limit.near)) <= limit.within_m
            slowed = min(point_to_box_distance(p, o) for o in others) <= SLOW_NEAR_DISTANCE
            assert not checked or slowed, (episode.name, p)
            counted += checked
        above_table = table.position + [0.0, 0.0, 0.5 * table.size[2] + 0.1]
        assert point_to_box_distance(above_table, world.object(limit.near)) <= limit.within_m
        assert 0 < counted < 400


def test_an_episode_that_asked_a_question_instead_of_acting_says_so():
    """Grounded right but found ambiguous (a question, nothing done): the failure mode names the
    question and its command, not only the check it then failed (episode 25 of seed 0 read
    "pick check failed")."""
    from dgg_drake.benchmark.tasks import _questions_asked
    from dgg_drake.simulation import OUTCOME_AMBIGUOUS, OUTCOME_APPLIED

    episode = next(e for e in (generate_episode(0, i) for i in range(40)) if e.kind == "pick_negation")
    report = {"events": [{"index": 0, "outcome": OUTCOME_APPLIED}, {"index": 1, "outcome": OUTCOME_AMBIGUOUS}]}
    asked = _questions_asked(episode, report)
    assert asked == episode.commands[1].kind == "negate_pick"
    row = {"success": False, "grounding_correct": True, "collisions": 0, "failed_checks": "pick"}
    assert failure_mode(row) == "pick check failed"
    assert failure_mode({**row, "questions_asked": asked}) == "asked a question instead of acting: negate_pick"
    assert _questions_asked(episode, {"events": report["events"][:1]}) is None


def test_an_object_held_from_the_start_clears_the_table_as_the_simulation_checks_it():
    """_held_clears_table against the simulation's own refusal of a held object in the table: a
    20 cm bottle at the ready pose, the table raised from clear to into the bottle."""
    bottle = TableObject("held_bottle", "bottle", "white", np.array([0.065, 0.065, 0.20]), np.zeros(2), 0.0)
    episode = next(
        e for e in (generate_episode(SEED, i) for i in range(200)) if e.start == "holding" and e.arm_pose == "ready"
    )
    verdicts = []
    for height in (0.55, 0.80):
        table = Table(size=np.array([0.8, 1.2, height]), center=np.array([0.95, 0.0, height / 2]), yaw=0.0)
        scenario = dataclasses.replace(
            episode.scenario,
            objects=[
                scene_object(bottle, Pose(xyz=[0.0, 0.0, 0.0])),
                dataclasses.replace(
                    episode.scenario.object("table"), size=list(table.size), pose=Pose(xyz=list(table.center))
                ),
            ],
            robot=dataclasses.replace(episode.scenario.robot, holding="held_bottle"),
            language=[],
            expect=Expectation(),
        )
        try:
            RunScenario(scenario, duration=0.01, planning_latency=0.0)
            refused = False
        except ScenarioError as error:
            refused = "held object" in str(error)
        verdicts.append((_held_clears_table(bottle, table, "ready"), refused))
    assert verdicts == [(True, False), (False, True)]
