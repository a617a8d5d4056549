"""Shared test set-up.

Simulations in tests react to a command a fixed 0.3 s after it (as `--planning-latency 0.3` does),
not after the planner's measured wall time: that depends on how loaded the machine is, and a test's
outcome must not. A test of the measured default asks for it with `@pytest.mark.measured_latency`.
"""

import pytest

from dgg_drake.systems import trajectory_optimizer

TEST_PLANNING_LATENCY = 0.3  # [s]


def pytest_configure(config):
    config.addinivalue_line("markers", "measured_latency: simulate with the planner's measured latency")


@pytest.fixture(autouse=True)
def _fixed_planning_latency(request, monkeypatch):
    if request.node.get_closest_marker("measured_latency"):
        return
    original = trajectory_optimizer.TrajectoryOptimizer.__init__

    def with_fixed_latency(self, *args, planning_latency=None, **kwargs):
        latency = TEST_PLANNING_LATENCY if planning_latency is None else planning_latency
        original(self, *args, planning_latency=latency, **kwargs)

    monkeypatch.setattr(trajectory_optimizer.TrajectoryOptimizer, "__init__", with_fixed_latency)
