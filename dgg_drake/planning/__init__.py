"""The motion half of the paper (Sec. IV): the Hermite waypoint trajectory and its optimiser.

Modules: trajectory (HermiteTrajectory, sampling matrices), model (the planner's plant + SceneGraph
and vectorised arm kinematics), optimizer (MotionPlanner, PlannerOptions, PlanResult), commands (the
`dgg-drake plan` core).
"""
