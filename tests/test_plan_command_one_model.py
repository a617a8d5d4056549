"""`dgg-drake plan` builds one planning model, and its plan reaches the target."""

from unittest import mock

import dgg_drake.planning.model as model_module
from dgg_drake import paths
from dgg_drake.planning import commands


def test_the_plan_command_builds_one_planning_model():
    built = []
    original = model_module.PlanningModel.__init__

    def counting(self, *args, **kwargs):
        built.append(1)
        original(self, *args, **kwargs)

    scenario = paths.SCENARIOS_DIR / "put_cube_dont_put_on_laptop.yaml"
    with mock.patch.object(model_module.PlanningModel, "__init__", counting):
        out = commands.plan_command(str(scenario), [0.7, 0.1, 0.8], ["laptop"])
    assert len(built) == 1
    assert out["success"], out["message"]
    assert out["terminal_position_error_m"] <= 0.01
