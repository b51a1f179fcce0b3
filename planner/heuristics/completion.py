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
pays for the robot that finishes the leaf (``bound``'s relaxation).  With
``terminal``, a completion that ends at ``v`` costs ``terminal[v]`` more: what
the robot still has to do from there (``bound``'s chains of leaves).
"""

from __future__ import annotations

import heapq
from typing import NamedTuple

from collections import OrderedDict
from collections.abc import Callable
from functools import lru_cache

from hltl.planner.hierarchy import SpecTable
from hltl.planner.transition import TransitionSystem

__all__ = ["StepGraph", "Completion", "cost_to_accept", "robot_steps", "remembered", "UNREACHABLE"]

UNREACHABLE = 10**9
CHECK_EVERY = 4096  # heap pops between calls of ``check`` (the plan's time budget)
_MEMO: OrderedDict = OrderedDict()
_MEMO_SIZE = 1024


def remembered(key, compute: Callable[[], object]):
    """``compute()``, remembered under ``key`` (least recently used first out).

    Tables depend on pure data (a spec's tables, a robot group), never on the
    ``check`` a computation is given, so a table cut short by it is not kept.
    """
    found = _MEMO.get(key)
    if found is None:
        found = compute()
        _MEMO[key] = found
        if len(_MEMO) > _MEMO_SIZE:
            _MEMO.popitem(last=False)
    else:
        _MEMO.move_to_end(key)
    return found


class StepGraph(NamedTuple):
    """``into[v]``: the steps ``(u, letter, cost)`` from ``u`` into ``v``."""

    into: tuple[tuple[tuple[int, int, int], ...], ...]


@lru_cache(maxsize=32)
def robot_steps(ts: TransitionSystem) -> StepGraph:
    """A robot group's transitions as a step graph: into ``s2``, each ``s`` with a step there."""
    into: list[list[tuple[int, int, int]]] = [[] for _ in ts.states]
    for s, edges in enumerate(ts.succ):
        for s2, c in edges:
            into[s2].append((s, ts.letter[s2], c))
    return StepGraph(tuple(tuple(steps) for steps in into))


class Completion(NamedTuple):
    """``cost[q][v]`` to acceptance (``UNREACHABLE``: never) and where it ends (``end[q][v]``)."""

    cost: tuple[tuple[int, ...], ...]
    end: tuple[tuple[int | None, ...], ...]


def cost_to_accept(spec: SpecTable, graph: StepGraph, *, pauses: bool = False,
                   terminal: tuple[int, ...] | None = None,
                   check: Callable[[], None] | None = None) -> Completion:
    """Backward Dijkstra from the accepting steps of ``spec`` over ``graph`` (see the module).

    Letters that act alike on every state of the automaton are merged first,
    so each node has only a handful of distinct incoming steps.  ``check()`` is
    called every few thousand steps and may raise to stop (out of time).
    """
    into = _merged(spec, graph.into)
    n_q, n_v = len(spec.step), len(into)
    after = terminal if terminal is not None else (0,) * n_v
    cost = [list(after) if spec.accepting[q] else [UNREACHABLE] * n_v for q in range(n_q)]
    end: list[list[int | None]] = [list(range(n_v)) if spec.accepting[q] else [None] * n_v
                                   for q in range(n_q)]
    heap, preds = _seeds(spec, into, after)
    pausable = tuple(d and not a for d, a in zip(spec.decomposition, spec.accepting)) if pauses else None
    if pauses:
        heap += _paused_seeds(spec, into, pausable, after)
    heapq.heapify(heap)
    empty_sources = _sources(spec, 0)
    pops = 0
    while heap:
        c, v, q, last = heapq.heappop(heap)
        pops += 1
        if check is not None and not pops % CHECK_EVERY:
            check()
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


def _seeds(spec: SpecTable, into, after):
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
                    if after[v] < UNREACHABLE:
                        heap.append((c + after[v], u, q, v))  # the completion ends at v
                else:
                    preds.setdefault((v, q2), []).append((u, q, c))
    return heap, preds


def _paused_seeds(spec: SpecTable, into, pausable, after) -> list[tuple[int, int, int, int]]:
    """A paused leaf that the empty letter takes to acceptance: done wherever the robot is."""
    heap = []
    for q in range(len(spec.step)):
        if pausable[q] and spec.accepting[spec.step[q][0]]:
            for v, steps in enumerate(into):
                if after[v] < UNREACHABLE:
                    heap.append((after[v], v, q, v))
                    heap.extend((c + after[v], u, q, v) for u, _, c in steps)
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
