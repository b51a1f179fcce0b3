"""How many instants a hierarchy's root needs at least before it completes: a guide for runs.

A run found by whole-leaf moves works one leaf at a time to its completion, so the instants
still needed are at least what the leaves still needed cost.  A leaf's cost is given per
state (the length of its least completion, or 0 when the empty letters it reads while idle
complete it).  A parent needs the cheapest word over its children that its automaton
accepts, a letter costing what the children in it need.  A child may complete from where it
is now, or again from its start later: the smaller of the two is charged, so the bound never
exceeds the truth.  An infinite bound means the root can no longer complete at all, so a
search drops the state.
"""

from __future__ import annotations

from hltl.planner.hierarchy import Hierarchy

__all__ = ["RootBound", "INF"]

INF = float("inf")


class RootBound:
    """``bound(states)``: fewest instants before the root completes (INF: never).

    ``leaf_costs[i][q]``: what completing leaf ``i`` from state ``q`` costs at least.
    """

    def __init__(self, hierarchy: Hierarchy, leaf_costs: dict[int, list[float]]):
        self.h = hierarchy
        self._leaf = leaf_costs
        self._parents: dict[tuple[int, tuple], list[float]] = {}

    def __call__(self, states: tuple[int, ...]) -> float:
        need: list[float] = [0.0] * len(states)
        for i, table in enumerate(self.h.specs):  # leaves first, parents after their children
            cost = self._leaf[i] if table.leaf else self._parent(i, tuple(need[c] for c in table.children))
            if i == self.h.root:
                return cost[states[i]]
            need[i] = min(cost[states[i]], cost[table.initial])
        raise AssertionError("the root is the last spec")

    def _parent(self, i: int, children: tuple[float, ...]) -> list[float]:
        found = self._parents.get((i, children))
        if found is None:
            table = self.h.specs[i]
            masks = {m: sum(c for bit, c in enumerate(children) if m >> bit & 1)
                     for m in range(len(table.step[0]))}
            found = self._parents[(i, children)] = _cheapest(table.step, table.accepting, masks)
        return found


def _cheapest(step, accepting, costs: dict[int, float]) -> list[float]:
    """Per state, the cheapest non-empty word to acceptance (acceptance is read after a letter)."""
    best = [INF] * len(step)
    changed = True
    while changed:
        changed = False
        for q, row in enumerate(step):
            for letter, cost in costs.items():
                s = row[letter]
                total = cost + (0 if accepting[s] else best[s])
                if total < best[q]:
                    best[q], changed = total, True
    return best
