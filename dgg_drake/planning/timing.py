"""Time-optimal retiming of an optimised path under the robot's limits, with Drake's Toppra.

The trajectory optimiser fixes a duration before it solves (an estimate from the straight-line
distance) and shapes the path within it; the path is then traversed as fast as the joint velocity
and acceleration limits allow (TOPP-RA: Pham and Pham, "A new approach to Time-Optimal Path
Parameterization based on Reachability Analysis", IEEE T-RO 2018, as implemented in
pydrake.multibody.optimization.Toppra). "Slowly" stays an upper bound: the gripper's translational
speed is capped by H.max_speed along the whole path, or only where the gripper is inside the speed
zone when one is set.

The path is the optimised HermiteTrajectory with its own time as the path parameter s, so a plan
that starts moving (a replan, v0 != 0) starts with s' = 1: the retimed trajectory keeps v0 exactly.
The retimed path q(s(t)) is sampled back into a HermiteTrajectory (q and q' at the time of every
Toppra gridpoint), which the rest of the system (splicing, warm starts, the tracker) uses.

Toppra bounds q'' = q_s s'' + q_ss s'^2 at its gridpoints, with q_ss from one side of each. The
optimised path is C1, so q_ss jumps at its knots: each interior knot gets a gridpoint just before
and one just after it, or the side that was not looked at goes past the acceleration limit
(measured: 1.12 x the limit of joint 3, from the tucked pose). The resampled cubics then stay
within the limits but for a resampling error; a plan from rest is stretched uniformly in time by
whatever that error is (`limit_excess`), so the trajectory it returns is within them everywhere.
"""

from __future__ import annotations

import contextlib
import functools
import itertools
import logging
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.optimization import CalcGridPointsOptions, Toppra
from pydrake.trajectories import PiecewisePolynomial

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.trajectory import HermiteTrajectory

LIMIT_FRACTION = 0.9
"""Toppra gets this fraction of the joint velocity and acceleration limits, and of the asked
gripper speed: the tracking controller's lag stays within the limits (with 0.97 of them, the hand
arriving at a grasp beside a plate pushed it 23 mm: pick_blue_next_to_plate_in_clutter)."""
GRID_POINTS = 100
"""Toppra's gridpoints along the path (and the knots, with their sides)."""
KNOT_SIDE_OFFSET = 1e-4
"""The gridpoints on either side of an interior knot of the path are this far from it [s of the
path parameter]."""
MOVING_START_SPEED = 1e-3
"""A start faster than this [rad/s] keeps its velocity (s' = 1 at the start); slower is at rest."""
UNCAPPED_SPEED = 100.0
"""The gripper speed "limit" outside a speed zone [m/s] (no cap)."""
BRAKING_DECELERATION = 1.0
"""A moving hand faster than a speed cap slows to it at this gripper deceleration [m/s^2]."""
SLOW_NEAR_DISTANCE = 0.2
"""'Slowly' (without a speed zone) caps the gripper where it is this close to an object [m]:
around the ready pose, 0.18 m over the table, and everything below it; not the tucked pose
(0.54 m from the table) nor most of the unfold from it."""
APPROACH_RADIUS = 0.10
"""The last part of a motion, where the gripper is this close to where it ends [m], ..."""
APPROACH_SPEED = 0.2
"""... is approached at most at this gripper speed [m/s] by default (PlannerOptions)."""


@dataclass(frozen=True)
class Retimed:
    """A retimed trajectory and where on it the original times went.

    Attributes:
        trajectory: The HermiteTrajectory, local times from 0.
        path_times: (original times, new times), increasing: np.interp(t, *path_times) is the
            new time at which the path reaches the point the original reached at t.
    """

    trajectory: HermiteTrajectory
    path_times: tuple


