"""The Dynamic Grounding Graph end to end: text + World -> GroundingResult (groundings and H).

    grounder = Grounder.load()                       # the shipped default model
    result = grounder.ground("put it on the book", world)
    result.command, result.object, result.reference, result.cost_parameters

`Grounder.ground` parses the text (parsing.py), builds each clause's factor graph with the
candidates the World E offers, infers the best groundings exactly (inference.py), infers the cost
parameters H from the root grounding with the latent Gaussian-mixture model (latent.py) and packs
everything into a `GroundingResult`. Text the model cannot ground is never an exception: the
result says `understood=False` and still carries its best guesses and their probabilities.
"""

from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding import latent as latent_module
from dgg_drake.grounding import lexicon, model_io
from dgg_drake.grounding.calibration import (
    CALIBRATION_JSON,
    ConfidenceCalibrator,
    evidence_vector,
    read_calibration,
)
from dgg_drake.grounding.factor_model import FactorModel
from dgg_drake.grounding.features import FeatureContext, FeatureSpace, SeedSimilarities
from dgg_drake.grounding.frontend import MAX_CHARACTERS, FrontEnd, Reading
from dgg_drake.grounding.groundings import (
    Agent,
    Amount,
    Command,
    Direction,
    Distance,
    Location,
    Negation,
    ObjectGrounding,
    ObjectSet,
    Orientation,
    Speed,
)
from dgg_drake.grounding.inference import NodeInference, infer_clause
from dgg_drake.grounding.latent import LatentParameterModel
from dgg_drake.grounding.parsing import MAX_TOKENS, Parser, ParseResult, Tagger
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.similarity import GloveSimilarity, WordSimilarity
from dgg_drake.output_files import write_text_atomic
from dgg_drake.world import World

