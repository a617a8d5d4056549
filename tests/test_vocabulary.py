"""The one vocabulary (dgg_drake/vocabulary.py): every reader sees the same colours and categories."""

import pytest

from dgg_drake import scenario, vocabulary
from dgg_drake.grounding import corpus, frontend, lexicon
from dgg_drake.systems import scene_objects


def test_every_reader_takes_the_colours_and_categories_from_the_vocabulary():
    assert scenario.COLORS is vocabulary.COLORS and lexicon.COLORS is vocabulary.COLORS
    assert scenario.CATEGORIES is vocabulary.CATEGORIES and lexicon.CATEGORIES is vocabulary.CATEGORIES
    assert scene_objects.COLOR_RGBA is vocabulary.COLOR_RGBA and corpus.OBJECT_SIZES is vocabulary.OBJECT_SIZES
    for colour in vocabulary.COLOURS:
        assert lexicon.SEEDS[f"colour={colour.name}"] == colour.seed_words
        assert lexicon.TRAIN_WORDS[colour.name] == colour.training_words
    for category in vocabulary.CATEGORY_INFO:
        assert lexicon.SEEDS[f"category={category.name}"] == category.seed_words
        assert (category.name in lexicon.FIXED_CATEGORIES) == (not category.graspable)
        assert (category.name in lexicon.SUPPORT_CATEGORIES) == bool(category.holds)


def test_the_derived_tables_hold_the_facts_the_model_was_trained_with():
    assert lexicon.FIXED_CATEGORIES == {"table", "person"}
    assert lexicon.SUPPORT_CATEGORIES == {"table", "book", "plate", "box", "laptop", "bowl"}
    assert lexicon.COMPATIBLE_CATEGORIES == {"block": {"cube"}, "cube": {"block"}, "cup": {"mug"}, "mug": {"cup"}}
    assert vocabulary.COLOR_ALIASES == {"grey": "gray"}
    assert tuple(vocabulary.OBJECT_SIZES) == vocabulary.CATEGORIES[:-2]  # the table and the person are sized apart


def test_a_scenario_accepts_every_vocabulary_colour_and_alias():
    for name in (*vocabulary.COLORS, *vocabulary.COLOR_ALIASES):
        loaded = scenario.LoadScenario(
            data=f"objects:\n  - {{name: a, category: block, color: {name}, "
            "size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0, 0.025]}}\n"
        )
        assert loaded.objects[-1].color == vocabulary.COLOR_ALIASES.get(name, name)
    with pytest.raises(scenario.ScenarioError, match=r"objects\[0\]\.color"):
        scenario.LoadScenario(data="objects:\n  - {name: a, category: block, color: teal}\n")


def test_the_front_end_knows_every_vocabulary_word():
    words = frontend._project_words()
    for colour in vocabulary.COLOURS:
        assert set(colour.seed_words) <= words
    for category in vocabulary.CATEGORY_INFO:
        assert category.name in words and frontend.plural(category.name) in words
