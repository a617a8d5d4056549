"""Honest confidence: calibrated probabilities, refusals of what the scene lacks, questions when
two objects fit, and a mapper that does not act on an ambiguous command."""

import json
from types import SimpleNamespace

import numpy as np
import pytest
import yaml
from pydrake.systems.analysis import Simulator
from sklearn.exceptions import NotFittedError

from dgg_drake.grounding.calibration import (
    EVIDENCE,
    ConfidenceCalibrator,
    cross_validate,
    evidence_vector,
    read_calibration,
)
from dgg_drake.grounding.commands import ground_texts
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.language_eval import calibrated_ece, expected_calibration_error
from dgg_drake.grounding.understanding import UNDERSTOOD_PROBABILITY
from dgg_drake.mapping import instructions_from_grounding
from dgg_drake.paths import SCENARIOS_DIR
from dgg_drake.systems.constraint_mapper import ConstraintMapper
from dgg_drake.systems.messages import GroundingMessage


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load(calibrated=False)


TWO_RED = [
    ("red_a", "block", "red", (0.7, 0.25)),
    ("red_b", "block", "red", (0.7, -0.25)),
    ("green", "block", "green", (0.6, 0.0)),
]


def test_a_colour_the_scene_lacks_is_refused_with_the_word(grounder, make_world):
    result = grounder.ground("pick up the purple block", make_world(TWO_RED))
    assert not result.understood and "purple" in result.reason
    result = grounder.ground("pick up the green cup", make_world(TWO_RED))
    assert not result.understood and "cup" in result.reason
    # The same sentence with a colour the scene has is understood and picks it.
    result = grounder.ground("pick up the green block", make_world(TWO_RED))
    assert result.understood and result.object == "green"


def test_two_objects_that_fit_a_definite_description_make_a_question(grounder, make_world):
    result = grounder.ground("pick up the red block", make_world(TWO_RED))
    assert result.ambiguous and {result.object, result.alternatives[0][0]} == {"red_a", "red_b"}
    # red_a is at +y, the robot's left: the speaker, facing the robot, sees it on their right.
    first = "right" if result.object == "red_a" else "left"
    second = "left" if first == "right" else "right"
    assert result.question == f"Which red block: the one on your {first} or the one on your {second}?"
    said_which = grounder.ground("pick up the red block on my left", make_world(TWO_RED))
    assert not said_which.ambiguous and said_which.object == "red_b"


@pytest.mark.parametrize("text", ["pick up a red block", "pick up one of the red blocks"])
def test_an_indefinite_description_lets_the_robot_choose(grounder, text, make_world):
    result = grounder.ground(text, make_world(TWO_RED))
    assert result.understood and not result.ambiguous and result.object in ("red_a", "red_b")


def test_the_evidence_is_reported_and_drives_the_calibrated_probability(grounder, make_world):
    world = make_world(TWO_RED)
    clear = grounder.ground("pick up the green block", world)
    assert set(clear.evidence) == set(EVIDENCE)
    calibrator = ConfidenceCalibrator()
    calibrator.coef_ = np.zeros(len(EVIDENCE) + 2)  # the two log-probabilities enter also as probabilities
    calibrator.coef_[0] = 4.0  # p(reading) of the decoding objective, as a probability
    calibrator.intercept_, calibrator.n_samples_ = -2.0, 0
    calibrated = Grounder(
        grounder.tagger,
        grounder.space,
        grounder.factors,
        grounder.latent,
        similarity=grounder.similarity,
        calibrator=calibrator,
    )
    p_outcome = np.exp(clear.evidence["log_outcome_marginal"])
    assert calibrated.ground("pick up the green block", world).probability == pytest.approx(
        1 / (1 + np.exp(-(4.0 * p_outcome - 2.0)))
    )
    # A calibrated probability below UNDERSTOOD_PROBABILITY is not acted on, and the reason says why;
    # p = 0.55 is above the old threshold of one half, and still refused.
    calibrator.intercept_ = -10.0
    low = calibrated.ground("pick up the green block", world)
    assert not low.understood and "not confident" in low.reason
    calibrator.intercept_ = np.log(0.55 / 0.45) - 4.0 * p_outcome
    doubtful = calibrated.ground("pick up the green block", world)
    assert doubtful.probability == pytest.approx(0.55) and 0.5 < doubtful.probability < UNDERSTOOD_PROBABILITY
    assert not doubtful.understood and "p = 0.55" in doubtful.reason


CUPS_EITHER_SIDE_OF_A_PLATE = [
    ("cup_a", "cup", "yellow", (0.70, 0.25)),
    ("plate", "plate", "white", (0.70, 0.15)),
    ("cup_b", "cup", "yellow", (0.70, 0.05)),
    ("block", "block", "red", (0.85, -0.2)),
]


def test_a_guess_between_objects_described_alike_is_evidence_of_a_wrong_reading(make_world):
    # Both yellow cups are next to the plate; the gripper is over cup_a, and the (NP, PP) pair factor's
    # liking for the object nearest the gripper makes the decoding objective sure of it. The words
    # fit both alike, so the reading is one guess of two: the shipped calibration (fitted on
    # hand-written commands, where such guesses were seldom what was meant) reads that column.
    shipped = Grounder.load()
    world = make_world(CUPS_EITHER_SIDE_OF_A_PLATE, gripper=(0.7, 0.25, 0.9))
    guess = shipped.ground("pick up the yellow cup next to the plate", world)
    assert guess.ambiguous and guess.evidence["ambiguous"] == 1.0 and guess.object == "cup_a"
    assert np.exp(guess.evidence["log_outcome_marginal"]) > 0.95 and guess.evidence["runner_up_ratio"] < 0.05
    as_if_unique = evidence_vector({**guess.evidence, "ambiguous": 0.0})[None, :]
    assert guess.probability < UNDERSTOOD_PROBABILITY < shipped.calibrator.predict_proba(as_if_unique)[0]
    unique = shipped.ground("pick up the red block", world)
    assert unique.evidence["ambiguous"] == 0.0 and unique.understood and unique.probability > UNDERSTOOD_PROBABILITY


