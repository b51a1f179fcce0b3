"""Formula progression: from a term to a (not yet minimal) DFA with symbolic transitions.

A state is a term (``terms.py``); reading a letter ``s`` in state ``t`` leads to
the term that the rest of the word must satisfy.  ``unfold(t)`` computes this
for all letters at once, as a decision diagram over the atoms whose terminals
are the successor terms: literals become tests, temporal operators unfold one
step (``a U b = b | (a & X (a U b))``) and ``X``/``N`` obligations become
terminals.  Conjunction and disjunction are ``Manager.apply`` with the term
constructors as terminal operation, so successors come out simplified.

Why progression: states are hash-consed formulas, so each distinct obligation
is built once, unfolding is memoised per sub-term and shared by all states, and
the symbolic diagrams avoid enumerating ``2^|AP|`` letters.
"""

from __future__ import annotations

from hltl.planner.automata import terms as t
from hltl.planner.automata.construction import PROGRESSION, Construction
from hltl.planner.automata.implication import absorbing_or
from hltl.planner.automata.mtbdd import Manager
from hltl.planner.automata.raw import SINK, Numbering, Raw

__all__ = ["Unfolding", "explore"]


def _and(x: t.Term, y: t.Term) -> t.Term:
    return t.mk_and((x, y))


def _or(x: t.Term, y: t.Term) -> t.Term:
    return absorbing_or(x, y)  # implied disjuncts dropped: see ``implication``


class Unfolding:
    """Unfolding in one manager's diagrams; its memos are the manager's (they index its nodes)."""

    __slots__ = ("diagrams", "_unfolded", "_and_memo", "_or_memo")

    def __init__(self, diagrams: Manager):
        self.diagrams = diagrams
        self._unfolded: dict[t.Term, int] = diagrams.memo("unfold")
        self._and_memo, self._or_memo = diagrams.memo("and"), diagrams.memo("or")

    def conj(self, a: int, b: int) -> int:
        return self.diagrams.apply(_and, a, b, self._and_memo)

    def disj(self, a: int, b: int) -> int:
        return self.diagrams.apply(_or, a, b, self._or_memo)

    def __call__(self, term: t.Term) -> int:
        """Diagram: letter -> successor term, for a non-empty suffix starting with that letter."""
        found = self._unfolded.get(term)
        if found is None:
            found = self._unfolded[term] = self._unfold(term)
        return found

    def _unfold(self, term: t.Term) -> int:
        op, args, d, unfold = term.op, term.args, self.diagrams, self
        if op in (t.OP_TRUE, t.OP_MORE):
            return d.leaf(t.TRUE)
        if op in (t.OP_FALSE, t.OP_END):
            return d.leaf(t.FALSE)
        if op == t.OP_LIT:
            name, positive = args
            return d.literal(name, t.FALSE, t.TRUE) if positive else d.literal(name, t.TRUE, t.FALSE)
        if op == t.OP_X:  # a next instant must exist
            return d.leaf(t.mk_and((t.MORE, args[0])))
        if op == t.OP_N:  # ... if there is one
            return d.leaf(t.mk_or((t.END, args[0])))
        if op in (t.OP_AND, t.OP_OR):
            combine = self.conj if op == t.OP_AND else self.disj
            result = unfold(args[0])
            for part in args[1:]:
                result = combine(result, unfold(part))
            return result
        again = d.leaf(term)  # the operator itself at the next instant (its own `end` is right)
        if op == t.OP_F:
            return self.disj(unfold(args[0]), again)
        if op == t.OP_G:
            return self.conj(unfold(args[0]), again)
        left, right = unfold(args[0]), unfold(args[1])
        if op in (t.OP_U, t.OP_W):
            return self.disj(right, self.conj(left, again))
        if op == t.OP_R:
            return self.conj(right, self.disj(left, again))
        raise TypeError(f"unknown term {term!r}")


def explore(start: t.Term, work: Construction) -> Raw:
    """All states reachable from ``start``; FALSE becomes the SINK terminal.

    The budget is read every ``POLL_STATES`` states as well as per state charged: one state
    of a long conjunction can take milliseconds (its diagrams poll too, and so does
    ``canonical``).
    """
    poll = work.step(PROGRESSION).poll
    start = t.canonical(start, poll)
    if start is t.FALSE:
        return Raw([], [], SINK)
    numbering = Numbering(start, work)
    unfold, map_leaves = Unfolding(work.diagrams), work.diagrams.map_leaves

    def state_of(term: t.Term) -> int:
        term = t.canonical(term, poll)
        return SINK if term is t.FALSE else numbering(term)

    trans: list[int] = []
    while len(trans) < len(numbering.keys):
        if not len(trans) % POLL_STATES:
            poll()
        diagram = unfold(numbering.keys[len(trans)])
        trans.append(map_leaves(diagram, state_of, {}))
    return Raw(trans, [term.end for term in numbering.keys])


POLL_STATES = 16
