"""Per-robot transition systems as integer tables, built once per world and group.

A robot state is ``(cell, mode, action)``: the action is the one just taken,
because it is part of the state's label.  The search never looks at these
tuples; it uses state ids, the successor lists ``succ[s] = ((s', cost), ...)``
and ``letter[s]``, the id of the state's label set among the world's letters.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from hltl.planner.world import Cell, RobotGroup, World

__all__ = ["RobotState", "TransitionSystem", "Letters", "transition_system", "world_letters",
           "step_cost"]

RobotState = tuple[Cell, str, str]


def step_cost(world: World, before: Cell, after: Cell, action: str) -> int:
    """1 for moving, plus 1 for any action but the default (the paper's unit costs)."""
    return (before != after) + (action != world.actions.default)


@dataclass(frozen=True)
class Letters:
    """The label sets a world can produce, with the empty set first (id 0)."""

    sets: tuple[frozenset[str], ...]

    def __post_init__(self):
        object.__setattr__(self, "_ids", {s: i for i, s in enumerate(self.sets)})

    def id(self, labels: frozenset[str]) -> int:
        return self._ids[labels]

    def __len__(self) -> int:
        return len(self.sets)


@dataclass(frozen=True, eq=False)  # identity: one instance per world and group (cached)
class TransitionSystem:
    """One robot group's reachable states over the whole grid, as tables."""

    states: tuple[RobotState, ...]
    succ: tuple[tuple[tuple[int, int], ...], ...]
    letter: tuple[int, ...]
    index: dict

    def start(self, world: World, cell: Cell) -> int:
        """Id of the start state at ``cell``: initial mode, default action."""
        return self.index[(cell, world.actions.initial_mode, world.actions.default)]


@lru_cache(maxsize=32)
def _states(world: World, group: RobotGroup) -> tuple[RobotState, ...]:
    """Every state reachable from a start state on any free cell, in BFS order."""
    model = world.actions
    frontier = [(cell, model.initial_mode, model.default) for cell in world.free_cells]
    seen = dict.fromkeys(frontier)
    while frontier:
        nxt = []
        for state in frontier:
            for succ, _ in _successors(world, group, state):
                if succ not in seen:
                    seen[succ] = None
                    nxt.append(succ)
        frontier = nxt
    return tuple(seen)


def _successors(world: World, group: RobotGroup, state: RobotState):
    cell, mode, _ = state
    here = world.regions_at(cell)
    for action, mode2 in world.actions.successors(mode):
        if action not in group.actions or not world.actions.allowed_at(action, here):
            continue
        for cell2 in world.moves(cell):
            yield (cell2, mode2, action), step_cost(world, cell, cell2, action)


@lru_cache(maxsize=8)
def world_letters(world: World) -> Letters:
    """All label sets robots of any group can carry, plus the empty letter."""
    sets = {frozenset(): None}
    for group in world.groups:
        for cell, _, action in _states(world, group):
            sets.setdefault(world.labels(cell, action), None)
    ordered = [frozenset()] + sorted((s for s in sets if s), key=lambda s: sorted(s))
    return Letters(tuple(ordered))


@lru_cache(maxsize=32)
def transition_system(world: World, group: RobotGroup) -> TransitionSystem:
    """The integer tables of ``group`` in ``world`` (cached: worlds are immutable)."""
    states = _states(world, group)
    index = {s: i for i, s in enumerate(states)}
    letters = world_letters(world)
    succ = tuple(
        tuple((index[s2], cost) for s2, cost in _successors(world, group, s)) for s in states
    )
    letter = tuple(letters.id(world.labels(cell, action)) for cell, _, action in states)
    return TransitionSystem(states, succ, letter, index)
