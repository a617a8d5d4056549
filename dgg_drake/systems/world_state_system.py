"""WorldStateSystem: assembles the environment E (a World) from the simulation's signals."""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from dgg_drake.systems.messages import ObjectName
from dgg_drake.world import World


class WorldStateSystem(LeafSystem):
    """Outputs the current World: objects where SceneObjects says they are, the arm's q and v, the
    gripper's pose and velocity from the plant, and what is held.

    Input ports:
        robot_state: the plant's state [q; v] (MultibodyPlant.get_state_output_port()).
        body_poses: the plant's body poses.
        body_spatial_velocities: the plant's body spatial velocities.
        object_poses: dict name -> X_WO (SceneObjects.object_poses).
        holding: ObjectName: the held object.
        grasp_target: ObjectName: the object the arm is reaching to grasp (optional; the
            ConstraintMapper's `grasp_target`).
    Output ports:
        world_state: World.
    """

    def __init__(self, plant, initial_world: World, arm_position_indices, arm_velocity_indices, gripper_body_index):
        """
        Args:
            plant: The simulation plant (finalized).
            initial_world: The World at the start; objects' names, sizes and colours and the speaker
                come from it.
            arm_position_indices, arm_velocity_indices: (7,) arm entries of the plant's q and v.
            gripper_body_index: BodyIndex of gripper_link.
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
        self._holding_port = self.DeclareAbstractInputPort("holding", Value(ObjectName()))
        self._grasp_target_port = self.DeclareAbstractInputPort("grasp_target", Value(ObjectName()))
        self._world_state_port = self.DeclareAbstractOutputPort(
            "world_state", lambda: Value(initial_world), self._calc_world_state
        )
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
            holding=self._holding_port.Eval(context).name,
            reaching_for=self._grasp_target_port.Eval(context).name
            if self._grasp_target_port.HasValue(context)
            else None,
        )
        world = self._world.with_object_poses(self._object_poses_port.Eval(context))
        output.set_value(dataclasses.replace(world, robot=robot, time=context.get_time()))
