"""Edge cases of the cost terms (dgg_drake.costs.terms) where mutmut found mutants alive (docs/evaluation.md,
Mutation testing): the speed zone's weight everywhere and at its centre, the collision term on inputs of
any shape."""

import numpy as np
import pytest

from dgg_drake.costs import terms


def test_a_speed_zone_of_radius_zero_weights_every_sample_fully():
    p = np.array([[0.1, 0.2, 0.3], [1.0, -1.0, 0.5]])
    z, dz_dp = terms.speed_zone_weights(p, [0.0, 0.0, 0.0], 0.0)
    assert z.shape == (2,) and dz_dp.shape == (2, 3)
    np.testing.assert_array_equal(z, [1.0, 1.0])
    np.testing.assert_array_equal(dz_dp, np.zeros((2, 3)))


def test_the_speed_zone_weight_has_no_gradient_at_its_centre():
    centre = np.array([0.5, 0.0, 1.0])
    p = np.array([centre, centre + [0.1, 0.0, 0.0]])
    z, dz_dp = terms.speed_zone_weights(p, centre, 0.1)
    edge = terms.SPEED_ZONE_EDGE
    assert z[0] == pytest.approx(0.5 * (1.0 - np.tanh(-0.1 / edge)))
    np.testing.assert_array_equal(dz_dp[0], np.zeros(3))  # the centre: no direction, no gradient
    np.testing.assert_allclose(dz_dp[1], [-0.5 / edge, 0.0, 0.0])  # on the edge: 1 - tanh(0)^2 = 1, along +x


def test_the_collision_term_takes_column_vectors_and_lists_alike():
    weights = np.array([[0.5], [0.25]])  # (m, 1)
    sample_index = np.array([[0], [1], [1]])  # (N, 1)
    distances = np.array([[0.01], [-0.02], [0.5]])
    value, gradient = terms.collision_cost(weights, sample_index, distances, margin=0.03)
    # 0.5 * 0.02^2 + 0.25 * 0.05^2 (the third pair is beyond the margin)
    assert value == pytest.approx(0.5 * 0.02**2 + 0.25 * 0.05**2)
    assert gradient.shape == (3,)
    np.testing.assert_allclose(gradient, [-2 * 0.5 * 0.02, -2 * 0.25 * 0.05, 0.0])
    same = terms.collision_cost([0.5, 0.25], [0, 1, 1], [0.01, -0.02, 0.5], margin=0.03)
    assert same[0] == value
    np.testing.assert_array_equal(same[1], gradient)
    assert terms.collision_cost([0.5, 0.25], [], [], margin=0.03)[0] == 0.0


def test_one_repulsion_source_costs_and_none_costs_nothing():
    p = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0]])
    value, gradient = terms.repulsion_cost([1.0, 0.5], p, [[0.0, 0.0, 0.0]], constant=10.0)
    assert value == pytest.approx(1.0 + 0.5 * np.exp(-3.0))
    assert gradient.shape == (2, 3)
    np.testing.assert_array_equal(gradient[0], np.zeros(3))  # at the source itself: the peak, no gradient
    np.testing.assert_allclose(gradient[1], [-10.0 * np.exp(-3.0) * 0.5, 0.0, 0.0])
    value, gradient = terms.repulsion_cost([1.0, 0.5], p, np.zeros((0, 3)), constant=10.0)
    assert value == 0.0 and gradient.shape == (2, 3) and not gradient.any()


def test_the_upvector_target_is_normalised():
    n_up = np.array([[0.0, np.sin(0.3), np.cos(0.3)]])
    unit = terms.upvector_cost([1.0], n_up, [0.0, 0.0, 1.0])
    scaled = terms.upvector_cost([1.0], n_up, [0.0, 0.0, 2.5])
    assert unit[0] == pytest.approx(0.09) and scaled[0] == pytest.approx(unit[0])
    np.testing.assert_allclose(scaled[1], unit[1])
