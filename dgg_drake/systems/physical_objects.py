"""PhysicalObjects: the scene's objects as they are in the plant, and grasps as weld constraints.

The objects are plant bodies (systems/scene_bodies.py); this system reads their poses from the
plant and turns the mapper's grasp commands into weld constraints:

- grasp: the fingers close on the object only if it is between the finger pads: no wider across
  the pads than their opening, its centre near the grasp point between them (where
  mapping.grasp_position brings the gripper: within GRASP_APPROACH_TOLERANCE along the approach,
  within the free space beside it plus GRASP_ACROSS_TOLERANCE across the pads, and at least
  GRASP_PAD_OVERLAP of it between them along their width), and tilted at most
  GRASP_TILT_TOLERANCE_DEG towards a pad and GRASP_CLAMP_TILT_TOLERANCE_DEG along them; the closing
  pads turn it face-on to them. Then the weld of the nearest face-on grasp is switched on (the
  object is pulled the last millimetres into it) and it moves with the hand as a plant body.
  Otherwise nothing is held and a failed grasp is logged with the reason.
- release: the weld is switched off; the object falls and settles on whatever is under it.

Drake keeps a constraint's active status in the plant context's parameters, which no system may
change from an event of its own. So the status this system wants is its state, and `apply`
writes it into a plant context: SimulationDiagram.create_simulator calls it before the run and
binds the simulator's plant context, to which this system's periodic publish (right after its
update) writes every change.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import EventStatus, LeafSystem

from dgg_drake.fetch import GRIPPER_UP_AXIS_G, finger_pad_gap
from dgg_drake.systems.messages import ObjectName
from dgg_drake.systems.scene_objects import GraspCommand

GRASP_APPROACH_TOLERANCE = 0.025
"""How far [m] the object's centre may be from the grasp point along the gripper's approach axis (+x
of gripper_link): the mapper counts the gripper arrived within 20 mm of its goal (mapping.ARRIVAL_
DISTANCE), and 25 mm off still leaves the pads on the object."""
GRASP_ACROSS_TOLERANCE = 0.005
"""How far [m] beyond the free space between the pads and the object the object may sit across the
pads (along y of gripper_link): a pad pressing 5 mm into it would have pushed it aside."""
GRASP_PAD_OVERLAP = 0.005
"""Along the pads' width (z of gripper_link) at least this much [m] of the object must lie between
the pads (they are 26.4 mm wide): its centre may be off their centre line by half their width plus
its own half extent, less this (33 mm for a 5 cm block). A hand that bumped its target on the way
down still picks it up by its edge."""
GRASP_PAD_HALF_WIDTH = 0.0132
"""Half the finger pads' width along z of gripper_link [m] (the finger boxes, models/fetch/fetch.sdf)."""
GRASP_TILT_TOLERANCE_DEG = 20.0
"""How far [deg] the object's up axis may lean from the gripper's up axis towards a finger pad (its
faces then meet the pads at that angle). About the up axis it may be turned any way that fits
between the pads: closing, they turn it face-on (the nearest of the four grasps,
scene_bodies.nominal_grasps)."""
GRASP_CLAMP_TILT_TOLERANCE_DEG = 40.0
"""How far [deg] it may lean along the pads (about the closing axis): the pads still lie flat on its
faces; the weld then stands it up in the hand."""


@dataclass(frozen=True)
class GraspAttempt:
    """One grasp the gripper tried (the `grasps` output).

    Attributes:
        time: When the fingers closed [s].
        object: The object the mapper meant to grasp.
        held: Whether it was between the pads (the weld is on).
        message: "held", or why not.
    """

    time: float
    object: str
    held: bool
    message: str


@dataclass(frozen=True)
class _State:
    holding: str | None
    weld: tuple | None  # (object index, weld index) of the active weld
    grasp_sequence: int
    attempts: tuple  # of GraspAttempt


