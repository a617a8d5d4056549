"""Exact max-product inference over the grounding graph of one clause (paper Eq. 11).

The graph follows the phrase tree, so the best joint assignment of groundings is found bottom-up
by dynamic programming. For node i with candidates c, unary log-potential u_i(c), non-bound
children j with pairwise terms P_ij(c, c') and messages m_j:

    m_i(c) = u_i(c) + sum_j max_c' [P_ij(c, c') + m_j(c')] + sum_bound m_b(bound_i(c))

and the root's best candidate is argmax m_root. An AND node (two conjoined noun phrases) has no
factor: each of its candidates is bound to one candidate of each child, so its message is the sum
of theirs (conjunction.py). A top-down pass gives every node's max-marginals
(the best total score with that node fixed to each candidate), from which the alternatives and
the ambiguity of a noun phrase are read.

The same scores define a distribution over joint groundings, p(Gamma) = exp(score(Gamma) / T) / Z,
whose mode is the assignment the max-product pass decodes. `sum_product` computes Z and every
node's marginal under it (the same recursion with log-sum-exp in place of max), so the
probabilities a result reports are those of the objective it was decoded with; the temperature T
is fitted on held-out commands (calibration.py).

Candidate pruning (for speed): each PP or anchored selector considers only the `landmark_beam`
best candidates of its noun phrase (by their subtree messages), and nodes with many candidates
pass on only their `keep` best. The dynamic program is exact over the candidate sets that remain;
with `landmark_beam=None, keep=None` nothing is pruned (tests compare that with brute force).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dgg_drake.grounding.conjunction import conjunction_features
from dgg_drake.grounding.factor_model import FactorModel
from dgg_drake.grounding.features import (
    BOUND_CHILD_KINDS,
    PAIR_CHILD_KINDS,
    FeatureContext,
    NodeFeatures,
    build_node_features,
)
from dgg_drake.grounding.pair_features import HANDIEST_COLUMN, pair_features
from dgg_drake.grounding.parsing import PhraseNode

GROUNDED_KINDS = frozenset({"NEG", "VP", "NP", "ADJ", "NOUN", "SEL", "PP", "MOD", "DIST", "AND"})
"""Kinds of node that are grounded. AND (two conjoined noun phrases) has no factor of its own: its
candidates are the pairs of its children's objects, bound to both (conjunction.conjunction_features)."""


@dataclass
class NodeInference:
    """Inference state of one node.

    Attributes:
        features: Its NodeFeatures (candidates etc.).
        children: Child NodeInference objects (grounded children only).
        unary: (n,) unary log-potentials.
        message: (n,) m_i: best score of the subtree for each candidate.
        child_terms: Per child: (n,) max_c' [P + m_child] (non-bound) or m_child[bound] (bound).
        child_argmax: Per child: (n,) the child's best candidate for each of this node's.
        pair_scores: Per child: (n, n_child) P_ij, or None for bound children.
        best: Index of this node's candidate in the best joint assignment (after backtracking).
        max_marginal: (n,) best total score with this node fixed to each candidate.
        marginal: (n,) p(this node's grounding = each candidate) under exp(score / T) / Z (sum_product).
        tie_breaks: Per child: (n, n_child) the part of P_ij that only breaks ties (an NP's
            preference, among objects its PP fits equally, for the one nearest the gripper), or None.
    """

    features: NodeFeatures
    children: list[NodeInference]
    unary: np.ndarray
    message: np.ndarray
    child_terms: list[np.ndarray]
    child_argmax: list[np.ndarray]
    pair_scores: list[np.ndarray | None]
    best: int = -1
    max_marginal: np.ndarray | None = None
    marginal: np.ndarray | None = None
    tie_breaks: list = field(default_factory=list)

    @property
    def node(self) -> PhraseNode:
        return self.features.node

    @property
    def candidates(self):
        return self.features.candidates

    def local_score(self, index: int) -> float:
        """theta^T f of this node's factor with its candidate `index` and the children's best."""
        value = float(self.unary[index])
        for child, pair in zip(self.children, self.pair_scores):
            if pair is not None:
                value += float(pair[index, child.best])
        return value

    def walk(self):
        yield self
        for c in self.children:
            yield from c.walk()


