"""A stop names nothing and leaves what "it" is as it was: in "move the can on the table", "stop",
"don't put it there", "it" is still the can, in a conversation grounded in order and in the
Diagram's GroundingSystem. Before, "it" after the stop had no referent and the line was refused
or read at p = 0.57-0.60, at the acting threshold."""

from pydrake.common.value import Value
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from dgg_drake import paths
from dgg_drake.grounding.commands import ground_conversation, scenario_world
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.systems.grounding_system import GroundingSystem
from dgg_drake.systems.messages import LanguageCommand

SCENARIO = str(paths.SCENARIOS_DIR / "move_can_stop_dont_put_there.yaml")
LINES = ["move the can on the table", "stop", "don't put it there"]


def _is_dont_put_the_can_there(result):
    return result.understood and result.command == "place" and result.negated and result.object == "can"


def test_it_after_a_stop_is_what_came_before():
    results = ground_conversation(Grounder.load(), scenario_world(SCENARIO), LINES)
    assert results[1].command == "stop"
    assert _is_dont_put_the_can_there(results[2]), (results[2].reason, results[2].parse)


def test_the_grounding_system_keeps_the_context_across_a_stop():
    world = scenario_world(SCENARIO)
    builder = DiagramBuilder()
    grounding = builder.AddSystem(GroundingSystem(Grounder.load(), world))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = grounding.GetMyContextFromRoot(simulator.get_context())
    grounding.GetInputPort("world_state").FixValue(context, Value(world))
    for sequence, text in enumerate(LINES, start=1):
        grounding.GetInputPort("command").FixValue(context, Value(LanguageCommand(sequence, float(sequence), text)))
        simulator.AdvanceTo(float(sequence) + 0.5)
    message = grounding.GetOutputPort("grounding").Eval(context)
    assert message.sequence == 3 and _is_dont_put_the_can_there(message.result), message.result.parse
