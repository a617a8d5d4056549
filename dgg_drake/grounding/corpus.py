"""The synthetic training corpus: random table-top scenes, compositional commands, true groundings, H.

As in the paper (Sec. V-A), every sample is a natural-language command, a random environment E with
a random robot state, the true grounding of every phrase and the cost parameters H, which the data
generation program sets by hand-written rules (with random variation). Commands are built
compositionally from the frame of what is meant (command, object description, destination,
modifiers) and realised with synonyms and paraphrases; the paper's example commands are among the
forms. Every token of a generated command records the phrase kind it belongs to and its true
grounding, so the parser's tree can be labelled node by node (`label_tree`).

`CorpusGenerator(seed).samples(n)` is deterministic for a seed. Held-out synonyms
(lexicon.HELD_OUT_WORDS) and held-out sentence forms (`HELD_OUT_FORMS`) appear only when
`held_out=True`, so the held-out test is honest.

The paper's correspondence flipping (true groundings with phi = true, wrong ones with phi = false)
is `flip_correspondences`, used when the factor model's training rows are built.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.groundings import (
    Agent,
    Amount,
    Category,
    Colour,
    Command,
    Direction,
    Distance,
    Grounding,
    Location,
    Negation,
    NoGrounding,
    ObjectGrounding,
    ObjectSet,
    Orientation,
    Scene,
    Select,
    Speed,
    relation_scores,
    select_satisfaction,
)
from dgg_drake.world import RobotState, World, WorldObject, pose_from_xyz_rpy_deg

HELD_OUT_FORMS = ("particle_shift", "preverbal_adverb", "trailing_please")
"""Sentence forms only the held-out set uses: "pick the block up", "slowly move ...", "..., please"."""

OBJECT_SIZES = vocabulary.OBJECT_SIZES
TABLE_TOP_Z = 0.72
TABLE_THICKNESS = 0.05


# ------------------------------------------------------------------------------------ samples
@dataclass(frozen=True)
class ClauseTruth:
    """What one clause means (the fields the grounding result reports).

    Attributes:
        command: One of lexicon.COMMANDS.
        negated: Whether the clause is negated.
        object: Name of the object acted on (None for motions with no object).
        reference: Name of the landmark ("robot"/"speaker" for agents; None if none).
        relation: The destination relation ("on", "left_of", "there", ...) or None.
        direction, speed, orientation, amount: Modifier values or None.
        distance_m: A said distance [m] or None.
        latent_key: The root-grounding key the latent H model is indexed by.
        H_relative: The true relative cost parameters (latent.RELATIVE_FIELDS order).
    """

    command: str
    negated: bool
    object: str | None
    reference: str | None
    relation: str | None
    direction: str | None = None
    speed: str | None = None
    orientation: str | None = None
    amount: str | None = None
    distance_m: float | None = None
    latent_key: str = ""
    H_relative: tuple[float, ...] = ()


@dataclass(frozen=True)
class Sample:
    """One generated command.

    Attributes:
        text: The command as a person would type it.
        tokens, tags: Its tokens (as parsing.tokenize gives them) and their true tags.
        kinds: Per token, the phrase kind it belongs to (VP, NEG, NP, ADJ, NOUN, SEL, PP, MOD,
            DIST, or "" for fillers such as "please" and "and").
        groundings: Per token, the true grounding of its phrase (None for NP tokens and fillers).
        np_ids: Per token, the id of the innermost noun phrase it belongs to (-1: none).
        np_groundings: The true grounding of each noun phrase, by id.
        clauses: The meaning of each clause, in order.
        world: The environment.
        previous_object, previous_reference: Context from the previous command (for "that one",
            "there"), or None.
        form: The sentence form's name; synonym_held_out: whether a held-out synonym was used.
    """

    text: str
    tokens: tuple[str, ...]
    tags: tuple[str, ...]
    kinds: tuple[str, ...]
    groundings: tuple[Grounding | None, ...]
    np_ids: tuple[int, ...]
    np_groundings: tuple[Grounding, ...]
    clauses: tuple[ClauseTruth, ...]
    world: World
    previous_object: str | None = None
    previous_reference: str | None = None
    form: str = ""
    synonym_held_out: bool = False


class _Realiser:
    """Collects tokens with their tags and annotations."""

    def __init__(self):
        self.tokens: list[str] = []
        self.tags: list[str] = []
        self.kinds: list[str] = []
        self.groundings: list[Grounding | None] = []
        self.np_ids: list[int] = []
        self.np_groundings: list[Grounding] = []
        self.np_stack: list[int] = []

    def add(self, words: str, tags, kind: str, grounding: Grounding | None = None):
        words = words.split()
        if isinstance(tags, str):
            tags = tags.split()
        assert len(tags) == len(words), (words, tags)
        np_id = self.np_stack[-1] if self.np_stack else -1
        for w, t in zip(words, tags):
            self.tokens.append(w)
            self.tags.append(t)
            self.kinds.append(kind)
            self.groundings.append(grounding)
            self.np_ids.append(np_id if kind in ("NP", "ADJ", "NOUN", "SEL") else (np_id if kind == "" else -1))

    def open_np(self, grounding: Grounding) -> int:
        self.np_groundings.append(grounding)
        self.np_stack.append(len(self.np_groundings) - 1)
        return self.np_stack[-1]

    def close_np(self):
        self.np_stack.pop()

    def text(self) -> str:
        out = ""
        for w in self.tokens:
            if not out:
                out = w
            elif w in ("n't", ",", ".", "!", "?"):
                out += w
            else:
                out += " " + w
        return out


# ------------------------------------------------------------------------------------ words
_VERB_TAGS = {
    "pick up": "VB RP", "lift up": "VB RP", "put down": "VB RP", "set down": "VB RP", "let go of": "VB RP IN",
    "stop moving": "VB VB",
}
_PREP_TAGS = {
    "on top of": "IN NN IN", "close to": "JJ IN", "next to": "IN IN", "to the left of": "IN DT DIR IN",
    "left of": "DIR IN", "on the left of": "IN DT DIR IN", "to the right of": "IN DT DIR IN",
    "right of": "DIR IN", "on the right of": "IN DT DIR IN", "in front of": "IN NN IN",
    "in back of": "IN DIR IN", "in between": "IN IN", "away from": "IN IN", "far from": "IN IN",
    "closer to": "JJ IN", "over to": "IN IN",
}
_MOD_TAGS = {"more slowly": "RB RB", "upside down": "RB DIR", "a little": "DT AMT", "a bit": "DT AMT",
             "a little bit": "DT AMT AMT", "a lot": "DT AMT", "slightly": "AMT", "far": "AMT"}


def _tags_for(phrase: str, default: str) -> str:
    n = len(phrase.split())
    return " ".join([default] * n)


# ------------------------------------------------------------------------------------ generator
class CorpusGenerator:
    """Random scenes and commands.

    Args:
        seed: Random seed; the same seed gives the same samples.
        held_out: If True, generate the held-out test distribution: held-out synonyms are used in
            about half the commands and the held-out sentence forms often; else neither ever.
        max_objects: Largest number of objects on the table (besides the table itself).
    """

    def __init__(self, seed: int = 0, held_out: bool = False, max_objects: int = 16):
        if max_objects < 2:
            raise ValueError(f"max_objects must be >= 2, got {max_objects}")
        self.seed = int(seed)
        self.held_out = bool(held_out)
        self.max_objects = int(max_objects)

    def samples(self, count: int, progress: bool = False) -> list[Sample]:
        """`count` samples (deterministic for the seed); a tqdm bar if `progress`."""
        if count < 0:
            raise ValueError(f"sample count must be >= 0, got {count}")
        rng = np.random.default_rng(self.seed)
        out = []
        iterator = range(count)
        if progress:
            from tqdm import tqdm  # noqa: PLC0415 -- only for the progress bar

            iterator = tqdm(iterator, desc="corpus", unit="sample")
        for _ in iterator:
            out.append(self._one(rng))
        return out

    # -- one sample ------------------------------------------------------------------------------
    def _one(self, rng: np.random.Generator) -> Sample:
        for _attempt in range(50):
            world, scene_info = self._scene(rng)
            gen = _CommandWriter(rng, world, scene_info, self.held_out)
            sample = gen.write()
            if sample is not None:
                return sample
        raise RuntimeError("corpus generator could not write a command in 50 tries")  # internal invariant

    def _scene(self, rng: np.random.Generator):
        table_x = rng.uniform(0.65, 0.9)
        table_size = (rng.uniform(0.7, 1.0), rng.uniform(0.9, 1.4), TABLE_THICKNESS)
        table = WorldObject("table", "table", rng.choice(["brown", "white", "gray"]), np.array(table_size),
                            pose_from_xyz_rpy_deg([table_x, 0.0, TABLE_TOP_Z - TABLE_THICKNESS / 2]))
        count = int(rng.integers(2, self.max_objects + 1))
        cluttered = rng.random() < 0.45
        palette = list(rng.choice(lexicon.COLORS, size=int(rng.integers(2, 4)), replace=False))
        objects = [table]
        placed: list[tuple[float, float, float]] = []
        name_counts: dict[str, int] = {}
        for _ in range(count):
            if cluttered:
                category = "block" if rng.random() < 0.8 else str(rng.choice(list(OBJECT_SIZES)))
                colour = str(rng.choice(palette)) if rng.random() < 0.85 else str(rng.choice(lexicon.COLORS))
            else:
                category = str(rng.choice(list(OBJECT_SIZES)))
                colour = str(rng.choice(lexicon.COLORS))
            size = np.array(OBJECT_SIZES[category]) * rng.uniform(0.9, 1.1)
            radius = 0.5 * math.hypot(size[0], size[1])
            for _try in range(30):
                x = table_x + rng.uniform(-0.5, 0.5) * (table_size[0] - 0.1)
                y = rng.uniform(-0.5, 0.5) * (table_size[1] - 0.1)
                if all(math.hypot(x - px, y - py) > radius + pr + 0.01 for px, py, pr in placed):
                    break
            else:
                continue
            placed.append((x, y, radius))
            yaw = rng.uniform(-40, 40)
            name_counts[category] = name_counts.get(category, 0) + 1
            name = f"{colour}_{category}_{name_counts[category]}"
            objects.append(WorldObject(name, category, colour, size,
                                       pose_from_xyz_rpy_deg([x, y, TABLE_TOP_Z + size[2] / 2], [0, 0, yaw])))
        if rng.random() < 0.15:
            side = rng.choice([-1, 1])
            objects.append(WorldObject("person", "person", str(rng.choice(lexicon.COLORS)), np.array([0.4, 0.3, 1.7]),
                                       pose_from_xyz_rpy_deg([table_x + rng.uniform(-0.3, 0.3), side * (table_size[1] / 2 + 0.4), 0.85])))
        # Robot base near the origin, facing the table; speaker across or beside the table.
        base_yaw = rng.uniform(-15, 15)
        X_WB = pose_from_xyz_rpy_deg([rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0.0], [0, 0, base_yaw])
        angle = rng.uniform(-110, 110) * np.pi / 180
        radius = rng.uniform(0.8, 1.3)
        speaker_xy = np.array([table_x + radius * math.cos(angle), radius * math.sin(angle)])
        facing = math.degrees(math.atan2(-speaker_xy[1], table_x - speaker_xy[0]))
        X_WS = pose_from_xyz_rpy_deg([speaker_xy[0], speaker_xy[1], 1.5], [0, 0, facing])
        movable = [o for o in objects if o.category not in lexicon.FIXED_CATEGORIES]
        holding = None
        gripper = np.array([table_x + rng.uniform(-0.3, 0.2), rng.uniform(-0.4, 0.4), TABLE_TOP_Z + rng.uniform(0.1, 0.4)])
        if movable and rng.random() < 0.45:
            held_obj = movable[int(rng.integers(len(movable)))]
            holding = held_obj.name
            index = objects.index(held_obj)
            objects[index] = held_obj.with_pose(pose_from_xyz_rpy_deg(gripper - [0, 0, held_obj.size[2] / 2 + 0.02]))
        velocity = np.zeros(6)
        if rng.random() < 0.5:
            velocity[3:6] = rng.normal(0, 0.1, 3)
        robot = RobotState(q=rng.uniform(-1, 1, 7), v=rng.normal(0, 0.1, 7),
                           X_WG=pose_from_xyz_rpy_deg(gripper), V_WG=velocity, X_WB=X_WB, holding=holding)
        world = World(objects=tuple(objects), robot=robot, X_WS=X_WS)
        return world, None


# ------------------------------------------------------------------------------------ writer
@dataclass
class _Ref:
    """A way to refer to something (object, set, agent), to be realised as a noun phrase."""

    grounding: Grounding
    target: str | None  # object the phrase picks out (for "one of the X", the chosen member)


class _CommandWriter:
    """Writes one command for one scene; returns None when the scene does not suit the form drawn."""

    def __init__(self, rng, world: World, info, held_out: bool):
        self.rng = rng
        self.world = world
        self.held_out = held_out
        self.use_held_out_words = held_out and rng.random() < 0.5
        self.used_held_out_word = False
        self.previous_object = None
        self.previous_reference = None
        holding = world.robot.holding
        self.scene = Scene.from_world(world)
        self.holding = holding
        self.r = _Realiser()
        self.form_tags: list[str] = []

    # -- choices ----------------------------------------------------------------------------------
    def choose(self, options, p=None):
        return options[int(self.rng.choice(len(options), p=p))]

    def surface(self, value: str) -> str:
        """A surface form for a value: held-out synonym (held-out set only) or a training one."""
        held = lexicon.HELD_OUT_WORDS.get(value, ())
        if self.use_held_out_words and held and self.rng.random() < 0.7:
            self.used_held_out_word = True
            return self.choose(held)
        return self.choose(lexicon.TRAIN_WORDS[value])

    def held_out_form(self, name: str, probability: float = 0.4) -> bool:
        if self.held_out and self.rng.random() < probability:
            self.form_tags.append(name)
            return True
        return False

    # -- top level ---------------------------------------------------------------------------------
    def write(self) -> Sample | None:
        forms = ["pick", "bare", "place", "move_direction", "move_object", "move_to", "move_speed", "stop", "keep",
                 "release", "compound", "paper"]
        p = np.array([0.22, 0.07, 0.2, 0.08, 0.07, 0.03, 0.03, 0.04, 0.04, 0.02, 0.14, 0.06])
        form = self.choose(forms, p / p.sum())
        movable = [n for n, m in zip(self.scene.names, self.scene.movable) if m]
        if not movable:
            return None
        if self.rng.random() < 0.08:
            self.r.add("please", "UH", "")
        elif self.rng.random() < 0.05:
            self.r.add(self.choose(["could you", "can you", "would you"]), "AUX PRP", "")
        writer = getattr(self, f"_form_{form}")
        clauses = writer()
        if clauses is None:
            return None
        if self.held_out_form("trailing_please", 0.25):
            self.r.add(", please", "PUNCT UH", "")
        if self.rng.random() < 0.1:
            self.r.add(self.choose([".", "!"]), "PUNCT", "")
        return Sample(
            text=self.r.text(),
            tokens=tuple(self.r.tokens),
            tags=tuple(self.r.tags),
            kinds=tuple(self.r.kinds),
            groundings=tuple(self.r.groundings),
            np_ids=tuple(self.r.np_ids),
            np_groundings=tuple(self.r.np_groundings),
            clauses=tuple(clauses),
            world=self.world,
            previous_object=self.previous_object,
            previous_reference=self.previous_reference,
            form=form + ("+" + "+".join(self.form_tags) if self.form_tags else ""),
            synonym_held_out=self.used_held_out_word,
        )

    # -- pieces -------------------------------------------------------------------------------------
    def verb(self, command: str, particle_shift_ok: bool = True, meaning: str | None = None) -> str | None:
        """Adds a verb for `command` meaning `meaning` (default the same); returns a particle to
        add after the object (particle shift) or None."""
        phrase = self.surface(command)
        command = meaning or command
        tags = _VERB_TAGS.get(phrase, _tags_for(phrase, "VB"))
        words = phrase.split()
        if (particle_shift_ok and len(words) == 2 and tags.split()[1] == "RP"
                and self.held_out_form("particle_shift", 0.5)):
            self.r.add(words[0], "VB", "VP", Command(command))
            return words[1]
        if self.held_out_form("preverbal_adverb", 0.15):
            speed = self.choose(["slow", "fast"])
            word = self.choose(["slowly", "carefully", "gently"] if speed == "slow" else ["quickly", "rapidly"])
            self.r.add(word, "RB", "MOD", Speed(speed))
            self.pending_speed = speed
        self.r.add(phrase, tags, "VP", Command(command))
        return None

    def particle(self, word: str | None, command: str):
        if word:
            self.r.add(word, "RP", "VP", Command(command))

    def negation(self):
        phrase = self.choose(["do n't", "do not", "never", "please do n't", "don't"], p=[0.45, 0.25, 0.15, 0.05, 0.1])
        if phrase == "please do n't":
            self.r.add("please", "UH", "")
            phrase = "do n't"
        if phrase == "don't":
            phrase = "do n't"
        self.r.add(phrase, "AUX NEG" if phrase != "never" else "NEG", "NEG", Negation(True))

    def speed_mod(self):
        speed = self.choose(["slow", "fast"])
        phrase = self.surface(speed)
        self.r.add(phrase, _MOD_TAGS.get(phrase, _tags_for(phrase, "RB")), "MOD", Speed(speed))
        return speed

    # -- referring expressions ----------------------------------------------------------------------
    def describe(self, target: int, allow_pronoun=True, allow_relation=True, landmark_mode=False,
                 allow_set=True) -> _Ref | None:
        """Writes a noun phrase that picks out object `target` (index) in the scene; None if the
        chosen strategy does not single it out."""
        s = self.scene
        name = s.names[target]
        if allow_pronoun and target == s.held and self.rng.random() < 0.7:
            self._np_word("it", "PRP", ObjectGrounding(name))
            return _Ref(ObjectGrounding(name), name)
        strategies = ["category", "colour_category", "colour_one", "select", "relation", "set_member", "that"]
        p = np.array([0.12, 0.27, 0.07, 0.20, 0.14, 0.12, 0.08])
        if landmark_mode:
            p = np.array([0.35, 0.45, 0.05, 0.1, 0.0, 0.0, 0.05])
        if not allow_relation:
            p[4] = 0
        if not allow_set:
            p[5] = 0
        if not allow_pronoun:
            p[6] = 0
        strategy = self.choose(strategies, p / p.sum())
        category = s.categories[target]
        colour = s.colors[target]
        if strategy == "that":
            approach = s.gripper_approach()
            if not s.movable[target] or int(np.argmax(approach)) != target or approach[target] < 0.2:
                if self.previous_object is None and self.rng.random() < 0.7 and s.movable[target]:
                    self.previous_object = name  # context: the previous command was about it
                    s.previous = target
                else:
                    return None
            self.r.open_np(ObjectGrounding(name))
            if self.rng.random() < 0.6:
                self.r.add("that", "DT", "NP")
                self.r.add("one", "NN", "NOUN", Category("generic"))
            else:
                self.r.add(self.choose(["that", "this"]), "DT", "NP")
                self.r.add("one", "NN", "NOUN", Category("generic"))
            self.r.close_np()
            return _Ref(ObjectGrounding(name), name)
        if strategy == "set_member":
            return self._set_member(target)
        use_colour = strategy in ("colour_category", "colour_one") or (strategy in ("select", "relation") and self.rng.random() < 0.7)
        use_category = strategy != "colour_one" and (strategy != "select" or self.rng.random() < 0.85)
        if category in lexicon.FIXED_CATEGORIES:
            use_colour = False
            use_category = True
        comparison_matrix = s.comparison_sets(use_colour, use_category)
        comparison = comparison_matrix[target]
        members = np.flatnonzero(comparison)
        select = relation = None
        if strategy == "select":
            select = self._choose_select(target, comparison_matrix)
            if select is None:
                return None
        elif strategy == "relation":
            relation = self._choose_relation(target, comparison)
            if relation is None:
                return None
        elif len(members) != 1:
            return None  # the plain description would be ambiguous
        # Realise: determiner, [selector], [colour], noun, [post selector / relation]
        ground = ObjectGrounding(name)
        self.r.open_np(ground)
        determiner = self.choose(["the", "the", "the", "a"]) if select is None else "the"
        if select is not None and select.kind == "only":
            determiner = "the"
        self.r.add(determiner, "DT", "NP")
        post_select = None
        if select is not None:
            post_select = self._realise_select_pre(select)
        if use_colour:
            self.r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
        if use_category:
            noun = self.surface("block" if category == "cube" and self.rng.random() < 0.3 else category)
            cat_value = "block" if noun in lexicon.TRAIN_WORDS["block"] + lexicon.HELD_OUT_WORDS.get("block", ()) else category
            self.r.add(noun, _tags_for(noun, "NN"), "NOUN", Category(cat_value))
        else:
            noun = self.choose(["one", "object", "thing"])
            self.r.add(noun, "NN", "NOUN", Category("generic"))
        if post_select is not None:
            post_select()
        if relation is not None:
            rel, landmark_index, perspective = relation
            self._realise_pp(rel, landmark_index, perspective)
        self.r.close_np()
        return _Ref(ground, name)

    def _np_word(self, word, tag, grounding):
        self.r.open_np(grounding)
        self.r.add(word, tag, "NP")
        self.r.close_np()

    def _set_member(self, target: int) -> _Ref | None:
        """"one of the blue objects": the truth is the member nearest the gripper (paper Table III)."""
        s = self.scene
        colour, category = s.colors[target], s.categories[target]
        base = "block" if category == "cube" else ("cup" if category == "mug" else category)
        mode = self.choose(["colour", "category", "both"])
        def fits(i):
            if mode == "colour":
                return s.colors[i] == colour
            if mode == "category":
                return _base(s.categories[i]) == base
            return s.colors[i] == colour and _base(s.categories[i]) == base

        members = [i for i in range(s.count) if s.movable[i] and i != s.held and fits(i)]
        if len(members) < 2 or target not in members:
            return None
        # The phrase means the member nearest the gripper, whichever member the form drew: the
        # sample's truth becomes that member (rejecting the draw instead left only ~7 "one of"
        # commands in 1,000 samples, too few to learn the member_of factor from).
        d = s.distances_to(s.p_WG)
        target = members[int(np.argmin(d[members]))]
        # The set must be one of the candidate sets (groups by colour / category / both).
        names = tuple(s.names[i] for i in sorted(members))
        set_ground = ObjectSet(names)
        member_ground = ObjectGrounding(s.names[target])
        self.r.open_np(member_ground)
        word = "one" if self.rng.random() < 0.85 else "any"
        self.r.add(word, "CD" if word == "one" else "DT", "NP")
        self.r.add("of", "IN", "PP", Location("member_of", set_ground))
        self.r.open_np(set_ground)
        if len(members) == 2 and self.rng.random() < 0.5:
            self.r.add("the two", "DT CD", "NP")
        else:
            self.r.add("the", "DT", "NP")
        if mode in ("colour", "both"):
            self.r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
        if mode == "colour":
            noun = self.choose(["objects", "ones", "things", "items"])
            self.r.add(noun, "NNS", "NOUN", Category("generic"))
        else:
            noun = self.surface(base) + "s"
            noun = noun.replace("boxs", "boxes").replace("glasss", "glasses").replace("dishs", "dishes").replace("soda cans", "cans")
            self.r.add(noun, _tags_for(noun, "NNS"), "NOUN", Category(base))
        self.r.close_np()
        self.r.close_np()
        return _Ref(member_ground, s.names[target])

    def _choose_select(self, target, comparison_matrix) -> Select | None:
        s = self.scene
        comparison = comparison_matrix[target]
        members = np.flatnonzero(comparison)
        options = []
        if len(members) == 1:
            options.append(Select("only"))
        for p in ("robot", "speaker"):
            for side in ("left", "right", "front", "back"):
                for n in (1, 2, 3):
                    options.append(Select("rank", n, side, p))
        for a in ("robot", "speaker"):
            options += [Select("nearest", anchor=a), Select("farthest", anchor=a)]
        if len(members) >= 3:
            options.append(Select("middle"))
        order = self.rng.permutation(len(options))
        for index in order[:14]:
            select = options[int(index)]
            satisfied, _ = select_satisfaction(s, select, comparison_matrix)
            if not satisfied[target]:
                continue
            if select.kind in ("rank", "nearest", "farthest", "middle") and len(members) < 2:
                continue
            if select.kind == "rank" and not self._rank_margin_ok(select, target, comparison):
                continue
            if select.kind in ("nearest", "farthest") and not self._distance_margin_ok(select, target, comparison):
                continue
            return select
        return None

    def _rank_margin_ok(self, select, target, comparison) -> bool:
        s = self.scene
        local = s.horizontal_in(select.perspective)
        axis = {"left": local[:, 1], "right": -local[:, 1], "front": -local[:, 0], "back": local[:, 0]}[select.side]
        members = np.flatnonzero(comparison)
        values = np.sort(axis[members])
        return bool(np.all(np.diff(values) > 0.03))

    def _distance_margin_ok(self, select, target, comparison) -> bool:
        s = self.scene
        d = s.distances_to(s.agent_position(select.anchor))
        members = np.flatnonzero(comparison)
        others = [m for m in members if m != target]
        if not others:
            return True
        if select.kind == "nearest":
            return d[target] + 0.05 < d[others].min()
        return d[target] - 0.05 > d[others].max()

    def _realise_select_pre(self, select: Select):
        """Writes the selector words before the noun; returns a function writing any after it."""
        r = self.r
        persp_word = {"robot": "your", "speaker": "my"}
        if select.kind == "only":
            r.add("only", "JJS", "SEL", select)
            return None
        if select.kind == "middle":
            if self.rng.random() < 0.7:
                r.add("middle", "JJS", "SEL", select)
                return None
            return lambda: r.add("in the middle", "IN DT JJS", "SEL", select)
        if select.kind in ("nearest", "farthest"):
            word = self.choose(["nearest", "closest"] if select.kind == "nearest" else ["farthest", "furthest"])
            anchor_word = "you" if select.anchor == "robot" else "me"
            if self.rng.random() < 0.5:
                def post():
                    r.add(f"{word} to", "JJS IN", "SEL", select)
                    self._np_word(anchor_word, "PRP", Agent(select.anchor))
                return post
            r.add(word, "JJS", "SEL", select)
            return lambda: (r.add("to", "IN", "SEL", select), self._np_word(anchor_word, "PRP", Agent(select.anchor)))
        # rank
        side, n, p = select.side, select.n, select.perspective
        explicit = p == "speaker" or self.rng.random() < 0.6
        if n == 1 and side in ("left", "right") and self.rng.random() < 0.5:
            if p == "robot" and not explicit:
                r.add(f"{side}most", "JJS", "SEL", select)
                return None
            if p == "robot" and self.rng.random() < 0.5:
                r.add(f"{side}most", "JJS", "SEL", select)
                return None
            # "the block on your left" / "the block on my right"
            return lambda: r.add(f"on {persp_word[p]} {side}", "IN PRPS DIR", "SEL", select)
        if n == 1 and side in ("front", "back") and self.rng.random() < 0.3 and p == "robot":
            r.add(f"{side}most", "JJS", "SEL", select)
            return None
        ordinal = {1: "first", 2: "second", 3: "third"}[n]
        r.add(ordinal, "ORD", "SEL", select)
        owner = persp_word[p] if explicit else "the"
        owner_tag = "PRPS" if explicit else "DT"
        side_word = side
        return lambda: r.add(f"from {owner} {side_word}", f"IN {owner_tag} DIR", "SEL", select)

    def _choose_relation(self, target, comparison):
        """A (relation, landmark index or ObjectSet or Agent, perspective) that singles out target."""
        s = self.scene
        members = np.flatnonzero(comparison)
        relations = ["near", "next_to", "left_of", "right_of", "in_front_of", "behind", "on", "between", "in_front_of_agent"]
        rel = self.choose(relations)
        candidates = []
        if rel == "between":
            # two objects of one colour group with target between them
            for colour in set(s.colors):
                group = [i for i in range(s.count) if s.colors[i] == colour and s.movable[i] and i != target and i != s.held]
                if len(group) == 2:
                    candidates.append(("between", ObjectSet(tuple(s.names[i] for i in group)), ""))
        elif rel == "in_front_of_agent":
            candidates.append(("in_front_of", Agent("robot"), ""))
            candidates.append(("in_front_of", Agent("speaker"), ""))
        else:
            others = [j for j in range(s.count) if j != target and j != s.held]
            self.rng.shuffle(others)
            for j in others[:6]:
                if rel in ("left_of", "right_of", "in_front_of", "behind"):
                    candidates.append((rel, ObjectGrounding(s.names[j]), self.choose(["robot", "robot", "speaker"])))
                else:
                    candidates.append((rel, ObjectGrounding(s.names[j]), ""))
        for rel_name, landmark, persp in candidates:
            scores = relation_scores(s, rel_name, landmark, persp or "robot")
            if isinstance(landmark, ObjectGrounding) and not self._landmark_describable(s.index(landmark.name)):
                continue
            values = scores[members]
            best = members[int(np.argmax(values))]
            if best != target or scores[target] < 0.3:
                continue
            rest = np.sort(values)[:-1]
            if rest.size and rest[-1] > scores[target] - 0.15:
                continue
            return rel_name, landmark, persp
        return None

    def _landmark_describable(self, j: int) -> bool:
        s = self.scene
        for by_colour in (False, True):
            if s.comparison_sets(by_colour, True)[j].sum() == 1:
                return True
        return False

    def _realise_pp(self, relation: str, landmark: Grounding, perspective: str):
        """Writes "next to the cup", "to my left of the box", "between the two blue ones"."""
        s = self.scene
        location = Location(relation, landmark, perspective)
        phrase = self.surface(relation)
        tags = _PREP_TAGS.get(phrase, _tags_for(phrase, "IN"))
        if relation in ("left_of", "right_of", "in_front_of", "behind") and perspective == "speaker" and isinstance(landmark, ObjectGrounding):
            side = {"left_of": "left", "right_of": "right"}.get(relation)
            if side:
                phrase, tags = f"to my {side} of", "IN PRPS DIR IN"
            else:
                phrase, tags = (("in front of", "IN NN IN") if relation == "in_front_of" else ("behind", "IN"))
        if relation == "in_front_of" and isinstance(landmark, Agent) and self.rng.random() < 0.4:
            self.r.add("just", "RB", "PP", location)
        self.r.add(phrase, tags, "PP", location)
        if isinstance(landmark, Agent):
            self._np_word("you" if landmark.role == "robot" else "me", "PRP", landmark)
        elif isinstance(landmark, ObjectSet):
            self.r.open_np(landmark)
            colour = s.colors[s.index(landmark.names[0])]
            self.r.add("the two", "DT CD", "NP")
            self.r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
            noun = self.choose(["ones", "blocks", "objects"]) if all(_base(s.categories[s.index(n)]) == "block" for n in landmark.names) else self.choose(["ones", "objects"])
            self.r.add(noun, "NNS", "NOUN", Category("block" if noun == "blocks" else "generic"))
            self.r.close_np()
        else:
            self.describe(s.index(landmark.name), allow_pronoun=False, allow_relation=False, landmark_mode=True,
                          allow_set=False) or self._force_landmark(s.index(landmark.name))

    def _force_landmark(self, j: int):
        """Describes a landmark by colour + category (or category) when the random strategy failed."""
        s = self.scene
        g = ObjectGrounding(s.names[j])
        self.r.open_np(g)
        self.r.add("the", "DT", "NP")
        unique_by_category = s.comparison_sets(False, True)[j].sum() == 1
        if not unique_by_category or self.rng.random() < 0.3:
            if s.categories[j] not in lexicon.FIXED_CATEGORIES:
                self.r.add(self.surface(s.colors[j]), "JJ", "ADJ", Colour(s.colors[j]))
        noun = self.surface(s.categories[j])
        self.r.add(noun, _tags_for(noun, "NN"), "NOUN", Category(s.categories[j]))
        self.r.close_np()
        return _Ref(g, s.names[j])

    def landmark_ref(self, exclude: set[int], support_only=False) -> tuple[int, _Ref] | None:
        s = self.scene
        options = [j for j in range(s.count) if j not in exclude and j != s.held and s.categories[j] != "person"
                   and self._landmark_describable(j)]
        if support_only:
            options = [j for j in options if s.categories[j] in lexicon.SUPPORT_CATEGORIES]
        if not options:
            return None
        # The table is a frequent destination.
        weights = np.array([3.0 if s.categories[j] == "table" else 1.0 for j in options])
        j = options[int(self.rng.choice(len(options), p=weights / weights.sum()))]
        return j, None

    # -- forms ------------------------------------------------------------------------------------------
    def _truth(self, command, negated, obj=None, reference=None, relation=None, **kw) -> ClauseTruth:
        from dgg_drake.grounding import latent  # noqa: PLC0415 -- latent imports corpus types lazily

        truth = ClauseTruth(command, negated, obj, reference, relation, **kw)
        key = latent.latent_key(truth)
        H = latent.sample_relative(truth, self.rng)
        return ClauseTruth(command, negated, obj, reference, relation, latent_key=key, H_relative=tuple(H), **kw)

    def _object_target(self, allow_held=True) -> int | None:
        s = self.scene
        options = [i for i in range(s.count) if s.movable[i] and (allow_held or i != s.held)]
        if not options:
            return None
        return options[int(self.rng.integers(len(options)))]

    def _form_pick(self, negated=None):
        s = self.scene
        target = self._object_target(allow_held=False)
        if target is None:
            return None
        if negated is None:
            negated = self.rng.random() < 0.15
        if negated:
            self.negation()
        self.pending_speed = None
        particle = self.verb("pick_up")
        ref = self.describe(target, allow_pronoun=negated)
        if ref is None:
            return None
        self.particle(particle, "pick_up")
        speed = self.pending_speed
        if speed is None and self.rng.random() < 0.12:
            speed = self.speed_mod()
        return [self._truth("pick_up", negated, ref.target, speed=speed)]

    def _form_bare(self):
        target = self._object_target(allow_held=False)
        if target is None:
            return None
        ref = self.describe(target, allow_pronoun=False, allow_set=True)
        if ref is None:
            return None
        return [self._truth("pick_up", False, ref.target)]

    def _destination(self, object_index: int | None, negated: bool, allow_distance=True):
        """Writes a destination ("on the table", "20 cm to the left of the cup", "there")."""
        s = self.scene
        if negated and self.rng.random() < 0.35 or (not negated and self.rng.random() < 0.03):
            there = self.choose(["there", "here"]) if not negated else "there"
            ref_index = s.there_index()
            if negated and ref_index < 0:
                return None
            self._np_word(there, "LOC", Location("there"))
            reference = s.names[ref_index] if ref_index >= 0 else None
            return dict(reference=reference, relation="there")
        exclude = {object_index} if object_index is not None else set()
        relation = self.choose(["on", "on", "on", "in", "near", "next_to", "left_of", "right_of", "in_front_of", "behind",
                                "away_from", "above"])
        pick = self.landmark_ref(exclude, support_only=relation in ("on", "in"))
        if pick is None:
            return None
        j = pick[0]
        if relation == "in" and s.categories[j] not in ("bowl", "box", "cup", "mug"):
            relation = "on"
        distance = amount = None
        if allow_distance and relation in ("left_of", "right_of", "in_front_of", "behind", "away_from", "near") and self.rng.random() < 0.45:
            if self.rng.random() < 0.7:
                distance = self._distance_words()
            else:
                amount = self.choose(["little", "lot"])
                phrase = self.surface(amount)
                self.r.add(phrase, _MOD_TAGS.get(phrase, _tags_for(phrase, "AMT")), "DIST", Amount(amount))
        perspective = ""
        if relation in ("left_of", "right_of", "in_front_of", "behind"):
            perspective = self.choose(["robot", "robot", "speaker"]) if relation in ("left_of", "right_of") else "robot"
        self._realise_pp(relation, ObjectGrounding(s.names[j]), perspective)
        return dict(reference=s.names[j], relation=relation, distance_m=distance, amount=amount)

    def _distance_words(self) -> float:
        value, unit = self.choose([(5, "cm"), (10, "cm"), (20, "cm"), (15, "centimeters"), (30, "cm"), (10, "inches"),
                                   (5, "inches"), (0.5, "metre"), (1, "foot"), (0.2, "meters"), (50, "mm")])
        metres = value * lexicon.UNIT_METRES[unit]
        if value == 0.5 and self.rng.random() < 0.6:
            self.r.add(f"half a {unit}", "CD DT UNIT", "DIST", Distance(metres))
        else:
            number = str(int(value)) if float(value).is_integer() else str(value)
            if self.rng.random() < 0.2 and value in (5, 10):
                number = {5: "five", 10: "ten"}[int(value)]
            self.r.add(f"{number} {unit}", "CD UNIT", "DIST", Distance(metres))
        return metres

    def _form_place(self, negated=None, command="place", object_index=None, first_clause=True):
        s = self.scene
        if negated is None:
            negated = self.rng.random() < 0.28
        if object_index is None:
            object_index = s.held if s.held >= 0 and self.rng.random() < 0.8 else self._object_target()
        if object_index is None or object_index < 0:
            return None
        if negated:
            self.negation()
        self.pending_speed = None
        # "move the can on the table" is a place of the can (the same task as "put"): the command
        # grounding is the task, whichever verb says it.
        particle = self.verb(command, particle_shift_ok=True, meaning="place")
        command = "place"
        if object_index == s.held and self.rng.random() < 0.75:
            self._np_word("it", "PRP", ObjectGrounding(s.names[object_index]))
            ref_target = s.names[object_index]
        else:
            ref = self.describe(object_index, allow_pronoun=False, allow_relation=False, allow_set=False)
            if ref is None:
                return None
            ref_target = ref.target
        self.particle(particle, command)
        dest = self._destination(object_index, negated)
        if dest is None:
            return None
        speed = self.pending_speed
        if speed is None and self.rng.random() < 0.12:
            speed = self.speed_mod()
        return [self._truth(command, negated, ref_target, speed=speed, **dest)]

    def _form_move_direction(self):
        s = self.scene
        direction = self.choose(["left", "right", "forward", "back", "up", "down"])
        perspective = self.choose(["robot", "robot", "speaker"]) if direction in ("left", "right") else "robot"
        self.pending_speed = None
        self.verb("move", particle_shift_ok=False)
        obj = None
        if s.held >= 0 and self.rng.random() < 0.3:
            self._np_word("it", "PRP", ObjectGrounding(s.names[s.held]))
            obj = s.names[s.held]
        distance = amount = None
        r = self.rng.random()
        if r < 0.3:
            distance = self._distance_words()
        elif r < 0.55:
            amount = self.choose(["little", "lot"])
            phrase = self.surface(amount)
            self.r.add(phrase, _MOD_TAGS.get(phrase, _tags_for(phrase, "AMT")), "DIST", Amount(amount))
        g = Direction(direction, perspective)
        if direction in ("left", "right"):
            if perspective == "speaker":
                self.r.add(f"to my {direction}", "IN PRPS DIR", "MOD", g)
            elif self.rng.random() < 0.35:
                self.r.add(f"to your {direction}", "IN PRPS DIR", "MOD", g)
            elif self.rng.random() < 0.5:
                self.r.add(f"to the {direction}", "IN DT DIR", "MOD", g)
            else:
                self.r.add(direction, "DIR", "MOD", g)
        else:
            word = {"forward": self.choose(["forward", "forwards", "ahead"]), "back": self.choose(["back", "backward", "backwards"]),
                    "up": self.choose(["up", "upward", "higher"]), "down": self.choose(["down", "downward", "lower"])}[direction]
            self.r.add(word, "DIR", "MOD", g)
        speed = self.pending_speed
        if speed is None and self.rng.random() < 0.15:
            speed = self.speed_mod()
        return [self._truth("move", False, obj, direction=_direction_name(direction, perspective), amount=amount,
                            distance_m=distance, speed=speed)]

    def _form_move_object(self):
        return self._form_place(negated=False, command="move")

    def _form_move_to(self):
        s = self.scene
        self.verb("move", particle_shift_ok=False)
        if self.rng.random() < 0.5:
            pick = self.landmark_ref(set())
            if pick is None:
                return None
            j = pick[0]
            self._realise_pp("at", ObjectGrounding(s.names[j]), "")
            return [self._truth("move", False, None, s.names[j], "at")]
        relation = self.choose(["toward", "away_from"])
        agent = self.choose(["speaker", "robot"]) if relation == "away_from" else "speaker"
        phrase = self.surface(relation)
        location = Location(relation, Agent(agent))
        self.r.add(phrase, _PREP_TAGS.get(phrase, _tags_for(phrase, "IN")), "PP", location)
        self._np_word("me" if agent == "speaker" else "you", "PRP", Agent(agent))
        return [self._truth("move", False, None, agent, relation)]

    def _form_move_speed(self):
        self.verb("move", particle_shift_ok=False)
        speed = self.speed_mod()
        s = self.scene
        relation = reference = None
        if self.rng.random() < 0.3:
            persons = [i for i in range(s.count) if s.categories[i] == "person"]
            if persons:
                self.r.add("when you get", "WRB PRP VB", "")
                phrase = self.choose(["close to", "near"])
                location = Location("near", ObjectGrounding(s.names[persons[0]]))
                self.r.add(phrase, _PREP_TAGS.get(phrase, "IN"), "PP", location)
                self.r.open_np(ObjectGrounding(s.names[persons[0]]))
                self.r.add(self.choose(["a", "the"]), "DT", "NP")
                noun = self.surface("person")
                self.r.add(noun, "NN", "NOUN", Category("person"))
                self.r.close_np()
                relation, reference = "near", s.names[persons[0]]
        return [self._truth("move", False, None, reference, relation, speed=speed)]

    def _form_stop(self):
        phrase = self.surface("stop")
        self.r.add(phrase, _VERB_TAGS.get(phrase, _tags_for(phrase, "VB")), "VP", Command("stop"))
        return [self._truth("stop", False, None)]

    def _form_keep(self, object_index=None):
        s = self.scene
        if object_index is None:
            object_index = s.held if s.held >= 0 else self._object_target()
        if object_index is None:
            return None
        self.verb("keep", particle_shift_ok=False)
        if object_index == s.held or object_index is None:
            self._np_word("it", "PRP", ObjectGrounding(s.names[object_index]))
        else:
            ref = self.describe(object_index, allow_relation=False, allow_set=False, allow_pronoun=False)
            if ref is None:
                return None
        orientation = self.choose(["upright", "upright", "sideways", "upside_down"])
        phrase = self.surface(orientation)
        self.r.add(phrase, _MOD_TAGS.get(phrase, _tags_for(phrase, "JJ" if orientation != "sideways" else "RB")),
                   "MOD", Orientation(orientation))
        return [self._truth("keep", False, s.names[object_index], orientation=orientation)]

    def _form_release(self):
        s = self.scene
        if s.held < 0:
            return None
        self.verb("release", particle_shift_ok=False)
        self._np_word("it", "PRP", ObjectGrounding(s.names[s.held]))
        return [self._truth("release", False, s.names[s.held])]

    def _form_compound(self):
        s = self.scene
        kind = self.choose(["pick_place", "move_neg", "place_keep", "keep_speed", "pick_place_distance"])
        if kind in ("pick_place", "pick_place_distance"):
            target = self._object_target(allow_held=False)
            if target is None:
                return None
            self.pending_speed = None
            particle = self.verb("pick_up")
            ref = self.describe(target, allow_pronoun=False, allow_set=True)
            if ref is None:
                return None
            self.particle(particle, "pick_up")
            first = self._truth("pick_up", False, ref.target)
            self._add_join()
            # The robot holds the picked object in the second clause ("put it on the plate").
            picked = s.index(ref.target)
            self._set_held(picked)
            second = self._form_place(negated=False, object_index=picked, first_clause=False)
            if second is None:
                return None
            return [first] + second
        if kind == "move_neg":
            return self._form_compound_move_neg()
        if kind == "place_keep":
            object_index = s.held if s.held >= 0 else self._object_target()
            if object_index is None:
                return None
            first = self._form_place(negated=False, object_index=object_index)
            if first is None:
                return None
            self._add_join()
            self._set_held(object_index, first[0].reference)
            second = self._form_keep(object_index=object_index)
            if second is None:
                return None
            return first + second
        # keep_speed
        first = self._form_keep()
        if first is None:
            return None
        self._add_join()
        second = self._form_move_speed()
        return first + second

    def _add_join(self):
        phrase = self.choose(["and", "and then", ", then", "and", ", and"])
        tags = {"and": "CC", "and then": "CC CC", ", then": "PUNCT CC", ", and": "PUNCT CC"}[phrase]
        self.r.add(phrase, tags, "")

    def _set_held(self, index: int, reference: str | None = None):
        """For later clauses: the object of the earlier clause is the one in the gripper ("it"),
        and its landmark is what "there" refers to."""
        s = self.scene
        new = Scene.from_world(self.world, holding=s.names[index])
        new.previous = s.previous
        new.previous_reference = s.names.index(reference) if reference in s.names else s.previous_reference
        self.scene = new

    def _form_paper(self):
        """The paper's own examples, with the scene's objects."""
        s = self.scene
        options = ["pick_one_of", "put_cup_table", "dont_put_there", "dont_pick_that", "dont_put_on", "move_dir",
                   "move_little_left", "put_keep_upright", "move_on_but", "pick_near_you", "move_to_box", "stop"]
        choice = self.choose(options)
        if choice == "pick_one_of":
            for target in self.rng.permutation(s.count):
                if s.movable[target] and target != s.held:
                    self.verb("pick_up", particle_shift_ok=False)
                    ref = self._set_member(int(target))
                    if ref is not None:
                        return [self._truth("pick_up", False, ref.target)]
                    return None
            return None
        if choice in ("put_cup_table", "dont_put_on", "move_on_but"):
            if choice == "move_on_but":
                return self._form_compound_move_neg()
            return self._form_place(negated=choice == "dont_put_on")
        if choice == "dont_put_there":
            if s.held < 0:
                return None
            self.negation()
            self.r.add(self.choose(["put", "place"]), "VB", "VP", Command("place"))
            self._np_word("it", "PRP", ObjectGrounding(s.names[s.held]))
            ref_index = s.there_index()
            if ref_index < 0:
                return None
            self._np_word("there", "LOC", Location("there"))
            return [self._truth("place", True, s.names[s.held], s.names[ref_index], "there")]
        if choice == "dont_pick_that":
            approach = s.gripper_approach()
            target = int(np.argmax(approach)) if approach.size else -1
            if target < 0 or approach[target] < 0.2:
                return None
            self.negation()
            self.r.add("pick up", "VB RP", "VP", Command("pick_up"))
            self.r.open_np(ObjectGrounding(s.names[target]))
            self.r.add("that", "DT", "NP")
            self.r.add("one", "NN", "NOUN", Category("generic"))
            self.r.close_np()
            return [self._truth("pick_up", True, s.names[target])]
        if choice in ("move_dir", "move_little_left"):
            return self._form_move_direction()
        if choice == "put_keep_upright":
            return self._form_compound()
        if choice == "pick_near_you":
            target = self._object_target(allow_held=False)
            if target is None:
                return None
            self.verb("pick_up", particle_shift_ok=False)
            ref = self.describe(target, allow_pronoun=False)
            if ref is None:
                return None
            return [self._truth("pick_up", False, ref.target)]
        if choice == "move_to_box":
            return self._form_move_to()
        return self._form_stop()

    def _form_compound_move_neg(self):
        s = self.scene
        object_index = s.held if s.held >= 0 else self._object_target()
        if object_index is None:
            return None
        first = self._form_place(negated=False, command="move", object_index=object_index)
        if first is None:
            return None
        self.r.add(", but", "PUNCT CC", "")
        self._set_held(object_index, first[0].reference)
        second = self._form_place(negated=True, object_index=object_index, first_clause=False)
        if second is None:
            return None
        return first + second


def _base(category: str) -> str:
    return "block" if category == "cube" else ("cup" if category == "mug" else category)


def _direction_name(direction: str, perspective: str) -> str:
    """Direction field of a clause: "left" (robot frame) or "left@speaker" (speaker frame)."""
    if direction in ("up", "down") or perspective == "robot":
        return direction
    return f"{direction}@speaker"


# ------------------------------------------------------------------------------------ labelling
def label_tree(sample: Sample, parse) -> list[list[tuple]] | None:
    """True grounding of every node of `parse` (a parsing.ParseResult of sample.tokens/tags).

    Returns, per clause, a list of (node, grounding) in tree order, or None if the parse does not
    fit the sample's annotation (e.g. a different number of clauses), so the sample is skipped.
    """
    if len(parse.clauses) != len(sample.clauses):
        return None
    out = []
    for clause in parse.clauses:
        labelled = []
        for node in clause.walk():
            g = _node_truth(sample, node)
            if g is None:
                return None
            labelled.append((node, g))
        out.append(labelled)
    return out


def _node_truth(sample: Sample, node) -> Grounding | None:
    kind = node.kind
    if kind == "NP":
        indices = list(node.token_indices) + [i for c in node.children if c.kind in ("ADJ", "NOUN", "SEL") for i in c.token_indices if sample.kinds[i] != "SEL" or True]
        ids = {sample.np_ids[i] for i in indices if sample.np_ids[i] >= 0 and sample.kinds[i] in ("NP", "ADJ", "NOUN", "SEL")}
        own_ids = {sample.np_ids[i] for i in node.token_indices if sample.np_ids[i] >= 0}
        ids = own_ids or ids
        if len(ids) != 1:
            return None
        return sample.np_groundings[ids.pop()]
    if kind == "VP" and not node.token_indices:
        return Command("pick_up")
    if kind in ("FRAG", "S"):
        return None
    if not node.token_indices:
        return None
    values = {sample.groundings[i] for i in node.token_indices if sample.kinds[i] == kind}
    kinds = {sample.kinds[i] for i in node.token_indices}
    if kind == "ADJ" and kinds <= {"ADJ", ""} and not values:
        return Colour(None)
    if kind == "MOD" and not values:
        return NoGrounding()
    if len(values) != 1:
        return None
    return values.pop()


# ------------------------------------------------------------------------------------ flipping
def flip_correspondences(true_grounding: Grounding, candidates: list, rng: np.random.Generator,
                         count: int, hard: list | None = None) -> list[int]:
    """Indices of wrong candidates to pair with phi = false (the paper's correspondence flipping).

    Args:
        true_grounding: The node's true grounding (phi = true).
        candidates: All candidate groundings of the node.
        rng: Random generator.
        count: How many wrong ones to draw (fewer if there are fewer).
        hard: Indices of near-miss candidates to prefer (half of `count` come from them).
    Returns:
        Distinct candidate indices whose grounding differs from the true one.
    """
    wrong = [i for i, c in enumerate(candidates) if c != true_grounding]
    if not wrong:
        return []
    chosen: list[int] = []
    if hard:
        hard = [i for i in hard if i in set(wrong)]
        take = min(len(hard), (count + 1) // 2)
        if take:
            chosen += list(rng.choice(hard, size=take, replace=False))
    rest = [i for i in wrong if i not in set(chosen)]
    take = min(len(rest), count - len(chosen))
    if take > 0:
        chosen += list(rng.choice(rest, size=take, replace=False))
    return [int(i) for i in chosen]
