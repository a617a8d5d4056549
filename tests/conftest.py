"""Shared test set-up: the planning latency of simulations, and the hand-made scenes tests share.

Simulations in tests react to a command a fixed 0.3 s after it (as `--planning-latency 0.3` does),
not after the planner's measured wall time: that depends on how loaded the machine is, and a test's
outcome must not. A test of the measured default asks for it with `@pytest.mark.measured_latency`.

Scenes are fixtures (a test asks for them by name): `make_world`, `kitchen` and `cluttered_blocks`
(table-top Worlds for grounding and mapping; the robot's base is at the origin facing +x, its left
+y, and the speaker stands across the table at x = 1.6 m facing the robot, so the speaker's left
is the robot's right), `table_top` (their table's top [m]), `planning_world` and `ready_arm` (the
planner tests' table with one obstacle box in the straight path, and their start). Scene fixtures
return the function that builds the World, so each call gives a fresh one.

Scenario text: `scene_yaml` writes a scenario's YAML with the tests' table (TABLE_ROW, the same table
as make_world's) and the objects given; `hand_made_run` turns a scenario text and a path of the
gripper into the Worlds a simulation would have logged, for the metrics tests.
"""

import dataclasses

import numpy as np
import pytest
from hypothesis import settings
from pydrake.math import RigidTransform

from dgg_drake.scenario import LoadScenario
from dgg_drake.systems import trajectory_optimizer
from dgg_drake.world import RobotState, World, WorldObject, pose_from_xyz_rpy_deg

TEST_PLANNING_LATENCY = 0.3  # [s]


settings.register_profile("long", deadline=None)  # hypothesis_budget.examples scales the examples


def pytest_configure(config):
    config.addinivalue_line("markers", "measured_latency: simulate with the planner's measured latency")


@pytest.fixture(autouse=True)
def _fixed_planning_latency(request, monkeypatch):
    if request.node.get_closest_marker("measured_latency"):
        return
    original = trajectory_optimizer.TrajectoryOptimizer.__init__

    def with_fixed_latency(self, *args, planning_latency=None, **kwargs):
        latency = TEST_PLANNING_LATENCY if planning_latency is None else planning_latency
        original(self, *args, planning_latency=latency, **kwargs)

    monkeypatch.setattr(trajectory_optimizer.TrajectoryOptimizer, "__init__", with_fixed_latency)


# --- the grounding and mapping tests' table-top scenes -------------------------------------------

_TABLE_TOP = 0.72
_SIZES = {
    "block": (0.05, 0.05, 0.05),
    "cube": (0.05, 0.05, 0.05),
    "cup": (0.08, 0.08, 0.1),
    "mug": (0.09, 0.08, 0.1),
    "can": (0.066, 0.066, 0.12),
    "bottle": (0.07, 0.07, 0.22),
    "bowl": (0.15, 0.15, 0.07),
    "box": (0.2, 0.15, 0.12),
    "book": (0.22, 0.16, 0.03),
    "laptop": (0.33, 0.23, 0.02),
    "plate": (0.22, 0.22, 0.02),
}


def _grounding_world(
    objects,
    holding=None,
    gripper=(0.5, 0.0, 1.0),
    gripper_velocity=(0.0, 0.0, 0.0),
    speaker_xyz=(1.6, 0.0, 1.6),
    speaker_yaw_deg=180.0,
) -> World:
    """A World with a table and `objects`: (name, category, colour, (x, y)) on the table top."""
    table = WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), pose_from_xyz_rpy_deg([0.95, 0.0, 0.36]))
    out = [table]
    for name, category, colour, xy in objects:
        size = np.array(_SIZES[category])
        z = _TABLE_TOP + size[2] / 2
        if name == holding:
            xyz = np.array(gripper) - [0, 0, size[2] / 2 + 0.02]
        else:
            xyz = [xy[0], xy[1], z]
        out.append(WorldObject(name, category, colour, size, pose_from_xyz_rpy_deg(xyz)))
    velocity = np.zeros(6)
    velocity[3:6] = gripper_velocity
    robot = RobotState(
        q=np.zeros(7),
        v=np.zeros(7),
        X_WG=pose_from_xyz_rpy_deg(gripper),
        V_WG=velocity,
        X_WB=pose_from_xyz_rpy_deg([0, 0, 0]),
        holding=holding,
    )
    return World(objects=tuple(out), robot=robot, X_WS=pose_from_xyz_rpy_deg(speaker_xyz, [0, 0, speaker_yaw_deg]))


def _cluttered_blocks() -> World:
    """The scene of scenarios/pick_second_green_from_your_right.yaml (many same-coloured blocks)."""
    return _grounding_world(
        [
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
        ]
    )


