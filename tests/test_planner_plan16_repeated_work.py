"""Less repeated work per plan (issue 12, item 4; docs/design.md, fifteenth session): the phase
contexts are configured once per distinct call, and the retiming's limit check works segment by
segment. Both must leave the plans as they were: the same contexts, the same clearance, the
limits held.
"""

import numpy as np
import pytest
from test_clearance_margin import held_clearance
from test_optimizer import READY, make_world

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.planning.timing import limit_excess
from dgg_drake.planning.trajectory import HermiteTrajectory

# A reach past the tall box whose first solution dips below the clearance margin (a re-solve
# round at its dips follows: the round that configured the contexts twice more).
TARGET = np.array([0.75, 0.05, 1.02])
LOW_TARGET = np.array([0.80, 0.15, 0.80])
"""8 cm above the table: the approach lowers the table's top under it by the margin."""


@pytest.fixture(scope="module")
def world():
    return make_world()


def test_the_same_configure_keeps_the_contexts_and_a_new_margin_reconfigures_them(world):
    planner = MotionPlanner(world, PlannerOptions())
    contexts = planner.contexts
    first = contexts.configure(world, READY, None, LOW_TARGET, 0.015)
    shapes = {phase: dict(context.shapes) for phase, context in contexts.constraint.items()}
    again = contexts.configure(world, READY, None, LOW_TARGET.copy(), 0.015)
    assert again is first
    assert {phase: dict(context.shapes) for phase, context in contexts.constraint.items()} == shapes
    # A grown margin lowers the supports under the target further: the approach context changes.
    contexts.configure(world, READY, None, LOW_TARGET, 0.030)
    assert contexts.constraint["approach"].shapes != shapes["approach"]
    # And back: the shapes of the first configuration again (not the memo of the wrong one).
    contexts.configure(world, READY, None, LOW_TARGET, 0.015)
    assert {phase: dict(context.shapes) for phase, context in contexts.constraint.items()} == shapes


def test_a_plan_with_a_dip_round_is_the_plan_of_fresh_contexts_and_keeps_the_margin(world):
    options = PlannerOptions()
    H = CostParameters(position_weight=1.0, target_position=TARGET)
    planner = MotionPlanner(world, options)
    planner.plan(world, H, READY)  # the contexts now hold this plan's configuration
    again = planner.plan(world, H, READY)
    fresh = MotionPlanner(world, options).plan(world, H, READY)
    assert again.success and fresh.success, (again.message, fresh.message)
    assert again.collision_rounds >= 1  # the dip round ran
    assert again.duration == pytest.approx(fresh.duration, rel=1e-9)
    assert again.terminal_position_error <= options.target_tolerance
    model = PlanningModel(world, options.finger_position)
    context = model.create_context()
    model.configure(context, world, READY, None, TARGET, options.collision_margin)
    assert held_clearance(model, context, again) >= options.clearance_margin - 2e-4


def test_limit_excess_is_the_stretch_that_brings_a_trajectory_within_its_limits(world):
    model = PlanningModel(world, PlannerOptions().finger_position)
    rng = np.random.default_rng(16)
    for _ in range(20):
        n = int(rng.integers(2, 150))
        trajectory = HermiteTrajectory(
            np.cumsum(rng.uniform(0.01, 0.1, n)), rng.normal(size=(n, 7)), rng.normal(size=(n, 7))
        )
        excess = limit_excess(model, trajectory)
        # Densely sampled, the stretched trajectory is within both limits and touches one.
        stretched = trajectory.time_scaled(excess)
        t = np.linspace(0.0, stretched.duration(), 20001)
        velocity = np.max(np.abs(stretched.derivative(t)) / model.velocity_upper)
        inner = np.concatenate([stretched.times[:-1] + 1e-9, stretched.times[1:] - 1e-9])
        acceleration = np.max(np.abs(stretched.second_derivative(np.sort(inner))) / model.acceleration_upper)
        assert velocity <= 1.0 + 1e-6 and acceleration <= 1.0 + 1e-6
        assert max(velocity, acceleration) >= 0.99
