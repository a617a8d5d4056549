"""The expect checks and the paper's metrics, on hand-made runs."""

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.metrics import evaluate_expectations, point_to_box_distance, rests_on, tilt_deg
from dgg_drake.world import WorldObject

FIELDS = """
name: t
duration: 3.0
language: [{time: 0.5, text: "put the cube on the table"}]
expect:
  place: {object: cube, on: table, near: [0.7, -0.1, 0.745], within_m: 0.05}
  avoid: [laptop]
  upright: {tolerance_deg: 10}
  speed_limit: {max_mps: 0.3}
"""
OBJECTS = (
    "{name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}",
    "{name: laptop, category: laptop, color: gray, size: [0.33, 0.23, 0.02], pose: {xyz: [0.8, 0.2, 0.73]}}",
)


@pytest.fixture
def run(scene_yaml, hand_made_run):
    """run(speeds, holding, cube_positions) -> (scenario, worlds) at 0.1 s steps: the cube at each
    position, the gripper 3 cm above it, moving at the given speeds."""

    def worlds_along(speeds, holding, cube_positions):
        gripper = [np.asarray(p) + [0, 0, 0.03] for p in cube_positions]
        cubes = [{"cube": p} for p in cube_positions]
        return hand_made_run(scene_yaml(FIELDS, *OBJECTS), gripper, speeds, holding, cubes)

    return worlds_along


def test_a_good_place_passes_every_check(run):
    n = 30
    path = np.linspace([0.3, -0.2, 0.9], [0.7, -0.1, 0.745], 20).tolist() + [[0.7, -0.1, 0.745]] * 10
    speeds = [0.2] * 19 + [0.0] * 11
    holding = ["cube"] * 20 + [None] * 10
    scenario, worlds = run(speeds, holding, path)
    result = evaluate_expectations(scenario, worlds, {"laptop": 0.2}, collisions=0)
    assert result["success"], result["checks"]
    assert result["completion_time_s"] == pytest.approx(2.0)
    assert result["duration_s"] == pytest.approx(1.5)  # from the first command at 0.5 s
    assert result["smoothness"] > 0
    assert len(worlds) == n


def test_each_failure_is_reported(run):
    path = [[0.7, -0.1, 0.9]] * 30  # released in the air, not on the table
    speeds = [0.5] * 30  # too fast, and never at rest
    scenario, worlds = run(speeds, ["cube"] * 10 + [None] * 20, path)
    result = evaluate_expectations(scenario, worlds, {"laptop": 0.01}, collisions=2)
    checks = result["checks"]
    assert not result["success"]
    assert not checks["place"]["ok"] and checks["place"]["on"] is False
    assert not checks["avoid"]["ok"] and checks["avoid"]["closest_m"]["laptop"] == 0.01
    assert not checks["speed_limit"]["ok"] and checks["speed_limit"]["max_speed_mps"] == pytest.approx(0.5)
    assert not checks["collision_free"]["ok"]
    assert not checks["complete_before_end"]["ok"] and result["duration_s"] is None


def test_tilted_held_object_fails_upright(run):
    scenario, worlds = run([0.0] * 5, ["cube"] * 5, [[0.7, -0.1, 0.9]] * 5)
    tilted = RigidTransform(RigidTransform().rotation().MakeXRotation(np.radians(30)), [0.7, -0.1, 0.9])
    worlds[2] = worlds[2].with_object_poses({"cube": tilted})
    checks = evaluate_expectations(scenario, worlds, {}, collisions=0)["checks"]
    assert checks["upright"]["worst_tilt_deg"] == pytest.approx(30.0)
    assert not checks["upright"]["ok"]


def test_geometry_helpers():
    box = WorldObject("b", "box", "red", np.array([0.2, 0.2, 0.2]), RigidTransform([1.0, 0, 0]))
    assert point_to_box_distance([1.0, 0, 0], box) == 0.0
    assert point_to_box_distance([1.4, 0, 0], box) == pytest.approx(0.3)
    assert point_to_box_distance([1.4, 0.4, 0], box) == pytest.approx(np.hypot(0.3, 0.3))
    on_top = WorldObject("c", "cube", "red", np.array([0.05] * 3), RigidTransform([1.0, 0, 0.125]))
    assert rests_on(on_top, box)
    assert not rests_on(on_top.with_pose(RigidTransform([1.0, 0, 0.2])), box)
    assert not rests_on(on_top.with_pose(RigidTransform([1.3, 0, 0.125])), box)


def test_upright_counts_from_the_first_upright_moment_and_fails_if_never_upright(run):
    scenario, worlds = run([0.0] * 5, ["cube"] * 5, [[0.7, -0.1, 0.9]] * 5)
    tilted = RigidTransform(RigidTransform().rotation().MakeXRotation(np.radians(60)), [0.7, -0.1, 0.9])
    # Held tilted from the start (as a tucked arm holds a cup), righted at the third sample, kept upright.
    started_tilted = [w.with_object_poses({"cube": tilted}) if i < 2 else w for i, w in enumerate(worlds)]
    checks = evaluate_expectations(scenario, started_tilted, {}, collisions=0)["checks"]
    assert checks["upright"]["ok"] and checks["upright"]["worst_tilt_deg"] == pytest.approx(0.0, abs=1e-9)
    assert checks["upright"]["upright_from_s"] == started_tilted[2].time
    # Never upright while held: not a pass, and the worst tilt is reported.
    never = [w.with_object_poses({"cube": tilted}) for w in worlds]
    checks = evaluate_expectations(scenario, never, {}, collisions=0)["checks"]
    assert not checks["upright"]["ok"] and checks["upright"]["upright_from_s"] is None
    assert checks["upright"]["worst_tilt_deg"] == pytest.approx(60.0)


def test_an_object_held_upside_down_is_not_upright(run):
    scenario, worlds = run([0.0] * 3, ["cube"] * 3, [[0.7, -0.1, 0.9]] * 3)
    flipped = RigidTransform(RigidTransform().rotation().MakeXRotation(np.pi), [0.7, -0.1, 0.9])
    assert tilt_deg(worlds[0].with_object_poses({"cube": flipped})) == pytest.approx(180.0)
    upright_then_flipped = [worlds[0], *(w.with_object_poses({"cube": flipped}) for w in worlds[1:])]
    checks = evaluate_expectations(scenario, upright_then_flipped, {}, collisions=0)["checks"]
    assert not checks["upright"]["ok"] and checks["upright"]["worst_tilt_deg"] == pytest.approx(180.0)
