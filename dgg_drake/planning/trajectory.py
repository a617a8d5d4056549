"""The paper's waypoint trajectory Q = [q_0..q_n; q'_0..q'_n; t_0..t_n], cubic Hermite segments.

Between two waypoints (t_j, q_j, q'_j) and (t_{j+1}, q_{j+1}, q'_{j+1}) the configuration is the
cubic Hermite interpolant. With h = t_{j+1} - t_j and s = (t - t_j) / h in [0, 1]:

    q(t) = h00(s) q_j + h10(s) h q'_j + h01(s) q_{j+1} + h11(s) h q'_{j+1}
    h00 = 2s^3 - 3s^2 + 1,  h10 = s^3 - 2s^2 + s,  h01 = -2s^3 + 3s^2,  h11 = s^3 - s^2.

So q(t), q'(t) and q''(t) at any fixed time are LINEAR in the waypoints: for sample times t_s,

    q^(k)(t_s) = Cq[s, :] @ positions + Cv[s, :] @ velocities        (k = 0, 1, 2)

with coefficient matrices (Cq, Cv) of shape (num_samples, n + 1) that depend only on the knot times.
Those "sampling matrices" let a cost or constraint on sampled configurations be written in terms of
the waypoint decision variables with a constant linear map, which is what keeps the optimiser cheap.

Times are in seconds, positions in the joints' units (rad or m), velocities per second. Outside
[t_0, t_n] the trajectory holds its end values and its derivatives are zero.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.trajectories import PiecewisePolynomial


def _as_sample_times(t) -> tuple[np.ndarray, bool]:
    t_array = np.asarray(t, dtype=float)
    return t_array.reshape(-1), t_array.ndim == 0


def hermite_sampling_matrices(
    knot_times: np.ndarray, sample_times, derivative_order: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """The linear map from waypoints to the trajectory (or a derivative) at sample times.

    Args:
        knot_times: (n + 1,) strictly increasing waypoint times t_0..t_n [s].
        sample_times: (m,) times to sample [s]; values outside [t_0, t_n] are clamped (and give zero
            derivatives).
        derivative_order: 0 for q, 1 for q', 2 for q''.

    Returns:
        (Cq, Cv), each (m, n + 1), such that q^(k)(t_s) = Cq[s] @ positions + Cv[s] @ velocities for
        positions and velocities of shape (n + 1, d).
    """
    if derivative_order not in (0, 1, 2):
        raise ValueError(f"derivative_order must be 0, 1 or 2, got {derivative_order}")
    knot_times = np.asarray(knot_times, dtype=float)
    t, _ = _as_sample_times(sample_times)
    num_knots = len(knot_times)
    outside = (t < knot_times[0]) | (t > knot_times[-1])
    t_clamped = np.clip(t, knot_times[0], knot_times[-1])
    # Segment index j with t_j <= t <= t_{j+1}; the last knot belongs to the last segment.
    segment = np.clip(np.searchsorted(knot_times, t_clamped, side="right") - 1, 0, num_knots - 2)
    h = knot_times[segment + 1] - knot_times[segment]
    s = (t_clamped - knot_times[segment]) / h
    if derivative_order == 0:
        h00 = 2 * s**3 - 3 * s**2 + 1
        h10 = (s**3 - 2 * s**2 + s) * h
        h01 = -2 * s**3 + 3 * s**2
        h11 = (s**3 - s**2) * h
    elif derivative_order == 1:
        h00 = (6 * s**2 - 6 * s) / h
        h10 = 3 * s**2 - 4 * s + 1
        h01 = (-6 * s**2 + 6 * s) / h
        h11 = 3 * s**2 - 2 * s
    else:
        h00 = (12 * s - 6) / h**2
        h10 = (6 * s - 4) / h
        h01 = (-12 * s + 6) / h**2
        h11 = (6 * s - 2) / h
    rows = np.arange(len(t))
    Cq = np.zeros((len(t), num_knots))
    Cv = np.zeros((len(t), num_knots))
    Cq[rows, segment] = h00
    Cq[rows, segment + 1] = h01
    Cv[rows, segment] = h10
    Cv[rows, segment + 1] = h11
    if derivative_order > 0:
        Cq[outside] = 0.0
        Cv[outside] = 0.0
    return Cq, Cv


def segment_hull_matrices(knot_times: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Linear maps from the waypoints to per-segment quantities that bound the whole trajectory.

    On segment j (h = t_{j+1} - t_j) the cubic is a Bezier curve with control points q_j,
    q_j + h q'_j / 3, q_{j+1} - h q'_{j+1} / 3, q_{j+1}, and its derivative a quadratic Bezier
    curve with control points q'_j, 3 (q_{j+1} - q_j) / h - q'_j - q'_{j+1}, q'_{j+1}. A Bezier
    curve stays in the convex hull of its control points, so bounding these (and the waypoints) bounds q(t) and
    q'(t) for EVERY t, not only at samples. q'' is linear in each segment, so its values at the two
    segment ends bound it too.

    Args:
        knot_times: (n + 1,) waypoint times [s].

    Returns:
        name -> (Cq, Cv), each (n, n + 1), row j for segment j, with value = Cq @ positions +
        Cv @ velocities for names "position_1", "position_2" (the inner position control points),
        "velocity_1" (the inner velocity control point), "acceleration_start" and
        "acceleration_end" (q'' just after t_j and just before t_{j+1}).
    """
    knot_times = np.asarray(knot_times, dtype=float)
    n = len(knot_times) - 1
    h = np.diff(knot_times)
    rows = np.arange(n)
    maps = {}

    def new():
        return np.zeros((n, n + 1)), np.zeros((n, n + 1))

    Cq, Cv = new()
    Cq[rows, rows], Cv[rows, rows] = 1.0, h / 3.0
    maps["position_1"] = (Cq, Cv)
    Cq, Cv = new()
    Cq[rows, rows + 1], Cv[rows, rows + 1] = 1.0, -h / 3.0
    maps["position_2"] = (Cq, Cv)
    Cq, Cv = new()
    Cq[rows, rows], Cq[rows, rows + 1] = -3.0 / h, 3.0 / h
    Cv[rows, rows], Cv[rows, rows + 1] = -1.0, -1.0
    maps["velocity_1"] = (Cq, Cv)
    Cq, Cv = new()
    Cq[rows, rows], Cq[rows, rows + 1] = -6.0 / h**2, 6.0 / h**2
    Cv[rows, rows], Cv[rows, rows + 1] = -4.0 / h, -2.0 / h
    maps["acceleration_start"] = (Cq, Cv)
    Cq, Cv = new()
    Cq[rows, rows], Cq[rows, rows + 1] = 6.0 / h**2, -6.0 / h**2
    Cv[rows, rows], Cv[rows, rows + 1] = 2.0 / h, 4.0 / h
    maps["acceleration_end"] = (Cq, Cv)
    return maps


