"""The attachment pass of parsing.py: one clause's tagged tokens into a NEG/VP phrase tree.

`_ClauseParser(tokens, tags, chunk_of, start, stop, sense_of).parse()` returns the clause's NEG or VP
node (None when the clause has no words worth keeping); `chunk_of` maps a token index to its base
chunk (kind, length) and `sense_of` a verb to its command sense (prepositional phrase attachment is
described in parsing.py). Words it cannot place are collected in `unparsed`; an ambiguous attachment
leaves the other reading in `alternative`. Noun phrases are parsed by the `_NounPhraseParser` mixin
(noun_phrase_parser.py).
"""

from __future__ import annotations

import dataclasses

from dgg_drake.grounding.noun_phrase_parser import _NounPhraseParser
from dgg_drake.grounding.numbers import distance_metres as _distance_metres
from dgg_drake.grounding.parse_words import (
    _INTENSIFIERS,
    _MULTIWORD_PREPOSITIONS,
    _PLACE_SENSES,
    _SIDE_WORDS,
    _SINGLE_PREPOSITIONS,
    _VIEW_PHRASES,
    _is_of_phrase,
)
from dgg_drake.grounding.phrase_tree import PhraseNode


class _ClauseParser(_NounPhraseParser):
    """Cursor-based attachment of one clause's tokens into a NEG/VP tree."""

    def __init__(self, tokens, tags, chunk_of, start, stop, sense_of):
        self.tokens, self.tags, self.chunk_of = tokens, tags, chunk_of
        self.i, self.stop = start, stop
        self.sense_of = sense_of
        self.unparsed: list[int] = []
        self.alternative: PhraseNode | None = None

    # -- helpers -------------------------------------------------------------------------
    def word(self, k=0):
        j = self.i + k
        return self.tokens[j] if j < self.stop else None

    def tag(self, k=0):
        j = self.i + k
        return self.tags[j] if j < self.stop else None

    def take(self, count=1):
        idx = tuple(range(self.i, self.i + count))
        self.i += count
        return idx

    def _take_anchor(self, count, extra_words, children):
        """Takes `count` words and the noun phrase after them (the anchor of "closest to me") into
        extra_words and children; leaves everything as it was if no noun phrase follows."""
        save = self.i
        words = list(self.take(count))
        anchor = self.try_np()
        if anchor is None:
            self.i = save
        else:
            extra_words.extend(words)
            children.append(anchor)

    def node(self, kind, indices, children=(), value=None):
        return PhraseNode(
            kind,
            tuple(self.tokens[j] for j in indices),
            tuple(self.tags[j] for j in indices),
            tuple(indices),
            tuple(children),
            value,
        )

    # -- clause --------------------------------------------------------------------------
    def parse(self) -> PhraseNode | None:
        self.skip_fillers()
        # Politeness: "could you (please) ...", "can you ...", "would you ...".
        if self.tag() == "AUX" and self.word() not in ("do", "does", "did") and self.word(1) == "you":
            self.i += 2
            self.skip_fillers()
        neg_indices = ()
        if self.word() in _INTENSIFIERS and self.chunk_of.get(self.i + 1, ("",))[0] == "NEGP":
            self.i += 1  # "just not in the bowl": "just" only stresses the negation
        if self.i < self.stop and self.chunk_of.get(self.i, ("",))[0] == "NEGP":
            end = self.chunk_of[self.i][1]
            neg_indices = self.take(end - self.i)
            self.skip_fillers()
        elif self.word() in ("do", "does") and self.tag(1) == "VB":
            # Emphatic "do put it there": not a negation; drop the auxiliary.
            self.i += 1
        pre_mods = []
        while self.i < self.stop and self.tag() in ("RB",) and self.tag(1) in ("VB", "RB"):
            pre_mods.append(self.node("MOD", self.take()))
        verb_indices: list[int] = []
        if self.tag() == "VB":
            verb_indices.extend(self.take())
            if self.tag() == "RP" or (
                self.tag() == "DIR" and self.word() in ("up", "down") and self.is_particle_verb(verb_indices)
            ):
                verb_indices.extend(self.take())
            if self.word() == "of" and self.tokens[verb_indices[-1]] == "go":
                verb_indices.extend(self.take())
        object_np, other_nps, pps, mods, dists = None, [], [], list(pre_mods), []
        while self.i < self.stop:
            start = self.i
            tag, word = self.tag(), self.word()
            side = self.object_side_length(object_np, pps, verb_indices)
            if side:
                # "the block at the end of the row closest to you, on my left": the side selects
                # the object among those its place phrases leave, as "the block on my left" does.
                self.i += side[0]
                selector = self.node("SEL", self.take(side[1]))
                object_np = PhraseNode(
                    "NP", object_np.words, object_np.tags, object_np.token_indices, (*object_np.children, selector)
                )
                continue
            if tag in ("UH", "PUNCT", "CC") or word in ("so", "also", "now"):
                self.unparsed_if_meaningful()
                continue
            if tag == "RP" and verb_indices:
                verb_indices.extend(self.take())
                continue
            if (
                word in ("up", "down")
                and verb_indices
                and object_np is not None
                and len(verb_indices) == 1
                and self.is_particle_verb(verb_indices)
                and self.word(1) not in ("to",)
                and not (self.tag(1) == "CD" and self.tag(2) == "UNIT")  # "lift it up 2 inches": a way
            ):
                # Particle shift: "pick the red block up", "set it down on the table".
                verb_indices.extend(self.take())
                continue
            if word == "go" and object_np is not None and [self.tokens[k] for k in verb_indices] == ["let"]:
                verb_indices.extend(self.take())  # "let it go": the verb "let go", its object between
                continue
            if tag == "WRB":
                # "when you get close to the person": keep the condition's prepositional phrase.
                self.i += 1
                while (
                    self.i < self.stop
                    and self.tag() in ("PRP", "VB", "AUX", "RB")
                    and self.word() not in ("close", "near")
                ):
                    self.i += 1
                continue
            chunk = self.chunk_of.get(self.i)
            if chunk is not None and chunk[0] == "DISTP":
                indices = self.take(chunk[1] - self.i)
                dists.append(self.node("DIST", indices, value=_distance_metres([self.tokens[j] for j in indices])))
                continue
            if word in _INTENSIFIERS and self.tag(1) == "LOC":
                self.i += 1  # "put it right there": "right" only stresses "there"
                continue
            direction = None if self.intensified_preposition() else self.try_direction_mod()
            if direction is not None:
                mods.append(direction)
                continue
            pp = self.try_pp()
            if pp is not None:
                pps.append((pp, object_np is not None))
                continue
            if tag == "JJ" and self.tag(1) in ("JJ", "NN", "NNS", "ORD", "JJS"):
                np = self.try_np()  # a noun phrase with no determiner: "red block furthest to my left"
                if np is not None:
                    if object_np is None and not pps:
                        object_np = np
                    else:
                        other_nps.append(np)
                    continue
            if tag in ("RB", "JJ", "DIR") or (tag == "VB" and verb_indices and word in ("upright",)):
                mods.append(self.modifier())
                continue
            np = self.try_np()
            if np is not None:
                if object_np is None and not pps:
                    object_np = np
                else:
                    other_nps.append(np)
                continue
            if tag == "VB" and not verb_indices:
                verb_indices.extend(self.take())
                continue
            if self.i == start:
                self.unparsed.append(self.i)
                self.i += 1
        if not verb_indices and object_np is None and not other_nps and not pps and not mods and not dists:
            if not neg_indices:
                return None
        # Attach prepositional phrases (see the module docstring).
        sense = self.sense_of(self.tokens[verb_indices[0]]) if verb_indices else None
        pronoun_object = object_np is not None and not object_np.children and object_np.tags[:1] in (("PRP",), ("LOC",))
        ambiguous = (
            verb_indices
            and sense is None
            and object_np is not None
            and not pronoun_object
            and any(after and not _is_of_phrase(pp) for pp, after in pps)
        )

        def assemble(destination_last: bool):
            return self.assemble(
                object_np,
                other_nps,
                pps,
                mods,
                dists,
                verb_indices,
                neg_indices,
                destination_last=destination_last,
                pronoun_object=pronoun_object,
            )

        primary = assemble(sense in _PLACE_SENSES or bool(ambiguous))
        if ambiguous:
            # An unknown verb: the grounder tries both attachments and keeps the better grounded one.
            self.alternative = assemble(False)
        else:
            self.alternative = landmark_attachment(primary)
        return primary

    def assemble(
        self,
        object_np,
        other_nps,
        pps,
        mods,
        dists,
        verb_indices,
        neg_indices,
        destination_last: bool,
        pronoun_object: bool,
    ) -> PhraseNode:
        vp_pps, np_pps = [], []
        # A bare "of" never names a destination or a path ("one of the red blocks", "any of the
        # cups"): it always belongs to the noun phrase before it, whatever the verb.
        pps = _of_phrases_into_landmarks(pps)
        after_object = [pp for pp, after in pps if after and not _is_of_phrase(pp)]
        for pp, after in pps:
            if after and object_np is not None and _is_of_phrase(pp):
                np_pps.append(pp)
            elif not after or object_np is None or pronoun_object:
                vp_pps.append(pp)
            elif destination_last and pp is after_object[-1]:
                vp_pps.append(pp)
            else:
                np_pps.append(pp)
        if object_np is not None and np_pps:
            object_np = PhraseNode(
                object_np.kind,
                object_np.words,
                object_np.tags,
                object_np.token_indices,
                object_np.children + tuple(np_pps),
            )
        children = ([object_np] if object_np is not None else []) + other_nps + vp_pps + mods + dists
        children.sort(key=lambda n: min(n.all_token_indices(), default=0))
        vp = self.node("VP", tuple(verb_indices), children)
        if neg_indices:
            return self.node("NEG", neg_indices, [vp])
        return vp

    def object_side_length(self, object_np, pps, verb_indices) -> tuple[int, int] | None:
        """(comma, side tokens) of a side phrase ending the clause after the place phrases of the
        object of a verb that does not place ("grab the blue block in the front row, on my left"),
        or None: it belongs to the object, not to the last landmark (whose own noun phrase takes a
        side phrase it can use: "put it on the plate on my right")."""
        if object_np is None or not pps or not all(after for _, after in pps):
            return None
        comma = 1 if self.word() == "," else 0
        side = self.side_phrase_length(comma, levels=False)
        if not side or self.word(comma + side) not in (None, ",", ".", "please"):
            return None
        if verb_indices and self.sense_of(self.tokens[verb_indices[0]]) in _PLACE_SENSES:
            return None
        return comma, side

    def is_particle_verb(self, verb_indices) -> bool:
        sense = self.sense_of(self.tokens[verb_indices[0]])
        return sense in ("pick_up", "place") and self.tokens[verb_indices[0]] not in ("move",)

    def skip_fillers(self):
        while self.i < self.stop and (
            self.tag() in ("UH", "PUNCT", "CC") or self.word() in ("so", "also", "now") or self.is_interjection_no()
        ):
            self.i += 1

    def is_interjection_no(self) -> bool:
        """ "no, the other one", "no no, that one": an answer, not a negation of the command."""
        return self.word() in ("no", "nope", "nah") and (
            self.tag(1) in ("PUNCT", None) or self.word(1) in ("no", "nope")
        )

    def unparsed_if_meaningful(self):
        if self.tag() not in ("UH", "PUNCT", "CC"):
            self.unparsed.append(self.i)
        self.i += 1

    # -- phrases ------------------------------------------------------------------------------
    def try_direction_mod(self) -> PhraseNode | None:
        """ "left", "to the left", "to your right", "upward" (not followed by "of": that is a PP)."""
        j = self.i
        if (
            self.word() in ("to", "toward", "towards")
            and (self.tag(1) in ("DT", "PRPS"))
            and self.word(2) in _SIDE_WORDS
        ):
            if self.word(3) != "of":
                return self.node("MOD", self.take(3))
            return None
        if self.word() == "to" and self.word(1) in _SIDE_WORDS and self.word(2) != "of":
            return self.node("MOD", self.take(2))
        if self.tag() == "DIR" and self.word(1) != "of":
            count = 1
            if self.word() == "upside" or (self.word() in ("up", "down") and self.word(1) in ("a", "bit")):
                count = 1
            indices = list(self.take(count))
            if self.word() == "down" and self.tokens[j] == "upside":
                indices.extend(self.take())
            return self.node("MOD", tuple(indices))
        return None

    def modifier(self) -> PhraseNode:
        indices = []
        while self.i < self.stop and self.word() in _INTENSIFIERS and self.tag(1) in ("RB", "JJ", "DIR"):
            indices.extend(self.take())
        indices.extend(self.take())
        if self.tokens[indices[-1]] == "upside" and self.word() == "down":
            indices.extend(self.take())
        return self.node("MOD", tuple(indices))

    def intensified_preposition(self) -> bool:
        """An intensifier before a preposition at the cursor ("right next to", "just in front of"):
        the start of a prepositional phrase, not a direction or a manner."""
        if self.word() not in _INTENSIFIERS:
            return False
        self.i += 1
        follows = self.match_preposition() > 0
        self.i -= 1
        return follows

    def match_preposition(self) -> int:
        """Number of tokens of a preposition starting at the cursor (0 if none)."""
        for phrase in _MULTIWORD_PREPOSITIONS:
            n = len(phrase)
            if self.i + n <= self.stop and tuple(self.tokens[self.i : self.i + n]) == phrase:
                return n
        if self.tag() == "IN" or self.word() in _SINGLE_PREPOSITIONS:
            return 1
        return 0

    def try_pp(self) -> PhraseNode | None:
        save = self.i
        lead = []
        while self.word() in _INTENSIFIERS and (
            self.tag() in ("RB", "DIR", "JJ", "JJS") or self.intensified_preposition()
        ):
            lead.extend(self.take())
        n = self.match_preposition()
        if n == 0:
            self.i = save
            return None
        prep = lead + list(self.take(n))
        np = self.try_np()
        if np is None:
            # A preposition with no noun phrase: "put it on" -- no PP.
            self.i = save
            return None
        if self.tokens[prep[-1]] == "between" and self.word() == "and":
            np = self.conjoined(np)  # "between the plate and the bowl": one landmark of two
        return self.node("PP", tuple(prep) + self.take(self.view_length()), [np])

    def conjoined(self, first: PhraseNode) -> PhraseNode:
        """ "the plate and the bowl" after "between": an AND node over the two noun phrases (its
        grounding is the set of their two objects), or `first` alone if no noun phrase follows."""
        save = self.i
        conjunction = self.take()
        second = self.try_np()
        if second is None:
            self.i = save
            return first
        return self.node("AND", conjunction, [first, second])

    def view_length(self) -> int:
        """Tokens of a whose-view afterthought at the cursor (", from where I'm standing"), or 0:
        it joins the relation or selector before it."""
        k = 1 if self.word() == "," else 0
        for phrase in _VIEW_PHRASES:
            n = len(phrase)
            if self.i + k + n <= self.stop and tuple(self.tokens[self.i + k : self.i + k + n]) == phrase:
                return k + n
        return 0


