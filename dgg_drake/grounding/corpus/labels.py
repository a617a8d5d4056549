"""Labelling a parse with a sample's true groundings, and the paper's correspondence flipping."""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding.corpus.samples import Sample
from dgg_drake.grounding.groundings import (
    Colour,
    Command,
    Grounding,
    NoGrounding,
)


def label_tree(sample: Sample, parse) -> list[list[tuple]] | None:
    """True grounding of every node of `parse` (a parsing.ParseResult of sample.tokens/tags).

    Returns, per clause, a list of (node, grounding) in tree order, or None if the parse does not
    fit the sample's annotation (e.g. a different number of clauses), so the sample is skipped.
    """
    if len(parse.clauses) != len(sample.clauses):
        return None
    out = []
    for clause in parse.clauses:
        labelled = []
        for node in clause.walk():
            g = _node_truth(sample, node)
            if g is None:
                return None
            labelled.append((node, g))
        out.append(labelled)
    return out


def _node_truth(sample: Sample, node) -> Grounding | None:
    kind = node.kind
    if kind == "NP":
        indices = list(node.token_indices) + [
            i
            for c in node.children
            if c.kind in ("ADJ", "NOUN", "SEL")
            for i in c.token_indices
            if sample.kinds[i] != "SEL" or True
        ]
        ids = {
            sample.np_ids[i]
            for i in indices
            if sample.np_ids[i] >= 0 and sample.kinds[i] in ("NP", "ADJ", "NOUN", "SEL")
        }
        own_ids = {sample.np_ids[i] for i in node.token_indices if sample.np_ids[i] >= 0}
        ids = own_ids or ids
        if len(ids) != 1:
            return None
        return sample.np_groundings[ids.pop()]
    if kind == "VP" and not node.token_indices:
        return Command("pick_up")
    if kind in ("FRAG", "S"):
        return None
    if not node.token_indices:
        return None
    values = {sample.groundings[i] for i in node.token_indices if sample.kinds[i] == kind}
    kinds = {sample.kinds[i] for i in node.token_indices}
    if kind == "ADJ" and kinds <= {"ADJ", ""} and not values:
        return Colour(None)
    if kind == "MOD" and not values:
        return NoGrounding()
    if len(values) != 1:
        return None
    return values.pop()


# ------------------------------------------------------------------------------------ flipping
def flip_correspondences(
    true_grounding: Grounding, candidates: list, rng: np.random.Generator, count: int, hard: list | None = None
) -> list[int]:
    """Indices of wrong candidates to pair with phi = false (the paper's correspondence flipping).

    Args:
        true_grounding: The node's true grounding (phi = true).
        candidates: All candidate groundings of the node.
        rng: Random generator.
        count: How many wrong ones to draw (fewer if there are fewer).
        hard: Indices of near-miss candidates to prefer (half of `count` come from them).
    Returns:
        Distinct candidate indices whose grounding differs from the true one.
    """
    wrong = [i for i, c in enumerate(candidates) if c != true_grounding]
    if not wrong:
        return []
    chosen: list[int] = []
    if hard:
        hard = [i for i in hard if i in set(wrong)]
        take = min(len(hard), (count + 1) // 2)
        if take:
            chosen += list(rng.choice(hard, size=take, replace=False))
    rest = [i for i in wrong if i not in set(chosen)]
    take = min(len(rest), count - len(chosen))
    if take > 0:
        chosen += list(rng.choice(rest, size=take, replace=False))
    return [int(i) for i in chosen]
