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

    merge_apposition(tokens, tags)              # "grab the block , the one by the cup" -> "grab the block by the cup"
    drop_remarks(tokens, tags)                  # "the cup is full , carry it slowly" -> "carry the cup slowly"
    resolve_topic(tokens, tags)                 # "the red one , pick it up" -> "pick the red one up"
    merge_topic_sentences(sentences, tag)       # "the red one . pick it up" -> one sentence, as above
    complete_fragment(tokens, tags)             # "on the plate" -> "put it on the plate"
    negation_last(tokens)                       # "do n't put it on x , put it on y"
                                                #   -> "put it on y , but do n't put it on x"
    correct_previous(tokens, tags, previous)    # "not the bowl , the plate" after "put it in the bowl"
    hand_over(tokens, tags)                     # "bring the cup to me" -> "the cup" (as "bring me the cup")
    attach_side(tokens, tags)                   # "block , your side" -> "block on your side"

Set-up sentences ("There's a red block behind the cup.") are setup_sentences.py's.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.manner import SPEED_WORDS
from dgg_drake.grounding.token_parts import join_parts, segments

NP_START_TAGS = frozenset({"DT", "JJ", "JJS", "ORD", "NN", "NNS", "CD", "PRPS"})
"""Tags a noun phrase may start with."""
VERB_TAGS = frozenset({"VB"})
OBJECT_PRONOUNS = frozenset({"it", "them", "that", "this", "those", "these"})
"""Words that stand for an object named elsewhere ("grab it", "grab that")."""
ECHO_SEGMENTS = frozenset(
    {
        ("that", "one"),
        ("this", "one"),
        ("that",),
        ("this",),
        ("that", "one", "there"),
        ("the", "one"),
        ("that", "'s", "the", "one"),
        ("that", "is", "the", "one"),
        ("yes",),
        ("right",),
    }
)
"""Comma-separated asides that only point again at the noun phrase just said ("the red block, yeah that one, ...")."""
PLACE_PREPOSITIONS = frozenset(
    "on onto in into inside next beside near behind between under over above below atop to by alongside right just "
    "closer toward towards away far back".split()
)
"""Words a place phrase may start with ("on the plate", "next to the cup", "to the left of the bowl",
"right next to it", "back in the bowl")."""
DIRECTION_WORDS = frozenset(
    word for key, words in lexicon.SEEDS.items() if key.startswith("direction=") for word in words
) | {"forwards", "backwards", "upwards", "downwards", "further"}
"""Words that name a direction of motion ("up", "left", "higher")."""
NEGATIONS = (("do", "n't"), ("do", "not"), ("never",), ("not",))
FRAGMENT_STARTS = PLACE_PREPOSITIONS | DIRECTION_WORDS | SPEED_WORDS | {"not", "a", "an", "some", "do", "never", "more"}
"""First words of a sentence `complete_fragment` or `negation_last` may rewrite."""
SUPPORT_WORDS = frozenset({"on", "onto", "in", "into", "inside"})


def _is_noun_phrase(tokens: Sequence[str], tags: Sequence[str]) -> bool:
    """Whether a segment is a noun phrase on its own: it starts like one, names a noun and has no verb."""
    return (
        bool(tokens)
        and tags[0] in NP_START_TAGS
        and tokens[0] not in OBJECT_PRONOUNS - {"that", "this"}
        and any(t in ("NN", "NNS") for t in tags)
        and not any(t in VERB_TAGS for t in tags)
        and tuple(tokens) not in ECHO_SEGMENTS
    )


def _pronoun_position(tokens: Sequence[str], tags: Sequence[str]) -> int:
    """Index of the object pronoun of a command segment ("grab it", "pick it up", "grab that"), or -1."""
    for k in range(1, len(tokens)):
        word = tokens[k]
        if word in ("it", "them"):
            return k
        if word in ("that", "this") and (
            k + 1 == len(tokens)
            or tokens[k + 1] in _AFTER_PRONOUN
            or tags[k + 1] not in ("NN", "NNS", "JJ", "JJS", "ORD")
            and tokens[k + 1] != "one"
        ):
            return k
        if word in ("that", "this") and tokens[k + 1 : k + 2] == ["one"]:
            return k
    return -1


