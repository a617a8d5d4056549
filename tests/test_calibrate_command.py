"""`dgg-drake calibrate`: the shipped calibration is the fit of the shipped model on the calibration set
(benchmarks/language_eval/calibration.yaml, written apart from both halves and never tuned on), and the test
half is never fitted on."""

import json
import shutil
from pathlib import Path

import numpy as np

from dgg_drake.cli import main
from dgg_drake.paths import DEFAULT_GROUNDING_MODEL_DIR as DEFAULT_MODEL_DIR

EVAL_DIR = Path(__file__).resolve().parents[1] / "benchmarks" / "language_eval"


def test_the_shipped_calibration_is_the_shipped_model_fitted_on_the_calibration_set(tmp_path, capsys):
    model = tmp_path / "model"
    shutil.copytree(DEFAULT_MODEL_DIR, model)
    (model / "calibration.json").unlink()
    assert main(["calibrate", "--items", str(EVAL_DIR / "calibration.yaml"), "--model", str(model)]) == 0
    refitted = json.loads((model / "calibration.json").read_text())
    shipped = json.loads((Path(DEFAULT_MODEL_DIR) / "calibration.json").read_text())
    # A retrained model with a stale calibration fails here: recalibrate after every retrain.
    np.testing.assert_allclose(refitted["coef"], shipped["coef"], rtol=1e-6, atol=1e-8)
    assert refitted["n_samples"] == shipped["n_samples"] == 268
    assert "cross-validated on 268 items" in capsys.readouterr().out


def test_the_test_half_is_refused_and_the_model_left_as_it_was(tmp_path, capsys):
    model = tmp_path / "model"
    shutil.copytree(DEFAULT_MODEL_DIR, model)
    before = (model / "calibration.json").read_bytes()
    assert main(["calibrate", "--items", str(EVAL_DIR / "test.yaml"), "--model", str(model)]) == 2
    assert "never fitted on" in capsys.readouterr().err
    assert (model / "calibration.json").read_bytes() == before
