"""A released object lands on what is really under it: a support's footprint is tested in the
support's own frame. Before, its axis-aligned bounding rectangle was, so a bottle released 11 cm
beside a laptop turned 28.6 deg (benchmark seed 2026, episode 33) landed on air 2.5 cm above the
table, on the laptop's rectangle, and the run failed `place`."""

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw

from dgg_drake.systems.scene_objects import dropped_pose
from dgg_drake.world import WorldObject

TABLE_TOP = 0.72  # [m]
TABLE = WorldObject(
    "table", "table", "white", np.array([0.8, 1.2, TABLE_TOP]), RigidTransform([0.9, 0.0, TABLE_TOP / 2])
)
LAPTOP_HEIGHT = 0.025


def laptop(yaw_deg: float) -> WorldObject:
    pose = RigidTransform(RollPitchYaw(0, 0, np.radians(yaw_deg)), [0.8, 0.0, TABLE_TOP + LAPTOP_HEIGHT / 2])
    return WorldObject("laptop", "laptop", "gray", np.array([0.34, 0.24, LAPTOP_HEIGHT]), pose)


def landed_bottom(yaw_deg: float, released_at) -> float:
    bottle = WorldObject("bottle", "bottle", "green", np.array([0.07, 0.07, 0.2]), RigidTransform(released_at))
    objects = (TABLE, laptop(yaw_deg), bottle)
    X = dropped_pose(objects, [o.X_WO for o in objects], 2)
    return X.translation()[2] - 0.1


def test_an_object_released_beside_a_turned_laptop_lands_on_the_table():
    at = np.array([0.98, 0.16])  # inside the turned laptop's axis-aligned rectangle, outside the laptop
    box = laptop(28.6)
    corners = box.corners()
    assert corners[:, 0].min() < at[0] < corners[:, 0].max() and corners[:, 1].min() < at[1] < corners[:, 1].max()
    assert np.any(np.abs((box.X_WO.inverse() @ np.array([*at, box.X_WO.translation()[2]]))[:2]) > [0.17, 0.12])
    assert abs(landed_bottom(28.6, [*at, 0.9]) - TABLE_TOP) < 1e-9


def test_an_object_released_over_the_turned_laptop_lands_on_it():
    assert abs(landed_bottom(28.6, [0.8, 0.02, 0.9]) - (TABLE_TOP + LAPTOP_HEIGHT)) < 1e-9
