"""Discourse rewrites of the front end: what a sentence's pronouns and fragments stand for.

People talk in pieces: they name the object first and ask afterwards ("the red block, yeah that
one, could you grab it"), answer with a fragment ("on the plate", "up a bit", "not on the book"),
correct one word of what they said before ("no, not the bowl, the plate"), and set a scene
before they ask ("you know the big box over there? I want the blue book right next to it").
The corpus generator writes whole imperative sentences, so these functions rewrite the pieces
into one ("grab the red block", "put it on the plate", "move a bit up", "put it on the plate").

They work on one sentence's tokens (frontend.py has already lower-cased, split, spelled and
stripped the politeness) with the tagger's tags, and only move, copy or complete words the
person said (a fragment gets the verb its preposition asks for, "put" before a place, "move"
before a direction, as the question it answers would have said it). They never choose an object,
a command or a relation: the learned factors read the rewritten sentence, and the result shows
it (`normalized_text`).

    resolve_topic(tokens, tags)                 # "the red one , pick it up" -> "pick the red one up"
    merge_topic_sentences(sentences, tag)       # "the red one . pick it up" -> one sentence, as above
    complete_fragment(tokens, tags)             # "on the plate" -> "put it on the plate"
    negation_last(tokens)                       # "do n't put it on x , put it on y" -> "put it on y , but do n't put it on x"
    correct_previous(tokens, tags, previous)    # "not the bowl , the plate" after "put it in the bowl"
    hand_over(tokens, tags)                     # "bring the cup to me" -> "the cup" (as "bring me the cup")
    attach_side(tokens, tags)                   # "block , your side" -> "block on your side"
    is_rejection(tokens)                        # "not those" (of what a set-up sentence showed)
    describe_context(sentences, tags_of)        # what set-up sentences describe ("a red block right next to the cup")
"""

from __future__ import annotations

from typing import Callable, Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon

NP_START_TAGS = frozenset({"DT", "JJ", "JJS", "ORD", "NN", "NNS", "CD", "PRPS"})
"""Tags a noun phrase may start with."""
VERB_TAGS = frozenset({"VB"})
OBJECT_PRONOUNS = frozenset({"it", "them", "that", "this", "those", "these"})
"""Words that stand for an object named elsewhere ("grab it", "grab that")."""
ECHO_SEGMENTS = frozenset({("that", "one"), ("this", "one"), ("that",), ("this",), ("that", "one", "there"),
                           ("the", "one"), ("that", "'s", "the", "one"), ("that", "is", "the", "one"),
                           ("yes",), ("right",)})
"""Comma-separated asides that only point again at the noun phrase just said ("the red block, yeah that one, ...")."""
PLACE_PREPOSITIONS = frozenset({"on", "onto", "in", "into", "inside", "next", "beside", "near", "behind", "between",
                                "under", "over", "above", "below", "atop", "to", "by", "alongside", "right", "just",
                                "closer", "toward", "towards", "away", "far", "back"})
"""Words a place phrase may start with ("on the plate", "next to the cup", "to the left of the bowl",
"right next to it", "back in the bowl")."""
DIRECTION_WORDS = frozenset(word for key, words in lexicon.SEEDS.items() if key.startswith("direction=")
                            for word in words) | {"forwards", "backwards", "upwards", "downwards", "further"}
"""Words that name a direction of motion ("up", "left", "higher")."""
NEGATIONS = (("do", "n't"), ("do", "not"), ("never",), ("not",))
FRAGMENT_STARTS = PLACE_PREPOSITIONS | DIRECTION_WORDS | {"not", "a", "an", "some", "do", "never"}
"""First words of a sentence `complete_fragment` or `negation_last` may rewrite."""
SUPPORT_WORDS = frozenset({"on", "onto", "in", "into", "inside"})


def segments(tokens: Sequence[str]) -> list[list[str]]:
    """`tokens` split at commas (the commas dropped)."""
    out: list[list[str]] = [[]]
    for token in tokens:
        if token == ",":
            out.append([])
        else:
            out[-1].append(token)
    return [s for s in out]


