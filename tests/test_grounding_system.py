"""GroundingSystem: ports, grounding once per new sequence number, against the world at that moment."""

import pytest
from pydrake.systems.analysis import Simulator

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.systems.grounding_system import GroundingSystem
from dgg_drake.systems.messages import GroundingMessage, LanguageCommand


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_ports_and_name(grounder, kitchen):
    system = GroundingSystem(grounder, kitchen())
    assert system.get_name() == "grounding"
    assert system.GetInputPort("command").get_name() == "command"
    assert system.GetInputPort("world_state").get_name() == "world_state"
    assert system.GetOutputPort("grounding").get_name() == "grounding"
    context = system.CreateDefaultContext()
    message = system.GetOutputPort("grounding").Eval(context)
    assert isinstance(message, GroundingMessage) and message.sequence == 0 and message.result is None


def test_grounds_each_new_command_once_against_the_current_world(grounder, kitchen, make_world):
    world = kitchen()
    system = GroundingSystem(grounder, world, period=0.01)
    context = system.CreateDefaultContext()
    system.GetInputPort("world_state").FixValue(context, world)
    system.GetInputPort("command").FixValue(context, LanguageCommand(sequence=1, time=0.0, text="put it on the book"))
    simulator = Simulator(system, context)
    simulator.AdvanceTo(0.05)
    message = system.GetOutputPort("grounding").Eval(context)
    assert message.sequence == 1 and message.result.command == "place" and message.result.reference == "book"
    first = message
    simulator.AdvanceTo(0.1)
    # Same sequence number: not grounded again (the message keeps the time it was grounded at).
    again = system.GetOutputPort("grounding").Eval(context)
    assert again.sequence == 1 and again.time == first.time
    # ... and the state Drake copies on every update still holds that very result, not a deep copy.
    assert again.result is first.result

    # A new command, in a world where the book has moved away and a plate is the only support left.
    moved = make_world([("plate", "plate", "blue", (0.75, -0.25)), ("can", "can", "silver", (0.5, 0.0))], holding="can")
    system.GetInputPort("world_state").FixValue(context, moved)
    system.GetInputPort("command").FixValue(context, LanguageCommand(sequence=2, time=0.1, text="put it on the plate"))
    simulator.AdvanceTo(0.15)
    message = system.GetOutputPort("grounding").Eval(context)
    assert message.sequence == 2 and message.result.reference == "plate" and message.time > 0.1
    assert message.result.cost_parameters.target_position[1] == pytest.approx(-0.25, abs=1e-6)


def test_previous_result_is_context_for_there(grounder, kitchen):
    world = kitchen()
    system = GroundingSystem(grounder, world, period=0.01)
    context = system.CreateDefaultContext()
    system.GetInputPort("world_state").FixValue(context, world)
    system.GetInputPort("command").FixValue(context, LanguageCommand(1, 0.0, "put it on the book"))
    simulator = Simulator(system, context)
    simulator.AdvanceTo(0.02)
    system.GetInputPort("command").FixValue(context, LanguageCommand(2, 0.02, "don't put it there"))
    simulator.AdvanceTo(0.05)
    result = system.GetOutputPort("grounding").Eval(context).result
    assert result.negated and result.avoid == ("book",)


def test_bad_period_is_a_value_error(grounder, kitchen):
    with pytest.raises(ValueError, match="period"):
        GroundingSystem(grounder, kitchen(), period=0.0)
