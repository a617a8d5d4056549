"""The front end's rules as data: the word lists and phrase tables it rewrites by (contractions,
shorthand, fillers, request wrappers, hedges, view phrases, set-up openers), the regular expressions
of its tokens, the project's known words and their tags, and the token-list helpers that apply a
table (`_drop_phrases`, `_starts_with`, `_merge_afterthoughts`, `_side_perspective`, ...).

Phrases are tuples of tokens as `FrontEnd` splits them ("there 's"); the tables decide only how text
is rewritten, never what it means. `_project_words()` and `_word_tags()` are computed on call.
"""

from __future__ import annotations

import re

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon, numbers, setup_sentences
from dgg_drake.grounding.setup_sentences import plural
from dgg_drake.grounding.tagging import _SIZE_DETERMINERS
from dgg_drake.grounding.view_phrases import _ROBOT_VIEW, _SPEAKER_VIEW

# ----------------------------------------------------------------------------------- word lists
_PUNCTUATION = numbers.PUNCTUATION
_SENTENCE_ENDS = frozenset({".", "!", "?", ";"})
_CONTRACTIONS = {
    "dont": "do n't",
    "doesnt": "does n't",
    "didnt": "did n't",
    "cant": "ca n't",
    "wont": "wo n't",
    "isnt": "is n't",
    "arent": "are n't",
    "wasnt": "was n't",
    "couldnt": "could n't",
    "wouldnt": "would n't",
    "shouldnt": "should n't",
    "thats": "that 's",
    "whats": "what 's",
    "theres": "there 's",
    "heres": "here 's",
    "lets": "let 's",
    "im": "i 'm",
    "youre": "you 're",
    "ive": "i 've",
    "itll": "it 'll",
    "don't": "do n't",
    "doesn't": "does n't",
    "didn't": "did n't",
    "can't": "ca n't",
    "won't": "wo n't",
    "isn't": "is n't",
    "aren't": "are n't",
    "wasn't": "was n't",
    "couldn't": "could n't",
    "wouldn't": "would n't",
    "shouldn't": "should n't",
    "that's": "that 's",
    "what's": "what 's",
    "there's": "there 's",
    "here's": "here 's",
    "let's": "let 's",
    "it's": "it 's",
    "i'm": "i 'm",
    "you're": "you 're",
    "i've": "i 've",
    "i'd": "i 'd",
    "i'll": "i 'll",
    "you'll": "you 'll",
    "we'll": "we 'll",
    "cannot": "ca n't",
}
_SHORTHAND = {
    "yourself": "you",  # "towards yourself": the robot, which the generator only calls "you"
    "u": "you",
    "n": "and",  # "pick up the can n put it on the plate"
    "ur": "your",
    "pls": "please",
    "plz": "please",
    "plez": "please",
    "thx": "thanks",
    "ty": "thanks",
    "gimme": "give me",
    "lemme": "let me",
    "wanna": "want to",
    "gonna": "going to",
    "gotta": "got to",
    "cm.": "cm",
    "slower": "more slowly",
    "lil": "little",
}
_AFTER_CARELESS_TO = frozenset({"me", "you", "u", "the", "my", "your", "ur"})
"""Words after a "2" typed for "to" ("closest 2 me"), unless a word before makes it a count."""
_NUMBER_CONTEXT = frozenset({"the", "any", "those", "these", "first", "last", "only", "about", "of"})
_FOLLOWS_ITS_AS_IT_IS = frozenset(
    {
        "the",
        "a",
        "an",
        "not",
        "on",
        "in",
        "over",
        "under",
        "next",
        "near",
        "behind",
        "that",
        "this",
        "there",
        "here",
        "too",
        "very",
        "fine",
        "ok",
        "okay",
        "going",
        "one",
        "right",
        "left",
        "just",
        "already",
        "still",
        "now",
    }
)
_FILLERS = frozenset({"um", "umm", "uh", "uhh", "uhm", "er", "erm", "hmm", "hm", "mm", "ah", "oh"})
_CLAUSE_OPENERS = frozenset(
    {
        "okay",
        "ok",
        "alright",
        "yeah",
        "yes",
        "yep",
        "well",
        "so",
        "now",
        "hey",
        "hi",
        "hello",
        "robot",
        "sure",
        "actually",
        "basically",
        "anyway",
        "thanks",
        "yo",
        "whoa",
        "sorry",
        "oops",
        "hmm",
        "specifically",
        "namely",
        "precisely",
    }
)
_PRAISE_OPENERS = frozenset({"great", "good", "perfect", "nice", "awesome", "cool", "excellent", "lovely"})
"""Words that open a line with praise when a comma follows ("great, now ..."; not "nice and slowly")."""
_OPENING_PHRASES = tuple(
    tuple(p.split())
    for p in (
        "sorry to bother you",
        "excuse me",
        "i think",
        "i guess",
        "i believe",
        "i suppose",
        "if you please",
    )
)
_CORRECTION_WORDS = frozenset({"no", "nope", "actually", "sorry", "wait", "oops", "oh"})
"""A line that starts with one of these corrects the line before ("actually, the bowl")."""
_HEDGES = frozenset({"about", "roughly", "approximately", "around", "like", "maybe", "say", "some", "nearly", "almost"})
_ANYWHERE_DROPPED = (
    ("please",),
    ("whatever", "you", "do"),
    ("i", "do", "n't", "know", ","),
    ("kindly",),
    ("thanks", "a", "lot"),
    ("thanks", "so", "much"),
    ("thank", "you", "so", "much"),
    ("thanks",),
    ("thank", "you"),
    ("cheers",),
    ("when", "you", "get", "a", "chance"),
    ("when", "you", "get", "the", "chance"),
    ("when", "you", "can"),
    ("whenever", "you", "can"),
    ("when", "you", "have", "a", "moment"),
    ("when", "you", "have", "a", "sec"),
    ("if", "you", "can"),
    ("if", "you", "could"),
    ("if", "you", "would"),
    ("if", "possible"),
    ("if", "you", "do", "n't", "mind"),
    ("if", "you", "dont", "mind"),
    ("if", "it", "'s", "not", "too", "much", "trouble"),
    ("if", "it", "is", "not", "too", "much", "trouble"),
    ("if", "it", "'s", "no", "trouble"),
    ("if", "that", "'s", "ok"),
    ("if", "that", "'s", "okay"),
    ("if", "that", "is", "ok"),
    ("if", "that", "is", "okay"),
    ("if", "that", "makes", "sense"),
    ("if", "that", "'s", "clear"),
    ("real", "quick"),
    ("for", "me", "please"),
    ("i", "think"),
    ("i", "guess"),
    ("i", "believe"),
    ("kind", "of"),
    ("sort", "of"),
    ("somewhere",),  # "put it down somewhere": no place said
)
_REQUEST_WRAPPERS = sorted(
    (
        tuple(p.split())
        for p in (
            "could you",
            "can you",
            "would you",
            "will you",
            "could you possibly",
            "can you possibly",
            "would you be able to",
            "are you able to",
            "would you be so kind as to",
            "do you think you could",
            "do you think you can",
            "is it possible to",
            "is it possible for you to",
            "would it be possible to",
            "would it be possible for you to",
            "is there any way you could",
            "is there any way you can",
            "is there a way you could",
            "any chance you could",
            "any chance you can",
            "i need you to",
            "i want you to",
            "i would like you to",
            "i 'd like you to",
            "id like you to",
            "i would love for you to",
            "i 'd love for you to",
            "i need to",
            "i want to",
            "we need to",
            "we need you to",
            "you need to",
            "you should",
            "you can",
            "you could",
            "you have to",
            "you must",
            "you will",
            "you 're going to",
            "you are going to",
            "you 'll",
            "let 's",
            "let us",
            "go ahead and",
            "try to",
            "try and",
            "could ya",
            "can ya",
            "i 'd like to",
            "i would like to",
            "what i 'd like is for you to",
            "what i would like is for you to",
            "what i want is for you to",
            "what i need is for you to",
            "what i 'd like you to do is",
            "what i want you to do is",
            "what i need you to do is",
        )
    ),
    key=lambda p: -len(p),
)
_GERUND_WRAPPERS = (
    ("would", "you", "mind"),
    ("do", "you", "mind"),
    ("would", "you", "mind", "maybe"),
    ("mind",),  # "mind putting that on the book?" (the "would you" left out)
)
_WANT_FRAMES = sorted(
    (
        tuple(p.split())
        for p in (
            "i want",
            "i need",
            "i 'd like",
            "i would like",
            "id like",
            "i 'll take",
            "i 'll have",
            "can i have",
            "could i have",
            "may i have",
            "can i get",
            "could i get",
            "i 'd love",
            "give me",
            "hand me",
            "pass me",
            "bring me",
            "get me",
            "fetch me",
            "grab me",
            "it 's",
            "it is",
            "that 's",
            "that is",
            "this is",
            "i mean",
            "i meant",
            "what i want is",
            "what i actually want is",
            "what i 'd like is",
            "what i would like is",
            "what i need is",
            "all i want is",
            "i 'll need",
            "i will need",
            "start with",
            "begin with",
        )
    ),
    key=lambda p: -len(p),
)
_SETUP_OPENERS = tuple(
    tuple(p.split())
    for p in (
        "there is",
        "there are",
        "there 's",
        "there were",
        "there will be",
        "i see",
        "i can see",
        "you see",
        "you can see",
        "you 'll see",
        "you will see",
        "you have",
        "we have",
        "i have",
        "here are",
        "here is",
        "here 's",
        "in front of you are",
        "in front of you there",
        "on the table there",
        "on the table are",
        "on the table is",
        "look at",
        "you know",
        "do you see",
        "can you see",
        "see",
        "notice",
        "you notice",
    )
)


