"""The Fetch's link pairs that the planner never checks against each other (planning/model.py)."""

NEVER_COLLIDING_LINK_PAIRS = (
    ("elbow_flex_link", "gripper_link"),
    ("elbow_flex_link", "l_gripper_finger_link"),
    ("elbow_flex_link", "r_gripper_finger_link"),
    ("elbow_flex_link", "shoulder_lift_link"),
    ("elbow_flex_link", "shoulder_pan_link"),
    ("elbow_flex_link", "wrist_flex_link"),
    ("elbow_flex_link", "wrist_roll_link"),
    ("forearm_roll_link", "gripper_link"),
    ("forearm_roll_link", "l_gripper_finger_link"),
    ("forearm_roll_link", "r_gripper_finger_link"),
    ("forearm_roll_link", "upperarm_roll_link"),
    ("forearm_roll_link", "wrist_roll_link"),
    ("gripper_link", "upperarm_roll_link"),
    ("gripper_link", "wrist_flex_link"),
    ("head_pan_link", "shoulder_lift_link"),
    ("head_pan_link", "shoulder_pan_link"),
    ("head_tilt_link", "shoulder_lift_link"),
    ("head_tilt_link", "shoulder_pan_link"),
    ("l_gripper_finger_link", "upperarm_roll_link"),
    ("l_gripper_finger_link", "wrist_flex_link"),
    ("r_gripper_finger_link", "upperarm_roll_link"),
    ("r_gripper_finger_link", "wrist_flex_link"),
    ("shoulder_lift_link", "wrist_flex_link"),
    ("shoulder_pan_link", "upperarm_roll_link"),
    ("upperarm_roll_link", "wrist_flex_link"),
    ("upperarm_roll_link", "wrist_roll_link"),
)
"""Robot link pairs whose boxes never touched in 20 000 uniformly random arm configurations within
the joint limits (seed 0; tests/test_optimizer.py re-checks a sample). Like MoveIt's "never in
collision" matrix, they are filtered so that every distance query skips them; several sit within a
few centimetres of each other all the time (wrist_flex/gripper: 3.4 cm whatever the wrist roll),
which would otherwise fill the margin's influence zone. Pairs with base_link or the wheels are not
listed: their distance to the arm depends on the torso height."""
