"""``hltl compare FILE``: the paper's Table 2 columns for one hierarchical spec.

Length and automaton size of the hierarchical spec (summed over its formulas)
against its flattened standard formula, with build times.  A flat automaton
over the limit shows as "> N states" with the time spent.  Then whether the two mean the
same (the spec as `hltl eval` reads it, the flat formula on whole traces), in `hltl
equiv`'s words, with a witness when not; the editor's flat comparison says the same.
"""

from __future__ import annotations

from hltl.tui.cli.common import EXIT_OK, positive_int, positive_seconds, print_json


SUMMARY = "hierarchical spec vs its flattened standard formula (Table 2)"
DETAILS = ("Compare formula length, automaton size (states/transitions, rejecting sink "
           "left out) and build time of a hierarchical spec, summed over its formulas, with those of "
           "its flattened standard formula; then say whether they mean the same (the spec as `hltl "
           "eval` reads it, Alg. 1; the flat formula on whole traces), as `hltl equiv` says it.")


def arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE")
    parser.add_argument("--max-states", type=positive_int, default=100_000, metavar="N",
                        help="stop the flat automaton above N states (default 100000)")
    parser.add_argument("--timeout", type=positive_seconds, default=120.0, metavar="S",
                        help="stop the flat automaton after S seconds (default 120)")
    parser.add_argument("--meaning-timeout", type=positive_seconds, default=10.0, metavar="S",
                        help="stop deciding whether the two mean the same after S seconds (default 10)")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")


def run(args) -> int:
    from hltl.grammar.check import load_spec_file
    from hltl.grammar.budget import Budget
    from hltl.planner.automata.sizes import compare
    from hltl.planner.reasoning.equivalence import FLAT_LABELS, against_flattening, flat_words
    from hltl.tui.cli.equiv import print_verdict, verdict_data

    spec = load_spec_file(args.file)  # bad input raises HltlError; main() prints it and exits 1
    found = compare(spec, Budget(args.timeout, args.max_states), cold=True)
    meaning = against_flattening(spec, budget=Budget(args.meaning_timeout, args.max_states))
    reading, _ = flat_words(spec, meaning)
    hier, std = found.hierarchical, found.standard
    row = {
        "file": args.file,
        "l_std": found.l_std,
        "l_hier": found.l_hier,
        "A_std": _sizes(std), "A_hier": _sizes(hier),
        "t_std": round(std.seconds, 4), "t_hier": round(hier.seconds, 4),
        "flat_exact": found.flat_exact,
    }
    if args.json:
        print_json({**row, "meaning": {"reading": reading, **verdict_data(meaning, ("spec", "flat"))}})
    else:
        _print(row, std, found.notes)
        print_verdict(reading, *FLAT_LABELS, meaning, None)
    return EXIT_OK


def _sizes(b) -> dict:
    if b.stopped:
        return {"states": None, "transitions": None, "transitions_no_loops": None,
                "states_reached": b.states_reached, "stopped_by": b.limit}
    return {"states": b.sizes.states, "transitions": b.sizes.transitions,
            "transitions_no_loops": b.sizes.transitions_no_loops}


def _cell(sizes: dict) -> str:
    if sizes["states"] is None:
        from hltl.planner.automata.construction import stopped_by

        return f"> {sizes['states_reached']} states ({stopped_by(sizes['stopped_by'])})"
    return f"{sizes['states']} / {sizes['transitions']} ({sizes['transitions_no_loops']})"


def _print(row: dict, std, notes) -> None:
    from rich.console import Console
    from rich.table import Table

    table = Table("", "standard (flat)", "hierarchical", title=row["file"],
                  caption="A: states / transitions (without self-loops), rejecting sink left out")
    table.add_row("length l", str(row["l_std"]), str(row["l_hier"]))
    table.add_row("automaton A", _cell(row["A_std"]), _cell(row["A_hier"]))
    table.add_row("build time t", f"{row['t_std']:.3f} s" + (" (stopped)" if std.stopped else ""),
                  f"{row['t_hier']:.3f} s")
    console = Console(highlight=False)
    console.print(table)
    for note in notes:
        console.print(f"[dim]{note}[/]")