def _project_words() -> set[str]:
    """The words the grounding knows in advance (seed, training and held-out words, closed classes,
    numbers and units, colour and category names and their plurals)."""
    words = (
        set(lexicon.CLOSED_CLASS_TAGS)
        | set(lexicon.NUMBER_WORDS)
        | set(lexicon.UNIT_METRES)
        | set(numbers.NUMBER_WORDS)
    )
    for table in (lexicon.SEEDS, lexicon.TRAIN_WORDS, lexicon.HELD_OUT_WORDS):
        for phrases in table.values():
            for phrase in phrases:
                words.update(phrase.split())
    for item in (*vocabulary.COLOURS, *vocabulary.CATEGORY_INFO):
        for phrase in (item.name, *getattr(item, "aliases", ()), *item.seed_words, *item.training_words):
            words.update(phrase.split())
    for category in vocabulary.category_words():
        words.add(plural(category))
    words.update(("ones", "please", "thanks", "okay", "mind", "want", "need", "hand", "give", "bring", "pass"))
    words.update(_FILLERS, _CLAUSE_OPENERS, _HEDGES, _SHORTHAND, (w.replace("'", "") for w in _CONTRACTIONS))
    for phrases in (
        _ANYWHERE_DROPPED,
        _REQUEST_WRAPPERS,
        _GERUND_WRAPPERS,
        _WANT_FRAMES,
        _SETUP_OPENERS,
        _OPENING_PHRASES,
        _SPEAKER_VIEW,
        _ROBOT_VIEW,
    ):
        for phrase in phrases:
            words.update(w for w in phrase if w.isalpha())
    return {w for w in words if w}


