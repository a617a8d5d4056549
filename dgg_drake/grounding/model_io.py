"""Saving and loading a trained grounding model as plain arrays and JSON (never a pickle).

A model directory holds three files:

    model.json    format version, vocabularies, estimator parameters, latent keys, training summary
    model.npz     the factor coefficients and the Gaussian-mixture parameters (float arrays only)
    tagger.json   the perceptron tagger's weights

`np.load(..., allow_pickle=False)` and `json.load` cannot run code, so a model file from anywhere
is safe to load. A missing, damaged or mismatched file raises ValueError saying which and why.
"""

from __future__ import annotations

import json
import math
import zipfile
import zlib
from pathlib import Path

import numpy as np

from dgg_drake.output_files import OutputError, check_output_dir, replace_directory

FORMAT_VERSION = 1
MODEL_JSON, MODEL_NPZ, TAGGER_JSON = "model.json", "model.npz", "tagger.json"
MODEL_FILES = (MODEL_JSON, MODEL_NPZ, TAGGER_JSON)
CALIBRATION_JSON = "calibration.json"
"""The optional confidence calibration (calibration.py), fitted to one model: a retrain drops it."""


def write_model_files(model_dir: str | Path, metadata: dict, arrays: dict[str, np.ndarray], tagger: dict) -> None:
    """Writes the three files into `model_dir`, replacing an existing model directory whole.

    The files are written into a temporary folder beside `model_dir` that is then renamed into place
    (output_files.replace_directory), so a failure (a full disk) leaves an existing model as it was.
    An existing `model_dir` that holds anything but model files is refused (it is not ours to delete).
    """
    model_dir = Path(model_dir)
    check_model_output_dir(model_dir)
    for name, value in arrays.items():
        value = np.asarray(value)
        if value.dtype == object:
            raise ValueError(f"model array {name!r} has dtype object; only numeric arrays can be saved")
    metadata = {"format_version": FORMAT_VERSION, **metadata}

    def fill(folder: Path) -> None:
        (folder / MODEL_JSON).write_text(json.dumps(metadata, indent=1, sort_keys=True))
        # float64, so a saved and loaded model gives bit-identical scores (the file is ~0.1 MB compressed).
        np.savez_compressed(folder / MODEL_NPZ, **{k: np.asarray(v, dtype=np.float64) for k, v in arrays.items()})
        (folder / TAGGER_JSON).write_text(json.dumps(tagger, separators=(",", ":"), sort_keys=True))

    if not model_dir.parent.exists():
        model_dir.parent.mkdir(parents=True)
    replace_directory(model_dir, fill)


def check_model_output_dir(model_dir: str | Path, flag: str = "model directory") -> Path:
    """Checks that a model can be written to `model_dir` (output_files.check_output_dir) and that
    an existing `model_dir` is empty or a model directory; OutputError otherwise."""
    model_dir = Path(model_dir)
    if model_dir.is_dir():
        foreign = sorted(p.name for p in model_dir.iterdir() if p.name not in (*MODEL_FILES, CALIBRATION_JSON))
        if foreign:
            raise OutputError(
                f"{flag} {model_dir}: exists and holds other files than a model ({', '.join(foreign[:3])}); "
                f"it would be replaced whole, so give a new or a model directory"
            )
    if model_dir.parent.exists() or model_dir.is_dir():
        check_output_dir(model_dir, flag)
    return model_dir


def read_model_files(model_dir: str | Path) -> tuple[dict, dict[str, np.ndarray], dict]:
    """(metadata, arrays, tagger data) of a model directory; ValueError if anything is wrong."""
    model_dir = Path(model_dir)
    if not model_dir.is_dir():
        raise ValueError(
            f"grounding model directory {model_dir} does not exist; train one with "
            f"`dgg-drake train --samples N --seed 0 --out {model_dir}`"
        )
    paths = {name: model_dir / name for name in (MODEL_JSON, MODEL_NPZ, TAGGER_JSON)}
    for path in paths.values():
        if not path.is_file():
            raise ValueError(
                f"grounding model file {path} is missing (a model directory holds {MODEL_JSON}, "
                f"{MODEL_NPZ} and {TAGGER_JSON})"
            )
    metadata = _read_json(paths[MODEL_JSON])
    if not isinstance(metadata, dict):
        raise ValueError(f"{paths[MODEL_JSON]} must hold a JSON object")
    version = metadata.get("format_version")
    if version != FORMAT_VERSION:
        raise ValueError(
            f"{paths[MODEL_JSON]} has format_version {version!r}; this code reads version "
            f"{FORMAT_VERSION}. Retrain the model with `dgg-drake train`."
        )
    try:
        with np.load(paths[MODEL_NPZ], allow_pickle=False) as data:
            arrays = {k: np.asarray(data[k], dtype=float) for k in data.files}
    except (OSError, ValueError, zipfile.BadZipFile, zlib.error, EOFError, KeyError) as error:
        raise ValueError(f"{paths[MODEL_NPZ]} is damaged or not a model array file: {error}") from error
    tagger = _read_json(paths[TAGGER_JSON])
    problems = [f"{paths[MODEL_JSON]}: {p}" for p in metadata_problems(metadata, arrays)]
    problems += [f"{paths[MODEL_NPZ]}: {p}" for p in array_problems(arrays)]
    problems += [f"{paths[TAGGER_JSON]}: {p}" for p in tagger_problems(tagger)]
    if problems:
        raise ModelFileError(problems)
    return metadata, arrays, tagger


