"""With nothing said, the arm holds its start: the robot's links do not push each other apart in the
simulation. The ready pose of the shipped scenarios has the upper arm 28 mm inside the head's box;
before the simulation filtered the robot's contacts with itself in the kinematic mode too, that
contact moved the gripper 29 mm in 4 s with no plan at all (and SAP kicked the arm with physics)."""

import numpy as np
import pytest

from dgg_drake import paths
from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.scenario import LoadScenario

FIG1 = (paths.SCENARIOS_DIR / "move_can_stop_dont_put_there.yaml").read_text()
SILENT = FIG1[: FIG1.index("language:")] + "language: []\nexpect: {collision_free: true, complete_before_end: false}\n"


@pytest.mark.parametrize("physics", [False, True], ids=["kinematic", "physics"])
def test_the_ready_start_stays_where_it_is_with_no_command(physics):
    simulation = MakeDiagram(LoadScenario(data=SILENT), grounder=Grounder.load(), config=DiagramConfig(physics=physics))
    simulator = simulation.create_simulator()
    plant = simulation.plant
    context = plant.GetMyContextFromRoot(simulator.get_context())
    gripper = plant.GetBodyByName("gripper_link")
    start = plant.EvalBodyPoseInWorld(context, gripper).translation().copy()
    simulator.AdvanceTo(2.0)
    moved = np.linalg.norm(plant.EvalBodyPoseInWorld(context, gripper).translation() - start)
    assert moved < 1e-3, f"the gripper moved {moved * 1000:.1f} mm with nothing said"
