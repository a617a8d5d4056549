"""The human-style language evaluation set (benchmarks/language_eval/) stays well-formed."""

import importlib.util
import shutil
import sys
from pathlib import Path

import pytest
import yaml

EVAL_DIR = Path(__file__).resolve().parents[1] / "benchmarks" / "language_eval"


def _module(name):
    spec = importlib.util.spec_from_file_location(f"language_eval_{name}", EVAL_DIR / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


check_items = _module("check_items")
split = _module("split")


def test_every_scene_loads_and_every_item_is_well_formed():
    report = check_items.check()
    assert report.problems == []


def test_both_halves_are_large_and_cover_cluttered_scenes():
    report = check_items.check()
    for half in ("dev", "test"):
        scenes = report.scenes[half]
        assert report.items[half] >= 150, half
        assert len(scenes) >= 10, half
        assert len(scenes & report.cluttered) >= 4, half


def test_the_halves_are_what_the_seeded_split_gives():
    assert split.check() == []


@pytest.mark.parametrize("name", ["calibration", "dev2", "dev3", "dev4", "dev5"])
def test_the_calibration_set_is_well_formed_and_apart_from_the_halves(name):
    """calibration.yaml (it only fits the confidence) and dev2.yaml ... dev5.yaml pass the halves' item and
    scene checks."""
    from dgg_drake.scenario import LoadScenario

    items = yaml.safe_load((EVAL_DIR / f"{name}.yaml").read_text(encoding="utf-8"))["items"]
    problems, names, cluttered = [], {}, set()
    for item in items:
        if item["scene"] not in names:
            scenario = LoadScenario(filename=EVAL_DIR / item["scene"])
            names[item["scene"]] = {o.name for o in scenario.objects}
            problems += [f"{item['scene']}: {p}" for p in check_items.scene_problems(scenario)]
            if check_items.is_cluttered(scenario):
                cluttered.add(item["scene"])
        problems += check_items.item_problems(item, names[item["scene"]])
    assert problems == []
    ids = [item["id"] for item in items]
    assert len(set(ids)) == len(ids) >= 220
    halves = {
        item["id"]
        for half in ("dev", "test")
        for item in yaml.safe_load((EVAL_DIR / f"{half}.yaml").read_text(encoding="utf-8"))["items"]
    }
    shared = set(ids) & halves
    assert not shared
    assert len(names) >= 10 and len(cluttered) >= 4


def test_the_checks_catch_broken_items(tmp_path):
    """A wrong object name, a YAML-1.1 `on` read as true, an unknown command, an id twice."""
    shutil.copytree(EVAL_DIR / "scenes", tmp_path / "scenes")
    scene = "scenes/clutter_landmarks.yaml"
    base = {"voice": "plain", "tags": ["placement"], "holding": None, "context": []}
    base["text"] = "put it on the plate"
    dev = [
        {"id": "x-1", "scene": scene, **base, "expect": {"object": "k99"}},
        {"id": "x-2", "scene": scene, **base, "expect": {"relation": True}},
    ]
    test = [{"id": "x-1", "scene": scene, **base, "expect": {"command": "grab"}}]
    for half, items in (("dev", dev), ("test", test)):
        (tmp_path / f"{half}.yaml").write_text(yaml.safe_dump({"items": items}, sort_keys=False))
    problems = "\n".join(check_items.check(tmp_path).problems)
    assert "item 'x-1'.expect.object: 'k99' names no object" in problems
    assert "item 'x-2'.expect.relation: True is not one of" in problems
    assert "item 'x-1'.expect.command: 'grab' is not one of" in problems
    assert "item 'x-1' appears in both halves" in problems


def test_the_scene_checks_catch_overlapping_and_floating_objects(tmp_path):
    # The scenario loader itself now refuses both (dgg_drake/scenario.py), before check_items sees them.
    from dgg_drake.scenario import LoadScenario, ScenarioError

    for change, message in (
        (lambda scene: scene["objects"][1]["pose"].update(xyz=[0.85, 0.0, 0.745]), "'red_block'.*overlap"),
        (lambda scene: scene["objects"][2]["pose"]["xyz"].__setitem__(2, 0.9), "green_block"),
    ):
        scene = yaml.safe_load((EVAL_DIR / "scenes" / "simple_two_blocks.yaml").read_text())
        change(scene)  # red_block inside the box; green_block in the air
        path = tmp_path / "broken.yaml"
        path.write_text(yaml.safe_dump(scene, sort_keys=False))
        with pytest.raises(ScenarioError, match=message):
            LoadScenario(filename=path)
