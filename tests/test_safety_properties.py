"""Property-based tests (Hypothesis): random mutations of every shipped scenario file give a clean
ScenarioError of one line, or a scenario that validates; a few of the survivors run from the CLI."""

import string

import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis_budget import examples

from dgg_drake import cli, paths
from dgg_drake.scenario import LoadScenario, Scenario, ScenarioError

SCENARIO_TEXTS = {p.name: p.read_text() for p in sorted(paths.SCENARIOS_DIR.glob("*.yaml"))}
MAX_MESSAGE = 400  # an error is one line, and a bad value is quoted to 80 characters
PROFILE = settings(
    max_examples=examples(200),
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)

YAML_CHARACTERS = string.ascii_letters + string.digits + " \t\n[]{}:,-#&*!|>'\"%@`.~+_=\\\x00\u2028é"

junk = st.recursive(
    st.none()
    | st.booleans()
    | st.integers()
    | st.integers(min_value=10**300, max_value=10**400)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(YAML_CHARACTERS, max_size=200),
    lambda children: (
        st.lists(children, max_size=4)
        | st.dictionaries(st.text(string.ascii_lowercase, max_size=8), children, max_size=4)
    ),
    max_leaves=8,
)


def _paths(tree, prefix=()):
    yield prefix
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from _paths(value, prefix + (key,))
    elif isinstance(tree, list):
        for i, value in enumerate(tree):
            yield from _paths(value, prefix + (i,))


@st.composite
def tree_mutation(draw):
    """A scenario file with one value replaced by junk, one key deleted, or one key renamed."""
    name = draw(st.sampled_from(sorted(SCENARIO_TEXTS)))
    tree = yaml.safe_load(SCENARIO_TEXTS[name])
    path = draw(st.sampled_from([p for p in _paths(tree) if p]))
    parent = tree
    for key in path[:-1]:
        parent = parent[key]
    action = draw(st.sampled_from(["replace", "delete", "rename"]))
    if action == "replace":
        parent[path[-1]] = draw(junk)
    elif action == "delete":
        del parent[path[-1]]
    elif isinstance(parent, dict):
        parent[draw(st.text(string.ascii_lowercase + "_", min_size=1, max_size=12))] = parent.pop(path[-1])
    return yaml.safe_dump(tree, allow_unicode=True)


@st.composite
def text_mutation(draw):
    """A scenario file with a few characters replaced or inserted, a line deleted or repeated, or
    the text cut short."""
    text = SCENARIO_TEXTS[draw(st.sampled_from(sorted(SCENARIO_TEXTS)))]
    for _ in range(draw(st.integers(1, 3))):
        action = draw(st.sampled_from(["replace", "insert", "delete_line", "repeat_line", "cut"]))
        position = draw(st.integers(0, max(len(text) - 1, 0)))
        if action == "replace":
            text = text[:position] + draw(st.text(YAML_CHARACTERS, min_size=1, max_size=3)) + text[position + 1 :]
        elif action == "insert":
            text = text[:position] + draw(st.text(YAML_CHARACTERS, max_size=20)) + text[position:]
        elif action == "cut":
            text = text[:position]
        else:
            lines = text.splitlines(keepends=True)
            if lines:
                i = draw(st.integers(0, len(lines) - 1))
                lines[i : i + 1] = [] if action == "delete_line" else [lines[i], lines[i]]
                text = "".join(lines)
    return text


def _load_cleanly(text: str):
    """The property: a validated Scenario, or one short line of ScenarioError."""
    try:
        scenario = LoadScenario(data=text)
    except ScenarioError as error:
        message = str(error)
        assert "\n" not in message and 0 < len(message) <= MAX_MESSAGE, message
        event("ScenarioError")
        return None
    assert isinstance(scenario, Scenario)
    assert all(0 <= e.time < scenario.duration for e in scenario.language)
    event("valid scenario")
    return scenario


@PROFILE
@given(tree_mutation())
def test_random_values_in_every_scenario_file_give_a_clean_error_or_a_valid_scenario(text):
    _load_cleanly(text)


@PROFILE
@given(text_mutation())
def test_random_edits_of_every_scenario_file_give_a_clean_error_or_a_valid_scenario(text):
    _load_cleanly(text)


@settings(
    max_examples=examples(3),
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(tree_mutation().filter(lambda text: _load_cleanly(text) is not None))
def test_a_mutated_scenario_that_loads_runs_or_fails_in_one_line(tmp_path, capsys, text):
    path = tmp_path / "mutated.yaml"
    path.write_text(text, encoding="utf-8")
    status = cli.main(["simulate", str(path), "--duration", "0.05", "--report", str(tmp_path / "r.json")])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 0 or (status == 2 and len(err) == 1 and err[0].startswith("dgg-drake simulate: error:")), err


@pytest.mark.parametrize("name", sorted(SCENARIO_TEXTS))
def test_each_shipped_file_is_its_own_fixed_point(name):
    # The loader's YAML round trip keeps every shipped scenario (what the mutations start from).
    from dgg_drake.scenario import scenario_to_yaml

    scenario = LoadScenario(data=SCENARIO_TEXTS[name])
    assert LoadScenario(data=scenario_to_yaml(scenario)) == scenario
