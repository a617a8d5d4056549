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
import zipfile
from pathlib import Path

import numpy as np

from dgg_drake.output_files import OutputError, check_output_dir, replace_directory

FORMAT_VERSION = 1
MODEL_JSON, MODEL_NPZ, TAGGER_JSON = "model.json", "model.npz", "tagger.json"
MODEL_FILES = (MODEL_JSON, MODEL_NPZ, TAGGER_JSON)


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
        foreign = sorted(p.name for p in model_dir.iterdir() if p.name not in MODEL_FILES)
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
        raise ValueError(f"grounding model directory {model_dir} does not exist; train one with "
                         f"`dgg-drake train --samples N --seed 0 --out {model_dir}`")
    paths = {name: model_dir / name for name in (MODEL_JSON, MODEL_NPZ, TAGGER_JSON)}
    for name, path in paths.items():
        if not path.is_file():
            raise ValueError(f"grounding model file {path} is missing (a model directory holds {MODEL_JSON}, "
                             f"{MODEL_NPZ} and {TAGGER_JSON})")
    metadata = _read_json(paths[MODEL_JSON])
    if not isinstance(metadata, dict):
        raise ValueError(f"{paths[MODEL_JSON]} must hold a JSON object")
    version = metadata.get("format_version")
    if version != FORMAT_VERSION:
        raise ValueError(f"{paths[MODEL_JSON]} has format_version {version!r}; this code reads version "
                         f"{FORMAT_VERSION}. Retrain the model with `dgg-drake train`.")
    try:
        with np.load(paths[MODEL_NPZ], allow_pickle=False) as data:
            arrays = {k: np.asarray(data[k], dtype=float) for k in data.files}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError, KeyError) as error:
        raise ValueError(f"{paths[MODEL_NPZ]} is damaged or not a model array file: {error}") from error
    tagger = _read_json(paths[TAGGER_JSON])
    return metadata, arrays, tagger


def _read_json(path: Path):
    try:
        return json.loads(path.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ValueError(f"{path} is damaged or not JSON: {error}") from error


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
