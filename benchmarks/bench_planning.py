"""Planning: our MotionPlanner against Drake's KinematicTrajectoryOptimization (KTO), same limits.

Problems: 14 reaches in the scene of the planner tests (a table and a tall box standing on it in
the straight path), from the ready pose and from the tucked pose (fetch.READY / TUCKED), to seven
targets 8-20 cm above the table around the box. Per problem, interleaved in one process:

Ours: MotionPlanner.plan() with KTO's terms (collision as a constraint, smoothness, the terminal
position; the time-optimal retiming under the joint velocity and acceleration limits, without the
approach speed limit, which KTO does not have; the shipped setting's durations are printed too);
its time is the whole plan() call. The same with the unfold waypoint first from tucked
(direct_first_for_empty_hand=False, the planner before that option) is summed on one line.

Theirs: KTO (cubic B-spline, 10 control points) set up as Drake's examples do: start position and
zero velocity at s=0, a PositionConstraint for the gripper at the target (the same tolerance box)
and zero velocity at s=1, position, velocity AND acceleration bounds (the Fetch's limits, the same
ours is retimed under), duration in [0.5, 10] s, duration and path-length costs,
MinimumDistanceLowerBoundConstraint with the same margin and influence distance at 25 evenly
spaced s, initial guess the straight joint-space line to a collision-free IK solution at the
target (that IK is counted in its time; seeded at the ready pose from tucked, as ours is). Same
planning plant and scene, SNOPT with our tolerances.

Both are checked on the same dense grid in the same context (every object in full): success =
solver/plan success, clearance >= 0 and terminal error <= 1 cm. Printed per problem and in total:
CPU time (process time) ratio, motion duration ratio, minimum clearance ("clear"), the same without
the hand's pairs while it is within ARRIVAL of its start or end point ("held": what the clearance margin,
PlannerOptions.clearance_margin, asks of a plan), the gripper's path length over the straight line,
and its peak height above the higher of its start and end.
Then the default scenario is simulated with the measured planning latency and the reaction time
of each of its replans is printed.

Run:  python benchmarks/bench_planning.py [--repeats 1] [--no-scenario]
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.inverse_kinematics import (
    InverseKinematics,
    MinimumDistanceLowerBoundConstraint,
    PositionConstraint,
)
from pydrake.planning import KinematicTrajectoryOptimization
from pydrake.solvers import SnoptSolver, SolverOptions
from pydrake.trajectories import BsplineTrajectory

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.fetch import TUCKED_ARM_POSITIONS
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.world import RobotState, World, WorldObject

READY = np.array([0.22, -0.75, -0.89, 1.22, -0.31, 1.68, 0.04])
"""The tests' ready pose [rad]: gripper_link at about (0.46, -0.26, 0.99) m, clear of everything."""
ARRIVAL = 0.1
"""Within this distance of its start or end point [m] the hand's own pairs are not held to the
margin (planning.checks.HAND_ARRIVAL)."""
STARTS = {"ready": READY, "tucked": TUCKED_ARM_POSITIONS}
TARGETS = np.array(
    [
        [0.80, 0.15, 0.80],
        [0.80, -0.25, 0.80],
        [0.70, 0.30, 0.85],
        [0.90, 0.00, 0.92],
        [0.60, -0.35, 0.82],
        [0.75, 0.05, 1.02],
        [0.85, -0.10, 0.84],
    ]
)
"""gripper_link targets [m]: 8-30 cm above the table top (0.72 m), around the box."""


def make_world() -> World:
    def box(name, category, size, xyz):
        return WorldObject(name, category, "white", np.array(size, float), RigidTransform(xyz))

    objects = (
        box("table", "table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36]),
        box("obstacle", "box", [0.08, 0.08, 0.26], [0.65, -0.05, 0.85]),
    )
    robot = RobotState(q=READY, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2)
    return World(objects=objects, robot=robot)


def path_shape(model: PlanningModel, positions: np.ndarray) -> tuple[float, float]:
    """(gripper path length / straight line, peak height above the higher end [m])."""
    p = model.kinematics.forward(positions).p_WG
    length = float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1)))
    straight = float(np.linalg.norm(p[-1] - p[0]))
    return length / max(straight, 1e-9), float(p[:, 2].max() - max(p[0, 2], p[-1, 2]))


