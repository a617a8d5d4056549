"""The language half of the paper (Sec. III): the Dynamic Grounding Graph, no Drake systems inside.

    from dgg_drake.grounding import Grounder
    result = Grounder.load().ground("don't put it on the book", world)

Modules, in the order the data flows:
    lexicon       seed words, training and held-out synonyms, closed-class tags
    parsing       tokenise (NLTK), tag (NLTK perceptron, trained here), phrase tree (RegexpParser + attachment)
    similarity    WordSimilarity interface and the GloVe 6B 50d implementation
    groundings    grounding values gamma, the Scene (E as arrays, geometry), candidates
    features      f(gamma, lambda, children, E): word x token, seed similarities, pairwise geometry
    factor_model  log-linear factors p(phi | ...), one logistic regression per node kind
    inference     exact max-product dynamic programming over the tree, max-marginals
    latent        p(H | gamma_1, E): Gaussian mixtures by EM, mapped to CostParameters
    corpus        the synthetic training corpus and the correspondence flipping
    training      training and evaluation
    model_io      model files (arrays + JSON, never pickles)
    dgg           Grounder and GroundingResult
    commands      ground_texts / train_model for the CLI
"""

from dgg_drake.grounding.dgg import ClauseResult, Grounder, GroundingResult

__all__ = ["ClauseResult", "Grounder", "GroundingResult"]
