"""Stacks of objects in a Scene: which objects rest on one another, and how a stack is told apart.

A stack ("the tall stack", "the tower on my left") is two or more movable objects, none of them
a support (lexicon.SUPPORT_CATEGORIES: a block on a box or a plate is "on the box", not a tower),
each resting on the one below: the bottom of the upper one within STACK_CONTACT_M of the top of
the lower one, and the upper one's centre over the lower one's footprint. These are geometric
features only; which words mean a stack, or the top of one, is learned (the corpus says them).
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.scene import Scene

STACK_CONTACT_M = 0.015
"""An object rests on another when its bottom is at most this far from the other's top [m]."""


def _rests_on(scene: Scene) -> np.ndarray:
    """(N, N) bool: [k, j] when object k rests on object j (both movable stack members)."""
    key = "rests_on"
    if key not in scene._cache:
        P, S = scene.positions, scene.sizes
        member = np.array(
            [
                bool(scene.movable[i]) and i != scene.held and scene.categories[i] not in lexicon.SUPPORT_CATEGORIES
                for i in range(scene.count)
            ]
        )
        bottom, top = P[:, 2] - 0.5 * S[:, 2], P[:, 2] + 0.5 * S[:, 2]
        out = np.zeros((scene.count, scene.count), dtype=bool)
        for j in np.flatnonzero(member):
            local = (P[:, :2] - P[j, :2]) @ scene.yaw_rotations[j]
            over = (np.abs(local[:, 0]) <= 0.5 * S[j, 0]) & (np.abs(local[:, 1]) <= 0.5 * S[j, 1])
            out[:, j] = member & over & (np.abs(bottom - top[j]) <= STACK_CONTACT_M)
            out[j, j] = False
        scene._cache[key] = out
    return scene._cache[key]


def stacks(scene: Scene) -> list[tuple[int, ...]]:
    """Groups of >= 2 objects resting on one another (connected components of "rests on"), each
    in scene order; the list in scene order of each stack's first member."""
    if "stacks" not in scene._cache:
        rests = _rests_on(scene)
        linked = rests | rests.T
        unseen = set(np.flatnonzero(linked.any(axis=1)).tolist())
        out = []
        while unseen:
            todo, component = [min(unseen)], []
            unseen.discard(todo[0])
            while todo:
                i = todo.pop()
                component.append(i)
                near = [j for j in np.flatnonzero(linked[i]).tolist() if j in unseen]
                unseen.difference_update(near)
                todo.extend(near)
            out.append(tuple(sorted(component)))
        scene._cache["stacks"] = sorted(out)
    return scene._cache["stacks"]
