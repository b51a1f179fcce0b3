"""Example runs, counter-examples and equivalence witnesses drawn as short timelines (rich).

The editor's panels show what ``hltl.planner.reasoning`` found in words a person checks by eye:
one row per instant, time -> letter (and the leaf worked on, for a hierarchy's run), and a
line that says what the run is.  The words for "none" are ``hltl example``'s.  No Textual.
"""

from __future__ import annotations

from rich.console import Group
from rich.table import Table
from rich.text import Text

from hltl.tui import durations
from hltl.tui.cli.example import WHY, WHY_RUN
from hltl.tui.cli.operands import letter_text

__all__ = ["timeline", "example_view", "change_view"]


def timeline(trace, steps=None) -> Table:
    """One row per instant: ``t``, the leaf worked on (a hierarchy's run), the letter."""
    table = Table(box=None, padding=(0, 1), show_header=True, header_style="bold")
    table.add_column("t", justify="right", no_wrap=True)
    if steps is not None:
        table.add_column("leaf", no_wrap=True)
    table.add_column("letter")
    for t, letter in enumerate(trace):
        cells = [str(t)] + ([steps[t].spec or "(none)"] if steps is not None else [])
        table.add_row(*cells, Text(letter_text(letter)))
    return table


def example_view(name: str, found, violating: bool, world_name: str | None, composite: bool):
    """The example run (or counter-example) of spec ``name``, or why there is none."""
    kind = "counter-example" if violating else "example run"
    if not found.found:
        why = (WHY_RUN if composite else WHY)[found.reason]
        limit = f" within {found.limit}" if found.limit else ""
        return Text(f"no {kind} of {name}: {why}{limit}", style="yellow" if found.reason != "undecided" else "dim")
    what = "violates" if violating else "satisfies"
    count = len(found.trace)
    if composite:  # as hltl example says it: a hierarchy's run is not claimed shortest
        how = "a shortest run" if found.shortest else "a run"
    else:
        how = "the shortest run" if found.shortest else "a run found greedily (maybe not the shortest)"
    where = f" of world {world_name}" if world_name else ""
    head = Text(f"{how}{where} that {what} {name}: {count} instant{'s' * (count != 1)} "
                f"({durations.milliseconds(found.seconds)})", style="dim")
    return Group(head, timeline(found.trace, found.steps))


def change_view(found, reading: str, first: str, second: str, world_name: str | None):
    """The comparison with the saved version or a typed formula, in ``hltl equiv``'s words:
    how each side is read, the verdict, and its witness (checked by the semantics)."""
    from hltl.planner.reasoning.equivalence import verdict_words

    style = "green" if found.equivalent else ("yellow" if found.equivalent is False else "dim")
    parts = [Text(reading, style="dim"), Text(verdict_words(found, first, second, world_name), style=style)]
    if found.witness is not None:
        where = f" of world {world_name}" if world_name else ""
        shortest = "the shortest such trace" if found.shortest else "a trace found greedily (maybe not the shortest)"
        parts += [Text(f"{shortest}{where}, {len(found.witness)} instant{'s' * (len(found.witness) != 1)}:",
                       style="dim"), timeline(found.witness)]
    return Group(*parts)
