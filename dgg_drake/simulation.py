"""Runs a scenario's Diagram and turns what happened into a report."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.math import RollPitchYaw

from dgg_drake import narration
from dgg_drake.diagram import DiagramConfig, MakeDiagram, SimulationDiagram
from dgg_drake.metrics import cost_term_integrands, evaluate_expectations
from dgg_drake.replay import write_run_replay
from dgg_drake.scenario import OVERLAP_TOLERANCE, Scenario, ScenarioError, check_duration, quote


@dataclass
class SimulationRun:
    """A finished run: the diagram (with its logs) and the report."""

    simulation: SimulationDiagram
    report: dict

    def write_plots(self, out_dir) -> list:
        """PNG plots of the run (dgg_drake.plots) in `out_dir`; returns their paths."""
        from dgg_drake import fetch
        from dgg_drake.plots import plot_run

        worlds = self.simulation.worlds()
        timeline = [(t, c.parameters) for t, c in self.simulation.pipeline_log().cost_parameters]

        def parameters_at(time):
            current = None
            for t, parameters in timeline:
                if t > time:
                    break
                current = parameters
            return current

        return plot_run(
            out_dir,
            worlds,
            self.simulation.clearance_log(),
            self.report["events"],
            fetch.arm_position_limits(),
            fetch.arm_velocity_limits(),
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
    realtime: bool = False,
    physics: bool = True,
) -> SimulationRun:
    """Simulates `scenario` and reports on it.

    Args:
        scenario: A validated scenario.
        html: If given, the run is recorded and saved there as a self-contained HTML replay.
        meshcat: A Meshcat to draw in (one is made when `html` is given and this is None).
        duration: Simulated time [s]; defaults to scenario.duration.
        grounder: The grounding model (dgg_drake.grounding.dgg.Grounder); the shipped one if None.
        planning_latency: Fixed time from a plan request to its effect [s]; None: measured.
        realtime: Simulate no faster than real time (for a live Meshcat).
        physics: The objects are bodies of the plant, grasps weld constraints (DiagramConfig.physics;
            the default). False: kinematic objects.

    Returns:
        The SimulationRun; its report has the fields listed in `make_report`.

    Raises:
        ScenarioError: the robot at its initial positions overlaps an object (check_initial_overlaps),
            or `duration` is not a finite number of seconds in (0, 3600]. (A shorter
            `duration` than the scenario's is allowed: events said after it are reported as such
            and the run is not a success.)
    """
    end_time = check_duration(
        scenario.duration if duration is None else duration, "duration" if duration is None else "--duration"
    )
    if html is not None and meshcat is None:
        meshcat = Meshcat()
    simulation = MakeDiagram(
        scenario,
        meshcat=meshcat,
        grounder=grounder,
        config=DiagramConfig(planning_latency=planning_latency, physics=physics),
    )
    simulator = simulation.create_simulator()
    check_initial_overlaps(scenario, simulation, simulator.get_context())
    if realtime:
        simulator.set_target_realtime_rate(1.0)
    if simulation.visualizer is not None and html is not None:
        simulation.visualizer.StartRecording()
    start = time.perf_counter()
    simulator.AdvanceTo(end_time)
    simulation.diagram.ForcedPublish(simulator.get_context())
    wall_time = time.perf_counter() - start
    if simulation.visualizer is not None and html is not None:
        simulation.visualizer.StopRecording()
        simulation.visualizer.PublishRecording()
    report = make_report(scenario, simulation, sim_time=end_time, wall_time=wall_time)
    if html is not None:
        write_run_replay(meshcat, html, simulation, report)
    return SimulationRun(simulation=simulation, report=report)


def check_initial_overlaps(scenario: Scenario, simulation: SimulationDiagram, context) -> None:
    """ScenarioError if the robot at its initial positions (or what it holds) overlaps an object by
    more than OVERLAP_TOLERANCE: the scene is not physically possible (scenario.py checks the
    objects against each other and the robot's base; the arm's pose needs the plant)."""
    monitor = simulation.clearance_monitor
    overlaps = monitor.overlaps(monitor.GetMyContextFromRoot(context), OVERLAP_TOLERANCE)
    if not overlaps:
        return
    depth, part, name = overlaps[0]
    index = [o.name for o in scenario.objects].index(name)
    what = f"the held object {quote(part)}" if part == scenario.robot.holding else f"the robot's {part}"
    raise ScenarioError(
        f"objects[{index}] ({quote(name)}) and {what} overlap by {depth * 1000:.1f} mm at "
        f"robot.initial_positions; move objects[{index}].pose or change robot.initial_positions"
    )


def make_report(scenario: Scenario, simulation: SimulationDiagram, *, sim_time: float, wall_time: float) -> dict:
    """The JSON-ready report of a finished run.

    Fields:
        scenario: the scenario's name.
        success: whether every `expect` check was tested and held, and every language event was
            handled (a run with no event is not a success: `events_handled` is then not tested);
            checks: each check's outcome and numbers (`events_handled` lists the indices of events
            the run ended before handling).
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
        objects: every object's final pose (name, xyz [m], rpy_deg), from the plant when the objects
            are bodies.
        disturbed: the objects moved more than 2 cm or tilted more than 10 deg without being
            commanded (dgg_drake.metrics.disturbed_objects).
        grasps: every grasp the fingers tried (physics only): time, object, held, message (why not).
        physics: whether the objects were bodies of the plant (DiagramConfig.physics).
        sim_time_s, wall_time_s: simulated and elapsed time [s]; real_time_factor: their ratio.
    """
    log = simulation.clearance_log()
    worlds = simulation.worlds()
    final_world = worlds[-1]
    grasps = simulation.grasp_attempts()
    evaluation = evaluate_expectations(
        scenario,
        worlds,
        log.end_effector_approach,
        len(log.contacts),
        failed_grasps=None if simulation.physical_objects is None else [g.object for g in grasps if not g.held],
    )
    events = event_reports(scenario, simulation.pipeline_log(), end_time=sim_time)
    checks = dict(evaluation["checks"])
    unheard = [i for i, e in enumerate(events) if e["outcome"] in UNHANDLED_OUTCOMES]
    # A run with no language event exercised nothing of what it exists to test: not a pass.
    checks["events_handled"] = {"ok": not unheard, "tested": bool(events), "unhandled": unheard}
    _explain_late_completion(checks, scenario, simulation.pipeline_log(), sim_time)
    return {
        "scenario": scenario.name,
        "success": evaluation["success"] and not unheard and bool(events),
        "checks": checks,
        "duration_s": evaluation["duration_s"],
        "smoothness": evaluation["smoothness"],
        "events": events,
        "plans": [_plan_entry(t, p) for t, p in simulation.pipeline_log().plan_reports],
        "h_size": _h_size(simulation.pipeline_log()),
        "collisions": len(log.contacts),
        "contacts": [
            {"time": t, "robot_part": part, "object": obj, "depth_m": depth} for t, part, obj, depth in log.contacts
        ],
        "min_clearance_m": float(np.min(log.min_clearance)) if log.min_clearance else None,
        "min_clearance_per_link": {part: {"m": d, "object": obj} for part, (d, obj) in sorted(log.per_part.items())},
        "final_ee_position": final_world.robot.gripper_position.tolist(),
        "objects": [object_pose_entry(o) for o in final_world.objects],
        "disturbed": checks["undisturbed"]["disturbed"] if "undisturbed" in checks else None,  # None: not measured
        "grasps": [{"time": g.time, "object": g.object, "held": g.held, "message": g.message} for g in grasps],
        "physics": simulation.physical_objects is not None,
        "holding": final_world.robot.holding,
        "sim_time_s": sim_time,
        "wall_time_s": wall_time,
        "real_time_factor": sim_time / wall_time if wall_time > 0 else None,
    }


OUTCOME_APPLIED = "applied"
OUTCOME_NOT_UNDERSTOOD = "not understood"
OUTCOME_AMBIGUOUS = "ambiguous: a question was asked, nothing done"
OUTCOME_NOT_CARRIED_OUT = "understood, not carried out"
OUTCOME_NOT_MAPPED = "grounded, but the run ended before it was acted on"
OUTCOME_NOT_GROUNDED = "the run ended before it was grounded"
OUTCOME_AFTER_END = "said after the run ended (a shorter --duration than the scenario's)"
UNHANDLED_OUTCOMES = (OUTCOME_NOT_MAPPED, OUTCOME_NOT_GROUNDED, OUTCOME_AFTER_END)


def event_reports(scenario: Scenario, log, end_time: float | None = None) -> list[dict]:
    """One entry per language event, in file order: `index` (in the file's `language` list),
    `sequence`, `time`, `text`, `outcome` (one of the OUTCOME_* values: what became of it),
    `grounded_at` [s], `understood`, `command`, `object`, `reference`, `avoid`, `dgg_ms`, `mapped`
    (what the mapper did) and `applied`, `planning_ms`, `plan_success`, `plan_message` and
    `plan_sequence` of the plan it caused, `reaction_s`: from the event to the moment the arm follows
    that plan (null when it caused none or it failed), `reason`, `understood_as` and `question` (in
    words, dgg_drake.narration) and `outcome_words` (what became of it, in words)."""
    groundings = {m.sequence: (t, m) for t, m in log.groundings}
    mappings = {r.sequence: r for _, r in log.mapping_reports}
    plans = {p.sequence: p for _, p in log.plan_reports}
    entries = []
    for index, event in enumerate(scenario.language):
        sequence = index + 1
        entry = {
            "index": index,
            "sequence": sequence,
            "time": event.time,
            "text": event.text,
            "outcome": OUTCOME_NOT_GROUNDED,
            "grounded_at": None,
            "understood": None,
            "command": None,
            "object": None,
            "reference": None,
            "avoid": [],
            "dgg_ms": None,
            "mapped": None,
            "applied": None,
            "planning_ms": None,
            "plan_success": None,
            "plan_message": None,
            "plan_sequence": None,
            "reaction_s": None,
            "reason": None,
            "understood_as": None,
            "question": None,
        }
        if end_time is not None and event.time >= end_time:
            entry["outcome"] = OUTCOME_AFTER_END
        logged = groundings.get(sequence)
        if logged is not None and logged[1].result is not None:
            r = logged[1].result
            entry.update(
                outcome=OUTCOME_NOT_MAPPED,
                grounded_at=logged[1].time,
                understood=r.understood,
                command=r.command,
                object=r.object,
                reference=r.reference,
                avoid=list(r.avoid),
                dgg_ms=r.dgg_ms,
                probability=r.probability,
                ambiguous=r.ambiguous,
                reason=r.reason or None,
                understood_as=narration.understood_as(r),
                question=narration.question(r),
            )
        mapping = mappings.get(sequence)
        if mapping is not None:
            entry.update(mapped=mapping.message, applied=mapping.applied)
            if mapping.applied:
                entry["outcome"] = OUTCOME_APPLIED
                # The first new H after this mapping and before the next event's is what it caused.
                later = [r.time for r in mappings.values() if r.sequence > sequence]
                until = min(later) if later else np.inf
                caused = [c for t, c in log.cost_parameters if mapping.time <= t < until and c.parameters is not None]
                plan = plans.get(caused[0].sequence) if caused else None
                if plan is not None:
                    entry.update(
                        planning_ms=plan.planning_ms,
                        plan_success=plan.success,
                        plan_message=plan.message,
                        plan_sequence=plan.sequence,
                        reaction_s=plan.effective_time - event.time if plan.success else None,
                    )
            else:
                if not entry["understood"] or mapping.message.startswith("not understood"):
                    entry["outcome"] = OUTCOME_NOT_UNDERSTOOD
                elif mapping.message.startswith("ambiguous"):
                    entry["outcome"] = OUTCOME_AMBIGUOUS
                else:
                    entry["outcome"] = OUTCOME_NOT_CARRIED_OUT
        entry["outcome_words"] = narration.outcome(entry)
        entries.append(entry)
    return entries


def object_pose_entry(obj) -> dict:
    """An object's pose for a report: name, xyz [m], rpy_deg (roll, pitch, yaw)."""
    rpy = RollPitchYaw(obj.X_WO.rotation()).vector()
    return {"name": obj.name, "xyz": [float(x) for x in obj.position], "rpy_deg": [float(x) for x in np.degrees(rpy)]}


def _explain_late_completion(checks: dict, scenario: Scenario, log, sim_time: float) -> None:
    """When the task did not complete in time because the last motion (e.g. at the asked speed)
    runs past the end, the complete_before_end check says so: the time the task needed."""
    check = checks.get("complete_before_end")
    plans = [p for _, p in log.plan_reports if p.success]
    if check is None or check["ok"] or not plans:
        return
    last = plans[-1]
    planned_end = last.effective_time + last.duration
    if planned_end > sim_time:
        first = scenario.language[0].time if scenario.language else 0.0
        check["needs_s"] = planned_end - first
        check["reason"] = (
            f"the run ends at {sim_time:.1f} s, but the motion planned at {last.time:.2f} s "
            f"(duration {last.duration:.1f} s, at the asked speed) ends at {planned_end:.1f} s: "
            f"the task needs at least {planned_end - first:.1f} s from the first command"
        )


def _plan_entry(time: float, plan) -> dict:
    return {
        "time": time,
        "sequence": plan.sequence,
        "success": plan.success,
        "planning_ms": plan.planning_ms,
        "effective_time": plan.effective_time if plan.success else None,
        "message": plan.message,
    }


def _h_size(log) -> int | None:
    sizes = [len(c.parameters.to_vector()) for _, c in log.cost_parameters if c.parameters is not None]
    return sizes[-1] if sizes else None
