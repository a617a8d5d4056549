"""The clearance margin (issue 12, "no plan below the margin"): every link stays
PlannerOptions.clearance_margin clear of everything along the whole path, the hand excepted where
it arrives; a solution whose path cuts a corner between its collision samples is re-solved with
samples at its dips.

The plans are measured independently of the planner's own check: a fresh planning context with
every object in full, 1,000 samples.
"""

from types import SimpleNamespace

import numpy as np
import pytest
from test_optimizer import READY, make_world

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.checks import margin_dips
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.planning.problem import TrajectoryProblem

# Reaches past the tall box on the table whose first solution, sampled every 5 cm of gripper
# travel, passed the box at 0.8 mm (measured: benchmarks/bench_planning.py).
TARGETS = np.array([[0.80, 0.15, 0.80], [0.75, 0.05, 1.02]])
ARRIVAL = 0.1  # [m] the hand's own pairs are not held to the margin this close to its start or end


def held_clearance(model, context, result) -> float:
    """The least clearance of every pair but the hand's near its start or end, on 1,000 samples."""
    q = result.trajectory.value(np.linspace(0.0, result.duration, 1000))
    p_WG = model.kinematics.forward(q).p_WG
    arriving = np.minimum(*(np.linalg.norm(p_WG - p, axis=1) for p in (p_WG[0], p_WG[-1]))) <= ARRIVAL
    clearance, _ = model.min_clearances(context, q, 0.1, lambda s, pair: arriving[s] and model.is_hand_pair(pair))
    return float(clearance.min())


@pytest.fixture(scope="module")
def checked():
    world = make_world()
    model = PlanningModel(world, PlannerOptions().finger_position)
    context = model.create_context()

    def plan(options: PlannerOptions, target) -> float:
        model.configure(context, world, READY, None, target, options.collision_margin)
        H = CostParameters(position_weight=1.0, target_position=target)
        result = MotionPlanner(world, options).plan(world, H, READY)
        assert result.success, result.message
        return held_clearance(model, context, result)

    return plan


@pytest.mark.parametrize("target", TARGETS.tolist())
def test_a_reach_past_a_box_keeps_the_clearance_margin(checked, target):
    options = PlannerOptions()
    assert checked(options, np.array(target)) >= options.clearance_margin - 2e-4
    # Without the margin's re-solve (a margin of 0 m asks only for no contact) the same reach
    # cuts the corner: the margin is what kept it clear.
    assert checked(PlannerOptions(clearance_margin=0.0), np.array(target)) < options.clearance_margin - 2e-3


def test_dips_count_everywhere_but_the_hand_arriving_or_leaving_and_the_start_contacts():
    hand = {"fetch::gripper_link_collision", "object_held"}
    contexts = SimpleNamespace(
        model=SimpleNamespace(is_hand_pair=lambda pair: any(name in hand for name in pair.split("|"))),
        start_contacts=frozenset({frozenset({"fetch::upperarm_roll_link_collision", "object_shelf"})}),
    )
    problem = TrajectoryProblem(
        H=CostParameters(),
        target=None,
        R_target=np.eye(3),
        up_axis_G=np.array([0.0, 0.0, 1.0]),
        samples_per_segment=2,
        collision_samples_per_segment=2,
        margin=0.015,
        collision_weight=1.0,
        checked_start_phase_end=1.0,
    )
    shelf = "object_shelf|fetch::upperarm_roll_link_collision"
    samples = [  # (time [s], clearance [m], closest pair, the gripper's distance from its nearer end [m])
        (0.5, 0.002, "fetch::gripper_link_collision|object_table", 0.05),  # the hand leaving: excused
        (0.6, 0.004, shelf, 0.3),  # started this close, in the start phase: excused
        (0.7, 0.004, "fetch::forearm_roll_link_collision|object_table", 0.05),  # not the hand: counts
        (0.8, 0.03, "fetch::forearm_roll_link_collision|object_table", 0.1),
        (2.0, 0.005, "fetch::gripper_link_collision|object_box", 0.3),  # the hand on its way: counts,
        (2.1, 0.003, "fetch::gripper_link_collision|object_box", 0.3),  # the closest of its run
        (2.2, 0.006, shelf, 0.3),  # the start contact after the start: counts, in the same run
        (2.5, 0.00995, "fetch::elbow_flex_link_collision|object_box", 0.3),  # within the tolerance
        (3.4, 0.004, "fetch::gripper_link_collision|object_table", 0.11),  # the hand not yet arriving
        (3.5, 0.001, "object_held|object_table", 0.08),  # what the hand holds, arriving: excused
    ]
    dips = margin_dips(contexts, problem, 0.010, samples)
    assert [t for t, _, _ in dips] == [0.7, 2.1, 3.4]
    assert [round(short, 6) for _, short, _ in dips] == [0.006, 0.007, 0.006]
