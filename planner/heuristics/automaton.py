"""Heuristic ``automaton``: guidance by automaton states (the paper's heuristic 3).

``c_q``, the summed progress of all leaves (a completed leaf counts in full),
is the paper's task-level cost; the estimate is ``-c_q``, so with weight ``w``
a node's priority is ``g - w * c_q`` (the paper's ``c_r + w * Δc_q`` with the
sign that favours progress): nodes closer to satisfaction come first.
"""

from __future__ import annotations

from hltl.planner.heuristics.base import Estimate
from hltl.planner.task import Node, PlanningTask

__all__ = ["AutomatonProgress"]


class AutomatonProgress(Estimate):
    name = "automaton"

    def __init__(self, task: PlanningTask):
        super().__init__(task)
        h = task.hierarchy
        self._leaves = tuple((h.specs[leaf].progress, h.specs[leaf].max_progress, h.lineage_mask(leaf))
                             for leaf in h.leaves)
        self._memo: dict = {}

    def __call__(self, node: Node) -> float:
        key = (node.qs, node.done)
        found = self._memo.get(key)
        return -(found if found is not None else self.progress(*key))

    def progress(self, qs: tuple[int, ...], done: int) -> int:
        """c_q: the summed progress of all leaves."""
        key = (qs, done)
        found = self._memo.get(key)
        if found is None:
            found = 0
            for leaf, (rank, full, lineage) in enumerate(self._leaves):
                found += full if done & lineage else rank[qs[leaf]]
            self._memo[key] = found
        return found