AMBIGUITY_RATIO = 0.5
"""A noun phrase is ambiguous when its second-best object is at least this probable relative to the best."""
MIN_PHRASE_PROBABILITY = 0.5
"""The command and the object phrase must each correspond with at least this probability."""
MIN_KNOWN_FRACTION = 0.6
"""At least this fraction of the content words must be known (trained, or close to a seed word)."""
KNOWN_WORD_SIMILARITY = 0.6
VERB_SENSE_MIN_SIMILARITY = 0.45
VERB_SENSE_MARGIN = 0.03
"""An unknown verb's sense must beat the second most similar command by this much (cosine)."""
OBJECT_COMMANDS = frozenset({"pick_up", "place", "keep", "release"})
MAX_ATTRIBUTE_DISAGREEMENT = 3.0
"""An attribute phrase (colour, category) whose own best reading beats the one the joint inference
chose by more than this (in log-potential) names something the scene does not have ("purple"
with no purple object; "cup" with no cup): the command relying on it is not understood."""
ATTRIBUTE_KINDS = frozenset({"ADJ", "NOUN"})
NAMES_A_VALUE = 0.5
"""...and only when the phrase plainly names that other value on its own (p(phi = true) of its own
best reading at least this): "small" or "surrounded" read as an adjective name no colour."""
UNDERSTOOD_PROBABILITY = 0.5
"""A command is acted on only if its calibrated probability of being read right is at least this."""
INDEFINITE_WORDS = frozenset({"a", "an", "any", "some", "either"})
"""Determiners that let the robot choose ("a red block", "any of them"): no need to ask which."""
ALL_WORDS = 10**6
"""Ask the word source for all its words (GloVe has 400,000) for the front end's spelling."""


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
            "toward_speaker", "away_from_speaker", or None.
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
        disagreement: (words, their own best reading, by how much it beats the chosen one) of the
            attribute phrase the joint inference overrode most ("purple" read as Colour(purple)
            when the chosen object is red).
        indefinite: The object phrase lets the robot choose ("a red block", "one of the ...").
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
    indefinite: bool = False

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

    def to_dict(self) -> dict:
        """JSON-ready dict (H both typed, as a dict, and as the flat vector)."""
        return {
            "text": self.text,
            "normalized_text": self.normalized_text,
            "corrections": [{"from": typed, "to": read} for typed, read in self.corrections],
            "context": list(self.context),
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


class Grounder:
    """A trained Dynamic Grounding Graph model.

    Args:
        tagger: The trained part-of-speech tagger.
        space: The feature vocabularies.
        factors: The trained FactorModel.
        latent: The fitted LatentParameterModel.
        similarity: Word similarity source (GloVe by default, loaded on first use).
        landmark_beam, keep: Inference pruning (inference.py); None disables it.
        metadata: Training summary etc. (saved with the model).
        calibrator: Maps a result's evidence to a calibrated probability (calibration.py); None
            reports the decoding objective's own marginal.
    """

    def __init__(
        self,
        tagger: Tagger,
        space: FeatureSpace,
        factors: FactorModel,
        latent: LatentParameterModel,
        similarity: WordSimilarity | None = None,
        landmark_beam: int | None = 6,
        keep: int | None = 24,
        metadata: dict | None = None,
        calibrator: ConfidenceCalibrator | None = None,
    ):
        self.tagger = tagger
        self.space = space
        self.factors = factors
        self.latent = latent
        self.similarity = similarity if similarity is not None else _shared_glove()
        self.seeds = SeedSimilarities(self.similarity)
        self.parser = Parser(tagger, verb_sense=self._verb_sense)
        self.landmark_beam = landmark_beam
        self.keep = keep
        self.metadata = dict(metadata or {})
        self.calibrator = calibrator
        self._front_end: FrontEnd | None = None

    @property
    def front_end(self) -> FrontEnd:
        """The language front end (frontend.py), built on first use from the model's words and
        the word source's frequent words (about 0.5 s; Grounder.load does it in warm_up)."""
        if self._front_end is None:
            self._front_end = FrontEnd(self.space.words, self.similarity.frequent_words(ALL_WORDS), tag=self.tagger.tag)
        return self._front_end

    # -- loading / saving ----------------------------------------------------------------------------
    @staticmethod
    def load(
        model_dir: str | Path | None = None, similarity: WordSimilarity | None = None, calibrated: bool = True
    ) -> Grounder:
        """Loads a model directory (default: the shipped dgg_drake/grounding/default_model), with its
        calibration.json unless `calibrated` is False."""
        from dgg_drake.paths import DEFAULT_GROUNDING_MODEL_DIR  # noqa: PLC0415 -- avoid a cycle at import

        model_dir = Path(model_dir) if model_dir is not None else DEFAULT_GROUNDING_MODEL_DIR
        metadata, arrays, tagger_data = model_io.read_model_files(model_dir)
        try:
            words = metadata["words"]
            tokens = metadata["tokens"]
            factor_params = metadata["factor_params"]
            latent_keys = metadata["latent_keys"]
            latent_params = metadata["latent_params"]
        except KeyError as error:
            raise ValueError(f"{model_dir / model_io.MODEL_JSON} lacks the entry {error}") from error
        if not isinstance(words, list) or not isinstance(tokens, dict):
            raise ValueError(f"{model_dir / model_io.MODEL_JSON}: 'words' must be a list and 'tokens' an object")
        space = FeatureSpace(words=[str(w) for w in words], tokens={k: [str(t) for t in v] for k, v in tokens.items()})
        checked = model_io.checked(arrays)
        factors = FactorModel.from_arrays(checked, space, factor_params)
        latent = LatentParameterModel.from_arrays(latent_keys, checked, **latent_params)
        tagger = Tagger.from_json(tagger_data)
        grounder = Grounder(
            tagger,
            space,
            factors,
            latent,
            similarity=similarity,
            metadata=metadata.get("summary", {}),
            calibrator=read_calibration(model_dir) if calibrated else None,
        )
        grounder.warm_up()
        return grounder

    def warm_up(self) -> None:
        """Loads the word vectors and the seed-word similarities now (about 0.5 s) and grounds one
        command in a small made-up scene, rather than during the first command, so that every
        command's dgg_ms is the grounding alone. Changes no result (only caches are filled)."""
        self.seeds.of_word("pick")
        self.front_end.read(WARM_UP_COMMAND)
        for word in self.space.words:
            if not word.startswith(("POS=", "<")):
                self.seeds.of_word(word)
        # One grounding through every stage (tokeniser, chunker regexes, each node kind, relation
        # geometry) so that the first real command does not pay for cold caches (measured: the
        # first command of a fresh Grounder took ~1 ms longer than the same command again).
        self.ground(WARM_UP_COMMAND, _warm_up_world())

    def save(self, model_dir: str | Path) -> None:
        """Writes the model as model.json + model.npz + tagger.json (model_io.py)."""
        arrays = {**self.factors.to_arrays(), **self.latent.to_arrays()}
        metadata = {
            "words": self.space.words,
            "tokens": self.space.tokens,
            "factor_params": {
                "C": self.factors.C,
                "max_iter": self.factors.max_iter,
                "random_state": self.factors.random_state,
            },
            "latent_keys": self.latent.keys_,
            "latent_params": {"max_components": self.latent.max_components, "random_state": self.latent.random_state},
            "summary": self.metadata,
        }
        model_io.write_model_files(model_dir, metadata, arrays, self.tagger.to_json())
        if self.calibrator is not None:
            self.save_calibration(model_dir)

    def save_calibration(self, model_dir: str | Path) -> None:
        """Writes the calibrator as calibration.json beside the model (atomically)."""
        write_text_atomic(Path(model_dir) / CALIBRATION_JSON, json.dumps(self.calibrator.to_json(), indent=1) + "\n")

    # -- grounding -------------------------------------------------------------------------------------
    def _verb_sense(self, verb: str) -> str | None:
        """The command an unknown verb most likely means, or None when GloVe cannot tell: its
        similarity to the best command's seeds is below VERB_SENSE_MIN_SIMILARITY or within
        VERB_SENSE_MARGIN of the second best (the parser then tries both attachments of a
        trailing prepositional phrase and the grounder keeps the better grounded one)."""
        sims = self.seeds.of_word(verb)
        values = np.array([sims[self.seeds.token_position[f"command={c}"]] for c in lexicon.COMMANDS])
        order = np.argsort(-values, kind="stable")
        best, second = float(values[order[0]]), float(values[order[1]])
        if best <= VERB_SENSE_MIN_SIMILARITY or best - second < VERB_SENSE_MARGIN:
            return None
        return lexicon.COMMANDS[int(order[0])]

    def parse(self, text: str) -> ParseResult:
        """The phrase tree of `text` as the grounder reads it (after the front end)."""
        return self.parser.parse(self._read(text, ()).normalized or text)

    def _read(self, text: str, scene_words, previous: str = "") -> Reading:
        reading = self.front_end.read(text, scene_words, previous)
        # A refused text is parsed as it was typed (its first MAX_CHARACTERS): the best guesses
        # are reported, and the parser bounds its own work.
        return reading if not reading.refusal else dataclasses.replace(reading, normalized=text[:MAX_CHARACTERS])

    def ground(
        self, text: str, world: World, holding: str | None = None, previous: GroundingResult | None = None
    ) -> GroundingResult:
        """Grounds `text` in `world`.

        Args:
            text: The command.
            world: The environment E now.
            holding: Name of the held object, overriding world.robot.holding ("it").
            previous: The previous command's result: its object is "that one", its reference
                "there".
        Returns:
            The GroundingResult (never raises for a str; a non-str text is a ValueError).
        """
        start = time.perf_counter()
        if not isinstance(text, str):
            raise ValueError(f"command text must be a str, got {type(text).__name__}")
        if holding is not None and holding not in world.object_names():
            raise ValueError(
                f"holding={holding!r} is not an object of the scene; the scene has: {', '.join(world.object_names())}"
            )
        reading = self._read(text, _scene_words(world), getattr(previous, "normalized_text", ""))
        parse = self.parser.parse(reading.normalized)
        best = None
        for root in (parse.root, *parse.alternatives):
            grounded = self._ground_tree(root, parse, world, holding, previous)
            score = sum(np.log(max(c.probability, 1e-300)) for c in grounded[0])
            if best is None or score > best[0]:
                best = (score, grounded, root)
        (clauses, phrases, scene), root = best[1], best[2]
        result = self._combine(text, parse, root, clauses, phrases, scene, start, len(reading.corrections))
        result = dataclasses.replace(
            result,
            normalized_text=reading.normalized,
            context=reading.context,
            corrections=tuple((c.typed, c.read) for c in reading.corrections),
        )
        if reading.refusal:
            result = dataclasses.replace(result, understood=False, reason=reading.refusal, cost_parameters=None)
        return result

    def _ground_tree(self, root, parse: ParseResult, world: World, holding, previous):
        previous_object = previous.object if previous is not None else None
        previous_reference = previous.reference if previous is not None else None
        held = holding if holding is not None else world.robot.holding
        clauses: list[ClauseResult] = []
        phrases: list[dict] = []
        scene_for_h = None
        for clause_node in root.children:
            scene = Scene.from_world(
                world, previous_object=previous_object, previous_reference=previous_reference, holding=held
            )
            scene_for_h = scene_for_h or scene
            if clause_node.kind == "FRAG":
                clauses.append(_not_understood_clause(clause_node))
                continue
            ctx = FeatureContext(scene, self.seeds, self.space)
            inferred = infer_clause(clause_node, ctx, self.factors, self.landmark_beam, self.keep)
            result = self._clause_result(clause_node, inferred, scene, parse)
            clauses.append(result)
            phrases.extend(result.phrases)
            # Context for the next clause: "it" is what this clause picked or moved.
            if (
                result.object is not None
                and result.command in ("pick_up", "place", "move", "keep")
                and not result.negated
            ):
                held = result.object
            previous_object = result.object or previous_object
            previous_reference = result.reference or previous_reference
        return clauses, phrases, scene_for_h

    def _clause_result(self, clause_node, root: NodeInference, scene: Scene, parse: ParseResult) -> ClauseResult:
        nodes = list(root.walk())
        negated = False
        command = None
        command_probability = 0.0
        object_name = reference = relation = direction = amount = speed = orientation = speed_zone = None
        perspective = "robot"
        distance = None
        alternatives: tuple = ()
        ambiguous = False
        object_probability = 1.0
        phrases = []
        log_probability = 0.0
        vp = root if root.node.kind == "VP" else next((n for n in nodes if n.node.kind == "VP"), None)
        object_node = None
        for n in nodes:
            g = n.candidates[n.best]
            p = float(_sigmoid(n.local_score(n.best)))
            log_probability += np.log(max(p, 1e-12))
            phrases.append(
                {
                    "kind": n.node.kind,
                    "words": " ".join(n.node.words),
                    "grounding": g.label(),
                    "probability": round(p, 4),
                }
            )
            if n.node.kind == "NEG" and isinstance(g, Negation):
                negated = g.negated
        if vp is not None:
            g = vp.candidates[vp.best]
            command = g.kind if isinstance(g, Command) else None
            command_probability = float(_sigmoid(vp.local_score(vp.best)))
            object_node = next((c for c in vp.children if c.node.kind == "NP"), None)
            for child in vp.children:
                cg = child.candidates[child.best]
                if child.node.kind == "NP" and child is not object_node:
                    if isinstance(cg, Location) and cg.relation == "there":
                        relation = "there"
                        index = scene.there_index()
                        reference = scene.names[index] if index >= 0 else None
                elif child.node.kind == "PP" and isinstance(cg, Location):
                    relation, perspective_pp = cg.relation, cg.perspective
                    reference = _landmark_name(cg.landmark, scene)
                    if perspective_pp:
                        perspective = perspective_pp
                    if speed is None and relation == "near" and command == "move" and object_node is None:
                        speed_zone = reference
                elif child.node.kind == "MOD":
                    if isinstance(cg, Direction):
                        direction = cg.direction
                        if cg.direction in ("left", "right", "forward", "back"):
                            perspective = cg.perspective
                    elif isinstance(cg, Speed):
                        speed = cg.speed
                    elif isinstance(cg, Orientation):
                        orientation = cg.orientation
                elif child.node.kind == "DIST":
                    if isinstance(cg, Distance):
                        distance = cg.metres
                    elif isinstance(cg, Amount):
                        amount = cg.amount
            if object_node is not None:
                og = object_node.candidates[object_node.best]
                object_probability = float(_sigmoid(object_node.local_score(object_node.best)))
                if isinstance(og, Location) and og.relation == "there":
                    relation = relation or "there"
                    index = scene.there_index()
                    reference = reference or (scene.names[index] if index >= 0 else None)
                elif isinstance(og, Agent):
                    pass
                else:
                    object_name = _object_name(og, scene)
                alternatives, ambiguous = _alternatives(object_node, scene)
        if speed is not None and relation == "near" and command == "move" and object_name is None:
            speed_zone = reference
        if (
            command == "move"
            and relation in ("toward", "away_from")
            and reference in ("speaker", "robot")
            and object_name is None
        ):
            direction = f"{relation}_{reference}" if reference == "speaker" else direction
        if command == "release" and object_name is None and scene.held >= 0:
            object_name = scene.names[scene.held]  # "let go": of what the gripper holds (refexp hook)
        vector = _direction_vector(direction, perspective, scene, reference)
        avoid: tuple[str, ...] = ()
        if negated:
            if command in ("place", "move") and reference is not None and reference not in ("robot", "speaker"):
                avoid = (reference,)
            elif command == "pick_up" and object_name is not None:
                avoid = (object_name,)
        text = " ".join(parse.tokens[i] for i in clause_node.all_token_indices())
        indefinite = object_node is not None and _is_indefinite(object_node)
        decisions = _decision_nodes(root, vp, object_node if indefinite else None)
        outcome_probability = float(np.prod([n.marginal[n.best] for n in decisions]))
        weakest = min(
            ((" ".join(n.node.words), float(_sigmoid(n.local_score(n.best)))) for n in nodes if n.node.words),
            key=lambda pair: pair[1],
            default=("", 1.0),
        )
        disagreement = max(
            (
                (
                    " ".join(n.node.words),
                    n.candidates[int(np.argmax(n.unary))].label(),
                    float(n.unary.max() - n.unary[n.best]),
                )
                for n in nodes
                if n.node.kind in ATTRIBUTE_KINDS and _sigmoid(n.unary.max()) >= NAMES_A_VALUE
            ),
            key=lambda triple: triple[2],
            default=("", "", 0.0),
        )
        fields = dict(
            command=command,
            negated=negated,
            object=object_name,
            reference=reference,
            relation=relation,
            direction=direction,
            amount=amount,
            speed=speed,
            orientation=orientation,
            distance_m=distance,
            relation_perspective=perspective,
            direction_vector_W=vector,
        )
        key, H = self._cost_parameters(fields, scene, avoid)
        understood = command is not None and command_probability >= MIN_PHRASE_PROBABILITY
        if command in OBJECT_COMMANDS and command != "place":
            understood = understood and object_name is not None and object_probability >= MIN_PHRASE_PROBABILITY
        if command == "place":
            understood = understood and (reference is not None or relation == "there")
        if command == "move" and object_name is None and direction is None and reference is None and speed is None:
            understood = False
        return ClauseResult(
            text=text,
            parse=clause_node.bracketed(),
            command=command,
            negated=negated,
            object=object_name,
            reference=reference,
            relation=relation,
            perspective=perspective,
            direction=direction,
            direction_vector_W=tuple(float(x) for x in vector) if vector is not None else None,
            distance_m=distance,
            amount=amount,
            speed=speed,
            speed_zone=speed_zone,
            orientation=orientation,
            avoid=avoid,
            alternatives=alternatives,
            ambiguous=ambiguous,
            probability=float(np.exp(log_probability)),
            understood=understood,
            cost_parameters=H,
            latent_key=key,
            phrases=tuple(phrases),
            outcome_probability=outcome_probability,
            weakest_phrase=weakest,
            disagreement=disagreement,
            indefinite=indefinite,
        )

    def _cost_parameters(self, fields: dict, scene: Scene, avoid) -> tuple[str, CostParameters | None]:
        if fields["command"] is None:
            return "", None
        clause = _Fields(fields)
        key = latent_module.latent_key(clause)
        known = self.latent.nearest_key(key)
        if known is None:
            return key, None
        relative = self.latent.most_probable(known)
        return known, latent_module.to_cost_parameters(relative, fields, scene, avoid=list(avoid))

    def _combine(
        self, text, parse: ParseResult, root, clauses: list[ClauseResult], phrases, scene, start, corrections: int = 0
    ) -> GroundingResult:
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
        grounded = [c for c in clauses if c.command is not None]
        weakest = min((c.weakest_phrase for c in grounded), key=lambda pair: pair[1], default=("", 1.0))
        words, reading, gap = max((c.disagreement for c in grounded), key=lambda t: t[2], default=("", "", 0.0))
        if not reason and gap > MAX_ATTRIBUTE_DISAGREEMENT:
            reason = f"'{words}' ({reading}) matches nothing in the scene"
        main_object = clauses[0] if clauses else None
        runner_up = 0.0
        if main_object is not None and main_object.object is not None and main_object.alternatives:
            best_p = max(1.0 - sum(p for _, p in main_object.alternatives), 1e-12)
            runner_up = min(main_object.alternatives[0][1] / best_p, 1.0)
        evidence = {
            "log_outcome_marginal": float(sum(np.log(max(c.outcome_probability, 1e-300)) for c in grounded))
            if grounded
            else -300.0,
            "log_min_correspondence": float(np.log(max(weakest[1], 1e-300))),
            "attribute_disagreement": float(gap),
            "known_fraction": float(known_fraction),
            "runner_up_ratio": float(runner_up),
            "corrections": float(corrections),
            "clauses_not_grounded": float(len(clauses) - len(grounded)),
        }
        if self.calibrator is not None:
            probability = float(self.calibrator.predict_proba(evidence_vector(evidence)[None, :])[0])
        else:
            probability = float(np.exp(max(evidence["log_outcome_marginal"], -300.0)))
        main = clauses[0] if clauses else None
        ambiguous = bool(main is not None and main.ambiguous and not main.indefinite and not reason)
        if not reason and not ambiguous and probability < UNDERSTOOD_PROBABILITY:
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


def _scene_words(world: World) -> list[str]:
    """The scene's object names, colours and categories (known words for the front end)."""
    return [word for o in world.objects for word in (o.name, o.color, o.category)]


class _Fields:
    """Attribute view of a dict for latent.latent_key."""

    def __init__(self, d):
        self.__dict__.update(d)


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


def _decision_nodes(
    root: NodeInference, vp: NodeInference | None, free_object: NodeInference | None = None
) -> list[NodeInference]:
    """The nodes whose groundings make the outcome: the root (a negation), the command, its
    object, places, modifiers and distances, and the landmarks of its places. For an object the
    speaker lets the robot choose (`free_object`), its description counts, not which one."""
    nodes = [root] if root is not vp else []
    if vp is not None:
        nodes.append(vp)
        for child in vp.children:
            nodes.extend(child.children if child is free_object else [child])
            if child.node.kind == "PP" and child.children:
                nodes.append(child.children[0])
    return nodes


def _is_indefinite(object_node: NodeInference) -> bool:
    """ "a red block", "any one", "one of the red blocks": the speaker lets the robot choose."""
    words = [w.lower() for w in object_node.node.words]
    if words[:1] and words[0] in INDEFINITE_WORDS:
        return True
    return any(
        isinstance(c.candidates[c.best], Location) and c.candidates[c.best].relation == "member_of"
        for c in object_node.walk()
        if c.node.kind == "PP"
    )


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


def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def _object_name(g, scene: Scene) -> str | None:
    if isinstance(g, ObjectGrounding):
        return g.name
    if isinstance(g, ObjectSet) and g.names:
        # A set as the object ("pick up the red blocks"): the member nearest the gripper.
        indices = [scene.names.index(n) for n in g.names]
        d = scene.distances_to(scene.p_WG)[indices]
        return g.names[int(np.argmin(d))]
    return None


def _landmark_name(g, scene: Scene) -> str | None:
    if isinstance(g, ObjectGrounding):
        return g.name
    if isinstance(g, Agent):
        return g.role
    if isinstance(g, ObjectSet):
        return g.names[0] if len(g.names) == 1 else ",".join(g.names)
    return None


def _alternatives(object_node: NodeInference, scene: Scene):
    """Objects the phrase may mean, under the description the best grounding read: the score of
    each object candidate with the phrase's children (its adjective, noun, "of the red blocks",
    ...) fixed at their best groundings, softmaxed. Plain max-marginals let every object pick its
    own reading of the children, so for "one of the red blocks" the blue block (read as "in front
    of the red block") outranked the other red block, and "don't pick up that one" then switched
    to the blue block (Table I trials 4, 8, 9 at 1k samples)."""
    mm = object_node.max_marginal.copy()
    for position, child in enumerate(object_node.children):
        pair = object_node.pair_scores[position]
        if pair is not None:
            mm += pair[:, child.best] + child.message[child.best] - object_node.child_terms[position]
    names, scores = [], []
    for index, g in enumerate(object_node.candidates):
        if isinstance(g, ObjectGrounding):
            names.append(g.name)
            scores.append(mm[index])
    if not names:
        return (), False
    scores = np.asarray(scores)
    p = np.exp(scores - scores.max())
    p /= p.sum()
    order = np.argsort(-p)[:4]
    best_grounding = object_node.candidates[object_node.best]
    best_name = best_grounding.name if isinstance(best_grounding, ObjectGrounding) else None
    alternatives = tuple((names[i], round(float(p[i]), 4)) for i in order if names[i] != best_name)[:3]
    ambiguous = False
    if best_name is not None and alternatives:
        best_p = float(p[names.index(best_name)])
        ambiguous = alternatives[0][1] >= AMBIGUITY_RATIO * best_p
    return alternatives, ambiguous


def _direction_vector(direction, perspective, scene: Scene, reference):
    if direction is None:
        return None
    if direction == "up":
        return np.array([0.0, 0.0, 1.0])
    if direction == "down":
        return np.array([0.0, 0.0, -1.0])
    if direction in ("toward_speaker", "away_from_speaker"):
        d = scene.p_WS - scene.p_WG
        d[2] = 0.0
        d /= np.linalg.norm(d) + 1e-9
        return d if direction == "toward_speaker" else -d
    _, R = scene.frame_of(perspective)
    local = {"left": (0.0, 1.0), "right": (0.0, -1.0), "forward": (1.0, 0.0), "back": (-1.0, 0.0)}.get(direction)
    if local is None:
        return None
    xy = R @ np.array(local)
    return np.array([xy[0], xy[1], 0.0])


WARM_UP_COMMAND = "don't pick up the second red block from your left, put the cup slowly 20 cm to the right of it"


def _warm_up_world() -> World:
    """Two red blocks and a cup on a table, for Grounder.warm_up."""
    from dgg_drake.world import RobotState, WorldObject, pose_from_xyz_rpy_deg  # noqa: PLC0415

    objects = [
        WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), pose_from_xyz_rpy_deg([0.95, 0.0, 0.36]))
    ]
    for name, category, colour, y in (
        ("block_1", "block", "red", 0.2),
        ("block_2", "block", "red", -0.2),
        ("cup", "cup", "white", 0.0),
    ):
        objects.append(
            WorldObject(name, category, colour, np.array([0.05, 0.05, 0.05]), pose_from_xyz_rpy_deg([0.75, y, 0.745]))
        )
    robot = RobotState(
        q=np.zeros(7),
        v=np.zeros(7),
        X_WG=pose_from_xyz_rpy_deg([0.5, 0.0, 1.0]),
        V_WG=np.zeros(6),
        X_WB=pose_from_xyz_rpy_deg([0.0, 0.0, 0.0]),
        holding=None,
    )
    return World(objects=tuple(objects), robot=robot, X_WS=pose_from_xyz_rpy_deg([1.6, 0.0, 1.6], [0.0, 0.0, 180.0]))


_GLOVE = None


def _shared_glove() -> GloveSimilarity:
    """One GloVe reader per process (its vectors and caches are shared by every Grounder)."""
    global _GLOVE
    if _GLOVE is None:
        _GLOVE = GloveSimilarity()
    return _GLOVE
