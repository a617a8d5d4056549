"""From a command string to the phrase tree of the Dynamic Grounding Graph.

The paper parses with NLTK; NLTK's downloadable models cannot be used here (no network), so this
module uses only what NLTK offers with no data:

1. `tokenize` (tagging.py): NLTK's `NLTKWordTokenizer` (rule based) after lower-casing and splitting "20cm"
   (not "4th").
2. `Tagger` (tagging.py): NLTK's averaged `PerceptronTagger(load=False)`, trained on the tagged sentences our own
   corpus generator writes (`corpus/`), in a coarse tag set made for this grammar
   (`lexicon.TAGS`). Closed-class words (determiners, prepositions, pronouns, ...) always get their
   lexicon tag. The weights are stored as JSON in the model directory.
3. `Parser`: NLTK's `RegexpParser` chunks the tag sequence into base phrases (negation, verb group,
   distance, ...), then a small deterministic attachment pass builds the tree (clause_parser.py,
   noun_phrase_parser.py; the structure words they use are in parse_words.py).

The tree (phrase_tree.py: one `PhraseNode` per word phrase lambda_i of the paper) has these node kinds:

    S     the whole text; children: one node per clause (clauses split at "and"/"but"/"then"/",")
    NEG   negation ("don't", "do not", "never"); child: the VP it negates (paper Fig. 3b)
    VP    verb + particle ("pick up", "set ... down"); words may be empty for a bare noun phrase
          ("the green block next to the cup" means pick it up). Children: NP, PP, MOD, DIST.
    NP    a noun phrase's own words (determiners, pronoun, number, possessor: "the", "it", "the
          two", "there", "the robot 's", "the other"); children: ADJ, NOUN, SEL, PP (modifiers)
    ADJ   one prenominal adjective ("green", "crimson", or a plural colour: "the greens"), or a
          colour said in a relative clause, one ADJ per colour ("which is not red", "or blue")
    NOUN  the head noun(s) ("block", "soda can", "ones", a table region: "edge", "left side",
          "middle" of "the middle of the table", a group: "pair", "cluster", a row: "row", "line")
    SEL   a selector: superlative / ordinal / size adjective with its side and perspective
          ("second ... from your right", "leftmost", "only", "lone", "small", "furthest to my
          left", "closest to" + an anchor NP child), also in a relative clause ("that is the
          second closest to you") and with a whose-view afterthought ("from your point of view");
          "at my left end" (of a row); "front", "back", "far" before a row noun ("the front row")
    PP    a preposition ("on", "next to", "just in front of", "touching", "surrounded by"); child:
          its NP, or after "between" an AND of two ("between the plate and the bowl"). A
          relative clause ("that is next to", "which isn't near", "sitting left of", "not by")
          is a PP whose own words start with the clause's words; a negation among them offers
          the negated locations too. "the pair of yellows" keeps its "of" phrase.
    MOD   an adverb / direction / orientation ("slowly", "left", "to my left", "upright")
    AND   two noun phrases joined by "and" (their two objects, or an object and an agent)
    DIST  a distance or amount ("20 cm", "10 inches", "half a metre", "a little"); value in metres
    FRAG  fallback for text with no verb and no noun phrase: all its words

Attachment of a prepositional phrase after the object ("put the cup on the table" vs "pick up the
block on the table"): after a verb of placing or moving, the last such PP is the destination (child
of the VP) and earlier ones modify the object; after any other verb all of them modify the object.
The verb's sense is looked up among the training verbs and, for a verb never seen, taken as the
sense whose seed words are most similar by GloVe.

Word lists here decide structure only (which words form a relative clause, a region noun, a
selector); what each phrase means is left to the learned factors. "no," at the start of a clause is
an answer ("no, the other one"), not a negation.

Parsing never raises for any string: text it cannot analyse becomes FRAG nodes.
"""

from __future__ import annotations

from nltk.chunk import RegexpParser
from nltk.tree import Tree

from dgg_drake.grounding.clause_parser import _ClauseParser
from dgg_drake.grounding.group_selectors import hoist_group_selectors
from dgg_drake.grounding.parse_words import _CHUNK_GRAMMAR, _CHUNK_TAGS, _COMMAND_WORD_SENSES
from dgg_drake.grounding.phrase_tree import ParseResult, PhraseNode, parse_result_to_json
from dgg_drake.grounding.tagging import OPEN_CLASS_TAGS, Tagger, tokenize

__all__ = [
    "MAX_TOKENS",
    "OPEN_CLASS_TAGS",
    "ParseResult",
    "Parser",
    "PhraseNode",
    "Tagger",
    "parse_result_to_json",
    "tokenize",
]

MAX_TOKENS = 150
"""Longer input is not parsed (it is reported as not understood); keeps the worst case bounded."""


