"""Two noun phrases joined by "and" ("between the plate and the bowl", "between the bowl and me"):
the candidates of their AND node. It has no factor of its own; inference.py scores each candidate by
its two children's messages, and the PP above it reads the set as one landmark.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding.features import NodeFeatures
from dgg_drake.grounding.groundings import Agent, Grounding, NoGrounding, ObjectGrounding, ObjectSet
from dgg_drake.grounding.parsing import PhraseNode


def conjunction_features(
    node: PhraseNode, children: list[NodeFeatures], beams: list[np.ndarray], scene
) -> NodeFeatures:
    """The candidates of an AND node ("the plate and the bowl", "the bowl and me"): the set of one
    object (or agent, by its role) of each noun phrase, for each pair of distinct ones among
    `beams` (indices of each child's candidates, best first), each set once (its first pair). No
    factor of its own: its score is its children's (inference.py)."""
    candidates, first, second, seen = [], [], [], set()
    order = {name: i for i, name in enumerate((*scene.names, *AGENT_ROLES))}
    for a in beams[0]:
        for b in beams[1]:
            first_g, second_g = children[0].candidates[a], children[1].candidates[b]
            pair = (_member_name(first_g, second_g, scene), _member_name(second_g, first_g, scene))
            if None in pair or pair[0] == pair[1] or all(name in AGENT_ROLES for name in pair):
                continue
            names = tuple(sorted(pair, key=order.__getitem__))
            if names not in seen:
                seen.add(names)
                candidates.append(ObjectSet(names))
                first.append(int(a))
                second.append(int(b))
    if not candidates:
        candidates, first, second = [NoGrounding()], [-1], [-1]
    n = len(candidates)
    return NodeFeatures(
        node,
        candidates,
        np.array(first, dtype=int),
        np.zeros(0, dtype=int),
        [np.zeros(0, dtype=int)] * n,
        np.zeros((n, 0)),
        second_bound=np.array(second, dtype=int),
    )


AGENT_ROLES = ("robot", "speaker")
"""How an agent is named in a set of landmarks ("between the bowl and me": {bowl, speaker})."""


def _member_name(g: Grounding, other: Grounding, scene) -> str | None:
    """The landmark a conjunct stands for: its object or agent; for a group ("between the cluster
    of greens and the cup") its member nearest the other conjunct's object, the side of the
    group that faces it (standing_groups.py: a group noun names a set)."""
    if isinstance(g, ObjectGrounding):
        return g.name
    if isinstance(g, Agent):
        return g.role
    if isinstance(g, ObjectSet) and isinstance(other, (ObjectGrounding, Agent)):
        target = scene.agent_position(other.role) if isinstance(other, Agent) else None
        if target is None and other.name in scene.names:
            target = scene.positions[scene.index(other.name)]
        members = [scene.index(n) for n in g.names if n in scene.names]
        if target is not None and members:
            d = np.linalg.norm(scene.positions[members, :2] - np.asarray(target)[:2], axis=1)
            return scene.names[members[int(np.argmin(d))]]
    return None
