"""What in a long instruction is not the command: asides, remarks and the order people say places in.

A person who explains a task says more than the task: why ("because there's a lot of stuff around
it"), while when ("while you're doing it"), what they think of it ("which is kind of annoying",
"be careful", "there isn't much room"), and they may say where before what ("In the row farther
from you, pick up the third green block"). frontend.py calls these functions on one sentence's
tokens (already lower-cased, split, spelled and stripped of politeness):

    drop_asides(tokens)          # "pick it up , because it 's heavy" -> "pick it up"
    split_remarks(tokens)        # "pick it up slowly , there is n't much room"
                                 #   -> ("pick it up slowly", ["there is n't much room"])
    is_remark(tokens)            # a whole sentence that is one ("Be careful.", "There's not much room.")
    manner_of_without(tokens)    # "set it down without tilting it" -> "set it down , keep it upright"
    place_said_first(tokens)     # "in the row farther from you , pick up the block"
                                 #   -> "pick up the block in the row farther from you"
    drop_filler_segments(tokens) # "just , like , do n't put it there okay" -> "do n't put it there"
    negated_tilt(tokens)         # "do n't tip the mug over" -> "keep the mug upright"
    setup_said_first(tokens, is_setup)   # "there are three boxes , get me the biggest" -> two sentences
    join_compounds(text)         # "right-hand side" -> "right side", "10-inch" -> "10 inch"
    with_command_verbs(tokens, tags)     # "the cup , grab that": "grab" is the verb, whatever the tagger says
    drop_repeated_topic(tokens, tags)    # "the cup , grab the cup" -> "grab the cup"
    without_chatter(sentence, remarks, is_setup)   # all of the sentence-level ones, in order

They only drop or move words the person said (or, for "without tilting it", say the same manner
the way the corpus does); what a clause means is left to the learned factors. A part that carries
a speed or an orientation word is never dropped.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon, manner, setup_sentences
from dgg_drake.grounding.discourse import PLACE_PREPOSITIONS, SPEED_WORDS, segments
from dgg_drake.grounding.parse_words import _COMMAND_WORD_SENSES
from dgg_drake.grounding.setup_sentences import singular

SUBORDINATORS = (
    ("because",),
    ("cause",),
    ("'cause",),
    ("since",),
    ("so", "that"),
    ("in", "case"),
    ("otherwise",),
    ("while", "you"),
    ("while", "i"),
    ("while", "doing"),
    ("as", "it"),
    ("as", "there"),
    ("as", "they"),
    ("as", "that"),
    ("when", "you", "'re", "done"),
    ("when", "you", "are", "done"),
    ("once", "you", "'re", "done"),
    ("now", "that"),
    ("so", "nothing"),
    ("so", "it", "does", "n't"),
    ("so", "it", "wo", "n't"),
    ("so", "they", "do", "n't"),
    ("so", "she"),
    ("so", "he"),
    ("so", "we"),
)
"""Words that start a clause of reason or time said beside the command ("because it 's heavy")."""
MANNER_WORDS = SPEED_WORDS | frozenset({"upright", "level", "straight", "vertical", "sideways", "upside", "tilt"})
"""Words that make a part of a sentence carry a manner of the task, so that it is never dropped."""
EXISTENTIAL_STARTS = frozenset({("there", "'s"), ("there", "is"), ("there", "are"), ("there", "'re"), ("there", "was")})
REMARK_STARTS = tuple(
    tuple(p.split())
    for p in (
        "be careful",
        "careful",
        "watch out",
        "take care",
        "take your time",
        "no rush",
        "no hurry",
        "that would be great",
        "that 'd be great",
        "that would be nice",
        "that 'd be nice",
        "that 's it",
        "that 's all",
        "this one is",
        "this is",
        "it 's",
        "it is",
        "they 're",
        "they are",
        "which is",
        "which was",
        "i know",
        "i think",
        "i guess",
        "you know",
        "good",
        "great",
        "awesome",
        "perfect",
        "nice",
        "thanks",
        "thank you",
        "no worries",
        "either is fine",
        "either one is fine",
        "either will do",
        "whichever is fine",
        "any of them is fine",
    )
)
"""How a remark about the task starts ("be careful", "it 's a bit heavy", "which is kind of annoying")."""
ALL_RIGHT_ENDS = frozenset(
    tuple(p.split()) for p in ("is fine", "'s fine", "is okay", "'s okay", "is ok", "'s ok", "will do", "is alright")
)
"""How a remark that something does not matter ends ("any side is fine")."""
COPULA_STARTS = frozenset(
    tuple(p.split())
    for p in ("this one is", "this is", "it 's", "it is", "they 're", "they are", "which is", "which was")
)
"""A remark that starts so is about how the object is ("it 's heavy"), if it names no colour or object."""
CONTENTS_STARTS = tuple(tuple(p.split()) for p in ("it has", "it 's got", "it has got", "they have", "they 've got"))
"""A remark that starts so says what the object holds ("it has coffee in it")."""
_CATEGORY_WORDS = vocabulary.category_words()
_COLOUR_WORDS = vocabulary.colour_words()
_SIZE_WORDS = frozenset({"big", "small", "little", "large", "tall", "short", "tiny", "huge"})
TILT_WORDS = frozenset({"tilting", "tipping", "spilling", "turning", "tilt", "tip", "spill", "dropping", "sloshing"})
"""Gerunds of "without tilting it" (said as "keep it upright")."""
TILT_VERBS = frozenset({"tip", "tilt", "spill", "slosh"})
CONNECTIVES = frozenset({"and", "but", "so"})
FIRST_PERSON_STARTS = tuple(
    tuple(p.split())
    for p in ("i 'm", "i am", "i 've", "i have", "i was", "we 're", "we are", "i 'll be", "i 've been", "i messed")
)
"""How a sentence about the speaker starts ("i 'm cleaning up after lunch"): a remark, if it names no colour."""


def _carries_manner(part: Sequence[str]) -> bool:
    return any(word in MANNER_WORDS for word in part)


_VERB_SENSES = {
    phrase.split()[0]: command
    for command in reversed(lexicon.COMMANDS)
    for phrase in (*lexicon.HELD_OUT_WORDS.get(command, ()), *lexicon.TRAIN_WORDS[command])
}
_VERB_SENSES.update(_COMMAND_WORD_SENSES)


def _is_command_verb(word: str) -> bool:
    """Whether `word` is a verb of one of the commands (a training or held-out word)."""
    return word in _VERB_SENSES


def drop_asides(tokens: list[str]) -> list[str]:
    """`tokens` without the clauses of reason or time said beside the command: from "because",
    "since", "while you", "as it", ... to the next comma or the end ("grab the cup , because it
    's full" -> "grab the cup"), unless the aside carries a manner ("while moving slowly")."""
    out: list[str] = []
    k = 0
    while k < len(tokens):
        phrase = next((p for p in SUBORDINATORS if tuple(tokens[k : k + len(p)]) == p), None)
        # An aside said first ("now that you 've got it , slide it ...") is dropped when the command follows it.
        if phrase is not None and (out or "," in tokens[k:-1]):
            end = k + len(phrase)
            while end < len(tokens) and tokens[end] != ",":
                end += 1
            if not _carries_manner(tokens[k:end]) and not any(_is_command_verb(w) for w in tokens[k:end]):
                while out and out[-1] in (",", *CONNECTIVES):
                    out.pop()
                k = end + (0 if out else 1)
                continue
        out.append(tokens[k])
        k += 1
    return out if len(out) != len(tokens) else tokens


def is_remark(tokens: Sequence[str]) -> bool:
    """Whether a sentence (or a comma part of one) is a remark about the task rather than part of
    it: it says what there is ("there is n't much room"), warns ("be careful") or comments ("it 's
    heavy", "which is annoying"), and has no command verb, place word with a landmark or manner."""
    words = list(tokens)
    while words and words[0] in CONNECTIVES:
        words = words[1:]
    if not words or _carries_manner(words):
        return False
    if tuple(words[:2]) in EXISTENTIAL_STARTS:
        return True
    if tuple(words[-2:]) in ALL_RIGHT_ENDS and not any(w in _COLOUR_WORDS or w in _CATEGORY_WORDS for w in words):
        return True  # "any side is fine": what does not matter ("either blue block is fine" says which)
    if any(tuple(words[: len(p)]) == p for p in FIRST_PERSON_STARTS):
        return not any(w in _COLOUR_WORDS for w in words)
    contents = next((p for p in CONTENTS_STARTS if tuple(words[: len(p)]) == p), None)
    if contents is not None:  # "it has coffee in it": how the held object is, not where to put it
        rest = words[len(contents) :]
        places = [k for k, w in enumerate(rest) if w in PLACE_PREPOSITIONS]
        return not any(_is_command_verb(w) for w in rest) and all(rest[k + 1 : k + 2] == ["it"] for k in places)
    start = next((p for p in REMARK_STARTS if tuple(words[: len(p)]) == p), None)
    if start is None:
        return False
    rest = words[len(start) :]
    if start in COPULA_STARTS and any(
        w in _CATEGORY_WORDS or w in _COLOUR_WORDS or w in ("not", "n't", "one") for w in rest
    ):
        return False  # "it 's not the cup", "this is the red one": says which, not how
    return not any(_is_command_verb(w) for w in rest[:1]) and not any(w in PLACE_PREPOSITIONS for w in rest)


def split_remarks(tokens: list[str]) -> tuple[list[str], list[str]]:
    """`tokens` without the comma parts after the first that are remarks (is_remark), and those
    remarks joined as one text ("pick it up slowly , there is n't much room" -> ("pick it up
    slowly", ["there is n't much room"]))."""
    parts = segments(tokens)
    if len(parts) < 2:
        return tokens, []
    kept, remarks = [parts[0]], []
    commanded = bool(parts[0]) and _is_command_verb(parts[0][0])
    for part in parts[1:]:
        if part and is_remark(part) and (commanded or tuple(part[:2]) not in EXISTENTIAL_STARTS):
            remarks.append(" ".join(part))
        else:
            kept.append(part)
    if not remarks:
        return tokens, []
    out: list[str] = []
    for part in kept:
        if out and part:
            out.append(",")
        out.extend(part)
    while out and out[-1] in (",", *CONNECTIVES):
        out.pop()
    return out, remarks


def manner_of_without(tokens: list[str]) -> list[str]:
    """ "without tilting it" (spilling, tipping it over) said as the corpus says that manner:
    "set it down there without tilting it" -> "set it down there , keep it upright"."""
    for k, word in enumerate(tokens):
        if word == "without" and k + 1 < len(tokens) and tokens[k + 1] in TILT_WORDS:
            end = k + 2
            while end < len(tokens) and tokens[end] not in (",", "and", "then", "but"):
                end += 1
            before = tokens[:k]
            while before and before[-1] in (",", "and"):
                before.pop()
            return [*before, ",", "keep", "it", "upright", *tokens[end:]]
    return tokens


def place_said_first(tokens: list[str]) -> list[str]:
    """A place phrase said before a command to pick something, put after the thing it narrows
    down: "in the row farther from you , pick up the third green block" -> "pick up the third
    green block in the row farther from you". A command that places (its verb is not one of
    picking) keeps the order: there the place may be the destination. A relative clause said of
    the place ("in the row furthest from me , which has one empty place , pick up ...") is left
    out, and "that row" in the command is the place said first ("... at my left end of that row"
    -> "... at my left end of the row furthest from me")."""
    parts = segments(tokens)
    if len(parts) < 2 or len(parts[0]) < 3 or parts[0][0] not in PLACE_PREPOSITIONS | {"at", "from", "among"}:
        return tokens
    while len(parts) > 2 and parts[1][:1] in (["which"], ["that"], ["where"]):
        parts = [parts[0], *parts[2:]]
    first, command = parts[0], parts[1]
    if (
        not any(w in ("the", "my", "your", "that", "this") for w in first[1:4])
        or not command
        or not _is_command_verb(command[0])
    ):
        return tokens
    if _VERB_SENSES.get(command[0]) != "pick_up":
        return tokens
    rest = [t for part in parts[2:] for t in (",", *part)]
    head = next((k for k, w in enumerate(first) if k > 1 and first[k - 1] == "the"), -1)
    pointer = ["that", first[head]] if head > 0 else []
    at = next((k for k in range(len(command) - 1) if command[k : k + 2] == pointer), -1)
    if at >= 0:  # "in the row furthest from me , pick up the block at my left end of that row"
        return [*command[:at], *first[1:], *command[at + 2 :], *rest]
    return [*command, *first, *rest]


def separate_remark_sentences(sentences: list[list[str]], remarks: list[str], is_setup) -> list[list[str]]:
    """The sentences without those that are remarks ("Be careful.", "There isn't much room."
    after the command), which are added to `remarks`; a sentence that says what there is before
    the command (`is_setup`) sets the scene and stays. A text of remarks only is left whole."""
    if len(sentences) < 2 or all(is_remark(s) for s in sentences):
        return sentences
    seen_command, kept = False, []
    for sentence in sentences:
        if is_remark(sentence) and (seen_command or not is_setup(sentence)):
            remarks.append(" ".join(sentence))
            continue
        seen_command = seen_command or not is_setup(sentence)
        kept.append(sentence)
    return kept


_HAND_SIDE = re.compile(r"\b(left|right)[- ]hand(ed)?\b")
_COMPOUND_HYPHEN = re.compile(r"(?<=[a-z0-9])-(?=[a-z])")


def join_compounds(text: str) -> str:
    """Hyphenated words as words: "right-hand side" -> "right side", "10-inch" -> "10 inch" (a
    dash between spaces is a pause and stays; so does a minus before a number, "-5 cm")."""
    return _COMPOUND_HYPHEN.sub(" ", _HAND_SIDE.sub(r"\1", text))


FILLER_SEGMENTS = frozenset(
    tuple(p.split())
    for p in (
        "just",
        "like",
        "okay",
        "ok",
        "right",
        "yeah",
        "so",
        "you know",
        "i mean",
        "first",
        "first thing",
        "first of all",
        "to start",
        "to start with",
        "for starters",
        "okay ?",
        "alright",
        "then",
        "anyway",
        "well",
        "basically",
        # The speaker's leave to choose, said after "one of the ..." (which already says it).
        "whichever",
        "whichever one",
        "whichever is easiest",
        "whichever is easiest for you",
        "whichever you like",
        "either is fine",
        "either one is fine",
        "either one",
        "either will do",
        "any of them",
        "any of them is fine",
        "now",
        "and now",
        "next",
        "last thing",
        "one last thing",
        "one more thing",
        "would you",
        "could you",
        "will you",
        "can you",
    )
)
"""Comma parts that only fill a pause ("yeah just , like , don 't put it there", "first thing , take ...")."""
TRAILING_FILLERS = frozenset({"okay", "ok", "alright", "yeah", "please", "thanks"})
"""Words said last that only close the sentence ("... in the bowl okay"; not "right": "move right")."""


def drop_filler_segments(tokens: list[str]) -> list[str]:
    """`tokens` without comma parts that only fill a pause ("just , like , do n't put it on the
    laptop" -> "do n't put it on the laptop") and without a filler said last ("... in the bowl
    okay"). A sentence that is nothing else is left as it is."""
    parts = segments(tokens)
    kept = [part for part in parts if tuple(part) not in FILLER_SEGMENTS]
    if not any(kept):
        return tokens
    out: list[str] = []
    for part in kept:
        if out and part:
            out.append(",")
        out.extend(part)
    while len(out) > 2 and out[-1] in TRAILING_FILLERS and out[-2] not in ("the", "my", "your", "to", "on", "a"):
        out.pop()
        while out and out[-1] == ",":
            out.pop()
    return out if out != tokens else tokens


def setup_said_first(tokens: list[str], is_setup) -> tuple[list[str], list[str]]:
    """A set-up said as the first comma part of the command's sentence split off as its own
    sentence: "there are three brown boxes , get me the one that 's the biggest" -> ("there are
    three brown boxes", "get me the one ..."). Returns ([], tokens) when there is none."""
    parts = segments(tokens)
    if len(parts) < 2 or not parts[0] or not is_setup(parts[0]) or not parts[1]:
        return [], tokens
    rest = tokens[len(parts[0]) + 1 :]
    # "there are two blocks , a yellow one and an orange one , ...": an indefinite part lists what there is.
    if is_setup(parts[1]) or not (_is_command_verb(parts[1][0]) or parts[1][0] in ("the", "that", "this")):
        return [], tokens
    if parts[1][:2] == ["the", "one"] and setup_sentences.names_one_group(parts[0]):
        return [], tokens  # "look at the row in front of me , the one closest to me": the row said again
    return parts[0], rest


_NEGATIONS = (("do", "n't"), ("do", "not"), ("never",))


def negated_tilt(tokens: list[str]) -> list[str]:
    """ "don't tip the mug over" (tilt, spill it) said as the corpus says that manner: "keep
    the mug upright"."""
    for k in range(len(tokens)):
        for negation in _NEGATIONS:
            n = len(negation)
            if tuple(tokens[k : k + n]) == negation and k + n < len(tokens) and tokens[k + n] in TILT_VERBS:
                end = k + n + 1
                while end < len(tokens) and tokens[end] not in (",", "and", "but", "then", "over"):
                    end += 1
                thing = tokens[k + n + 1 : end] or ["it"]
                after = end + 1 if end < len(tokens) and tokens[end] == "over" else end
                return [*tokens[:k], "keep", *thing, "upright", *tokens[after:]]
    return tokens


def with_command_verbs(tokens: Sequence[str], tags: list[str]) -> list[str]:
    """`tags` with a command verb that starts a comma part tagged as the verb it is ("the cup ,
    grab that": the tagger may read "grab" after a noun phrase as a noun)."""
    out = list(tags)
    for k, word in enumerate(tokens):
        if (k == 0 or tokens[k - 1] == ",") and _is_command_verb(word) and out[k] in ("NN", "NNS", "JJ"):
            out[k] = "VB"
    return out


def drop_repeated_topic(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """A noun phrase said first and then again in the command left out: "the cup , grab the cup"
    -> "grab the cup" (the command names what the first part named)."""
    parts = segments(tokens)
    if len(parts) < 2 or not parts[0] or not parts[1] or not _is_command_verb(parts[1][0]):
        return tokens
    if any(tag == "VB" for tag in tags[: len(parts[0])]) or parts[0][0] not in ("the", "a", "that", "this"):
        return tokens
    heads = [w for w in parts[0] if w in _CATEGORY_WORDS]
    if not heads or heads[-1] not in parts[1]:
        return tokens
    return tokens[len(parts[0]) + 1 :]


def without_chatter(sentence: list[str], remarks: list[str], is_setup) -> list[list[str]]:
    """One sentence (wrappers already stripped) with every rewrite of this module applied: its
    filler parts, asides and remarks dropped (the remarks added to `remarks`), "without tilting
    it" and "don't tip it over" said as keeping it upright, a set-up said first split off as a
    sentence of its own, a place said first moved after the object. Returns the sentences."""
    sentence = join_afterthoughts(drop_filler_segments(sentence))
    sentence = negated_tilt(manner_of_without(drop_asides(sentence)))
    sentence, said_aside = split_remarks(sentence)
    remarks.extend(said_aside)
    setup, sentence = setup_said_first(sentence, is_setup)
    return [*([setup] if setup else []), place_said_first(partitive_said_first(sentence))]


COUNTING_WORDS = frozenset({"counting", "starting", "going", "count", "start"})
AMOUNT_WORDS = (("a", "bit"), ("a", "little"), ("a", "tad"), ("slightly",), ("a", "little", "bit"))
ECHO_NEGATIONS = frozenset(
    {("not", "that", "one"), ("not", "this", "one"), ("not", "that"), ("not", "this"), ("not", "those")}
)


def join_afterthoughts(tokens: list[str]) -> list[str]:
    """Comma parts that finish the part before, said as part of it: "the second red block ,
    counting from my left" -> "the second red block from my left"; "move it up a bit , like 5 cm"
    (the hedge already dropped) -> "move it up 5 cm"; a manner said first, "carefully and slowly ,
    put it in the mug" -> "put it in the mug carefully and slowly"; and "not that one" beside the
    noun phrase that says which one is meant left out."""
    parts = segments(tokens)
    if len(parts) < 2:
        return tokens
    said_first = next((n for n, part in enumerate(parts) if manner.manner_words(part) is None), len(parts))
    if 0 < said_first < len(parts):  # "carefully now , go slow , and set it down ..."
        command = parts[said_first][1:] if parts[said_first][:1] == ["and"] else parts[said_first]
        if command and _is_command_verb(command[0]):
            rest = [command, *parts[said_first + 1 :]]
            how: list[str] = []
            for part in parts[:said_first]:
                how.extend(w for w in manner.manner_words(part) if w not in how)
            if any(w in SPEED_WORDS for part in rest for w in part):
                how = []  # "quick quick , put it down ... , fast": said again after the task
            parts = [*rest[:-1], [*rest[-1], *how]]
    out: list[list[str]] = []
    for part in parts:
        if out and len(part) > 2 and part[0] in COUNTING_WORDS and part[1] in ("from", "at"):
            out[-1] = [*out[-1], "from", *part[2:]]
            continue
        if out and 2 <= len(part) <= 3 and _is_distance(part):
            previous = out[-1]
            for amount in AMOUNT_WORDS:
                n = len(amount)
                at = next((k for k in range(len(previous) - n + 1) if tuple(previous[k : k + n]) == amount), -1)
                if at >= 0:
                    out[-1] = [*previous[:at], *part, *previous[at + n :]]
                    break
            else:
                out.append(part)
            continue
        if tuple(part) in ECHO_NEGATIONS and len(parts) > 1:
            continue
        out.append(part)
    joined: list[str] = []
    for part in out:
        if joined and part:
            joined.append(",")
        joined.extend(part)
    return joined if joined != tokens else tokens


def _is_distance(part: Sequence[str]) -> bool:
    try:
        float(part[0])
    except ValueError:
        return False
    return part[-1] in lexicon.UNIT_METRES


_PARTITIVE = frozenset({"the", "these", "those"})


def partitive_said_first(tokens: list[str]) -> list[str]:
    """ "Of the X , take the one ..." said as the corpus says it, the group's words in the one
    picked: "of the two green blocks on my left , take the one closer to me" -> "take the green
    block closer to me on my left"; "of the blocks that are n't stacked , pick up the one furthest
    from me" -> "pick up the block furthest from me that is n't stacked"; a named group stays the
    place the one is in: "from the pair of yellows , the one on my left" -> "the yellow one on my
    left in the pair of yellows"."""
    parts = segments(tokens)
    if len(parts) < 2 or len(parts[0]) < 3 or parts[0][0] not in ("of", "from") or parts[0][1] not in _PARTITIVE:
        return tokens
    group = parts[0][2:]
    named_group = group[0] in lexicon.GROUP_NOUNS and group[1:2] == ["of"]
    if parts[0][0] == "from" and not named_group:
        return tokens  # "from the back row , take ...": a place said first (place_said_first)
    command = parts[1]
    # "from the pair of yellows , the one on my left": the command is the noun phrase alone.
    if not command or not (_is_command_verb(command[0]) or command[:2] == ["the", "one"]) or "one" not in command:
        return tokens
    head = next((k for k, w in enumerate(group) if singular(w) in _CATEGORY_WORDS), -1)
    colours = [w[:-1] for w in group if w[:-1] in _COLOUR_WORDS and w.endswith("s")]
    if head < 0 and not (named_group and colours):
        return tokens
    if head < 0:  # "the pair of yellows": the one is a yellow one
        described = [colours[0], "one"]
    else:
        described = [w for w in group[:head] if w in _COLOUR_WORDS or w in _SIZE_WORDS] + [singular(group[head])]
    head = head if head >= 0 else len(group) - 1
    after = [{"are": "is", "'re": "is"}.get(w, w) for w in group[head + 1 :]]
    if named_group:
        # "of the pair of yellow blocks , take the one on your right": the pair stays the place
        # the one is in, so that the selector counts among its members.
        after = [*after, "in", "the", *group]
    one = command.index("one")
    rewritten = [*command[:one], *[w for w in described if w not in command[:one]], *command[one + 1 :], *after]
    rest = [t for part in parts[2:] for t in (",", *part)]
    return [*rewritten, *rest]