def _restrict(nf: NodeFeatures, keep: np.ndarray) -> NodeFeatures:
    return NodeFeatures(
        node=nf.node,
        candidates=[nf.candidates[i] for i in keep],
        bound=None if nf.bound is None else nf.bound[keep],
        word_ids=nf.word_ids,
        token_ids=[nf.token_ids[i] for i in keep],
        unary_dense=nf.unary_dense[keep],
        comparison=nf.comparison,
        level_comparison=nf.level_comparison,
        in_row=nf.in_row,
        object_count=nf.object_count,
        second_bound=None if nf.second_bound is None else nf.second_bound[keep],
    )


def infer_node(
    node: PhraseNode,
    ctx: FeatureContext,
    model: FactorModel,
    parent_kind: str | None = None,
    landmark_beam: int | None = 6,
    keep: int | None = 24,
) -> NodeInference:
    """Bottom-up messages of the subtree at `node`."""
    if node.kind == "AND":
        return _infer_conjunction(node, ctx, model, parent_kind, landmark_beam, keep)
    children = [
        infer_node(c, ctx, model, node.kind, landmark_beam, keep) for c in node.children if c.kind in GROUNDED_KINDS
    ]
    bound_kind = BOUND_CHILD_KINDS.get(node.kind)
    beam_indices = None
    if bound_kind is not None and children and landmark_beam is not None:
        message = children[0].message
        beam_indices = np.argsort(-message, kind="stable")[:landmark_beam]
        beam_indices = np.sort(beam_indices)
    nf = build_node_features(node, [c.features for c in children], ctx, parent_kind, landmark_beam=beam_indices)
    unary = model.unary_scores(nf)
    total = unary.copy()
    child_terms, child_argmax, pair_list, tie_breaks = [], [], [], []
    for position, child in enumerate(children):
        if bound_kind is not None and position == 0 and binds(node.kind, child.node.kind):
            bound = nf.bound
            best_free = float(child.message.max())
            term = np.where(bound >= 0, child.message[np.maximum(bound, 0)], best_free)
            argmax = np.where(bound >= 0, bound, int(np.argmax(child.message)))
            child_terms.append(term)
            child_argmax.append(argmax)
            pair_list.append(None)
            tie_breaks.append(None)
        elif child.node.kind in PAIR_CHILD_KINDS.get(node.kind, ()):
            features = pair_features(nf, child.features, ctx)
            pair = model.pair_scores(node.kind, child.node.kind, features)
            combined = pair + child.message[None, :]
            child_terms.append(combined.max(axis=1))
            child_argmax.append(combined.argmax(axis=1))
            pair_list.append(pair)
            tie_breaks.append(
                model.pair_term(node.kind, child.node.kind, features, HANDIEST_COLUMN)
                if (node.kind, child.node.kind) == ("NP", "PP")
                else None
            )
        else:
            # A child kind with no factor link (e.g. a stray MOD under NP): independent subtree.
            child_terms.append(np.full(len(unary), float(child.message.max())))
            child_argmax.append(np.full(len(unary), int(np.argmax(child.message))))
            pair_list.append(None)
            tie_breaks.append(None)
        total = total + child_terms[-1]
    result = NodeInference(nf, children, unary, total, child_terms, child_argmax, pair_list, tie_breaks=tie_breaks)
    if keep is not None and len(nf.candidates) > keep and node.kind in ("PP", "SEL"):
        order = np.sort(np.argsort(-total, kind="stable")[:keep])
        result = NodeInference(
            _restrict(nf, order),
            children,
            unary[order],
            total[order],
            [t[order] for t in child_terms],
            [a[order] for a in child_argmax],
            [None if p is None else p[order] for p in pair_list],
            tie_breaks=[None if t is None else t[order] for t in tie_breaks],
        )
    return result


