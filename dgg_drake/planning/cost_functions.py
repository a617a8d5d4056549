"""The trajectory's non-collision cost terms and the paper's collision penalty, as functions of x.

Both are numpy (value, gradient) functions of the decision vector x of a WaypointMap, adapted to
MathematicalProgram's float and AutoDiffXd calls: one call evaluates every sample of a trajectory
(numpy forward kinematics of all sampled configurations, the terms of dgg_drake.costs.terms, and
the analytic chain rule back to x), since Python callbacks inside the solver loop dominate solve
time otherwise.
"""

from __future__ import annotations

import numpy as np
from pydrake.autodiffutils import AutoDiffXd, ExtractGradient, ExtractValue

from dgg_drake.costs import terms
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.problem import TERM_SCALES, TrajectoryProblem
from dgg_drake.planning.waypoints import WaypointMap

_KINEMATIC_TERMS = ("position", "orientation", "upvector", "speed", "repulsion")


class TrajectoryCost:
    """The vectorised non-collision cost terms of one trajectory, as a function of x.

    One call evaluates every sample: numpy forward kinematics of all sampled configurations, the
    terms of dgg_drake.costs.terms, and the chain rule back to x through the Jacobians.

    Args:
        model: The planning model (for its kinematics).
        waypoint_map: Sampling of the trajectory (quadrature samples).
        sample_weights: (m,) quadrature weights [s].
        problem: The problem's H and targets.
    """

    def __init__(self, model: PlanningModel, waypoint_map: WaypointMap, sample_weights, problem: TrajectoryProblem):
        self.model = model
        self.map = waypoint_map
        self.weights = np.asarray(sample_weights, dtype=float)
        self.problem = problem
        H = problem.H
        self.effective = {name: getattr(H, f"{name}_weight") * TERM_SCALES[name] for name in terms.TERM_NAMES}
        if problem.target is None:
            self.effective["position"] = 0.0
        if len(H.repulsion_sources) == 0:
            self.effective["repulsion"] = 0.0
        self.active = any(self.effective[name] > 0 for name in _KINEMATIC_TERMS)

    def terms_at(self, q, qdot, weights, gradients: bool = True):
        """Unweighted C_i at samples, and (optionally) the weighted total's gradients.

        Args:
            q, qdot: (m, 7) sampled configurations and velocities.
            weights: (m,) quadrature weights [s].
            gradients: Whether to compute the gradients.

        Returns:
            (dict name -> unweighted C_i of the active terms, d total / d q (m, 7) or None,
            d total / d q' (m, 7) or None).
        """
        H, problem, effective = self.problem.H, self.problem, self.effective
        kin = self.model.kinematics.forward(q)
        values = {}
        g_p = np.zeros((len(q), 3))  # d total / d p_ee
        g_w = np.zeros((len(q), 3))  # d total / d (world-frame rotation of the end effector)
        g_v = np.zeros((len(q), 3))  # d total / d v_ee
        if effective["position"] > 0:
            values["position"], grad = terms.position_cost(weights, kin.p_WG, problem.target)
            g_p += effective["position"] * grad
        if effective["orientation"] > 0:
            values["orientation"], grad = terms.orientation_cost(weights, kin.R_WG, problem.R_target)
            g_w += effective["orientation"] * grad
        if effective["upvector"] > 0:
            n_up = kin.R_WG @ problem.up_axis_G
            values["upvector"], grad = terms.upvector_cost(weights, n_up, H.target_upvector)
            g_w += effective["upvector"] * grad
        if effective["speed"] > 0:
            v = kin.translational_velocity(qdot)
            values["speed"], grad_v, grad_p = terms.speed_cost(
                weights, v, H.target_velocity, kin.p_WG, H.speed_zone_center, H.speed_zone_radius
            )
            g_v += effective["speed"] * grad_v
            g_p += effective["speed"] * grad_p
        if effective["repulsion"] > 0:
            values["repulsion"], grad = terms.repulsion_cost(
                weights, kin.p_WG, H.repulsion_sources, H.repulsion_constant
            )
            g_p += effective["repulsion"] * grad
        if not gradients:
            return values, None, None
        grad_q = (g_p[:, None, :] @ kin.Jv)[:, 0] + (g_w[:, None, :] @ kin.Jw)[:, 0]
        grad_qdot = (g_v[:, None, :] @ kin.Jv)[:, 0]
        if effective["speed"] > 0:
            grad_q += kin.translational_velocity_gradient(qdot, g_v)
        return values, grad_q, grad_qdot

    def value_and_gradient(self, x) -> tuple[float, np.ndarray]:
        """The weighted sum of the terms and its gradient (num_variables,) with respect to x."""
        q, qdot = self.map.positions(x), self.map.velocities(x)
        values, grad_q, grad_qdot = self.terms_at(q, qdot, self.weights)
        total = sum(self.effective[name] * value for name, value in values.items())
        return float(total), self.map.pull_back(grad_q, grad_qdot)

    def __call__(self, x):
        return _as_drake_cost(self.value_and_gradient, x)


class CollisionPenaltyCost:
    """The paper's collision term w_c sum_s w_s sum_pairs max(0, margin - d)^2 as a function of x.

    Args:
        model: The planning model.
        contexts: One configured PlanningContext per sample (the start segment's tolerates the
            start contacts).
        waypoint_map, sample_weights: The sampling.
        margin: Safety margin [m].
        weight: Effective weight.
    """

    def __init__(
        self,
        model: PlanningModel,
        contexts,
        waypoint_map: WaypointMap,
        sample_weights,
        margin,
        weight,
    ):
        self.model, self.contexts, self.map = model, list(contexts), waypoint_map
        self.weights = np.asarray(sample_weights, dtype=float)
        self.margin, self.weight = float(margin), float(weight)

    def penetrations(self, q, with_gradients: bool = True):
        """(sample index (N,), distances (N,), gradients (N, 7)) of the pairs within the margin."""
        indices, distances, gradients = [], [], []
        for context in {id(c): c for c in self.contexts}.values():
            rows = np.array([i for i, c in enumerate(self.contexts) if c is context])
            pairs = self.model.signed_distances(context, q[rows], self.margin, with_gradients)
            indices.append(rows[pairs.sample_index])
            distances.append(pairs.distances)
            gradients.append(pairs.gradients)
        return np.concatenate(indices), np.concatenate(distances), np.concatenate(gradients)

    def value(self, q) -> float:
        sample_index, distances, _ = self.penetrations(q, with_gradients=False)
        return terms.collision_cost(self.weights, sample_index, distances, self.margin)[0]

    def value_and_gradient(self, x) -> tuple[float, np.ndarray]:
        q = self.map.positions(x)
        sample_index, distances, gradients = self.penetrations(q)
        value, d_distance = terms.collision_cost(self.weights, sample_index, distances, self.margin)
        grad_q = np.zeros_like(q)
        np.add.at(grad_q, sample_index, d_distance[:, None] * gradients)
        return self.weight * value, self.weight * self.map.pull_back(grad_q)

    def __call__(self, x):
        return _as_drake_cost(self.value_and_gradient, x)


def _as_drake_cost(value_and_gradient, x):
    """Adapts a numpy (value, gradient) function to MathematicalProgram's float/AutoDiffXd calls."""
    if x.dtype != object:
        return value_and_gradient(x)[0]
    value, gradient = value_and_gradient(ExtractValue(x).reshape(-1))
    return AutoDiffXd(value, ExtractGradient(x).T @ gradient)
