"""Heuristic ``order``: temporal order between leaves (the paper's heuristic 1).

Child ``a`` precedes sibling ``b`` when no word the parent's automaton accepts
(each child completing at most once) has ``b`` complete before ``a``; leaves
inherit the order of the specs above them.  Inter-spec switches then go only
to unsatisfied leaves whose predecessors are done, and the search starts only
on leaves without predecessors.
"""

from __future__ import annotations

from hltl.planner.heuristics.base import Pruning
from hltl.planner.hierarchy import Hierarchy
from hltl.planner.task import Node, PlanningTask

__all__ = ["TemporalOrder", "leaf_precedence"]


class TemporalOrder(Pruning):
    name = "order"

    def __init__(self, task: PlanningTask):
        super().__init__(task)
        h = task.hierarchy
        self.precedes = leaf_precedence(h)
        self._lineage = tuple(h.lineage_mask(leaf) for leaf in h.leaves)
        self._satisfied: dict[int, int] = {}

    def starts(self, node: Node) -> bool:
        return not self.precedes[node.leaf]

    def __call__(self, node: Node, successor: Node) -> bool:
        """An inter-spec switch only to an unsatisfied leaf whose predecessors (but the
        current leaf) are done; in-spec switches stay."""
        target = successor.leaf
        if target == node.leaf:
            return True
        satisfied = self.satisfied(node.done)
        if satisfied >> target & 1:
            return False
        return not (self.precedes[target] & ~satisfied & ~(1 << node.leaf))

    def satisfied(self, done: int) -> int:
        """Bits of the leaves that (or an ancestor of which) have completed."""
        found = self._satisfied.get(done)
        if found is None:
            found = 0
            for leaf, lineage in enumerate(self._lineage):
                if done & lineage:
                    found |= 1 << leaf
            self._satisfied[done] = found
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
