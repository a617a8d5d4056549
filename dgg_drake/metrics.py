"""Whether a run did what its scenario `expect`s, and the paper's metrics (Sec. V-C).

The paper's metrics: success (every check holds), trajectory duration (from the first command to
the completion of the task), and a smoothness cost divided by that duration. Our smoothness measure
is the integral of the squared joint accelerations, sum_i int q_i''(t)^2 dt [rad^2/s^3], from the
logged joint velocities; divided by the duration it is the mean squared joint acceleration
[rad^2/s^4].

Every check says whether it was `tested`: a check the run never exercised (a speed zone the hand
never entered, "upright" with nothing held) is not a pass, and success needs every check tested.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.scenario import Scenario
from dgg_drake.world import World, WorldObject

REST_SPEED = 0.02
"""The end effector is at rest below this speed [m/s] (used to find when a task is complete)."""

SUPPORT_TOLERANCE = 0.015
"""An object rests on a support when its bottom is within this of the support's top [m]."""


def point_to_box_distance(p: np.ndarray, box: WorldObject) -> float:
    """Distance [m] from a world point to a box (0 inside)."""
    p_O = box.X_WO.inverse().multiply(np.asarray(p, dtype=float))
    excess = np.maximum(np.abs(p_O) - 0.5 * np.asarray(box.size), 0.0)
    return float(np.linalg.norm(excess))


def rests_on(obj: WorldObject, support: WorldObject) -> bool:
    """Whether `obj`'s centre is over `support`'s top face and its bottom lies on that face."""
    corners = support.corners()
    p = obj.position
    inside = (corners[:, 0].min() <= p[0] <= corners[:, 0].max()) and (
        corners[:, 1].min() <= p[1] <= corners[:, 1].max()
    )
    bottom = float(np.min(obj.corners()[:, 2]))
    return bool(inside and abs(bottom - support.top_z) <= SUPPORT_TOLERANCE)


INSIDE_TOLERANCE = 0.002
"""An object is within a container's walls when its box's corners are at most this [m] beyond them."""


def rests_inside(obj: WorldObject, container: WorldObject) -> bool:
    """Whether `obj` is in the open `container`: every corner of its box within the container's walls
    (its inner footprint) and its bottom on the container's floor."""
    if not container.is_container:
        return False
    corners_C = container.X_WO.inverse().multiply(obj.corners().T).T
    within = bool(np.all(np.abs(corners_C[:, :2]) <= 0.5 * container.inner_size[:2] + INSIDE_TOLERANCE))
    bottom = float(np.min(obj.corners()[:, 2]))
    return within and abs(bottom - container.floor_top_z) <= SUPPORT_TOLERANCE


DISTURB_DISTANCE = 0.02
"""An object moved farther than this [m] without being commanded was disturbed..."""
DISTURB_TILT_DEG = 10.0
"""... or one whose up axis turned more than this [deg]."""


def disturbed_objects(worlds: list[World]) -> list[str]:
    """The objects that end more than DISTURB_DISTANCE from where they started, or tilted more than
    DISTURB_TILT_DEG, without having been commanded (held by the gripper at any time of the run)."""
    commanded = {w.robot.holding for w in worlds} - {None}
    first, final = worlds[0], worlds[-1]
    out = []
    for obj in first.objects:
        if obj.name in commanded:
            continue
        end = final.object(obj.name)
        moved = float(np.linalg.norm(end.position - obj.position))
        z0, z1 = obj.X_WO.rotation().matrix()[:, 2], end.X_WO.rotation().matrix()[:, 2]
        tilt = float(np.degrees(np.arccos(np.clip(z0 @ z1, -1.0, 1.0))))
        if moved > DISTURB_DISTANCE or tilt > DISTURB_TILT_DEG:
            out.append(obj.name)
    return out


def completion_time(worlds: list[World]) -> float | None:
    """When the task was done: the earliest time after which what is held never changes again and
    the end effector stays at rest; None if the run ends moving."""
    final = worlds[-1]
    done = None
    for world in reversed(worlds):
        speed = np.linalg.norm(world.robot.V_WG[3:])
        if world.robot.holding != final.robot.holding or speed > REST_SPEED:
            break
        done = world.time
    return done


