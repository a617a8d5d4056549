"""TrajectoryTracker: turns the planned arm trajectory into the controller's desired state."""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue, Value
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer
from pydrake.trajectories import PiecewisePolynomial


class TrajectoryTracker(LeafSystem):
    """Samples a 7-joint arm trajectory at the current time and writes the whole plant's reference.

    The trajectory is over absolute simulation time; before its start it gives its start value, after
    its end it holds its end value with zero velocity. Joints that are not part of the arm (the
    torso and the fingers) are held at fixed positions.

    Input ports:
        trajectory: PiecewisePolynomial with 7 rows (arm joints in ARM_JOINT_NAMES order).
    Output ports:
        desired_state: [q_d; v_d] of the whole plant (2 * num_positions).
        desired_acceleration: v̇_d of the whole plant (num_positions).
    """

    def __init__(self, arm_position_indices, fixed_positions: np.ndarray):
        """
        Args:
            arm_position_indices: (7,) where each arm joint sits in the plant's q.
            fixed_positions: (num_positions,) plant q giving the held value of every non-arm joint
                (the arm entries are ignored).
        """
        super().__init__()
        self._arm = np.asarray(arm_position_indices, dtype=int)
        self._fixed = np.asarray(fixed_positions, dtype=float).copy()
        n = len(self._fixed)
        self._held_state = np.concatenate([self._fixed, np.zeros(n)])  # [q; v] with the arm at rest
        self._trajectory_port = self.DeclareAbstractInputPort(
            "trajectory", Value(PiecewisePolynomial(np.zeros((len(self._arm), 1))))
        )
        # Both outputs come from one sample of the trajectory per time (the controller asks for
        # the desired state more often than once per step; each ask was three evaluations).
        self._reference_entry = self.DeclareCacheEntry(
            "reference",
            ValueProducer(
                allocate=lambda: AbstractValue.Make((np.zeros(2 * n), np.zeros(n))), calc=self._calc_reference
            ),
            {self.time_ticket(), self._trajectory_port.ticket()},
        )
        self._state_port = self.DeclareVectorOutputPort(
            "desired_state",
            BasicVector(2 * n),
            self._calc_desired_state,
            {self._reference_entry.ticket()},
        )
        self._acceleration_port = self.DeclareVectorOutputPort(
            "desired_acceleration",
            BasicVector(n),
            self._calc_desired_acceleration,
            {self._reference_entry.ticket()},
        )
        self.set_name("trajectory_tracker")

    def _calc_reference(self, context, value):
        trajectory = self._trajectory_port.Eval(context)
        t = context.get_time()
        n = len(self._fixed)
        x = self._held_state.copy()
        a = np.zeros(n)
        end = trajectory.end_time()
        if t >= end:
            x[self._arm] = trajectory.value(end)[:, 0]
        else:
            t = max(t, trajectory.start_time())
            x[self._arm] = trajectory.value(t)[:, 0]
            x[n + self._arm] = trajectory.EvalDerivative(t, 1)[:, 0]
            a[self._arm] = trajectory.EvalDerivative(t, 2)[:, 0]
        value.set_value((x, a))

    def _calc_desired_state(self, context, output):
        output.SetFromVector(self._reference_entry.Eval(context)[0])

    def _calc_desired_acceleration(self, context, output):
        output.SetFromVector(self._reference_entry.Eval(context)[1])
