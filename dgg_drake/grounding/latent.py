"""The latent cost-parameter model p(H | gamma_1, E) of the paper (Sec. III-B, Eq. 6).

For each root grounding -- summarised by a key such as "place/on", "place/neg/there",
"move/direction/little", "pick_up/slow" (`latent_key`) -- a Gaussian mixture is fitted by EM
(scikit-learn's GaussianMixture) to the training samples' cost parameters, expressed *relative to
the grounded objects* so that one mixture serves every scene: weights, the repulsion constant,
heights above the landmark or object, offsets from the landmark, the displacement of a "move",
speed magnitudes (`RELATIVE_FIELDS`). At inference the most probable component's mean is taken
(its weight times its density at its own mean, i.e. the mode of the mixture among the means) and
mapped to the absolute, typed `CostParameters` of dgg_drake.costs with the scene's poses
(`to_cost_parameters`).

The training values come from the corpus generator's hand-written rules (`sample_relative`), as
the paper's do ("The cost function weights and other necessary cost function parameters are
manually set in the data generation program"); the rules give two or three modes per key (for
example collision/smoothness weights 3/1 or 1/3, as in the paper's Table III).
"""

from __future__ import annotations

import numpy as np
from sklearn.mixture import GaussianMixture

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.grounding.not_fitted import ModelNotFittedError

RELATIVE_FIELDS = (
    "collision_weight",
    "smoothness_weight",
    "position_weight",
    "upvector_weight",
    "speed_weight",
    "repulsion_weight",
    "repulsion_constant",  # [1/m]
    "max_speed",  # [m/s]
    "height",  # [m] target height above the object's centre (pick) or the landmark's top (place)
    "offset",  # [m] target distance from the landmark (beside it) or displacement of a move
    "repulsion_height",  # [m] repulsion source above the avoided object's top
)
NUM_RELATIVE = len(RELATIVE_FIELDS)
_F = {name: i for i, name in enumerate(RELATIVE_FIELDS)}

BESIDE_RELATIONS = frozenset({"left_of", "right_of", "in_front_of", "behind", "near", "next_to", "away_from"})


def latent_key(clause) -> str:
    """The root-grounding key of a clause (anything with the ClauseTruth attributes)."""
    parts = [clause.command]
    if clause.negated:
        parts.append("neg")
    relation = clause.relation
    if clause.command in ("place", "move") and relation:
        if relation in ("on", "in", "above", "between"):
            parts.append("on")  # "between" the two: on the table at their middle
        elif relation in BESIDE_RELATIONS:
            parts.append("beside")
        elif relation == "there":
            parts.append("there")
        elif relation in ("toward", "away_from", "at"):
            parts.append(relation)
    if clause.command == "move" and clause.direction:
        parts.append("direction")
    if clause.amount:
        parts.append(clause.amount)
    if clause.speed:
        parts.append(clause.speed)
    if clause.orientation:
        parts.append(clause.orientation)
    return "/".join(parts)


def sample_relative(clause, rng: np.random.Generator) -> np.ndarray:
    """One hand-set training value of the relative H for a clause (the data generator's rule)."""
    h = np.zeros(NUM_RELATIVE)
    mode = rng.random() < 0.5
    h[_F["collision_weight"]] = 3.0 if mode else 1.0
    h[_F["smoothness_weight"]] = 1.0 if mode else 3.0
    h[_F["repulsion_constant"]] = 10.0
    h[_F["max_speed"]] = 0.25
    command = clause.command
    if command == "pick_up":
        h[_F["position_weight"]] = 10.0
        h[_F["upvector_weight"]] = 30.0
        h[_F["height"]] = rng.normal(0.0, 0.003)
    elif (
        command in ("place", "move")
        and clause.relation not in (None, "toward", "away_from", "at")
        or (command == "move" and clause.relation == "at")
    ):
        h[_F["position_weight"]] = 10.0
        h[_F["upvector_weight"]] = 100.0 if command == "place" else 30.0
        h[_F["height"]] = 0.02 + rng.normal(0.0, 0.003)
        if clause.relation in BESIDE_RELATIONS:
            base = {"little": 0.07, "lot": 0.35}.get(clause.amount, 0.15)
            h[_F["offset"]] = clause.distance_m if clause.distance_m else base + rng.normal(0.0, 0.01)
            h[_F["height"]] = 0.0
    elif command == "move":
        h[_F["position_weight"]] = 10.0
        base = {"little": 0.05, "lot": 0.3}.get(clause.amount, 0.15)
        h[_F["offset"]] = clause.distance_m if clause.distance_m else base + rng.normal(0.0, 0.01)
    elif command == "stop":
        h[_F["position_weight"]] = 10.0
        h[_F["smoothness_weight"]] = 3.0
        h[_F["max_speed"]] = 0.05
    elif command == "keep":
        h[_F["upvector_weight"]] = 100.0
    elif command == "release":
        h[_F["position_weight"]] = 10.0
    if clause.negated:
        # "don't put it there" / "don't pick up that one": repel the end effector from it.
        h[_F["repulsion_weight"]] = 3.0
        h[_F["repulsion_height"]] = 0.05 + rng.normal(0.0, 0.005)
    if clause.speed == "slow":
        h[_F["speed_weight"]] = 5.0
        h[_F["max_speed"]] = 0.08 + rng.normal(0.0, 0.005)
    elif clause.speed == "fast":
        h[_F["max_speed"]] = 0.4 + rng.normal(0.0, 0.01)
    if clause.orientation:
        h[_F["upvector_weight"]] = 100.0
    return h


