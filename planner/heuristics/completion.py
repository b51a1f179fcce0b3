"""The one backward computation behind ``distance`` and ``bound``: the cost to accept.

A *step graph* lists, for each of its nodes ``v``, the steps into it:
``into[v] = ((u, letter, cost), ...)``, one step from ``u`` to ``v`` whose
label is ``letter``.  ``distance`` runs it on cells (modes ignored, every
action whose precondition holds), ``bound`` on a robot group's exact states.

:func:`cost_to_accept` is a backward Dijkstra over (automaton state, node)
pairs from the steps that make a leaf's automaton accept:
``cost[q][v]`` is the cheapest cost for one robot at ``v`` (whose letter the
automaton has read, leaving it in ``q``) to drive the automaton to
acceptance, ``end[q][v]`` the node where that cheapest completion ends (None:
never).  With ``pauses`` the robot may also move while the leaf waits at a
decomposition state -- stays put, or reads the empty letter, as it does while
the robot works elsewhere or others work -- so the cost bounds what any plan
pays for the robot that finishes the leaf (``bound``'s relaxation).
"""

from __future__ import annotations

import heapq
from typing import NamedTuple

from planner.hierarchy import SpecTable

__all__ = ["StepGraph", "Completion", "cost_to_accept", "UNREACHABLE"]

UNREACHABLE = 10**9


class StepGraph(NamedTuple):
    """``into[v]``: the steps ``(u, letter, cost)`` from ``u`` into ``v``."""

    into: tuple[tuple[tuple[int, int, int], ...], ...]


class Completion(NamedTuple):
    """``cost[q][v]`` to acceptance (``UNREACHABLE``: never) and where it ends (``end[q][v]``)."""

    cost: tuple[tuple[int, ...], ...]
    end: tuple[tuple[int | None, ...], ...]


def cost_to_accept(spec: SpecTable, graph: StepGraph, *, pauses: bool = False) -> Completion:
    """Backward Dijkstra from the accepting steps of ``spec`` over ``graph`` (see the module).

    Letters that act alike on every state of the automaton are merged first,
    so each node has only a handful of distinct incoming steps.
    """
    into = _merged(spec, graph.into)
    n_q, n_v = len(spec.step), len(into)
    cost = [[0 if spec.accepting[q] else UNREACHABLE] * n_v for q in range(n_q)]
    end: list[list[int | None]] = [list(range(n_v)) if spec.accepting[q] else [None] * n_v
                                   for q in range(n_q)]
    heap, preds = _seeds(spec, into)
    pausable = tuple(d and not a for d, a in zip(spec.decomposition, spec.accepting)) if pauses else None
    if pauses:
        heap += _paused_seeds(spec, into, pausable)
    heapq.heapify(heap)
    empty_sources = _sources(spec, 0)
    while heap:
        c, v, q, last = heapq.heappop(heap)
        if c >= cost[q][v]:
            continue
        cost[q][v] = c
        end[q][v] = last
        for u, q0, step in preds.get((v, q), ()):
            if c + step < cost[q0][u]:
                heapq.heappush(heap, (c + step, u, q0, last))
        if pauses:
            _pause(c, v, q, last, into, pausable, empty_sources, cost, heap)
    return Completion(tuple(tuple(row) for row in cost), tuple(tuple(row) for row in end))


def _merged(spec: SpecTable, into) -> list[list[tuple[int, int, int]]]:
    """Per node: one step per (source, letter class), the cheapest, with a sample letter."""
    column: dict[tuple[int, ...], int] = {}
    kind = [column.setdefault(tuple(row[L] for row in spec.step), len(column)) for L in range(len(spec.step[0]))]
    sample = {k: L for L, k in reversed(list(enumerate(kind)))}
    merged = []
    for steps in into:
        best: dict[tuple[int, int], int] = {}
        for u, letter, c in steps:
            key = (u, kind[letter])
            if c < best.get(key, UNREACHABLE):
                best[key] = c
        merged.append([(u, sample[k], c) for (u, k), c in best.items()])
    return merged


def _seeds(spec: SpecTable, into):
    """Heap entries ``(cost, u, q, end)`` of the steps that accept, and every other step backwards."""
    heap = []
    preds: dict[tuple[int, int], list[tuple[int, int, int]]] = {}
    for v, steps in enumerate(into):
        for q in range(len(spec.step)):
            if spec.accepting[q]:
                continue
            row = spec.step[q]
            for u, letter, c in steps:
                q2 = row[letter]
                if q2 == spec.sink:
                    continue
                if spec.accepting[q2]:
                    heap.append((c, u, q, v))  # the completion ends at v
                else:
                    preds.setdefault((v, q2), []).append((u, q, c))
    return heap, preds


def _paused_seeds(spec: SpecTable, into, pausable) -> list[tuple[int, int, int, int]]:
    """A paused leaf that the empty letter takes to acceptance: done wherever the robot is."""
    heap = []
    for q in range(len(spec.step)):
        if pausable[q] and spec.accepting[spec.step[q][0]]:
            for v, steps in enumerate(into):
                heap.append((0, v, q, v))
                heap.extend((c, u, q, v) for u, _, c in steps)
    return heap


def _sources(spec: SpecTable, letter: int) -> list[list[int]]:
    """``[q2]``: the non-accepting states ``q`` that ``letter`` takes to ``q2``."""
    table: list[list[int]] = [[] for _ in spec.step]
    for q, row in enumerate(spec.step):
        if not spec.accepting[q]:
            table[row[letter]].append(q)
    return table


def _pause(c, v, q2, last, into, pausable, empty_sources, cost, heap) -> None:
    """Pauses happen only at decomposition states: anywhere else the robot on the leaf goes
    on with it (no switch leaves a non-decomposition state)."""
    if pausable[q2]:
        for u, _, step in into[v]:  # the leaf stays where it is while the robot moves
            if c + step < cost[q2][u]:
                heapq.heappush(heap, (c + step, u, q2, last))
    for q in empty_sources[q2]:  # the leaf reads the empty letter while the robot moves or stays
        if not pausable[q]:
            continue
        if c < cost[q][v]:
            heapq.heappush(heap, (c, v, q, last))
        for u, _, step in into[v]:
            if c + step < cost[q][u]:
                heapq.heappush(heap, (c + step, u, q, last))
