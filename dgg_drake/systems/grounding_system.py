"""GroundingSystem: grounds each new language command once, against the world at that moment."""

from __future__ import annotations

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.grounding.commands import conversation_context
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.systems.messages import GroundingMessage, LanguageCommand
from dgg_drake.world import World


class GroundingSystem(LeafSystem):
    """A thin shell over `Grounder.ground` (the Dynamic Grounding Graph).

    A periodic unrestricted update looks at the `command` input (the commands heard so far); the
    first one whose sequence number is past the last grounded one has its text grounded in the `world_state`
    input as it is at that instant, and the
    resulting GroundingMessage replaces the abstract state (a small immutable value, replaced with
    set_value, never mutated). The previous command's result is passed on as context ("that one",
    "there"). A command that is not understood still produces a message (its result says
    understood=False); the consumer decides what to do. One command is grounded per update, so
    commands said at the same instant are grounded one period apart, in the order they were said,
    and the consumer (which also runs once per period) sees every one of them.

    Input ports:
        command: tuple of LanguageCommand (LanguageEventSource), or a single LanguageCommand.
        world_state: World.
    Output ports:
        grounding: GroundingMessage (sequence 0 and result None before the first command).
    """

    def __init__(self, grounder: Grounder, initial_world: World, period: float = 0.01, offset: float = 0.001):
        """
        Args:
            grounder: The trained grounding model.
            initial_world: A World for the input's model value.
            period: How often the command input is checked [s].
            offset: Offset of the periodic update [s]; language events at time t are grounded at
                the first update after t (keep it before the ConstraintMapper's offset).
        """
        super().__init__()
        if period <= 0:
            raise ValueError(f"GroundingSystem period must be > 0 s, got {period}")
        self._grounder = grounder
        self._command_port = self.DeclareAbstractInputPort("command", Value(LanguageCommand()))
        self._world_port = self.DeclareAbstractInputPort("world_state", Value(initial_world))
        self._state_index = self.DeclareAbstractState(Value(GroundingMessage()))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, offset, self._update)
        self._grounding_port = self.DeclareAbstractOutputPort(
            "grounding", lambda: Value(GroundingMessage()), self._calc_grounding
        )
        self.set_name("grounding")

    def _update(self, context, state):
        current = context.get_abstract_state(self._state_index).get_value()
        command = next_command(self._command_port.Eval(context), current.sequence)
        if command is None:
            return
        world = self._world_port.Eval(context)
        result = self._grounder.ground(command.text, world, previous=current.context)
        state.get_mutable_abstract_state(self._state_index).set_value(
            GroundingMessage(
                sequence=command.sequence,
                time=context.get_time(),
                result=result,
                context=conversation_context(current.context, result),
            )
        )

    def _calc_grounding(self, context, output):
        output.set_value(context.get_abstract_state(self._state_index).get_value())


def next_command(heard, last_sequence: int) -> LanguageCommand | None:
    """The first command of `heard` (a LanguageCommand or a tuple of them, in order) whose sequence
    number is past `last_sequence`, or None."""
    for command in (heard,) if isinstance(heard, LanguageCommand) else heard:
        if command.sequence > last_sequence:
            return command
    return None
