"""PlannerOptions: every constrained option refuses a bad value with one line naming the option and its rule."""

import math

import pytest

from dgg_drake.planning.options import PlannerOptions


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"solver": "cplex"}, r"PlannerOptions.solver='cplex'; expected one of \('snopt', 'ipopt'\)"),
        ({"collision_mode": "soft"}, "PlannerOptions.collision_mode='soft'; expected one of"),
        ({"starts": ()}, r"PlannerOptions.starts=\(\); expected a non-empty tuple"),
        ({"num_segments": 1}, "PlannerOptions.num_segments must be >= 2, got 1"),
        ({"samples_per_segment": 3}, "PlannerOptions.samples_per_segment must be even and >= 2, got 3"),
        ({"collision_margin": -0.01}, "PlannerOptions.collision_margin must be >= 0, got -0.01"),
        ({"collision_margin": math.nan}, "PlannerOptions.collision_margin must be >= 0, got nan"),
        ({"target_tolerance": 0.0}, "PlannerOptions.target_tolerance must be > 0, got 0.0"),
        ({"check_time_step": 0}, "PlannerOptions.check_time_step must be > 0, got 0"),
        ({"path_duration_factor": 1.5}, r"PlannerOptions.path_duration_factor must be in \(0, 1\], got 1.5"),
        ({"min_duration": 0}, "PlannerOptions.min_duration must be > 0, got 0"),
        ({"min_duration": 5.0, "max_duration": 2.0}, "needs min_duration <= max_duration, got 5.0 > 2.0"),
    ],
)
def test_a_bad_option_is_refused_naming_it_and_its_rule(fields, message):
    with pytest.raises(ValueError, match=message):
        PlannerOptions(**fields)


def test_the_defaults_and_the_edges_of_each_rule_are_accepted():
    PlannerOptions()
    PlannerOptions(num_segments=2, samples_per_segment=2, collision_margin=0.0, path_duration_factor=1.0)
    PlannerOptions(min_duration=2.0, max_duration=2.0)
