"""The pairwise dense features of the grounding graph: one block per (parent kind, child kind).

`pair_features(parent, child, ctx)` -> (P, C, PAIR_SIZES[(parent kind, child kind)]) float array for
the P parent and C child candidates of a factor (features.py builds their NodeFeatures): the
children's groundings against the geometry of E (colour/category match of an object with its
adjective/noun, whether it satisfies a selector among the objects its description fits, how well it
stands in a relation to a landmark, command x object type). Each feature involves the parent's
grounding and one child's, which keeps exact inference a dynamic program (inference.py).
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.features import (
    _COMMAND_INDEX,
    _LANDMARK_TYPES,
    _NP_TYPES,
    _NUM_COMMANDS,
    _NUM_RELATIONS,
    _RELATION_INDEX,
    PAIR_SIZES,
    FeatureContext,
    NodeFeatures,
    _landmark_type,
)
from dgg_drake.grounding.groundings import (
    LEVEL_KINDS,
    Agent,
    Direction,
    Distance,
    Grounding,
    Location,
    ObjectGrounding,
    ObjectSet,
    Orientation,
    Region,
    Select,
    Speed,
)
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import (
    location_scores,
    row_selection,
    rows,
    select_satisfaction,
    stack_selection,
)
from dgg_drake.grounding.stacks import stacks
from dgg_drake.grounding.standing_groups import standing_groups

HANDIEST_COLUMN = _NUM_RELATIONS + 4
"""The (NP, PP) pair feature that breaks a tie between objects standing in the relation equally well
in favour of the one nearest the gripper (paper Table III: "one of the red objects" is the handiest)."""


# ------------------------------------------------------------------------------------ pairs
def pair_features(parent: NodeFeatures, child: NodeFeatures, ctx: FeatureContext) -> np.ndarray:
    """(n_parent, n_child, PAIR_SIZES[(parent kind, child kind)]) pairwise features."""
    kind, child_kind = parent.node.kind, child.node.kind
    scene = ctx.scene
    P, C = len(parent.candidates), len(child.candidates)
    size = PAIR_SIZES[(kind, child_kind)]
    if (kind, child_kind) == ("NEG", "VP"):
        out = np.zeros((P, C, size))
        for p, g in enumerate(parent.candidates):
            for c, h in enumerate(child.candidates):
                out[p, c, (0 if g.negated else 1) * _NUM_COMMANDS + _COMMAND_INDEX[h.kind]] = 1.0
        return out
    if kind == "VP":
        return _vp_pairs(parent, child, scene, size)
    if kind == "NP" and child_kind in ("ADJ", "NOUN", "SEL"):
        # These depend on the scene, the two candidate lists and (a selector) the sets the phrase
        # compares among, not on the gripper or the conversation: kept with the scene's geometry.
        key = ("np_pairs", child_kind, tuple(child.candidates), tuple(parent.candidates), size)
        if child_kind == "SEL":
            level = parent.level_comparison
            key += (parent.comparison.tobytes(), None if level is None else level.tobytes(), parent.in_row)
        if key not in scene._cache:
            scene._cache[key] = _np_pairs(parent, child, ctx, size)
        return scene._cache[key]
    if kind == "NP":
        return _np_pairs(parent, child, ctx, size)
    raise AssertionError(f"no pair features for {kind} -> {child_kind}")


def _np_type_vector(g: Grounding, scene: Scene) -> np.ndarray:
    v = np.zeros(len(_NP_TYPES))
    if isinstance(g, ObjectGrounding):
        i = scene.names.index(g.name)
        if i == scene.held:
            v[0] = 1
        elif scene.movable[i]:
            v[1] = 1
        else:
            v[2] = 1
        if scene.categories[i] in lexicon.SUPPORT_CATEGORIES:
            v[3] = 1
        if i == scene.previous:
            v[7] = 1
        approach = scene.gripper_approach()
        if int(np.argmax(approach)) == i and approach[i] > 0.2:
            v[8] = 1
    elif isinstance(g, Agent):
        v[4] = 1
    elif isinstance(g, Location):
        v[5] = 1
    elif isinstance(g, ObjectSet):
        v[6] = 1
    elif isinstance(g, Region):
        v[9] = 1
    return v


def _vp_pairs(parent: NodeFeatures, child: NodeFeatures, scene: Scene, size: int) -> np.ndarray:
    P, C = len(parent.candidates), len(child.candidates)
    commands = np.array([_COMMAND_INDEX[g.kind] for g in parent.candidates])
    child_kind = child.node.kind
    if child_kind == "NP":
        types = np.array([_np_type_vector(h, scene) for h in child.candidates])  # (C, 9)
        width = len(_NP_TYPES)
    elif child_kind == "PP":
        width = _NUM_RELATIONS + len(_LANDMARK_TYPES)
        types = np.zeros((C, width))
        for c, h in enumerate(child.candidates):
            if isinstance(h, Location) and h.relation in _RELATION_INDEX:
                types[c, _RELATION_INDEX[h.relation]] = 1.0
                types[c, _NUM_RELATIONS + _landmark_type(h.landmark, scene)] = 1.0
        out = np.zeros((P, C, size))
        for p, k in enumerate(commands):
            out[p, :, k * _NUM_RELATIONS : (k + 1) * _NUM_RELATIONS] = types[:, :_NUM_RELATIONS]
            base = _NUM_COMMANDS * _NUM_RELATIONS + k * len(_LANDMARK_TYPES)
            out[p, :, base : base + len(_LANDMARK_TYPES)] = types[:, _NUM_RELATIONS:]
        return out
    elif child_kind == "MOD":
        width = 4
        types = np.zeros((C, 4))
        for c, h in enumerate(child.candidates):
            types[
                c,
                0
                if isinstance(h, Direction)
                else 1
                if isinstance(h, Speed)
                else 2
                if isinstance(h, Orientation)
                else 3,
            ] = 1
    else:  # DIST
        width = 2
        types = np.zeros((C, 2))
        for c, h in enumerate(child.candidates):
            types[c, 0 if isinstance(h, Distance) else 1] = 1
    out = np.zeros((P, C, size))
    for p, k in enumerate(commands):
        out[p, :, k * width : (k + 1) * width] = types
    return out


def _np_pairs(parent: NodeFeatures, child: NodeFeatures, ctx: FeatureContext, size: int) -> np.ndarray:
    """Pair features of a noun phrase's candidates with one child's (ADJ, NOUN, SEL, PP).

    Object candidates' features are computed for all N scene objects at once (vectorised over
    objects), then gathered; sets, agents and "there" are handled one by one.
    """
    scene = ctx.scene
    object_index = np.array(
        [scene.names.index(g.name) if isinstance(g, ObjectGrounding) else -1 for g in parent.candidates]
    )
    is_object = object_index >= 0
    full = _np_object_pairs(parent, child, ctx, size)  # (N, C, size)
    out = np.zeros((len(parent.candidates), len(child.candidates), size))
    out[is_object] = full[object_index[is_object]]
    others = np.flatnonzero(~is_object)
    if child.node.kind in ("SEL", "PP"):
        # Non-object candidates have one constant feature with a selector or a PP, and a set
        # also the subset feature with the "of" phrases naming sets ("the pair of yellows").
        out[others, :, 3 if child.node.kind == "SEL" else _NUM_RELATIONS + 5] = 1.0
        if child.node.kind == "SEL":
            # A row is selected among the rows as an object among objects ("the line farthest from
            # me"), a stack among the stacks ("the tall stack", "the tower nearest to me").
            shaped = ((rows(scene), row_selection), (stacks(scene), stack_selection))
            for p in others:
                g = parent.candidates[p]
                if isinstance(g, Region) and g.side:
                    # "the corner on my right": the selector names the side of a sided corner ("the
                    # back left corner": each of its two selectors one side of the corner).
                    for c, h in enumerate(child.candidates):
                        if isinstance(h, Select) and h.kind == "rank" and h.n == 1:
                            fits = h.side in g.sides and h.perspective == g.perspective
                            out[p, c, 3] = 0.0
                            out[p, c, 0 if fits else 2] = 1.0
                if not isinstance(g, ObjectSet):
                    continue
                members = tuple(sorted(scene.names.index(n) for n in g.names))
                for sets, select in shaped:
                    if len(sets) >= 2 and members in sets:
                        satisfied, graded = select(scene, child.candidates, sets, sets.index(members))
                        out[p, :, 0], out[p, :, 1], out[p, :, 2] = satisfied, graded, 1.0 - satisfied
        if child.node.kind == "PP":
            of_sets = [
                (c, frozenset(h.landmark.names))
                for c, h in enumerate(child.candidates)
                if isinstance(h, Location) and h.relation == "member_of" and isinstance(h.landmark, ObjectSet)
            ]
            for p in others:
                g = parent.candidates[p]
                if isinstance(g, ObjectSet):
                    for c, names in of_sets:
                        if names.issuperset(g.names):
                            out[p, c, _NUM_RELATIONS + 6] = 1.0
        return out
    for p in others:
        out[p] = _np_other_pairs(parent.candidates[p], child, scene, size)
    return out


def _np_object_pairs(parent: NodeFeatures, child: NodeFeatures, ctx: FeatureContext, size: int) -> np.ndarray:
    scene = ctx.scene
    N, C = scene.count, len(child.candidates)
    out = np.zeros((N, C, size))
    child_kind = child.node.kind
    if child_kind == "ADJ":
        colours = np.array(scene.colors)
        for c, h in enumerate(child.candidates):
            if h.colour is None:
                out[:, c, 2] = 1.0
            else:
                # The object fits the adjective: has the colour, or (negated) has another one.
                match = (colours != h.colour) if h.negated else (colours == h.colour)
                out[:, c, 0] = match
                out[:, c, 1] = ~match
        return out
    if child_kind == "NOUN":
        cats = scene.categories
        for c, h in enumerate(child.candidates):
            if h.category == "generic":
                out[:, c, 3] = 1.0
                continue
            compatible = lexicon.COMPATIBLE_CATEGORIES.get(h.category, frozenset())
            exact = np.array([cat == h.category for cat in cats])
            compat = np.array([cat in compatible for cat in cats])
            out[:, c, 0] = exact
            out[:, c, 1] = compat
            out[:, c, 2] = ~(exact | compat)
        return out
    if child_kind == "SEL":
        comparison = parent.comparison
        for c, h in enumerate(child.candidates):
            anchor_point = None
            if isinstance(h, Select) and h.anchor and h.anchor not in ("robot", "speaker") and h.anchor in scene.names:
                anchor_point = scene.positions[scene.names.index(h.anchor)]
            if not isinstance(h, Select):
                continue
            among = (
                parent.level_comparison if h.kind in LEVEL_KINDS and parent.level_comparison is not None else comparison
            )
            if parent.in_row and h.kind in ("rank", "middle"):
                among = among & _mates_along(scene, h)
            satisfied, graded = select_satisfaction(scene, h, among, anchor_point)
            out[:, c, 0] = satisfied
            out[:, c, 1] = graded
            out[:, c, 2] = ~satisfied
            if h.kind == "only":
                out[:, c, 4] = comparison.sum(axis=1) == 1
        return out
    if child_kind == "PP":
        comparison = parent.comparison
        d_grip = scene.distances_to(scene.p_WG)
        valid, relation_columns, score_rows = [], [], []
        for c, h in enumerate(child.candidates):
            if not isinstance(h, Location) or h.relation not in _RELATION_INDEX:
                out[:, c, _NUM_RELATIONS + 5] = 1.0
                continue
            valid.append(c)
            relation_columns.append(_RELATION_INDEX[h.relation])
            score_rows.append(location_scores(scene, h))
            landmark = h.landmark
            if isinstance(landmark, ObjectGrounding) and landmark.name in scene.names:
                out[scene.names.index(landmark.name), c, _NUM_RELATIONS + 2] = 1.0
            elif isinstance(landmark, ObjectSet):
                column = _NUM_RELATIONS + 3 if h.relation == "member_of" else _NUM_RELATIONS + 2
                for name in landmark.names:
                    if name in scene.names:  # not an agent ("between the bowl and me")
                        out[scene.names.index(name), c, column] = 1.0
        if not valid:
            return out
        # All location candidates at once: score (V, N); [v, k, m] compares object k with m.
        valid = np.asarray(valid)
        score = np.asarray(score_rows)
        out[:, valid, np.asarray(relation_columns)] = score.T
        others = score[:, None, :]  # (V, 1, N): the score of each object m of k's comparison set
        own = score[:, :, None]  # (V, N, 1)
        # Best among the objects the description fits (row k of the comparison matrix).
        best = np.where(comparison[None], others, -np.inf).max(axis=2)  # (V, N)
        is_best = score >= best - 1e-9
        second = np.where(comparison[None] & (others < own - 1e-9), others, -np.inf).max(axis=2)
        margin = np.where(is_best, np.clip(score - np.where(np.isfinite(second), second, 0.0), 0, 1), 0.0)
        out[:, valid, _NUM_RELATIONS] = (is_best & (score > 0.05)).T
        out[:, valid, _NUM_RELATIONS + 1] = margin.T
        # Among the objects that stand in the relation well (>= half the best), the one
        # nearest the gripper: "one of the red objects" means the handiest one (paper Table III).
        good = comparison[None] & (others >= 0.5 * np.maximum(best[:, :, None], 1e-9)) & (others > 0.05)
        nearest = np.where(good, d_grip[None, None, :], np.inf).min(axis=2)  # (V, N)
        out[:, valid, HANDIEST_COLUMN] = ((d_grip[None, :] <= nearest + 1e-9) & (score > 0.05)).T
        return out
    raise AssertionError(f"no NP pair features for child {child_kind}")


def _category_members(scene: Scene, category: str, movable) -> set:
    """The movable objects a category word fits (its own category or a compatible one), cached."""
    key = ("category_members", category)
    if key not in scene._cache:
        compatible = lexicon.COMPATIBLE_CATEGORIES.get(category, frozenset())
        scene._cache[key] = {i for i in movable if scene.categories[i] == category or scene.categories[i] in compatible}
    return scene._cache[key]


def _np_other_pairs(g: Grounding, child: NodeFeatures, scene: Scene, size: int) -> np.ndarray:
    """(C, size) pair features of a non-object noun-phrase candidate (set, agent, "there",
    region) with an ADJ or NOUN child (SEL and PP children: _np_pairs)."""
    C = len(child.candidates)
    out = np.zeros((C, size))
    child_kind = child.node.kind
    members = [scene.names.index(n) for n in g.names] if isinstance(g, ObjectSet) else []
    member_set = set(members)
    movable = [i for i in range(scene.count) if scene.movable[i] and i != scene.held]
    for c, h in enumerate(child.candidates):
        if child_kind == "ADJ":
            if isinstance(g, ObjectSet) and h.colour is not None:
                all_match = all((scene.colors[i] == h.colour) != h.negated for i in members)
                out[c, 4 if all_match else 5] = 1.0
                # The set is every object of that colour ("the blue objects").
                out[c, 6] = not h.negated and member_set == {i for i in movable if scene.colors[i] == h.colour}
            elif h.colour is not None:
                out[c, 3] = 1.0
            else:
                out[c, 2] = 1.0
        elif child_kind == "NOUN":
            if h.category == "generic":
                out[c, 3] = 1.0
                if members:
                    # "the yellow things": a set cut down to one category fits a generic noun less.
                    colours = {scene.colors[i] for i in members}
                    out[c, 9] = len(colours) == 1 and member_set != {i for i in movable if scene.colors[i] in colours}
            elif h.category in ("group", "row", "stack"):
                # "the pair of yellows", "the cluster of greens": a set that stands together;
                # "the back row": a set that stands in a line; "the tall stack": one on another.
                shapes = {"group": standing_groups, "row": rows, "stack": stacks}[h.category](scene)
                fits = isinstance(g, ObjectSet) and tuple(sorted(members)) in set(shapes)
                out[c, 12 if fits else 13] = 1.0
            elif isinstance(g, ObjectSet):
                fits = _category_members(scene, h.category, movable)
                ok = member_set <= fits
                out[c, 6 if ok else 7] = 1.0
                out[c, 8] = member_set == fits
            elif isinstance(g, Agent) and h.category == "person":
                out[c, 5] = 1.0
            elif isinstance(g, Region) and h.category.startswith("region_"):
                out[c, 10 if h.category == f"region_{g.name}" else 11] = 1.0
            else:
                out[c, 4] = 1.0
    return out


def _mates_along(scene: Scene, select: Select) -> np.ndarray:
    """(N, N) bool: [k, m] when m stands in a row with k that runs along the selector's axis (left
    to right for "third from my left" and "the middle one", front to back for "second from the
    front"), for each k in such a row; every m for a k in none. An object where two rows cross
    (the corner of an L, a grid's block in a column) is counted along the row its count runs in."""
    key = ("mates_along", select.kind, select.side, select.perspective)
    if key not in scene._cache:
        _, R = scene.frame_of(select.perspective or "robot")
        sideways = select.kind == "middle" or select.side in ("left", "right", None, "")
        axis = R[:, 1] if sideways else R[:, 0]
        mates = np.eye(scene.count, dtype=bool)
        for row in rows(scene):
            points = scene.positions[list(row), :2]
            direction = np.linalg.svd(points - points.mean(axis=0), full_matrices=False)[2][0]
            if abs(float(direction @ axis)) >= np.cos(np.radians(45.0)):
                index = np.asarray(row)
                mates[np.ix_(index, index)] = True
        in_none = mates.sum(axis=1) == 1
        mates[in_none] = True
        scene._cache[key] = mates
    return scene._cache[key]
