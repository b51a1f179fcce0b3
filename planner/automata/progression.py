"""Formula progression: from a term to a (not yet minimal) DFA with symbolic transitions.

A state is a term (``terms.py``); reading a letter ``s`` in state ``t`` leads to
the term that the rest of the word must satisfy.  ``unfold(t)`` computes this
for all letters at once, as a decision diagram over the atoms whose terminals
are the successor terms: literals become tests, temporal operators unfold one
step (``a U b = b | (a & X (a U b))``) and ``X``/``N`` obligations become
terminals.  Conjunction and disjunction are ``mtbdd.apply`` with the term
constructors as terminal operation, so successors come out simplified.

Why progression: states are hash-consed formulas, so each distinct obligation
is built once, unfolding is memoised per sub-term and shared by all states, and
the symbolic diagrams avoid enumerating ``2^|AP|`` letters.
"""

from __future__ import annotations

from hltl.planner.automata import mtbdd
from hltl.planner.automata import terms as t
from hltl.planner.automata.limits import Budget
from hltl.planner.automata.raw import SINK, Numbering, Raw

__all__ = ["unfold", "explore", "clear_memos"]

_UNFOLD: dict[t.Term, int] = {}
_AND_MEMO: dict = {}
_OR_MEMO: dict = {}


def clear_memos() -> None:
    for memo in (_UNFOLD, _AND_MEMO, _OR_MEMO):
        memo.clear()


def _and(x: t.Term, y: t.Term) -> t.Term:
    return t.mk_and((x, y))


def _or(x: t.Term, y: t.Term) -> t.Term:
    return t.mk_or((x, y))


def conj(a: int, b: int) -> int:
    return mtbdd.apply(_and, a, b, _AND_MEMO)


def disj(a: int, b: int) -> int:
    return mtbdd.apply(_or, a, b, _OR_MEMO)


def unfold(term: t.Term) -> int:
    """Diagram: letter -> successor term, for a non-empty suffix starting with that letter."""
    found = _UNFOLD.get(term)
    if found is None:
        found = _UNFOLD[term] = _unfold(term)
    return found


def _unfold(term: t.Term) -> int:
    op, args = term.op, term.args
    if op in (t.OP_TRUE, t.OP_MORE):
        return mtbdd.leaf(t.TRUE)
    if op in (t.OP_FALSE, t.OP_END):
        return mtbdd.leaf(t.FALSE)
    if op == t.OP_LIT:
        name, positive = args
        return mtbdd.literal(name, t.FALSE, t.TRUE) if positive else mtbdd.literal(name, t.TRUE, t.FALSE)
    if op == t.OP_X:  # a next instant must exist
        return mtbdd.leaf(t.mk_and((t.MORE, args[0])))
    if op == t.OP_N:  # ... if there is one
        return mtbdd.leaf(t.mk_or((t.END, args[0])))
    if op in (t.OP_AND, t.OP_OR):
        combine = conj if op == t.OP_AND else disj
        result = unfold(args[0])
        for part in args[1:]:
            result = combine(result, unfold(part))
        return result
    again = mtbdd.leaf(term)  # the operator itself at the next instant (its own `end` is right)
    if op == t.OP_F:
        return disj(unfold(args[0]), again)
    if op == t.OP_G:
        return conj(unfold(args[0]), again)
    left, right = unfold(args[0]), unfold(args[1])
    if op in (t.OP_U, t.OP_W):
        return disj(right, conj(left, again))
    if op == t.OP_R:
        return conj(right, disj(left, again))
    raise TypeError(f"unknown term {term!r}")


def explore(start: t.Term, budget: Budget) -> Raw:
    """All states reachable from ``start``; FALSE becomes the SINK terminal."""
    start = t.canonical(start)
    if start is t.FALSE:
        return Raw([], [], SINK)
    numbering = Numbering(start, budget)

    def state_of(term: t.Term) -> int:
        term = t.canonical(term)
        return SINK if term is t.FALSE else numbering(term)

    trans: list[int] = []
    while len(trans) < len(numbering.keys):
        diagram = unfold(numbering.keys[len(trans)])
        trans.append(mtbdd.map_leaves(diagram, state_of, {}))
    return Raw(trans, [term.end for term in numbering.keys])
