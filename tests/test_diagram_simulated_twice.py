"""One Diagram simulated twice: every log lives in its simulation's context, none needs a reset."""

from dgg_drake import paths
from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.scenario import LoadScenario


def test_a_diagram_simulated_twice_logs_each_run_alone():
    scenario = LoadScenario(filename=paths.DEFAULT_SCENARIO)
    simulation = MakeDiagram(scenario, config=DiagramConfig(planning_latency=0.1))
    runs = []
    for _ in range(2):
        simulator = simulation.create_simulator()
        simulator.AdvanceTo(0.5)
        runs.append((simulation.clearance_log(), simulation.worlds(), simulation.pipeline_log(), simulation.plans()))
    (clearance, worlds, pipeline, plans), second = runs
    # The first run's logs are its own: the second did not reset them, nor add to them.
    assert all(a is not b for a, b in zip(runs[0], second))
    assert len(clearance.times) == len(second[0].times) > 0
    assert clearance.times == second[0].times and clearance.min_clearance == second[0].min_clearance
    assert [w.time for w in worlds] == [w.time for w in second[1]] and worlds[-1].time >= 0.48
    assert len(pipeline.groundings) == len(second[2].groundings) == 1  # "put the cube on the table"
    assert [r.sequence for _, r in pipeline.plan_reports] == [r.sequence for _, r in second[2].plan_reports] == [1]
    assert len(plans) == len(second[3]) == 1 and plans[0][1].success
