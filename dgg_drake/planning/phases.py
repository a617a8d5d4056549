"""The planner's contexts: one per phase of a motion for the constraints, one per phase for the checks.

A motion has three phases (model.PHASES): "start" (the first segment, longer while a retreat
leaves an object the hand straddles), "approach" (the last approach_fraction of the duration) and
"transit" between. `PhaseContexts.configure` sets up, for one plan:

* the constraint contexts, where supports are lowered by the margin less model.SUPPORT_CLEARANCE
  (distance >= margin to a lowered support is distance >= SUPPORT_CLEARANCE to the real one: near,
  never touching), and the robot's links are left out against each other in the start and
  transit phases (the dense check keeps them; a plan that fails there re-solves with them,
  `self_collision`); the approach context, which the goal IK uses too, always keeps them; in the
  start context an object the hand straddles (straddled_objects) is shrunk to the core the hand is
  clear of, not excused, so the hand slides out of it rather than cutting through it;
* the check contexts, with the real geometry, which excuse only the pairs already touching at the
  start (CHECKED_START_CONTACT_DISTANCE), and the object between the fingers within the margin;
  an excused pair may not get deeper than it was (start_contact_deepening).

`contexts_at` gives each sample time the context of its phase; `min_clearances` and
`start_contact_deepening` are the dense checks' distance queries.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from dgg_drake.planning.model import PHASES, PlanningContext, PlanningModel, SceneConfiguration
from dgg_drake.planning.object_boxes import box_contains
from dgg_drake.planning.options import PlannerOptions
from dgg_drake.planning.problem import TrajectoryProblem

CHECKED_START_CONTACT_DISTANCE = 0.002
"""Pairs closer than this at the start [m] are start contacts for the dense checks (for the
constraints, pairs closer than the collision margin are)."""
CONTACT_DEEPENING_TOLERANCE = 0.002
"""An excused start contact may get this much deeper than at the start [m] (the hand leaving a
support it rests on rotates its corner a little into it)."""


class PhaseContexts:
    """The constraint and check contexts of one PlanningModel, configured per plan.

    Args:
        model: The planning model the contexts belong to.
        options: The planner's options (collision_margin, approach_fraction).
    """

    def __init__(self, model: PlanningModel, options: PlannerOptions):
        self.model, self.options = model, options
        self._straddled, self._margin = (), options.collision_margin  # set by configure
        self.start_contacts: frozenset = frozenset()  # the constraints' start contacts, as name sets
        self.constraint = {phase: model.create_context() for phase in PHASES}
        self.check = {phase: model.create_context() for phase in PHASES}
        self._configured = None  # (the arguments of the last configure, the world, its result)

    @property
    def approach(self) -> PlanningContext:
        """The approach phase's constraint context (the goal IK's and the gripper queries')."""
        return self.constraint["approach"]

    def configure(self, world, q0, holding, target, margin: float, self_collision: bool = False) -> SceneConfiguration:
        """Configures every context for this plan; returns the scene's summary.

        The same call again (the same World object, q0, holding, target, margin and
        self_collision) leaves the contexts as they are and returns the same summary: a re-solve
        round at a dip below the clearance margin configured them twice more per plan for nothing
        (docs/design.md, "fifteenth session")."""
        arguments = (
            np.asarray(q0, dtype=float).tobytes(),
            holding,
            None if target is None else np.asarray(target, dtype=float).tobytes(),
            float(margin),
            bool(self_collision),
        )
        if self._configured is not None and self._configured[1] is world and self._configured[0] == arguments:
            return self._configured[2]
        self._configured = None  # a configure that raises leaves no memo behind
        scene = self._configure(world, q0, holding, target, margin, self_collision)
        self._configured = (arguments, world, scene)
        return scene

    def _configure(self, world, q0, holding, target, margin: float, self_collision: bool) -> SceneConfiguration:
        straddled = self.straddled_objects(world, q0)
        self._straddled, self._margin = straddled, margin
        configured = {}
        for phase in PHASES:
            configured[phase] = self.model.configure(
                self.constraint[phase],
                world,
                q0,
                holding,
                target,
                margin,
                phase=phase,
                support_allowance=margin,
                straddled=straddled,
                straddled_core=True,
                self_collision=self_collision or phase == "approach",
            )
            if phase == "transit":
                self.model.configure(self.check[phase], world, q0, holding, target, margin)
            else:
                # The checks excuse only the pairs already touching at the start, not every pair
                # within the margin: a finger 1 cm above the table at a replan must not be carried
                # into it by the arm's momentum unseen (measured: 3 mm, between two samples). The
                # object between the fingers at a release is excused within the margin, as the
                # constraints excuse it.
                self.model.configure(
                    self.check[phase],
                    world,
                    q0,
                    holding,
                    target,
                    CHECKED_START_CONTACT_DISTANCE,
                    phase=phase,
                    straddled=straddled,
                    straddled_margin=margin,
                )
        self.start_contacts = frozenset(frozenset(pair.split("|")) for pair in configured["start"].start_contacts)
        lowered = set(configured["start"].lowered_supports) | set(configured["approach"].lowered_supports)
        return replace(
            configured["approach"],
            start_contacts=configured["start"].start_contacts,
            lowered_supports=tuple(sorted(lowered)),
        )

    def contexts_at(self, times, problem: TrajectoryProblem, check: bool = False) -> list[PlanningContext]:
        """The collision context of each time: "start" up to problem.start_phase_end (the first
        segment for the checks), "approach" from problem.approach_phase_start, "transit" in between
        (the check contexts, with the real geometry, if `check`)."""
        contexts = self.check if check else self.constraint
        start_end = problem.checked_start_phase_end if check else problem.start_phase_end
        chosen = []
        for t in times:
            if t <= start_end:
                chosen.append(contexts["start"])
            elif t >= problem.approach_phase_start:
                chosen.append(contexts["approach"])
            else:
                chosen.append(contexts["transit"])
        return chosen

    def phase_times(self, world, knot_times, q0, goal, start_contacts) -> tuple[float, float]:
        """(start_phase_end, approach_phase_start) of a plan [s].

        The start phase of the constraints is the first segment, longer if the straight
        rest-to-rest motion to the goal needs longer to leave the start contacts with an object the
        hand straddles (gripper_link's origin inside its box, as after a release: the fingers
        around it during a short retreat): it lasts until that motion has those pairs at the
        margin again, at most until the approach. Without it the margin constraints there make
        the program infeasible (SNOPT ran to its iteration limit, ~1 s). Other start contacts (a
        support under the fingertips, a held object against the torso in a tucked start) do not
        extend it: the arm must leave them within the first segment. The dense checks count every
        pair from the end of the first segment on, with the real geometry. The approach is the
        last approach_fraction.
        """
        options = self.options
        approach_start = knot_times[-1] * (1.0 - options.approach_fraction)
        start_end = knot_times[1]
        straddled = {f"object_{name}" for name in self.straddled_objects(world, q0)}
        start_contacts = [
            pair for pair in start_contacts if any(name.split("::")[-1] in straddled for name in pair.split("|"))
        ]
        if start_contacts:
            s = np.linspace(0.0, 1.0, 21)
            straight = q0 + (3 * s**2 - 2 * s**3)[:, None] * (goal - q0)
            pairs = self.model.signed_distances(
                self.constraint["transit"], straight, options.collision_margin, with_gradients=False
            )
            touching = [i for i, name in zip(pairs.sample_index, pairs.names) if name in start_contacts]
            if touching:
                last = min(max(touching) + 1, len(s) - 1)
                start_end = max(start_end, s[last] * knot_times[-1])
        return min(start_end, approach_start), approach_start

    def straddled_objects(self, world, q0) -> tuple[str, ...]:
        """The objects whose box holds gripper_link's origin at q0 (+1 cm): what the fingers are
        around (a just-released object, one about to be grasped)."""
        p_WG0 = self.model.gripper_pose(self.constraint["transit"], q0).translation()
        return tuple(obj.name for obj in world.objects if box_contains(obj, p_WG0, inflate=0.01))

    def start_contact_deepening(self, q0, q) -> list[tuple[float, str]] | None:
        """Per row of q, (how much deeper than at q0 the deepest excused start contact is [m],
        its pair), or None when no pair is excused at q0. Measured in the transit check context,
        where nothing is excused.

        The excused pairs are those touching at q0 (CHECKED_START_CONTACT_DISTANCE) and those of
        an object the hand straddles within the margin (as the start check context excuses them).
        An excused pair may only leave: it may come no deeper than min(its distance at q0, 0) +
        CONTACT_DEEPENING_TOLERANCE, the hand's pairs too. So the hand may touch the object it lets
        go of or was about to grasp while that object stays between the fingers, and a finger
        moving sideways cuts into it only as far as that tolerance (issue 17: from random_1 a
        finger of move_around_obstacle_guided cut 3 cm into the block it had straddled)."""
        context = self.check["transit"]
        horizon = CHECKED_START_CONTACT_DISTANCE
        straddled = {f"object_{name}" for name in self._straddled}
        widest = max(horizon, self._margin) if straddled else horizon
        at_start = self.model.signed_distances(context, q0[None], widest, with_gradients=False)
        start = {
            name: distance
            for name, distance in zip(at_start.names, at_start.distances)
            if distance < horizon or any(part in straddled for part in name.split("|"))
        }
        if not start or len(q) == 0:
            return None if not start else []
        pairs = self.model.signed_distances(context, q, horizon, with_gradients=False)
        worst = [(0.0, "")] * len(q)
        for row, name, distance in zip(pairs.sample_index, pairs.names, pairs.distances):
            if name in start:
                deeper = min(start[name], 0.0) - distance - CONTACT_DEEPENING_TOLERANCE
                if deeper > worst[row][0]:
                    worst[row] = (float(deeper), name)
        return worst

    def min_clearances(self, q, times, problem: TrajectoryProblem, horizon) -> tuple[np.ndarray, list[str]]:
        """model.min_clearances at each (q, time), each in its check context (real geometry)."""
        contexts = self.contexts_at(times, problem, check=True)
        clearances, closest = np.empty(len(q)), [""] * len(q)
        for context in self.check.values():
            rows = [i for i, c in enumerate(contexts) if c is context]
            if rows:
                values, names = self.model.min_clearances(context, q[rows], horizon)
                clearances[rows] = values
                for row, name in zip(rows, names):
                    closest[row] = name
        return clearances, closest