def retime_to_limits(
    model,
    trajectory: HermiteTrajectory,
    H: CostParameters,
    v0,
    *,
    min_duration: float = 0.0,
    approach_speed: float | None = APPROACH_SPEED,
    slow_near=None,
) -> Retimed | None:
    """The path of `trajectory`, traversed as fast as the limits allow.

    Args:
        model: The PlanningModel (its plant's q is the arm; its limits and gripper frame are used).
        trajectory: The optimised trajectory, local times from 0, ending at rest.
        H: The cost parameters: a speed term (speed_weight > 0) caps the gripper's speed at
            LIMIT_FRACTION x H.max_speed, inside the speed zone only when speed_zone_radius > 0.
        v0: (7,) the start velocity [rad/s] (the trajectory's q'(0)).
        min_duration: The retimed trajectory lasts at least this long [s] (it is stretched
            uniformly if shorter; a stretch slows every joint, so the limits still hold).
        approach_speed: The gripper's speed limit within APPROACH_RADIUS of the end [m/s], or
            None for no such limit.
        slow_near: The scene's objects (world.WorldObject boxes): "slowly" without a speed zone
            caps the gripper only within SLOW_NEAR_DISTANCE of one of them (the task, not an
            unfold far from everything); None: everywhere. A speed zone centred on one of them
            also holds within (radius - half its width) of its box.

    Returns:
        The Retimed trajectory (local times from 0), or None when Toppra finds no
        parameterisation (e.g. the start velocity cannot be kept within the limits).
    """
    path = trajectory.to_piecewise_polynomial(0.0)
    end = trajectory.duration()
    options = CalcGridPointsOptions()
    options.max_seg_length = end / GRID_POINTS
    options.min_points = GRID_POINTS
    # The path's own knots are gridpoints too, with one on either side of each interior one:
    # q_ss jumps there (the cubics are C1), so both sides are bounded and the resampled
    # trajectory has knots there to follow the jump.
    inner = trajectory.times[1:-1]
    gridpoints = np.union1d(
        Toppra.CalcGridPoints(path, options).ravel(),
        np.concatenate([trajectory.times, inner - KNOT_SIDE_OFFSET, inner + KNOT_SIDE_OFFSET]),
    )
    # Drake's Toppra sometimes finds no parameterisation of a path that has one ("failed to find
    # the maximum path acceleration at knot k", RobotLocomotion/drake#20619; measured from the
    # tucked pose at every limit fraction and grid tried), and whether it does depends on the
    # grid. The path reversed, on Toppra's own grid of it, timed from its end and read backwards,
    # is tried second (the measured one is then parameterised); the stretch below keeps the
    # limits where its grid leaves the knots' sides unbounded. Built only when it is tried.

    @functools.cache
    def attempt(reverse: bool):
        if not reverse:
            return path, gridpoints
        reversed_path = _reversed(path, end)
        return reversed_path, Toppra.CalcGridPoints(reversed_path, options).ravel()

    moving = float(np.max(np.abs(v0))) > MOVING_START_SPEED
    start_speed = 0.0
    if moving:
        start = model.kinematics.forward(np.atleast_2d(trajectory.value(0.0)))
        start_speed = float(np.linalg.norm(start.translational_velocity(np.asarray(v0)[None])[0]))

    def speed_limits(grid, reverse):
        s = end - grid[::-1] if reverse else grid
        limits = _gripper_speed_limits(model, trajectory, s, H, approach_speed, start_speed, slow_near)
        return None if limits is None else (limits[::-1] if reverse else limits)

    # A moving start whose velocity is not controllable within LIMIT_FRACTION of the limits (the
    # running plan was near them) is tried again with the full limits.
    fractions = (LIMIT_FRACTION, 1.0) if moving else (LIMIT_FRACTION,)
    for fraction, reverse in itertools.product(fractions, (False, True)):
        timed, grid = attempt(reverse)
        law = _time_law(model, timed, grid, speed_limits(grid, reverse), fraction, 1.0 if moving else 0.0, reverse)
        if law is not None:
            break
    else:
        return None
    times, s_values, s_rates = law
    positions = path.vector_values(s_values).T
    velocities = (path.derivative(1).vector_values(s_values) * s_rates).T
    velocities[-1] = 0.0
    if moving:
        velocities[0] = v0
    result = HermiteTrajectory(times - times[0], positions, velocities)
    stretch = 1.0
    if not moving:
        stretch = max(limit_excess(model, result), min_duration / result.duration(), 1.0)
        result = result.time_scaled(stretch)
    return Retimed(result, (s_values, stretch * (times - times[0])))


