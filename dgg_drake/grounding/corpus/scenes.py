"""Random table-top scenes for the corpus: sparse tables of mixed things, and cluttered ones.

A cluttered table (about half of all scenes) holds 8-20 objects, most of them blocks in two to four
colours, every colour at least twice, so colour alone never picks one out: the commands written
for it need selectors, relations, regions or groups. Some cluttered tables put a row of same-colour
blocks side by side (ordinals "the third green block from my right"), and some vary block sizes
("the biggest red block", "the small one").
"""

from __future__ import annotations

import math

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus.samples import OBJECT_SIZES, TABLE_THICKNESS, TABLE_TOP_Z
from dgg_drake.world import RobotState, World, WorldObject, pose_from_xyz_rpy_deg

CLUTTERED_FRACTION = 0.55
PERSON_FRACTION = 0.3
"""Share of tables with a person beside them (speed zones "when you get close to the person")."""
LANDMARK_CATEGORIES = ("cup", "plate", "bowl", "laptop", "box", "book", "mug", "can", "bottle")
CORNER_FRACTION = 0.35
"""Share of tables with something standing in one of the table's corners."""
PARALLEL_ROWS_FRACTION = 0.3
"""Share of cluttered tables laid out as two or three parallel rows of blocks."""
SIZE_FACTORS = (0.7, 1.0, 1.45)
"""Block scale factors of the tables with mixed block sizes."""
HEIGHT_FACTORS = (0.6, 1.0, 1.0, 2.0)
"""Extra height factors of objects on tables with mixed sizes (a tall box is not the biggest one)."""
SIZED_SPARSE_FRACTION = 0.2
"""Share of sparse tables where several things of one kind differ in size and height."""


def random_scene(rng: np.random.Generator, max_objects: int = 20) -> World:
    """A random table with objects, a robot state and a speaker (deterministic for the rng state)."""
    table_x = rng.uniform(0.65, 0.9)
    table_size = (rng.uniform(0.7, 1.0), rng.uniform(0.9, 1.4), TABLE_THICKNESS)
    table = WorldObject(
        "table",
        "table",
        str(rng.choice(["brown", "white", "gray"])),
        np.array(table_size),
        pose_from_xyz_rpy_deg([table_x, 0.0, TABLE_TOP_Z - TABLE_THICKNESS / 2]),
    )
    cluttered = rng.random() < CLUTTERED_FRACTION and max_objects >= 8
    placer = _Placer(rng, table_x, table_size)
    if rng.random() < CORNER_FRACTION:
        # Something in a corner of the table ("the cup in the corner"): random
        # points are seldom that close to two edges at once.
        sx, sy = rng.choice([-1.0, 1.0], size=2)
        inset = rng.uniform(0.035, 0.055, size=2)
        corner = np.array([table_x + sx * (table_size[0] / 2 - inset[0]), sy * (table_size[1] / 2 - inset[1])])
        kind = "block" if cluttered or rng.random() < 0.5 else str(rng.choice(["cup", "can", "cube", "bottle"]))
        # Placed first, so it is free; a cluttered table recolours it if its colour is alone.
        placer.place(kind, str(rng.choice(lexicon.COLORS)), xy=corner)
    if cluttered:
        _cluttered_objects(rng, placer, max_objects)
    else:
        # Some sparse tables hold things of one kind in different sizes and heights ("the tall
        # box", "the small cup"): a height of its own tells tallest from biggest.
        sized = rng.random() < SIZED_SPARSE_FRACTION
        kind = str(rng.choice(list(OBJECT_SIZES)))
        for _ in range(int(rng.integers(2, min(max_objects, 10) + 1))):
            if sized and rng.random() < 0.6:
                placer.place(
                    kind,
                    str(rng.choice(lexicon.COLORS)),
                    scale=float(rng.choice(SIZE_FACTORS)),
                    height_scale=float(rng.choice(HEIGHT_FACTORS)),
                )
            else:
                placer.place(str(rng.choice(list(OBJECT_SIZES))), str(rng.choice(lexicon.COLORS)))
    objects = [table] + placer.objects
    if rng.random() < PERSON_FRACTION:
        side = rng.choice([-1, 1])
        objects.append(
            WorldObject(
                "person",
                "person",
                str(rng.choice(lexicon.COLORS)),
                np.array([0.4, 0.3, 1.7]),
                pose_from_xyz_rpy_deg([table_x + rng.uniform(-0.3, 0.3), side * (table_size[1] / 2 + 0.4), 0.85]),
            )
        )
    # Robot base near the origin, facing the table; the speaker mostly across the table, facing
    # the robot (as in the crowdsourced studies), sometimes beside it.
    base_yaw = rng.uniform(-15, 15)
    X_WB = pose_from_xyz_rpy_deg([rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0.0], [0, 0, base_yaw])
    angle = (rng.uniform(-25, 25) if rng.random() < 0.6 else rng.uniform(-110, 110)) * np.pi / 180
    radius = rng.uniform(0.8, 1.3)
    speaker_xy = np.array([table_x + radius * math.cos(angle), radius * math.sin(angle)])
    facing = math.degrees(math.atan2(-speaker_xy[1], table_x - speaker_xy[0]))
    X_WS = pose_from_xyz_rpy_deg([speaker_xy[0], speaker_xy[1], 1.5], [0, 0, facing])
    movable = [o for o in objects if o.category not in lexicon.FIXED_CATEGORIES]
    holding = None
    gripper = np.array([table_x + rng.uniform(-0.3, 0.2), rng.uniform(-0.4, 0.4), TABLE_TOP_Z + rng.uniform(0.1, 0.4)])
    if movable and rng.random() < (0.25 if cluttered else 0.45):
        held_obj = movable[int(rng.integers(len(movable)))]
        holding = held_obj.name
        index = objects.index(held_obj)
        objects[index] = held_obj.with_pose(pose_from_xyz_rpy_deg(gripper - [0, 0, held_obj.size[2] / 2 + 0.02]))
    velocity = np.zeros(6)
    if rng.random() < 0.5:
        velocity[3:6] = rng.normal(0, 0.1, 3)
    robot = RobotState(
        q=rng.uniform(-1, 1, 7),
        v=rng.normal(0, 0.1, 7),
        X_WG=pose_from_xyz_rpy_deg(gripper),
        V_WG=velocity,
        X_WB=X_WB,
        holding=holding,
    )
    return World(objects=tuple(objects), robot=robot, X_WS=X_WS)


