"""A plan result drawn with rich: summary, map with paths, timeline, one instant.

Shared by ``hltl plan`` (printed once) and the app's plan screen (redrawn as the
user steps through time), so both faces show the same picture.  No Textual here.
"""

from __future__ import annotations

from rich.markup import escape
from rich.table import Table
from rich.text import Text

__all__ = ["COLOURS", "LEAF_MARKS", "summary", "grid_map", "timeline", "instant"]

COLOURS = ("red", "green", "blue", "magenta", "cyan", "yellow", "bright_red", "bright_green",
           "bright_blue", "bright_magenta")
LEAF_MARKS = "abcdefghijklmnopqrstuvwxyz"


def colour(robot: int) -> str:
    return COLOURS[robot % len(COLOURS)]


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
    table.add_row("runtime", f"{result.runtime_s:.3f} s")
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
        return str(marked[cell] + 1)[-1], f"bold reverse {colour(marked[cell])}"
    if cell in owner:
        region = sorted(world.regions_at(cell))
        return (region[0][0] if region else "·"), colour(owner[cell])
    return (ch if ch != "." else " "), "dim"


def timeline(plan, spec, at: int | None = None) -> Table:
    """One row per robot: which leaf it works on at each instant (· idle); ``at`` in reverse."""
    leaves = list(spec.leaves)
    marks = {leaf: LEAF_MARKS[i % len(LEAF_MARKS)] for i, leaf in enumerate(leaves)}
    table = Table(title="timeline (instants left to right)", show_lines=False, box=None)
    table.add_column("robot")
    table.add_column("work")
    table.add_column("cost", justify="right")
    for r, robot in enumerate(plan.robots):
        row = Text()
        for t, leaf in enumerate(plan.leaf_timeline(r)):
            style = colour(leaves.index(leaf)) if leaf else "dim"
            row.append(marks[leaf] if leaf else "·", style=f"{style} reverse" if t == at else style)
        table.add_row(Text(robot.name), row, str(plan.costs[r]))
    table.caption = Text("  ".join(f"{marks[leaf]}={leaf}" for leaf in leaves))
    return table


def instant(plan, at: int) -> Table:
    """What every robot is doing at instant ``at``: cell, mode, last action, leaf, labels."""
    table = Table(title=f"t = {at} of {plan.horizon}", box=None, padding=(0, 1))
    for name in ("robot", "cell", "mode", "action", "leaf", "labels"):
        table.add_column(name)
    for r, (robot, step) in enumerate(zip(plan.robots, plan.steps[at])):
        x, y = step.cell
        labels = " ".join(sorted(step.labels))
        table.add_row(Text(robot.name, style=f"bold {colour(r)}"), f"{x},{y}", escape(step.mode),
                      escape(step.action), escape(step.spec or "· idle"), escape(labels))
    return table
