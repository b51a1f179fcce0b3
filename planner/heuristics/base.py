"""The one interface every heuristic has (after pyperplan's ``heuristics/``).

``__init__(task)`` precomputes from a :class:`hltl.planner.task.PlanningTask`;
``__call__`` evaluates.  Two kinds:

* a :class:`Pruning` heuristic is asked about switch edges,
  ``prune(node, successor) -> bool`` (keep it?), and about where the search may
  start, ``prune.starts(node)``; it changes the team model, so "infeasible"
  then means "none in the pruned model";
* an :class:`Estimate` returns a number for a node, ``estimate(node)``, that the
  search adds (times its weight) to the node's cost in its priority; it only
  reorders the search, and an ``admissible`` one (never above the cost still
  to pay) keeps it optimal.
"""

from __future__ import annotations

from typing import ClassVar

from hltl.planner.task import Node, PlanningTask

__all__ = ["Heuristic", "Pruning", "Estimate"]


class Heuristic:
    name: ClassVar[str]
    kind: ClassVar[str]

    def __init__(self, task: PlanningTask):
        self.task = task


class Pruning(Heuristic):
    kind = "pruning"

    def __call__(self, node: Node, successor: Node) -> bool:
        """Whether the team model keeps the switch edge ``node -> successor``."""
        raise NotImplementedError

    def starts(self, node: Node) -> bool:
        """Whether the search may start at ``node``."""
        return True


class Estimate(Heuristic):
    kind = "estimate"
    admissible: ClassVar[bool] = False

    def __call__(self, node: Node) -> float:
        raise NotImplementedError
