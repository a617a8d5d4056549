"""Vectorised numpy forward kinematics of gripper_link for the arm's 7 revolute joints.

`ArmKinematics` is read once from a plant whose q is the arm's 7 joints (the PlanningModel's):
joint frames, axes and the fixed offsets between them. `forward(q)` then gives gripper_link's pose,
the joint axes and the Jacobians at m configurations in one call, so that the planner's Python cost
evaluates a whole trajectory at once. tests/test_trajectory_optimizer_system.py checks it against
the plant.

Frames: W world, G gripper_link, F/M a joint's parent/child frames.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.tree import RevoluteJoint

from dgg_drake.fetch import FETCH_ARM_JOINTS, GRIPPER_FRAME
from dgg_drake.world import NUM_ARM_JOINTS

_EYE3 = np.eye(3)


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b over the last axis (length 3), broadcasting; faster than np.cross on small stacks."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def _skew(v: np.ndarray) -> np.ndarray:
    """Stack of cross-product matrices [v]x, (m, 3, 3) from (m, 3)."""
    out = np.zeros(v.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


@dataclass(frozen=True)
class ArmKinematicsSamples:
    """Forward kinematics of gripper_link at m samples.

    Attributes:
        p_WG: (m, 3) gripper_link origin in W [m].
        R_WG: (m, 3, 3) gripper_link rotation in W.
        axes_W: (m, 7, 3) unit joint axes in W.
        origins_W: (m, 7, 3) a point on each joint axis in W [m].
        Jv: (m, 3, 7) translational Jacobian of G's origin, dv/dq' [m/rad].
        Jw: (m, 3, 7) angular Jacobian, dw/dq' (= the joint axes).
    """

    p_WG: np.ndarray
    R_WG: np.ndarray
    axes_W: np.ndarray
    origins_W: np.ndarray
    Jv: np.ndarray
    Jw: np.ndarray

    def translational_velocity(self, qdot: np.ndarray) -> np.ndarray:
        """v_WG = Jv q', (m, 3) for qdot of shape (m, 7)."""
        return (self.Jv @ qdot[:, :, None])[:, :, 0]

    def translational_velocity_gradient(self, qdot: np.ndarray, dcost_dv: np.ndarray) -> np.ndarray:
        """d/dq of  sum_s dcost_dv[s] . v_WG(q_s, q'_s), holding q' fixed; shape (m, 7).

        For a serial chain of revolute joints (J_i = z_i x (p - o_i)):
            dv/dq_j = z_j x (sum_{i>j} q'_i J_i) + (sum_{i<=j} q'_i z_i) x J_j.
        """
        columns = np.swapaxes(self.Jv, 1, 2) * qdot[..., None]  # (m, 7, 3): q'_i J_i
        distal = np.cumsum(columns[:, ::-1], axis=1)[:, ::-1] - columns  # sum over i > j
        proximal = np.cumsum(self.axes_W * qdot[..., None], axis=1)  # sum over i <= j
        dv_dq = cross(self.axes_W, distal) + cross(proximal, np.swapaxes(self.Jv, 1, 2))
        return (dv_dq @ dcost_dv[:, :, None])[:, :, 0]