def _kitchen() -> World:
    """A few different objects, the can held."""
    return _grounding_world(
        [
            ("cup", "cup", "white", (0.7, 0.2)),
            ("plate", "plate", "blue", (0.75, -0.25)),
            ("book", "book", "brown", (0.95, 0.05)),
            ("red_block", "block", "red", (0.6, -0.05)),
            ("green_block", "block", "green", (0.72, 0.3)),
            ("can", "can", "silver", (0.5, 0.0)),
            ("laptop", "laptop", "black", (1.05, -0.3)),
        ],
        holding="can",
    )


@pytest.fixture(scope="session")
def make_world():
    """make_world(objects, holding=None, gripper=..., ...) -> World: a table and `objects`, each
    (name, category, colour, (x, y)) standing on its top."""
    return _grounding_world


@pytest.fixture(scope="session")
def kitchen():
    """kitchen() -> World: a few different objects, the can held."""
    return _kitchen


@pytest.fixture(scope="session")
def cluttered_blocks():
    """cluttered_blocks() -> World: the scene of scenarios/pick_second_green_from_your_right.yaml."""
    return _cluttered_blocks


@pytest.fixture(scope="session")
def table_top():
    """The height of make_world's table top [m]."""
    return _TABLE_TOP


# --- the planner tests' scene --------------------------------------------------------------------

_PLANNING_READY = np.array([0.22, -0.75, -0.89, 1.22, -0.31, 1.68, 0.04])  # gripper near (0.46, -0.26, 0.99)


def _planning_world() -> World:
    def box(name, size, xyz):
        return WorldObject(name, "box", "white", np.array(size, float), RigidTransform(xyz))

    objects = (
        box("table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36]),
        box("obstacle", [0.08, 0.08, 0.26], [0.65, -0.05, 0.85]),
    )
    return World(
        objects=objects,
        robot=RobotState(q=_PLANNING_READY, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2),
    )


@pytest.fixture(scope="session")
def planning_world():
    """planning_world() -> World: a table and one obstacle box in the straight path, the arm at
    ready_arm."""
    return _planning_world


@pytest.fixture(scope="session")
def ready_arm():
    """(7,) the planner tests' start [rad]: gripper_link near (0.46, -0.26, 0.99) m."""
    return _PLANNING_READY


# --- scenario text and hand-made runs ------------------------------------------------------------

TABLE_ROW = "{name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}"
"""The tests' table as a scenario object: 0.8 x 1.2 m, its top at z = 0.72 m, centred at x = 0.95 m."""


def _scene_yaml(fields: str, *objects: str) -> str:
    """Scenario YAML text: `fields` (top-level YAML, e.g. "name: t\nduration: 3.0\n"), then an
    `objects:` list holding the tests' table and `objects` (each one flow-style YAML mapping)."""
    rows = "".join(f"  - {row}\n" for row in (TABLE_ROW, *objects))
    return fields.rstrip("\n") + "\nobjects:\n" + rows


def _hand_made_run(scenario_text, gripper_positions, speeds, holding, object_positions=None, dt=0.1):
    """(scenario, worlds): the scenario loaded from `scenario_text` and one World per step i at time
    dt * i [s], the gripper at gripper_positions[i] (W, m) moving along +x at speeds[i] [m/s] (every
    arm joint at that speed too), holding holding[i] (an object name or None), and the objects of
    object_positions[i] ({name: xyz}; the scenario's poses where None) moved there."""
    scenario = LoadScenario(data=scenario_text)
    base = World.from_scenario(scenario)
    object_positions = object_positions or [None] * len(gripper_positions)
    worlds = []
    for i, (p_WG, speed, held, moved) in enumerate(zip(gripper_positions, speeds, holding, object_positions)):
        robot = dataclasses.replace(
            base.robot,
            X_WG=RigidTransform(np.asarray(p_WG, dtype=float)),
            V_WG=np.array([0, 0, 0, speed, 0, 0.0]),
            v=np.full(7, speed),
            holding=held,
        )
        world = base
        if moved:
            world = base.with_object_poses(
                {name: RigidTransform(np.asarray(p, dtype=float)) for name, p in moved.items()}
            )
        worlds.append(dataclasses.replace(world, robot=robot, time=dt * i))
    return scenario, worlds


@pytest.fixture(scope="session")
def scene_yaml():
    """scene_yaml(fields, *objects) -> scenario YAML text with the tests' table (TABLE_ROW) first."""
    return _scene_yaml


@pytest.fixture(scope="session")
def hand_made_run():
    """hand_made_run(scenario_text, gripper_positions, speeds, holding, object_positions=None, dt=0.1)
    -> (scenario, worlds): a logged run made by hand (see _hand_made_run)."""
    return _hand_made_run
