"""The Dynamic Grounding Graph end to end: text + World -> GroundingResult (groundings and H).

    grounder = Grounder.load()                       # the shipped default model
    result = grounder.ground("put it on the book", world)
    result.command, result.object, result.reference, result.cost_parameters

`Grounder.ground` parses the text (parsing.py), builds each clause's factor graph with the
candidates the World E offers, infers the best groundings exactly (inference.py), infers the cost
parameters H from the root grounding with the latent Gaussian-mixture model (latent.py) and packs
everything into a `GroundingResult` (grounding_result.py). Text the model cannot ground is never an
exception: the result says `understood=False` and still carries its best guesses and their
probabilities. The per-clause fields are read by clause_fields.py, the decision to act (refusal
reason, calibrated probability, ambiguity) is made in understanding.py.
"""

from __future__ import annotations

import dataclasses
import json
import time
from pathlib import Path

import numpy as np

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding import latent as latent_module
from dgg_drake.grounding import lexicon, model_io
from dgg_drake.grounding.bare_placements import release_reading
from dgg_drake.grounding.calibration import (
    CALIBRATION_JSON,
    ConfidenceCalibrator,
    read_calibration,
)
from dgg_drake.grounding.clause_fields import (
    _alternatives,
    _decision_nodes,
    _direction_vector,
    _Fields,
    _is_indefinite,
    _landmark_name,
    _object_name,
    _sigmoid,
)
from dgg_drake.grounding.contrast import contrast_of, previous_contrast
from dgg_drake.grounding.factor_model import FactorModel
from dgg_drake.grounding.features import FeatureContext, FeatureSpace, SeedSimilarities
from dgg_drake.grounding.frontend import MAX_CHARACTERS, FrontEnd, Reading
from dgg_drake.grounding.grounding_result import ClauseResult, GroundingResult, _not_understood_clause
from dgg_drake.grounding.groundings import (
    Agent,
    Amount,
    Command,
    Direction,
    Distance,
    Location,
    Negation,
    Orientation,
    Speed,
)
from dgg_drake.grounding.inference import NodeInference, infer_clause
from dgg_drake.grounding.latent import LatentParameterModel
from dgg_drake.grounding.line_moves import placement_is_line_move
from dgg_drake.grounding.parsing import Parser, ParseResult, Tagger
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.similarity import GloveSimilarity, WordSimilarity
from dgg_drake.grounding.understanding import _Understanding
from dgg_drake.output_files import write_text_atomic
from dgg_drake.world import World

__all__ = ["ClauseResult", "Grounder", "GroundingResult", "MIN_PHRASE_PROBABILITY"]

MIN_PHRASE_PROBABILITY = 0.5
"""The command and the object phrase must each correspond with at least this probability."""
VERB_SENSE_MIN_SIMILARITY = 0.45
VERB_SENSE_MARGIN = 0.03
"""An unknown verb's sense must beat the second most similar command by this much (cosine)."""
OBJECT_COMMANDS = frozenset({"pick_up", "place", "keep", "release"})
ATTRIBUTE_KINDS = frozenset({"ADJ", "NOUN"})
DESCRIPTION_KINDS = frozenset({"NOUN", "SEL"})
"""The phrases of an object's or a landmark's noun phrase that say what it is (understanding.py)."""
NAMES_A_VALUE = 0.5
"""...and only when the phrase plainly names that other value on its own (p(phi = true) of its own
best reading at least this): "small" or "surrounded" read as an adjective name no colour."""
ALL_WORDS = 10**6
"""Ask the word source for all its words (GloVe has 400,000) for the front end's spelling."""


class Grounder(_Understanding):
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

    def _read(self, text: str, scene_words, previous: GroundingResult | None = None) -> Reading:
        acted = bool(getattr(previous, "understood", False)) and not getattr(previous, "ambiguous", False)
        reading = self.front_end.read(text, scene_words, getattr(previous, "normalized_text", ""), acted)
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
        reading = self._read(text, _scene_words(world), previous)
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
        # An ambiguous line's object is one guess among objects it fitted alike (the robot asked which
        # one), not an object the conversation has settled on: the next line ("the one closer to
        # me") chooses among them by its own words, without a preference for the guess.
        settled = previous is not None and not getattr(previous, "ambiguous", False)
        previous_object = previous.object if settled else None
        previous_reference = previous.reference if settled else None
        contrast = previous_contrast(previous) if settled else ()
        held = holding if holding is not None else world.robot.holding
        clauses: list[ClauseResult] = []
        phrases: list[dict] = []
        scene_for_h = None
        for clause_node in root.children:
            scene = Scene.from_world(
                world,
                previous_object=previous_object,
                previous_reference=previous_reference,
                holding=held,
                previous_contrast=contrast,
                other_said="other" in (parse.tokens[i] for i in clause_node.all_token_indices()),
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
            if result.object is not None:
                contrast = result.contrast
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
            p = _phrase_probability(n)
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
        released = release_reading(vp, command, negated, reference, relation, scene.held >= 0)
        if released is not None:  # "drop it", "drop it there" with nothing there: let go where the hand is
            command, command_probability = "release", released
        if placement_is_line_move(command, relation, reference):
            command = "move"  # "move it 15 cm towards the plate": along the line, not set down there
        if command == "move" and relation in ("toward", "away_from") and reference in ("speaker", "robot"):
            # "move (it) closer to me": the hand (and what it holds) goes along the line to the agent.
            direction = f"{relation}_{reference}"
        if command == "release" and relation == "there":
            reference = relation = None  # "drop it there": where the hand is, not on what is near it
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
            ((" ".join(n.node.words), _phrase_probability(n)) for n in nodes if n.node.words),
            key=lambda pair: pair[1],
            default=("", 1.0),
        )
        described = [object_node] + [
            n for c in (vp.children if vp is not None else ()) if c.node.kind == "PP" for n in c.children
        ]
        weakest_description = min(
            (
                (" ".join(d.node.words), d.candidates[d.best].label(), _phrase_probability(d))
                for n in described
                if n is not None
                for d in n.children
                if d.node.kind in DESCRIPTION_KINDS and d.node.words
            ),
            key=lambda triple: triple[2],
            default=("", "", 1.0),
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
            weakest_description=weakest_description,
            indefinite=indefinite,
            contrast=contrast_of(object_node, scene) if object_name is not None else (),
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


def _phrase_probability(n: NodeInference) -> float:
    """sigmoid of the node's factor at its grounding; 1 for an AND node (it has no factor: its
    set is its two noun phrases' objects)."""
    return 1.0 if n.node.kind == "AND" else float(_sigmoid(n.local_score(n.best)))


def _scene_words(world: World) -> list[str]:
    """The scene's object names, colours and categories (known words for the front end)."""
    return [word for o in world.objects for word in (o.name, o.color, o.category)]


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
