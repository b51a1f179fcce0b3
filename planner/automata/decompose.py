"""Decomposition sets and task progress of explicit DFAs (see ``LetterDFA``)."""

from __future__ import annotations

import time
from collections import deque
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from planner.automata.letters import LetterDFA

__all__ = ["decomposition_set", "decomposition_subset", "longest_progress"]


def _pairs_from(table, starts, dead, check):
    """All pairs (x, y) reachable from ``starts`` by reading the same word in both.

    With ``dead`` (the sink), pairs whose second state is dead are not followed:
    nothing the callers look for lies beyond them.  The first state may be dead.
    """
    seen = set(starts)
    queue = deque(seen)
    popped = 0
    while queue:
        popped += 1
        if check is not None and not popped & 4095:
            check()
        x, y = queue.popleft()
        for s, t in zip(table[x], table[y]):
            if t == dead:
                continue
            if (s, t) not in seen:
                seen.add((s, t))
                queue.append((s, t))
    return seen


def _belongs(dfa: "LetterDFA", q: int, check) -> bool:
    table, init, acc, sink = dfa.table, dfa.initial, dfa.accepting, dfa.sink
    # P: where the initial state goes on the words v that lead q to acceptance
    starts_p = {x for x, y in _pairs_from(table, {(init, q)}, sink, check) if y in acc}
    # every u from init to q must lead each p in P to acceptance
    pairs = _pairs_from(table, {(init, p) for p in starts_p}, None, check)
    return not any(x == q and y not in acc for x, y in pairs)


def decomposition_set(dfa: "LetterDFA", check=None) -> frozenset[int]:
    """States q with v.u accepted for all u: init ->* q and v: q ->* accepting.

    The cost grows with the cube of the states, so big automata take long:
    ``check()``, when given, is called every few thousand steps and may raise
    to stop (a time budget or a cancel request).
    """
    return decomposition_subset(dfa, check)[0]


def decomposition_subset(dfa: "LetterDFA", check=None,
                         deadline: float | None = None) -> tuple[frozenset[int], bool]:
    """:func:`decomposition_set`, stopped at ``deadline`` (a ``time.perf_counter()`` value).

    Returns the states confirmed by then and whether every state was examined.
    A subset keeps planning sound: it only offers fewer switch points.
    """
    members = {dfa.initial} | set(dfa.accepting)
    complete = True
    for q in range(dfa.num_states):
        if check is not None:
            check()
        if deadline is not None and time.perf_counter() > deadline:
            complete = False
            break
        if q not in members and q != dfa.sink and _belongs(dfa, q, check):
            members.add(q)
    members.discard(dfa.sink)
    return frozenset(members), complete


def _components(succ: list[list[int]]) -> list[int]:
    """Strongly connected component of each node (iterative Tarjan), in reverse topological ids."""
    n = len(succ)
    index, low, comp = [-1] * n, [0] * n, [-1] * n
    stack: list[int] = []
    on_stack = [False] * n
    counter = ncomp = 0
    for root in range(n):
        if index[root] >= 0:
            continue
        work = [(root, 0)]
        while work:
            v, i = work.pop()
            if i == 0:
                index[v] = low[v] = counter
                counter += 1
                stack.append(v)
                on_stack[v] = True
            if i < len(succ[v]):
                work.append((v, i + 1))
                w = succ[v][i]
                if index[w] < 0:
                    work.append((w, 0))
                elif on_stack[w]:
                    low[v] = min(low[v], index[w])
                continue
            if low[v] == index[v]:
                while True:
                    w = stack.pop()
                    on_stack[w] = False
                    comp[w] = ncomp
                    if w == v:
                        break
                ncomp += 1
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[v])
    return comp


def longest_progress(dfa: "LetterDFA") -> tuple[int, ...]:
    """Longest path length from the initial state's component in the condensation DAG."""
    n, sink = dfa.num_states, dfa.sink
    succ = [sorted({s for s in row if s != sink}) if q != sink else [] for q, row in enumerate(dfa.table)]
    comp = _components(succ)
    ncomp = max(comp) + 1 if comp else 0
    members: list[list[int]] = [[] for _ in range(ncomp)]
    for q, c in enumerate(comp):
        members[c].append(q)
    dist = [-1] * ncomp
    dist[comp[dfa.initial]] = 0
    for c in range(ncomp - 1, -1, -1):  # Tarjan numbers sinks of the DAG first
        if dist[c] < 0:
            continue
        for q in members[c]:
            for s in succ[q]:
                if comp[s] != c:
                    dist[comp[s]] = max(dist[comp[s]], dist[c] + 1)
    return tuple(max(dist[comp[q]], 0) if q != sink else 0 for q in range(n))
