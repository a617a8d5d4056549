"""What a picture shows, read from a grounding result: the phrase tree with each phrase's chosen
grounding gamma_i and p(phi_i = true), and H (GroundingGraph, grounding_graph)."""

from __future__ import annotations

from dataclasses import dataclass

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding.dgg import ClauseResult, GroundingResult
from dgg_drake.grounding.inference import GROUNDED_KINDS
from dgg_drake.grounding.parsing import PhraseNode


@dataclass(frozen=True)
class GraphPhrase:
    """One word phrase lambda_i of a grounding graph with what inference chose for it.

    Attributes:
        index: i of lambda_i, gamma_i, phi_i: 1-based, parents before children, across clauses.
        kind: The phrase's node kind (VP, NP, PP, ...; see parsing.py).
        words: The phrase's own words (its children's are not included).
        grounding: Label of the chosen grounding gamma_i, or None if the phrase has no factor
            (a kind inference does not ground).
        probability: p(phi_i = true) of its factor at the chosen groundings, or None.
        children: Child phrases, in word order.
        alternatives: For the object phrase of a clause: other objects it may mean, best first,
            with their probabilities (ClauseResult.alternatives); empty otherwise.
        ambiguous: For the object phrase: the second-best object is nearly as probable.
    """

    index: int
    kind: str
    words: tuple[str, ...]
    grounding: str | None
    probability: float | None
    children: tuple[GraphPhrase, ...] = ()
    alternatives: tuple[tuple[str, float], ...] = ()
    ambiguous: bool = False

    def walk(self):
        """This phrase and all below it, parents before children."""
        yield self
        for child in self.children:
            yield from child.walk()


@dataclass(frozen=True)
class GroundingGraph:
    """What a picture shows: the clause trees, H and the command's summary.

    Attributes:
        text: The command.
        understood: Whether the Grounder understood it; reason: why not ("" if it did).
        probability: Product of the clauses' p(all phi = true).
        dgg_ms: Grounding time [ms], or None if unknown (a clause result alone).
        clauses: The root phrase of every clause, in the order said.
        latent_keys: Per clause, the root-grounding key H was drawn from ("" if none).
        cost_parameters: H of the command, or None.
    """

    text: str
    understood: bool
    reason: str
    probability: float
    dgg_ms: float | None
    clauses: tuple[GraphPhrase, ...]
    latent_keys: tuple[str, ...]
    cost_parameters: CostParameters | None

    def phrases(self) -> list[GraphPhrase]:
        """Every phrase, clause by clause, parents before children."""
        return [phrase for clause in self.clauses for phrase in clause.walk()]

    @property
    def num_factors(self) -> int:
        """Factors drawn: one per grounded phrase, plus p(H | gamma_1, E) if there is a clause."""
        grounded = sum(1 for phrase in self.phrases() if phrase.grounding is not None)
        return grounded + (1 if self.clauses else 0)


# -- from a result to a GroundingGraph -------------------------------------------------------------


def grounding_graph(result, phrase_tree: PhraseNode | None = None) -> GroundingGraph:
    """The grounding graph of a grounded command, ready to draw.

    Args:
        result: A GroundingResult or ClauseResult (Grounder.ground), or the dict their
            to_dict() gives (e.g. read back from `dgg-drake ground --json` output).
        phrase_tree: Optionally the phrase tree itself (a PhraseNode: the S root, or the clause for
            a single-clause command). Without it the tree is read from the result's bracketed
            parse, which holds the same information; with it, it must be that tree.

    Returns:
        The GroundingGraph.

    Raises:
        ValueError: `result` is none of the accepted types, its phrases do not match its parse,
            or `phrase_tree` is not the tree the result was grounded on.
    """
    summary = _result_summary(result)
    if phrase_tree is not None:
        _check_phrase_tree(phrase_tree, summary)
    counter = [0]
    clauses = []
    for number, clause in enumerate(summary["clauses"]):
        tree = _parse_bracketed(clause["parse"], f"clauses[{number}].parse")
        phrases = list(clause["phrases"])
        object_node = _object_phrase(tree)
        root = _graph_phrase(tree, True, phrases, counter, object_node, clause, number)
        if phrases:
            raise ValueError(
                f"clauses[{number}]: {len(phrases)} phrase(s) left over after matching the parse "
                f"{clause['parse']!r} (first: {phrases[0]})"
            )
        clauses.append(root)
    return GroundingGraph(
        text=summary["text"],
        understood=summary["understood"],
        reason=summary["reason"],
        probability=summary["probability"],
        dgg_ms=summary["dgg_ms"],
        clauses=tuple(clauses),
        latent_keys=tuple(c["latent_key"] for c in summary["clauses"]),
        cost_parameters=summary["cost_parameters"],
    )


def result_dict(result) -> dict:
    """The dict of `result` (a GroundingResult, a ClauseResult or the dict of their to_dict()): the one
    form the picture and its tables read."""
    if isinstance(result, (GroundingResult, ClauseResult)):
        return result.to_dict()
    if isinstance(result, dict):
        return result
    raise ValueError(
        f"cannot draw a grounding graph of a {type(result).__name__}; expected a GroundingResult, "
        "a ClauseResult or the dict of their to_dict()"
    )


def _result_summary(result) -> dict:
    """The fields a picture needs, from any accepted form of a result."""
    summary = _dict_summary(result_dict(result))
    if isinstance(result, (GroundingResult, ClauseResult)):
        summary["cost_parameters"] = result.cost_parameters  # the same H, not one rebuilt from its vector
    return summary


