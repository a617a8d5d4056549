"""The table top's regions: its frame, and how far each object is from an edge, a corner, the
centre or a side, and how much it is in one ("in the corner", "near the edge", "at the back",
"the bottom left block"). Distances are horizontal in the world frame W [m]; every score is an (N,)
array over the scene's objects.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding.groundings import Region
from dgg_drake.grounding.scene import Scene


def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


REGION_SCALE_M = 0.12
"""Distance from a region's edge line / point at which membership falls to 1/e [m]."""


def table_frame(scene: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centre (2,), horizontal rotation (2, 2), half extents (2,)) of the table top: the first
    object of category table, else the bounding box of the movable objects (+5 cm)."""
    key = "table_frame"
    if key not in scene._cache:
        tables = [i for i, c in enumerate(scene.categories) if c == "table"]
        if tables:
            i = tables[0]
            frame = (scene.positions[i, :2].copy(), scene.yaw_rotations[i], 0.5 * scene.sizes[i, :2])
        else:
            P = scene.positions[scene.movable, :2] if scene.movable.any() else np.zeros((1, 2))
            low, high = P.min(axis=0) - 0.05, P.max(axis=0) + 0.05
            frame = (0.5 * (low + high), np.eye(2), 0.5 * (high - low))
        scene._cache[key] = frame
    return scene._cache[key]


def _side_axis(scene: Scene, side: str, perspective: str, R: np.ndarray) -> tuple[int, float]:
    """(axis, sign) in the table frame of the table edge on `side` in the viewer's frame: the edge
    whose outward normal points most along it."""
    _, R_view = scene.frame_of(perspective or "speaker")
    outward_view = {"front": (-1.0, 0.0), "back": (1.0, 0.0), "left": (0.0, 1.0), "right": (0.0, -1.0)}[side]
    outward_table = R.T @ (R_view @ np.asarray(outward_view))
    axis = int(np.argmax(np.abs(outward_table)))
    return axis, float(np.sign(outward_table[axis]))


def region_distances(scene: Scene, region: Region) -> np.ndarray:
    """(N,) horizontal distance of each object centre to `region` [m]: to the nearest table
    edge, the nearest corner (of those on a side, or the one of two sides), the centre, or the
    edge on a side ("front" = the edge nearest the viewer, "left" = the viewer's left edge)."""
    key = ("region_distance", region)
    if key not in scene._cache:
        centre, R, half = table_frame(scene)
        local = (scene.positions[:, :2] - centre) @ R
        to_edges = half[None, :] - np.abs(local)
        if region.name == "edge":
            d = np.maximum(to_edges.min(axis=1), 0.0)
        elif region.name == "corner" and len(region.sides) == 2:
            # The one corner where the two sides' edges meet: to each edge along its normal.
            d = np.hypot(*(_to_edge(scene, side, region.perspective, R, half, local) for side in region.sides))
        elif region.name == "corner" and region.side:
            # The two corners on that side: to that edge along its normal, to either end along it.
            axis, _ = _side_axis(scene, region.side, region.perspective, R)
            along = np.maximum(half[1 - axis] - np.abs(local[:, 1 - axis]), 0.0)
            d = np.hypot(_to_edge(scene, region.side, region.perspective, R, half, local), along)
        elif region.name == "corner":
            d = np.linalg.norm(np.maximum(to_edges, 0.0), axis=1)
        elif region.name == "centre":
            d = np.linalg.norm(local, axis=1)
        else:
            d = _to_edge(scene, region.name, region.perspective, R, half, local)
        scene._cache[key] = d
    return scene._cache[key]


def _to_edge(scene: Scene, side: str, perspective: str, R: np.ndarray, half: np.ndarray, local: np.ndarray):
    """(N,) distance of each object centre (`local`, (N, 2) in the table frame) to the table edge
    on `side` in the viewer's frame, along that edge's normal, 0 beyond it [m]."""
    axis, sign = _side_axis(scene, side, perspective, R)
    return np.maximum(half[axis] - sign * local[:, axis], 0.0)


def region_membership(scene: Scene, region: Region) -> np.ndarray:
    """(N,) in [0, 1]: how much each object is in `region`. Sides and the centre are thirds of the
    table (membership 1/2 at a third of the way in), the edge and corners exp(-d / REGION_SCALE_M)."""
    d = region_distances(scene, region)
    if region.name in ("edge", "corner"):
        return np.exp(-d / REGION_SCALE_M)
    centre, R, half = table_frame(scene)
    if region.name == "centre":
        return _sigmoid((np.min(half) / 2.0 - d) / 0.04)
    axis, _ = _side_axis(scene, region.name, region.perspective, R)
    return _sigmoid((2.0 * float(half[axis]) / 3.0 - d) / 0.04)
