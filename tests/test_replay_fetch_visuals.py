"""The Fetch is drawn with rounder Drake primitives than its collision boxes, inside them."""

import numpy as np
from pydrake.geometry import Box, Capsule, Cylinder, Ellipsoid, Role
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from dgg_drake import fetch


def half_extents(shape) -> np.ndarray:
    """Half sizes of a primitive's bounding box in its own frame (axis of revolution z)."""
    if isinstance(shape, Box):
        return 0.5 * np.asarray(shape.size())
    if isinstance(shape, Cylinder):
        return np.array([shape.radius(), shape.radius(), 0.5 * shape.length()])
    if isinstance(shape, Capsule):
        return np.array([shape.radius(), shape.radius(), 0.5 * shape.length() + shape.radius()])
    if isinstance(shape, Ellipsoid):
        return np.array([shape.a(), shape.b(), shape.c()])
    raise AssertionError(f"unexpected visual shape {shape}")


def test_every_visual_lies_inside_its_links_collision_box_and_the_base_is_round():
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.001)
    model = fetch.AddFetch(plant, RigidTransform())
    plant.Finalize()
    inspector = scene_graph.model_inspector()
    shapes = {}
    for body_index in plant.GetBodyIndices(model):
        body = plant.get_body(body_index)
        frame_id = plant.GetBodyFrameIdOrThrow(body_index)
        [collision] = inspector.GetGeometries(frame_id, Role.kProximity)
        [visual] = inspector.GetGeometries(frame_id, Role.kIllustration)
        box = inspector.GetShape(collision)
        assert isinstance(box, Box), body.name()  # the collision boxes are what they were
        X_LC, X_LV = inspector.GetPoseInFrame(collision), inspector.GetPoseInFrame(visual)
        shape = inspector.GetShape(visual)
        shapes[body.name()] = type(shape).__name__
        # The visual's bounding box in the link frame, against the collision box.
        R = np.abs(X_LV.rotation().matrix())
        reach = R @ half_extents(shape)
        low, high = X_LV.translation() - reach, X_LV.translation() + reach
        box_low = X_LC.translation() - 0.5 * np.asarray(box.size())
        box_high = X_LC.translation() + 0.5 * np.asarray(box.size())
        assert np.all(low >= box_low - 1e-6) and np.all(high <= box_high + 1e-6), body.name()
    assert shapes["base_link"] == "Cylinder" and shapes["torso_lift_link"] == "Cylinder"
    assert shapes["head_pan_link"] == "Ellipsoid"
    assert {shapes[n] for n in ("shoulder_lift_link", "elbow_flex_link", "forearm_roll_link")} == {"Capsule"}
