"""The command writer's sentence forms that place or move an object: "put the cup on the plate",
"move it 20 cm to the left", "go slower" (and their destinations and distances).

`_MotionForms` is a mixin of `CommandWriter` (writer.py) and is not used alone: each `_form_*` method
writes its clauses through the writer's realiser (`self.r`) and random generator (`self.rng`) and
returns the list of ClauseTruth, or None when the scene does not suit the form.
"""

from __future__ import annotations

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus.reference import _base
from dgg_drake.grounding.corpus.samples import (
    _MOD_TAGS,
    _PREP_TAGS,
    _tags_for,
)
from dgg_drake.grounding.groundings import (
    Agent,
    Amount,
    Category,
    Colour,
    Command,
    Direction,
    Distance,
    Location,
    ObjectGrounding,
    ObjectSet,
)


class _MotionForms:
    def _destination(self, object_index: int | None, negated: bool, allow_distance=True):
        """Writes a destination ("on the table", "20 cm to the left of the cup", "there"); in a
        supplement sample (writer.py, `self.supplement`) one the main forms never write: "between
        the two cups", "in the mug", "on the red block"."""
        s = self.scene
        exclude = {object_index} if object_index is not None else set()
        if self.supplement:
            return self._supplement_destination(exclude)
        if negated and self.rng.random() < 0.35 or (not negated and self.rng.random() < 0.03):
            there = self.choose(["there", "here"]) if not negated else "there"
            ref_index = s.there_index()
            if negated and ref_index < 0:
                return None
            self._np_word(there, "LOC", Location("there"))
            reference = s.names[ref_index] if ref_index >= 0 else None
            return dict(reference=reference, relation="there")
        relation = self.choose(
            [
                "on",
                "on",
                "on",
                "in",
                "near",
                "next_to",
                "left_of",
                "right_of",
                "in_front_of",
                "behind",
                "away_from",
                "above",
            ]
        )
        pick = self.landmark_ref(exclude, support_only=relation in ("on", "in"))
        if pick is None:
            return None
        j = pick[0]
        if relation == "in" and s.categories[j] not in ("bowl", "box", "cup", "mug"):
            relation = "on"
        return self._relation_phrase(relation, j, allow_distance)

    def _supplement_destination(self, exclude: set[int]):
        relation = self.choose(["between", "in", "on"])
        if relation == "between":
            return self._between_destination(exclude)
        if relation == "in":  # people put things in cups and mugs too
            pick = self.landmark_ref(exclude, containers_only=True)
        else:  # "put it on the red block": stacking
            pick = self.landmark_ref(exclude, stacking=True)
        return self._relation_phrase(relation, pick[0], False) if pick is not None else None

    def _relation_phrase(self, relation: str, j: int, allow_distance: bool):
        s = self.scene
        distance = amount = None
        if (
            allow_distance
            and relation in ("left_of", "right_of", "in_front_of", "behind", "away_from", "near")
            and self.rng.random() < 0.45
        ):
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

    def _between_destination(self, exclude: set[int]):
        """Writes "between the two cups" / "between the two red blocks": the place on the table at
        the middle of the only two objects of one kind (and colour)."""
        s = self.scene
        groups: dict[tuple, list[int]] = {}
        for i in range(s.count):
            if i in exclude or i == s.held or not s.movable[i]:
                continue
            base = _base(s.categories[i])
            groups.setdefault((base, None), []).append(i)
            groups.setdefault((base, s.colors[i]), []).append(i)
        pairs = [(key, members) for key, members in groups.items() if len(members) == 2]
        if not pairs:
            return None
        (base, colour), members = pairs[int(self.rng.integers(len(pairs)))]
        names = tuple(s.names[i] for i in members)
        location = Location("between", ObjectSet(names))
        phrase = self.surface("between")
        self.r.add(phrase, _PREP_TAGS.get(phrase, _tags_for(phrase, "IN")), "PP", location)
        self.r.open_np(ObjectSet(names))
        self.r.add("the two", "DT CD", "NP")
        if colour is not None:
            self.r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
        noun = self.choose(["ones", "objects"]) if colour is not None and self.rng.random() < 0.3 else _plural(base)
        self.r.add(noun, "NNS", "NOUN", Category(base if noun == _plural(base) else "generic"))
        self.r.close_np()
        return dict(reference=",".join(names), relation="between")

    def _distance_words(self) -> float:
        value, unit = self.choose(
            [
                (5, "cm"),
                (10, "cm"),
                (20, "cm"),
                (15, "centimeters"),
                (30, "cm"),
                (10, "inches"),
                (5, "inches"),
                (0.5, "metre"),
                (1, "foot"),
                (0.2, "meters"),
                (50, "mm"),
            ]
        )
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
        first_token = len(self.r.tokens)
        particle = self.verb(command, particle_shift_ok=True, meaning="place")
        move_verb, command = command == "move", "place"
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
        truth = self._truth(command, negated, ref_target, speed=speed, **dest)
        if move_verb and dest["relation"] == "away_from":
            # "move the bowl away from the person": a motion away from it (as _form_move_relative
            # writes), not a place somewhere away from it.
            for k in range(first_token, len(self.r.tokens)):
                if self.r.kinds[k] == "VP":
                    self.r.groundings[k] = Command("move")
            truth = self._relabelled(truth, "move")
        return [truth]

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
            word = {
                "forward": self.choose(["forward", "forwards", "ahead"]),
                "back": self.choose(["back", "backward", "backwards"]),
                "up": self.choose(["up", "upward", "higher"]),
                "down": self.choose(["down", "downward", "lower"]),
            }[direction]
            self.r.add(word, "DIR", "MOD", g)
        speed = self.pending_speed
        if speed is None and self.rng.random() < 0.15:
            speed = self.speed_mod()
        return [
            self._truth(
                "move",
                False,
                obj,
                direction=_direction_name(direction, perspective),
                amount=amount,
                distance_m=distance,
                speed=speed,
            )
        ]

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

    def _form_move_relative(self):
        """ "move it 15 cm towards the plate", "bring it closer to me", "move the bowl away from the
        person": a motion of the object along the line to (or from) a landmark or an agent, by a
        said distance or amount; not a place by it (the mapper moves the hand, latent.py's
        "move/toward" and "move/away_from" keys)."""
        s = self.scene
        relation = self.choose(["toward", "toward", "away_from"])
        object_index = s.held if s.held >= 0 and self.rng.random() < 0.75 else self._object_target()
        if object_index is None or object_index < 0:
            return None
        self.pending_speed = None
        self.verb("move", particle_shift_ok=False)
        if object_index == s.held and self.rng.random() < 0.8:
            self._np_word("it", "PRP", ObjectGrounding(s.names[object_index]))
            target = s.names[object_index]
        else:
            ref = self.describe(object_index, allow_pronoun=False, allow_relation=False, allow_set=False)
            if ref is None:
                return None
            target = ref.target
        distance = amount = None
        r = self.rng.random()
        if r < 0.4:
            distance = self._distance_words()
        elif r < 0.6:
            amount = self.choose(["little", "lot"])
            phrase = self.surface(amount)
            self.r.add(phrase, _MOD_TAGS.get(phrase, _tags_for(phrase, "AMT")), "DIST", Amount(amount))
        if self.rng.random() < 0.35:
            agent = self.choose(["speaker", "speaker", "robot"])
            landmark, reference = Agent(agent), agent
        else:
            tables = {j for j in range(s.count) if s.categories[j] == "table"}  # "closer to the table": rare
            pick = self.landmark_ref({object_index} | tables, allow_person=True)
            if pick is None:
                return None
            landmark, reference = ObjectGrounding(s.names[pick[0]]), s.names[pick[0]]
        if isinstance(landmark, Agent):
            phrase = self.surface(relation)
            self.r.add(phrase, _PREP_TAGS.get(phrase, _tags_for(phrase, "IN")), "PP", Location(relation, landmark))
            pronoun = self.choose(["me", "me", "me", "myself"] if agent == "speaker" else ["you", "you", "yourself"])
            self._np_word(pronoun, "PRP", landmark)
        else:
            self._realise_pp(relation, landmark, "")
        speed = self.pending_speed
        return [
            self._truth("move", False, target, reference, relation, amount=amount, distance_m=distance, speed=speed)
        ]

    def _form_move_speed(self):
        self.verb("move", particle_shift_ok=False)
        speed = self.speed_mod()
        s = self.scene
        relation = reference = None
        if self.rng.random() < 0.5:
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


def _plural(category: str) -> str:
    return category + ("es" if category.endswith(("x", "s")) else "s")


def _direction_name(direction: str, perspective: str) -> str:
    """Direction field of a clause: "left" (robot frame) or "left@speaker" (speaker frame)."""
    if direction in ("up", "down") or perspective == "robot":
        return direction
    return f"{direction}@speaker"
