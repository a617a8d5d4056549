"""The Hermite waypoint trajectory (the paper's Q): exactness, sampling matrices, Drake form."""

import numpy as np
import pytest

from dgg_drake.planning.trajectory import (
    HermiteTrajectory,
    hermite_sampling_matrices,
    segment_samples,
)


def random_trajectory(seed=0, num_segments=4, dofs=7):
    rng = np.random.default_rng(seed)
    times = np.cumsum(np.concatenate([[0.3], rng.uniform(0.2, 1.0, num_segments)]))
    return HermiteTrajectory(
        times, rng.normal(size=(num_segments + 1, dofs)), rng.normal(size=(num_segments + 1, dofs))
    )


def test_interpolant_passes_through_waypoints_with_their_velocities():
    trajectory = random_trajectory()
    np.testing.assert_allclose(trajectory.value(trajectory.times), trajectory.positions, atol=1e-12)
    np.testing.assert_allclose(trajectory.derivative(trajectory.times), trajectory.velocities, atol=1e-12)
    # A scalar time gives one configuration.
    assert trajectory.value(trajectory.times[2]).shape == (7,)
    np.testing.assert_allclose(trajectory.value(trajectory.times[2]), trajectory.positions[2], atol=1e-12)


def test_derivatives_match_finite_differences_inside_segments():
    trajectory = random_trajectory(seed=1)
    rng = np.random.default_rng(2)
    times = rng.uniform(trajectory.start_time() + 1e-3, trajectory.end_time() - 1e-3, 50)
    times = times[np.min(np.abs(times[:, None] - trajectory.times[None, :]), axis=1) > 1e-3]
    h = 1e-6
    numeric_velocity = (trajectory.value(times + h) - trajectory.value(times - h)) / (2 * h)
    numeric_acceleration = (trajectory.derivative(times + h) - trajectory.derivative(times - h)) / (2 * h)
    np.testing.assert_allclose(trajectory.derivative(times), numeric_velocity, atol=1e-6)
    np.testing.assert_allclose(trajectory.second_derivative(times), numeric_acceleration, atol=1e-5)


def test_cubic_samples_are_reproduced_exactly_everywhere():
    # Waypoints taken from one global cubic: its Hermite interpolant is that cubic.
    coefficients = np.array([[0.5, -1.0, 2.0, 0.3], [1.0, 0.2, -0.7, 0.05]])  # rows: dofs, c0..c3

    def cubic(t, order=0):
        powers = np.arange(4)
        factor = np.ones(4)
        for k in range(order):
            factor = factor * np.maximum(powers - k, 0)
        exponent = np.maximum(powers - order, 0)
        return (factor * np.asarray(t)[:, None] ** exponent) @ coefficients.T

    knots = np.array([0.0, 0.4, 1.1, 1.5, 2.4])
    trajectory = HermiteTrajectory(knots, cubic(knots), cubic(knots, 1))
    times = np.linspace(0.0, 2.4, 97)
    np.testing.assert_allclose(trajectory.value(times), cubic(times), atol=1e-12)
    np.testing.assert_allclose(trajectory.derivative(times), cubic(times, 1), atol=1e-11)
    np.testing.assert_allclose(trajectory.second_derivative(times), cubic(times, 2), atol=1e-10)


@pytest.mark.parametrize("order", [0, 1, 2])
def test_sampling_matrices_are_the_linear_map_from_waypoints(order):
    trajectory = random_trajectory(seed=3)
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), 33)
    Cq, Cv = hermite_sampling_matrices(trajectory.times, times, order)
    assert Cq.shape == Cv.shape == (33, trajectory.num_segments + 1)
    direct = [trajectory.value, trajectory.derivative, trajectory.second_derivative][order](times)
    np.testing.assert_allclose(Cq @ trajectory.positions + Cv @ trajectory.velocities, direct, atol=1e-12)
    # Each sample depends on the two waypoints of its own segment only.
    assert np.all(np.count_nonzero(np.abs(Cq) + np.abs(Cv), axis=1) <= 2)


def test_outside_the_interval_the_trajectory_holds_its_end_values():
    trajectory = random_trajectory(seed=4)
    np.testing.assert_allclose(trajectory.value(trajectory.end_time() + 3.0), trajectory.positions[-1])
    np.testing.assert_allclose(trajectory.value(trajectory.start_time() - 1.0), trajectory.positions[0])
    np.testing.assert_array_equal(trajectory.derivative(trajectory.end_time() + 3.0), np.zeros(7))
    np.testing.assert_array_equal(trajectory.second_derivative(-5.0), np.zeros(7))


