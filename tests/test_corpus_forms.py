"""The corpus teaches the referring expressions people use, on cluttered tables, and leaves out
what is measured elsewhere (the paper's Table I command)."""

import re

import pytest

from dgg_drake.evaluation import FIRST_INSTRUCTIONS
from dgg_drake.grounding.corpus import EXCLUDED_TEXTS, CorpusGenerator


@pytest.fixture(scope="module")
def samples():
    return CorpusGenerator(seed=5).samples(4000)  # "closest to the edge" is rare: about 1 in 4,000


def test_the_table_one_command_is_never_in_the_corpus(samples):
    assert FIRST_INSTRUCTIONS[0] in EXCLUDED_TEXTS
    assert not any(s.text.rstrip(".!") in EXCLUDED_TEXTS for s in samples)


@pytest.mark.parametrize(
    "pattern",
    [
        r"\b(that|which) (is|'s) (next to|near|behind|beside|left of|right of|on|in front of)\b",  # relative clauses
        r"\b(sitting|located|lying|standing) ",  # reduced relative clauses
        r"\b(that|which) (is|'s) n[o']t\b|\bnot (near|next to|behind|beside)\b",  # negative selection
        r"\b(second|third|2nd|3rd) (closest|nearest|farthest|furthest|biggest|smallest)\b",  # n-th superlatives
        r"\b(fifth|5th) .*from (my|your|the|the robot 's) (left|right|front|back)\b",  # ordinals up to the fifth
        r"\b(closest|nearest) to the (edge|centre|center|middle)\b",  # superlatives against a region
        r"\b(biggest|largest|smallest|tiniest)\b",  # size
        r"\b(lone|isolated|lonely|by itself|on its own|all alone)\b",  # groups
        r"\b(pair|cluster|group|bunch) of\b",
        r"\b(in|at|near) the (corner|edge)\b|\bof the (table|desk)\b",  # regions
        r"\b(top|bottom)\b|\b(above|below) the\b",  # the table seen as a picture
        r"\bthe robot 's\b",  # perspective in the robot's name
        r"\bthe other (one|block)\b",  # conversation
        r"^(um|uh|okay|so|well|hmm|alright)\b",  # fillers
        r"\b(that|which) (is|'s) (n't|not) (coloured |painted )?\w+ (or|nor) \w+",  # negated colours
        r"\b(in|of|from) the (front |back |far |near |rear |middle )?(row|line)\b",  # rows
        r"\b(at|on) (my|your) (left|right) end\b",  # a row's ends
        r"\b(tall|tallest)\b",  # height, not volume
        r"\bin the corner\b",
    ],
)
def test_the_corpus_writes_every_form(samples, pattern):
    assert any(re.search(pattern, s.text) for s in samples), pattern


def test_cluttered_tables_are_common_and_colour_alone_never_identifies_a_block_there(samples):
    cluttered = [s for s in samples if sum(o.category not in ("table", "person") for o in s.world.objects) >= 8]
    assert len(cluttered) >= 0.4 * len(samples)
    checked = 0
    for s in cluttered[:300]:
        movable = [o for o in s.world.objects if o.category not in ("table", "person")]
        blocks = [o for o in movable if o.category in ("block", "cube")]  # "block" says both
        colours = [o.color for o in blocks]
        if len(blocks) >= 0.7 * len(movable):  # a table of blocks, not a sparse table of mixed things
            checked += 1
            assert all(colours.count(c) >= 2 for c in colours), [o.name for o in blocks]
    assert checked >= 100