def _infer_conjunction(node, ctx, model, parent_kind, landmark_beam, keep) -> NodeInference:
    """An AND node: each candidate (a set of two objects) scores its two children's messages."""
    # The noun phrases are read as the landmark of the AND node's parent (a PP's).
    children = [infer_node(c, ctx, model, parent_kind, landmark_beam, keep) for c in node.children[:2]]
    width = landmark_beam if landmark_beam is not None else max(len(c.message) for c in children)
    beams = [np.argsort(-c.message, kind="stable")[:width] for c in children]
    nf = conjunction_features(node, [c.features for c in children], beams, ctx.scene)
    terms, argmax = [], []
    for child, bound in zip(children, (nf.bound, nf.second_bound)):
        terms.append(np.where(bound >= 0, child.message[np.maximum(bound, 0)], float(child.message.max())))
        argmax.append(np.where(bound >= 0, bound, int(np.argmax(child.message))))
    unary = np.zeros(len(nf.candidates))
    return NodeInference(nf, children, unary, unary + terms[0] + terms[1], terms, argmax, [None, None])


def _bound_of(node: NodeInference, position: int) -> np.ndarray | None:
    """The child `position`'s candidate index of each of the node's candidates (-1: free), for a
    child tied to the node's candidates (a PP's or SEL's landmark, an AND's two noun phrases)."""
    features = node.features
    if node.node.kind == "AND":
        return features.bound if position == 0 else features.second_bound
    if position == 0 and features.bound is not None:
        return features.bound
    return None


def backtrack(root: NodeInference) -> None:
    """Sets `best` on every node (the MAP assignment) and the max-marginals."""
    root.best = int(np.argmax(root.message))
    root.max_marginal = root.message.copy()
    _down(root, np.zeros(len(root.message)))


def _down(node: NodeInference, outside: np.ndarray) -> None:
    node.max_marginal = outside + node.message
    for position, child in enumerate(node.children):
        child.best = int(node.child_argmax[position][node.best])
        rest = node.max_marginal - node.child_terms[position]  # everything but this child, (n,)
        pair = node.pair_scores[position]
        if pair is not None:
            child_outside = (rest[:, None] + pair).max(axis=0)
        else:
            child_outside = np.full(len(child.message), -np.inf)
            bound = _bound_of(node, position)
            if bound is not None:
                free = bound < 0
                if np.any(free):
                    child_outside[:] = rest[free].max()
                for c in np.flatnonzero(~free):
                    child_outside[bound[c]] = max(child_outside[bound[c]], rest[c])
            else:
                child_outside[:] = rest.max()
        _down(child, child_outside)


def logsumexp(x: np.ndarray, axis: int | None = None) -> np.ndarray:
    """log(sum(exp(x))) along `axis`, stable; -inf for an empty or all -inf input. (Not scipy's: its
    array-API checks cost more than our small arrays; docs/design.md, "Grounding", 2026-12-16.)"""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return np.float64(-np.inf) if axis is None else np.full(np.delete(x.shape, axis), -np.inf)
    peak = np.max(x, axis=axis, keepdims=True)
    peak = np.where(np.isfinite(peak), peak, 0.0)
    with np.errstate(divide="ignore"):
        out = np.log(np.sum(np.exp(x - peak), axis=axis, keepdims=True)) + peak
    return out.item() if axis is None else np.squeeze(out, axis=axis)


def _is_bound(node: NodeInference, position: int) -> bool:
    """Whether child `position` is tied to the node's candidates (a PP's or SEL's landmark, an
    AND's noun phrases)."""
    if node.node.kind == "AND":
        return position < 2
    return position == 0 and node.features.bound is not None and binds(node.node.kind, node.children[0].node.kind)


def binds(kind: str, child_kind: str) -> bool:
    """Whether a first child of `child_kind` is a `kind` node's bound landmark (a PP's noun phrase,
    or its two conjoined ones: "between the plate and the bowl")."""
    return child_kind == BOUND_CHILD_KINDS.get(kind) or (kind == "PP" and child_kind == "AND")


