"""Planning speed: our MotionPlanner (all terms) vs Drake's KinematicTrajectoryOptimization (KTO).

The problem is the paper's kind of reach: the Fetch starts at a ready pose with the gripper above
the front edge of a table, the target is 8 cm above the table top on the far side, and one box
stands on the table in the straight path (it blocks the straight line between the gripper and
the target).

Ours: MotionPlanner.plan() with collision (constraint mode), smoothness, position (+ terminal),
orientation, up-vector, speed and repulsion terms all active; the time is the whole plan() call
(scene configuration, IK goal, duration, solve, dense final checks). Also with KTO's terms only
(collision, smoothness, position): the like-for-like comparison.

Theirs: KinematicTrajectoryOptimization (cubic B-spline, 10 control points), set up the way Drake's
examples do: start position and zero velocity at s=0, a PositionConstraint for the gripper at the
target (same tolerance box) and zero velocity at s=1, position and velocity bounds, duration in
[0.5, 10] s, duration and path-length costs, MinimumDistanceLowerBoundConstraint with the same
margin and influence distance at 25 evenly spaced s, initial guess the straight joint-space line to
an IK solution at the target (that IK solve is counted in its time). It uses the same planning plant
and scene (same filters, same lowered table top) and SNOPT, once with the same options as ours
(PlannerOptions' optimality and feasibility tolerances) and once with SNOPT's defaults.

Both results are checked on the same dense grid (clearance, terminal error).

Run:  /work/venv/bin/python benchmarks/bench_planning.py [--repeats 15] [--variants]
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.inverse_kinematics import (
    InverseKinematics,
    MinimumDistanceLowerBoundConstraint,
    PositionConstraint,
)
from pydrake.planning import KinematicTrajectoryOptimization
from pydrake.solvers import SnoptSolver, SolverOptions
from pydrake.trajectories import BsplineTrajectory

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.world import RobotState, World, WorldObject

READY = np.array([0.22, -0.75, -0.89, 1.22, -0.31, 1.68, 0.04])
"""Ready pose [rad]: gripper_link at about (0.46, -0.26, 0.99) m, 5 cm from everything."""
TARGET = np.array([0.80, 0.15, 0.80])
"""gripper_link target [m]: 8 cm above the table top (0.72 m)."""


def make_world() -> World:
    def box(name, category, size, xyz):
        return WorldObject(name, category, "white", np.array(size, float), RigidTransform(xyz))

    objects = (
        box("table", "table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36]),
        box("obstacle", "box", [0.08, 0.08, 0.26], [0.65, -0.05, 0.85]),
    )
    robot = RobotState(q=READY, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2)
    return World(objects=objects, robot=robot)


def all_terms_parameters() -> CostParameters:
    quaternion = RotationMatrix(RollPitchYaw(0.0, 0.5, 0.0)).ToQuaternion()
    return CostParameters(
        collision_weight=1.0,
        smoothness_weight=1.0,
        position_weight=1.0,
        target_position=TARGET,
        orientation_weight=0.2,
        target_orientation=[quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z()],
        upvector_weight=0.5,
        target_upvector=[0.0, 0.0, 1.0],
        speed_weight=1.0,
        target_velocity=[0.0, 0.0, 0.0],
        repulsion_weight=0.5,
        repulsion_constant=10.0,
        repulsion_sources=[[0.65, -0.05, 1.0]],
    )


def dense_check(model: PlanningModel, context, positions: np.ndarray) -> tuple[float, float]:
    """(min clearance [m], terminal error [m]) of a (m, 7) dense path."""
    clearance, _ = model.min_clearances(context, positions, 0.1)
    error = float(np.linalg.norm(model.kinematics.forward(positions[-1:]).p_WG[0] - TARGET))
    return float(clearance.min()), error


def solve_kto(
    model: PlanningModel, context, margin: float, influence: float, tolerance: float, solver_options
) -> dict:
    started = time.perf_counter()
    plant, plant_context = model.plant, context.plant_context
    world_frame = plant.world_frame()
    ik = InverseKinematics(plant, plant_context, with_joint_limits=True)
    ik.AddPositionConstraint(
        model.gripper_frame, np.zeros(3), world_frame, TARGET - tolerance, TARGET + tolerance
    )
    ik.AddMinimumDistanceLowerBoundConstraint(margin, influence)
    ik.get_mutable_prog().AddQuadraticErrorCost(0.1 * np.eye(7), READY, ik.q())
    q_goal = SnoptSolver().Solve(ik.prog(), READY, None).GetSolution(ik.q())

    num_control_points = 10
    trajopt = KinematicTrajectoryOptimization(7, num_control_points, 4, 2.0)
    prog = trajopt.get_mutable_prog()
    trajopt.AddDurationCost(1.0)
    trajopt.AddPathLengthCost(1.0)
    lower = np.where(np.isfinite(model.position_lower), model.position_lower, -2 * np.pi)
    upper = np.where(np.isfinite(model.position_upper), model.position_upper, 2 * np.pi)
    trajopt.AddPositionBounds(lower, upper)
    trajopt.AddVelocityBounds(-model.velocity_upper, model.velocity_upper)
    trajopt.AddDurationConstraint(0.5, 10.0)
    trajopt.AddPathPositionConstraint(READY, READY, 0.0)
    trajopt.AddPathVelocityConstraint(np.zeros(7), np.zeros(7), 0.0)
    goal = PositionConstraint(
        plant,
        world_frame,
        TARGET - tolerance,
        TARGET + tolerance,
        model.gripper_frame,
        np.zeros(3),
        plant_context,
    )
    trajopt.AddPathPositionConstraint(goal, 1.0)
    trajopt.AddPathVelocityConstraint(np.zeros(7), np.zeros(7), 1.0)
    collision = MinimumDistanceLowerBoundConstraint(plant, margin, plant_context, None, influence)
    for s in np.linspace(0.0, 1.0, 25):
        trajopt.AddPathPositionConstraint(collision, s)
    trajopt.SetInitialGuess(
        BsplineTrajectory(trajopt.basis(), np.linspace(READY, q_goal, num_control_points).T)
    )
    result = SnoptSolver().Solve(prog, None, solver_options)
    elapsed = time.perf_counter() - started
    trajectory = trajopt.ReconstructTrajectory(result)
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), 200)
    positions = np.array([trajectory.value(t).ravel() for t in times])
    clearance, error = dense_check(model, context, positions)
    return {
        "time": elapsed,
        "solver_success": result.is_success(),
        "clearance": clearance,
        "error": error,
        "duration": trajectory.end_time() - trajectory.start_time(),
    }


def solve_ours(planner: MotionPlanner, world: World, H: CostParameters) -> dict:
    result = planner.plan(world, H, READY, np.zeros(7), None)
    trajectory = result.trajectory
    times = np.linspace(0.0, trajectory.duration(), 200)
    clearance, error = dense_check(planner.model, planner.context, trajectory.value(times))
    return {
        "time": result.solve_time,
        "solver_success": result.success,
        "clearance": clearance,
        "error": error,
        "duration": trajectory.duration(),
        "start": result.start,
        "message": result.message,
    }


def summarise(name: str, runs: list[dict]) -> float:
    times = [1e3 * r["time"] for r in runs]
    median = statistics.median(times)
    ok = sum(bool(r["solver_success"]) and r["clearance"] >= 0 and r["error"] <= 0.01 for r in runs)
    last = runs[-1]
    print(
        f"{name:44s} median {median:7.1f} ms  (min {min(times):6.1f}, max {max(times):6.1f})  "
        f"ok {ok}/{len(runs)}  clearance {last['clearance']:+.4f} m  "
        f"terminal error {last['error']:.4f} m  "
        f"T {last['duration']:.2f} s"
    )
    return median


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument(
        "--variants", action="store_true", help="also time penalty mode, IPOPT, all starts"
    )
    args = parser.parse_args()

    world = make_world()
    H = all_terms_parameters()
    # KTO's terms: reach the target without collision along a short, smooth path.
    H_kto_terms = dataclasses.replace(
        H, orientation_weight=0.0, upvector_weight=0.0, speed_weight=0.0, repulsion_weight=0.0
    )
    options = PlannerOptions()
    planner = MotionPlanner(world, options)
    solve_ours(planner, world, H)  # warm-up (first-call allocations)
    solve_ours(planner, world, H_kto_terms)

    kto_model = PlanningModel(world, options.finger_position)
    kto_context = kto_model.create_context()
    # KTO checks its whole path in one context: every object in full ("transit"), which is what
    # the planner uses for the middle of a motion; the target is 8 cm above the table top.
    kto_model.configure(kto_context, world, READY, None, TARGET, options.collision_margin)
    tolerance = 0.1 * options.target_tolerance

    print(
        f"reach with obstacle: start {READY.tolist()}, target {TARGET.tolist()}, "
        f"{args.repeats} runs each"
    )
    # Interleave the runs so that machine load affects all alike.
    ours, ours_kto_terms, theirs, theirs_default = [], [], [], []
    kto_arguments = (
        kto_model,
        kto_context,
        options.collision_margin,
        options.influence_distance_offset,
        tolerance,
    )
    for _ in range(args.repeats):
        ours.append(solve_ours(planner, world, H))
        ours_kto_terms.append(solve_ours(planner, world, H_kto_terms))
        theirs.append(solve_kto(*kto_arguments, planner.solver_options))
        theirs_default.append(solve_kto(*kto_arguments, SolverOptions()))
    ours_median = summarise("ours (MotionPlanner, all 7 terms, SNOPT)", ours)
    same_terms_median = summarise("ours, KTO's terms only", ours_kto_terms)
    kto_median = summarise("Drake KTO, same SNOPT options as ours", theirs)
    kto_default_median = summarise("Drake KTO, SNOPT's default options", theirs_default)
    print(
        f"ratio ours / KTO (same options): {same_terms_median / kto_median:.2f} with KTO's terms, "
        f"{ours_median / kto_median:.2f} with all 7 terms; against KTO with SNOPT defaults: "
        f"{same_terms_median / kto_default_median:.2f} and "
        f"{ours_median / kto_default_median:.2f}   winning start: {ours[-1]['start']}"
    )

    if args.variants:
        variants = {
            "ours, collision as Python penalty": PlannerOptions(collision_mode="penalty"),
            "ours, IPOPT": PlannerOptions(solver="ipopt"),
            "ours, all starts (no early stop)": PlannerOptions(stop_at_first_success=False),
            "ours, 4 segments": PlannerOptions(num_segments=4),
        }
        for name, variant in variants.items():
            variant_planner = MotionPlanner(world, variant)
            solve_ours(variant_planner, world, H)
            summarise(
                name,
                [solve_ours(variant_planner, world, H) for _ in range(max(3, args.repeats // 3))],
            )


if __name__ == "__main__":
    main()