def _join(parts: Sequence[Sequence[str]]) -> list[str]:
    out: list[str] = []
    for part in parts:
        if not part:
            continue
        if out:
            out.append(",")
        out.extend(part)
    return out


def _is_noun_phrase(tokens: Sequence[str], tags: Sequence[str]) -> bool:
    """Whether a segment is a noun phrase on its own: it starts like one, names a noun and has no verb."""
    return (bool(tokens) and tags[0] in NP_START_TAGS and tokens[0] not in OBJECT_PRONOUNS - {"that", "this"}
            and any(t in ("NN", "NNS") for t in tags) and not any(t in VERB_TAGS for t in tags)
            and tuple(tokens) not in ECHO_SEGMENTS)


def _pronoun_position(tokens: Sequence[str], tags: Sequence[str]) -> int:
    """Index of the object pronoun of a command segment ("grab it", "pick it up", "grab that"), or -1."""
    for k in range(1, len(tokens)):
        word = tokens[k]
        if word in ("it", "them"):
            return k
        if word in ("that", "this") and (k + 1 == len(tokens) or tags[k + 1] not in ("NN", "NNS", "JJ", "JJS", "ORD")
                                         and tokens[k + 1] != "one"):
            return k
        if word in ("that", "this") and tokens[k + 1:k + 2] == ["one"]:
            return k
    return -1


