"""Calibrated confidence: the probability that a grounding is what the person meant.

The decoding objective's own marginals (inference.sum_product) are sharp on the language the
corpus generator writes and far too sharp on language it did not write. `ConfidenceCalibrator`
maps a result's evidence (those marginals, the weakest phrase-grounding correspondence, the
share of known words, how close the runner-up object is, the spelling corrections, whether the
object phrase fits other objects alike) to the probability that the reading is right, with a
logistic regression fitted on hand-written commands the generator did not write
(`calibration_data`, run by `dgg-drake calibrate`, which also prints the `cross_validate`
estimate; the shipped one is fitted on benchmarks/language_eval/calibration.yaml, dev2.yaml and
dev3.yaml).
It is saved beside the model as calibration.json (numbers only).

    calibrator = ConfidenceCalibrator().fit(X, y)      # X: (n, len(EVIDENCE)), y: 0/1
    calibrator.predict_proba(X)                        # (n,) calibrated probabilities

Follows scikit-learn's estimator contract (`__init__` stores, `fit` returns self, learned
attributes end in "_", an unfitted calibrator raises NotFittedError).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from sklearn.exceptions import NotFittedError
from sklearn.linear_model import LogisticRegression

from dgg_drake.grounding.model_io import CALIBRATION_JSON

EVIDENCE = (
    "log_outcome_marginal",  # log of the product over clauses of p(command, object, landmark, ...)
    "log_min_correspondence",  # log of the weakest p(phi = true) of any phrase's best grounding
    "attribute_disagreement",  # how much a colour/category word's own reading beats the chosen one
    "known_fraction",  # share of content words the model knows
    "runner_up_ratio",  # p(second object) / p(best object) of the object phrase, 0 without one
    "corrections",  # words the front end's spelling correction changed
    "clauses_not_grounded",  # clauses with no command or object grounding
    "ambiguous",  # 1 if the object phrase fits another object alike (the reading is one guess of several)
)
"""The evidence a result carries (GroundingResult.evidence), in the calibrator's column order."""
LOG_FLOOR = -30.0
"""Logs of probabilities are clipped here (a p of 1e-13 says no more than one of 1e-30)."""


MAX_DISAGREEMENT = 10.0
"""Attribute disagreements are clipped here (beyond it, the word plainly names something else)."""


def evidence_vector(evidence: dict) -> np.ndarray:
    """(len(EVIDENCE),) the evidence dict of a result in column order."""
    return np.array([max(float(evidence.get(name, 0.0)), LOG_FLOOR) for name in EVIDENCE])


def _design(X: np.ndarray) -> np.ndarray:
    """The regression's columns: each log-probability both as a log and as a probability (right
    readings pile up near p = 1, where the log is flat), the disagreement clipped, the rest as is.
    Chosen by 5-fold cross-validation on the dev half; C checked on the calibration set (docs/design.md)."""
    X = np.atleast_2d(np.asarray(X, dtype=float))
    log_outcome, log_correspondence, disagreement = X[:, 0], X[:, 1], X[:, 2]
    return np.column_stack(
        [
            np.exp(log_outcome),
            log_outcome,
            np.exp(log_correspondence),
            log_correspondence,
            np.minimum(disagreement, MAX_DISAGREEMENT),
            X[:, 3:],
        ]
    )


