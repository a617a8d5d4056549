"""The noun-phrase half of the clause parser: noun phrases, their selectors, regions, rows and relative clauses.

`_NounPhraseParser` is a mixin of `clause_parser._ClauseParser` and not used alone: its methods move
the same cursor (`self.i` over `self.tokens` / `self.tags` up to `self.stop`) with the clause
parser's `word`, `tag`, `take`, `node` and `try_pp`. `try_np` returns an NP node (or None, the cursor
where it was); the rest are its look-ahead tests (lengths in tokens from the cursor, 0 for none).
"""

from __future__ import annotations

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.parse_words import (
    _ALONE_PHRASES,
    _ANCHOR_SELECTORS,
    _COMPARATIVES,
    _GROUP_NOUNS,
    _INTENSIFIERS,
    _LEVEL_WORDS,
    _LOCATIVE_VERBS,
    _OWNER_NOUNS,
    _REGION_NOUNS,
    _REGION_WORDS,
    _RELATIVE_PRONOUNS,
    _ROW_SELECTOR_WORDS,
    _SEL_POST_PREPS,
    _SIDE_WORDS,
    _SIZE_ADJECTIVES,
    _TABLE_WORDS,
    _is_plural_colour,
)
from dgg_drake.grounding.phrase_tree import PhraseNode


