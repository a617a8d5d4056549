"""A log kept in a system's context: each context (each simulation) has its own, nothing to reset.

Drake's VectorLogSink keeps its log in a cache entry used as storage; `declare_log` does the same
for any Python log object: the entry's value is made fresh (by `new_log`) for every context and is
never computed, only appended to by the system's sampling events, and `log_of` reads it back.
"""

from __future__ import annotations

from collections.abc import Callable

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import CacheEntry, LeafSystem, ValueProducer


def declare_log(system: LeafSystem, name: str, new_log: Callable[[], object]) -> CacheEntry:
    """A cache entry of `system` that holds a fresh `new_log()` in every context."""
    return system.DeclareCacheEntry(
        name,
        ValueProducer(allocate=lambda: AbstractValue.Make(new_log()), calc=lambda context, value: None),
        {system.nothing_ticket()},
    )


def log_of(entry: CacheEntry, context):
    """The log that `entry` (declare_log) holds in `context` (its system's context)."""
    return entry.get_mutable_cache_entry_value(context).GetMutableValueOrThrow()
