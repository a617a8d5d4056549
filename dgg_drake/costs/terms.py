"""The paper's cost terms C_i (Sec. IV-C), integrated over a trajectory by quadrature over samples.

Every term is an integral over [0, T] of a per-sample integrand. A trajectory is sampled at times
t_s along its Hermite segments (not only at the waypoints; see planning.trajectory.segment_samples),
and the integral is the weighted sum  C = sum_s w_s f(x_s)  with quadrature weights w_s [s]. Each
function below takes those weights and the per-sample quantities (end-effector positions,
rotations, velocities, signed distances, ...) and returns the term's value together with its
gradient with respect to the per-sample quantities, so that an optimiser can chain it through the
robot's Jacobians. None of them knows about the robot: they are plain vectorised numpy.

Terms (paper symbols; p_ee, R_ee and v_ee are gripper_link's position, rotation and translational
velocity in the world frame W):

    collision    sum_s w_s sum_pairs max(0, margin - d)^2     d = signed distance of a pair [m]
    smoothness   sum_s w_s |q'(t_s)|^2
    position     sum_s w_s |p_ee - p_target|^2
    orientation  sum_s w_s angle(R_ee, R_target)^2            angle of R_target^T R_ee [rad]
    upvector     sum_s w_s angle(n_up, n_target)^2            n_up = R_ee u_G, u_G fixed in G
    speed        sum_s w_s z(p_ee) |v_ee - v_target|^2        z = speed-zone weight in [0, 1]
    repulsion    sum_s w_s sum_r exp(-c |p_ee - p_r|)

Rotation gradients are given with respect to a small rotation w of the end effector expressed in
W (R_ee -> (I + [w]x) R_ee), which is what the angular-velocity Jacobian J_w maps q' to.

The collision "penetration depth" is that of the robot's boxes inflated by `margin`: a pair that is
closer than the margin already costs, so the optimiser keeps a little clearance (the margin is the
planner's choice; see planning.optimizer.PlannerOptions.collision_margin).
"""

from __future__ import annotations

import numpy as np


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    # np.cross is slow on small stacks (axis bookkeeping); these are (m, 3) or broadcastable.
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


SPEED_ZONE_EDGE = 0.02
"""Width [m] of the smooth edge of the speed zone: z(p) = 0.5 (1 - tanh((|p - c| - r) / edge))."""

TERM_NAMES = (
    "collision",
    "smoothness",
    "position",
    "orientation",
    "upvector",
    "speed",
    "repulsion",
)
"""The paper's cost terms, in the order of CostParameters' weights."""


def _weights(weights, num_samples: int) -> np.ndarray:
    weights = np.asarray(weights, dtype=float).reshape(-1)
    assert weights.shape == (num_samples,), (weights.shape, num_samples)
    return weights


def smoothness_cost(weights, qdot) -> tuple[float, np.ndarray]:
    """C_smoothness = sum_s w_s |q'(t_s)|^2.

    Args:
        weights: (m,) quadrature weights [s].
        qdot: (m, d) joint velocities at the samples.

    Returns:
        (value, d value / d qdot of shape (m, d)).
    """
    qdot = np.asarray(qdot, dtype=float)
    w = _weights(weights, len(qdot))
    return float(w @ np.sum(qdot**2, axis=1)), 2.0 * w[:, None] * qdot


def position_cost(weights, p_WE, p_target) -> tuple[float, np.ndarray]:
    """C_position = sum_s w_s |p_ee(t_s) - p_target|^2.

    Args:
        weights: (m,) quadrature weights [s] (or terminal weights).
        p_WE: (m, 3) end-effector positions in W [m].
        p_target: (3,) target position in W [m].

    Returns:
        (value [m^2 s], gradient (m, 3) with respect to p_WE).
    """
    error = np.asarray(p_WE, dtype=float) - np.asarray(p_target, dtype=float)
    w = _weights(weights, len(error))
    return float(w @ np.sum(error**2, axis=1)), 2.0 * w[:, None] * error


