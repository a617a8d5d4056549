"""Corpus determinism, training a tiny model, saving/loading, and damaged model files."""

import json
import shutil

import numpy as np
import pytest

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.corpus import CorpusGenerator, label_tree
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.factor_model import FactorModel
from dgg_drake.grounding.latent import LatentParameterModel
from dgg_drake.grounding.training import train_grounder

COMMANDS = [
    "put it on the book",
    "pick up the red block",
    "the green block next to the cup",
    "move left",
    "don't put it there",
    "stop",
    "grab the cup slowly",
]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    samples = CorpusGenerator(seed=3).samples(400)
    grounder, summary = train_grounder(samples, seed=3)
    directory = tmp_path_factory.mktemp("model")
    grounder.save(directory)
    return grounder, directory, summary


def test_same_seed_gives_the_same_corpus():
    a = CorpusGenerator(seed=11).samples(40)
    b = CorpusGenerator(seed=11).samples(40)
    c = CorpusGenerator(seed=12).samples(40)
    assert [s.text for s in a] == [s.text for s in b]
    assert [s.clauses for s in a] == [s.clauses for s in b]
    assert [s.text for s in a] != [s.text for s in c]


def test_held_out_words_and_forms_never_appear_in_training_data():
    held = {w for words in lexicon.HELD_OUT_WORDS.values() for p in words for w in p.split()}
    samples = CorpusGenerator(seed=5).samples(1500)
    assert not held & {t for s in samples for t in s.tokens}
    assert all("+" not in s.form for s in samples)
    test = CorpusGenerator(seed=5, held_out=True).samples(300)
    assert any(s.synonym_held_out for s in test) and any("+" in s.form for s in test)


def test_corpus_covers_the_papers_examples_and_labels_every_node(tiny):
    grounder, _, _ = tiny
    samples = CorpusGenerator(seed=9).samples(600)
    texts = " | ".join(s.text for s in samples)
    for phrase in ("one of the", "there", "but", "slowly", "upright", " cm "):
        assert phrase in texts
    for s in samples[:200]:
        parse = grounder.parser.parse_tagged(list(s.tokens), list(s.tags))
        assert label_tree(s, parse) is not None, s.text


def test_estimators_follow_the_sklearn_contract():
    model = FactorModel(C=0.5)
    assert model.C == 0.5 and not hasattr(model, "word_token_")
    with pytest.raises(RuntimeError, match="not fitted"):
        model.pair_scores("VP", "NP", np.zeros((1, 1, 1)))
    latent = LatentParameterModel(max_components=2)
    with pytest.raises(RuntimeError, match="not fitted"):
        latent.most_probable("pick_up")
    assert latent.fit(["a"] * 10, np.ones((10, 11))) is latent


def test_saved_and_loaded_model_gives_identical_outputs(tiny, kitchen):
    grounder, directory, summary = tiny
    assert summary["samples_used"] > 350
    loaded = Grounder.load(directory)
    world = kitchen()
    for text in COMMANDS:
        a, b = grounder.ground(text, world).to_dict(), loaded.ground(text, world).to_dict()
        a.pop("dgg_ms"), b.pop("dgg_ms")
        # Coefficients are stored as float32: probabilities agree to ~1e-5, groundings exactly.
        assert json.dumps(_round(a)) == json.dumps(_round(b)), text


def _round(value):
    if isinstance(value, float):
        return round(value, 3)
    if isinstance(value, dict):
        return {k: _round(v) for k, v in value.items() if k != "dgg_ms"}
    if isinstance(value, list):
        return [_round(v) for v in value]
    return value


def test_damaged_or_mismatched_files_give_clear_errors(tiny, tmp_path):
    _, directory, _ = tiny
    with pytest.raises(ValueError, match="does not exist"):
        Grounder.load(tmp_path / "nowhere")
    broken = tmp_path / "broken"
    shutil.copytree(directory, broken)
    (broken / "model.npz").write_bytes(b"not a zip file at all")
    with pytest.raises(ValueError, match="model.npz is damaged"):
        Grounder.load(broken)
    shutil.copy(directory / "model.npz", broken / "model.npz")
    (broken / "model.json").write_text("{ not json")
    with pytest.raises(ValueError, match="model.json is damaged"):
        Grounder.load(broken)
    meta = json.loads((directory / "model.json").read_text())
    meta["words"] = meta["words"][:-3]
    (broken / "model.json").write_text(json.dumps(meta))
    with pytest.raises(ValueError, match="vocabulary needs"):
        Grounder.load(broken)
    meta["format_version"] = 999
    (broken / "model.json").write_text(json.dumps(meta))
    with pytest.raises(ValueError, match="format_version"):
        Grounder.load(broken)
    shutil.copy(directory / "model.json", broken / "model.json")
    (broken / "tagger.json").unlink()
    with pytest.raises(ValueError, match="tagger.json is missing"):
        Grounder.load(broken)


def test_model_files_cannot_hold_pickles(tiny):
    _, directory, _ = tiny
    with np.load(directory / "model.npz", allow_pickle=False) as data:
        assert all(data[k].dtype.kind == "f" for k in data.files)
