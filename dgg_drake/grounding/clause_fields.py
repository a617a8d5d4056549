"""From a clause's inferred groundings to the fields of its ClauseResult: the object and landmark
named, the runner-up objects, the direction vector in W, which nodes decide the outcome and whether
the speaker lets the robot choose ("a red block"). Pure functions of the inference and the Scene.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.features import names_row_membership
from dgg_drake.grounding.groundings import (
    Agent,
    Location,
    ObjectGrounding,
    ObjectSet,
    Select,
)
from dgg_drake.grounding.inference import NodeInference
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import CLEAR_MARGIN_M, select_values

AMBIGUITY_RATIO = 0.5
"""A noun phrase is ambiguous when its second-best object is at least this probable relative to the best."""


_GROUP_HEADS = lexicon.GROUP_NOUNS | lexicon.ROW_NOUNS | lexicon.STACK_NOUNS
"""Head nouns of a group whose members a selector can single out ("the top block of the stack")."""

INDEFINITE_WORDS = frozenset({"a", "an", "any", "some", "either"})
"""Determiners that let the robot choose ("a red block", "any of them"): no need to ask which."""


class _Fields:
    """Attribute view of a dict for latent.latent_key."""

    def __init__(self, d):
        self.__dict__.update(d)


def _decision_nodes(
    root: NodeInference, vp: NodeInference | None, free_object: NodeInference | None = None
) -> list[NodeInference]:
    """The nodes whose groundings make the outcome: the root (a negation), the command, its
    object, places, modifiers and distances, and the landmarks of its places. For an object the
    speaker lets the robot choose (`free_object`), its description counts, not which one."""
    nodes = [root] if root is not vp else []
    if vp is not None:
        nodes.append(vp)
        for child in vp.children:
            nodes.extend(child.children if child is free_object else [child])
            if child.node.kind == "PP" and child.children:
                nodes.append(child.children[0])
    return nodes


def _is_membership(node: NodeInference) -> bool:
    """A PP grounded as membership of a set ("of the tall stack", "of the reds")."""
    grounding = node.candidates[node.best] if node.node.kind == "PP" else None
    return isinstance(grounding, Location) and grounding.relation == "member_of"


def _is_indefinite(object_node: NodeInference) -> bool:
    """ "a red block", "any one", "one of the red blocks": the speaker lets the robot choose."""
    words = [w.lower() for w in object_node.node.words]
    if words[:1] and words[0] in INDEFINITE_WORDS:
        return True
    # A selector of the object singles one member of its own group out ("the top block of the
    # tall stack", "the left one of the pair"): the description names one object, so which one
    # counts, as for any other. A group nested deeper ("the blue one closer to me in the square
    # of four blocks") leaves the object's own selector comparing among more than that group.
    if any(c.node.kind == "SEL" for c in object_node.children) and any(
        _is_membership(c) and names_row_membership(c.node, _GROUP_HEADS) for c in object_node.children
    ):
        return False
    return any(
        isinstance(c.candidates[c.best], Location) and c.candidates[c.best].relation == "member_of"
        for c in object_node.walk()
        if c.node.kind == "PP"
    )


def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


def _object_name(g, scene: Scene) -> str | None:
    if isinstance(g, ObjectGrounding):
        return g.name
    if isinstance(g, ObjectSet) and g.names:
        # A set as the object ("pick up the red blocks"): the member nearest the gripper.
        indices = [scene.names.index(n) for n in g.names]
        d = scene.distances_to(scene.p_WG)[indices]
        return g.names[int(np.argmin(d))]
    return None


def _landmark_name(g, scene: Scene) -> str | None:
    if isinstance(g, ObjectGrounding):
        return g.name
    if isinstance(g, Agent):
        return g.role
    if isinstance(g, ObjectSet):
        return g.names[0] if len(g.names) == 1 else ",".join(g.names)
    return None


def _alternatives(object_node: NodeInference, scene: Scene):
    """Objects the phrase may mean, under the description the best grounding read: the score of
    each object candidate with the phrase's children (its adjective, noun, "of the red blocks",
    ...) fixed at their best groundings, softmaxed. Plain max-marginals let every object pick its
    own reading of the children, so for "one of the red blocks" the blue block (read as "in front
    of the red block") outranked the other red block, and "don't pick up that one" then switched
    to the blue block (Table I trials 4, 8, 9 at 1k samples)."""
    mm = object_node.max_marginal.copy()
    for position, child in enumerate(object_node.children):
        pair = object_node.pair_scores[position]
        if pair is not None:
            mm += pair[:, child.best] + child.message[child.best] - object_node.child_terms[position]
    names, scores = [], []
    for index, g in enumerate(object_node.candidates):
        if isinstance(g, ObjectGrounding):
            names.append(g.name)
            scores.append(mm[index])
    if not names:
        return (), False
    scores = np.asarray(scores)
    p = np.exp(scores - scores.max())
    p /= p.sum()
    order = np.argsort(-p)[:4]
    best_grounding = object_node.candidates[object_node.best]
    best_name = best_grounding.name if isinstance(best_grounding, ObjectGrounding) else None
    alternatives = tuple((names[i], round(float(p[i]), 4)) for i in order if names[i] != best_name)[:3]
    ambiguous = False
    if best_name is not None and alternatives:
        best_p = float(p[names.index(best_name)])
        ambiguous = alternatives[0][1] >= AMBIGUITY_RATIO * best_p
        if not ambiguous and _describes(object_node):
            alike = _described_alike(object_node, mm, names.index(best_name), scene)
            if alike is not None:
                # The object the words fit as well comes first: it is the one the question names.
                ambiguous = True
                rival = object_node.candidates[alike].name
                alternatives = ((rival, round(float(p[names.index(rival)]), 4)),) + tuple(
                    a for a in alternatives if a[0] != rival
                )[:2]
    return alternatives, ambiguous


def _describes(object_node: NodeInference) -> bool:
    """Whether the noun phrase describes its object (a colour, a kind, a selector, a place) rather
    than pointing at it ("it", "that one"), which only the context can resolve."""
    for child in object_node.children:
        g = child.candidates[child.best]
        if child.node.kind in ("ADJ", "SEL", "PP"):
            return True
        if child.node.kind == "NOUN" and getattr(g, "category", "generic") != "generic":
            return True
    return False


def _described_alike(object_node: NodeInference, mm: np.ndarray, best: int, scene: Scene) -> int | None:
    """The candidate index of another object that fits the phrase's own words as well as the chosen
    one (`best`, an index among its object candidates; `mm` as in _alternatives), or None: judged
    on the phrase's subtree with its children at their best, without what the rest of the command
    adds (the verb's liking for the object the gripper is near or the previous command's object)
    and without its PP's preference for the object nearest the gripper. Those break a tie between
    equal descriptions; they do not make one of them the one meant. Nor does a rank that holds by
    less than its clear margin (_rank_rivals): the selector fits those rivals as it fits the
    chosen object."""
    outside = object_node.max_marginal - object_node.message
    inside = mm - outside
    objects = [i for i, g in enumerate(object_node.candidates) if isinstance(g, ObjectGrounding)]
    chosen = objects[best]
    for position, child in enumerate(object_node.children):
        tie = object_node.tie_breaks[position] if position < len(object_node.tie_breaks) else None
        if tie is not None:
            inside = inside - tie[:, child.best]
        pair = object_node.pair_scores[position]
        if pair is not None and child.node.kind == "SEL":
            for rival in _rank_rivals(object_node, child.candidates[child.best], chosen, scene):
                inside[rival] += pair[chosen, child.best] - pair[rival, child.best]
    others = [i for i in objects if i != chosen]
    if not others:
        return None
    closest = max(others, key=lambda i: inside[i])
    return closest if inside[closest] >= inside[chosen] + np.log(AMBIGUITY_RATIO) else None


def _rank_rivals(object_node: NodeInference, select, chosen: int, scene: Scene) -> list[int]:
    """The noun phrase's other object candidates that a rank selector ("on my right", "the
    leftmost") does not clearly set apart from its chosen one: of the chosen object's description,
    no further than CLEAR_MARGIN_M from it along the selector's axis. The corpus says a rank only
    with more to spare, so a person saying one there has not told the two apart."""
    if not isinstance(select, Select) or select.kind not in CLEAR_MARGIN_M:
        return []
    candidates = object_node.candidates
    k = scene.index(candidates[chosen].name)
    value = select_values(scene, select)
    described = object_node.features.comparison[k]
    return [
        i
        for i, g in enumerate(candidates)
        if i != chosen
        and isinstance(g, ObjectGrounding)
        and described[scene.index(g.name)]
        and abs(value[scene.index(g.name)] - value[k]) <= CLEAR_MARGIN_M[select.kind] + 1e-9
    ]


def _direction_vector(direction, perspective, scene: Scene, reference):
    if direction is None:
        return None
    if direction == "up":
        return np.array([0.0, 0.0, 1.0])
    if direction == "down":
        return np.array([0.0, 0.0, -1.0])
    if direction in ("toward_speaker", "away_from_speaker"):
        d = scene.p_WS - scene.p_WG
        d[2] = 0.0
        d /= np.linalg.norm(d) + 1e-9
        return d if direction == "toward_speaker" else -d
    if direction in ("toward_robot", "away_from_robot"):  # "towards yourself": the robot's back
        direction, perspective = ("back" if direction == "toward_robot" else "forward"), "robot"
    _, R = scene.frame_of(perspective)
    local = {"left": (0.0, 1.0), "right": (0.0, -1.0), "forward": (1.0, 0.0), "back": (-1.0, 0.0)}.get(direction)
    if local is None:
        return None
    xy = R @ np.array(local)
    return np.array([xy[0], xy[1], 0.0])
