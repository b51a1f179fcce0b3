"""Hierarchical team models (the paper's Section "Problem Formulation"), on the fly.

A :class:`hltl.planner.task.Node` names the robot and leaf whose product automaton
is being searched, every robot's state id, every spec's automaton state, and
the bit mask of specs whose output word has been true.  Edges:

* in-spec transition: the robot at work takes one step of its transition
  system; this is one instant of the plan, at which the leaf reads the robot's
  new label and every other spec reads its letter (``Hierarchy.advance``, which
  also does the paper's UpdateNonLeafSpecs);
* in-spec switch ``r -> r+1`` at a decomposition state of the leaf;
* inter-spec type I (same robot, another leaf; both at decomposition states) and
  type II (from a completed leaf to robot 1 on another leaf).

Because every spec reads a letter at every instant, the sequence of in-spec
transitions on a path *is* a state-specification sequence under the
output-word semantics; the search's model and the verifier agree exactly.
Leaves that have completed (or whose ancestor has) take no more in-spec
transitions: one completion suffices (bounded one-time satisfaction).

Pruning heuristics (``hltl.planner.heuristics``: ``order``, ``switch``) are asked
about every switch edge and every start node.  A node's successors depend on
the node alone: the model keeps no state that the search's order could change
(its tables are caches of pure functions).
"""

from __future__ import annotations

from hltl.planner.heuristics.base import Pruning
from hltl.planner.heuristics.switch import EssentialSwitches
from hltl.planner.task import Node, PlanningTask

__all__ = ["TeamModel", "SWITCH"]

SWITCH = None  # the acting robot of a switch edge: no robot acts, nothing is paid

_node = tuple.__new__  # Node(...) without the keyword handling: the hot loop builds many


class TeamModel:
    """The search task: initial nodes, goal test, successors with costs."""

    def __init__(self, task: PlanningTask, prunes: tuple[Pruning, ...] = ()):
        h = task.hierarchy
        self.h = h
        self.task = task
        self.n = task.num_robots
        self.leaves = tuple(h.leaves)
        self.lineage = tuple(h.lineage_mask(i) for i in self.leaves)
        self.root_bit = 1 << h.root
        self.prunes = tuple(prunes)
        marks = [p for p in self.prunes if isinstance(p, EssentialSwitches)]
        self._progress = marks[0].progress if marks else None
        self._advance: dict = {}
        self._decomp = tuple(h.specs[i].decomposition for i in self.leaves)
        self._succ = tuple(ts.succ for ts in task.systems)
        self._letter = tuple(ts.letter for ts in task.systems)

    # --- the task protocol ---------------------------------------------------------

    def initial_nodes(self) -> list[Node]:
        qs, done = self.h.initial()
        every = [Node(0, leaf, self.task.starts, qs, done) for leaf in self.leaves]
        return [n for n in every if all(p.starts(n) for p in self.prunes)] or every

    def is_goal(self, node: Node) -> bool:
        return bool(node.done & self.root_bit)

    def successors(self, node: Node) -> list[tuple[Node, int | None, int]]:
        """``(node, acting robot, cost)`` for every edge; switches have robot ``SWITCH`` and cost 0."""
        r, leaf, robots, qs, done, fresh = node
        out = []
        if not done & self.lineage[leaf]:
            out.extend(self._steps(node))
            if r + 1 < self.n and self._switchable(leaf, qs, done):
                self._switch(out, node, _node(Node, (r + 1, leaf, robots, qs, done, fresh)))
        here_ok = self._switchable(leaf, qs, done)
        completed = bool(done >> leaf & 1)
        if here_ok or completed:
            for other in self.leaves:
                if other == leaf or not self._switchable(other, qs, done):
                    continue
                if here_ok:  # inter-spec type I: the same robot on another leaf
                    self._switch(out, node, _node(Node, (r, other, robots, qs, done, fresh)))
                if completed and r != 0:  # type II: robot 1 on another leaf
                    self._switch(out, node, _node(Node, (0, other, robots, qs, done, fresh)))
        return out

    # --- edges -----------------------------------------------------------------------

    def _steps(self, node: Node):
        memo, h = self._advance, self.h
        r, leaf, robots, qs, done, fresh = node
        letters = self._letter[r]
        progress = None if self._progress is None else self._progress[leaf][qs[leaf]]
        bit = 1 << r
        for s2, cost in self._succ[r][robots[r]]:
            key = (qs, done, leaf, letters[s2])
            found = memo.get(key)
            if found is None:
                qs2, fired = h.advance(qs, leaf, letters[s2])
                found = memo[key] = (qs2, fired, h.root_alive(qs2, done | fired))
            qs2, fired, alive = found
            if not alive:
                continue  # the root can no longer complete on this run
            marks = fresh
            if progress is not None:  # the "switch" heuristic's mark: did this step make progress?
                marks = fresh | bit if fired >> leaf & 1 or progress[qs2[leaf]] else fresh & ~bit
            robots2 = robots[:r] + (s2,) + robots[r + 1:]
            yield _node(Node, (r, leaf, robots2, qs2, done | fired, marks)), r, cost

    def _switch(self, out: list, node: Node, successor: Node) -> None:
        for prune in self.prunes:
            if not prune(node, successor):
                return
        out.append((successor, SWITCH, 0))

    def _switchable(self, leaf: int, qs: tuple[int, ...], done: int) -> bool:
        """A switch may leave or enter ``leaf`` at a decomposition state, or once it completed."""
        return bool(done >> leaf & 1) or self._decomp[leaf][qs[leaf]]
