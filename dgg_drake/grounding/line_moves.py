"""Which placements are moves along a line: "move it 15 cm towards the plate", "bring it closer
to me", "push it away from me".

The generator writes "move the can on the table" as a placement (the task is the same whatever
verb says it), so the factors read a moved object with a prepositional phrase as `place` and leave
the phrase to say where. A line relation says no place: "toward" has no position to put anything
down at, and an agent (the speaker, the robot) is nothing to set an object on. Such a placement is
done by moving the hand along the line to or from the reference (`latent.to_cost_parameters`'s
move target, the mapper's `_move`). "away from" an object stays a destination, whatever the verb
("put it down away from the box"; the generator writes "move the can far from the laptop" as that
placement too).
"""

from __future__ import annotations

LINE_RELATIONS = frozenset({"toward", "away_from"})
"""Relations the mapper realises by moving along the line through the reference."""

AGENT_REFERENCES = frozenset({"speaker", "robot"})


def placement_is_line_move(command: str | None, relation: str | None, reference: str | None) -> bool:
    """Whether a clause grounded as `command` with `relation` to `reference` is a move along a line.

    Args:
        command: The clause's command grounding ("place", ...).
        relation: Its location's relation, or None.
        reference: The location's landmark name ("plate", "speaker", ...), or None.
    Returns:
        True for a `place` whose relation is "toward" (to anything) or "away_from" an agent.
    """
    if command != "place" or relation not in LINE_RELATIONS or reference is None:
        return False
    return relation == "toward" or reference in AGENT_REFERENCES
