"""Synchronous product of two trimmed DFAs (intersection), built on the fly.

Pairs are numbered as they are reached; a pair with a sink component is the
sink itself, so dead parts of the product are never explored.  The caller
minimises the result.
"""

from __future__ import annotations

from planner.automata import mtbdd
from planner.automata.limits import Budget
from planner.automata.raw import SINK, Raw

__all__ = ["intersect"]


def intersect(a: Raw, b: Raw, budget: Budget) -> Raw:
    """The product automaton of ``a`` and ``b`` accepting the intersection."""
    if a.initial == SINK or b.initial == SINK:
        return Raw([], [], SINK)
    number: dict[tuple[int, int], int] = {(a.initial, b.initial): 0}
    pairs: list[tuple[int, int]] = [(a.initial, b.initial)]

    def pair(x: int, y: int) -> int:
        if x == SINK or y == SINK:
            return SINK
        key = (x, y)
        found = number.get(key)
        if found is None:
            found = number[key] = len(pairs)
            pairs.append(key)
            budget.charge(len(pairs))
        return found

    memo: dict = {}
    trans: list[int] = []
    while len(trans) < len(pairs):
        x, y = pairs[len(trans)]
        trans.append(mtbdd.apply(pair, a.trans[x], b.trans[y], memo))
    return Raw(trans, [a.accepting[x] and b.accepting[y] for x, y in pairs])
