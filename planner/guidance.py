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
        cells = world.free_cells
        index = {c: i for i, c in enumerate(cells)}
        # letters a robot can show on arriving at each cell, with the action's cost
        default = world.actions.default
        model = world.actions
        options: dict[frozenset[str], list[tuple[int, str]]] = {}
        for letter_id, letter in enumerate(letters.sets):
            actions = [a for a in letter if a in model.actions]
            if len(actions) == 1:
                options.setdefault(letter - {actions[0]}, []).append((letter_id, actions[0]))
        moves = tuple(tuple(index[m] for m in world.moves(c)) for c in cells)
        self.cell_of = tuple(tuple(index[s[0]] for s in ts.states) for ts in systems)
        # (from cell, letter, cost) for entering each cell; preconditions hold at the from cell
        self.enter = tuple(
            tuple((i, letter, (i != j) + (action != default))
                  for i in range(len(cells)) if j in moves[i]
                  for letter, action in options.get(world.regions_at(cells[j]), ())
                  if model.allowed_at(action, world.regions_at(cells[i])))
            for j in range(len(cells)))
        self._tables: dict[int, tuple[tuple[int, ...], ...]] = {}

    def table(self, leaf: int, q: int) -> tuple[int, ...]:
        found = self._tables.get(leaf)
        if found is None:
            found = self._tables[leaf] = self._build(self.specs[leaf])
        return found[q]

    def _build(self, spec: SpecTable) -> tuple[tuple[int, ...], ...]:
        """Backward Dijkstra from accepting arrivals over (cell, state) pairs."""
        n_cells, n_states = len(self.enter), len(spec.accepting)
        cost = [[FAR] * n_cells for _ in range(n_states)]
        heap = []
        preds: dict[tuple[int, int], list[tuple[int, int, int]]] = {}
        for j, entries in enumerate(self.enter):
            for q in range(n_states):
                row = spec.step[q]
                for i, letter, c in entries:
                    q2 = row[letter]
                    if q2 == spec.sink:
                        continue
                    if spec.accepting[q2]:
                        heap.append((c, i, q))
                    else:
                        preds.setdefault((j, q2), []).append((i, q, c))
        heapq.heapify(heap)
        while heap:
            c, i, q = heapq.heappop(heap)
            if c >= cost[q][i]:
                continue
            cost[q][i] = c
            for i0, q0, c0 in preds.get((i, q), ()):
                if c + c0 < cost[q0][i0]:
                    heapq.heappush(heap, (c + c0, i0, q0))
        return tuple(tuple(row) for row in cost)
