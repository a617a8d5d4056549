"""Every example of the README's "What you can say" (docs/what_you_can_say.yaml) is grounded as the
README says, by the shipped model, through the same scorer as the evaluation set."""

import pytest

from dgg_drake import paths
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.language_eval import load_items, score_items

EXAMPLES = load_items(paths.REPO_DIR / "docs" / "what_you_can_say.yaml")


@pytest.fixture(scope="module")
def scores():
    return {s.item.id: s for s in score_items(Grounder.load(), EXAMPLES).items}


@pytest.mark.parametrize("item", EXAMPLES, ids=[item.id for item in EXAMPLES])
def test_the_readme_example_is_grounded_as_it_says(scores, item):
    score = scores[item.id]
    assert score.fully_right, (item.text, score.mismatches, score.result.to_dict())


def test_every_example_is_in_the_readme():
    readme = (paths.REPO_DIR / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## What you can say") :]
    for item in EXAMPLES:
        assert item.text in section, item.text
