"""The scene geometry that successive commands share (grounding/scene.py): it changes no result,
cannot be changed in place, and is not reused once an object has moved or another is held."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.scene import Scene, clear_shared_geometry
from dgg_drake.grounding.scene_geometry import rows
from dgg_drake.world import World, pose_from_xyz_rpy_deg

COMMANDS = (
    "pick up the second green block from my left",
    "the red block next to the cup",
    "grab the lone blue block",
    "take the block closest to you in the front row",
    "put it on the plate",
    "don't put it there",
)


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def _fields(result) -> tuple:
    return (
        result.command,
        result.object,
        result.reference,
        result.relation,
        result.understood,
        result.ambiguous,
        round(float(result.probability), 12),
        repr(result.alternatives),
    )


def test_a_second_command_in_a_still_scene_reads_as_the_first(grounder, cluttered_blocks, kitchen):
    for world in (cluttered_blocks(), kitchen()):
        for text in COMMANDS:
            clear_shared_geometry()
            first = _fields(grounder.ground(text, world))
            again = _fields(grounder.ground(text, world))
            assert again == first, text


def test_kept_geometry_cannot_be_changed_in_place(cluttered_blocks):
    scene = Scene.from_world(cluttered_blocks())
    rows(scene)
    horizontal = scene.horizontal_in("speaker")
    with pytest.raises(ValueError, match="read-only"):
        horizontal[0, 0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        scene.positions[0, 0] = 1.0


def _moved(world: World, name: str, xyz) -> World:
    objects = tuple(o.with_pose(pose_from_xyz_rpy_deg(xyz)) if o.name == name else o for o in world.objects)
    return dataclasses.replace(world, objects=objects)


def test_a_moved_object_is_seen_where_it_now_stands(grounder, cluttered_blocks):
    world = cluttered_blocks()
    text = "pick up the block nearest to me"
    before = grounder.ground(text, world).object
    target = world.object(before)
    far = [o for o in world.objects if o.category == "block" and o.name != before]
    farthest = max(far, key=lambda o: np.linalg.norm(o.position[:2] - world.speaker_position[:2]))
    # Swap the nearest block with the farthest one: the nearest is now the other block.
    swapped = _moved(_moved(world, before, farthest.position), farthest.name, target.position)
    assert grounder.ground(text, swapped).object == farthest.name
    assert grounder.ground(text, world).object == before


def test_the_held_object_is_left_out_of_the_kept_rows(make_world):
    world = make_world([(f"b{i}", "block", "red", (0.7, 0.15 * i - 0.15)) for i in range(4)])
    free = rows(Scene.from_world(world))
    assert len(free) == 1 and len(free[0]) == 4
    held = rows(Scene.from_world(world, holding="b0"))
    assert len(held) == 1 and world.object_names().index("b0") not in held[0]
