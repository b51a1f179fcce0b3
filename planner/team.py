"""Hierarchical team models (the paper's Section "Problem Formulation"), on the fly.

A node is ``(r, leaf, robots, qs, done)``: the robot and leaf whose product
automaton is being searched, every robot's state id, every spec's automaton
state, and the bit mask of specs whose output word has been true.  Edges:

* in-spec transition: robot ``r`` takes one step of its transition system; this
  is one instant of the plan, at which ``leaf`` reads the robot's new label and
  every other spec reads its letter (``Hierarchy.advance``, which also does the
  paper's UpdateNonLeafSpecs);
* in-spec switch ``r -> r+1`` at a decomposition state of ``leaf``;
* inter-spec type I (same robot, another leaf; both at decomposition states) and
  type II (from a completed leaf to robot 1 on another leaf).

Because every spec reads a letter at every instant, the sequence of in-spec
transitions on a path *is* a state-specification sequence under the
output-word semantics; the search's model and the verifier agree exactly.
Leaves that have completed (or whose ancestor has) take no more in-spec
transitions: one completion suffices (bounded one-time satisfaction).
"""

from __future__ import annotations

from planner.hierarchy import Hierarchy
from planner.transition import TransitionSystem

__all__ = ["TeamModel", "HEURISTICS", "leaf_precedence"]

HEURISTICS = ("order", "switch", "automaton", "distance")


class TeamModel:
    """The search task: initial nodes, goal test, successors with costs."""

    def __init__(self, hierarchy: Hierarchy, systems: tuple[TransitionSystem, ...],
                 starts: tuple[int, ...], *, order: bool = False, switch: bool = False):
        self.h = hierarchy
        self.systems = systems
        self.starts = starts
        self.n = len(systems)
        self.leaves = tuple(hierarchy.leaves)
        self.lineage = tuple(hierarchy.lineage_mask(i) for i in self.leaves)
        self.root_bit = 1 << hierarchy.root
        self.use_order = order
        self.use_switch = switch
        self.precedes = leaf_precedence(hierarchy) if order else (0,) * len(self.leaves)
        self.essential = [{s} for s in starts]
        self._advance: dict = {}
        self._satisfied: dict = {}
        self._progress: dict = {}
        specs = hierarchy.specs
        self._decomp = tuple(specs[i].decomposition for i in self.leaves)
        self._succ = tuple(ts.succ for ts in systems)
        self._letter = tuple(ts.letter for ts in systems)

    # --- the task protocol ---------------------------------------------------------

    def initial_nodes(self) -> list[tuple]:
        qs, done = self.h.initial()
        first = [leaf for leaf in self.leaves if not (self.use_order and self.precedes[leaf])]
        return [(0, leaf, self.starts, qs, done) for leaf in first or self.leaves]

    def is_goal(self, node: tuple) -> bool:
        return bool(node[4] & self.root_bit)

    def successors(self, node: tuple) -> list[tuple[tuple, int, int]]:
        """``(node, acting robot, cost)`` for every edge; switches have robot -1 and cost 0."""
        r, leaf, robots, qs, done = node
        out = []
        if not done & self.lineage[leaf]:
            out.extend(self._steps(r, leaf, robots, qs, done))
            if r + 1 < self.n and self._switchable(leaf, qs, done) and self._essential_pair(robots, r, r + 1):
                out.append(((r + 1, leaf, robots, qs, done), -1, 0))
        out.extend(self._inter_spec(r, leaf, robots, qs, done))
        return out

    # --- edges -----------------------------------------------------------------------

    def _steps(self, r, leaf, robots, qs, done):
        memo = self._advance
        s = robots[r]
        letters = self._letter[r]
        decomp = self._decomp[leaf]
        rank = self.h.specs[leaf].progress
        before = qs[leaf]
        for s2, cost in self._succ[r][s]:
            key = (qs, done, leaf, letters[s2])
            found = memo.get(key)
            if found is None:
                qs2, fired = self.h.advance(qs, leaf, letters[s2])
                found = memo[key] = (qs2, fired, self.h.root_alive(qs2, done | fired))
            qs2, fired, alive = found
            if not alive:
                continue  # the root can no longer complete on this run
            if self.use_switch and (fired >> leaf & 1 or (decomp[qs2[leaf]] and rank[qs2[leaf]] > rank[before])):
                self.essential[r].add(s2)  # progress to a decomposition state: an essential state
            robots2 = robots[:r] + (s2,) + robots[r + 1:]
            yield (r, leaf, robots2, qs2, done | fired), r, cost

    def _inter_spec(self, r, leaf, robots, qs, done):
        here_ok = self._switchable(leaf, qs, done)
        completed = bool(done >> leaf & 1)
        if not (here_ok or completed):
            return
        satisfied = self._satisfied_leaves(done) if self.use_order else 0
        for other in self.leaves:
            if other == leaf or not self._switchable(other, qs, done):
                continue
            if self.use_order and not self._order_allows(other, leaf, satisfied):
                continue
            if here_ok and self._essential_pair(robots, r, r):
                yield (r, other, robots, qs, done), -1, 0
            if completed and r != 0 and self._essential_pair(robots, r, 0):
                yield (0, other, robots, qs, done), -1, 0

    def _switchable(self, leaf: int, qs, done: int) -> bool:
        return bool(done >> leaf & 1) or self._decomp[leaf][qs[leaf]]

    def _essential_pair(self, robots, r: int, r2: int) -> bool:
        if not self.use_switch:
            return True
        return robots[r] in self.essential[r] and robots[r2] in self.essential[r2]

    # --- heuristic 1: temporal order between leaves ----------------------------------

    def _satisfied_leaves(self, done: int) -> int:
        found = self._satisfied.get(done)
        if found is None:
            found = 0
            for leaf in self.leaves:
                if done & self.lineage[leaf]:
                    found |= 1 << leaf
            self._satisfied[done] = found
        return found

    def _order_allows(self, target: int, current: int, satisfied: int) -> bool:
        """Switch only to an unsatisfied leaf whose predecessors (but ``current``) are done."""
        if satisfied >> target & 1:
            return False
        return not (self.precedes[target] & ~satisfied & ~(1 << current))

    # --- heuristic 3: automaton-state guidance (and grid distance) -------------------

    def guide(self, weight: float, cost_to_go=None, ahead_weight: float = 1.0):
        """``node -> -weight * c_q(node) [+ estimated cost to go]`` for the search."""
        progress = self.task_progress
        if cost_to_go is None:
            return lambda node: -weight * progress(node)
        estimate, end_cell, lineage = cost_to_go.estimate, cost_to_go.end_cell, self.lineage
        specs, root, sufficient = self.h.specs, self.h.root, self._sufficient_children()
        leaves = self.leaves
        initial = tuple(specs[leaf].initial for leaf in leaves)

        def summed(node):
            """Every open leaf counts: exact when no non-leaf offers alternatives (the fast path).

            A leaf not yet begun may also start where the robot at work will end
            its leaf: one robot doing both, one after the other."""
            r, current, robots, qs, done = node
            there = -1 if done & lineage[current] else end_cell(current, qs[current], r, robots[r])
            total = 0
            for leaf in leaves:
                if not done & lineage[leaf]:
                    fresh = leaf != current and qs[leaf] == initial[leaf]
                    total += estimate(leaf, qs[leaf], robots, there if fresh else -1)
            return ahead_weight * total - weight * progress(node) if weight else ahead_weight * total

        if all(len(options) <= 1 for per_state in sufficient.values() for options in per_state):
            return summed

        def value(node):
            qs, done = node[3], node[4]

            def ahead(i: int) -> int:
                """Estimated cost to complete spec ``i``: leaves by distance, a non-leaf by
                its cheapest sufficient set of children (a disjunction costs one branch)."""
                if done >> i & 1:
                    return 0
                if i < self.h.num_leaves:  # robots' cells only: chains made (1∨2)∧3 slow here
                    return 0 if done & lineage[i] else estimate(i, qs[i], node[2])
                kids = specs[i].children
                options = sufficient[i][qs[i]]
                return min((sum(ahead(kids[b]) for b in bits) for bits in options), default=0)

            total = ahead(root)
            return ahead_weight * total - weight * progress(node) if weight else ahead_weight * total

        return value

    def _sufficient_children(self) -> dict[int, list[tuple[tuple[int, ...], ...]]]:
        """Per non-leaf and automaton state: the minimal sets of children (as child positions)
        whose completion, one at a time in some order, leads to acceptance."""
        result = {}
        for i, spec in enumerate(self.h.specs):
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

    def task_progress(self, node: tuple) -> int:
        """c_q: the summed progress of all leaves (a completed leaf counts in full)."""
        key = (node[3], node[4])
        found = self._progress.get(key)
        if found is None:
            qs, done = key
            found = 0
            for leaf in self.leaves:
                table = self.h.specs[leaf]
                found += table.max_progress if done & self.lineage[leaf] else table.progress[qs[leaf]]
            self._progress[key] = found
        return found


