"""What grounding a command returns: `ClauseResult` (one clause) and `GroundingResult` (the command).

Both are frozen dataclasses with `to_dict()` (JSON-ready: the cost parameters H as their typed dict
and their vector). `_not_understood_clause(node)` is the result of a clause that grounds to nothing.
"""

from __future__ import annotations

from dataclasses import dataclass

from dgg_drake.costs.parameters import CostParameters


@dataclass(frozen=True)
class ClauseResult:
    """The grounding of one clause ("pick up the cup" in "pick up the cup and put it on the plate").

    Attributes:
        text: The clause's words.
        parse: Its bracketed phrase tree.
        command: One of lexicon.COMMANDS ("pick_up", "place", "move", "stop", "keep", "release").
            It is the task, whatever verb said it: "move the can on the table" (an object and a
            destination) is a "place" of the can; "move" is a motion of the hand ("move left",
            "move it up", "move to the box", "move toward me").
        negated: True for "don't ..." / "never ...".
        object: Scene name of the object picked, placed, moved or kept ("it" = the held object, or
            the previous clause's object); None if the clause names none.
        reference: The landmark of a place or move ("on the book" -> "book"); "robot"/"speaker" for
            "toward me"/"away from you"; for "there", the object the robot is heading for.
        relation: "on", "in", "above", "under", "near", "next_to", "left_of", "right_of",
            "in_front_of", "behind", "between", "away_from", "toward", "at", "there", or None.
        perspective: Whose left/right/front the relation or direction uses: "robot" or "speaker".
        direction: For moves: "left", "right", "forward", "back", "up", "down",
            "toward_speaker", "away_from_speaker", "toward_robot", "away_from_robot", or None.
        direction_vector_W: That direction as a unit vector in the world frame, or None.
        distance_m: A said distance [m] ("20 cm" -> 0.2), or None.
        amount: "little" / "lot" for "a little" / "a lot", or None.
        speed: "slow", "fast" or None. speed_zone: object to be slow near ("when you get close to
            the person"), or None.
        orientation: "upright", "sideways", "upside_down" or None.
        avoid: Names this clause says to keep away from (the reference of a negated place, the
            object of a negated pick).
        alternatives: Other objects the object phrase may mean, best first, with probabilities.
        ambiguous: True if the second-best object is nearly as probable as the best.
        probability: p(all phi = true) of this clause's factors at the best groundings.
        understood: Whether this clause was grounded with confidence.
        cost_parameters: H of this clause alone.
        latent_key: The root-grounding key H came from.
        outcome_probability: p(command, object, landmarks, modifiers as read) under the decoding
            objective's distribution (inference.sum_product), uncalibrated.
        weakest_phrase: (words, p(phi = true)) of the phrase whose best grounding fits worst.
        weakest_description: (words, grounding, p(phi = true)) of the noun or selector describing
            the clause's object or landmark whose best grounding fits worst.
        disagreement: (words, their own best reading, by how much it beats the chosen one) of the
            attribute phrase the joint inference overrode most ("purple" read as Colour(purple)
            when the chosen object is red).
        indefinite: The object phrase lets the robot choose ("a red block", "one of the ...").
        contrast: The other objects its description without its selector fits, best first: what
            "the other one" of the next line chooses among (contrast.py).
    """

    text: str
    parse: str
    command: str | None
    negated: bool
    object: str | None
    reference: str | None
    relation: str | None
    perspective: str
    direction: str | None
    direction_vector_W: tuple[float, float, float] | None
    distance_m: float | None
    amount: str | None
    speed: str | None
    speed_zone: str | None
    orientation: str | None
    avoid: tuple[str, ...]
    alternatives: tuple[tuple[str, float], ...]
    ambiguous: bool
    probability: float
    understood: bool
    cost_parameters: CostParameters | None
    latent_key: str
    phrases: tuple[dict, ...] = ()
    outcome_probability: float = 0.0
    weakest_phrase: tuple[str, float] = ("", 1.0)
    disagreement: tuple[str, str, float] = ("", "", 0.0)
    weakest_description: tuple[str, str, float] = ("", "", 1.0)
    indefinite: bool = False
    contrast: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {
            "text": self.text,
            "parse": self.parse,
            "command": self.command,
            "negated": self.negated,
            "object": self.object,
            "reference": self.reference,
            "relation": self.relation,
            "perspective": self.perspective,
            "direction": self.direction,
            "direction_vector_W": list(self.direction_vector_W) if self.direction_vector_W else None,
            "distance_m": self.distance_m,
            "amount": self.amount,
            "speed": self.speed,
            "speed_zone": self.speed_zone,
            "orientation": self.orientation,
            "avoid": list(self.avoid),
            "alternatives": [{"object": n, "probability": p} for n, p in self.alternatives],
            "ambiguous": self.ambiguous,
            "probability": self.probability,
            "understood": self.understood,
            "latent_key": self.latent_key,
            "phrases": list(self.phrases),
            "cost_parameters": _cost_dict(self.cost_parameters),
        }


