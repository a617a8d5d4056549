"""Location phrases of the corpus's noun phrases: spatial relations to a landmark, table regions,
groups and rows of objects, and the landmarks they name ("the cup next to the bowl", "the block in
the corner", "the pair of yellows").

`_LocationWriter` is a mixin of `ReferringWriter` (referring.py) and is not used alone: it reads the
writer's scene (`self.scene`), random generator (`self.rng`), word choice (`self.choose`) and
`self.describe` (for landmarks). `_choose_*` return a Location that singles out the target (or None);
`_realise_*` return the (words, tags) of a phrase; `landmark_ref` an (index, _Ref) or None.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus.reference import _base, _Ref
from dgg_drake.grounding.corpus.samples import _PREP_TAGS, TABLE_TOP_Z, _tags_for
from dgg_drake.grounding.groundings import (
    Agent,
    Category,
    Colour,
    Grounding,
    Location,
    ObjectGrounding,
    ObjectSet,
    Region,
)
from dgg_drake.grounding.scene_geometry import (
    location_scores,
    outside_gap,
    relation_scores,
    spatial_clusters,
)
from dgg_drake.grounding.table_regions import region_membership

INDEFINITE_RELATIONS = frozenset({"touching", "next_to", "near"})
"""Relations whose landmark may be any object of a kind ("the yellow block touching a green one")."""


TOUCH_GAP_M = 0.005
"""The corpus calls two objects touching when their footprints are at most this far apart [m]."""


class _LocationWriter:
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
