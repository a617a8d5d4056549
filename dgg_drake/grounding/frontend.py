"""The language front end: what a person typed -> what the parser reads, and a report of what changed.

    front_end = FrontEnd(known_words, frequent_words)      # built once (a spelling index)
    reading = front_end.read("could you please, um, pik up the yelow block?", scene_words)
    reading.normalized    # "pick up the yellow block"
    reading.corrections   # (Correction("pik", "pick"), Correction("yelow", "yellow"))

`FrontEnd.read` only rewrites text into the plain imperative sentences the corpus generator writes;
it never decides a grounding (which command, which object): the learned factors do that on the
text it returns. It handles:

* junk: control and format characters, Unicode line separators, curly quotes; over MAX_WORDS words is refused;
* sentences: split at . ! ? ; -- a set-up sentence before the command ("There are three green
  blocks near you. Take the middle one.", "You know the big box? ...", and a "Not those." after
  it) is kept as `context`, and what it describes is written into the command
  (setup_sentences.py: "take the middle green block", "that red block" -> "the red block right
  next to the cup", "next to it" -> "next to the big box");
* counting out loud (counting.py): "In the one closer to you, count the red ones from my left.
  Pick up the third." -> "pick up the third red block from my left in the row closer to you";
  "look at the row ..." likewise; a terse list ("green, my left end, row closest to me",
  terse_lists.py) as one noun phrase; where a thing goes ("that one can go on the plate",
  goes_phrases.py) as a placement;
* discourse (discourse.py): a noun phrase said before the pronoun that takes it ("the red block,
  yeah that one, could you grab it" -> "grab the red block"), appositions and remarks ("grab the
  block, the one by the plate"; "the cup is full, so put it down slowly"), fragments ("on the
  plate" -> "put it on the plate", "not on the book", "up a bit" -> "move a bit up", "slower"),
  "put it down" with no place (-> on the table), a correction of the previous line's noun phrase
  ("no, not the bowl, the plate"), and a "don't" clause said before what to do instead;
* discourse fillers ("um", "okay so", "yeah,"), politeness ("please", "when you get a chance",
  "if it's not too much trouble", "for me", "thanks") and request wrappers ("could you", "I need
  you to", "would you mind putting" -> "put"), questions as requests ("can you hand me the cup?"),
  and the request frames "get/hand/bring/give me X", "I want/need X" (-> the noun phrase X, which
  the model reads as a request for X, as it reads any bare noun phrase);
* apostrophe-less contractions ("dont", "lets", "thats", "its" where it means it is);
* numbers: ordinals "2nd" -> "second"; number words before a unit ("twenty five cm" -> "25 cm",
  "a couple of inches", "half a metre", "a quarter of a meter", "one and a half inches");
  distances that cannot be meant are refused with a reason: negative ("-5 cm": say which way
  instead), zero, not finite ("nan cm", "inf cm", "1e309 cm"), below 1 mm or above 10 m
  (numbers.py, where `distance_metres` is the one place a said distance becomes metres);
* spelling: a word that is not known (the project's vocabulary, the scene's names, colours and
  categories, GloVe's KNOWN_GLOVE_WORDS most frequent words) becomes the nearest vocabulary or scene
  word within edit distance 1 (2 for words of 5+ letters), or, if GloVe does not know it at all, one
  of GloVe's TARGET_GLOVE_WORDS most frequent words within distance 1. Ties go to the word that keeps
  the first letter, then holds the typed letters in order ("nxt" -> "next"), then has the part of
  speech the tagger expects ("pik up" -> "pick", not "pink"), then a scene word, then the more
  frequent word. A rare GloVe word that is a function word with two letters swapped ("teh") is that
  word. Every correction is reported;
* size words: comparatives as superlatives ("the smaller of the two" -> "the smallest of the two"),
  "little" and "tiny" as "small" where they are a size ("the little cup", not "a little");
* hedges before a distance ("about 10 cm") and whose side a left/right relation is, said
  afterwards ("to the left of the cup, my left" -> "to my left of the cup", the corpus's form).

The spelling index (spelling.py) is a deletion neighbourhood built once, so a lookup costs a few
dictionary probes. The word lists and phrase tables these rules use are in frontend_rules.py.
"""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from dgg_drake import vocabulary
from dgg_drake.grounding import (
    chatter,
    counting,
    discourse,
    frontend_rules,
    goes_phrases,
    inline_corrections,
    lexicon,
    manner,
    move_phrases,
    numbers,
    setup_sentences,
    spelling,
    statements,
    terse_lists,
    wrong_remarks,
)
from dgg_drake.grounding.bare_objects import bare_objects_in_corpus_words
from dgg_drake.grounding.free_choice import free_choice
from dgg_drake.grounding.fronted_places import place_last
from dgg_drake.grounding.frontend_rules import (
    _ANYWHERE_DROPPED,
    _CLAUSE_OPENERS,
    _COARSE_TAGS,
    _DIGIT_LETTER,
    _FILLERS,
    _GERUND_WRAPPERS,
    _HEDGES,
    _OPENING_PHRASES,
    _OPTIONS_CACHE_SIZE,
    _ORDINAL,
    _ORDINAL_DIGITS,
    _PUNCTUATION,
    _REQUEST_WRAPPERS,
    _SENTENCE_ENDS,
    _TOKEN,
    _WANT_FRAMES,
    _drop_phrases,
    _is_setup,
    _merge_afterthoughts,
    _project_words,
    _word_tags,
    expand_shorthand,
    scene_word_set,
    size_words,
)
from dgg_drake.grounding.negative_selection import negative_selection
from dgg_drake.grounding.only_phrases import only_phrases
from dgg_drake.grounding.setup_sentences import DETERMINERS, plural, singular
from dgg_drake.grounding.side_corrections import correct_side
from dgg_drake.grounding.token_parts import split_at
from dgg_drake.grounding.view_phrases import _side_perspective
from dgg_drake.grounding.wanted_done import as_command as wanted_done_as_command

