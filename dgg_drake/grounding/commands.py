"""The two commands the CLI wires up: `dgg-drake ground` and `dgg-drake train` (pure functions).

    ground_texts(scenario_path, texts, holding, model_dir) -> list of JSON-ready dicts
    train_model(samples, seed, out_dir, progress) -> summary dict

`train_model` is exactly what `dgg-drake train --samples N --seed S --out DIR` does; the shipped
default model was made with DEFAULT_TRAINING_COMMAND.
"""

from __future__ import annotations

import time
from pathlib import Path

from dgg_drake.grounding.corpus import CorpusGenerator
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.training import evaluate, train_grounder

DEFAULT_SAMPLES = 30000
DEFAULT_TRAINING_COMMAND = "dgg-drake train --samples 30000 --seed 0 --out dgg_drake/grounding/default_model"
TEST_SEED_OFFSET = 1_000_003
"""The held-out test set is generated with seed + this offset (new scenes, held-out words and forms)."""
TEST_SAMPLES = 1000


def scenario_world(scenario_path: str):
    """The initial World of a scenario file, the gripper where the initial joint positions put it
    (forward kinematics), so that gripper-relative cues mean what they mean in a simulation."""
    from dgg_drake.fetch import initial_gripper_pose  # noqa: PLC0415 -- Drake's plant only needed here
    from dgg_drake.scenario import LoadScenario  # noqa: PLC0415 -- the scenario layer is only needed here
    from dgg_drake.world import World  # noqa: PLC0415

    scenario = LoadScenario(filename=scenario_path)
    return World.from_scenario(scenario, X_WG=initial_gripper_pose(scenario.robot))


def ground_conversation(grounder: Grounder, world, texts: list[str], holding: str | None = None) -> list:
    """The GroundingResult of each line of one conversation, grounded in order in `world`.

    Each line gets the previous result as context ("that one", "there"), and the object a line
    picked or moved is the held object ("it") of the lines after it.
    """
    results = []
    previous = None
    for text in texts:
        result = grounder.ground(text, world, holding=holding, previous=previous)
        results.append(result)
        previous = result
        acted = [c for c in result.clauses if c.understood and not c.negated and c.object is not None
                 and c.command in ("pick_up", "place", "move", "keep")]
        if acted:
            holding = acted[-1].object
    return results


def ground_texts(scenario_path: str, texts: list[str], holding: str | None = None, model_dir: str | None = None) -> list[dict]:
    """One JSON-ready GroundingResult dict per command, grounded as one conversation
    (`ground_conversation`) in the scenario's initial world (`scenario_world`).

    Args:
        scenario_path: A scenario YAML file (dgg_drake.scenario.LoadScenario).
        texts: The commands.
        holding: Name of the object in the gripper ("it"), overriding the scenario's robot.holding.
        model_dir: A trained model directory; None for the shipped default model.
    Raises:
        ValueError: unreadable scenario, unknown `holding` object, or a bad model directory.
    """
    world = scenario_world(scenario_path)
    if holding is not None and holding not in world.object_names():
        raise ValueError(f"--holding {holding!r} is not an object of {scenario_path}; its objects are: "
                         f"{', '.join(world.object_names())}")
    grounder = Grounder.load(model_dir)
    return [result.to_dict() for result in ground_conversation(grounder, world, texts, holding)]


def train_model(samples: int, seed: int, out_dir: str, progress: bool = True) -> dict:
    """Generates `samples` training commands, trains a Grounder, saves it to `out_dir`, and
    measures it on a held-out test set. Returns a JSON-ready summary (sizes, times [s], accuracies).
    """
    if samples < 10:
        raise ValueError(f"--samples must be at least 10, got {samples}")
    started = time.perf_counter()
    t0 = time.perf_counter()
    train = CorpusGenerator(seed=seed).samples(samples, progress=progress)
    generate_s = time.perf_counter() - t0
    grounder, summary = train_grounder(train, seed=seed, progress=progress)
    summary["generate_s"] = round(generate_s, 3)
    summary["train_total_s"] = round(time.perf_counter() - started, 3)
    test = CorpusGenerator(seed=seed + TEST_SEED_OFFSET, held_out=True).samples(TEST_SAMPLES)
    result = evaluate(grounder, test)
    summary["test"] = {k: v for k, v in result.items() if k != "failures"}
    summary["training_command"] = f"dgg-drake train --samples {samples} --seed {seed} --out {out_dir}"
    grounder.metadata = summary
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    grounder.save(out_dir)
    return summary
