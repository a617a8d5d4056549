"""The two commands the CLI wires up: `dgg-drake ground` and `dgg-drake train` (pure functions).

    ground_texts(scenario_path, texts, holding, model_dir, conversations) -> list of JSON-ready dicts
    read_texts_file(path) -> the conversations of a --texts-file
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
from dgg_drake.world import World

DEFAULT_SAMPLES = 30000
DEFAULT_TRAINING_COMMAND = "dgg-drake train --samples 30000 --seed 0 --out dgg_drake/grounding/default_model"
TEST_SEED_OFFSET = 1_000_003
"""The held-out test set is generated with seed + this offset (new scenes, held-out words and forms)."""
TEST_SAMPLES = 1000


def read_texts_file(path: str | Path) -> tuple[list[list[str]], list[int]]:
    """The conversations of a `--texts-file`: one command per line, a blank line between conversations.

    Lines are split on "\\n" only ("\\r\\n" files work; form feeds and Unicode line separators are
    part of a line), so every non-blank line is one command, in order. A line that is empty or
    only whitespace is blank. Bytes that are not UTF-8 are read as U+FFFD.

    Returns:
        (conversations, invalid_lines): the commands of each conversation, and the 1-based numbers
        of the lines that held invalid UTF-8.
    Raises:
        ValueError: the path is not a readable file.
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(
            f"--texts-file {path}: no such file" if not path.exists() else f"--texts-file {path}: not a regular file"
        )
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ValueError(f"--texts-file {path}: cannot read it ({error.strerror or error})") from None
    conversations: list[list[str]] = [[]]
    invalid_lines = []
    for number, raw in enumerate(data.split(b"\n"), start=1):
        try:
            line = raw.decode("utf-8")
        except UnicodeDecodeError:
            line = raw.decode("utf-8", errors="replace")
            invalid_lines.append(number)
        line = line.removesuffix("\r")
        if line.strip():
            conversations[-1].append(line.strip())
        elif conversations[-1]:
            conversations.append([])
    return [c for c in conversations if c], invalid_lines


def initial_world(scenario) -> World:
    """The World at the start of `scenario` as a simulation sees it: the gripper where the initial
    joint positions put it (forward kinematics of the Fetch model, as diagram.py does) and a held
    object in the gripper with SceneObjects' grasp (start_grasp: as upright as the gripper allows)."""
    from dgg_drake import fetch  # noqa: PLC0415
    from dgg_drake.systems.scene_objects import start_grasp  # noqa: PLC0415 -- the simulation's grasp

    X_WG = fetch.initial_gripper_pose(scenario.robot)
    world = World.from_scenario(scenario, X_WG=X_WG)
    if world.robot.holding is not None:
        held = world.object(world.robot.holding)
        world = world.with_object_poses({held.name: X_WG @ start_grasp(held, X_WG)})
    return world


def scenario_world(scenario_path: str) -> World:
    """`initial_world` of a scenario file."""
    from dgg_drake.scenario import LoadScenario  # noqa: PLC0415 -- the scenario layer is only needed here

    return initial_world(LoadScenario(filename=scenario_path))


def ground_conversation(grounder: Grounder, world: World, texts: list[str], holding: str | None = None) -> list:
    """The GroundingResult of each line of one conversation, grounded in order in `world`: each
    line gets the previous result as context ("that one", "it", "there"). The world, and what the
    gripper holds, stay as they are when the lines are said: a simulation grounds a command in the
    world of that moment, and a correction ("no, the other one") comes before the pick is done."""
    results = []
    previous = None
    for text in texts:
        result = grounder.ground(text, world, holding=holding, previous=previous)
        results.append(result)
        previous = conversation_context(previous, result)
    return results


def conversation_context(previous, result):
    """The result the next line of a conversation is read after ("it", "that one", "no, the other
    one"): `result`, except that a stop names nothing and leaves the context as it was ("move the
    can on the table", "stop", "don't put it there": "it" is still the can)."""
    if previous is not None and result.command == "stop" and result.object is None:
        return previous
    return result


def ground_texts(
    scenario_path: str,
    texts: list[str],
    holding: str | None = None,
    model_dir: str | None = None,
    conversations: list[list[str]] | None = None,
) -> list[dict]:
    """One JSON-ready GroundingResult dict per command, each grounded in the scenario's initial world
    (`initial_world`).

    The commands of a conversation are grounded in order: each gets the previous result as
    context ("that one", "there"), and the object a command picked or moved is the held object
    ("it") of the commands after it. Each conversation starts afresh.

    Args:
        scenario_path: A scenario YAML file (dgg_drake.scenario.LoadScenario).
        texts: The commands, one conversation (ignored when `conversations` is given).
        holding: Name of the object in the gripper ("it") at the start of every conversation,
            overriding the scenario's robot.holding.
        model_dir: A trained model directory; None for the shipped default model.
        conversations: The commands as several conversations.
    Returns:
        The results of every command, in order (conversation by conversation).
    Raises:
        ValueError: unreadable scenario, unknown `holding` object, or a bad model directory.
    """
    from dgg_drake.scenario import LoadScenario  # noqa: PLC0415 -- the scenario layer is only needed here

    scenario = LoadScenario(filename=scenario_path)
    world = initial_world(scenario)
    if holding is not None and holding not in world.object_names():
        raise ValueError(
            f"--holding {holding!r} is not an object of {scenario_path}; its objects are: "
            f"{', '.join(world.object_names())}"
        )
    grounder = Grounder.load(model_dir)
    return [
        result.to_dict()
        for conversation in (conversations if conversations is not None else [texts])
        for result in ground_conversation(grounder, world, conversation, holding)
    ]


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
