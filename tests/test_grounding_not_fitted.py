"""An unfitted grounding estimator raises scikit-learn's NotFittedError (still a RuntimeError too)."""

import numpy as np
import pytest
from sklearn.exceptions import NotFittedError

from dgg_drake.grounding.factor_model import FactorModel
from dgg_drake.grounding.latent import LatentParameterModel
from dgg_drake.grounding.tagging import Tagger


@pytest.mark.parametrize(
    "use",
    [
        lambda: FactorModel(C=0.5).pair_scores("VP", "NP", np.zeros((1, 1, 1))),
        lambda: LatentParameterModel(max_components=2).most_probable("pick_up"),
        lambda: Tagger().tag(["pick", "up", "the", "cup"]),
        lambda: Tagger().to_json(),
    ],
    ids=["factor_model", "latent_model", "tagger_tag", "tagger_to_json"],
)
def test_an_unfitted_estimator_raises_not_fitted_error(use):
    with pytest.raises(NotFittedError, match="not (fitted|trained)") as raised:
        use()
    assert isinstance(raised.value, RuntimeError)
