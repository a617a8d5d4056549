"""A selector said after a group noun, moved to the object it picks out of the group.

"take the yellow one of that pair that 's furthest to my right" parses with the relative clause
on "that pair" (the nearest noun phrase): (NP the yellow one (PP of (NP that pair (SEL that 's
furthest to my right)))). A group is not picked among groups by a selector (only rows and
stacks are: pair_features), so the selector said nothing and "one of that pair" went to the
member nearest the gripper. Said after a group that an object is taken from, the selector picks
the object among the group's members: (NP the yellow one (SEL ...) (PP of (NP that pair))), the
form the corpus writes ("the one on my left in the pair of yellows").
"""

from __future__ import annotations

import dataclasses

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.phrase_tree import PhraseNode

_MEMBERSHIP = frozenset({"of", "in", "from"})
_HEADS = lexicon.GROUP_NOUNS - {"pile"}
"""Group nouns whose selectors move ("the pile on my left" may be a stack, picked among stacks)."""


def hoist_group_selectors(node: PhraseNode) -> PhraseNode:
    """`node` with every selector of a group noun phrase that is the landmark of an object's
    membership phrase ("of that pair", "in the cluster") moved to that object's noun phrase,
    when the object has no selector of its own."""
    children = tuple(hoist_group_selectors(c) for c in node.children)
    if node.kind == "NP" and not any(c.kind == "SEL" for c in children):
        out = []
        for child in children:
            group = _group_landmark(child)
            if group is not None and any(g.kind == "SEL" for g in group.children):
                selectors = [g for g in group.children if g.kind == "SEL"]
                kept = dataclasses.replace(group, children=tuple(g for g in group.children if g.kind != "SEL"))
                out += [*selectors, dataclasses.replace(child, children=(kept,))]
            else:
                out.append(child)
        children = tuple(out)
    return node if children == node.children else dataclasses.replace(node, children=children)


def _group_landmark(child: PhraseNode) -> PhraseNode | None:
    """The group noun phrase a membership PP names ("of that pair"), or None."""
    if child.kind != "PP" or len(child.words) != 1 or child.words[0] not in _MEMBERSHIP or len(child.children) != 1:
        return None
    np_node = child.children[0]
    heads = [w for c in np_node.children if c.kind == "NOUN" for w in c.words]
    return np_node if np_node.kind == "NP" and heads and heads[-1] in _HEADS else None
