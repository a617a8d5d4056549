"""Runs a scenario's Diagram and turns what happened into a report."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat

from dgg_drake.diagram import DiagramConfig, MakeDiagram, SimulationDiagram
from dgg_drake.metrics import cost_term_integrands, evaluate_expectations
from dgg_drake.replay import add_path_and_markers, write_replay_html
from dgg_drake.scenario import Scenario


@dataclass
class SimulationRun:
    """A finished run: the diagram (with its logs) and the report."""

    simulation: SimulationDiagram
    report: dict

    def write_plots(self, out_dir) -> list:
        """PNG plots of the run (dgg_drake.plots) in `out_dir`; returns their paths."""
        from dgg_drake import fetch
        from dgg_drake.plots import plot_run

        worlds = self.simulation.world_logger.worlds
        timeline = [(t, c.parameters) for t, c in self.simulation.pipeline_logger.cost_parameters]

        def parameters_at(time):
            current = None
            for t, parameters in timeline:
                if t > time:
                    break
                current = parameters
            return current

        return plot_run(
            out_dir, worlds, self.simulation.clearance_log(), self.report["events"],
            fetch.arm_position_limits(), fetch.arm_velocity_limits(),
            cost_terms=cost_term_integrands(worlds, parameters_at),
        )


def RunScenario(
    scenario: Scenario,
    *,
    html: str | Path | None = None,
    meshcat: Meshcat | None = None,
    duration: float | None = None,
    grounder=None,
    planning_latency: float | None = None,
) -> SimulationRun:
    """Simulates `scenario` and reports on it.

    Args:
        scenario: A validated scenario.
        html: If given, the run is recorded and saved there as a self-contained HTML replay.
        meshcat: A Meshcat to draw in (one is made when `html` is given and this is None).
        duration: Simulated time [s]; defaults to scenario.duration.
        grounder: The grounding model (dgg_drake.grounding.dgg.Grounder); the shipped one if None.
        planning_latency: Fixed time from a plan request to its effect [s]; None: measured.

    Returns:
        The SimulationRun; its report has the fields listed in `make_report`.
    """
    if html is not None and meshcat is None:
        meshcat = Meshcat()
    simulation = MakeDiagram(scenario, meshcat=meshcat, grounder=grounder,
                             config=DiagramConfig(planning_latency=planning_latency))
    simulator = simulation.create_simulator()
    if simulation.visualizer is not None:
        simulation.visualizer.StartRecording()
    end_time = scenario.duration if duration is None else duration
    start = time.perf_counter()
    simulator.AdvanceTo(end_time)
    simulation.diagram.ForcedPublish(simulator.get_context())
    wall_time = time.perf_counter() - start
    if simulation.visualizer is not None:
        simulation.visualizer.StopRecording()
        simulation.visualizer.PublishRecording()
    report = make_report(scenario, simulation, sim_time=end_time, wall_time=wall_time)
    if html is not None:
        ee_path = np.array([w.robot.gripper_position for w in simulation.world_logger.worlds])
        add_path_and_markers(meshcat, ee_path, _markers(simulation.pipeline_logger))
        captions = [dict(e, understood=e.get("understood_summary")) for e in report["events"]]
        write_replay_html(meshcat, html, scenario.name, captions)
    return SimulationRun(simulation=simulation, report=report)


def make_report(scenario: Scenario, simulation: SimulationDiagram, *, sim_time: float,
                wall_time: float) -> dict:
    """The JSON-ready report of a finished run.

    Fields:
        scenario: the scenario's name.
        success: whether every `expect` check held; checks: each check's outcome and numbers.
        duration_s: from the first command to the completion of the task (null if never complete);
            smoothness: the smoothness cost per second of that duration (see dgg_drake.metrics).
        events: one entry per language event: time [s], text, and what became of it (see
            event_reports).
        h_size: length of the flat cost-parameter vector H of the last task (the paper's |H|).
        plans: every plan the optimiser made (also those started by task progress, e.g. the place
            after a grasp): time, sequence, success, planning_ms, message.
        collisions: number of robot-object contacts that began during the run (not counting the
            gripper with what it holds, nor a held object with what it is being placed on).
        contacts: those contacts: time, robot part, object, depth [m].
        min_clearance_m: smallest distance between the robot (or the held object) and an object.
        min_clearance_per_link: per robot link (and the held object): its smallest distance [m] to
            an object it may not touch, and that object.
        final_ee_position: gripper_link's origin at the end [m].
        sim_time_s, wall_time_s: simulated and elapsed time [s]; real_time_factor: their ratio.
    """
    log = simulation.clearance_log()
    worlds = simulation.world_logger.worlds
    final_world = worlds[-1]
    evaluation = evaluate_expectations(scenario, worlds, log.end_effector_approach, len(log.contacts))
    return {
        "scenario": scenario.name,
        "success": evaluation["success"],
        "checks": evaluation["checks"],
        "duration_s": evaluation["duration_s"],
        "smoothness": evaluation["smoothness"],
        "events": event_reports(scenario, simulation.pipeline_logger),
        "plans": [_plan_entry(t, p) for t, p in simulation.pipeline_logger.plan_reports],
        "h_size": _h_size(simulation.pipeline_logger),
        "collisions": len(log.contacts),
        "contacts": [
            {"time": t, "robot_part": part, "object": obj, "depth_m": depth}
            for t, part, obj, depth in log.contacts
        ],
        "min_clearance_m": float(np.min(log.min_clearance)) if log.min_clearance else None,
        "min_clearance_per_link": {part: {"m": d, "object": obj}
                                   for part, (d, obj) in sorted(log.per_part.items())},
        "final_ee_position": final_world.robot.gripper_position.tolist(),
        "holding": final_world.robot.holding,
        "sim_time_s": sim_time,
        "wall_time_s": wall_time,
        "real_time_factor": sim_time / wall_time if wall_time > 0 else None,
    }


def event_reports(scenario: Scenario, log) -> list[dict]:
    """One entry per language event: `time`, `text`, `understood`, `command`, `object`,
    `reference`, `avoid`, `dgg_ms`, `mapped` (what the mapper did), `planning_ms` and `plan_success`
    of the plan it caused, and `reaction_s`: from the event to the moment the arm follows that plan
    (null when it caused none or it failed)."""
    groundings = {m.sequence: m for _, m in log.groundings}
    mappings = {r.sequence: r for _, r in log.mapping_reports}
    plans = {p.sequence: p for _, p in log.plan_reports}
    entries = []
    for index, event in enumerate(scenario.language):
        sequence = index + 1
        entry = {"time": event.time, "text": event.text, "understood": None, "command": None,
                 "object": None, "reference": None, "avoid": [], "dgg_ms": None, "mapped": None,
                 "planning_ms": None, "plan_success": None, "reaction_s": None}
        message = groundings.get(sequence)
        if message is not None and message.result is not None:
            r = message.result
            entry.update(understood=r.understood, command=r.command, object=r.object,
                         reference=r.reference, avoid=list(r.avoid), dgg_ms=r.dgg_ms)
            entry["understood_summary"] = _summary(r)
        mapping = mappings.get(sequence)
        if mapping is not None:
            entry["mapped"] = mapping.message
            if mapping.applied:
                caused = [c for t, c in log.cost_parameters if t >= mapping.time and c.parameters is not None]
                plan = plans.get(caused[0].sequence) if caused else None
                if plan is not None:
                    entry.update(planning_ms=plan.planning_ms, plan_success=plan.success,
                                 reaction_s=plan.effective_time - event.time if plan.success else None)
        entries.append(entry)
    return entries


def _summary(result) -> str:
    if not result.understood:
        return "not understood"
    words = []
    for clause in result.clauses:
        part = ("not " if clause.negated else "") + (clause.command or "?")
        for value in (clause.object, clause.relation, clause.reference, clause.direction,
                      clause.speed, clause.orientation):
            if value:
                part += f" {value}"
        words.append(part)
    return "; ".join(words)


def _plan_entry(time: float, plan) -> dict:
    return {"time": time, "sequence": plan.sequence, "success": plan.success,
            "planning_ms": plan.planning_ms,
            "effective_time": plan.effective_time if plan.success else None,
            "message": plan.message}


def _h_size(log) -> int | None:
    sizes = [len(c.parameters.to_vector()) for _, c in log.cost_parameters if c.parameters is not None]
    return sizes[-1] if sizes else None


def _markers(log) -> list:
    """The targets (green) and repulsion sources (red) the robot was given, for the replay."""
    markers, seen = [], set()
    for _, command in log.cost_parameters:
        H = command.parameters
        if H is None:
            continue
        points = [("target", H.target_position, (0.1, 0.8, 0.2, 0.9))] if H.position_weight > 0 else []
        points += [("repulsion", p, (0.9, 0.1, 0.1, 0.6)) for p in H.repulsion_sources]
        for kind, p, rgba in points:
            key = (kind, tuple(np.round(p, 3)))
            if key not in seen:
                seen.add(key)
                markers.append((f"{kind}_{len(markers)}", np.asarray(p), rgba))
    return markers