def _time_law(model, path, gridpoints, speed_limits, fraction: float, start_rate: float, reverse: bool):
    """Toppra's time law of `path` under `fraction` x the joint limits and the gripper speed
    limits (at the gridpoints, or None), from s' = start_rate to rest: (times, s, s') at its
    breaks, or None when it finds none. `reverse`: `path` is the path reversed (`_reversed`),
    timed from rest to s' = start_rate and returned as the law of the path itself."""
    toppra = Toppra(path, model.plant, gridpoints)
    velocity = fraction * np.asarray(model.velocity_upper, dtype=float)
    acceleration = fraction * np.asarray(model.acceleration_upper, dtype=float)
    toppra.AddJointVelocityLimit(-velocity, velocity)
    toppra.AddJointAccelerationLimit(-acceleration, acceleration)
    if speed_limits is not None:
        limits = PiecewisePolynomial.ZeroOrderHold(np.asarray(gridpoints, dtype=float), speed_limits.reshape(1, -1))
        toppra.AddFrameTranslationalSpeedLimit(model.gripper_frame, limits)
    with _drake_log_quiet():  # no parameterisation is an answer (None), handled by the caller
        s_of_t = toppra.SolvePathParameterization(*((0.0, start_rate) if reverse else (start_rate, 0.0)))
    if s_of_t is None:
        return None
    # Knots at the parameterisation's breaks (its gridpoints), where s'' jumps: between them
    # q(s(t)) is smooth and the cubic through its values and derivatives follows it closely.
    times = np.asarray(s_of_t.get_segment_times(), dtype=float)
    s_values = s_of_t.vector_values(times).ravel()
    s_rates = s_of_t.derivative(1).vector_values(times).ravel()
    if reverse:  # s(t) = end - s_r(T - t), s'(t) = s_r'(T - t)
        end = float(gridpoints[-1])
        times, s_values, s_rates = times[-1] - times[::-1], end - s_values[::-1], s_rates[::-1]
    return times, s_values, s_rates


def _reversed(path: PiecewisePolynomial, end: float) -> PiecewisePolynomial:
    """path(end - s) as a cubic Hermite PiecewisePolynomial on [0, end]."""
    breaks = np.asarray(path.get_segment_times(), dtype=float)
    values = path.vector_values(breaks)
    slopes = path.derivative(1).vector_values(breaks)
    return PiecewisePolynomial.CubicHermite(end - breaks[::-1], values[:, ::-1], -slopes[:, ::-1])


def limit_excess(model, trajectory: HermiteTrajectory) -> float:
    """The factor by which `trajectory` must be stretched in time to stay within the joint
    velocity and acceleration limits everywhere (<= 1: it is within them): the largest of
    |q'| / v_max and sqrt(|q''| / a_max). q'' is linear on each segment, so its values at the
    segment ends are its extremes; q' is quadratic, sampled at 9 points per segment.

    Evaluated segment by segment from the cubic Hermite basis (a retimed plan has ~100-200
    knots: the dense sampling matrices of trajectory.hermite_sampling_matrices cost more than
    the arithmetic)."""
    positions, velocities = trajectory.positions, trajectory.velocities
    h = np.diff(trajectory.times)[:, None]  # (n, 1)
    rise = positions[1:] - positions[:-1]  # q_{j+1} - q_j, (n, d)
    start_velocity, end_velocity = velocities[:-1], velocities[1:]
    # q'' at s = 0 and s = 1 of each segment (s the segment's normalised time).
    accelerations = np.vstack(
        [
            6.0 * rise / h**2 - (4.0 * start_velocity + 2.0 * end_velocity) / h,
            -6.0 * rise / h**2 + (2.0 * start_velocity + 4.0 * end_velocity) / h,
        ]
    )
    s = np.linspace(0.0, 1.0, 9)[1:-1, None, None]  # (7, 1, 1)
    inner = (
        (6 * s - 6 * s**2) * (rise / h) + (3 * s**2 - 4 * s + 1) * start_velocity + (3 * s**2 - 2 * s) * end_velocity
    )
    velocity = max(
        float(np.max(np.abs(velocities) / model.velocity_upper)),
        float(np.max(np.abs(inner) / model.velocity_upper)),
    )
    acceleration = float(np.max(np.abs(accelerations) / model.acceleration_upper))
    return max(velocity, np.sqrt(acceleration))