def smoothness_integral(worlds: list[World]) -> float:
    """sum_i int q_i''(t)^2 dt over the run, by finite differences of the logged velocities."""
    if len(worlds) < 2:
        return 0.0
    t = np.array([w.time for w in worlds])
    v = np.array([w.robot.v for w in worlds])
    a = np.diff(v, axis=0) / np.diff(t)[:, None]
    return float(np.sum(a**2 * np.diff(t)[:, None]))


def tilt_deg(world: World) -> float:
    """How far the held object's up axis (its z axis) is from pointing up [deg]: 180 upside down (a cup
    held upside down has spilled, however vertical its axis)."""
    z_axis = world.object(world.robot.holding).X_WO.rotation().matrix()[:, 2]
    return float(np.degrees(np.arccos(np.clip(z_axis[2], -1.0, 1.0))))


def speeds_in_zone(worlds: list[World], limit) -> list[float]:
    """The end effector's speeds [m/s] at the samples where it is inside the zone of a
    SpeedLimitExpectation (within `within_m` of the object `near`, or anywhere when near is None)."""
    return [
        float(np.linalg.norm(w.robot.V_WG[3:]))
        for w in worlds
        if limit.near is None or point_to_box_distance(w.robot.gripper_position, w.object(limit.near)) <= limit.within_m
    ]


def evaluate_expectations(
    scenario: Scenario, worlds: list[World], approach: dict, collisions: int, failed_grasps: list | None = None
) -> dict:
    """Checks every `expect` entry of the scenario against a run.

    Args:
        scenario: The scenario that was run.
        worlds: The World samples of the run, in time order.
        approach: object name -> closest distance of the end effector or held object to it [m]
            (ClearanceLog.end_effector_approach).
        collisions: Number of robot-object contacts of the run.
        failed_grasps: The objects of the grasps that found nothing between the fingers (None: the
            run cannot tell, kinematic objects).

    Returns:
        dict with `checks` (name -> {"ok": bool, "tested": bool, ...details}), `success` (every check
        tested and ok), `completion_time_s`,
        `duration_s` (first command to completion), `smoothness` (per second of duration).
    """
    e = scenario.expect
    final = worlds[-1]
    checks = {}
    if e.pick is not None:
        checks["pick"] = {"ok": final.robot.holding == e.pick.object, "holding": final.robot.holding}
    if e.place is not None:
        obj = final.object(e.place.object)
        ok = final.robot.holding != e.place.object
        detail = {"released": ok, "position": obj.position.tolist()}
        if e.place.on is not None:
            on = rests_on(obj, final.object(e.place.on))
            detail["on"] = on
            ok = ok and on
        if e.place.inside is not None:
            inside = rests_inside(obj, final.object(e.place.inside))
            detail["inside"] = inside
            ok = ok and inside
        if e.place.near is not None:
            distance = float(np.linalg.norm(obj.position[:2] - np.asarray(e.place.near)[:2]))
            detail["horizontal_distance_m"] = distance
            ok = ok and distance <= e.place.within_m
        checks["place"] = {"ok": bool(ok), **detail}
    if e.reach is not None:
        closest = min(float(np.linalg.norm(w.robot.gripper_position - e.reach.point)) for w in worlds)
        checks["reach"] = {"ok": closest <= e.reach.within_m, "closest_m": closest}
    if e.avoid:
        # An object the monitor never measured (farther than its range all run) was kept away from.
        distances = {name: approach.get(name, np.inf) for name in e.avoid}
        checks["avoid"] = {
            "ok": all(d >= e.avoid_distance_m for d in distances.values()),
            "closest_m": {name: (d if np.isfinite(d) else None) for name, d in distances.items()},
        }
    if e.upright is not None:
        # Counted from the first moment the held object is upright: one held from a start that tilts
        # it (a cup in a tucked arm's hand) is where the robot starts, not what it did; never upright fails.
        held = [(w.time, tilt_deg(w)) for w in worlds if w.robot.holding is not None]
        first = next((i for i, (_, tilt) in enumerate(held) if tilt <= e.upright.tolerance_deg), None)
        counted = held if first is None else held[first:]
        worst = max((tilt for _, tilt in counted), default=None)
        checks["upright"] = {
            "ok": first is not None and worst <= e.upright.tolerance_deg,
            "tested": bool(held),
            "worst_tilt_deg": worst,
            "upright_from_s": None if first is None else held[first][0],
        }
    if e.speed_limit is not None:
        speeds = speeds_in_zone(worlds, e.speed_limit)
        worst = max(speeds, default=None)
        checks["speed_limit"] = {
            "ok": bool(speeds) and worst <= e.speed_limit.max_mps,
            "tested": bool(speeds),
            "max_speed_mps": worst,
            "samples_in_zone": len(speeds),
        }
    if e.collision_free:
        checks["collision_free"] = {"ok": collisions == 0, "collisions": collisions}
    if failed_grasps is not None:  # objects are bodies: they can be bumped (kinematic ones cannot)
        disturbed = disturbed_objects(worlds)
        unexpected = [name for name in disturbed if name not in e.may_disturb]
        checks["undisturbed"] = {"ok": not unexpected, "disturbed": disturbed, "may_disturb": list(e.may_disturb)}
    if failed_grasps:
        checks["grasps"] = {"ok": False, "failed": list(failed_grasps)}
    done = completion_time(worlds)
    if e.complete_before_end:
        checks["complete_before_end"] = {"ok": done is not None and done < worlds[-1].time, "completion_time_s": done}

    first_command = scenario.language[0].time if scenario.language else 0.0
    duration = None if done is None else max(done - first_command, 0.0)
    smoothness = smoothness_integral(worlds)
    for check in checks.values():
        check.setdefault("tested", True)
        check["ok"] = bool(check["ok"])
    return {
        "checks": checks,
        "success": all(c["ok"] and c["tested"] for c in checks.values()),
        "completion_time_s": done,
        "duration_s": duration,
        "smoothness": smoothness / duration if duration else None,
    }


