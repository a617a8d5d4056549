"""Where a point lies against an object's box: inside it, or above its top face (planning/model.py)."""

import numpy as np

from dgg_drake.world import WorldObject


def box_contains(obj: WorldObject, point, inflate: float) -> bool:
    """Whether `point` lies inside obj's box grown by `inflate` on every side."""
    p_O = obj.X_WO.inverse() @ np.asarray(point, dtype=float)
    return bool(np.all(np.abs(p_O) <= 0.5 * np.asarray(obj.size) + inflate))


def top_face_under(obj: WorldObject, point, reach: float = 0.3, inflate: float = 0.02) -> bool:
    """Whether obj is upright and its top face lies under `point`, at most `reach` below it."""
    R_WO = obj.X_WO.rotation().matrix()
    if R_WO[2, 2] < 0.99:  # only an upright box has its top face on +z_O
        return False
    p_O = obj.X_WO.inverse() @ np.asarray(point, dtype=float)
    half = 0.5 * np.asarray(obj.size)
    inside_footprint = np.all(np.abs(p_O[:2]) <= half[:2] + inflate)
    height_above_top = p_O[2] - half[2]
    return bool(inside_footprint and -inflate <= height_above_top <= reach)
