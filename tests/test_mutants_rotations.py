"""The rotation vectors of the cost terms (dgg_drake.costs.terms) where mutmut found mutants alive
(docs/evaluation.md, Mutation testing): tiny rotations, checked relative to their size (the orientation
cost's gradient near its goal)."""

import numpy as np
import pytest

from dgg_drake.costs import terms

AXIS = np.array([0.0, 0.6, 0.8])


def _rotation(axis, angle):
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * K @ K


@pytest.mark.parametrize("angle", [1e-7, 1e-10])
def test_the_rotation_vector_of_a_tiny_rotation_is_its_axis_times_its_angle(angle):
    r = terms.rotation_vectors(_rotation(AXIS, angle)[None])[0]
    np.testing.assert_allclose(r, angle * AXIS, rtol=1e-6, atol=1e-9 * angle)
