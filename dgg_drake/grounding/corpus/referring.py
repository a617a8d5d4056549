"""Noun phrases that pick out one object of a scene: the referring expressions of the corpus.

`ReferringWriter` is the noun-phrase mixin of the command writer (writer.py): `describe(target)`
returns a `_Ref` whose phrase singles out object `target` of `self.scene` (or None when the strategy
it drew does not), reading the writer's random generator `self.rng`. Here: the strategies themselves
(pronouns, "that one", rows, "not the red one", "one of the"); selectors are in selecting.py,
relations, regions, groups and landmarks in locating.py.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus.locating import _LocationWriter
from dgg_drake.grounding.corpus.reference import _base, _Ref
from dgg_drake.grounding.corpus.samples import _tags_for
from dgg_drake.grounding.corpus.selecting import _SelectionWriter
from dgg_drake.grounding.groundings import Category, Colour, Location, ObjectGrounding, ObjectSet, Select
from dgg_drake.grounding.scene_geometry import row_of, row_selection, rows, spatial_clusters


class ReferringWriter(_SelectionWriter, _LocationWriter):
    """Mixin of the command writer: writes noun phrases (needs self.r, self.rng, self.scene)."""

    # -- referring expressions ----------------------------------------------------------------------
    def describe(
        self, target: int, allow_pronoun=True, allow_relation=True, landmark_mode=False, allow_set=True
    ) -> _Ref | None:
        """Writes a noun phrase that picks out object `target` (index) in the scene; None if the
        chosen strategy does not single it out."""
        s = self.scene
        name = s.names[target]
        if allow_pronoun and target == s.held and self.rng.random() < 0.7:
            self._np_word("it", "PRP", ObjectGrounding(name))
            return _Ref(ObjectGrounding(name), name)
        strategies = [
            "category",
            "colour_category",
            "colour_one",
            "select",
            "relation",
            "set_member",
            "that",
            "not_relation",
            "region",
            "not_colour",
            "in_row",
        ]
        p = np.array([0.07, 0.13, 0.05, 0.23, 0.16, 0.07, 0.05, 0.12, 0.12, 0.08, 0.0])
        if len(rows(s)) >= 2 and any(target in row for row in rows(s)):
            p[10] = 1.0  # a table of rows is talked about by its rows
        if self._in_corner(target):
            p[8] = 0.5  # and a thing in a corner by its corner
        if landmark_mode:
            p = np.array([0.35, 0.45, 0.05, 0.1, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.0])
        if not allow_relation:
            p[[4, 7, 8, 9, 10]] = 0
        if not allow_set:
            p[5] = 0
        if not allow_pronoun:
            p[6] = 0
        strategy = self.choose(strategies, p / p.sum())
        category = s.categories[target]
        colour = s.colors[target]
        if strategy == "that":
            return self._that_one(target)
        if strategy == "set_member":
            return self._set_member(target)
        if strategy == "not_colour":
            return self._not_colour(target)
        if strategy == "in_row":
            return self._in_row(target)
        described = strategy in ("select", "relation", "not_relation", "region")
        use_colour = strategy in ("colour_category", "colour_one") or (described and self.rng.random() < 0.7)
        use_category = strategy != "colour_one" and (strategy != "select" or self.rng.random() < 0.85)
        if category in lexicon.FIXED_CATEGORIES:
            use_colour = False
            use_category = True
        if strategy == "not_relation":
            # A negation needs a few others that the description also fits (and that have the relation).
            for use_colour, use_category in self.rng.permutation([(1, 1), (0, 1), (1, 0)]).tolist():
                if 2 <= s.comparison_sets(bool(use_colour), bool(use_category))[target].sum() <= 4:
                    break
            use_colour, use_category = bool(use_colour), bool(use_category)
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
        elif strategy == "not_relation":
            relation = self._choose_negated_relation(target, comparison)
        elif strategy == "region":
            relation = self._choose_region(target, comparison)
        elif len(members) != 1:
            return None  # the plain description would be ambiguous
        if described and select is None and relation is None:
            return None
        # Realise: determiner, [selector], [colour], noun, [post selector / relation]
        ground = ObjectGrounding(name)
        self.r.open_np(ground)
        determiner = self.choose(["the", "the", "the", "a"]) if select is None and strategy != "not_relation" else "the"
        said_first = not any(kind for kind in self.r.kinds)
        if not (said_first and not landmark_mode and self.rng.random() < 0.3):
            self.r.add(determiner, "DT", "NP")  # else terse: "green cube furthest to your right", "small red one"
        post_select = None
        if select is not None:
            post_select = self._realise_select_pre(select)
        if use_colour:
            self.r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
        if use_category:
            noun = self.surface("block" if category == "cube" and self.rng.random() < 0.3 else category)
            cat_value = (
                "block" if noun in lexicon.TRAIN_WORDS["block"] + lexicon.HELD_OUT_WORDS.get("block", ()) else category
            )
            self.r.add(noun, _tags_for(noun, "NN"), "NOUN", Category(cat_value))
        else:
            noun = self.choose(["one", "object", "thing"])
            self.r.add(noun, "NN", "NOUN", Category("generic"))
        if post_select is not None:
            post_select()
        if relation is not None:
            self._realise_relative_lead(relation)
            self._realise_pp(relation.relation, relation.landmark, relation.perspective, relation.negated)
        self.r.close_np()
        return _Ref(ground, name)

    def _that_one(self, target: int) -> _Ref | None:
        """ "that one": the object the gripper is heading for, or the previous command's object."""
        s = self.scene
        name = s.names[target]
        approach = s.gripper_approach()
        if not s.movable[target] or int(np.argmax(approach)) != target or approach[target] < 0.2:
            if self.previous_object is None and self.rng.random() < 0.7 and s.movable[target]:
                self.previous_object = name  # context: the previous command was about it
                s.previous = target
            else:
                return None
        self.r.open_np(ObjectGrounding(name))
        self.r.add(self.choose(["that", "that", "this"]), "DT", "NP")
        self.r.add("one", "NN", "NOUN", Category("generic"))
        self.r.close_np()
        return _Ref(ObjectGrounding(name), name)

    def _in_row(self, target: int) -> _Ref | None:
        """ "the middle cube of the line closest to you", "the second red one from my left in the
        back row", "the green block at my right end of the front row": a selector (or a colour
        alone) among target's row mates, and which row by a selector among the rows."""
        s = self.scene
        row_sets = rows(s)
        mine = [k for k, row in enumerate(row_sets) if target in row]
        if len(row_sets) < 2 or not mine:
            return None
        index = mine[0]
        row = ObjectSet(tuple(s.names[i] for i in row_sets[index]))
        options = [
            Select("nearest", 1, anchor="speaker"),
            Select("nearest", 1, anchor="robot"),
            Select("farthest", 1, anchor="speaker"),
            Select("farthest", 1, anchor="robot"),
            Select("rank", 1, "front", "speaker"),
            Select("rank", 1, "back", "speaker"),
            Select("middle"),
        ]
        satisfied, _ = row_selection(s, options, row_sets, index)
        row_selects = [o for o, ok in zip(options, satisfied) if ok]
        if not row_selects:
            return None
        row_select = self.choose(row_selects)
        use_colour = self.rng.random() < 0.6
        use_category = self.rng.random() < 0.8
        mates = s.comparison_sets(use_colour, use_category) & row_of(s)
        select = None
        if mates[target].sum() > 1:
            for _ in range(3):
                select = self._choose_select(target, mates)
                # Within a row: counted from its ends, by size, the middle, or from a person.
                if (
                    select is not None
                    and not (select.kind == "rank" and select.side in ("front", "back"))
                    and (not select.anchor or select.anchor in ("robot", "speaker"))
                ):
                    break
            else:
                return None
        name = s.names[target]
        ground = ObjectGrounding(name)
        self.r.open_np(ground)
        self.r.add("the", "DT", "NP")
        post_select = None
        end_words = None
        if (
            select is not None
            and select.kind == "rank"
            and select.n == 1
            and select.side in ("left", "right")
            and self.rng.random() < 0.4
        ):
            owner = {"speaker": "my", "robot": "your"}[select.perspective]
            end_words = (f"{self.choose(['at', 'on'])} {owner} {select.side} end", "IN PRPS DIR NN")
        elif select is not None:
            post_select = self._realise_select_pre(select)
        if use_colour:
            self.r.add(self.surface(s.colors[target]), "JJ", "ADJ", Colour(s.colors[target]))
        if use_category:
            noun = self.surface(s.categories[target])
            self.r.add(noun, _tags_for(noun, "NN"), "NOUN", Category(s.categories[target]))
        else:
            self.r.add(
                self.choose(["one", "one", "block"]) if s.categories[target] == "block" else "one",
                "NN",
                "NOUN",
                Category("block" if self.r.tokens[-1] == "block" else "generic"),
            )
        if post_select is not None:
            post_select()
        if end_words is not None:
            self.r.add(end_words[0], end_words[1], "SEL", select)
        relation = self.choose(["in", "in", "member_of"])
        self.r.add(
            {"in": "in", "member_of": self.choose(["of", "from"])}[relation], "IN", "PP", Location(relation, row)
        )
        self.r.open_np(row)
        self.r.add("the", "DT", "NP")
        noun = self.choose(["row", "row", "row", "line"])
        if row_select.kind == "rank":
            words = {"front": ["front", "near"], "back": ["back", "far", "rear"]}[row_select.side]
            self.r.add(self.choose(words), "JJS", "SEL", row_select)
            self.r.add(noun, "NN", "NOUN", Category("row"))
        elif row_select.kind == "middle":
            self.r.add("middle", "JJS", "SEL", row_select)
            self.r.add(noun, "NN", "NOUN", Category("row"))
        else:
            self.r.add(noun, "NN", "NOUN", Category("row"))
            near = row_select.kind == "nearest"
            word = self.choose(
                ["closest", "nearest", "closer", "nearer"] if near else ["farthest", "furthest", "farther"]
            )
            prep = self.choose(["to", "to", ""]) if near else self.choose(["from", "from", "to"])
            if word in ("closer", "nearer", "farther"):
                prep = "to" if near else "from"
                lead = self.choose(["", "that is ", "that 's ", "which is "])
            else:
                lead = self.choose(["", "", "that is "])
            words = f"{lead}{word} {prep}".split()
            tags = [
                {"that": "DT", "which": "WDT", "is": "BE", "'s": "BE", "to": "IN", "from": "IN"}.get(w, "JJS")
                for w in words
            ]
            self.r.add(" ".join(words), tags, "SEL", row_select)
            self._realise_anchor(row_select)
        self.r.close_np()
        self.r.close_np()
        return _Ref(ground, name)

    def _not_colour(self, target: int) -> _Ref | None:
        """ "the cube that is not yellow", "the cup that isn't green or white": the one object of
        its kind whose colour is none of the one or two colours all the others have."""
        s = self.scene
        if not s.movable[target]:
            return None
        for use_category in (True, False) if self.rng.random() < 0.75 else (False, True):
            comparison = s.comparison_sets(False, use_category)[target]
            others = [i for i in np.flatnonzero(comparison) if i != target]
            colours = sorted({s.colors[i] for i in others})
            if others and 1 <= len(colours) <= 2 and s.colors[target] not in colours:
                break
        else:
            return None
        if len(colours) == 1 and self.rng.random() < 0.3:
            # Naming a colour nobody has as well is still true: "not red or yellow" of red ones.
            extra = [c for c in lexicon.COLORS if c != s.colors[target] and c not in colours]
            colours.append(self.choose(extra))
        colours = [colours[int(i)] for i in self.rng.permutation(len(colours))]
        name = s.names[target]
        ground = ObjectGrounding(name)
        self.r.open_np(ground)
        self.r.add("the", "DT", "NP")
        if use_category:
            noun = self.surface(s.categories[target])
            self.r.add(noun, _tags_for(noun, "NN"), "NOUN", Category(s.categories[target]))
        else:
            self.r.add(self.choose(["one", "object", "thing"]), "NN", "NOUN", Category("generic"))
        lead = self.choose(
            [
                "that is not",
                "which is not",
                "that is n't",
                "which is n't",
                "that 's not",
                "which 's not",
                "that is not coloured",
                "that is n't painted",
            ]
        )
        tags = [
            {"that": "DT", "which": "WDT", "is": "BE", "'s": "BE", "n't": "NEG", "not": "NEG"}.get(w, "VB")
            for w in lead.split()
        ]
        first = self.surface(colours[0])
        self.r.add(f"{lead} {first}", tags + ["JJ"], "ADJ", Colour(colours[0], negated=True))
        if len(colours) == 2:
            joint = self.choose(["or", "or", "nor"])
            self.r.add(f"{joint} {self.surface(colours[1])}", "CC JJ", "ADJ", Colour(colours[1], negated=True))
        self.r.close_np()
        return _Ref(ground, name)

    def _realise_relative_lead(self, location: Location):
        """The words of a relative clause before a relation's preposition ("that is", "which is
        not", "sitting"), or none (a plain post-nominal PP); a negated location always gets some."""
        r = self.r
        if location.negated:
            lead = self.choose(
                [
                    "that is n't",
                    "that is not",
                    "which is not",
                    "which is n't",
                    "not",
                    "that 's not",
                    "that is n't sitting",
                ]
            )
        elif self.rng.random() < 0.5:
            return
        else:
            lead = self.choose(
                [
                    "that is",
                    "which is",
                    "that 's",
                    "sitting",
                    "located",
                    "that is sitting",
                    "lying",
                    "that sits",
                    "which is located",
                    "standing",
                    "placed",
                    "resting",
                ]
            )
        tags = {"that": "DT", "which": "WDT", "who": "WDT", "is": "BE", "'s": "BE", "n't": "NEG", "not": "NEG"}
        r.add(lead, [tags.get(w, "VB") for w in lead.split()], "PP", location)

    def _np_word(self, word, tag, grounding):
        self.r.open_np(grounding)
        self.r.add(word, tag, "NP")
        self.r.close_np()

    def _set_member(self, target: int) -> _Ref | None:
        """ "one of the blue objects": the truth is the member nearest the gripper (paper Table III)."""
        s = self.scene
        colour, category = s.colors[target], s.categories[target]
        base = "block" if category == "cube" else ("cup" if category == "mug" else category)
        clusters = [c for c in spatial_clusters(s) if target in c]
        mode = self.choose(["colour", "category", "both", "cluster", "cluster"])
        if mode == "cluster":
            if not clusters:
                return None
            members = list(clusters[0])
            d = s.distances_to(s.p_WG)
            target = members[int(np.argmin(d[members]))]
            member_ground = ObjectGrounding(s.names[target])
            group = ObjectSet(tuple(s.names[i] for i in members))
            self.r.open_np(member_ground)
            self.r.add("one", "CD", "NP")
            self.r.add("of", "IN", "PP", Location("member_of", group))
            self._realise_group_np(group)
            self.r.close_np()
            return _Ref(member_ground, s.names[target])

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
            noun = (
                noun.replace("boxs", "boxes")
                .replace("glasss", "glasses")
                .replace("dishs", "dishes")
                .replace("soda cans", "cans")
            )
            self.r.add(noun, _tags_for(noun, "NNS"), "NOUN", Category(base))
        self.r.close_np()
        self.r.close_np()
        return _Ref(member_ground, s.names[target])