@dataclass(frozen=True)
class SegmentSamples:
    """Sample times along a trajectory and their quadrature weights.

    Attributes:
        times: (m,) sample times [s], t_0 and t_n included, `per_segment` equal steps in each
            segment.
        weights: (m,) composite Simpson weights [s]: sum_s weights[s] f(times[s]) approximates the
            integral of f over [t_0, t_n] (exact for cubics in each segment).
    """

    times: np.ndarray
    weights: np.ndarray


def segment_samples(knot_times: np.ndarray, per_segment: int) -> SegmentSamples:
    """Equally spaced samples inside every Hermite segment (not only the waypoints).

    Args:
        knot_times: (n + 1,) waypoint times [s].
        per_segment: Number of sub-intervals per segment; must be even (Simpson's rule).
    """
    if per_segment < 2 or per_segment % 2:
        raise ValueError(f"samples per segment must be an even number >= 2, got {per_segment}")
    knot_times = np.asarray(knot_times, dtype=float)
    times = [knot_times[:1]]
    weights = np.zeros(1)
    simpson = np.ones(per_segment + 1)
    simpson[1:-1:2] = 4.0
    simpson[2:-1:2] = 2.0
    for j in range(len(knot_times) - 1):
        h = knot_times[j + 1] - knot_times[j]
        local = np.linspace(knot_times[j], knot_times[j + 1], per_segment + 1)
        times.append(local[1:])
        segment_weights = simpson * h / (3.0 * per_segment)
        weights[-1] += segment_weights[0]
        weights = np.concatenate([weights, segment_weights[1:]])
    return SegmentSamples(times=np.concatenate(times), weights=weights)


_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(3)


def gauss_samples(knot_times) -> tuple[np.ndarray, np.ndarray]:
    """3-point Gauss-Legendre nodes and weights per segment [s], each (3 n,): exact for |q'|^2 of
    cubic segments."""
    knot_times = np.asarray(knot_times, dtype=float)
    starts, ends = knot_times[:-1], knot_times[1:]
    half = 0.5 * (ends - starts)
    times = (0.5 * (starts + ends))[:, None] + half[:, None] * _GAUSS_NODES[None, :]
    weights = half[:, None] * _GAUSS_WEIGHTS[None, :]
    return times.reshape(-1), weights.reshape(-1)


