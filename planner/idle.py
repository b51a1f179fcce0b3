"""What a robot does while it does not work on a leaf, as the action model allows.

The search's cost model lets idle robots stand still for free (docs/planner.md);
a plan laid out in time must show real steps for them.  Every idle instant is
one in-place step (the robot stays on its cell and takes an action its mode
allows there):

* before its first working step a robot is in its start state, where
  ``default`` keeps it for free;
* between two working steps it must get, in exactly the instants of the gap,
  to a mode from which its next working step is allowed: :func:`wait` finds
  the cheapest such steps (free with ``default`` when the next step does not
  need the mode, one retaken action such as ``camera`` when it does);
* after its last working step its mode no longer matters: :func:`settle` takes
  it to the free idle state (``default``) as cheaply as it can (``bd`` must
  first ``emptybin`` at the garbage room).

Both return None when no such steps exist (a robot that can take no action
where it stands); the caller then tries another layout.
"""

from __future__ import annotations

import heapq

from hltl.planner.transition import RobotState, step_cost
from hltl.planner.world import RobotGroup, World

__all__ = ["wait", "settle"]

EXACT_UP_TO = 16  # gaps this short are searched instant by instant; longer ones rest in a free mode


def wait(world: World, group: RobotGroup, state: RobotState, instants: int,
         then: RobotState) -> list[RobotState] | None:
    """The cheapest ``instants`` in-place steps from ``state`` after which ``then`` is a step."""
    goal = {m for m in _modes(world) if (then[2], then[1]) in world.actions.successors(m)}
    return _steps(world, group, state, instants, goal)


def settle(world: World, group: RobotGroup, state: RobotState, instants: int) -> list[RobotState] | None:
    """The cheapest ``instants`` in-place steps from ``state``, resting with ``default`` once it can."""
    return _steps(world, group, state, instants, set(_modes(world)))


def _modes(world: World) -> set[str]:
    model = world.actions
    return set(model.modes) | {model.initial_mode}


def _moves(world: World, group: RobotGroup, cell, mode: str) -> list[tuple[str, str, int]]:
    """In-place steps from ``mode`` at ``cell``: ``(action, next mode, cost)``, ``default`` first."""
    model = world.actions
    here = world.regions_at(cell)
    out = [(a, m2, step_cost(world, cell, cell, a)) for a, m2 in model.successors(mode)
           if a in group.actions and model.allowed_at(a, here)]
    return sorted(out, key=lambda move: (move[2], move[0] != model.default))


def _steps(world, group, state: RobotState, instants: int, goal: set[str]) -> list[RobotState] | None:
    if instants <= 0:
        return [] if state[1] in goal else None
    cell, mode, _ = state
    default = world.actions.default
    if mode in goal and (default, mode) in world.actions.successors(mode):  # the common case: rest
        return [(cell, mode, default)] * instants
    rest = _free_rest(world, group, cell)
    if instants > EXACT_UP_TO and rest is not None:
        into = _cheapest(world, group, cell, {mode}, {rest})
        out = _cheapest(world, group, cell, {rest}, goal)
        if into is not None and out is not None and len(into) + len(out) <= instants:
            pad = [(world.actions.default, rest)] * (instants - len(into) - len(out))
            return [(cell, m, a) for a, m in into + pad + out]
    return _exact(world, group, cell, mode, instants, goal)


def _free_rest(world, group, cell) -> str | None:
    """A mode that ``default`` keeps at no cost (the initial mode first), if there is one."""
    model = world.actions
    for mode in [model.initial_mode] + sorted(_modes(world) - {model.initial_mode}):
        if any(a == model.default and m2 == mode for a, m2, _ in _moves(world, group, cell, mode)):
            return mode
    return None


def _cheapest(world, group, cell, sources: set[str], goal: set[str]) -> list[tuple[str, str]] | None:
    """The cheapest in-place steps (any number, maybe none) from a mode in ``sources`` into ``goal``."""
    heap = [(0, 0, m, ()) for m in sorted(sources)]
    seen = set()
    while heap:
        cost, _, mode, path = heapq.heappop(heap)
        if mode in goal:
            return list(path)
        if mode in seen:
            continue
        seen.add(mode)
        for a, m2, c in _moves(world, group, cell, mode):
            heapq.heappush(heap, (cost + c, len(path) + 1, m2, path + ((a, m2),)))
    return None


def _exact(world, group, cell, mode: str, instants: int, goal: set[str]) -> list[RobotState] | None:
    """Instant by instant: the cheapest ``instants`` steps ending in a ``goal`` mode."""
    best = {mode: (0, [])}
    for _ in range(instants):
        nxt: dict[str, tuple[int, list]] = {}
        for m, (cost, path) in best.items():
            for a, m2, c in _moves(world, group, cell, m):
                if m2 not in nxt or cost + c < nxt[m2][0]:
                    nxt[m2] = (cost + c, path + [(a, m2)])
        best = nxt
    ends = [(cost, path) for m, (cost, path) in best.items() if m in goal]
    if not ends:
        return None
    _, path = min(ends, key=lambda end: end[0])
    return [(cell, m, a) for a, m in path]
