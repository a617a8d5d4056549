"""Open containers: a bowl (or an object whose scenario entry says `shape: container`) is a floor and
four walls wherever the scene's geometry is used, and "in" puts an object on its floor, centred."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.mapping import PLACE_HEIGHT, Instruction, MappingError, TaskState, apply_instructions
from dgg_drake.mapping.goals import FIT_MARGIN, container_spot
from dgg_drake.metrics import rests_inside
from dgg_drake.scenario import LoadScenario, ScenarioError
from dgg_drake.world import CONTAINER_WALL, PLANNING_FLOOR_BELOW, RobotState, World, WorldObject

BOWL_SIZE = (0.24, 0.24, 0.08)
SCENE = """
name: containers
duration: 1.0
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: bowl, category: bowl, color: blue, size: [0.24, 0.24, 0.08], pose: {xyz: [0.72, 0.2, 0.76]}}
  - {name: red_block, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.72, 0.2, 0.755]}}
  - {name: plate, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [0.7, -0.25, 0.73]}}
"""


def obj(name, category, size, xyz, shape="box"):
    return WorldObject(name, category, "red", np.array(size, dtype=float), RigidTransform(xyz), shape=shape)


def held_world(held):
    """The table, a bowl on it and a plate; the robot at the origin holding `held` (1 cm under the
    gripper origin)."""
    objects = (
        obj("table", "table", (0.8, 1.2, 0.72), (0.95, 0, 0.36)),
        obj("bowl", "bowl", BOWL_SIZE, (0.72, 0.2, 0.76), shape="container"),
        obj("plate", "plate", (0.2, 0.2, 0.02), (0.7, -0.25, 0.73)),
        held,
    )
    X_WG = RigidTransform(held.position + [0.0, 0.0, 0.01])
    robot = RobotState(q=np.zeros(7), v=np.zeros(7), X_WG=X_WG, torso_lift=0.2, holding=held.name)
    return World(objects=objects, robot=robot)


def inside_any(boxes, point):
    return any(np.all(np.abs(b.X_WO.inverse().multiply(point)) <= 0.5 * b.size) for b in boxes)


def test_a_container_is_a_floor_and_four_walls_open_at_the_top():
    bowl = obj("bowl", "bowl", BOWL_SIZE, (0.72, 0.2, 0.76), shape="container")
    assert bowl.is_container and bowl.wall_thickness == CONTAINER_WALL
    boxes = bowl.obstacle_boxes()
    assert [b.name for b in boxes] == ["bowl", "bowl/wall_x+", "bowl/wall_x-", "bowl/wall_y+", "bowl/wall_y-"]
    np.testing.assert_allclose(bowl.inner_size, [0.22, 0.22, 0.07])
    assert bowl.floor_top_z == pytest.approx(0.72 + CONTAINER_WALL)
    # Every box lies in the bowl's box and together they reach all its faces but the top's middle.
    corners = np.vstack([b.corners() for b in boxes])
    np.testing.assert_allclose(corners.min(axis=0), bowl.corners().min(axis=0), atol=1e-12)
    np.testing.assert_allclose(corners.max(axis=0), bowl.corners().max(axis=0), atol=1e-12)
    for point in ([0.72, 0.2, 0.76], [0.82, 0.29, 0.79], [0.72, 0.2, 0.7301]):  # the inside is free
        assert not inside_any(boxes, np.array(point)), point
    for point in ([0.72, 0.2, 0.725], [0.835, 0.2, 0.79], [0.72, 0.085, 0.79]):  # floor, walls are not
        assert inside_any(boxes, np.array(point)), point
    # For the planner the floor reaches under the bowl (so its top can be lowered by the margin).
    floor = bowl.obstacle_boxes(PLANNING_FLOOR_BELOW)[0]
    assert floor.top_z == pytest.approx(bowl.floor_top_z) and floor.size[2] == pytest.approx(0.06)
    # Solid objects stay one box; a held container stays whole for the planner.
    block = obj("b", "block", (0.05, 0.05, 0.05), (0.5, 0.0, 0.745))
    assert block.obstacle_boxes() == (block,) and not block.is_container
    world = World(objects=(bowl, block), robot=RobotState(q=np.zeros(7), v=np.zeros(7), X_WG=RigidTransform()))
    assert len(world.as_obstacle_boxes().objects) == 6
    assert world.as_obstacle_boxes(keep_whole="bowl").object_names() == ("bowl", "b")


def test_in_puts_the_object_on_the_containers_floor_not_on_its_top():
    block = obj("red_block", "block", (0.05, 0.05, 0.05), (0.6, -0.1, 0.9))
    world = held_world(block)
    bowl = world.object("bowl")
    for relation in ("in", "into", "on"):  # "on" the bowl: its rim is no top face either
        state = apply_instructions(
            TaskState(), [Instruction("place", object="red_block", reference="bowl", relation=relation)], world
        )
        task = state.current
        assert task.kind == "place" and task.support == "bowl" and state.last_event == "placing red_block in bowl"
        np.testing.assert_allclose(task.spot[:2], bowl.position[:2], atol=1e-12)  # centred
        assert task.spot[2] == pytest.approx(bowl.floor_top_z + 0.025 + PLACE_HEIGHT)
        assert task.spot[2] + 0.025 < bowl.top_z  # the block's top is under the rim: it is inside
        # The gripper goes where the held block's centre lands on the spot.
        np.testing.assert_allclose(task.goal, task.spot + [0.0, 0.0, 0.01], atol=1e-9)
        np.testing.assert_allclose(state.parameters.target_position, task.goal, atol=1e-9)


def test_an_object_that_does_not_fit_or_a_support_that_is_no_container_is_refused():
    book = obj("book", "book", (0.22, 0.16, 0.03), (0.6, -0.1, 0.9))  # 27 cm across, the inside 22 cm
    world = held_world(book)
    with pytest.raises(MappingError, match=r"'book' \(27\.2 cm across\) does not fit in 'bowl' \(inside 22\.0 x 22\.0"):
        apply_instructions(TaskState(), [Instruction("place", object="book", reference="bowl", relation="in")], world)
    # Just fitting: its diagonal plus the margin to each wall is the inside.
    side = (0.22 - 2 * FIT_MARGIN) / np.sqrt(2) - 1e-6
    cube = obj("cube", "cube", (side, side, 0.05), (0.6, -0.1, 0.9))
    assert container_spot(world.object("bowl"), cube, held_world(cube))[2] < world.object("bowl").top_z
    wider = obj("cube", "cube", (side + 2e-6, side + 2e-6, 0.05), (0.6, -0.1, 0.9))
    with pytest.raises(MappingError, match="does not fit"):
        container_spot(world.object("bowl"), wider, held_world(wider))
    block = obj("red_block", "block", (0.05, 0.05, 0.05), (0.6, -0.1, 0.9))
    with pytest.raises(MappingError, match=r"cannot put something in 'plate': it is not an open container"):
        apply_instructions(
            TaskState(), [Instruction("place", object="red_block", reference="plate", relation="in")], held_world(block)
        )
    # Not held yet: the place is refused before the pick starts, not after the grasp.
    loose = obj("book", "book", (0.22, 0.16, 0.03), (0.6, -0.1, 0.735))
    world = held_world(loose)
    world = world.with_robot(RobotState(q=np.zeros(7), v=np.zeros(7), X_WG=RigidTransform([0.3, 0, 1.0])))
    with pytest.raises(MappingError, match="does not fit"):
        apply_instructions(TaskState(), [Instruction("place", object="book", reference="bowl", relation="in")], world)


def test_the_scenario_says_the_shape_and_an_object_may_start_inside_a_container():
    scenario = LoadScenario(data=SCENE)  # the block rests on the bowl's floor, inside its walls
    world = World.from_scenario(scenario)
    assert world.object("bowl").is_container and world.object("plate").shape == "cylinder"
    assert rests_inside(world.object("red_block"), world.object("bowl"))
    on_the_rim = world.object("red_block").with_pose(RigidTransform([0.72, 0.2, 0.825]))
    assert not rests_inside(on_the_rim, world.object("bowl"))
    # A closed box (the default) is no container; `shape: container` makes it an open one.
    box = "  - {name: box, category: box, color: brown, size: [0.2, 0.2, 0.1], pose: {xyz: [0.7, -0.5, 0.77]}"
    assert not World.from_scenario(LoadScenario(data=SCENE + box + "}\n")).object("box").is_container
    assert World.from_scenario(LoadScenario(data=SCENE + box + ", shape: container}\n")).object("box").is_container
    with pytest.raises(ScenarioError, match=r"unknown shape 'sphere' in objects\[4\]\.shape; expected one of: box, "):
        LoadScenario(data=SCENE + box + ", shape: sphere}\n")
    # Solid, the bowl would hold the block inside its box: the scene is impossible.
    with pytest.raises(ScenarioError, match=r"objects\[1\] \('bowl'\) and objects\[2\] \('red_block'\) overlap"):
        LoadScenario(
            data=SCENE.replace("pose: {xyz: [0.72, 0.2, 0.76]}}", "pose: {xyz: [0.72, 0.2, 0.76]}, shape: box}")
        )
    with pytest.raises(ScenarioError, match=r"objects\[1\] \('bowl'\) and objects\[2\] \('red_block'\) overlap"):
        LoadScenario(data=SCENE.replace("[0.72, 0.2, 0.755]", "[0.82, 0.2, 0.755]"))  # in the x+ wall
    with pytest.raises(ScenarioError, match=r"\('red_block'\) does not rest on anything.*above bowl; .*= 0\.7550"):
        LoadScenario(data=SCENE.replace("[0.72, 0.2, 0.755]", "[0.72, 0.2, 0.765]"))
    expect = "expect:\n  place: {object: red_block, %s}\n"
    with pytest.raises(ScenarioError, match=r"expect\.place\.inside: 'plate' is not an open container"):
        LoadScenario(data=SCENE + expect % "inside: plate")
    with pytest.raises(ScenarioError, match=r"expect\.place\.on: 'bowl' is an open container"):
        LoadScenario(data=SCENE + expect % "on: bowl")


@pytest.fixture(scope="module")
def diagrams():
    from dgg_drake.diagram import DiagramConfig, MakeDiagram

    scenario = LoadScenario(data=SCENE)
    return {physics: MakeDiagram(scenario, config=DiagramConfig(physics=physics)) for physics in (False, True)}


@pytest.mark.parametrize("physics", [False, True], ids=["kinematic", "physics"])
def test_the_clearance_monitor_sees_the_walls_and_not_the_inside(diagrams, physics):
    sim = diagrams[physics]
    context = sim.diagram.CreateDefaultContext()
    plant_context = sim.plant.GetMyMutableContextFromRoot(context)
    sim.plant.SetPositions(plant_context, sim.initial_plant_positions)
    monitor = sim.clearance_monitor

    def bowl_pairs(p_block):
        poses = {o.name: o.X_WO for o in sim.initial_world.objects}
        poses["red_block"] = RigidTransform(p_block)
        if physics:
            sim.plant.SetFreeBodyPose(plant_context, sim.plant.GetBodyByName("red_block"), poses["red_block"])
        else:  # the kinematic objects' poses are SceneObjects' state
            objects_context = sim.scene_objects.GetMyMutableContextFromRoot(context)
            state = objects_context.get_abstract_state(0).get_value()
            moved = tuple(poses[name] for name in sim.initial_world.object_names())
            objects_context.get_mutable_abstract_state(0).set_value(dataclasses.replace(state, poses=moved))
        query = sim.scene_graph.get_query_output_port().Eval(sim.scene_graph.GetMyContextFromRoot(context))
        pairs = monitor.measure(query, poses, "red_block")
        return [(d, counts) for d, part, other, _, counts in pairs if {part, other} == {"red_block", "bowl"}]

    # Resting on the floor in the middle: touching the floor (not counted), 8.5 cm from the walls.
    pairs = bowl_pairs([0.72, 0.2, 0.755])
    assert min(d for d, _ in pairs) == pytest.approx(0.0, abs=1e-6)
    assert all(d > 0.08 for d, counts in pairs if counts)
    # Pushed into the x+ wall (x 0.83-0.84 m; the block 0.795-0.845 m): a counted 1.5 cm penetration.
    pairs = bowl_pairs([0.82, 0.2, 0.755])
    assert min(d for d, counts in pairs if counts) == pytest.approx(-0.015, abs=1e-6)


def test_the_planner_and_scene_graph_get_the_walls(diagrams):
    sim = diagrams[False]
    names = sim.optimizer.planner.model.object_names
    assert {"bowl", "bowl/wall_x+", "bowl/wall_x-", "bowl/wall_y+", "bowl/wall_y-"} <= set(names)
    inspector = sim.scene_graph.model_inspector()
    from pydrake.geometry import Role

    bowl = [inspector.GetName(g) for g in sim.scene_objects.geometry_ids if "bowl" in inspector.GetName(g)]
    assert sorted(bowl) == ["bowl/floor", "bowl/wall_x+", "bowl/wall_x-", "bowl/wall_y+", "bowl/wall_y-"]
    assert all(inspector.GetProximityProperties(g) is not None for g in sim.scene_objects.geometry_ids)
    assert Role.kProximity  # the registered ids are the proximity ones


def test_a_released_object_over_the_bowl_lands_on_its_floor(diagrams):
    from dgg_drake.systems.scene_objects import GraspCommand

    sim = diagrams[False]
    simulator = sim.create_simulator()
    context = sim.scene_objects.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    grasp = sim.scene_objects.GetInputPort("grasp")
    grasp.FixValue(context, GraspCommand(1, "red_block"))  # grasped where it lies, in the bowl
    simulator.AdvanceTo(0.05)
    grasp.FixValue(context, GraspCommand(2, None))
    simulator.AdvanceTo(0.1)
    poses = sim.scene_objects.GetOutputPort("object_poses").Eval(context)
    # It stays on the floor (0.73 m), not dropped through it to the table (0.72 m) or put on the rim.
    assert poses["red_block"].translation()[2] == pytest.approx(0.755, abs=1e-9)


@pytest.fixture(scope="module")
def bowl_run(tmp_path_factory):
    """The shipped put_block_in_bowl scenario simulated by the CLI: (replay.html, report)."""
    import contextlib
    import io
    import json

    from dgg_drake import cli, paths

    out = tmp_path_factory.mktemp("bowl")
    html, report = out / "replay.html", out / "report.json"
    scenario = str(paths.SCENARIOS_DIR / "put_block_in_bowl.yaml")
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        code = cli.main(
            ["simulate", scenario, "--html", str(html), "--report", str(report), "--planning-latency", "0.3"]
        )
    assert code == 0
    return html, json.loads(report.read_text())


def test_the_shipped_scenario_puts_the_block_in_the_bowl_without_touching_its_walls(bowl_run):
    report = bowl_run[1]
    assert report["success"] and report["checks"]["place"]["inside"], report["checks"]
    assert report["collisions"] == 0 and report["min_clearance_m"] >= 0.0
    assert report["holding"] is None
    final = {o["name"]: np.array(o["xyz"]) for o in report["objects"]}
    np.testing.assert_allclose(final["red_block"][:2], final["bowl"][:2], atol=0.01)  # centred
    floor_top = final["bowl"][2] - 0.04 + CONTAINER_WALL
    assert final["red_block"][2] == pytest.approx(floor_top + 0.025, abs=0.002)  # on the floor, under the rim


def test_the_replay_draws_the_block_in_the_bowl_at_the_end(bowl_run):
    from dgg_drake.replay_browser import find_browser, headless_chromium, open_replay

    if find_browser() is None:
        pytest.skip("needs chromium and chromedriver")
    html, report = bowl_run
    drawn = """
      const out = {};
      viewer.scene_tree.object.traverse(o => {
        if (o.name === "red_block" || o.name === "bowl") {
          o.updateWorldMatrix(true, false);
          const e = o.matrixWorld.elements;
          out[o.name] = [e[12], -e[14], e[13]];  // Meshcat's frame is y up: back to x, y, z
        }
      });
      return out;"""
    with headless_chromium(width=640, height=360) as driver:
        open_replay(driver, html, 0.0)
        start = driver.execute_script(drawn)
        open_replay(driver, html, 19.9)
        end = driver.execute_script(drawn)
    np.testing.assert_allclose(start["red_block"], [0.65, -0.2, 0.745], atol=1e-3)  # on the table
    np.testing.assert_allclose(end["bowl"], [0.72, 0.2, 0.76], atol=2e-4)  # with physics it settles 71 um
    np.testing.assert_allclose(end["red_block"][:2], end["bowl"][:2], atol=0.01)  # drawn in the bowl ...
    assert end["red_block"][2] == pytest.approx(0.72 + CONTAINER_WALL + 0.025, abs=0.002)  # ... on its floor
