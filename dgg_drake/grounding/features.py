"""Feature functions f(gamma_i, lambda_i, phi_i, gamma_i1..gamma_im, E) of the grounding graph.

The paper's symbols: lambda_i is a word phrase (a parsing.PhraseNode), gamma_i its grounding, E
the environment (a scene.Scene). Features of one factor come in three blocks:

* word x token (sparse, binary): one feature for every pair of a word of lambda_i (its own
  words, their part-of-speech tags as "POS=VB", and structure markers such as "<has_pp>") with an
  attribute token of gamma_i ("command=pick_up", "colour=red", "held", ...). These are the paper's
  word/phrase occurrence and PoS features, made specific to the grounding.
* unary dense: for every attribute slot of gamma_i (command, colour, relation, side, ...), the
  GloVe cosine similarity of the phrase's words to the seed words of gamma_i's value, and whether
  that value is the most similar one of its slot. This is what lets "grab" work like "pick up".
  Location candidates add the relation x landmark-type compatibility.
* pairwise dense (pair_features.py), one block per (parent kind, child kind): the children's
  groundings and the geometry of E: colour/category match of an object with its adjective/noun,
  whether it satisfies a selector among the objects its description fits, how well it stands in a
  relation to a landmark (and whether it is the best such object), command x object-type (e.g.
  place x held).

Every pairwise feature involves the parent's grounding and one child's, so the log-linear score
of a factor is a sum of terms each depending on gamma_i and at most one gamma_ij, and exact
max-product inference over the tree is a cheap dynamic program (inference.py).

Children that are *bound* share part of the parent's grounding: the landmark of a PP's Location
is its NP's grounding, and a selector "closest to the cup" carries its anchor; for those the
parent's candidate stores the child candidate index instead of having pair features.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.candidates import (
    ADJ_CANDIDATES,
    MOD_CANDIDATES,
    NEG_CANDIDATES,
    NEGATED_ADJ_CANDIDATES,
    NOUN_CANDIDATES,
    PP_RELATIONS,
    SEL_FREE_CANDIDATES,
    VP_CANDIDATES,
    dist_candidates,
    np_candidates,
    pp_candidates,
    sel_anchor_candidates,
)
from dgg_drake.grounding.groundings import (
    Agent,
    Grounding,
    Location,
    NoGrounding,
    ObjectGrounding,
    ObjectSet,
    Region,
)
from dgg_drake.grounding.parsing import PhraseNode
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import (
    row_of,
    stack_of,
)
from dgg_drake.grounding.seed_similarities import SeedSimilarities
from dgg_drake.grounding.standing_groups import group_candidates_of, group_of, said_count

NODE_KINDS = ("NEG", "VP", "NP", "ADJ", "NOUN", "SEL", "PP", "MOD", "DIST")

PAIR_CHILD_KINDS = {
    "NEG": ("VP",),
    "VP": ("NP", "PP", "MOD", "DIST"),
    "NP": ("ADJ", "NOUN", "SEL", "PP"),
}
"""Child kinds with a pairwise feature block, per parent kind (others: bound or ignored)."""

BOUND_CHILD_KINDS = {"PP": "NP", "SEL": "NP"}

SLOTS = {
    "NEG": ("negated",),
    "VP": ("command",),
    "NP": (),
    "ADJ": ("colour",),
    "NOUN": ("category",),
    "SEL": ("kind", "side", "n", "persp"),
    "PP": ("relation", "persp", "negated"),
    "MOD": ("direction", "persp", "speed", "orientation"),
    "DIST": ("amount",),
}

_COMMAND_INDEX = {c: i for i, c in enumerate(lexicon.COMMANDS)}
_RELATION_INDEX = {r: i for i, r in enumerate(PP_RELATIONS)}
_NUM_COMMANDS = len(lexicon.COMMANDS)
_NUM_RELATIONS = len(PP_RELATIONS)
_NP_TYPES = ("held", "movable", "fixed", "support", "agent", "there", "set", "previous", "approached", "region")
_LANDMARK_TYPES = ("held", "movable", "fixed", "support", "agent", "set", "set2", "region")

UNARY_EXTRA = {"PP": _NUM_RELATIONS * len(_LANDMARK_TYPES), "SEL": 2}
PAIR_SIZES = {
    ("NEG", "VP"): 2 * _NUM_COMMANDS,
    ("VP", "NP"): _NUM_COMMANDS * len(_NP_TYPES),
    ("VP", "PP"): _NUM_COMMANDS * _NUM_RELATIONS + _NUM_COMMANDS * len(_LANDMARK_TYPES),
    ("VP", "MOD"): _NUM_COMMANDS * 4,
    ("VP", "DIST"): _NUM_COMMANDS * 2,
    ("NP", "ADJ"): 7,
    ("NP", "NOUN"): 14,
    ("NP", "SEL"): 5,
    ("NP", "PP"): _NUM_RELATIONS + 7,
}


def unary_dense_size(kind: str) -> int:
    return 2 * len(SLOTS[kind]) + UNARY_EXTRA.get(kind, 0)


def dense_size(kind: str) -> int:
    """Length of the dense part of a factor's feature vector (unary + pair blocks)."""
    return unary_dense_size(kind) + sum(PAIR_SIZES[(kind, c)] for c in PAIR_CHILD_KINDS.get(kind, ()))