def test_every_sentence_of_the_shipped_scenarios_is_acted_on_with_the_shipped_calibration():
    # The acting threshold may not refuse the paper's own commands (docs/design.md: the lowest,
    # "put the cube on the plate and move slowly when you get close to the person", is right at p ~ 0.67).
    for path in sorted(SCENARIOS_DIR.glob("*.yaml")):
        texts = [entry["text"] for entry in yaml.safe_load(path.read_text())["language"]]
        for result in ground_texts(str(path), texts):
            assert result["understood"] and not result["ambiguous"], (path.name, result["text"], result["reason"])
            assert result["probability"] >= UNDERSTOOD_PROBABILITY


def test_the_calibrator_learns_a_known_probability_and_saves_as_numbers(tmp_path):
    rng = np.random.default_rng(0)
    X = np.zeros((4000, len(EVIDENCE)))
    X[:, 0] = np.log(rng.uniform(0.01, 1.0, len(X)))  # log_outcome_marginal
    truth = np.exp(X[:, 0])  # readings are right with exactly that probability
    y = (rng.uniform(size=len(X)) < truth).astype(int)
    calibrator = ConfidenceCalibrator().fit(X, y)
    assert np.abs(calibrator.predict_proba(X) - truth).mean() < 0.05
    (tmp_path / "calibration.json").write_text(json.dumps(calibrator.to_json()))
    loaded = read_calibration(tmp_path)
    np.testing.assert_array_equal(loaded.predict_proba(X), calibrator.predict_proba(X))
    with pytest.raises(NotFittedError):
        ConfidenceCalibrator().predict_proba(X)


def test_the_cross_validated_estimate_tells_an_honest_calibration_from_an_overfitted_one():
    rng = np.random.default_rng(1)
    X = np.zeros((400, len(EVIDENCE)))
    X[:, 0] = np.log(rng.uniform(0.01, 1.0, len(X)))
    y = (rng.uniform(size=len(X)) < np.exp(X[:, 0])).astype(int)
    honest = cross_validate(X, y)
    assert abs(honest["ece"] - honest["calibrated_ece"]) < 0.04
    # p ~ U(low, 1), right with probability p: the shares a calibrated model refuses and acts on at
    # the acting threshold t are integrals of (1 - p) below t and of p above it.
    low, t = 0.01, UNDERSTOOD_PROBABILITY
    wrong_below = ((t - t**2 / 2) - (low - low**2 / 2)) / ((1 - 1 / 2) - (low - low**2 / 2))
    right_above = (1 - t**2) / (1 - low**2)
    assert honest["wrong_refused"] == pytest.approx(wrong_below, abs=0.06)
    assert honest["right_acted_on"] == pytest.approx(right_above, abs=0.06)
    # Pure noise in the other columns: fitted in sample it looks calibrated, out of fold it is not.
    X_noise = X.copy()
    X_noise[:, 3:] = rng.normal(size=(len(X), len(EVIDENCE) - 3))
    y_noise = rng.integers(0, 2, len(X))
    in_sample = expected_calibration_error(
        ConfidenceCalibrator(C=1e4).fit(X_noise, y_noise).predict_proba(X_noise), y_noise
    )
    assert cross_validate(X_noise, y_noise, C=1e4)["ece"] > in_sample


def test_a_perfectly_calibrated_model_has_a_finite_sample_ece_floor():
    p = np.random.default_rng(2).uniform(0.0, 1.0, 205)
    mean, p90 = calibrated_ece(p)
    assert 0.03 < mean < p90 < 0.12  # 205 items cannot show an ECE much below ~0.05
    assert calibrated_ece(np.full(20_000, 0.7))[0] < 0.01


@pytest.mark.parametrize(
    "damage",
    [
        {"coef": [1.0]},
        {"coef": [float("nan")] * 9},
        {"C": 0},
        {"intercept": "x"},
        {"evidence": ["a"]},
    ],
)
def test_a_damaged_calibration_file_is_one_clear_error(tmp_path, damage):
    good = {"evidence": list(EVIDENCE), "coef": [0.0] * 9, "intercept": 0.0, "C": 1.0, "n_samples": 1}
    (tmp_path / "calibration.json").write_text(json.dumps({**good, **damage}))
    with pytest.raises(ValueError, match="calibration.json"):
        read_calibration(tmp_path)


def test_the_mapper_does_not_act_on_an_ambiguous_command_and_says_why(make_world):
    world = make_world(TWO_RED)
    mapper = ConstraintMapper(world, to_instructions=instructions_from_grounding)
    simulator = Simulator(mapper)
    context = simulator.get_mutable_context()
    mapper.GetInputPort("world_state").FixValue(context, world)
    result = SimpleNamespace(
        understood=True, ambiguous=True, question="Which red block: A or B?", reason="", clauses=()
    )
    mapper.GetInputPort("grounding").FixValue(context, GroundingMessage(1, 0.0, result))
    simulator.AdvanceTo(0.05)
    report = mapper.GetOutputPort("mapping_report").Eval(context)
    assert not report.applied and report.message.startswith("ambiguous: Which red block: A or B?")
    assert mapper.GetOutputPort("cost_parameters").Eval(context).parameters is None
