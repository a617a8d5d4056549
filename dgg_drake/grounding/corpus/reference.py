"""A referring expression before it is words: `_Ref` (what the phrase refers to, which object it picks
out) and `_base` (the category a phrase may name: a cube is a block, a mug a cup)."""

from __future__ import annotations

from dataclasses import dataclass

from dgg_drake.grounding.groundings import Grounding


@dataclass
class _Ref:
    """A way to refer to something (object, set, agent), to be realised as a noun phrase."""

    grounding: Grounding
    target: str | None  # object the phrase picks out (for "one of the X", the chosen member)


def _base(category: str) -> str:
    return "block" if category == "cube" else ("cup" if category == "mug" else category)
