"""Selector phrases of the corpus's noun phrases: superlatives, ordinals, sizes, "only", their sides,
perspectives and anchors ("the second block from your left", "the cup closest to me").

`_SelectionWriter` is a mixin of `ReferringWriter` (referring.py) and is not used alone: it reads the
writer's scene (`self.scene`), random generator (`self.rng`) and word choice (`self.choose`,
`self.surface`). `_choose_select` returns a Select that singles out the target (or None);
`_realise_*` return the (words, tags) of a phrase.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.candidates import NTH_DISTANCE, RANKS
from dgg_drake.grounding.groundings import SIZE_KINDS, Agent, Region, Select
from dgg_drake.grounding.scene_geometry import CLEAR_MARGIN_M, CLUSTER_DISTANCE_M, select_satisfaction, select_values


class _SelectionWriter:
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
        margin = CLEAR_MARGIN_M.get(select.kind, 0.05)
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
