"""The CLI's two functions: ground_texts (scenario file -> JSON dicts) and train_model."""

import json

import pytest

from dgg_drake.grounding.commands import ground_texts, train_model
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.paths import SCENARIOS_DIR

SCENARIO = SCENARIOS_DIR / "pick_second_green_from_your_right.yaml"


def test_ground_texts_on_a_scenario_file():
    out = ground_texts(
        str(SCENARIO),
        ["pick up the second green block from your right", "put it on the table", "xyzzy plugh"],
        None,
        None,
    )
    assert len(out) == 3
    json.dumps(out)
    assert out[0]["understood"] and out[0]["object"] == "green_3"
    # The conversation goes on: "it" is the block just picked up.
    assert out[1]["command"] == "place" and out[1]["object"] == "green_3" and out[1]["reference"] == "table"
    assert out[2]["understood"] is False


def test_ground_texts_rejects_an_unknown_held_object():
    with pytest.raises(ValueError, match="holding"):
        ground_texts(str(SCENARIO), ["put it down"], "no_such_object", None)


def test_train_model_writes_a_loadable_model(tmp_path):
    summary = train_model(60, 1, str(tmp_path / "m"), progress=False)
    assert summary["samples"] == 60 and 0.0 <= summary["test"]["accuracy"] <= 1.0
    assert summary["training_command"] == f"dgg-drake train --samples 60 --seed 1 --out {tmp_path / 'm'}"
    grounder = Grounder.load(tmp_path / "m")
    assert grounder.metadata["samples"] == 60
    with pytest.raises(ValueError, match="samples"):
        train_model(3, 0, str(tmp_path / "x"), progress=False)
