"""The log-linear factors p(phi_i | gamma_i, lambda_i, gamma_i1..gamma_im, E) (paper Eq. 5).

One logistic regression per node kind (NEG, VP, NP, ...), trained with scikit-learn on the rows the
correspondence flipping produces (phi = 1 for the true grounding, 0 for wrong ones). The feature
vector of a row is [word x token one-hots | unary dense | pair blocks] (features.py). Its decision
value theta^T f is the factor's log-potential: inference adds them over the tree (the paper's
Eq. 11), and sigmoid(theta^T f) is the probability that the phrase corresponds to the grounding.

Follows scikit-learn's estimator contract: `__init__` only stores its arguments, `fit` returns self,
learned attributes end in "_", and scoring an unfitted model raises. For speed, inference never
calls `predict`: the learned coefficients are split into a (words x tokens) table, summed over a
phrase's words and a candidate's tokens, plus dot products with the dense blocks.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from sklearn.linear_model import LogisticRegression

from dgg_drake.grounding.features import (
    NODE_KINDS,
    PAIR_CHILD_KINDS,
    FeatureSpace,
    NodeFeatures,
    dense_layout,
    dense_size,
)
from dgg_drake.grounding.not_fitted import ModelNotFittedError


class FactorRows:
    """Accumulates training rows for one node kind (sparse word x token part + dense part)."""

    def __init__(self, kind: str, space: FeatureSpace):
        self.kind = kind
        self.space = space
        self.sparse_size = space.sparse_size(kind)
        self.dense_size = dense_size(kind)
        self.indptr = [0]
        self.indices: list[int] = []
        self.values: list[float] = []
        self.labels: list[int] = []

    def add(self, word_ids: np.ndarray, token_ids: np.ndarray, dense: np.ndarray, label: int) -> None:
        n_tokens = self.space.num_tokens(self.kind)
        if len(word_ids) and len(token_ids):
            cols = (word_ids[:, None] * n_tokens + token_ids[None, :]).ravel()
            cols, counts = np.unique(cols, return_counts=True)
            self.indices.extend(cols.tolist())
            self.values.extend(counts.astype(float).tolist())
        nonzero = np.flatnonzero(dense)
        self.indices.extend((self.sparse_size + nonzero).tolist())
        self.values.extend(dense[nonzero].tolist())
        self.indptr.append(len(self.indices))
        self.labels.append(int(label))

    def __len__(self):
        return len(self.labels)

    def matrix(self) -> tuple[sp.csr_matrix, np.ndarray]:
        X = sp.csr_matrix(
            (np.asarray(self.values, dtype=float), np.asarray(self.indices, dtype=np.int64), np.asarray(self.indptr)),
            shape=(len(self.labels), self.sparse_size + self.dense_size),
        )
        return X, np.asarray(self.labels)


class FactorModel:
    """Per-kind logistic-regression factors.

    Args:
        C: Inverse L2 regularisation strength of each logistic regression.
        max_iter: Iterations of the solver.
        random_state: Seed (the lbfgs solver is deterministic; kept for the contract).
    """

    def __init__(self, C: float = 1.0, max_iter: int = 400, random_state: int = 0):
        self.C = C
        self.max_iter = max_iter
        self.random_state = random_state

    def fit(self, rows: dict[str, FactorRows], space: FeatureSpace) -> FactorModel:
        """Fits one logistic regression per kind that has rows of both labels."""
        if self.C <= 0:
            raise ValueError(f"C must be > 0, got {self.C}")
        if not rows:
            raise ValueError("FactorModel.fit needs training rows for at least one node kind")
        self.space_ = space
        self.word_token_, self.dense_coef_, self.intercept_, self.trained_rows_ = {}, {}, {}, {}
        for kind in NODE_KINDS:
            n_words, n_tokens = len(space.words), space.num_tokens(kind)
            table = np.zeros((n_words, n_tokens))
            dense = np.zeros(dense_size(kind))
            intercept = 0.0
            kind_rows = rows.get(kind)
            if kind_rows is not None and len(kind_rows):
                X, y = kind_rows.matrix()
                if len(set(y.tolist())) == 2:
                    classifier = LogisticRegression(C=self.C, max_iter=self.max_iter, solver="lbfgs")
                    classifier.fit(X, y)
                    coef = classifier.coef_[0]
                    table = coef[: n_words * n_tokens].reshape(n_words, n_tokens)
                    dense = coef[n_words * n_tokens :]
                    intercept = float(classifier.intercept_[0])
                self.trained_rows_[kind] = len(y)
            self.word_token_[kind] = table
            self.dense_coef_[kind] = dense
            self.intercept_[kind] = intercept
        self._split_dense()
        return self

    def _split_dense(self):
        self.unary_coef_, self.pair_coef_ = {}, {}
        for kind in NODE_KINDS:
            layout = dense_layout(kind)
            start, stop = layout["unary"]
            self.unary_coef_[kind] = self.dense_coef_[kind][start:stop]
            for child in PAIR_CHILD_KINDS.get(kind, ()):
                a, b = layout[f"pair:{child}"]
                self.pair_coef_[(kind, child)] = self.dense_coef_[kind][a:b]

    def _check_fitted(self):
        if not hasattr(self, "word_token_"):
            raise ModelNotFittedError("FactorModel is not fitted; call fit() or load a trained model")

    # -- scoring ----------------------------------------------------------------------------------
    def unary_scores(self, nf: NodeFeatures) -> np.ndarray:
        """(n_candidates,) log-potential terms of the candidates that do not involve children."""
        self._check_fitted()
        kind = nf.node.kind
        scores = nf.unary_dense @ self.unary_coef_[kind] + self.intercept_[kind]
        if len(nf.word_ids):
            table = self.word_token_[kind]
            per_token = table[nf.word_ids].sum(axis=0)  # (n_tokens,)
            lengths = [len(t) for t in nf.token_ids]
            if sum(lengths):
                # Sum per candidate of its tokens' weights, in one gather (candidate = segment).
                flat = np.concatenate(nf.token_ids)
                owner = np.repeat(np.arange(len(lengths)), lengths)
                scores = scores + np.bincount(owner, weights=per_token[flat], minlength=len(lengths))
        return scores

    def pair_scores(self, kind: str, child_kind: str, features: np.ndarray) -> np.ndarray:
        """(n_parent, n_child) log-potential terms from pair features (n_parent, n_child, d)."""
        self._check_fitted()
        return features @ self.pair_coef_[(kind, child_kind)]

    def pair_term(self, kind: str, child_kind: str, features: np.ndarray, column: int) -> np.ndarray:
        """(n_parent, n_child) the part of pair_scores that feature `column` contributes."""
        self._check_fitted()
        return features[..., column] * self.pair_coef_[(kind, child_kind)][column]

    def decision(self, kind: str, word_ids, token_ids, dense: np.ndarray) -> float:
        """theta^T f of one explicit feature vector (used by tests to cross-check the fast path)."""
        self._check_fitted()
        value = float(dense @ self.dense_coef_[kind]) + self.intercept_[kind]
        table = self.word_token_[kind]
        for w in word_ids:
            for t in token_ids:
                value += table[w, t]
        return value

    # -- arrays (model_io) ------------------------------------------------------------------------
    def to_arrays(self) -> dict[str, np.ndarray]:
        self._check_fitted()
        out = {}
        for kind in NODE_KINDS:
            out[f"factor_{kind}_word_token"] = self.word_token_[kind]
            out[f"factor_{kind}_dense"] = self.dense_coef_[kind]
            out[f"factor_{kind}_intercept"] = np.array([self.intercept_[kind]])
        return out

    @staticmethod
    def from_arrays(arrays, space: FeatureSpace, params: dict) -> FactorModel:
        model = FactorModel(**params)
        model.space_ = space
        model.word_token_, model.dense_coef_, model.intercept_, model.trained_rows_ = {}, {}, {}, {}
        for kind in NODE_KINDS:
            table = np.asarray(arrays[f"factor_{kind}_word_token"], dtype=float)
            dense = np.asarray(arrays[f"factor_{kind}_dense"], dtype=float)
            intercept = np.asarray(arrays[f"factor_{kind}_intercept"], dtype=float)
            expected = (len(space.words), space.num_tokens(kind))
            if table.shape != expected:
                raise ValueError(
                    f"factor {kind}: word x token table has shape {table.shape}, the vocabulary needs {expected}"
                )
            if dense.shape != (dense_size(kind),):
                raise ValueError(
                    f"factor {kind}: dense coefficients have shape {dense.shape}, expected ({dense_size(kind)},)"
                )
            if intercept.shape != (1,) or not np.all(np.isfinite(table)) or not np.all(np.isfinite(dense)):
                raise ValueError(f"factor {kind}: coefficients are not finite or the intercept is malformed")
            model.word_token_[kind], model.dense_coef_[kind], model.intercept_[kind] = table, dense, float(intercept[0])
        model._split_dense()
        return model