class HermiteTrajectory:
    """A piecewise cubic Hermite trajectory through waypoints (the paper's Q).

    Args:
        times: (n + 1,) strictly increasing waypoint times [s], n >= 1.
        positions: (n + 1, d) waypoint configurations q_j.
        velocities: (n + 1, d) waypoint velocities q'_j [per s].
    """

    def __init__(self, times, positions, velocities):
        times = np.array(times, dtype=float).reshape(-1)
        positions = np.array(positions, dtype=float)
        velocities = np.array(velocities, dtype=float)
        if len(times) < 2:
            raise ValueError(f"a trajectory needs at least 2 waypoint times, got {len(times)}")
        if not np.all(np.diff(times) > 0):
            raise ValueError(f"waypoint times must be strictly increasing, got {times}")
        if positions.ndim != 2 or positions.shape[0] != len(times):
            raise ValueError(f"positions must have shape ({len(times)}, d), got {positions.shape}")
        if velocities.shape != positions.shape:
            raise ValueError(f"velocities must have the shape of positions {positions.shape}, got {velocities.shape}")
        if not (np.all(np.isfinite(positions)) and np.all(np.isfinite(velocities))):
            raise ValueError("waypoint positions and velocities must be finite")
        for array in (times, positions, velocities):
            array.setflags(write=False)
        self._times = times
        self._positions = positions
        self._velocities = velocities

    @property
    def times(self) -> np.ndarray:
        """(n + 1,) waypoint times [s]."""
        return self._times

    @property
    def positions(self) -> np.ndarray:
        """(n + 1, d) waypoint configurations."""
        return self._positions

    @property
    def velocities(self) -> np.ndarray:
        """(n + 1, d) waypoint velocities."""
        return self._velocities

    @property
    def num_segments(self) -> int:
        return len(self._times) - 1

    @property
    def num_dofs(self) -> int:
        return self._positions.shape[1]

    def start_time(self) -> float:
        return float(self._times[0])

    def end_time(self) -> float:
        return float(self._times[-1])

    def duration(self) -> float:
        return float(self._times[-1] - self._times[0])

    def _evaluate(self, t, derivative_order: int) -> np.ndarray:
        t_flat, scalar = _as_sample_times(t)
        Cq, Cv = hermite_sampling_matrices(self._times, t_flat, derivative_order)
        values = Cq @ self._positions + Cv @ self._velocities
        return values[0] if scalar else values

    def value(self, t) -> np.ndarray:
        """q(t): (d,) for a scalar t, (m, d) for an array of m times."""
        return self._evaluate(t, 0)

    def derivative(self, t) -> np.ndarray:
        """q'(t): (d,) for a scalar t, (m, d) for an array of m times."""
        return self._evaluate(t, 1)

    def second_derivative(self, t) -> np.ndarray:
        """q''(t): (d,) for a scalar t, (m, d) for an array of m times."""
        return self._evaluate(t, 2)

    def sampling_matrices(self, sample_times, derivative_order: int = 0):
        """(Cq, Cv), each (m, n + 1): q^(k)(t_s) = Cq @ positions + Cv @ velocities."""
        return hermite_sampling_matrices(self._times, sample_times, derivative_order)

    def shifted(self, time_offset: float) -> HermiteTrajectory:
        """The same motion with all times moved by `time_offset` [s]."""
        return HermiteTrajectory(self._times + time_offset, self._positions, self._velocities)

    def time_scaled(self, factor: float) -> HermiteTrajectory:
        """The same path traversed `factor` times more slowly (factor > 1): times from the start
        stretch by `factor`, velocities shrink by it (accelerations by its square)."""
        if not factor > 0:
            raise ValueError(f"time_scaled needs a factor > 0, got {factor}")
        times = self._times[0] + factor * (self._times - self._times[0])
        return HermiteTrajectory(times, self._positions, self._velocities / factor)

    def to_piecewise_polynomial(self, t0: float = 0.0) -> PiecewisePolynomial:
        """Drake's cubic Hermite PiecewisePolynomial of this trajectory, starting at time t0.

        The waypoint times are shifted so that t_0 maps to `t0` (e.g. the simulation time at which
        the plan starts). Columns of the Drake trajectory's samples are the waypoints.
        """
        breaks = self._times - self._times[0] + t0
        return PiecewisePolynomial.CubicHermite(breaks, self._positions.T, self._velocities.T)

    def __repr__(self) -> str:
        return (
            f"HermiteTrajectory(num_segments={self.num_segments}, num_dofs={self.num_dofs}, "
            f"t=[{self.start_time():.3f}, {self.end_time():.3f}])"
        )


