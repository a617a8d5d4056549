"""The values that travel on the Diagram's abstract ports.

Each is a small frozen dataclass (`Value[object]` state is deep-copied on every update, so keep it
small and immutable: docs/design.md, Lessons from Drake). Every message carries a `sequence`
number: a consumer acts once per new sequence number and ignores repeats. Sequence 0 means
"nothing yet".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from dgg_drake.costs.parameters import CostParameters


@dataclass(frozen=True)
class LanguageCommand:
    """A language event, as emitted on LanguageEventSource's `command` port.

    Attributes:
        sequence: 1 for the first event of a scenario, 2 for the second, ...; 0 before any event.
        time: The scheduled time of the event [s].
        text: What the person said.
    """

    sequence: int = 0
    time: float = 0.0
    text: str = ""


@dataclass(frozen=True)
class GroundingMessage:
    """The grounding of one language command (GroundingSystem's `grounding` port).

    Attributes:
        sequence: The sequence number of the LanguageCommand it grounds.
        time: When the grounding was computed [s].
        result: The grounding result (dgg_drake.grounding's result type), or None before any command.
        context: The result the next command is read after (grounding.commands.conversation_context:
            `result`, or the one before it when `result` is a stop).
    """

    sequence: int = 0
    time: float = 0.0
    result: Any = None
    context: Any = None

    def __deepcopy__(self, memo: dict) -> GroundingMessage:
        """The message itself: it is frozen and its result is never changed after grounding, so the
        copies Drake makes of abstract state on every update (Value[object] clones by deep copy) may
        share it. Copying the whole result cost 23% of an episode's time (docs/benchmark.md)."""
        return self


@dataclass(frozen=True)
class CostParametersCommand:
    """What the planner should optimise now (ConstraintMapper's `cost_parameters` port).

    Attributes:
        sequence: Increases by one each time the parameters change; the planner replans on a change.
        time: When the parameters were set [s].
        parameters: The cost parameters H, or None for "no task: hold still".
        holding: Name of the object in the gripper (it moves with the gripper and is checked for
            collisions as part of the robot), or None.
        brake_lookahead: A stop: the planner puts the target where the hand comes to rest, its
            position + this [s] x its velocity in the state PREDICTED for the moment the plan
            takes effect (not the one when "stop" was grounded, which the hand has passed by
            then); None: the target is H's.
    """

    sequence: int = 0
    time: float = 0.0
    parameters: CostParameters | None = None
    holding: str | None = None
    brake_lookahead: float | None = None


@dataclass(frozen=True)
class ObjectName:
    """One scene object, or none: what the gripper holds (SceneObjects' and PhysicalObjects'
    `holding` port) or what the arm reaches to grasp (ConstraintMapper's `grasp_target`).

    Attributes:
        name: The object's name, or None.
    """

    name: str | None = None
