"""The scenario checks (dgg_drake.metrics.evaluate_expectations) at their boundaries, on hand-made runs:
the mutants mutmut found alive (docs/evaluation.md, Mutation testing) each change one of these values."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from dgg_drake import metrics
from dgg_drake.metrics import REST_SPEED, completion_time, evaluate_expectations, rests_on, tilt_deg
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World, WorldObject

SCENE = """
name: t
duration: 3.0
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
  - {name: laptop, category: laptop, color: gray, size: [0.3, 0.2, 0.02], pose: {xyz: [0.8, 0.3, 0.73]}}
language: [{time: 0.5, text: "put the cube on the table"}]
"""
HAND = np.array([0.5, -0.2, 1.0])


def _scenario(expect: str):
    return LoadScenario(data=SCENE + "expect: " + expect + "\n")


def _worlds(scenario, speeds, holding=None, cube_rpy=(0.0, 0.0, 0.0), dt=0.1):
    """Worlds at `dt` steps, the hand still at HAND moving along +x at `speeds`; a held cube hangs
    3 cm below it, turned by `cube_rpy` [rad]."""
    base = World.from_scenario(scenario)
    out = []
    for i, speed in enumerate(speeds):
        robot = dataclasses.replace(
            base.robot, X_WG=RigidTransform(HAND), V_WG=np.array([0, 0, 0, speed, 0, 0.0]), holding=holding
        )
        world = base
        if holding == "cube":
            world = base.with_object_poses({"cube": RigidTransform(RollPitchYaw(cube_rpy), HAND - [0, 0, 0.03])})
        out.append(dataclasses.replace(world, robot=robot, time=dt * i))
    return out


def _box(name, size, xyz):
    return WorldObject(name, "box", "white", np.array(size, float), RigidTransform(np.array(xyz, float)))


def test_a_tilt_exactly_at_the_tolerance_and_a_speed_exactly_at_the_limit_pass():
    scenario = _scenario(
        "{upright: {tolerance_deg: 10}, speed_limit: {max_mps: 0.1}, collision_free: false, complete_before_end: false}"
    )
    worlds = _worlds(scenario, [0.0, 0.07, 0.05], holding="cube", cube_rpy=(0.2, 0.0, 0.0))
    tilt = tilt_deg(worlds[0])
    assert tilt == pytest.approx(np.degrees(0.2))
    exact = dataclasses.replace(
        scenario.expect,
        upright=dataclasses.replace(scenario.expect.upright, tolerance_deg=tilt),
        speed_limit=dataclasses.replace(scenario.expect.speed_limit, max_mps=0.07),
    )
    checks = evaluate_expectations(dataclasses.replace(scenario, expect=exact), worlds, {}, collisions=0)["checks"]
    assert checks["upright"]["ok"] and checks["upright"]["worst_tilt_deg"] == tilt
    assert checks["speed_limit"]["ok"] and checks["speed_limit"]["max_speed_mps"] == 0.07
    a_bit_less = dataclasses.replace(
        exact,
        upright=dataclasses.replace(exact.upright, tolerance_deg=tilt * (1 - 1e-9)),
        speed_limit=dataclasses.replace(exact.speed_limit, max_mps=0.07 * (1 - 1e-9)),
    )
    checks = evaluate_expectations(dataclasses.replace(scenario, expect=a_bit_less), worlds, {}, collisions=0)["checks"]
    assert not checks["upright"]["ok"] and not checks["speed_limit"]["ok"]


def test_the_tilt_of_an_upright_object_whose_rotation_has_rounding_error_is_zero():
    # z_z = 1 + 2 eps, as a product of rotations can give: the tilt is 0 degrees, not NaN.
    R = np.eye(3)
    R[2, 2] = 1.0 + 4.4e-16
    world = _worlds(_scenario("{collision_free: false}"), [0.0], holding="cube")[0]
    cube = world.object("cube")
    tilted = dataclasses.replace(cube, X_WO=RigidTransform(RotationMatrix(R), cube.position))
    assert tilted.X_WO.rotation().matrix()[2, 2] > 1.0
    world = dataclasses.replace(world, objects=tuple(tilted if o.name == "cube" else o for o in world.objects))
    assert tilt_deg(world) == 0.0


def test_an_object_the_monitor_never_measured_was_kept_away_from_and_has_no_distance():
    scenario = _scenario("{avoid: [laptop, cube], avoid_distance_m: 0.1, collision_free: false}")
    worlds = _worlds(scenario, [0.0, 0.0])
    check = evaluate_expectations(scenario, worlds, {"cube": 0.25}, collisions=0)["checks"]["avoid"]
    assert check == {"ok": True, "closest_m": {"laptop": None, "cube": 0.25}, "tested": True}


def test_undisturbed_lists_what_moved_and_fails_only_on_what_may_not_move():
    scenario = _scenario("{collision_free: false, complete_before_end: false, may_disturb: [laptop]}")
    worlds = _worlds(scenario, [0.0, 0.0, 0.0])
    pushed = worlds[-1].with_object_poses(
        {"laptop": RigidTransform([0.8, 0.35, 0.73]), "cube": RigidTransform([0.7, -0.3, 0.745])}
    )
    worlds[-1] = pushed
    result = evaluate_expectations(scenario, worlds, {}, collisions=0, failed_grasps=[])
    assert result["checks"]["undisturbed"] == {
        "ok": True,
        "disturbed": ["laptop"],
        "may_disturb": ["laptop"],
        "tested": True,
    }
    assert result["success"] is True and "grasps" not in result["checks"]
    strict = dataclasses.replace(scenario, expect=dataclasses.replace(scenario.expect, may_disturb=[]))
    result = evaluate_expectations(strict, worlds, {}, collisions=0, failed_grasps=[])
    assert result["checks"]["undisturbed"] == {"ok": False, "disturbed": ["laptop"], "may_disturb": [], "tested": True}
    assert result["success"] is False
    # Kinematic objects (failed_grasps None) cannot be bumped: no such check.
    assert "undisturbed" not in evaluate_expectations(strict, worlds, {}, collisions=0)["checks"]


def test_a_grasp_that_held_nothing_fails_the_run():
    scenario = _scenario("{collision_free: false, complete_before_end: false}")
    worlds = _worlds(scenario, [0.0, 0.0])
    result = evaluate_expectations(scenario, worlds, {}, collisions=0, failed_grasps=["cube"])
    assert result["checks"]["grasps"] == {"ok": False, "failed": ["cube"], "tested": True}
    assert result["checks"]["undisturbed"]["ok"] is True
    assert result["success"] is False


def test_a_run_at_rest_over_its_last_two_samples_completed_before_its_end():
    scenario = _scenario("{collision_free: false, complete_before_end: true}")
    worlds = _worlds(scenario, [0.3, 0.0, 0.0])
    check = evaluate_expectations(scenario, worlds, {}, collisions=0)["checks"]["complete_before_end"]
    assert check == {"ok": True, "completion_time_s": pytest.approx(0.1), "tested": True}


def test_rest_means_at_most_the_rest_speed():
    scenario = _scenario("{collision_free: false}")
    worlds = _worlds(scenario, [0.3, REST_SPEED, 0.0])
    assert np.linalg.norm(worlds[1].robot.V_WG[3:]) == REST_SPEED
    assert completion_time(worlds) == pytest.approx(0.1)
    worlds = _worlds(scenario, [0.3, REST_SPEED * (1 + 1e-9), 0.0])
    assert completion_time(worlds) == pytest.approx(0.2)


def test_an_object_exactly_the_support_tolerance_above_its_support_rests_on_it(monkeypatch):
    # Numbers exact in binary: a 0.25 m tolerance, a support top at 1 m, a bottom at 1.25 m.
    monkeypatch.setattr(metrics, "SUPPORT_TOLERANCE", 0.25)
    support = _box("support", [2.0, 2.0, 2.0], [0.0, 0.0, 0.0])
    assert rests_on(_box("block", [0.5, 0.5, 0.5], [0.0, 0.0, 1.5]), support)
    assert not rests_on(_box("block", [0.5, 0.5, 0.5], [0.0, 0.0, 1.5 + 2**-20]), support)


def _moved(world, poses):
    return world.with_object_poses({name: RigidTransform(RotationMatrix(R), xyz) for name, (R, xyz) in poses.items()})


LAPTOP_XYZ = np.array([0.8, 0.3, 0.73])
TIPPED = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # its up axis exactly along +x


def test_disturbed_compares_the_first_and_the_last_sample_and_skips_only_what_was_held():
    scenario = _scenario("{collision_free: false}")
    worlds = _worlds(scenario, [0.0, 0.0, 0.0])
    # The laptop slid 5 cm between the first two samples; the cube (first in the scene) was held at one.
    worlds[1] = _moved(worlds[1], {"laptop": (np.eye(3), LAPTOP_XYZ + [0.05, 0, 0])})
    worlds[2] = _moved(worlds[2], {"laptop": (np.eye(3), LAPTOP_XYZ + [0.05, 0, 0])})
    worlds[1] = dataclasses.replace(worlds[1], robot=dataclasses.replace(worlds[1].robot, holding="cube"))
    worlds[2] = _moved(worlds[2], {"cube": (np.eye(3), [0.5, 0.0, 0.745])})
    assert metrics.disturbed_objects(worlds) == ["laptop"]


def test_an_object_tipped_over_or_flipped_in_place_was_disturbed(monkeypatch):
    scenario = _scenario("{collision_free: false}")
    first, last = _worlds(scenario, [0.0, 0.0])
    assert metrics.disturbed_objects([first, _moved(last, {"laptop": (TIPPED, LAPTOP_XYZ)})]) == ["laptop"]
    flipped = np.diag([1.0, -1.0, -1.0 - 4.4e-16])  # upside down, with a rounding error past -1
    assert metrics.disturbed_objects([first, _moved(last, {"laptop": (flipped, LAPTOP_XYZ)})]) == ["laptop"]
    # Exactly at the limits is not disturbed (limits exact in binary: 90 deg, 0.25 m).
    monkeypatch.setattr(metrics, "DISTURB_TILT_DEG", 90.0)
    monkeypatch.setattr(metrics, "DISTURB_DISTANCE", 0.25)
    assert metrics.disturbed_objects([first, _moved(last, {"laptop": (TIPPED, LAPTOP_XYZ)})]) == []
    slid = LAPTOP_XYZ + [0.25, 0.0, 0.0]
    assert np.linalg.norm(slid - LAPTOP_XYZ) == 0.25
    assert metrics.disturbed_objects([first, _moved(last, {"laptop": (np.eye(3), slid)})]) == []
