"""Limits on a construction: a state budget, a time budget, progress and cancel hooks."""

from __future__ import annotations

import time
from collections.abc import Callable

from hltl.planner.automata import mtbdd

__all__ = ["AutomatonTooLarge", "Budget", "MAX_NEW_NODES", "stopped_by"]

# Diagram nodes one construction may hold at a time beyond those it found (the products of
# a conjunction are given back after each step): a guard against running out of memory when
# neither limit is set.  Flat scenario 1∧2∧3 peaks at 11.4 million (3.9 GB resident: about
# 350 bytes a node with the passes' arrays); 20 million is about 7 GB.
MAX_NEW_NODES = 20_000_000


class AutomatonTooLarge(Exception):
    """A construction stopped at a limit: more than ``states_reached`` states, ``seconds`` spent.

    ``limit`` says which: ``"states"`` (``max_states``), ``"time"`` (``timeout``),
    ``"nodes"`` (the memory guard ``MAX_NEW_NODES``) or ``"cancelled"`` (the ``cancel``
    hook asked to stop; then ``cancelled`` is true).
    """

    def __init__(self, states_reached: int, seconds: float, limit: str = "time"):
        self.states_reached = states_reached
        self.seconds = seconds
        self.limit = limit
        self.cancelled = limit == "cancelled"
        super().__init__(f"> {states_reached} states ({stopped_by(limit)} after {seconds:.2f} s)")


def stopped_by(limit: str) -> str:
    """The words for what stopped a construction (``AutomatonTooLarge.limit``)."""
    if limit == "nodes":
        return f"stopped by the memory guard, {MAX_NEW_NODES:,} new diagram nodes"
    return {"states": "stopped by the state limit", "time": "stopped by the time limit",
            "cancelled": "cancelled"}[limit]


class Budget:
    """Shared by every step of one ``ltlf_to_dfa`` call; ``charge`` is called per new state."""

    __slots__ = ("max_states", "deadline", "started", "progress", "cancel", "_ticks", "_nodes")

    def __init__(
        self,
        max_states: int | None = None,
        timeout: float | None = None,
        progress: Callable[[int], None] | None = None,
        cancel: Callable[[], bool] | None = None,
    ):
        self.started = time.perf_counter()
        self.max_states = max_states
        self.deadline = None if timeout is None else self.started + timeout
        self.progress, self.cancel = progress, cancel
        self._ticks = 0
        self._nodes = mtbdd.node_count()

    def elapsed(self) -> float:
        return time.perf_counter() - self.started

    def charge(self, states: int) -> None:
        """Raise AutomatonTooLarge when ``states`` (reached so far in this step) is over a limit."""
        if self.max_states is not None and states > self.max_states:
            raise AutomatonTooLarge(self.max_states, self.elapsed(), "states")
        self._ticks += 1
        if not self._ticks & 255:
            self.check(states)

    def check(self, states: int) -> None:
        """Raise AutomatonTooLarge when out of time or memory, or cancelled; report progress."""
        if mtbdd.node_count() - self._nodes > MAX_NEW_NODES:
            raise AutomatonTooLarge(states, self.elapsed(), "nodes")
        if self.deadline is not None and time.perf_counter() > self.deadline:
            raise AutomatonTooLarge(states, self.elapsed(), "time")
        if self.cancel is not None and self.cancel():
            raise AutomatonTooLarge(states, self.elapsed(), "cancelled")
        if self.progress is not None:
            self.progress(states)
