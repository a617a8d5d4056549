"""What "the other one" means after a line: the object its description fits next best.

After "grab the blue block in the front row on my left" the other one is the other blue block in
the front row, the one "on my left" told apart, not the blue block nearest the chosen one in
another row. A clause's contrast (`contrast_of`) ranks the other objects by the learned factors'
score of its object phrase's own description (its colour, kind, "in the front row", ...: the
phrase's subtree with its children at their best) with its selector ("on my left", "the second",
"nearest to me") left out, since that is what the speaker used to pick one of them; objects the
description fits alike are ordered by their distance to the chosen one. The next line's
`Scene.other_of_previous` is the first of them with the chosen one's colour and kind (the objects
the factors learned "the other" of), the discourse state the conversation carried.
"""

from __future__ import annotations

from dgg_drake.grounding.groundings import ObjectGrounding
from dgg_drake.grounding.inference import NodeInference
from dgg_drake.grounding.scene import Scene

CONTRAST_SIZE = 6
"""How many other objects a clause's contrast keeps, best first."""

DISTANCE_TIE_BREAK = 1e-3
"""Log-potential per metre from the chosen object: orders objects the description fits alike by
nearness without outweighing any difference the factors make."""


def contrast_of(object_node: NodeInference | None, scene: Scene) -> tuple[str, ...]:
    """The objects other than the chosen one, best first, that the object phrase's description
    without its selector fits (at most CONTRAST_SIZE; () for a phrase that only points: "it",
    "that one").

    Args:
        object_node: The clause's object noun phrase after inference (best set), or None.
        scene: The scene it was grounded in.
    """
    if object_node is None or not object_node.children:
        return ()
    chosen_grounding = object_node.candidates[object_node.best]
    if not isinstance(chosen_grounding, ObjectGrounding):
        return ()
    # The phrase's own score of each candidate with its children fixed at their best readings.
    inside = object_node.message.copy()
    for position, child in enumerate(object_node.children):
        pair = object_node.pair_scores[position]
        if pair is None:
            continue
        fixed = pair[:, child.best] + child.message[child.best]
        if child.node.kind == "SEL":
            fixed = fixed - pair[:, child.best]  # what picked one of them out
        tie = object_node.tie_breaks[position] if position < len(object_node.tie_breaks) else None
        if tie is not None:
            fixed = fixed - tie[:, child.best]
        inside += fixed - object_node.child_terms[position]
    chosen = scene.index(chosen_grounding.name)
    distance = scene.distances_to(scene.positions[chosen])
    ranked = []
    for index, g in enumerate(object_node.candidates):
        if not isinstance(g, ObjectGrounding) or g.name == chosen_grounding.name:
            continue
        k = scene.index(g.name)
        if k == scene.held or not scene.movable[k]:
            continue
        ranked.append((float(inside[index]) - DISTANCE_TIE_BREAK * float(distance[k]), g.name))
    ranked.sort(key=lambda pair: -pair[0])
    return tuple(name for _, name in ranked[:CONTRAST_SIZE])


def previous_contrast(previous) -> tuple[str, ...]:
    """The contrast of the previous result's clause about its object, or () (a GroundingResult, or
    any context with an `object`: the corpus's conversations carry no clauses)."""
    if previous is None or getattr(previous, "object", None) is None:
        return ()
    for clause in getattr(previous, "clauses", ()):
        if clause.object == previous.object and clause.contrast:
            return clause.contrast
    return ()
