"""Strict model files: a schema check of model.json, model.npz and tagger.json, one line per
problem naming the file; random damage to a copy gives a clean error or identical results."""

import json
import math
import shutil

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis_budget import examples

from dgg_drake import cli
from dgg_drake.grounding import model_io
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.paths import DEFAULT_GROUNDING_MODEL_DIR

COMMANDS = ("put it on the book", "pick up the red cup", "don't put it there", "move left slowly")


def _results(grounder: Grounder, kitchen) -> list[dict]:
    world = kitchen()
    results = [grounder.ground(COMMANDS[0], world)]
    for text in COMMANDS[1:]:
        results.append(grounder.ground(text, world, previous=results[-1]))
    return [{k: v for k, v in r.to_dict().items() if k != "dgg_ms"} for r in results]


@pytest.fixture(scope="module")
def reference(kitchen):
    return _results(Grounder.load(), kitchen)


@pytest.fixture
def model_copy(tmp_path):
    target = tmp_path / "model"
    shutil.copytree(DEFAULT_GROUNDING_MODEL_DIR, target)
    return target


def _edit_json(path, edit):
    data = json.loads(path.read_text())
    edit(data)
    path.write_text(json.dumps(data))


def _expect_problem(model_dir, fragment: str):
    with pytest.raises(model_io.ModelFileError) as error:
        Grounder.load(model_dir)
    lines = str(error.value).splitlines()
    assert any(fragment in line for line in lines), lines
    assert all(str(model_dir) in line for line in lines)  # every line names its file
    return lines


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (lambda m: m["factor_params"].update(C=math.nan), "'factor_params.C' must be a finite number > 0, got nan"),
        (lambda m: m["factor_params"].update(C=0), "'factor_params.C' must be a finite number > 0, got 0"),
        (lambda m: m["factor_params"].update(max_iter="400"), "'factor_params.max_iter' must be an integer"),
        (lambda m: m.update(latent_keys=m["latent_keys"][:-1]), "pair mixtures with the wrong keys"),
        (lambda m: m.update(words=m["words"][:-1]), "word x token table"),
        (lambda m: m.update(words=7), "'words' must be a non-empty list of distinct strings"),
        (lambda m: m.pop("tokens"), "lacks the entry 'tokens'"),
        (lambda m: m.update(extra=1), "unknown entry 'extra'"),
        (lambda m: m.update(summary=[]), "'summary' must be an object"),
    ],
)
def test_model_json_problems_are_named(model_copy, edit, fragment):
    _edit_json(model_copy / model_io.MODEL_JSON, edit)
    lines = _expect_problem(model_copy, fragment)
    assert lines[0].startswith(str(model_copy / model_io.MODEL_JSON))


def _edit_arrays(model_dir, edit):
    path = model_dir / model_io.MODEL_NPZ
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    edit(arrays)
    np.savez_compressed(path, **arrays)


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (lambda a: a["latent_0_variances"].__setitem__((0, 0), 0.0), "mixture latent_0: variances must be > 0"),
        (lambda a: a["latent_3_variances"].__setitem__((1, 2), -1.0), "mixture latent_3: variances must be > 0"),
        (lambda a: a["latent_1_weights"].__setitem__(0, 5.0), "weights must be >= 0 and sum to 1"),
        (lambda a: a["factor_VP_dense"].__setitem__(3, np.inf), "array 'factor_VP_dense' has non-finite values"),
        (lambda a: a.update(latent_2_means=a["latent_2_means"][:1]), "mixture latent_2: weights (3,), means (1, 11)"),
    ],
)
def test_model_array_problems_are_named(model_copy, edit, fragment):
    _edit_arrays(model_copy, edit)
    _expect_problem(model_copy, fragment)


def test_several_problems_are_one_line_each(model_copy):
    _edit_json(model_copy / model_io.MODEL_JSON, lambda m: m["factor_params"].update(C=-1, max_iter=0))
    _edit_json(model_copy / model_io.TAGGER_JSON, lambda t: t.update(classes=[]))
    lines = _expect_problem(model_copy, "'factor_params.C'")
    assert len(lines) == 3 and lines[0].endswith("(and 2 more problems)")
    assert lines[2] == f"{model_copy / model_io.TAGGER_JSON}: 'classes' must be a non-empty list of tags"


