"""Chains of leaves one robot does one after another: pattern tables for ``bound``.

A leaf is *atomic* at a state ``q`` when no other decomposition state can be
reached from ``q`` before acceptance: no robot can take it over after it has
left ``q``, so whoever finishes it does so in one block of consecutive steps
from the last time it is in ``q``.  A robot that finishes several leaves
atomic at their initial state (which the empty letter keeps) does one block
after another; between blocks it may do anything (the leaves wait).

``ChainTables.first(mask, leaf)[q][s]`` is the cheapest cost for one robot in
state ``s`` to complete ``leaf`` from ``q`` and then every other leaf of
``mask`` from its initial state, in the best order: one backward Dijkstra
(:func:`hltl.planner.heuristics.completion.cost_to_accept`) per leaf and subset,
each ending where the rest of the chain begins (its ``terminal`` costs).
Finishing a set of leaves costs a robot at least that much, however it
interleaves them with other work, so sums over robots stay admissible.

Such a leaf completes exactly once, at the end of its finisher's block, so a
chain may also respect the order the non-leaf automata impose
(:func:`chain_precedence`: leaf ``a`` before ``b`` when no run that completes the
root has ``b`` complete while ``a`` has not), which makes the sequential
scenarios' bounds tight.
"""

from __future__ import annotations

from functools import lru_cache

from hltl.planner.heuristics.completion import UNREACHABLE, cost_to_accept, robot_steps
from hltl.planner.hierarchy import Hierarchy, SpecTable
from hltl.planner.transition import TransitionSystem

__all__ = ["ChainTables", "chain_tables", "atomic_start", "chain_precedence", "MAX_ORDER_STATES"]

MAX_ORDER_STATES = 200_000  # abstract runs explored for chain_precedence; past it: no order


def atomic_start(spec: SpecTable, takeover: tuple[int, ...]) -> bool:
    """Whether ``spec`` can be chained: atomic at its initial state, which the empty letter keeps."""
    q = spec.initial
    return takeover == (q,) and spec.step[q][0] == q and not spec.accepting[q]


class ChainTables:
    """Lazily built chain tables of one robot group over a hierarchy's leaves."""

    def __init__(self, leaves: tuple[SpecTable, ...], ts: TransitionSystem, precedes: tuple[int, ...]):
        self.leaves = leaves
        self.precedes = precedes  # per leaf: the leaves a chain must have done before it
        self.graph = robot_steps(ts)
        self._first: dict[tuple[int, int], tuple[tuple[int, ...], ...]] = {}
        self._rest: dict[int, tuple[int, ...]] = {}

    def first(self, mask: int, leaf: int, check=None) -> tuple[tuple[int, ...], ...]:
        """``[q][s]``: ``leaf`` from ``q``, then the rest of ``mask`` (``leaf`` in it);
        ``check()`` may stop a long computation (see ``cost_to_accept``)."""
        key = (mask, leaf)
        found = self._first.get(key)
        if found is None:
            rest = self.rest(mask & ~(1 << leaf), check)
            if self.precedes[leaf] & mask or (rest is not None and min(rest) >= UNREACHABLE):
                found = _never(self.leaves[leaf], len(self.graph.into))  # the order forbids it
            else:
                found = cost_to_accept(self.leaves[leaf], self.graph, pauses=True, terminal=rest,
                                       check=check).cost
            self._first[key] = found
        return found

    def rest(self, mask: int, check=None) -> tuple[int, ...] | None:
        """``[s]``: every leaf of ``mask`` from its initial state, best order (None: nothing)."""
        if not mask:
            return None
        found = self._rest.get(mask)
        if found is None:
            rows = [self.first(mask, leaf, check)[self.leaves[leaf].initial]
                    for leaf in range(len(self.leaves)) if mask >> leaf & 1]
            found = self._rest[mask] = tuple(min(column) for column in zip(*rows))
        return found


def _never(spec: SpecTable, n: int) -> tuple[tuple[int, ...], ...]:
    return tuple((UNREACHABLE,) * n for _ in spec.step)


@lru_cache(maxsize=16)
def chain_tables(leaves: tuple[SpecTable, ...], ts: TransitionSystem, precedes: tuple[int, ...]) -> ChainTables:
    """One :class:`ChainTables` per hierarchy's leaves, robot group and order (shared across plans)."""
    return ChainTables(leaves, ts, precedes)


def chain_precedence(h: Hierarchy, chainable: tuple[bool, ...]) -> tuple[int, ...]:
    """Per leaf ``b``: the chainable leaves ``a`` that complete before ``b`` in every run
    that completes the root (0 for leaves that are not chainable).

    An abstract run of the non-leaf automata: at each instant at most one chainable
    leaf completes, and once only; the other leaves may complete at any instant,
    any number of times (more runs than the team models have: the order found holds
    there too).  ``a`` precedes ``b`` unless some state that is reached and can still
    lead to the root's completion has ``b`` completed and ``a`` not.  Past
    ``MAX_ORDER_STATES`` states, or with more than 6 other leaves, no order is claimed.
    """
    once = [leaf for leaf in h.leaves if chainable[leaf]]
    others = [leaf for leaf in h.leaves if not chainable[leaf]]
    if len(once) < 2 or len(others) > 6:
        return (0,) * h.num_leaves
    extras = [sum(1 << o for j, o in enumerate(others) if pick >> j & 1) for pick in range(1 << len(others))]
    letters = [base | extra for base in [0] + [1 << leaf for leaf in once] for extra in extras]
    live = _live_abstract_states(h, letters, sum(1 << leaf for leaf in once))
    if live is None:
        return (0,) * h.num_leaves
    out = [0] * h.num_leaves
    for b in once:
        for a in once:
            if a != b and not any(done >> b & 1 and not done >> a & 1 for _, done in live):
                out[b] |= 1 << a
    return tuple(out)


def _live_abstract_states(h: Hierarchy, letters: list[int], once: int):
    """Reached abstract states ``(non-leaf states, chainable leaves completed)`` from which the
    root can still complete, the root's completions included (None past the limit)."""
    start = (tuple(t.initial for t in h.specs), 0)  # the leaves' entries stay as they are
    edges: dict = {start: []}
    stack, live = [start], set()
    while stack:
        state = stack.pop()
        qs, done = state
        for letter in letters:
            if letter & done & once:
                continue  # a chainable leaf completes once only
            states = list(qs)
            root = h.complete_non_leaves(states, letter) >> h.root & 1
            nxt = (tuple(states), done | letter & once)
            if root:
                live.add(nxt)
            elif nxt not in edges:
                if len(edges) > MAX_ORDER_STATES:
                    return None
                edges[nxt] = []
                stack.append(nxt)
            edges[state].append(nxt)
    back: dict = {}
    for state, targets in edges.items():
        for t in targets:
            back.setdefault(t, []).append(state)
    stack = list(live)
    while stack:
        for p in back.get(stack.pop(), ()):
            if p not in live:
                live.add(p)
                stack.append(p)
    return live
