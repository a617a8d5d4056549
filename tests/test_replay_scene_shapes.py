"""Objects are drawn by their shape (cylinders, discs, open bowls and boxes) inside their box;
collision checking sees that box, or an open container's floor and walls (tests/test_containers.py)."""

import numpy as np
from pydrake.geometry import Box, Cylinder, Role
from pydrake.math import RigidTransform

from dgg_drake.systems.scene_objects import visual_shapes
from dgg_drake.vocabulary import default_body_shape
from dgg_drake.world import WorldObject


def thing(category, size, shape=None):
    """An object of `category`, of `shape` or (None) its category's (as a scenario gives it)."""
    shape = shape or default_body_shape(category)
    return WorldObject(category, category, "red", np.array(size), RigidTransform(), shape=shape)


def inside(X_OV, shape, size, slack=0.003):
    """Whether a shape's bounding box (in O) lies in the box of `size` centred at O."""
    if isinstance(shape, Box):
        half = 0.5 * np.asarray(shape.size())
    else:
        half = np.array([shape.radius(), shape.radius(), 0.5 * shape.length()])
    reach = np.abs(X_OV.rotation().matrix()) @ half
    return bool(np.all(np.abs(X_OV.translation()) + reach <= 0.5 * np.asarray(size) + slack))


def contains(X_OV, shape, point):
    p = X_OV.inverse().multiply(np.asarray(point, dtype=float))
    if isinstance(shape, Box):
        return bool(np.all(np.abs(p) <= 0.5 * np.asarray(shape.size())))
    return bool(np.hypot(p[0], p[1]) <= shape.radius() and abs(p[2]) <= 0.5 * shape.length())


def test_cups_cans_and_bottles_are_cylinders_and_plates_discs():
    for category, size in (
        ("cup", (0.08, 0.08, 0.10)),
        ("can", (0.066, 0.066, 0.12)),
        ("bottle", (0.07, 0.07, 0.22)),
        ("plate", (0.22, 0.22, 0.02)),
    ):
        [(X_OV, shape)] = visual_shapes(thing(category, size))
        assert isinstance(shape, Cylinder) and shape.radius() == min(size[:2]) / 2 and shape.length() == size[2]
        assert X_OV.IsExactlyIdentity()
    [(_, block)] = visual_shapes(thing("block", (0.05, 0.05, 0.05)))
    assert isinstance(block, Box)


def test_bowls_and_boxes_are_open_containers_inside_their_box():
    for category, size in (("bowl", (0.15, 0.15, 0.07)), ("box", (0.2, 0.15, 0.12))):
        shapes = visual_shapes(thing(category, size, shape="container"))
        assert len(shapes) > 1 and all(inside(X, s, size) for X, s in shapes), category
        # Open: nothing fills the middle above the base, so something put in it shows.
        assert not any(contains(X, s, (0.0, 0.0, 0.0)) for X, s in shapes), category
        assert any(contains(X, s, (0.0, 0.0, -0.5 * size[2] + 0.001)) for X, s in shapes), category


def test_a_box_is_closed_unless_its_entry_says_container():
    [(_, box)] = visual_shapes(thing("box", (0.2, 0.15, 0.12)))
    assert isinstance(box, Box) and np.allclose(box.size(), (0.2, 0.15, 0.12))


def test_collision_sees_each_objects_box_or_a_containers_floor_and_walls(tmp_path):
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.framework import DiagramBuilder

    from dgg_drake import fetch
    from dgg_drake.scenario import LoadScenario
    from dgg_drake.systems.scene_objects import SceneObjects
    from dgg_drake.world import World

    scenario = tmp_path / "shapes.yaml"
    scenario.write_text("""
name: shapes
duration: 1.0
robot:
  base_pose: {xyz: [0, 0, 0]}
  torso_lift: 0.2
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66, wrist_roll_joint: 0.0}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: bowl, category: bowl, color: blue, size: [0.15, 0.15, 0.07], pose: {xyz: [0.8, 0.1, 0.755]}}
  - {name: cup, category: cup, color: red, size: [0.08, 0.08, 0.10], pose: {xyz: [0.7, -0.3, 0.77]}}
""")
    world = World.from_scenario(LoadScenario(filename=scenario))
    plant, scene_graph = AddMultibodyPlantSceneGraph(DiagramBuilder(), 0.001)
    robot = fetch.AddFetch(plant, RigidTransform())
    plant.Finalize()
    objects = SceneObjects(world, scene_graph, plant, plant.GetBodyByName(fetch.GRIPPER_FRAME, robot).index())
    inspector = scene_graph.model_inspector()
    frames = dict.fromkeys(inspector.GetFrameId(g) for g in objects.geometry_ids)
    assert len(frames) == 3
    for frame_id, name in zip(frames, ("table", "bowl", "cup")):
        proximity = inspector.GetGeometries(frame_id, Role.kProximity)
        assert set(proximity) <= set(objects.geometry_ids), name
        assert len(proximity) == {"table": 1, "bowl": 5, "cup": 1}[name]
        assert all(isinstance(inspector.GetShape(g), Box) for g in proximity), name
        drawn = inspector.GetGeometries(frame_id, Role.kIllustration)
        assert not set(proximity) & set(drawn) and len(drawn) == {"table": 1, "bowl": 17, "cup": 1}[name]