def dense_layout(kind: str) -> dict[str, tuple[int, int]]:
    """Name -> (start, stop) of each dense block of `kind` ("unary", "pair:NP", ...)."""
    out = {"unary": (0, unary_dense_size(kind))}
    start = out["unary"][1]
    for child in PAIR_CHILD_KINDS.get(kind, ()):
        size = PAIR_SIZES[(kind, child)]
        out[f"pair:{child}"] = (start, start + size)
        start += size
    return out


# ------------------------------------------------------------------------------------ vocabulary
@dataclass
class FeatureSpace:
    """Vocabularies of the sparse word x token block (fixed at training time, saved with a model).

    Attributes:
        words: Known words and markers (index = word id).
        tokens: Per node kind, its known attribute tokens (index = token id).
    """

    words: list[str] = field(default_factory=list)
    tokens: dict[str, list[str]] = field(default_factory=dict)

    def __post_init__(self):
        self.word_index = {w: i for i, w in enumerate(self.words)}
        self.token_index = {k: {t: i for i, t in enumerate(v)} for k, v in self.tokens.items()}
        self._token_id_cache: dict[tuple[str, tuple[str, ...]], np.ndarray] = {}

    def token_ids_of(self, kind: str, tokens: tuple[str, ...]) -> np.ndarray:
        """Known token ids of a candidate's attribute tokens (cached; do not modify the result)."""
        key = (kind, tokens)
        ids = self._token_id_cache.get(key)
        if ids is None:
            token_index = self.token_index.get(kind, {})
            ids = np.array([token_index[t] for t in tokens if t in token_index], dtype=int)
            self._token_id_cache[key] = ids
        return ids

    def num_tokens(self, kind: str) -> int:
        return len(self.tokens.get(kind, ()))

    def sparse_size(self, kind: str) -> int:
        return len(self.words) * self.num_tokens(kind)


NEGATED_ATTRIBUTE_WORDS = frozenset({"or", "nor"})
"""Words that carry a relative clause's negation on to the next adjective ("not red or blue")."""
ROW_MEMBER_PREPOSITIONS = frozenset({"of", "in", "from", "on", "at"})
"""Last words of a PP that says which row an object stands in ("in the front row", "of the row")."""


def names_row_membership(node: PhraseNode, nouns=lexicon.ROW_NOUNS) -> bool:
    """Whether a noun phrase's child says which row the object stands in ("in the front row",
    "of the line closest to you"): a PP of one membership preposition whose noun phrase's head is
    a row noun (or one of `nouns`: lexicon.GROUP_NOUNS for "in the pair of yellows"), so "left of
    the cluster" and "in front of the far row" are relations, not membership."""
    if node.kind != "PP" or len(node.words) != 1 or node.words[0] not in ROW_MEMBER_PREPOSITIONS:
        return False
    return any(w in nouns for np_child in node.children for c in np_child.children if c.kind == "NOUN" for w in c.words)


def is_negated_attribute(node: PhraseNode) -> bool:
    """Whether an adjective phrase may mean the colour an object is *not* (it holds a negation,
    or continues one: "that isn't red", "or blue"); the learned factor decides whether it does."""
    return node.kind == "ADJ" and ("NEG" in node.tags or any(w in NEGATED_ATTRIBUTE_WORDS for w in node.words))


