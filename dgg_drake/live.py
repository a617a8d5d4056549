"""Talking to the robot while it works: a scenario simulated in real time, commands typed live.

    session = LiveSession(scenario, meshcat)
    event = session.say("put the cube on the table")   # a language event now
    session.advance_to(session.time + 0.5)
    session.answer(session.scenario.language.index(event) + 1)   # its report entry, once known

`run_conversation` is what `dgg-drake live` does: it reads lines (a terminal or a pipe), says each
one when the one before has been answered, prints what it was understood as, the question when it
is ambiguous and the outcome (the words of dgg_drake.narration), and at the end of the input runs
on to the scenario's end.
"""

from __future__ import annotations

import queue
import threading
import time as wall_clock
from pathlib import Path

from pydrake.geometry import Meshcat

from dgg_drake import narration
from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.scenario import LanguageEvent, Scenario
from dgg_drake.simulation import event_reports, make_report

STEP = 0.05
"""Simulated time between looks at the input [s]."""
ANSWER_TIMEOUT = 2.0
"""A command without an outcome after this much simulated time is answered as it stands [s]."""


class LiveSession:
    """A scenario's Diagram in a Simulator, with language events added as they are said.

    Args:
        scenario: The scenario (its own timed events still happen; said ones are added to it).
        meshcat: Where to draw it live (None: no drawing).
        rate: Target real-time rate (1.0: real time; 0: as fast as possible).
        record: Keep a Meshcat recording for an HTML replay (`write_replay`).
        grounder: The grounding model; the shipped one if None.
        planning_latency: Fixed time from a plan request to its effect [s] (reproducible runs);
            None: each plan's measured wall time, as a real robot would wait for it.
    """

    def __init__(
        self,
        scenario: Scenario,
        meshcat: Meshcat | None = None,
        rate: float = 1.0,
        record: bool = False,
        grounder=None,
        planning_latency: float | None = None,
    ):
        self.scenario = scenario
        self.meshcat = meshcat
        self.simulation = MakeDiagram(
            scenario, meshcat=meshcat, grounder=grounder, config=DiagramConfig(planning_latency=planning_latency)
        )
        self.simulator = self.simulation.create_simulator()
        self.simulator.set_target_realtime_rate(rate)
        self._record = record and self.simulation.visualizer is not None
        if self._record:
            self.simulation.visualizer.StartRecording()
        self._started = wall_clock.perf_counter()

    @property
    def time(self) -> float:
        return self.simulator.get_context().get_time()

    def say(self, text: str) -> LanguageEvent:
        """Adds `text` as a language event at the current time and returns it (its sequence
        number is its position in scenario.language, plus one)."""
        now = self.time
        index = self.simulation.language_source.add_event(now, text)
        event = LanguageEvent(time=now, text=text)
        self.scenario.language.insert(index, event)
        return event

    def advance_to(self, time: float) -> None:
        self.simulator.AdvanceTo(min(time, self.scenario.duration))

    def events(self) -> list[dict]:
        """The report entries of every event said so far (dgg_drake.simulation.event_reports)."""
        return event_reports(self.scenario, self.simulation.pipeline_log())

    def answer(self, sequence: int) -> dict | None:
        """The event's report entry once its outcome is known (not understood, refused, or its
        plan reported), else None."""
        entry = self.events()[sequence - 1]
        if entry["understood"] is None or entry["mapped"] is None:
            return None
        if entry["understood"] and entry["applied"] and entry["plan_success"] is None:
            return None  # mapped; its plan is still to come
        return entry

    def finish(self) -> dict:
        """Runs to the scenario's end and returns the run's report."""
        self.advance_to(self.scenario.duration)
        self.simulation.diagram.ForcedPublish(self.simulator.get_context())
        if self._record:
            self.simulation.visualizer.StopRecording()
            self.simulation.visualizer.PublishRecording()
        return make_report(
            self.scenario, self.simulation, sim_time=self.time, wall_time=wall_clock.perf_counter() - self._started
        )

    def write_replay(self, filename: str | Path, report: dict) -> None:
        """The whole conversation as a self-contained HTML replay (after `finish`)."""
        from dgg_drake.replay import write_run_replay

        write_run_replay(self.meshcat, filename, self.simulation, report)


def answer_lines(entry: dict) -> list[str]:
    """What the prompt says back about one event."""
    lines = [f"  understood as: {entry.get('understood_as') or 'not understood'}"]
    if entry.get("question"):
        lines.append(f"  question: {entry['question']}")
    lines.append(f"  -> {narration.outcome(entry)}")
    return lines


def _read_lines(stream, out: queue.Queue) -> None:
    for line in stream:
        out.put(line)
    out.put(None)  # end of input


def run_conversation(session: LiveSession, stream, write, prompt: bool) -> dict:
    """Says each line of `stream` in turn and writes the answers; returns the final report.

    A line is said once the line before has been answered, at the simulated time it is taken; the
    scenario's own events are told too, as they get their outcome.

    Args:
        session: The LiveSession.
        stream: Lines of commands (a terminal or a pipe); blank lines are skipped.
        write: Callable(str) printing one line.
        prompt: A person is typing (no echo of the command) rather than a pipe (each command echoed).
    """
    lines: queue.Queue = queue.Queue()
    threading.Thread(target=_read_lines, args=(stream, lines), daemon=True).start()
    told: set[int] = set()  # id() of the LanguageEvents already answered
    said: set[int] = set()  # id() of the LanguageEvents said here (not the scenario's own)
    waiting = None  # the LanguageEvent said and not yet answered
    input_open = True
    if prompt:
        write("say something to the robot (one command a line; Ctrl-D ends the input)")
    while True:
        waiting = _tell_answers(session, write, told, said, waiting, final=False)
        if waiting is None and input_open:
            try:
                line = lines.get_nowait()
            except queue.Empty:
                line = ""
            if line is None:
                input_open = False
                write(f"(end of input: running on to {session.scenario.duration:.1f} s)")
            elif line.strip():
                text = line.strip()
                waiting = session.say(text)
                said.add(id(waiting))
                write(f'{session.time:6.2f} s  {"" if prompt else "> "}"{text}"')
        if session.time >= session.scenario.duration - 1e-9:
            break
        session.advance_to(session.time + STEP)
    report = session.finish()
    _tell_answers(session, write, told, said, waiting, final=True)
    return report


def _tell_answers(session: LiveSession, write, told: set, said: set, waiting, final: bool):
    """Writes the answer of every event that has one and was not told yet (at the end, `final`,
    of every event said so far); returns the event still waiting for its answer, or None."""
    for index, (event, entry) in enumerate(zip(session.scenario.language, session.events())):
        if id(event) in told or event.time > session.time + 1e-9:
            continue
        overdue = session.time - event.time > ANSWER_TIMEOUT
        if not (final or overdue) and session.answer(index + 1) is None:
            continue
        if id(event) not in said:
            write(f'{event.time:6.2f} s  "{event.text}"  (from the scenario)')
        for line in answer_lines(entry):
            write(line)
        told.add(id(event))
        if event is waiting:
            waiting = None
    return waiting