def dense_check(model, context, positions, target) -> dict:
    """The clearance of every pair, and that of every pair but the hand's within ARRIVAL of the
    end point (where a grasp or a placement would close in), on the same samples."""
    clearance, _ = model.min_clearances(context, positions, 0.1)
    p_WG = model.kinematics.forward(positions).p_WG
    arriving = np.minimum(*(np.linalg.norm(p_WG - p, axis=1) for p in (p_WG[0], p_WG[-1]))) <= ARRIVAL
    apart, _ = model.min_clearances(context, positions, 0.1, lambda s, pair: arriving[s] and model.is_hand_pair(pair))
    error = float(np.linalg.norm(p_WG[-1] - target))
    ratio, peak = path_shape(model, positions)
    return {
        "clearance": float(clearance.min()),
        "margin_clearance": float(apart.min()),
        "error": error,
        "path_ratio": ratio,
        "peak": peak,
    }


def solve_kto(model, context, start, target, options: PlannerOptions) -> dict:
    started = time.process_time()
    plant, plant_context = model.plant, context.plant_context
    world_frame = plant.world_frame()
    tolerance = 0.1 * options.target_tolerance
    margin, influence = options.collision_margin, options.influence_distance_offset
    ik = InverseKinematics(plant, plant_context, with_joint_limits=True)
    ik.AddPositionConstraint(model.gripper_frame, np.zeros(3), world_frame, target - tolerance, target + tolerance)
    ik.AddMinimumDistanceLowerBoundConstraint(margin, influence)
    ik.get_mutable_prog().AddQuadraticErrorCost(0.1 * np.eye(7), start, ik.q())
    seed = READY if start is TUCKED_ARM_POSITIONS else start
    q_goal = SnoptSolver().Solve(ik.prog(), seed, None).GetSolution(ik.q())

    num_control_points = 10
    trajopt = KinematicTrajectoryOptimization(7, num_control_points, 4, 2.0)
    prog = trajopt.get_mutable_prog()
    trajopt.AddDurationCost(1.0)
    trajopt.AddPathLengthCost(1.0)
    lower = np.where(np.isfinite(model.position_lower), model.position_lower, -2 * np.pi)
    upper = np.where(np.isfinite(model.position_upper), model.position_upper, 2 * np.pi)
    trajopt.AddPositionBounds(lower, upper)
    trajopt.AddVelocityBounds(-model.velocity_upper, model.velocity_upper)
    trajopt.AddAccelerationBounds(-model.acceleration_upper, model.acceleration_upper)
    trajopt.AddDurationConstraint(0.5, 10.0)
    trajopt.AddPathPositionConstraint(start, start, 0.0)
    trajopt.AddPathVelocityConstraint(np.zeros(7), np.zeros(7), 0.0)
    goal = PositionConstraint(
        plant,
        world_frame,
        target - tolerance,
        target + tolerance,
        model.gripper_frame,
        np.zeros(3),
        plant_context,
    )
    trajopt.AddPathPositionConstraint(goal, 1.0)
    trajopt.AddPathVelocityConstraint(np.zeros(7), np.zeros(7), 1.0)
    collision = MinimumDistanceLowerBoundConstraint(plant, margin, plant_context, None, influence)
    for s in np.linspace(0.0, 1.0, 25):
        trajopt.AddPathPositionConstraint(collision, s)
    trajopt.SetInitialGuess(BsplineTrajectory(trajopt.basis(), np.linspace(start, q_goal, num_control_points).T))
    solver_options = SolverOptions()
    solver_options.SetOption(SnoptSolver.id(), "Major optimality tolerance", options.optimality_tolerance)
    solver_options.SetOption(SnoptSolver.id(), "Major feasibility tolerance", options.feasibility_tolerance)
    result = SnoptSolver().Solve(prog, None, solver_options)
    elapsed = time.process_time() - started
    trajectory = trajopt.ReconstructTrajectory(result)
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), 400)
    positions = np.array([trajectory.value(t).ravel() for t in times])
    return {
        "time": elapsed,
        "solved": result.is_success(),
        "duration": trajectory.end_time() - trajectory.start_time(),
        **dense_check(model, context, positions, target),
    }


