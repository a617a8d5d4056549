"""`Scene`: the environment E reduced to arrays, once per World, for the features and the groundings' scores.

`Scene.from_world(world)` gives positions, sizes and horizontal rotations of every object (W frame,
m), colours, categories, which objects are movable, the held and previous objects, the robot base
and speaker frames and the gripper, with geometry cached on first use (treat it as read-only).

The geometry cache (rows, clusters, stacks, relation scores, candidate lists, ...) depends only on
the objects, the two frames and which object is held, so the Scenes of successive commands in an
unchanged scene share it (`SHARED_SCENES` of them are kept; `clear_shared_geometry()` empties it).
What depends on the gripper or the conversation ("that one", "the other one") is kept per Scene.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.world import World


def _rotation_yaw(R: np.ndarray) -> np.ndarray:
    """Horizontal part of a frame: the 2x2 rotation of its x axis projected on the floor."""
    x = R[:2, 0]
    norm = np.linalg.norm(x)
    x = x / norm if norm > 1e-9 else np.array([1.0, 0.0])
    return np.array([[x[0], -x[1]], [x[1], x[0]]])


SHARED_SCENES = 32
"""How many scenes' geometry caches are kept between commands."""


class _ReadOnlyCache(dict):
    """A geometry cache whose arrays cannot be changed in place: Scenes of the same geometry share it."""

    def __setitem__(self, key, value):
        _freeze(value)
        super().__setitem__(key, value)


def _freeze(value) -> None:
    if isinstance(value, np.ndarray):
        value.setflags(write=False)
    elif isinstance(value, (tuple, list)):
        for item in value:
            _freeze(item)


_shared_caches: OrderedDict[tuple, _ReadOnlyCache] = OrderedDict()


def _shared_cache(key: tuple) -> _ReadOnlyCache:
    """The geometry cache of the scene with this key, made if new (the least recently used of
    more than SHARED_SCENES is dropped)."""
    cache = _shared_caches.get(key)
    if cache is None:
        cache = _shared_caches[key] = _ReadOnlyCache()
        while len(_shared_caches) > SHARED_SCENES:
            _shared_caches.popitem(last=False)
    else:
        _shared_caches.move_to_end(key)
    return cache


_last_objects: tuple = (None, None)


def _object_arrays(objects: tuple) -> tuple:
    """(names, positions, sizes, yaw rotations, colours, categories, movable) of a World's objects;
    the last World's are kept, for the clauses of one command and the commands of a still scene."""
    global _last_objects
    kept, arrays = _last_objects
    if kept is not objects:
        names = tuple(o.name for o in objects)
        positions = np.array([o.position for o in objects], dtype=float).reshape(-1, 3)
        sizes = np.array([np.asarray(o.size, dtype=float) for o in objects]).reshape(-1, 3)
        yaws = np.array([_rotation_yaw(o.X_WO.rotation().matrix()) for o in objects]).reshape(-1, 2, 2)
        colors = tuple(("gray" if o.color == "grey" else o.color) for o in objects)
        categories = tuple(o.category for o in objects)
        movable = np.array([c not in lexicon.FIXED_CATEGORIES for c in categories], dtype=bool)
        for array in (positions, sizes, yaws, movable):
            array.setflags(write=False)
        arrays = (names, positions, sizes, yaws, colors, categories, movable)
        _last_objects = (objects, arrays)
    return arrays


def clear_shared_geometry() -> None:
    """Forget every scene's geometry (the next command in any scene computes it anew)."""
    _shared_caches.clear()


