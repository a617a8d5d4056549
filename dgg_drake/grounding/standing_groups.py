"""Groups of objects standing together, of one colour or of several: what a group noun ("the pair
of yellows", "the square of four blocks", "the ring of blocks around the bowl", "the bunch of
greens") can name.

`scene_geometry.spatial_clusters` finds the groups of one colour (the ones the corpus writes of);
people also name a group of mixed colours by its shape ("the square of four blocks" of two blues
and two oranges). `standing_groups` adds those: connected components, any colour, of the
movable objects of one category standing on their own on the table (no support such as a plate
or a book, none in a stack), linked when at most MIXED_GROUP_DISTANCE_M apart. Which group a phrase means, and
whether it means one at all, is the learned factors' choice; these are candidates and geometry.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.groundings import ObjectSet
from dgg_drake.grounding.numbers import number_value
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import CLUSTER_DISTANCE_M, _same_group, rows, spatial_clusters
from dgg_drake.grounding.stacks import stacks

MIXED_GROUP_DISTANCE_M = CLUSTER_DISTANCE_M + 0.001
"""Objects of one category and any colours whose centres are at most this far apart [m] stand
in one group (single linkage): a cluster's distance, with a millimetre to spare so that eight
blocks laid out in a ring 13 cm from one another are one ring, not arcs split by rounding."""
MAX_GROUP_MEMBERS = 8
"""A group of mixed colours has at most this many members: more is a part of the table's layout
(rows side by side), not a group someone names."""


def standing_groups(scene: Scene) -> list[tuple[int, ...]]:
    """The clusters of one colour (scene_geometry.spatial_clusters), then the groups of mixed
    colours that are not one of them, each as sorted object indices."""
    key = "standing_groups"
    if key not in scene._cache:
        clusters = list(spatial_clusters(scene))
        stacked = {i for s in stacks(scene) for i in s}
        members = [
            i
            for i in range(scene.count)
            if scene.movable[i]
            and i != scene.held
            and i not in stacked
            and scene.categories[i] not in lexicon.SUPPORT_CATEGORIES
        ]
        P = scene.positions[:, :2]
        unseen = set(members)
        mixed = []
        while unseen:
            todo = [min(unseen)]
            unseen.discard(todo[0])
            component = []
            while todo:
                i = todo.pop()
                component.append(i)
                near = [
                    j
                    for j in unseen
                    if np.linalg.norm(P[i] - P[j]) <= MIXED_GROUP_DISTANCE_M
                    and _base(scene.categories[j]) == _base(scene.categories[i])
                ]
                unseen.difference_update(near)
                todo.extend(near)
            group = tuple(sorted(component))
            colours = {scene.colors[i] for i in group}
            if 2 <= len(group) <= MAX_GROUP_MEMBERS and len(colours) > 1 and group not in clusters:
                mixed.append(group)
        scene._cache[key] = clusters + mixed
    return scene._cache[key]


def _base(category: str) -> str:
    """A category as a group is told apart: a cube stands with blocks, a mug with cups."""
    return {"cube": "block", "mug": "cup"}.get(category, category)  # as candidates.np_candidates groups them


def group_of(scene: Scene) -> np.ndarray:
    """(N, N) bool: [k, m] when k and m stand in one of standing_groups (k with itself always)."""
    return _same_group(scene, "standing_group_of", standing_groups)


def group_candidates(scene: Scene) -> list[ObjectSet]:
    """What a group noun can name: the standing groups, the rows and the stacks, as ObjectSets."""
    key = "group_candidates"
    if key not in scene._cache:
        seen = dict.fromkeys(standing_groups(scene) + rows(scene) + stacks(scene))
        scene._cache[key] = [ObjectSet(tuple(scene.names[i] for i in g)) for g in seen]
    return scene._cache[key]


COUNT_NOUNS = {"pair": 2, "pairs": 2, "couple": 2, "trio": 3}
"""Group nouns that say how many stand in the group."""


def said_count(head: str, children) -> int | None:
    """How many objects a group noun phrase says its group holds: "the pair" 2, "the group of
    four greens" / "the cluster of 4 green blocks" 4 (a number word of its "of" phrase), else None.

    Args:
        head: The head noun.
        children: The noun phrase's children (PhraseNodes).
    """
    if head in COUNT_NOUNS:
        return COUNT_NOUNS[head]
    for child in children:
        if child.kind == "PP" and child.words == ("of",):
            for np_child in child.children:
                for word in np_child.words:
                    value = number_value(word)
                    if value is not None and float(value).is_integer() and 2 <= value <= MAX_GROUP_MEMBERS:
                        return int(value)
    return None


def group_candidates_of(scene: Scene, count: int | None) -> list[ObjectSet]:
    """group_candidates of `count` members when some group has that many (a phrase's count is
    what tells a pair from a square of four); all of them otherwise."""
    groups = group_candidates(scene)
    if count is None:
        return groups
    return [g for g in groups if len(g.names) == count] or groups
