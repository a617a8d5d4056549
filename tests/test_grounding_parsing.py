"""Parsing: tokens, tags and the phrase trees of the paper's example commands (Sec. III, Table II)."""

import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.parsing import MAX_TOKENS, Tagger, tokenize


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_tokenize_splits_contractions_numbers_and_units():
    assert tokenize("Don't put it 20cm to the LEFT.") == [
        "do",
        "n't",
        "put",
        "it",
        "20",
        "cm",
        "to",
        "the",
        "left",
        ".",
    ]
    assert tokenize("a 10-inch gap") == ["a", "10", "inch", "gap"]
    with pytest.raises(ValueError, match="str"):
        tokenize(None)


def test_the_front_ends_text_is_split_as_nltk_splits_it(grounder):
    """tokenize skips NLTK for text that is already split (the front end's): the tokens must be
    the same as NLTK's on every text the front end writes."""
    from dgg_drake.grounding.corpus import CorpusGenerator  # noqa: PLC0415
    from dgg_drake.grounding.tagging import nltk_tokenize  # noqa: PLC0415

    texts = [s.text for s in CorpusGenerator(seed=11, held_out=True).samples(300)]
    texts += ["dont put it on the plate, it's 2.5 cm!", "can't you; grab it: now?", "I'd say the 3rd one's fine"]
    normalized = [grounder.front_end.read(text).normalized for text in texts]
    assert sum(tokenize(n) == n.split() for n in normalized) > 0.95 * len(normalized)  # the fast way is taken
    for text in [*normalized, *texts]:
        assert tokenize(text) == nltk_tokenize(text), text


def test_every_chunk_of_the_grammar_needs_a_chunk_tag(grounder):
    """The parser skips the chunker for a tag sequence with no _CHUNK_TAGS tag: every rule of the
    grammar must hold one such tag that is not optional, and the spans must come out the same."""
    import re  # noqa: PLC0415

    from dgg_drake.grounding.parse_words import _CHUNK_GRAMMAR, _CHUNK_TAGS  # noqa: PLC0415

    rules = re.findall(r"\{([^}]*)\}", _CHUNK_GRAMMAR)
    assert len(rules) == 4
    for rule in rules:
        required = re.sub(r"<[^>]*>\?", "", rule)
        assert any(f"<{tag}>" in required or f"<{tag}|" in required for tag in _CHUNK_TAGS), rule
    parser = grounder.parser
    for text in ("pick up the red block", "do n't put it 5 cm to the left", "move a bit up", "put it on the plate"):
        tokens = tokenize(text)
        tags = grounder.tagger.tag(tokens)
        tree = parser._chunker.parse(list(zip(range(len(tokens)), tags)))
        chunked = sum(1 for item in tree if hasattr(item, "label"))
        assert bool(parser._chunk_spans(tokens, tags)) == bool(chunked), text
        assert len(parser._chunk_spans(tokens, tags)) == chunked


