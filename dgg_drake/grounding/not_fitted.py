"""`ModelNotFittedError`: what a grounding estimator raises when it is used before `fit` (or `train`).

It is scikit-learn's `NotFittedError` (the convention: a ValueError and an AttributeError), and also
a RuntimeError, which these estimators raised before, so callers that catch either keep working.
"""

from __future__ import annotations

from sklearn.exceptions import NotFittedError


class ModelNotFittedError(NotFittedError, RuntimeError):
    """An estimator (FactorModel, LatentParameterModel, Tagger) was used before it was fitted."""
