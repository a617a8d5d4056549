"""What a sentence asks for: one Instruction per understood clause of a grounding result."""

from __future__ import annotations

from dataclasses import dataclass

from dgg_drake.costs.parameters import CostParameters


@dataclass(frozen=True)
class Instruction:
    """One clause of a command, as the mapper needs it.

    Attributes:
        kind: "pick" (pick up / grab / a bare description), "place" (put, place, move X on Y),
            "move" (move the hand in a direction), "stop", or "modify" (only attributes: "slowly",
            "keep it upright").
        negated: "don't ...".
        object: The object picked or placed (a scene name), or None ("it" is resolved by the
            grounding to the held object).
        alternatives: Other objects that fit the description, best first (for "don't pick up that
            one").
        reference: The landmark of a place ("on the book", "left of the red block"), or None.
        relation: "on", "left_of", "right_of", "in_front_of", "behind", "near", "next_to",
            "away_from", "there", ... or None.
        direction: For "move": "left", "right", "up", "down", "forward", "back", "toward_speaker",
            "away_from_speaker", "toward_robot", "away_from_robot"; None otherwise (a move "toward"
            or "away_from" an object has its reference and relation instead).
        perspective: "robot" or "speaker": whose left and right.
        distance_m: A metric distance from the command ("20 cm to the left"), or None.
        speed: "slow", "fast" or None; speed_zone: an object to slow down near, or None.
        orientation: "upright" or None.
        avoid: Objects to keep away from ("don't put it on the book").
        weights: The cost weights the latent model proposes (its positions are not used here).
    """

    kind: str
    negated: bool = False
    object: str | None = None
    alternatives: tuple[str, ...] = ()
    reference: str | None = None
    relation: str | None = None
    direction: str | None = None
    perspective: str = "robot"
    distance_m: float | None = None
    speed: str | None = None
    speed_zone: str | None = None
    orientation: str | None = None
    avoid: tuple[str, ...] = ()
    weights: CostParameters | None = None


AMOUNT_DISTANCE = {"little": 0.05, "lot": 0.20}  # "a little" / "a lot" to the left [m]


def instructions_from_grounding(result) -> list[Instruction] | None:
    """The Instructions of a grounding result (dgg_drake.grounding.dgg.GroundingResult), one per
    clause, or None if the command was not understood (then nothing changes).

    Whether a command fits the scene is the grounding's call ("put the cup on the table" with no
    cup, or a calibrated probability below one half, is `understood: false`); the raw product of
    a clause's factor probabilities is not a confidence and is not read here."""
    if result is None or not result.understood or not result.clauses:
        return None
    instructions = []
    for clause in result.clauses:
        if not clause.understood:
            return None
        instructions.append(_instruction_of_clause(clause))
    return instructions


def _instruction_of_clause(c) -> Instruction:
    distance = c.distance_m
    if distance is None and c.amount is not None:
        distance = AMOUNT_DISTANCE.get(c.amount)
    command = c.command
    if command == "pick_up":
        kind = "pick"
    elif command in ("place", "release"):
        kind = "place"
    elif command == "stop":
        kind = "stop"
    elif command == "move":
        if c.speed is not None and c.object is None and c.direction is None:
            # "move slowly (when you get close to the person)": an attribute, and maybe its zone.
            kind = "modify"
        elif c.direction is not None or (c.relation in ("toward", "away_from") and c.reference is not None):
            kind = "move"  # "move left", "move a little to the right", "move it towards the plate"
        elif c.reference is not None:
            kind = "place"  # "move the can on the table"
        elif c.object is not None:
            kind = "pick"
        else:
            kind = "modify"  # "move slowly"
    else:  # "keep" ("keep it upright") and anything else that only sets attributes
        kind = "modify"
    reference = c.reference if c.reference not in ("robot", "speaker") else None
    speed_zone = c.speed_zone
    if (
        kind == "modify"
        and speed_zone is None
        and c.speed is not None
        and c.relation in ("at", "near", "next_to", "toward")
    ):
        speed_zone = reference
    return Instruction(
        kind=kind,
        negated=bool(c.negated),
        object=c.object,
        alternatives=tuple(name for name, _ in c.alternatives),
        reference=reference,
        relation=c.relation,
        direction=c.direction,
        perspective=c.perspective or "robot",
        distance_m=distance,
        speed=c.speed,
        speed_zone=speed_zone,
        orientation=c.orientation,
        avoid=tuple(c.avoid),
        weights=c.cost_parameters,
    )