def solve_ours(planner: MotionPlanner, world, start, target, check_model, check_context) -> dict:
    H = CostParameters(collision_weight=1.0, smoothness_weight=1.0, position_weight=1.0, target_position=target)
    started = time.process_time()
    result = planner.plan(world, H, start, np.zeros(7), None)
    elapsed = time.process_time() - started
    trajectory = result.trajectory
    positions = trajectory.value(np.linspace(0.0, trajectory.duration(), 400))
    return {
        "time": elapsed,
        "solved": result.success,
        "duration": trajectory.duration(),
        "start": result.start,
        **dense_check(check_model, check_context, positions, target),
    }


def ok(run: dict) -> bool:
    return bool(run["solved"]) and run["clearance"] >= 0 and run["error"] <= 0.01


def reaction_times() -> None:
    from dgg_drake import paths
    from dgg_drake.scenario import LoadScenario
    from dgg_drake.simulation import RunScenario

    report = RunScenario(LoadScenario(filename=paths.DEFAULT_SCENARIO)).report
    print(
        f"\nin-simulation replans of {paths.DEFAULT_SCENARIO.name} (measured latency): "
        f"success {report['success']}, collisions {report['collisions']}"
    )
    for event in report["events"]:
        print(
            f"  t={event['time']:5.2f} s  {event['text']!r:36s} planning {event['planning_ms'] or 0:7.1f} ms"
            f"  reaction {event['reaction_s'] if event['reaction_s'] is not None else float('nan'):.3f} s"
        )
    for plan in report["plans"]:
        reaction = (plan["effective_time"] - plan["time"]) if plan["effective_time"] is not None else float("nan")
        print(
            f"  plan {plan['sequence']}: requested t={plan['time']:.3f} s, planning {plan['planning_ms']:.1f} ms,"
            f" in effect after {reaction:.3f} s"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=1, help="runs per problem (median time)")
    parser.add_argument("--no-scenario", action="store_true", help="skip the simulated replans")
    args = parser.parse_args()

    world = make_world()
    options = PlannerOptions()
    planner = MotionPlanner(world, options)
    # The same limits as KTO's: without the approach speed limit of the last 10 cm (as shipped).
    free_planner = MotionPlanner(world, dataclasses.replace(options, approach_speed=None))
    # As before "direct first for an empty hand": the unfold waypoint first from tucked.
    # The path optimised over its whole nominal duration before the retiming (before the ninth
    # session, which ships 0.6 away from folded starts).
    long_planner = MotionPlanner(world, dataclasses.replace(options, approach_speed=None, path_duration_factor=1.0))
    waypoint_planner = MotionPlanner(
        world, dataclasses.replace(options, approach_speed=None, direct_first_for_empty_hand=False)
    )
    check_model = PlanningModel(world, options.finger_position)
    check_context = check_model.create_context()
    print(
        f"{'problem':30s} {'ours ms':>8s} {'KTO ms':>8s} {'cpu':>5s} {'ours T':>7s} {'KTO T':>6s} "
        f"{'T':>5s} {'ok':>5s} {'clear mm':>13s} {'held mm':>13s} {'path/line':>10s} {'peak cm':>11s}"
    )
    rows, shipped_durations, waypoint_rows, long_rows = [], [], [], []
    for start_name, start in STARTS.items():
        for target in TARGETS:
            # KTO checks its whole path in one context: every object in full ("transit").
            check_model.configure(check_context, world, start, None, target, options.collision_margin)
            solve_ours(planner, world, start, target, check_model, check_context)  # warm-up
            ours, theirs, shipped, waypoint, long = [], [], [], [], []
            for _ in range(args.repeats):
                ours.append(solve_ours(free_planner, world, start, target, check_model, check_context))
                shipped.append(solve_ours(planner, world, start, target, check_model, check_context))
                waypoint.append(solve_ours(waypoint_planner, world, start, target, check_model, check_context))
                long.append(solve_ours(long_planner, world, start, target, check_model, check_context))
                theirs.append(solve_kto(check_model, check_context, start, target, options))
            o, k = ours[-1], theirs[-1]
            shipped_durations.append(shipped[-1]["duration"] / k["duration"])
            waypoint_rows.append((statistics.median(r["time"] for r in waypoint), waypoint[-1]))
            long_rows.append((statistics.median(r["time"] for r in long), long[-1]))
            o_time = statistics.median(r["time"] for r in ours)
            k_time = statistics.median(r["time"] for r in theirs)
            rows.append((o_time, k_time, o, k))
            name = f"{start_name} -> {np.round(target, 2).tolist()}"
            print(
                f"{name:30s} {1e3 * o_time:8.1f} {1e3 * k_time:8.1f} {o_time / k_time:5.2f} "
                f"{o['duration']:7.2f} {k['duration']:6.2f} {o['duration'] / k['duration']:5.2f} "
                f"{'Y' if ok(o) else 'n'}/{'Y' if ok(k) else 'n':3s} "
                f"{1e3 * o['clearance']:+6.1f}/{1e3 * k['clearance']:+6.1f} "
                f"{1e3 * o['margin_clearance']:+6.1f}/{1e3 * k['margin_clearance']:+6.1f} "
                f"{o['path_ratio']:4.2f}/{k['path_ratio']:4.2f} "
                f"{1e2 * o['peak']:5.1f}/{1e2 * k['peak']:5.1f}"
            )
    both = [(o_t, k_t, o, k) for o_t, k_t, o, k in rows if ok(o) and ok(k)]
    print(f"\nsolved: ours {sum(ok(r[2]) for r in rows)}/{len(rows)}, KTO {sum(ok(r[3]) for r in rows)}/{len(rows)}")
    print(
        f"total CPU time ratio ours/KTO: {sum(r[0] for r in rows) / sum(r[1] for r in rows):.2f} "
        f"(median per problem {statistics.median(r[0] / r[1] for r in rows):.2f})"
    )
    if both:
        print(
            f"motion duration ratio ours/KTO on the {len(both)} both solved: total "
            f"{sum(r[2]['duration'] for r in both) / sum(r[3]['duration'] for r in both):.2f}, "
            f"median {statistics.median(r[2]['duration'] / r[3]['duration'] for r in both):.2f}, "
            f"max {max(r[2]['duration'] / r[3]['duration'] for r in both):.2f}"
        )
    for label, variant in (
        ("with the unfold waypoint first from tucked (before 'direct first for an empty hand')", waypoint_rows),
        ("with the path optimised over its whole nominal duration (path_duration_factor=1.0)", long_rows),
    ):
        both_solved = [(v, r[3]) for (_, v), r in zip(variant, rows) if ok(v) and ok(r[3])]
        print(
            f"{label}: solved {sum(ok(v) for _, v in variant)}/{len(rows)}, CPU time ratio "
            f"{sum(t for t, _ in variant) / sum(r[1] for r in rows):.2f}, duration ratio on the "
            f"{len(both_solved)} both solved: total "
            f"{sum(v['duration'] for v, _ in both_solved) / sum(k['duration'] for _, k in both_solved):.2f}, "
            f"median {statistics.median(v['duration'] / k['duration'] for v, k in both_solved):.2f}"
        )
    print(
        f"with the shipped approach speed limit (0.2 m/s over the last 10 cm): duration ratio "
        f"median {statistics.median(shipped_durations):.2f}, max {max(shipped_durations):.2f}"
    )
    print(
        f"min clearance: ours {1e3 * min(r[2]['clearance'] for r in rows):+.1f} mm, "
        f"KTO {1e3 * min(r[3]['clearance'] for r in rows):+.1f} mm; "
        f"path/line ours max {max(r[2]['path_ratio'] for r in rows):.2f}, "
        f"peak height ours max {1e2 * max(r[2]['peak'] for r in rows):.1f} cm"
    )
    margin = options.clearance_margin
    held = [(r[2]["margin_clearance"], r[3]["margin_clearance"]) for r in rows]
    print(
        f"below the clearance margin ({1e3 * margin:g} mm; every pair but the hand's within "
        f"{1e2 * ARRIVAL:g} cm of its start or end point): ours {sum(o < margin for o, _ in held)}/{len(rows)}, "
        f"KTO {sum(k < margin for _, k in held)}/{len(rows)}; closest ours {1e3 * min(o for o, _ in held):+.1f} mm, "
        f"KTO {1e3 * min(k for _, k in held):+.1f} mm"
    )
    if not args.no_scenario:
        reaction_times()


if __name__ == "__main__":
    main()