def node_words(node: PhraseNode, parent_kind: str | None = None) -> list[str]:
    """The features' view of lambda_i: own words, their tags, and structure markers."""
    out = list(node.words) + [f"POS={t}" for t in node.tags]
    if not node.words:
        out.append("<empty>")
    kinds = {"NP" if c.kind == "AND" else c.kind for c in node.children}  # two landmarks are one
    for kind in sorted(kinds):
        out.append(f"<has_{kind.lower()}>")
    if node.kind == "VP":
        for kind in ("NP", "PP", "MOD", "DIST"):
            if kind not in kinds:
                out.append(f"<no_{kind.lower()}>")
    if node.kind == "NP":
        nouns = [c for c in node.children if c.kind == "NOUN"]
        if nouns and all(w in lexicon.GENERIC_NOUNS for w in nouns[0].words):
            out.append("<generic_noun>")
        if any(w.endswith("s") and len(w) > 3 for c in nouns for w in c.words):
            out.append("<plural>")
    if parent_kind is not None:
        out.append(f"<in_{parent_kind.lower()}>")
    return out


# ------------------------------------------------------------------------------------ seeds
@dataclass
class NodeFeatures:
    """Features of one node for all its candidates.

    Attributes:
        node: The phrase.
        candidates: Candidate groundings (list of Grounding).
        bound: For kinds with a bound child: (n_candidates,) index into that child's candidates
            (-1: not bound, the child is free), else None.
        word_ids: Known word ids of the phrase.
        token_ids: Per candidate, an int array of its known token ids.
        unary_dense: (n_candidates, unary_dense_size(kind)).
        comparison: For NP: the (N, N) comparison-set matrix its description implies.
        level_comparison: For NP: the one height selectors count in (LEVEL_KINDS): every stack
            mate when a child says which stack ("the blue block at the bottom of the stack" is the
            bottom one, and blue), else `comparison`.
        second_bound: For AND: (n_candidates,) index into its second child's candidates.
        in_row: For NP: its selectors count among row mates ("the third block in the front row").
    """

    node: PhraseNode
    candidates: list
    bound: np.ndarray | None
    word_ids: np.ndarray
    token_ids: list
    unary_dense: np.ndarray
    comparison: np.ndarray | None = None
    level_comparison: np.ndarray | None = None
    object_count: int = 0
    second_bound: np.ndarray | None = None
    in_row: bool = False


class FeatureContext:
    """Everything the features of one clause need: the scene, the similarity source, the vocabulary."""

    def __init__(self, scene: Scene, seeds: SeedSimilarities, space: FeatureSpace | None):
        self.scene = scene
        self.seeds = seeds
        self.space = space
        self._np_token_cache = None

    def np_candidate_list(self):
        """What a noun phrase can mean in the scene (the scene's geometry cache keeps it)."""
        cache = self.scene._cache
        if "np_candidates" not in cache:
            cache["np_candidates"] = tuple(np_candidates(self.scene))
        return cache["np_candidates"]

    def np_token_ids(self, candidates) -> list:
        """Known token ids of noun-phrase candidates (scene-dependent: held, previous, approached),
        computed once per clause for the scene's candidate list."""
        if self._np_token_cache is None:
            self._np_token_cache = {
                g: self.space.token_ids_of("NP", candidate_tokens("NP", g, self.scene))
                for g in self.np_candidate_list()
            }
        cache = self._np_token_cache
        return [
            cache[g] if g in cache else self.space.token_ids_of("NP", candidate_tokens("NP", g, self.scene))
            for g in candidates
        ]