_OPTIONS_CACHE_SIZE = 10_000
"""At most this many typed words keep their correction candidates (a scene-independent cache)."""
_COARSE_TAGS = {"NNS": "NN", "JJS": "JJ", "RP": "DIR"}


def _word_tags() -> dict[str, set[str]]:
    """The part of speech of the vocabulary's words, in the tagger's coarse tags (NNS as NN)."""
    tags: dict[str, set[str]] = {}

    def add(word, tag):
        tags.setdefault(word, set()).add(_COARSE_TAGS.get(tag, tag))

    for word, tag in lexicon.CLOSED_CLASS_TAGS.items():
        add(word, tag)
    for word in vocabulary.colour_words():
        add(word, "JJ")
    for word in vocabulary.category_words():
        for form in (word, plural(word)):
            add(form, "NN")
    for command in lexicon.COMMANDS:
        for phrase in (*lexicon.TRAIN_WORDS[command], *lexicon.HELD_OUT_WORDS.get(command, ())):
            add(phrase.split()[0], "VB")
    for key, words in lexicon.SEEDS.items():
        kind = key.split("=")[0]
        tag = {"direction": "DIR", "speed": "RB", "orientation": "JJ", "command": "VB"}.get(kind)
        if tag:
            for phrase in words:
                add(phrase.split()[0], tag)
    return tags