def sum_product(root: NodeInference, temperature: float = 1.0) -> float:
    """Sets every node's `marginal` under p(Gamma) = exp(score(Gamma) / temperature) / Z.

    Returns:
        log Z.
    """
    inside: dict[int, np.ndarray] = {}
    terms: dict[int, list[np.ndarray]] = {}

    def up(node: NodeInference) -> np.ndarray:
        total = node.unary / temperature
        node_terms = []
        for position, child in enumerate(node.children):
            child_inside = up(child)
            pair = node.pair_scores[position]
            if pair is not None:
                term = logsumexp(pair / temperature + child_inside[None, :], axis=1)
            elif _is_bound(node, position):
                bound = _bound_of(node, position)
                term = np.where(bound >= 0, child_inside[np.maximum(bound, 0)], logsumexp(child_inside))
            else:
                term = np.full(len(node.unary), logsumexp(child_inside))
            node_terms.append(term)
            total = total + term
        inside[id(node)], terms[id(node)] = total, node_terms
        return total

    log_z = float(logsumexp(up(root)))

    def down(node: NodeInference, outside: np.ndarray) -> None:
        joint = outside + inside[id(node)]
        node.marginal = np.exp(joint - log_z)
        for position, child in enumerate(node.children):
            rest = joint - terms[id(node)][position]
            pair = node.pair_scores[position]
            if pair is not None:
                child_outside = logsumexp(rest[:, None] + pair / temperature, axis=0)
            elif _is_bound(node, position):
                bound = _bound_of(node, position)
                free = bound < 0
                child_outside = np.full(len(child.unary), logsumexp(rest[free]) if free.any() else -np.inf)
                for c in np.flatnonzero(~free):
                    child_outside[bound[c]] = np.logaddexp(child_outside[bound[c]], rest[c])
            else:
                child_outside = np.full(len(child.unary), logsumexp(rest))
            down(child, child_outside)

    down(root, np.zeros(len(root.unary)))
    return log_z


def infer_clause(
    clause: PhraseNode,
    ctx: FeatureContext,
    model: FactorModel,
    landmark_beam: int | None = 6,
    keep: int | None = 24,
    temperature: float = 1.0,
) -> NodeInference:
    """MAP groundings, max-marginals and marginals of one clause tree (its root is NEG or VP)."""
    root = infer_node(clause, ctx, model, None, landmark_beam, keep)
    backtrack(root)
    sum_product(root, temperature)
    return root


def _assignments(clause: PhraseNode, ctx: FeatureContext, model: FactorModel):
    """(unpruned root, nodes in tree order, iterator of (assignment, total score)) over every
    consistent joint assignment -- exponential, for tests on tiny trees only."""
    root = infer_node(clause, ctx, model, None, None, None)
    nodes = list(root.walk())
    sizes = [len(n.candidates) for n in nodes]
    if int(np.prod(sizes, dtype=float)) > 2_000_000:
        raise ValueError(f"brute force over {sizes} candidates is too large")

    def scored():
        for assignment in np.ndindex(*sizes):
            choice = {id(n): a for n, a in zip(nodes, assignment)}
            total = 0.0
            for n in nodes:
                a = choice[id(n)]
                total += float(n.unary[a])
                for position, child in enumerate(n.children):
                    pair = n.pair_scores[position]
                    if pair is not None:
                        total += float(pair[a, choice[id(child)]])
                    elif _is_bound(n, position) and 0 <= _bound_of(n, position)[a] != choice[id(child)]:
                        total = -np.inf
            if total > -np.inf:
                yield assignment, total

    return root, nodes, scored()


def brute_force(clause: PhraseNode, ctx: FeatureContext, model: FactorModel):
    """(best total score, best assignment as a list of candidate labels in tree order) by
    enumerating every joint assignment -- exponential, for tests on tiny trees only.

    Uses the same (unpruned) candidate sets and factors as infer_clause(..., None, None).
    """
    _, nodes, scored = _assignments(clause, ctx, model)
    best_score, best_labels = -np.inf, None
    for assignment, total in scored:
        if total > best_score:
            best_score = total
            best_labels = [n.candidates[a].label() for n, a in zip(nodes, assignment)]
    return best_score, best_labels


def brute_force_marginals(
    clause: PhraseNode, ctx: FeatureContext, model: FactorModel, temperature: float = 1.0
) -> list[np.ndarray]:
    """Every node's marginal (tree order) under exp(score / temperature) / Z, by enumeration."""
    _, nodes, scored = _assignments(clause, ctx, model)
    assignments, totals = zip(*scored)
    weights = np.exp((np.asarray(totals) - max(totals)) / temperature)
    weights /= weights.sum()
    marginals = [np.zeros(len(n.candidates)) for n in nodes]
    for assignment, w in zip(assignments, weights):
        for marginal, a in zip(marginals, assignment):
            marginal[a] += w
    return marginals
