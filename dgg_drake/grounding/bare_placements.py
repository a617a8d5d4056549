"""Placements that say no place: "drop it", "drop it there" with nothing there, "right there, let it
go". Letting go of what the hand holds, where it is, is the release.

The generator writes "drop it there" only where "there" names an object (the previous landmark, or
the one under the hand) and every placement with a destination, so the factors read "drop" (a
placement verb) as `place` even when nothing says where. A placement of the held object with no
destination has one reading the robot can act on: open the hand where it is. It is taken when the
verb's factor ranks `release` first among the other commands (its max-marginal), which it does for
every placement verb ("drop", "put", "set", "lay"); a negated one ("don't drop it") is left as it
is (not letting go is no release), and so is a verb the model has no command sense of ("..., and
tell me when you are done", "then count them"): it is chatter (understanding._is_chatter), and
reading it as "let go" would drop what the hand holds.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding.groundings import Command
from dgg_drake.grounding.inference import NodeInference
from dgg_drake.grounding.parse_words import _COMMAND_WORD_SENSES


def release_reading(
    vp: NodeInference | None, command, negated: bool, reference, relation, holding: bool
) -> float | None:
    """The probability of the release a placement without a place means, or None when it means none.

    Args:
        vp: The clause's verb phrase after inference (max-marginals set), or None.
        command: The decoded command ("place", ...).
        negated: Whether the clause is negated.
        reference: The decoded destination's landmark name, or None.
        relation: The decoded destination's relation ("there", "on", ...), or None.
        holding: Whether the robot holds something the clause can be about.
    Returns:
        When `command` is an un-negated place with no reference (no relation, or "there" naming
        nothing) of a held object and release is the VP factor's best other command: the VP's
        marginal of release among the commands other than place (what the factors make of the verb
        once a placement is ruled out). None otherwise.
    """
    if vp is None or command != "place" or negated or not holding or reference is not None:
        return None
    if relation not in (None, "there"):
        return None
    verb = vp.features.node.words
    if not verb or verb[0] not in _COMMAND_WORD_SENSES:
        return None
    scores = np.asarray(vp.max_marginal, dtype=float).copy()
    kinds = [g.kind if isinstance(g, Command) else None for g in vp.candidates]
    for index, kind in enumerate(kinds):
        if kind == "place":
            scores[index] = -np.inf
    best = int(np.argmax(scores))
    if kinds[best] != "release" or not np.isfinite(scores[best]):
        return None
    marginal = np.asarray(vp.marginal, dtype=float)
    others = float(sum(m for m, kind in zip(marginal, kinds) if kind != "place"))
    return float(marginal[best] / others) if others > 0.0 else None
