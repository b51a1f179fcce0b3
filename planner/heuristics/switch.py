"""Heuristic ``switch``: essential switch transitions (the paper's heuristic 2).

A robot's state is *essential* when it is the robot's start, or when the
robot's last step made a leaf's automaton progress to a decomposition state
(or complete the leaf); a switch is kept only when the robots it leaves and
enters are both in essential states.  The mark is part of the search node
(``Node.fresh``, set by the team model from :meth:`EssentialSwitches.progress`),
so a node's successors never depend on the order the search explores.
"""

from __future__ import annotations

from hltl.planner.heuristics.base import Pruning
from hltl.planner.task import Node, PlanningTask

__all__ = ["EssentialSwitches"]


class EssentialSwitches(Pruning):
    name = "switch"

    def __init__(self, task: PlanningTask):
        super().__init__(task)
        self.starts_of = task.starts
        specs = task.hierarchy.specs
        self.progress = tuple(_progress_table(specs[leaf]) for leaf in task.hierarchy.leaves)
        """``progress[leaf][q][q2]``: a step from ``q`` to ``q2`` makes progress to a decomposition state."""

    def essential(self, node: Node, robot: int) -> bool:
        return node.robots[robot] == self.starts_of[robot] or bool(node.fresh >> robot & 1)

    def __call__(self, node: Node, successor: Node) -> bool:
        return self.essential(node, node.robot) and self.essential(successor, successor.robot)


def _progress_table(spec) -> tuple[tuple[bool, ...], ...]:
    rank, decomposition = spec.progress, spec.decomposition
    n = len(spec.step)
    return tuple(tuple(decomposition[q2] and rank[q2] > rank[q] for q2 in range(n)) for q in range(n))
