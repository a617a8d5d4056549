"""`dgg-drake calibrate`: the shipped calibration is the fit of the shipped model on the calibration set and
the second and third dev sets (benchmarks/language_eval/calibration.yaml, dev2.yaml and dev3.yaml, written
apart from both halves),
and the test half is never fitted on, alone or among other files."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from dgg_drake.cli import main
from dgg_drake.paths import DEFAULT_GROUNDING_MODEL_DIR as DEFAULT_MODEL_DIR

EVAL_DIR = Path(__file__).resolve().parents[1] / "benchmarks" / "language_eval"


FITTED_ON = ("calibration.yaml", "dev2.yaml", "dev3.yaml")
FITTED_ITEMS = 268 + 331 + 381


def test_the_shipped_calibration_is_the_shipped_model_fitted_on_the_calibration_and_dev_sets(tmp_path, capsys):
    model = tmp_path / "model"
    shutil.copytree(DEFAULT_MODEL_DIR, model)
    (model / "calibration.json").unlink()
    items = [str(EVAL_DIR / name) for name in FITTED_ON]
    assert main(["calibrate", "--items", *items, "--model", str(model)]) == 0
    refitted = json.loads((model / "calibration.json").read_text())
    shipped = json.loads((Path(DEFAULT_MODEL_DIR) / "calibration.json").read_text())
    # A retrained model with a stale calibration fails here: recalibrate after every retrain.
    np.testing.assert_allclose(refitted["coef"], shipped["coef"], rtol=1e-6, atol=1e-8)
    assert refitted["evidence"] == shipped["evidence"]
    assert refitted["n_samples"] == shipped["n_samples"] == FITTED_ITEMS
    out = capsys.readouterr().out
    assert f"cross-validated on {FITTED_ITEMS} items" in out
    # Each file's share of the out-of-fold probabilities is scored on its own too.
    for share in ("calibration.yaml: 268 items", "dev2.yaml: 331 items", "dev3.yaml: 381 items"):
        assert f"{share}, out-of-fold ECE" in out, share


@pytest.mark.parametrize("names", [["test.yaml"], ["calibration.yaml", "test.yaml"]])
def test_the_test_half_is_refused_and_the_model_left_as_it_was(tmp_path, capsys, names):
    model = tmp_path / "model"
    shutil.copytree(DEFAULT_MODEL_DIR, model)
    before = (model / "calibration.json").read_bytes()
    items = [str(EVAL_DIR / name) for name in names]
    assert main(["calibrate", "--items", *items, "--model", str(model)]) == 2
    assert "never fitted on" in capsys.readouterr().err
    assert (model / "calibration.json").read_bytes() == before