@dataclass
class Scene:
    """The environment E as arrays, with cached geometry (one per World; treat as read-only).

    Attributes:
        names: Object names, in scene order; N = len(names).
        positions: (N, 3) box centres in W [m].
        sizes: (N, 3) box extents [m].
        yaw_rotations: (N, 2, 2) horizontal rotation of each box.
        colors, categories: per object.
        movable: (N,) bool: not a table or a person.
        held: index of the held object or -1.
        previous: index of the object of the previous command/clause ("that one") or -1.
        previous_reference: index of the previous command's landmark or -1.
        p_WB, R_WB2: robot base position (3,) and horizontal rotation (2, 2).
        p_WS, R_WS2: speaker position and horizontal rotation.
        p_WG, v_WG: gripper position (3,) and translational velocity (3,).
        reaching_for: index of the object the arm is reaching to grasp or -1.
    """

    names: tuple[str, ...]
    positions: np.ndarray
    sizes: np.ndarray
    yaw_rotations: np.ndarray
    colors: tuple[str, ...]
    categories: tuple[str, ...]
    movable: np.ndarray
    held: int
    previous: int
    previous_reference: int
    p_WB: np.ndarray
    R_WB2: np.ndarray
    p_WS: np.ndarray
    R_WS2: np.ndarray
    p_WG: np.ndarray
    v_WG: np.ndarray
    reaching_for: int = -1
    previous_contrast: tuple[str, ...] = ()
    other_said: bool = False  # the clause says "other": "the other cup" may differ in colour
    _cache: dict = field(default_factory=_ReadOnlyCache, repr=False)
    _state: dict = field(default_factory=dict, repr=False)

    @staticmethod
    def from_world(
        world: World,
        previous_object: str | None = None,
        previous_reference: str | None = None,
        holding: str | None = None,
        previous_contrast: tuple[str, ...] = (),
        other_said: bool = False,
    ) -> Scene:
        """Arrays of `world`; `holding` overrides world.robot.holding (e.g. after a "pick up" clause);
        `previous_contrast` the objects the previous description fitted next best (contrast.py);
        `other_said` the clause says "other" (see other_of_previous)."""
        names, positions, sizes, yaws, colors, categories, movable = _object_arrays(world.objects)
        index = {n: i for i, n in enumerate(names)}
        held_name = holding if holding is not None else world.robot.holding
        held = index.get(held_name, -1) if held_name else -1
        X_WB, X_WS = world.robot.X_WB, world.X_WS
        p_WB, R_WB2 = np.asarray(X_WB.translation(), dtype=float), _rotation_yaw(X_WB.rotation().matrix())
        p_WS, R_WS2 = np.asarray(X_WS.translation(), dtype=float), _rotation_yaw(X_WS.rotation().matrix())
        geometry = (names, colors, categories, held) + tuple(
            a.tobytes() for a in (positions, sizes, yaws, p_WB, R_WB2, p_WS, R_WS2)
        )
        return Scene(
            names=names,
            positions=positions,
            sizes=sizes,
            yaw_rotations=yaws,
            colors=colors,
            categories=categories,
            movable=movable,
            held=held,
            previous=index.get(previous_object, -1) if previous_object else -1,
            previous_reference=index.get(previous_reference, -1) if previous_reference else -1,
            p_WB=p_WB,
            R_WB2=R_WB2,
            p_WS=p_WS,
            R_WS2=R_WS2,
            p_WG=np.asarray(world.robot.X_WG.translation(), dtype=float),
            v_WG=np.asarray(world.robot.V_WG, dtype=float)[3:6],
            reaching_for=index.get(world.robot.reaching_for, -1) if world.robot.reaching_for else -1,
            previous_contrast=tuple(previous_contrast),
            other_said=other_said,
            _cache=_shared_cache(geometry),
        )

    @property
    def count(self) -> int:
        return len(self.names)

    def index(self, name: str) -> int:
        return self.names.index(name)

    # -- frames ------------------------------------------------------------------------------
    def frame_of(self, perspective: str) -> tuple[np.ndarray, np.ndarray]:
        """(origin (3,), horizontal rotation (2, 2)) of the robot base or the speaker."""
        if perspective == "speaker":
            return self.p_WS, self.R_WS2
        return self.p_WB, self.R_WB2

    def horizontal_in(self, perspective: str) -> np.ndarray:
        """(N, 2) object centres in the viewer's horizontal frame (x ahead, y to their left) [m]."""
        key = ("horizontal", perspective)
        if key not in self._cache:
            origin, R = self.frame_of(perspective)
            self._cache[key] = (self.positions[:, :2] - origin[:2]) @ R
        return self._cache[key]

    # -- attribute matrices -------------------------------------------------------------------
    def colour_equal(self) -> np.ndarray:
        if "colour_equal" not in self._cache:
            c = np.array(self.colors)
            self._cache["colour_equal"] = c[:, None] == c[None, :]
        return self._cache["colour_equal"]

    def category_compatible(self) -> np.ndarray:
        if "category_compatible" not in self._cache:
            n = self.count
            m = np.zeros((n, n), dtype=bool)
            for i in range(n):
                for j in range(n):
                    a, b = self.categories[i], self.categories[j]
                    m[i, j] = a == b or b in lexicon.COMPATIBLE_CATEGORIES.get(a, ())
            self._cache["category_compatible"] = m
        return self._cache["category_compatible"]

    def comparison_sets(self, by_colour: bool, by_category: bool) -> np.ndarray:
        """(N, N) bool: row k = the objects a description of k also fits (k included).

        "The second green block from your right" ranks k among the green blocks: the objects
        sharing k's colour (if the phrase names a colour) and category (if it names one). Fixed
        objects and the held object take part only in comparisons among themselves.
        """
        key = ("comparison", by_colour, by_category)
        if key not in self._cache:
            n = self.count
            m = np.ones((n, n), dtype=bool)
            if by_colour:
                m &= self.colour_equal()
            if by_category:
                m &= self.category_compatible()
            same_kind = self.movable[:, None] == self.movable[None, :]
            m &= same_kind
            if self.held >= 0:
                m[:, self.held] = False
                m[self.held, :] = False
            m[np.arange(n), np.arange(n)] = True
            self._cache[key] = m
        return self._cache[key]

    def gripper_approach(self) -> np.ndarray:
        """(N,) how much the gripper is heading for each object, in [0, 1] (1 = straight at it).

        Combines the direction of the gripper's velocity with nearness, so a still gripper
        "approaches" the object nearest to it. The object the arm is reaching to grasp is
        approached fully (1), whichever way the hand moves on its path there (an unfolding arm
        heads up and sideways first). Used for "that one".
        """
        if "approach" not in self._state:
            d = self.positions - self.p_WG
            dist = np.linalg.norm(d, axis=1) + 1e-9
            speed = np.linalg.norm(self.v_WG)
            nearness = np.exp(-dist / 0.3)
            if speed > 1e-3:
                cos = (d @ self.v_WG) / (dist * speed)
                score = 0.5 * np.clip(cos, 0, 1) + 0.5 * nearness
            else:
                score = nearness
            score = np.where(self.movable, score, 0.0)
            if self.reaching_for >= 0:
                score[self.reaching_for] = 1.0
            if self.held >= 0:
                score[self.held] = 0.0
            self._state["approach"] = score
        return self._state["approach"]

    def other_of_previous(self) -> int:
        """The object "the other one" means after a command about `previous`: of the movable
        objects with the previous object's colour and category, the first in `previous_contrast`
        (the one its description fitted next best), else the one nearest it; -1 if none. When the
        scene has no other object of that colour and category at all (the held one included) and
        the clause says "other", of its category alone: "the other cup" after "the white cup"
        beside a red one ("no, the red one" names its colour and is no "other")."""
        if "other" not in self._state:
            k = self.previous
            best = -1
            if k >= 0:
                kind = [
                    i
                    for i in range(self.count)
                    if i != k and i != self.held and self.movable[i] and self.categories[i] == self.categories[k]
                ]
                same = [i for i in kind if self.colors[i] == self.colors[k]]
                alike = any(
                    i != k and self.colors[i] == self.colors[k] and self.categories[i] == self.categories[k]
                    for i in range(self.count)
                )
                if not alike and self.other_said:
                    same = kind
                ranked = [self.names.index(n) for n in self.previous_contrast if n in self.names]
                ranked = [i for i in ranked if i in same]
                if ranked:
                    best = ranked[0]
                elif same:
                    d = self.distances_to(self.positions[k])[same]
                    best = same[int(np.argmin(d))]
            self._state["other"] = best
        return self._state["other"]

    def agent_position(self, role: str) -> np.ndarray:
        return self.p_WS if role == "speaker" else self.p_WB

    def distances_to(self, point: np.ndarray) -> np.ndarray:
        """(N,) horizontal distance of each object centre to `point` [m]."""
        return np.linalg.norm(self.positions[:, :2] - np.asarray(point)[:2], axis=1)

    def there_index(self) -> int:
        """The object "there" most likely means: the previous landmark if it was not the table,
        else the object below / nearest the gripper horizontally (not held, not fixed); -1 if none
        is within 0.4 m."""
        if self.previous_reference >= 0 and self.categories[self.previous_reference] != "table":
            return self.previous_reference
        d = self.distances_to(self.p_WG)
        d = np.where(self.movable, d, np.inf)
        if self.held >= 0:
            d[self.held] = np.inf
        if d.size == 0 or not np.isfinite(d.min()) or d.min() > 0.4:
            return -1
        return int(np.argmin(d))