class Parser:
    """Builds the phrase tree of a command (see the module docstring for the node kinds).

    Args:
        tagger: A trained Tagger.
        verb_sense: Optional function word -> command sense (e.g. "place") for verbs that are not
            training verbs; used only to attach a prepositional phrase (see module docstring).
    """

    def __init__(self, tagger: Tagger, verb_sense=None):
        self._tagger = tagger
        self._verb_sense = verb_sense
        self._chunker = RegexpParser(_CHUNK_GRAMMAR)

    def parse(self, text: str) -> ParseResult:
        """The phrase tree of `text`. Never raises for a str (non-str -> ValueError)."""
        tokens = tokenize(text)
        if len(tokens) > MAX_TOKENS:
            frag = PhraseNode("FRAG", tuple(tokens[:MAX_TOKENS]), ("UH",) * MAX_TOKENS, tuple(range(MAX_TOKENS)))
            return ParseResult(
                tuple(tokens),
                ("UH",) * len(tokens),
                PhraseNode("S", children=(frag,)),
                unparsed=tuple(range(len(tokens))),
                too_long=True,
            )
        tags = self._tagger.tag(tokens)
        return self.parse_tagged(tokens, tags)

    def parse_tagged(self, tokens: list[str], tags: list[str]) -> ParseResult:
        """The phrase tree of already tagged tokens."""
        chunk_of = self._chunk_spans(tokens, tags)
        clauses, unparsed, alternatives = [], [], []
        for start, stop in self._clause_spans(tokens, tags):
            state = _ClauseParser(tokens, tags, chunk_of, start, stop, self._sense_of)
            node = state.parse()
            unparsed.extend(state.unparsed)
            if node is not None:
                node = hoist_group_selectors(node)
                if state.alternative is not None:
                    alternatives.append((len(clauses), hoist_group_selectors(state.alternative)))
                clauses.append(node)
        if not clauses:
            clauses = [PhraseNode("FRAG", tuple(tokens), tuple(tags), tuple(range(len(tokens))))]
            unparsed = list(range(len(tokens)))
        variants = []
        for position, alternative in alternatives:
            changed = list(clauses)
            changed[position] = alternative
            variants.append(PhraseNode("S", children=tuple(changed)))
        return ParseResult(
            tuple(tokens),
            tuple(tags),
            PhraseNode("S", children=tuple(clauses)),
            unparsed=tuple(sorted(set(unparsed))),
            alternatives=tuple(variants),
        )

    def _sense_of(self, verb: str) -> str | None:
        sense = _COMMAND_WORD_SENSES.get(verb)
        if sense is None and self._verb_sense is not None:
            sense = self._verb_sense(verb)
        return sense

    def _chunk_spans(self, tokens, tags) -> dict[int, tuple[str, int]]:
        """token index -> (chunk label, end index) for the chunker's base phrases starting there."""
        if not tokens or _CHUNK_TAGS.isdisjoint(tags):
            return {}
        tree = self._chunker.parse(list(zip(range(len(tokens)), tags)))
        spans, position = {}, 0
        for item in tree:
            if isinstance(item, Tree):
                spans[position] = (item.label(), position + len(item))
                position += len(item)
            else:
                position += 1
        return spans

    @staticmethod
    def _clause_spans(tokens, tags) -> list[tuple[int, int]]:
        """Split at "and"/"but"/"then"/"," where a new verb phrase begins."""
        boundaries, start, i = [], 0, 0
        n = len(tokens)
        while i < n:
            if tags[i] in ("CC", "PUNCT"):
                j = i
                while j < n and (tags[j] in ("CC", "PUNCT", "UH") or tokens[j] in ("so", "also", "now")):
                    j += 1
                starts_clause = j < n and (
                    tags[j] in ("VB", "NEG", "AUX", "WRB")
                    or (tags[j] == "RB" and j + 1 < n and tags[j + 1] in ("VB", "NEG"))  # ", just not in the bowl"
                )
                ends_text = j >= n
                if starts_clause and _continues_negated_relative(tokens, tags, start, i, j):
                    starts_clause = False
                if starts_clause or ends_text:
                    if i > start:
                        boundaries.append((start, i))
                    start = j
                    i = j
                    continue
            i += 1
        if start < n:
            boundaries.append((start, n))
        return boundaries


def _continues_negated_relative(tokens, tags, start: int, conjunction: int, after: int) -> bool:
    """Whether "and not <preposition> ..." at `after` is a second negated relative clause of a noun
    phrase in the clause begun at `start` ("the block that is not in the middle row and not in the
    front row"), not a clause of what not to do ("put it on the plate and not on the book")."""
    if tokens[conjunction] != "and" or after != conjunction + 1 or tags[after] != "NEG":
        return False
    if after + 1 >= len(tokens) or tags[after + 1] != "IN":
        return False
    return any(tokens[k] in ("that", "which") and "NEG" in tags[k + 1 : k + 3] for k in range(start, conjunction))