def merge_apposition(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """A "the one ..." said after a noun phrase to narrow it down, made part of it: "grab the
    block , the one next to the plate" -> "grab the block next to the plate"; "pick up the block ,
    the green one" -> "pick up the green block"."""
    if "," not in tokens or "one" not in tokens:
        return tokens
    parts = segments(tokens)
    out = [parts[0]]
    for part in parts[1:]:
        previous = out[-1]
        if part[:1] in (["the"], ["that"]) and "one" in part[1:4] and previous and previous[-1] in _CATEGORY_WORDS:
            k = part.index("one")
            adjectives, rest = part[1:k], part[k + 1 :]
            if all(
                w in _COLOUR_WORDS
                or lexicon.CLOSED_CLASS_TAGS.get(w) in ("JJ", "JJS")
                or w in ("big", "small", "little", "large", "tall")
                for w in adjectives
            ) and (adjectives or rest):
                head = len(previous) - 1
                if previous[0] in ("the", "that", "this", "a"):
                    # A noun phrase said alone ("the green one next to the plate , the one closest to
                    # me"): the appositive narrows its head, not the landmark it ends with.
                    head = next(j for j, w in enumerate(previous) if w in _CATEGORY_WORDS or w == "one")
                adjectives = [w for w in adjectives if w not in previous[: head + 1]]
                out[-1] = [*previous[:head], *adjectives, previous[head], *rest, *previous[head + 1 :]]
                continue
        out.append(part)
    return tokens if len(out) == len(parts) else join_parts(out)


REMARK_VERBS = frozenset({"is", "'s", "are", "'re", "was", "has", "have", "looks", "seems", "feels", "contains"})
"""Verbs of a remark about an object ("the cup is full", "the mug has water in it")."""


def _remark_subject(part: Sequence[str]) -> list[str] | None:
    """The subject of a remark segment ("the cup" of "the cup has water in it"; [] for "this one
    is delicate" or "it 's heavy"), with a place it says it is in ("the block" + "on the plate"),
    or None if the segment is no remark."""
    for h, word in enumerate(part[:5]):
        if word in REMARK_VERBS:
            subject = list(part[:h])
            if not subject or subject[0] not in ("the", "this", "that", "it", "my", "your") and not h == 0:
                return None
            if not subject or subject in (["it"], ["this"], ["that"]) or not any(w in _CATEGORY_WORDS for w in subject):
                return []
            rest = list(part[h + 1 :])
            return subject + rest if rest[:1] and rest[0] in PLACE_PREPOSITIONS and rest[0] != "in" else subject
        if word in _CATEGORY_WORDS or word == "one" or h == 0 and word in ("it", "this", "that"):
            continue  # ("that" after a noun starts a relative clause: no remark)
        if word not in _COLOUR_WORDS and word not in ("the", "my", "your", "big", "small", "little", "tall"):
            return None
    return None


def drop_remarks(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """Remarks about an object said before the command ("this one is a bit delicate , the cup has
    water in it , carry it over ...") left out, and the object they were about put in the
    command's pronoun ("carry the cup over ...")."""
    if "," not in tokens:
        return tokens
    parts, k, part_tags = segments(tokens), 0, []
    for part in parts:
        part_tags.append(tags[k : k + len(part)])
        k += len(part) + 1
    subject: list[str] = []
    index = 0
    while index < len(parts) and (found := _remark_subject(parts[index])) is not None:
        subject = found or subject
        index += 1
    if index == 0 or index >= len(parts) or part_tags[index][:1] != ["VB"]:
        return tokens
    command = parts[index]
    at = _pronoun_position(command, part_tags[index]) if subject else -1
    if at >= 0:
        width = 2 if command[at + 1 : at + 2] == ["one"] else 1
        command = [*command[:at], *subject, *command[at + width :]]
    return join_parts([command, *parts[index + 1 :]])


_AFTER_PRONOUN = PLACE_PREPOSITIONS | {"up", "down", "over", "away", "there", "here", "for", "and", "then"}
"""Words after "that" that make it a pronoun ("pick that up", "put that on the plate")."""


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
        part_tags.append(list(tags[k : k + len(part)]))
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
        elif part[0] in PLACE_PREPOSITIONS | {"over"} and _has_landmark(part) and "VB" not in part_tags[index]:
            topic += part  # "the blue cup , over by the book , ..."
            index += 1
        elif part_tags[index][:1] == ["JJS"] and len(part) > 1 and "VB" not in part_tags[index]:
            topic += part  # "the red one off by itself , nearest to me , ..."
            index += 1
        else:
            break
    if index >= len(parts) or part_tags[index][:1] != ["VB"]:
        return tokens
    command, command_tags = parts[index], part_tags[index]
    at = _pronoun_position(command, command_tags)
    if at < 0:
        return tokens
    width = 2 if command[at + 1 : at + 2] == ["one"] else 1
    if topic[0] in ("that", "this", "those", "these"):
        topic = ["the", *topic[1:]]
    rewritten = [*command[:at], *topic, *command[at + width :]]
    return join_parts([rewritten, *parts[index + 1 :]])


def merge_topic_sentences(sentences: list[list[str]], tag) -> list[list[str]]:
    """A sentence that is only a noun phrase followed by a command whose pronoun takes it, made
    one sentence ("I want the third green one. Please pick it up slowly." -> "pick the third
    green one up slowly"), by `resolve_topic`."""
    out: list[list[str]] = []
    for sentence in sentences:
        said = segments(out[-1])[0] if out else []  # "the red one , nearest to me": what follows says which
        if said and _is_noun_phrase(said, tags_of(tag, said)):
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
    parts = segments(tokens)
    if len(parts) > 1 and tuple(parts[0]) in CORRECTION_MARKERS:  # "no , on the plate"
        rest = tokens[len(parts[0]) + 1 :]
        completed = complete_fragment(rest, tags[len(parts[0]) + 1 :])
        return completed if completed is not rest else tokens
    if not tokens or any(
        t in VERB_TAGS and w not in DIRECTION_WORDS and not (k == 0 and w in FRAGMENT_STARTS)
        for k, (w, t) in enumerate(zip(tokens, tags))
    ):
        return tokens  # ("closer" and "higher" may be tagged as verbs)
    if len(parts) == 2 and parts[0][:1] == ["not"]:  # "not there , on the plate"
        first, second = parts[0], parts[1]
        done_first = complete_fragment(first, tags[: len(first)])
        done_second = complete_fragment(second, tags[len(first) + 1 :])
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
    if (
        first in PLACE_PREPOSITIONS
        and first not in DIRECTION_WORDS - {"right", "back"}
        and len(body) > 1
        and any(w in PLACE_PREPOSITIONS for w in body[:3])
        and _has_landmark(body)
    ):
        return [*negation, "put", "it", *body]
    if not negation and first in DIRECTION_WORDS:
        amount = body[1:]
        if not amount:
            return ["move", first]
        if amount[0] in ("a", "an", "some") or tags[len(tokens) - len(amount)] in ("CD", "AMT"):
            return ["move", *amount, first]
    if (
        not negation
        and (first in SPEED_WORDS or first == "more" and body[1:2] and body[1] in SPEED_WORDS)
        and all(w in SPEED_WORDS or w in ("more", "a", "bit", "little", "lot", "much") for w in body)
    ):
        return ["move", *body]  # "slower" (frontend: "more slowly"), "faster"
    if (
        not negation
        and first in ("a", "an", "some")
        and len(body) > 2
        and tags[1] == "AMT"
        and any(w in DIRECTION_WORDS for w in body[2:])
    ):
        return ["move", *body]
    return tokens


def _has_landmark(body: Sequence[str]) -> bool:
    return any(
        w in ("the", "it", "that", "this", "there", "here", "me", "you", "them")
        or w in _CATEGORY_WORDS
        or w in _COLOUR_WORDS
        for w in body[1:]
    )


_CATEGORY_WORDS = vocabulary.category_words()
_COLOUR_WORDS = vocabulary.colour_words()


def negation_length(tokens: Sequence[str]) -> int:
    """Tokens of a "do n't", "do not" or "never" that starts `tokens` (a clause of what not to do), or 0."""
    for phrase in NEGATIONS[:3]:
        if tuple(tokens[: len(phrase)]) == phrase:
            return len(phrase)
    return 0


def negated_apposition(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """ "X , not the one <place>" as a relative clause of X, as the corpus says a negative selection:
    "green block , not the one near me" -> "green block that is not near me". X names an object
    ("no , not the one near me" corrects the line before)."""
    parts = segments(tokens)
    for k in range(1, len(parts)):
        part, names = parts[k], {*_CATEGORY_WORDS, *_COLOUR_WORDS, "one", "ones"}.intersection(parts[k - 1])
        if part[:3] == ["not", "the", "one"] and len(part) > 4 and part[3] in PLACE_PREPOSITIONS and names:
            merged = [*parts[k - 1], "that", "is", "not", *part[3:]]
            return join_parts([*parts[: k - 1], merged, *parts[k + 1 :]])
    return tokens


def negation_last(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """A "don't" clause said before the clause that says what to do instead moved after it, as
    the corpus says it: "do n't put it on the laptop , put it on the book" -> "put it on the book
    , but do n't put it on the laptop" (the first clause is the main one); "not the red one , the
    green one" -> "the green one , not the red one"; "the other" there is other than the one the
    "not" clause names, so it goes ("not the blue one on the box , the other blue one by the corner")."""
    merged = negated_apposition(tokens, tags)
    if merged is not tokens:
        return merged
    parts = segments(tokens)
    if len(parts) != 2:
        return tokens
    second = parts[1]
    if second[:1] in (["but"], ["and"], ["instead"]):
        second = second[1:]
    start = len(parts[0]) + 1 + (len(parts[1]) - len(second))
    if (
        parts[0][:1] == ["not"]
        and len(parts[0]) > 1
        and parts[0][1] in ("the", "that", "this")
        and _is_noun_phrase(second, tags[start:])
    ):
        if parts[0][1] == "the" and second[:2] == ["the", "other"] and len(second) > 3:
            second = ["the", *second[2:]]
        return [*second, ",", *parts[0]]
    if not negation_length(parts[0]) or not second or tags[start] not in VERB_TAGS or negation_length(second):
        return tokens
    return [*second, ",", "but", *parts[0]]


def correct_previous(
    tokens: list[str], tags: Sequence[str], previous: Sequence[str], marked: bool = False
) -> list[str]:
    """A correction of one noun phrase of the previous sentence ("not the bowl , the plate", "the
    plate , not the bowl", "no , the plate not the bowl") said as the previous sentence with the
    noun phrase replaced: after "put it in the bowl" -> "put it on the plate". The preposition
    before it changes only when the new object is one things go on and not in, or the reverse
    (vocabulary.Category.holds). A bare new landmark ("no , the bowl") needs a correction word:
    "no", "wait" in the sentence, or `marked` (the line started with "actually", "sorry", "I
    meant", which the front end drops). Returns `tokens` when the sentence is not such a
    correction or the previous sentence does not hold the noun phrase corrected."""
    parts = [p for p in segments(tokens) if p]
    if parts and tuple(parts[0]) in CORRECTION_MARKERS:
        parts, marked = parts[1:], True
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
    if (
        not wrong
        or not right
        or wrong_head is None
        or right_head is None
        or wrong_head == right_head
        and wrong == right
    ):
        return tokens
    start = find_phrase(previous, wrong)
    if start < 0:
        return tokens
    return _replace(previous, (start, start + len(wrong)), right)


def _replace(previous: Sequence[str], span: tuple[int, int], noun_phrase: list[str]) -> list[str]:
    """`previous` with the noun phrase at `span` replaced, its preposition fitted to the new one."""
    before = list(previous[: span[0]])
    head = _head(noun_phrase)
    if before and before[-1] in PLACE_PREPOSITIONS and noun_phrase[:1] and noun_phrase[0] in SUPPORT_WORDS:
        before.pop()  # "not the plate , in the bowl": the new place says its own preposition
    elif before and before[-1] in SUPPORT_WORDS and head is not None:
        before[-1] = _preposition_for(before[-1], head)
    return [*before, *noun_phrase, *previous[span[1] :]]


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


def find_phrase(tokens: Sequence[str], phrase: Sequence[str]) -> int:
    """Index of the first occurrence of `phrase` in `tokens`, or -1."""
    n = len(phrase)
    for k in range(len(tokens) - n + 1):
        if list(tokens[k : k + n]) == list(phrase):
            return k
    return -1


_HOLDS = {c.name: c.holds for c in vocabulary.CATEGORY_INFO}
_HOLDERS = frozenset(vocabulary.SUPPORT_CATEGORIES)
CORRECTION_MARKERS = frozenset(
    {
        ("no",),
        ("sorry",),
        ("no", "sorry"),
        ("oops",),
        ("wait",),
        ("no", "wait"),
        ("no", "no"),
        ("nope",),
        ("no", "no", "no"),
    }
)
"""Comma-separated words a correction starts with ("no, not the bowl, the plate")."""


def _preposition_for(preposition: str, category: str) -> str:
    """ "in" becomes "on" before a category things only go on (a plate), and the reverse."""
    holds = _HOLDS.get(category, frozenset())
    kind = "in" if preposition in ("in", "into", "inside") else "on"
    if len(holds) == 1 and kind not in holds:
        return next(iter(holds))
    return preposition


def tags_of(tag: Callable[[list[str]], Sequence[str]] | None, tokens: list[str]) -> list[str]:
    """The tagger's tags of `tokens`, or the closed-class tags when there is no tagger."""
    if tag is not None:
        return list(tag(tokens))
    return [lexicon.CLOSED_CLASS_TAGS.get(w, "NN") for w in tokens]


PUT_DOWN_VERBS = frozenset({"put", "set", "lay", "place"})
_AGAIN_PLACES = frozenset({"down", "on", "in", "onto", "into"})
"""What follows the "back" of "put it back down / on the plate / in the bowl"."""


def complete_put_down(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """ "put it down" that says no place, said with the place "down" means here, the table under
    it: "put it down gently" -> "put it down on the table gently"; "put it back down", "set it back
    on the plate" put it down again ("back" is no direction there)."""
    for k in range(3, len(tokens)):
        if tokens[k] in _AGAIN_PLACES and tokens[k - 1] == "back" and tokens[k - 3] in PUT_DOWN_VERBS:
            tokens = [*tokens[: k - 1], *tokens[k:]]
            break
    for k in range(2, len(tokens)):
        if tokens[k] == "down" and tokens[k - 2] in PUT_DOWN_VERBS and tokens[k - 1] in ("it", "them", "that", "this"):
            rest = tokens[k + 1 :]
            # Only this clause's words: "put it down, just not in the bowl" says no place for it.
            clause = rest[: next((j for j, w in enumerate(rest) if w in (",", ".", ";", "but", "then")), len(rest))]
            if any(w in PLACE_PREPOSITIONS - {"right", "just"} or w in ("there", "here", "where") for w in clause):
                return tokens
            return [*tokens[: k + 1], "on", "the", "table", *rest]
    return tokens


HAND_OVER_VERBS = frozenset({"bring", "hand", "give", "pass", "fetch", "get"})


def hand_over(tokens: list[str], tags: Sequence[str]) -> list[str]:
    """ "bring the white can to me" (or "... here") said as the front end says "bring me the white can": the noun
    phrase alone, which the model reads as a request for it (frontend.py's want frames)."""
    end = 2 if tokens[-2:] == ["to", "me"] else 1 if tokens[-1:] == ["here"] else 0
    if len(tokens) > end + 1 and end and tokens[0] in HAND_OVER_VERBS:
        middle, middle_tags = tokens[1:-end], tags[1:-end]
        if middle[-1:] == ["over"]:
            middle, middle_tags = middle[:-1], middle_tags[:-1]
        if (
            middle
            and middle_tags[0] in NP_START_TAGS
            and not any(t in VERB_TAGS for t in middle_tags)
            and middle[0] not in OBJECT_PRONOUNS
        ):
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
        if (
            len(part) == 2
            and part[0] in ("my", "your")
            and part[1] in SIDE_WORDS
            and out[-1]
            and not any(w in ("left", "right", "side") for w in out[-1])
        ):
            out[-1] = [*out[-1], "on", *part]
        else:
            out.append(part)
    return tokens if len(out) == len(parts) else join_parts(out)


DIRECTION_VERBS = {"raise": "up", "lift": "up"}
"""Verbs that say which way a distance goes ("raise it 3 cm": up)."""


def before_distance(said: list[str], after: Sequence[str]) -> list[str]:
    """What was said before a distance as the parser reads it: "raise it by 3 cm" -> the distance
    itself; after a verb that says the way, with no direction said since or just after ("lift the
    cup two inches"), that way said ("raise it up 3 cm"; the factors still decide the command)."""
    if said and said[-1] == "by":
        said.pop()
    verb = max((k for k, w in enumerate(said) if w in DIRECTION_VERBS), default=-1)
    since = said[verb + 1 :]
    if (
        verb >= 0
        and not any(w in DIRECTION_WORDS or w in (",", "and", "then") for w in since)
        and not any(w in DIRECTION_WORDS or w == "to" for w in after)
    ):
        said.append(DIRECTION_VERBS[said[verb]])
    return said
