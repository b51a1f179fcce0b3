"""Decomposition sets and task progress of explicit DFAs (see ``LetterDFA``)."""

from __future__ import annotations

import time
from collections import deque
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hltl.planner.automata.letters import LetterDFA

__all__ = ["decomposition_set", "decomposition_subset", "per_state_decomposition", "longest_progress"]


class _OutOfTime(Exception):
    pass


def decomposition_set(dfa: "LetterDFA", check=None) -> frozenset[int]:
    """States q with v.u accepted for all u: init ->* q and v: q ->* accepting.

    ``check()``, when given, is called now and then and may raise to stop (a time budget
    or a cancel request).
    """
    return decomposition_subset(dfa, check)[0]


def decomposition_subset(dfa: "LetterDFA", check=None,
                         deadline: float | None = None) -> tuple[frozenset[int], bool]:
    """:func:`decomposition_set`, stopped at ``deadline`` (a ``time.perf_counter()`` value).

    Returns the states confirmed by then and whether the set is exact.  A subset keeps
    planning sound: it only offers fewer switch points.  Every state at once
    (``pairsets``), or, for automata whose bit sets would not fit in memory, per state.
    """
    def tick():
        if check is not None:
            check()
        if deadline is not None and time.perf_counter() > deadline:
            raise _OutOfTime

    from hltl.planner.automata.pairsets import all_decomposition_states  # numpy: loaded when needed

    members = {dfa.initial} | set(dfa.accepting)
    try:
        found = all_decomposition_states(dfa.table, dfa.initial, dfa.accepting, _dfa_components(dfa), tick)
    except _OutOfTime:
        return _without_sink(members, dfa), False
    if found is None:
        return _per_state(dfa, members, tick)
    return _without_sink(members | found, dfa), True


def per_state_decomposition(dfa: "LetterDFA", states=None) -> frozenset[int]:
    """The decomposition set by two product searches per state (cubic: the reference).

    With ``states``, only those are examined (initial and accepting states always belong).
    """
    return _per_state(dfa, {dfa.initial} | set(dfa.accepting), lambda: None, states)[0]


def _per_state(dfa: "LetterDFA", members: set[int], tick, states=None) -> tuple[frozenset[int], bool]:
    for q in range(dfa.num_states) if states is None else states:
        try:
            tick()
            if q not in members and q != dfa.sink and _belongs(dfa, q, tick):
                members.add(q)
        except _OutOfTime:
            return _without_sink(members, dfa), False
    return _without_sink(members, dfa), True


def _without_sink(members: set[int], dfa: "LetterDFA") -> frozenset[int]:
    return frozenset(members - {dfa.sink})


def _pairs_from(table, starts, tick):
    """All pairs (x, y) reachable from ``starts`` by reading the same word in both."""
    seen = set(starts)
    queue = deque(seen)
    popped = 0
    while queue:
        popped += 1
        if not popped & 4095:
            tick()
        x, y = queue.popleft()
        for pair in zip(table[x], table[y]):
            if pair not in seen:
                seen.add(pair)
                queue.append(pair)
    return seen


def _belongs(dfa: "LetterDFA", q: int, tick) -> bool:
    table, init, acc = dfa.table, dfa.initial, dfa.accepting
    # P: where the initial state goes on the words v that lead q to acceptance (the sink
    # included: then some v.u starts with a dead prefix and q does not belong)
    starts_p = {x for x, y in _pairs_from(table, {(init, q)}, tick) if y in acc}
    # every u from init to q must lead each p in P to acceptance
    pairs = _pairs_from(table, {(init, p) for p in starts_p}, tick)
    return not any(x == q and y not in acc for x, y in pairs)


def _dfa_components(dfa: "LetterDFA") -> list[int]:
    return _components([sorted(set(row) - {q}) for q, row in enumerate(dfa.table)])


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