def test_drake_piecewise_polynomial_is_the_same_curve_shifted_to_absolute_time():
    trajectory = random_trajectory(seed=5)
    t0 = 12.5
    drake_trajectory = trajectory.to_piecewise_polynomial(t0)
    assert drake_trajectory.rows() == 7
    assert drake_trajectory.start_time() == pytest.approx(t0)
    assert drake_trajectory.end_time() == pytest.approx(t0 + trajectory.duration())
    for t in np.linspace(trajectory.start_time(), trajectory.end_time(), 23):
        absolute = t - trajectory.start_time() + t0
        np.testing.assert_allclose(drake_trajectory.value(absolute).ravel(), trajectory.value(t), atol=1e-10)
        np.testing.assert_allclose(
            drake_trajectory.EvalDerivative(absolute, 1).ravel(),
            trajectory.derivative(t),
            atol=1e-9,
        )
        np.testing.assert_allclose(
            drake_trajectory.EvalDerivative(absolute, 2).ravel(),
            trajectory.second_derivative(t),
            atol=1e-8,
        )


def test_segment_samples_lie_inside_segments_and_integrate_cubics_exactly():
    knots = np.array([0.0, 0.5, 1.25, 2.0])
    samples = segment_samples(knots, 4)
    assert len(samples.times) == 3 * 4 + 1
    assert set(knots).issubset(set(np.round(samples.times, 12)))
    # Simpson's rule per segment is exact for cubics; the weights sum to the duration.
    assert samples.weights.sum() == pytest.approx(2.0)
    assert samples.weights @ (samples.times**3 - 2 * samples.times) == pytest.approx(2.0**4 / 4 - 2.0**2)


def test_invalid_waypoints_are_rejected_with_the_reason():
    with pytest.raises(ValueError, match="strictly increasing"):
        HermiteTrajectory([0.0, 1.0, 1.0], np.zeros((3, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="positions must have shape"):
        HermiteTrajectory([0.0, 1.0], np.zeros((3, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="velocities must have the shape"):
        HermiteTrajectory([0.0, 1.0], np.zeros((2, 2)), np.zeros((2, 3)))
    with pytest.raises(ValueError, match="at least 2"):
        HermiteTrajectory([0.0], np.zeros((1, 2)), np.zeros((1, 2)))
    with pytest.raises(ValueError, match="even number"):
        segment_samples([0.0, 1.0], 3)


def test_segment_hulls_bound_the_trajectory_everywhere():
    from dgg_drake.planning.trajectory import segment_hull_matrices

    trajectory = random_trajectory(seed=6, num_segments=3, dofs=4)
    maps = segment_hull_matrices(trajectory.times)

    def value(name):
        Cq, Cv = maps[name]
        return Cq @ trajectory.positions + Cv @ trajectory.velocities

    for j in range(trajectory.num_segments):
        start, end = trajectory.times[j], trajectory.times[j + 1]
        times = np.linspace(start, end, 201)
        q, qdot = trajectory.value(times), trajectory.derivative(times)
        positions = np.stack(
            [
                trajectory.positions[j],
                value("position_1")[j],
                value("position_2")[j],
                trajectory.positions[j + 1],
            ]
        )
        velocities = np.stack([trajectory.velocities[j], value("velocity_1")[j], trajectory.velocities[j + 1]])
        assert np.all(q >= positions.min(axis=0) - 1e-12) and np.all(q <= positions.max(axis=0) + 1e-12)
        assert np.all(qdot >= velocities.min(axis=0) - 1e-12)
        assert np.all(qdot <= velocities.max(axis=0) + 1e-12)
        # The hull is tight at the ends: the curve starts and ends on its control points.
        np.testing.assert_allclose(q[0], positions[0])
        np.testing.assert_allclose(qdot[-1], velocities[-1])
        np.testing.assert_allclose(
            value("acceleration_start")[j], trajectory.second_derivative(start + 1e-9), atol=1e-6
        )
        np.testing.assert_allclose(value("acceleration_end")[j], trajectory.second_derivative(end - 1e-9), atol=1e-6)