class ConfidenceCalibrator:
    """p(reading right | evidence) as a logistic regression.

    Args:
        C: Inverse L2 regularisation strength.
    """

    def __init__(self, C: float = 10.0):
        self.C = C

    def fit(self, X, y) -> ConfidenceCalibrator:
        X = np.asarray(X, dtype=float)
        y = np.asarray(y, dtype=int)
        if X.ndim != 2 or X.shape[1] != len(EVIDENCE) or len(X) != len(y):
            raise ValueError(f"X must be (n, {len(EVIDENCE)}) and y (n,), got {X.shape} and {y.shape}")
        if len(set(y.tolist())) < 2:
            raise ValueError("calibration needs both right and wrong readings among its commands")
        model = LogisticRegression(C=self.C, max_iter=5000).fit(_design(X), y)
        self.coef_ = model.coef_[0].copy()
        self.intercept_ = float(model.intercept_[0])
        self.n_samples_ = int(len(y))
        return self

    def predict_proba(self, X) -> np.ndarray:
        if not hasattr(self, "coef_"):
            raise NotFittedError("ConfidenceCalibrator is not fitted; call fit or load calibration.json")
        z = _design(X) @ self.coef_ + self.intercept_
        return 1.0 / (1.0 + np.exp(-z))

    def to_json(self) -> dict:
        return {
            "evidence": list(EVIDENCE),
            "coef": self.coef_.tolist(),
            "intercept": self.intercept_,
            "C": self.C,
            "n_samples": self.n_samples_,
        }

    @staticmethod
    def from_json(data, source: str = CALIBRATION_JSON) -> ConfidenceCalibrator:
        """The calibrator saved by to_json; a damaged file is a ValueError naming `source`."""
        if not isinstance(data, dict) or data.get("evidence") != list(EVIDENCE):
            raise ValueError(f"{source}: 'evidence' must list {list(EVIDENCE)}")
        coef, intercept, C = data.get("coef"), data.get("intercept"), data.get("C", 1.0)
        numbers = coef if isinstance(coef, list) else []
        columns = _design(np.zeros((1, len(EVIDENCE)))).shape[1]
        if len(numbers) != columns or not all(_finite(v) for v in [*numbers, intercept, C]) or C <= 0:
            raise ValueError(f"{source}: 'coef' must be {columns} finite numbers, 'intercept' finite, 'C' > 0")
        calibrator = ConfidenceCalibrator(C=float(C))
        calibrator.coef_ = np.array(coef, dtype=float)
        calibrator.intercept_ = float(intercept)
        calibrator.n_samples_ = int(data.get("n_samples", 0)) if _finite(data.get("n_samples", 0)) else 0
        return calibrator


def _finite(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def read_calibration(model_dir: Path) -> ConfidenceCalibrator | None:
    """The calibrator saved in `model_dir`, or None if it has none."""
    path = Path(model_dir) / CALIBRATION_JSON
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ValueError(f"{path}: not readable JSON ({error})") from error
    return ConfidenceCalibrator.from_json(data, str(path))


def calibration_data(grounder, items) -> tuple[np.ndarray, np.ndarray]:
    """(X, y): `grounder`'s uncalibrated evidence on evaluation items (language_eval.EvalItem),
    (n, len(EVIDENCE)), and whether each reading was right, (n,) of 0/1."""
    from dgg_drake.grounding.language_eval import score_items  # noqa: PLC0415 -- evaluation sits above

    saved, grounder.calibrator = grounder.calibrator, None
    try:
        scores = score_items(grounder, items)
    finally:
        grounder.calibrator = saved
    X = np.array([evidence_vector(s.result.evidence) for s in scores.items])
    y = np.array([s.reading_right for s in scores.items], dtype=int)
    return X, y


def cross_validate(X, y, C: float = 10.0, folds: int = 5, seed: int = 0) -> dict:
    """Out-of-fold scores of the calibrator on (X, y): what a calibration fitted on these items
    may be expected to do on items it was not fitted on (the in-sample ECE flatters it).

    Returns ECE, the ECE a perfectly calibrated model would show with the same probabilities
    (language_eval.calibrated_ece), the share of wrong readings below
    understanding.UNDERSTOOD_PROBABILITY (refused) and of right ones at or above it (acted on),
    and the out-of-fold probabilities themselves ("probability", (n,)), so that a caller can
    score a part of the items (one of several files) on its own."""
    from sklearn.model_selection import StratifiedKFold  # noqa: PLC0415 -- only the calibrate command

    from dgg_drake.grounding.language_eval import calibrated_ece, expected_calibration_error  # noqa: PLC0415
    from dgg_drake.grounding.understanding import UNDERSTOOD_PROBABILITY  # noqa: PLC0415 -- it imports this module

    X, y = np.asarray(X, dtype=float), np.asarray(y, dtype=int)
    p = np.zeros(len(y))
    for train, held in StratifiedKFold(folds, shuffle=True, random_state=seed).split(X, y):
        p[held] = ConfidenceCalibrator(C=C).fit(X[train], y[train]).predict_proba(X[held])
    return {
        "folds": folds,
        "ece": expected_calibration_error(p, y),
        "calibrated_ece": calibrated_ece(p)[0],
        "wrong_refused": float(np.mean(p[y == 0] < UNDERSTOOD_PROBABILITY)) if (y == 0).any() else float("nan"),
        "right_acted_on": float(np.mean(p[y == 1] >= UNDERSTOOD_PROBABILITY)) if (y == 1).any() else float("nan"),
        "probability": p,
    }
