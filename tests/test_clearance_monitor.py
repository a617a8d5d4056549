"""The ClearanceMonitor's bookkeeping of what the gripper just let go of."""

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