_ORDINAL_DIGITS = {
    1: "first",
    2: "second",
    3: "third",
    4: "fourth",
    5: "fifth",
    6: "sixth",
    7: "seventh",
    8: "eighth",
    9: "ninth",
    10: "tenth",
}
_TOKEN = re.compile(r"(?<![\w.])[-+]?(?:\d+(?:\.\d+)?|\.\d+)(?:e[-+]?\d+)?(?![\w])|\w+(?:'\w+)?|'\w+|\S")
_DIGIT_LETTER = re.compile(r"(\d)((?!e[-+]?\d)[a-z])")
_ORDINAL = re.compile(r"\b(\d+)(?:st|nd|rd|th)\b")


def _merge_afterthoughts(sentences: list[list[str]]) -> list[list[str]]:
    """A sentence that only says whose side ("My left.", "From your point of view.") joins the one before."""
    out: list[list[str]] = []
    for sentence in sentences:
        words = tuple(sentence)
        while len(words) > 2 and (words[0] in _FILLERS or words[0] in _CLAUSE_OPENERS or words[0] == ","):
            words = words[1:]  # "... on your side . well , your left": the side said again, after an opener
        side_only = len(words) == 2 and words[0] in ("my", "your") and words[1] in ("left", "right")
        if out and (side_only or words in _SPEAKER_VIEW or words in _ROBOT_VIEW):
            out[-1] = [*out[-1], ",", *words]
        else:
            out.append(list(sentence))
    return out


def _has_existential(tokens: list[str]) -> bool:
    """Whether a sentence says what there is ("in the row closest to me there 's a blue one")."""
    return any(tokens[k] == "there" and tokens[k + 1] in ("'s", "is", "are", "'re") for k in range(len(tokens) - 1))


def _is_setup(sentence: list[str]) -> bool:
    """Whether a sentence sets the scene ("there are ...", "you see ...", or a question about
    where something is before a command that points at it: "which block is on my left?")."""
    return (
        _starts_with(sentence, _SETUP_OPENERS)
        or _has_existential(sentence)
        or setup_sentences.question_object(sentence) is not None
        or setup_sentences.describes_place(sentence)
    )


def _starts_with(tokens: list[str], phrases) -> bool:
    return any(tuple(tokens[: len(p)]) == p for p in phrases)


def _drop_phrases(tokens: list[str], phrases) -> list[str]:
    """`tokens` without the phrases of the table `phrases` (at each place the first that matches)."""
    by_first = _by_first_word(phrases)
    out, i = [], 0
    while i < len(tokens):
        for phrase in by_first.get(tokens[i], ()):
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                i += len(phrase)
                break
        else:
            out.append(tokens[i])
            i += 1
    return out


_FIRST_WORD_INDEX: dict[int, tuple[object, dict[str, list[tuple[str, ...]]]]] = {}


def _by_first_word(phrases) -> dict[str, list[tuple[str, ...]]]:
    """The phrases of a table by their first word, in table order (built once per table)."""
    held = _FIRST_WORD_INDEX.get(id(phrases))
    if held is None or held[0] is not phrases:
        index: dict[str, list[tuple[str, ...]]] = {}
        for phrase in phrases:
            index.setdefault(phrase[0], []).append(phrase)
        held = (phrases, index)
        _FIRST_WORD_INDEX[id(phrases)] = held
    return held[1]