def _dict_summary(result: dict) -> dict:
    try:
        if "clauses" in result:
            return {
                "text": str(result["text"]),
                "understood": bool(result["understood"]),
                "reason": str(result.get("reason", "")),
                "probability": float(result["probability"]),
                "dgg_ms": result.get("dgg_ms"),
                "parse": str(result["parse"]),
                "cost_parameters": _cost_parameters_from_dict(result.get("cost_parameters")),
                "clauses": [_clause_summary(c) for c in result["clauses"]],
            }
        return {
            "text": str(result["text"]),
            "understood": bool(result["understood"]),
            "reason": "",
            "probability": float(result["probability"]),
            "dgg_ms": None,
            "parse": str(result["parse"]),
            "cost_parameters": _cost_parameters_from_dict(result.get("cost_parameters")),
            "clauses": [_clause_summary(result)],
        }
    except KeyError as error:
        raise ValueError(
            f"grounding result dict lacks the key {error}; expected the dict of "
            "GroundingResult.to_dict() or ClauseResult.to_dict()"
        ) from error


def _clause_summary(clause: dict) -> dict:
    alternatives = tuple((str(a["object"]), float(a["probability"])) for a in clause.get("alternatives", ()))
    return {
        "parse": str(clause["parse"]),
        "phrases": tuple(clause["phrases"]),
        "alternatives": alternatives,
        "ambiguous": bool(clause.get("ambiguous", False)),
        "latent_key": str(clause.get("latent_key", "")),
    }


def _cost_parameters_from_dict(value) -> CostParameters | None:
    if value is None:
        return None
    if not isinstance(value, dict) or "vector" not in value:
        raise ValueError("cost_parameters of a result dict must be null or have a 'vector' entry")
    return CostParameters.from_vector(value["vector"])


def _check_phrase_tree(phrase_tree, summary: dict) -> None:
    if not isinstance(phrase_tree, PhraseNode):
        raise ValueError(f"phrase_tree must be a PhraseNode, got {type(phrase_tree).__name__}")
    given = phrase_tree.bracketed()
    accepted = [summary["parse"]]
    if len(summary["clauses"]) == 1:
        accepted.append(summary["clauses"][0]["parse"])
    if given not in accepted:
        raise ValueError(
            f"phrase_tree {given} is not the tree the result was grounded on ({summary['parse']}); "
            "pass the tree of the chosen parse, or none"
        )


def _parse_bracketed(text: str, field: str) -> PhraseNode:
    """PhraseNode.bracketed() read back: "(KIND word ... (CHILD ...) ...)" -> PhraseNode.

    Kinds, own words and children are what a picture needs; tags and token indices are not
    kept in the bracketing and are left empty.
    """
    tokens = text.replace("(", " ( ").replace(")", " ) ").split()
    position = 0

    def node() -> PhraseNode:
        nonlocal position
        if position + 1 >= len(tokens) or tokens[position] != "(" or tokens[position + 1] in "()":
            raise ValueError(f"{field} {text!r} is not a bracketed phrase tree like '(VP put (NP it))'")
        kind = tokens[position + 1]
        position += 2
        words, children = [], []
        while position < len(tokens) and tokens[position] != ")":
            if tokens[position] == "(":
                children.append(node())
            elif children:
                raise ValueError(f"{field} {text!r}: a word after a child phrase in {kind}")
            else:
                words.append(tokens[position])
                position += 1
        if position >= len(tokens):
            raise ValueError(f"{field} {text!r}: unbalanced parentheses")
        position += 1
        return PhraseNode(kind, tuple(words), children=tuple(children))

    root = node()
    if position != len(tokens):
        raise ValueError(f"{field} {text!r}: text after the tree")
    return root


def _object_phrase(clause: PhraseNode) -> PhraseNode | None:
    """The clause's object noun phrase: the first NP under its verb phrase (as dgg.py reads it)."""
    verb_phrase = next((n for n in clause.walk() if n.kind == "VP"), None)
    if verb_phrase is None:
        return None
    return next((c for c in verb_phrase.children if c.kind == "NP"), None)


def _graph_phrase(
    node: PhraseNode,
    grounded: bool,
    phrases: list,
    counter: list,
    object_node,
    clause: dict,
    number: int,
) -> GraphPhrase:
    """Pairs the clause's phrases (inference's order: grounded nodes, parents first) with the tree."""
    counter[0] += 1
    index = counter[0]
    grounding = probability = None
    if grounded:
        if not phrases:
            raise ValueError(f"clauses[{number}]: no phrase entry for {node.kind} {' '.join(node.words)!r}")
        entry = phrases.pop(0)
        if entry.get("kind") != node.kind or entry.get("words") != " ".join(node.words):
            raise ValueError(
                f"clauses[{number}]: phrase entry {entry} does not match the parse's "
                f"{node.kind} {' '.join(node.words)!r}"
            )
        grounding = str(entry["grounding"])
        probability = float(entry["probability"])
    children = tuple(
        _graph_phrase(
            child,
            grounded and child.kind in GROUNDED_KINDS,
            phrases,
            counter,
            object_node,
            clause,
            number,
        )
        for child in node.children
    )
    is_object = node is object_node
    return GraphPhrase(
        index=index,
        kind=node.kind,
        words=node.words,
        grounding=grounding,
        probability=probability,
        children=children,
        alternatives=tuple(clause["alternatives"]) if is_object else (),
        ambiguous=bool(clause["ambiguous"]) if is_object else False,
    )
