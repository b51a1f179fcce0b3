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
from hltl.planner.reasoning.alphabet import Letter, Trace, team_letters, trace_key
from hltl.planner.reasoning.limits import Check, Limits, Undecided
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
            limits: Limits = Limits()) -> Example:
    """The shortest non-empty trace satisfying ``formula`` (``violating``: falsifying it).

    >>> from hltl.grammar.parser import parse_formula
    >>> found = example(parse_formula("F a & X b"))
    >>> [sorted(letter) for letter in found.trace]
    [[], ['a', 'b']]
    >>> example(parse_formula("F (a & !a)")).reason
    'unsatisfiable'
    """
    started = time.perf_counter()
    check = Check(limits)
    letters = None if world is None else team_letters(world)
    try:
        found = _search(formula, violating, letters, check)
        if found is None:
            return Example(None, None, _why_none(formula, violating, world, limits),
                           seconds=time.perf_counter() - started)
    except Undecided as stop:
        return Example(None, None, "undecided", stop.limit, seconds=time.perf_counter() - started)
    trace, shortest = found
    return Example(not violating, trace, shortest=shortest, seconds=time.perf_counter() - started)


def _search(formula, violating: bool, letters, check: Check) -> tuple[Trace, bool] | None:
    """(trace, shortest?) or None when there is none."""
    pieces = f.conjuncts(formula) if violating else _disjuncts(formula)
    if len(pieces) > 1:  # least over the pieces, each with its own small automaton
        found = [t for t in (_least(piece, violating, letters, check) for piece in pieces) if t]
        return (min(found, key=trace_key), True) if found else None
    try:
        trace = _least(formula, violating, letters, check)
    except Undecided:
        if violating or len(f.conjuncts(formula)) < 2:
            raise
        return _greedy(formula, letters, check)
    return None if trace is None else (trace, True)


def _least(formula, violating: bool, letters, check: Check) -> Trace | None:
    return shortest_trace([Part(check.dfa(formula), violating)], letters, check)


def _greedy(formula, letters, check: Check) -> tuple[Trace, bool] | None:
    """Over the conjuncts' automata, with a fresh budget: the whole automaton met the limit."""
    check = Check(check.limits)
    parts = [Part(check.dfa(c)) for c in f.conjuncts(formula)]
    trace = any_trace(parts, letters, check)
    return None if trace is None else (trace, False)


def _disjuncts(formula: f.Formula) -> tuple[f.Formula, ...]:
    if isinstance(formula, f.Or):
        return tuple(d for op in formula.operands for d in _disjuncts(op))
    return (formula,)


def _why_none(formula, violating: bool, world, limits: Limits) -> str:
    """No trace over the letters searched: is it the formula, or the world's letters?

    Undecided in general, it is at least unsatisfiable in the world.
    """
    if violating:
        return "valid"
    if world is None:
        return "unsatisfiable"
    try:
        return "unsatisfiable-in-world" if satisfiable(formula, None, Check(limits)) else "unsatisfiable"
    except Undecided:
        return "unsatisfiable-in-world"