@dataclass(frozen=True)
class GroundingResult:
    """The grounding of a whole command (what `dgg-drake ground` prints, one per line).

    The top-level fields describe the *main* clause (the first one), except `avoid`, which collects
    the names every clause says to keep away from, and `cost_parameters`, which is H of the main
    clause combined with the constraints of the others (their repulsion sources, up-vector and
    speed terms). `clauses` holds every clause's own result in the order they were said; a
    consumer that sequences tasks ("pick up the cup and put it on the plate": pick, then place)
    reads them from there. "move the can on the table, but don't put it on the book" gives
    command "place" (moving an object onto a destination is placing it), object "can", reference
    "table", relation "on" and avoid ["book"].

    Attributes:
        text: The command.
        understood: False if the text could not be grounded with confidence (junk, too long,
            unknown words, no command, a word that matches nothing in the scene, or a calibrated
            probability below UNDERSTOOD_PROBABILITY); the fields then hold the best guesses.
        probability: The probability that this reading is what the person meant: calibrated on
            commands the corpus generator did not write (calibration.py) when the model has a
            calibration, else the decoding objective's own marginal of the reading.
        parse: Bracketed phrase tree of the whole text.
        phrases: Every phrase with its best grounding and p(phi = true), in tree order.
        command, negated, object, reference, relation, perspective, direction, distance_m, speed,
        orientation, alternatives, ambiguous: Of the main clause (see ClauseResult).
        avoid: Names to keep away from, from all clauses.
        cost_parameters: H (dgg_drake.costs.parameters.CostParameters) or None if not understood.
        clauses: Per-clause results, in order.
        dgg_ms: Wall time of front end + parse + features + inference + H [ms].
        reason: Why it was not understood ("" if it was).
        question: When `ambiguous`, a question a person can answer ("Which red block: the one on
            your left or the one on your right?"), else "".
        evidence: What the probability was computed from (calibration.EVIDENCE).
        normalized_text: What the parser read (frontend.py: fillers, wrappers, spelling, numbers).
        corrections: The front end's spelling corrections, (typed, read) pairs.
        context: Set-up sentences the front end kept as context rather than as commands.
        ignored: Clauses of a longer text that name nothing the task uses ("be careful"), left
            out of `clauses` (understanding.py).
    """

    text: str
    understood: bool
    probability: float
    parse: str
    phrases: tuple[dict, ...]
    command: str | None
    negated: bool
    object: str | None
    reference: str | None
    relation: str | None
    perspective: str
    direction: str | None
    distance_m: float | None
    speed: str | None
    orientation: str | None
    avoid: tuple[str, ...]
    alternatives: tuple[tuple[str, float], ...]
    ambiguous: bool
    cost_parameters: CostParameters | None
    clauses: tuple[ClauseResult, ...]
    dgg_ms: float
    reason: str = ""
    question: str = ""
    evidence: dict | None = None
    normalized_text: str = ""
    corrections: tuple[tuple[str, str], ...] = ()
    context: tuple[str, ...] = ()
    ignored: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        """JSON-ready dict (H both typed, as a dict, and as the flat vector)."""
        return {
            "text": self.text,
            "normalized_text": self.normalized_text,
            "corrections": [{"from": typed, "to": read} for typed, read in self.corrections],
            "context": list(self.context),
            "ignored": list(self.ignored),
            "understood": self.understood,
            "reason": self.reason,
            "probability": self.probability,
            "question": self.question,
            "parse": self.parse,
            "phrases": list(self.phrases),
            "command": self.command,
            "negated": self.negated,
            "object": self.object,
            "reference": self.reference,
            "relation": self.relation,
            "perspective": self.perspective,
            "direction": self.direction,
            "distance_m": self.distance_m,
            "speed": self.speed,
            "orientation": self.orientation,
            "avoid": list(self.avoid),
            "alternatives": [{"object": n, "probability": p} for n, p in self.alternatives],
            "ambiguous": self.ambiguous,
            "cost_parameters": _cost_dict(self.cost_parameters),
            "clauses": [c.to_dict() for c in self.clauses],
            "evidence": dict(self.evidence or {}),
            "dgg_ms": self.dgg_ms,
        }


def _cost_dict(H: CostParameters | None):
    if H is None:
        return None
    return {"typed": H.to_dict(), "vector": H.to_vector().tolist()}


def _not_understood_clause(node) -> ClauseResult:
    return ClauseResult(
        text=" ".join(node.words),
        parse=node.bracketed(),
        command=None,
        negated=False,
        object=None,
        reference=None,
        relation=None,
        perspective="robot",
        direction=None,
        direction_vector_W=None,
        distance_m=None,
        amount=None,
        speed=None,
        speed_zone=None,
        orientation=None,
        avoid=(),
        alternatives=(),
        ambiguous=False,
        probability=0.0,
        understood=False,
        cost_parameters=None,
        latent_key="",
        phrases=({"kind": node.kind, "words": " ".join(node.words), "grounding": "None", "probability": 0.0},),
    )
