"""Objects as bodies are the default: RunScenario and `dgg-drake simulate` simulate them with physics
unless asked for the kinematic mode (`--kinematic`, or `--no-physics`)."""

from __future__ import annotations

import inspect

import pytest

from dgg_drake.cli import make_parser
from dgg_drake.simulation import RunScenario


def test_run_scenario_simulates_the_objects_as_bodies_by_default():
    assert inspect.signature(RunScenario).parameters["physics"].default is True


@pytest.mark.parametrize(
    "flags, physics",
    [([], True), (["--physics"], True), (["--kinematic"], False), (["--no-physics"], False)],
)
def test_simulate_takes_physics_by_default_and_kinematic_on_request(flags, physics):
    assert make_parser().parse_args(["simulate", *flags]).physics is physics


def test_simulate_refuses_physics_and_kinematic_together(capsys):
    with pytest.raises(SystemExit) as exit_info:
        make_parser().parse_args(["simulate", "--physics", "--kinematic"])
    assert exit_info.value.code == 2
    assert "not allowed with argument" in capsys.readouterr().err