__all__ = ["MAX_CHARACTERS", "MAX_WORDS", "Correction", "FrontEnd", "Reading", "clean", "plural"]

MAX_WORDS = 120
"""Text with more words than this is refused (not understood, with the reason); 80 are always read."""
MAX_CHARACTERS = 2000
"""Text longer than this (characters) is refused before it is tokenised."""
KNOWN_GLOVE_WORDS = 40_000
"""GloVe's most frequent words count as known words (rarer GloVe entries are mostly typos and names)."""
RARE_GLOVE_RANK = 10_000
"""A GloVe word this rare or rarer that is two swapped letters of a function word is that word mistyped."""
TARGET_GLOVE_WORDS = 30_000
"""A word GloVe does not know at all may be corrected to one of GloVe's most frequent words."""


@dataclass(frozen=True)
class Correction:
    """One spelling correction: the word as typed and the word read."""

    typed: str
    read: str

    def to_dict(self) -> dict:
        return {"from": self.typed, "to": self.read}


@dataclass(frozen=True)
class Reading:
    """What the front end made of a text.

    Attributes:
        text: The text as given.
        normalized: What the parser reads: lower-case, space-separated tokens in the corpus's style.
        corrections: The spelling corrections, in text order.
        context: Set-up sentences that are not commands ("there are three green blocks near you"),
            normalised (what they name has been carried into `normalized`), then the remarks
            and asides left out of the command ("there is n't much room", chatter.py).
        refusal: Why the text cannot be acted on ("" if it can): over-long text, or a distance that
            cannot be meant. A refused text is reported as not understood.
    """

    text: str
    normalized: str
    corrections: tuple[Correction, ...] = ()
    context: tuple[str, ...] = ()
    refusal: str = ""

    def to_dict(self) -> dict:
        return {
            "normalized_text": self.normalized,
            "corrections": [c.to_dict() for c in self.corrections],
            "context": list(self.context),
        }


