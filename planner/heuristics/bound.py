"""Heuristic ``bound`` (ours): an admissible, consistent A* estimate.

Per leaf and robot group, over the group's exact states (modes included),
:func:`planner.heuristics.completion.cost_to_accept`:

* ``finish_costs[q][s]``: the cheapest cost for one robot in state ``s`` to
  drive the leaf's automaton from ``q`` to acceptance on its own, every step
  reading the robot's label (tests compare it with the planner's own optimum);
* ``bound_costs[q][s]``: the same in a relaxed graph that also lets the robot
  *pause* at decomposition states, so it never exceeds what any real plan pays
  for the robot that finishes the leaf.

:class:`LowerBound` turns these tables into the estimate: the search stays
optimal and gets faster.
"""

from __future__ import annotations

from functools import lru_cache

from planner.heuristics.base import Estimate
from planner.heuristics.completion import UNREACHABLE, StepGraph, cost_to_accept
from planner.hierarchy import SpecTable
from planner.task import Node, PlanningTask
from planner.transition import TransitionSystem

__all__ = ["LowerBound", "finish_costs", "bound_costs", "cheapest_assignment", "robot_steps",
           "UNREACHABLE"]


@lru_cache(maxsize=512)
def finish_costs(spec: SpecTable, ts: TransitionSystem) -> tuple[tuple[int, ...], ...]:
    """``[q][s]``: cheapest cost for one robot alone to complete ``spec`` from ``(q, s)``."""
    return cost_to_accept(spec, robot_steps(ts)).cost


@lru_cache(maxsize=512)
def bound_costs(spec: SpecTable, ts: TransitionSystem) -> tuple[tuple[int, ...], ...]:
    """``[q][s]``: a lower bound on what any plan pays for the robot that completes ``spec``."""
    return cost_to_accept(spec, robot_steps(ts), pauses=True).cost


@lru_cache(maxsize=32)
def robot_steps(ts: TransitionSystem) -> StepGraph:
    """A robot group's transitions as a step graph: into ``s2``, each ``s`` with a step there."""
    into: list[list[tuple[int, int, int]]] = [[] for _ in ts.states]
    for s, edges in enumerate(ts.succ):
        for s2, c in edges:
            into[s2].append((s, ts.letter[s2], c))
    return StepGraph(tuple(tuple(steps) for steps in into))


class LowerBound(Estimate):
    """Every leaf the root still needs is finished, in the end, by one robot: the one that
    has it from its current state or from a later decomposition state on.  That robot's own
    steps from now on cost at least ``bound`` from its current state, and robots' costs add
    up; so the cheapest way to hand the needed leaves to finishing robots bounds the
    remaining sum of costs from below (and, times ``1 - omega``, the remaining min-max value).
    """

    name = "bound"
    admissible = True
    width = 5  # leaves assigned exactly (the largest bounds); dropping leaves only lowers it

    def __init__(self, task: PlanningTask):
        super().__init__(task)
        h = task.hierarchy
        self.h = h
        self.robots = range(task.num_robots)
        self.tables = tuple(tuple(bound_costs(h.specs[leaf], ts) for ts in task.systems) for leaf in h.leaves)
        self.takeover = tuple(_takeover_states(h.specs[leaf]) for leaf in h.leaves)
        self._needed: dict = {}

    def __call__(self, node: Node) -> float:
        robots, qs = node.robots, node.qs
        values = []  # per needed leaf: its bound for each robot as the one that finishes it
        for leaf in self.needed(qs, node.done):
            tables, takeover = self.tables[leaf], self.takeover[leaf][qs[leaf]]
            values.append([min(tables[r][q][robots[r]] for q in takeover) for r in self.robots])
        return cheapest_assignment(values, self.width)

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
