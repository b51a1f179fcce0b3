"""What the team model and every heuristic are built from, and the search node they share.

A :class:`PlanningTask` is one problem compiled to tables: the world, the spec
hierarchy over the world's letters, each robot's transition system and start
state.  A :class:`Node` is one vertex of the hierarchical team models (see
``hltl.planner.team``): a named tuple, so the search hashes and compares it at tuple
speed while code reads its fields by name.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

from hltl.planner.hierarchy import Hierarchy
from hltl.planner.transition import TransitionSystem
from hltl.planner.world import World

__all__ = ["PlanningTask", "Node"]


@dataclass(frozen=True, eq=False)
class PlanningTask:
    world: World
    hierarchy: Hierarchy
    systems: tuple[TransitionSystem, ...]  # per robot
    starts: tuple[int, ...]                # per robot: its start state id
    check: Callable[[], None] | None = None  # raises hltl.grammar.budget.Stopped past the plan's budget

    @property
    def num_robots(self) -> int:
        return len(self.systems)


class Node(NamedTuple):
    """The product automaton being searched (``robot`` on ``leaf``) and the whole team's state."""

    robot: int                # the robot at work
    leaf: int                 # the leaf it works on
    robots: tuple[int, ...]   # every robot's state id
    qs: tuple[int, ...]       # every spec's automaton state
    done: int                 # bits: the specs whose output word has been true
    fresh: int = 0            # bits: robots whose last step made progress (heuristic "switch")