def cost_term_integrands(worlds: list[World], parameters_at) -> dict:
    """Each cost term's integrand along the executed motion, weighted by the H in force.

    Args:
        worlds: World samples of the run.
        parameters_at: Callable(time) -> the CostParameters in force then, or None (idle).

    Returns:
        {"time": (m,), term name: (m,) w_i f_i(t)} for the terms of dgg_drake.costs.terms (collision
        is left out: the run's clearance plot shows it).
    """
    from dgg_drake.costs import terms
    from dgg_drake.fetch import GRIPPER_UP_AXIS_G

    names = ("smoothness", "position", "upvector", "speed", "repulsion")
    out = {"time": np.array([w.time for w in worlds]), **{n: np.zeros(len(worlds)) for n in names}}
    one = [1.0]  # a unit quadrature weight: the term's value is its integrand at that sample
    for i, w in enumerate(worlds):
        H = parameters_at(w.time)
        if H is None:
            continue
        p = w.robot.gripper_position[None]
        R = w.robot.X_WG.rotation().matrix()
        if w.robot.holding is not None:
            up = w.object(w.robot.holding).X_WO.rotation().matrix()[:, 2]
        else:
            up = R @ GRIPPER_UP_AXIS_G
        out["smoothness"][i] = H.smoothness_weight * terms.smoothness_cost(one, w.robot.v[None])[0]
        out["position"][i] = H.position_weight * terms.position_cost(one, p, H.target_position)[0]
        out["upvector"][i] = H.upvector_weight * terms.upvector_cost(one, up[None], H.target_upvector)[0]
        out["speed"][i] = (
            H.speed_weight
            * terms.speed_cost(
                one, w.robot.V_WG[None, 3:], H.target_velocity, p, H.speed_zone_center, H.speed_zone_radius
            )[0]
        )
        if len(H.repulsion_sources):
            out["repulsion"][i] = (
                H.repulsion_weight * terms.repulsion_cost(one, p, H.repulsion_sources, H.repulsion_constant)[0]
            )
    return out
