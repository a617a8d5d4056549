"""WorldStateSystem: assembles the environment E (a World) from the simulation's signals."""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.world import World

RESTING_DISTANCE = 0.001
"""An object that is not held and has moved less than this [m] from where the scenario put it, and
turned less than RESTING_ANGLE_DEG, is where the scenario put it in the world model (`world_model`)."""
RESTING_ANGLE_DEG = 0.5


class WorldStateSystem(LeafSystem):
    """Outputs the current World: objects where SceneObjects says they are, the arm's q and v, the
    gripper's pose and velocity from the plant, and what is held.

    Input ports:
        robot_state: the plant's state [q; v] (MultibodyPlant.get_state_output_port()).
        body_poses: the plant's body poses.
        body_spatial_velocities: the plant's body spatial velocities.
        object_poses: dict name -> X_WO (SceneObjects.object_poses).
        holding: name of the held object or None.
    Output ports:
        world_state: World.
        world_model: The World the grounding, the mapper and the planner work with: world_state,
            but with `resting_tolerance` an object that is not held and is within it of its
            scenario pose is at its scenario pose. With objects as plant bodies, a block sinks
            65 um onto its corner spheres and turns 1e-4 rad as it settles; the planner's start
            depended on that (pick_orange_closest_to_me's first plan took 10 s of SNOPT instead of
            3.5 s), a camera would not see it, and the planner's margin is 1.5 cm.
    """

    def __init__(
        self,
        plant,
        initial_world: World,
        arm_position_indices,
        arm_velocity_indices,
        gripper_body_index,
        resting_tolerance: tuple[float, float] | None = None,
    ):
        """
        Args:
            plant: The simulation plant (finalized).
            initial_world: The World at the start; objects' names, sizes and colours and the speaker
                come from it.
            arm_position_indices, arm_velocity_indices: (7,) arm entries of the plant's q and v.
            gripper_body_index: BodyIndex of gripper_link.
            resting_tolerance: (distance [m], angle [deg]) within which a resting object is at
                its scenario pose in `world_model` (e.g. (RESTING_DISTANCE, RESTING_ANGLE_DEG));
                None: world_model is world_state.
        """
        super().__init__()
        self._world = initial_world
        self._arm_q = np.asarray(arm_position_indices, dtype=int)
        self._arm_v = np.asarray(arm_velocity_indices, dtype=int)
        self._num_positions = plant.num_positions()
        self._gripper = int(gripper_body_index)
        self._robot_state_port = self.DeclareVectorInputPort("robot_state", plant.num_multibody_states())
        self._body_poses_port = self.DeclareAbstractInputPort(
            "body_poses", plant.get_body_poses_output_port().Allocate()
        )
        self._body_velocities_port = self.DeclareAbstractInputPort(
            "body_spatial_velocities", plant.get_body_spatial_velocities_output_port().Allocate()
        )
        self._object_poses_port = self.DeclareAbstractInputPort("object_poses", Value({}))
        self._holding_port = self.DeclareAbstractInputPort("holding", Value(object()))
        self._world_state_port = self.DeclareAbstractOutputPort(
            "world_state", lambda: Value(initial_world), self._calc_world_state
        )
        self._resting_tolerance = None
        if resting_tolerance is not None:
            distance, angle = resting_tolerance
            self._resting_tolerance = (float(distance), float(np.cos(np.radians(angle))))
        self._scenario_poses = {
            o.name: (o.X_WO, o.X_WO.translation(), o.X_WO.rotation().matrix()) for o in initial_world.objects
        }
        self.DeclareAbstractOutputPort("world_model", lambda: Value(initial_world), self._calc_world_model)
        self.set_name("world_state")

    def _calc_world_state(self, context, output):
        x = self._robot_state_port.Eval(context)
        V_WG = self._body_velocities_port.Eval(context)[self._gripper]
        robot = dataclasses.replace(
            self._world.robot,
            q=x[self._arm_q].copy(),
            v=x[self._num_positions + self._arm_v].copy(),
            X_WG=self._body_poses_port.Eval(context)[self._gripper],
            V_WG=np.concatenate([V_WG.rotational(), V_WG.translational()]),
            holding=self._holding_port.Eval(context),
        )
        world = self._world.with_object_poses(self._object_poses_port.Eval(context))
        output.set_value(dataclasses.replace(world, robot=robot, time=context.get_time()))

    def _calc_world_model(self, context, output):
        world = self._world_state_port.Eval(context)
        if self._resting_tolerance is None:
            output.set_value(world)
            return
        distance, cos_angle = self._resting_tolerance
        resting = {}
        for o in world.objects:
            X_WO, p, R = self._scenario_poses[o.name]
            if o.name == world.robot.holding or np.linalg.norm(o.X_WO.translation() - p) >= distance:
                continue
            # cos of the angle between the two orientations: (trace(R0^T R) - 1) / 2.
            if 0.5 * (np.sum(R * o.X_WO.rotation().matrix()) - 1.0) > cos_angle:
                resting[o.name] = X_WO
        output.set_value(world.with_object_poses(resting) if resting else world)
