"""Limits on one reasoning check: time, states, a cancel hook, and words for the limit met.

Every aid answers under a budget so that the editor can ask while a person types: the
automata it builds and the states it searches share one :class:`Check`, and a check that
does not finish raises :class:`Undecided` naming the limit it met.  A caller that no longer
wants the answer (its ``cancel`` hook returns true) gets :class:`Cancelled` instead.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from hltl.grammar import formula as f
from hltl.planner.automata import DFA, AutomatonTooLarge, ltlf_to_dfa
from hltl.planner.automata.limits import Budget

__all__ = ["Limits", "Undecided", "Cancelled", "Check"]


@dataclass(frozen=True)
class Limits:
    """How far one check may go: seconds, states (of one automaton step or one search)."""

    seconds: float | None = 2.0
    max_states: int | None = 200_000
    cancel: Callable[[], bool] | None = None


class Undecided(Exception):
    """A check met a limit before it could decide; ``limit`` says which, in words."""

    def __init__(self, limit: str):
        self.limit = limit
        super().__init__(f"stopped at {limit}")


class Cancelled(Exception):
    """The caller's ``cancel`` hook asked to stop: nobody wants the answer any more."""


class Check:
    """The budget of one check, shared by the automata it builds and the states it searches."""

    def __init__(self, limits: Limits = Limits()):
        self.limits = limits
        self.budget = Budget(limits.max_states, limits.seconds, cancel=limits.cancel)

    def elapsed(self) -> float:
        return self.budget.elapsed()

    def dfa(self, formula: f.Formula) -> DFA:
        """The minimal DFA of ``formula`` within what is left of the budget."""
        self.tick()  # a cached automaton costs nothing, but the caller may have given up
        seconds = self.limits.seconds
        remaining = None if seconds is None else max(seconds - self.elapsed(), 1e-3)
        try:
            return ltlf_to_dfa(formula, max_states=self.limits.max_states, timeout=remaining,
                               cancel=self.limits.cancel)
        except AutomatonTooLarge as error:
            raise self._stopped(error) from None

    def charge(self, states: int) -> None:
        """Count ``states`` searched so far; raises at a limit (time is read now and then)."""
        try:
            self.budget.charge(states)
        except AutomatonTooLarge as error:
            raise self._stopped(error) from None

    def tick(self) -> None:
        """Read the clock and the cancel hook now (between long steps)."""
        try:
            self.budget.check(0)
        except AutomatonTooLarge as error:
            raise self._stopped(error) from None

    def _stopped(self, error: AutomatonTooLarge) -> Exception:
        if error.cancelled:
            return Cancelled()
        seconds, states = self.limits.seconds, self.limits.max_states
        if seconds is not None and self.elapsed() >= seconds:
            return Undecided(f"the time limit ({seconds:g} s)")
        if states is not None and error.states_reached >= states:
            return Undecided(f"the state limit ({states} states)")
        return Undecided("the memory limit (decision-diagram nodes)")
