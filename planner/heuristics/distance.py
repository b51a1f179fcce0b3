"""Heuristic ``distance`` (ours): an estimate of the cost still to pay.

For every open leaf, the relaxed cost (modes ignored, preconditions kept) for
the nearest robot to drive the leaf's automaton from its current state to
acceptance: :func:`hltl.planner.heuristics.completion.cost_to_accept` over the
world's cells, once per leaf.  A leaf not yet begun may also be counted from
the cell where the robot at work will end its current leaf (the same tables
record where each cheapest completion ends): one robot doing two leaves one
after the other is often cheapest.

The leaf estimates are combined up the tree through the non-leaf automata: a
non-leaf costs its cheapest minimal set of children that leads it to
acceptance from its current state, so a disjunction costs one branch, not all.
When no non-leaf offers alternatives this is the plain sum over open leaves
(the fast path); with alternatives the leaves are counted from the robots'
cells only (the end-cell estimate made ``(1∨2)∧3`` slow).
"""

from __future__ import annotations

from functools import lru_cache

from hltl.planner.heuristics.base import Estimate
from hltl.planner.heuristics.completion import UNREACHABLE, Completion, StepGraph, cost_to_accept, remembered
from hltl.planner.hierarchy import SpecTable
from hltl.planner.task import Node, PlanningTask
from hltl.planner.transition import world_letters
from hltl.planner.world import World

__all__ = ["DistanceToGo", "relaxed_steps", "sufficient_children"]


class DistanceToGo(Estimate):
    name = "distance"

    def __init__(self, task: PlanningTask):
        super().__init__(task)
        h, world = task.hierarchy, task.world
        self.h = h
        index = {c: i for i, c in enumerate(world.free_cells)}
        self.cell_of = tuple(tuple(index[s[0]] for s in ts.states) for ts in task.systems)
        same = all(ts is task.systems[0] for ts in task.systems)
        self._shared = self.cell_of[0] if same and task.systems else None  # one group: one table
        self.lineage = tuple(h.lineage_mask(leaf) for leaf in h.leaves)
        self.initial = tuple(h.specs[leaf].initial for leaf in h.leaves)
        self.sufficient = sufficient_children(h.specs)
        self._world = world
        self._tables: dict[int, Completion] = {}
        self._idle: dict[tuple[int, ...], dict] = {}  # the other robots' cells -> their nearest per (leaf, q)
        plain = all(len(options) <= 1 for per_state in self.sufficient.values() for options in per_state)
        self.cost_to_go = self._summed if plain else self._through_tree  # chosen once per task

    def __call__(self, node: Node) -> float:
        return self.cost_to_go(node)

    def cells(self, robots: tuple[int, ...]) -> tuple[int, ...]:
        """The robots' cells (as cell indices)."""
        if self._shared is not None:
            return tuple(map(self._shared.__getitem__, robots))
        return tuple(cells[s] for cells, s in zip(self.cell_of, robots))

    def _nearest(self, leaf: int, q: int, cells: tuple[int, ...]) -> int:
        """The relaxed cost to complete ``leaf`` from ``q`` for the robot nearest to it."""
        return min(map(self.completion(leaf).cost[q].__getitem__, cells))

    def end_cell(self, leaf: int, q: int, robot: int, state: int) -> int | None:
        """Where ``robot`` in ``state`` ends ``leaf`` from ``q`` on its cheapest way (None: never)."""
        return self.completion(leaf).end[q][self.cell_of[robot][state]]

    def completion(self, leaf: int) -> Completion:
        found = self._tables.get(leaf)
        if found is None:
            spec, world = self.h.specs[leaf], self._world
            found = self._tables[leaf] = remembered(
                ("cells", world, spec), lambda: cost_to_accept(spec, relaxed_steps(world), check=self.task.check))
        return found

    def _summed(self, node: Node) -> int:
        """Every open leaf counts; one not yet begun may start where the robot at work ends.

        The nearest robot is the nearer of the robot at work and the nearest of the others,
        which all the steps of one expansion share (remembered per the others' cells)."""
        robot, current, robots, qs, done, _ = node
        lineage, cells = self.lineage, self.cells(robots)
        here = cells[robot]
        others = cells[:robot] + (-1,) + cells[robot + 1:]
        idle = self._idle.get(others)
        if idle is None:
            idle = self._idle[others] = {}
        there = None if done & lineage[current] else self.end_cell(current, qs[current], robot, robots[robot])
        total = 0
        for leaf, initial in enumerate(self.initial):
            if not done & lineage[leaf]:
                q = qs[leaf]
                row = self.completion(leaf).cost[q]
                far = idle.get((leaf, q))
                if far is None:
                    far = idle[(leaf, q)] = min((row[c] for c in others if c >= 0), default=UNREACHABLE)
                best = min(far, row[here])
                if there is not None and leaf != current and q == initial:
                    best = min(best, row[there])
                total += best
        return total

    def _through_tree(self, node: Node) -> int:
        qs, done, cells = node.qs, node.done, self.cells(node.robots)
        specs, lineage, sufficient = self.h.specs, self.lineage, self.sufficient
        num_leaves = self.h.num_leaves

        def ahead(i: int) -> int:
            """Leaves by distance, a non-leaf by its cheapest sufficient set of children."""
            if done >> i & 1:
                return 0
            if i < num_leaves:
                return 0 if done & lineage[i] else self._nearest(i, qs[i], cells)
            kids = specs[i].children
            return min((sum(ahead(kids[b]) for b in bits) for bits in sufficient[i][qs[i]]), default=0)

        return ahead(self.h.root)