class LatentParameterModel:
    """Gaussian mixtures of the relative H, one per root-grounding key (scikit-learn conventions).

    Args:
        max_components: Largest number of mixture components per key (fewer if there are few samples).
        random_state: Seed for EM's initialisation.
    """

    def __init__(self, max_components: int = 3, random_state: int = 0):
        self.max_components = max_components
        self.random_state = random_state

    def fit(self, keys: list[str], values: np.ndarray) -> LatentParameterModel:
        """Fits one mixture per key to the rows of `values` ((n, NUM_RELATIVE)) with that key."""
        values = np.asarray(values, dtype=float)
        if values.ndim != 2 or values.shape[1] != NUM_RELATIVE or len(keys) != len(values):
            raise ValueError(
                f"values must be (n, {NUM_RELATIVE}) with one key per row; got {values.shape}, {len(keys)} keys"
            )
        if self.max_components < 1:
            raise ValueError(f"max_components must be >= 1, got {self.max_components}")
        keys = np.asarray(keys)
        self.keys_ = sorted(set(keys.tolist()))
        self.weights_, self.means_, self.variances_ = {}, {}, {}
        for key in self.keys_:
            rows = values[keys == key]
            components = int(min(self.max_components, max(1, len(rows) // 5)))
            if len(rows) < 2:
                self.weights_[key] = np.ones(1)
                self.means_[key] = rows[:1].copy()
                self.variances_[key] = np.full((1, NUM_RELATIVE), 1e-6)
                continue
            gmm = GaussianMixture(
                n_components=components,
                covariance_type="diag",
                reg_covar=1e-6,
                random_state=self.random_state,
                max_iter=200,
            )
            gmm.fit(rows)
            self.weights_[key] = gmm.weights_.copy()
            self.means_[key] = gmm.means_.copy()
            self.variances_[key] = gmm.covariances_.copy()
        return self

    def _check_fitted(self):
        if not hasattr(self, "keys_"):
            raise ModelNotFittedError("LatentParameterModel is not fitted; call fit() or load a model")

    def most_probable(self, key: str) -> np.ndarray | None:
        """The mean of the most probable component for `key` ((NUM_RELATIVE,)), None if unknown."""
        self._check_fitted()
        if key not in self.weights_:
            return None
        w, var = self.weights_[key], self.variances_[key]
        # Height of each weighted component at its own mean: w / sqrt(prod(2 pi var)).
        log_peak = np.log(w) - 0.5 * np.sum(np.log(2 * np.pi * var), axis=1)
        return self.means_[key][int(np.argmax(log_peak))].copy()

    def nearest_key(self, key: str) -> str | None:
        """The known key sharing the longest prefix with `key` (for combinations never trained)."""
        self._check_fitted()
        if key in self.weights_:
            return key
        parts = key.split("/")
        for n in range(len(parts) - 1, 0, -1):
            prefix = "/".join(parts[:n])
            matches = [k for k in self.keys_ if k == prefix or k.startswith(prefix + "/")]
            if matches:
                return min(matches, key=len)
        return None

    def to_arrays(self) -> dict[str, np.ndarray]:
        self._check_fitted()
        out = {}
        for i, key in enumerate(self.keys_):
            out[f"latent_{i}_weights"] = self.weights_[key]
            out[f"latent_{i}_means"] = self.means_[key]
            out[f"latent_{i}_variances"] = self.variances_[key]
        return out

    @staticmethod
    def from_arrays(keys: list[str], arrays, max_components: int, random_state: int) -> LatentParameterModel:
        model = LatentParameterModel(max_components=max_components, random_state=random_state)
        model.keys_ = list(keys)
        model.weights_, model.means_, model.variances_ = {}, {}, {}
        for i, key in enumerate(keys):
            w = np.asarray(arrays[f"latent_{i}_weights"], dtype=float)
            m = np.asarray(arrays[f"latent_{i}_means"], dtype=float)
            v = np.asarray(arrays[f"latent_{i}_variances"], dtype=float)
            if w.ndim != 1 or m.shape != (len(w), NUM_RELATIVE) or v.shape != m.shape:
                raise ValueError(
                    f"latent model arrays for key {key!r} have inconsistent shapes {w.shape} {m.shape} {v.shape}"
                )
            model.weights_[key], model.means_[key], model.variances_[key] = w, m, v
        return model


# ------------------------------------------------------------------------------------ mapping
_RELATION_DIRECTIONS = {
    "left_of": (0.0, 1.0),
    "right_of": (0.0, -1.0),
    "in_front_of": (-1.0, 0.0),
    "behind": (1.0, 0.0),
}


def to_cost_parameters(relative: np.ndarray, clause: dict, scene, avoid: list[str] = ()) -> CostParameters:
    """Absolute cost parameters H from the relative ones and the clause's groundings.

    Args:
        relative: (NUM_RELATIVE,) in RELATIVE_FIELDS order.
        clause: The clause's result fields: command, object, reference, relation, direction
            (with "direction_vector_W"), distance_m.
        scene: The scene.Scene (positions in W).
        avoid: Names of objects to put repulsion sources on.
    Returns:
        CostParameters with target_position, repulsion sources, up-vector and speed set.
    """
    r = {name: float(relative[i]) for i, name in enumerate(RELATIVE_FIELDS)}
    if clause.get("distance_m"):
        # A said distance is exact; the mixture only supplies the default offsets.
        r["offset"] = float(clause["distance_m"])
    names = scene.names

    def position(name):
        if name in names:
            return scene.positions[names.index(name)].copy()
        if name == "speaker":
            return scene.p_WS.copy()
        if name == "robot":
            return scene.p_WB.copy()
        if "," in name:
            # A set of landmarks ("between the plate and the bowl"): their middle.
            points = [position(member) for member in name.split(",")]
            return np.mean(points, axis=0) if all(p is not None for p in points) else None
        return None

    def top(name):
        if name in names:
            i = names.index(name)
            return scene.positions[i, 2] + 0.5 * scene.sizes[i, 2]
        return None

    target = scene.p_WG.copy()
    command, relation = clause.get("command"), clause.get("relation")
    obj, reference = clause.get("object"), clause.get("reference")
    held_half_height = 0.0
    if obj in names:
        held_half_height = 0.5 * scene.sizes[names.index(obj), 2]
    if command == "pick_up" and obj in names:
        target = position(obj) + np.array([0, 0, r["height"]])
    elif (
        command in ("place", "move", "release")
        and reference is not None
        and relation not in (None, "there", "toward", "away_from")
    ):
        p_ref = position(reference)
        if p_ref is not None:
            target = p_ref.copy()
            if relation in _RELATION_DIRECTIONS:
                origin, R = scene.frame_of(clause.get("relation_perspective") or "robot")
                dx, dy = _RELATION_DIRECTIONS[relation]
                target[:2] += r["offset"] * (R @ np.array([dx, dy]))
                target[2] = (top("table") if "table" in names else p_ref[2]) + held_half_height + 0.02
            elif relation == "between":
                target[2] = (top("table") if "table" in names else p_ref[2]) + held_half_height + 0.02
            elif relation in ("near", "next_to", "away_from"):
                away = p_ref[:2] - scene.p_WB[:2]
                away = np.array([-away[1], away[0]])
                away /= np.linalg.norm(away) + 1e-9
                target[:2] += r["offset"] * away
                target[2] = (top("table") if "table" in names else p_ref[2]) + held_half_height + 0.02
            else:
                ref_top = top(reference)
                target[2] = (ref_top if ref_top is not None else p_ref[2]) + held_half_height + r["height"]
    elif command == "move" and relation in ("toward", "away_from") and reference is not None:
        p_ref = position(reference)
        if p_ref is not None:
            d = p_ref - scene.p_WG
            d[2] = 0.0
            d /= np.linalg.norm(d) + 1e-9
            sign = 1.0 if relation == "toward" else -1.0
            # A said distance is exact ("5 cm towards me"); a default one at least 15 cm.
            offset = r["offset"] if clause.get("distance_m") else max(r["offset"], 0.15)
            target = scene.p_WG + sign * offset * d
    elif command == "move" and clause.get("direction_vector_W") is not None:
        target = scene.p_WG + r["offset"] * np.asarray(clause["direction_vector_W"], dtype=float)
    sources = []
    for name in avoid:
        p = position(name)
        if p is not None and name in names:
            p[2] = top(name) + r["repulsion_height"]
            sources.append(p)
    upvector_weight = r["upvector_weight"]
    target_up = np.array([0.0, 0.0, 1.0])
    if clause.get("orientation") == "sideways":
        target_up = np.array([1.0, 0.0, 0.0])
    elif clause.get("orientation") == "upside_down":
        target_up = np.array([0.0, 0.0, -1.0])
    return CostParameters(
        collision_weight=max(r["collision_weight"], 0.0),
        smoothness_weight=max(r["smoothness_weight"], 0.0),
        position_weight=max(r["position_weight"], 0.0),
        target_position=target,
        upvector_weight=max(upvector_weight, 0.0),
        target_upvector=target_up,
        speed_weight=max(r["speed_weight"], 0.0),
        max_speed=max(r["max_speed"], 0.01),
        repulsion_weight=max(r["repulsion_weight"], 0.0) if sources else 0.0,
        repulsion_constant=max(r["repulsion_constant"], 0.1),
        repulsion_sources=np.array(sources).reshape(-1, 3),
    )
