"""The planner tests' shared scene: a table and one obstacle box in the straight path (not a test file)."""

import numpy as np
from pydrake.math import RigidTransform

from dgg_drake.world import RobotState, World, WorldObject

READY = np.array([0.22, -0.75, -0.89, 1.22, -0.31, 1.68, 0.04])  # gripper near (0.46, -0.26, 0.99)


def make_world() -> World:
    def box(name, size, xyz):
        return WorldObject(name, "box", "white", np.array(size, float), RigidTransform(xyz))

    objects = (
        box("table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36]),
        box("obstacle", [0.08, 0.08, 0.26], [0.65, -0.05, 0.85]),
    )
    return World(
        objects=objects,
        robot=RobotState(q=READY, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2),
    )
