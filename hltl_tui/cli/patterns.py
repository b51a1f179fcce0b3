"""``hltl patterns``: the mission-pattern library, as a table or as JSON."""

from __future__ import annotations

from hltl.tui.cli.common import EXIT_OK, print_json


SUMMARY = "list the mission patterns"
DETAILS = ("The library of mission patterns (PsALM, Dwyer, Declare, the paper's office tasks), "
           "each with its holes and formula template; fill one with 'hltl pattern NAME HOLE=VALUE ...'.")


def arguments(parser) -> None:
    parser.add_argument("--json", action="store_true",
                        help='a list of {"name", "category", "description", "holes", "template", ...}')


def run(args) -> int:
    from hltl.grammar.authoring.patterns import not_adapted, patterns

    if args.json:
        print_json([p.as_dict() for p in patterns().values()])
        return EXIT_OK
    from rich.console import Console
    from rich.table import Table

    table = Table(box=None, show_edge=False, pad_edge=False)
    for column in ("pattern", "category", "holes", "description"):
        table.add_column(column, overflow="fold")
    for entry in patterns().values():
        holes = ", ".join(f"{h.name}: {h.describe}" for h in entry.holes)
        table.add_row(entry.name, entry.category, holes, entry.description)
    console = Console(highlight=False)
    console.print(table, markup=False)
    console.print("\nNo finite-trace meaning (not in the library):", markup=False)
    for entry in not_adapted():
        console.print(f"  {entry.name} ({entry.formula}): {entry.why}", markup=False)
    return EXIT_OK