def leaf_precedence(h: Hierarchy) -> tuple[int, ...]:
    """For each leaf, the bit mask of leaves that must complete before it.

    Read off the non-leaf automata: child ``a`` precedes sibling ``b`` when no
    accepted word (over the empty letter and single children) has ``b`` occur
    before ``a`` has; the relation is inherited by the leaves below them.
    """
    below = [0] * len(h.specs)  # leaves under each spec
    for leaf in h.leaves:
        i = leaf
        while i is not None:
            below[i] |= 1 << leaf
            i = h.parent[i]
    precedes = [0] * h.num_leaves
    for table in h.specs:
        for a_bit, a in enumerate(table.children):
            for b_bit, b in enumerate(table.children):
                if a != b and not _can_come_first(table, a_bit, b_bit):
                    for leaf in h.leaves:
                        if below[b] >> leaf & 1:
                            precedes[leaf] |= below[a]
    return tuple(precedes)


def _can_come_first(table, a_bit: int, b_bit: int) -> bool:
    """Whether some accepted word has child ``b`` complete while ``a`` has not yet.

    Words complete each child at most once (bounded one-time satisfaction).
    """
    singles = [1 << i for i in range(len(table.children))]
    start = (table.initial, 0, False)  # (state, children used, b came before a)
    seen, stack = {start}, [start]
    while stack:
        q, used, early = stack.pop()
        if early and table.accepting[q]:
            return True
        for mask in [0] + [m for m in singles if not used & m]:
            state = (table.step[q][mask], used | mask,
                     early or (mask >> b_bit & 1 == 1 and not used >> a_bit & 1))
            if state not in seen:
                seen.add(state)
                stack.append(state)
    return False
