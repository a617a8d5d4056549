"""Self-contained HTML replays that tell the story of a run.

`meshcat.StaticHtml()` after a recording is a single HTML file that needs no network. To the scene
we add, for every plan the optimiser adopted, its gripper path (the plan as planned, faint; the part
already travelled, solid), coloured by the command that made it (replaced plans fade); markers for
the targets, repulsion sources and slow zones while they are in force; the speaker as a simple
figure, and the "me" (robot) and "you" (speaker) frames. An overlay shows a caption per language
event (what was said, what it was understood as, what became of it, in the words of
dgg_drake.narration), a legend, and at the end a card with every check (tested or not, passed or
not). The page plays by itself; `#t=4.5` opens it paused at 4.5 s, and Meshcat's own time
control shows the same time.

Frames: W is the world (z up), B the robot's base (+x forward, +y its left), S the speaker (+x the
way they face, +y their left).
"""

from __future__ import annotations

import html
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pydrake.geometry import Cylinder, Meshcat, Rgba, Sphere
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.perception import BaseField, Fields, PointCloud

from dgg_drake import narration
from dgg_drake.replay_overlay import OVERLAY

COMMAND_COLORS = ("#e6550d", "#3182bd", "#31a354", "#756bb1", "#d6616b", "#8c6d31", "#17becf", "#e377c2")
"""One colour per language event, in order (cycled): its caption swatch and the paths it made."""

MARKER_COLORS = {"target": "#2ca02c", "repulsion": "#d62728", "slow_zone": "#9467bd"}
MARKER_LABELS = {"target": "target of the hand", "repulsion": "kept away from", "slow_zone": "slow zone"}
PATH_SAMPLE_PERIOD = 0.04
"""Time between the samples of a drawn path [s]."""
TRAVELLED_POINT_SIZE = 0.03
"""Size of the travelled path's points (a dense point cloud: WebGL lines are 1 px wide); three.js
scales it by the viewport's half-height over the distance, so about 5 px from 2.5 m."""
ROBOT_FRAME_HEIGHT = 1.45
"""The "me" frame is drawn this high above the robot's base [m], over its head, where it shows."""
CAMERA_DISTANCE_BEHIND_SPEAKER = 0.5  # [m], horizontally
CAMERA_HEIGHT_ABOVE_SPEAKER = 1.2  # [m]
CAMERA_SIDE_ANGLE_DEG = 42.0  # the camera is swung this far around the focus, off the speaker's back


@dataclass
class ReplayStory:
    """What the overlay shows and animates (JSON-ready lists of dicts).

    Attributes:
        scenario: The scenario's name.
        duration: Simulated time [s].
        events: Report events (dgg_drake.simulation.event_reports) with a `color`.
        checks: The report's checks, name -> dict.
        plans: {"planned", "travelled": Meshcat paths, "times": travelled sample times [s], "start",
            "replaced": [s] (null if never), "color"}.
        markers: {"path", "kind", "start", "end" [s] (null: to the end)}.
        labels: {"text", "position": [x, y, z] world [m]} drawn beside 3D points.
    """

    scenario: str
    duration: float
    events: list = field(default_factory=list)
    checks: dict = field(default_factory=dict)
    plans: list = field(default_factory=list)
    markers: list = field(default_factory=list)
    labels: list = field(default_factory=list)


def _rgba(hex_color: str, alpha: float = 1.0) -> Rgba:
    value = int(hex_color.lstrip("#"), 16)
    return Rgba(((value >> 16) & 255) / 255, ((value >> 8) & 255) / 255, (value & 255) / 255, alpha)


def command_index_at(events: list[dict], time: float) -> int | None:
    """Index of the last event said at or before `time` (the command a plan then answers)."""
    index = None
    for i, event in enumerate(events):
        if event["time"] <= time + 1e-9:
            index = i
    return index


def draw_path(meshcat: Meshcat, path: str, positions: np.ndarray, rgba: Rgba, points: bool) -> None:
    """A (N, 3) path as a thin line, or (points=True) as a thick dense point cloud."""
    positions = np.asarray(positions, dtype=float).reshape(-1, 3)
    if points:
        cloud = PointCloud(len(positions), Fields(BaseField.kXYZs))
        cloud.mutable_xyzs()[:] = positions.T
        meshcat.SetObject(path, cloud, TRAVELLED_POINT_SIZE, rgba)
    elif len(positions) >= 2:
        meshcat.SetLine(path, positions.T, 2.0, rgba)


