"""The ClearanceMonitor: its bookkeeping of what the gripper just let go of, and where it measures."""

import pytest
from pydrake.geometry import SceneGraph

from dgg_drake.systems.clearance_monitor import LET_GO_SEPARATION, LetGoTracker

NEAR, FAR = {"cube": 0.0}, {"cube": 2 * LET_GO_SEPARATION}


def test_a_release_is_excused_until_the_hand_has_left_the_object_however_long_it_rests():
    tracker = LetGoTracker(holding="cube")
    assert tracker.update("cube", None, NEAR) == set()
    assert tracker.update(None, None, NEAR) == {"cube"}  # released
    for _ in range(500):  # the arm rests at the release while the next plan is made
        assert tracker.update(None, None, NEAR) == {"cube"}
    assert tracker.update(None, None, FAR) == set()  # left it
    assert tracker.update(None, None, NEAR) == set()  # coming back is not excused


def test_an_interrupted_grasp_lets_go_of_its_target_but_a_grasp_does_not():
    tracker = LetGoTracker()
    assert tracker.update(None, "red_1", {"red_1": 0.0}) == set()  # closing on red_1
    assert tracker.update(None, None, {"red_1": 0.0}) == {"red_1"}  # "move left" interrupted it
    tracker = LetGoTracker()
    tracker.update(None, "red_1", {"red_1": 0.0})
    assert tracker.update("red_1", None, {}) == set()  # grasped: held, not let go
    assert tracker.update(None, None, {"red_1": 0.0}) == {"red_1"}  # released later


@pytest.fixture(scope="module", params=[False, True], ids=["kinematic", "physics"])
def monitored(request):
    from dgg_drake.diagram import DiagramConfig, MakeDiagram
    from dgg_drake.scenario import LoadScenario

    scenario = LoadScenario(filename="scenarios/put_can_in_open_box.yaml")
    sim = MakeDiagram(scenario, config=DiagramConfig(physics=request.param))
    context = sim.diagram.CreateDefaultContext()
    sim.plant.SetPositions(sim.plant.GetMyMutableContextFromRoot(context), sim.initial_plant_positions)
    return sim, context


def test_the_monitor_measures_in_the_simulations_own_scene_graph(monitored):
    """One SceneGraph holds all geometry: the monitor's figures are the simulation's query
    object's, pair by pair, for kinematic objects (whose robot pairs the plant filters out) and
    for plant bodies alike; it keeps no geometry of its own."""
    sim, context = monitored
    monitor = sim.clearance_monitor
    monitor_context = monitor.GetMyContextFromRoot(context)
    query = monitor.GetInputPort("query").Eval(monitor_context)
    poses = monitor.GetInputPort("object_poses").Eval(monitor_context)
    pairs = monitor.measure(query, poses, None)
    inspector = query.inspector()
    by_name = {inspector.GetName(g).split("::")[-1]: g for g in inspector.GetAllGeometryIds()}  # no model scope
    # Every robot link near an object, and each of the box's walls, is measured.
    measured = {(part, obj) for _, part, obj, _, _ in pairs}
    assert {("gripper_link", "box"), ("l_gripper_finger_link", "can"), ("forearm_roll_link", "table")} <= measured
    nearest = min(pairs)
    distance, part, obj = nearest[:3]
    link = next(g for name, g in by_name.items() if name.endswith(f"{part}_collision"))
    boxes = [g for name, g in by_name.items() if name == obj or name.startswith(f"{obj}/")]
    expected = min(query.ComputeSignedDistancePairClosestPoints(link, box).distance for box in boxes)
    assert distance == expected
    # The robot's pairs with the objects are filtered out of contact when the objects are
    # kinematic, so the all-pairs query does not see them: the monitor's pair queries do.
    names = {g: name for name, g in by_name.items()}
    robot_object = [
        r
        for r in query.ComputeSignedDistancePairwiseClosestPoints(1.0)
        if {names[r.id_A].split("/")[0], names[r.id_B].split("/")[0]} & {"can", "box"}
        and any(names[g].endswith("_link_collision") for g in (r.id_A, r.id_B))
    ]
    physics = sim.physical_objects is not None
    assert bool(robot_object) == physics
    assert not any(isinstance(value, SceneGraph) for value in vars(monitor).values())


def test_asking_only_the_pairs_that_can_change_the_log_gives_the_same_log(monkeypatch):
    """The monitor leaves out pairs whose lower bound cannot change its log (measure(log=...)): a
    run among clutter logs exactly what it logs when every pair within max_distance is asked."""
    from dgg_drake.scenario import LoadScenario
    from dgg_drake.simulation import RunScenario
    from dgg_drake.systems.clearance_monitor import ClearanceMonitor

    scenario = LoadScenario(filename="scenarios/pick_red_not_near_cup_in_clutter.yaml")
    asked = {}
    measure = ClearanceMonitor.measure

    def counting(self, query, *args, log=None, every_pair=False, **kwargs):
        pairs = measure(self, query, *args, log=None if every_pair else log, **kwargs)
        asked[every_pair] = asked.get(every_pair, 0) + len(pairs)
        return pairs

    logs = {}
    for every_pair in (True, False):
        monkeypatch.setattr(
            ClearanceMonitor,
            "measure",
            lambda self, *a, every_pair=every_pair, **k: counting(self, *a, every_pair=every_pair, **k),
        )
        logs[every_pair] = RunScenario(scenario, duration=6.0, planning_latency=0.3).simulation.clearance_log()
    full, pruned = logs[True], logs[False]
    assert len(full.times) == 301 and min(full.min_clearance) < 0.05  # the hand came near the objects
    assert pruned.min_clearance == full.min_clearance and pruned.nearest_pair == full.nearest_pair
    assert pruned.per_part == full.per_part and pruned.end_effector_approach == full.end_effector_approach
    assert pruned.contacts == full.contacts
    assert asked[False] < 0.5 * asked[True]