def resolve_topic(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """A noun phrase said first and picked up by a pronoun later (left dislocation) put in the
    pronoun's place: "the red block , that one , grab it" -> "grab the red block"; "the white
    can , it 's on my left , bring it to me" -> "bring the white can on my left to me". Other
    sentences are returned as they are."""
    if "," not in tokens:
        return tokens
    parts, part_tags, k = [], [], 0
    for part in segments(tokens):
        parts.append(part)
        part_tags.append(list(tags[k:k + len(part)]))
        k += len(part) + 1
    while len(parts) > 2 and tuple(parts[0]) in ECHO_SEGMENTS:  # "that one , the green block , grab it"
        parts, part_tags = parts[1:], part_tags[1:]
    if not _is_noun_phrase(parts[0], part_tags[0]):
        return tokens
    topic = list(parts[0])
    index = 1
    while index < len(parts):
        part = parts[index]
        if tuple(part) in ECHO_SEGMENTS or not part:
            index += 1
        elif part[:1] in (["it"], ["that"], ["which"]) and part[1:2] in (["'s"], ["is"]) and len(part) > 2:
            topic += part[2:]  # "..., it 's on my left, ..." says where the topic is
            index += 1
        else:
            break
    if index >= len(parts) or part_tags[index][:1] != ["VB"]:
        return tokens
    command, command_tags = parts[index], part_tags[index]
    at = _pronoun_position(command, command_tags)
    if at < 0:
        return tokens
    width = 2 if command[at + 1:at + 2] == ["one"] else 1
    if topic[0] in ("that", "this", "those", "these"):
        topic = ["the", *topic[1:]]
    rewritten = [*command[:at], *topic, *command[at + width:]]
    return _join([rewritten, *parts[index + 1:]])


def merge_topic_sentences(sentences: list[list[str]], tag) -> list[list[str]]:
    """A sentence that is only a noun phrase followed by a command whose pronoun takes it, made
    one sentence ("I want the third green one. Please pick it up slowly." -> "pick the third
    green one up slowly"), by `resolve_topic`."""
    out: list[list[str]] = []
    for sentence in sentences:
        if out and "," not in out[-1] and _is_noun_phrase(out[-1], tags_of(tag, out[-1])):
            joined = [*out[-1], ",", *sentence]
            merged = resolve_topic(joined, tags_of(tag, joined))
            if merged is not joined:
                out[-1] = merged
                continue
        out.append(sentence)
    return out


def complete_fragment(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """A sentence with no verb that answers "where?" or "which way?" completed with the verb the
    answer implies: "on the plate" -> "put it on the plate", "not on the book" -> "do n't put it
    on the book", "up a bit" -> "move a bit up", "a little to the left" -> "move a little to the
    left". Sentences with a verb, and noun phrases ("the red one": the model reads a bare noun
    phrase as a request for it), are returned as they are."""
    if not tokens or any(t in VERB_TAGS and w not in DIRECTION_WORDS for w, t in zip(tokens, tags)):
        return tokens
    parts = segments(tokens)
    if len(parts) > 1 and tuple(parts[0]) in CORRECTION_MARKERS:  # "no , on the plate"
        rest = tokens[len(parts[0]) + 1:]
        completed = complete_fragment(rest, tags[len(parts[0]) + 1:])
        return completed if completed is not rest else tokens
    if len(parts) == 2 and parts[0][:1] == ["not"]:  # "not there , on the plate"
        first, second = parts[0], parts[1]
        done_first = complete_fragment(first, tags[:len(first)])
        done_second = complete_fragment(second, tags[len(first) + 1:])
        if done_first is not first and done_second is not second:
            # "not there": where the previous line was going, which the new place replaces
            # (kept, "there" would be read as this sentence's own place)
            return done_second if first[1:] in (["there"], ["here"]) else [*done_second, ",", "but", *done_first]
        return tokens
    negation: list[str] = []
    body = list(tokens)
    if body[0] == "not" and len(body) > 1:
        negation, body = ["do", "n't"], body[1:]
        if body in (["there"], ["here"]):
            return [*negation, "put", "it", *body]
    first = body[0]
    if first in PLACE_PREPOSITIONS and first not in DIRECTION_WORDS - {"right", "back"} and len(body) > 1 \
            and any(w in PLACE_PREPOSITIONS for w in body[:3]) and _has_landmark(body):
        return [*negation, "put", "it", *body]
    if not negation and first in DIRECTION_WORDS:
        amount = body[1:]
        if not amount:
            return ["move", first]
        if amount[0] in ("a", "an", "some") or tags[len(tokens) - len(amount)] in ("CD", "AMT"):
            return ["move", *amount, first]
    if not negation and first in ("a", "an", "some") and len(body) > 2 and tags[1] == "AMT" \
            and any(w in DIRECTION_WORDS for w in body[2:]):
        return ["move", *body]
    return tokens


def _has_landmark(body: Sequence[str]) -> bool:
    return any(w in ("the", "it", "that", "this", "there", "here", "me", "you", "them") or w in _CATEGORY_WORDS
               or w in _COLOUR_WORDS for w in body[1:])


_CATEGORY_WORDS = vocabulary.category_words()
_COLOUR_WORDS = vocabulary.colour_words()


def _negation_length(tokens: Sequence[str]) -> int:
    for phrase in NEGATIONS[:3]:
        if tuple(tokens[:len(phrase)]) == phrase:
            return len(phrase)
    return 0


def negation_last(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """A "don't" clause said before the clause that says what to do instead moved after it, as
    the corpus says it: "do n't put it on the laptop , put it on the book" -> "put it on the book
    , but do n't put it on the laptop" (the first clause is the main one)."""
    parts = segments(tokens)
    if len(parts) != 2 or not _negation_length(parts[0]):
        return tokens
    second = parts[1]
    if second[:1] in (["but"], ["and"], ["instead"]):
        second = second[1:]
    start = len(parts[0]) + 1 + (len(parts[1]) - len(second))
    if not second or tags[start] not in VERB_TAGS or _negation_length(second):
        return tokens
    return [*second, ",", "but", *parts[0]]


def correct_previous(tokens: list[str], tags: Sequence[str], previous: Sequence[str]) -> list[str]:
    """A correction of one noun phrase of the previous sentence ("not the bowl , the plate", "the
    plate , not the bowl", "no , the plate not the bowl") said as the previous sentence with the
    noun phrase replaced: after "put it in the bowl" -> "put it on the plate". The preposition
    before it changes only when the new object is one things go on and not in, or the reverse
    (vocabulary.Category.holds). Returns `tokens` when the sentence is not such a correction or
    the previous sentence does not hold the noun phrase corrected."""
    parts = [p for p in segments(tokens) if p]
    marked = bool(parts) and tuple(parts[0]) in CORRECTION_MARKERS
    if marked:
        parts = parts[1:]
    if len(parts) == 1 and "not" in parts[0][1:]:
        k = parts[0].index("not")  # "the plate not the bowl"
        parts = [parts[0][:k], parts[0][k:]]
    if not previous:
        return tokens
    if marked and len(parts) == 1 and parts[0][0] in ("the", "that", "this") and _head(parts[0]) in _HOLDERS:
        # "no , the bowl" after "put it on the plate": a new landmark for the place
        landmark = _landmark_span(previous)
        if landmark is not None:
            return _replace(previous, landmark, ["the", *parts[0][1:]])
    if len(parts) != 2:
        return tokens
    negated = [p for p in parts if p[0] == "not"]
    if len(negated) != 1:
        return tokens
    wrong = negated[0][1:]
    right = parts[1] if parts[0] is negated[0] else parts[0]
    wrong_head, right_head = _head(wrong), _head(right)
    if not wrong or not right or wrong_head is None or right_head is None or wrong_head == right_head and wrong == right:
        return tokens
    start = _find(previous, wrong)
    if start < 0:
        return tokens
    return _replace(previous, (start, start + len(wrong)), right)


def _replace(previous: Sequence[str], span: tuple[int, int], noun_phrase: list[str]) -> list[str]:
    """`previous` with the noun phrase at `span` replaced, its preposition fitted to the new one."""
    before = list(previous[:span[0]])
    head = _head(noun_phrase)
    if before and before[-1] in SUPPORT_WORDS and head is not None:
        before[-1] = _preposition_for(before[-1], head)
    return [*before, *noun_phrase, *previous[span[1]:]]


def _landmark_span(previous: Sequence[str]) -> tuple[int, int] | None:
    """The (start, end) of the landmark of the last "on/in the X" of a sentence, X something
    things go on or in, or None."""
    for k in range(len(previous) - 2, -1, -1):
        if previous[k] in SUPPORT_WORDS and previous[k + 1] in ("the", "that", "this"):
            end = k + 2
            while end < len(previous) and previous[end] not in _CATEGORY_WORDS and previous[end] not in (",", "and"):
                end += 1
            if end < len(previous) and _CATEGORY_WORDS.get(previous[end]) in _HOLDERS:
                return k + 1, end + 1
    return None


def _head(noun_phrase: Sequence[str]) -> str | None:
    for word in reversed(noun_phrase):
        if word in _CATEGORY_WORDS:
            return _CATEGORY_WORDS[word]
    return None


def _find(tokens: Sequence[str], phrase: Sequence[str]) -> int:
    n = len(phrase)
    for k in range(len(tokens) - n + 1):
        if list(tokens[k:k + n]) == list(phrase):
            return k
    return -1


_HOLDS = {c.name: c.holds for c in vocabulary.CATEGORY_INFO}
_HOLDERS = frozenset(vocabulary.SUPPORT_CATEGORIES)
CORRECTION_MARKERS = frozenset({("no",), ("sorry",), ("no", "sorry"), ("oops",), ("wait",), ("no", "wait"), ("no", "no"),
                                ("nope",), ("no", "no", "no")})
"""Comma-separated words a correction starts with ("no, not the bowl, the plate")."""


def _preposition_for(preposition: str, category: str) -> str:
    """"in" becomes "on" before a category things only go on (a plate), and the reverse."""
    holds = _HOLDS.get(category, frozenset())
    kind = "in" if preposition in ("in", "into", "inside") else "on"
    if len(holds) == 1 and kind not in holds:
        return next(iter(holds))
    return preposition


# ------------------------------------------------------------------------------ set-up sentences
EXISTENTIAL = (("there", "'s"), ("there", "is"), ("there", "are"), ("there", "'re"), ("there", "were"))


def described_objects(sentence: Sequence[str], tags: Sequence[str]) -> list[list[str]]:
    """The objects a set-up sentence describes, each as a definite noun phrase with what the
    sentence says of where it is: "there 's a cup over on your right side and right next to it
    there 's a red block" -> [the cup over on your right side], [the red block right next to the
    cup]; "you know the big box over there" -> [the big box over there]."""
    out: list[list[str]] = []
    for clause in _conjuncts(sentence, tags):
        words, clause_tags = clause
        before: list[str] = []
        k = 0
        for phrase in EXISTENTIAL:
            at = _find(words, phrase)
            if at >= 0:
                before, k = list(words[:at]), at + len(phrase)
                break
        noun_phrase, end = _noun_phrase(words, clause_tags, k)
        if not noun_phrase:
            continue
        after = list(words[end:])
        after = after[:after.index(",")] if "," in after else after
        if before and before[0] in PLACE_PREPOSITIONS:
            where = before
        elif after and after[0] in PLACE_PREPOSITIONS | {"sitting", "standing", "lying", "that", "which"}:
            where = after
        else:
            where = []
        if out and "it" in where:  # "right next to it": the object described before
            where = [w for part in (_bare(out[-1]) if w == "it" else [w] for w in where) for w in part]
        out.append(["the", *noun_phrase[1:]] + where if noun_phrase[0] in ("a", "an", "the", "one", "that", "this")
                   else ["the", *noun_phrase] + where)
    return out


def _bare(noun_phrase: Sequence[str]) -> list[str]:
    """A described noun phrase without what it says of where the object is ("the cup")."""
    for k, word in enumerate(noun_phrase):
        if word in _CATEGORY_WORDS:
            return list(noun_phrase[:k + 1])
    return list(noun_phrase)


def _conjuncts(sentence: Sequence[str], tags: Sequence[str]):
    """The sentence split at "and" between clauses (before an existential or a place phrase)."""
    out, start = [], 0
    for k, word in enumerate(sentence):
        if word == "and" and k > start and (tuple(sentence[k + 1:k + 3]) in EXISTENTIAL
                                             or sentence[k + 1:k + 2] and sentence[k + 1] in PLACE_PREPOSITIONS):
            out.append((sentence[start:k], tags[start:k]))
            start = k + 1
    out.append((sentence[start:], tags[start:]))
    return out


def _noun_phrase(words: Sequence[str], tags: Sequence[str], k: int) -> tuple[list[str], int]:
    """The noun phrase starting at or after words[k] (determiner, adjectives, nouns), and its end."""
    while k < len(words) and tags[k] not in NP_START_TAGS:
        k += 1
    start = k
    while k < len(words) and tags[k] in NP_START_TAGS and tags[k] != "PRPS" or (k < len(words) and words[k] == "one"):
        k += 1
        if k > start and tags[k - 1] in ("NN", "NNS") and (k >= len(words) or tags[k] not in ("NN", "NNS")):
            break
    phrase = list(words[start:k])
    if not any(w in _CATEGORY_WORDS or _singular(w) in _CATEGORY_WORDS for w in phrase):
        return [], k
    return phrase, k


def _singular(word: str) -> str:
    return word[:-2] if word.endswith("es") and word[:-2] in _CATEGORY_WORDS else word[:-1] if word.endswith("s") else word


def resolve_from_context(tokens: list[str], tags: Sequence[str], described: Sequence[Sequence[str]]) -> list[str]:
    """A command's pointers at what the set-up sentences described, replaced by the description:
    "that red block" -> "the red block right next to the cup" when the set-up said "right next
    to it (the cup) there 's a red block"; "next to it" -> "next to the big box" after "you know
    the big box over there ?". Only demonstratives ("that", "this") and an "it" after a
    preposition are replaced, and only by a description whose colour and category fit."""
    if not described:
        return tokens
    out: list[str] = []
    k = 0
    while k < len(tokens):
        word = tokens[k]
        if word in ("that", "this") and k + 1 < len(tokens) and tags[k + 1] in ("JJ", "NN", "NNS"):
            end = k + 1
            while end < len(tokens) and tags[end] == "JJ":
                end += 1
            if end < len(tokens) and tokens[end] in _CATEGORY_WORDS:
                said = tokens[k + 1:end + 1]
                match = [d for d in described if _fits(said, d)]
                if len(match) == 1:
                    out.extend(match[0])
                    k = end + 1
                    continue
        if word == "it" and k > 0 and tags[k - 1] == "IN" and len(described) == 1:
            out.extend(_bare(described[0]))
            k += 1
            continue
        out.append(word)
        k += 1
    return out


def _fits(said: Sequence[str], description: Sequence[str]) -> bool:
    head = _bare(description)
    category = _CATEGORY_WORDS.get(said[-1])
    if category is None or _CATEGORY_WORDS.get(head[-1]) != category:
        return False
    colours = {_COLOUR_WORDS[w] for w in said if w in _COLOUR_WORDS}
    return colours <= {_COLOUR_WORDS[w] for w in head if w in _COLOUR_WORDS}


def tags_of(tag: Callable[[list[str]], Sequence[str]] | None, tokens: list[str]) -> list[str]:
    """The tagger's tags of `tokens`, or the closed-class tags when there is no tagger."""
    if tag is not None:
        return list(tag(tokens))
    return [lexicon.CLOSED_CLASS_TAGS.get(w, "NN") for w in tokens]


PUT_DOWN_VERBS = frozenset({"put", "set", "lay", "place"})


def complete_put_down(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """"put it down" that says no place, said with the place "down" means here, the table under
    it: "put it down gently" -> "put it down on the table gently"."""
    for k in range(2, len(tokens)):
        if tokens[k] == "down" and tokens[k - 2] in PUT_DOWN_VERBS and tokens[k - 1] in ("it", "them", "that", "this"):
            rest = tokens[k + 1:]
            if any(w in PLACE_PREPOSITIONS - {"right", "just"} or w in ("there", "here", "where") for w in rest):
                return tokens
            return [*tokens[:k + 1], "on", "the", "table", *rest]
    return tokens


HAND_OVER_VERBS = frozenset({"bring", "hand", "give", "pass", "fetch", "get"})


def hand_over(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """"bring the white can to me" said as the front end says "bring me the white can": the noun
    phrase alone, which the model reads as a request for it (frontend.py's want frames)."""
    if len(tokens) > 3 and tokens[0] in HAND_OVER_VERBS and tokens[-2:] == ["to", "me"]:
        middle, middle_tags = tokens[1:-2], tags[1:-2]
        if middle[-1:] == ["over"]:
            middle, middle_tags = middle[:-1], middle_tags[:-1]
        if middle and middle_tags[0] in NP_START_TAGS and not any(t in VERB_TAGS for t in middle_tags) \
                and middle[0] not in OBJECT_PRONOUNS:
            return list(middle)
    return tokens


SIDE_WORDS = frozenset({"side", "left", "right"})


def attach_side(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """A bare "my side" / "your left" after a noun phrase said as where the object is: "block ,
    your side" -> "block on your side". (A side after a left/right relation, "to the left of the
    cup, my left", is whose left, which frontend.py has already written in.)"""
    parts = segments(tokens)
    if len(parts) < 2:
        return tokens
    out = [parts[0]]
    for part in parts[1:]:
        if len(part) == 2 and part[0] in ("my", "your") and part[1] in SIDE_WORDS and out[-1] \
                and not any(w in ("left", "right", "side") for w in out[-1]):
            out[-1] = [*out[-1], "on", *part]
        else:
            out.append(part)
    return tokens if len(out) == len(parts) else _join(out)


REJECTED = frozenset({("those",), ("these",), ("them",), ("that", "one"), ("this", "one"), ("that",), ("this",),
                      ("those", "ones"), ("these", "ones")})


def is_rejection(tokens: Sequence[str]) -> bool:
    """Whether a sentence only says which objects are not meant ("Not those.", "not that one"):
    after a set-up sentence it points at what the set-up showed, and the next sentence says
    which one is meant."""
    return tokens[:1] == ["not"] and tuple(tokens[1:]) in REJECTED
