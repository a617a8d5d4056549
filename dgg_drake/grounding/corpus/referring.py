"""Noun phrases that pick out one object of a scene: the referring expressions of the corpus."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus.samples import _PREP_TAGS, TABLE_TOP_Z, _tags_for
from dgg_drake.grounding.groundings import (
    CLUSTER_DISTANCE_M,
    NTH_DISTANCE,
    RANKS,
    SIZE_KINDS,
    Agent,
    Category,
    Colour,
    Grounding,
    Location,
    ObjectGrounding,
    ObjectSet,
    Region,
    Select,
    location_scores,
    outside_gap,
    region_membership,
    relation_scores,
    row_of,
    row_selection,
    rows,
    select_satisfaction,
    select_values,
    spatial_clusters,
)

INDEFINITE_RELATIONS = frozenset({"touching", "next_to", "near"})
"""Relations whose landmark may be any object of a kind ("the yellow block touching a green one")."""
TOUCH_GAP_M = 0.005
"""The corpus calls two objects touching when their footprints are at most this far apart [m]."""


@dataclass
class _Ref:
    """A way to refer to something (object, set, agent), to be realised as a noun phrase."""

    grounding: Grounding
    target: str | None  # object the phrase picks out (for "one of the X", the chosen member)


class ReferringWriter:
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

    def _choose_select(self, target, comparison_matrix) -> Select | None:
        s = self.scene
        comparison = comparison_matrix[target]
        members = np.flatnonzero(comparison)
        options = []
        if len(members) == 1:
            options.append(Select("only"))
        if len(members) < 2:
            return options[0] if options else None
        for p in ("robot", "speaker"):
            for side in ("left", "right", "front", "back"):
                for n in RANKS:
                    if n <= len(members):
                        # The first from a side ("leftmost", "on my far right") is said most often.
                        options += [Select("rank", n, side, p)] * (3 if n == 1 else 1)
        for a in ("robot", "speaker"):
            for n in NTH_DISTANCE:
                options += [Select("nearest", n, anchor=a), Select("farthest", n, anchor=a)]
        others = [
            j
            for j in range(s.count)
            if j != target
            and j != s.held
            and s.categories[j] != "person"
            and self._landmark_describable(j)
            and not comparison[j]
        ]
        for j in others[:3]:
            options += [
                Select("nearest", 1, anchor=s.names[j]),
                Select("farthest", 1, anchor=s.names[j]),
                Select("nearest", 2, anchor=s.names[j]),
            ]
        for region in ("edge", "centre", "front@speaker", "back@speaker", "front@robot"):
            options += [
                Select("nearest", 1, anchor=f"region:{region}"),
                Select("farthest", 1, anchor=f"region:{region}"),
            ]
        options += [Select(kind, n) for kind in SIZE_KINDS for n in (1, 2)]
        if len(members) >= 3:
            options.append(Select("middle"))
        options += [Select("alone")] * 3
        # Draw the kind first, then its parameters, so that rare kinds (size, alone) are taught
        # as often as the many rank and distance variants.
        by_kind: dict[str, list[Select]] = {}
        for option in options:
            by_kind.setdefault(option.kind, []).append(option)
        kinds = list(by_kind)
        weights = np.array([{"rank": 4.0, "nearest": 2.5, "farthest": 1.5, "only": 1.5}.get(k, 1.0) for k in kinds])
        draws = []
        if self.rng.random() < 0.4:
            # Sizes first: when the sizes differ, people say "the tall box" more than a count.
            draws += [
                Select(str(kind), int(n))
                for kind, n in self.rng.permutation([(k, n) for k in SIZE_KINDS for n in (1, 1, 2)]).tolist()
            ]
        for _ in range(16):
            group = by_kind[kinds[int(self.rng.choice(len(kinds), p=weights / weights.sum()))]]
            draws.append(group[int(self.rng.integers(len(group)))])
        for select in draws:
            anchor_point = s.positions[s.index(select.anchor)] if select.anchor in s.names else None
            satisfied, _ = select_satisfaction(s, select, comparison_matrix, anchor_point)
            if not satisfied[target]:
                continue
            if select.kind == "alone" and not self._alone_margin_ok(target, comparison):
                continue
            if select.kind not in ("middle", "alone") and not self._select_margin_ok(
                select, target, comparison, anchor_point
            ):
                continue
            return select
        return None

    def _alone_margin_ok(self, target, comparison) -> bool:
        """The lone one stands >= 15 cm from the others of its description, and the others each
        have one of them within 13 cm (they stand together)."""
        s = self.scene
        members = np.flatnonzero(comparison)
        d = np.linalg.norm(s.positions[members, None, :2] - s.positions[None, members, :2], axis=2)
        np.fill_diagonal(d, np.inf)
        nearest = dict(zip(members.tolist(), d.min(axis=1)))
        return nearest[target] >= 0.15 and all(v <= CLUSTER_DISTANCE_M for k, v in nearest.items() if k != target)

    def _select_margin_ok(self, select, target, comparison, anchor_point) -> bool:
        """Whether the objects next to target in the selector's order are clearly apart from it
        (3 cm along a side, 5 cm in distance, 20 % in volume), so the truth is what a person sees."""
        values = select_values(self.scene, select, anchor_point)
        members = np.flatnonzero(comparison)
        ordered = np.sort(values[members])[::-1]
        k = int(np.flatnonzero(ordered == values[target])[0])
        neighbours = [ordered[i] for i in (k - 1, k + 1) if 0 <= i < len(ordered)]
        if select.kind in SIZE_KINDS:
            volume = abs(values[target])
            return all(abs(abs(v) - volume) > 0.2 * volume for v in neighbours)
        margin = 0.03 if select.kind == "rank" else 0.05
        return all(abs(v - values[target]) > margin for v in neighbours)

    def _realise_select_pre(self, select: Select):
        """Writes the selector words before the noun; returns a function writing any after it."""
        r = self.r
        ordinal = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth"}
        short = {1: "1st", 2: "2nd", 3: "3rd", 4: "4th", 5: "5th"}
        if select.kind == "only":
            r.add(self.choose(["only", "only", "single"]), "JJS", "SEL", select)
            return None
        if select.kind == "alone":
            if self.rng.random() < 0.6:
                r.add(self.choose(["lone", "lone", "isolated", "lonely"]), "JJS", "SEL", select)
                return None
            words = self.choose(
                [
                    "on its own",
                    "by itself",
                    "that is on its own",
                    "that 's by itself",
                    "off by itself",
                    "that is all alone",
                    "sitting by itself",
                ]
            )
            tags = [
                {
                    "that": "DT",
                    "is": "BE",
                    "'s": "BE",
                    "its": "PRPS",
                    "by": "IN",
                    "on": "IN",
                    "itself": "PRP",
                    "own": "JJ",
                    "off": "RP",
                    "all": "DT",
                    "alone": "RB",
                    "sitting": "VB",
                }[w]
                for w in words.split()
            ]
            return lambda: r.add(words, tags, "SEL", select)
        if select.kind == "middle":
            form = self.rng.random()
            if form < 0.6:
                r.add("middle", "JJS", "SEL", select)
                return None
            return lambda: r.add("in the middle", "IN DT JJS", "SEL", select)
        nth = ""
        if select.n > 1 and select.kind != "rank":
            nth = (short if self.rng.random() < 0.2 else ordinal)[select.n] + " "
        if select.kind in SIZE_KINDS:
            words = {
                "largest": ["biggest", "largest"],
                "smallest": ["smallest", "tiniest"],
                "tallest": ["tallest", "highest"],
                "shortest": ["shortest", "lowest"],
            }[select.kind]
            if not nth and self.rng.random() < 0.35:
                words = {
                    "largest": ["big", "large"],
                    "smallest": ["small", "tiny"],
                    "tallest": ["tall"],
                    "shortest": ["short", "flat"],
                }[select.kind]
            word = nth + self.choose(words)
            r.add(word, ["ORD"] * bool(nth) + ["JJS"], "SEL", select)
            return None
        if select.kind in ("nearest", "farthest"):
            word = nth + self.choose(["nearest", "closest"] if select.kind == "nearest" else ["farthest", "furthest"])
            prep = (
                self.choose(["to", "to", "to", ""]) if select.kind == "nearest" else self.choose(["from", "from", "to"])
            )
            tags = ["ORD"] * bool(nth) + ["JJS"]

            def anchor():
                self._realise_anchor(select)

            form = self.rng.random()
            if form < 0.35 and prep:
                r.add(word, tags, "SEL", select)
                return lambda: (r.add(prep, "IN", "SEL", select), anchor())
            prep_tags = ["IN"] if prep else []
            words = f"{word} {prep}".strip()
            if form < 0.65:
                return lambda: (r.add(words, tags + prep_tags, "SEL", select), anchor())
            lead = self.choose(["that is", "which is", "that 's", "that is the", "which is the"])
            lead_tags = [{"that": "DT", "which": "WDT", "is": "BE", "'s": "BE", "the": "DT"}[w] for w in lead.split()]
            if select.n == 1 and not lead.endswith("the") and self.rng.random() < 0.3:
                # "the cup that's farther from you" (of two)
                word = self.choose(["closer", "nearer"] if select.kind == "nearest" else ["farther", "further"])
                words = f"{word} {prep or 'to'}"
                tags, prep_tags = ["JJS"], ["IN"]
            return lambda: (r.add(f"{lead} {words}", lead_tags + tags + prep_tags, "SEL", select), anchor())
        return self._realise_rank(select, ordinal, short)

    def _realise_rank(self, select: Select, ordinal, short):
        r = self.r
        side, n, p = select.side, select.n, select.perspective
        # Left/right without an owner means the robot's; front/back without one the speaker's
        # (the speaker faces the robot across the table and calls the near side the front).
        unspoken = "robot" if side in ("left", "right") else "speaker"
        explicit = p != unspoken or self.rng.random() < 0.5
        owner = {"robot": self.choose(["your", "your", "the robot 's"]), "speaker": "my"}[p] if explicit else "the"
        owner_tags = {"your": "PRPS", "my": "PRPS", "the": "DT", "the robot 's": "DT UH BE"}[owner]
        if n == 1 and self.rng.random() < 0.5:
            form = self.rng.random()
            if p == "speaker" and side in ("front", "back") and form < 0.15:
                r.add({"front": "bottom", "back": "top"}[side], "JJ", "SEL", select)  # "the top green block"
                return None
            if not explicit and form < 0.5:
                most = {"left": "leftmost", "right": "rightmost", "front": "frontmost", "back": "backmost"}[side]
                if p == "speaker" and side in ("front", "back") and self.rng.random() < 0.4:
                    most = {"front": "bottommost", "back": "topmost"}[side]  # the table seen as a map
                r.add(most, "JJS", "SEL", select)
                return None
            if self.rng.random() < 0.3:
                # "the red block furthest to my left", "farthest to the right"
                words = f"{self.choose(['furthest', 'farthest'])} to {owner} {side}"
                return lambda: r.add(words, f"JJS IN {owner_tags} DIR", "SEL", select)
            far = "far " if self.rng.random() < 0.4 else ""
            words = f"{self.choose(['on', 'on', 'at'])} {owner} {far}{side}"
            return lambda: r.add(words, f"IN {owner_tags} {'AMT ' if far else ''}DIR", "SEL", select)
        word = (short if self.rng.random() < 0.15 else ordinal)[n]
        form = self.rng.random()
        if form < 0.6:
            r.add(word, "ORD", "SEL", select)
            return lambda: r.add(f"from {owner} {side}", f"IN {owner_tags} DIR", "SEL", select)
        if form < 0.7 and owner == "the":
            # "the third block from the left, from your point of view"
            view = self.view_words(p)
            return lambda: r.add(f"{word} from the {side} {view[0]}", f"ORD IN DT DIR {view[1]}", "SEL", select)
        lead = self.choose(["", "", "that is", "which is"])
        lead_tags = " ".join({"that": "DT", "which": "WDT", "is": "BE"}[w] for w in lead.split())
        words = f"{lead} {word} from {owner} {side}".strip()
        tags = f"{lead_tags} ORD IN {owner_tags} DIR".strip()
        return lambda: r.add(words, tags, "SEL", select)

    def view_words(self, perspective: str) -> tuple[str, str]:
        """An afterthought saying whose view, and its tags: (", from where i 'm standing", "PUNCT IN ...")."""
        phrase = self.choose(list(lexicon.VIEW_PHRASES[perspective]))
        tags = {
            "from": "IN",
            "my": "PRPS",
            "your": "PRPS",
            "point": "NN",
            "of": "IN",
            "view": "NN",
            "perspective": "NN",
            "where": "WRB",
            "i": "PRP",
            "'m": "BE",
            "standing": "VB",
            "stand": "VB",
            "as": "IN",
            "see": "VB",
            "it": "PRP",
            "side": "NN",
            "you": "PRP",
            "are": "BE",
            "the": "DT",
            "robot": "UH",
            "'s": "BE",
        }
        comma = self.rng.random() < 0.5
        return (
            "," * comma + " " * comma + phrase,
            " ".join((["PUNCT"] if comma else []) + [tags[w] for w in phrase.split()]),
        )

    def _realise_anchor(self, select: Select):
        """The noun phrase a nearest/farthest selector is measured from: you, me, an object, a region."""
        s = self.scene
        anchor = select.anchor
        if anchor in ("robot", "speaker"):
            self._np_word("you" if anchor == "robot" else "me", "PRP", Agent(anchor))
        elif anchor.startswith("region:"):
            name, _, perspective = anchor[len("region:") :].partition("@")
            self._realise_region_np(Region(name, perspective))
        else:
            j = s.index(anchor)
            self.describe(
                j, allow_pronoun=False, allow_relation=False, landmark_mode=True, allow_set=False
            ) or self._force_landmark(j)

    def _realise_region_np(self, region: Region):
        """ "the edge", "the corner", "the middle of the table", "the back", "your left side", "my side"."""
        r = self.r
        r.open_np(region)
        name, perspective = region.name, region.perspective
        of_table = self.rng.random() < 0.3
        if name in ("edge", "corner", "centre"):
            noun = {
                "edge": self.choose(["edge", "edge", "border"]),
                "corner": "corner",
                "centre": self.choose(["middle", "centre", "center"]),
            }[name]
            if name == "centre":
                of_table = of_table or noun == "middle"
            r.add("the", "DT", "NP")
            r.add(noun, "NN", "NOUN", Category(f"region_{name}"))
        else:
            unspoken = "speaker"
            if name == "front" and self.rng.random() < 0.3:
                r.add({"robot": "your", "speaker": "my"}[perspective], "PRPS", "NP")
                r.add("side", "NN", "NOUN", Category("region_front"))
                r.close_np()
                return
            picture = perspective == "speaker" and name in ("front", "back") and self.rng.random() < 0.3
            explicit = perspective != unspoken or (not picture and self.rng.random() < 0.3)
            owner = {"robot": "your", "speaker": "my"}[perspective] if explicit else "the"
            r.add(owner, "PRPS" if explicit else "DT", "NP")
            if picture:
                r.add({"front": "bottom", "back": "top"}[name], "NN", "NOUN", Category(f"region_{name}"))
            else:
                tail = (
                    self.choose(["", " side", " side", " part"])
                    if name in ("left", "right")
                    else self.choose(["", " side", " end", " part"])
                )
                if not tail and not of_table:
                    # "the back" alone is a selector ("the block at the back"); "the back of the table" a region
                    of_table = True
                r.add(name + tail, "NN" + " NN" * bool(tail), "NOUN", Category(f"region_{name}"))
        if of_table:
            r.add(self.choose(["of the table", "of the table", "of the desk"]), "IN DT NN", "")
        r.close_np()

    def _choose_relation(self, target, comparison) -> Location | None:
        """A location (relation to a landmark object, pair or agent) that singles out target."""
        s = self.scene
        relations = [
            "near",
            "next_to",
            "left_of",
            "right_of",
            "in_front_of",
            "behind",
            "on",
            "between",
            "in_front_of_agent",
            "away_from",
            "under",
            "group",
            "group",
            "touching",
            "touching",
            "touching",
            "surrounded_by",
            "surrounded_by",
        ]
        rel = self.choose(relations)
        if self._touches_something(target) and self.rng.random() < 0.5:
            rel = "touching"
        elif self.rng.random() < 0.5 and self._is_ringed(target):
            rel = "surrounded_by"
        elif self.rng.random() < 0.3 and spatial_clusters(s):
            rel = "group"  # a table with groups on it is talked about by its groups
        candidates = []
        if rel == "between":
            # two objects of one colour group with target between them
            for colour in set(s.colors):
                group = [
                    i for i in range(s.count) if s.colors[i] == colour and s.movable[i] and i != target and i != s.held
                ]
                if len(group) == 2:
                    candidates.append(Location("between", ObjectSet(tuple(s.names[i] for i in group))))
        elif rel == "in_front_of_agent":
            candidates += [Location("in_front_of", Agent("robot")), Location("in_front_of", Agent("speaker"))]
        elif rel == "surrounded_by":
            for colour in set(s.colors) - {s.colors[target]}:
                group = tuple(
                    s.names[i] for i in range(s.count) if s.colors[i] == colour and s.movable[i] and i != s.held
                )
                if len(group) >= 3:
                    candidates.append(Location("surrounded_by", ObjectSet(group)))
        elif rel == "group":
            # "the one in the cluster of greens", "the block next to the pair of yellows"
            for cluster in spatial_clusters(s):
                names = ObjectSet(tuple(s.names[i] for i in cluster))
                candidates.append(
                    Location("in", names) if target in cluster else Location(self.choose(["next_to", "near"]), names)
                )
        elif rel == "touching":
            gaps = outside_gap(s, target)
            candidates += [
                Location("touching", ObjectGrounding(s.names[j]))
                for j in range(s.count)
                if j != target and j != s.held and s.movable[j] and gaps[j] < TOUCH_GAP_M
            ]
        else:
            others = [j for j in range(s.count) if j != target and j != s.held]
            self.rng.shuffle(others)
            for j in others[:6]:
                if rel in ("left_of", "right_of", "in_front_of", "behind"):
                    candidates.append(
                        Location(rel, ObjectGrounding(s.names[j]), self.choose(["robot", "robot", "speaker"]))
                    )
                else:
                    candidates.append(Location(rel, ObjectGrounding(s.names[j])))
        members = np.flatnonzero(comparison)
        for location in candidates:
            landmark = location.landmark
            scores = location_scores(s, location)
            if isinstance(landmark, ObjectGrounding) and not self._landmark_describable(s.index(landmark.name)):
                if location.relation not in INDEFINITE_RELATIONS:
                    continue
                # "touching a green one": any object of the landmark's colour and category will do,
                # so target must be the one that stands so to one of them.
                j = s.index(landmark.name)
                kind = np.flatnonzero(s.comparison_sets(True, True)[j])
                scores = np.max(
                    [
                        location_scores(
                            s, Location(location.relation, ObjectGrounding(s.names[m]), location.perspective)
                        )
                        for m in kind
                    ],
                    axis=0,
                )
                if target in kind:
                    continue
            if self._singles_out(scores, target, members):
                return location
        return None

    def _singles_out(self, scores, target, members, floor=0.3, margin=0.15) -> bool:
        values = scores[members]
        best = members[int(np.argmax(values))]
        if best != target or scores[target] < floor:
            return False
        rest = np.sort(values)[:-1]
        return not (rest.size and rest[-1] > scores[target] - margin)

    def _in_corner(self, i: int) -> bool:
        return bool(region_membership(self.scene, Region("corner"))[i] > 0.5)

    def _touches_something(self, i: int) -> bool:
        s = self.scene
        gaps = outside_gap(s, i)
        return bool(
            np.any((gaps < TOUCH_GAP_M) & s.movable & (np.arange(s.count) != i) & (np.arange(s.count) != s.held))
        )

    def _is_ringed(self, i: int) -> bool:
        s = self.scene
        for colour in set(s.colors) - {s.colors[i]}:
            group = tuple(s.names[j] for j in range(s.count) if s.colors[j] == colour and s.movable[j] and j != s.held)
            if len(group) >= 3 and relation_scores(s, "surrounded_by", ObjectSet(group))[i] > 0.5:
                return True
        return False

    def _choose_negated_relation(self, target, comparison) -> Location | None:
        """ "the red block that isn't near the cup": a relation every other object of target's
        description has (score >= 0.3) and target lacks (<= 0.15); 1-6 such other objects."""
        s = self.scene
        members = [m for m in np.flatnonzero(comparison) if m != target]
        if not members or len(members) > 6:
            return None
        others = [
            j
            for j in range(s.count)
            if j != target and j != s.held and not comparison[j] and s.categories[j] != "table"
        ]
        self.rng.shuffle(others)
        relations = ["near", "next_to", "left_of", "right_of", "in_front_of", "behind", "near"]
        for j in others[:12]:
            if not self._landmark_describable(j):
                continue
            for rel in self.rng.permutation(relations)[:4]:
                rel = str(rel)
                persp = (
                    self.choose(["robot", "robot", "speaker"])
                    if rel in ("left_of", "right_of", "in_front_of", "behind")
                    else ""
                )
                positive = location_scores(s, Location(rel, ObjectGrounding(s.names[j]), persp))
                if positive[target] <= 0.15 and np.all(positive[members] >= 0.3):
                    return Location(rel, ObjectGrounding(s.names[j]), persp, negated=True)
        return None

    def _choose_region(self, target, comparison) -> Location | None:
        """A table region that target is in and the others of its description are not."""
        s = self.scene
        members = np.flatnonzero(comparison)
        options = [Region("edge"), Region("corner"), Region("corner"), Region("centre")] * 4 + [
            Region(side, p) for side in ("front", "back", "left", "right") for p in ("speaker", "speaker", "robot")
        ]
        for index in self.rng.permutation(len(options))[:5]:
            region = options[int(index)]
            relation = {
                "edge": self.choose(["near", "at", "on"]),
                "corner": self.choose(["in", "at", "near"]),
                "centre": self.choose(["in", "at", "near"]),
            }.get(region.name, self.choose(["at", "on", "at", "near"]))
            location = Location(relation, region)
            if self._singles_out(location_scores(s, location), target, members, floor=0.5, margin=0.3):
                return location
        return None

    def _landmark_describable(self, j: int) -> bool:
        s = self.scene
        for by_colour in (False, True):
            if s.comparison_sets(by_colour, True)[j].sum() == 1:
                return True
        return False

    def _realise_pp(self, relation: str, landmark: Grounding, perspective: str, negated: bool = False):
        """Writes "next to the cup", "to my left of the box", "between the two blue ones", "in the
        corner", "above the cup" (the far side of it, seen by the speaker, when nothing is stacked)."""
        s = self.scene
        location = Location(relation, landmark, perspective, negated)
        phrase = self.surface(relation)
        tags = _PREP_TAGS.get(phrase, _tags_for(phrase, "IN"))
        if isinstance(landmark, Region):
            self.r.add(
                relation.replace("next_to", "next to"), "IN" if relation != "next_to" else "IN IN", "PP", location
            )
            self._realise_region_np(landmark)
            return
        picture = (
            relation in ("behind", "in_front_of")
            and perspective == "speaker"
            and isinstance(landmark, ObjectGrounding)
            and not self._anything_stacked()
            and self.rng.random() < 0.35
        )
        view = None
        if (
            relation in ("in_front_of", "behind")
            and perspective
            and isinstance(landmark, ObjectGrounding)
            and self.rng.random() < 0.25
        ):
            view = self.view_words(perspective)  # "behind the cup, from where I'm standing"
        elif (
            relation in ("left_of", "right_of", "in_front_of", "behind")
            and perspective == "speaker"
            and isinstance(landmark, ObjectGrounding)
        ):
            side = {"left_of": "left", "right_of": "right"}.get(relation)
            if side:
                phrase, tags = f"to my {side} of", "IN PRPS DIR IN"
            else:
                phrase, tags = ("in front of", "IN NN IN") if relation == "in_front_of" else ("behind", "IN")
            if picture:
                phrase, tags = {"behind": ("above", "IN"), "in_front_of": ("below", "IN")}[relation]
        if relation == "in_front_of" and isinstance(landmark, Agent) and self.rng.random() < 0.4:
            self.r.add("just", "RB", "PP", location)
        self.r.add(phrase, tags, "PP", location)
        if isinstance(landmark, Agent):
            self._np_word("you" if landmark.role == "robot" else "me", "PRP", landmark)
        elif isinstance(landmark, ObjectSet) and relation == "surrounded_by":
            self._realise_colour_set_np(landmark)
        elif isinstance(landmark, ObjectSet) and relation != "between" and self._is_cluster(landmark):
            self._realise_group_np(landmark)
        elif isinstance(landmark, ObjectSet):
            self.r.open_np(landmark)
            colour = s.colors[s.index(landmark.names[0])]
            self.r.add("the two", "DT CD", "NP")
            self.r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
            noun = (
                self.choose(["ones", "blocks", "objects"])
                if all(_base(s.categories[s.index(n)]) == "block" for n in landmark.names)
                else self.choose(["ones", "objects"])
            )
            self.r.add(noun, "NNS", "NOUN", Category("block" if noun == "blocks" else "generic"))
            self.r.close_np()
        elif (
            s.held < 0
            and self.previous_object is None
            and s.movable[s.index(landmark.name)]
            and self.rng.random() < 0.15
        ):
            # "the one next to it": the landmark is what the previous command was about.
            self.previous_object = landmark.name
            s.previous = s.index(landmark.name)
            self._np_word("it", "PRP", landmark)
        elif relation in INDEFINITE_RELATIONS and not self._landmark_describable(s.index(landmark.name)):
            j = s.index(landmark.name)
            self.r.open_np(landmark)
            self.r.add(self.choose(["a", "a", "another"]), "DT", "NP")
            self.r.add(self.surface(s.colors[j]), "JJ", "ADJ", Colour(s.colors[j]))
            noun = self.choose(["one", "one", "block"]) if _base(s.categories[j]) == "block" else "one"
            self.r.add(noun, "NN", "NOUN", Category("block" if noun == "block" else "generic"))
            self.r.close_np()
        else:
            self.describe(
                s.index(landmark.name), allow_pronoun=False, allow_relation=False, landmark_mode=True, allow_set=False
            ) or self._force_landmark(s.index(landmark.name))
        if view is not None:
            self.r.add(view[0], view[1], "PP", location)

    def _realise_colour_set_np(self, group: ObjectSet):
        """ "red blocks", "the red ones", "reds": every movable object of one colour."""
        s = self.scene
        colour = s.colors[s.index(group.names[0])]
        r = self.r
        r.open_np(group)
        if self.rng.random() < 0.5:
            r.add("the", "DT", "NP")
        if self.rng.random() < 0.3:
            r.add(colour + "s", "NNS", "ADJ", Colour(colour))
        else:
            r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
            blocks = all(_base(s.categories[s.index(n)]) == "block" for n in group.names)
            noun = self.choose(["blocks", "ones"]) if blocks else "ones"
            r.add(noun, "NNS", "NOUN", Category("block" if noun == "blocks" else "generic"))
        r.close_np()

    def _is_cluster(self, group: ObjectSet) -> bool:
        s = self.scene
        return tuple(sorted(s.index(n) for n in group.names)) in set(spatial_clusters(s))

    def _realise_group_np(self, group: ObjectSet):
        """ "the pair of yellows", "the cluster of green blocks", "the group of greens"."""
        s = self.scene
        colour = s.colors[s.index(group.names[0])]
        r = self.r
        r.open_np(group)
        r.add("the", "DT", "NP")
        noun = self.choose(["pair", "pair"] if len(group.names) == 2 else ["cluster", "group", "bunch", "pile"])
        if len(group.names) > 2 and self.rng.random() < 0.3:
            noun = self.choose(["cluster", "group"])
        r.add(noun, "NN", "NOUN", Category("group"))
        whole = tuple(
            n for n in s.names if s.colors[s.index(n)] == colour and s.movable[s.index(n)] and s.index(n) != s.held
        )
        if len(whole) >= 2 and (len(spatial_clusters(s)) > 1 or self.rng.random() < 0.6):
            r.add("of", "IN", "PP", Location("member_of", ObjectSet(whole)))
            r.open_np(ObjectSet(whole))
            if self.rng.random() < 0.6:
                r.add(
                    colour + "s" if colour != "gray" else self.choose(["grays", "greys"]), "NNS", "ADJ", Colour(colour)
                )
            else:
                r.add(self.surface(colour), "JJ", "ADJ", Colour(colour))
                blocks = all(_base(s.categories[s.index(n)]) == "block" for n in whole)
                noun = self.choose(["blocks", "ones"]) if blocks else "ones"
                r.add(noun, "NNS", "NOUN", Category("block" if noun == "blocks" else "generic"))
            r.close_np()
        r.close_np()

    def _anything_stacked(self) -> bool:
        """Whether some movable object stands on another (then "above" means above)."""
        s = self.scene
        bottoms = s.positions[:, 2] - 0.5 * s.sizes[:, 2]
        return bool(np.any(s.movable & (bottoms > TABLE_TOP_Z + 0.01) & (np.arange(s.count) != s.held)))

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
        options = [
            j
            for j in range(s.count)
            if j not in exclude and j != s.held and s.categories[j] != "person" and self._landmark_describable(j)
        ]
        if support_only:
            options = [j for j in options if s.categories[j] in lexicon.SUPPORT_CATEGORIES]
        if not options:
            return None
        # The table is a frequent destination.
        weights = np.array([1.5 if s.categories[j] == "table" else 1.0 for j in options])
        j = options[int(self.rng.choice(len(options), p=weights / weights.sum()))]
        return j, None


def _base(category: str) -> str:
    return "block" if category == "cube" else ("cup" if category == "mug" else category)
