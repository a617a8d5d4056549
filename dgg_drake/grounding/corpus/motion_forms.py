"""The command writer's sentence forms that place or move an object: "put the cup on the plate",
"move it 20 cm to the left", "go slower" (and their destinations and distances).

`_MotionForms` is a mixin of `CommandWriter` (writer.py) and is not used alone: each `_form_*` method
writes its clauses through the writer's realiser (`self.r`) and random generator (`self.rng`) and
returns the list of ClauseTruth, or None when the scene does not suit the form.
"""

from __future__ import annotations

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus.samples import (
    _MOD_TAGS,
    _PREP_TAGS,
    _tags_for,
)
from dgg_drake.grounding.groundings import (
    Agent,
    Amount,
    Category,
    Direction,
    Distance,
    Location,
    ObjectGrounding,
)


class _MotionForms:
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


def _direction_name(direction: str, perspective: str) -> str:
    """Direction field of a clause: "left" (robot frame) or "left@speaker" (speaker frame)."""
    if direction in ("up", "down") or perspective == "robot":
        return direction
    return f"{direction}@speaker"
