"""How many examples a property test draws: its CI budget (each test well under a minute), or
LONG_FACTOR times as many under `pytest --hypothesis-profile long` (registered in conftest.py), for a
longer search on a free machine, e.g.

    pytest --hypothesis-profile long tests/test_safety_properties.py tests/test_safety_model_files.py
"""

from hypothesis import settings

LONG_PROFILE = "long"
LONG_FACTOR = 20


def examples(ci_budget: int) -> int:
    """`ci_budget`, or LONG_FACTOR times it when the long profile is loaded."""
    return ci_budget * LONG_FACTOR if settings.get_current_profile_name() == LONG_PROFILE else ci_budget
