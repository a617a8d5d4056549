"""The command writer: sentence forms (pick, place, move, ...) over the referring expressions.

`CommandWriter(rng, world, held_out).write()` draws a sentence form and returns one `Sample` (text,
tokens, true tags, kinds and groundings), or None when the scene does not suit the form drawn; all
randomness comes from `rng` (a numpy Generator). The forms that place or move an object are in
motion_forms.py, the noun phrases in referring.py.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus import noise
from dgg_drake.grounding.corpus.motion_forms import _MotionForms
from dgg_drake.grounding.corpus.reference import _base
from dgg_drake.grounding.corpus.referring import ReferringWriter
from dgg_drake.grounding.corpus.samples import (
    _MOD_TAGS,
    _VERB_TAGS,
    ClauseTruth,
    Sample,
    _Realiser,
    _tags_for,
)
from dgg_drake.grounding.groundings import (
    Category,
    Colour,
    Command,
    Location,
    Negation,
    ObjectGrounding,
    Orientation,
    Speed,
)
from dgg_drake.grounding.scene import Scene
from dgg_drake.world import World


class CommandWriter(_MotionForms, ReferringWriter):
    """Writes one command for one scene; returns None when the scene does not suit the form drawn."""

    def __init__(self, rng, world: World, held_out: bool):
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
        forms = [
            "pick",
            "bare",
            "place",
            "move_direction",
            "move_object",
            "move_to",
            "move_speed",
            "stop",
            "keep",
            "release",
            "compound",
            "paper",
            "conversation",
        ]
        p = np.array([0.22, 0.08, 0.2, 0.08, 0.07, 0.03, 0.03, 0.04, 0.04, 0.02, 0.14, 0.06, 0.05])
        form = self.choose(forms, p / p.sum())
        movable = [n for n, m in zip(self.scene.names, self.scene.movable) if m]
        if not movable:
            return None
        said_first = noise.opening(self.rng)
        if said_first is not None:
            self.r.add(said_first[0], said_first[1], "")
        writer = getattr(self, f"_form_{form}")
        clauses = writer()
        if clauses is None:
            return None
        if self.held_out_form("trailing_please", 0.25):
            self.r.add(", please", "PUNCT UH", "")
        if self.rng.random() < 0.1:
            self.r.add(self.choose([".", "!"]), "PUNCT", "")
        if not self.held_out:
            # Training only: the held-out set measures held-out words and forms, spelt right.
            noise.add_typo(self.r.tokens, self.r.tags, self.rng, protected=lexicon.CLOSED_CLASS_TAGS.keys())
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
        if (
            particle_shift_ok
            and len(words) == 2
            and tags.split()[1] == "RP"
            and self.held_out_form("particle_shift", 0.5)
        ):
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
        if self.rng.random() < 0.3:
            # Objects with a rarer way to single them out: touching another, ringed by others.
            special = [i for i in options if self._touches_something(i) or self._is_ringed(i) or self._in_corner(i)]
            if special:
                return special[int(self.rng.integers(len(special)))]
        return options[int(self.rng.integers(len(options)))]

    def _form_pick(self, negated=None):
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

    def _form_conversation(self):
        """Answers that lean on the conversation: "no, the other one" (after a command about
        another object of the same kind), "put it there", "let go"."""
        s = self.scene
        kind = self.choose(["other", "other", "there", "let_go"])
        if kind == "let_go":
            if s.held < 0:
                return None
            phrase = self.choose(["let go", "let go of it", "release it", "let go of the object"])
            if phrase == "let go":
                self.r.add("let go", "VB RP", "VP", Command("release"))
                return [self._truth("release", False, s.names[s.held])]
            return self._form_release()
        if kind == "there":
            if s.held < 0 or s.there_index() < 0:
                return None
            self.r.add(self.choose(["put", "drop", "set", "place"]), "VB", "VP", Command("place"))
            self._np_word("it", "PRP", ObjectGrounding(s.names[s.held]))
            if self.rng.random() < 0.3:
                self.r.add("down", "RP", "VP", Command("place"))
            self._np_word("there", "LOC", Location("there"))
            return [self._truth("place", False, s.names[s.held], s.names[s.there_index()], "there")]
        if self.previous_object is not None:
            return None
        pairs = [
            (i, j)
            for i in range(s.count)
            for j in range(s.count)
            if i != j
            and s.movable[i]
            and s.movable[j]
            and i != s.held
            and j != s.held
            and s.colors[i] == s.colors[j]
            and s.categories[i] == s.categories[j]
        ]
        if not pairs:
            return None
        previous, _ = pairs[int(self.rng.integers(len(pairs)))]
        self.previous_object = s.names[previous]
        s.previous = previous
        target = s.other_of_previous()
        if self.rng.random() < 0.6:
            answer = self.choose(["no ,", "no ,", "no no ,", "nope ,"])
            self.r.add(answer, [{"no": "NEG", ",": "PUNCT"}.get(w, "UH") for w in answer.split()], "")
        if self.rng.random() < 0.3:
            self.verb("pick_up", particle_shift_ok=False)
        ground = ObjectGrounding(s.names[target])
        self.r.open_np(ground)
        self.r.add("the other", "DT DT", "NP")
        if self.rng.random() < 0.3:
            self.r.add(self.surface(s.colors[target]), "JJ", "ADJ", Colour(s.colors[target]))
        noun = self.choose(["one", "one", "block"]) if _base(s.categories[target]) == "block" else "one"
        self.r.add(noun, "NN", "NOUN", Category("block" if noun == "block" else "generic"))
        self.r.close_np()
        return [self._truth("pick_up", False, s.names[target])]

    def _form_bare(self):
        target = self._object_target(allow_held=False)
        if target is None:
            return None
        ref = self.describe(target, allow_pronoun=False, allow_set=True)
        if ref is None:
            return None
        return [self._truth("pick_up", False, ref.target)]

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
        self.r.add(
            phrase,
            _MOD_TAGS.get(phrase, _tags_for(phrase, "JJ" if orientation != "sideways" else "RB")),
            "MOD",
            Orientation(orientation),
        )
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
        options = [
            "pick_one_of",
            "put_cup_table",
            "dont_put_there",
            "dont_pick_that",
            "dont_put_on",
            "move_dir",
            "move_little_left",
            "put_keep_upright",
            "move_on_but",
            "pick_near_you",
            "move_to_box",
            "stop",
        ]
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
