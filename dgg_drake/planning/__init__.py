"""The motion half of the paper (Sec. IV): the Hermite waypoint trajectory and its optimiser.

Modules, in the order a plan uses them: options (PlannerOptions), model (the planner's plant +
SceneGraph; arm_kinematics, its vectorised forward kinematics), phases (one context per phase of a
motion), problem (what one solve is about), goal_ik, durations, seeds (initial guesses), program
(the MathematicalProgram; cost_functions, its Python costs), checks (the dense checks), timing
(retiming under the limits, Toppra), unfold (the unfold waypoint), results (PlanResult),
optimizer (MotionPlanner, which runs them); trajectory and waypoints (the Hermite trajectory and
its linear sampling maps); commands (the `dgg-drake plan` core).
"""
