"""Example runs and counter-examples of a formula: the shortest trace that satisfies (violates) it.

Traces are non-empty.  Without a world a letter is any set of the formula's propositions;
with one, a label set one robot's step can produce.  Among traces of one length the least
letter by letter wins (fewer propositions, then alphabetical), so answers are stable.

A counter-example of a conjunction is the least counter-example of one of its conjuncts,
and an example of a disjunction the least example of one of its disjuncts: those need only
the small automata.  When the automaton of a big conjunction is out of reach, an example is
still searched over its conjuncts' automata, greedily (then it is not claimed shortest).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget, Stopped
from hltl.planner.reasoning.alphabet import Letter, Trace, team_letters, trace_key
from hltl.planner.reasoning.checking import automaton, default_budget, limit_met
from hltl.planner.reasoning.traces import Part, any_trace, satisfiable, shortest_trace
from hltl.planner.world import World

__all__ = ["Step", "Example", "example", "REASONS"]

REASONS = ("unsatisfiable", "valid", "unsatisfiable-in-world", "undecided")


@dataclass(frozen=True)
class Step:
    """One instant of a hierarchy's run: the leaf worked on (None: none) and its letter."""

    spec: str | None
    letter: Letter


@dataclass(frozen=True)
class Example:
    """An example run (``satisfies`` True), a counter-example (False), or why there is none.

    ``reason`` (no trace): one of :data:`REASONS`; ``limit`` the limit met when "undecided".
    ``steps`` for a hierarchy's run; ``shortest`` False when the trace was found greedily.
    """

    satisfies: bool | None
    trace: Trace | None
    reason: str | None = None
    limit: str | None = None
    steps: tuple[Step, ...] | None = None
    shortest: bool = True
    seconds: float = field(default=0.0, compare=False)

    @property
    def found(self) -> bool:
        return self.trace is not None


def example(formula: f.Formula, *, violating: bool = False, world: World | None = None,
            budget: Budget | None = None) -> Example:
    """The shortest non-empty trace satisfying ``formula`` (``violating``: falsifying it).

    >>> from hltl.grammar.parser import parse_formula
    >>> found = example(parse_formula("F a & X b"))
    >>> [sorted(letter) for letter in found.trace]
    [[], ['a', 'b']]
    >>> example(parse_formula("F (a & !a)")).reason
    'unsatisfiable'
    """
    started = time.perf_counter()
    budget = budget or default_budget()
    letters = None if world is None else team_letters(world)
    try:
        found = _search(formula, violating, letters, budget)
        if found is None:
            return Example(None, None, _why_none(formula, violating, world, budget),
                           seconds=time.perf_counter() - started)
    except Stopped as stop:
        return Example(None, None, "undecided", limit_met(stop, budget), seconds=time.perf_counter() - started)
    trace, shortest = found
    return Example(not violating, trace, shortest=shortest, seconds=time.perf_counter() - started)


def _search(formula, violating: bool, letters, budget: Budget) -> tuple[Trace, bool] | None:
    """(trace, shortest?) or None when there is none."""
    pieces = f.conjuncts(formula) if violating else _disjuncts(formula)
    if len(pieces) > 1:  # least over the pieces, each with its own small automaton
        found = [t for t in (_least(piece, violating, letters, budget) for piece in pieces) if t]
        return (min(found, key=trace_key), True) if found else None
    try:
        trace = _least(formula, violating, letters, budget)
    except Stopped as stop:
        if stop.cancelled or violating or len(f.conjuncts(formula)) < 2:
            raise
        return _greedy(formula, letters, budget)
    return None if trace is None else (trace, True)


def _least(formula, violating: bool, letters, budget: Budget) -> Trace | None:
    return shortest_trace([Part(automaton(formula, budget), violating)], letters, budget)


def _greedy(formula, letters, budget: Budget) -> tuple[Trace, bool] | None:
    """Over the conjuncts' automata, with a fresh budget: the whole automaton met the limit."""
    budget = budget.again()
    parts = [Part(automaton(c, budget)) for c in f.conjuncts(formula)]
    trace = any_trace(parts, letters, budget)
    return None if trace is None else (trace, False)


def _disjuncts(formula: f.Formula) -> tuple[f.Formula, ...]:
    if isinstance(formula, f.Or):
        return tuple(d for op in formula.operands for d in _disjuncts(op))
    return (formula,)


def _why_none(formula, violating: bool, world, budget: Budget) -> str:
    """No trace over the letters searched: is it the formula, or the world's letters?

    undecided in general, it is at least unsatisfiable in the world.
    """
    if violating:
        return "valid"
    if world is None:
        return "unsatisfiable"
    try:
        return "unsatisfiable-in-world" if satisfiable(formula, None, budget.again()) else "unsatisfiable"
    except Stopped as stop:
        limit_met(stop, budget)  # raised again when cancelled
        return "unsatisfiable-in-world"
