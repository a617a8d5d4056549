"""Training a Grounder from the synthetic corpus, and measuring its accuracy.

`train_grounder(samples, seed)`:
1. trains the part-of-speech tagger on the samples' tagged sentences;
2. parses every sample (with its true tags, as a treebank would give) and labels every node with
   its true grounding (corpus.label_tree); samples whose parse does not fit are skipped;
3. builds the vocabularies and, for every node, the training rows of its factor: the true
   grounding with phi = 1 and wrong groundings with phi = 0 (corpus.flip_correspondences, half of
   them near misses: same colour or category, same landmark, ...);
4. fits the FactorModel (one logistic regression per node kind) and the latent H mixtures.

`evaluate(grounder, samples)` runs the full text pipeline (tokenise, tag, parse, infer) and counts
a command correct when the command, the object and the reference of every clause are right.
"""

from __future__ import annotations

import time
from collections import Counter

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.candidates import (
    ADJ_CANDIDATES,
    MOD_CANDIDATES,
    NEG_CANDIDATES,
    NEGATED_ADJ_CANDIDATES,
    NOUN_CANDIDATES,
    REGIONS,
    SEL_FREE_CANDIDATES,
    VP_CANDIDATES,
)
from dgg_drake.grounding.corpus import Sample, flip_correspondences, label_tree
from dgg_drake.grounding.factor_model import FactorModel, FactorRows
from dgg_drake.grounding.features import (
    BOUND_CHILD_KINDS,
    NODE_KINDS,
    PAIR_CHILD_KINDS,
    FeatureContext,
    FeatureSpace,
    NodeFeatures,
    SeedSimilarities,
    build_node_features,
    candidate_tokens,
    node_words,
)
from dgg_drake.grounding.groundings import Location, ObjectGrounding, ObjectSet, Select
from dgg_drake.grounding.inference import GROUNDED_KINDS, _restrict
from dgg_drake.grounding.latent import NUM_RELATIVE, LatentParameterModel
from dgg_drake.grounding.pair_features import pair_features
from dgg_drake.grounding.parsing import Parser, Tagger
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.similarity import WordSimilarity

NEGATIVES_PER_NODE = 6
WORD_DROPOUT = 0.35
"""Fraction of training nodes whose own content words are treated as unseen (see build_node_features)."""
DROPOUT_KINDS = frozenset({"VP", "NOUN", "PP", "MOD", "SEL"})
"""Not ADJ: colour names are nearer each other in GloVe than to their own shades, so leave-one-out
similarities of colour words teach the model that similarity means a *different* colour."""
TAGGER_SENTENCES = 6000
FACTOR_C = 1.0
"""Inverse L2 strength of the factors' logistic regressions (float > 0). Why 1: docs/design.md,
"Grounding", factor regularisation C = 1 (2026-12-12)."""


def static_tokens() -> dict[str, list[str]]:
    """Every attribute token a candidate of each node kind can have."""
    tokens = {
        "NEG": [t for g in NEG_CANDIDATES for t in g.tokens()],
        "VP": [t for g in VP_CANDIDATES for t in g.tokens()],
        "ADJ": [t for g in ADJ_CANDIDATES + NEGATED_ADJ_CANDIDATES for t in g.tokens()],
        "NOUN": [t for g in NOUN_CANDIDATES for t in g.tokens()],
        "MOD": sorted({t for g in MOD_CANDIDATES for t in g.tokens()}),
        "DIST": ["distance", "amount=little", "amount=lot"],
        "SEL": sorted({t for g in SEL_FREE_CANDIDATES for t in g.tokens()} | {"anchor=object", "anchor=region"}),
        "PP": sorted(
            {f"relation={r}" for r in lexicon.RELATIONS}
            | {f"persp={p}" for p in lexicon.PERSPECTIVES}
            | {"none", "negated=yes", "negated=no"}
        ),
        "NP": [
            "np=object",
            "held",
            "previous",
            "other_of_previous",
            "approached",
            "fixed",
            "cat=table",
            "cat=person",
            "np=set",
            "set_size=2",
            "set_size=many",
            "np=agent_robot",
            "np=agent_speaker",
            "np=there",
            "np=other",
            "np=region",
            *(t for g in REGIONS for t in candidate_tokens("NP", g, None)[1:]),
        ],
    }
    return {k: list(dict.fromkeys(v)) for k, v in tokens.items()}


def clause_scenes(sample: Sample) -> list[Scene]:
    """The Scene each clause is grounded in (later clauses hold the earlier clause's object)."""
    scenes = []
    held = sample.world.robot.holding
    previous_object, previous_reference = sample.previous_object, sample.previous_reference
    for truth in sample.clauses:
        scenes.append(
            Scene.from_world(
                sample.world, previous_object=previous_object, previous_reference=previous_reference, holding=held
            )
        )
        if truth.object is not None and truth.command in ("pick_up", "place", "move", "keep") and not truth.negated:
            held = truth.object
        previous_object = truth.object or previous_object
        previous_reference = truth.reference or previous_reference
    return scenes