def _gripper_speed_limits(
    model,
    trajectory,
    gridpoints,
    H: CostParameters,
    approach_speed,
    start_speed: float = 0.0,
    slow_near=None,
):
    """The gripper's speed limit at each gridpoint (an array) [m/s], or None for no limit.

    "Slowly" (a speed term) caps it at LIMIT_FRACTION x H.max_speed, along the whole path or only
    inside the speed zone when one is set; and within APPROACH_RADIUS of the path's end the
    gripper approaches at most at `approach_speed` (a grasp, a placement: what a person watching
    can still correct). A cap at a gridpoint also holds at its neighbours, so it holds as the
    gripper enters a zone.
    """
    q = trajectory.value(np.asarray(gridpoints))
    p_WG = model.kinematics.forward(q).p_WG
    limits = np.full(len(gridpoints), UNCAPPED_SPEED)
    if approach_speed is not None:
        near_end = np.linalg.norm(p_WG - p_WG[-1], axis=1) <= APPROACH_RADIUS
        limits[near_end] = approach_speed
    if H.speed_weight > 0:
        inside = np.ones(len(gridpoints), dtype=bool)
        if H.speed_zone_radius > 0:
            center = np.asarray(H.speed_zone_center, dtype=float)
            inside = np.linalg.norm(p_WG - center, axis=1) <= H.speed_zone_radius
            # A zone around an object (the person) holds around its whole box, not a sphere at
            # its centre: the mapper's radius is the zone's reach plus half the object's width.
            # (Measured from a random start: the hand 0.55 m under the person's centre, inside
            # 0.4 m of them, moved at 0.73 m/s outside the sphere.)
            for obj in slow_near or ():
                if np.linalg.norm(np.asarray(obj.position) - center) < 1e-6:
                    reach = H.speed_zone_radius - 0.5 * float(np.max(obj.size[:2]))
                    inside |= _distance_to_boxes(p_WG, [obj]) <= reach
        elif slow_near is not None:
            inside = _distance_to_boxes(p_WG, slow_near) <= SLOW_NEAR_DISTANCE
        limits[inside] = np.minimum(limits[inside], LIMIT_FRACTION * H.max_speed)
    padded = np.concatenate([[UNCAPPED_SPEED], limits, [UNCAPPED_SPEED]])
    limits = np.minimum(limits, np.minimum(padded[:-2], padded[2:]))
    if start_speed > 0:
        # A hand already moving faster than a cap cannot obey it at once (Toppra then finds no
        # parameterisation: "initial velocity not controllable"): the cap is reached by braking
        # at BRAKING_DECELERATION along the path.
        travelled = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p_WG, axis=0), axis=1))])
        braking = np.sqrt(np.maximum(0.0, start_speed**2 - 2.0 * BRAKING_DECELERATION * travelled))
        limits = np.maximum(limits, braking / LIMIT_FRACTION)
    if np.all(limits >= UNCAPPED_SPEED):
        return None
    return limits


def _distance_to_boxes(points, objects) -> np.ndarray:
    """(m,) distance [m] of each point (m, 3) to the nearest object box (0 inside one)."""
    nearest = np.full(len(points), np.inf)
    for obj in objects:
        X_OW = obj.X_WO.inverse()
        p_O = (X_OW.rotation().matrix() @ np.asarray(points).T).T + X_OW.translation()
        outside = np.maximum(np.abs(p_O) - 0.5 * np.asarray(obj.size), 0.0)
        nearest = np.minimum(nearest, np.linalg.norm(outside, axis=1))
    return nearest


@contextlib.contextmanager
def _drake_log_quiet():
    """Drake's log without its ERROR lines: Toppra logs one for every path it cannot parameterise
    ("Initial velocity not controllable"), which here is an answer the caller handles."""
    logger = logging.getLogger("drake")
    level = logger.level
    logger.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        logger.setLevel(level)
