"""A planning problem: a world, a hierarchical spec and a team of robots.

``make_problem`` refuses problems that cannot make sense before any search
starts: unknown propositions, and propositions no robot of the team can ever
make true (a region it cannot reach, an action no group has).
"""

from __future__ import annotations

from dataclasses import dataclass

from hltl.grammar.errors import Diagnostic
from hltl.planner.errors import PlanningError
from hltl.planner.transition import transition_system
from hltl.planner.world import Cell, World

__all__ = ["Robot", "Problem", "make_problem", "robots_at", "reachable_propositions"]


@dataclass(frozen=True)
class Robot:
    name: str
    start: Cell
    group: str


@dataclass(frozen=True, eq=False)
class Problem:
    world: World
    spec: object  # grammar.Spec (duck-typed: formula, children, parent, leaves, post_order)
    robots: tuple[Robot, ...]


def parse_cells(text: str) -> tuple[tuple[int, int], ...]:
    """Cells written ``"3,2 20,6"`` (spaces or semicolons between cells); ValueError otherwise."""
    cells = []
    for part in text.replace(";", " ").split():
        try:
            x, y = (int(v) for v in part.split(","))
        except ValueError:
            raise ValueError(f"cells look like \"3,2 20,6\", not {part!r}") from None
        cells.append((x, y))
    return tuple(cells)


def robots_at(world: World, starts, group: str | None = None) -> tuple[Robot, ...]:
    """Robots ``r1, r2, ...`` of ``group`` at ``starts`` (checked to be free cells)."""
    group_name = world.group(group).name
    robots = []
    for i, cell in enumerate(starts, start=1):
        cell = (int(cell[0]), int(cell[1]))
        if not world.is_free(cell):
            raise PlanningError(Diagnostic(f"robot r{i} cannot start at {list(cell)}: not a free cell",
                                           world.source))
        robots.append(Robot(f"r{i}", cell, group_name))
    if not robots:
        raise PlanningError(Diagnostic("a team needs at least one robot", world.source))
    return tuple(robots)


def reachable_propositions(world: World, robots: tuple[Robot, ...]) -> frozenset[str]:
    """Propositions some robot's label can contain, from its start on."""
    found: set[str] = set()
    for robot in robots:
        ts = transition_system(world, world.group(robot.group))
        start = ts.start(world, robot.start)
        seen, stack = {start}, [start]
        while stack:
            s = stack.pop()
            cell, _, action = ts.states[s]
            found |= world.labels(cell, action)
            for s2, _ in ts.succ[s]:
                if s2 not in seen:
                    seen.add(s2)
                    stack.append(s2)
    return frozenset(found)


def make_problem(world: World, spec, robots: tuple[Robot, ...]) -> Problem:
    """A checked problem; raises ``PlanningError`` naming the first bad proposition.

    Unknown propositions are told as the checker tells them (one vocabulary decides,
    ``hltl.planner.world_check``), for specs that were not checked against this world.
    """
    from hltl.grammar.check import did_you_mean
    from hltl.planner.world_check import vocabulary

    words = vocabulary(world)
    unknown = words.unknown(spec.atoms)
    if unknown:
        raise PlanningError(tuple(_at_use(spec, p, words.unknown_message(p) + did_you_mean(p, words.names))
                                  for p in unknown))
    makeable = reachable_propositions(world, robots)
    unreachable = sorted(spec.atoms - makeable)
    if unreachable:
        raise PlanningError(tuple(_at_use(spec, p, f"no robot can ever make '{p}' true in world "
                                                 f"'{world.name}'") for p in unreachable))
    return Problem(world, spec, robots)


def _at_use(spec, proposition: str, message: str) -> Diagnostic:
    """A diagnostic at the first place the spec mentions ``proposition``."""
    filename = getattr(spec, "filename", "<spec>")
    for definition in getattr(spec, "definitions", ()) + tuple(getattr(spec, "macros", ())):
        for use in definition.uses:
            if use.name == proposition:
                return Diagnostic(message, filename, use.line, use.column)
    return Diagnostic(message, filename)
