"""Search guidance: automaton progress (the paper's heuristic 3) and cost to go.

``progress`` is the paper's task-level cost c_q, the summed progress of all
leaves; weighted by ``w`` it is subtracted from a node's priority, so nodes
closer to satisfaction come first.

``CostToGo`` (heuristic "distance") estimates the cost still needed: for each
leaf not yet done, the cheapest way for the nearest robot to drive the leaf's
automaton from its current state to acceptance, in a relaxed model (the robot
may take any action anywhere its precondition allows; modes are ignored).  The
tables are computed per (leaf, automaton state) on first use by a backward
Dijkstra over (cell, automaton state), about a thousand nodes.
"""

from __future__ import annotations

import heapq
from functools import lru_cache

from planner.hierarchy import SpecTable
from planner.transition import Letters, TransitionSystem
from planner.world import World

__all__ = ["CostToGo", "FAR"]

FAR = 10**6


class CostToGo:
    """``table(leaf, q)[cell]``: relaxed cost for one robot at ``cell`` to complete ``leaf`` from ``q``."""

    def __init__(self, world: World, letters: Letters, specs: tuple[SpecTable, ...],
                 systems: tuple[TransitionSystem, ...]):
        self.specs = specs
        self.world = world
        index = {c: i for i, c in enumerate(world.free_cells)}
        self.cell_of = tuple(tuple(index[s[0]] for s in ts.states) for ts in systems)
        self.enter = _entries(world, letters)
        self._tables: dict[int, tuple[tuple[int, ...], ...]] = {}

    def estimate(self, leaf: int, q: int, robots: tuple[int, ...], also: int = -1) -> int:
        """The nearest robot's relaxed cost to complete ``leaf`` from ``q``; with ``also``, a
        cell where some robot will be (see :meth:`end_cell`) counts as a robot's cell too."""
        row = self.table(leaf, q)
        best = min(row[cells[s]] for cells, s in zip(self.cell_of, robots))
        return min(best, row[also]) if also >= 0 else best

    def end_cell(self, leaf: int, q: int, robot: int, state: int) -> int:
        """Where robot ``robot`` in ``state`` ends ``leaf`` from ``q`` on its cheapest way (-1: never)."""
        return self._both(leaf)[1][q][self.cell_of[robot][state]]

    def table(self, leaf: int, q: int) -> tuple[int, ...]:
        return self._both(leaf)[0][q]

    def _both(self, leaf: int):
        found = self._tables.get(leaf)
        if found is None:
            found = self._tables[leaf] = _cost_to_accept(self.world, self.specs[leaf])
        return found


@lru_cache(maxsize=8)
def _entries(world: World, letters: Letters) -> tuple[tuple[tuple[int, int, int], ...], ...]:
    """For each cell j: ``(from cell i, letter id, cost)`` of every relaxed step into j.

    A step shows a letter made of j's regions and one action whose precondition
    holds at i; it costs 1 for moving plus 1 for a non-default action.
    """
    cells = world.free_cells
    index = {c: i for i, c in enumerate(cells)}
    model = world.actions
    options: dict[frozenset[str], list[tuple[int, str]]] = {}
    for letter_id, letter in enumerate(letters.sets):
        actions = [a for a in letter if a in model.actions]
        if len(actions) == 1:
            options.setdefault(letter - {actions[0]}, []).append((letter_id, actions[0]))
    moves = tuple(tuple(index[m] for m in world.moves(c)) for c in cells)
    return tuple(
        tuple((i, letter, (i != j) + (action != model.default))
              for i in range(len(cells)) if j in moves[i]
              for letter, action in options.get(world.regions_at(cells[j]), ())
              if model.allowed_at(action, world.regions_at(cells[i])))
        for j in range(len(cells)))


@lru_cache(maxsize=256)
def _cost_to_accept(world: World, spec: SpecTable) -> tuple[tuple[tuple[int, ...], ...], tuple[tuple[int, ...], ...]]:
    """Backward Dijkstra from accepting steps over (cell, automaton state) pairs.

    Returns ``(cost, end)``: ``cost[q][cell]`` and ``end[q][cell]``, the cell
    where the cheapest completion from there ends (-1 if none).  Letters that
    act alike on every state of the automaton are merged first, so each cell
    has only a handful of distinct incoming steps.
    """
    letters = len(spec.step[0])
    n_states = len(spec.accepting)
    column = {}
    kind = [column.setdefault(tuple(row[L] for row in spec.step), len(column)) for L in range(letters)]
    sample = {k: L for L, k in reversed(list(enumerate(kind)))}
    entries = []
    for steps in _entries(world, _letters_of(world)):
        best: dict[tuple[int, int], int] = {}
        for i, letter, c in steps:
            key = (i, kind[letter])
            if c < best.get(key, FAR):
                best[key] = c
        entries.append([(i, sample[k], c) for (i, k), c in best.items()])
    cost = [[FAR] * len(entries) for _ in range(n_states)]
    end = [[-1] * len(entries) for _ in range(n_states)]
    heap = []
    preds: dict[tuple[int, int], list[tuple[int, int, int]]] = {}
    for j, steps in enumerate(entries):
        for q in range(n_states):
            row = spec.step[q]
            for i, letter, c in steps:
                q2 = row[letter]
                if q2 == spec.sink:
                    continue
                if spec.accepting[q2]:
                    heap.append((c, i, q, j))  # the completion ends in cell j
                else:
                    preds.setdefault((j, q2), []).append((i, q, c))
    heapq.heapify(heap)
    while heap:
        c, i, q, last = heapq.heappop(heap)
        if c >= cost[q][i]:
            continue
        cost[q][i] = c
        end[q][i] = last
        for i0, q0, c0 in preds.get((i, q), ()):
            if c + c0 < cost[q0][i0]:
                heapq.heappush(heap, (c + c0, i0, q0, last))
    return tuple(tuple(row) for row in cost), tuple(tuple(row) for row in end)


def _letters_of(world: World) -> Letters:
    from planner.transition import world_letters

    return world_letters(world)