def after_opener(tokens: list[str], i: int) -> int | None:
    """Index after a clause opener at tokens[i] ("okay , ..." -> the next word), or of the "no" of
    "wait , no , ..." or the "do" of "wait , do n't ..." (a correction, as "no , ..." is, not a
    stop); None if there is none."""
    n = len(tokens)
    if tokens[i] in _CLAUSE_OPENERS and i + 1 < n:
        if tokens[i] == "now" and tokens[i + 1] == "that":
            return None  # "now that you 've got it , ...": an aside (chatter.drop_asides), not an opener
        return i + 1 + (1 if tokens[i + 1] == "," else 0)
    if tokens[i] in _PRAISE_OPENERS and i + 2 < n and tokens[i + 1] == ",":
        return i + 2  # "great , now put it down ...": praise of what was done, then the command
    if tokens[i] == "wait":
        j = i + 1 + (1 if i + 1 < n and tokens[i + 1] == "," else 0)
        if j < n - 1 and tokens[j] in ("no", "nope"):
            return j
        if j > i + 1 and j < n - 1 and tokens[j] in ("do", "never"):
            return j  # "wait , do n't put it in the bowl , ...": the correction says what to do
    return None


def scene_word_set(scene_words) -> frozenset[str]:
    """The words of the scene's object names, and their plurals ("white_cup" -> white, cup, cups)."""
    out = set()
    for name in scene_words:
        for part in re.split(r"[^a-z]+", str(name).lower()):
            if len(part) >= 2:
                out.add(part)
                out.add(plural(part))
    return frozenset(out)


_SIZE_COMPARATIVES = {
    "smaller": "smallest",
    "tinier": "smallest",
    "bigger": "biggest",
    "larger": "largest",
    "taller": "tallest",
    "shorter": "shortest",
}
"""Size comparatives and the superlatives they mean in a referring expression ("the smaller of the
two white blocks", "the bigger yellow block": of the objects compared, the one at that end)."""
_SMALL_WORDS = frozenset({"little", "tiny", "teeny"})
"""Words for a small size ("the little red one"), read as "small"."""


def size_words(tokens: list[str]) -> list[str]:
    """Size words as the grounding knows them: comparatives as superlatives, and "little" or
    "tiny" as "small" where it is a size: after a determiner ("the little cup", not the amount of
    "a little") or opening the text ("little yellow block")."""
    out = []
    for i, token in enumerate(tokens):
        if token in _SIZE_COMPARATIVES and (i + 1 == len(tokens) or tokens[i + 1] != "than"):
            token = _SIZE_COMPARATIVES[token]
        elif token in _SMALL_WORDS and (i == 0 or tokens[i - 1] in _SIZE_DETERMINERS or tokens[i - 1] in _SMALL_WORDS):
            token = "small"
        out.append(token)
    return out


def expand_shorthand(tokens: list[str]) -> list[str]:
    """Shorthand and contractions, with or without the apostrophe ("dont" -> "do n't")."""
    out: list[str] = []
    for i, token in enumerate(tokens):
        following = tokens[i + 1] if i + 1 < len(tokens) else None
        if token == "its" and following in _FOLLOWS_ITS_AS_IT_IS:
            out.extend(("it", "'s"))
        elif token in _SHORTHAND:
            out.extend(_SHORTHAND[token].split())
        elif token == "2" and following in _AFTER_CARELESS_TO and i and tokens[i - 1] not in _NUMBER_CONTEXT:
            out.append("to")  # "closest 2 me", "next 2 the cup"
        elif token in _CONTRACTIONS:
            out.extend(_CONTRACTIONS[token].split())
        elif token.endswith("n't") and len(token) > 3:
            out.extend((token[:-3], "n't"))
        elif "'" in token[1:] and token[0] != "'":
            head, tail = token.split("'", 1)
            out.extend((head, "'" + tail))
        else:
            out.append(token)
    return out
