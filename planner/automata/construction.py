"""One construction at work: the diagrams it builds on, the budget it answers to, its memory guard.

Every step of one ``ltlf_to_dfa`` call (progression, products, minimisation) is handed the
same :class:`Construction`: it makes nodes in ``diagrams`` and calls ``charge`` per new
state and ``tick`` now and then, which stop it with :class:`~hltl.grammar.budget.Stopped`.
"""

from __future__ import annotations

from collections.abc import Callable

from hltl.grammar.budget import CHECK_EVERY, Budget, Stopped
from hltl.planner.automata.mtbdd import Manager

__all__ = ["Construction", "MAX_NEW_NODES", "stopped_by", "PHASE"]

PHASE = "automata"  # the phase named by a Stopped raised while building an automaton

# Diagram nodes one construction may hold at a time beyond those it found (the products of
# a conjunction are given back after each step): a guard against running out of memory when
# neither limit is set.  Flat scenario 1∧2∧3 peaks at 11.4 million (3.9 GB resident: about
# 350 bytes a node with the passes' arrays); 20 million is about 7 GB.
MAX_NEW_NODES = 20_000_000


def stopped_by(reason: str) -> str:
    """The words for what stopped a construction (``Stopped.reason``)."""
    if reason == "nodes":
        return f"stopped by the memory guard, {MAX_NEW_NODES:,} new diagram nodes"
    return {"states": "stopped by the state limit", "time": "stopped by the time limit",
            "cancelled": "cancelled"}[reason]


class Construction:
    """Shared by every step of one construction; ``charge`` is called per new state."""

    __slots__ = ("diagrams", "budget", "progress", "_nodes", "_max_states")

    def __init__(self, diagrams: Manager, budget: Budget = Budget(),
                 progress: Callable[[int], None] | None = None):
        self.diagrams, self.budget, self.progress = diagrams, budget, progress
        self._nodes = diagrams.node_count()
        self._max_states = budget.max_states

    def charge(self, states: int) -> None:
        """Raise Stopped when ``states`` (reached so far in this step) is over a limit."""
        if self._max_states is not None and states > self._max_states:
            raise Stopped("states", PHASE, states_reached=self._max_states, seconds=self.budget.elapsed())
        if not states & (CHECK_EVERY - 1):
            self.tick(states)

    def tick(self, states: int = 0) -> None:
        """Raise Stopped when out of time or memory, or cancelled; report progress."""
        if self.diagrams.node_count() - self._nodes > MAX_NEW_NODES:
            raise Stopped("nodes", PHASE, states_reached=states, seconds=self.budget.elapsed(),
                          words=stopped_by("nodes"))
        self.budget.check(PHASE, states)
        if self.progress is not None:
            self.progress(states)