def candidate_tokens(kind: str, g: Grounding, scene: Scene) -> tuple[str, ...]:
    """Attribute tokens of a candidate (context tokens for noun phrases come from the scene)."""
    if kind != "NP":
        return g.tokens()
    if isinstance(g, ObjectGrounding):
        i = scene.names.index(g.name)
        out = ["np=object"]
        if i == scene.held:
            out.append("held")
        if i == scene.previous:
            out.append("previous")
        if i == scene.other_of_previous():
            out.append("other_of_previous")
        approach = scene.gripper_approach()
        if approach.size and int(np.argmax(approach)) == i and approach[i] > 0.2:
            out.append("approached")
        if not scene.movable[i]:
            out.append("fixed")
            out.append(f"cat={scene.categories[i]}")
        return tuple(out)
    if isinstance(g, ObjectSet):
        return ("np=set", "set_size=2" if len(g.names) == 2 else "set_size=many")
    if isinstance(g, Agent):
        return (f"np=agent_{g.role}",)
    if isinstance(g, Location):
        return ("np=there",)
    if isinstance(g, Region):
        return ("np=region", f"region={g.name}") + ((f"persp={g.perspective}",) if g.perspective else ())
    return ("np=other",)


def _slot_codes(kind: str, tokens: tuple[str, ...], seeds: SeedSimilarities) -> tuple:
    """(slot columns, seed-token positions, "most similar" allowed) of a candidate's tokens, cached
    per (kind, tokens): candidates repeat across nodes and commands."""
    key = (kind, tokens)
    codes = seeds.slot_code_cache.get(key)
    if codes is None:
        slots = SLOTS[kind]
        columns, positions, allowed = [], [], []
        for t in tokens:
            position = seeds.token_position.get(t)
            if position is None or seeds.slot_of[t] not in slots:
                continue
            columns.append(slots.index(seeds.slot_of[t]))
            positions.append(position)
            # "Most similar of its slot" is left out for colours and categories: GloVe ranks shades
            # poorly (crimson is nearer purple than red), and the scene decides better which of
            # the close values is meant (joint inference with the object's colour).
            allowed.append(seeds.slot_of[t] not in ("colour", "category"))
        codes = (columns, positions, allowed)
        seeds.slot_code_cache[key] = codes
    return codes


def _slot_features(kind: str, candidate_token_lists, phrase_sims: np.ndarray, seeds: SeedSimilarities) -> np.ndarray:
    """(n_candidates, 2 * len(SLOTS[kind])): per slot, the phrase's similarity to the candidate's
    value and whether that value is the most similar one of its slot (and > 0.35)."""
    slots = SLOTS[kind]
    out = np.zeros((len(candidate_token_lists), 2 * len(slots)))
    if not slots:
        return out
    best_of_slot = np.array(
        [float(phrase_sims[seeds.slot_tokens[slot]].max()) if seeds.slot_tokens.get(slot) else 0.0 for slot in slots]
    )
    rows, columns, positions, allowed = [], [], [], []
    for c, tokens in enumerate(candidate_token_lists):
        cols, pos, ok = _slot_codes(kind, tokens, seeds)
        rows.extend([c] * len(cols))
        columns.extend(cols)
        positions.extend(pos)
        allowed.extend(ok)
    if not rows:
        return out
    rows, columns = np.asarray(rows), np.asarray(columns)
    value = phrase_sims[np.asarray(positions)]
    out[rows, 2 * columns] = value
    best = (value >= best_of_slot[columns] - 1e-9) & (value > 0.35) & np.asarray(allowed, dtype=bool)
    out[rows, 2 * columns + 1] = best.astype(float)
    return out


POINT_RELATIONS = frozenset({"toward"})
"""Relations of a motion that use only where their landmark is: "move it towards the plate" heads
for the plate's position as "move towards me" heads for the speaker's. The generator says them of
agents alone, so the factors' relation x landmark-type weights know them only with an agent. In a
verb's phrase whose words mean such a relation (of all relations, their seed prototype is nearest
it: "towards", "closer to"), an object landmark counts as an agent (`_point_landmark_type`): what
the factors learned of "towards me" is what they know of heading for any point. Elsewhere ("the
block towards the plate", "shift it nearby the cup") the landmark keeps its own type."""


def _point_landmark_type(g: Grounding, scene: Scene, relation: str, says_point: bool) -> int:
    """`_landmark_type`, except an object (not the held one) of a POINT_RELATIONS location whose
    words say that relation, which counts as an agent (POINT_RELATIONS)."""
    if says_point and relation in POINT_RELATIONS and isinstance(g, ObjectGrounding):
        if scene.names.index(g.name) != scene.held:
            return _LANDMARK_TYPES.index("agent")
    return _landmark_type(g, scene)


