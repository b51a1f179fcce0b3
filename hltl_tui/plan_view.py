"""A plan result drawn with rich: summary, map with paths, timeline, one instant.

Shared by ``hltl plan`` (printed once) and the app's plan screen (redrawn as the
user steps through time), so both faces show the same picture.  No Textual here.
"""

from __future__ import annotations

from rich.markup import escape
from rich.table import Table
from rich.text import Text

from hltl.tui import durations

__all__ = ["COLOURS", "LEAF_MARKS", "ROBOT_MARKS", "robot_mark", "summary", "grid_map", "legend", "timeline",
           "instant"]

COLOURS = ("red", "green", "blue", "magenta", "cyan", "yellow", "bright_red", "bright_green",
           "bright_blue", "bright_magenta")
LEAF_MARKS = "abcdefghijklmnopqrstuvwxyz"
# One character per robot on the map (drawn in reverse video): digits, then capitals, so r10
# and r1 never look alike; past 35 robots they share '+'.
ROBOT_MARKS = "123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ"


def colour(robot: int) -> str:
    return COLOURS[robot % len(COLOURS)]


def robot_mark(robot: int) -> str:
    """The map's character for the robot at index ``robot`` (0 is r1).

    >>> robot_mark(0), robot_mark(9), robot_mark(10)
    ('1', 'A', 'B')
    """
    return ROBOT_MARKS[robot] if robot < len(ROBOT_MARKS) else "+"


def summary(result) -> Table:
    """Status first, then what the plan costs and how it was found (names and notes as written)."""
    table = Table(show_header=False, box=None, padding=(0, 2))
    status = {"solved": "green", "infeasible": "yellow"}.get(result.status, "red")
    table.add_row("status", f"[{status}]{result.status}[/]")
    if result.plan is not None:
        plan = result.plan
        table.add_row(f"cost ({result.objective})", f"{plan.cost(result.objective, result.omega):g}")
        costs = " ".join(f"{r.name}={c}" for r, c in zip(plan.robots, plan.costs))
        table.add_row("robot costs", escape(costs))
        table.add_row("horizon / makespan", f"{plan.horizon} / {plan.makespan}  ({plan.schedule} layout)")
        verdict = "[green]verified[/]" if result.verified else "[red]FAILED[/] " + escape("; ".join(result.problems))
        table.add_row("verification", verdict)
    table.add_row("runtime", durations.seconds(result.runtime_s, 3))
    table.add_row("search", f"{result.expanded} expanded, {result.generated} generated")
    if result.message:
        table.add_row("note", escape(result.message))
    return table


def grid_map(plan, world, at: int | None = None) -> Text:
    """The grid, top row first; each robot's path in its colour.

    Without ``at`` each start is drawn bold as the robot's number; with ``at``
    the number marks where the robot is at instant ``at`` instead.
    """
    owner: dict = {}
    for step in plan.steps:
        for r, robot_step in enumerate(step):
            owner[robot_step.cell] = r
    if at is None:
        marked = {robot.start: r for r, robot in enumerate(plan.robots)}
    else:
        marked = {robot_step.cell: r for r, robot_step in enumerate(plan.steps[at])}
    text = Text()
    for y in range(world.height, 0, -1):
        text.append(f"{y:>2} ")
        for x in range(1, world.width + 1):
            text.append(*_cell(world, (x, y), marked, owner))
        text.append("\n")
    return text


def _cell(world, cell, marked: dict, owner: dict) -> tuple[str, str]:
    """One map character and its style: wall, marked robot, path or floor."""
    ch = world.char(cell)
    if ch == "#":
        return "█", "grey37"
    if cell in marked:
        return robot_mark(marked[cell]), f"bold reverse {colour(marked[cell])}"
    if cell in owner:
        region = sorted(world.regions_at(cell))
        return (region[0][0] if region else "·"), colour(owner[cell])
    return (ch if ch != "." else " "), "dim"


def legend(plan, world, at: int | None = None) -> Text:
    """What the map's characters mean: walls, the world's own marks, paths and robots."""
    text = Text()

    def entry(mark: str, style: str, words: str) -> None:
        if text:
            text.append("  ")
        text.append(mark, style=style)
        text.append(f" {words}")

    entry("█", "grey37", "wall")
    for ch, names in _marked_regions(world):
        shown = ", ".join(names[:3]) + (f" … ({len(names)})" if len(names) > 3 else "")
        entry(ch, "dim", shown)
    entry("·", "default", "path (or the initial of a region on it)")
    if text:
        text.append("  ")
    for r in range(len(plan.robots)):
        text.append(robot_mark(r), style=f"bold reverse {colour(r)}")
    names = plan.robots[0].name + (f"…{plan.robots[-1].name}" if len(plan.robots) > 1 else "")
    text.append(f" {names} {'at t' if at is not None else 'at the start'}")
    return text


def _marked_regions(world) -> list[tuple[str, list[str]]]:
    """Each character of the world's grid that is not wall or floor, with the regions on it."""
    found: dict[str, list[str]] = {}
    for y in range(world.height, 0, -1):
        for x in range(1, world.width + 1):
            ch = world.char((x, y))
            if ch not in "#.":
                names = found.setdefault(ch, [])
                names.extend(n for n in sorted(world.regions_at((x, y))) if n not in names)
    return sorted(found.items())


def timeline(plan, spec, at: int | None = None) -> Table:
    """One row per robot: which leaf it works on at each instant (· idle); ``at`` in reverse."""
    leaves = list(spec.leaves)
    marks = {leaf: LEAF_MARKS[i % len(LEAF_MARKS)] for i, leaf in enumerate(leaves)}
    table = Table(title="timeline (instants left to right)", show_lines=False, box=None)
    table.add_column("robot", no_wrap=True)
    table.add_column("work", overflow="fold")  # a long plan folds onto more lines, never cut
    table.add_column("cost", justify="right", no_wrap=True)
    for r, robot in enumerate(plan.robots):
        row = Text()
        for t, leaf in enumerate(plan.leaf_timeline(r)):
            style = colour(leaves.index(leaf)) if leaf else "dim"
            row.append(marks[leaf] if leaf else "·", style=f"{style} reverse" if t == at else style)
        table.add_row(Text(robot.name), row, str(plan.costs[r]))
    table.caption = Text("  ".join(f"{marks[leaf]}={leaf}" for leaf in leaves))
    return table


def instant(plan, at: int) -> Table:
    """What every robot is doing at instant ``at``: cell, mode, last action, leaf, and the regions
    it is in (its labels are those regions and the action)."""
    table = Table(title=f"t = {at} of {plan.horizon}", box=None, padding=(0, 1, 0, 0))
    for name in ("robot", "cell", "mode", "action", "leaf"):  # short words: never cut
        table.add_column(name, no_wrap=True)
    table.add_column("regions", min_width=7)  # wraps between names
    for r, (robot, step) in enumerate(zip(plan.robots, plan.steps[at])):
        x, y = step.cell
        labels = " ".join(sorted(step.labels - {step.action}))
        name = Text.assemble((robot_mark(r), f"bold reverse {colour(r)}"), " ", (robot.name, f"bold {colour(r)}"))
        table.add_row(name, f"{x},{y}", escape(step.mode), escape(step.action), escape(step.spec or "· idle"),
                      escape(labels))
    return table