class ModelFileError(ValueError):
    """A model directory whose files break the schema: one line per problem, each naming the file."""

    def __init__(self, problems: list[str]):
        self.problems = list(problems)
        more = f" (and {len(problems) - 1} more problems)" if len(problems) > 1 else ""
        super().__init__("\n".join([self.problems[0] + more] + self.problems[1:]))


METADATA_KEYS = ("format_version", "words", "tokens", "factor_params", "latent_keys", "latent_params", "summary")


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value) -> bool:
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:  # an integer of hundreds of digits
        return False


def _strings(value) -> bool:
    return isinstance(value, list) and all(isinstance(v, str) for v in value)


def metadata_problems(metadata: dict, arrays: dict[str, np.ndarray]) -> list[str]:
    """What is wrong with model.json (given the arrays it must agree with); [] when nothing is."""
    problems = [f"unknown entry {key!r:.80}" for key in metadata if key not in METADATA_KEYS]
    problems += [f"lacks the entry {key!r}" for key in METADATA_KEYS if key not in metadata]
    if problems:
        return problems
    words, tokens = metadata["words"], metadata["tokens"]
    if not _strings(words) or not words or len(set(words)) != len(words):
        problems.append("'words' must be a non-empty list of distinct strings")
    if not isinstance(tokens, dict) or not all(_strings(v) for v in tokens.values()):
        problems.append("'tokens' must map each node kind to a list of strings")
    elif _strings(words):
        for kind, names in tokens.items():
            table = arrays.get(f"factor_{kind}_word_token")
            if table is None:
                problems.append(f"'tokens' has the node kind {kind!r:.80} but {MODEL_NPZ} has no factor for it")
            elif table.shape != (len(words), len(names)):
                problems.append(
                    f"factor {kind!r}: {MODEL_NPZ} holds a {table.shape} word x token table, the "
                    f"vocabulary needs ({len(words)}, {len(names)}) ('words' x 'tokens')"
                )
        for name in arrays:
            if name.startswith("factor_") and name.endswith("_word_token") and name[7:-11] not in tokens:
                problems.append(f"'tokens' lacks the node kind {name[7:-11]!r} of {MODEL_NPZ}")
    factor_params = metadata["factor_params"]
    if not isinstance(factor_params, dict) or set(factor_params) != {"C", "max_iter", "random_state"}:
        problems.append("'factor_params' must be an object with C, max_iter and random_state")
    else:
        if not _is_number(factor_params["C"]) or not factor_params["C"] > 0:
            problems.append(f"'factor_params.C' must be a finite number > 0, got {factor_params['C']!r:.80}")
        if not _is_int(factor_params["max_iter"]) or factor_params["max_iter"] < 1:
            problems.append(f"'factor_params.max_iter' must be an integer >= 1, got {factor_params['max_iter']!r:.80}")
        if factor_params["random_state"] is not None and not _is_int(factor_params["random_state"]):
            problems.append("'factor_params.random_state' must be an integer or null")
    keys = metadata["latent_keys"]
    if not _strings(keys) or len(set(keys)) != len(keys):
        problems.append("'latent_keys' must be a list of distinct strings")
    else:
        groups = {
            int(name.split("_")[1]) for name in arrays if name.startswith("latent_") and name.split("_")[1].isdigit()
        }
        if groups != set(range(len(keys))):
            problems.append(
                f"'latent_keys' names {len(keys)} mixtures but {MODEL_NPZ} holds {len(groups)}: "
                f"a shortened or lengthened list would pair mixtures with the wrong keys"
            )
    latent_params = metadata["latent_params"]
    if not isinstance(latent_params, dict) or set(latent_params) != {"max_components", "random_state"}:
        problems.append("'latent_params' must be an object with max_components and random_state")
    else:
        if not _is_int(latent_params["max_components"]) or latent_params["max_components"] < 1:
            problems.append("'latent_params.max_components' must be an integer >= 1")
        if not _is_int(latent_params["random_state"]):
            problems.append("'latent_params.random_state' must be an integer")
    if not isinstance(metadata["summary"], dict):
        problems.append("'summary' must be an object")
    return problems


