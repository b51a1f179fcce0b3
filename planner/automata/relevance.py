"""What a parent still reads of its children: the cascade's don't-cares.

A parent reads the set of its children completing at an instant as its letter, through its
DFA's diagrams.  From some of its states on it never tests a child again (``F a & F b`` once
``a`` has completed), and what that child does is then invisible above it.  The cascade uses
this twice (``cascade``):

* it forgets a child's state where the parent no longer reads the child (``reads``): the
  product keeps one state where it kept one per state of the child;
* a child read only until it first completes (``once``) is built as a machine that
  completes once and then stops: its own children may then be read once too, and its
  minimal machine is far smaller than that of a child that keeps completing.

Whether a parent is read again after it completed decides what it reads (``restarts``): a
child of a parent that starts afresh is read again; the root (satisfied once it completes)
and a child read once are not.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from hltl.planner.automata.dfa import DFA
from hltl.planner.automata.raw import SINK

__all__ = ["Relevance", "relevance"]


@dataclass(frozen=True)
class Relevance:
    """Per state of a parent's DFA, the children it may still read; those it reads once."""

    reads: tuple[frozenset[str], ...]  # once a transition entered the state (letter read there on)
    start: frozenset[str]  # before the first letter (the initial state, no completion yet)
    once: frozenset[str]  # read only until they first complete

    def keeps(self, state: int | None, kids: Sequence[str]) -> tuple[bool, ...]:
        """Per child, whether the parent, having entered ``state`` (None: at the start), may
        still read it."""
        reads = self.start if state is None else self.reads[state]
        return tuple(kid in reads for kid in kids)


def relevance(dfa: DFA, kids: Sequence[str], restarts: bool, tick: Callable[[], None] | None = None) -> Relevance:
    """What ``dfa`` (a parent's, over its children's names) reads of ``kids``.

    Entering an accepting state is a completion: with ``restarts`` the parent starts
    afresh and is read again (the state reads as the initial state), otherwise nothing is
    read after it.  The start is no completion, even when the initial state accepts (the
    empty segment satisfies the parent: ``G !x``).  ``tick`` is called every round of the
    fixpoint (a construction's poll: it raises at the budget's limits).

    >>> from hltl.grammar.parser import parse_formula
    >>> from hltl.planner.automata import ltlf_to_dfa
    >>> both = ltlf_to_dfa(parse_formula("F a & F b"))
    >>> sorted(relevance(both, ("a", "b"), restarts=False).once)
    ['a', 'b']
    >>> sorted(relevance(both, ("a", "b"), restarts=True).once)
    []
    """
    d = dfa.diagrams
    n = dfa.num_states
    if dfa.initial == SINK:
        return Relevance((), frozenset(), frozenset(kids))
    # the points a letter is read at: each state as entered, and the start (number n)
    diagram = [_read_at(dfa, q, restarts) for q in range(n)] + [dfa.diagram(dfa.initial)]
    tests = [frozenset() if root is None else _atoms(d, root) for root in diagram]
    succ = [() if root is None else tuple(s for s in _values(d, root, None) if s != SINK) for root in diagram]
    reads = list(tests)
    changed = True
    while changed:  # a parent's DFA has a few states: a plain fixpoint
        if tick is not None:
            tick()
        changed = False
        for q in range(n + 1):
            grown = reads[q].union(*(reads[s] for s in succ[q]))
            if grown != reads[q]:
                reads[q], changed = grown, True
    once = frozenset(kid for kid in kids
                     if all(kid not in reads[s] for root in diagram if root is not None
                            for s in _values(d, root, kid) if s != SINK))
    return Relevance(tuple(reads[:n]), reads[n], once)


def _read_at(dfa: DFA, q: int, restarts: bool) -> int | None:
    """The diagram ``q`` reads its next letter with: after completing, the initial state's
    (``restarts``) or none."""
    if q in dfa.accepting:
        return dfa.diagram(dfa.initial) if restarts else None
    return dfa.diagram(q)


def _atoms(d, root: int) -> frozenset[str]:
    return frozenset(d.atom(n) for n in d.post_order([root]) if not d.is_leaf(n))


def _values(d, root: int, holding: str | None) -> set[int]:
    """The successors ``root`` leads to on the letters where ``holding`` holds (all: None)."""
    found, stack, seen = set(), [root], set()
    while stack:
        n = stack.pop()
        if n in seen:
            continue
        seen.add(n)
        if d.is_leaf(n):
            found.add(d.value(n))
        elif d.atom(n) == holding:
            stack.append(d.high(n))
        else:
            stack.extend((d.low(n), d.high(n)))
    return found