def splice(
    running: HermiteTrajectory | None,
    running_start: float,
    hold_position,
    new: HermiteTrajectory,
    switch_time: float,
    keep_from: float,
) -> HermiteTrajectory:
    """One trajectory over absolute time: `running` until `switch_time`, then `new`.

    A cubic Hermite segment cut at an interior time and re-interpolated from the value and
    derivative there is the same cubic, so the result follows `running` exactly up to
    `switch_time`. `new` (local times from 0) must start at running's state at switch_time (the
    planner plans from it), so the result is continuous in q and q' there.

    Args:
        running: The trajectory followed now (local times; absolute = running_start + local), or
            None when the arm holds `hold_position` at rest.
        running_start: Absolute time of running's t = 0 [s].
        hold_position: (d,) where the arm rests when `running` is None.
        new: The trajectory that takes over, local times from 0.
        switch_time: Absolute time at which `new` takes over [s].
        keep_from: Knots of `running` before the last one at or before this absolute time are
            dropped (they lie in the past and are never evaluated again).

    Returns:
        A HermiteTrajectory over absolute time.
    """
    new_times = new.times - new.times[0] + switch_time
    if running is None:
        q = np.asarray(hold_position, dtype=float)
        start = min(keep_from, switch_time)
        if start >= switch_time:
            return HermiteTrajectory(new_times, new.positions, new.velocities)
        head_t, head_q, head_v = [start], [q], [np.zeros_like(q)]
    else:
        absolute = running.times + running_start
        past = absolute <= min(keep_from, switch_time)
        first = max(int(np.count_nonzero(past)) - 1, 0)
        keep = np.arange(first, len(absolute))
        keep = keep[absolute[keep] < switch_time]
        head_t = list(absolute[keep])
        head_q = list(running.positions[keep])
        head_v = list(running.velocities[keep])
        if not head_t:
            return HermiteTrajectory(new_times, new.positions, new.velocities)
    times = np.concatenate([head_t, new_times])
    positions = np.vstack([head_q, new.positions])
    velocities = np.vstack([head_v, new.velocities])
    return HermiteTrajectory(times, positions, velocities)


def remainder(trajectory: HermiteTrajectory, start: float) -> HermiteTrajectory | None:
    """The part of `trajectory` after local time `start`, re-based to start at 0 (None if it has
    ended by then). Exact: the cut segment is re-interpolated from its value and derivative."""
    if start >= trajectory.end_time() - 1e-9:
        return None
    start = max(start, trajectory.start_time())
    later = trajectory.times > start + 1e-9
    times = np.concatenate([[start], trajectory.times[later]]) - start
    positions = np.vstack([trajectory.value(start), trajectory.positions[later]])
    velocities = np.vstack([trajectory.derivative(start), trajectory.velocities[later]])
    return HermiteTrajectory(times, positions, velocities)


REST_SPEED = 1e-6
"""A knot whose joint velocities are all below this [per s] is a rest of the trajectory."""


def next_rest(trajectory: HermiteTrajectory, after: float, include_end: bool = False) -> float | None:
    """The first knot time after `after` at which `trajectory` is at rest (None if there is none):
    where a plan through a waypoint stops before going on, or, with `include_end`, its end."""
    at_rest = np.max(np.abs(trajectory.velocities), axis=1) < REST_SPEED
    end = trajectory.end_time()
    later = (trajectory.times > after) & ((trajectory.times < end) | include_end)
    times = trajectory.times[at_rest & later]
    return float(times[0]) if len(times) else None


def stands_still(trajectory: HermiteTrajectory | None, start: float, end: float) -> bool:
    """Whether `trajectory` stays at one configuration, at rest, over [start, end] (a trajectory
    holds its last knot after its end; None is a hold). Exact for the cubic segments: a segment
    whose two knots share position and have zero velocity is constant."""
    if trajectory is None or start >= trajectory.end_time():
        return True
    times = trajectory.times
    first = max(int(np.searchsorted(times, start, side="right")) - 1, 0)
    last = min(int(np.searchsorted(times, end, side="left")), len(times) - 1)
    positions = trajectory.positions[first : last + 1]
    velocities = trajectory.velocities[first : last + 1]
    return bool(np.max(np.abs(velocities)) < REST_SPEED and np.max(np.abs(positions - positions[0])) < 1e-9)
