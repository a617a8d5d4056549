"""Objects to keep away from: H's repulsion sources lie on them, and the planner grows their boxes.

"Don't put it on the book" makes the mapper put repulsion sources on the book (and "don't put it
there" on the rejected spot and what lies at it). The repulsion term is the paper's soft cost on
the gripper point: a hand carrying a can past the book from some starts came within 1.1 cm of it,
the can's side closer than the hand. So for the planner every object a source lies on (not the
table, which holds everything, nor the held object, nor the object the target is on or in) is
KEEP_AWAY_PADDING larger on every side, in its constraints and its dense checks alike: the hand, the
held object and the arm stay that far from it, a bound rather than a preference.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.world import World

KEEP_AWAY_PADDING = 0.03
"""How much larger a kept-away object is for the planner, on every side [m]: twice the collision
margin (PlannerOptions.collision_margin, 1.5 cm), so the dense check alone keeps 3 cm and the
margin's constraints aim at 4.5 cm. (5 cm, what `expect.avoid` asks for, was tried in the ninth
session: a hand that "don't put it there" found next to a bowl then started inside the bowl's
padded box, and no plan left it, seed 2026 episodes 27 and 28 of the benchmark; at 3 cm both
succeed.)"""
SOURCE_ON_OBJECT = 0.01
"""A repulsion source this close to an object's box (or inside it) lies on it [m] (the mapper puts
sources on the object's top face and at its centre)."""


def kept_away_objects(world: World, H: CostParameters, holding: str | None) -> tuple[str, ...]:
    """The names of the objects H's repulsion sources lie on (module docstring for which count)."""
    sources = np.asarray(H.repulsion_sources, dtype=float).reshape(-1, 3)
    if H.repulsion_weight <= 0 or len(sources) == 0:
        return ()
    target = np.asarray(H.target_position, dtype=float) if H.position_weight > 0 else None
    names = []
    for obj in world.objects:
        if obj.category == "table" or obj.name == holding:
            continue
        if target is not None and _over_footprint(obj, target, KEEP_AWAY_PADDING):
            continue  # the target is on it, in it or at it: it cannot be kept away from
        if any(_box_distance(obj, s) <= SOURCE_ON_OBJECT for s in sources):
            names.append(obj.name)
    return tuple(names)


def with_kept_away_padded(world: World, names) -> World:
    """A copy of `world` whose named objects are KEEP_AWAY_PADDING larger on every side."""
    if not names:
        return world
    grown = tuple(
        dataclasses.replace(o, size=np.asarray(o.size, dtype=float) + 2 * KEEP_AWAY_PADDING) if o.name in names else o
        for o in world.objects
    )
    return dataclasses.replace(world, objects=grown)


def _box_distance(obj, point) -> float:
    """Distance of `point` from obj's box [m] (0 inside)."""
    p_O = obj.X_WO.inverse() @ np.asarray(point, dtype=float)
    return float(np.linalg.norm(np.maximum(np.abs(p_O) - 0.5 * np.asarray(obj.size), 0.0)))


def _over_footprint(obj, point, inflate: float) -> bool:
    """Whether `point` lies over (or in, or under) obj's box footprint grown by `inflate`."""
    p_O = obj.X_WO.inverse() @ np.asarray(point, dtype=float)
    return bool(np.all(np.abs(p_O[:2]) <= 0.5 * np.asarray(obj.size)[:2] + inflate))