def grasp_fit(X_WG, X_WO, size, welds, pad_gap: float, round_shape: bool = False):
    """Which weld of an object fits its pose in the hand, or why none does.

    Args:
        X_WG: gripper_link's pose; X_WO: the object's pose; size: its box (3,) [m].
        welds: (X_GO, constraint id) of the object's grasps (scene_bodies.ObjectBody.welds).
        pad_gap: The distance between the finger pads' inner faces [m].
        round_shape: The object is round about its up axis (the pads meet its diameter).

    Returns:
        (index into welds, "held") or (None, the reason).
    """
    if not welds:
        return None, "it is fixed in place"
    X_GO = X_WG.inverse().multiply(X_WO)
    R_GO = X_GO.rotation().matrix()
    # The object's extent across the pads (along y of gripper_link) as it is now.
    width = float(min(size[0], size[1]) if round_shape else np.abs(R_GO[1, :]) @ np.asarray(size))
    if width > pad_gap:
        return None, f"it is {width * 1000:.0f} mm across, wider than the open fingers ({pad_gap * 1000:.0f} mm)"
    # Its up axis in G (nominally GRIPPER_UP_AXIS_G = -x): leaning towards a pad (y) turns its faces
    # against the pads; leaning along them (z), about the closing axis, leaves them flat on its faces.
    up = R_GO[:, 2]
    towards_pad = float(np.degrees(np.arcsin(np.clip(abs(up[1]), 0.0, 1.0))))
    along_pads = float(np.degrees(np.arctan2(abs(up[2]), up @ GRIPPER_UP_AXIS_G)))
    if towards_pad > GRASP_TILT_TOLERANCE_DEG:
        return None, (
            f"it is tilted {towards_pad:.0f} deg towards a finger pad (tolerance {GRASP_TILT_TOLERANCE_DEG:.0f} deg)"
        )
    if along_pads > GRASP_CLAMP_TILT_TOLERANCE_DEG:
        return None, (
            f"it is tilted {along_pads:.0f} deg along the finger pads "
            f"(tolerance {GRASP_CLAMP_TILT_TOLERANCE_DEG:.0f} deg)"
        )
    # The closing fingers turn it to the nearest grasp with a pair of its faces against the pads.
    angles = []
    for X_GO_nominal, _ in welds:
        R = X_GO_nominal.rotation().inverse().multiply(X_GO.rotation()).matrix()
        angles.append(float(np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))))
    k = int(np.argmin(angles))
    d = X_GO.translation() - welds[k][0].translation()  # in G: along the approach, across, along the pads
    extent_along_pads = float(np.abs(R_GO[2, :]) @ np.asarray(size))
    limits = (
        GRASP_APPROACH_TOLERANCE,
        0.5 * (pad_gap - width) + GRASP_ACROSS_TOLERANCE,
        GRASP_PAD_HALF_WIDTH + 0.5 * extent_along_pads - GRASP_PAD_OVERLAP,
    )
    for axis, offset, limit in zip(
        ("along the approach", "across the fingers", "along the finger pads"), np.abs(d), limits
    ):
        if offset > limit:
            return None, (
                f"it is not between the fingers: its centre is {offset * 1000:.0f} mm from the "
                f"grasp point {axis} (tolerance {limit * 1000:.0f} mm)"
            )
    return k, "held"


