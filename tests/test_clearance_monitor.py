"""The ClearanceMonitor's bookkeeping of what the gripper just let go of."""

from dgg_drake.systems.clearance_monitor import RELEASE_GRACE, LetGoTracker


def test_a_release_is_excused_for_the_grace_period_only():
    tracker = LetGoTracker(holding="cube")
    assert tracker.update(0.0, "cube", None) == set()
    assert tracker.update(1.0, None, None) == {"cube"}  # released
    assert tracker.update(1.0 + RELEASE_GRACE, None, None) == {"cube"}
    assert tracker.update(1.1 + RELEASE_GRACE, None, None) == set()


def test_an_interrupted_grasp_lets_go_of_its_target_but_a_grasp_does_not():
    tracker = LetGoTracker()
    assert tracker.update(0.0, None, "red_1") == set()  # closing on red_1
    assert tracker.update(0.5, None, None) == {"red_1"}  # "move left" interrupted it
    tracker = LetGoTracker()
    tracker.update(0.0, None, "red_1")
    assert tracker.update(0.5, "red_1", None) == set()  # grasped: held, not let go
    assert tracker.update(3.0, None, None) == {"red_1"}  # released later