class _NounPhraseParser:
    def try_np(self) -> PhraseNode | None:
        tag = self.tag()
        if tag is None:
            return None
        if tag in ("PRP",) or tag == "LOC":
            return self.np_post_modifiers(self.node("NP", self.take()), None, pronoun=True)
        own, adjs, nouns, sel, sides = [], [], [], [], []
        start = self.i
        while self.i < self.stop:
            t, w = self.tag(), self.word()
            owner = self.owner_length() if not (own or adjs or nouns or sel) else 0
            if w in _LOCATIVE_VERBS and (own or adjs or nouns or sel):
                break  # "the one sitting left of the bowl"
            if not (nouns or sel or sides) and self.corner_sides_length():
                # "the back left corner", "the left corner": each side word selects the corner's side.
                sides.extend(self.node("SEL", self.take()) for _ in range(self.corner_sides_length()))
            elif owner > 1:
                own.extend(self.take(owner))  # "the robot's leftmost block"
            elif t in ("DT", "PRPS") or (t == "CD" and not nouns):
                if adjs or nouns or (sel and t != "CD"):
                    break
                own.extend(self.take())
            elif not nouns and w in _REGION_WORDS and self.is_region_head():
                nouns.extend(self.take())
                while self.word() in _REGION_NOUNS:
                    nouns.extend(self.take())
            elif (
                t in ("ORD", "JJS")
                or (t == "JJ" and w in _SIZE_ADJECTIVES)
                or (w in ("top", "bottom") and self.tag(1) in ("JJ", "NN", "NNS"))
                or (w in _ROW_SELECTOR_WORDS and self.word(1) in lexicon.ROW_NOUNS)
            ) and not nouns:
                # Size adjectives select by size among the objects the rest describes
                # ("the small red one" of two red ones), like superlatives.
                sel.extend(self.take())
            elif t == "JJ" and not nouns:
                adjs.append(self.node("ADJ", self.take()))
            elif t in ("NN", "NNS", "JJ") and not nouns and _is_plural_colour(w):
                adjs.append(self.node("ADJ", self.take()))  # "the greens", "the pair of yellows"
            elif t in ("NN", "NNS") or (w in lexicon.ROW_NOUNS and not nouns):
                nouns.extend(self.take())
            elif w == "one" and not nouns:
                nouns.extend(self.take())
            else:
                break
        if self.i == start:
            return None
        if (
            nouns
            and self.tokens[nouns[-1]] in _REGION_WORDS | _REGION_NOUNS
            and self.word() == "of"
            and (self.word(1) in _TABLE_WORDS or (self.tag(1) == "DT" and self.word(2) in _TABLE_WORDS))
        ):
            # "the back of the table", "the middle of the desk": the table is the region's own
            # (its words belong to no phrase: "table" would pull the phrase to the table itself).
            self.i += 2 if self.word(1) in _TABLE_WORDS else 3
        group_of = None
        if nouns and self.tokens[nouns[-1]] in _GROUP_NOUNS and self.word() == "of":
            group_of = self.try_pp()  # "the pair of yellows": the "of" phrase says what the group is of
        sel_node = self.node("SEL", tuple(sel)) if sel else None
        noun_node = self.node("NOUN", tuple(nouns)) if nouns else None
        # "one of ..." -> "one" is the NP's own word, not a noun.
        if noun_node is not None and noun_node.words == ("one",) and not own and not adjs and self.word() == "of":
            own, noun_node = list(nouns), None
        np = self.node("NP", tuple(own))
        pieces = (
            ([sel_node] if sel_node else [])
            + sides
            + adjs
            + ([noun_node] if noun_node else [])
            + ([group_of] if group_of else [])
        )
        np = PhraseNode("NP", np.words, np.tags, np.token_indices, tuple(pieces))
        return self.np_post_modifiers(np, sel_node)

    def corner_sides_length(self, k: int = 0) -> int:
        """Tokens of one or two side words ("left", "back left", "bottom right") right before a
        corner noun at cursor + k; 0 if none."""
        for n in (1, 2):
            words = [self.word(k + j) for j in range(n)]
            if all(w in _SIDE_WORDS | _LEVEL_WORDS for w in words) and self.word(k + n) in ("corner", "corners"):
                return n
        return 0

    def owner_length(self, k: int = 0) -> int:
        """Tokens of a possessor at cursor + k: "your"/"my" (1), "the robot 's" (3), "robot 's" (2); else 0."""
        if self.tag(k) == "PRPS":
            return 1
        if self.word(k) in _OWNER_NOUNS and self.word(k + 1) == "'s":
            return 2
        if self.tag(k) == "DT" and self.word(k + 1) in _OWNER_NOUNS and self.word(k + 2) == "'s":
            return 3
        return 0

    def is_region_head(self) -> bool:
        """A table-region word at an NP head: "the back", "the far side", "the left edge", "the
        middle of the table" (not "the middle block", "the left of the cup")."""
        nxt = self.word(1)
        if nxt in lexicon.ROW_NOUNS:
            return False  # "the back row" is a row
        if nxt in _REGION_NOUNS:
            return True
        if self.word() in ("middle", "center", "centre", "top", "bottom"):
            return (
                nxt == "of"
                and (self.word(2) in _TABLE_WORDS or self.word(3) in _TABLE_WORDS)
                or (self.word() in ("top", "bottom") and self.tag(1) not in ("NN", "NNS", "JJ"))
            )
        if self.word() in _REGION_NOUNS:
            return True
        if nxt == "of":
            return self.word(2) in _TABLE_WORDS or self.word(3) in _TABLE_WORDS
        return self.tag(1) not in ("NN", "NNS", "JJ", "ORD", "JJS") and self.word() not in ("far", "near")

    def side_phrase_length(self, k: int = 0, levels: bool = True) -> int:
        """Tokens of "[prep] <owner> [far] <side>" at cursor + k ("from my right", "on the far
        left", "from the robot's left"), not followed by "of"; 0 if none. With `levels`, also an
        end of a stack ("from the bottom of the stack", "on top"); not after a superlative with
        an anchor ("farthest from the bottom": the bottom is where it is measured from)."""
        if self.word(k) not in _SEL_POST_PREPS or self.word(k) == "in" and self.word(k + 1) == "front":
            return 0  # "in front of the far row" is a relation, not "from the front"
        j = k + 1
        owner = self.owner_length(j) or (1 if self.tag(j) == "DT" else 0)
        j += owner
        if self.word(j) in ("far", "very"):
            j += 1
        if (
            self.word(j) in _SIDE_WORDS
            and self.word(j + 1) == "end"
            and (self.word(j + 2) in (",", None) or self.row_follows(j + 3))
        ):
            return j + 2 - k  # "at my left end (of the row)": the first from that side
        if self.corner_sides_length(j):
            return 0  # "in the back left corner" is a place, not "at the back"
        if (
            self.word(j) in _SIDE_WORDS
            and (self.word(j + 1) != "of" or self.row_follows(j + 2))
            and self.word(j + 1) not in _REGION_NOUNS
            and self.word(j + 1) not in lexicon.ROW_NOUNS
        ):
            return j + 1 - k  # "from my right" ("... of the back row": counted in the row)
        if (
            levels
            and self.word(j) in _LEVEL_WORDS
            and owner <= 1
            and (
                (self.word(j + 1) in ("of", "in", "from") and self.stack_follows(j + 2))
                or (self.word(j + 1) != "of" and (owner == 0 or self.word(k) == "from"))
            )
        ):
            # "second from the bottom (of the stack)", "the red block on top"; "the block at the
            # top" alone stays a place on the table (a region the model reads).
            return j + 1 - k
        return 0

    def stack_follows(self, k: int) -> bool:
        """A stack noun phrase at cursor + k ("stack", "the tall stack", "a tower")."""
        return any(self.word(k + j) in lexicon.STACK_NOUNS for j in range(3))

    @staticmethod
    def counts_from_a_side(sel_node: PhraseNode) -> bool:
        """Whether a selector before the noun counts from a side ("leftmost", "third", "top"), so a
        view phrase after the noun says whose side; a size or "only" has no side ("the big box, from
        my side": the view is the relation's)."""
        return any(
            w.endswith("most") or w in _SIDE_WORDS or w in ("top", "bottom") or t == "ORD"
            for w, t in zip(sel_node.words, sel_node.tags)
        )

    def row_follows(self, k: int) -> bool:
        """A row noun phrase at cursor + k ("row", "the row", "the front row")."""
        return any(self.word(k + j) in lexicon.ROW_NOUNS for j in range(3))

    def np_post_modifiers(self, np: PhraseNode, sel_node: PhraseNode | None, pronoun: bool = False) -> PhraseNode:
        """Selector continuations after the head ("from your right", "closest to me"), then
        relative clauses ("that is next to the plate", "which isn't near the cup", "sitting left
        of the bowl"), each a child of the noun phrase."""
        children = list(np.children)
        sel_extra, sel_children = [], []
        if not pronoun and not self.row_already_selected(np, sel_node):
            side = self.side_phrase_length(levels=sel_node is None or sel_node.words[-1] not in _ANCHOR_SELECTORS)
            if side:
                # "second ... from your right", "the block on your left", "the one on the far right"
                sel_extra.extend(self.take(side))
            elif (
                self.word() in ("on", "at", "in")
                and self.tag(1) in ("DT",)
                and self.tag(2) in ("JJS",)
                and self.tag(3) not in ("NN", "NNS", "JJ")
                and (self.word(3) != "of" or self.row_follows(4))
                and not self.corner_sides_length(2)
            ):
                # "the block on the leftmost", "the one in the middle (of the row)"
                sel_extra.extend(self.take(3))
            elif self.tag() in ("JJS", "ORD"):
                self.selector_continuation(sel_extra, sel_children)
            if (
                sel_node is not None
                and not sel_extra
                and sel_node.words[-1] in _ANCHOR_SELECTORS
                and self.word() in ("to", "from")
            ):
                # "the closest block to me"
                self._take_anchor(1, sel_extra, sel_children)
        if sel_extra or (sel_node is not None and self.counts_from_a_side(sel_node)):
            sel_extra.extend(self.take(self.view_length()))  # "the leftmost cup from your point of view"
        if sel_extra or sel_children:
            if sel_node is not None:
                indices = sel_node.token_indices + tuple(sel_extra)
                new_sel = self.node("SEL", indices, sel_children)
                children = [new_sel if c is sel_node else c for c in children]
            else:
                children.append(self.node("SEL", tuple(sel_extra), sel_children))
        for count in range(3):
            if pronoun and self.word() in _INTENSIFIERS:
                break  # "put it right next to the box": the place is the verb's, not a clause of "it"
            relative = self.try_relative(conjoined=count > 0)
            if relative is None:
                break
            children.extend(relative)
        return PhraseNode("NP", np.words, np.tags, np.token_indices, tuple(children))

    @staticmethod
    def row_already_selected(np: PhraseNode, sel_node: PhraseNode | None) -> bool:
        """Whether the noun phrase is a row its selector singles out ("the front row", "the
        middle line"): a side phrase after it ("in the front row on my left") then selects the
        object in the row, not the row."""
        nouns = [c for c in np.children if c.kind == "NOUN"]
        return (
            sel_node is not None
            and bool(nouns)
            and nouns[-1].words[-1] in lexicon.ROW_NOUNS
            and all(w in _ROW_SELECTOR_WORDS or w == "middle" for w in sel_node.words)
        )

    def selector_continuation(self, extra: list, children: list) -> None:
        """A selector after the head or in a relative clause: "closest to me", "second closest to
        you", "furthest from the cup", "third from my left", "farthest to the left", "biggest"."""
        while self.tag() in ("ORD", "JJS") or (self.word() in _COMPARATIVES and self.word(1) in ("to", "from")):
            extra.extend(self.take())
        last = self.tokens[extra[-1]] if extra else ""
        side = self.side_phrase_length(levels=last not in _ANCHOR_SELECTORS)
        if side:
            extra.extend(self.take(side))
        elif self.word() in _SIDE_WORDS and last in _ANCHOR_SELECTORS:
            extra.extend(self.take())  # "farthest left"
        elif self.word() in ("to", "from"):
            self._take_anchor(1, extra, children)
        elif last in _ANCHOR_SELECTORS and self.tag() in ("DT", "PRPS", "PRP"):
            self._take_anchor(0, extra, children)  # "the cup nearest the plate"

    def alone_phrase_length(self) -> int:
        """Tokens of "on its own", "by itself", "off by itself", "all alone", "alone" at the cursor."""
        for phrase in _ALONE_PHRASES:
            n = len(phrase)
            if tuple(self.tokens[self.i : self.i + n]) == phrase and self.i + n <= self.stop:
                return n
        return 0

    def try_relative(self, conjoined: bool = False) -> tuple[PhraseNode, ...] | None:
        """A (reduced) relative clause after a noun phrase, as PP, SEL or ADJ children whose own
        words start with the clause's words ("that is n't", "which is", "sitting"): "the block
        that is next to the plate", "the one sitting left of the bowl", "the red block not near
        the cup", "the block that is closest to you", "the cup which is not red or blue" (one ADJ
        per colour: "which is not red", "or blue"). `conjoined`: the noun phrase already has a
        relative clause, so a second one may follow "and" ("that is not near the cup and is
        closest to me", "... and not in the front row"); the "and" (and an "is") is in no node. Leaves the
        cursor unchanged if there is none."""
        save = self.i
        lead = []
        relative = False
        if conjoined and self.word() == "and" and (self.word(1) in _RELATIVE_PRONOUNS or self.tag(1) in ("BE", "NEG")):
            self.i += 1
            if self.tag() == "BE":  # "and is closest to me": the relative pronoun not said again,
                self.i += 1  # and "is" alone there no lead the corpus says ("that is closest")
                relative = True
        if self.word() == "," and (self.word(1) in _RELATIVE_PRONOUNS or self.word(1) in _LOCATIVE_VERBS):
            lead.extend(self.take())
        if self.word() in _RELATIVE_PRONOUNS and (
            self.tag(1) in ("BE", "NEG", "AUX") or self.word(1) in _LOCATIVE_VERBS or self.tag(1) in ("IN", "JJS")
        ):
            lead.extend(self.take())
            relative = True
            if self.tag() == "AUX" and self.tag(1) == "NEG":
                lead.extend(self.take())  # "that does n't sit ..."
            if self.tag() == "BE":
                lead.extend(self.take())
        if self.tag() == "NEG" and (relative or self.match_preposition() == 0):
            lead.extend(self.take())
        while self.word() in _LOCATIVE_VERBS or (self.word() in _INTENSIFIERS and self.tag(1) in ("IN", "JJS", "DIR")):
            lead.extend(self.take())
        if not lead and not relative:
            alone = self.alone_phrase_length()
            if alone:
                return (self.node("SEL", self.take(alone)),)
            self.i = save
            return None
        alone = self.alone_phrase_length()
        if alone:
            return (self.node("SEL", tuple(lead) + self.take(alone)),)  # "that is on its own", "by itself"
        if (
            (relative or "NEG" in (self.tags[j] for j in lead))
            and self.is_attribute_adjective(0)
            and self.match_preposition() == 0  # "which is located close to the crate": a place
        ):
            # "which is not red", "that 's not red or blue", "that is green": what the object's
            # colour is (or is not) said in a clause.
            adjectives = [self.node("ADJ", tuple(lead) + self.take())]
            while self.word() in ("or", "nor") and self.is_attribute_adjective(1):
                adjectives.append(self.node("ADJ", self.take(2)))
            return tuple(adjectives)
        if (
            self.tag() in ("JJS", "ORD")
            or (self.tag() == "DT" and self.tag(1) in ("JJS", "ORD"))
            or (self.word() in _COMPARATIVES and self.word(1) in ("to", "from"))
        ):
            if self.tag() == "DT":
                lead.extend(self.take())
            extra, children = [], []
            self.selector_continuation(extra, children)
            return (self.node("SEL", tuple(lead + extra), children),)
        pp = self.try_pp()
        if pp is None:
            self.i = save
            return None
        return (self.node("PP", tuple(lead) + pp.token_indices, pp.children),)

    def is_attribute_adjective(self, k: int) -> bool:
        """An adjective at cursor + k that says what an object is (a colour word, not a size or
        a selector), ending the phrase: not "red block" (a new noun phrase)."""
        word = self.word(k)
        if word is None or word in _SIZE_ADJECTIVES:
            return False
        is_adjective = self.tag(k) == "JJ" or word in lexicon.COLORS
        if self.word(k + 1) in ("or", "nor"):
            return is_adjective
        return is_adjective and self.tag(k + 1) not in ("NN", "NNS", "JJ") and self.word(k + 1) != "one"
