"""The phrase tree a parse gives: `PhraseNode` (one word phrase lambda_i) and `ParseResult`.

Both are frozen dataclasses; the node kinds (S, NEG, VP, NP, ADJ, NOUN, SEL, PP, AND, MOD, DIST, FRAG) are
listed in parsing.py's module docstring. `parse_result_to_json` gives the compact JSON the CLI prints.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from nltk.tree import Tree


@dataclass(frozen=True)
class PhraseNode:
    """One word phrase lambda_i of the grounding graph.

    Attributes:
        kind: Node kind (S, NEG, VP, NP, ADJ, NOUN, SEL, PP, AND, MOD, DIST, FRAG; see parsing.py).
        words: This phrase's own words (its children's words are not included).
        tags: Their part-of-speech tags.
        token_indices: Position of each own word in the token list of the text.
        children: Child phrases, in word order.
        value: For DIST: the distance in metres if a number was said, else None.
    """

    kind: str
    words: tuple[str, ...] = ()
    tags: tuple[str, ...] = ()
    token_indices: tuple[int, ...] = ()
    children: tuple[PhraseNode, ...] = ()
    value: float | None = None

    def bracketed(self) -> str:
        """Penn-style bracketing, e.g. "(NEG do n't (VP put (NP it) (NP there)))"."""
        parts = [self.kind, *self.words, *(c.bracketed() for c in self.children)]
        return "(" + " ".join(parts) + ")"

    def to_nltk(self) -> Tree:
        """The same tree as an nltk.Tree (own words as leaves, before the children)."""
        return Tree(self.kind, [*self.words, *(c.to_nltk() for c in self.children)])

    def walk(self):
        """This node and all below it, parents before children."""
        yield self
        for child in self.children:
            yield from child.walk()

    def is_partitive(self) -> bool:
        """A PP "of" + a plural noun phrase ("of the two white blocks", "of the red ones")."""
        plural = ("NNS",)
        nouns = [c for c in self.grandchildren() if c.kind == "NOUN"]
        return (
            self.kind == "PP"
            and self.words == ("of",)
            and any(n.tags[-1:] == plural or n.words == ("ones",) for n in nouns)
        )

    def partitive_description(self) -> tuple[PhraseNode, ...]:
        """The phrases describing what a partitive PP ("of the two white blocks") is of, or ()."""
        return self.grandchildren() if self.is_partitive() else ()

    def grandchildren(self) -> tuple[PhraseNode, ...]:
        """The children of this node's children, in word order."""
        return tuple(g for c in self.children for g in c.children)

    def all_token_indices(self) -> tuple[int, ...]:
        return tuple(sorted(i for node in self.walk() for i in node.token_indices))

    def text(self) -> str:
        """The words of this phrase and its children, in the order they were said."""
        return " ".join(self._words_by_index()[i] for i in self.all_token_indices())

    def _words_by_index(self) -> dict[int, str]:
        return {i: w for node in self.walk() for i, w in zip(node.token_indices, node.words)}


@dataclass(frozen=True)
class ParseResult:
    """A parsed text.

    Attributes:
        tokens: The tokens of the text.
        tags: Their tags.
        root: The S node; its children are the clauses.
        unparsed: Indices of tokens that no phrase took (ignored words).
        too_long: True if the text had more than MAX_TOKENS tokens and was not analysed.
        alternatives: Other S trees that differ from `root` in the attachment of one clause's
            prepositional phrase (for a verb whose sense is unknown, and for a place phrase that
            may describe the landmark of the one before it: clause_parser.landmark_attachment).
    """

    tokens: tuple[str, ...]
    tags: tuple[str, ...]
    root: PhraseNode
    unparsed: tuple[int, ...] = ()
    too_long: bool = False
    alternatives: tuple[PhraseNode, ...] = ()

    @property
    def clauses(self) -> tuple[PhraseNode, ...]:
        return self.root.children


def parse_result_to_json(parse: ParseResult) -> str:
    """A compact JSON summary (tokens, tags, bracketed tree), for debugging and the CLI."""
    return json.dumps({"tokens": parse.tokens, "tags": parse.tags, "tree": parse.root.bracketed()})
