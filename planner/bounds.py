"""Per-leaf cost tables over (automaton state, robot state), exact in the robot's modes.

``finish[q][s]``: the cheapest cost for one robot in state ``s`` to drive a
leaf's automaton from ``q`` to acceptance on its own, every step reading the
robot's label (the same search without pauses; tests compare it with the
planner's own optimum).

``bound[q][s]``: the same in a relaxed graph that also lets the robot *pause*
at decomposition states -- move as it may while the leaf stays put or reads the
empty letter, as it does while the robot works on other leaves or others work --
so it never exceeds what any real plan pays for the robot that finishes the leaf.  ``LowerBound`` turns these tables into an
admissible and consistent A* estimate for the search: the search stays optimal
and gets faster (heuristic "bound").

Both are backward Dijkstra runs from the accepting states, once per leaf and
robot group, cached for the world.
"""

from __future__ import annotations

import heapq
from functools import lru_cache

from planner.hierarchy import Hierarchy, SpecTable
from planner.transition import TransitionSystem

__all__ = ["finish_costs", "bound_costs", "LowerBound", "cheapest_assignment", "UNREACHABLE"]

UNREACHABLE = 10**9


@lru_cache(maxsize=512)
def finish_costs(spec: SpecTable, ts: TransitionSystem) -> tuple[tuple[int, ...], ...]:
    """``[q][s]``: cheapest cost for one robot alone to complete ``spec`` from ``(q, s)``."""
    return _backward(spec, ts, pauses=False)


@lru_cache(maxsize=512)
def bound_costs(spec: SpecTable, ts: TransitionSystem) -> tuple[tuple[int, ...], ...]:
    """``[q][s]``: a lower bound on what any plan pays for the robot that completes ``spec``."""
    return _backward(spec, ts, pauses=True)


def _backward(spec: SpecTable, ts: TransitionSystem, pauses: bool) -> tuple[tuple[int, ...], ...]:
    n_q, n_s = len(spec.step), len(ts.states)
    into: list[list[tuple[int, int]]] = [[] for _ in range(n_s)]  # s2 -> [(s, cost)]
    for s, edges in enumerate(ts.succ):
        for s2, c in edges:
            into[s2].append((s, c))
    inverse: dict[int, list[list[int]]] = {}  # letter -> q2 -> [q]

    def sources(letter: int, q2: int) -> list[int]:
        table = inverse.get(letter)
        if table is None:
            table = inverse[letter] = [[] for _ in range(n_q)]
            for q in range(n_q):
                if not spec.accepting[q]:
                    table[spec.step[q][letter]].append(q)
        return table[q2]

    pausable = tuple(d and not a for d, a in zip(spec.decomposition, spec.accepting))
    cost = [[UNREACHABLE] * n_s for _ in range(n_q)]
    heap = [(0, q, s) for q in range(n_q) if spec.accepting[q] for s in range(n_s)]
    letter_of = ts.letter
    while heap:
        c, q2, s2 = heapq.heappop(heap)
        row = cost[q2]
        if c >= row[s2]:
            continue
        row[s2] = c
        for q in sources(letter_of[s2], q2):  # a real step into s2, reading its label
            mine = cost[q]
            for s, step in into[s2]:
                if c + step < mine[s]:
                    heapq.heappush(heap, (c + step, q, s))
        if not pauses:
            continue
        # Pauses happen only at decomposition states: anywhere else the robot on
        # the leaf must go on with it (no switch leaves a non-decomposition state).
        if pausable[q2]:
            for s, step in into[s2]:  # the leaf stays where it is while the robot moves
                if c + step < row[s]:
                    heapq.heappush(heap, (c + step, q2, s))
        for q in sources(0, q2):  # the leaf reads the empty letter while the robot moves or stays
            if not pausable[q]:
                continue
            mine = cost[q]
            if c < mine[s2]:
                heapq.heappush(heap, (c, q, s2))
            for s, step in into[s2]:
                if c + step < mine[s]:
                    heapq.heappush(heap, (c + step, q, s))
    return tuple(tuple(row) for row in cost)


