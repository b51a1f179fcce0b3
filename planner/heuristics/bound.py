"""Heuristic ``bound`` (ours): an admissible, consistent A* estimate.

Per leaf and robot group, over the group's exact states (modes included),
:func:`hltl.planner.heuristics.completion.cost_to_accept`:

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

from hltl.planner.heuristics.base import Estimate
from hltl.planner.heuristics.chains import atomic_start, chain_precedence, chain_tables
from hltl.planner.heuristics.completion import UNREACHABLE, cost_to_accept, remembered, robot_steps
from hltl.planner.hierarchy import Hierarchy, SpecTable
from hltl.planner.task import Node, PlanningTask
from hltl.planner.transition import TransitionSystem

__all__ = ["LowerBound", "finish_costs", "bound_costs", "cheapest_assignment", "assign", "UNREACHABLE"]


def finish_costs(spec: SpecTable, ts: TransitionSystem, check=None) -> tuple[tuple[int, ...], ...]:
    """``[q][s]``: cheapest cost for one robot alone to complete ``spec`` from ``(q, s)``."""
    return remembered(("finish", spec, ts), lambda: cost_to_accept(spec, robot_steps(ts), check=check).cost)


def bound_costs(spec: SpecTable, ts: TransitionSystem, check=None) -> tuple[tuple[int, ...], ...]:
    """``[q][s]``: a lower bound on what any plan pays for the robot that completes ``spec``."""
    return remembered(("bound", spec, ts),
                      lambda: cost_to_accept(spec, robot_steps(ts), pauses=True, check=check).cost)


class LowerBound(Estimate):
    """Every leaf the root still needs is finished, in the end, by one robot: the one that
    has it from its current state or from a later decomposition state on.  That robot's own
    steps from now on cost at least ``bound`` from its current state, and robots' costs add
    up; so the cheapest way to hand the needed leaves to finishing robots bounds the
    remaining sum of costs from below (and, times ``1 - omega``, the remaining min-max value).

    A robot finishing several leaves pays for all of them: for leaves atomic at their
    initial state, at least the cheapest chain of them one after another
    (``hltl.planner.heuristics.chains``), for the others at least the largest single bound.
    A leaf in the middle of its block (atomic where it is) can only be finished by the
    robot at work.
    """

    name = "bound"
    admissible = True
    width = 5  # leaves assigned exactly (the largest bounds); dropping leaves only lowers it

    def __init__(self, task: PlanningTask):
        super().__init__(task)
        h = task.hierarchy
        self.h = h
        self.robots = range(task.num_robots)
        leaves = tuple(h.specs[leaf] for leaf in h.leaves)
        self.check = task.check
        self.tables = tuple(tuple(bound_costs(spec, ts, task.check) for ts in task.systems) for spec in leaves)
        self.takeover = tuple(_takeover_states(spec) for spec in leaves)
        self.initial = tuple(spec.initial for spec in leaves)
        self.chainable = tuple(atomic_start(spec, self.takeover[i][spec.initial]) for i, spec in enumerate(leaves))
        order = _precedence(h, self.chainable)
        self.chains = tuple(chain_tables(leaves, ts, order) for ts in task.systems)
        self.locked = tuple(tuple(t == (q,) and not spec.decomposition[q] for q, t in enumerate(self.takeover[i]))
                            for i, spec in enumerate(leaves))
        self._needed: dict = {}
        self._alone: dict = {}
        self._memo: dict = {}

    def __call__(self, node: Node) -> float:
        robots, qs, done = node.robots, node.qs, node.done
        needed = self.needed(qs, done)
        if not needed:
            return 0
        leaf = node.leaf
        locked = leaf if leaf in needed and self.locked[leaf][qs[leaf]] else None
        key = (robots, qs, done, locked, node.robot if locked is not None else None)
        found = self._memo.get(key)
        if found is None:
            chosen = self._widest(needed, qs, robots)
            states = tuple(qs[i] for i in chosen)
            found = assign([self._subsets(r, robots[r], chosen, states, locked, node.robot) for r in self.robots])
            self._memo[key] = found
        return found

    def _single(self, leaf: int, q: int, r: int, s: int) -> int:
        tables = self.tables[leaf][r]
        return min(tables[p][s] for p in self.takeover[leaf][q])

    def _widest(self, needed: tuple[int, ...], qs, robots) -> tuple[int, ...]:
        if len(needed) <= self.width:
            return needed
        best = {leaf: min(self._single(leaf, qs[leaf], r, robots[r]) for r in self.robots) for leaf in needed}
        return tuple(sorted(needed, key=best.get, reverse=True)[:self.width])

    def _subsets(self, r: int, s: int, chosen, states, locked, at_work: int) -> list[int]:
        """What robot ``r`` in state ``s`` pays at least to finish each subset of ``chosen``."""
        mine = locked if r == at_work else None
        key = (r, s, chosen, states, locked, mine)
        found = self._alone.get(key)
        if found is not None:
            return found
        singles, chainable = [], 0
        for bit, (leaf, q) in enumerate(zip(chosen, states)):
            if leaf == locked and r != at_work:
                singles.append(UNREACHABLE)  # only the robot at work can finish it
                continue
            singles.append(self._single(leaf, q, r, s))
            if leaf == mine or (self.chainable[leaf] and q == self.initial[leaf]):
                chainable |= 1 << bit
        chains = self.chains[r]
        full = (1 << len(chosen)) - 1
        found = [0] * (full + 1)
        for mask in range(1, full + 1):
            low = mask & -mask
            value = max(found[mask ^ low], singles[low.bit_length() - 1])
            part = mask & chainable
            if part and part & (part - 1):  # two or more leaves chained
                leaves = sum(1 << chosen[b] for b in range(len(chosen)) if part >> b & 1)
                if mine is not None and leaves >> mine & 1:
                    chain = chains.first(leaves, mine, self.check)[states[chosen.index(mine)]][s]
                else:
                    chain = chains.rest(leaves, self.check)[s]
                value = max(value, chain)
            found[mask] = value
        self._alone[key] = found
        return found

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


def assign(alone: list[list[int]]) -> int:
    """``min over ways to split the leaves among robots of sum_r alone[r][subset of r]``.

    ``alone[r][mask]`` is what robot ``r`` pays at least to finish the leaves of
    ``mask``; dynamic programming over subsets, robot by robot.
    """
    full = len(alone[0]) - 1
    best = alone[0][:]
    for mine in alone[1:]:
        new = best[:]
        for mask in range(1, full + 1):
            sub = mask
            while sub:
                value = best[mask ^ sub] + mine[sub]
                if value < new[mask]:
                    new[mask] = value
                sub = (sub - 1) & mask
        best = new
    return best[full]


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
    alone = []
    for r in range(len(values[0])):
        mine = [0] * (full + 1)  # robot r finishing exactly the leaves of a subset
        for mask in range(1, full + 1):
            low = mask & -mask
            mine[mask] = max(mine[mask ^ low], values[low.bit_length() - 1][r])
        alone.append(mine)
    return assign(alone)


@lru_cache(maxsize=16)
def _precedence(h: Hierarchy, chainable: tuple[bool, ...]) -> tuple[int, ...]:
    return chain_precedence(h, chainable)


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