def train_grounder(
    samples: list[Sample],
    seed: int = 0,
    similarity: WordSimilarity | None = None,
    progress: bool = False,
    C: float = FACTOR_C,
):
    """A trained Grounder and a summary dict (counts and times [s])."""
    from dgg_drake.grounding.dgg import Grounder, _shared_glove  # noqa: PLC0415 -- dgg imports this module's users

    if not samples:
        raise ValueError("train_grounder needs at least one sample")
    times = {}
    t0 = time.perf_counter()
    tagger = Tagger().train([list(zip(s.tokens, s.tags)) for s in samples[:TAGGER_SENTENCES]], seed=seed)
    times["tagger_s"] = time.perf_counter() - t0
    similarity = similarity if similarity is not None else _shared_glove()
    seeds = SeedSimilarities(similarity)
    parser = Parser(tagger)

    t0 = time.perf_counter()
    labelled = []
    skipped = 0
    word_counts: Counter = Counter()
    for sample in samples:
        parse = parser.parse_tagged(list(sample.tokens), list(sample.tags))
        labels = label_tree(sample, parse)
        if labels is None:
            skipped += 1
            continue
        labelled.append((sample, parse, labels))
        for clause in parse.clauses:
            for node, parent_kind in _with_parents(clause):
                word_counts.update(node_words(node, parent_kind))
    words = sorted(w for w, c in word_counts.items() if c >= 1)
    space = FeatureSpace(words=words, tokens=static_tokens())
    times["parse_s"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    rng = np.random.default_rng(seed)
    rows = {kind: FactorRows(kind, space) for kind in NODE_KINDS}
    latent_keys, latent_values = [], []
    iterator = labelled
    if progress:
        from tqdm import tqdm  # noqa: PLC0415 -- only for the progress bar

        iterator = tqdm(labelled, desc="features", unit="sample")
    for sample, parse, labels in iterator:
        for clause_node, clause_labels, scene, truth in zip(
            parse.clauses, labels, clause_scenes(sample), sample.clauses
        ):
            ctx = FeatureContext(scene, seeds, space)
            truth_of = {id(node): g for node, g in clause_labels}
            _add_rows(clause_node, None, truth_of, ctx, rows, rng)
            latent_keys.append(truth.latent_key)
            latent_values.append(truth.H_relative)
    times["features_s"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    factors = FactorModel(C=C, random_state=seed).fit(rows, space)
    times["factor_fit_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    latent = LatentParameterModel(random_state=seed).fit(latent_keys, np.array(latent_values).reshape(-1, NUM_RELATIVE))
    times["latent_fit_s"] = time.perf_counter() - t0
    summary = {
        "samples": len(samples),
        "samples_used": len(labelled),
        "samples_skipped": skipped,
        "rows": {k: len(v) for k, v in rows.items()},
        "words": len(words),
        "latent_keys": len(latent.keys_),
        "seed": seed,
        **{k: round(v, 3) for k, v in times.items()},
    }
    return Grounder(tagger, space, factors, latent, similarity=similarity, metadata=summary), summary


def _with_parents(node, parent_kind=None):
    yield node, parent_kind
    for child in node.children:
        yield from _with_parents(child, node.kind)


def _add_rows(node, parent_kind, truth_of, ctx: FeatureContext, rows, rng) -> NodeFeatures | None:
    """Adds the rows of `node`'s subtree; returns its NodeFeatures restricted to the true candidate."""
    if node.kind not in GROUNDED_KINDS:
        return None
    children = [c for c in node.children if c.kind in GROUNDED_KINDS]
    child_full = []
    child_true = []
    for child in children:
        result = _add_rows(child, node.kind, truth_of, ctx, rows, rng)
        if result is None:
            return None
        child_full.append(result[0])
        child_true.append(result[1])
    truth = truth_of[id(node)]
    bound_kind = BOUND_CHILD_KINDS.get(node.kind)
    beam = None
    if bound_kind is not None and children and children[0].kind == bound_kind:
        landmarks = child_full[0].candidates
        true_landmark = truth_of[id(children[0])]
        if true_landmark not in landmarks:
            return None
        t = landmarks.index(true_landmark)
        others = [i for i in range(len(landmarks)) if i != t]
        extra = list(rng.choice(others, size=min(3, len(others)), replace=False)) if others else []
        beam = np.array(sorted({t, *[int(i) for i in extra]}))
    unseen = node.kind in DROPOUT_KINDS and rng.random() < WORD_DROPOUT
    nf = build_node_features(node, child_full, ctx, parent_kind, landmark_beam=beam, unseen_words=unseen)
    candidates = nf.candidates
    true_index = _index_of(truth, nf, children, truth_of, child_full)
    if true_index is None:
        return None
    hard = _hard_negatives(truth, candidates, ctx.scene)
    negatives = flip_correspondences(truth, candidates, rng, NEGATIVES_PER_NODE, hard=hard)
    chosen = [true_index] + negatives
    labels = [1] + [0] * len(negatives)
    dense_unary = nf.unary_dense[chosen]
    blocks = []
    for child_kind in PAIR_CHILD_KINDS.get(node.kind, ()):
        block = None
        for child_nf, true_child in zip(child_full, child_true):
            if child_nf.node.kind != child_kind:
                continue
            restricted_parent = _restrict(nf, np.array(chosen))
            feats = pair_features(restricted_parent, true_child, ctx)[:, 0, :]
            block = feats if block is None else block + feats
        if block is None:
            from dgg_drake.grounding.features import PAIR_SIZES  # noqa: PLC0415

            block = np.zeros((len(chosen), PAIR_SIZES[(node.kind, child_kind)]))
        blocks.append(block)
    dense = np.hstack([dense_unary] + blocks) if blocks else dense_unary
    kind_rows = rows[node.kind]
    for row, (c, label) in enumerate(zip(chosen, labels)):
        kind_rows.add(nf.word_ids, nf.token_ids[c], dense[row], label)
    return nf, _restrict(nf, np.array([true_index]))


def _index_of(truth, nf: NodeFeatures, children, truth_of, child_full) -> int | None:
    matches = [i for i, c in enumerate(nf.candidates) if c == truth]
    if not matches:
        return None
    if nf.bound is not None and children:
        true_child = truth_of[id(children[0])]
        landmarks = child_full[0].candidates
        bound_matches = [i for i in matches if nf.bound[i] >= 0 and landmarks[nf.bound[i]] == true_child]
        if bound_matches:
            return bound_matches[0]
        free = [i for i in matches if nf.bound[i] < 0]
        return free[0] if free else None
    return matches[0]


def _hard_negatives(truth, candidates, scene: Scene) -> list[int]:
    out = []
    if isinstance(truth, ObjectGrounding) and truth.name in scene.names:
        k = scene.names.index(truth.name)
        for i, g in enumerate(candidates):
            if isinstance(g, ObjectGrounding) and g != truth:
                j = scene.names.index(g.name)
                if scene.colors[j] == scene.colors[k] or scene.categories[j] == scene.categories[k]:
                    out.append(i)
    elif isinstance(truth, Location):
        for i, g in enumerate(candidates):
            if (
                isinstance(g, Location)
                and g != truth
                and (g.landmark == truth.landmark or g.relation == truth.relation)
            ):
                out.append(i)
    elif isinstance(truth, Select):
        for i, g in enumerate(candidates):
            if isinstance(g, Select) and g != truth and g.kind == truth.kind:
                out.append(i)
    elif isinstance(truth, ObjectSet):
        out = [i for i, g in enumerate(candidates) if isinstance(g, (ObjectSet, ObjectGrounding)) and g != truth]
    return out


# ------------------------------------------------------------------------------------ evaluation
def clause_correct(result_clause, truth) -> bool:
    """Command, object and reference of a clause are right (the acceptance criterion)."""
    if result_clause.command != truth.command:
        return False
    if truth.object is not None and result_clause.object != truth.object:
        return False
    if truth.reference is not None and result_clause.reference != truth.reference:
        return False
    return True


def evaluate(grounder, samples: list[Sample]) -> dict:
    """Accuracy of `grounder` on `samples` through the full text pipeline.

    Returns:
        dict with accuracy (all clauses right), count, held_out_synonym_accuracy/count (samples
        using a held-out synonym), held_out_form accuracy/count, per_form accuracy, and the
        median / p90 grounding time [ms].
    """
    correct, times = [], []
    synonym, form = [], []
    per_form: dict[str, list[bool]] = {}
    failures = []
    for sample in samples:
        result = grounder.ground(sample.text, sample.world, previous=_previous(sample))
        times.append(result.dgg_ms)
        ok = len(result.clauses) == len(sample.clauses) and all(
            clause_correct(c, t) for c, t in zip(result.clauses, sample.clauses)
        )
        correct.append(ok)
        if sample.synonym_held_out:
            synonym.append(ok)
        if "+" in sample.form:
            form.append(ok)
        per_form.setdefault(sample.form.split("+")[0], []).append(ok)
        if not ok and len(failures) < 30:
            failures.append(
                (
                    sample.text,
                    result.parse,
                    [(c.command, c.object, c.reference) for c in result.clauses],
                    [(t.command, t.object, t.reference) for t in sample.clauses],
                )
            )
    return {
        "count": len(samples),
        "accuracy": float(np.mean(correct)) if correct else 0.0,
        "held_out_synonym_count": len(synonym),
        "held_out_synonym_accuracy": float(np.mean(synonym)) if synonym else float("nan"),
        "held_out_form_count": len(form),
        "held_out_form_accuracy": float(np.mean(form)) if form else float("nan"),
        "per_form": {k: round(float(np.mean(v)), 4) for k, v in sorted(per_form.items())},
        "median_ms": float(np.median(times)) if times else 0.0,
        "p90_ms": float(np.percentile(times, 90)) if times else 0.0,
        "failures": failures,
    }


class _PreviousContext:
    def __init__(self, obj, ref):
        self.object, self.reference = obj, ref


def _previous(sample: Sample):
    if sample.previous_object is None and sample.previous_reference is None:
        return None
    return _PreviousContext(sample.previous_object, sample.previous_reference)
