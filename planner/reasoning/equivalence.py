"""Equivalence of two formulas, decided exactly, with the shortest trace that tells them apart.

``A`` and ``B`` are equivalent when they agree on every non-empty trace (over all letters,
or the world's).  Decided on their minimal DFAs: the product with one part negated has an
accepted trace exactly when one formula accepts what the other rejects, so the shortest of
the traces of ``A and not B`` and ``not A and B`` is the shortest witness, and the formula
that accepts it is named.  Two conjunctions of the same conjuncts (in any order, repeated or
not) are equivalent without any automaton: that decides flat specs whose automata are out
of reach.  When the automata are out of reach otherwise, a witness is still searched over
the conjuncts' small automata (``A`` and the negation of one conjunct of ``B``, and the other
way round), greedily: it proves the difference, but is not claimed shortest.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget, Stopped
from hltl.planner.reasoning.alphabet import Trace, team_letters, trace_key
from hltl.planner.reasoning.checking import automaton, default_budget, limit_met
from hltl.planner.reasoning.traces import Part, any_trace, shortest_trace
from hltl.planner.world import World

__all__ = ["Equivalence", "equivalence"]


@dataclass(frozen=True)
class Equivalence:
    """The verdict: ``equivalent`` True/False, or None when undecided (``limit`` says why).

    When they differ, ``witness`` is the shortest distinguishing trace and ``satisfied_by``
    "first" or "second" the formula that accepts it.
    """

    equivalent: bool | None
    witness: Trace | None = None
    satisfied_by: str | None = None
    limit: str | None = None
    shortest: bool = True
    seconds: float = field(default=0.0, compare=False)


def equivalence(first: f.Formula, second: f.Formula, *, world: World | None = None,
                budget: Budget | None = None) -> Equivalence:
    """Whether ``first`` and ``second`` agree on every non-empty trace, with a witness if not.

    >>> from hltl.grammar.parser import parse_formula
    >>> found = equivalence(parse_formula("F (a & F b)"), parse_formula("F a & F b"))
    >>> found.equivalent, [sorted(x) for x in found.witness], found.satisfied_by
    (False, [['b'], ['a']], 'second')
    >>> equivalence(parse_formula("G a & F b"), parse_formula("F b & G a & G a")).equivalent
    True
    """
    started = time.perf_counter()
    if _same_conjuncts(first, second):
        return Equivalence(True, seconds=time.perf_counter() - started)
    budget = budget or default_budget()
    letters = None if world is None else team_letters(world)
    try:
        a, b = automaton(first, budget), automaton(second, budget)
        only_first = shortest_trace([Part(a), Part(b, negated=True)], letters, budget)
        only_second = shortest_trace([Part(a, negated=True), Part(b)], letters, budget)
    except Stopped as stop:
        limit = limit_met(stop, budget)
        found = _greedy_witness(first, second, letters, budget.again())
        if found is None:
            return Equivalence(None, limit=limit, seconds=time.perf_counter() - started)
        return Equivalence(False, *found, shortest=False, seconds=time.perf_counter() - started)
    found = [(t, side) for t, side in ((only_first, "first"), (only_second, "second")) if t is not None]
    if not found:
        return Equivalence(True, seconds=time.perf_counter() - started)
    witness, side = min(found, key=lambda pair: trace_key(pair[0]))
    return Equivalence(False, witness, side, seconds=time.perf_counter() - started)


def _same_conjuncts(first: f.Formula, second: f.Formula) -> bool:
    return frozenset(f.conjuncts(first)) == frozenset(f.conjuncts(second))


def _greedy_witness(first: f.Formula, second: f.Formula, letters, budget: Budget):
    """(trace, side) satisfying one formula and falsifying a conjunct of the other, or None."""
    try:
        for this, other, side in ((first, second, "first"), (second, first, "second")):
            mine = f.conjuncts(this)
            parts = [Part(automaton(c, budget)) for c in mine]
            for conjunct in (c for c in f.conjuncts(other) if c not in mine):  # those cannot fail
                trace = any_trace(parts + [Part(automaton(conjunct, budget), negated=True)], letters, budget)
                if trace is not None:
                    return trace, side
    except Stopped as stop:
        limit_met(stop, budget)  # raised again when cancelled
    return None
