"""Whether a grounded command is understood: the refusal reason, the calibrated probability, ambiguity
and the question to ask, and the cost parameters H merged over the command's clauses.

`_Understanding` is a mixin of `Grounder` (dgg.py) and is not used alone: `_combine` reads the
grounder's `calibrator`, `space` and `seeds` and returns the `GroundingResult` of the whole text.
A command is acted on only when no reason refuses it, it is not ambiguous and its calibrated
probability is at least UNDERSTOOD_PROBABILITY (a model without a calibration: its decoding
marginal at least UNCALIBRATED_UNDERSTOOD_PROBABILITY).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.calibration import (
    evidence_vector,
)
from dgg_drake.grounding.grounding_result import ClauseResult, GroundingResult
from dgg_drake.grounding.parse_words import _COMMAND_WORD_SENSES
from dgg_drake.grounding.parsing import MAX_TOKENS, ParseResult
from dgg_drake.grounding.scene import Scene

MIN_KNOWN_FRACTION = 0.6
"""At least this fraction of the content words must be known (trained, or close to a seed word)."""


KNOWN_WORD_SIMILARITY = 0.6


MAX_ATTRIBUTE_DISAGREEMENT = 3.0
"""An attribute phrase (colour, category) whose own best reading beats the one the joint inference
chose by more than this (in log-potential) names something the scene does not have ("purple"
with no purple object; "cup" with no cup): the command relying on it is not understood."""


UNDERSTOOD_PROBABILITY = 0.6
"""A command is acted on only if its calibrated probability of being read right is at least this.

