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
from dgg_drake.grounding.groundings import Select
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


def stack_selection(scene: Scene, selects, stack_sets, index: int) -> tuple[np.ndarray, np.ndarray]:
    """(satisfied, graded) of each selector for stack `index` of `stack_sets`: by height ("the
    tall stack", "the shorter tower": the top of its highest member), by where it stands ("the
    stack nearest to me", "the tower on my left": its footprint's centre), counted as objects are."""
    P, S = scene.positions, scene.sizes
    centres = np.array([P[list(g), :2].mean(axis=0) for g in stack_sets])
    heights = np.array([float(np.max(P[list(g), 2] + 0.5 * S[list(g), 2])) for g in stack_sets])
    satisfied, graded = np.zeros(len(selects)), np.zeros(len(selects))
    for c, h in enumerate(selects):
        if not isinstance(h, Select):
            continue
        n = max(h.n, 1)
        tie = 0.01
        if h.kind in ("tallest", "shortest", "largest", "smallest"):
            value = heights if h.kind in ("tallest", "largest") else -heights
            tie = 0.02  # half a block: towers of one count of blocks are one height
        elif h.kind in ("nearest", "farthest") and h.anchor in ("robot", "speaker", ""):
            d = np.linalg.norm(centres - scene.agent_position(h.anchor or "speaker")[:2], axis=1)
            value = -d if h.kind == "nearest" else d
        elif h.kind == "rank":
            origin, R = scene.frame_of(h.perspective or "robot")
            local = (centres - origin[:2]) @ R
            value = {"left": local[:, 1], "right": -local[:, 1], "front": -local[:, 0], "back": local[:, 0]}[
                h.side or "left"
            ]
        elif h.kind == "middle" and len(stack_sets) % 2 == 1:
            y = scene.horizontal_in("robot")[:, 1]
            value = np.array([float(np.mean(y[list(g)])) for g in stack_sets])
            n = (len(stack_sets) + 1) // 2
        else:
            continue
        rank = 1 + int((value > value[index] + tie).sum())
        tied = int((np.abs(value - value[index]) <= tie).sum()) > 1
        satisfied[c] = float(rank == n and not tied and n <= len(stack_sets))
        graded[c] = float(np.exp(-abs(rank - n)))
    return satisfied, graded