@pytest.mark.parametrize(
    "text, expected",
    [
        # Fig. 3a: "Put" is the root, "the cup" and "on" its children, "the table" under "on".
        ("Put the cup on the table.", "(S (VP put (NP the (NOUN cup)) (PP on (NP the (NOUN table)))))"),
        # Fig. 3b: the negation over the verb, "it" and "there" under "put".
        ("Don't put it there", "(S (NEG do n't (VP put (NP it) (NP there))))"),
        ("do not put it there", "(S (NEG do not (VP put (NP it) (NP there))))"),
        ("Place it on the table.", "(S (VP place (NP it) (PP on (NP the (NOUN table)))))"),
        ("Pick up one of the blue objects.", "(S (VP pick up (NP one (PP of (NP the (ADJ blue) (NOUN objects))))))"),
        ("don't pick up that one", "(S (NEG do n't (VP pick up (NP that (NOUN one)))))"),
        ("stop", "(S (VP stop))"),
        ("move left", "(S (VP move (MOD left)))"),
        ("move a little to the left", "(S (VP move (DIST a little) (MOD to the left)))"),
        (
            "pick up the cup and put it on the plate",
            "(S (VP pick up (NP the (NOUN cup))) (VP put (NP it) (PP on (NP the (NOUN plate)))))",
        ),
        (
            "move the can on the table, but don't put it on the book",
            "(S (VP move (NP the (NOUN can)) (PP on (NP the (NOUN table)))) "
            "(NEG do n't (VP put (NP it) (PP on (NP the (NOUN book))))))",
        ),
        (
            "the second green block from your right",
            "(S (VP (NP the (SEL second from your right) (ADJ green) (NOUN block))))",
        ),
        ("the orange block closest to me", "(S (VP (NP the (ADJ orange) (NOUN block) (SEL closest to (NP me)))))"),
        (
            "the yellow block between the two blue ones",
            "(S (VP (NP the (ADJ yellow) (NOUN block) (PP between (NP the two (ADJ blue) (NOUN ones))))))",
        ),
        (
            "the blue block just in front of you",
            "(S (VP (NP the (ADJ blue) (NOUN block) (PP just in front of (NP you)))))",
        ),
        ("keep it upright and move slowly", "(S (VP keep (NP it) (MOD upright)) (VP move (MOD slowly)))"),
        ("pick the red block up", "(S (VP pick up (NP the (ADJ red) (NOUN block))))"),
    ],
)
def test_paper_examples_have_the_paper_structure(grounder, text, expected):
    assert grounder.parse(text).root.bracketed() == expected


@pytest.mark.parametrize(
    "text, metres",
    [
        ("put it 20 cm to the left of the cup", 0.2),
        ("move 10 inches up", 0.254),
        ("move half a metre to the right", 0.5),
    ],
)
def test_distances_are_converted_to_metres(grounder, text, metres):
    dist = [n for n in grounder.parse(text).root.walk() if n.kind == "DIST"]
    assert len(dist) == 1 and dist[0].value == pytest.approx(metres)


def test_negation_is_the_parent_of_the_verb_phrase(grounder):
    clause = grounder.parse("never put the cup on the laptop").clauses[0]
    assert clause.kind == "NEG" and clause.words == ("never",)
    assert [c.kind for c in clause.children] == ["VP"]
    assert clause.children[0].words == ("put",)


@pytest.mark.parametrize(
    "text",
    [
        "",
        "!!!",
        "   ",
        "asdf qwer zxcv",
        "ünïcödé ☃ 日本語のテキスト",
        "the the the",
        "Nimm den roten Block",
        "(((",
        "of of of to to",
        "1 2 3 4 5",
    ],
)
def test_any_text_gives_a_tree(grounder, text):
    parse = grounder.parse(text)
    assert parse.root.kind == "S" and parse.root.children
    assert parse.root.to_nltk().label() == "S"


def test_very_long_text_is_not_analysed(grounder):
    parse = grounder.parse(" ".join(["pick up the red block"] * 100))
    assert parse.too_long and parse.root.children[0].kind == "FRAG"
    assert len(parse.tokens) > MAX_TOKENS


def test_tagger_round_trips_through_json(grounder):
    data = grounder.tagger.to_json()
    again = Tagger.from_json(data)
    tokens = tokenize("please grab the crimson cuboid next to the plate slowly")
    assert again.tag(tokens) == grounder.tagger.tag(tokens)
    with pytest.raises(ValueError, match="tagger data"):
        Tagger.from_json({"weights": {}})


def test_unseen_words_get_open_class_tags(grounder):
    tags = grounder.tagger.tag(tokenize("grab the crimson block"))
    assert tags[0] == "VB" and tags[2] == "JJ" and tags[3] == "NN"


def test_random_tag_sequences_always_parse(grounder):
    """Any tag sequence (e.g. from a mis-tagging) gives a tree: the parser never loops or raises."""
    import random

    from dgg_drake.grounding import lexicon

    rng = random.Random(0)
    words = ["the", "red", "block", "on", "20", "cm", "up", "it", "there", "and", "don't", "second", "left", "of"]
    for _ in range(400):
        n = rng.randint(1, 14)
        tokens = [rng.choice(words) for _ in range(n)]
        tags = [rng.choice(lexicon.TAGS) for _ in range(n)]
        parse = grounder.parser.parse_tagged(tokens, tags)
        assert parse.root.kind == "S" and parse.root.children
