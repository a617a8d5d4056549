"""logsumexp (dgg_drake.grounding.inference) where mutmut found mutants alive (docs/evaluation.md,
Mutation testing): each row shifted by its own peak, and the shape of a one-row result."""

import numpy as np

from dgg_drake.grounding.inference import logsumexp


def test_each_row_is_shifted_by_its_own_peak():
    # A row 1000 below another: shifted by the other's peak, its terms would underflow to log(0).
    x = np.array([[-1000.0, -1000.0], [0.0, np.log(3.0)]])
    np.testing.assert_allclose(logsumexp(x, axis=1), [-1000.0 + np.log(2.0), np.log(4.0)])
    np.testing.assert_allclose(logsumexp(x.T, axis=0), [-1000.0 + np.log(2.0), np.log(4.0)])


def test_a_reduced_axis_leaves_the_other_axes_even_of_length_one():
    assert logsumexp(np.zeros((1, 3)), axis=1).shape == (1,)
    np.testing.assert_allclose(logsumexp(np.zeros((1, 3)), axis=1), [np.log(3.0)])
    assert logsumexp(np.zeros((2, 1)), axis=0).shape == (1,)