Acting on a reading of probability p costs (1 - p) wrong actions, asking costs p needless
questions; acting only above 0.6 treats a wrong action as 1.5 needless questions (a robot that asks
is better than one that confidently does the wrong thing). The paper's Table II sentence "put the
cube on the plate and move slowly when you get close to the person" is read right at p = 0.67, and
refits move it by about 0.05, so a higher threshold would refuse it. The curve it was chosen from
is in docs/design.md."""


UNCALIBRATED_UNDERSTOOD_PROBABILITY = 0.5
"""The same for a model without a calibration (a freshly trained one, or `calibration_data`
collecting the evidence to fit one), whose probability is the decoding objective's own marginal:
that is no calibrated chance (sure of new wordings, halved by "one of the two red blocks"), so the
cost argument above does not hold for it, and it keeps the threshold it always had."""


MIN_DESCRIPTION_PROBABILITY = 0.1
"""A noun or selector describing a grounded clause's object or landmark whose own factor gives its
best grounding less than this (p(phi = true)) fits nothing the scene offers: "the stapler" with no
stapler (read as a block at p = 0.08), "the fifth blue block" of four blue blocks (read as the first
at p = 0.09). The command relying on it is not understood, rather than acted on with the nearest
reading."""


class _Understanding:
    def _combine(
        self, text, parse: ParseResult, root, clauses: list[ClauseResult], phrases, scene, start, corrections: int = 0
    ) -> GroundingResult:
        held = scene.names[scene.held] if scene is not None and scene.held >= 0 else None
        clauses, ignored, carried = _clause_roles(
            clauses, lambda c: self._cost_parameters(_fields_of(c), scene, c.avoid), held
        )
        reason = ""
        if parse.too_long:
            reason = f"text too long ({len(parse.tokens)} tokens; at most {MAX_TOKENS} are grounded)"
        elif not parse.tokens:
            reason = "empty text"
        elif all(c.command is None for c in clauses):
            reason = "no command or object phrase found"
        known_fraction = self._known_fraction(parse)
        if not reason and known_fraction < MIN_KNOWN_FRACTION:
            reason = f"too many unknown words ({known_fraction:.0%} known)"
        if not reason and not all(c.understood for c in clauses):
            weak = [c.text for c in clauses if not c.understood]
            reason = "could not ground: " + "; ".join(weak)
        # The evidence is that of the clauses grounded as commands; a clause read only for the
        # manner or the landmark it carries has its verb's uncertainty, which the task does not use.
        grounded = [c for c in clauses if c.command is not None and all(c is not k for k in carried)] or [
            c for c in clauses if c.command is not None
        ]
        weakest = min((c.weakest_phrase for c in grounded), key=lambda pair: pair[1], default=("", 1.0))
        words, reading, gap = max((c.disagreement for c in grounded), key=lambda t: t[2], default=("", "", 0.0))
        if not reason and gap > MAX_ATTRIBUTE_DISAGREEMENT:
            reason = f"'{words}' ({reading}) matches nothing in the scene"
        unfit = _weakest_description(grounded)
        if not reason and unfit is not None:
            words, best, p = unfit
            reason = f"'{words}' fits nothing in the scene (best: {best}, p = {p:.2f})"
        main_object = clauses[0] if clauses else None
        runner_up = 0.0
        if main_object is not None and main_object.object is not None and main_object.alternatives:
            best_p = max(1.0 - sum(p for _, p in main_object.alternatives), 1e-12)
            runner_up = min(main_object.alternatives[0][1] / best_p, 1.0)
        main = clauses[0] if clauses else None
        ambiguous = bool(main is not None and main.ambiguous and not main.indefinite and not reason)
        evidence = {
            "log_outcome_marginal": float(sum(np.log(max(c.outcome_probability, 1e-300)) for c in grounded))
            if grounded
            else -300.0,
            "log_min_correspondence": float(np.log(max(weakest[1], 1e-300))),
            "attribute_disagreement": float(gap),
            "known_fraction": float(known_fraction),
            "runner_up_ratio": float(runner_up),
            "corrections": float(corrections),
            "clauses_not_grounded": float(sum(1 for c in clauses if c.command is None)),
            "ambiguous": float(ambiguous),
        }
        if self.calibrator is not None:
            probability = float(self.calibrator.predict_proba(evidence_vector(evidence)[None, :])[0])
        else:
            probability = float(np.exp(max(evidence["log_outcome_marginal"], -300.0)))
        threshold = UNDERSTOOD_PROBABILITY if self.calibrator is not None else UNCALIBRATED_UNDERSTOOD_PROBABILITY
        if not reason and not ambiguous and probability < threshold:
            reason = f"not confident of the reading (p = {probability:.2f})"
        understood = not reason
        avoid = tuple(dict.fromkeys(name for c in clauses for name in c.avoid))
        H = None
        if main is not None and main.cost_parameters is not None and scene is not None:
            H = _merge_constraints(main, clauses[1:], avoid, scene, self)
        question = _question(main, scene) if ambiguous else ""
        elapsed = 1000.0 * (time.perf_counter() - start)
        return GroundingResult(
            text=text,
            understood=understood,
            probability=probability,
            parse=root.bracketed(),
            phrases=tuple(phrases),
            command=main.command if main else None,
            negated=main.negated if main else False,
            object=main.object if main else None,
            reference=main.reference if main else None,
            relation=main.relation if main else None,
            perspective=main.perspective if main else "robot",
            direction=main.direction if main else None,
            distance_m=main.distance_m if main else None,
            speed=next((c.speed for c in clauses if c.speed), None),
            orientation=next((c.orientation for c in clauses if c.orientation), None),
            avoid=avoid,
            alternatives=main.alternatives if main else (),
            ambiguous=ambiguous,
            cost_parameters=H,
            clauses=tuple(clauses),
            dgg_ms=elapsed,
            reason=reason,
            question=question,
            evidence=evidence,
            ignored=ignored,
        )

    def _known_fraction(self, parse: ParseResult) -> float:
        content = [w for w, t in zip(parse.tokens, parse.tags) if w not in lexicon.STOP_WORDS and t not in ("PUNCT",)]
        if not content:
            return 0.0
        known = 0
        for w in content:
            if w in self.space.word_index or w in lexicon.CLOSED_CLASS_TAGS or _is_number(w):
                known += 1
            elif float(self.seeds.of_word(w).max()) >= KNOWN_WORD_SIMILARITY:
                known += 1
        return known / len(content)


def _clause_roles(
    clauses: list[ClauseResult], cost_parameters_of, held: str | None = None
) -> tuple[list[ClauseResult], tuple[str, ...], list[ClauseResult]]:
    """The clauses a long instruction's task is made of, the texts of those that only chat, and the
    kept clauses that were read only for what they carry (below).

    When at least one clause of a text is a grounded command, the other clauses are read by what
    they carry: one after the first whose only grounded part is a manner ("carry it over slowly",
    "move it across carefully") gives the task that speed or orientation, as "move slowly" / "keep
    it upright" do; a negated one after the first with a landmark that is not understood, or that
    moves the hand ("don't go anywhere near the laptop"), gives the landmark to keep away from (its `avoid`, as
    a "keep" clause); one that is not understood, names no place or manner, no object but "it",
    and whose verb is none the model was trained on ("tell me", "be careful", "count them") is
    chatter, left out and listed. Any other clause that is not understood still makes the whole
    text not understood. A text none of whose clauses is a grounded command is returned as it is.

    Args:
        clauses: The clauses, in order.
        cost_parameters_of: ClauseResult -> (latent key, H) of a clause's fields (the grounder's).
        held: The object in the gripper, if any: a text whose clauses all only say how to carry it
            ("carry the cup really slowly") gives the current task that manner.
    """
    if not any(c.understood for c in clauses) and not (
        held is not None and all(c.object in (None, held) and _says_only_how(c) for c in clauses)
    ):
        return clauses, (), []
    kept, ignored, carried = [], [], []
    for index, clause in enumerate(clauses):
        manner_only = (
            _says_only_how(clause)
            and clause.command in ("place", "move", "keep", None)
            and (index > 0 or not clause.understood and held is not None and clause.object in (None, held))
        )
        if manner_only and clause.understood and clause.command == "keep":
            changed = clause  # "keep it upright" already is such a clause (carried for the evidence only)
        elif manner_only:
            changed = dataclasses.replace(
                clause,
                command="keep" if clause.orientation else "move",
                object=clause.object if clause.command == "keep" else None,
                relation=None,
                direction=None,
                direction_vector_W=None,
                distance_m=None,
                amount=None,
                alternatives=(),
                ambiguous=False,
                understood=True,
            )
        elif (
            index > 0
            and clause.negated
            and clause.avoid
            and (clause.command == "move" or not clause.understood and clause.command == "place")
        ):
            changed = dataclasses.replace(
                clause, command="keep", object=None, reference=None, relation=None, alternatives=(), understood=True
            )
        elif not clause.understood and _is_chatter(clause):
            ignored.append(clause.text)
            continue
        else:
            kept.append(clause)
            continue
        if changed is not clause or clause.speed:
            key, H = cost_parameters_of(changed)
            if changed.speed and changed.orientation and H is not None:  # both terms: "carry it slowly, upright"
                _, H_speed = cost_parameters_of(
                    dataclasses.replace(changed, command="move", orientation=None, object=None)
                )
                if H_speed is not None:
                    H = H.replace(speed_weight=H_speed.speed_weight, max_speed=H_speed.max_speed)
            changed = dataclasses.replace(changed, latent_key=key, cost_parameters=H)
        carried.append(changed)
        kept.append(changed)
    return kept, tuple(ignored), carried


def _weakest_description(clauses) -> tuple[str, str, float] | None:
    """The noun or selector describing an object or landmark of `clauses` whose grounding its own
    factor believes least, if that is below MIN_DESCRIPTION_PROBABILITY (else None). A selector
    nested deeper ("the row closest to the plate" of "in the row ...") is not one: rows have no
    reading of "closest to the plate" to fit."""
    weakest = min((c.weakest_description for c in clauses), key=lambda t: t[2], default=("", "", 1.0))
    return weakest if weakest[2] < MIN_DESCRIPTION_PROBABILITY else None


def _says_only_how(clause: ClauseResult) -> bool:
    """A clause with a speed or orientation and no place, direction, distance or negation."""
    return bool(
        (clause.speed or clause.orientation)
        and clause.reference is None
        and not clause.negated
        and clause.direction is None
        and clause.distance_m is None
    )


def _is_chatter(clause: ClauseResult) -> bool:
    """A clause that names nothing the task could use: no place, direction, distance, amount,
    speed, orientation or negation, no object but a pronoun, and a verb the model was not trained on."""
    said = clause.text.split()
    verb = next((p["words"].split() for p in clause.phrases if p["kind"] == "VP" and p["words"]), [""])[0]
    named_object = clause.object is not None and not set(said) & {"it", "them", "me", "you", "that", "this"}
    return not (
        named_object
        or clause.reference not in (None, "robot", "speaker")
        or clause.direction
        or clause.distance_m is not None
        or clause.amount
        or clause.speed
        or clause.orientation
        or clause.negated
        or clause.command == "stop"
        or verb in _COMMAND_WORD_SENSES
    )


def _fields_of(clause: ClauseResult) -> dict:
    """The fields of a clause as Grounder._cost_parameters reads them."""
    return dict(
        command=clause.command,
        negated=clause.negated,
        object=clause.object,
        reference=clause.reference,
        relation=clause.relation,
        direction=clause.direction,
        amount=clause.amount,
        speed=clause.speed,
        orientation=clause.orientation,
        distance_m=clause.distance_m,
        relation_perspective=clause.perspective,
        direction_vector_W=None if clause.direction_vector_W is None else np.array(clause.direction_vector_W),
    )


def _merge_constraints(main: ClauseResult, others, avoid, scene, grounder) -> CostParameters:
    H = main.cost_parameters
    sources = [s for s in H.repulsion_sources]
    changes = {}
    if avoid:
        for name in avoid:
            if name in scene.names:
                i = scene.names.index(name)
                p = scene.positions[i].copy()
                p[2] += 0.5 * scene.sizes[i, 2] + 0.05
                if not any(np.allclose(p, s) for s in sources):
                    sources.append(p)
        changes.update(
            repulsion_sources=np.array(sources).reshape(-1, 3),
            repulsion_weight=max(H.repulsion_weight, 3.0),
            repulsion_constant=H.repulsion_constant,
        )
    for c in others:
        if c.cost_parameters is None:
            continue
        if c.orientation:
            changes.update(
                upvector_weight=max(H.upvector_weight, c.cost_parameters.upvector_weight),
                target_upvector=c.cost_parameters.target_upvector,
            )
        if c.speed:
            changes.update(speed_weight=c.cost_parameters.speed_weight, max_speed=c.cost_parameters.max_speed)
    return H.replace(**changes) if changes else H


def _question(clause: ClauseResult, scene: Scene) -> str:
    """A question telling the best object from the runner-up by where they are, as the speaker
    sees them ("Which red block: the one on your left or the one on your right?")."""
    names = [clause.object, clause.alternatives[0][0]]
    if any(n not in scene.names for n in names):
        return "Which one do you mean?"
    indices = [scene.names.index(n) for n in names]
    first = scene.categories[indices[0]]
    colour = scene.colors[indices[0]]
    same_colour = scene.colors[indices[1]] == colour
    noun = f"{colour} {first}" if same_colour and colour else first
    local = scene.horizontal_in("speaker")[indices]
    descriptions = []
    for i, other in ((0, 1), (1, 0)):
        dx, dy = local[i] - local[other]
        if abs(dy) >= abs(dx):
            descriptions.append("the one on your left" if dy > 0 else "the one on your right")
        else:
            descriptions.append("the one farther from you" if dx > 0 else "the one closer to you")
    if descriptions[0] == descriptions[1]:
        descriptions = [f"the one at ({scene.positions[i][0]:.2f}, {scene.positions[i][1]:.2f}) m" for i in indices]
    return f"Which {noun}: {descriptions[0]} or {descriptions[1]}?"


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True
