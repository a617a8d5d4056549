"""Geometric scores of groundings in a Scene: spatial relations, clusters, rows and selectors.

Every score is an (N,) array over the scene's objects (N = len(scene.names)) in [0, 1] unless said
otherwise; distances are horizontal in the world frame W [m]. `relation_scores` and `location_scores`
score a Location (a table Region through table_regions.py), `spatial_clusters` / `rows` find groups,
`select_values` / `select_satisfaction` a Select (superlative, ordinal, size). The constants are the
geometry's scales, named where they are defined.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding.groundings import (
    LEVEL_KINDS,
    SIZE_KINDS,
    Agent,
    Grounding,
    Location,
    ObjectGrounding,
    ObjectSet,
    Region,
    Select,
)
from dgg_drake.grounding.lines import across_empty_places, oblique_lines, parallel_to, without_columns
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.stacks import stacks
from dgg_drake.grounding.table_regions import _sigmoid, region_distances, region_membership, table_frame


def relation_scores(scene: Scene, relation: str, landmark: Grounding, perspective: str = "robot") -> np.ndarray:
    """(N,) how well each object stands in `relation` to `landmark`, in [0, 1].

    Geometry (W frame, horizontal distances unless stated): near = exp(-gap / 0.15 m) with gap
    the distance between box edges; on = inside the landmark's footprint and bottom at its top;
    left_of/right_of/in_front_of/behind use the viewer's frame (`perspective`) and fade with
    distance; relative to an Agent they are in that agent's own frame ("in front of you" = along
    the robot's +x). between = close to the segment joining the two landmark objects nearest to k.
    """
    key = ("relation", relation, landmark, perspective)
    cache = scene._cache
    if key in cache:
        return cache[key]
    if isinstance(landmark, Region):
        inside = region_membership(scene, landmark)
        score = (
            1.0 - inside
            if relation == "away_from"
            else (inside if relation in REGION_RELATIONS else np.zeros(scene.count))
        )
        score = np.where(scene.movable, score, 0.0)
        cache[key] = score
        return score
    n = scene.count
    P = scene.positions
    half = 0.5 * scene.sizes
    score = np.zeros(n)
    if isinstance(landmark, ObjectGrounding) and landmark.name in scene.names:
        j = scene.index(landmark.name)
        score = _object_relation(scene, relation, j, perspective)
        score[j] = 0.0
    elif isinstance(landmark, ObjectSet):
        members = [scene.index(m) for m in landmark.names if m in scene.names]
        agents = [m for m in landmark.names if m in ("robot", "speaker") and m not in scene.names]
        if relation in SET_MEMBER_RELATIONS:
            score[members] = 1.0
        elif relation == "between" and agents and len(members) == 1:
            # "between the bowl and me": on the segment from the object to the agent.
            score = _on_segment(P[:, :2], P[members[0], :2], scene.agent_position(agents[0])[:2])
            score[members] = 0.0
        elif relation == "between" and len(members) >= 2:
            score = _between(scene, members)
        elif relation == "surrounded_by" and len(members) >= 3:
            score = _surrounded(scene, members)
        elif members:
            per = np.array([_object_relation(scene, relation, j, perspective) for j in members])
            score = per.max(axis=0)
            score[members] = 0.0
    elif isinstance(landmark, Agent):
        origin, R = scene.frame_of(landmark.role)
        local = (P[:, :2] - origin[:2]) @ R
        dist = np.linalg.norm(local, axis=1)
        x, y = local[:, 0], local[:, 1]
        if relation == "in_front_of":
            score = _sigmoid(x / 0.05) * np.exp(-np.abs(y) / 0.2) * np.exp(-np.maximum(x, 0) / 1.5)
        elif relation == "behind":
            score = _sigmoid(-x / 0.05) * np.exp(-np.abs(y) / 0.2)
        elif relation == "left_of":
            score = _sigmoid(y / 0.05) * np.exp(-dist / 1.5)
        elif relation == "right_of":
            score = _sigmoid(-y / 0.05) * np.exp(-dist / 1.5)
        elif relation in ("near", "next_to", "at", "toward"):
            score = np.exp(-dist / 0.6)
        elif relation == "away_from":
            score = 1.0 - np.exp(-dist / 0.6)
    del half
    score = np.asarray(score, dtype=float)
    cache[key] = score
    return score


SET_MEMBER_RELATIONS = frozenset({"member_of", "in"})
"""Relations that, with a set of objects as landmark, mean membership ("one of the reds", "the one in the cluster
of greens")."""
CLUSTER_DISTANCE_M = 0.13
"""Objects of one colour whose centres are at most this far apart [m] belong to one cluster (single linkage)."""


def spatial_clusters(scene: Scene) -> list[tuple[int, ...]]:
    """Groups of >= 2 movable objects of one colour standing together (connected components of
    the CLUSTER_DISTANCE_M neighbour graph among that colour), in scene order."""
    if "clusters" not in scene._cache:
        out = []
        d = np.linalg.norm(scene.positions[:, None, :2] - scene.positions[None, :, :2], axis=2)
        for colour in dict.fromkeys(scene.colors):
            members = [
                i for i in range(scene.count) if scene.colors[i] == colour and scene.movable[i] and i != scene.held
            ]
            unseen = set(members)
            while unseen:
                stack, component = [unseen.pop()], []
                while stack:
                    i = stack.pop()
                    component.append(i)
                    near = [j for j in unseen if d[i, j] <= CLUSTER_DISTANCE_M]
                    unseen.difference_update(near)
                    stack.extend(near)
                if len(component) >= 2:
                    out.append(tuple(sorted(component)))
        scene._cache["clusters"] = out
    return scene._cache["clusters"]


ROW_MIN_MEMBERS = 3
"""A row is at least this many movable objects standing in a line."""
ROW_DEPTH_M = 0.035
"""Objects of one row are at most this far from the next along the row's normal (single linkage) [m]."""
ROW_GAP_M = 0.22
"""Neighbours along a row are at most this far apart [m]."""


def rows(scene: Scene) -> list[tuple[int, ...]]:
    """Lines of >= ROW_MIN_MEMBERS movable objects, any colours, along either side of the table
    (in the table's frame), in scene order: "the line farthest from you". An object belongs to at
    most one row of each direction; a grid's columns are not rows (lines.without_columns). Then
    the lines across the table (lines.oblique_lines: "the diagonal line")."""
    if "rows" not in scene._cache:
        centre, R, _ = table_frame(scene)
        local = (scene.positions[:, :2] - centre) @ R
        candidates = [i for i in range(scene.count) if scene.movable[i] and i != scene.held]
        out = []
        for across, along in ((0, 1), (1, 0)):
            order = sorted(candidates, key=lambda i: local[i, across])
            groups, current = [], []
            for i in order:
                if current and local[i, across] - local[current[-1], across] > ROW_DEPTH_M:
                    groups.append(current)
                    current = []
                current.append(i)
            groups.append(current)
            split = []
            for group in groups:
                runs: list[list[int]] = [[]]
                for i in sorted(group, key=lambda i: local[i, along]):
                    if runs[-1] and local[i, along] - local[runs[-1][-1], along] > ROW_GAP_M:
                        runs.append([])
                    runs[-1].append(i)
                split.append(runs)
            if any(len(run) >= ROW_MIN_MEMBERS for runs in split for run in runs):
                # A grid: where one row is whole, a row with an empty place is a row too.
                split = [across_empty_places(runs, local[:, along]) for runs in split]
            out.append(
                [
                    tuple(sorted(run))
                    for runs in split
                    for run in runs
                    if len(run) >= ROW_MIN_MEMBERS and np.ptp(local[run, across]) <= 2 * ROW_DEPTH_M
                ]
            )
        out = list(dict.fromkeys(without_columns(*out)))
        scene._cache["rows"] = out + oblique_lines(local, candidates, ROW_GAP_M, out)
    return scene._cache["rows"]


def _same_group(scene: Scene, key: str, groups) -> np.ndarray:
    """(N, N) bool, cached under `key`: [k, m] when k and m are in one of `groups(scene)` (k with itself always)."""
    if key not in scene._cache:
        m = np.eye(scene.count, dtype=bool)
        for group in groups(scene):
            index = np.asarray(group)
            m[np.ix_(index, index)] = True
        scene._cache[key] = m
    return scene._cache[key]


def stack_of(scene: Scene) -> np.ndarray:
    """(N, N) bool: [k, m] when k and m stand in one stack (k with itself always)."""
    return _same_group(scene, "stack_of", stacks)


def row_of(scene: Scene) -> np.ndarray:
    """(N, N) bool: [k, m] when k and m stand in one row (k with itself always)."""
    return _same_group(scene, "row_of", rows)


def cluster_of(scene: Scene) -> np.ndarray:
    """(N, N) bool: [k, m] when k and m stand in one spatial cluster (k with itself always)."""
    return _same_group(scene, "cluster_of", spatial_clusters)


def row_selection(scene: Scene, selects, row_sets, index: int) -> tuple[np.ndarray, np.ndarray]:
    """(satisfied, graded) of each selector for row `index` of `row_sets`, the rows ranked by
    their centres as objects are: "the line closer to you", "the front row", "the middle row".
    A row is ranked among the rows parallel to it (lines.parallel_to): a grid's columns are not
    rows between its rows."""
    row_sets, index = parallel_to(scene.positions[:, :2], row_sets, index)
    centres = np.array([scene.positions[list(r), :2].mean(axis=0) for r in row_sets])
    satisfied, graded = np.zeros(len(selects)), np.zeros(len(selects))
    for c, h in enumerate(selects):
        if not isinstance(h, Select):
            continue
        n = max(h.n, 1)
        if h.kind in ("nearest", "farthest", "middle") and (h.anchor in ("robot", "speaker", "") or h.kind == "middle"):
            d = np.linalg.norm(centres - scene.agent_position(h.anchor or "speaker")[:2], axis=1)
            value = -d if h.kind == "nearest" else d
            if h.kind == "middle":
                if len(row_sets) % 2 == 0:
                    continue
                n = (len(row_sets) + 1) // 2
        elif h.kind == "rank":
            value = _towards_side(scene, centres, h)
        else:
            continue
        satisfied[c], graded[c] = _group_rank(value, index, n, len(row_sets), TIE_M)
    return satisfied, graded


STACK_HEIGHT_TIE_M = 0.02
"""Stacks whose tops differ by at most this much are one height [m]: half a block, so towers of
one count of blocks tie."""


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
        tie = TIE_M
        if h.kind in ("tallest", "shortest", "largest", "smallest"):
            value = heights if h.kind in ("tallest", "largest") else -heights
            tie = STACK_HEIGHT_TIE_M
        elif h.kind in ("nearest", "farthest") and h.anchor in ("robot", "speaker", ""):
            d = np.linalg.norm(centres - scene.agent_position(h.anchor or "speaker")[:2], axis=1)
            value = -d if h.kind == "nearest" else d
        elif h.kind == "rank":
            value = _towards_side(scene, centres, h)
        elif h.kind == "middle" and len(stack_sets) % 2 == 1:
            y = scene.horizontal_in("robot")[:, 1]
            value = np.array([float(np.mean(y[list(g)])) for g in stack_sets])
            n = (len(stack_sets) + 1) // 2
        else:
            continue
        satisfied[c], graded[c] = _group_rank(value, index, n, len(stack_sets), tie)
    return satisfied, graded


def _towards_side(scene: Scene, centres: np.ndarray, select: Select) -> np.ndarray:
    """(G,) how far each group's centre (G, 2) lies towards a rank selector's side, in the frame of
    its perspective [m]."""
    origin, R = scene.frame_of(select.perspective or "robot")
    local = (centres - origin[:2]) @ R
    return {"left": local[:, 1], "right": -local[:, 1], "front": -local[:, 0], "back": local[:, 0]}[
        select.side or "left"
    ]


def _group_rank(value: np.ndarray, index: int, n: int, count: int, tie: float) -> tuple[float, float]:
    """(satisfied, graded) of "the n-th by `value`, larger first" for group `index` among `count`:
    satisfied when it is the n-th and tied with no other (within `tie`), graded exp(-|rank - n|)."""
    rank = 1 + int((value > value[index] + tie).sum())
    tied = int((np.abs(value - value[index]) <= tie).sum()) > 1
    return float(rank == n and not tied and n <= count), float(np.exp(-abs(rank - n)))


def location_scores(scene: Scene, location: Location) -> np.ndarray:
    """(N,) how well each object is at `location`: relation_scores, or for a negated location
    ("not near the cup") one minus it (the landmark itself and fixed objects never qualify)."""
    score = relation_scores(scene, location.relation, location.landmark, location.perspective or "robot")
    if not location.negated:
        return score
    key = ("not", location)
    cached = scene._cache.get(key)
    if cached is None:
        cached = np.where(scene.movable, 1.0 - score, 0.0)
        landmark = location.landmark
        names = (landmark.name,) if isinstance(landmark, ObjectGrounding) else getattr(landmark, "names", ())
        for name in names:
            if name in scene.names:
                cached[scene.index(name)] = 0.0
        scene._cache[key] = cached
    return cached


REGION_RELATIONS = frozenset({"on", "in", "at", "near", "next_to"})
"""Relations that, with a table region as landmark, mean "in that region" ("in the corner", "near the edge")."""


def _landmark_geometry(scene: Scene, j: int) -> tuple:
    """The terms every relation to landmark object j shares, computed once per scene and landmark
    (a PP offers every relation for each landmark, so recomputing them per relation dominated
    the DGG time of commands with a relation)."""
    key = ("landmark_geometry", j)
    cached = scene._cache.get(key)
    if cached is None:
        P, S = scene.positions, scene.sizes
        d = P - P[j]
        # Landmark-frame horizontal offsets, for footprints of rotated boxes.
        local = d[:, :2] @ scene.yaw_rotations[j]
        hx, hy = 0.5 * S[j, 0], 0.5 * S[j, 1]
        outside = np.maximum(np.abs(local[:, 0]) - hx, 0) + np.maximum(np.abs(local[:, 1]) - hy, 0)
        inside = np.exp(-outside / 0.03)
        bottom = P[:, 2] - 0.5 * S[:, 2]
        top_j = P[j, 2] + 0.5 * S[j, 2]
        bottom_j = P[j, 2] - 0.5 * S[j, 2]
        radius = 0.25 * (S[:, 0] + S[:, 1])
        horizontal = np.linalg.norm(d[:, :2], axis=1)
        gap = np.maximum(horizontal - radius - 0.25 * (S[j, 0] + S[j, 1]), 0)
        near = np.exp(-gap / 0.15)
        cached = (d, outside, inside, bottom, top_j, bottom_j, near, horizontal)
        scene._cache[key] = cached
    return cached


def _object_relation(scene: Scene, relation: str, j: int, perspective: str) -> np.ndarray:
    P, S = scene.positions, scene.sizes
    d, outside, inside, bottom, top_j, bottom_j, near, horizontal = _landmark_geometry(scene, j)
    if relation in ("on",):
        return inside * np.exp(-np.abs(bottom - top_j) / 0.03)
    if relation == "in":
        return inside * _sigmoid((top_j - bottom) / 0.01) * _sigmoid((bottom - bottom_j + 0.01) / 0.01)
    if relation == "above":
        return inside * _sigmoid((bottom - top_j + 0.01) / 0.02)
    if relation == "under":
        # Right under, as "on" is right on: the block under the top one of a tower is the middle
        # one, not the bottom one.
        top = P[:, 2] + 0.5 * S[:, 2]
        footprint_k = np.exp(-outside / 0.03)
        return footprint_k * _sigmoid((bottom_j - top + 0.01) / 0.02) * np.exp(-np.maximum(bottom_j - top, 0) / 0.03)
    if relation in ("near", "next_to", "at", "toward"):
        return near.copy()  # the caller zeroes the landmark's own entry; keep the cache intact
    if relation == "touching":
        # The gap between the boxes, up and down too: in a tower of three the bottom block and the
        # top one share a footprint, and only the middle one touches either.
        top = P[:, 2] + 0.5 * S[:, 2]
        vertical = np.maximum(np.maximum(bottom - top_j, bottom_j - top), 0.0)
        return np.exp(-np.hypot(outside_gap(scene, j), vertical) / TOUCH_SCALE_M)
    if relation == "away_from":
        return 1.0 - near
    if relation in ("left_of", "right_of", "in_front_of", "behind"):
        _, R = scene.frame_of(perspective)
        v = d[:, :2] @ R  # offset in the viewer's frame: x away from the viewer, y to their left
        fade = np.exp(-horizontal / 0.5)
        if relation == "left_of":
            return _sigmoid(v[:, 1] / 0.03) * fade
        if relation == "right_of":
            return _sigmoid(-v[:, 1] / 0.03) * fade
        if relation == "in_front_of":
            return _sigmoid(-v[:, 0] / 0.03) * fade
        return _sigmoid(v[:, 0] / 0.03) * fade
    if relation == "member_of":
        out = np.zeros(scene.count)
        out[j] = 1.0
        return out
    return np.zeros(scene.count)


TOUCH_SCALE_M = 0.01
"""Gap between two boxes' footprints at which "touching" falls to 1/e [m]."""


def outside_gap(scene: Scene, j: int) -> np.ndarray:
    """(N,) horizontal gap between each object's footprint and object j's, as axis-aligned boxes
    in j's frame (0 when they touch or overlap) [m]."""
    key = ("gap", j)
    if key not in scene._cache:
        d = (scene.positions[:, :2] - scene.positions[j, :2]) @ scene.yaw_rotations[j]
        half = 0.5 * (scene.sizes[:, :2] + scene.sizes[j, :2])
        gap = np.maximum(np.abs(d) - half, 0.0)
        scene._cache[key] = np.linalg.norm(gap, axis=1)
    return scene._cache[key]


def _surrounded(scene: Scene, members: list[int]) -> np.ndarray:
    """(N,) how much each object is ringed by `members`: the fraction of eight 45-degree sectors
    around it that hold a member within 15 cm."""
    P = scene.positions[:, :2]
    out = np.zeros(scene.count)
    M = np.asarray(members)
    for k in range(scene.count):
        others = M[M != k]
        d = P[others] - P[k]
        r = np.linalg.norm(d, axis=1)
        close = others[r <= 0.15]
        if len(close) < 3:
            continue
        angles = np.arctan2(d[r <= 0.15, 1], d[r <= 0.15, 0])
        sectors = np.unique(np.floor((angles + np.pi) / (np.pi / 4)).astype(int) % 8)
        # Opposite sides count: three members a quarter turn apart or more ring the object.
        out[k] = min(1.0, len(sectors) / 4.0) * float(np.ptp(np.unwrap(np.sort(angles))) > np.pi)
    return out


def _between(scene: Scene, members: list[int]) -> np.ndarray:
    P = scene.positions[:, :2]
    out = np.zeros(scene.count)
    for k in range(scene.count):
        others = [m for m in members if m != k]
        if len(others) < 2:
            continue
        dists = np.linalg.norm(P[others] - P[k], axis=1)
        a, b = (others[i] for i in np.argsort(dists)[:2])
        out[k] = _on_segment(P[k : k + 1], P[a], P[b])[0]
    return out


def _on_segment(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(M,) how much each of `points` (M, 2) lies between a and b: inside the segment's ends and
    within a few centimetres of it."""
    ab = b - a
    t = (points - a) @ ab / (float(ab @ ab) + 1e-9)
    closest = a + np.clip(t, 0, 1)[:, None] * ab
    off = np.linalg.norm(points - closest, axis=1)
    return _sigmoid((t - 0.05) / 0.05) * _sigmoid((0.95 - t) / 0.05) * np.exp(-off / 0.08)


TIE_M = 0.01
"""Objects whose positions along a selector's axis (or distances to its anchor), or rows whose
centres, differ by at most this much are tied [m]."""
LEVEL_TIE_M = 0.03
"""Objects whose bottoms are at most this much apart in height stand level for "the top one" / "the
bottom one" [m]: a block on a plate is level with those on the table, one on a block or a box is not."""
CLEAR_MARGIN_M = {"rank": 0.03}
"""A selector of this kind singles an object out clearly when the next object of its description
is this far from it along the selector's axis [m] (the margins the corpus writer keeps,
corpus.selecting._select_margin_ok)."""
SIZE_TIE_FRACTION = 0.2
"""Objects whose volumes (heights) differ by at most this fraction are tied for a size rank (the
corpus only says a size rank that clears it)."""


def select_values(scene: Scene, select: Select, anchor_point=None) -> np.ndarray:
    """(N,) the quantity a rank / nearest / farthest / largest / smallest selector ranks by,
    larger first: the coordinate towards the side in the viewer's frame, minus or plus the
    horizontal distance to the anchor (an agent, an object at `anchor_point` (3,), or a table
    region), or plus or minus the box volume. highest / lowest: plus or minus the height of the
    object's bottom [m]; objects on the table are level (tied), so these single one out only
    where something is stacked or set on something."""
    if select.kind in ("nearest", "farthest"):
        if select.anchor.startswith("region:"):
            d = region_distances(scene, Region.from_key(select.anchor))
        else:
            if anchor_point is None:
                anchor_point = scene.agent_position(select.anchor or "robot")
            d = scene.distances_to(anchor_point)
        return -d if select.kind == "nearest" else d
    if select.kind in ("largest", "smallest"):
        volume = np.prod(scene.sizes, axis=1)
        return volume if select.kind == "largest" else -volume
    if select.kind in ("tallest", "shortest"):
        return scene.sizes[:, 2] if select.kind == "tallest" else -scene.sizes[:, 2]
    if select.kind in LEVEL_KINDS:
        bottom = scene.positions[:, 2] - 0.5 * scene.sizes[:, 2]
        return bottom if select.kind == "highest" else -bottom
    if select.kind == "alone":
        raise AssertionError("alone is ranked among the comparison set (select_satisfaction)")
    local = scene.horizontal_in(select.perspective or "robot")
    return {"left": local[:, 1], "right": -local[:, 1], "front": -local[:, 0], "back": local[:, 0]}[
        select.side or "left"
    ]


ALONE_CLEAR_M = 0.05
"""How much further from everything else the lone one of objects alike must stand than the rest of
them (the corpus's clear margin of a distance selector, corpus.selecting._select_margin_ok)."""


def _alone_among_all(scene: Scene, comparison, d, not_self, tied, satisfied, graded):
    """ "alone" where the objects of k's description stand alike apart from each other (two blue
    blocks are each other's nearest blue one): the one of them furthest from any other object on
    the table (its tower's blocks count: they stand by it), by more than ALONE_CLEAR_M. The corpus says
    "alone" only of a target whose description-mates stand together (never tied), so this reads
    only what it never wrote."""
    others = not_self & scene.movable[None, :]
    if scene.held >= 0:
        others[:, scene.held] = False  # the held object stands nowhere on the table
    value = np.where(others, d, np.inf).min(axis=1)
    value = np.where(np.isfinite(value), value, 0.0)
    mates = np.where(comparison & not_self, value[None, :], -np.inf).max(axis=1)
    lone = tied & (comparison.sum(axis=1) >= 2) & (value > mates + ALONE_CLEAR_M)
    return satisfied | lone, np.where(tied, np.where(lone, 1.0, np.exp(-1.0)), graded)


def select_satisfaction(
    scene: Scene, select: Select, comparison: np.ndarray, anchor_point=None
) -> tuple[np.ndarray, np.ndarray]:
    """For each object k: (satisfied (N,) bool, graded (N,) in [0, 1]) of `select` among the
    objects its description fits (`comparison`, (N, N) bool rows from Scene.comparison_sets).

    only: k is the one object its description fits; middle: the median along the robot's
    left-right axis (of >= 3); the others: k is n-th by select_values.
    """
    if select.kind == "only":
        size = comparison.sum(axis=1)
        return size == 1, 1.0 / np.maximum(size, 1)
    if select.kind == "middle":
        y = scene.horizontal_in("robot")[:, 1]
        above = (comparison & (y[None, :] > y[:, None] + 1e-9)).sum(axis=1)
        size = comparison.sum(axis=1)
        centre = (size - 1) / 2.0
        satisfied = (size >= 3) & (np.abs(above - centre) <= 0.5 + 1e-9)
        return satisfied, np.exp(-np.abs(above - centre))
    if select.kind == "alone":
        # The one standing furthest from the others its description fits ("the lone blue block").
        d = np.linalg.norm(scene.positions[:, None, :2] - scene.positions[None, :, :2], axis=2)
        not_self = ~np.eye(scene.count, dtype=bool)
        # A block of a tower is not by itself, whatever the colours of the blocks it stands with.
        value = np.where((comparison | stack_of(scene)) & not_self, d, np.inf).min(axis=1)
        value = np.where(np.isfinite(value), value, 0.0)
        # k is the lone one of its row when no other member of its row stands as far from the rest.
        others = np.where(comparison, value[None, :], -np.inf)
        rank = 1 + (others > value[:, None] + 1e-9).sum(axis=1)
        size = comparison.sum(axis=1)
        # Evenly spaced (a row of three, 20 cm apart), none of them stands apart from the rest.
        tied = (comparison & not_self & (np.abs(value[None, :] - value[:, None]) <= TIE_M)).any(axis=1)
        satisfied, graded = (rank == 1) & (size >= 2) & ~tied, np.exp(-(rank - 1.0))
        if tied.any():
            satisfied, graded = _alone_among_all(scene, comparison, d, not_self, tied, satisfied, graded)
        return satisfied, graded
    target = max(select.n, 1)
    value = select_values(scene, select, anchor_point)
    size = comparison.sum(axis=1)
    if select.kind in SIZE_KINDS:
        # Objects of one size (SIZE_TIE_FRACTION) share a size rank and each satisfies it: of two
        # red blocks of one size both are "the biggest red block", and the reading is ambiguous.
        tolerance = SIZE_TIE_FRACTION * np.abs(value)
        rank = 1 + (comparison & (value[None, :] > value[:, None] + tolerance[:, None])).sum(axis=1)
        return (rank == target) & (size >= target), np.exp(-np.abs(rank - target))
    # A tie in place (another object as far along, within TIE_M) leaves the rank open: of five
    # blocks in a straight row, none is "the frontmost", so a reading that singles one out wins.
    # (Shared here too, an unowned "leftmost" read partly as the robot's front picked either of two
    # blocks standing level.)
    level = select.kind in LEVEL_KINDS
    tie = LEVEL_TIE_M if level else TIE_M
    rank = 1 + (comparison & (value[None, :] > value[:, None] + (tie if level else 1e-9))).sum(axis=1)
    apart = np.abs(value[None, :] - value[:, None])
    tied = (comparison & (apart <= tie)).sum(axis=1) > 1
    satisfied = (rank == target) & (size >= target) & ~tied
    # How clearly k stands apart from the next of its description along the selector's axis: a
    # rank that holds by 2 cm is not what a person sees (the corpus says a selector only with
    # CLEAR_MARGIN_M to spare), so the graded fit falls with the gap below that margin.
    graded = np.exp(-np.abs(rank - target))
    if select.kind in CLEAR_MARGIN_M:
        gap = np.where(comparison & ~np.eye(scene.count, dtype=bool), apart, np.inf).min(axis=1)
        graded = np.where(rank == target, graded * np.clip(gap / CLEAR_MARGIN_M[select.kind], 0.0, 1.0), graded)
    return satisfied, graded
