"""Hand-made table-top scenes for the grounding tests (shared by tests/test_grounding_*.py).

The robot's base is at the origin facing +x (its left is +y); the speaker stands across the table
at x = 1.6 m facing the robot (yaw 180 deg), so the speaker's left is the robot's right (-y).
"""

from __future__ import annotations

import numpy as np

from dgg_drake.world import RobotState, World, WorldObject, pose_from_xyz_rpy_deg

TABLE_TOP = 0.72
SIZES = {
    "block": (0.05, 0.05, 0.05), "cube": (0.05, 0.05, 0.05), "cup": (0.08, 0.08, 0.1), "mug": (0.09, 0.08, 0.1),
    "can": (0.066, 0.066, 0.12), "bottle": (0.07, 0.07, 0.22), "bowl": (0.15, 0.15, 0.07),
    "box": (0.2, 0.15, 0.12), "book": (0.22, 0.16, 0.03), "laptop": (0.33, 0.23, 0.02), "plate": (0.22, 0.22, 0.02),
}


def make_world(objects, holding=None, gripper=(0.5, 0.0, 1.0), gripper_velocity=(0.0, 0.0, 0.0),
               speaker_xyz=(1.6, 0.0, 1.6), speaker_yaw_deg=180.0) -> World:
    """A World with a table and `objects`: (name, category, colour, (x, y)) on the table top."""
    table = WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]),
                        pose_from_xyz_rpy_deg([0.95, 0.0, 0.36]))
    out = [table]
    for name, category, colour, xy in objects:
        size = np.array(SIZES[category])
        z = TABLE_TOP + size[2] / 2
        if name == holding:
            xyz = np.array(gripper) - [0, 0, size[2] / 2 + 0.02]
        else:
            xyz = [xy[0], xy[1], z]
        out.append(WorldObject(name, category, colour, size, pose_from_xyz_rpy_deg(xyz)))
    velocity = np.zeros(6)
    velocity[3:6] = gripper_velocity
    robot = RobotState(q=np.zeros(7), v=np.zeros(7), X_WG=pose_from_xyz_rpy_deg(gripper), V_WG=velocity,
                       X_WB=pose_from_xyz_rpy_deg([0, 0, 0]), holding=holding)
    return World(objects=tuple(out), robot=robot, X_WS=pose_from_xyz_rpy_deg(speaker_xyz, [0, 0, speaker_yaw_deg]))


def cluttered_blocks() -> World:
    """The scene of scenarios/pick_second_green_from_your_right.yaml (many same-coloured blocks)."""
    return make_world([
        ("green_1", "block", "green", (0.62, 0.3)),
        ("green_2", "block", "green", (0.68, 0.12)),
        ("green_3", "block", "green", (0.64, -0.08)),
        ("green_4", "block", "green", (0.7, -0.28)),
        ("blue_1", "block", "blue", (0.82, 0.25)),
        ("yellow_1", "block", "yellow", (0.82, 0.02)),
        ("blue_2", "block", "blue", (0.82, -0.21)),
        ("orange_1", "block", "orange", (0.9, 0.15)),
        ("orange_2", "block", "orange", (0.58, 0.0)),
        ("red_1", "block", "red", (0.92, -0.1)),
    ])


def kitchen() -> World:
    """A few different objects, the can held."""
    return make_world([
        ("cup", "cup", "white", (0.7, 0.2)),
        ("plate", "plate", "blue", (0.75, -0.25)),
        ("book", "book", "brown", (0.95, 0.05)),
        ("red_block", "block", "red", (0.6, -0.05)),
        ("green_block", "block", "green", (0.72, 0.3)),
        ("can", "can", "silver", (0.5, 0.0)),
        ("laptop", "laptop", "black", (1.05, -0.3)),
    ], holding="can")