_QUOTES = str.maketrans(
    {"\u2019": "'", "\u2018": "'", "\u201c": '"', "\u201d": '"', "\u2212": "-", "`": "'", "\u2013": "-", "\u2014": "-"}
)


def clean(text: str) -> str:
    """`text` with control, format and separator characters as spaces, quotes and dashes as ASCII, lower-cased."""
    text = unicodedata.normalize("NFKC", text).translate(_QUOTES)
    return "".join(" " if unicodedata.category(c)[0] in "CZ" and c != " " else c for c in text).lower()


class FrontEnd:
    """Rewrites typed text into what the parser reads (see the module docstring).

    Args:
        known_words: Words of the model's own vocabulary (e.g. its feature words), besides the
            lexicon's and the vocabulary's, which are always known.
        frequent_words: A general word list, most frequent first (all of GloVe's rows): its first
            KNOWN_GLOVE_WORDS are known words, its first TARGET_GLOVE_WORDS correction targets for
            words it does not hold at all.
        tag: Optional part-of-speech tagger, tokens -> one tag per token (parsing.Tagger.tag), which
            breaks ties between equally close corrections (see the module docstring).
    """

    def __init__(self, known_words: Iterable[str] = (), frequent_words: Sequence[str] = (), tag=None):
        project = _project_words() | {w for w in known_words if w.isalpha()}
        frequent = list(frequent_words[:KNOWN_GLOVE_WORDS])
        self._frequent_set = frozenset(frequent_words)
        self._known = frozenset(project) | frozenset(frequent)
        rank = {w: i for i, w in enumerate(frequent)}
        self._project = spelling.SpellingIndex(sorted(project, key=lambda w: (rank.get(w, len(rank)), w)), depth=2)
        self._general = spelling.SpellingIndex(frequent[:TARGET_GLOVE_WORDS], depth=1)
        self._rank = rank
        self._colour_words = vocabulary.colour_words()
        self._category_words = vocabulary.category_words()
        self._tag = tag
        self._word_options: dict[str, list[tuple[int, int, str]]] = {}
        self._scene_cache: dict[tuple[str, ...], frozenset[str]] = {}
        self._word_tags = _word_tags()

    # -- the whole text -------------------------------------------------------------------------
    def read(self, text: str, scene_words: Iterable[str] = (), previous: str = "", acted: bool = False) -> Reading:
        """The Reading of `text`; `scene_words` are the scene's object names, colours and categories
        (known words, and correction targets); `previous` is what the parser read of the previous
        line of the conversation (its `normalized`), which a correction ("no, not the bowl, the
        plate") rewrites; `acted`: that line was acted on (a correction then means another object)."""
        if not isinstance(text, str):
            raise ValueError(f"command text must be a str, got {type(text).__name__}")
        if len(text) > MAX_CHARACTERS:
            return Reading(
                text, "", refusal=f"text too long ({len(text)} characters; at most {MAX_CHARACTERS} are read)"
            )
        cleaned = clean(text)
        cleaned = _ORDINAL.sub(lambda m: _ORDINAL_DIGITS.get(int(m.group(1)), m.group(0)), cleaned)
        cleaned = _DIGIT_LETTER.sub(r"\1 \2", cleaned)
        cleaned = chatter.join_compounds(cleaned)  # "right-hand side": one word, not a pause
        tokens = [
            "," if t == "-" else t
            for t in _TOKEN.findall(cleaned)  # "the red one - grab it": a pause
            if t not in ('"', "(", ")", "[", "]", "*", "'", "_", "~")
        ]
        words = sum(1 for t in tokens if t not in _PUNCTUATION)
        if words > MAX_WORDS:
            return Reading(
                text,
                " ".join(tokens[:MAX_WORDS]),
                refusal=f"text too long ({words} words; at most {MAX_WORDS} are read)",
            )
        scene = self._scene_words(scene_words)
        tokens, corrections = self._correct(expand_shorthand(tokens), scene)
        tokens = wrong_remarks.as_correction_word(move_phrases.again_amounts(size_words(tokens)))
        tokens, refusal = self._quantities(tokens)
        sentences = wrong_remarks.join_rejection(_merge_afterthoughts(split_at(tokens, _SENTENCE_ENDS)))
        commands, context, remarks = [], [], []
        correcting = False
        stripped = []
        for sentence in sentences:
            opens_correction = inline_corrections.opens_correction(sentence)
            if not stripped:  # "actually, the bowl": a correction, whatever the wrappers dropped
                correcting = opens_correction
            sentence = wanted_done_as_command(self._strip_wrappers(sentence))  # "the block put on the plate"
            sentence = terse_lists.terse_list(goes_phrases.goes_as_put(sentence))
            if not sentence or len(sentences) > 1 and all(w in _CLAUSE_OPENERS or w in _PUNCTUATION for w in sentence):
                continue  # "yeah." between two sentences
            parts = chatter.without_chatter(sentence, remarks, _is_setup)
            if opens_correction and stripped and parts:  # "put it in the bowl . no wait , the plate"
                stripped, parts[0] = inline_corrections.take_back(stripped, parts[0], self._tags)
            stripped.extend(parts)
        # "my desk is a mess . ...", "leave the others alone , ...", "... . can you do that slowly ?"
        stripped = statements.set_aside(inline_corrections.without_repeats(stripped), remarks, _is_setup)
        stripped = counting.fold_counting(chatter.separate_remark_sentences(stripped, remarks, _is_setup))
        stripped = manner.manner_said_first(stripped)
        for index, sentence in enumerate(stripped):
            if index < len(stripped) - 1 and (
                _is_setup(sentence) or context and setup_sentences.is_rejection(sentence)
            ):
                context.append(sentence)
            else:
                commands.append(sentence)
        if not commands and context:
            commands.append(context.pop())
        if len(commands) > 1:
            commands = discourse.merge_topic_sentences(commands, self._tag)
        if len(commands) == 2 and discourse.negation_length(commands[0]) and not discourse.negation_length(commands[1]):
            commands = [[*commands[0], ",", *commands[1]]]  # "Don't ... . Put it ... instead." is one command
        commands = [
            move_phrases.as_move(
                self._with_article(
                    self._discourse(sentence, index == 0 and previous, scene, index == 0 and correcting)
                ),
                bool(index == 0 and previous),
                self._tags,
            )
            for index, sentence in enumerate(commands)
        ]
        if previous and commands and not context:  # "the one closer to me" after "pick up the green block"
            correcting = correcting and acted and "not" not in tokens  # "no wait, not that one, ..." says it
            commands[0] = setup_sentences.fill_one_from(commands[0], previous.split(" . ")[0].split(), correcting)
        if context:
            described = [d for setup in context for d in setup_sentences.described_objects(setup, self._tags(setup))]
            commands = [
                setup_sentences.resolve_from_context(sentence, self._tags(sentence), described) for sentence in commands
            ]
            commands = [setup_sentences.fill_from_context(sentence, context) for sentence in commands]
            commands = [setup_sentences.resolve_group_pointer(sentence, context) for sentence in commands]
        commands = [bare_objects_in_corpus_words(sentence) for sentence in commands]  # "put that in the bowl"
        normalized = " . ".join(" ".join(s) for s in commands)
        context_said = (*(" ".join(s) for s in context), *remarks)
        return Reading(text, normalized, tuple(corrections), context_said, refusal)

    def _with_article(self, sentence: list[str]) -> list[str]:
        """A command that starts with a bare object noun ("bottle", "book please", "mug, slowly") as
        the noun phrase the parser reads ("the bottle"): a terse request names the object alone."""
        if sentence and sentence[0] in self._category_words and (len(sentence) == 1 or sentence[1] in (",", "please")):
            return ["the", *sentence]
        return sentence

    def _tags(self, tokens: list[str]) -> list[str]:
        return chatter.with_command_verbs(tokens, discourse.tags_of(self._tag, tokens))

    def _discourse(
        self, sentence: list[str], previous: str, scene: frozenset[str], correcting: bool = False
    ) -> list[str]:
        """One command sentence with its discourse rewrites (discourse.py): a correction of the
        previous line, a noun phrase said before its pronoun, a "don't" clause said first, a
        fragment, a "put it down" that says no place. The tagger runs only on a sentence one of
        them may apply to."""
        if "table" in scene:
            sentence = discourse.complete_put_down(move_phrases.put_back(sentence), ())
        sentence = manner.plain_manner(sentence)
        if (
            not sentence
            or "," not in sentence
            and not (previous and ("not" in sentence or correcting))
            and sentence[0] not in discourse.FRAGMENT_STARTS
            and sentence[0] not in discourse.HAND_OVER_VERBS
        ):
            return sentence
        tags = self._tags(sentence)
        if previous:
            corrected = discourse.correct_previous(sentence, tags, previous.split(" . ")[0].split(), correcting)
            if corrected is sentence:  # "no, I meant from your left": the side said again
                corrected = correct_side(sentence, previous.split(" . ")[0].split(), correcting)
            if corrected is not sentence:
                sentence, tags = corrected, self._tags(corrected)
        for rewrite in (
            chatter.drop_repeated_topic,
            discourse.merge_apposition,
            discourse.drop_remarks,
            discourse.resolve_topic,
            discourse.hand_over,
            discourse.negation_last,
            discourse.attach_side,
            discourse.complete_fragment,
            place_last,
        ):
            rewritten = rewrite(sentence, tags)
            if rewritten is not sentence:
                sentence, tags = rewritten, self._tags(rewritten)
        return sentence

    def _scene_words(self, scene_words: Iterable[str]) -> frozenset[str]:
        said = tuple(scene_words)
        known = self._scene_cache.get(said)
        if known is None:
            known = scene_word_set(said)
            if len(self._scene_cache) < _OPTIONS_CACHE_SIZE:
                self._scene_cache[said] = known
        return known

    # -- word level -----------------------------------------------------------------------------
    def is_known(self, word: str, scene: frozenset[str] = frozenset()) -> bool:
        """Whether `word` is a known word (or a form of one), a number or not a word at all."""
        if not word.isalpha() or word in self._known or word in scene:
            return True
        for suffix in ("s", "es", "ed", "ing", "ly", "er", "est"):
            if word.endswith(suffix) and len(word) > len(suffix) + 2:
                stem = word[: -len(suffix)]
                if stem + stem[-1] + suffix in self._known:
                    return False  # "bigest": a misspelt "biggest", not a form of "big"
                if stem in self._known or stem + "e" in self._known or stem in scene:
                    return True
        return False

    def correction(self, word: str, scene: frozenset[str] = frozenset()) -> str | None:
        """The word `word` was probably meant to be, or None to leave it (a known word, too short,
        or nothing close enough)."""
        if len(word) < 3 or self.is_known(word, scene):
            return None
        options = self._options(word, scene)
        return self._best(word, options, scene, None) if options else None

    def _options(self, word: str, scene: frozenset[str]) -> list[tuple[int, int, str]]:
        """(distance, tier, target) of the words `word` may be a typo of; tier 0: the vocabulary
        and the scene, 1: GloVe's frequent words (only for a word GloVe does not know)."""
        limit = 1 if len(word) <= 4 else 2
        options = self._word_options.get(word)
        if options is None:
            options = [(d, 0, target) for d, target in self._project.candidates(word, limit)]
            if word not in self._frequent_set:
                options += [(d, 1, target) for d, target in self._general.candidates(word, 1)]
            if len(self._word_options) < _OPTIONS_CACHE_SIZE:
                self._word_options[word] = options
        options = list(options)
        options += [
            (d, 0, target)
            for target in scene
            if target not in self._project.rank
            and abs(len(target) - len(word)) <= limit
            and (d := spelling.edit_distance(word, target, limit)) <= limit
        ]
        return options

    def _best(self, word: str, options, scene: frozenset[str], expected_tag: str | None) -> str:
        no_rank = len(self._rank) + 1

        def key(option):
            distance, tier, target = option
            tags = self._word_tags.get(target)
            fit = 1 if expected_tag is None or not tags else (0 if expected_tag in tags else 2)
            # Typing too few letters ("nxt", "pik") is the commonest slip: a target that holds the
            # typed letters in order beats one with a letter changed ("nxt" -> "next", not "not").
            return (
                distance,
                target[0] != word[0],
                not spelling.is_subsequence(word, target),
                fit,
                target not in scene,
                tier,
                self._rank.get(target, no_rank),
                target,
            )

        return min(options, key=key)[2]

    def _swapped_function_word(self, word: str, scene: frozenset[str]) -> str | None:
        """The function word `word` is two swapped letters of, when `word` is a rare word GloVe
        knows and no project word ("teh" -> "the", "nad" -> "and"): GloVe learned such typos
        as words, so they would pass as known."""
        if word in self._project.rank or word in scene or self._rank.get(word, 0) < RARE_GLOVE_RANK:
            return None
        for k in range(len(word) - 1):
            swapped = word[:k] + word[k + 1] + word[k] + word[k + 2 :]
            if swapped in lexicon.CLOSED_CLASS_TAGS:
                return swapped
        return None

    def _correct(self, tokens: list[str], scene: frozenset[str]) -> tuple[list[str], list[Correction]]:
        typos = {}
        for i, token in enumerate(tokens):
            if token.isalpha() and len(token) >= 3 and not self.is_known(token, scene):
                options = self._options(token, scene)
                if options:
                    typos[i] = options
            elif token.isalpha() and len(token) >= 3 and (swapped := self._swapped_function_word(token, scene)):
                typos[i] = [(1, 0, swapped)]
        typos.update(
            spelling.scene_slips(tokens, scene, typos, self._project.rank, self._colour_words, self._category_words)
        )
        if not typos:
            return tokens, []
        expected = [None] * len(tokens)
        if self._tag is not None and any(len({o[2] for o in options}) > 1 for options in typos.values()):
            expected = [_COARSE_TAGS.get(t, t) for t in self._tag(tokens)]
        out, corrections = list(tokens), []
        for i, options in typos.items():
            read = self._best(tokens[i], options, scene, expected[i])
            if read != tokens[i]:
                corrections.append(Correction(tokens[i], read))
                out[i] = read
        return out, corrections

    def _quantities(self, tokens: list[str]) -> tuple[list[str], str]:
        """Number words before a unit as digits; the first distance that cannot be meant -> refusal."""
        out, refusal, i = [], "", 0
        while i < len(tokens):
            if (
                tokens[i] in _HEDGES
                and (q := numbers.read_quantity(tokens, i + 1)) is not None
                and numbers.unit_at(tokens, q[1])
            ):
                i += 1  # "about 10 cm": the distance said is the distance meant
                continue
            negative = tokens[i] in numbers.NEGATIVE_WORDS
            start = i + 1 if negative else i
            quantity = numbers.read_quantity(tokens, start)
            if quantity is not None and numbers.unit_at(tokens, quantity[1]):
                value, end = quantity
                unit = tokens[end]
                said = " ".join(tokens[i : end + 1])
                value = -value if negative else value
                problem = numbers.distance_problem(value, unit)
                if problem and not refusal:
                    refusal = f"distance '{said}' {problem}"
                out = discourse.before_distance(out, tokens[end + 1 : end + 4])  # "raise it by 3 cm"
                out.extend((numbers.format_number(value) if math.isfinite(value) else tokens[start], unit))
                i = end + 1
                continue
            out.append(tokens[i])
            i += 1
        return out, refusal

    # -- sentence level ---------------------------------------------------------------------------
    def _strip_wrappers(self, sentence: list[str]) -> list[str]:
        """Fillers, politeness and request wrappers dropped; "would you mind putting" -> "put"."""
        tokens = [t for t in sentence if t not in _FILLERS]
        tokens = _drop_phrases(tokens, _ANYWHERE_DROPPED)
        tokens = only_phrases(free_choice(negative_selection(_side_perspective(tokens))))
        out: list[str] = []
        i = 0
        at_clause_start = True
        while i < len(tokens):
            if at_clause_start:
                j = self._skip_opening(tokens, i)
                if j != i:
                    i = j
                    continue
            token = tokens[i]
            if token == "," and at_clause_start:
                i += 1
                continue
            if (
                token == "for"
                and tokens[i + 1 : i + 2] == ["me"]
                and (i + 2 >= len(tokens) or tokens[i + 2] in (",", "and", "then"))
            ):
                i += 2
                continue
            out.append(token)
            at_clause_start = token in (",", "and", "then", "but")
            i += 1
        while out and out[0] in _PUNCTUATION | {"and", "then", "but"}:
            out.pop(0)
        while out and out[-1] in _PUNCTUATION | {"and", "then", "but"}:
            out.pop()
        cleaned: list[str] = []
        for token in out:
            if token == "," and cleaned and cleaned[-1] in (",", "and", "then", "but"):
                continue
            cleaned.append(token)
        return cleaned

    def _skip_opening(self, tokens: list[str], i: int) -> int:
        """Index after any opener, request wrapper or want frame starting at tokens[i] (i if none);
        a gerund after "would you mind" becomes its verb in place."""
        n = len(tokens)
        for phrase in _OPENING_PHRASES:
            k = len(phrase)
            if tuple(tokens[i : i + k]) == phrase and i + k < n:
                return i + k
        if (after := frontend_rules.after_opener(tokens, i)) is not None:  # "okay, ...", "wait, no, ..."
            return after
        if tokens[i] in ("just", "simply") and i + 1 < n and "VB" in self._word_tags.get(tokens[i + 1], ()):
            return i + 1  # "just grab one": the hedge before a command verb
        for wrapper in _GERUND_WRAPPERS:
            k = len(wrapper)
            if tuple(tokens[i : i + k]) == wrapper and i + k < n:
                j = i + k
                while j < n - 1 and tokens[j] == ",":
                    j += 1
                if tokens[j] == "not":
                    j += 1
                if tokens[j : j + 1] and tokens[j].endswith("ing"):
                    tokens[j] = spelling.verb_of_gerund(tokens[j], self._project.rank, self._known)
                    if j > i + k:  # "would you mind not putting" -> "do not put"
                        tokens[i + k - 1] = "do"
                        return i + k - 1
                    return j
        for wrapper in _REQUEST_WRAPPERS:
            k = len(wrapper)
            if tuple(tokens[i : i + k]) == wrapper and i + k < n:
                return i + k
        for frame in _WANT_FRAMES:
            k = len(frame)
            if tuple(tokens[i : i + k]) == frame and i + k < n and self._starts_noun_phrase(tokens[i + k]):
                if frame in chatter.COPULA_STARTS and not self._names_an_object(tokens, i + k):
                    continue  # "it 's a bit fragile": a remark (chatter.py), not "I want a bit fragile"
                return i + k
        return i

    def _names_an_object(self, tokens: list[str], start: int) -> bool:
        """Whether tokens[start:] up to the next comma name a colour, a category or "one"."""
        for word in tokens[start:]:
            if word == ",":
                return False
            if word in self._colour_words or word in self._category_words or word in ("one", "ones"):
                return True
            if singular(word) in self._category_words:
                return True
        return False

    def _starts_noun_phrase(self, word: str) -> bool:
        return (
            word in DETERMINERS
            or word in self._colour_words
            or word in self._category_words
            or word in lexicon.CLOSED_CLASS_TAGS
            and lexicon.CLOSED_CLASS_TAGS[word] in ("ORD", "JJS", "CD")
        )