def _of_phrases_into_landmarks(pps: list[tuple[PhraseNode, bool]]) -> list[tuple[PhraseNode, bool]]:
    """A bare "of" said right after another prepositional phrase belongs to that phrase's landmark,
    the noun phrase just before it ("to my left of the red block at my left end | of the row
    closest to you"), not to the clause's object."""
    out: list[tuple[PhraseNode, bool]] = []
    for pp, after in pps:
        if out and _is_of_phrase(pp) and not _is_of_phrase(out[-1][0]) and out[-1][0].children:
            previous, previous_after = out[-1]
            *head, landmark = previous.children
            end = max(previous.all_token_indices(), default=-2)
            if landmark.kind == "NP" and end + 1 == min(pp.all_token_indices(), default=-1):
                landmark = dataclasses.replace(landmark, children=(*landmark.children, pp))
                out[-1] = (dataclasses.replace(previous, children=(*head, landmark)), previous_after)
                continue
        out.append((pp, after))
    return out


def landmark_attachment(clause: PhraseNode) -> PhraseNode | None:
    """The reading of a clause whose last two place phrases follow each other ("put it on the plate
    beside the blue block", "on top of the green block near me") with the second one describing the
    first one's landmark (the plate that is beside the blue block) instead of a second place of the
    verb; None when the clause has no such pair. The grounder keeps the better grounded reading."""
    vp = clause.children[0] if clause.kind == "NEG" else clause
    if vp.kind != "VP":
        return None
    pps = [c for c in vp.children if c.kind == "PP"]
    if not pps or vp.children[-1] is not pps[-1]:
        return None
    second = pps[-1]
    if len(pps) >= 2:
        first = pps[-2]
    else:
        # "put the small blue block on the plate near me": the object's last place phrase is the
        # destination, described by the place phrase after it.
        objects = [c for c in vp.children if c.kind == "NP" and c.children and c.children[-1].kind == "PP"]
        if not objects:
            return None
        first = objects[0].children[-1]
        emptied = dataclasses.replace(objects[0], children=objects[0].children[:-1])
        children = [emptied if c is objects[0] else c for c in vp.children]
        vp = dataclasses.replace(vp, children=_in_word_order((*children, first)))
    landmark = first.children[0] if len(first.children) == 1 else None
    if landmark is None or landmark.kind != "NP" or not landmark.children:
        return None  # "it", "me", "there" and pairs ("between A and B") are not described further
    if max(first.all_token_indices()) + 1 != min(second.all_token_indices()):
        return None
    described = dataclasses.replace(landmark, children=(*landmark.children, second))
    nested = dataclasses.replace(first, children=(described,))
    children = tuple(nested if c is first else c for c in vp.children if c is not second)
    vp = dataclasses.replace(vp, children=children)
    return dataclasses.replace(clause, children=(vp,)) if clause.kind == "NEG" else vp


def _in_word_order(nodes) -> tuple[PhraseNode, ...]:
    return tuple(sorted(nodes, key=lambda n: min(n.all_token_indices(), default=0)))