def _cluttered_objects(rng: np.random.Generator, placer: _Placer, max_objects: int) -> None:
    count = int(rng.integers(8, max_objects + 1))
    palette = [str(c) for c in rng.choice(lexicon.COLORS, size=int(rng.integers(2, 5)), replace=False)]
    mixed_sizes = rng.random() < 0.4
    landmarks = int(rng.choice([1, 1, 2, 2, 3]))
    for _ in range(landmarks):
        placer.place(str(rng.choice(LANDMARK_CATEGORIES)), str(rng.choice(lexicon.COLORS)))
    if rng.random() < PARALLEL_ROWS_FRACTION:
        # Two or three parallel rows of blocks in mixed colours across the table ("the middle
        # cube of the line closest to you", "the third green one from my left in the back row").
        count_rows = int(rng.choice([2, 2, 3]))
        depth = rng.uniform(0.1, 0.16)
        spacing = rng.uniform(0.09, 0.15)
        centre = np.array([placer.table_x, rng.uniform(-0.08, 0.08)])
        for row in range(count_rows):
            length = int(rng.integers(4, 8))
            for k in range(length):
                offset = (k - (length - 1) / 2) * spacing
                jitter = rng.normal(0, 0.008, 2)
                xy = centre + np.array([(row - (count_rows - 1) / 2) * depth + jitter[0], offset + jitter[1]])
                placer.place("block", str(rng.choice(palette)), xy=xy)
    elif rng.random() < 0.3:
        # A row of same-colour blocks across the table (left-right or front-back).
        colour = palette[0]
        length = int(rng.integers(4, 7))
        along_y = rng.random() < 0.75
        centre = placer.random_point()
        spacing = rng.uniform(0.08, 0.14)
        for k in range(length):
            offset = (k - (length - 1) / 2) * spacing
            jitter = rng.normal(0, 0.01, 2)
            xy = centre + (
                np.array([jitter[0], offset + jitter[1]]) if along_y else np.array([offset + jitter[0], jitter[1]])
            )
            placer.place("block", colour, xy=xy)
    if rng.random() < 0.25:
        # One block ringed by four of another colour ("the blue block surrounded by red ones").
        centre, ring = placer.random_point(), [c for c in palette[1:]] or palette
        placer.place("block", palette[0], xy=centre)
        colour = str(rng.choice(ring))
        for angle in rng.uniform(0, np.pi / 2) + np.arange(4) * np.pi / 2:
            placer.place("block", colour, xy=centre + 0.085 * np.array([np.cos(angle), np.sin(angle)]))
    for _ in range(int(rng.integers(0, 3))):
        # Two blocks side by side, touching.
        if placer.objects:
            o = placer.objects[int(rng.integers(len(placer.objects)))]
            if o.category == "block":
                axis = o.X_WO.rotation().matrix()[:2, int(rng.integers(2))] * rng.choice([-1.0, 1.0])
                offset = (0.5 * float(o.size[0]) + 0.027) * axis
                placer.place("block", str(rng.choice(palette)), xy=o.position[:2] + offset, gap=-0.025)
    colours_used: list[str] = []
    while len(placer.objects) < count and placer.failures < 40:
        category = "block" if rng.random() < 0.9 else str(rng.choice(["cube", "cup", "can"]))
        colour = str(rng.choice(palette))
        scale = float(rng.choice(SIZE_FACTORS)) if mixed_sizes and category in ("block", "cube") else 1.0
        height = float(rng.choice(HEIGHT_FACTORS)) if mixed_sizes and rng.random() < 0.3 else 1.0
        if placer.place(category, colour, scale=scale, height_scale=height):
            colours_used.append(colour)
    placer.recolour_singletons(palette)


