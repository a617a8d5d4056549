"""CPU time of benchmark episodes with the frozen abstract states shared (`__deepcopy__`) and deep-copied.

    python benchmarks/bench_state_copies.py [--seed 0] [--indices 7 1] [--repeats 2]

Drake clones every `Value[object]` abstract state before each unrestricted update (by deep copy):
four systems at 100 ticks a second. The states are frozen dataclasses that are replaced, never
changed in place (GroundingMessage, the mapper's, the optimiser's and the scene objects' state), so
sharing them is safe. Prints each run's CPU time and result, then the ratio; the results must be
the same in both modes.
"""

import contextlib

from episode_ab import compare

from dgg_drake.systems import constraint_mapper, messages, scene_objects, trajectory_optimizer

SHARED_STATES = (
    messages.GroundingMessage,
    constraint_mapper._MapperState,
    trajectory_optimizer._OptimizerState,
    scene_objects._ObjectsState,
)


@contextlib.contextmanager
def deep_copied():
    """Drake's deep copy of every state (the classes' `__deepcopy__` removed for the runs)."""
    shared = {cls: cls.__deepcopy__ for cls in SHARED_STATES}
    for cls in SHARED_STATES:
        del cls.__deepcopy__
    try:
        yield
    finally:
        for cls, method in shared.items():
            cls.__deepcopy__ = method


if __name__ == "__main__":
    compare(__doc__, {"deep-copied": deep_copied, "shared": contextlib.nullcontext}, new="shared", old="deep-copied")