def array_problems(arrays: dict[str, np.ndarray]) -> list[str]:
    """What is wrong with model.npz's arrays: non-finite values, bad mixtures; [] when nothing is."""
    problems = [f"array {name!r:.80} has non-finite values" for name, a in arrays.items() if not np.all(np.isfinite(a))]
    from dgg_drake.grounding.features import NODE_KINDS, dense_size  # noqa: PLC0415 -- features imports much

    for kind in NODE_KINDS:
        dense, intercept = arrays.get(f"factor_{kind}_dense"), arrays.get(f"factor_{kind}_intercept")
        if dense is None or intercept is None or f"factor_{kind}_word_token" not in arrays:
            problems.append(f"lacks an array of the factor {kind!r} (its word_token, dense or intercept)")
            continue
        if dense.shape != (dense_size(kind),):
            problems.append(
                f"array 'factor_{kind}_dense' has shape {dense.shape}, the features need ({dense_size(kind)},)"
            )
        if intercept.shape != (1,):
            problems.append(f"array 'factor_{kind}_intercept' must hold one number, has shape {intercept.shape}")
    groups = sorted(
        {int(name.split("_")[1]) for name in arrays if name.startswith("latent_") and name.split("_")[1].isdigit()}
    )
    for index in groups:
        w, m, v = (arrays.get(f"latent_{index}_{part}") for part in ("weights", "means", "variances"))
        label = f"mixture latent_{index}"
        if w is None or m is None or v is None:
            problems.append(f"{label} lacks its weights, means or variances")
        elif w.ndim != 1 or len(w) == 0 or m.ndim != 2 or m.shape[0] != len(w) or v.shape != m.shape:
            problems.append(f"{label}: weights {w.shape}, means {m.shape} and variances {v.shape} do not agree")
        else:
            if np.all(np.isfinite(v)) and not np.all(v > 0):
                problems.append(f"{label}: variances must be > 0, the smallest is {float(v.min()):g}")
            if np.all(np.isfinite(w)) and (np.any(w < 0) or abs(float(w.sum()) - 1.0) > 1e-6):
                problems.append(f"{label}: weights must be >= 0 and sum to 1, they sum to {float(w.sum()):g}")
    return problems


def tagger_problems(tagger) -> list[str]:
    """What is wrong with tagger.json's structure; [] when nothing is."""
    keys = {"weights", "tagdict", "classes", "known_words"}
    if not isinstance(tagger, dict) or set(tagger) != keys:
        return ["must be a JSON object with the keys classes, known_words, tagdict and weights"]
    problems = []
    if not _strings(tagger["classes"]) or not tagger["classes"]:
        problems.append("'classes' must be a non-empty list of tags")
    if not _strings(tagger["known_words"]):
        problems.append("'known_words' must be a list of strings")
    tagdict = tagger["tagdict"]
    if not isinstance(tagdict, dict) or not all(isinstance(v, str) for v in tagdict.values()):
        problems.append("'tagdict' must map words to tags")
    weights = tagger["weights"]
    if not isinstance(weights, dict) or not all(
        isinstance(row, dict) and all(_is_number(w) for w in row.values()) for row in weights.values()
    ):
        problems.append("'weights' must map each feature to {tag: finite number}")
    return problems


def _read_json(path: Path):
    try:
        return json.loads(path.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ValueError(f"{path} is damaged or not JSON: {error}") from error
    except RecursionError:
        raise ValueError(f"{path} is damaged: it nests too deeply") from None


def require(arrays: dict, name: str, path_hint: str = MODEL_NPZ) -> np.ndarray:
    """arrays[name], or ValueError naming the missing array."""
    if name not in arrays:
        raise ValueError(f"{path_hint} lacks the array {name!r}: the file does not belong to this model version")
    return arrays[name]


class _CheckedArrays(dict):
    """A dict whose missing keys raise ValueError (for FactorModel/LatentParameterModel.from_arrays)."""

    def __missing__(self, key):
        raise ValueError(f"{MODEL_NPZ} lacks the array {key!r}: the file does not belong to this model version")


def checked(arrays: dict) -> dict:
    return _CheckedArrays(arrays)
