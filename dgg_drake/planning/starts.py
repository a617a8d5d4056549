"""Arm starts for testing a scenario from anywhere: tucked, ready, and seeded random ones.

A user does not choose where the robot is when they speak, so every scenario is also run from
the tucked pose, the ready pose and random starts inside the joint limits (`dgg-drake evaluate
--starts`). A random start is drawn uniformly inside the limits (the continuous roll joints in
[-pi, pi)) and kept only if the arm, and the object the scenario holds (centred on gripper_link,
as the simulation holds it), is at least START_CLEARANCE from everything, itself included: a pose
the robot could really be resting in.
"""

from __future__ import annotations

import copy
import zlib

import numpy as np

from dgg_drake.fetch import READY_ARM_POSITIONS, TUCKED_ARM_POSITIONS
from dgg_drake.planning.commands import initial_world
from dgg_drake.planning.model import PlanningModel
from dgg_drake.scenario import Scenario
from dgg_drake.world import ARM_JOINT_NAMES, World

START_CLEARANCE = 0.03
"""A random start keeps every link and the held object this far from everything [m] (twice the
planner's 1.5 cm margin: a start inside the margin is a start contact, not a resting pose)."""
MAX_DRAWS = 2000
"""Random configurations drawn per start before giving up."""
NAMED_STARTS = {"tucked": TUCKED_ARM_POSITIONS, "ready": READY_ARM_POSITIONS}


def start_names(random_starts: int = 3) -> tuple[str, ...]:
    """("tucked", "ready", "random_0", ..., "random_{random_starts-1}")."""
    return (*NAMED_STARTS, *(f"random_{k}" for k in range(random_starts)))


def with_start(scenario: Scenario, q) -> Scenario:
    """A copy of `scenario` whose arm starts at q (7,) [rad], named the same."""
    changed = copy.deepcopy(scenario)
    changed.robot.initial_positions = {
        name: float(value) for name, value in zip(ARM_JOINT_NAMES, np.asarray(q, dtype=float))
    }
    return changed


def start_configuration(
    scenario: Scenario, name: str, seed: int = 0, model: PlanningModel | None = None
) -> np.ndarray:
    """The arm configuration (7,) of start `name` for `scenario` (see start_names).

    "random_k" is the k-th clear random start drawn with `seed` (the same seed and scene give the
    same starts).

    Raises:
        ValueError: An unknown name, or no clear random start in MAX_DRAWS draws.
    """
    if name in NAMED_STARTS:
        return np.array(NAMED_STARTS[name], dtype=float)
    if not name.startswith("random_") or not name[len("random_"):].isdigit():
        raise ValueError(f"unknown start {name!r}; expected tucked, ready or random_<k>")
    index = int(name[len("random_"):])
    return random_clear_starts(scenario, index + 1, seed, model)[index]


def random_clear_starts(
    scenario: Scenario, count: int, seed: int = 0, model: PlanningModel | None = None
) -> list[np.ndarray]:
    """`count` random arm configurations inside the limits, clear of everything (module docstring).

    Raises:
        ValueError: Fewer than `count` clear configurations in MAX_DRAWS draws.
    """
    model = model or PlanningModel(World.from_scenario(scenario))
    context = model.create_context()
    lower = np.where(np.isfinite(model.position_lower), model.position_lower, -np.pi)
    upper = np.where(np.isfinite(model.position_upper), model.position_upper, np.pi)
    # Each scene its own stream (the same seed and scene give the same starts).
    rng = np.random.default_rng([seed, zlib.crc32(scenario.name.encode())])
    starts = []
    for _ in range(MAX_DRAWS):
        q = rng.uniform(lower, upper)
        if is_clear_start(scenario, q, model, context):
            starts.append(q)
            if len(starts) == count:
                return starts
    raise ValueError(
        f"scenario {scenario.name!r}: only {len(starts)} of {count} random starts are "
        f"{START_CLEARANCE} m clear in {MAX_DRAWS} draws (seed {seed})"
    )


def is_clear_start(scenario: Scenario, q, model: PlanningModel, context=None) -> bool:
    """Whether the arm at q, holding the scenario's held object, is START_CLEARANCE from all."""
    context = context or model.create_context()
    world = initial_world(with_start(scenario, q), model)
    model.configure(context, world, q, world.robot.holding)
    clearance, _ = model.min_clearances(context, np.asarray(q)[None], START_CLEARANCE)
    return bool(clearance[0] >= START_CLEARANCE)