class ArmKinematics:
    """Vectorised forward kinematics of gripper_link for the arm's 7 revolute joints.

    Read once from a plant whose q is the 7 arm joints (the PlanningModel's); everything proximal
    to shoulder_pan_joint must be welded (it is: base and torso).

    Args:
        plant: Finalized plant.
        plant_context: Any context of it (only fixed frame poses are read).
        model: The Fetch model instance.
    """

    def __init__(self, plant, plant_context, model):
        joints = [plant.GetJointByName(name, model) for name in FETCH_ARM_JOINTS]
        for joint in joints:
            if not isinstance(joint, RevoluteJoint):
                raise TypeError(f"ArmKinematics needs revolute arm joints; {joint.name()} is not")
        # Fixed transforms between consecutive joint frames: X_{M_{i-1} F_i}, with X_{W F_1} first.
        offsets = [plant.CalcRelativeTransform(plant_context, plant.world_frame(), joints[0].frame_on_parent())]
        for previous, joint in itertools.pairwise(joints):
            X_CM = previous.frame_on_child().GetFixedPoseInBodyFrame()
            X_CF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
            offsets.append(X_CM.inverse() @ X_CF)
        last_body_frame = joints[-1].child_body().body_frame()
        X_CG = plant.CalcRelativeTransform(plant_context, last_body_frame, plant.GetFrameByName(GRIPPER_FRAME, model))
        X_CM_last = joints[-1].frame_on_child().GetFixedPoseInBodyFrame()
        offsets.append(X_CM_last.inverse() @ X_CG)
        self._rotations = np.array([X.rotation().matrix() for X in offsets])  # (8, 3, 3)
        self._translations = np.array([X.translation() for X in offsets])  # (8, 3)
        self._axes = np.array([joint.revolute_axis() for joint in joints])  # (7, 3) in F_i
        self._K = _skew(self._axes)  # [k]x per joint, for Rodrigues' formula
        self._K2 = self._K @ self._K
        self._nonzero_translation = [np.flatnonzero(np.abs(t) > 0) for t in self._translations]
        self._identity_offsets = [bool(np.allclose(R, np.eye(3), atol=1e-15)) for R in self._rotations]
        # (index k, sign) when joint i's axis is +-e_k, else None.
        self._coordinate_axes = []
        for axis in self._axes:
            k = int(np.argmax(np.abs(axis)))
            is_coordinate = np.allclose(np.abs(axis), np.eye(3)[k], atol=1e-12)
            self._coordinate_axes.append((k, float(np.sign(axis[k]))) if is_coordinate else None)

    def gripper_motion(self, q, qdot) -> tuple[np.ndarray, np.ndarray]:
        """(p_WG (3,) [m], v_WG (3,) [m/s]) of gripper_link at one configuration q (7,) [rad]
        moving at qdot (7,) [rad/s]."""
        samples = self.forward(np.asarray(q, dtype=float)[None])
        return samples.p_WG[0], samples.translational_velocity(np.asarray(qdot, dtype=float)[None])[0]

    def forward(self, q) -> ArmKinematicsSamples:
        """Gripper pose, joint axes and Jacobians at each row of q (m, 7) [rad]."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        num = len(q)
        # The rotation of the current frame in W is kept as its three columns (each (m, 3)), so that
        # a joint about a coordinate axis only mixes two of them (the Fetch's joints all are).
        columns = [np.broadcast_to(self._rotations[0][:, k], (num, 3)) for k in range(3)]
        p = np.broadcast_to(self._translations[0], (num, 3))
        axes, origins = [], []
        cos_q, sin_q = np.cos(q), np.sin(q)
        for i in range(NUM_ARM_JOINTS):
            origins.append(p)
            c, s = cos_q[:, i, None], sin_q[:, i, None]
            coordinate_axis = self._coordinate_axes[i]
            if coordinate_axis is not None:
                k, sign = coordinate_axis
                axes.append(columns[k] if sign > 0 else -columns[k])
                a, b = (k + 1) % 3, (k + 2) % 3
                if sign < 0:
                    s = -s
                columns[a], columns[b] = (
                    c * columns[a] + s * columns[b],
                    c * columns[b] - s * columns[a],
                )
            else:  # a general axis: Rodrigues' formula on the stacked matrix
                R = np.stack(columns, axis=2)
                axes.append(R @ self._axes[i])
                R = R @ (_EYE3 + s[:, :, None] * self._K[i] + (1 - c)[:, :, None] * self._K2[i])
                columns = [R[:, :, k] for k in range(3)]
            # Then the fixed offset to the next joint's F frame (or to gripper_link).
            t = self._translations[i + 1]
            for k in self._nonzero_translation[i + 1]:
                p = p + columns[k] * t[k]
            if not self._identity_offsets[i + 1]:
                R_fixed = self._rotations[i + 1]
                columns = [sum(columns[j] * R_fixed[j, k] for j in range(3)) for k in range(3)]
        R_WG = np.stack(columns, axis=2)
        axes_W, origins_W = np.stack(axes, axis=1), np.stack(origins, axis=1)
        Jv = np.swapaxes(cross(axes_W, p[:, None, :] - origins_W), 1, 2)
        return ArmKinematicsSamples(
            p_WG=p,
            R_WG=R_WG,
            axes_W=axes_W,
            origins_W=origins_W,
            Jv=Jv,
            Jw=np.swapaxes(axes_W, 1, 2),
        )