class LowerBound:
    """An admissible, consistent estimate of the cost still to pay, for A*.

    Every leaf the root still needs is finished, in the end, by one robot: the
    one that has it from its current state or from a later decomposition state
    on.  That robot's own steps from now on cost at least ``bound`` from its
    current state, and robots' costs add up; so the cheapest way to hand the
    needed leaves to finishing robots bounds the remaining sum of costs from
    below (and, times ``1 - omega``, the remaining min-max value).
    """

    def __init__(self, hierarchy: Hierarchy, systems: tuple[TransitionSystem, ...], scale: float = 1.0,
                 width: int = 5):
        self.h = hierarchy
        self.scale = scale
        self.width = width
        self.robots = range(len(systems))
        self.tables = tuple(tuple(bound_costs(hierarchy.specs[leaf], ts) for ts in systems)
                            for leaf in hierarchy.leaves)
        self.takeover = tuple(_takeover_states(hierarchy.specs[leaf]) for leaf in hierarchy.leaves)
        self._needed: dict = {}

    def __call__(self, node: tuple) -> float:
        _, _, robots, qs, done = node
        values = []  # per needed leaf: its bound for each robot as the one that finishes it
        for leaf in self.needed(qs, done):
            tables, takeover = self.tables[leaf], self.takeover[leaf][qs[leaf]]
            values.append([min(tables[r][q][robots[r]] for q in takeover) for r in self.robots])
        return self.scale * cheapest_assignment(values, self.width)

    def needed(self, qs: tuple[int, ...], done: int) -> tuple[int, ...]:
        """Open leaves without whose completion the root cannot complete."""
        h = self.h
        key = (qs, done)
        found = self._needed.get(key)
        if found is None:
            if done >> h.root & 1:
                found = ()
            else:
                found = tuple(leaf for leaf in h.leaves
                              if not done & h.lineages[leaf] and not h.root_alive(qs, done, dead=1 << leaf))
            self._needed[key] = found
        return found


def cheapest_assignment(values: list[list[int]], width: int = 5) -> int:
    """A lower bound on ``min over leaf -> robot maps of sum_r max(values[leaf][r] of r's leaves)``.

    Exact, by dynamic programming over subsets, for the ``width`` leaves with
    the largest bounds (dropping leaves only lowers the minimum).
    """
    if not values:
        return 0
    if len(values) > width:
        values = sorted(values, key=min, reverse=True)[:width]
    full = (1 << len(values)) - 1
    best = [0] + [UNREACHABLE] * full
    for r in range(len(values[0])):
        alone = [0] * (full + 1)  # robot r finishing exactly the leaves of a subset
        for mask in range(1, full + 1):
            low = mask & -mask
            alone[mask] = max(alone[mask ^ low], values[low.bit_length() - 1][r])
        new = best[:]
        for mask in range(1, full + 1):
            sub = mask
            while sub:
                value = best[mask ^ sub] + alone[sub]
                if value < new[mask]:
                    new[mask] = value
                sub = (sub - 1) & mask
        best = new
    return best[full]


def _takeover_states(spec: SpecTable) -> tuple[tuple[int, ...], ...]:
    """Per state ``q``: ``q`` and the non-accepting decomposition states reachable from it,
    where another robot may take the leaf over."""
    out = []
    for q in range(len(spec.step)):
        seen, stack = {q}, [q]
        while stack:
            p = stack.pop()
            if spec.accepting[p]:
                continue
            for p2 in set(spec.step[p]):
                if p2 not in seen:
                    seen.add(p2)
                    stack.append(p2)
        out.append(tuple(sorted({q} | {p for p in seen if spec.decomposition[p] and not spec.accepting[p]})))
    return tuple(out)
