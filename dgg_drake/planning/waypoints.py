"""The linear map between the optimiser's decision vector and the sampled trajectory."""

from __future__ import annotations

import numpy as np

from dgg_drake.planning.trajectory import HermiteTrajectory, hermite_sampling_matrices
from dgg_drake.world import NUM_ARM_JOINTS


class WaypointMap:
    """The linear map from the decision vector x to sampled q and q'.

    x = [q_1, .., q_n, q'_1, .., q'_{n-1}] (flattened rows of 7); q_0, q'_0 fixed; q'_n = 0.

    Args:
        knot_times: (n + 1,) waypoint times [s].
        sample_times: (m,) times to sample [s].
        q0, v0: (7,) start configuration and velocity.
    """

    def __init__(self, knot_times, sample_times, q0, v0):
        self.knot_times = np.asarray(knot_times, dtype=float)
        self.n = len(self.knot_times) - 1
        self.q0, self.v0 = np.asarray(q0, dtype=float), np.asarray(v0, dtype=float)
        self.num_variables = (2 * self.n - 1) * NUM_ARM_JOINTS
        Cq, Cv = hermite_sampling_matrices(self.knot_times, sample_times, 0)
        Dq, Dv = hermite_sampling_matrices(self.knot_times, sample_times, 1)
        self._position_maps = (
            Cq[:, 1:],
            Cv[:, 1 : self.n],
            Cq[:, :1] * self.q0 + Cv[:, :1] * self.v0,
        )
        self._velocity_maps = (
            Dq[:, 1:],
            Dv[:, 1 : self.n],
            Dq[:, :1] * self.q0 + Dv[:, :1] * self.v0,
        )

    def split(self, x) -> tuple[np.ndarray, np.ndarray]:
        """(P (n, 7), V (n - 1, 7)) from x."""
        x = np.asarray(x).reshape(-1)
        split = self.n * NUM_ARM_JOINTS
        return x[:split].reshape(self.n, NUM_ARM_JOINTS), x[split:].reshape(self.n - 1, NUM_ARM_JOINTS)

    def join(self, P, V) -> np.ndarray:
        return np.concatenate([np.asarray(P).reshape(-1), np.asarray(V).reshape(-1)])

    def positions(self, x) -> np.ndarray:
        P, V = self.split(x)
        A_P, A_V, b = self._position_maps
        return A_P @ P + A_V @ V + b

    def velocities(self, x) -> np.ndarray:
        P, V = self.split(x)
        A_P, A_V, b = self._velocity_maps
        return A_P @ P + A_V @ V + b

    def pull_back(self, dcost_dq, dcost_dqdot=None) -> np.ndarray:
        """Gradient with respect to x of a cost whose gradients at the samples are given (m, 7)."""
        A_P, A_V, _ = self._position_maps
        gP, gV = A_P.T @ dcost_dq, A_V.T @ dcost_dq
        if dcost_dqdot is not None:
            B_P, B_V, _ = self._velocity_maps
            gP, gV = gP + B_P.T @ dcost_dqdot, gV + B_V.T @ dcost_dqdot
        return self.join(gP, gV)

    def combination_map(self, Cq, Cv) -> tuple[np.ndarray, np.ndarray]:
        """(A, b) with the flattened rows of Cq @ positions + Cv @ velocities = A x + b.

        Args:
            Cq, Cv: (m, n + 1) coefficients of the waypoint positions and velocities.
        """
        Cq, Cv = np.asarray(Cq, dtype=float), np.asarray(Cv, dtype=float)
        b = Cq[:, :1] * self.q0 + Cv[:, :1] * self.v0
        eye = np.eye(NUM_ARM_JOINTS)
        A = np.hstack([np.kron(Cq[:, 1:], eye), np.kron(Cv[:, 1 : self.n], eye)])
        return A, b.reshape(-1)

    def linear_map(self, derivative_order: int) -> tuple[np.ndarray, np.ndarray]:
        """(A (m*7, num_variables), b (m*7,)) with flattened samples = A x + b."""
        A_P, A_V, b = self._position_maps if derivative_order == 0 else self._velocity_maps
        eye = np.eye(NUM_ARM_JOINTS)
        return np.hstack([np.kron(A_P, eye), np.kron(A_V, eye)]), b.reshape(-1)

    def trajectory(self, x) -> HermiteTrajectory:
        P, V = self.split(x)
        positions = np.vstack([self.q0, P])
        velocities = np.vstack([self.v0, V, np.zeros(NUM_ARM_JOINTS)])
        return HermiteTrajectory(self.knot_times, positions, velocities)

    def decision_vector(self, trajectory: HermiteTrajectory) -> np.ndarray:
        """x of a trajectory with the same knot times (its start and end velocity are ignored)."""
        return self.join(trajectory.positions[1:], trajectory.velocities[1:-1])
