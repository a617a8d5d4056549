"""LanguageEventSource: the person speaking, at the scenario's scheduled times."""

from __future__ import annotations

import bisect
from collections.abc import Sequence

from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.systems.messages import LanguageCommand


class LanguageEventSource(LeafSystem):
    """Emits every language event heard so far on its `command` output.

    The output at time t is the tuple of the events whose scheduled time is <= t, in scenario
    (file) order, numbered from 1 (the empty tuple before the first event). It is a pure function of
    time, so it changes at exactly the scheduled times. Several events at one instant all appear at
    once; a consumer takes them one at a time by sequence number, so none is lost.

    Output ports:
        command: tuple[LanguageCommand, ...].
    """

    def __init__(self, events: Sequence[tuple[float, str]]):
        """
        Args:
            events: (time [s], text) pairs in non-decreasing time order.
        """
        super().__init__()
        times = [float(t) for t, _ in events]
        if times != sorted(times):
            raise ValueError(f"language events must be in time order, got times {times}")
        self._times = times
        self._commands = tuple(LanguageCommand(sequence=i + 1, time=t, text=text) for i, (t, text) in enumerate(events))
        self._command_port = self.DeclareAbstractOutputPort("command", lambda: Value(()), self._calc_command)
        self.set_name("language_event_source")

    def heard_at(self, time: float) -> tuple[LanguageCommand, ...]:
        """Every event scheduled at or before `time`, in order."""
        return self._commands[: bisect.bisect_right(self._times, time)]

    def add_event(self, time: float, text: str) -> int:
        """Adds an event said at `time` [s] (live use: `dgg-drake live`) and returns its index in
        time order (0-based). It goes after every event at or before `time`, so the events already
        emitted keep their sequence numbers; later scheduled ones are numbered after it."""
        index = bisect.bisect_right(self._times, float(time))
        self._times.insert(index, float(time))
        texts = [c.text for c in self._commands]
        texts.insert(index, text)
        self._commands = tuple(
            LanguageCommand(sequence=i + 1, time=t, text=x) for i, (t, x) in enumerate(zip(self._times, texts))
        )
        return index

    def command_at(self, time: float) -> LanguageCommand:
        """The latest event scheduled at or before `time` (LanguageCommand() before the first)."""
        heard = self.heard_at(time)
        return heard[-1] if heard else LanguageCommand()

    def _calc_command(self, context, output):
        output.set_value(self.heard_at(context.get_time()))