def test_a_damaged_model_is_one_cli_line(model_copy, capsys):
    _edit_json(model_copy / model_io.MODEL_JSON, lambda m: m["factor_params"].update(C="one"))
    status = cli.main(
        ["ground", "--scenario", "scenarios/pick_only_yellow.yaml", "--text", "pick it up", "--model", str(model_copy)]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1 and "'factor_params.C' must be a finite number > 0, got 'one'" in err[0]


# -- random damage -------------------------------------------------------------------------------------

INVALID_VALUES = (None, "x", [], {}, math.nan, math.inf, True, 10**400)


def _paths(tree, prefix=()):
    """Every (path, value) in a JSON tree."""
    yield prefix, tree
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from _paths(value, prefix + (key,))
    elif isinstance(tree, list):
        for i, value in enumerate(tree[:50]):  # the first elements stand for the rest
            yield from _paths(value, prefix + (i,))


def _set(tree, path, value):
    for key in path[:-1]:
        tree = tree[key]
    if value is _DELETE:
        del tree[path[-1]]
    else:
        tree[path[-1]] = value


_DELETE = object()


@st.composite
def json_damage(draw, file_name):
    """A damaging edit of a JSON model file: a value replaced by one of another kind (or NaN, inf,
    a 400-digit integer), a key deleted, or (model.json only) a list or object shortened."""
    data = json.loads((DEFAULT_GROUNDING_MODEL_DIR / file_name).read_text())
    paths = [p for p, _ in _paths(data) if p]
    path = draw(st.sampled_from(paths))
    value = _get(data, path)
    choices = [v for v in INVALID_VALUES if type(v) is not type(value) or isinstance(v, float)]
    if isinstance(path[-1], str):
        choices.append(_DELETE)
    if file_name == model_io.MODEL_JSON and isinstance(value, list) and value and path[0] != "summary":
        choices.append(("shorten", len(value) - 1))
    return path, draw(st.sampled_from(choices))


def _get(tree, path):
    for key in path:
        tree = tree[key]
    return tree


def _apply_json(model_dir, file_name, path, change):
    file = model_dir / file_name
    data = json.loads(file.read_text())
    if isinstance(change, tuple):
        _set(data, path, _get(data, path)[: change[1]])
    else:
        _set(data, path, change)
    file.write_text(json.dumps(data, allow_nan=True))


def _load_and_compare(model_dir, reference, kitchen):
    """A clean ValueError naming a file of `model_dir`, or a model that grounds exactly as before."""
    try:
        grounder = Grounder.load(model_dir)
    except ValueError as error:
        first = str(error).splitlines()[0]
        assert str(model_dir) in first, first
        return "error"
    assert _results(grounder, kitchen) == reference
    return "same"


FAST = settings(
    max_examples=examples(25),
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


@FAST
@given(
    st.sampled_from([model_io.MODEL_JSON, model_io.TAGGER_JSON]).flatmap(
        lambda name: st.tuples(st.just(name), json_damage(name))
    )
)
def test_random_damage_to_the_json_files_is_a_clean_error_or_changes_nothing(
    tmp_path_factory, reference, kitchen, damage
):
    name, (path, change) = damage
    model_dir = tmp_path_factory.mktemp("damaged") / "model"
    shutil.copytree(DEFAULT_GROUNDING_MODEL_DIR, model_dir)
    _apply_json(model_dir, name, path, change)
    _load_and_compare(model_dir, reference, kitchen)


@FAST
@given(st.data())
def test_random_damage_to_the_arrays_is_a_clean_error_or_changes_nothing(tmp_path_factory, reference, kitchen, data):
    model_dir = tmp_path_factory.mktemp("damaged") / "model"
    shutil.copytree(DEFAULT_GROUNDING_MODEL_DIR, model_dir)
    path = model_dir / model_io.MODEL_NPZ
    kind = data.draw(st.sampled_from(["nan", "inf", "shorten", "delete", "flip_bytes", "truncate", "zero_variance"]))
    if kind in ("flip_bytes", "truncate"):
        raw = bytearray(path.read_bytes())
        if kind == "truncate":
            raw = raw[: data.draw(st.integers(0, len(raw) - 1))]
        else:
            for offset in data.draw(st.lists(st.integers(0, len(raw) - 1), min_size=1, max_size=4)):
                raw[offset] ^= 0xFF
        path.write_bytes(bytes(raw))
    else:
        with np.load(path) as npz:
            arrays = {k: npz[k] for k in npz.files}
        name = data.draw(
            st.sampled_from(sorted(k for k in arrays if kind != "zero_variance" or k.endswith("variances")))
        )
        if kind == "delete":
            del arrays[name]
        elif kind == "shorten":
            arrays[name] = arrays[name][:-1]
        else:
            flat = arrays[name].reshape(-1).copy()
            flat[data.draw(st.integers(0, flat.size - 1))] = {"nan": np.nan, "inf": -np.inf, "zero_variance": 0.0}[kind]
            arrays[name] = flat.reshape(arrays[name].shape)
        np.savez_compressed(path, **arrays)
    _load_and_compare(model_dir, reference, kitchen)