class _Placer:
    """Puts non-overlapping objects on the table and names them colour_category_k."""

    def __init__(self, rng: np.random.Generator, table_x: float, table_size):
        self.rng = rng
        self.table_x = table_x
        self.table_size = table_size
        self.objects: list[WorldObject] = []
        self.placed: list[tuple[float, float, float]] = []
        self.name_counts: dict[str, int] = {}
        self.failures = 0

    def random_point(self) -> np.ndarray:
        return np.array(
            [
                self.table_x + self.rng.uniform(-0.5, 0.5) * (self.table_size[0] - 0.1),
                self.rng.uniform(-0.5, 0.5) * (self.table_size[1] - 0.1),
            ]
        )

    def place(
        self, category: str, colour: str, xy=None, scale: float = 1.0, gap: float = 0.01, height_scale: float = 1.0
    ) -> bool:
        """Puts one object at `xy` (or the first free one of 30 random points); False if none is free."""
        rng = self.rng
        size = np.array(OBJECT_SIZES[category]) * rng.uniform(0.9, 1.1) * scale
        size[2] *= height_scale
        radius = 0.5 * math.hypot(size[0], size[1])
        if xy is not None:
            points = np.asarray(xy, dtype=float).reshape(1, 2)
        else:
            unit = rng.uniform(-0.5, 0.5, size=(30, 2))
            points = np.column_stack(
                [self.table_x + unit[:, 0] * (self.table_size[0] - 0.1), unit[:, 1] * (self.table_size[1] - 0.1)]
            )
        free = (np.abs(points[:, 0] - self.table_x) < 0.5 * self.table_size[0] - 0.03) & (
            np.abs(points[:, 1]) < 0.5 * self.table_size[1] - 0.03
        )
        if self.placed:
            placed = np.asarray(self.placed)
            gaps = np.linalg.norm(points[:, None, :] - placed[None, :, :2], axis=2) - placed[None, :, 2]
            free &= np.all(gaps > radius + gap, axis=1)
        if not free.any():
            self.failures += 1
            return False
        x, y = (float(v) for v in points[int(np.argmax(free))])
        self.placed.append((x, y, radius))
        self.name_counts[category] = self.name_counts.get(category, 0) + 1
        name = f"{colour}_{category}_{self.name_counts[category]}"
        yaw = rng.uniform(-40, 40)
        self.objects.append(
            WorldObject(
                name, category, colour, size, pose_from_xyz_rpy_deg([x, y, TABLE_TOP_Z + size[2] / 2], [0, 0, yaw])
            )
        )
        return True

    def recolour_singletons(self, palette: list[str]) -> None:
        """Gives every block whose colour no other block shares a colour of the palette that
        others have, so that colour alone never identifies a block on a cluttered table."""
        blocks = [i for i, o in enumerate(self.objects) if o.category in ("block", "cube")]
        for i in blocks:
            colour = self.objects[i].color
            if sum(self.objects[j].color == colour for j in blocks) >= 2:
                continue
            shared = [c for c in palette if sum(self.objects[j].color == c for j in blocks) >= 2]
            if shared:
                o = self.objects[i]
                new_colour = str(self.rng.choice(shared))
                name = o.name.replace(f"{colour}_", f"{new_colour}_", 1)
                self.objects[i] = WorldObject(
                    name if all(p.name != name for p in self.objects) else name + "_b",
                    o.category,
                    new_colour,
                    o.size,
                    o.X_WO,
                )
