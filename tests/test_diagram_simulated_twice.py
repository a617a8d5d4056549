"""One Diagram simulated twice: the clearance log lives in each simulation's context."""

from dgg_drake import paths
from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.scenario import LoadScenario


def test_a_diagram_simulated_twice_logs_each_run_alone():
    scenario = LoadScenario(filename=paths.DEFAULT_SCENARIO)
    simulation = MakeDiagram(scenario, config=DiagramConfig(planning_latency=0.1))
    logs = []
    for _ in range(2):
        simulator = simulation.create_simulator()
        simulator.AdvanceTo(0.3)
        logs.append(simulation.clearance_log())
    first, second = logs
    assert first is not second
    assert len(first.times) == len(second.times) > 0
    assert first.times == second.times
    assert first.min_clearance == second.min_clearance