def sufficient_children(specs: tuple[SpecTable, ...]) -> dict[int, list[tuple[tuple[int, ...], ...]]]:
    """Per non-leaf and automaton state: the minimal sets of children (as child positions)
    whose completion, one at a time in some order, leads to acceptance."""
    result = {}
    for i, spec in enumerate(specs):
        if spec.leaf:
            continue
        width = len(spec.children)
        per_state = []
        for q in range(len(spec.step)):
            found: set[int] = set()
            seen, stack = {(q, 0)}, [(q, 0)]
            while stack:
                state, used = stack.pop()
                if spec.accepting[state]:
                    found.add(used)
                for bit in [0] + [1 << b for b in range(width) if not used >> b & 1]:
                    nxt = (spec.step[state][bit], used | bit)
                    if nxt not in seen:
                        seen.add(nxt)
                        stack.append(nxt)
            minimal = [m for m in found if not any(o != m and o & m == o for o in found)]
            per_state.append(tuple(tuple(b for b in range(width) if m >> b & 1) for m in minimal))
        result[i] = per_state
    return result


@lru_cache(maxsize=8)
def relaxed_steps(world: World) -> StepGraph:
    """Steps between cells with modes ignored: into cell j, from each cell i that moves there,
    one step per action whose precondition holds at i, showing j's regions and the action;
    it costs 1 for moving plus 1 for a non-default action."""
    cells = world.free_cells
    index = {c: i for i, c in enumerate(cells)}
    model = world.actions
    options: dict[frozenset[str], list[tuple[int, str]]] = {}
    for letter_id, letter in enumerate(world_letters(world).sets):
        actions = [a for a in letter if a in model.actions]
        if len(actions) == 1:
            options.setdefault(letter - {actions[0]}, []).append((letter_id, actions[0]))
    moves = tuple(tuple(index[m] for m in world.moves(c)) for c in cells)
    return StepGraph(tuple(
        tuple((i, letter, (i != j) + (action != model.default))
              for i in range(len(cells)) if j in moves[i]
              for letter, action in options.get(world.regions_at(cells[j]), ())
              if model.allowed_at(action, world.regions_at(cells[i])))
        for j in range(len(cells))))
