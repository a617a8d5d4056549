"""The `dgg-drake plan` command's core: one planning problem from a scenario's initial state.

    dgg-drake plan SCENARIO.yaml --target x,y,z [--avoid NAME ...] [--solver snopt|ipopt] [--json]

The cost parameters are those of a plain reach: collision and smoothness at their defaults, the
end-effector position term towards the target, and, for every `--avoid` name, a repulsion source at
that object's centre (repulsion_weight 1, c = 10 /m). The robot starts at rest at the scenario's
initial arm configuration; an object the scenario says is held starts centred on gripper_link with
its scenario orientation (the convention of systems.scene_objects.SceneObjects).
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.math import RigidTransform

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import SOLVERS, MotionPlanner, PlannerOptions
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

AVOID_REPULSION_WEIGHT = 1.0
AVOID_REPULSION_CONSTANT = 10.0  # [1/m]


def parse_xyz(text: str) -> list[float]:
    """'x,y,z' -> [x, y, z] [m]; ValueError naming the text otherwise (for the CLI's --target)."""
    parts = [part.strip() for part in str(text).split(",")]
    try:
        values = [float(part) for part in parts]
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise ValueError(f"--target {text!r}: expected three numbers x,y,z in metres, e.g. 0.8,0.1,0.8")
    return values


def initial_world(scenario, model: PlanningModel | None = None) -> World:
    """The World at the scenario's start, with the gripper pose and a held object's pose set.

    Args:
        scenario: A validated Scenario.
        model: The PlanningModel of its scene, for the gripper's forward kinematics (one is built
            if None).
    """
    world = World.from_scenario(scenario)
    model = model or PlanningModel(world)
    X_WG = model.gripper_pose(model.create_context(), world.robot.q)
    world = World.from_scenario(scenario, X_WG=X_WG)
    if world.robot.holding is not None:
        held = world.object(world.robot.holding)
        world = world.with_object_poses({held.name: RigidTransform(held.X_WO.rotation(), X_WG.translation())})
    return world


def plan_command(
    scenario_path: str,
    target_xyz: list[float],
    avoid: list[str],
    solver: str = "snopt",
    on_result=None,
) -> dict:
    """Plans from the scenario's initial state to `target_xyz` and returns the result's numbers.

    Args:
        scenario_path: A scenario YAML file.
        target_xyz: gripper_link target [x, y, z] in the world [m].
        avoid: Names of scenario objects the end effector should keep away from (repulsion).
        solver: "snopt" or "ipopt".
        on_result: Optional callable(scenario=, world=, parameters=, plan=) given the problem and
            the PlanResult (for `plan --html`, which draws the planned motion).

    Returns:
        PlanResult.to_dict() plus "scenario", "target" and "avoid".

    Raises:
        ValueError: A bad target, an unknown object name in `avoid`, an unknown solver, or a bad
            scenario file (ScenarioError).
    """
    if solver not in SOLVERS:
        raise ValueError(f"--solver {solver!r}: expected one of {', '.join(SOLVERS)}")
    target = np.asarray(target_xyz, dtype=float).reshape(-1)
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise ValueError(f"--target {target_xyz!r}: expected three finite numbers x, y, z [m]")
    scenario = LoadScenario(filename=scenario_path)
    # One planning model: the planner's, also for the gripper pose of the initial world (the
    # poses in a World do not change which model fits it).
    # The planner sees every object as one box: an open container as its floor and walls.
    holding = scenario.robot.holding
    planner = MotionPlanner(World.from_scenario(scenario).as_obstacle_boxes(holding), PlannerOptions(solver=solver))
    world = initial_world(scenario, planner.model)
    names = world.object_names()
    unknown = [name for name in avoid if name not in names]
    if unknown:
        raise ValueError(f"--avoid {', '.join(unknown)}: no such object; the scenario has: {', '.join(names)}")
    sources = np.array([world.object(name).position for name in avoid]).reshape(-1, 3)
    H = CostParameters(
        position_weight=1.0,
        target_position=target,
        repulsion_weight=AVOID_REPULSION_WEIGHT if len(sources) else 0.0,
        repulsion_constant=AVOID_REPULSION_CONSTANT,
        repulsion_sources=sources,
    )
    result = planner.plan(world.as_obstacle_boxes(holding), H, world.robot.q, np.zeros(len(world.robot.q)), holding)
    if on_result is not None:
        on_result(scenario=scenario, world=world, parameters=H, plan=result)
    out = result.to_dict()
    out.update({"scenario": str(scenario_path), "target": target.tolist(), "avoid": list(avoid)})
    return out