def _vee_and_cosine(R_AB: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    # vee((R - R^T) / 2) = sin(angle) * axis and (tr R - 1) / 2 = cos(angle).
    vee = 0.5 * np.stack(
        [
            R_AB[:, 2, 1] - R_AB[:, 1, 2],
            R_AB[:, 0, 2] - R_AB[:, 2, 0],
            R_AB[:, 1, 0] - R_AB[:, 0, 1],
        ],
        1,
    )
    cosine = 0.5 * (R_AB[:, 0, 0] + R_AB[:, 1, 1] + R_AB[:, 2, 2] - 1.0)
    return vee, cosine


def rotation_angles(R_AB) -> np.ndarray:
    """Rotation angle in [0, pi] of each of a stack of rotation matrices, shape (m,) from (m, 3, 3).

    Uses atan2(|vee(R - R^T)| / 2, (tr R - 1) / 2), accurate near 0 and pi alike.
    """
    vee, cosine = _vee_and_cosine(np.asarray(R_AB, dtype=float))
    return np.arctan2(np.sqrt(np.sum(vee**2, axis=1)), cosine)


def rotation_vectors(R_AB) -> np.ndarray:
    """Axis times angle (the matrix logarithm) of each of a stack of rotations, (m, 3).

    At an angle of (nearly) pi the axis is taken from the symmetric part (either sign is correct).
    """
    R_AB = np.asarray(R_AB, dtype=float)
    vee, cosine = _vee_and_cosine(R_AB)
    sine = np.sqrt(np.sum(vee**2, axis=1))
    angles = np.arctan2(sine, cosine)
    # angle / sin(angle) -> 1 as the angle -> 0.
    scale = np.where(sine < 1e-9, 1.0, angles / np.maximum(sine, 1e-300))
    result = vee * scale[:, None]
    for s in np.flatnonzero((sine < 1e-6) & (cosine < 0)):
        symmetric = 0.5 * (R_AB[s] + R_AB[s].T) + np.eye(3)  # = 2 axis axis^T at pi
        axis = symmetric[np.argmax(np.diag(symmetric))]
        result[s] = angles[s] * axis / np.linalg.norm(axis)
    return result


def orientation_cost(weights, R_WE, R_target) -> tuple[float, np.ndarray]:
    """C_orientation = sum_s w_s angle(R_ee(t_s), R_target)^2 (the quaternion angle distance).

    Args:
        weights: (m,) quadrature weights [s].
        R_WE: (m, 3, 3) end-effector rotations in W.
        R_target: (3, 3) target rotation in W.

    Returns:
        (value [rad^2 s], gradient (m, 3) with respect to a world-frame rotation w of each sample).
        d angle^2 = 2 (R_target r) . w, with r the rotation vector of R_target^T R_ee.
    """
    R_WE = np.asarray(R_WE, dtype=float)
    R_target = np.asarray(R_target, dtype=float)
    w = _weights(weights, len(R_WE))
    R_error = R_target.T @ R_WE
    r = rotation_vectors(R_error)
    angles_squared = np.sum(r**2, axis=1)
    gradient = 2.0 * w[:, None] * (r @ R_target.T)
    return float(w @ angles_squared), gradient


def vector_angles(a, b) -> np.ndarray:
    """Angles [rad] between rows of a (m, 3) and a direction b (3,) or rows of b (m, 3)."""
    a = np.asarray(a, dtype=float)
    b = np.broadcast_to(np.asarray(b, dtype=float), a.shape)
    return np.arctan2(np.linalg.norm(_cross(a, b), axis=1), np.sum(a * b, axis=1))


def upvector_cost(weights, n_up_W, n_target) -> tuple[float, np.ndarray]:
    """C_upvector = sum_s w_s angle(n_up(t_s), n_target)^2.

    Args:
        weights: (m,) quadrature weights [s].
        n_up_W: (m, 3) unit up axes of the gripper (or held object) in W.
        n_target: (3,) target direction in W (normalised here).

    Returns:
        (value [rad^2 s], gradient (m, 3) with respect to a world-frame rotation w of each sample).
        Rotating n_up by w changes the angle by w . (n_target x n_up) / |n_target x n_up|.
    """
    n_up_W = np.asarray(n_up_W, dtype=float)
    n_target = np.asarray(n_target, dtype=float) / np.linalg.norm(n_target)
    w = _weights(weights, len(n_up_W))
    axis = _cross(n_target, n_up_W)
    axis_norm = np.sqrt(np.sum(axis**2, axis=1))
    angles = np.arctan2(axis_norm, n_up_W @ n_target)
    # At angle 0 the gradient is 0; at angle pi any perpendicular axis is a (sub)gradient: keep 0.
    scale = np.where(axis_norm > 1e-12, 2.0 * w * angles / np.maximum(axis_norm, 1e-300), 0.0)
    return float(w @ angles**2), scale[:, None] * axis


def speed_zone_weights(p_WE, center, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """The speed term's spatial weight z(p) in [0, 1] and its gradient.

    With radius 0 the term applies everywhere (z = 1). Otherwise z is a smooth step, 1 inside the
    ball of `radius` around `center` and 0 outside, with an edge of width SPEED_ZONE_EDGE.

    Returns:
        (z of shape (m,), dz/dp of shape (m, 3)).
    """
    p_WE = np.asarray(p_WE, dtype=float)
    if radius <= 0:
        return np.ones(len(p_WE)), np.zeros_like(p_WE)
    offset = p_WE - np.asarray(center, dtype=float)
    distance = np.linalg.norm(offset, axis=1)
    tanh = np.tanh((distance - radius) / SPEED_ZONE_EDGE)
    z = 0.5 * (1.0 - tanh)
    direction = np.divide(offset, distance[:, None], out=np.zeros_like(offset), where=distance[:, None] > 0)
    dz_dp = (-0.5 * (1.0 - tanh**2) / SPEED_ZONE_EDGE)[:, None] * direction
    return z, dz_dp


def speed_cost(
    weights, v_WE, v_target, p_WE=None, zone_center=None, zone_radius: float = 0.0
) -> tuple[float, np.ndarray, np.ndarray]:
    """C_speed = sum_s w_s z(p_ee) |v_ee(t_s) - v_target|^2.

    Args:
        weights: (m,) quadrature weights [s].
        v_WE: (m, 3) end-effector translational velocities in W [m/s].
        v_target: (3,) target velocity [m/s].
        p_WE: (m, 3) end-effector positions [m]; needed only when zone_radius > 0.
        zone_center: (3,) centre of the speed zone [m].
        zone_radius: Radius of the zone [m]; 0 means everywhere.

    Returns:
        (value [m^2/s], gradient (m, 3) w.r.t. v_WE, gradient (m, 3) w.r.t. p_WE).
    """
    error = np.asarray(v_WE, dtype=float) - np.asarray(v_target, dtype=float)
    w = _weights(weights, len(error))
    if zone_radius > 0:
        z, dz_dp = speed_zone_weights(p_WE, zone_center, zone_radius)
    else:
        z, dz_dp = np.ones(len(error)), np.zeros_like(error)
    squared = np.sum(error**2, axis=1)
    value = float(np.sum(w * z * squared))
    return value, 2.0 * (w * z)[:, None] * error, (w * squared)[:, None] * dz_dp


def repulsion_cost(weights, p_WE, sources, constant: float) -> tuple[float, np.ndarray]:
    """C_repulsion = sum_s w_s sum_r exp(-c |p_ee(t_s) - p_r|).

    Args:
        weights: (m,) quadrature weights [s].
        p_WE: (m, 3) end-effector positions [m].
        sources: (k, 3) repulsion sources p_r [m] (k may be 0).
        constant: c > 0 [1/m].

    Returns:
        (value [s], gradient (m, 3) with respect to p_WE). At a source itself the gradient is 0
        (the cost's peak; any direction is a subgradient).
    """
    p_WE = np.asarray(p_WE, dtype=float)
    sources = np.asarray(sources, dtype=float).reshape(-1, 3)
    w = _weights(weights, len(p_WE))
    if len(sources) == 0:
        return 0.0, np.zeros_like(p_WE)
    offset = p_WE[:, None, :] - sources[None, :, :]  # (m, k, 3)
    distance = np.linalg.norm(offset, axis=2)
    potential = np.exp(-constant * distance)
    unit = np.divide(offset, distance[..., None], out=np.zeros_like(offset), where=distance[..., None] > 0)
    gradient = -constant * np.sum((potential[..., None] * unit), axis=1) * w[:, None]
    return float(w @ potential.sum(axis=1)), gradient


def collision_cost(weights, sample_index, distances, margin: float) -> tuple[float, np.ndarray]:
    """C_collision = sum_s w_s sum_pairs max(0, margin - d)^2 over the pairs found at each sample.

    Args:
        weights: (m,) quadrature weights [s].
        sample_index: (N,) integer sample index of each geometry pair (several pairs per sample).
        distances: (N,) signed distance of each pair [m] (negative: penetrating).
        margin: Safety margin [m] >= 0.

    Returns:
        (value [m^2 s], gradient (N,) with respect to each pair's distance).
    """
    w = np.asarray(weights, dtype=float).reshape(-1)
    sample_index = np.asarray(sample_index, dtype=int).reshape(-1)
    distances = np.asarray(distances, dtype=float).reshape(-1)
    penetration = np.maximum(0.0, margin - distances)
    pair_weights = w[sample_index] if len(sample_index) else np.zeros(0)
    return float(np.sum(pair_weights * penetration**2)), -2.0 * pair_weights * penetration