def _landmark_type(g: Grounding, scene: Scene) -> int:
    if isinstance(g, ObjectGrounding):
        i = scene.names.index(g.name)
        if i == scene.held:
            return 0
        if not scene.movable[i]:
            return 2
        if scene.categories[i] in lexicon.SUPPORT_CATEGORIES:
            return 3
        return 1
    if isinstance(g, Agent):
        return 4
    if isinstance(g, ObjectSet):
        return 6 if len(g.names) == 2 else 5
    if isinstance(g, Region):
        return 7
    return 1


def build_node_features(
    node: PhraseNode,
    children: list[NodeFeatures],
    ctx: FeatureContext,
    parent_kind: str | None,
    relation_beam: int | None = None,
    landmark_beam: np.ndarray | None = None,
    unseen_words: bool = False,
) -> NodeFeatures:
    """Candidates and unary features of `node` given its children's NodeFeatures.

    Args:
        relation_beam: For PP: keep this many relations (best by their word/seed scores); None: all.
        landmark_beam: For PP and anchored SEL: indices of the child's candidates to consider
            (None: all).
        unseen_words: Training only (word dropout): treat the phrase's own content words as never
            seen -- no word features, leave-one-out seed similarities -- so the model learns to
            ground words it has not met from their similarity and the context.
    """
    kind = node.kind
    scene = ctx.scene
    words = node_words(node, parent_kind)
    phrase_sims = ctx.seeds.of_phrase(node.words, leave_one_out=unseen_words)
    if unseen_words:
        content = set(node.words) - set(lexicon.CLOSED_CLASS_TAGS)
        words = [w for w in words if w not in content]
    bound = None
    comparison = None
    level_comparison, in_row = None, False
    if kind == "NEG":
        candidates = list(NEG_CANDIDATES)
    elif kind == "VP":
        candidates = list(VP_CANDIDATES)
    elif kind == "ADJ":
        candidates = list(ADJ_CANDIDATES)
        if is_negated_attribute(node):
            candidates += NEGATED_ADJ_CANDIDATES  # "that isn't red", "... or blue": the factor decides
    elif kind == "NOUN":
        candidates = list(NOUN_CANDIDATES)
    elif kind == "MOD":
        candidates = list(MOD_CANDIDATES)
    elif kind == "DIST":
        candidates = dist_candidates(node.value)
    elif kind == "NP":
        candidates = list(ctx.np_candidate_list())
        heads = [w for c in children if c.node.kind == "NOUN" for w in c.node.words]
        if not any(w in lexicon.REGION_HEAD_WORDS for w in heads):
            candidates = [g for g in candidates if not isinstance(g, Region)]
        if heads and heads[-1] in lexicon.GROUP_NOUNS:
            # "the pair", "the square of four blocks": a group noun names objects standing
            # together, never one object, a colour's scattered members, an agent or a place
            # (which group, and whether the phrase fits it, the learned factors decide).
            count = said_count(heads[-1], [c.node for c in children])
            candidates = list(group_candidates_of(scene, count)) or candidates
        # A negated colour ("the block that isn't red") does not narrow the comparison to one colour.
        # "the smaller of the two white blocks" compares white blocks: a partitive's description is k's.
        described = [c.node for c in children] + [d for c in children for d in c.node.partitive_description()]
        has_colour = any(d.kind == "ADJ" and not is_negated_attribute(d) for d in described)
        nouns = [d for d in described if d.kind == "NOUN"]
        has_category = any(not all(w in lexicon.GENERIC_NOUNS for w in n.words) for n in nouns)
        comparison = scene.comparison_sets(has_colour, has_category)
        in_row = any(names_row_membership(c.node) for c in children)
        if in_row:
            # "the middle cube of the line closest to you": selectors count among k's row mates
            # (which row is the PP's to choose).
            comparison = comparison & row_of(scene)
        if any(names_row_membership(c.node, lexicon.GROUP_NOUNS) for c in children):
            # "the one on my left in the pair of yellows": among k's cluster mates.
            comparison = comparison & group_of(scene)
        level_comparison = comparison
        if any(names_row_membership(c.node, lexicon.STACK_NOUNS) for c in children):
            # "the top block of the tall stack", "the second one from the bottom in the tower on my
            # left": among k's stack mates (by height, all of them).
            comparison = comparison & stack_of(scene)
            level_comparison = scene.comparison_sets(False, False) & stack_of(scene)
    elif kind == "PP":
        landmarks = children[0].candidates if children else []
        relations = list(PP_RELATIONS)
        if relation_beam is not None and relation_beam < len(relations):
            relations = _best_relations(node, words, phrase_sims, ctx, relation_beam)
        # A negation word inside the phrase ("that isn't near the cup") offers the negated
        # locations too; the factor decides between them.
        negations = (False, True) if "NEG" in node.tags else (False,)
        candidates, bound_list = pp_candidates(landmarks, relations, landmark_beam, negations)
        if not candidates:
            candidates, bound_list = [NoGrounding()], [-1]
        bound = np.array(bound_list, dtype=int)
    elif kind == "SEL":
        candidates = list(SEL_FREE_CANDIDATES)
        bound_list = [-1] * len(candidates)
        if children:
            anchored, anchored_bound = sel_anchor_candidates(children[0].candidates, landmark_beam)
            candidates += anchored
            bound_list += anchored_bound
        bound = np.array(bound_list, dtype=int)
    else:
        candidates = [NoGrounding()]
    candidate_token_lists = [g.tokens() for g in candidates]
    unary = _slot_features(kind, candidate_token_lists, phrase_sims, ctx.seeds)
    if kind == "PP":
        extra = np.zeros((len(candidates), UNARY_EXTRA["PP"]))
        says = _said_relation(phrase_sims, ctx.seeds) if parent_kind == "VP" else None
        for c, g in enumerate(candidates):
            if isinstance(g, Location) and g.relation in _RELATION_INDEX:
                landmark = _point_landmark_type(g.landmark, scene, g.relation, says == g.relation)
                extra[c, _RELATION_INDEX[g.relation] * len(_LANDMARK_TYPES) + landmark] = 1.0
        unary = np.hstack([unary, extra])
    elif kind == "SEL":
        extra = np.zeros((len(candidates), 2))
        for c, g in enumerate(candidates):
            extra[c, 0] = 1.0 if bound[c] >= 0 else 0.0  # anchored to the said landmark
            extra[c, 1] = 1.0 if (children and bound[c] < 0 and g.kind in ("nearest", "farthest")) else 0.0
        unary = np.hstack([unary, extra])
    space = ctx.space
    if space is not None:
        word_ids = np.array([space.word_index[w] for w in words if w in space.word_index], dtype=int)
        if kind == "NP":
            token_ids = ctx.np_token_ids(candidates)
        else:
            token_ids = [space.token_ids_of(kind, tokens) for tokens in candidate_token_lists]
    else:
        word_ids = np.zeros(0, dtype=int)
        token_ids = [np.zeros(0, dtype=int) for _ in candidates]
    return NodeFeatures(
        node,
        candidates,
        bound,
        word_ids,
        token_ids,
        unary,
        comparison,
        level_comparison=level_comparison if kind == "NP" else None,
        object_count=scene.count if kind == "NP" else 0,
        in_row=in_row,
    )


def _said_relation(phrase_sims: np.ndarray, seeds: SeedSimilarities) -> str | None:
    """The relation whose seed prototype the phrase's words are nearest (None: no word is near any)."""
    scores = [
        phrase_sims[seeds.token_position[f"relation={r}"]] if f"relation={r}" in seeds.token_position else 0.0
        for r in PP_RELATIONS
    ]
    best = int(np.argmax(scores))
    return PP_RELATIONS[best] if scores[best] > 0.0 else None


def _best_relations(node, words, phrase_sims, ctx, beam):
    """Relations ranked by their seed similarity and (when a model is attached) word weights."""
    seeds = ctx.seeds
    scores = []
    for r in PP_RELATIONS:
        position = seeds.token_position.get(f"relation={r}")
        scores.append(phrase_sims[position] if position is not None else 0.0)
    scorer = getattr(ctx, "relation_scorer", None)
    if scorer is not None:
        scores = np.asarray(scores) + scorer(words)
    order = np.argsort(-np.asarray(scores), kind="stable")[:beam]
    return [PP_RELATIONS[i] for i in sorted(order)]