class PhysicalObjects(LeafSystem):
    """Object poses from the plant, and grasp and release as weld constraints.

    Input ports:
        body_poses: the plant's body poses.
        grasp: GraspCommand (optional; unconnected means "keep what is held").
    Output ports:
        object_poses: dict name -> RigidTransform X_WO (from the plant).
        holding: ObjectName: the object welded to the gripper.
        grasps: tuple of GraspAttempt, every grasp so far.
    """

    def __init__(self, plant, bodies, gripper_body_index, finger_opening: float, update_period=0.01):
        """
        Args:
            plant: The finalized MultibodyPlant holding the robot and the objects.
            bodies: scene_bodies.AddSceneBodies' list (scenario order).
            gripper_body_index: BodyIndex of gripper_link.
            finger_opening: Each finger joint's position [m] (the pads' opening follows from it).
            update_period: How often grasp commands are checked [s].
        """
        super().__init__()
        self._plant = plant
        self._bodies = bodies
        self._names = [b.name for b in bodies]
        self._gripper = int(gripper_body_index)
        self._pad_gap = finger_pad_gap(finger_opening)
        self._bound = None  # (plant context, applied weld key)
        initial_holding, initial_weld = None, None
        for i, body in enumerate(bodies):
            if body.initial_weld is not None:
                initial_holding, initial_weld = body.name, (i, body.initial_weld)
        self._initial = _State(initial_holding, initial_weld, 0, ())
        self._body_poses_port = self.DeclareAbstractInputPort(
            "body_poses", plant.get_body_poses_output_port().Allocate()
        )
        self._grasp_port = self.DeclareAbstractInputPort("grasp", Value(GraspCommand()))
        self._state_index = self.DeclareAbstractState(Value(self._initial))
        self.DeclarePeriodicUnrestrictedUpdateEvent(update_period, 0.0, self._update)
        self.DeclarePeriodicPublishEvent(update_period, 0.0, self._publish)
        from_state = {self.abstract_state_ticket(self._state_index)}
        self.DeclareAbstractOutputPort(
            "object_poses",
            lambda: Value({}),
            self._calc_object_poses,
            prerequisites_of_calc={self._body_poses_port.ticket()},
        )
        self.DeclareAbstractOutputPort(
            "holding", lambda: Value(ObjectName()), self._calc_holding, prerequisites_of_calc=from_state
        )
        self.DeclareAbstractOutputPort("grasps", lambda: Value(()), self._calc_grasps, prerequisites_of_calc=from_state)
        self.set_name("physical_objects")

    # --- the plant's constraint status ------------------------------------------------------

    def apply(self, plant_context, state: _State | None = None) -> None:
        """Writes the weld status of `state` (default: the initial one) into `plant_context`, and
        binds it: from now on this system's publish events keep it in step."""
        state = self._initial if state is None else state
        for i, body in enumerate(self._bodies):
            for k, (_, constraint) in enumerate(body.welds):
                self._plant.SetConstraintActiveStatus(plant_context, constraint, state.weld == (i, k))
        self._bound = (plant_context, state.weld)

    def _publish(self, context):
        if self._bound is None:
            return
        plant_context, applied = self._bound
        wanted = context.get_abstract_state(self._state_index).get_value().weld
        if wanted == applied:
            return
        for weld, active in ((applied, False), (wanted, True)):
            if weld is not None:
                i, k = weld
                self._plant.SetConstraintActiveStatus(plant_context, self._bodies[i].welds[k][1], active)
        self._bound = (plant_context, wanted)

    # --- grasp and release ------------------------------------------------------------------

    def _update(self, context, state):
        current = context.get_abstract_state(self._state_index).get_value()
        if not self._grasp_port.HasValue(context):
            return EventStatus.DidNothing()
        command = self._grasp_port.Eval(context)
        if command.sequence == current.grasp_sequence:
            return EventStatus.DidNothing()  # the state is kept as it is, its outputs stay cached
        holding, weld, attempts = current.holding, current.weld, current.attempts
        if command.holding != holding:
            holding, weld = None, None  # release (or let go to grasp another)
            if command.holding is not None:
                if command.holding not in self._names:
                    raise ValueError(f"grasp: unknown object {command.holding!r}; known: {self._names}")
                index = self._names.index(command.holding)
                poses = self._body_poses_port.Eval(context)
                body = self._bodies[index]
                k, message = grasp_fit(
                    poses[self._gripper], poses[int(body.body_index)], body.size, body.welds, self._pad_gap, body.round
                )
                if k is not None:
                    holding, weld = command.holding, (index, k)
                attempts = attempts + (GraspAttempt(context.get_time(), command.holding, k is not None, message),)
        state.get_mutable_abstract_state(self._state_index).set_value(_State(holding, weld, command.sequence, attempts))

    def _calc_object_poses(self, context, output):
        poses = self._body_poses_port.Eval(context)
        output.set_value({b.name: poses[int(b.body_index)] for b in self._bodies})

    def _calc_holding(self, context, output):
        output.set_value(ObjectName(context.get_abstract_state(self._state_index).get_value().holding))

    def _calc_grasps(self, context, output):
        output.set_value(context.get_abstract_state(self._state_index).get_value().attempts)