def densify(times: np.ndarray, positions: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Linear interpolation so that consecutive points are at most `spacing` apart [m]."""
    out_t, out_p = [times[:1]], [positions[:1]]
    for i in range(1, len(times)):
        steps = max(1, int(np.ceil(np.linalg.norm(positions[i] - positions[i - 1]) / spacing)))
        s = np.arange(1, steps + 1) / steps
        out_t.append(times[i - 1] + s * (times[i] - times[i - 1]))
        out_p.append(positions[i - 1] + s[:, None] * (positions[i] - positions[i - 1]))
    return np.concatenate(out_t), np.concatenate(out_p)


def draw_plans(
    meshcat: Meshcat, plans, executed_times, executed_positions, gripper_path_of, events: list[dict]
) -> list[dict]:
    """Draws each adopted plan: as planned (thin, faint) and as travelled (thick, solid).

    Args:
        plans: (time [s], trajectory) of each adopted plan, in order; `trajectory` is over absolute
            time.
        executed_times, executed_positions: The gripper's logged path, (N,), (N, 3).
        gripper_path_of: Callable(trajectory, times) -> (len(times), 3) gripper positions.
        events: Report events (their times choose each plan's colour).
    Returns:
        The plans' entries of ReplayStory.plans.
    """
    entries = []
    for k, (start, trajectory) in enumerate(plans):
        replaced = plans[k + 1][0] if k + 1 < len(plans) else None
        index = command_index_at(events, start)
        color = COMMAND_COLORS[index % len(COMMAND_COLORS)] if index is not None else "#777777"
        end = max(float(trajectory.end_time()), start)
        planned_times = np.append(np.arange(start, end, PATH_SAMPLE_PERIOD), end)
        planned = gripper_path_of(trajectory, planned_times)
        base = f"/dgg/plans/plan_{k + 1}"
        draw_path(meshcat, f"{base}/planned", planned, _rgba(color), points=False)
        upto = replaced if replaced is not None else np.inf
        keep = (executed_times >= start - 1e-9) & (executed_times <= upto + 1e-9)
        times, positions = (
            densify(executed_times[keep], executed_positions[keep], 0.004)
            if keep.sum() >= 1
            else (np.zeros(0), np.zeros((0, 3)))
        )
        if len(times):
            draw_path(meshcat, f"{base}/travelled", positions, _rgba(color), points=True)
        entries.append(
            {
                "planned": f"{base}/planned",
                "travelled": f"{base}/travelled",
                "times": np.round(times, 3).tolist(),
                "start": float(start),
                "replaced": replaced,
                "color": color,
            }
        )
    return entries


def draw_markers(meshcat: Meshcat, cost_timeline) -> list[dict]:
    """Spheres for the targets, repulsion sources and slow zones, each while it is in force.

    Args:
        cost_timeline: (time [s], CostParameters or None) in order: each H is in force from its
            time until the next one.
    Returns:
        The markers' entries of ReplayStory.markers.
    """
    entries, count = [], 0
    for k, (start, H) in enumerate(cost_timeline):
        end = cost_timeline[k + 1][0] if k + 1 < len(cost_timeline) else None
        if H is None:
            continue
        shapes = []
        if H.position_weight > 0:
            shapes.append(("target", H.target_position, Sphere(0.022), 0.9))
        shapes += [("repulsion", p, Sphere(0.03), 0.75) for p in np.reshape(H.repulsion_sources, (-1, 3))]
        if H.speed_weight > 0 and H.speed_zone_radius > 0 and np.isfinite(H.speed_zone_radius):
            shapes.append(("slow_zone", H.speed_zone_center, Sphere(float(H.speed_zone_radius)), 0.12))
        for kind, p, shape, alpha in shapes:
            count += 1
            path = f"/dgg/markers/{kind}_{count}"
            meshcat.SetObject(path, shape, _rgba(MARKER_COLORS[kind], alpha))
            meshcat.SetTransform(path, RigidTransform(np.asarray(p, dtype=float)))
            entries.append({"path": path, "kind": kind, "start": float(start), "end": end})
    return entries


def _draw_triad(meshcat: Meshcat, path: str, X_WF: RigidTransform, length: float = 0.25) -> None:
    """x (red), y (green), z (blue) axes of frame F as thin cylinders."""
    axes = {
        "x": (RotationMatrix.MakeYRotation(np.pi / 2), "#e41a1c"),
        "y": (RotationMatrix.MakeXRotation(-np.pi / 2), "#4daf4a"),
        "z": (RotationMatrix(), "#377eb8"),
    }
    meshcat.SetTransform(path, X_WF)
    for name, (R, color) in axes.items():
        meshcat.SetObject(f"{path}/{name}", Cylinder(0.008, length), _rgba(color))
        meshcat.SetTransform(f"{path}/{name}", RigidTransform(R, R.multiply([0, 0, length / 2])))


def draw_people_and_frames(meshcat: Meshcat, X_WS: RigidTransform, X_WB: RigidTransform) -> list[dict]:
    """The speaker as a simple figure (body, head) standing under their position, and the frames
    "me" (the robot's base B) and "you" (the speaker S). Returns the 3D labels."""
    p_S = X_WS.translation()
    head_z = max(p_S[2], 0.4)
    yaw = RotationMatrix.MakeZRotation(
        float(np.arctan2(X_WS.rotation().matrix()[1, 0], X_WS.rotation().matrix()[0, 0]))
    )
    body_height = max(head_z - 0.12, 0.2)
    meshcat.SetObject("/dgg/speaker/body", Cylinder(0.13, body_height), _rgba("#5b7fa6", 0.55))
    meshcat.SetTransform("/dgg/speaker/body", RigidTransform(yaw, [p_S[0], p_S[1], body_height / 2]))
    meshcat.SetObject("/dgg/speaker/head", Sphere(0.11), _rgba("#f1c27d"))
    meshcat.SetTransform("/dgg/speaker/head", RigidTransform([p_S[0], p_S[1], head_z]))
    # A nose shows which way the speaker faces.
    nose = yaw.multiply([0.11, 0.0, 0.0]) + [p_S[0], p_S[1], head_z]
    meshcat.SetObject("/dgg/speaker/nose", Sphere(0.03), _rgba("#d9a066"))
    meshcat.SetTransform("/dgg/speaker/nose", RigidTransform(nose))
    X_WS_frame = RigidTransform(yaw, [p_S[0], p_S[1], head_z + 0.18])
    X_WB_frame = RigidTransform(X_WB.rotation(), X_WB.translation() + [0, 0, ROBOT_FRAME_HEIGHT])
    _draw_triad(meshcat, "/dgg/frames/you", X_WS_frame)
    _draw_triad(meshcat, "/dgg/frames/me", X_WB_frame, length=0.35)
    left_S = X_WS_frame.multiply([0, 0.3, 0])
    left_B = X_WB_frame.multiply([0, 0.42, 0])
    return [
        {"text": "you (the speaker)", "position": (X_WS_frame.translation() + [0, 0, 0.12]).tolist()},
        {"text": "your left", "position": left_S.tolist()},
        {"text": "me (the robot)", "position": X_WB_frame.multiply([0.38, 0, 0]).tolist()},
        {"text": "my left", "position": left_B.tolist()},
    ]


def default_camera(X_WS: RigidTransform, focus: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A camera behind and above the speaker, swung a little sideways, looking at `focus`.

    Returns:
        (camera position, target) in the world [m].
    """
    p_S = X_WS.translation()
    away = np.array([p_S[0] - focus[0], p_S[1] - focus[1]])
    if np.linalg.norm(away) < 1e-6:
        away = np.array([1.0, 0.0])
    away /= np.linalg.norm(away)
    angle = np.radians(CAMERA_SIDE_ANGLE_DEG)
    rotated = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]) @ away
    horizontal = np.linalg.norm(p_S[:2] - focus[:2]) + CAMERA_DISTANCE_BEHIND_SPEAKER
    position = np.array([*(focus[:2] + horizontal * rotated), p_S[2] + CAMERA_HEIGHT_ABOVE_SPEAKER])
    return position, np.asarray(focus, dtype=float)


def write_replay_html(
    meshcat: Meshcat, filename: str | Path, story: ReplayStory, camera: tuple[np.ndarray, np.ndarray]
) -> None:
    """Writes meshcat.StaticHtml() with the story's overlay (captions, legend, results card).

    Args:
        meshcat: The Meshcat holding the published recording and the drawn paths and markers.
        filename: Output HTML file.
        story: What the overlay shows.
        camera: (position, target) of the camera at the start [m].
    """
    meshcat.SetCameraPose(camera[0], camera[1])
    page = meshcat.StaticHtml()
    data = {
        "scenario": html.escape(story.scenario),
        "duration": story.duration,
        "events": [_caption(e) for e in story.events],
        "checks": [
            {"name": name, "status": narration.check_status(c), "details": narration.check_details(c)}
            for name, c in story.checks.items()
        ],
        "verdict": narration.verdict(story.checks),
        "plans": story.plans,
        "markers": story.markers,
        "labels": story.labels,
        "legend": [
            {"label": MARKER_LABELS[k], "color": c}
            for k, c in MARKER_COLORS.items()
            if any(m["kind"] == k for m in story.markers)
        ],
    }
    overlay = OVERLAY.replace("__STORY__", json.dumps(data).replace("</", "<\\/"))
    closing = page.rfind("</body>")
    if closing < 0:
        raise RuntimeError("meshcat.StaticHtml() returned a page without </body>")
    Path(filename).write_text(page[:closing] + overlay + page[closing:], encoding="utf-8")


def _caption(event: dict) -> dict:
    return {
        "time": float(event["time"]),
        "text": str(event["text"]),
        "understood": event.get("understood_as") or ("not understood" if event.get("understood") is False else ""),
        "outcome": event.get("outcome_words") or narration.outcome(event),
        "color": event.get("color", "#777777"),
    }


def color_events(events: list[dict]) -> list[dict]:
    """The events with the colour of the paths they make."""
    return [dict(e, color=COMMAND_COLORS[i % len(COMMAND_COLORS)]) for i, e in enumerate(events)]


def gripper_path_function(plant, model_positions: np.ndarray, arm_indices: np.ndarray, gripper_body):
    """Callable(trajectory, times) -> (len(times), 3) positions of `gripper_body` along an arm
    trajectory (7 rows over absolute time), the other joints held at `model_positions`."""
    context = plant.CreateDefaultContext()
    q = np.array(model_positions, dtype=float)

    def path(trajectory, times):
        out = np.zeros((len(times), 3))
        for i, t in enumerate(times):
            q[arm_indices] = np.asarray(trajectory.value(t)).reshape(-1)
            plant.SetPositions(context, q)
            out[i] = plant.EvalBodyPoseInWorld(context, gripper_body).translation()
        return out

    return path


def scene_focus(world) -> np.ndarray:
    """What the default camera looks at: between the robot's base and the middle of the table (or
    of the objects), at table height [m]."""
    tables = [o for o in world.objects if o.category == "table"]
    things = tables or [o for o in world.objects if o.category != "person"] or list(world.objects)
    base = world.robot.X_WB.translation()
    if not things:
        return base + [0.5, 0.0, 0.7]
    middle = np.mean([o.position for o in things], axis=0)
    top = max(o.top_z for o in things)
    return np.array([0.4 * base[0] + 0.6 * middle[0], 0.4 * base[1] + 0.6 * middle[1], top])


def write_run_replay(meshcat: Meshcat, filename: str | Path, simulation, report: dict) -> None:
    """Draws a finished run's story into `meshcat` (which holds its published recording) and
    writes the HTML replay.

    Args:
        meshcat: The run's Meshcat.
        filename: Output HTML file.
        simulation: The run's dgg_drake.diagram.SimulationDiagram (its logs).
        report: The run's report (dgg_drake.simulation.make_report).
    """
    from dgg_drake import fetch

    plant, world = simulation.plant, simulation.initial_world
    worlds = simulation.worlds()
    events = color_events(report["events"])
    gripper = plant.GetBodyByName(fetch.GRIPPER_FRAME, simulation.fetch)
    path_of = gripper_path_function(
        plant, simulation.initial_plant_positions, fetch.arm_joint_indices(plant, simulation.fetch), gripper
    )
    executed_t = np.array([w.time for w in worlds])
    executed_p = np.array([w.robot.gripper_position for w in worlds]).reshape(-1, 3)
    plans = [(t, trajectory) for t, _, trajectory in simulation.plans()]
    story = ReplayStory(
        scenario=report["scenario"], duration=float(report["sim_time_s"]), events=events, checks=report["checks"]
    )
    story.plans = draw_plans(meshcat, plans, executed_t, executed_p, path_of, events)
    timeline = [(t, c.parameters) for t, c in simulation.pipeline_log().cost_parameters]
    story.markers = draw_markers(meshcat, timeline)
    story.labels = draw_people_and_frames(meshcat, world.X_WS, world.robot.X_WB)
    write_replay_html(meshcat, filename, story, default_camera(world.X_WS, scene_focus(world)))


def write_plan_replay(filename: str | Path, *, result: dict, scenario, world, parameters, plan) -> None:
    """A self-contained replay of one planned motion (`dgg-drake plan ... --html`).

    The arm follows the plan kinematically (no controller), so the travelled path is the plan.

    Args:
        filename: Output HTML file.
        result: plan_command's JSON-ready result (success, message, solve_time_ms, ...).
        scenario, world: The scenario and its initial World.
        parameters: The plan's CostParameters (its target and repulsion sources are drawn).
        plan: The PlanResult (its trajectory starts at t = 0).
    """
    import dataclasses

    from dgg_drake import fetch
    from dgg_drake.diagram import MakeDiagram

    meshcat = Meshcat()
    simulation = MakeDiagram(dataclasses.replace(scenario, language=[]), meshcat=meshcat)
    plant, diagram = simulation.plant, simulation.diagram
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    arm = fetch.arm_joint_indices(plant, simulation.fetch)
    q = np.array(simulation.initial_plant_positions)
    trajectory = plan.trajectory if plan.success else None
    end = float(trajectory.end_time()) if trajectory is not None else 1.0
    times = np.append(np.arange(0.0, end, PATH_SAMPLE_PERIOD / 2), end)
    simulation.visualizer.StartRecording()
    for t in times:
        context.SetTime(float(t))
        if trajectory is not None:
            q[arm] = np.asarray(trajectory.value(t)).reshape(-1)
        plant.SetPositions(plant_context, q)
        diagram.ForcedPublish(context)
    simulation.visualizer.StopRecording()
    simulation.visualizer.PublishRecording()

    target = ", ".join(f"{x:.2f}" for x in result["target"])
    avoid = f", away from {', '.join(narration.object_words(n) for n in result['avoid'])}" if result["avoid"] else ""
    outcome = (
        f"planned in {result['solve_time_ms']:.0f} ms ({result['solver']}, start {result['start']})"
        if result["success"]
        else f"plan failed: {narration.plan_failure(result['message'])}"
    )
    events = color_events(
        [
            {
                "time": 0.0,
                "text": f"plan --target {target}",
                "understood": True,
                "understood_as": f"move the hand to ({target}) m{avoid}",
                "outcome": outcome,
            }
        ]
    )
    checks = {
        "plan": {"ok": bool(result["success"]), "message": result["message"]},
        "target": {"ok": bool(result["success"]), "terminal_position_error_m": result.get("terminal_position_error_m")},
        "clearance": {"ok": bool(result["success"]), "min_clearance_m": result.get("min_clearance_m")},
    }
    story = ReplayStory(scenario=f"{scenario.name}: one plan", duration=float(times[-1]), events=events, checks=checks)
    gripper = plant.GetBodyByName(fetch.GRIPPER_FRAME, simulation.fetch)
    path_of = gripper_path_function(plant, simulation.initial_plant_positions, arm, gripper)
    if trajectory is not None:
        executed = path_of(trajectory, times)
        story.plans = draw_plans(meshcat, [(0.0, trajectory)], times, executed, path_of, events)
    story.markers = draw_markers(meshcat, [(0.0, parameters)])
    story.labels = draw_people_and_frames(meshcat, world.X_WS, world.robot.X_WB)
    write_replay_html(meshcat, filename, story, default_camera(world.X_WS, scene_focus(world)))
